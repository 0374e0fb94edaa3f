// Clip: a skeleton's motion as per-frame local transforms.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motion/math.h"
#include "motion/skeleton.h"

namespace ms {

struct Clip {
  std::string name;                          // BVH file stem
  std::vector<std::string> labels;           // free-form tags (content, style, ...)
  std::shared_ptr<const Skeleton> skeleton;  // shared by every clip of that skeleton
  double frameTime = 1.0 / 30.0;             // seconds per frame, > 0
  int frameCount = 0;
  // Local transforms, frameCount x jointCount, row = frame. A joint's
  // translation is its rest offset unless it has position channels, which
  // replace the offset (so the root translation is translations[f*J + 0]).
  std::vector<Vec3> translations;
  std::vector<Quat> rotations;

  int jointCount() const { return skeleton ? skeleton->jointCount() : 0; }
  double fps() const { return 1.0 / frameTime; }
  double duration() const { return frameCount * frameTime; }
  Vec3& translation(int f, int j) { return translations[size_t(f) * jointCount() + j]; }
  const Vec3& translation(int f, int j) const { return translations[size_t(f) * jointCount() + j]; }
  Quat& rotation(int f, int j) { return rotations[size_t(f) * jointCount() + j]; }
  const Quat& rotation(int f, int j) const { return rotations[size_t(f) * jointCount() + j]; }
};

// Rotation of one joint from its Euler channels, applied in file order
// (channels "Z X Y" give R = Rz * Rx * Ry). Angles in degrees.
Quat eulerToQuat(const Channel* rotationChannels, const double* degrees, int count);
// Inverse of eulerToQuat for three distinct axes; degrees written to out[3].
void quatToEuler(Quat q, const Channel* rotationChannels, double* degrees);

// Builds a clip from raw channel values (frameCount x skeleton.channelCount()).
Clip clipFromChannels(std::shared_ptr<const Skeleton> skeleton, double frameTime, int frameCount,
                      const std::vector<double>& channelValues);
// Channel values of a clip in its skeleton's layout (frameCount x channelCount()).
std::vector<double> channelsFromClip(const Clip& clip);

// A clip of n frames holding the rest pose.
Clip restClip(std::shared_ptr<const Skeleton> skeleton, int frames, double frameTime);

}  // namespace ms
