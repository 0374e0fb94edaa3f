// Joint suggestions snap to stroke crossings (sketch/joint_snap.h), on a
// drawn stick figure whose arm stroke crosses its body stroke.
#include <gtest/gtest.h>

#include "../sketch_strokes.h"
#include "sketch/joint_snap.h"

using namespace ms;
using ms::test::crossedStickFigure;
using ms::test::stickTemplate;

namespace {
Stroke line(Vec2 a, Vec2 b, int n) { return ms::test::lineStroke(a, b, n); }
bool near(Vec2 a, Vec2 b, double tol = 1e-6) { return length(a - b) <= tol; }
}  // namespace

TEST(SketchJointSnap, FindsCrossingsOfStrokesAndOfAStrokeWithItself) {
  auto c = strokeCrossings(crossedStickFigure());
  bool chest = false, hips = false;
  for (Vec2 p : c) chest |= near(p, {500, 230}), hips |= near(p, {500, 400});
  EXPECT_TRUE(chest) << "arm stroke crosses the body at (500, 230)";
  EXPECT_TRUE(hips) << "the legs leave the body stroke's end";
  EXPECT_LE(c.size(), 3u) << "one point per crossing";
  // A stroke drawn as an X in one go crosses itself once; a sharp bend does not.
  Figure x;
  x.strokes = {line({0, 0}, {100, 100}, 10)};
  for (auto [a, b] : {std::pair{Vec2{100, 100}, Vec2{100, 0}}, std::pair{Vec2{100, 0}, Vec2{0, 100}}}) {
    Stroke part = line(a, b, 10);
    x.strokes[0].points.insert(x.strokes[0].points.end(), part.points.begin() + 1, part.points.end());
  }
  auto xc = strokeCrossings(x);
  ASSERT_EQ(xc.size(), 1u);
  EXPECT_TRUE(near(xc[0], {50, 50}));
  Figure bend;
  bend.strokes = {line({0, 0}, {100, 0}, 10)};
  Stroke down = line({100, 0}, {100, 100}, 10);
  bend.strokes[0].points.insert(bend.strokes[0].points.end(), down.points.begin() + 1, down.points.end());
  EXPECT_TRUE(strokeCrossings(bend).empty());
}

TEST(SketchJointSnap, TheSpineSnapsToWhereTheArmsCrossTheBody) {
  Figure t = stickTemplate(), f = crossedStickFigure();
  // Fitted to the drawing's extent the spine joint lands 20 px below the crossing,
  // where no stroke end or corner is: ends and corners alone leave it there.
  JointSuggestion plain = suggestJoints(t, f);
  ASSERT_TRUE(plain.joints[int(SketchJoint::spine)]);
  EXPECT_FALSE(plain.snapped[int(SketchJoint::spine)]);
  EXPECT_TRUE(near(*plain.joints[int(SketchJoint::spine)], {500, 250}));
  JointSuggestion snapped = suggestJointsSnapped(t, f);
  EXPECT_TRUE(snapped.snapped[int(SketchJoint::spine)]);
  EXPECT_TRUE(near(*snapped.joints[int(SketchJoint::spine)], {500, 230}));
  EXPECT_TRUE(near(*snapped.joints[int(SketchJoint::root)], {500, 400}));
  EXPECT_TRUE(near(*snapped.joints[int(SketchJoint::head)], {500, 100}));
}
