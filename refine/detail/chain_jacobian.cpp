#include "refine/detail/chain_jacobian.h"

#include <ceres/rotation.h>

#include <cmath>

namespace ms::refine_detail {

namespace {

// Right Jacobian of SO(3) at rotation vector phi, row-major 3 x 3.
void rightJacobian(const double* phi, double* J) {
  const double t2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2], t = std::sqrt(t2);
  double a, b;  // J = I - a [phi]_x + b [phi]_x^2
  if (t < 1e-4) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = (1 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const double K[9] = {0, -phi[2], phi[1], phi[2], 0, -phi[0], -phi[1], phi[0], 0};
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) {
      double k2 = 0;
      for (int m = 0; m < 3; ++m) k2 += K[3 * r + m] * K[3 * m + col];
      J[3 * r + col] = (r == col ? 1.0 : 0.0) - a * K[3 * r + col] + b * k2;
    }
}

}  // namespace

void chainTargetJacobian(const Chain& c, const double* const* p, double position[3], double* jacobian) {
  const int blocks = 1 + int(c.blockJoints.size()), cols = 3 * blocks;
  // Per rotation block: its pivot P_k and M_k = W_k J_r(delta_k) (3 x 3).
  double pivot[kMaxChainLinks + 1][3], M[kMaxChainLinks + 1][9];
  // A leverOnly block turns only the next link's offset: its lever ends
  // there, not at the target (chain_fk.h).
  double leverEnd[kMaxChainLinks + 1][3];
  bool lever[kMaxChainLinks + 1] = {};
  double carry[4];
  int pendingLever = -1;
  double W[4] = {c.anchorRot[0], c.anchorRot[1], c.anchorRot[2], c.anchorRot[3]};
  const double* dt = p[c.translationBlock];
  double P[3] = {c.anchorPos[0] + dt[0], c.anchorPos[1] + dt[1], c.anchorPos[2] + dt[2]};
  for (size_t i = 0; i < c.links.size(); ++i) {
    const ChainLink& l = c.links[i];
    double rt[3];
    ceres::UnitQuaternionRotatePoint(W, l.T, rt);
    for (int k = 0; k < 3; ++k) P[k] += rt[k];
    if (pendingLever >= 0) {
      for (int k = 0; k < 3; ++k) leverEnd[pendingLever][k] = P[k];
      for (int k = 0; k < 4; ++k) W[k] = carry[k];
      pendingLever = -1;
    }
    if (i + 1 == c.links.size()) break;
    double WR[4];
    ceres::QuaternionProduct(W, l.R, WR);
    if (l.block >= 0) {
      double e[4], WRe[4];
      ceres::AngleAxisToQuaternion(p[l.block], e);
      ceres::QuaternionProduct(WR, e, WRe);
      for (int k = 0; k < 4; ++k) W[k] = WRe[k];
      if (l.leverOnly) {
        for (int k = 0; k < 4; ++k) carry[k] = WR[k];
        pendingLever = l.block;
        lever[l.block] = true;
      }
      if (!jacobian) continue;
      double Rw[9], Jr[9];
      ceres::QuaternionToRotation(W, Rw);
      rightJacobian(p[l.block], Jr);
      for (int k = 0; k < 3; ++k) pivot[l.block][k] = P[k];
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) {
          double v = 0;
          for (int m = 0; m < 3; ++m) v += Rw[3 * r + m] * Jr[3 * m + col];
          M[l.block][3 * r + col] = v;
        }
    } else {
      for (int k = 0; k < 4; ++k) W[k] = WR[k];
    }
  }
  for (int k = 0; k < 3; ++k) position[k] = P[k];
  if (!jacobian) return;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < cols; ++col) jacobian[r * cols + col] = 0;
  for (int k = 0; k < 3; ++k) jacobian[k * cols + 3 * c.translationBlock + k] = 1;
  for (int b = 1; b < blocks; ++b) {
    const double* end = lever[b] ? leverEnd[b] : P;
    const double d[3] = {end[0] - pivot[b][0], end[1] - pivot[b][1], end[2] - pivot[b][2]};
    const double negCross[9] = {0, d[2], -d[1], -d[2], 0, d[0], d[1], -d[0], 0};  // -[d]_x
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) {
        double v = 0;
        for (int m = 0; m < 3; ++m) v += negCross[3 * r + m] * M[b][3 * m + col];
        jacobian[r * cols + 3 * b + col] = v;
      }
  }
}

}  // namespace ms::refine_detail
