// Feature joints in the body-local frame, centre of mass, division points.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "retrieval/histogram_features.h"
#include "retrieval/histogram_quantise.h"
#include "../test_util.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
Clip loadWalk() {
  auto c = loadBvhClip(fixture::fixturePath("walk"));  // our own walk (testsupport/fixture_clips.h)
  EXPECT_TRUE(c.ok()) << (c ? "" : c.error().str());
  return *c;
}
}  // namespace

TEST(HistogramFeatures, CentreOfMassOfTheStandingPoseIsNearThePelvis) {
  Clip walk = loadWalk();
  auto roles = mapJointRoles(*walk.skeleton);
  ASSERT_TRUE(roles.ok());
  std::array<Vec3, kSketchJointCount> posed{};
  auto world = framePositions(walk, 40);
  for (int k = 0; k < kSketchJointCount; ++k) posed[k] = world[roles->joint[k]];
  auto p = standingPose(posed, true);
  Vec3 c = centreOfMass(p, true);
  using J = SketchJoint;
  // Upright: head above neck above root, ankles below knees below hips.
  EXPECT_GT(p[int(J::head)].y, p[int(J::neck)].y);
  EXPECT_LT(p[int(J::l_ankle)].y, p[int(J::l_knee)].y);
  EXPECT_GT(p[int(J::l_hip)].x, 0);  // x = the character's left
  EXPECT_LT(p[int(J::r_hip)].x, 0);
  EXPECT_GT(p[int(J::l_shoulder)].x, 10);  // shoulders well apart (cm)
  EXPECT_LT(p[int(J::r_shoulder)].x, -10);
  // Human centre of mass: near the hip joints' height, well below the chest, on the mid-line.
  EXPECT_GT(c.y, p[int(J::l_hip)].y - 5);
  EXPECT_LT(c.y, p[int(J::spine)].y);
  EXPECT_NEAR(c.x, 0, 2.0);
  DivisionPoints d = divisionPointsOf(p, true);
  EXPECT_LT(d.xRight, -5);
  EXPECT_GT(d.xLeft, 5);
  EXPECT_NEAR(d.xLeft, -d.xRight, 3.0);  // the skeleton is nearly symmetric
  EXPECT_GT(d.yUpper, 10);
  EXPECT_LT(d.yLower, 0);
  // Any frame of the same skeleton gives nearly the same standing pose.
  auto world0 = framePositions(walk, 0);
  for (int k = 0; k < kSketchJointCount; ++k) posed[k] = world0[roles->joint[k]];
  DivisionPoints d0 = divisionPointsOf(standingPose(posed, true), true);
  EXPECT_NEAR(d0.xLeft, d.xLeft, 1.5);
  EXPECT_NEAR(d0.yUpper, d.yUpper, 1.5);
  EXPECT_LT(d.yLower, -40);  // knee-ankle midpoint is far below the centre of mass (cm)
}

TEST(HistogramFeatures, BodyLocalFrameIgnoresFacingAndPlacement) {
  Clip walk = loadWalk();
  auto a = bodyLocalMotion(walk);
  ASSERT_TRUE(a.ok());
  Clip turned = walk;
  transformClip(turned, 2.1, Vec3{300, 0, -120});
  auto b = bodyLocalMotion(turned);
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a->frameCount, b->frameCount);
  double worst = 0;
  for (size_t i = 0; i < a->joints.size(); ++i) worst = std::max(worst, double(std::fabs(a->joints[i] - b->joints[i])));
  EXPECT_LT(worst, 1e-2);  // cm
  for (size_t i = 0; i < a->comVelocity.size(); ++i) EXPECT_NEAR(a->comVelocity[i], b->comVelocity[i], 1e-2);
  EXPECT_EQ(symbolSequence(*a, 32), symbolSequence(*b, 32));
  EXPECT_EQ(symbolSequence(*a, 8), symbolSequence(*b, 8));
}

TEST(HistogramFeatures, WalkMovesForwardWithAnklesBelowAndWristsBeside) {
  auto m = bodyLocalMotion(loadWalk());
  ASSERT_TRUE(m.ok());
  double forward = 0, lwx = 0, rwx = 0, ankleY = 0;
  for (int f = 0; f < m->frameCount; ++f) {
    forward += m->comVelocity[f * 3 + 2];
    lwx += m->joint(f, int(FeatureJoint::l_wrist))[0];
    rwx += m->joint(f, int(FeatureJoint::r_wrist))[0];
    ankleY += m->joint(f, int(FeatureJoint::l_ankle))[1];
  }
  forward /= m->frameCount, lwx /= m->frameCount, rwx /= m->frameCount, ankleY /= m->frameCount;
  EXPECT_GT(forward, 50);  // a walk: > 0.5 m/s along the body's own forward axis
  EXPECT_GT(lwx, 5);       // the left wrist on the character's left
  EXPECT_LT(rwx, -5);
  EXPECT_LT(ankleY, -60);  // ankles far below the centre of mass
}

TEST(HistogramFeatures, MirroringTwiceGivesTheMotionBack) {
  auto m = bodyLocalMotion(loadWalk());
  ASSERT_TRUE(m.ok());
  auto once = mirrored(*m), twice = mirrored(once);
  EXPECT_EQ(twice.joints, m->joints);
  EXPECT_FLOAT_EQ(once.joint(5, int(FeatureJoint::l_wrist))[0], -m->joint(5, int(FeatureJoint::r_wrist))[0]);
}

TEST(HistogramFeatures, UnmappableSkeletonIsAnErrorNotACrash) {
  auto s = std::make_shared<Skeleton>();
  s->joints.push_back({"Only", -1, {}, {Channel::Xposition, Channel::Yposition, Channel::Zposition}, false, {}});
  Clip c = restClip(s, 3, 1.0 / 30);
  c.name = "odd";
  auto m = bodyLocalMotion(c);
  EXPECT_FALSE(m.ok());
}
