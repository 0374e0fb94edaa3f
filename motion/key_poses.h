// A motion as key poses, and the motion interpolated through them (paper
// 000, section 2.3, InterpolationBox). Interpolation, per joint:
//   rotations: a cubic Hermite curve in the tangent space of the segment's
//     first key, q(u) = q_a exp(h(u)), h(0) = 0, h(1) = log(q_a^-1 q_b), end
//     tangents the keys' angular velocities (KeyTangents: by default each
//     segment's pair least-squares fitted to the capture between its keys,
//     motion/key_fit.h, Plass & Stone 1983; or the capture's own on each
//     side of the key; or from the neighbouring keys by the non-uniform
//     Catmull-Rom rule), so the curve passes every key without stopping;
//   translations (the root's path): the same cubic Hermite on the vectors.
// Keys keep their frame numbers (timing). A foot planted at both keys of a
// segment, within `plantRadius` of the same spot, is held there through the
// segment by two-bone leg IK (its world rotation slerped between the keys').
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "motion/clip.h"
#include "motion/foot_plant.h"

namespace ms {

struct KeyPoseTrack {
  std::shared_ptr<const Skeleton> skeleton;
  double frameTime = 1.0 / 30.0;      // seconds per frame
  int frameCount = 0;                 // frames of the motion the keys make
  std::vector<int> frames;            // key frame numbers, strictly increasing, in [0, frameCount)
  std::vector<Vec3> translations;     // keys x joints, local (file units)
  std::vector<Quat> rotations;        // keys x joints, local
  std::vector<std::uint8_t> planted;  // keys x 2 (left, right foot), 1 = planted
  // Optional tangents (KeyTangents::captured): keys x joints, per frame; a
  // rotation's as an angular velocity in the key's own joint frame
  // (radians per frame), a translation's in file units per frame.
  std::vector<Vec3> rotationTangents, translationTangents;
  // capturedSides: the in-tangents (the above are then the out-tangents).
  std::vector<Vec3> rotationInTangents, translationInTangents;
  // keys x kLimbCount x 2: each limb end's world velocity (file units per
  // frame) and angular velocity in its own world frame (radians per frame).
  std::vector<Vec3> limbTangents;

  int keyCount() const { return int(frames.size()); }
  int jointCount() const { return skeleton ? skeleton->jointCount() : 0; }
  Vec3* keyTranslations(int k) { return &translations[size_t(k) * jointCount()]; }
  Quat* keyRotations(int k) { return &rotations[size_t(k) * jointCount()]; }
  const Vec3* keyTranslations(int k) const { return &translations[size_t(k) * jointCount()]; }
  const Quat* keyRotations(int k) const { return &rotations[size_t(k) * jointCount()]; }
};

// Tangents at a key: the derivative of the polynomial through it and its
// neighbours, one each side (non-uniform Catmull-Rom / Bessel) or two each
// side (a fourth-order estimate: on captured walks, the same tolerance
// needs about a quarter fewer keys; docs/keys.md).
// captured: each key carries its own tangent (the capture's velocity at
// that frame, like the tangent handles of an animation tool's key), where
// the track has them; the others fall back to fivePoint.
// capturedSides (default): each key carries two tangents, the capture's
// velocity just before it (in) and just after it (out), by second-order
// one-sided differences (frames f-2..f and f..f+2), so a segment reads the
// capture only within itself; the velocity at a key changes as much as the
// capture's own does over those frames (a heel strike stays sharp).
// fitted (default): each key carries two tangents like capturedSides, but
// each segment's pair (a's out, b's in) is the least-squares fit of the
// segment's curve to the capture between the two keys (motion/key_fit.h),
// so a segment's shape depends on its own two keys only.
enum class KeyTangents { catmullRom, fivePoint, captured, capturedSides, fitted };
inline bool carriesTangents(KeyTangents t) {
  return t == KeyTangents::captured || t == KeyTangents::capturedSides || t == KeyTangents::fitted;
}

struct KeyInterpolationOptions {
  KeyTangents tangents = KeyTangents::fitted;
  bool holdPlantedFeet = true;
  double plantRadius = 4.0;  // cm: a foot planted at both keys, this close horizontally, is held
  // Ankles and wrists follow their own curves in world space (two-bone IK)
  // instead of the end of the interpolated joint chain; errors along a
  // chain of interpolated rotations add up at its end (docs/keys.md).
  bool limbPaths = false;
};

// Keys at `frames` (sorted, unique, in range) of a clip, with its planted
// feet (`planted`: frames x 2 from detectPlantedFeet, or empty for none).
// With `tangents` (captured), each key also takes the clip's velocity at its frame.
// rig (may be null) is needed for the limb tangents.
// The tangents are fitted over 2 * tangentHalfWindow + 1 frames (clipTangents).
constexpr int kTangentHalfWindow = 1;
KeyPoseTrack keyPoseTrack(const Clip& clip, std::span<const int> frames, std::span<const std::uint8_t> planted = {},
                          KeyTangents tangents = KeyTangents::fitted, const FootRig* rig = nullptr,
                          int tangentHalfWindow = kTangentHalfWindow);

// The clip's velocity at every frame (frames x joints each), as
// KeyPoseTrack's tangents: the slope of the least-squares line through the
// frames within halfWindow (1 = central differences), one-sided at the ends.
void clipTangents(const Clip& clip, std::vector<Vec3>& rotationTangents, std::vector<Vec3>& translationTangents,
                  int halfWindow = kTangentHalfWindow);
// Limb-end velocities of every frame (frames x kLimbCount x 2), as limbTangents.
// The capture's one-sided velocities (capturedSides): out from frames
// f..f+2, in from f-2..f (first order where only one frame is left).
void clipSideTangents(const Clip& clip, std::vector<Vec3>& rotationOut, std::vector<Vec3>& translationOut,
                      std::vector<Vec3>& rotationIn, std::vector<Vec3>& translationIn);
std::vector<Vec3> clipLimbTangents(const Clip& clip, const FootRig& rig, int halfWindow = kTangentHalfWindow);

// The motion through the keys: track.frameCount frames (before the first
// key and after the last, that key's pose is held). rig may be null.
Clip buildKeyPoseClip(const KeyPoseTrack& track, const FootRig* rig, const KeyInterpolationOptions& options = {});

// Re-interpolates, in place, the frames that depend on key `key` (after it
// was edited): from key-3 to key+3 (with fivePoint tangents; key-2 to
// key+2 with catmullRom). `clip` is a previous buildKeyPoseClip of
// the same key frames.
void rebuildAroundKey(const KeyPoseTrack& track, int key, const FootRig* rig, const KeyInterpolationOptions& options,
                      Clip& clip);

// How many keys each side a key's tangent reads (captured tangents: none,
// where every key has its own).
inline int tangentReach(const KeyInterpolationOptions& o, bool everyKeyHasTangents = false) {
  if (carriesTangents(o.tangents) && everyKeyHasTangents) return 0;
  return o.tangents == KeyTangents::catmullRom ? 1 : 2;
}

namespace detail {
// Rotation from a to b in a's frame, as a rotation vector (radians).
Vec3 relativeLog(Quat a, Quat b);
// One key as the interpolation reads it.
struct KeyRef {
  int frame = 0;
  const Vec3* translations = nullptr;           // #joints
  const Quat* rotations = nullptr;              // #joints
  const std::uint8_t* planted = nullptr;        // 2 flags, or null
  const Vec3* rotationTangents = nullptr;       // #joints, or null (derived from the neighbours)
  const Vec3* translationTangents = nullptr;    // #joints, or null
  const Vec3* limbTangents = nullptr;           // kLimbCount x (position, rotation) velocities, or null
  const Vec3* rotationInTangents = nullptr;     // #joints, or null (the tangents above serve both sides)
  const Vec3* translationInTangents = nullptr;  // #joints, or null
};
// Writes frames keys[s].frame .. keys[s+1].frame of segment s into T / R
// (pointers to that first frame's row; rows of #joints). Needs K >= 2.
void interpolateSegment(const Skeleton& skeleton, std::span<const KeyRef> keys, int s, const FootRig* rig,
                        const KeyInterpolationOptions& options, Vec3* T, Quat* R);
}  // namespace detail

}  // namespace ms
