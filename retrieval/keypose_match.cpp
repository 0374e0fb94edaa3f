#include "retrieval/keypose_match.h"

#include <cstring>
#include <string>

#include "retrieval/histogram_quantise.h"

namespace ms {

Expected<std::vector<KeyPoseSymbols>> keyPoseSymbols(const Clip& poses, int division, const std::vector<int>& frames) {
  if (division != 8 && division != 32) return Error{"", 0, "division", "must be 8 or 32"};
  for (int f : frames)
    if (f < 0 || f >= poses.frameCount)
      return Error{poses.name, 0, "frames",
                   "frame " + std::to_string(f) + " is outside 0.." + std::to_string(poses.frameCount - 1)};
  auto m = bodyLocalMotion(poses);
  if (!m) return m.error();
  std::vector<int> use = frames;
  if (use.empty())
    for (int f = 0; f < m->frameCount; ++f) use.push_back(f);
  std::vector<KeyPoseSymbols> out(use.size());
  for (size_t k = 0; k < use.size(); ++k)
    for (int i = 0; i < kFeatureJointCount; ++i) out[k][i] = std::uint8_t(featureSymbol(*m, use[k], i, division));
  return out;
}

std::vector<int> matchKeyPoseSequence(const std::uint8_t* symbols, int frames,
                                      const std::vector<KeyPoseSymbols>& poses) {
  std::vector<int> at;
  if (poses.empty()) return at;
  std::vector<std::uint32_t> want(poses.size());
  for (size_t k = 0; k < poses.size(); ++k) std::memcpy(&want[k], poses[k].data(), 4);
  size_t k = 0;
  for (int f = 0; f < frames && k < poses.size(); ++f) {
    std::uint32_t s;  // the frame's four symbols compared at once
    std::memcpy(&s, symbols + size_t(f) * 4, 4);
    if (s == want[k]) {
      at.push_back(f);
      ++k;
    }
  }
  if (k < poses.size()) at.clear();
  return at;
}

}  // namespace ms
