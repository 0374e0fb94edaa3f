// INTERNAL to refine/: per-frame solve variables and writing them back.
// One frame holds 3 + 3 * #joints doubles: the body translation delta
// (world, cm) then a rotation vector delta (local, rad) per joint, of which
// only the active joints are given to Ceres.
#pragma once

#include <vector>

#include "motion/clip.h"

namespace ms::refine_detail {

struct FrameDeltas {
  std::vector<double> v;
  explicit FrameDeltas(int joints = 0) : v(3 + 3 * size_t(joints), 0.0) {}
  double* translation() { return v.data(); }
  double* rotation(int joint) { return v.data() + 3 + 3 * size_t(joint); }
};

// R_j <- R_j * exp(delta_j) for active joints; root translation moved by the
// world delta (expressed in the root's parent frame). With `counterChild`
// (a child of the root, detail/chain_fk.h's buildChain) and the root
// rotation active, that child's rotation is also turned back by the root's
// delta, R_c <- exp(-delta_root) R_c (* exp(delta_c) if active), so the
// subtree below it keeps its world orientation.
void applyFrameDeltas(Clip& clip, int frame, int rootJoint, const std::vector<char>& active, const FrameDeltas& d,
                      int counterChild = -1);

// Marks every joint strictly above `target` up to and including rootJoint
// (nothing when target is not below rootJoint).
void markAncestors(const Skeleton& s, int rootJoint, int target, std::vector<char>& active);

bool isDescendantOrSelf(const Skeleton& s, int joint, int ancestor);

}  // namespace ms::refine_detail
