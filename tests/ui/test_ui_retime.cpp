// Apply with the sketch's duration (issue 22, refine/refine.h retimeSegment): the chosen segment is played over
// the duration before refinement as `refine --duration` plays it, so the window shows the motion the command line
// writes; edits, undo, saving, reopening and export keep the retimed motion; a duration beyond 1.5x of the
// segment's own is not applied and the status line says why.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "../bump_stroke.h"
#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "refine/fit_camera.h"
#include "refine/refine.h"
#include "testsupport/refine_sketch.h"
#include "ui/commands.h"
#include "ui/motion_edit.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;

namespace {
const char* kClip = "dataset-1_bye_normal_001";
constexpr int kA = 20, kB = 79;  // 60 frames at 30 fps: 1.97 s

// Longer than the other UI tests' wait: a retimed refinement on a loaded machine.
bool waitForRefinement(AppState& s) { return ms::test::waitForRefinement(s, 90); }
using ms::test::shownRange;

// The largest distance between the two motions' joints over all frames, cm (infinite when the frames differ).
double largestGap(const Clip& a, const Clip& b) {
  if (a.frameCount != b.frameCount || a.jointCount() != b.jointCount()) return 1e300;
  const std::vector<float> p = clipPositions(a), q = clipPositions(b);
  double worst = 0;
  for (size_t i = 0; i < p.size(); ++i) worst = std::max(worst, double(std::abs(p[i] - q[i])));
  return worst;
}

std::string messagesText(const AppState& s) {
  std::string all;
  for (const Message& m : s.messages) all += m.text + "\n";
  return all;
}

struct Applied {
  std::string db;
  Clip segment;
  SketchCamera camera;
};
// The wave's frames kA..kB drawn through a camera, the duration set to `seconds`, chosen and applied with the
// camera `refine --clip` fits to the drawing (refine/fit_camera.h), so the command line refines the same.
bool applyWithDuration(AppState& s, const std::string& folder, double seconds, Applied& out) {
  out.db = ms::test::openSharedClipLibrary(s, folder, {kClip});
  if (s.clips.size() != 1 || !s.roles) return false;
  out.segment = subClip(s.clips[0], kA, kB);
  s.doc = sketchFromClip(out.segment, *s.roles, cameraForClip(out.segment, 0, 25, 5, 700), {SketchJoint::r_wrist});
  s.doc.durationSeconds = seconds;
  auto fit = fitSketchCamera(out.segment, *s.roles, s.doc);
  EXPECT_TRUE(fit.ok()) << (fit.ok() ? "" : fit.error().str());
  if (!fit.ok()) return false;
  out.camera = fit->camera;
  s.smoothing = 0;
  s.results = {ResultRow{0, kA, kB, 0.0, out.camera}};
  chooseResult(s, 0);
  return applyChosenResult(s) && waitForRefinement(s) && shownRefinedMotion(s).has_value();
}
}  // namespace

TEST(UiRetime, ApplyPlaysTheSegmentOverTheDurationAsRefineDurationDoesAndEditsSavingAndExportKeepIt) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  Applied w;
  ASSERT_TRUE(applyWithDuration(s, "ui-retime-apply", 2.4, w)) << messagesText(s);
  // What the command line refines (app/cli_refine.cpp): the segment retimed, then refined with its options.
  const SegmentRetiming retiming = retimeSegment(w.segment, 2.4);
  ASSERT_TRUE(retiming.clip.has_value()) << retiming.note;
  auto cli = refineSegment(retiming.segmentOr(w.segment), *s.roles, s.doc, w.camera, RefineOptions{});
  ASSERT_TRUE(cli.ok()) << cli.error().str();
  const Clip shown = *shownRefinedMotion(s);
  EXPECT_EQ(shown.frameCount, 73) << "2.4 s at 30 fps";
  EXPECT_EQ(shown.frameCount, cli->clip.frameCount);
  EXPECT_LT(largestGap(shown, cli->clip), 1e-3) << "cm: the window's motion is the command line's";
  // The 3D view plays it: the range ends where the retimed motion does, every frame the refined one's.
  EXPECT_EQ(s.rangeStart, kA);
  EXPECT_EQ(s.rangeEnd, kA + 72);
  EXPECT_EQ(s.previewPositions.size(), size_t(s.clips[0].frameCount + 13) * s.clips[0].jointCount() * 3);
  const std::vector<float> first = shownRange(s), refined = clipPositions(shown);
  EXPECT_EQ(first, refined);
  const MotionEditInfo info = motionEditInfo(s);
  EXPECT_EQ(durationSummary(info), "Played over 2.40 s for the duration (the motion's own 1.97 s)");
  EXPECT_NE(s.messages.back().text.find("played over 2.40 s"), std::string::npos) << s.messages.back().text;
  // Choosing the applied result again keeps the motion shown.
  chooseResult(s, 0);
  ASSERT_TRUE(motionApplied(s));
  EXPECT_EQ(shownRange(s), first);

  // An overdraw refines on from the retimed segment, undo brings the first motion back at once.
  ASSERT_FALSE(s.doc.trajectories.empty());
  {
    const auto stroke = ms::test::bumpStroke(s.doc.trajectories[0].points, 0.4, 0.6, 10);
    beginStroke(s, {stroke[0].x, stroke[0].y}, 0, 1, 0, 0);
    for (size_t i = 1; i < stroke.size(); ++i) extendStroke(s, {stroke[i].x, stroke[i].y}, 0.01 * i, 1, 0, 0);
    endStroke(s);
  }
  ASSERT_TRUE(waitForRefinement(s));
  const Clip edited = *shownRefinedMotion(s);
  EXPECT_EQ(edited.frameCount, 73) << "the edit keeps the retimed motion";
  EXPECT_GT(largestGap(edited, shown), 0.2) << "cm: the overdraw changed it";
  EXPECT_EQ(s.rangeEnd, kA + 72);
  undo(s);
  updateMotionEdit(s);
  EXPECT_FALSE(motionRefining(s));
  EXPECT_EQ(shownRange(s), first);
  redo(s);
  updateMotionEdit(s);
  const std::vector<float> editedShown = shownRange(s);
  EXPECT_EQ(editedShown, clipPositions(edited));

  // Export writes the retimed motion.
  const auto dir = std::filesystem::path(w.db).parent_path();
  const std::string bvh = (dir / "window.bvh").string();
  ASSERT_TRUE(exportMotion(s, bvh));
  auto exported = loadBvhClip(bvh);
  ASSERT_TRUE(exported.ok()) << exported.error().str();
  EXPECT_EQ(exported->frameCount, 73);

  // Saved and opened again in another session: the edited, retimed motion shows as it was, no refinement runs.
  const std::string path = (dir / "timed.msketch.json").string();
  ASSERT_TRUE(saveDocument(s, path));
  AppState t;
  t.smoothing = 0;
  openLibrary(t, w.db);
  ASSERT_TRUE(openDocument(t, path));
  updateMotionEdit(t);
  ASSERT_TRUE(motionApplied(t)) << messagesText(t);
  EXPECT_FALSE(motionRefining(t));
  EXPECT_EQ(t.rangeEnd, kA + 72);
  EXPECT_EQ(shownRange(t), editedShown) << "bit for bit";
  EXPECT_EQ(durationSummary(motionEditInfo(t)), durationSummary(info));
  EXPECT_NE(messagesText(t).find("frames 20-79; played over 2.40 s for the duration"), std::string::npos)
      << messagesText(t);
  // ... and refining goes on from the retimed segment: afresh, it is the command line's motion of the edited sketch.
  refineAfresh(t);
  ASSERT_TRUE(waitForRefinement(t));
  ASSERT_EQ(shownRefinedMotion(t)->frameCount, 73);
  auto again = refineSegment(retiming.segmentOr(w.segment), *t.roles, t.doc, w.camera, RefineOptions{});
  ASSERT_TRUE(again.ok());
  EXPECT_LT(largestGap(*shownRefinedMotion(t), again->clip), 1e-3) << "cm";
  // The same file with the duration changed since (by hand): opened as saved, the summary says how it was saved
  // and what Refine afresh would do.
  auto doc = loadSketch(path);
  ASSERT_TRUE(doc.ok());
  doc->durationSeconds = 6.0;
  const std::string changed = (dir / "changed.msketch.json").string();
  ASSERT_FALSE(writeFileAtomic(changed, serializeSketch(*doc)).has_value());
  AppState u;
  openLibrary(u, w.db);
  ASSERT_TRUE(openDocument(u, changed));
  updateMotionEdit(u);
  ASSERT_TRUE(motionApplied(u));
  EXPECT_FALSE(motionRefining(u));
  EXPECT_EQ(shownRange(u), editedShown);
  EXPECT_EQ(durationSummary(motionEditInfo(u)),
            "Duration not applied: the motion was saved played over 2.40 s; Refine afresh keeps its own 1.97 s");
  // The duration unticked: the motion goes back to the segment's own length.
  setSketchDuration(t, std::nullopt);
  ASSERT_TRUE(waitForRefinement(t));
  EXPECT_EQ(shownRefinedMotion(t)->frameCount, kB - kA + 1);
  EXPECT_EQ(t.rangeEnd, kB);
  EXPECT_EQ(durationSummary(motionEditInfo(t)), "");
  EXPECT_NE(messagesText(t).find("Refining again at the motion's own length"), std::string::npos) << messagesText(t);
  // Unapply shows the library segment again, over its own frames.
  dropAppliedMotion(t);
  EXPECT_EQ(t.rangeStart, kA);
  EXPECT_EQ(t.rangeEnd, kB);
  EXPECT_EQ(t.previewPositions.size(), size_t(t.clips[0].frameCount) * t.clips[0].jointCount() * 3);
}

// The command line itself on the saved sketch: `refine --clip ... --duration` (the sketch's) writes the motion the
// window shows after Apply.
TEST(UiRetime, TheWindowsMotionIsTheOneRefineWritesFromTheSavedSketch) {
  MS_REQUIRE_SHARED_DATA();
  const std::string exe = std::string(MS_BINARY_DIR) + "/app/motionsketch";
  if (!std::filesystem::exists(exe)) GTEST_SKIP() << "motionsketch not built at " << exe;
  AppState s;
  Applied w;
  ASSERT_TRUE(applyWithDuration(s, "ui-retime-cli", 2.4, w)) << messagesText(s);
  const auto dir = std::filesystem::path(w.db).parent_path();
  const std::string sketch = (dir / "timed.msketch.json").string(), window = (dir / "window.bvh").string(),
                    written = (dir / "cli.bvh").string();
  ASSERT_TRUE(saveDocument(s, sketch));
  ASSERT_TRUE(exportMotion(s, window));
  const std::string cmd = exe + " refine '" + sketch + "' --db '" + w.db + "' --clip " + kClip + " --start " +
                          std::to_string(kA) + " --end " + std::to_string(kB) + " --out '" + written +
                          "' --json > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto a = loadBvhClip(window), b = loadBvhClip(written);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->frameCount, 73);
  EXPECT_EQ(b->frameCount, a->frameCount);
  EXPECT_LT(largestGap(*a, *b), 1e-2) << "cm (BVH keeps 6 decimals)";
}

// Three times the segment's length would play it as slow motion: Apply keeps its timing and says why, in the
// status line and the panel's summary.
TEST(UiRetime, ADurationBeyondOneAndAHalfTimesIsNotAppliedAndTheStatusLineSaysWhy) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  Applied w;
  ASSERT_TRUE(applyWithDuration(s, "ui-retime-kept", 6.0, w)) << messagesText(s);
  EXPECT_EQ(shownRefinedMotion(s)->frameCount, kB - kA + 1) << "its own timing";
  EXPECT_EQ(s.rangeEnd, kB);
  const std::string said = durationSummary(motionEditInfo(s));
  EXPECT_EQ(said.rfind("Duration not applied: the motion lasts 1.97 s", 0), 0u) << said;
  EXPECT_NE(said.find("kept at 1.97 s"), std::string::npos) << said;
  EXPECT_NE(messagesText(s).find("duration not applied: the motion lasts 1.97 s"), std::string::npos)
      << messagesText(s);
  auto cli =
      refineSegment(retimeSegment(w.segment, 6.0).segmentOr(w.segment), *s.roles, s.doc, w.camera, RefineOptions{});
  ASSERT_TRUE(cli.ok());
  EXPECT_LT(largestGap(*shownRefinedMotion(s), cli->clip), 1e-3) << "cm";
  // Saved without retiming: the file has no retimed_frames, as before it.
  const auto dir = std::filesystem::path(w.db).parent_path();
  const std::string path = (dir / "kept.msketch.json").string();
  ASSERT_TRUE(saveDocument(s, path));
  auto text = readWholeFile(path);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text->find("retimed_frames"), std::string::npos);

  // The duration changed while the motion is applied: it is played over the new one and refined again, as Apply
  // would; undone, back over its own length.
  const Clip kept = *shownRefinedMotion(s);
  setSketchDuration(s, 2.2);
  updateMotionEdit(s);
  EXPECT_TRUE(motionRefining(s));
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_EQ(shownRefinedMotion(s)->frameCount, 67) << "2.2 s at 30 fps";
  EXPECT_EQ(s.rangeEnd, kA + 66);
  EXPECT_EQ(durationSummary(motionEditInfo(s)), "Played over 2.20 s for the duration (the motion's own 1.97 s)");
  auto over =
      refineSegment(retimeSegment(w.segment, 2.2).segmentOr(w.segment), *s.roles, s.doc, w.camera, RefineOptions{});
  ASSERT_TRUE(over.ok());
  EXPECT_LT(largestGap(*shownRefinedMotion(s), over->clip), 1e-3) << "cm: what refine --duration 2.2 gives";
  undo(s);
  ASSERT_TRUE(waitForRefinement(s));
  EXPECT_EQ(shownRefinedMotion(s)->frameCount, kB - kA + 1);
  EXPECT_LT(largestGap(*shownRefinedMotion(s), kept), 1e-3) << "cm";
  EXPECT_EQ(said, durationSummary(motionEditInfo(s)));

  // A file whose motion kept its own length under a duration Apply now plays it over (saved before Apply
  // retimed): opened as saved, the summary says so, and Refine afresh plays it over the duration.
  auto doc = loadSketch(path);
  ASSERT_TRUE(doc.ok());
  const std::string old = (dir / "before.msketch.json").string();
  doc->durationSeconds = 2.4;
  ASSERT_FALSE(writeFileAtomic(old, serializeSketch(*doc)).has_value());
  AppState t;
  t.smoothing = 0;
  openLibrary(t, w.db);
  ASSERT_TRUE(openDocument(t, old));
  updateMotionEdit(t);
  ASSERT_TRUE(motionApplied(t)) << messagesText(t);
  EXPECT_FALSE(motionRefining(t)) << "opened as saved";
  EXPECT_EQ(shownRefinedMotion(t)->frameCount, kB - kA + 1);
  EXPECT_EQ(durationSummary(motionEditInfo(t)),
            "Duration not applied: the motion was saved at its own 1.97 s; Refine afresh plays it over 2.40 s");
  refineAfresh(t);
  ASSERT_TRUE(waitForRefinement(t));
  EXPECT_EQ(shownRefinedMotion(t)->frameCount, 73);
  EXPECT_EQ(durationSummary(motionEditInfo(t)), "Played over 2.40 s for the duration (the motion's own 1.97 s)");
}
