// The camera grown to reach the drawn bones (refine/fit_camera.h,
// cameraReachingSketch), on real clips: a sketch drawn from clip B's
// projection, refined from clip A under a camera whose scale is a few
// percent small, as a foreshortened T-pose figure gives it.
#include <gtest/gtest.h>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "refine/fit_camera.h"
#include "refine/metrics.h"
#include "refine/refine.h"
#include "testsupport/refine_sketch.h"
#include "refine_case.h"

using namespace ms;

namespace {

using Case = test::RefineCase;  // camera: the one the sketch was drawn with

Case makeCase() {
  return test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001", {SketchJoint::r_wrist}, 40, 8,
                              60);
}

SketchCamera shrunk(const SketchCamera& cam, double factor) {
  SketchCamera s = cam;
  s.scale *= factor;
  return s;
}

}  // namespace

TEST(CameraReach, AReachableSketchLeavesTheCameraAlone) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase();
  // Drawn from the same skeleton through this very camera: every drawn bone is
  // at most its 3D length times the scale.
  SketchCamera same = cameraReachingSketch(c.source, c.roles, c.sketch, c.camera);
  EXPECT_NEAR(same.scale, c.camera.scale, 0.02 * c.camera.scale);
}

TEST(CameraReach, GrowsASmallScaleSoTheEndFiguresAreMet) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase();
  const SketchCamera small = shrunk(c.camera, 0.95);
  SketchCamera grown = cameraReachingSketch(c.source, c.roles, c.sketch, small);
  EXPECT_GT(grown.scale, 0.99 * c.camera.scale);
  EXPECT_LT(grown.scale, 1.10 * c.camera.scale);
  // The first frame's joint centroid stays where it was on the canvas.
  std::vector<Vec3> P = framePositions(c.source, 0);
  Vec3 centroid{};
  int n = 0;
  for (int k = 0; k < kSketchJointCount; ++k)
    if (c.roles.has(SketchJoint(k))) centroid = centroid + P[c.roles[SketchJoint(k)]], ++n;
  centroid = centroid * (1.0 / n);
  Vec2 before = small.project(centroid), after = grown.project(centroid);
  EXPECT_NEAR(before.x, after.x, 1e-6);
  EXPECT_NEAR(before.y, after.y, 1e-6);

  // Refined under the small camera as given, posture adjustment stops short
  // of figures it cannot reach; grown, it meets them.
  RefineOptions asGiven;
  asGiven.growCameraToReach = false;
  auto stuck = refineSegment(c.source, c.roles, c.sketch, small, asGiven);
  auto met = refineSegment(c.source, c.roles, c.sketch, small);
  ASSERT_TRUE(stuck.ok() && met.ok());
  EXPECT_GT(std::max(stuck->metrics.initialErrorPx, stuck->metrics.closingErrorPx), 3.0);
  EXPECT_LT(std::max(met->metrics.initialErrorPx, met->metrics.closingErrorPx), 1.0);
  EXPECT_DOUBLE_EQ(met->camera.scale, grown.scale);
  EXPECT_DOUBLE_EQ(stuck->camera.scale, small.scale);
  EXPECT_LT(met->metrics.maxBoneLengthChange, 1e-6);
}

TEST(CameraReach, GrowthIsCapped) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase();
  SketchCamera tiny = shrunk(c.camera, 0.25);
  EXPECT_NEAR(cameraReachingSketch(c.source, c.roles, c.sketch, tiny, 1.5).scale, 1.5 * tiny.scale, 1e-9);
}
