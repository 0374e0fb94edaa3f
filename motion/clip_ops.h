// Operations on whole clips: resampling, concatenation with a cross-fade,
// key-pose interpolation and key-pose extraction (paper 000, section 2).
#pragma once

#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"

namespace ms {

// The joint that carries the body through space: roles' root if given,
// else the first joint whose position channels change over the clip, else 0.
int motionRootJoint(const Clip& clip, const JointRoles* roles = nullptr);

// Resamples to `fps` frames per second (> 0): translations linearly, rotations by slerp.
// Keeps the clip's duration: frames = round((n - 1) * fps / oldFps) + 1.
Clip resample(const Clip& clip, double fps);

// The same motion played over `seconds` (> 0) from its first frame to its last, at the clip's own frame rate:
// frames = round(seconds / frameTime) + 1 (at least 2), sampled as resample() does.
Clip retime(const Clip& clip, double seconds);

// Frames [first, last] (inclusive, clamped) of a clip.
Clip subClip(const Clip& clip, int first, int last);

// Low-pass filter of a clip's local transforms, the cleanup filter of
// captured motion: a Gaussian in time whose response falls to 1/sqrt(2) at
// `cutoffHz` (sigma = sqrt(ln 2) / (2 pi cutoffHz) seconds; 6 Hz at 30 fps is
// 0.66 frames, in the 4-8 Hz range biomechanics filters marker data at).
// Rotations are averaged as quaternions (each turned into the hemisphere of
// the frame's own, then normalised), translations linearly; a translation
// that never changes (a bone's offset) is kept exactly. Beyond the ends the
// motion is continued by odd reflection (x(-k) = 2 x(0) - x(k), for
// rotations q0 conj(q_k) q0), so an end keeps its pose's trend instead of
// being pulled towards stillness. cutoffHz <= 0, or fewer than 3 frames,
// leaves the clip as it is.
void lowPassClip(Clip& clip, double cutoffHz);

// Moves and turns the whole clip about Y: world' = R_y(yawRadians) * world + offset.
void transformClip(Clip& clip, double yawRadians, Vec3 offset);

// Heading of the body about +Y at a frame, radians (atan2 of the forward
// direction's x, z), from the hips' left-right axis. Needs roles.
double headingYaw(const Clip& clip, int frame, const JointRoles& roles);

// a followed by b, overlapping by `blendFrames` frames in which a fades out
// while b fades in (rotations by slerp, smooth weight). b is first moved (and,
// with roles, turned about Y) so its root continues from a's at the start of
// the overlap. Both clips need the same skeleton; b is resampled to a's frame
// rate if they differ. Result has a.frames + b.frames - blend frames.
Expected<Clip> concatenate(const Clip& a, const Clip& b, int blendFrames, const JointRoles* roles = nullptr);

// A key pose: the local transforms of every joint (#joints each) at a time.
struct KeyPose {
  double time = 0;  // seconds from the start of the motion, increasing
  std::vector<Vec3> translations;
  std::vector<Quat> rotations;
};

KeyPose keyPoseAt(const Clip& clip, int frame);
// Interpolates key poses (at least one) into a clip sampled every frameTime
// seconds: Catmull-Rom through the keys (Barry-Goldman form, with slerp for
// rotations), so the motion passes every key without stopping at it.
Clip interpolateKeyPoses(std::shared_ptr<const Skeleton> skeleton, const std::vector<KeyPose>& keys, double frameTime);

// Key frames of a clip by curve simplification (Douglas-Peucker) over the
// joints' world positions: every frame lies within `tolerance` (file units)
// of the linear interpolation of its neighbouring keys, for every joint.
// Always holds the first and last frame; sorted.
std::vector<int> extractKeyFrames(const Clip& clip, double tolerance);

}  // namespace ms
