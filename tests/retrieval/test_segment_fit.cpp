// The joint camera fit of a candidate segment (segment_fit.h) and its
// monotone time warp.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "recon/pelvis_plane.h"
#include "retrieval/segment_fit.h"
#include "sketch/document.h"

using namespace ms;

namespace {

// A stick figure of 16 posture joints (cm), roughly human, with the root at `root`.
std::array<Vec3, kPostureJoints> figure(Vec3 root, double armLift, double stride) {
  std::array<Vec3, kPostureJoints> j;
  auto at = [&](SketchJoint k, Vec3 v) { j[int(k)] = root + v; };
  at(SketchJoint::root, {0, 0, 0});
  at(SketchJoint::spine, {0, 25, 2});
  at(SketchJoint::neck, {0, 50, 0});
  at(SketchJoint::head, {0, 65, 3});
  at(SketchJoint::l_shoulder, {18, 48, 0});
  at(SketchJoint::l_elbow, {22, 20 + armLift, 5});
  at(SketchJoint::l_wrist, {24, -5 + 2 * armLift, 12});
  at(SketchJoint::r_shoulder, {-18, 48, 0});
  at(SketchJoint::r_elbow, {-24, 22, -4});
  at(SketchJoint::r_wrist, {-26, -4, -2});
  at(SketchJoint::l_hip, {10, -3, 0});
  at(SketchJoint::l_knee, {11, -45, stride});
  at(SketchJoint::l_ankle, {12, -85, stride * 1.5});
  at(SketchJoint::r_hip, {-10, -3, 0});
  at(SketchJoint::r_knee, {-11, -45, -stride});
  at(SketchJoint::r_ankle, {-12, -85, -stride * 1.5});
  return j;
}

SketchCamera trueCamera() {
  const double d = std::numbers::pi / 180;
  return {rotationX(12 * d) * rotationY(40 * d), 2.4, {700, 450}};
}

// Poses of a segment: the figure walks 60 cm along +X, the left wrist's path every frame.
SegmentPoses poses(double stride) {
  SegmentPoses p;
  p.figure[0] = figure({0, 90, 0}, 0, stride);
  p.figure[1] = figure({60, 90, 0}, 30, -stride);
  std::vector<Vec3> path;
  for (int f = 0; f <= 40; ++f) {
    const double t = f / 40.0;
    path.push_back(lerp(p.figure[0][int(SketchJoint::l_wrist)], p.figure[1][int(SketchJoint::l_wrist)], t) +
                   Vec3{0, 15 * std::sin(t * std::numbers::pi), 0});
  }
  p.paths.push_back(path);
  return p;
}

// The drawing of `p` under `cam`: figures exact, the line through unevenly spaced frames.
SegmentSketch draw(const SegmentPoses& p, const SketchCamera& cam) {
  SegmentSketch s;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < kPostureJoints; ++j) s.figure[k][j] = cam.project(p.figure[k][j]);
  std::vector<Vec2> line;
  for (int f : {0, 1, 2, 5, 9, 10, 11, 17, 23, 24, 30, 33, 38, 40}) line.push_back(cam.project(p.paths[0][f]));
  s.lines.push_back(line);
  return s;
}

}  // namespace

// The warp of a line through some of the path's points finds exactly those
// points (cost 0), keeps its ends on the path's ends and never goes back.
TEST(SegmentFit, MonotoneAssignmentFindsTheSampledFrames) {
  std::vector<Vec2> path;
  for (int i = 0; i < 30; ++i) path.push_back({double(i * i), 3.0 * i});
  const std::vector<int> picked = {0, 4, 5, 11, 20, 21, 29};
  std::vector<Vec2> drawn;
  for (int i : picked) drawn.push_back(path[i]);
  double cost = -1;
  EXPECT_EQ(monotoneAssignment(drawn, path, &cost), picked);
  EXPECT_NEAR(cost, 0, 1e-12);

  // A line drawn backwards cannot be warped onto the path at no cost.
  std::vector<Vec2> reversed(drawn.rbegin(), drawn.rend());
  auto a = monotoneAssignment(reversed, path, &cost);
  EXPECT_GT(cost, 1000);
  ASSERT_EQ(a.size(), reversed.size());
  EXPECT_EQ(a.front(), 0);
  EXPECT_EQ(a.back(), 29);
  for (size_t i = 1; i < a.size(); ++i) EXPECT_LE(a[i - 1], a[i]);
}

// From a camera off by 8 degrees of yaw, -5 of elevation, 7% of scale and
// 25 px, the fit recovers the true one from an exact drawing.
TEST(SegmentFit, RecoversTheCameraOfAnExactDrawing) {
  const SegmentPoses p = poses(20);
  const SketchCamera truth = trueCamera();
  const SegmentSketch s = draw(p, truth);
  const double d = std::numbers::pi / 180;
  SketchCamera start{rotationX(-5 * d) * truth.rotation * rotationY(8 * d), truth.scale * 1.07,
                     truth.offset + Vec2{25, -18}};
  SegmentFitOptions o;
  o.scaleSigma = 1;  // the prior's centre is off here; let the drawing decide
  o.iterations = 30;
  SegmentFit before = fitSegmentCamera(s, p, start, {.iterations = 0});
  SegmentFit fit = fitSegmentCamera(s, p, start, o);
  EXPECT_LT(fit.rootCost + fit.lineCost, 1e-3 * (before.rootCost + before.lineCost));
  EXPECT_NEAR(fit.camera.scale, truth.scale, 0.01);
  EXPECT_NEAR(fit.camera.offset.x, truth.offset.x, 0.5);
  EXPECT_NEAR(fit.camera.offset.y, truth.offset.y, 0.5);
  EXPECT_LT(angle(fit.camera.rotation * conjugate(truth.rotation)), 0.3 * d);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < kPostureJoints; ++j)
      EXPECT_LT(length(fit.camera.project(p.figure[k][j]) - s.figure[k][j]), 0.5);
}

// Under drawing noise the fitted cost of the drawn segment is below that of
// a segment that differs only in the closing figure's placement (it walked
// 30 cm less) and of one with the other leg forward at the end.
TEST(SegmentFit, PrefersTheDrawnSegmentUnderNoise) {
  const SegmentPoses right = poses(20);
  SegmentPoses shorter = right, otherLeg = right;
  for (Vec3& v : shorter.figure[1]) v = v - Vec3{30, 0, 0};
  for (size_t f = 0; f < shorter.paths[0].size(); ++f)
    shorter.paths[0][f] = shorter.paths[0][f] - Vec3{30.0 * f / 40, 0, 0};
  otherLeg.figure[1] = figure({60, 90, 0}, 30, 20);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 6);
  int wins = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SegmentSketch s = draw(right, trueCamera());
    for (auto& f : s.figure)
      for (Vec2& q : f) q = q + Vec2{n(rng), n(rng)};
    for (Vec2& q : s.lines[0]) q = q + Vec2{n(rng), n(rng)};
    const double d = std::numbers::pi / 180;
    SketchCamera start = trueCamera();
    start.rotation = start.rotation * rotationY(6 * d), start.offset = start.offset + Vec2{10, 10};
    const double c = fitSegmentCamera(s, right, start).cost;
    if (c < fitSegmentCamera(s, shorter, start).cost && c < fitSegmentCamera(s, otherLeg, start).cost) ++wins;
  }
  EXPECT_GE(wins, 19);
}
