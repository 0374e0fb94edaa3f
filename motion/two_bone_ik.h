// Analytic two-bone IK (hip-knee-ankle, shoulder-elbow-wrist): the chain's
// end reaches a target, the middle joint bending in the plane it bends in
// already. Works on one pose's local rotations; positions in file units.
#pragma once

#include "motion/skeleton.h"

namespace ms {

struct TwoBoneChain {
  int upper = -1, middle = -1, end = -1;  // joints, each the parent of the next
  bool valid() const { return upper >= 0 && middle >= 0 && end >= 0; }
};

// Turns `localR[upper]` and `localR[middle]` (the pose's #joints local
// rotations; `localT` its translations) so the end joint's world position is
// `target` (or as near as the two bones reach). With `endWorldRotation`, the
// end joint's local rotation is then set so its world rotation is that.
// Returns the distance left between end and target.
double solveTwoBoneIk(const Skeleton& s, const TwoBoneChain& chain, const Vec3* localT, Quat* localR, Vec3 target,
                      const Quat* endWorldRotation = nullptr);

// Rotation taking unit direction a onto unit direction b along the shorter arc.
Quat rotationBetween(Vec3 a, Vec3 b);

}  // namespace ms
