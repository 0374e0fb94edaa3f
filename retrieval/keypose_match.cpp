#include "retrieval/keypose_match.h"

#include "retrieval/histogram_quantise.h"

namespace ms {

Expected<std::vector<KeyPoseSymbols>> keyPoseSymbols(const Clip& poses, int division) {
  if (division != 8 && division != 32) return Error{"", 0, "division", "must be 8 or 32"};
  auto m = bodyLocalMotion(poses);
  if (!m) return m.error();
  std::vector<KeyPoseSymbols> out(m->frameCount);
  for (int f = 0; f < m->frameCount; ++f)
    for (int i = 0; i < kFeatureJointCount; ++i) out[f][i] = std::uint8_t(featureSymbol(*m, f, i, division));
  return out;
}

std::vector<int> matchKeyPoseSequence(const std::uint8_t* symbols, int frames, const std::vector<KeyPoseSymbols>& poses) {
  std::vector<int> at;
  if (poses.empty()) return at;
  size_t k = 0;
  for (int f = 0; f < frames && k < poses.size(); ++f) {
    const std::uint8_t* s = symbols + size_t(f) * 4;
    if (s[0] == poses[k][0] && s[1] == poses[k][1] && s[2] == poses[k][2] && s[3] == poses[k][3]) {
      at.push_back(f);
      ++k;
    }
  }
  if (k < poses.size()) at.clear();
  return at;
}

}  // namespace ms
