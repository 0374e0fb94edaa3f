// Mirror images of motions: the same motion performed with the other hand,
// reflected across the body's sagittal plane of the world (x -> -x, Y up).
#pragma once

#include <vector>

#include "motion/clip.h"
#include "motion/skeleton.h"

namespace ms {

// For each joint, its left/right partner by name (a "_L"/"_R", "Left"/"Right",
// "L_"/"R_", ".L"/".R" or "l_"/"r_" counterpart that exists in the skeleton),
// else the joint itself. #joints; partners[partners[j]] == j.
std::vector<int> mirrorPartners(const Skeleton& skeleton);

// The clip reflected across the world plane x = 0 on the same skeleton: each
// joint takes its partner's local transform, reflected (translation
// (x, y, z) -> (-x, y, z), rotation quaternion (w, x, y, z) -> (w, x, -y, -z)),
// so forward kinematics gives every joint at its partner's reflected world
// position. Exact for skeletons whose rest offsets are mirror images (the
// per-frame translations carry the offsets). Mirroring twice gives the clip
// back. The name gets kMirroredSuffix.
Clip mirrorClip(const Clip& clip);
inline constexpr const char* kMirroredSuffix = " (mirrored)";

}  // namespace ms
