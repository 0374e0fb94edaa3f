// Which trajectory line a pen stroke overdraws or redraws (sketch/stroke_edit.h),
// by its ends; the new points of an overdrawn line are tested with the UI's
// glue (tests/ui/test_ui_motion_edit.cpp, classifyTrajectoryStroke).
#include <gtest/gtest.h>

#include "../sketch_strokes.h"
#include "sketch/stroke_edit.h"

using namespace ms;
using ms::test::polyline;

TEST(SketchStrokeEdit, StrokesOverALineOverdrawItFromItsStartRedrawItElseAreNew) {
  std::vector<Trajectory> lines = {{SketchJoint::l_wrist, polyline({{100, 100}, {500, 100}}, 40), ""}};
  // Leaves the line at x=200, bulges down to y=200, rejoins at x=400.
  auto bump = polyline({{200, 104}, {300, 200}, {400, 97}}, 10);
  LineStrokeTarget e = classifyLineStroke(lines, bump, 20);
  EXPECT_EQ(e.kind, LineStrokeTarget::overdraw);
  EXPECT_EQ(e.line, 0);
  std::vector<InkPoint> back(bump.rbegin(), bump.rend());
  EXPECT_EQ(classifyLineStroke(lines, back, 20).kind, LineStrokeTarget::overdraw) << "drawn against the line";
  // From the line's start away from it: the line is drawn anew.
  LineStrokeTarget d = classifyLineStroke(lines, polyline({{102, 98}, {300, 400}}, 20), 20);
  EXPECT_EQ(d.kind, LineStrokeTarget::redraw);
  EXPECT_EQ(d.line, 0);
  // Far from every line: a new line.
  LineStrokeTarget far = classifyLineStroke(lines, polyline({{800, 800}, {900, 700}}, 5), 20);
  EXPECT_EQ(far.kind, LineStrokeTarget::newLine);
  EXPECT_EQ(far.line, -1);
  // Both ends at the same line point is no overdraw (and not from its start either).
  EXPECT_EQ(classifyLineStroke(lines, polyline({{300, 100}, {300, 300}, {301, 101}}, 5), 20).kind,
            LineStrokeTarget::newLine);
  // A single point, or no lines: a new line.
  EXPECT_EQ(classifyLineStroke(lines, polyline({{200, 100}}, 1), 20).kind, LineStrokeTarget::newLine);
  EXPECT_EQ(classifyLineStroke({}, bump, 20).kind, LineStrokeTarget::newLine);
}

TEST(SketchStrokeEdit, TheNearestOfTwoLinesIsTheOneEdited) {
  std::vector<Trajectory> lines = {{SketchJoint::l_wrist, polyline({{100, 100}, {500, 100}}, 40), ""},
                                   {SketchJoint::r_wrist, polyline({{100, 115}, {500, 115}}, 40), ""}};
  // Both ends within 20 px of both lines: the one 3 px away wins over the one 12 px away.
  LineStrokeTarget near0 = classifyLineStroke(lines, polyline({{200, 103}, {300, 160}, {400, 103}}, 10), 20);
  EXPECT_EQ(near0.kind, LineStrokeTarget::overdraw);
  EXPECT_EQ(near0.line, 0);
  LineStrokeTarget near1 = classifyLineStroke(lines, polyline({{200, 112}, {300, 160}, {400, 112}}, 10), 20);
  EXPECT_EQ(near1.kind, LineStrokeTarget::overdraw);
  EXPECT_EQ(near1.line, 1);
  // From nearer the second line's start, leaving both: the second is redrawn.
  LineStrokeTarget redraw = classifyLineStroke(lines, polyline({{101, 112}, {300, 400}}, 20), 20);
  EXPECT_EQ(redraw.kind, LineStrokeTarget::redraw);
  EXPECT_EQ(redraw.line, 1);
}
