// The puppet's body: the standard Bandai Namco hierarchy seen as a stick
// figure. A pose is one world rotation per joint *relative to the standing
// pose* (G_j, "body axes": X = the character's left, Y = up, Z = forward at
// heading 0) plus the Hips' world position; bone vectors of the standing
// pose (cm) are rotated by their parent's G. Floor: y = 0, Y up, centimetres.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/skeleton.h"

namespace ms::puppet {

enum class Side { left = 0, right = 1 };

// Joint indices into the skeleton for the roles the solvers use.
struct BodyJoints {
  int root = -1;  // joint_Root (BVH root; carries the Hips' world position)
  int hips = -1, spine = -1, chest = -1, neck = -1, head = -1;
  std::array<int, 2> collar{-1, -1}, shoulder{-1, -1}, elbow{-1, -1}, wrist{-1, -1};
  std::array<int, 2> hip{-1, -1}, knee{-1, -1}, ankle{-1, -1}, toe{-1, -1};
};

struct BodyModel {
  std::shared_ptr<const Skeleton> skeleton;
  BodyJoints j;
  std::vector<Vec3> standing;     // standing world positions, Hips at the origin, #joints (cm)
  std::vector<Quat> standingRot;  // the skeleton's world rotations in the standing pose, #joints
  std::vector<Vec3> boneVector;   // standing[j] - standing[parent], #joints (zero for roots)
  double upperArm = 0, foreArm = 0, thigh = 0, shin = 0;  // bone lengths (cm)
  double standingHipsHeight = 0;  // Hips height (cm) with the ankles at the contact height, legs straight
};

// The standing model of a skeleton with the Bandai Namco joint names
// (docs/CONTRACTS.md); an Error naming the first missing joint otherwise.
Expected<BodyModel> makeBodyModel(std::shared_ptr<const Skeleton> skeleton);

struct Pose {
  Vec3 hips;                // Hips world position (cm)
  std::vector<Quat> world;  // G_j per joint, relative to standing
};

// The standing pose at `hips` (every G identity).
Pose standingPose(const BodyModel& m, Vec3 hips);
// World positions of every joint (cm), #joints.
void posePositions(const BodyModel& m, const Pose& p, std::vector<Vec3>& out);
// One clip frame (local translations and rotations) for the pose: joint_Root
// at the Hips' world position with no rotation, Hips' translation zero.
void poseToFrame(const BodyModel& m, const Pose& p, Vec3* translations, Quat* rotations);

// The shortest rotation taking direction a to direction b.
Quat swingBetween(Vec3 a, Vec3 b);
// Sets G of `joint` so that its child bone (standing vector `childBone`)
// points along `dir`, by the least rotation from its current G (keeps twist).
void aimBone(Pose& p, int joint, Vec3 childBone, Vec3 dir);

// Two-link IK: the middle joint for a chain a - b - c of lengths l1, l2 whose
// end should reach `target`, bending toward `pole`. Returns {middle, end}.
struct TwoLink {
  Vec3 middle, end;
};
TwoLink solveTwoLink(Vec3 a, double l1, double l2, Vec3 target, Vec3 pole);

// Places one limb (shoulder-elbow-wrist or hip-knee-ankle) by two-link IK
// and writes the G of its two upper joints; positions must be current.
void placeLimb(const BodyModel& m, Pose& p, const std::vector<Vec3>& pos, int upper, int middle, int end, Vec3 target,
               Vec3 pole);

}  // namespace ms::puppet
