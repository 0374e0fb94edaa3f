// Bullet marionette joint limits: the shoulders and hips are cone-twist joints (not free balls), and
// the cones hold while the torso is thrown about (the tracker high, so the floor never steps in).
#include <gtest/gtest.h>

#include <cmath>

#include "puppet/puppet_engine.h"
#include "puppet/puppet_skeleton.h"

namespace ms::puppet {
namespace {

// The angle (degrees) of a limb's upper segment from its cone axis, in the torso's frame.
double fromAxisDeg(const PuppetEngine& e, int a, int b, double axisForwardDeg) {
  const Pose& p = e.pose();
  Vec3 d = rotate(conjugate(p.world[e.model().j.hips]), e.positions()[b] - e.positions()[a]);
  const double r = axisForwardDeg * M_PI / 180;
  Vec3 axis{0, -std::cos(r), std::sin(r)};
  return std::acos(std::clamp(dot(normalized(d), axis), -1.0, 1.0)) * 180 / M_PI;
}

TEST(PuppetLimits, ShoulderAndHipConesHoldWhileTheTorsoIsThrownAbout) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model);
  EngineOptions o;
  o.mode = Mode::marionette;
  o.limbs = LimbModel::bullet;
  PuppetEngine e(*model, defaultMapping(), o);
  const auto& J = e.model().j;
  double hipMax = 0, shoulderMax = 0, pitchSeen = 0;
  PuppetInput in;
  for (int i = 0; i < 480; ++i) {  // 4 s at 120 Hz
    double t = i / 120.0;
    in.trackerPosCm = {20 * std::sin(t * 5), 165 + 10 * std::sin(t * 7), 0};
    in.trackerEulerDeg = {75 * std::sin(t * 2 * M_PI * 1.2), 30 * std::sin(t * 3), 40 * std::sin(t * 4)};
    e.update(in, 1.0 / 120);
    ASSERT_EQ(e.stats().feetOnFloor, 0) << "the floor must stay out of it";
    pitchSeen = std::max(pitchSeen, std::abs(in.trackerEulerDeg.x));
    for (int k = 0; k < 2; ++k) {
      hipMax = std::max(hipMax, fromAxisDeg(e, J.hip[k], J.knee[k], 35));
      shoulderMax = std::max(shoulderMax, fromAxisDeg(e, J.shoulder[k], J.elbow[k], 80));
    }
  }
  EXPECT_GT(pitchSeen, 70);
  // The cones (marionette_bullet.cpp): hips 80 / 40 degrees about an axis 35 degrees forward of down,
  // shoulders 110 / 85 about one 80 degrees forward; a few degrees of give under load.
  EXPECT_LT(hipMax, 80 + 8) << "a hip left its cone";
  EXPECT_LT(shoulderMax, 110 + 8) << "a shoulder left its cone";
  // And the legs did swing (the limits are not a weld).
  EXPECT_GT(hipMax, 40);
  std::printf("largest swing from the cone axis: hips %.1f deg, shoulders %.1f deg\n", hipMax, shoulderMax);
}

}  // namespace
}  // namespace ms::puppet
