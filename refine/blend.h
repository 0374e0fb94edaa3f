// Blending the end-frame changes through a segment (paper 001, section 5:
// "we first blend the remaining 3D motion sequence in terms of the changes in
// the first and last frames"). A displacement map, full at the ends and
// fading smoothly inside, s = smoothstep(f / (n - 1)); the source's own detail
// is kept. Translations change by (1 - s) t0 + s t1. Rotations, by space:
//
//   BlendSpace::Character (default): the body root (the pelvis) and every
//     joint below it change in the body's heading frame H(f), a rotation about
//     +Y that follows the body's heading (refine/blend.cpp: smoothed, so it
//     turns with the body but not with the pelvis's sway). Each joint's world
//     orientation W(f) becomes H(f) slerp(1, D0, 1 - s) slerp(1, D1, s)
//     H(f)^-1 W(f), with D0 = H(0)^-1 W'(0) W(0)^-1 H(0) (W' the new pose's)
//     and D1 likewise, and the local rotations are read back. Where a joint
//     and its parent change alike, the joint keeps its source rotation
//     exactly and the limb below turns as one piece, so the captured wobble of
//     each rotation moves the limb as it did in the capture, and wobble that
//     cancelled along a chain (a hand held still while elbow and shoulder
//     wobble) still cancels. A change stays with the body as it turns.
//     Joints above the body root change as in Local.
//   BlendSpace::Local (the previous blend): each local rotation, the root's
//     included, changes on the right, R'(f) = R(f) slerp(1, d0, 1 - s)
//     slerp(1, d1, s), d0 = R(0)^-1 R'(0). A parent's captured wobble then
//     acts on the changed geometry below it, which adds jitter.
// Measured on held-out cases (bench_refine_heldout --joint-jitter 1,
// "ends_and_blend_jitter_vs_source": the end changes blended alone): see
// RefineOptions::blendSpace (refine/refine.h).
#pragma once

#include "motion/clip.h"
#include "motion/clip_ops.h"
#include "motion/error.h"
#include "motion/joint_roles.h"

namespace ms {

enum class BlendSpace { Character, Local };
const char* blendSpaceName(BlendSpace b);  // "character", "local"
Expected<BlendSpace> blendSpaceFromName(const std::string& name);

// `first` and `last` are the new poses of frames 0 and n-1 (#joints each).
// Frames 0 and n-1 of the result are `first` and `last`. `roles` give the
// body root and the heading; without them Character blends every joint in
// the world's frame.
Clip blendToEndPoses(const Clip& source, const KeyPose& first, const KeyPose& last,
                     BlendSpace space = BlendSpace::Character, const JointRoles* roles = nullptr);

}  // namespace ms
