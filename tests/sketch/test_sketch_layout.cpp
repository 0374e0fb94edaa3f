// A closing figure laid out beside the first (sketch/layout_reading.h): when
// the figures' distance is read as the page's layout, and what moves back.
#include <gtest/gtest.h>

#include <algorithm>

#include "sketch/layout_reading.h"

using namespace ms;

namespace {
// A standing figure 200 px high (head at y 100, ankles at y 300) about x.
Figure standing(double x) {
  Figure f;
  f.set(SketchJoint::head, {x, 100});
  f.set(SketchJoint::neck, {x, 130});
  f.set(SketchJoint::spine, {x, 170});
  f.set(SketchJoint::root, {x, 210});
  f.set(SketchJoint::l_wrist, {x + 30, 220});
  f.set(SketchJoint::r_wrist, {x - 30, 220});
  f.set(SketchJoint::l_ankle, {x + 15, 300});
  f.set(SketchJoint::r_ankle, {x - 15, 300});
  return f;
}
Trajectory line(SketchJoint j, Vec2 a, Vec2 b) {
  Trajectory t;
  t.joint = j;
  for (int i = 0; i <= 10; ++i) t.points.push_back({a.x + (b.x - a.x) * i / 10, a.y + (b.y - a.y) * i / 10, 0, 1});
  return t;
}
std::vector<Vec2> pointsOf(const Trajectory& t) {
  std::vector<Vec2> p;
  for (const InkPoint& q : t.points) p.push_back({q.x, q.y});
  return p;
}
SketchDocument besideDrawing(double gap) {
  SketchDocument d;
  d.tpose = standing(100), d.initial = standing(400), d.closing = standing(400 + gap);
  d.trajectories.push_back(
      line(SketchJoint::l_wrist, d.initial.at(SketchJoint::l_wrist), d.closing.at(SketchJoint::l_wrist)));
  return d;
}
}  // namespace

TEST(LayoutReading, AClosingFigureBesideAMotionInPlaceIsLayout) {
  const SketchDocument d = besideDrawing(120);  // 0.6 of the 200 px figure
  ASSERT_DOUBLE_EQ(tposeFigureHeight(d.tpose), 200);
  // A motion in place (its root moves 10 px): the rest of the 120 px is layout.
  const auto offset = layoutOffset(d, {10, 0});
  ASSERT_TRUE(offset.has_value());
  EXPECT_NEAR(offset->x, 110, 1e-9);
  EXPECT_NEAR(offset->y, 0, 1e-9);
  // A travelling motion (70 px, over 0.3 of the height) travels there: placed.
  EXPECT_FALSE(layoutOffset(d, {70, 0}).has_value());
  // A closing figure near where the motion ends (within 0.25 of the height) is placed.
  EXPECT_FALSE(layoutOffset(besideDrawing(40), {0, 0}).has_value());
  // A root line says the body goes to the closing figure.
  SketchDocument lined = d;
  lined.trajectories.push_back(
      line(SketchJoint::root, d.initial.at(SketchJoint::root), d.closing.at(SketchJoint::root)));
  EXPECT_FALSE(placementMayBeLayout(lined));
  EXPECT_FALSE(layoutOffset(lined, {10, 0}).has_value());
  // So does a foot line going the distance (feet stay near the body); a short one does not.
  SketchDocument stepping = d;
  stepping.trajectories.push_back(
      line(SketchJoint::r_ankle, d.initial.at(SketchJoint::r_ankle), d.closing.at(SketchJoint::r_ankle)));
  EXPECT_FALSE(layoutOffset(stepping, {10, 0}).has_value());
  SketchDocument shuffling = d;
  const Vec2 a = d.initial.at(SketchJoint::r_ankle);
  shuffling.trajectories.push_back(line(SketchJoint::r_ankle, a, a + Vec2{30, 0}));
  EXPECT_TRUE(layoutOffset(shuffling, {10, 0}).has_value());
}

TEST(LayoutReading, TheClosingFigureAndTheLinesMoveBack) {
  const SketchDocument d = besideDrawing(120);
  const SketchDocument r = laidOutReading(d, {120, 0});
  for (int j = 0; j < kSketchJointCount; ++j) {
    ASSERT_EQ(r.closing.joints[j].has_value(), d.closing.joints[j].has_value());
    if (d.closing.joints[j]) EXPECT_NEAR(r.closing.joints[j]->x, d.initial.joints[j]->x, 1e-9);
  }
  // The wrist's line ran from the first figure's wrist to the closing one's:
  // read back, it ends at the first one's, its start unmoved, its middle moved by half.
  const auto& p = r.trajectories[0].points;
  EXPECT_NEAR(p.front().x, d.trajectories[0].points.front().x, 1e-9);
  EXPECT_NEAR(p.back().x, d.initial.at(SketchJoint::l_wrist).x, 1e-9);
  EXPECT_NEAR(p[5].x, d.trajectories[0].points[5].x - 60, 1e-9);
  // Drawn the other way, from the closing figure back, the line's start moves.
  SketchDocument back = d;
  std::reverse(back.trajectories[0].points.begin(), back.trajectories[0].points.end());
  const auto u = towardClosing(back, pointsOf(back.trajectories[0]), SketchJoint::l_wrist);
  EXPECT_NEAR(u.front(), 1, 1e-9);
  EXPECT_NEAR(u.back(), 0, 1e-9);
  // A line drawn about the first figure (ending at its wrist, not at the closing figure's) stays where it is;
  // one ending halfway carries half the offset.
  SketchDocument about = d;
  const Vec2 w = d.initial.at(SketchJoint::l_wrist);
  about.trajectories[0] = line(SketchJoint::l_wrist, w, w + Vec2{0, -40});
  const SketchDocument ra = laidOutReading(about, {120, 0});
  EXPECT_NEAR(ra.trajectories[0].points.back().x, w.x, 1e-9);
  EXPECT_NEAR(ra.trajectories[0].points.back().y, w.y - 40, 1e-9);
  EXPECT_NEAR(lineShiftShare(w + Vec2{60, 0}, d.closing.at(SketchJoint::l_wrist), {120, 0}), 0.5, 1e-9);
  const SketchDocument rb = laidOutReading(back, {120, 0});
  EXPECT_NEAR(rb.trajectories[0].points.front().x, d.initial.at(SketchJoint::l_wrist).x, 1e-9);
  EXPECT_NEAR(rb.trajectories[0].points.back().x, back.trajectories[0].points.back().x, 1e-9);
}
