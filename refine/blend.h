// Blending the end-frame changes through a segment (paper 001, section 5:
// "we first blend the remaining 3D motion sequence in terms of the changes in
// the first and last frames"). A displacement map, full at the ends and
// fading smoothly inside, s = smoothstep(f / (n - 1)); the source's own detail
// is kept. Translations change by (1 - s) t0 + s t1. Rotations, by space:
//
//   BlendSpace::Character (default): the root's rotation changes on the left
//     (in the world frame) by slerp(1, d0, 1 - s) slerp(1, d1, s). Every other
//     joint's orientation in the character frame, G(f) (the product of the
//     local rotations below the root; the root's own rotation left out),
//     changes as G'(f) = slerp(1, D0, 1 - s) slerp(1, D1, s) G(f), with
//     D0 = G'(0) G(0)^-1 and D1 likewise, and the local rotations are read
//     back from G'. Where a joint and its parent change alike, the joint keeps
//     its source rotation exactly and the limb below turns as one piece, so
//     the captured wobble of each rotation moves the limb as it did in the
//     capture, and wobble that cancelled along a chain (a hand held still
//     while elbow and shoulder wobble) still cancels.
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

namespace ms {

enum class BlendSpace { Character, Local };
const char* blendSpaceName(BlendSpace b);  // "character", "local"
Expected<BlendSpace> blendSpaceFromName(const std::string& name);

// `first` and `last` are the new poses of frames 0 and n-1 (#joints each).
// Frames 0 and n-1 of the result are `first` and `last`.
Clip blendToEndPoses(const Clip& source, const KeyPose& first, const KeyPose& last,
                     BlendSpace space = BlendSpace::Character);

}  // namespace ms
