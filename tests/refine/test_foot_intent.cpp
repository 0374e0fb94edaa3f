// The foot intent policy's stillness rule (refine/refine.h, "Foot policy";
// refine/detail/foot_intent.h): a drawn foot line keeps its source plant
// over a contact run only where it is still up to its own pen noise.
#include <gtest/gtest.h>

#include "../test_util.h"
#include "motion/clip_ops.h"
#include "refine/detail/foot_intent.h"
#include "refine/detail/line_noise.h"
#include "refine/metrics.h"
#include "testsupport/pen_wobble.h"
#include "refine/refine.h"
#include "testsupport/refine_sketch.h"
#include "refine/trajectory.h"
#include "refine_case.h"

using namespace ms;

namespace {

// Kick (the source's right foot planted in four runs), right ankle and wrist
// lines drawn from the source with `perturbed` joints turned 12 degrees.
test::RefineCase kickCase(const std::vector<SketchJoint>& perturbed) {
  test::RefineCase k =
      test::makeRefineCase("dataset-1_kick_normal_001", "dataset-1_kick_normal_001", {SketchJoint::r_ankle}, 80);
  Clip drawn = perturbJoints(k.source, k.roles, perturbed, 12.0);
  k.sketch = sketchFromClip(drawn, k.roles, k.camera, {SketchJoint::r_ankle, SketchJoint::r_wrist});
  return k;
}

double lineErrorPx(const RefineResult& r, const test::RefineCase& c, SketchJoint joint) {
  SketchDocument one = c.sketch;
  one.trajectories.clear();
  for (const Trajectory& t : c.sketch.trajectories)
    if (t.joint == joint) one.trajectories.push_back(t);
  return trajectoryErrorPx(r.clip, c.source, c.roles, one, r.camera);
}

// The policy's decision on `c` (as measureRefinement makes it).
refine_detail::FootIntent intentOf(const test::RefineCase& c, const RefineOptions& o) {
  std::vector<refine_detail::TrajectoryTarget> targets;
  for (const Trajectory& t : c.sketch.trajectories)
    targets.push_back(
        {c.roles[t.joint], orientedSketchLine(t, c.sketch, projectedPath(c.source, c.roles[t.joint], c.camera)), {}});
  auto matched = refine_detail::matchTargets(c.source, c.roles, targets, c.camera, RefineOptions{}.lineTiming);
  return refine_detail::resolveFootIntent(detectFootContacts(c.source, c.roles), c.source, c.roles, targets, matched,
                                          c.camera, o);
}

}  // namespace

TEST(FootIntent, PenNoiseIsNearZeroOnAProjectedLineAndGrowsWithAHandsWobble) {
  MS_REQUIRE_SHARED_DATA();
  test::RefineCase k = kickCase({SketchJoint::r_wrist});
  const double clean = refine_detail::drawnLineNoisePx(strokePolyline(k.sketch.trajectories[0].points));
  EXPECT_LT(clean, 1.0);  // the kick's ankle path has sharp turns; the median ignores them
  double previous = clean;
  for (double px : {3.0, 8.0}) {
    SketchDocument wobbly = k.sketch;
    addPenWobble(wobbly, px, 1);
    const double noise = refine_detail::drawnLineNoisePx(strokePolyline(wobbly.trajectories[0].points));
    EXPECT_GT(noise, previous + 0.5) << px << " px wobble";
    EXPECT_LT(noise, px) << px << " px wobble";  // the part across the local course, not more
    previous = noise;
  }
  EXPECT_EQ(refine_detail::drawnLineNoisePx({{0, 0}, {1, 1}, {2, 0}}), 0.0);  // too few points to tell
}

TEST(FootIntent, ACleanFootLineThatDriftsDropsThePlantAndTheAnkleFollowsIt) {
  MS_REQUIRE_SHARED_DATA();
  // The drawn leg is the source's turned by a slow 12-degree sinusoid: over
  // two of the ankle's four contact runs the clean line drifts 1-2.5 cm
  // (8-19 px at 7.4 px/cm), well under the previous rule's 4 cm.
  test::RefineCase k = kickCase({SketchJoint::r_wrist, SketchJoint::r_ankle});
  RefineOptions noiseRule, constantRule;
  constantRule.drawnFootStillness = FootStillnessRule::ConstantCm;
  EXPECT_GE(intentOf(k, noiseRule).droppedRuns, 2);
  EXPECT_EQ(intentOf(k, constantRule).droppedRuns, 0);  // 4 cm: every run kept, the ankle held back
  auto r = refineSegment(k.source, k.roles, k.sketch, k.camera, noiseRule);
  auto o = refineSegment(k.source, k.roles, k.sketch, k.camera, constantRule);
  ASSERT_TRUE(r.ok() && o.ok());
  const double followed = lineErrorPx(*r, k, SketchJoint::r_ankle), heldBack = lineErrorPx(*o, k, SketchJoint::r_ankle);
  EXPECT_LT(followed, 6.5);
  EXPECT_LT(followed, 0.8 * heldBack) << "noise rule " << followed << " px, 4 cm rule " << heldBack << " px";
  // The plants it keeps still do not skate.
  EXPECT_LT(r->metrics.keptPlantSkateCm, r->metrics.sourceKeptPlantSkateCm + 0.1);
}

TEST(FootIntent, AStillFootLineWithAHandsWobbleKeepsEveryPlant) {
  MS_REQUIRE_SHARED_DATA();
  // The drawn legs are the source's (the feet stand where the source's
  // stand), the lines wobble like a hand: 6 px RMS (~0.8 cm at this figure's
  // 7.4 px/cm), 1-4 Hz. A constant 1 cm bound drops plants on two of these
  // five seeds (the wobble is enough to matter: the feet would follow it);
  // the noise rule keeps every one.
  RefineOptions noiseRule, oneCm;
  oneCm.drawnFootStillness = FootStillnessRule::ConstantCm;
  oneCm.drawnFootStationaryCm = 1.0;
  int oneCmDropped = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    test::RefineCase k = kickCase({SketchJoint::r_wrist});
    addPenWobble(k.sketch, 6.0, seed);
    const refine_detail::FootIntent intent = intentOf(k, noiseRule);
    EXPECT_EQ(intent.droppedRuns, 0) << "seed " << seed;
    EXPECT_GE(intent.keptRuns, 6) << "seed " << seed;
    oneCmDropped += intentOf(k, oneCm).droppedRuns > 0;
    if (seed == 1) {
      auto r = refineSegment(k.source, k.roles, k.sketch, k.camera, noiseRule);
      ASSERT_TRUE(r.ok());
      EXPECT_DOUBLE_EQ(r->metrics.sourceKeptPlantSkateCm, r->metrics.sourceFootSkateCm);  // nothing dropped
      EXPECT_LT(r->metrics.keptPlantSkateCm, r->metrics.sourceKeptPlantSkateCm + 0.05);
    }
  }
  EXPECT_GE(oneCmDropped, 2);
}
