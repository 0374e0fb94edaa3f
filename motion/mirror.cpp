#include "motion/mirror.h"

#include <array>
#include <string>
#include <utility>

namespace ms {

namespace {
// The name's left/right counterpart under one of the usual conventions
// ("Hand_L", "LeftHand", "mixamorig:LeftHand", "hand.L", "L_Hand"), or "".
std::string counterpartName(const std::string& n) {
  static const std::array<std::pair<const char*, const char*>, 4> suffixes = {
      {{"_L", "_R"}, {".L", ".R"}, {"_l", "_r"}, {".l", ".r"}}};
  for (auto [a, b] : suffixes)
    for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      const std::string f = from;
      if (n.size() > f.size() && n.compare(n.size() - f.size(), f.size(), f) == 0)
        return n.substr(0, n.size() - f.size()) + to;
    }
  for (const auto& [from, to] : {std::pair{"Left", "Right"}, std::pair{"Right", "Left"}, std::pair{"left", "right"},
                                 std::pair{"right", "left"}}) {
    const std::string f = from;
    if (const size_t at = n.find(f); at != std::string::npos) return n.substr(0, at) + to + n.substr(at + f.size());
  }
  for (const auto& [from, to] :
       {std::pair{"L_", "R_"}, std::pair{"R_", "L_"}, std::pair{"l_", "r_"}, std::pair{"r_", "l_"}})
    if (n.rfind(from, 0) == 0) return to + n.substr(2);
  return "";
}
}  // namespace

std::vector<int> mirrorPartners(const Skeleton& s) {
  const int J = s.jointCount();
  std::vector<int> partner(J);
  for (int j = 0; j < J; ++j) {
    const std::string other = counterpartName(s.joints[j].name);
    const int k = other.empty() ? -1 : s.find(other);
    partner[j] = k >= 0 ? k : j;
  }
  // A pair must be mutual, and its parents partners too (parents come first,
  // so they are settled when their children are checked).
  for (int j = 0; j < J; ++j) {
    const int k = partner[j], pj = s.joints[j].parent, pk = s.joints[k].parent;
    const bool parentsMatch = pj < 0 ? pk < 0 : pk >= 0 && partner[pj] == pk;
    if (partner[k] != j || !parentsMatch) partner[j] = j;
  }
  for (int j = 0; j < J; ++j)
    if (partner[partner[j]] != j) partner[j] = j;
  return partner;
}

Clip mirrorClip(const Clip& clip) {
  Clip out = clip;
  if (!clip.skeleton) return out;
  const std::vector<int> partner = mirrorPartners(*clip.skeleton);
  const int J = clip.jointCount();
  for (int f = 0; f < clip.frameCount; ++f)
    for (int j = 0; j < J; ++j) {
      const Vec3 t = clip.translation(f, partner[j]);
      const Quat q = clip.rotation(f, partner[j]);
      out.translation(f, j) = Vec3{-t.x, t.y, t.z};
      out.rotation(f, j) = Quat{q.w, q.x, -q.y, -q.z};
    }
  const std::string suffix = kMirroredSuffix;
  if (out.name.size() >= suffix.size() && out.name.compare(out.name.size() - suffix.size(), suffix.size(), suffix) == 0)
    out.name.resize(out.name.size() - suffix.size());
  else
    out.name += suffix;
  return out;
}

}  // namespace ms
