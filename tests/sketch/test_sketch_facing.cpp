// Facing read from a figure's left/right labels, and the flip (sketch/facing.h).
#include <gtest/gtest.h>

#include "sketch/facing.h"
#include "sketch/stroke_labelling.h"

using namespace ms;
using J = SketchJoint;

namespace {
Stroke line(std::vector<Vec2> pts) {
  Stroke s;
  for (Vec2 p : pts) s.points.push_back({p.x, p.y, 0, 1});
  return s;
}
// A T-pose drawn as a head circle, a body line, one stroke across the arms and a caret for the legs.
Figure drawnTPose() {
  Figure f;
  std::vector<Vec2> circle;
  for (int i = 0; i <= 40; ++i)
    circle.push_back(Vec2{300, 300} + Vec2{std::cos(i * M_PI / 20), std::sin(i * M_PI / 20)} * 40);
  f.strokes.push_back(line(circle));
  f.strokes.push_back(line({{300, 340}, {300, 480}}));
  f.strokes.push_back(line({{130, 360}, {470, 360}}));
  f.strokes.push_back(line({{270, 680}, {275, 500}, {300, 480}, {325, 500}, {330, 680}}));
  return f;
}
}  // namespace

TEST(Facing, UnlabelledOrOneSidedFiguresAreUnknown) {
  EXPECT_EQ(figureFacing(Figure{}), Facing::unknown);
  Figure oneSide;
  oneSide.set(J::l_wrist, {10, 0});
  EXPECT_EQ(figureFacing(oneSide), Facing::unknown);
  EXPECT_STREQ(facingWords(Facing::unknown), "not known yet");
  EXPECT_EQ(mirrorJoint(J::root), J::root);
  EXPECT_EQ(mirrorJoint(J::l_knee), J::r_knee);
  EXPECT_EQ(mirrorJoint(J::r_toe), J::l_toe);
}

TEST(Facing, TheLabellerReadsAFrontViewAndFlipTurnsItRoundAndBack) {
  Figure f = drawnTPose();
  const StrokeLabelling l = labelStrokes(f, nullptr);
  ASSERT_TRUE(l.ok) << l.why;
  f.joints = l.joints;
  EXPECT_EQ(figureFacing(f), Facing::towardViewer);
  EXPECT_STREQ(facingWords(figureFacing(f)), "towards you");
  const Figure before = f;
  flipSides(f);
  EXPECT_EQ(figureFacing(f), Facing::awayFromViewer);
  // The character's left wrist is now on the canvas left; the centre joints did not move.
  EXPECT_LT(f.at(J::l_wrist).x, f.at(J::r_wrist).x);
  EXPECT_EQ(f.at(J::l_wrist).x, before.at(J::r_wrist).x);
  EXPECT_EQ(f.at(J::root).x, before.at(J::root).x);
  EXPECT_EQ(f.strokes.size(), before.strokes.size());
  flipSides(f);
  for (int j = 0; j < kSketchJointCount; ++j) EXPECT_EQ(f.joints[j].has_value(), before.joints[j].has_value());
  for (int j = 0; j < kRequiredSketchJoints; ++j) EXPECT_EQ(f.joints[j]->x, before.joints[j]->x) << sketchJointName(j);
}
