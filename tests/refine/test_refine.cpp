// Refinement on real clips: a segment of clip A refined to a sketch drawn
// from the projection of a different clip B (testsupport/refine_sketch.h).
#include <gtest/gtest.h>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "refine/fit_camera.h"
#include "refine/metrics.h"
#include "refine/redraw.h"
#include "refine/refine.h"
#include "testsupport/refine_sketch.h"
#include "../bump_stroke.h"
#include "refine_case.h"

using namespace ms;

namespace {

using Case = test::RefineCase;

Case makeCase(const std::string& a, const std::string& b, const std::vector<SketchJoint>& lines, double yaw) {
  return test::makeRefineCase(a, b, lines, yaw);
}

}  // namespace

TEST(Refine, InvalidInputsAreErrorsNamingTheField) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001", {SketchJoint::r_wrist}, -20);
  auto shortClip = refineSegment(subClip(c.source, 0, 1), c.roles, c.sketch, c.camera);
  ASSERT_FALSE(shortClip.ok());
  EXPECT_EQ(shortClip.error().field, "segment");

  SketchDocument onePoint = c.sketch;
  onePoint.trajectories[0].points.resize(1);
  auto r1 = refineSegment(c.source, c.roles, onePoint, c.camera);
  ASSERT_FALSE(r1.ok());
  EXPECT_EQ(r1.error().field, "trajectories[0].points");

  JointRoles noToes = c.roles;
  noToes.joint[int(SketchJoint::l_toe)] = -1;
  SketchDocument toeLine = c.sketch;
  toeLine.trajectories[0].joint = SketchJoint::l_toe;
  auto r2 = refineSegment(c.source, noToes, toeLine, c.camera);
  ASSERT_FALSE(r2.ok());
  EXPECT_EQ(r2.error().field, "trajectories[0].joint");

  SketchCamera flat = c.camera;
  flat.scale = 0;
  EXPECT_FALSE(refineSegment(c.source, c.roles, c.sketch, flat).ok());
  EXPECT_FALSE(refineMethodFromName("fastest").ok());
}

TEST(Refine, MatchesTheSketchKeepsBonesAndIsSmootherThanPerFrameIk) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001",
                    {SketchJoint::r_wrist, SketchJoint::l_wrist}, -20);
  RefineMetrics before = measureRefinement(c.source, c.source, c.roles, c.sketch, c.camera);
  ASSERT_GT(before.trajectoryErrorPx, 30);  // there is something to correct

  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(r.ok()) << r.error().str();
  const RefineMetrics& m = r->metrics;
  EXPECT_LT(m.initialErrorPx, 3.0);
  EXPECT_LT(m.closingErrorPx, 3.0);
  EXPECT_LT(m.trajectoryErrorPx, 5.0);
  EXPECT_LT(m.maxBoneLengthChange, 1e-6);
  EXPECT_EQ(r->clip.frameCount, c.source.frameCount);

  RefineOptions paper;
  paper.method = RefineMethod::PaperPerFrame;
  auto p = refineSegment(c.source, c.roles, c.sketch, c.camera, paper);
  ASSERT_TRUE(p.ok());
  EXPECT_GT(p->metrics.jitter, 3.0 * m.jitter) << "continuity " << m.jitter << " per-frame " << p->metrics.jitter;
  EXPECT_LT(m.footSkateCm, p->metrics.footSkateCm);
}

TEST(Refine, PlantedFeetDoNotSkate) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_kick_normal_001", "dataset-1_kick_normal_001", {SketchJoint::r_wrist}, 80);
  // Sketch from A's own segment with perturbed arms and legs.
  Clip perturbed = perturbJoints(c.source, c.roles, {SketchJoint::r_wrist, SketchJoint::r_ankle}, 12.0);
  c.sketch = sketchFromClip(perturbed, c.roles, c.camera, {SketchJoint::r_wrist, SketchJoint::r_ankle});
  FootContacts contacts = detectFootContacts(c.source, c.roles);
  int planted = 0;
  for (const auto& p : contacts.planted)
    for (char x : p) planted += x;
  ASSERT_GT(planted, 10);
  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->metrics.footSkateCm, r->metrics.sourceFootSkateCm + 0.1);
  EXPECT_LT(r->metrics.initialErrorPx, 3.0);
  EXPECT_LT(r->metrics.closingErrorPx, 3.0);
}

TEST(Refine, FittedCameraRecoversTheProjection) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_walk_normal_001", "dataset-1_walk_normal_001", {}, 35);
  // Sketch of the source itself: the fit must find the camera that drew it.
  c.sketch = sketchFromClip(c.source, c.roles, c.camera, {});
  auto fit = fitSketchCamera(c.source, c.roles, c.sketch);
  ASSERT_TRUE(fit.ok()) << fit.error().str();
  EXPECT_LT(fit->rmsPx, 1.0);
  EXPECT_NEAR(fit->camera.scale, c.camera.scale, 0.01 * c.camera.scale);
  EXPECT_NEAR(fit->yawDegrees, 35, 0.5);
  EXPECT_NEAR(fit->elevationDegrees, 5, 0.5);
  SketchDocument empty;
  EXPECT_FALSE(fitSketchCamera(c.source, c.roles, empty).ok());
}

TEST(Refine, FittedCameraTakesItsScaleFromTheTPose) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_walk_normal_001", "dataset-1_walk_normal_001", {}, 35);
  c.sketch = sketchFromClip(c.source, c.roles, c.camera, {});
  // The closing figure drawn three figure heights farther on than the
  // segment travels (a sketch of a much faster run): no one camera maps both
  // figures, and a scale fitted to them stretches to cover the extra travel.
  for (auto& j : c.sketch.closing.joints)
    if (j) j->x += 3000;
  CameraFitOptions fitted;
  fitted.scaleFromTPose = false;
  auto loose = fitSketchCamera(c.source, c.roles, c.sketch, fitted);
  auto fromTPose = fitSketchCamera(c.source, c.roles, c.sketch);
  ASSERT_TRUE(loose.ok() && fromTPose.ok());
  EXPECT_GT(loose->camera.scale, 1.5 * c.camera.scale);
  // The T-pose's scale: its drawn bones over the rest pose's.
  const std::vector<double> rest = restBoneLengths(*c.source.skeleton, c.roles);
  double drawn = 0, world = 0;
  for (size_t b = 0; b < sketchBones().size(); ++b) {
    auto [x, y] = sketchBones()[b];
    if (rest[b] > 0 && c.sketch.tpose.has(x) && c.sketch.tpose.has(y))
      drawn += length(c.sketch.tpose.at(y) - c.sketch.tpose.at(x)), world += rest[b];
  }
  const double tposeScale = drawn / world;
  EXPECT_NEAR(tposeScale, c.camera.scale, 0.03 * c.camera.scale);
  EXPECT_NEAR(fromTPose->camera.scale, 1.15 * tposeScale, 0.01 * c.camera.scale);
  // Without a T-pose the scale is fitted.
  c.sketch.tpose = Figure{};
  auto noTPose = fitSketchCamera(c.source, c.roles, c.sketch);
  ASSERT_TRUE(noTPose.ok());
  EXPECT_NEAR(noTPose->camera.scale, loose->camera.scale, 1e-9 * c.camera.scale);
}

TEST(Refine, FootContactsAlternateInAWalk) {
  MS_REQUIRE_SHARED_DATA();
  auto a = loadBvhClip(ms::test::sharedDataDir() + "/dataset-1_walk_normal_001.bvh");
  ASSERT_TRUE(a.ok());
  JointRoles roles = *mapJointRoles(*a->skeleton);
  FootContacts c = detectFootContacts(*a, roles);
  ASSERT_GE(c.joints.size(), 2u);
  int left = 0, right = 0, both = 0;
  for (int f = 0; f < a->frameCount; ++f) {
    left += c.planted[0][f], right += c.planted[1][f];
    both += c.planted[0][f] && c.planted[1][f];
  }
  EXPECT_GT(left, a->frameCount / 5);
  EXPECT_GT(right, a->frameCount / 5);
  EXPECT_LT(both, std::min(left, right));  // a walk has single-support phases
}

TEST(Refine, RedrawingChangesTheMotionAndUndoRestoresIt) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001", {SketchJoint::r_wrist}, -20);
  auto s = startEditSession(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(s.ok());
  Clip before = s->current.result.clip;
  // Overdraw the middle third of the wrist line 60 px higher.
  const auto& pts = c.sketch.trajectories[0].points;
  std::vector<InkPoint> stroke;
  for (size_t i = pts.size() / 3; i <= 2 * pts.size() / 3; ++i) {
    InkPoint p = pts[i];
    double w = std::sin(M_PI * (i - pts.size() / 3.0) / (pts.size() / 3.0));
    p.y -= 60 * w;
    stroke.push_back(p);
  }
  ASSERT_FALSE(overdrawTrajectory(*s, 0, stroke).has_value());
  EXPECT_EQ(s->undoStack.size(), 1u);
  EXPECT_LT(s->current.result.metrics.trajectoryErrorPx, 5.0);
  double moved = 0;
  for (int f = 0; f < before.frameCount; ++f)
    for (int j = 0; j < before.jointCount(); ++j)
      moved = std::max(moved, angle(conjugate(before.rotation(f, j)) * s->current.result.clip.rotation(f, j)));
  EXPECT_GT(moved, 0.05);

  ASSERT_FALSE(dragFigureJoint(*s, EditedFigure::Closing, SketchJoint::l_wrist,
                               s->current.sketch.closing.at(SketchJoint::l_wrist) + Vec2{15, -10})
                   .has_value());
  EXPECT_LT(s->current.result.metrics.closingErrorPx, 3.0);
  EXPECT_TRUE(undoEdit(*s));
  EXPECT_TRUE(undoEdit(*s));
  EXPECT_FALSE(undoEdit(*s));
  for (int f = 0; f < before.frameCount; ++f)
    for (int j = 0; j < before.jointCount(); ++j)
      EXPECT_EQ(dot(before.rotation(f, j), s->current.result.clip.rotation(f, j)),
                dot(before.rotation(f, j), before.rotation(f, j)));

  EXPECT_TRUE(overdrawTrajectory(*s, 5, stroke).has_value());
  EXPECT_TRUE(redrawTrajectory(*s, 0, {}).has_value());
  EXPECT_TRUE(s->undoStack.empty());
}

TEST(Refine, AnOverdrawLeavesTheMotionAwayFromItAsItWas) {
  MS_REQUIRE_SHARED_DATA();
  // The bye's wrist line (91 px), its middle third overdrawn 30 px higher.
  // The source's wrist moves slowly for most of the segment and crosses most
  // of the line in its last 8 frames.
  Case c = makeCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001", {SketchJoint::r_wrist}, -20);
  const auto& pts = c.sketch.trajectories[0].points;
  std::vector<InkPoint> stroke;
  for (size_t i = pts.size() / 3; i <= 2 * pts.size() / 3; ++i) {
    InkPoint p = pts[i];
    p.y -= 30 * std::sin(M_PI * (i - pts.size() / 3.0) / (pts.size() / 3.0));
    stroke.push_back(p);
  }
  // Three ways: the default (the lines' timing and the motion kept where the
  // edit left them alone), the timing alone, and everything afresh.
  auto kept = startEditSession(c.source, c.roles, c.sketch, c.camera);
  auto timing = startEditSession(c.source, c.roles, c.sketch, c.camera);
  auto fresh = startEditSession(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(kept.ok() && timing.ok() && fresh.ok());
  timing->edit.keepMotion = false;
  fresh->edit.keepLineTiming = false;
  // The frames exactly as they were along the line (the pace's ease into the
  // re-timed part is asked of Redraw.ThePaceEasesIntoTheRetimedPart).
  kept->edit.timingEaseFrames = timing->edit.timingEaseFrames = 0;
  for (EditSession* e : {&*kept, &*timing, &*fresh}) ASSERT_FALSE(overdrawTrajectory(*e, 0, stroke).has_value());
  const LineTime& was = kept->undoStack.back().result.lineTimes[0];
  const LineTime& now = kept->current.result.lineTimes[0];
  ASSERT_EQ(was.arc.size(), now.arc.size());
  ASSERT_EQ(was.fromLast, now.fromLast);
  // The frames on the line's untouched start keep their places along it.
  double startEnd = 0;
  for (size_t i = 1; i < pts.size() / 3; ++i) startEnd += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  int onStart = 0;
  while (onStart < int(was.arc.size()) && was.arc[onStart] <= startEnd) ++onStart;
  ASSERT_GT(onStart, 20);
  int keptFrames = 0;
  while (keptFrames < int(now.arc.size()) && now.arc[keptFrames] == was.arc[keptFrames]) ++keptFrames;
  EXPECT_GE(keptFrames, onStart - 8) << "the frames next to the detour may give it time, no more";
  // Away from the detour: the default keeps the motion as it was, exactly;
  // the timing alone moves it a little (the continuity solve's smooth spread
  // of the change), afresh it moves more.
  auto largestMove = [&](const Clip& a, const Clip& b, int from, int to) {
    double m = 0;
    for (int f = from; f < to; ++f) {
      const auto pa = framePositions(a, f), pb = framePositions(b, f);
      for (size_t j = 0; j < pa.size(); ++j) m = std::max(m, length(pa[j] - pb[j]));
    }
    return m;
  };
  auto moved = [&](const EditSession& e, int from, int to) {
    return largestMove(e.undoStack.back().result.clip, e.current.result.clip, from, to);
  };
  const int fade = kept->edit.fadeFrames, n = c.source.frameCount;
  ASSERT_GT(keptFrames - fade, 10);
  EXPECT_EQ(moved(*kept, 0, keptFrames - fade), 0.0);
  const int away = keptFrames - 6;
  // (Measured: 0.20 cm with the timing alone, 2.40 cm afresh, over frames 0..46.)
  EXPECT_LT(moved(*timing, 0, away), 0.5) << "cm";
  EXPECT_LT(moved(*timing, 0, away), 0.25 * moved(*fresh, 0, away)) << "cm";
  // Where the line was re-timed, the default is the refinement under the kept timing.
  const LineTime carried =
      carryLineTime(pts, was, kept->current.sketch.trajectories[0].points);
  ASSERT_EQ(int(carried.arc.size()), n);
  int retimed = 0;
  for (int f = 0; f < n; ++f) {
    if (std::isfinite(carried.arc[f])) continue;
    ++retimed;
    EXPECT_LT(largestMove(kept->current.result.clip, timing->current.result.clip, f, f + 1), 1e-9) << f;
  }
  EXPECT_GE(retimed, 3);
  // (The source crosses that part in 3 frames: the wrist rises 0.73 cm there.)
  EXPECT_GT(moved(*kept, keptFrames, n), 0.3) << "cm: the wrist follows the detour";
  EXPECT_LT(kept->current.result.metrics.trajectoryErrorPx, 5.0) << "the new line is followed";
  EXPECT_LT(kept->current.result.metrics.trajectoryErrorPx, fresh->current.result.metrics.trajectoryErrorPx + 1.0);
  EXPECT_LT(kept->current.result.metrics.jitter, 1.5 * kept->current.result.metrics.sourceJitter);
  // The weights say the same: none on the kept start, all on the re-timed frames.
  const std::vector<double>& w = kept->current.result.editWeights;
  ASSERT_EQ(int(w.size()), n);
  for (int f = 0; f < keptFrames - fade; ++f) EXPECT_EQ(w[f], 0.0) << f;
  for (int f = 0; f < n; ++f) {
    if (!std::isfinite(carried.arc[f])) {
      EXPECT_EQ(w[f], 1.0) << f;
    }
  }
  // A line redrawn whole (no point in common) is timed afresh: every frame changes.
  std::vector<InkPoint> redrawn = pts;
  for (InkPoint& p : redrawn) p.y += 4;
  ASSERT_FALSE(redrawTrajectory(*kept, 0, redrawn).has_value());
  ASSERT_EQ(int(kept->current.result.editWeights.size()), n);
  for (double x : kept->current.result.editWeights) EXPECT_EQ(x, 1.0);
  // A moved figure joint changes the end pose through the whole segment: nothing kept.
  ASSERT_FALSE(dragFigureJoint(*kept, EditedFigure::Closing, SketchJoint::r_wrist,
                               kept->current.sketch.closing.at(SketchJoint::r_wrist) + Vec2{0, -10})
                   .has_value());
  EXPECT_TRUE(kept->current.result.editWeights.empty());
}

TEST(Refine, MovablePlantsFollowAnAnkleLineWithoutSkating) {
  MS_REQUIRE_SHARED_DATA();
  // Kick: the source's right foot is planted for part of the segment while
  // the drawn ankle line (from the perturbed leg) asks it to stand elsewhere.
  Case c = makeCase("dataset-1_kick_normal_001", "dataset-1_kick_normal_001", {SketchJoint::r_ankle}, 80);
  Clip perturbed = perturbJoints(c.source, c.roles, {SketchJoint::r_wrist, SketchJoint::r_ankle}, 12.0);
  c.sketch = sketchFromClip(perturbed, c.roles, c.camera, {SketchJoint::r_ankle, SketchJoint::r_wrist});
  RefineOptions movable, pinned;
  pinned.movablePlants = false;
  auto m = refineSegment(c.source, c.roles, c.sketch, c.camera, movable);
  auto p = refineSegment(c.source, c.roles, c.sketch, c.camera, pinned);
  ASSERT_TRUE(m.ok() && p.ok());
  EXPECT_LT(m->metrics.trajectoryErrorPx, 0.6 * p->metrics.trajectoryErrorPx)
      << "movable " << m->metrics.trajectoryErrorPx << " pinned " << p->metrics.trajectoryErrorPx;
  EXPECT_LT(m->metrics.footSkateCm, m->metrics.sourceFootSkateCm + 0.1);
  EXPECT_LT(m->metrics.jitter, 1.5 * m->metrics.sourceJitter);
}

TEST(Refine, EveryMethodIsSelectableAndTheSplineSolveIsSmootherThanPerFrameIk) {
  MS_REQUIRE_SHARED_DATA();
  Case c = makeCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001",
                    {SketchJoint::r_wrist, SketchJoint::l_wrist}, -20);
  for (const char* name : {"continuity", "continuity-frames", "paper-perframe"}) {
    auto method = refineMethodFromName(name);
    ASSERT_TRUE(method.ok()) << name;
    EXPECT_STREQ(refineMethodName(*method), name);
  }
  RefineOptions frames, paper;
  frames.method = RefineMethod::ContinuityFrames;
  paper.method = RefineMethod::PaperPerFrame;
  auto s = refineSegment(c.source, c.roles, c.sketch, c.camera);
  auto f = refineSegment(c.source, c.roles, c.sketch, c.camera, frames);
  auto q = refineSegment(c.source, c.roles, c.sketch, c.camera, paper);
  ASSERT_TRUE(s.ok() && f.ok() && q.ok());
  // The spline and the all-frames solve reach the drawn lines with jitter
  // near the source's. Under the arc-fraction line timing the spline was the
  // smoother; under the minimum-jerk timing (refine/line_timing.h) both
  // follow smoother targets and the all-frames solve measured 0.0249 cm/f^3
  // against the spline's 0.0267 (source 0.0192). On the cleaned-up segment
  // (RefineOptions::sourceLowPassHz, default 6 Hz) 0.0174 against 0.0197: both
  // are now below the source's and the all-frames solve gains more. The
  // spline stays within 15%.
  EXPECT_LT(s->metrics.trajectoryErrorPx, 5.0);
  EXPECT_LT(f->metrics.trajectoryErrorPx, 5.0);
  EXPECT_LT(s->metrics.jitter, 1.5 * s->metrics.sourceJitter);
  EXPECT_LT(f->metrics.jitter, 1.5 * f->metrics.sourceJitter);
  EXPECT_LT(s->metrics.jitter, 1.15 * f->metrics.jitter);
  EXPECT_GT(q->metrics.jitter, 3.0 * s->metrics.jitter);
  // The previous blend (refine/blend.h) on the same case: 0.0238 and 0.0229.
  RefineOptions local;
  local.blendSpace = BlendSpace::Local;
  auto sl = refineSegment(c.source, c.roles, c.sketch, c.camera, local);
  ASSERT_TRUE(sl.ok());
  EXPECT_LT(sl->metrics.trajectoryErrorPx, 5.0);
  EXPECT_LT(sl->metrics.jitter, 1.5 * sl->metrics.sourceJitter);
}

TEST(Refine, AFootLineDrawnMovingAcrossAPlantIsFollowedAndAFootWithoutALineStaysPlanted) {
  MS_REQUIRE_SHARED_DATA();
  // Slash: in the source both feet are planted over the whole segment (runs
  // touching both ends, so a plant cannot move); the sketch, from another
  // slash, draws the right ankle moving. The left foot has no line.
  Case c = makeCase("dataset-1_slash_normal_001", "dataset-1_slash_normal_002", {SketchJoint::r_ankle}, 45);
  const FootContacts contacts = detectFootContacts(c.source, c.roles);
  int leftPlanted = 0, rightPlanted = 0;
  for (size_t k = 0; k < contacts.joints.size(); ++k)
    for (char p : contacts.planted[k]) {
      if (contacts.joints[k] == c.roles[SketchJoint::l_ankle]) leftPlanted += p;
      if (contacts.joints[k] == c.roles[SketchJoint::r_ankle]) rightPlanted += p;
    }
  ASSERT_GT(leftPlanted, 30);
  ASSERT_GT(rightPlanted, 30);

  RefineOptions intent, plantWins;
  plantWins.drawnFeetOverridePlants = false;
  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera, intent);
  auto old = refineSegment(c.source, c.roles, c.sketch, c.camera, plantWins);
  ASSERT_TRUE(r.ok() && old.ok());
  // The right foot follows its line (with the plant kept it stays ~110 px off)...
  EXPECT_LT(r->metrics.trajectoryErrorPx, 10.0) << "plant kept against the line: " << old->metrics.trajectoryErrorPx;
  EXPECT_LT(r->metrics.trajectoryErrorPx, 0.2 * old->metrics.trajectoryErrorPx);
  EXPECT_LT(r->metrics.initialErrorPx, 3.0);
  EXPECT_LT(r->metrics.closingErrorPx, 3.0);
  // The left foot has no line; the closing figure (the other slash ends a
  // lunge ~1 m on) puts it 70 cm from where frame 0 has it, so its
  // whole-segment plant is split (RefineOptions::endPlantGapCm): each end
  // keeps a plant, the foot steps in the middle third. One plant anchored at
  // frame 0 made the foot jump ~50 cm over the last two frames (kept-plant
  // skate 2.1 cm/frame, jitter 11.5x the source's).
  EXPECT_LT(r->metrics.keptPlantSkateCm, 0.3);
  EXPECT_LT(r->metrics.jitter, 5.0 * r->metrics.sourceJitter);
  RefineOptions unsplit;
  unsplit.endPlantGapCm = 0;
  auto u = refineSegment(c.source, c.roles, c.sketch, c.camera, unsplit);
  ASSERT_TRUE(u.ok());
  // Unsplit, the one plant would glide the 70 cm from one end's position to
  // the other's over the segment (detail/trajectory_solve.h, runPlantAt; it
  // used to jump there in the last frames): skating the split removes.
  EXPECT_GT(u->metrics.keptPlantSkateCm, 1.0);

  // Kick, right ankle line from the perturbed leg: under the previous,
  // constant rule (4 cm) the line is still enough over the ankle's runs and
  // moves by less than the pivot slack over the toe's, so every run stays a
  // plant and none skates. (The default rule sees the clean line drift 1-2.5
  // cm over two runs and drops them: tests/refine/test_foot_intent.cpp.)
  Case k = makeCase("dataset-1_kick_normal_001", "dataset-1_kick_normal_001", {SketchJoint::r_ankle}, 80);
  Clip perturbed = perturbJoints(k.source, k.roles, {SketchJoint::r_wrist, SketchJoint::r_ankle}, 12.0);
  k.sketch = sketchFromClip(perturbed, k.roles, k.camera, {SketchJoint::r_ankle, SketchJoint::r_wrist});
  RefineOptions constantRule;
  constantRule.drawnFootStillness = FootStillnessRule::ConstantCm;
  auto kr = refineSegment(k.source, k.roles, k.sketch, k.camera, constantRule);
  ASSERT_TRUE(kr.ok());
  EXPECT_DOUBLE_EQ(kr->metrics.sourceKeptPlantSkateCm, kr->metrics.sourceFootSkateCm);  // nothing dropped
  EXPECT_LT(kr->metrics.keptPlantSkateCm, kr->metrics.sourceKeptPlantSkateCm + 0.1);
  EXPECT_LT(kr->metrics.trajectoryErrorPx, 10.0);
  auto kn = refineSegment(k.source, k.roles, k.sketch, k.camera, intent);
  ASSERT_TRUE(kn.ok());
  EXPECT_LT(kn->metrics.keptPlantSkateCm, kn->metrics.sourceKeptPlantSkateCm + 0.1);
  EXPECT_LT(kn->metrics.trajectoryErrorPx, kr->metrics.trajectoryErrorPx);
}

TEST(Refine, AFootPlantedOverTheWholeSegmentMeetsBothEndPosesWithoutAPop) {
  MS_REQUIRE_SHARED_DATA();
  // A wave: both feet planted from the first frame to the last. The adjusted
  // end poses put each foot about 1 cm apart (under the 2 cm that would split
  // the plant). The plant moves between the two smoothly; holding the first
  // end's position made the foot jump the whole gap into the last frame, and
  // the feet jitter 6-12x the source's.
  Case c = makeCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001",
                    {SketchJoint::r_wrist, SketchJoint::l_wrist}, -20);
  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(r.ok());
  const int n = r->clip.frameCount;
  const std::vector<double> js = jointJitter(c.source), jr = jointJitter(r->clip);
  for (SketchJoint foot : {SketchJoint::l_ankle, SketchJoint::r_ankle}) {
    const int j = c.roles[foot];
    const double gap = length(framePositions(r->clip, n - 1)[j] - framePositions(r->clip, 0)[j]);
    double largestStep = 0;
    for (int f = 1; f < n; ++f)
      largestStep = std::max(largestStep, length(framePositions(r->clip, f)[j] - framePositions(r->clip, f - 1)[j]));
    EXPECT_GT(gap, 0.5) << sketchJointName(foot);  // what the plant must cross
    EXPECT_LT(largestStep, 0.25 * gap) << sketchJointName(foot);
    EXPECT_LT(jr[j], 2.0 * js[j]) << sketchJointName(foot);
  }
  EXPECT_LT(r->metrics.jitter, 1.5 * r->metrics.sourceJitter);
}

TEST(Refine, FusedPostureBlocksSolveTheSameObjectiveAsOneBlockPerTerm) {
  MS_REQUIRE_SHARED_DATA();
  // Punch's closing figure (from another punch) is far from the source pose.
  Case c = makeCase("dataset-1_punch_normal_001", "dataset-1_punch_normal_002", {}, 30);
  const int last = c.source.frameCount - 1;
  for (double joint : {1.0, 0.0}) {  // with the joint term, and the paper's term alone
    PostureOptions fused, perTerm;
    fused.joint = perTerm.joint = joint;
    perTerm.fusedChains = false;
    Clip a = c.source, b = c.source;
    PostureReport ra = adjustPosture(a, last, c.roles, c.sketch.closing, c.camera, fused);
    PostureReport rb = adjustPosture(b, last, c.roles, c.sketch.closing, c.camera, perTerm);
    ASSERT_GT(ra.errorBeforePx, 20.0);
    if (joint > 0) {
      EXPECT_LT(ra.errorAfterPx, 3.0);
    }
    EXPECT_NEAR(ra.errorAfterPx, rb.errorAfterPx, 1e-3) << "joint weight " << joint;
    double worst = 0;
    for (int j = 0; j < a.jointCount(); ++j)
      worst = std::max(worst, angle(conjugate(a.rotation(last, j)) * b.rotation(last, j)));
    EXPECT_LT(worst, 1e-4) << "joint weight " << joint;
  }
}

TEST(Refine, AnEditFadesWhereTheTwoMotionsReachTheLineAlike) {
  MS_REQUIRE_SHARED_DATA();
  // A dash, both its lines overdrawn by turns (bumps of 25 px up and down on
  // parts of their first two thirds). After a few edits the shown motion
  // and a new refinement reach the wrist's line through different postures
  // (back and arm 30-70 degrees apart): faded joint by joint beside the
  // re-timed frames, the wrist leaves its line by tens of pixels.
  Case c = makeCase("dataset-1_dash_active_001", "dataset-1_dash_happy_001",
                    {SketchJoint::r_wrist, SketchJoint::l_ankle}, 30);
  auto moved = startEditSession(c.source, c.roles, c.sketch, c.camera);
  auto beside = startEditSession(c.source, c.roles, c.sketch, c.camera);
  ASSERT_TRUE(moved.ok() && beside.ok());
  beside->edit.fadeTolerancePx = 0;  // the fade stays beside the re-timed frames
  double worstMoved = 0, worstBeside = 0, linesMoved = 0, linesBeside = 0;  // the largest over the edits
  for (int k = 0; k < 8; ++k) {
    for (EditSession* s : {&*moved, &*beside}) {
      const std::vector<InkPoint> stroke = test::bumpStroke(
          s->current.sketch.trajectories[k % 2].points, 0.2 + 0.07 * (k % 3), 0.5 + 0.1 * (k % 2), k % 2 ? -25 : 25);
      ASSERT_FALSE(overdrawTrajectory(*s, k % 2, stroke).has_value());
      // On the fade's frames, the wrist as faded against between the two
      // motions' wrists (the shown one before, the new refinement).
      const EditState& before = s->undoStack.back();
      RefineCall call;
      call.keptLineTimes = carryLineTimes(before.sketch, before.result.lineTimes, s->current.sketch);
      auto fresh = refineSegment(c.source, c.roles, s->current.sketch, c.camera, {}, call);
      ASSERT_TRUE(fresh.ok());
      const std::vector<double>& w = s->current.result.editWeights;
      ASSERT_EQ(int(w.size()), c.source.frameCount);
      const int wrist = c.roles[SketchJoint::r_wrist];
      const SketchCamera& cam = s->current.result.camera;
      double worst = 0;
      for (int f = 0; f < c.source.frameCount; ++f) {
        if (w[f] <= 0 || w[f] >= 1) continue;
        const Vec2 a = cam.project(framePositions(before.result.clip, f)[wrist]);
        const Vec2 b = cam.project(framePositions(fresh->clip, f)[wrist]);
        const Vec2 p = cam.project(framePositions(s->current.result.clip, f)[wrist]);
        worst = std::max(worst, length(p - (a + (b - a) * w[f])));
      }
      (s == &*moved ? worstMoved : worstBeside) = std::max(s == &*moved ? worstMoved : worstBeside, worst);
      double& lines = s == &*moved ? linesMoved : linesBeside;
      lines = std::max(lines, s->current.result.metrics.trajectoryErrorPx);
    }
  }
  // (Measured: the wrist strayed up to 170 px from between them beside the
  // re-timed frames, at most 2.9 px with the fade moved outward; the lines
  // at worst 27.7 px from the sketch against 7.9.)
  EXPECT_GT(worstBeside, 30.0) << "px";
  EXPECT_LE(worstMoved, moved->edit.fadeTolerancePx) << "px";
  EXPECT_LT(linesMoved, 0.7 * linesBeside) << "px";
  EXPECT_LT(moved->current.result.metrics.jitter, 1.05 * beside->current.result.metrics.jitter);
}
