#include "motion/joint_roles.h"

#include <nlohmann/json.hpp>

#include "motion/file_io.h"

namespace ms {
namespace {

const char* kNames[kSketchJointCount] = {"root",    "spine",      "neck",    "head",    "l_shoulder", "l_elbow",
                                         "l_wrist", "r_shoulder", "r_elbow", "r_wrist", "l_hip",      "l_knee",
                                         "l_ankle", "r_hip",      "r_knee",  "r_ankle", "l_toe",      "r_toe"};

// Lower-case, without a namespace prefix ("mixamorig:"), '_', '-', '.', ' '.
std::string normalize(std::string_view name) {
  size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  for (char c : name) {
    if (c == '_' || c == '-' || c == '.' || c == ' ') continue;
    out += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// Candidate normalized names per canonical joint, in order of preference.
// "%" stands for the side: each rule is tried with l/left (or r/right) as a
// prefix and as a suffix, as the skeletons name them.
struct Rule {
  SketchJoint joint;
  std::vector<std::string> names;
};

const std::vector<Rule>& rules() {
  static const std::vector<Rule> r = {
      {SketchJoint::root, {"hips", "pelvis", "hip", "root"}},
      {SketchJoint::spine, {"chest", "spine2", "upperchest", "spine1", "spine"}},
      {SketchJoint::neck, {"neck", "neck1"}},
      {SketchJoint::head, {"head"}},
      {SketchJoint::l_shoulder, {"%upperarm", "%arm", "%shoulder"}},
      {SketchJoint::l_elbow, {"%lowerarm", "%forearm", "%elbow"}},
      {SketchJoint::l_wrist, {"%hand", "%wrist"}},
      {SketchJoint::l_hip, {"%upperleg", "%upleg", "%thigh", "%hip"}},
      {SketchJoint::l_knee, {"%lowerleg", "%leg", "%shin", "%knee", "%calf"}},
      {SketchJoint::l_ankle, {"%foot", "%ankle"}},
      {SketchJoint::l_toe, {"%toes", "%toebase", "%toe"}},
  };
  return r;
}

std::vector<std::string> expand(const std::string& pattern, bool left) {
  if (pattern.empty() || pattern[0] != '%') return {pattern};
  std::string base = pattern.substr(1);
  const char* longSide = left ? "left" : "right";
  const char* shortSide = left ? "l" : "r";
  return {std::string(longSide) + base, base + longSide, std::string(shortSide) + base, base + shortSide};
}

SketchJoint mirrorJoint(SketchJoint j) {
  // l_* -> r_*: l_shoulder..l_wrist (4..6) -> 7..9; l_hip..l_ankle (10..12) -> 13..15; l_toe -> r_toe.
  int i = int(j);
  if (i >= 4 && i <= 6) return SketchJoint(i + 3);
  if (i >= 10 && i <= 12) return SketchJoint(i + 3);
  if (i == 16) return SketchJoint::r_toe;
  return j;
}

}  // namespace

const char* sketchJointName(SketchJoint j) { return kNames[int(j)]; }

std::optional<SketchJoint> sketchJointFromName(std::string_view name) {
  for (int i = 0; i < kSketchJointCount; ++i)
    if (name == kNames[i]) return SketchJoint(i);
  return std::nullopt;
}

const std::vector<std::pair<SketchJoint, SketchJoint>>& sketchBones() {
  using J = SketchJoint;
  static const std::vector<std::pair<J, J>> b = {
      {J::root, J::spine},         {J::spine, J::neck},      {J::neck, J::head},        {J::spine, J::l_shoulder},
      {J::l_shoulder, J::l_elbow}, {J::l_elbow, J::l_wrist}, {J::spine, J::r_shoulder}, {J::r_shoulder, J::r_elbow},
      {J::r_elbow, J::r_wrist},    {J::root, J::l_hip},      {J::l_hip, J::l_knee},     {J::l_knee, J::l_ankle},
      {J::root, J::r_hip},         {J::r_hip, J::r_knee},    {J::r_knee, J::r_ankle},   {J::l_ankle, J::l_toe},
      {J::r_ankle, J::r_toe}};
  return b;
}

Expected<RoleOverrides> readRoleOverrides(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{path, 0, "", "not a JSON object"};
  if (!j.contains("joints") || !j["joints"].is_object()) return Error{path, 0, "joints", "missing or not an object"};
  RoleOverrides out;
  for (auto& [k, v] : j["joints"].items()) {
    auto sj = sketchJointFromName(k);
    if (!sj) return Error{path, 0, "joints." + k, "not a canonical sketch joint"};
    if (!v.is_string()) return Error{path, 0, "joints." + k, "expected a joint name (string)"};
    out.push_back({*sj, v.get<std::string>()});
  }
  return out;
}

Expected<JointRoles> mapJointRoles(const Skeleton& s, const RoleOverrides& overrides) {
  JointRoles roles;
  std::string problems;
  for (const auto& [sj, name] : overrides) {
    int idx = s.find(name);
    if (idx < 0)
      problems += std::string(problems.empty() ? "" : ", ") + sketchJointName(sj) + " (override '" + name +
                  "' is not in the skeleton)";
    roles.joint[int(sj)] = idx;
  }
  std::vector<std::string> norm(s.joints.size());
  for (size_t i = 0; i < s.joints.size(); ++i) norm[i] = normalize(s.joints[i].name);
  auto findNorm = [&](const std::string& n) {
    for (size_t i = 0; i < norm.size(); ++i)
      if (norm[i] == n) return int(i);
    return -1;
  };
  for (const Rule& rule : rules()) {
    for (bool left : {true, false}) {
      SketchJoint target = left ? rule.joint : mirrorJoint(rule.joint);
      if (!left && target == rule.joint) continue;  // centre joint: once
      if (roles.joint[int(target)] >= 0) continue;
      for (const auto& pattern : rule.names) {
        int found = -1;
        for (const auto& cand : expand(pattern, left))
          if ((found = findNorm(cand)) >= 0) break;
        if (found >= 0) {
          roles.joint[int(target)] = found;
          break;
        }
      }
    }
  }
  for (int i = 0; i < kRequiredSketchJoints; ++i)
    if (roles.joint[i] < 0 && problems.find(kNames[i]) == std::string::npos)
      problems += std::string(problems.empty() ? "" : ", ") + kNames[i];
  if (!problems.empty())
    return Error{"", 0, "",
                 "cannot map the sketch joints onto this skeleton: " + problems +
                     " (give an override file: {\"joints\": {\"l_wrist\": \"JointName\", ...}})"};
  return roles;
}

std::vector<double> restBoneLengths(const Skeleton& s, const JointRoles& roles) {
  auto p = restPositions(s);
  std::vector<double> out;
  for (auto [a, b] : sketchBones()) {
    if (!roles.has(a) || !roles.has(b)) {
      out.push_back(0);
      continue;
    }
    out.push_back(length(p[roles[b]] - p[roles[a]]));
  }
  return out;
}

}  // namespace ms
