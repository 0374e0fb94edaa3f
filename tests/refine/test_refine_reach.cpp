// What lets the default solve reach the drawn lines: lines oriented by the
// end figures, and the torso freed for arm lines (refine/refine.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "refine/detail/trajectory_solve.h"
#include "refine/refine.h"
#include "refine/synthetic_sketch.h"
#include "refine_case.h"

using namespace ms;

namespace {

// bench_refine's punch case: punch_normal_001 refined to punch_normal_002's
// wrists, whose lines return near where they start.
test::RefineCase makePunch() {
  return test::makeRefineCase("dataset-1_punch_normal_001", "dataset-1_punch_normal_002",
                              {SketchJoint::r_wrist, SketchJoint::l_wrist}, 30, 10);
}

}  // namespace

TEST(RefineReach, ArmLinesFreeSpineChestAndClavicleButNotTheRoot) {
  MS_REQUIRE_SHARED_DATA();
  auto a = loadBvhClip(ms::test::sharedDataDir() + "/dataset-1_punch_normal_001.bvh");
  ASSERT_TRUE(a.ok());
  const Skeleton& s = *a->skeleton;
  JointRoles roles = *mapJointRoles(s);
  std::vector<refine_detail::TrajectoryTarget> wrist{{roles[SketchJoint::r_wrist], {{0, 0}, {1, 1}}}};
  auto with = refine_detail::midFrameActiveJoints(s, roles, wrist, {}, true);
  auto without = refine_detail::midFrameActiveJoints(s, roles, wrist, {}, false);
  int clavicle = s.joints[roles[SketchJoint::r_shoulder]].parent;
  for (int j : {roles[SketchJoint::spine], s.joints[roles[SketchJoint::spine]].parent, clavicle}) {
    EXPECT_EQ(with[j], refine_detail::kTorsoJoint) << s.joints[j].name;
    EXPECT_EQ(without[j], 0) << s.joints[j].name;
  }
  for (int j : {roles[SketchJoint::r_shoulder], roles[SketchJoint::r_elbow]}) {
    EXPECT_EQ(with[j], 1);
    EXPECT_EQ(without[j], 1);
  }
  EXPECT_EQ(with[roles[SketchJoint::root]], 0);
  EXPECT_EQ(with[roles[SketchJoint::l_shoulder]], 0);
  // A leg line alone frees no torso joint.
  std::vector<refine_detail::TrajectoryTarget> ankle{{roles[SketchJoint::l_ankle], {{0, 0}, {1, 1}}}};
  auto leg = refine_detail::midFrameActiveJoints(s, roles, ankle, {}, true);
  EXPECT_EQ(leg[roles[SketchJoint::spine]], 0);
  EXPECT_EQ(leg[roles[SketchJoint::l_hip]], 1);
}

TEST(RefineReach, APunchLineThatReturnsNearItsStartIsFollowedForwards) {
  MS_REQUIRE_SHARED_DATA();
  test::RefineCase p = makePunch();
  RefineMetrics before = measureRefinement(p.source, p.source, p.roles, p.sketch, p.camera);
  ASSERT_GT(before.trajectoryErrorPx, 100);
  auto r = refineSegment(p.source, p.roles, p.sketch, p.camera);
  ASSERT_TRUE(r.ok()) << r.error().str();
  // Matched backwards (by nearness to the source path's start) it stopped at 26 px.
  EXPECT_LT(r->metrics.trajectoryErrorPx, 6.0);
  EXPECT_LT(r->metrics.jitter, 1.5 * r->metrics.sourceJitter);
  EXPECT_LT(std::max(r->metrics.initialErrorPx, r->metrics.closingErrorPx), 3.0);
}

TEST(RefineReach, FreeingTheTorsoBringsTheWristsCloserToTheirLines) {
  MS_REQUIRE_SHARED_DATA();
  test::RefineCase p = makePunch();
  RefineOptions torsoFree, armsOnly;
  torsoFree.splineLineRounds = armsOnly.splineLineRounds = 0;  // the weights as set, on both sides
  armsOnly.freeTorsoForArmLines = false;
  auto torso = refineSegment(p.source, p.roles, p.sketch, p.camera, torsoFree);
  auto arms = refineSegment(p.source, p.roles, p.sketch, p.camera, armsOnly);
  ASSERT_TRUE(torso.ok() && arms.ok());
  EXPECT_LT(torso->metrics.trajectoryErrorPx, 0.7 * arms->metrics.trajectoryErrorPx)
      << "torso " << torso->metrics.trajectoryErrorPx << " arms only " << arms->metrics.trajectoryErrorPx;
  EXPECT_LT(torso->metrics.maxBoneLengthChange, 1e-6);
}

TEST(RefineReach, ALineLeftOffTheDrawingGetsMoreWeightUntilItIsWithinTolerance) {
  MS_REQUIRE_SHARED_DATA();
  // A dash drawn from another dash's wrists: the body must travel farther
  // than the source's, and the weights as set leave the lines 5.7 px off
  // (3.6 px once raised; measured on main when this was added).
  auto c = test::makeRefineCase("dataset-1_dash_tired_001", "dataset-1_dash_sad_001",
                                {SketchJoint::l_wrist, SketchJoint::r_wrist}, 100, 5);
  RefineOptions fixed;
  fixed.splineLineRounds = 0;
  auto asSet = refineSegment(c.source, c.roles, c.sketch, c.camera, fixed);
  auto raised = refineSegment(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(asSet.ok() && raised.ok());
  std::printf("weights as set %.2f px (jitter %.3f), raised %.2f px (jitter %.3f), source jitter %.3f\n",
              asSet->metrics.trajectoryErrorPx, asSet->metrics.jitter, raised->metrics.trajectoryErrorPx,
              raised->metrics.jitter, raised->metrics.sourceJitter);
  EXPECT_GT(asSet->metrics.trajectoryErrorPx, RefineOptions{}.splineLineTolerancePx);
  EXPECT_LT(raised->metrics.trajectoryErrorPx, RefineOptions{}.splineLineTolerancePx);
  EXPECT_LT(raised->metrics.jitter, 1.5 * raised->metrics.sourceJitter);
  EXPECT_LT(std::max(raised->metrics.initialErrorPx, raised->metrics.closingErrorPx), 3.0);
  EXPECT_LT(raised->metrics.maxBoneLengthChange, 1e-6);
}
