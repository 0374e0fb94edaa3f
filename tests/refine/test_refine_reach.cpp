// What lets the default solve reach the drawn lines: lines oriented by the
// end figures, and the torso freed for arm lines (refine/refine.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "refine/detail/trajectory_solve.h"
#include "refine/metrics.h"
#include "refine/refine.h"
#include "testsupport/refine_sketch.h"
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
  std::vector<refine_detail::TrajectoryTarget> wrist{{roles[SketchJoint::r_wrist], {{0, 0}, {1, 1}}, {}}};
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
  std::vector<refine_detail::TrajectoryTarget> ankle{{roles[SketchJoint::l_ankle], {{0, 0}, {1, 1}}, {}}};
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
  // On the capture as it is (RefineOptions::sourceLowPassHz = 0): cleaned
  // up, this dash is followed within 4.6 px by the weights as set, and the
  // raise is not needed.
  RefineOptions fixed, raisedOptions;
  fixed.splineLineRounds = 0;
  fixed.sourceLowPassHz = raisedOptions.sourceLowPassHz = 0;
  auto asSet = refineSegment(c.source, c.roles, c.sketch, c.camera, fixed);
  auto raised = refineSegment(c.source, c.roles, c.sketch, c.camera, raisedOptions);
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

TEST(RefineReach, TorsoLinesFreeTheJointsThatMoveThem) {
  MS_REQUIRE_SHARED_DATA();
  auto a = loadBvhClip(ms::test::sharedDataDir() + "/dataset-1_punch_normal_001.bvh");
  ASSERT_TRUE(a.ok());
  const Skeleton& s = *a->skeleton;
  JointRoles roles = *mapJointRoles(s);
  const int root = roles[SketchJoint::root], chest = roles[SketchJoint::spine];
  auto activeFor = [&](SketchJoint j, bool torsoLines) {
    std::vector<refine_detail::TrajectoryTarget> line{{roles[j], {{0, 0}, {1, 1}}, {}}};
    return refine_detail::midFrameActiveJoints(s, roles, line, {}, true, torsoLines);
  };
  // Every joint strictly between the root and `j`.
  auto between = [&](int j) {
    std::vector<int> out;
    for (int k = s.joints[j].parent; k != root; k = s.joints[k].parent) out.push_back(k);
    return out;
  };
  for (SketchJoint j : {SketchJoint::spine, SketchJoint::neck, SketchJoint::l_shoulder, SketchJoint::r_shoulder}) {
    auto with = activeFor(j, true), without = activeFor(j, false);
    ASSERT_FALSE(between(roles[j]).empty()) << sketchJointName(j);
    for (int k : between(roles[j])) {
      EXPECT_EQ(with[k], refine_detail::kTorsoJoint) << sketchJointName(j) << " " << s.joints[k].name;
      EXPECT_EQ(without[k], 0) << sketchJointName(j) << " " << s.joints[k].name;
    }
    EXPECT_EQ(with[root], 0) << sketchJointName(j);
    EXPECT_EQ(with[roles[j]], 0) << sketchJointName(j);  // its own rotation does not move it
  }
  // The chest line leaves the chest's children alone.
  EXPECT_EQ(activeFor(SketchJoint::spine, true)[s.joints[roles[SketchJoint::l_shoulder]].parent], 0);
  // A hip moves with the pelvis: the root rotation, nothing else.
  for (SketchJoint hip : {SketchJoint::l_hip, SketchJoint::r_hip}) {
    auto with = activeFor(hip, true), without = activeFor(hip, false);
    EXPECT_EQ(with[root], refine_detail::kTorsoJoint);
    EXPECT_EQ(without[root], 0);
    EXPECT_EQ(std::count(with.begin(), with.end(), 0), s.jointCount() - 1);
  }
  // The root's own line moves the body translation only; limb lines are as before.
  auto rootLine = activeFor(SketchJoint::root, true);
  EXPECT_EQ(std::count(rootLine.begin(), rootLine.end(), 0), s.jointCount());
  EXPECT_EQ(activeFor(SketchJoint::r_wrist, true), activeFor(SketchJoint::r_wrist, false));
  EXPECT_EQ(activeFor(SketchJoint::l_knee, true), activeFor(SketchJoint::l_knee, false));
  (void)chest;
}

// Lines on the chest and root, the neck, a shoulder and a hip, which only
// the body translation moved before (every other line shares it).
TEST(RefineReach, LinesOnTheTorsoAreFollowed) {
  MS_REQUIRE_SHARED_DATA();
  struct Case {
    const char *a, *b;
    std::vector<SketchJoint> lines;
    double yaw;
  };
  const Case cases[] = {
      {"dataset-1_bow_happy_001", "dataset-1_bow_childish_001", {SketchJoint::spine, SketchJoint::root}, 60},
      {"dataset-1_walk_normal_001", "dataset-1_walk_tired_001", {SketchJoint::neck, SketchJoint::r_ankle}, 100},
      {"dataset-1_byebye_normal_001", "dataset-1_byebye_happy_001", {SketchJoint::r_shoulder, SketchJoint::l_hip}, 20},
      {"dataset-1_punch_normal_001", "dataset-1_punch_normal_002", {SketchJoint::neck, SketchJoint::r_hip}, 30},
  };
  for (const Case& k : cases) {
    auto c = test::makeRefineCase(k.a, k.b, k.lines, k.yaw);
    // Drawn from another performer's proportions, the default would read the
    // figures in them (refine/posture.h) and leave the lines as drawn by
    // design; this test is about the lines' freedoms, met where drawn.
    RefineOptions on, off;
    on.posture.reading = off.posture.reading = FigureReading::Positions;
    off.freeTorsoForTorsoLines = false;
    auto freed = refineSegment(c.source, c.roles, c.sketch, c.camera, on);
    auto fixed = refineSegment(c.source, c.roles, c.sketch, c.camera, off);
    ASSERT_TRUE(freed.ok() && fixed.ok());
    const RefineMetrics& m = freed->metrics;
    const double drawnJitter = jitter(c.drawnFrom);
    std::printf("%s from %s: lines %.2f px (translation only %.2f px), jitter %.3f (translation only %.3f, "
                "source %.3f, drawn from %.3f)\n",
                k.a, k.b, m.trajectoryErrorPx, fixed->metrics.trajectoryErrorPx, m.jitter, fixed->metrics.jitter,
                m.sourceJitter, drawnJitter);
    // Measured when this was added: 4.7 / 3.4 / 1.3 / 4.7 px against 27.4 / 4.6 / 6.5 / 16.5 px.
    EXPECT_LT(m.trajectoryErrorPx, 5.0) << k.a;
    EXPECT_LT(m.trajectoryErrorPx, 0.8 * fixed->metrics.trajectoryErrorPx) << k.a;
    // The end poses are posture adjustment's, untouched by the mid-frame solve.
    EXPECT_NEAR(m.initialErrorPx, fixed->metrics.initialErrorPx, 1e-9) << k.a;
    EXPECT_NEAR(m.closingErrorPx, fixed->metrics.closingErrorPx, 1e-9) << k.a;
    EXPECT_LT(m.maxBoneLengthChange, 1e-6) << k.a;
    // Following a torso line brings the drawn motion's own jitter into the
    // whole upper body: bounded by the larger of the two clips' (1.68x the
    // source's for the bow, whose drawn clip jitters 1.7x the source's).
    EXPECT_LT(m.jitter, 1.5 * std::max(m.sourceJitter, drawnJitter)) << k.a;
  }
}

// A hip line turns the pelvis; the upper body keeps its world orientation
// (the root's child towards the chest is counter-rotated), so the head and
// arms do not swing on the pelvis's lever.
TEST(RefineReach, AHipLineTurnsThePelvisUnderAnUprightUpperBody) {
  MS_REQUIRE_SHARED_DATA();
  auto c = test::makeRefineCase("dataset-1_byebye_normal_001", "dataset-1_byebye_happy_001", {SketchJoint::l_hip}, 20);
  SketchDocument noLines = c.sketch;
  noLines.trajectories.clear();
  auto hip = refineSegment(c.source, c.roles, c.sketch, c.camera);
  auto ends = refineSegment(c.source, c.roles, noLines, c.camera);
  ASSERT_TRUE(hip.ok() && ends.ok());
  const int root = c.roles[SketchJoint::root], chest = c.roles[SketchJoint::spine], head = c.roles[SketchJoint::head];
  auto angleDeg = [](Quat a, Quat b) {
    Quat d = normalized(conjugate(a) * b);
    return 2 * std::acos(std::min(1.0, std::abs(d.w))) * 180 / M_PI;
  };
  double pelvisTurn = 0, chestTurn = 0;
  for (int f = 0; f < c.source.frameCount; ++f) {
    auto a = frameRotations(hip->clip, f), b = frameRotations(ends->clip, f);
    pelvisTurn = std::max(pelvisTurn, angleDeg(a[root], b[root]));
    chestTurn = std::max(chestTurn, std::max(angleDeg(a[chest], b[chest]), angleDeg(a[head], b[head])));
  }
  const double unrefined = measureRefinement(c.source, ends->clip, c.roles, c.sketch, c.camera).trajectoryErrorPx;
  std::printf("pelvis turned up to %.2f deg, chest and head %.2g deg; the hip's line %.2f px (%.2f px unrefined)\n",
              pelvisTurn, chestTurn, hip->metrics.trajectoryErrorPx, unrefined);
  EXPECT_GT(pelvisTurn, 1.0);
  EXPECT_LT(chestTurn, 1e-6);
  EXPECT_LT(hip->metrics.trajectoryErrorPx, 0.5 * unrefined);
}
