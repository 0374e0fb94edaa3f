// The fixture clips of testsupport/fixture_clips.h look like captured motion
// where the tests rely on it: every canonical joint, a walk that travels with
// planted feet, feet on the floor, a right-handed wave, a bow that bends forward.
#include <gtest/gtest.h>

#include <algorithm>

#include "motion/bvh.h"
#include "motion/foot_plant.h"
#include "motion/forward_kinematics.h"
#include "motion/joint_roles.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

TEST(Fixtures, EveryFixtureReadsBackFromItsFileWithTheCanonicalJoints) {
  for (const auto& name : fixture::names()) {
    const Clip made = fixture::clip(name), c = fixture::loaded(name);
    EXPECT_EQ(c.name, name);
    EXPECT_EQ(c.frameCount, made.frameCount) << name;
    EXPECT_GT(c.frameCount, 30) << name;
    EXPECT_NEAR(c.fps(), 30, 1e-6) << name;
    EXPECT_EQ(c.skeleton->hash(), made.skeleton->hash()) << name;
    auto roles = mapJointRoles(*c.skeleton);
    ASSERT_TRUE(roles.ok()) << name << ": " << roles.error().str();
    for (int j = 0; j < kSketchJointCount; ++j) EXPECT_TRUE(roles->has(SketchJoint(j))) << sketchJointName(j);
    for (int f = 0; f < c.frameCount; f += 5) {
      const auto a = framePositions(c, f), b = framePositions(made, f);
      for (size_t j = 0; j < a.size(); ++j) EXPECT_LT(length(a[j] - b[j]), 1e-3) << name << " frame " << f;
    }
  }
}

TEST(Fixtures, AWalkTravelsForwardWithItsStanceFootPlantedOnTheFloor) {
  const Clip c = fixture::loaded("walk");
  const auto roles = *mapJointRoles(*c.skeleton);
  const int root = roles[SketchJoint::root], ank[2] = {roles[SketchJoint::l_ankle], roles[SketchJoint::r_ankle]};
  const auto first = framePositions(c, 0), last = framePositions(c, c.frameCount - 1);
  EXPECT_GT(last[root].z - first[root].z, 300) << "cm forward in 4 s";
  EXPECT_LT(std::abs(last[root].x - first[root].x), 30);
  int planted = 0;
  for (int f = 1; f < c.frameCount; ++f) {
    const auto p = framePositions(c, f - 1), q = framePositions(c, f);
    EXPECT_NEAR(std::min(q[ank[0]].y, q[ank[1]].y), 7, 0.01) << "a foot on the floor at frame " << f;
    EXPECT_GT(std::max(q[ank[0]].y, q[ank[1]].y), 7 - 0.01);
    planted += std::min(length(q[ank[0]] - p[ank[0]]), length(q[ank[1]] - p[ank[1]])) < 0.05;
  }
  EXPECT_GT(planted, c.frameCount * 3 / 4) << "frames where a foot stays put";
  // The project's own foot contact detection sees both feet planted, in turn.
  const auto rig = footRig(roles);
  ASSERT_TRUE(rig);
  const std::vector<std::uint8_t> plants = detectPlantedFeet(c, *rig);
  int both[2] = {0, 0};
  for (int f = 0; f < c.frameCount; ++f) both[0] += plants[2 * f], both[1] += plants[2 * f + 1];
  EXPECT_GT(both[0], c.frameCount / 4);
  EXPECT_GT(both[1], c.frameCount / 4);
}

TEST(Fixtures, TheWaveRaisesTheRightHandAboveTheHeadAndTheBowBendsForward) {
  const Clip w = fixture::loaded("wave");
  const auto roles = *mapJointRoles(*w.skeleton);
  const int head = roles[SketchJoint::head], rw = roles[SketchJoint::r_wrist], lw = roles[SketchJoint::l_wrist];
  double rightHigh = -1e9, leftHigh = -1e9;
  for (int f = 0; f < w.frameCount; ++f) {
    const auto p = framePositions(w, f);
    rightHigh = std::max(rightHigh, p[rw].y - p[head].y);
    leftHigh = std::max(leftHigh, p[lw].y - p[head].y);
  }
  EXPECT_GT(rightHigh, 5);
  EXPECT_LT(leftHigh, -40);
  const Clip b = fixture::loaded("bow");
  const auto start = framePositions(b, 0), mid = framePositions(b, b.frameCount / 2);
  EXPECT_GT(mid[head].z - start[head].z, 30) << "the head goes forward";
  EXPECT_LT(mid[head].y, start[head].y - 10) << "and down";
  EXPECT_THROW(fixture::clip("nothing"), std::invalid_argument);
}
