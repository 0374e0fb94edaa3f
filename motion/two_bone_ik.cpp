#include "motion/two_bone_ik.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "motion/forward_kinematics.h"

namespace ms {

Quat rotationBetween(Vec3 a, Vec3 b) {
  a = normalized(a);
  b = normalized(b);
  const double d = std::clamp(dot(a, b), -1.0, 1.0);
  Vec3 axis = cross(a, b);
  if (length(axis) < 1e-12) {
    if (d > 0) return Quat{};
    // Opposite: any axis perpendicular to a.
    axis = std::abs(a.x) < 0.9 ? cross(a, Vec3{1, 0, 0}) : cross(a, Vec3{0, 1, 0});
  }
  return axisAngle(normalized(axis), std::acos(d));
}

namespace {
// World rotation of joint j's parent frame (identity for a root) and world
// positions/rotations of the chain, by FK along the joint's ancestors only.
void chainWorld(const Skeleton& s, const Vec3* T, const Quat* R, int j, Vec3& pos, Quat& rot) {
  int path[64];
  int n = 0;
  for (int k = j; k >= 0 && n < 64; k = s.joints[k].parent) path[n++] = k;
  pos = Vec3{};
  rot = Quat{};
  for (int i = n - 1; i >= 0; --i) {
    const int k = path[i];
    pos = pos + rotate(rot, T[k]);
    rot = rot * R[k];
  }
}
}  // namespace

double solveTwoBoneIk(const Skeleton& s, const TwoBoneChain& c, const Vec3* T, Quat* R, Vec3 target,
                      const Quat* endWorld) {
  if (!c.valid() || s.joints[c.middle].parent != c.upper || s.joints[c.end].parent != c.middle) return 0;
  Vec3 a, b, e;
  Quat wa, wb;
  chainWorld(s, T, R, c.upper, a, wa);
  b = a + rotate(wa, T[c.middle]);
  wb = wa * R[c.middle];
  e = b + rotate(wb, T[c.end]);
  const Quat parentW = wa * conjugate(R[c.upper]);
  const double l1 = length(b - a), l2 = length(e - b);
  if (l1 < 1e-9 || l2 < 1e-9) return length(e - target);
  // Middle joint: the interior angle that puts the end at the target's
  // distance (law of cosines), turned about the chain's own bend axis.
  const double reach = std::clamp(length(target - a), std::abs(l1 - l2) + 1e-6, l1 + l2 - 1e-6);
  const Vec3 u = normalized(a - b), v = normalized(e - b);
  const double current = std::acos(std::clamp(dot(u, v), -1.0, 1.0));
  const double wanted = std::acos(std::clamp((l1 * l1 + l2 * l2 - reach * reach) / (2 * l1 * l2), -1.0, 1.0));
  Vec3 axis = cross(u, v);
  if (length(axis) < 1e-6) {
    // Straight chain: bend about the upper joint's own x axis (knees and
    // elbows of the usual rigs), falling back to anything perpendicular.
    axis = cross(u, rotate(wa, Vec3{0, 0, 1}));
    if (length(axis) < 1e-6) axis = cross(u, Vec3{1, 0, 0});
  }
  const Quat bend = axisAngle(normalized(axis), wanted - current);
  const Quat wb1 = bend * wb;
  const Vec3 e1 = b + rotate(wb1, T[c.end]);
  // Upper joint: swing the whole chain so its end points at the target.
  const Quat swing = rotationBetween(e1 - a, target - a);
  const Quat wa2 = swing * wa, wb2 = swing * wb1;
  R[c.upper] = normalized(conjugate(parentW) * wa2);
  R[c.middle] = normalized(conjugate(wa2) * wb2);
  if (endWorld) R[c.end] = normalized(conjugate(wb2) * *endWorld);
  const Vec3 e2 = a + rotate(swing, e1 - a);
  return length(e2 - target);
}

}  // namespace ms
