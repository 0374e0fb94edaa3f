#include "recon/pelvis_plane.h"

#include <algorithm>
#include <cmath>

namespace ms {

const char* pelvisPivotName(PelvisPivot p) { return p == PelvisPivot::root ? "root" : "spine"; }

namespace {
// Depth of a point at 2D offset `d` from the pivot, at 3D distance `len`;
// clamps to 0 (and reports) when the sketch is longer than the template.
double depthFrom(Vec2 d, double len, bool& clamped) {
  double s = len * len - dot(d, d);
  if (s < 0) {
    clamped = true;
    return 0;
  }
  return std::sqrt(s);
}
}  // namespace

Expected<PelvisRecovery> recoverPelvisNormals(Vec2 pivot, Vec2 leftHip, Vec2 rightHip, const PelvisTemplate& t) {
  if (!(t.dLeft > 0) || !(t.dRight > 0) || !(t.dLeftRight > 0))
    return Error{"", 0, "tpose", "pelvis distances of the T-pose must be positive"};
  PelvisRecovery out;
  Vec2 dl = leftHip - pivot, dr = rightHip - pivot;
  double zl = depthFrom(dl, t.dLeft, out.clamped);
  double zr = depthFrom(dr, t.dRight, out.clamped);
  // Relative sign: same or opposite signs, whichever keeps |l - r| closest to d_left&right.
  auto residual = [&](double sl, double sr) {
    Vec3 l{dl.x, dl.y, sl * zl}, r{dr.x, dr.y, sr * zr};
    return std::abs(length(l - r) - t.dLeftRight);
  };
  double same = residual(1, 1), opposite = residual(1, -1);
  double rel = opposite <= same ? -1.0 : 1.0;
  out.distanceResidual = std::min(same, opposite);
  for (int k = 0; k < 2; ++k) {
    double sl = k == 0 ? 1.0 : -1.0;
    Vec3 l{dl.x, dl.y, sl * zl}, r{dr.x, dr.y, sl * rel * zr};
    // Solution 0 puts the left hip nearer the viewer (larger z); with zl == 0 use the right hip.
    if (zl == 0) r.z = (k == 0 ? -1.0 : 1.0) * zr;
    Vec3 n = cross(r, l);
    if (length(n) < 1e-9 * std::max(1.0, t.dLeftRight * t.dLeftRight))
      return Error{"", 0, "pelvis", "root/spine, l_hip and r_hip lie on one line with no depth: no pelvis plane"};
    out.normals[k] = normalized(n);
    out.leftHipDepth[k] = l;
  }
  out.edgeOn = std::abs(out.normals[0].z) < 0.1;
  return out;
}

Vec3 pelvisNormal(Vec3 pivot, Vec3 leftHip, Vec3 rightHip) {
  return normalized(cross(rightHip - pivot, leftHip - pivot));
}

NormalAngles normalAngles(Vec3 n) {
  double rho = std::sqrt(n.x * n.x + n.z * n.z);
  return {std::atan2(-n.y, rho), std::atan2(-n.x, n.z)};
}

Quat rotationX(double a) { return {std::cos(a / 2), std::sin(a / 2), 0, 0}; }
Quat rotationY(double a) { return {std::cos(a / 2), 0, std::sin(a / 2), 0}; }

Quat toReferenceZ(NormalAngles a) { return rotationX(-a.alpha) * rotationY(a.beta); }

Quat alignmentRotation(Vec3 recovered, Vec3 database) {
  NormalAngles s = normalAngles(recovered), d = normalAngles(database);
  // R_y(-beta') R_x(alpha') R_x(-alpha) R_y(beta)
  return rotationY(-d.beta) * rotationX(d.alpha) * rotationX(-s.alpha) * rotationY(s.beta);
}

}  // namespace ms
