#include <gtest/gtest.h>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/forward_kinematics.h"
#include "motion/mirror.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
// A small hierarchy: Hips -> Spine, Hips -> UpperLeg_L/R -> Foot_L/R, and a
// one-sided Tail_L (no partner: it mirrors onto itself).
std::shared_ptr<Skeleton> smallSkeleton() {
  auto s = std::make_shared<Skeleton>();
  auto add = [&](const char* name, int parent, Vec3 offset) {
    Joint j;
    j.name = name, j.parent = parent, j.offset = offset;
    s->joints.push_back(j);
  };
  add("Hips", -1, {0, 90, 0});
  add("Spine", 0, {0, 10, 0});
  add("UpperLeg_L", 0, {10, -5, 0});
  add("Foot_L", 2, {0, -80, 0});
  add("UpperLeg_R", 0, {-10, -5, 0});
  add("Foot_R", 4, {0, -80, 0});
  add("Tail_L", 0, {0, 0, -10});
  return s;
}
}  // namespace

TEST(Mirror, PartnersPairLeftAndRightByName) {
  auto s = smallSkeleton();
  const std::vector<int> p = mirrorPartners(*s);
  EXPECT_EQ(p, (std::vector<int>{0, 1, 4, 5, 2, 3, 6}));
}

TEST(Mirror, EveryJointLandsOnItsPartnersReflection) {
  auto s = smallSkeleton();
  Clip c = restClip(s, 2, 1.0 / 30);
  c.name = "test";
  c.translation(1, 0) = {12, 85, -7};
  c.rotation(1, 0) = axisAngle(normalized(Vec3{0.3, 1, 0.2}), 0.7);
  c.rotation(1, 2) = axisAngle(normalized(Vec3{1, 0.1, 0.4}), -0.9);
  c.rotation(1, 4) = axisAngle(normalized(Vec3{0.2, 0.5, 1}), 0.4);
  c.rotation(1, 6) = axisAngle(normalized(Vec3{0, 0, 1}), 0.3);
  const Clip m = mirrorClip(c);
  EXPECT_EQ(m.name, std::string("test") + kMirroredSuffix);
  const std::vector<int> p = mirrorPartners(*s);
  for (int f = 0; f < 2; ++f) {
    const std::vector<Vec3> a = framePositions(c, f), b = framePositions(m, f);
    for (int j = 0; j < s->jointCount(); ++j) {
      const Vec3 want{-a[p[j]].x, a[p[j]].y, a[p[j]].z};
      EXPECT_NEAR(length(b[j] - want), 0.0, 1e-9) << "frame " << f << " joint " << s->joints[j].name;
    }
  }
  const Clip back = mirrorClip(m);
  EXPECT_EQ(back.name, "test");
  for (size_t i = 0; i < c.rotations.size(); ++i) {
    EXPECT_DOUBLE_EQ(back.rotations[i].w, c.rotations[i].w);
    EXPECT_DOUBLE_EQ(back.rotations[i].y, c.rotations[i].y);
    EXPECT_DOUBLE_EQ(back.translations[i].x, c.translations[i].x);
  }
}

TEST(Mirror, ARightHandedWaveBecomesALeftHandedOne) {
  auto c = loadBvhClip(fixture::fixturePath("wave"));
  ASSERT_TRUE(c.ok()) << c.error().str();
  const Skeleton& s = *c->skeleton;
  const std::vector<int> p = mirrorPartners(s);
  const int handL = s.find("Hand_L"), handR = s.find("Hand_R");
  ASSERT_GE(handL, 0);
  EXPECT_EQ(p[handL], handR);
  EXPECT_EQ(p[s.find("Hips")], s.find("Hips"));
  const Clip m = mirrorClip(*c);
  double highest[2] = {-1e9, -1e9}, mirrored[2] = {-1e9, -1e9};
  for (int f = 0; f < c->frameCount; ++f) {
    const std::vector<Vec3> a = framePositions(*c, f), b = framePositions(m, f);
    for (int j = 0; j < s.jointCount(); ++j) {
      const Vec3 want{-a[p[j]].x, a[p[j]].y, a[p[j]].z};
      ASSERT_NEAR(length(b[j] - want), 0.0, 1e-6) << "frame " << f << " joint " << s.joints[j].name;
    }
    highest[0] = std::max(highest[0], a[handL].y), highest[1] = std::max(highest[1], a[handR].y);
    mirrored[0] = std::max(mirrored[0], b[handL].y), mirrored[1] = std::max(mirrored[1], b[handR].y);
  }
  // The hand that waved high waves high on the other side.
  EXPECT_NEAR(mirrored[0], highest[1], 1e-6);
  EXPECT_NEAR(mirrored[1], highest[0], 1e-6);
}
