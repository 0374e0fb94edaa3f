// Walking (paper 3.2.4, eq. 3.4): the centre follows the feet and the
// tracker's forward offset; the feet step to keep up, planted while they
// carry the weight.
#include <algorithm>
#include <cmath>

#include "puppet/puppet_engine.h"

namespace ms::puppet {

namespace {
constexpr double kDeg = M_PI / 180;
const Vec3 kUp{0, 1, 0};
Vec3 headingForward(double h) { return {std::sin(h), 0, std::cos(h)}; }
Vec3 headingLeft(double h) { return {std::cos(h), 0, -std::sin(h)}; }
double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }
}  // namespace

void PuppetEngine::walkMode(const PuppetInput& in, Vec3 eul, Vec3 posCm, double dt) {
  const auto& J = model_.j;
  Walk& w = walk_;
  double halfWidth = std::abs(model_.standing[J.hip[0]].x - model_.standing[J.hip[1]].x) * 0.5;
  if (!w.init) {
    w.heading = eul.y * kDeg;
    Vec3 g{posCm.x, 0, posCm.z};
    for (int k = 0; k < 2; ++k) {
      w.foot[k] = g + headingLeft(w.heading) * (k == 0 ? halfWidth : -halfWidth);
      w.footHeading[k] = w.heading;
    }
    w.init = true;
  }
  // theta^Y_{i+1} = theta^Y_i + theta^Y_MS, once per frame at the reference rate.
  if (std::abs(eul.y) > options_.yawDeadZoneDeg)
    w.heading = wrapAngle(w.heading + eul.y * kDeg * dt * options_.referenceFps);
  Vec3 fwd = headingForward(w.heading), left = headingLeft(w.heading);
  double lift = 0;
  Vec3 feet[2] = {w.foot[0], w.foot[1]};
  if (w.swing >= 0) {
    w.s = std::min(1.0, w.s + dt / options_.stepSeconds);
    double e = w.s * w.s * (3 - 2 * w.s);
    feet[w.swing] = lerp(w.from, w.to, e);
    lift = 6.0 * std::sin(M_PI * w.s);
    if (w.s >= 1) {
      w.foot[w.swing] = w.to;
      w.footHeading[w.swing] = w.toHeading;
      w.swing = -1;
      ++stats_.steps;
    }
  }
  // eq. 3.4: Z^C = (Z^RF + Z^LF)/2 + Z^MS cos(theta^Y), X^C likewise with sin, Y^C = Y^MS.
  Vec3 mid = (feet[0] + feet[1]) * 0.5;
  Vec3 centre = mid + fwd * posCm.z;
  centre.y = posCm.y;
  if (w.swing < 0) {
    Vec3 g{centre.x, 0, centre.z};
    double offset = dot(g - mid, fwd);
    double lateral[2], turn[2], behind[2];
    for (int k = 0; k < 2; ++k) {
      double side = k == 0 ? halfWidth : -halfWidth;
      lateral[k] = dot(w.foot[k] - g, left) - side;
      turn[k] = std::abs(wrapAngle(w.footHeading[k] - w.heading));
      behind[k] = dot(g - w.foot[k], fwd) * (offset >= 0 ? 1 : -1);
    }
    bool need = std::abs(offset) > 1.0;
    for (int k = 0; k < 2; ++k) need = need || std::abs(lateral[k]) > 3.0 || turn[k] > 10 * kDeg;
    if (need) {
      int k = behind[0] > behind[1] + 1e-6 ? 0 : behind[1] > behind[0] + 1e-6 ? 1 : (stats_.steps % 2);
      const Vec3& other = w.foot[1 - k];
      Vec3 to = g + fwd * dot(g - other, fwd) + left * (k == 0 ? halfWidth : -halfWidth);
      Vec3 d = to - w.foot[k];
      double maxStep = 0.9 * (model_.thigh + model_.shin);
      if (length(d) > maxStep) to = w.foot[k] + normalized(d) * maxStep;
      w.swing = k, w.s = 0, w.from = w.foot[k], w.to = to, w.toHeading = w.heading;
    }
  }
  // The body: heading from the accumulated yaw, pitch and roll as the tracker gives them.
  Quat r = eulerZXYApplied({eul.x, w.heading / kDeg, eul.z});
  torso(r, centre);
  posePositions(model_, pose_, pos_);
  hangingArms(in);
  for (int k = 0; k < 2; ++k) {
    Vec3 target = feet[k] + kUp * (options_.ankleHeightCm + (k == w.swing ? lift : 0));
    placeLimb(model_, pose_, pos_, J.hip[k], J.knee[k], J.ankle[k], target, fwd + kUp * 0.2);
    double h = k == w.swing ? w.footHeading[k] + (w.toHeading - w.footHeading[k]) * w.s : w.footHeading[k];
    pose_.world[J.ankle[k]] = pose_.world[J.knee[k]];
    aimBone(pose_, J.ankle[k], model_.boneVector[J.toe[k]], headingForward(h) + kUp * 0.03);
    pose_.world[J.toe[k]] = pose_.world[J.ankle[k]];
  }
}

}  // namespace ms::puppet
