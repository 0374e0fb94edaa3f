// Joint suggestions snap to stroke crossings (ui/joint_snap.h), on a drawn
// stick figure whose arm stroke crosses its body stroke.
#include <gtest/gtest.h>

#include "ui/commands.h"
#include "ui/joint_snap.h"

using namespace ms;
using namespace ms::ui;

namespace {
Stroke line(Vec2 a, Vec2 b, int n) {
  Stroke s;
  for (int i = 0; i <= n; ++i) {
    Vec2 p = a + (b - a) * (double(i) / n);
    s.points.push_back({p.x, p.y, 0.01 * i, 1, 0, 0});
  }
  return s;
}
// Head to hips, arms across at y = 230, two legs from the hips.
Figure drawnFigure() {
  Figure f;
  f.strokes = {line({500, 100}, {500, 400}, 30), line({400, 230}, {600, 230}, 20), line({500, 400}, {450, 550}, 15),
               line({500, 400}, {550, 550}, 15)};
  return f;
}
Figure templateFigure() {
  Figure t;
  t.set(SketchJoint::head, {0, 0});
  t.set(SketchJoint::neck, {0, 20});
  t.set(SketchJoint::spine, {0, 75});
  t.set(SketchJoint::l_wrist, {100, 75});
  t.set(SketchJoint::r_wrist, {-100, 75});
  t.set(SketchJoint::root, {0, 150});
  t.set(SketchJoint::l_ankle, {50, 225});
  t.set(SketchJoint::r_ankle, {-50, 225});
  return t;
}
bool near(Vec2 a, Vec2 b, double tol = 1e-6) { return length(a - b) <= tol; }
}  // namespace

TEST(UiJointSnap, FindsCrossingsOfStrokesAndOfAStrokeWithItself) {
  auto c = strokeCrossings(drawnFigure());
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

TEST(UiJointSnap, TheSpineSnapsToWhereTheArmsCrossTheBody) {
  Figure t = templateFigure(), f = drawnFigure();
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
  // The workflow's "Suggest missing joints" uses it.
  AppState s;
  s.doc.tpose = t;
  s.doc.initial = f;
  acceptJointSuggestions(s, Layer::initial);
  ASSERT_TRUE(s.doc.initial.has(SketchJoint::spine));
  EXPECT_TRUE(near(s.doc.initial.at(SketchJoint::spine), {500, 230}));
  undo(s);
  EXPECT_FALSE(s.doc.initial.has(SketchJoint::spine));
}
