// INTERNAL to refine/: the chain target's world position and its exact
// Jacobian with respect to the chain's parameter blocks, in closed form (no
// autodiff), for the spline solve (detail/spline_solve.cpp). Same kinematics
// as chainPositions (detail/chain_fk.h):
//
//   W_k = W_parent(k) * R_k * exp(delta_k),   P_child = P_k + W_k * T_child.
//
// Perturbing delta_k by e turns W_k into W_k exp(J_r(delta_k) e) (J_r: the
// right Jacobian of SO(3)), i.e. the subtree below link k rotates by the
// world vector w = W_k J_r(delta_k) e about P_k, so
//
//   dP_target / d delta_k = -[P_target - P_k]_x  W_k  J_r(delta_k),
//   dP_target / d delta_t = I,
//
// (for a leverOnly link, P_target is replaced by the next link's position:
// its delta turns only that offset), with
// J_r(phi) = I - (1 - cos t) / t^2 [phi]_x + (t - sin t) / t^3 [phi]_x^2,
// t = |phi| (its series below 1e-4 rad). tests/refine/test_spline_solver.cpp
// checks it against the Ceres autodiff of chainPositions.
#pragma once

#include "refine/detail/chain_fk.h"

namespace ms::refine_detail {

// p: the chain's parameter blocks (translation, then rotation deltas, 3 each).
// position: the target's world position (cm). jacobian: 3 rows x
// 3 * (1 + c.blockJoints.size()) columns, row-major (cm per cm, cm per rad),
// or null for the position only.
void chainTargetJacobian(const Chain& c, const double* const* p, double position[3], double* jacobian);

}  // namespace ms::refine_detail
