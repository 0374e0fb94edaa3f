// Timing from the pen (refine/pen_timing.h): a line drawn with it on gives
// the motion the pace the hand drew it at.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../test_util.h"
#include "refine/metrics.h"
#include "refine/pen_timing.h"
#include "refine/refine.h"
#include "refine/trajectory.h"
#include "refine_case.h"
#include "sketch/ink.h"

using namespace ms;

namespace {

// A straight line 300 px long along x: the first 100 px drawn in 1 s, the
// other 200 px in 0.5 s (slow, then fast), one point per 10 px.
Trajectory slowThenFast() {
  Trajectory t;
  t.joint = SketchJoint::r_wrist;
  t.penTiming = true;
  double time = 0;
  for (int x = 0; x <= 300; x += 10) {
    t.points.push_back({double(x), 50.0, time, 1.0});
    time += x < 100 ? 0.1 : 0.025;
  }
  return t;
}

}  // namespace

TEST(PenTiming, FramesFollowThePensPaceFromEndToEnd) {
  const Trajectory t = slowThenFast();
  const LineTime lt = penPacedLineTime(t, 31, false);
  ASSERT_EQ(lt.arc.size(), 31u);
  EXPECT_FALSE(lt.fromLast);
  EXPECT_DOUBLE_EQ(lt.arc.front(), 0.0);
  EXPECT_DOUBLE_EQ(lt.arc.back(), 300.0);
  for (size_t f = 1; f < lt.arc.size(); ++f) EXPECT_GE(lt.arc[f], lt.arc[f - 1]);
  // 1.5 s of drawing over 30 frame steps, 0.05 s each: the first 100 px
  // (1 s) take 20 frames, the other 200 px the last 10.
  EXPECT_NEAR(lt.arc[10], 50.0, 1e-9);
  EXPECT_NEAR(lt.arc[20], 100.0, 1e-9);
  EXPECT_NEAR(lt.arc[25], 200.0, 1e-9);
  // The same line with shape timing is the caller's: nothing to pace.
  Trajectory shape = t;
  for (InkPoint& p : shape.points) p.t = 0;
  EXPECT_TRUE(penPacedLineTime(shape, 31, false).arc.empty());
}

TEST(PenTiming, ALineRunBackwardStartsAtItsLastPointAndARestHoldsAtMostAQuarterSecond) {
  Trajectory t = slowThenFast();
  const LineTime back = penPacedLineTime(t, 31, true);
  EXPECT_DOUBLE_EQ(back.arc.front(), 300.0);
  EXPECT_DOUBLE_EQ(back.arc.back(), 0.0);
  EXPECT_NEAR(back.arc[10], 100.0, 1e-9);  // the fast end first: 200 px in the first 10 frames
  EXPECT_NEAR(back.arc[20], 50.0, 1e-9);
  // The pen rests 5 s at x = 150 before going on: a hold of at most 0.25 s,
  // 1.75 s in all, 0.05 s per frame step over 36 frames. The pen is at 150 px
  // from 1.125 s to 1.375 s: frames 23 to 27.
  std::vector<InkPoint> rested;
  for (InkPoint p : t.points) {
    if (p.x > 150) p.t += 5.0;
    rested.push_back(p);
    if (p.x == 150) rested.push_back({p.x, p.y, p.t + 5.0, 1.0});
  }
  t.points = rested;
  const LineTime paused = penPacedLineTime(t, 36, false);
  int atRest = 0;
  for (double a : paused.arc) atRest += std::abs(a - 150.0) < 1e-9;
  EXPECT_EQ(atRest, 5);
  EXPECT_NEAR(paused.arc[22], 140.0, 1e-9);
  EXPECT_NEAR(paused.arc[28], 160.0, 1e-9);
}

TEST(PenTiming, KeptFramesStayAndTheFramesBetweenThemArePacedByThePen) {
  const Trajectory t = slowThenFast();
  LineTime kept;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  kept.arc.assign(31, nan);
  kept.arc[10] = 250;  // an edit kept frame 10 at 250 px (a far later place than the pen's)
  const LineTime lt = penPacedLineTime(t, 31, false, kept);
  EXPECT_DOUBLE_EQ(lt.arc[10], 250.0);
  // Frames 1..9 run from 0 to 250 px at the pen's pace: 250 px is at pen time
  // 1.375 s, so frame 5 is at 0.6875 s, 68.75 px (still in the slow part).
  EXPECT_NEAR(lt.arc[5], 68.75, 1e-9);
  for (size_t f = 1; f < lt.arc.size(); ++f) EXPECT_GE(lt.arc[f], lt.arc[f - 1]);
  // A kept time measured from the line's last point reads the same.
  LineTime fromLast = measuredFrom(kept, true, 300.0);
  EXPECT_NEAR(penPacedLineTime(t, 31, false, fromLast).arc[5], 68.75, 1e-9);
}

TEST(PenTiming, APenTimedLineGivesTheMotionThePaceItWasDrawnAt) {
  MS_REQUIRE_SHARED_DATA();
  // A wrist line drawn from another walk, with that walk's own timing as the
  // pen's (sketchFromClip stamps each point with its frame's time): timed by
  // the pen, the refined wrist should be where the drawn walk's wrist was,
  // frame by frame; timed by the line's shape, only on its path.
  test::RefineCase c =
      test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001", {SketchJoint::r_wrist}, 60, 5);
  const int wrist = c.roles[SketchJoint::r_wrist];
  const std::vector<Vec2> drawnPath = projectedPath(c.drawnFrom, wrist, c.camera);
  auto perFrameError = [&](const Clip& refined) {
    const std::vector<Vec2> p = projectedPath(refined, wrist, c.camera);
    double sum = 0;
    for (size_t f = 0; f < p.size(); ++f) sum += dot(p[f] - drawnPath[f], p[f] - drawnPath[f]);
    return std::sqrt(sum / double(p.size()));
  };
  auto shape = refineSegment(c.source, c.roles, c.sketch, c.camera);
  SketchDocument pen = c.sketch;
  pen.trajectories[0].penTiming = true;
  auto paced = refineSegment(c.source, c.roles, pen, c.camera);
  ASSERT_TRUE(shape.ok() && paced.ok());
  const double eShape = perFrameError(shape->clip), ePen = perFrameError(paced->clip);
  EXPECT_LT(ePen, 0.5 * eShape) << "pen " << ePen << " px, shape " << eShape << " px";
  EXPECT_LT(ePen, 5.0);
  // The result's line timing is the pen's, and the metric measures against it.
  const Trajectory& line = pen.trajectories[0];
  const LineTime expected = penPacedLineTime(line, c.source.frameCount, paced->lineTimes[0].fromLast);
  const LineTime got = measuredFrom(paced->lineTimes[0], false, strokeLength(line.points));
  ASSERT_EQ(got.arc.size(), expected.arc.size());
  for (size_t f = 0; f < got.arc.size(); ++f) EXPECT_NEAR(got.arc[f], expected.arc[f], 1e-6) << "frame " << f;
  EXPECT_LT(paced->metrics.trajectoryErrorPx, 5.0);
}
