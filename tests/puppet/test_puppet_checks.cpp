// The checks, judged by forward kinematics of the written BVH, in
// every mode (and limb model) where they apply.
#include <gtest/gtest.h>

#include <cmath>

#include "puppet/puppet_skeleton.h"
#include "puppet/session.h"
#include "puppet_replays.h"

namespace ms::puppet {
namespace {

using namespace testing;

struct Variant {
  Mode mode;
  LimbModel limbs;
  std::string name() const {
    return std::string(modeName(mode)) + (mode == Mode::puppet         ? ""
                                          : limbs == LimbModel::bullet ? "_bullet"
                                                                       : "_kinematic");
  }
};

Clip runText(const std::string& text, Variant v) {
  auto events = parseReplay(text, "generated.glove.jsonl");
  EXPECT_TRUE(events.ok());
  auto model = makeBodyModel(builtinBandaiSkeleton());
  EXPECT_TRUE(model.ok());
  ReplayRunOptions o;
  o.engine.mode = v.mode;
  o.engine.limbs = v.limbs;
  ReplayRunResult r = runReplay(*events, *model, defaultMapping(), o);
  EXPECT_GT(r.frames, 0);
  return roundTrip(r.clip);
}

class PuppetChecks : public ::testing::TestWithParam<Variant> {};

double lowestJoint(const Clip& c, int f) {
  double y = 1e9;
  for (const Vec3& p : framePositions(c, f)) y = std::min(y, p.y);
  return y;
}

TEST_P(PuppetChecks, LoweringTheTrackerPutsBothAnklesOnTheFloorKneesBent) {
  // 150 cm to 40 cm over 2 s, or at once, then held 1.5 s.
  for (double rampSeconds : {2.0, 0.0}) {
    Clip c = runText(
        makeReplay(2 + 1.5, 60,
                   [rampSeconds](double t) {
                     PuppetInput in;
                     in.trackerPosCm = {0, rampSeconds > 0 ? ramp(t, 0, 2, 150, 40) : (t < 2 ? 150.0 : 40.0), 0};
                     return in;
                   }),
        GetParam());
    // At 150 cm the feet hang in the air.
    EXPECT_GT(jointAt(c, 0, "Foot_L").y, 30);
    for (int f = 0; f < c.frameCount; ++f) ASSERT_GE(lowestJoint(c, f), -1e-3) << "frame " << f;
    int last = c.frameCount - 1;
    EXPECT_NEAR(jointAt(c, last, "Hips").y, 40, 0.5);
    for (const char* side : {"_L", "_R"}) {
      std::string s(side);
      Vec3 hip = jointAt(c, last, ("UpperLeg" + s).c_str()), knee = jointAt(c, last, ("LowerLeg" + s).c_str()),
           ankle = jointAt(c, last, ("Foot" + s).c_str());
      EXPECT_LE(ankle.y, 2.0) << s << " ramp " << rampSeconds;
      EXPECT_GE(ankle.y, 0.0) << s;
      EXPECT_LT(bendDeg(hip, knee, ankle), 150) << s << " ramp " << rampSeconds;
    }
  }
}

TEST_P(PuppetChecks, CurlingIndexRaisesLeftHandThirdFingerRightHand) {
  for (int finger : {2, 4}) {
    Clip c = runText(makeReplay(3, 60,
                                [finger](double t) {
                                  PuppetInput in;
                                  in.trackerPosCm = {0, 150, 0};
                                  in.fingersDeg[finger] = in.fingersDeg[finger + 1] = ramp(t, 0.5, 1.5, 0, 90);
                                  return in;
                                }),
                     GetParam());
    int last = c.frameCount - 1;
    const char* hand = finger == 2 ? "Hand_L" : "Hand_R";
    const char* other = finger == 2 ? "Hand_R" : "Hand_L";
    const char* shoulder = finger == 2 ? "UpperArm_L" : "UpperArm_R";
    const char* otherShoulder = finger == 2 ? "UpperArm_R" : "UpperArm_L";
    EXPECT_LT(jointAt(c, 0, hand).y, jointAt(c, 0, shoulder).y);
    EXPECT_GT(jointAt(c, last, hand).y, jointAt(c, last, shoulder).y) << hand;
    EXPECT_LT(jointAt(c, last, other).y, jointAt(c, last, otherShoulder).y - 20) << other << " stays down";
  }
}

TEST_P(PuppetChecks, TrackerPitchPitchesTheTorso) {
  for (double pitch : {40.0, -30.0}) {
    Clip c = runText(makeReplay(2.5, 60,
                                [pitch](double t) {
                                  PuppetInput in;
                                  in.trackerPosCm = {0, 130, 0};
                                  in.trackerEulerDeg = {ramp(t, 0, 1, 0, pitch), 0, 0};
                                  return in;
                                }),
                     GetParam());
    int last = c.frameCount - 1;
    Vec3 up = normalized(jointAt(c, last, "Neck") - jointAt(c, last, "Hips"));
    Vec3 up0 = normalized(jointAt(c, 0, "Neck") - jointAt(c, 0, "Hips"));
    double tilt = std::acos(up.y) * 180 / M_PI;
    EXPECT_LT(std::acos(up0.y) * 180 / M_PI, 3);
    EXPECT_GT(tilt, std::abs(pitch) - 10);
    EXPECT_LT(tilt, std::abs(pitch) + 10);
    EXPECT_GT(up.z * pitch, 0) << "positive pitch leans forward (+Z at heading 0)";
  }
}

TEST(PuppetWalk, AForwardOffsetHeldThreeSecondsAdvancesAlongTheHeading) {
  for (double heading : {0.0, 90.0}) {
    // Turn to the heading first (eq. 3.4 accumulates the yaw), then 10 cm forward for 3 s.
    double turnFrames = heading / 10.0;  // 10 degrees a frame at 30 fps
    double turnSeconds = turnFrames / 30.0;
    Clip c = runText(makeReplay(turnSeconds + 3.2, 60,
                                [&](double t) {
                                  PuppetInput in;
                                  bool turning = t < turnSeconds;
                                  in.trackerPosCm = {0, 92, turning ? 0.0 : 10.0};
                                  in.trackerEulerDeg = {0, turning ? 10.0 : 0.0, 0};
                                  return in;
                                }),
                     Variant{Mode::walk, LimbModel::kinematic});
    int start = int(std::ceil(turnSeconds * 30)) + 1, last = c.frameCount - 1;
    double h = heading * M_PI / 180;
    Vec3 fwd{std::sin(h), 0, std::cos(h)};
    double advance = dot(jointAt(c, last, "Hips") - jointAt(c, start, "Hips"), fwd);
    EXPECT_GT(advance, 50) << "heading " << heading;
    for (int f = 0; f < c.frameCount; ++f) ASSERT_GE(lowestJoint(c, f), -1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, PuppetChecks,
                         ::testing::Values(Variant{Mode::puppet, LimbModel::kinematic},
                                           Variant{Mode::marionette, LimbModel::kinematic},
                                           Variant{Mode::marionette, LimbModel::bullet},
                                           Variant{Mode::walk, LimbModel::kinematic}),
                         [](const auto& info) { return info.param.name(); });

}  // namespace
}  // namespace ms::puppet
