// Forward kinematics into flat arrays of world positions.
#pragma once

#include <span>
#include <vector>

#include "motion/clip.h"

namespace ms {

// World position of every joint of one frame, #joints, file units.
std::vector<Vec3> framePositions(const Clip& clip, int frame);
// World rotation of every joint of one frame, #joints.
std::vector<Quat> frameRotations(const Clip& clip, int frame);
// World positions of a whole clip as frames x joints x 3 floats (xyz), into
// `out` (size frameCount * jointCount * 3).
void clipPositions(const Clip& clip, std::span<float> out);
std::vector<float> clipPositions(const Clip& clip);
// Pose-level FK: local translations/rotations (#joints each) to world positions.
void poseWorldPositions(const Skeleton& s, const Vec3* localT, const Quat* localR, Vec3* outWorld,
                        Quat* outWorldRot = nullptr);

}  // namespace ms
