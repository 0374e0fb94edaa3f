// Motions joined one after another (paper 000, section 2.3,
// MotionConcatenationBox: "a linear combination of last n frames of the
// first motion and first n frames of the second motion"), each part turned
// about Y and moved on the ground so it starts where, and facing the way,
// the motion so far ends.
//
// Beyond the paper's cross-fade of poses:
//   - the motion root's horizontal path through a fade is the integral of
//     the cross-faded velocities (not the cross-fade of two positions that
//     drift apart), so no step in it is longer than the parts' own;
//   - a foot planted through a fade is held at its place (two-bone leg IK)
//     for the whole contact run, and eased back onto the new part's foot
//     over `footEaseFrames` after it lifts (the clean-up of Kovar, Schreiner
//     & Gleicher, "Footskate cleanup for motion capture editing", SCA 2002).
#pragma once

#include <span>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/foot_plant.h"
#include "motion/joint_roles.h"

namespace ms {

struct ConcatOptions {
  int blendFrames = 10;  // frames of each cross-fade, >= 0, at most each part's frame count
  bool holdFeet = true;  // needs roles with legs
  int footEaseFrames = 8;
  PlantOptions plant;
};

struct ConcatResult {
  Clip clip;               // the parts' frames summed, less blendFrames per seam
  std::vector<int> seams;  // per seam, the first frame of its cross-fade (where the next part begins)
};

// Parts of one skeleton (an Error names the first that differs); parts at
// other frame rates are resampled to the first part's. roles may be null
// (no turning, no held feet).
Expected<ConcatResult> concatenateParts(std::span<const Clip> parts, const ConcatOptions& options,
                                        const JointRoles* roles);

}  // namespace ms
