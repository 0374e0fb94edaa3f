// A refined, edited motion saved with its sketch and restored
// (refine/saved_motion.h): the same motion, metrics and line timing, so the
// next edit gives what it would have given before the sketch was closed.
#include <cmath>

#include "bench/artist_sketch.h"
#include "motion/forward_kinematics.h"
#include "refine/redraw.h"
#include "refine/saved_motion.h"
#include "../bump_stroke.h"
#include "refine_case.h"

using namespace ms;
using ms::test::makeRefineCase;

namespace {
// `r` saved with `sketch` (no refinedFor) and restored.
Expected<RefineResult> savedAndRestored(const ms::test::RefineCase& c, const EditSession& session,
                                        const EditState& state) {
  const SavedMotion saved = savedMotionOf("x", 0, c.source.frameCount - 1, c.camera, session.options.sourceLowPassHz, 1,
                                          state.result, nullptr, &c.source);
  return restoreSavedMotion(saved, c.source, c.roles, state.sketch, session.options);
}
// A walk's wrist and ankle lines drawn in an artist's proportions (legs short, torso, head and hips long): a
// drawing read in its proportions.
ms::test::RefineCase looseWalkCase() {
  auto c = makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_normal_001",
                          {SketchJoint::r_wrist, SketchJoint::l_ankle}, 30);
  bench::ArtistStyle loose;
  loose.legs = 0.65, loose.arms = 1.15, loose.torso = 1.3, loose.head = 1.4, loose.hips = 1.25, loose.shoulders = 0.75;
  c.sketch = sketchFromClip(bench::withArtistProportions(c.drawnFrom, c.roles, loose), c.roles, c.camera,
                            {SketchJoint::r_wrist, SketchJoint::l_ankle});
  return c;
}
}  // namespace

// A drawing in an artist's proportions is read by them: its lines are moved
// onto the body and timed there (refine.cpp linesReadOnTheBody). Restored,
// each state says the numbers it said when refined, first and edited.
TEST(SavedMotion, ALooseDrawingRestoredSaysTheNumbersItSaidWhenRefined) {
  MS_REQUIRE_SHARED_DATA();
  auto c = looseWalkCase();
  auto session = startEditSession(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(session.ok()) << session.error().str();
  ASSERT_EQ(session->current.result.reading, FigureReading::Proportions);
  auto first = savedAndRestored(c, *session, session->current);
  ASSERT_TRUE(first.ok()) << first.error().str();
  EXPECT_EQ(first->metrics.trajectoryErrorPx, session->current.result.metrics.trajectoryErrorPx);
  EXPECT_EQ(first->metrics.closingErrorPx, session->current.result.metrics.closingErrorPx);
  ASSERT_FALSE(overdrawTrajectory(*session, 0,
                                  ms::test::bumpStroke(session->current.sketch.trajectories[0].points, 0.3, 0.5, 25)));
  auto edited = savedAndRestored(c, *session, session->current);
  ASSERT_TRUE(edited.ok()) << edited.error().str();
  EXPECT_EQ(edited->metrics.trajectoryErrorPx, session->current.result.metrics.trajectoryErrorPx);
}

// Timed on the lines moved onto the body, a loose drawing's motion keeps its
// line timing along the lines as drawn (what an edit carries and a save
// keeps): each line's far end frame at the drawn line's own length.
TEST(SavedMotion, ALooseDrawingsLineTimingIsAlongTheLinesAsDrawn) {
  MS_REQUIRE_SHARED_DATA();
  auto c = looseWalkCase();
  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera, RefineOptions{});
  ASSERT_TRUE(r.ok()) << r.error().str();
  ASSERT_EQ(r->reading, FigureReading::Proportions);
  ASSERT_EQ(r->lineTimes.size(), c.sketch.trajectories.size());
  for (size_t i = 0; i < r->lineTimes.size(); ++i) {
    const std::vector<double>& arc = r->lineTimes[i].arc;
    ASSERT_EQ(int(arc.size()), c.source.frameCount);
    const double length = strokeLength(c.sketch.trajectories[i].points);
    const bool fromLast = r->lineTimes[i].fromLast;
    // Frame 0 at the line's end it starts from, the last frame at its other end, along the line as drawn.
    EXPECT_NEAR(arc.front(), 0.0, 1e-6) << "line " << i;
    EXPECT_NEAR(arc.back(), length, 1e-6) << "line " << i << (fromLast ? " (from its last point)" : "");
    for (double s : arc) {
      EXPECT_GE(s, -1e-9);
      EXPECT_LE(s, length + 1e-9);
    }
  }
}

TEST(SavedMotion, ARestoredEditGoesOnAsIfTheSketchHadStayedOpen) {
  MS_REQUIRE_SHARED_DATA();
  auto c = makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001",
                          {SketchJoint::r_wrist, SketchJoint::l_ankle}, 30);
  auto session = startEditSession(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(session.ok()) << session.error().str();
  // An overdraw of the wrist line's middle: an edit that keeps the motion elsewhere.
  ASSERT_FALSE(overdrawTrajectory(*session, 0,
                                  ms::test::bumpStroke(session->current.sketch.trajectories[0].points, 0.3, 0.5, 25)));
  ASSERT_FALSE(session->current.result.editWeights.empty());
  const EditState& shown = session->current;

  // Saved into the sketch file and read back.
  const SavedMotion saved = savedMotionOf("dataset-1_walk_normal_001", 20, 79, c.camera,
                                          session->options.sourceLowPassHz, 42, shown.result, nullptr, &c.source);
  // Only the joints whose translation refinement moved carry positions.
  ASSERT_FALSE(saved.positionJoints.empty());
  EXPECT_LT(saved.positionJoints.size(), 3u) << saved.positionJoints[0];
  SketchDocument file = shown.sketch;
  file.extras = extrasWithSavedMotion(file.extras, &saved);
  auto opened = parseSketch(serializeSketch(file), "walk.msketch.json");
  ASSERT_TRUE(opened.ok());
  auto read = takeSavedMotion(opened->extras);
  ASSERT_TRUE(read && read->ok());
  EXPECT_EQ((*read)->sketchKey, 42u);
  auto restored = restoreSavedMotion(**read, c.source, c.roles, *opened, session->options);
  ASSERT_TRUE(restored.ok()) << restored.error().str();
  const Clip& a = shown.result.clip;
  const Clip& b = restored->clip;
  ASSERT_EQ(a.rotations.size(), b.rotations.size());
  for (size_t i = 0; i < a.rotations.size(); ++i) {
    ASSERT_EQ(a.rotations[i].w, b.rotations[i].w) << i;
    ASSERT_EQ(a.rotations[i].x, b.rotations[i].x) << i;
  }
  for (size_t i = 0; i < a.translations.size(); ++i) ASSERT_EQ(a.translations[i].y, b.translations[i].y) << i;
  EXPECT_EQ(restored->metrics.trajectoryErrorPx, shown.result.metrics.trajectoryErrorPx);
  EXPECT_EQ(restored->metrics.jitter, shown.result.metrics.jitter);
  EXPECT_EQ(restored->metrics.closingErrorPx, shown.result.metrics.closingErrorPx);
  EXPECT_EQ(restored->camera.scale, shown.result.camera.scale);
  ASSERT_EQ(restored->lineTimes.size(), shown.result.lineTimes.size());
  for (size_t k = 0; k < restored->lineTimes.size(); ++k)
    EXPECT_EQ(restored->lineTimes[k].arc, shown.result.lineTimes[k].arc);

  // The next overdraw, from the restored state and from the one shown: the same motion.
  const EditState back{*opened, *restored};
  SketchDocument next = shown.sketch;
  next.trajectories[0].points =
      overdrawLine(next.trajectories[0].points, ms::test::bumpStroke(next.trajectories[0].points, 0.6, 0.8, -20));
  auto fromShown = refineEdit(c.source, c.roles, c.camera, session->options, &shown, next);
  auto fromBack = refineEdit(c.source, c.roles, c.camera, session->options, &back, next);
  ASSERT_TRUE(fromShown.ok() && fromBack.ok());
  ASSERT_FALSE(fromShown->editWeights.empty());
  EXPECT_EQ(fromShown->editWeights, fromBack->editWeights);
  double largest = 0;
  for (size_t i = 0; i < fromShown->clip.rotations.size(); ++i)
    largest = std::max(largest, std::abs(fromShown->clip.rotations[i].w - fromBack->clip.rotations[i].w));
  EXPECT_LT(largest, 1e-9);
  // Refined afresh instead (what opening the sketch again did before), the
  // frames the second edit kept would differ from the shown motion.
  auto afresh = refineEdit(c.source, c.roles, c.camera, session->options, nullptr, next);
  ASSERT_TRUE(afresh.ok());
  double keptMove = 0, freshMove = 0;
  for (int f = 0; f < c.source.frameCount; ++f) {
    if (fromBack->editWeights[f] > 0) continue;
    const auto p = framePositions(fromBack->clip, f), q = framePositions(a, f), r = framePositions(afresh->clip, f);
    for (size_t j = 0; j < p.size(); ++j)
      keptMove = std::max(keptMove, length(p[j] - q[j])), freshMove = std::max(freshMove, length(r[j] - q[j]));
  }
  EXPECT_EQ(keptMove, 0.0) << "cm";
  EXPECT_GT(freshMove, 0.3) << "cm";

  // It restores only onto the segment it was refined from.
  EXPECT_FALSE(restoreSavedMotion(**read, subClip(c.source, 0, 30), c.roles, *opened, session->options).ok());
  SavedMotion otherSkeleton = **read;
  otherSkeleton.skeletonHash ^= 1;
  auto wrong = restoreSavedMotion(otherSkeleton, c.source, c.roles, *opened, session->options);
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().field, "motion.skeleton_hash");
}
