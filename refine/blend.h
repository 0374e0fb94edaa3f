// Blending the end-frame changes through a segment (paper 001, section 5:
// "we first blend the remaining 3D motion sequence in terms of the changes in
// the first and last frames"). A displacement map: each joint's local
// rotation change at the first frame, d0 = conj(R_src(0)) R_new(0), and at
// the last, d1, is applied to every frame as
//   R(f) = R_src(f) * slerp(1, d0, 1 - s) * slerp(1, d1, s),  s = smoothstep(f / (n - 1)),
// and the translations likewise, so the change is full at the ends and fades
// smoothly inside; the source's own detail is kept.
#pragma once

#include "motion/clip.h"
#include "motion/clip_ops.h"

namespace ms {

// `first` and `last` are the new poses of frames 0 and n-1 (#joints each).
Clip blendToEndPoses(const Clip& source, const KeyPose& first, const KeyPose& last);

}  // namespace ms
