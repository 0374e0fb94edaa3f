// The time correspondence of drawn lines (refine/line_timing.h): the
// minimum-jerk timing against the arc fraction, on real clips.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "../test_util.h"
#include "refine/foot_contact.h"
#include "refine/line_timing.h"
#include "refine/metrics.h"
#include "refine/refine.h"
#include "refine/trajectory.h"
#include "refine_case.h"

using namespace ms;

namespace {

// Mean |third difference| of a 2D path, px / frame^3.
double pathJerk(const std::vector<Vec2>& p) {
  double sum = 0;
  const int n = int(p.size());
  for (int f = 0; f + 3 < n; ++f) sum += length(p[f + 3] - p[f + 2] * 3.0 + p[f + 1] * 3.0 - p[f]);
  return n > 3 ? sum / (n - 3) : 0.0;
}

// Distance from q to the polyline.
double distanceToLine(Vec2 q, const std::vector<Vec2>& line) {
  double best = 1e300;
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], d = line[i] - a;
    const double dd = dot(d, d), u = dd > 0 ? std::clamp(dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, length(q - (a + d * u)));
  }
  return best;
}

// Arc length along the polyline of its nearest point to q.
double arcPosition(Vec2 q, const std::vector<Vec2>& line) {
  double best = 1e300, at = 0, s = 0;
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], d = line[i] - a;
    const double dd = dot(d, d), u = dd > 0 ? std::clamp(dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
    const double dist = length(q - (a + d * u));
    if (dist < best) best = dist, at = s + u * std::sqrt(dd);
    s += std::sqrt(dd);
  }
  return at;
}

// bench_refine's walk with one line, on `joint`, drawn from a happier walk:
// the case, the joint's skeleton index, its source path and the oriented line.
struct WalkLine {
  test::RefineCase c;
  int joint;
  std::vector<Vec2> source, line;
};
WalkLine walkLine(SketchJoint joint) {
  WalkLine w{test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001", {joint}, 60, 5), -1, {}, {}};
  w.joint = w.c.roles[joint];
  w.source = projectedPath(w.c.source, w.joint, w.c.camera);
  w.line = orientedSketchLine(w.c.sketch.trajectories[0], w.c.sketch, w.source);
  return w;
}

// Largest distance between corresponding points of two paths of one length.
double maxDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) worst = std::max(worst, length(a[i] - b[i]));
  return worst;
}

void expectSamePoints(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LT(length(a[i] - b[i]), 1e-12) << i;
}

}  // namespace

TEST(LineTiming, MinimumJerkTargetsStayOnTheLineInOrderAndJerkLessThanTheArcFraction) {
  MS_REQUIRE_SHARED_DATA();
  // bench_refine's walk: wrist lines from a happier walk, whose arm swings
  // do not turn where the source's do.
  auto c = test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001",
                                {SketchJoint::r_wrist, SketchJoint::l_wrist}, 60, 5);
  for (const Trajectory& t : c.sketch.trajectories) {
    const int joint = c.roles[t.joint];
    const std::vector<Vec2> source = projectedPath(c.source, joint, c.camera);
    const std::vector<Vec2> line = orientedSketchLine(t, c.sketch, source);
    const std::vector<Vec2> arc = timeDrawnLine(c.source, c.roles, joint, c.camera, line, {LineTiming::ArcFraction});
    const std::vector<Vec2> jerk = timeDrawnLine(c.source, c.roles, joint, c.camera, line);
    ASSERT_EQ(arc.size(), source.size());
    ASSERT_EQ(jerk.size(), source.size());
    expectSamePoints(arc, matchByArcFraction(source, line));  // the previous correspondence, unchanged
    const double drawnClip = pathJerk(projectedPath(c.drawnFrom, joint, c.camera));
    // Measured: arc fraction 18-19 px/f^3, minimum jerk 10.2-10.6, the drawn
    // clip's own path 5.4-6.1 (the pace prior keeps the source's pace in part).
    EXPECT_LT(pathJerk(jerk), 0.65 * pathJerk(arc)) << sketchJointName(t.joint);
    EXPECT_LT(pathJerk(jerk), 2.0 * drawnClip) << sketchJointName(t.joint);
    EXPECT_LT(length(jerk.front() - line.front()), 1e-6);
    EXPECT_LT(length(jerk.back() - line.back()), 1e-6);
    double previous = -1;
    for (const Vec2& q : jerk) {
      EXPECT_LT(distanceToLine(q, line), 1e-6);
      const double s = arcPosition(q, line);
      EXPECT_GE(s, previous - 0.5);  // never runs back along the line (0.5 px: the soft monotone penalty)
      previous = std::max(previous, s);
    }
  }
}

TEST(LineTiming, AFootLineHoldsStillWhereTheSourcePlantsTheFoot) {
  MS_REQUIRE_SHARED_DATA();
  const WalkLine w = walkLine(SketchJoint::l_ankle);
  const auto& [c, ankle, source, line] = w;
  const std::vector<Vec2> arc = matchByArcFraction(source, line);
  const std::vector<Vec2> jerk = timeDrawnLine(c.source, c.roles, ankle, c.camera, line);
  const FootContacts contacts = detectFootContacts(c.source, c.roles);
  int planted = 0, moved = 0;
  for (size_t k = 0; k < contacts.joints.size(); ++k) {
    if (contacts.joints[k] != ankle) continue;
    for (int f = 0; f < c.source.frameCount; ++f) {
      if (contacts.planted[k][f]) {
        ++planted;
        EXPECT_LT(length(jerk[f] - arc[f]), 1e-6) << "frame " << f;
      } else {
        moved += length(jerk[f] - arc[f]) > 1.0;
      }
    }
  }
  EXPECT_GT(planted, 10);
  EXPECT_GT(moved, 5);  // between the plants the timing is its own
}

TEST(LineTiming, ShortOrDegenerateLinesFallBackToTheArcFraction) {
  const std::vector<Vec2> path = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};  // 4 frames: too few for a third difference
  const std::vector<Vec2> line = {{0, 10}, {6, 10}};
  expectSamePoints(timeDrawnLine(path, line), matchByArcFraction(path, line));
  const std::vector<Vec2> longPath = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}};
  const std::vector<Vec2> dot = {{7, 7}, {7, 7}};
  for (const Vec2& q : timeDrawnLine(longPath, dot)) EXPECT_LT(length(q - Vec2{7, 7}), 1e-12);
  EXPECT_STREQ(lineTimingName(LineTiming::MinimumJerk), "minimum-jerk");
  EXPECT_STREQ(lineTimingName(LineTiming::ArcFraction), "arc-fraction");
}

TEST(LineTiming, TheRefinedMotionFollowsTheLineAsCloselyAndJittersLess) {
  MS_REQUIRE_SHARED_DATA();
  auto c = test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001",
                                {SketchJoint::r_wrist, SketchJoint::l_ankle}, 60, 5);
  RefineOptions arcFraction;
  arcFraction.lineTiming.mode = LineTiming::ArcFraction;
  auto jerk = refineSegment(c.source, c.roles, c.sketch, c.camera);
  auto arc = refineSegment(c.source, c.roles, c.sketch, c.camera, arcFraction);
  ASSERT_TRUE(jerk.ok() && arc.ok());
  // Measured: jitter 1.71x against 2.06x the source's; nearest-point error 2.35 against 3.03 px.
  EXPECT_LT(jerk->metrics.jitter, 0.92 * arc->metrics.jitter);
  EXPECT_LT(jerk->metrics.trajectoryNearestErrorPx, arc->metrics.trajectoryNearestErrorPx);
  EXPECT_LT(jerk->metrics.trajectoryErrorPx, 5.0);
  EXPECT_LT(jerk->metrics.footSkateCm, arc->metrics.footSkateCm + 0.05);
  EXPECT_NEAR(arc->metrics.trajectoryErrorPx, arc->metrics.trajectoryArcFractionErrorPx, 1e-9);
}

TEST(LineTiming, ARememberedTimingIsTheTimingOfItsOwnInputs) {
  MS_REQUIRE_SHARED_DATA();
  // timeDrawnLine remembers its last answers (line_timing.cpp): asked again
  // for a line it answers the same, for a changed line it solves anew, and
  // after more lines than it keeps it solves again to the same answer.
  const WalkLine w = walkLine(SketchJoint::r_wrist);
  const std::vector<Vec2>& source = w.source;
  const std::vector<Vec2>& line = w.line;
  const std::vector<Vec2> first = timeDrawnLine(source, line);
  expectSamePoints(timeDrawnLine(source, line), first);
  std::vector<Vec2> moved = line;
  moved[moved.size() / 2].x += 40;  // one vertex of the drawing moved
  EXPECT_GT(maxDistance(timeDrawnLine(source, moved), first), 1.0);
  LineTimingOptions slower;
  slower.sourcePace = 1.0;  // other options: not the remembered answer either
  EXPECT_GT(maxDistance(timeDrawnLine(source, line, slower), first), 0.1);
  for (int k = 0; k < 20; ++k) {  // more lines than the memory holds
    std::vector<Vec2> shifted = line;
    for (Vec2& p : shifted) p.y += 1 + k;
    (void)timeDrawnLine(source, shifted);
  }
  expectSamePoints(timeDrawnLine(source, line), first);
}

TEST(LineTiming, KeptFramesStayAndTheFramesBetweenAreTimedAcrossTheirPart) {
  MS_REQUIRE_SHARED_DATA();
  const WalkLine w = walkLine(SketchJoint::r_wrist);
  const std::vector<double> fresh = timeDrawnLineArcs(w.source, w.line);
  const int n = int(fresh.size());
  ASSERT_EQ(n, int(w.source.size()));
  // Every frame kept: the same timing, bit for bit.
  EXPECT_EQ(timeDrawnLineArcs(w.source, w.line, {}, {}, fresh), fresh);
  // Frames 20..30 timed anew between kept frames 19 and 31.
  std::vector<double> kept = fresh;
  for (int f = 20; f <= 30; ++f) kept[f] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> part = timeDrawnLineArcs(w.source, w.line, {}, {}, kept);
  ASSERT_EQ(int(part.size()), n);
  for (int f = 0; f < n; ++f) {
    if (f < 20 || f > 30) {
      EXPECT_EQ(part[f], fresh[f]) << f;
    }
  }
  for (int f = 20; f <= 31; ++f) EXPECT_GE(part[f], part[f - 1] - 1e-6) << "in order along the line, frame " << f;
  // The memory tells a kept timing from a fresh one.
  EXPECT_EQ(timeDrawnLineArcs(w.source, w.line), fresh);
  // Under the arc fraction the frames between keep the source's pace across their part.
  const std::vector<double> u = arcFractions(w.source);
  const std::vector<double> arc = timeDrawnLineArcs(w.source, w.line, {LineTiming::ArcFraction}, {}, kept);
  for (int f = 0; f < n; ++f) {
    if (f < 20 || f > 30) {
      EXPECT_EQ(arc[f], fresh[f]) << f;
    } else {
      EXPECT_NEAR(arc[f], fresh[19] + (u[f] - u[19]) / (u[31] - u[19]) * (fresh[31] - fresh[19]), 1e-9) << f;
    }
  }
  // The points are the line's at those arc lengths, and the minimum-jerk
  // timing of the part jerks less than the source's pace across it.
  const std::vector<Vec2> pts = timeDrawnLine(w.source, w.line, {}, {}, kept);
  const std::vector<Vec2> paced = timeDrawnLine(w.source, w.line, {LineTiming::ArcFraction}, {}, kept);
  ASSERT_EQ(int(pts.size()), n);
  for (int f = 0; f < n; ++f) EXPECT_LT(std::abs(arcPosition(pts[f], w.line) - part[f]), 1e-6) << f;
  const std::vector<Vec2> window(pts.begin() + 16, pts.begin() + 35);
  const std::vector<Vec2> pacedWindow(paced.begin() + 16, paced.begin() + 35);
  EXPECT_LT(pathJerk(window), 0.75 * pathJerk(pacedWindow));
}
