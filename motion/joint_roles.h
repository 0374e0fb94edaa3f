// Canonical sketch joints (docs/CONTRACTS.md) and their mapping onto a
// skeleton's joints by name rules (Bandai Namco, CMU BVH, Mixamo) or an
// override file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motion/error.h"
#include "motion/skeleton.h"

namespace ms {

enum class SketchJoint : int {
  root,
  spine,
  neck,
  head,
  l_shoulder,
  l_elbow,
  l_wrist,
  r_shoulder,
  r_elbow,
  r_wrist,
  l_hip,
  l_knee,
  l_ankle,
  r_hip,
  r_knee,
  r_ankle,
  l_toe,
  r_toe,  // optional
};
constexpr int kSketchJointCount = 18;
constexpr int kRequiredSketchJoints = 16;  // the first 16 are required

const char* sketchJointName(SketchJoint j);
inline const char* sketchJointName(int j) { return sketchJointName(SketchJoint(j)); }
std::optional<SketchJoint> sketchJointFromName(std::string_view name);
inline bool isOptional(SketchJoint j) { return int(j) >= kRequiredSketchJoints; }

// The stick-figure bones, (parent, child), over canonical joints. The first
// 15 use only required joints; the last two reach the toes.
const std::vector<std::pair<SketchJoint, SketchJoint>>& sketchBones();

// Index of the skeleton joint for each canonical joint; -1 where unmapped
// (only allowed for the optional toes).
struct JointRoles {
  std::array<int, kSketchJointCount> joint;
  JointRoles() { joint.fill(-1); }
  int operator[](SketchJoint j) const { return joint[int(j)]; }
  bool has(SketchJoint j) const { return joint[int(j)] >= 0; }
};

// Explicit canonical -> skeleton joint names, e.g. from an override file.
using RoleOverrides = std::vector<std::pair<SketchJoint, std::string>>;

// Override file: {"format": "motionsketch.roles", "version": 1,
//                 "joints": {"l_wrist": "MyLeftHand", ...}}
Expected<RoleOverrides> readRoleOverrides(const std::string& path);

// Maps by overrides first, then name rules. Error lists every required
// canonical joint that could not be mapped.
Expected<JointRoles> mapJointRoles(const Skeleton& s, const RoleOverrides& overrides = {});

// Length of each sketch bone (same order as sketchBones()) in the rest pose,
// file units; 0 for a bone whose joint is unmapped.
std::vector<double> restBoneLengths(const Skeleton& s, const JointRoles& roles);

}  // namespace ms
