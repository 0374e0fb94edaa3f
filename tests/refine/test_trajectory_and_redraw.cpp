// Arc-length correspondence, overdrawing a line, blending end changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "motion/clip.h"
#include "refine/blend.h"
#include "refine/redraw.h"
#include "refine/trajectory.h"

using namespace ms;

namespace {
std::vector<InkPoint> line(std::vector<Vec2> pts) {
  std::vector<InkPoint> out;
  for (Vec2 p : pts) out.push_back({p.x, p.y, 0, 1});
  return out;
}
}  // namespace

TEST(Trajectory, ArcFractionsAreNormalisedAndMonotone) {
  std::vector<Vec2> p = {{0, 0}, {3, 4}, {3, 4}, {6, 8}};
  auto u = arcFractions(p);
  EXPECT_DOUBLE_EQ(u.front(), 0);
  EXPECT_DOUBLE_EQ(u[1], 0.5);
  EXPECT_DOUBLE_EQ(u[2], 0.5);
  EXPECT_DOUBLE_EQ(u.back(), 1);
  EXPECT_EQ(arcFractions({{1, 1}, {1, 1}}), (std::vector<double>{0, 0}));
}

TEST(Trajectory, PointAtArcFractionInterpolatesAndClamps) {
  std::vector<Vec2> l = {{0, 0}, {10, 0}, {10, 10}};
  auto u = arcFractions(l);
  Vec2 a = pointAtArcFraction(l, u, 0.25), b = pointAtArcFraction(l, u, 0.75);
  EXPECT_NEAR(a.x, 5, 1e-12);
  EXPECT_NEAR(b.y, 5, 1e-12);
  EXPECT_NEAR(pointAtArcFraction(l, u, -1).x, 0, 1e-12);
  EXPECT_NEAR(pointAtArcFraction(l, u, 2).y, 10, 1e-12);
}

TEST(Trajectory, CorrespondenceKeepsThePathsTimingAndOrientsTheLine) {
  // Path moves slowly then fast along x; the drawn line is the same segment
  // drawn backwards and shifted down by 7 px.
  std::vector<Vec2> path = {{0, 0}, {1, 0}, {2, 0}, {10, 0}};
  std::vector<Vec2> drawn = {{10, 7}, {0, 7}};
  auto m = correspondingPoints(path, drawn);
  ASSERT_EQ(m.size(), 4u);
  for (size_t f = 0; f < 4; ++f) {
    EXPECT_NEAR(m[f].x, path[f].x, 1e-9);
    EXPECT_NEAR(m[f].y, 7, 1e-9);
  }
}

TEST(Redraw, OverdrawReplacesTheSpanBetweenLeavingAndRejoining) {
  auto old = line({{0, 0}, {10, 0}, {20, 0}, {30, 0}, {40, 0}});
  auto stroke = line({{11, 1}, {20, 30}, {29, -1}});
  auto out = overdrawLine(old, stroke, 5);
  ASSERT_EQ(out.size(), 1u + 3u + 1u);
  EXPECT_EQ(out[0].x, 0);
  EXPECT_EQ(out[2].y, 30);
  EXPECT_EQ(out[4].x, 40);
}

TEST(Redraw, OverdrawAgainstTheLineDirectionIsReversed) {
  auto old = line({{0, 0}, {10, 0}, {20, 0}, {30, 0}});
  auto out = overdrawLine(old, line({{21, 0}, {15, 20}, {9, 0}}), 5);
  ASSERT_EQ(out.size(), 1u + 3u + 1u);
  EXPECT_EQ(out[1].x, 9);
  EXPECT_EQ(out[3].x, 21);
}

TEST(Redraw, StrokeFarFromTheLineReplacesItWhole) {
  auto old = line({{0, 0}, {10, 0}, {20, 0}});
  auto stroke = line({{0, 100}, {20, 100}});
  auto out = overdrawLine(old, stroke, 5);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].y, 100);
}

TEST(Blend, EndsAreTheNewPosesAndTheMiddleIsBetween) {
  auto s = std::make_shared<Skeleton>();
  Joint root;
  root.name = "root";
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                   Channel::Xrotation, Channel::Yrotation};
  s->joints.push_back(root);
  Joint child;
  child.name = "child";
  child.parent = 0;
  child.offset = {0, 10, 0};
  s->joints.push_back(child);
  Clip src = restClip(s, 11, 1.0 / 30);
  KeyPose first = keyPoseAt(src, 0), last = keyPoseAt(src, 10);
  first.rotations[1] = axisAngle({0, 0, 1}, 0.8);
  last.translations[0] = {5, 0, 0};
  Clip out = blendToEndPoses(src, first, last);
  EXPECT_NEAR(angle(conjugate(out.rotation(0, 1)) * first.rotations[1]), 0, 1e-9);
  EXPECT_NEAR(out.translation(10, 0).x, 5, 1e-9);
  EXPECT_NEAR(out.translation(0, 0).x, 0, 1e-9);
  // Halfway both changes are half applied (smoothstep(0.5) = 0.5).
  EXPECT_NEAR(angle(out.rotation(5, 1)), 0.4, 1e-9);
  EXPECT_NEAR(out.translation(5, 0).x, 2.5, 1e-9);
  for (int f = 1; f < 11; ++f) EXPECT_GE(out.translation(f, 0).x, out.translation(f - 1, 0).x);
}

TEST(Trajectory, LineIsOrientedByTheEndFiguresNotBySourcePathNearness) {
  // A punch: the wrist goes out and comes back near where it started. The
  // source path starts nearer the drawn line's last point, but the initial
  // figure's wrist is at the first: the line must not be matched backwards.
  SketchDocument doc;
  Trajectory t;
  t.joint = SketchJoint::r_wrist;
  t.points = line({{0, 0}, {100, 0}, {8, 0}});
  doc.initial.set(SketchJoint::r_wrist, {1, 1});
  doc.closing.set(SketchJoint::r_wrist, {9, 2});
  std::vector<Vec2> source = {{7, 3}, {60, 3}, {6, 3}};
  EXPECT_EQ(correspondingPoints(source, strokePolyline(t.points)).front().x, 8);  // by nearness: backwards
  std::vector<Vec2> oriented = orientedSketchLine(t, doc, source);
  EXPECT_EQ(oriented.front().x, 0);
  EXPECT_EQ(matchByArcFraction(source, oriented).front().x, 0);
  EXPECT_NEAR(matchByArcFraction(source, oriented).back().x, 8, 1e-9);

  // Drawn the other way round: reversed to start at the initial figure.
  std::reverse(t.points.begin(), t.points.end());
  EXPECT_EQ(orientedSketchLine(t, doc, source).front().x, 0);
  // Only the closing figure has the joint: it decides alone.
  SketchDocument closingOnly;
  closingOnly.closing.set(SketchJoint::r_wrist, {1, 1});
  EXPECT_EQ(orientedSketchLine(t, closingOnly, source).back().x, 0);
  // Neither figure: the end nearer the source path's frame 0 comes first.
  EXPECT_EQ(orientedSketchLine(t, SketchDocument{}, source).front().x, 8);
}
