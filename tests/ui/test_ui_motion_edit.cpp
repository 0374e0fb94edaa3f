// Editing an applied motion by redrawing, headless: how a pen-up stroke on
// the trajectory layer changes the document, one undo step per eraser drag,
// result thumbnails, and (with the shared data) apply -> overdraw -> the
// motion changes -> undo restores it exactly -> redo.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "../bump_stroke.h"
#include "../sketch_strokes.h"
#include "../test_util.h"
#include "bench/artist_sketch.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "motion/mirror.h"
#include "refine/redraw.h"
#include "refine/refine.h"
#include "refine/saved_motion.h"
#include "sketch/layout_reading.h"
#include "testsupport/refine_sketch.h"
#include "ui/commands.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;

namespace {
using ms::test::polyline;

void drawStroke(AppState& s, const std::vector<InkPoint>& pts) {
  beginStroke(s, {pts[0].x, pts[0].y}, 0, 1, 0, 0);
  for (size_t i = 1; i < pts.size(); ++i) extendStroke(s, {pts[i].x, pts[i].y}, 0.01 * i, 1, 0, 0);
  endStroke(s);
}

using ms::test::shownRange;
using ms::test::waitForRefinement;

// Opens a new library of the given shared clips (names without .bvh) in
// `s`, in the test folder `name`. Returns the folder, or an empty path when
// the library did not open with all of the clips and their joint roles.
std::filesystem::path openClips(AppState& s, const std::string& name, const std::vector<std::string>& clips) {
  auto dir = ms::test::tempDir(name);
  std::string db = (dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    EXPECT_TRUE(lib.ok());
    if (!lib.ok()) return {};
    std::vector<std::string> paths;
    for (const auto& c : clips) paths.push_back(ms::test::sharedDataDir() + "/" + c + ".bvh");
    (*lib)->import(paths);
  }
  openLibrary(s, db);
  if (s.clips.size() != clips.size() || !s.roles) return {};
  return dir;
}

// Saves `s` as `name` in `dir` and opens that file in `t` on the same library,
// unsmoothed as the tests refine; true once `t` shows the motion it saved.
bool savedAndReopened(AppState& s, AppState& t, const std::filesystem::path& dir, const std::string& name) {
  const std::string path = (dir / name).string();
  if (!saveDocument(s, path)) return false;
  t.smoothing = 0;
  openLibrary(t, (dir / "lib.sqlite").string());
  if (!openDocument(t, path)) return false;
  updateMotionEdit(t);
  EXPECT_TRUE(motionApplied(t)) << (t.messages.empty() ? "" : t.messages.back().text);
  return motionApplied(t);
}

// Frames a..b of the first clip, drawn as a perfect artist would (the line
// of `wrist`, by default the right) through a camera turned by `yaw` with a
// `height` px figure, chosen as a Find-motion result and applied; true once
// refined.
struct AppliedWave {
  Clip segment;
  SketchCamera cam;
};
// With `style`, drawn in those proportions (bench/artist_sketch.h) by a loose hand, as people draw.
bool applyWristSketch(AppState& s, int a, int b, double yaw, double height, AppliedWave& out,
                      SketchJoint wrist = SketchJoint::r_wrist, const bench::ArtistStyle* style = nullptr) {
  out.segment = subClip(s.clips[0], a, b);
  out.cam = cameraForClip(out.segment, 0, yaw, 5, height);
  const Clip drawn = style ? bench::withArtistProportions(out.segment, *s.roles, *style) : out.segment;
  s.doc = sketchFromClip(drawn, *s.roles, out.cam, {wrist});
  std::mt19937 rng(35);  // a loose hand: every drawn bone up to 8% off, joints 4 px off
  if (style)
    for (Figure* f : {&s.doc.tpose, &s.doc.initial, &s.doc.closing}) addFigureNoise(*f, rng, 0.08, 4.0);
  s.smoothing = 0;
  s.results = {ResultRow{0, a, b, 0.0, out.cam}};
  chooseResult(s, 0);
  return applyChosenResult(s) && waitForRefinement(s);
}
}  // namespace

TEST(UiMotionEdit, StrokesOverALineOverdrawItFromItsStartRedrawItElseAreNew) {
  SketchDocument doc;
  doc.trajectories.push_back({SketchJoint::l_wrist, polyline({{100, 100}, {500, 100}}, 40), ""});
  // Leaves the line at x=200, bulges down to y=200, rejoins at x=400.
  auto bump = polyline({{200, 104}, {300, 200}, {400, 97}}, 10);
  TrajectoryStrokeEdit e = classifyTrajectoryStroke(doc, bump, 20);
  ASSERT_EQ(e.kind, TrajectoryStrokeEdit::overdraw);
  EXPECT_EQ(e.trajectory, 0);
  // 10 line points before x=200, the 21 stroke points, 10 after x=400.
  EXPECT_EQ(e.points.size(), 10u + bump.size() + 10u);
  EXPECT_DOUBLE_EQ(e.points.front().x, 100);
  EXPECT_DOUBLE_EQ(e.points.back().x, 500);
  double maxY = 0;
  for (auto& p : e.points) maxY = std::max(maxY, p.y);
  EXPECT_DOUBLE_EQ(maxY, 200);
  // Drawn against the line's direction, the part is turned round.
  std::vector<InkPoint> back(bump.rbegin(), bump.rend());
  TrajectoryStrokeEdit r = classifyTrajectoryStroke(doc, back, 20);
  ASSERT_EQ(r.kind, TrajectoryStrokeEdit::overdraw);
  EXPECT_DOUBLE_EQ(r.points.front().x, 100);
  EXPECT_DOUBLE_EQ(r.points.back().x, 500);
  // From the line's start away from it: the line is drawn anew.
  auto fresh = polyline({{102, 98}, {300, 400}}, 20);
  TrajectoryStrokeEdit d = classifyTrajectoryStroke(doc, fresh, 20);
  ASSERT_EQ(d.kind, TrajectoryStrokeEdit::redraw);
  EXPECT_EQ(d.points.size(), fresh.size());
  // Far from every line: a new line.
  EXPECT_EQ(classifyTrajectoryStroke(doc, polyline({{800, 800}, {900, 700}}, 5), 20).kind,
            TrajectoryStrokeEdit::newLine);
  // Both ends at the same line point is no overdraw (and not from its start either).
  EXPECT_EQ(classifyTrajectoryStroke(doc, polyline({{300, 100}, {300, 300}, {301, 101}}, 5), 20).kind,
            TrajectoryStrokeEdit::newLine);
}

TEST(UiMotionEdit, OneUndoStepPerEraserDrag) {
  AppState s;
  s.smoothing = 0;
  setLayer(s, Layer::initial);
  for (double y : {100.0, 200.0, 300.0}) drawStroke(s, polyline({{100, y}, {400, y}}, 10));
  ASSERT_EQ(s.doc.initial.strokes.size(), 3u);
  beginErase(s);  // one drag across all three strokes
  for (double y = 90; y <= 310; y += 5) eraseAt(s, {250, y}, 4);
  EXPECT_TRUE(s.doc.initial.strokes.empty());
  EXPECT_EQ(s.history.undoLabel(), "Erase");
  undo(s);
  EXPECT_EQ(s.doc.initial.strokes.size(), 3u) << "one undo brings back everything the drag erased";
  // Two drags are two steps.
  beginErase(s);
  eraseAt(s, {250, 100}, 4);
  beginErase(s);
  eraseAt(s, {250, 200}, 4);
  EXPECT_EQ(s.doc.initial.strokes.size(), 1u);
  undo(s);
  EXPECT_EQ(s.doc.initial.strokes.size(), 2u);
}

namespace {
// Frames 20..79 of bye_normal_001 as a perfect artist would draw them (the
// left wrist's line, 700 px figure, yaw 25), applied and refined once.
struct AppliedBye {
  std::filesystem::path dir;
  int a = 20, b = 79;
  int J = 0;
  AppliedWave wave;
};
bool applyByeSketch(AppState& s, const std::string& folder, AppliedBye& out,
                    const bench::ArtistStyle* style = nullptr) {
  out.dir = openClips(s, folder, {"dataset-1_bye_normal_001"});
  if (out.dir.empty()) return false;
  out.J = s.clips[0].jointCount();
  if (!applyWristSketch(s, out.a, out.b, 25, 700, out.wave, SketchJoint::l_wrist, style)) return false;
  s.canvas.canvasSize = {s.doc.canvasWidth, s.doc.canvasHeight};
  s.canvas.panelSize = s.canvas.canvasSize * (1 / 0.94);  // 1 screen pixel per canvas pixel
  return true;
}
}  // namespace

TEST(UiMotionEdit, AnOverdrawRefinesTheMotionAndUndoRedoSwapItBackAtOnce) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  AppliedBye w;
  ASSERT_TRUE(applyByeSketch(s, "ui-motion-edit-overdraw", w));
  EXPECT_EQ(s.layer, Layer::trajectories);
  ASSERT_EQ(motionEditInfo(s).refinements, 1);
  EXPECT_LT(motionEditInfo(s).trajectoryErrorPx, 10);
  std::vector<float> before = shownRange(s);
  const double firstMs = motionEditInfo(s).lastRefineMs;

  // Overdraw the middle of the wrist line, 120 px higher.
  const auto line = s.doc.trajectories[0].points;
  ASSERT_GE(line.size(), 40u);
  size_t i0 = line.size() / 4, i1 = 3 * line.size() / 4;
  std::vector<InkPoint> stroke;
  for (size_t i = i0; i <= i1; ++i) {
    double u = double(i - i0) / double(i1 - i0);
    stroke.push_back({line[i].x, line[i].y - 120 * std::sin(M_PI * u), 0, 1, 0, 0});
  }
  drawStroke(s, stroke);
  ASSERT_EQ(s.doc.trajectories.size(), 1u) << "an overdraw edits the line, it adds none";
  EXPECT_EQ(s.history.undoLabel(), "Overdraw line");
  std::uint64_t editedKey = refinementKey(s.doc);
  updateMotionEdit(s);
  EXPECT_TRUE(motionRefining(s)) << "the edit starts a refinement on the worker";
  ASSERT_TRUE(waitForRefinement(s));
  std::vector<float> after = shownRange(s);
  ASSERT_EQ(after.size(), before.size());
  // The wrist rose in the middle of the motion (y up, cm).
  int wrist = (*s.roles)[SketchJoint::l_wrist], mid = (w.b - w.a) / 2;
  double rise = after[(size_t(mid) * w.J + wrist) * 3 + 1] - before[(size_t(mid) * w.J + wrist) * 3 + 1];
  EXPECT_GT(rise, 5) << "the refined wrist follows the raised line";

  // Undo: the previous line and, at once, its motion.
  undo(s);
  updateMotionEdit(s);
  EXPECT_FALSE(motionRefining(s)) << "the previous motion is kept, not refined again";
  EXPECT_EQ(shownRange(s), before);
  EXPECT_EQ(motionEditInfo(s).lastRefineMs, firstMs) << "step 5 says the shown motion's own refining time";
  EXPECT_EQ(s.doc.trajectories[0].points.size(), line.size());
  redo(s);
  updateMotionEdit(s);
  EXPECT_FALSE(motionRefining(s));
  EXPECT_EQ(refinementKey(s.doc), editedKey);
  EXPECT_EQ(shownRange(s), after);
}

// Applied, a line overdrawn, the edit undone, saved and opened again: the
// same motion with the same numbers each time. Drawn as a projection of the
// skeleton, or in an artist's own proportions (its lines read on the body).
void editUndoneSavedAndReopened(const std::string& folder, const bench::ArtistStyle* style) {
  AppState s;
  AppliedBye w;
  ASSERT_TRUE(applyByeSketch(s, folder, w, style));
  const MotionEditInfo first = motionEditInfo(s);
  const std::vector<float> before = shownRange(s);
  drawStroke(s, ms::test::bumpStroke(s.doc.trajectories[0].points, 0.25, 0.75, 120));
  ASSERT_TRUE(waitForRefinement(s));
  const MotionEditInfo edited = motionEditInfo(s);
  EXPECT_GT(std::abs(edited.trajectoryErrorPx - first.trajectoryErrorPx), 1e-6);
  AppState u;  // the edited motion saved and opened again says its numbers too
  ASSERT_TRUE(savedAndReopened(s, u, w.dir, "edited.msketch.json"));
  EXPECT_NEAR(motionEditInfo(u).trajectoryErrorPx, edited.trajectoryErrorPx, 1e-6);
  EXPECT_EQ(refinementSummary(motionEditInfo(u)), refinementSummary(edited));
  undo(s);
  updateMotionEdit(s);
  ASSERT_EQ(shownRange(s), before);
  EXPECT_NEAR(motionEditInfo(s).trajectoryErrorPx, first.trajectoryErrorPx, 1e-9);
  EXPECT_EQ(refinementSummary(motionEditInfo(s)), refinementSummary(first));
  AppState t;
  ASSERT_TRUE(savedAndReopened(s, t, w.dir, "undone.msketch.json"));
  EXPECT_EQ(shownRange(t), before);
  EXPECT_NEAR(motionEditInfo(t).trajectoryErrorPx, first.trajectoryErrorPx, 1e-6);
  EXPECT_NEAR(motionEditInfo(t).closingErrorPx, first.closingErrorPx, 1e-6);
  EXPECT_EQ(refinementSummary(motionEditInfo(t)), refinementSummary(first));
  std::printf("%s: lines %.4f px before the edit, %.4f reopened undone; %.4f edited, %.4f reopened edited\n",
              folder.c_str(), first.trajectoryErrorPx, motionEditInfo(t).trajectoryErrorPx, edited.trajectoryErrorPx,
              motionEditInfo(u).trajectoryErrorPx);
}

TEST(UiMotionEdit, AnEditUndoneIsSavedAndReopenedWithTheNumbersItHadBeforeTheEdit) {
  MS_REQUIRE_SHARED_DATA();
  editUndoneSavedAndReopened("ui-motion-edit-undone", nullptr);
}

TEST(UiMotionEdit, AnEditUndoneOnALooseDrawingIsReopenedWithTheNumbersItHadBeforeTheEdit) {
  MS_REQUIRE_SHARED_DATA();
  bench::ArtistStyle loose;  // short legs, a long torso and head, narrow shoulders: far from the library's
  loose.legs = 0.65, loose.arms = 1.15, loose.torso = 1.3, loose.head = 1.4, loose.hips = 1.25, loose.shoulders = 0.75;
  editUndoneSavedAndReopened("ui-motion-edit-undone-loose", &loose);
}

TEST(UiMotionEdit, DraggingAClosingJointRefinesAndTheLastFrameFollows) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  AppliedBye w;
  ASSERT_TRUE(applyByeSketch(s, "ui-motion-edit-drag", w));
  std::vector<float> applied = shownRange(s);
  Vec2 hand = s.doc.closing.at(SketchJoint::r_wrist);
  setJoint(s, Layer::closing, SketchJoint::r_wrist, hand + Vec2{0, -60}, "Move joint");
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_EQ(motionEditInfo(s).refinements, 2);
  std::vector<float> dragged = shownRange(s);
  int rw = (*s.roles)[SketchJoint::r_wrist], last = w.b - w.a;
  EXPECT_GT(dragged[(size_t(last) * w.J + rw) * 3 + 1] - applied[(size_t(last) * w.J + rw) * 3 + 1], 3)
      << "the right wrist of the last frame rose with the dragged joint";
  undo(s);
  updateMotionEdit(s);
  EXPECT_EQ(shownRange(s), applied);
  // Follow: the orbit centre keeps the body root.
  s.followRoot = true;
  setFrame(s, w.a + 30);
  followRoot(s);
  int root = (*s.roles)[SketchJoint::root];
  EXPECT_FLOAT_EQ(float(s.camera.target.x), s.previewPositions[(size_t(w.a + 30) * w.J + root) * 3]);
  EXPECT_FLOAT_EQ(float(s.camera.target.z), s.previewPositions[(size_t(w.a + 30) * w.J + root) * 3 + 2]);
}

TEST(UiMotionEdit, SwitchingALineToThePensPaceRefinesItAgainAndUndoBringsBackTheMotion) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  AppliedBye w;
  ASSERT_TRUE(applyByeSketch(s, "ui-motion-edit-pen", w));
  std::vector<float> applied = shownRange(s);
  // The line's points as the pen gave them, but drawn at half speed over its first half.
  auto& pts = s.doc.trajectories[0].points;
  const double half = pts[pts.size() / 2].t;
  for (InkPoint& p : pts) p.t = p.t < half ? 2 * p.t : p.t + half;
  const std::uint64_t shapeKey = refinementKey(s.doc);
  setTrajectoryPenTiming(s, 0, true);
  EXPECT_NE(refinementKey(s.doc), shapeKey);
  updateMotionEdit(s);
  EXPECT_TRUE(motionRefining(s)) << "the line is timed again";
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_EQ(motionEditInfo(s).refinements, 2);
  EXPECT_NE(shownRange(s), applied);
  undo(s);
  updateMotionEdit(s);
  EXPECT_FALSE(s.doc.trajectories[0].penTiming);
  EXPECT_FALSE(motionRefining(s)) << "the motion timed by the line's shape is kept, not refined again";
  EXPECT_EQ(shownRange(s), applied);
}

TEST(UiMotionEdit, ExportWritesTheShownMotionAsBvhAndGltf) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  AppliedBye w;
  ASSERT_TRUE(applyByeSketch(s, "ui-motion-edit-export", w));
  std::string out = (w.dir / "refined.bvh").string();
  ASSERT_TRUE(exportMotion(s, out));
  auto back = loadBvhClip(out);
  ASSERT_TRUE(back.ok()) << back.error().str();
  EXPECT_EQ(back->frameCount, w.b - w.a + 1);
  EXPECT_EQ(back->jointCount(), w.J);
  // A .glb path writes binary glTF of the same motion, a .gltf path text glTF.
  const std::string glb = (w.dir / "refined.glb").string(), gltf = (w.dir / "refined.gltf").string();
  ASSERT_TRUE(exportMotion(s, glb));
  ASSERT_TRUE(exportMotion(s, gltf));
  auto glbBytes = readWholeFile(glb), gltfText = readWholeFile(gltf);
  ASSERT_TRUE(glbBytes.ok() && gltfText.ok());
  EXPECT_EQ(glbBytes->substr(0, 4), "glTF");
  const auto g = nlohmann::json::parse(*gltfText);
  ASSERT_EQ(g["animations"].size(), 1u);
  EXPECT_EQ(g["nodes"].size(), size_t(w.J));
  const int timeAccessor = g["animations"][0]["samplers"][0]["input"];
  EXPECT_EQ(g["accessors"][timeAccessor]["count"], w.b - w.a + 1) << "one key per frame of the motion shown";
}

TEST(UiMotionEdit, ResultThumbnailsHoldThreePosesInTheirCells) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  ASSERT_FALSE(openClips(s, "ui-motion-edit-thumbs", {"dataset-1_bye_normal_001"}).empty());
  const int a = 20, b = 79, J = s.clips[0].jointCount();
  SketchCamera cam = cameraForClip(subClip(s.clips[0], a, b), 0, 25, 5, 700);
  ResultThumbnail t = makeResultThumbnail(s.clips[0], &*s.roles, a, b, cam);
  ASSERT_EQ(t.poses.size(), 3u);
  for (size_t k = 0; k < 3; ++k)
    for (int j = 0; j < J; ++j)
      if (t.parents[j] >= 0) {
        EXPECT_GE(t.poses[k][j].x, double(k) - 0.01);
        EXPECT_LE(t.poses[k][j].x, double(k) + 1.01);
        EXPECT_GE(t.poses[k][j].y, 0.0);
        EXPECT_LE(t.poses[k][j].y, 1.0);
      }
}

TEST(UiMotionEdit, AnotherClipRangeOrANewSketchLeavesTheRefinedMotion) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  AppliedBye w;
  ASSERT_TRUE(applyByeSketch(s, "ui-motion-edit-leave", w));
  showClip(s, 0, 0, 10);
  EXPECT_FALSE(motionApplied(s));
  EXPECT_FALSE(s.previewEdited);
  showClip(s, 0, w.a, w.b);
  ASSERT_TRUE(applyChosenResult(s));
  newDocument(s);  // while refining: the job finishes aside, nothing waits for it
  EXPECT_FALSE(motionApplied(s));
  EXPECT_EQ(s.retiredEditors.size(), 1u);
  for (int i = 0; i < 12000 && !s.retiredEditors.empty(); ++i) {
    updateMotionEdit(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(s.retiredEditors.empty());
}

TEST(UiMotionEdit, TheCaptureCleanupTogglesAndTheMotionIsRefinedAgain) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  ASSERT_FALSE(openClips(s, "ui-motion-cleanup", {"dataset-1_walk_normal_001", "dataset-1_walk_happy_001"}).empty());
  int walk = s.clips[0].name == "dataset-1_walk_normal_001" ? 0 : 1, other = 1 - walk;
  // A sketch of the other walk's wrist, applied to this walk's frames 30..89.
  const int a = 30, b = 89;
  Clip segment = subClip(s.clips[walk], a, b), drawn = subClip(s.clips[other], a, b);
  alignClipTo(drawn, segment, *s.roles);
  SketchCamera cam = cameraForClip(segment, 0, 60, 5, 700);
  s.doc = sketchFromClip(drawn, *s.roles, cam, {SketchJoint::r_wrist});
  s.results = {ResultRow{walk, a, b, 0.0, cam}};
  chooseResult(s, 0);
  ASSERT_TRUE(s.cleanupCapture) << "on by default, as RefineOptions";
  ASSERT_TRUE(applyChosenResult(s));
  ASSERT_TRUE(waitForRefinement(s));
  const std::vector<float> cleaned = shownRange(s);

  // Off, and on again while the refinement under "off" runs: that one is
  // never shown, and the cleaned motion is refined anew (the cache was dropped).
  const int refinedBefore = motionEditInfo(s).refinements;
  setCaptureCleanup(s, false);
  updateMotionEdit(s);
  ASSERT_TRUE(motionRefining(s));
  setCaptureCleanup(s, true);
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_EQ(shownRange(s), cleaned);
  EXPECT_EQ(motionEditInfo(s).refinements, refinedBefore + 1) << "the run under \"off\" is dropped, not counted";
  // Off: the capture as it is, exactly what refineSegment gives without the filter.
  setCaptureCleanup(s, false);
  updateMotionEdit(s);
  EXPECT_TRUE(motionRefining(s));
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_FALSE(s.cleanupCapture);
  const std::vector<float> raw = shownRange(s);
  ASSERT_EQ(raw.size(), cleaned.size());
  RefineOptions asIs;
  asIs.sourceLowPassHz = 0;
  auto expected = refineSegment(segment, *s.roles, s.doc, cam, asIs);
  ASSERT_TRUE(expected.ok());
  std::vector<float> want = clipPositions(expected->clip);
  ASSERT_EQ(want.size(), raw.size());
  double differs = 0;
  for (size_t i = 0; i < raw.size(); ++i) {
    EXPECT_NEAR(raw[i], want[i], 1e-3) << i;
    differs = std::max(differs, double(std::abs(raw[i] - cleaned[i])));
  }
  EXPECT_GT(differs, 0.05) << "the two settings refine different motions";
}

TEST(UiMotionEdit, AnOverdrawKeepsTheMotionAwayFromIt) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  ASSERT_FALSE(openClips(s, "ui-motion-keep", {"dataset-1_bye_normal_001"}).empty());
  // The waving hand's line of frames 20..79 (66 px), its middle fifth
  // overdrawn with a bump of 10 px.
  const int a = 20, b = 79;
  AppliedWave w;
  ASSERT_TRUE(applyWristSketch(s, a, b, 25, 700, w));
  const Clip& segment = w.segment;
  const SketchCamera& cam = w.cam;
  const std::vector<float> before = shownRange(s);
  const SketchDocument docBefore = s.doc;
  ASSERT_GE(s.doc.trajectories[0].points.size(), 40u);
  drawStroke(s, ms::test::bumpStroke(s.doc.trajectories[0].points, 0.4, 0.6, 10));
  ASSERT_EQ(s.history.undoLabel(), "Overdraw line");
  ASSERT_TRUE(waitForRefinement(s));
  const std::vector<float> after = shownRange(s);
  ASSERT_EQ(after.size(), before.size());

  // The motion shown is the edit of the motion before (refine/redraw.h
  // refineEdit): the line's timing kept where the stroke left it alone, and
  // the motion too, where no frame was re-timed.
  const RefineOptions defaults;
  auto was = refineSegment(segment, *s.roles, docBefore, cam, defaults);
  ASSERT_TRUE(was.ok());
  const EditState previous{docBefore, *was};
  auto edit = refineEdit(segment, *s.roles, cam, defaults, &previous, s.doc);
  auto fresh = refineSegment(segment, *s.roles, s.doc, cam, defaults);
  ASSERT_TRUE(edit.ok() && fresh.ok());
  const std::vector<float> want = clipPositions(edit->clip), afresh = clipPositions(fresh->clip);
  ASSERT_EQ(want.size(), after.size());
  for (size_t i = 0; i < after.size(); ++i) EXPECT_NEAR(after[i], want[i], 1e-3) << i;
  // Before the frames the stroke re-timed (and the fade into them), the
  // motion is as it was; timed afresh, it would have moved there too.
  const LineTimes carried = carryLineTimes(docBefore, was->lineTimes, s.doc, EditOptions{}.timingEaseFrames);
  ASSERT_EQ(carried.size(), 1u);
  const std::vector<double>& kept = carried[0].arc;
  ASSERT_EQ(int(kept.size()), b - a + 1);
  int first = 0;
  while (first < int(kept.size()) && std::isfinite(kept[first])) ++first;
  ASSERT_GT(first, 12) << "frames kept on the line's start";
  const int J = s.clips[0].jointCount(), away = (first - EditOptions{}.fadeFrames) * J * 3;
  double keptMove = 0, freshMove = 0, editMove = 0;
  for (int i = 0; i < int(after.size()); i += 3) {
    auto dist = [&](const std::vector<float>& p) {
      return double(std::hypot(p[i] - before[i], p[i + 1] - before[i + 1], p[i + 2] - before[i + 2]));
    };
    if (i < away) keptMove = std::max(keptMove, dist(after)), freshMove = std::max(freshMove, dist(afresh));
    else editMove = std::max(editMove, dist(after));
  }
  EXPECT_EQ(keptMove, 0.0) << "cm";
  EXPECT_GT(freshMove, 1.0) << "cm";
  EXPECT_GT(editMove, 0.5) << "cm: the stroke changed the motion";
  // What the timeline shows: the frames the edit changed, the re-timed ones
  // and their fade, in one range.
  const MotionEditInfo info = motionEditInfo(s);
  ASSERT_EQ(info.editedFrames.size(), 1u);
  EXPECT_EQ(info.startFrame, a);
  EXPECT_EQ(info.editedFrames[0].first, first - EditOptions{}.fadeFrames);
  int last = int(kept.size()) - 1;
  while (last > 0 && std::isfinite(kept[last])) --last;
  EXPECT_EQ(info.editedFrames[0].second, std::min(b - a, last + EditOptions{}.fadeFrames));
  // Refine afresh: the whole segment again, as a first refinement of the sketch.
  refineAfresh(s);
  EXPECT_TRUE(motionApplied(s));
  ASSERT_TRUE(waitForRefinement(s));
  const std::vector<float> again = shownRange(s);
  ASSERT_EQ(again.size(), afresh.size());
  for (size_t i = 0; i < again.size(); ++i) ASSERT_NEAR(again[i], afresh[i], 1e-3) << i;
  EXPECT_TRUE(motionEditInfo(s).editedFrames.empty());
  // Undo brings back the sketch before the overdraw and its motion at once.
  undo(s);
  updateMotionEdit(s);
  EXPECT_FALSE(motionRefining(s));
  EXPECT_EQ(shownRange(s), before);
  redo(s);
  updateMotionEdit(s);
  EXPECT_FALSE(motionRefining(s)) << "the afresh motion is the one kept for this state";
  EXPECT_EQ(shownRange(s), again);
  // A moved figure joint changes the whole motion: no range.
  setJoint(s, Layer::closing, SketchJoint::r_wrist, s.doc.closing.at(SketchJoint::r_wrist) + Vec2{0, -20},
           "Move joint");
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_TRUE(motionEditInfo(s).editedFrames.empty());
}

TEST(UiMotionEdit, TheMotionIsSavedWithTheSketchAndShownWhenItIsOpenedAgain) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  const auto dir = openClips(s, "ui-motion-save", {"dataset-1_bye_normal_001"});
  ASSERT_FALSE(dir.empty());
  const int a = 20, b = 79;
  AppliedWave applied;
  ASSERT_TRUE(applyWristSketch(s, a, b, 25, 700, applied));
  EXPECT_TRUE(s.dirty) << "an applied motion is not in the file yet";
  // An overdraw on the line's middle fifth: the motion kept away from it.
  drawStroke(s, ms::test::bumpStroke(s.doc.trajectories[0].points, 0.4, 0.6, 10));
  ASSERT_TRUE(waitForRefinement(s));
  ASSERT_FALSE(motionEditInfo(s).editedFrames.empty());
  const std::vector<float> shown = shownRange(s);
  const std::string path = (dir / "saved.msketch.json").string();
  ASSERT_TRUE(saveDocument(s, path));
  EXPECT_FALSE(s.dirty);

  // Opened again in another session on the same library: the edited motion
  // shows at once, as it was (no refinement runs), with its metrics.
  AppState t;
  t.smoothing = 0;
  openLibrary(t, (dir / "lib.sqlite").string());
  ASSERT_TRUE(openDocument(t, path));
  EXPECT_EQ(t.doc.extras.find("\"motion\""), std::string::npos) << "the motion is not part of the sketch edited";
  updateMotionEdit(t);
  ASSERT_TRUE(motionApplied(t)) << (t.messages.empty() ? "" : t.messages.back().text);
  EXPECT_FALSE(motionRefining(t));
  EXPECT_EQ(shownRange(t), shown) << "the motion read back is the one shown, bit for bit";
  EXPECT_FALSE(t.dirty);
  EXPECT_EQ(t.rangeStart, a);
  EXPECT_EQ(t.rangeEnd, b);
  const MotionEditInfo was = motionEditInfo(s), back = motionEditInfo(t);
  EXPECT_NEAR(back.trajectoryErrorPx, was.trajectoryErrorPx, 1e-9);
  EXPECT_NEAR(back.closingErrorPx, was.closingErrorPx, 1e-9);
  // The figures' agreement too: the panel says it the same way after opening.
  ASSERT_GE(was.initialBones, 14);
  EXPECT_EQ(back.initialBones, was.initialBones);
  EXPECT_EQ(back.closingBones, was.closingBones);
  EXPECT_NEAR(back.closingAngleDegrees, was.closingAngleDegrees, 1e-9);
  EXPECT_EQ(back.initialUnmet, was.initialUnmet);
  EXPECT_EQ(back.closingUnmet, was.closingUnmet);
  EXPECT_EQ(refinementSummary(back), refinementSummary(was));
  EXPECT_NE(refinementSummary(was).find("off your two figures"), std::string::npos) << refinementSummary(was);
  EXPECT_EQ(back.clipName, "dataset-1_bye_normal_001");
  ASSERT_TRUE(t.sketchCamera) << "the 3D view can look through the camera the motion was found with";
  EXPECT_NEAR(t.sketchCamera->scale, s.sketchCamera->scale, 1e-9);
  // The Search tab's "Sketch result" query is the opened sketch's motion (no result chosen in this session).
  ASSERT_LT(t.chosenResult, 0);
  std::optional<HistogramQuery> asked;
  t.histogramSearch = [&asked](const HistogramQuery& q) -> Expected<HistogramSearchTask> {
    asked = q;
    return Error{"", 0, "test", "recorded"};
  };
  t.search.queryFromResult = true;
  startHistogramSearch(t);
  ASSERT_TRUE(asked) << (t.messages.empty() ? "" : t.messages.back().text);
  EXPECT_EQ(t.clips[size_t(asked->clipIndex)].name, "dataset-1_bye_normal_001");
  EXPECT_EQ(asked->resultStart, std::optional<int>(a));
  EXPECT_EQ(asked->resultEnd, std::optional<int>(b));
  t.histogramSearch = nullptr;
  // Editing goes on as if the sketch had stayed open: the same overdraw of
  // another part gives the same motion in both sessions (the lines' timing
  // and the kept motion came back too).
  drawStroke(s, ms::test::bumpStroke(s.doc.trajectories[0].points, 0.7, 0.85, 8));
  drawStroke(t, ms::test::bumpStroke(t.doc.trajectories[0].points, 0.7, 0.85, 8));
  ASSERT_TRUE(waitForRefinement(s));
  ASSERT_TRUE(waitForRefinement(t));
  const std::vector<float> next = shownRange(s), nextBack = shownRange(t);
  ASSERT_EQ(next.size(), nextBack.size());
  double largest = 0, changed = 0;
  for (size_t i = 0; i < next.size(); ++i)
    largest = std::max(largest, double(std::abs(next[i] - nextBack[i]))),
    changed = std::max(changed, double(std::abs(next[i] - shown[i])));
  EXPECT_LT(largest, 1e-4) << "cm";
  EXPECT_GT(changed, 0.2) << "cm: the second overdraw changed the motion";
  EXPECT_EQ(motionEditInfo(t).editedFrames, motionEditInfo(s).editedFrames);

  // A library without the clip: the sketch opens without the motion, says
  // why, and saving it keeps the motion in the file.
  AppState u;
  ASSERT_FALSE(openClips(u, "ui-motion-save-other", {"dataset-1_bow_active_001"}).empty());
  ASSERT_TRUE(openDocument(u, path));
  updateMotionEdit(u);
  EXPECT_FALSE(motionApplied(u));
  ASSERT_FALSE(u.messages.empty());
  EXPECT_NE(u.messages.back().text.find("no clip 'dataset-1_bye_normal_001'"), std::string::npos)
      << u.messages.back().text;
  const std::string kept = (dir / "kept.msketch.json").string();
  ASSERT_TRUE(saveDocument(u, kept));
  auto reread = loadSketch(kept);
  ASSERT_TRUE(reread.ok());
  auto m = takeSavedMotion(reread->extras, kept);
  ASSERT_TRUE(m && m->ok());
  EXPECT_EQ((*m)->clip, "dataset-1_bye_normal_001");
  EXPECT_EQ((*m)->startFrame, a);
  // Opened in the first library, it shows the first edit's motion again.
  AppState v;
  openLibrary(v, (dir / "lib.sqlite").string());
  ASSERT_TRUE(openDocument(v, kept));
  updateMotionEdit(v);
  ASSERT_TRUE(motionApplied(v));
  EXPECT_EQ(shownRange(v), shown);

  // A malformed motion: the sketch opens all the same, the message names the field.
  auto text = readWholeFile(path);
  ASSERT_TRUE(text.ok());
  std::string broken = *text;
  const size_t at = broken.find("\"clip\": \"dataset-1_bye_normal_001\"");
  ASSERT_NE(at, std::string::npos);
  broken.replace(at, std::string("\"clip\": \"dataset-1_bye_normal_001\"").size(), "\"clip\": 3");
  const std::string bad = (dir / "broken.msketch.json").string();
  ASSERT_FALSE(writeFileAtomic(bad, broken).has_value());
  AppState w;
  openLibrary(w, (dir / "lib.sqlite").string());
  ASSERT_TRUE(openDocument(w, bad));
  updateMotionEdit(w);
  EXPECT_FALSE(motionApplied(w));
  bool named = false;
  for (const Message& msg : w.messages) named |= msg.text.find("motion.clip") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(UiMotionEdit, AutosaveKeepsTheEditedMotionForRecovery) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  const auto dir = openClips(s, "ui-motion-recover", {"dataset-1_bye_normal_001"});
  ASSERT_FALSE(dir.empty());
  s.recoveryPath = (dir / "recovery.msketch.json").string();
  s.autosaveSeconds = 1;
  AppliedWave applied;
  ASSERT_TRUE(applyWristSketch(s, 10, 69, -20, 800, applied));
  // Applying alone is a change worth an autosave: the file has no motion yet.
  s.now = 10;
  ASSERT_TRUE(autosaveIfDue(s));
  const auto line = s.doc.trajectories[0].points;
  std::vector<InkPoint> stroke;
  const size_t i0 = line.size() / 3, i1 = line.size() / 2;
  for (size_t i = i0; i <= i1; ++i)
    stroke.push_back({line[i].x + 12 * std::sin(M_PI * double(i - i0) / double(i1 - i0)), line[i].y, 0, 1, 0, 0});
  drawStroke(s, stroke);
  ASSERT_EQ(s.history.undoLabel(), "Overdraw line");
  // The autosave comes due while the edit refines: it writes the motion shown
  // then (refined for the sketch before the stroke).
  s.now = 20;
  ASSERT_TRUE(autosaveIfDue(s));
  const std::string midway = (dir / "midway.msketch.json").string();
  std::filesystem::copy_file(s.recoveryPath, midway, std::filesystem::copy_options::overwrite_existing);
  ASSERT_TRUE(waitForRefinement(s));
  // The edit landed: its motion is worth another autosave.
  s.now = 30;
  ASSERT_TRUE(autosaveIfDue(s));
  const std::vector<float> shown = shownRange(s);

  // The program did not close cleanly; the next session recovers the sketch and its motion.
  AppState t;
  openLibrary(t, (dir / "lib.sqlite").string());
  t.recoveryPath = s.recoveryPath;
  checkRecovery(t);
  ASSERT_TRUE(t.recoveryOffer);
  acceptRecovery(t);
  updateMotionEdit(t);
  ASSERT_TRUE(motionApplied(t));
  EXPECT_FALSE(motionRefining(t)) << "the motion saved is the one of the sketch recovered";
  EXPECT_EQ(shownRange(t), shown);

  // Recovered from the autosave written while the edit refined: the motion
  // before the stroke shows, and the stroke is refined as an edit of it,
  // to the motion the first session reached.
  AppState m;
  openLibrary(m, (dir / "lib.sqlite").string());
  m.recoveryPath = midway;
  checkRecovery(m);
  ASSERT_TRUE(m.recoveryOffer);
  acceptRecovery(m);
  updateMotionEdit(m);
  ASSERT_TRUE(motionApplied(m));
  EXPECT_TRUE(motionRefining(m)) << "the sketch moved on from the motion saved";
  ASSERT_TRUE(waitForRefinement(m));
  const std::vector<float> again = shownRange(m);
  ASSERT_EQ(again.size(), shown.size());
  double largest = 0;
  for (size_t i = 0; i < shown.size(); ++i) largest = std::max(largest, double(std::abs(again[i] - shown[i])));
  EXPECT_LT(largest, 1e-4) << "cm";
  EXPECT_FALSE(motionEditInfo(m).editedFrames.empty()) << "refined as an edit, the rest kept";
}

// A mirrored result (the other hand): Apply refines the segment's mirror
// image, shown in the 3D view as such, and the motion saved with the sketch
// comes back mirrored when the sketch is opened again (the same positions
// bit for bit; an unmirrored source would put every joint's offset on the
// other side).
TEST(UiMotionEdit, AMirroredResultIsRefinedSavedAndShownMirrored) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  const auto dir = openClips(s, "ui-motion-mirrored", {"dataset-1_bye_normal_001"});
  ASSERT_FALSE(dir.empty());
  const int a = 20, b = 79;
  const Clip mirrored = mirrorClip(subClip(s.clips[0], a, b));
  const SketchCamera cam = cameraForClip(mirrored, 0, 25, 5, 700);
  s.doc = sketchFromClip(mirrored, *s.roles, cam, {SketchJoint::l_wrist});
  s.smoothing = 0;
  ResultRow r{0, a, b, 0.0, cam};
  r.mirrored = true;
  s.results = {r};
  chooseResult(s, 0);
  EXPECT_TRUE(s.previewMirrored);
  ASSERT_TRUE(applyChosenResult(s) && waitForRefinement(s));
  const MotionEditInfo info = motionEditInfo(s);
  EXPECT_LT(info.initialErrorPx, 3.0) << "the mirrored segment under its camera is the drawing";
  EXPECT_LT(info.closingErrorPx, 3.0);
  const std::vector<float> shown = shownRange(s);
  AppState t;
  ASSERT_TRUE(savedAndReopened(s, t, dir, "mirrored.msketch.json"));
  EXPECT_TRUE(t.previewMirrored);
  EXPECT_EQ(shownRange(t), shown);
}

// A wave drawn with its closing figure beside the first and found so
// (ResultRow::closingLaidOut, retrieval's layout reading): refined in place,
// said so, kept through an edit, saved and shown the same way when opened.
TEST(UiMotionEdit, AResultFoundWithTheClosingFigureBesideIsRefinedInPlaceAndSavedSo) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  const auto dir = openClips(s, "ui-motion-beside", {"dataset-1_bye_normal_001"});
  ASSERT_FALSE(dir.empty());
  const int a = 20, b = 79;
  const Clip segment = subClip(s.clips[0], a, b);
  const SketchCamera cam = cameraForClip(segment, 0, 25, 5, 700);
  s.doc = sketchFromClip(segment, *s.roles, cam, {SketchJoint::r_wrist});
  moveClosingFigure(s.doc, {0.6 * tposeFigureHeight(s.doc.tpose), 0});
  s.smoothing = 0;
  ResultRow r{0, a, b, 0.0, cam};
  r.closingLaidOut = true;
  s.results = {r};
  chooseResult(s, 0);
  ASSERT_TRUE(applyChosenResult(s) && waitForRefinement(s));
  MotionEditInfo info = motionEditInfo(s);
  EXPECT_TRUE(info.closingLaidOut);
  EXPECT_LT(info.closingErrorPx, 3.0) << "the wave ends where it began, its closing figure met there";
  const std::optional<Clip> refined = shownRefinedMotion(s);
  ASSERT_TRUE(refined);
  const int root = (*s.roles)[SketchJoint::root];
  auto travel = [&](const Clip& c) { return rootTravel(c, root); };
  EXPECT_LT(length(travel(*refined) - travel(segment)), 5.0) << "cm: the body is not slid toward the figure";
  EXPECT_NE(refinementSummary(info).find("closing figure read as beside the first"), std::string::npos);
  // An edit (the closing hand moved up) is refined the same way.
  setJoint(s, Layer::closing, SketchJoint::r_wrist, s.doc.closing.at(SketchJoint::r_wrist) + Vec2{0, -15},
           "Move joint");
  ASSERT_TRUE(waitForRefinement(s));
  info = motionEditInfo(s);
  EXPECT_TRUE(info.closingLaidOut);
  EXPECT_LT(info.closingErrorPx, 6.0);
  const std::vector<float> shown = shownRange(s);
  AppState t;
  ASSERT_TRUE(savedAndReopened(s, t, dir, "beside.msketch.json"));
  EXPECT_EQ(shownRange(t), shown);
  const MotionEditInfo back = motionEditInfo(t);
  EXPECT_TRUE(back.closingLaidOut);
  EXPECT_NEAR(back.closingErrorPx, info.closingErrorPx, 1e-9) << "measured against the figure as it was read";
  EXPECT_EQ(refinementSummary(back), refinementSummary(info));
}

// Sketch files store the refinement key of the sketch their motion was
// refined for (saved motion "sketch_key"): the key must stay the one earlier
// builds wrote, FNV's step over the values' bits from 1469598103934665603
// (motion/hash.h Fnv1aWords), or a reopened sketch would refine again.
TEST(UiMotionEdit, TheRefinementKeyIsTheOneSavedSketchesHold) {
  auto doc = loadSketch(std::string(MS_UI_TEST_DATA) + "/wave.msketch.json");
  ASSERT_TRUE(doc.ok());
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    h = (h ^ b) * 1099511628211ull;
  };
  for (const Figure* f : {&doc->initial, &doc->closing})
    for (const auto& j : f->joints) {
      if (j) mix(j->x), mix(j->y);
      else mix(-1e300);
    }
  mix(double(doc->trajectories.size()));
  for (const auto& t : doc->trajectories) {
    mix(double(int(t.joint)));
    mix(double(t.points.size()));
    for (const auto& p : t.points) mix(p.x), mix(p.y);
  }
  EXPECT_EQ(refinementKey(*doc), h);
  SketchDocument moved = *doc;
  moved.trajectories[0].points[3].x += 0.5;
  EXPECT_NE(refinementKey(moved), h) << "a moved line point is another sketch";
}
