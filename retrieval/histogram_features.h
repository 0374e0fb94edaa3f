// Feature joints of the histogram search (paper 000, section 4.2.1): the
// left and right wrist and ankle, placed relative to the body's centre of
// mass in a body-local frame that turns with the character.
//
// Body-local frame, per frame: origin = centre of mass (segment-mass table of
// de Leva 1996, see histogram_features.cpp); x = the character's left
// (horizontal average of the hip and shoulder left-right axes); y = world up;
// z = forward (x cross y). Facing direction therefore does not matter.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"

namespace ms {

// The paper's four feature joints, in the paper's order (Fig. 4.3).
enum class FeatureJoint : int { l_wrist, r_wrist, l_ankle, r_ankle };
constexpr int kFeatureJointCount = 4;
const char* featureJointName(int i);

// The canonical joints tracked per frame (feature joints first, then the
// joints the division points and the extra features use).
// l_wrist r_wrist l_ankle r_ankle l_elbow r_elbow l_knee r_knee l_shoulder r_shoulder head:
// (left, right) pairs first, then the head.
constexpr int kTrackedJointCount = 11;
constexpr int kTrackedShoulderL = 8, kTrackedShoulderR = 9, kTrackedHead = 10;

// The 32-subspace division points (section 4.2.2), body-local, file units.
// Taken from the skeleton's upright standing pose with the arms hanging at
// its sides (see standingPose, built from the clip's first frame): x: 0, xLeft = midpoint of left wrist and left
// ankle, xRight = midpoint of right wrist and right ankle; y: 0, yUpper =
// midpoint of shoulder and elbow (left/right averaged), yLower = midpoint of
// knee and ankle (left/right averaged); z: 0.
struct DivisionPoints {
  double xLeft = 0, xRight = 0;   // xRight < 0 < xLeft
  double yUpper = 0, yLower = 0;  // yLower < 0 < yUpper
};

// Per-frame body-local data of one clip.
struct BodyLocalMotion {
  int frameCount = 0;
  double fps = 30;
  double legLength = 1;  // hip-knee + knee-ankle of the standing pose, file units (scale for speeds)
  double armLength = 1;  // shoulder-elbow + elbow-wrist of the standing pose, file units
  DivisionPoints division;
  // frames x kTrackedJointCount x 3 (x left, y up, z forward), file units, origin = centre of mass.
  std::vector<float> joints;
  // frames x 3: centre-of-mass velocity in that frame's body-local axes, file units per second.
  std::vector<float> comVelocity;
  // frames: turning rate about +Y, radians per second (positive = turning left).
  std::vector<float> turnRate;
  // frames: lean of the trunk (mid-hip -> neck) from vertical, radians:
  // pitch > 0 leaning forward, roll > 0 leaning to the character's left.
  std::vector<float> trunkPitch, trunkRoll;

  const float* joint(int frame, int j) const { return &joints[(size_t(frame) * kTrackedJointCount + j) * 3]; }
};

// Canonical joints (x left, y up, z forward; root at the origin) of the
// standing reference pose built from one posed frame (canonical joints' world
// positions, index = SketchJoint): the torso joints (root, chest, neck, head,
// shoulders, hips) kept as they are relative to the root but expressed along
// the trunk's own up axis (mid-hip -> neck) and left axis (right hip -> left
// hip), so the torso stands upright; arms hanging straight down from the
// shoulders and legs straight down from the hips with that frame's bone
// lengths; toes pointing forward. The bone lengths and torso shape of a
// skeleton do not change with its pose, so any frame gives (nearly) the same
// standing pose; the library uses each clip's first frame. (Rest poses are not
// used: some skeletons, such as the Bandai Namco one, have rest poses whose
// limbs all lie along their bones' own axes.)
std::array<Vec3, kSketchJointCount> standingPose(const std::array<Vec3, kSketchJointCount>& posed, bool hasToes);

// Centre of mass of a pose given its canonical joint positions (index =
// SketchJoint; toes optional, pass hasToes=false without them).
Vec3 centreOfMass(const std::array<Vec3, kSketchJointCount>& p, bool hasToes);

// The division points of the standing pose above, relative to its centre of mass.
DivisionPoints divisionPointsOf(const std::array<Vec3, kSketchJointCount>& standing, bool hasToes);

// Forward kinematics plus the body-local transform of every frame.
// Error if the skeleton's canonical joints cannot be mapped.
Expected<BodyLocalMotion> bodyLocalMotion(const Clip& clip);
// Same, with roles already mapped (faster when the caller caches them).
BodyLocalMotion bodyLocalMotion(const Clip& clip, const JointRoles& roles);
// Same, from the clip's world joint positions already computed (frames x
// joints x 3 floats, as clipPositions gives and the library stores at import
// as "positions_f32"); `world` must have frameCount * jointCount * 3 floats.
BodyLocalMotion bodyLocalMotion(const Clip& clip, const JointRoles& roles, std::span<const float> world);

// The motion mirrored left/right (x negated, left and right joints swapped,
// turning and roll reversed).
BodyLocalMotion mirrored(const BodyLocalMotion& m);

}  // namespace ms
