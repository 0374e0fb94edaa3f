// The application state and its commands, headless (no window, no ImGui frame).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <unistd.h>
#include <cstdlib>
#include <thread>

#include "../test_util.h"
#include "motion/file_io.h"
#include "ui/commands.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;
using ms::test::drawLine;

TEST(UiCommands, SaveAsStartsInTheSketchsFolderElseTheLastBrowsedElseHomeAndExportsTakeItsName) {
  const auto home = std::filesystem::temp_directory_path() / ("ms-browse-home-" + std::to_string(::getpid()));
  const auto other = home / "sketches";
  std::filesystem::create_directories(other);
  const char* was = std::getenv("HOME");
  const std::string saved = was ? was : "";
  ::setenv("HOME", home.c_str(), 1);
  AppState s;
  openFileBrowser(s, true);
  EXPECT_EQ(std::filesystem::path(s.browser.folder), home) << "an untitled sketch: not the folder the program started in";
  EXPECT_EQ(s.browser.name, "sketch.msketch.json");
  s.browser.folder = other.string();  // the user browsed there
  openFileBrowser(s, true);
  EXPECT_EQ(std::filesystem::path(s.browser.folder), other) << "the folder last browsed";
  s.documentPath = (home / "walk.msketch.json").string();
  openFileBrowser(s, true);
  EXPECT_EQ(std::filesystem::path(s.browser.folder), home) << "a saved sketch: its own folder";
  EXPECT_EQ(s.browser.name, "walk.msketch.json");
  // Exports are offered under the sketch's name.
  EXPECT_EQ(motionExportName(s), "walk.bvh");
  EXPECT_EQ(exportName(s, "canvas", ".png"), "walk_canvas.png");
  s.documentPath.clear();
  EXPECT_EQ(motionExportName(s), "refined.bvh");
  EXPECT_EQ(exportName(s, "view", ".exr"), "view.exr");
  if (was) ::setenv("HOME", saved.c_str(), 1);
  else ::unsetenv("HOME");
  std::filesystem::remove_all(home);
}

TEST(UiCommands, FollowKeepsTheGlovePuppetCentredButNotWhileItIsDragged) {
  AppState s;
  s.tab = SideTab::glove;
  s.followRoot = true;
  s.glove.livePositions = {{100, 90, -40}, {110, 50, -40}, {90, 10, -46}};
  followRoot(s);
  EXPECT_NEAR(s.camera.target.x, 100, 1e-4);
  EXPECT_NEAR(s.camera.target.z, -42, 1e-4);
  s.glove.dragging = true;
  s.glove.livePositions = {{300, 90, 0}};
  followRoot(s);
  EXPECT_NEAR(s.camera.target.x, 100, 1e-4) << "the drag moves the puppet in the view it started in";
  s.glove.dragging = false;
  s.followRoot = false;
  followRoot(s);
  EXPECT_NEAR(s.camera.target.x, 100, 1e-4) << "Follow off";
}

TEST(UiCommands, OpeningOrStartingASketchDropsTheResultsFoundForTheOneBefore) {
  for (const bool opening : {true, false}) {
    AppState s;
    s.results.push_back(ResultRow{});
    s.chosenResult = 0;
    s.sketchCamera = SketchCamera{};
    if (opening) ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
    else newDocument(s);
    EXPECT_TRUE(s.results.empty()) << (opening ? "open" : "new");
    EXPECT_EQ(s.chosenResult, -1);
    EXPECT_FALSE(s.sketchCamera) << "the 3D view's Sketch camera was the other sketch's";
  }
}

TEST(UiCommands, TheRefinementIsReportedInTheUsersWords) {
  EXPECT_EQ(boneDisplayName("l_knee-l_ankle"), "left knee-ankle");
  EXPECT_EQ(boneDisplayName("spine-r_shoulder"), "spine-right shoulder");
  EXPECT_EQ(boneDisplayName("neck-head"), "neck-head");
  EXPECT_EQ(boneDisplayName("tail-l_ankle"), "tail-l_ankle") << "a name it cannot read stays as it is";
  MotionEditInfo info;
  info.initialErrorPx = 45.5, info.closingErrorPx = 46.9, info.trajectoryErrorPx = 4.04;
  info.initialBones = 15, info.closingBones = 15;
  info.initialAngleDegrees = 3.14, info.closingAngleDegrees = 4.26;
  info.lines = 2;
  // Figures in the artist's proportions: the bones' angles, not the joints' pixels.
  EXPECT_EQ(refinementSummary(info), "poses 3.1\u00b0 / 4.3\u00b0 off your two figures, paths 4.0 px off your lines");
  EXPECT_EQ(unmetBonesList(info), "");
  info.closingUnmet = {"left knee-ankle"};
  EXPECT_EQ(refinementSummary(info),
            "poses 3.1\u00b0 / 4.3\u00b0 off your two figures, paths 4.0 px off your lines; kept natural, short of the "
            "drawing: left "
            "knee-ankle on the closing posture");
  // Three or more bones of a figure are counted; the list names them all.
  info.initialUnmet = {"root-spine", "spine-left shoulder", "right hip-knee"};
  EXPECT_EQ(refinementSummary(info),
            "poses 3.1\u00b0 / 4.3\u00b0 off your two figures, paths 4.0 px off your lines; kept natural, short of the "
            "drawing: 3 bones "
            "of the initial posture, left knee-ankle on the closing posture");
  EXPECT_EQ(unmetBonesList(info),
            "Initial posture, not met: root-spine, spine-left shoulder, right hip-knee\n"
            "Closing posture, not met: left knee-ankle");
  // Bones left unmet on figures a few degrees off on average read as close, not as a warning; a figure whose bones
  // are off by more on average does warn.
  EXPECT_EQ(refinementTone(info), SummaryTone::close);
  info.closingAngleDegrees = kCloseSummaryDegrees + 0.5;
  EXPECT_EQ(refinementTone(info), SummaryTone::off);
  EXPECT_EQ(refinementSummary(info),
            "poses 3.1\u00b0 / 8.5\u00b0 off your two figures, paths 4.0 px off your lines; not met: 3 bones of the "
            "initial posture, "
            "left knee-ankle on the closing posture")
      << "a figure off by more on average: its bones are not met";
  info.closingAngleDegrees = 4.26;
  info.initialUnmet.clear(), info.closingUnmet.clear();
  EXPECT_EQ(refinementTone(info), SummaryTone::met);
  // A closing figure drawn beside the first, read as the page's layout (sketch/layout_reading.h), is said.
  info.closingLaidOut = true;
  EXPECT_EQ(refinementSummary(info),
            "poses 3.1\u00b0 / 4.3\u00b0 off your two figures, paths 4.0 px off your lines; closing figure read "
            "as beside the first, in place");
  info.closingLaidOut = false;
  info.closingBones = 0;  // not compared: the end poses in pixels
  EXPECT_EQ(refinementSummary(info), "poses 45.5 / 46.9 px off your two figures, paths 4.0 px off your lines");
  // A sketch with no lines (a walk read from its two figures): nothing said of lines, not "lines 0.0 px".
  info.lines = 0, info.trajectoryErrorPx = 0;
  EXPECT_EQ(refinementSummary(info), "poses 45.5 / 46.9 px off your two figures");
  info.closingBones = 15;
  EXPECT_EQ(refinementSummary(info), "poses 3.1\u00b0 / 4.3\u00b0 off your two figures");
}

TEST(UiCommands, BadFilesGiveAnErrorAndKeepTheAppWorking) {
  AppState s;
  s.doc.initial.strokes.push_back({{{1, 2}}, ""});
  for (const char* f : {"broken.msketch.json", "foreign.msketch.json", "absent.msketch.json"}) {
    EXPECT_FALSE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/" + f));
    ASSERT_TRUE(s.documentError) << f;
    EXPECT_NE(s.documentError->find(f), std::string::npos) << *s.documentError;
    EXPECT_EQ(s.doc.initial.strokes.size(), 1u) << "a failed open keeps the current sketch";
  }
  EXPECT_NE(s.documentError->find("absent"), std::string::npos);
  EXPECT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  EXPECT_FALSE(s.documentError);
  EXPECT_FALSE(s.dirty);
}

// A failed open asks the left panel to show its error from the top (the panel may be scrolled down to step 5,
// where only the error's tail was in view); Dismiss drops the request with the error.
TEST(UiCommands, AFailedOpenAsksThePanelToShowItsErrorFromTheTop) {
  AppState s;
  EXPECT_FALSE(s.revealDocumentError);
  EXPECT_FALSE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/broken.msketch.json"));
  EXPECT_TRUE(s.revealDocumentError);
  s.revealDocumentError = false;  // the panel showed it
  EXPECT_FALSE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/broken.msketch.json"));
  EXPECT_TRUE(s.revealDocumentError) << "the same error again is a new one to show";
  dismissDocumentError(s);
  EXPECT_FALSE(s.revealDocumentError);
  EXPECT_FALSE(s.documentError);
}

// The open step's header folds it shut (all five headers in view) and opens it again; another step's header, or
// any step change, opens that step.
TEST(UiCommands, TheOpenStepsHeaderFoldsItAndAnyStepChangeOpensTheStep) {
  AppState s;
  setStep(s, WorkflowStep::labels);
  EXPECT_FALSE(s.stepFolded);
  clickStepHeader(s, WorkflowStep::labels);
  EXPECT_TRUE(s.stepFolded);
  EXPECT_EQ(s.step, WorkflowStep::labels) << "folding is not a step change";
  EXPECT_EQ(s.tool, Tool::label);
  clickStepHeader(s, WorkflowStep::labels);
  EXPECT_FALSE(s.stepFolded);
  clickStepHeader(s, WorkflowStep::labels);
  clickStepHeader(s, WorkflowStep::trajectories);
  EXPECT_EQ(s.step, WorkflowStep::trajectories);
  EXPECT_FALSE(s.stepFolded) << "the step clicked opens";
  clickStepHeader(s, WorkflowStep::trajectories);
  setStep(s, WorkflowStep::findMotion);  // as Apply's or a shortcut's step change
  EXPECT_FALSE(s.stepFolded);
}

// A click within half a second of a click on a step's header (the panel moved under the pointer: step 3's Flip
// comes where step 3's header was) presses nothing in the step; later ones, and moves, do.
TEST(UiCommands, AClickRightAfterAStepHeaderClickPressesNothingInTheStep) {
  AppState s;
  s.now = 10;
  EXPECT_FALSE(stepContentIgnoresClick(s, true)) << "no header clicked yet";
  clickStepHeader(s, WorkflowStep::labels);
  s.now = 10.12;  // the second click of a double-click
  EXPECT_TRUE(stepContentIgnoresClick(s, true));
  EXPECT_FALSE(stepContentIgnoresClick(s, false)) << "only a click is let past, not hovering";
  s.now = 10.6;
  EXPECT_FALSE(stepContentIgnoresClick(s, true));
  clickStepHeader(s, WorkflowStep::labels);  // folding (or unfolding) moves the panel too
  s.now = 10.8;
  EXPECT_TRUE(stepContentIgnoresClick(s, true));
}

// The status line's counts agree in number: "1 line", not "1 trajectories".
TEST(UiCommands, TheStatusCountsAgreeWithTheirNumbers) {
  AppState s;
  EXPECT_EQ(statusCounts(s), "0 ink points   0 lines   library: 0 clips");
  s.doc.initial.strokes.push_back({{{1, 2}}, ""});
  s.doc.trajectories.emplace_back();
  s.clips.emplace_back();
  EXPECT_EQ(statusCounts(s), "1 ink point   1 line   library: 1 clip");
  s.doc.initial.strokes.push_back({{{1, 2}, {3, 4}}, ""});
  s.doc.trajectories.emplace_back();
  EXPECT_EQ(statusCounts(s), "3 ink points   2 lines   library: 1 clip");
}

// A sketch whose closing figure and lines end far beyond the canvas opens
// with the view on the whole drawing; one on the canvas keeps the view.
TEST(UiCommands, ADrawingBeyondTheCanvasOpensWithAllOfItInView) {
  AppState s;
  s.canvas.panelOrigin = {200, 30};
  s.canvas.panelSize = {900, 640};
  s.canvas.zoom = 1.7;
  ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  EXPECT_EQ(s.canvas.zoom, 1.7) << "a drawing on the canvas keeps the view";
  SketchDocument far = s.doc;
  const double dx = 2.5 * far.canvasWidth;
  for (auto& j : far.closing.joints)
    if (j) j->x += dx;
  for (Stroke& st : far.closing.strokes)
    for (InkPoint& p : st.points) p.x += dx;
  const auto dir = ms::test::tempDir("ui-far-drawing");
  const std::string path = (dir / "far.msketch.json").string();
  ASSERT_FALSE(saveSketch(far, path).has_value());
  ASSERT_TRUE(openDocument(s, path));
  EXPECT_FALSE(s.fitDrawingPending);
  EXPECT_NE(s.messages.back().text.find("beyond the canvas"), std::string::npos) << s.messages.back().text;
  for (const Figure* f : {&s.doc.tpose, &s.doc.initial, &s.doc.closing})
    for (const auto& j : f->joints) {
      if (!j) continue;
      const Vec2 p = s.canvas.toScreen(*j);
      EXPECT_GT(p.x, s.canvas.panelOrigin.x);
      EXPECT_LT(p.x, s.canvas.panelOrigin.x + s.canvas.panelSize.x);
      EXPECT_GT(p.y, s.canvas.panelOrigin.y);
      EXPECT_LT(p.y, s.canvas.panelOrigin.y + s.canvas.panelSize.y);
    }
  // Before the panel has a size the fit waits for it.
  AppState fresh;
  ASSERT_TRUE(openDocument(fresh, path));
  EXPECT_TRUE(fresh.fitDrawingPending);
  // A broken point (far beyond 20 canvases) is left out: the view stays
  // on the drawing instead of going to infinity.
  SketchDocument broken = far;
  broken.initial.set(SketchJoint::head, {1e300, 5});
  const auto withBroken = drawingBounds(broken), without = drawingBounds(far);
  ASSERT_TRUE(withBroken && without);
  EXPECT_EQ(withBroken->second.x, without->second.x);
  EXPECT_LT(withBroken->second.x, 21 * far.canvasWidth);
}

TEST(UiCommands, StrokesGoToTheActiveLayerAndUndoRemovesThem) {
  AppState s;
  s.smoothing = 0;
  for (Layer l : {Layer::tpose, Layer::initial, Layer::closing}) {
    setLayer(s, l);
    drawLine(s, {100, 100}, {300, 200}, 20);
    EXPECT_EQ(layerFigure(s.doc, l).strokes.size(), 1u);
    const auto& p = layerFigure(s.doc, l).strokes[0].points;
    EXPECT_EQ(p.size(), 21u);
    EXPECT_DOUBLE_EQ(p.back().x, 300);
    EXPECT_DOUBLE_EQ(p[5].pressure, 0.5);
  }
  EXPECT_TRUE(s.dirty);
  undo(s);
  EXPECT_TRUE(s.doc.closing.strokes.empty());
  EXPECT_EQ(s.doc.initial.strokes.size(), 1u);
  redo(s);
  EXPECT_EQ(s.doc.closing.strokes.size(), 1u);
  // The eraser removes only strokes under it, undoably.
  setLayer(s, Layer::initial);
  drawLine(s, {100, 600}, {300, 600}, 10);
  eraseAt(s, {200, 601}, 3);
  EXPECT_EQ(s.doc.initial.strokes.size(), 1u);
  undo(s);
  EXPECT_EQ(s.doc.initial.strokes.size(), 2u);
}

TEST(UiCommands, TrajectoriesBindToTheNearestInitialJointAndRebind) {
  AppState s;
  setJoint(s, Layer::initial, SketchJoint::l_wrist, {400, 300});
  setJoint(s, Layer::initial, SketchJoint::r_ankle, {200, 700});
  setLayer(s, Layer::trajectories);
  drawLine(s, {405, 296}, {600, 200}, 10);
  drawLine(s, {190, 705}, {100, 650}, 10);
  ASSERT_EQ(s.doc.trajectories.size(), 2u);
  EXPECT_EQ(s.doc.trajectories[0].joint, SketchJoint::l_wrist);
  EXPECT_EQ(s.doc.trajectories[1].joint, SketchJoint::r_ankle);
  rebindTrajectory(s, 0, SketchJoint::head);
  EXPECT_EQ(s.doc.trajectories[0].joint, SketchJoint::head);
  EXPECT_EQ(s.history.undoLabel(), "Rebind line to head");
  undo(s);
  EXPECT_EQ(s.doc.trajectories[0].joint, SketchJoint::l_wrist);
}

// A figure labelled from the side has its hips on the root: a line drawn from there is the root's, though
// it starts nearer a hip. Where the joints are apart, the nearest still wins.
TEST(UiCommands, ALineFromHipsLabelledOnTheRootIsTheRootsLine) {
  AppState s;
  setJoint(s, Layer::initial, SketchJoint::root, {500, 500});
  setJoint(s, Layer::initial, SketchJoint::r_hip, {502, 501});
  setJoint(s, Layer::initial, SketchJoint::l_hip, {540, 500});
  setLayer(s, Layer::trajectories);
  drawLine(s, {503, 501}, {700, 500}, 10);
  drawLine(s, {541, 501}, {700, 560}, 10);
  ASSERT_EQ(s.doc.trajectories.size(), 2u);
  EXPECT_EQ(s.doc.trajectories[0].joint, SketchJoint::root);
  EXPECT_EQ(s.doc.trajectories[1].joint, SketchJoint::l_hip);
  EXPECT_EQ(lineJointAt(s.doc.initial, {503, 501}, 0), SketchJoint::r_hip) << "no tie: the nearest";
}

TEST(UiCommands, LinesDrawnWithThePensPaceOnAreTimedFromThePenAndTheSwitchIsUndoable) {
  AppState s;
  setJoint(s, Layer::initial, SketchJoint::l_wrist, {400, 300});
  setLayer(s, Layer::trajectories);
  drawLine(s, {405, 296}, {600, 200}, 10);
  s.penTimingForNewLines = true;
  drawLine(s, {405, 296}, {500, 400}, 10);
  ASSERT_EQ(s.doc.trajectories.size(), 2u);
  EXPECT_FALSE(s.doc.trajectories[0].penTiming);
  EXPECT_TRUE(s.doc.trajectories[1].penTiming);
  setTrajectoryPenTiming(s, 0, true);
  EXPECT_TRUE(s.doc.trajectories[0].penTiming);
  EXPECT_EQ(s.history.undoLabel(), "Time line from the pen");
  undo(s);
  EXPECT_FALSE(s.doc.trajectories[0].penTiming);
  // The document written says so, and "unsaved" sees the switch.
  auto back = parseSketch(serializeSketch(s.doc), "x.json");
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(back->trajectories[0].penTiming);
  EXPECT_TRUE(back->trajectories[1].penTiming);
}

TEST(UiCommands, SaveAutosaveAndRecovery) {
  AppState s = ms::test::withRecoveryFile("ui-recovery", 2);
  const auto dir = ms::test::recoveryFolder(s);
  s.now = 0.5;
  s.lastAutosaveTime = 0.4;
  drawLine(s, {10, 10}, {50, 60}, 8);
  // Pen-up saves the stroke at once, not at the next interval.
  EXPECT_TRUE(autosaveIfDue(s)) << "a finished stroke is autosaved at pen-up";
  EXPECT_FALSE(autosaveIfDue(s)) << "nothing new to save";
  setJoint(s, s.layer, SketchJoint::root, {20, 20}, "Place root");  // an edit without pen-up waits for the interval
  ASSERT_TRUE(s.dirty);
  s.now = 1;
  EXPECT_FALSE(autosaveIfDue(s)) << "not due before autosaveSeconds";
  s.now = 2.6;
  EXPECT_TRUE(autosaveIfDue(s));
  EXPECT_FALSE(autosaveIfDue(s)) << "nothing new to save";
  // A new session finds it.
  AppState t = ms::test::newSessionOn(s);
  ASSERT_TRUE(t.recoveryOffer);
  acceptRecovery(t);
  ASSERT_EQ(t.doc.initial.strokes.size(), 1u);
  EXPECT_EQ(t.doc.initial.strokes[0].points.size(), 9u);
  EXPECT_TRUE(t.dirty);
  // Saving writes the document and drops the recovery file.
  std::string target = (dir / "saved.msketch.json").string();
  EXPECT_TRUE(saveDocument(t, target));
  EXPECT_FALSE(std::filesystem::exists(t.recoveryPath));
  auto back = loadSketch(target);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(serializeSketch(*back), serializeSketch(t.doc));
  // Without a path Save asks for one instead of writing somewhere.
  AppState u;
  EXPECT_FALSE(saveDocument(u, ""));
  EXPECT_TRUE(u.showSavePrompt);
  // An unreadable recovery file is ignored with a warning.
  writeFileAtomic(s.recoveryPath, "{not json");
  AppState v = ms::test::newSessionOn(s);
  EXPECT_FALSE(v.recoveryOffer);
  ASSERT_FALSE(v.messages.empty());
  EXPECT_EQ(v.messages.back().tier, Message::warning);
}

TEST(UiCommands, EmptyLibrarySaysHowToImport) {
  auto dir = ms::test::tempDir("ui-emptylib");
  AppState s;
  openLibrary(s, (dir / "lib.sqlite").string());
  ASSERT_TRUE(s.libraryMessage);
  EXPECT_NE(s.libraryMessage->find("library import"), std::string::npos);
  EXPECT_FALSE(generateTPoseFromLibrary(s));
  runRetrieval(s);  // not wired in this build: a message, not a crash
  EXPECT_FALSE(s.messages.empty());
}

TEST(UiCommands, LibraryPlaybackAndGeneratedTPose) {
  AppState s;
  ms::test::openFixtureClipLibrary(s, "ui-lib", {"bow", "walk"});
  ASSERT_EQ(s.clips.size(), 2u);
  ASSERT_TRUE(s.roles);
  EXPECT_EQ(s.previewClip, 0);
  EXPECT_EQ(s.previewPositions.size(), size_t(s.clips[0].frameCount) * s.clips[0].jointCount() * 3);
  ASSERT_TRUE(generateTPoseFromLibrary(s));
  for (int j = 0; j < kRequiredSketchJoints; ++j) EXPECT_TRUE(s.doc.tpose.joints[j]) << sketchJointName(j);
  double top = 1e9, bottom = -1e9;
  for (auto& j : s.doc.tpose.joints) if (j) top = std::min(top, j->y), bottom = std::max(bottom, j->y);
  EXPECT_NEAR(bottom - top, s.tposeHeightPixels, 1e-6);
  EXPECT_GT(top, 0);
  EXPECT_LT(bottom, s.doc.canvasHeight);
  undo(s);
  EXPECT_FALSE(s.doc.tpose.has(SketchJoint::root));
  // Playback: advances at the clip's rate, loops or stops at the end.
  showClip(s, 1, 10, 40);
  EXPECT_EQ(s.frame, 10);
  s.playing = true;
  advancePlayback(s, 5 * s.clips[1].frameTime + 1e-6);
  EXPECT_EQ(s.frame, 15);
  advancePlayback(s, 30 * s.clips[1].frameTime);
  EXPECT_EQ(s.frame, 10 + (35 % 31));
  s.loop = false;
  advancePlayback(s, 100);
  EXPECT_EQ(s.frame, 40);
  EXPECT_FALSE(s.playing);
  setFrame(s, 1000);
  EXPECT_EQ(s.frame, 40);
}

TEST(UiCommands, FindMotionRunsOffTheUiThreadAndCanBeCancelled) {
  AppState s;
  ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  std::atomic<int> calls{0};
  s.retrieve = [&calls](const SketchDocument&, JobProgress&) -> Expected<std::vector<ResultRow>> {
    ++calls;
    ResultRow r;
    r.clipIndex = -1;  // no library clip: results shown without a preview
    r.score = 1.5;
    return std::vector<ResultRow>{r};
  };
  startRetrieval(s);
  ASSERT_TRUE(s.retrievalJob);
  EXPECT_TRUE(retrievalRunning(s));
  startRetrieval(s);  // one search at a time
  while (s.retrievalJob) pollRetrieval(s), std::this_thread::yield();
  EXPECT_EQ(calls.load(), 1);
  ASSERT_EQ(s.results.size(), 1u);
  EXPECT_EQ(s.results[0].score, 1.5);
  // Cancelled: its answer is dropped.
  s.results.clear();
  startRetrieval(s);
  cancelRetrieval(s);
  EXPECT_FALSE(retrievalRunning(s));
  while (s.retrievalJob) pollRetrieval(s), std::this_thread::yield();
  EXPECT_EQ(calls.load(), 2);
  EXPECT_TRUE(s.results.empty());
}

// The search's worker reads AppState::clips: whatever changes them (a saved
// take or key-edited motion, another library) waits for it first, and its
// results land indexed by the clips it read.
TEST(UiCommands, TheClipsChangeOnlyAfterTheRunningSearchEnds) {
  AppState s;
  ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  s.clips.resize(3);
  s.clips[2].name = "third";
  std::atomic<bool> release{false};
  s.retrieve = [&s, &release](const SketchDocument&, JobProgress&) -> Expected<std::vector<ResultRow>> {
    while (!release.load()) std::this_thread::yield();
    ResultRow r;
    r.clipIndex = -1;  // no preview (these clips are empty); the score says where "third" was
    for (size_t i = 0; i < s.clips.size(); ++i)
      if (s.clips[i].name == "third") r.score = double(i);
    return std::vector<ResultRow>{r};
  };
  startRetrieval(s);
  ASSERT_TRUE(s.retrievalJob);
  std::thread releaser([&release] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    release.store(true);
  });
  finishRetrievalBeforeClipsChange(s);
  releaser.join();
  EXPECT_FALSE(s.retrievalJob);
  ASSERT_EQ(s.results.size(), 1u);
  EXPECT_EQ(s.results[0].score, 2.0);
  finishRetrievalBeforeClipsChange(s);  // nothing running: nothing happens
  EXPECT_EQ(s.results.size(), 1u);
}
