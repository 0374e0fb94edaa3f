// The recovery file: the autosave's worker (ui/recovery_writer.h: one write
// in flight, the newest snapshot replacing a queued one, cancel before
// removing the files, errors reported on the UI thread), autosaveIfDue
// through it, and the stroke being drawn in the file.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "../test_util.h"
#include "motion/file_io.h"
#include "ui/commands.h"
#include "ui/recovery_writer.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;

namespace {
std::string fileText(const std::filesystem::path& p) {
  auto t = readWholeFile(p.string());
  return t ? *t : std::string("<absent>");
}

// A render that waits at a gate (the write "in flight" until released).
struct Gate {
  std::atomic<bool> entered{false}, release{false};
  std::function<std::string()> render(std::string text) {
    return [this, text] {
      entered = true;
      while (!release.load()) std::this_thread::yield();
      return text;
    };
  }
  void waitEntered() {
    while (!entered.load()) std::this_thread::yield();
  }
};
}  // namespace

TEST(RecoveryWriter, OneWriteInFlightAndTheNewestSnapshotReplacesAQueuedOne) {
  const auto dir = ms::test::tempDir("recovery-writer");
  const auto path = dir / "sub" / "rec.json";  // the folder is made on the worker
  RecoveryWriter w;
  Gate gate;
  std::atomic<int> rendered{0};
  const auto worker = std::this_thread::get_id();
  std::atomic<bool> offThread{false};
  w.write(
      path.string(),
      [&, r = gate.render("first")] {
        offThread = std::this_thread::get_id() != worker;
        ++rendered;
        return r();
      },
      "origin-1");
  gate.waitEntered();
  EXPECT_TRUE(offThread.load()) << "rendered on the worker";
  EXPECT_FALSE(w.idle());
  // Two more while the first is in flight: the second waits, the third replaces it.
  w.write(
      path.string(),
      [&] {
        ++rendered;
        return std::string("second");
      },
      "origin-2");
  w.write(
      path.string(),
      [&] {
        ++rendered;
        return std::string("third");
      },
      "origin-3");
  EXPECT_EQ(rendered.load(), 1) << "nothing starts while a write is in flight";
  EXPECT_EQ(fileText(path), "<absent>");
  gate.release = true;
  w.wait();
  EXPECT_TRUE(w.idle());
  EXPECT_EQ(rendered.load(), 2) << "the replaced snapshot is never rendered";
  EXPECT_EQ(fileText(path), "third");
  EXPECT_EQ(fileText(path.string() + ".origin"), "origin-3");
  const RecoveryWriter::Stats st = w.stats();
  EXPECT_EQ(st.written, 2);
  EXPECT_EQ(st.superseded, 1);
  EXPECT_GT(st.lastMs, 0);
  EXPECT_FALSE(w.takeError());
}

TEST(RecoveryWriter, CancelDropsTheQueuedWriteAndWaitsForTheRunningOne) {
  const auto dir = ms::test::tempDir("recovery-writer-cancel");
  const std::string path = (dir / "rec.json").string();
  RecoveryWriter w;
  Gate gate;
  w.write(path, gate.render("running"), "");
  gate.waitEntered();
  std::atomic<bool> queuedRendered{false};
  w.write(
      path,
      [&] {
        queuedRendered = true;
        return std::string("queued");
      },
      "");
  std::atomic<bool> returned{false};
  std::thread canceller([&] {
    w.cancelAndWait();
    returned = true;
  });
  for (int i = 0; i < 20000; ++i) std::this_thread::yield();
  EXPECT_FALSE(returned.load()) << "cancelAndWait waits for the write in flight";
  gate.release = true;
  canceller.join();
  EXPECT_TRUE(returned.load());
  EXPECT_EQ(fileText(path), "running");
  // Nothing written after it: removing the file now is final.
  std::filesystem::remove(path);
  w.wait();
  EXPECT_FALSE(queuedRendered.load());
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RecoveryWriter, AFailedWriteIsReportedOnceAndTheDestructorWritesWhatIsQueued) {
  const auto dir = ms::test::tempDir("recovery-writer-fail");
  {
    RecoveryWriter w;
    w.write(
        "/dev/null/no/rec.json", [] { return std::string("x"); }, "");
    w.wait();
    auto err = w.takeError();
    ASSERT_TRUE(err);
    EXPECT_NE(err->str().find("/dev/null/no"), std::string::npos) << err->str();
    EXPECT_FALSE(w.takeError()) << "reported once";
    EXPECT_EQ(w.stats().written, 0);
    w.write((dir / "last.json").string(), [] { return std::string("kept"); }, "o");
  }  // quits: the queued write is written first
  EXPECT_EQ(fileText(dir / "last.json"), "kept");
}

// autosaveIfDue through the worker: the file holds the same text the
// synchronous autosave writes (stroke being drawn included); a save right
// after an autosave leaves no recovery file; a failure is told on the UI thread.
TEST(RecoveryWriter, AutosaveWritesOnTheWorkerWhatTheSynchronousAutosaveWrites) {
  AppState s = ms::test::withRecoveryFile("recovery-writer-autosave", 1);
  s.documentPath = (ms::test::recoveryFolder(s) / "mine.msketch.json").string();
  s.recoveryWriter = std::make_shared<RecoveryWriter>();
  s.now = 5;
  s.penDown = true;
  beginStroke(s, {10, 10}, 0, 1, 0, 0);
  for (int i = 1; i <= 30; ++i) extendStroke(s, {10.0 + 4 * i, 10.0 + 2 * i}, i * 0.01, 0.5, 0, 0);
  ASSERT_TRUE(s.penDown && s.liveStroke);
  ASSERT_TRUE(autosaveIfDue(s)) << "a stroke being drawn is due";
  const std::string expected = serializeSketch(documentWithLiveStroke(s));
  EXPECT_EQ(renderRecovery(recoverySnapshot(s)), expected);
  s.recoveryWriter->wait();
  EXPECT_EQ(fileText(s.recoveryPath), expected);
  EXPECT_EQ(fileText(s.recoveryPath + ".origin"), s.documentPath);
  EXPECT_NE(expected.find("\"strokes\""), std::string::npos);
  s.penDown = false;
  endStroke(s);
  ASSERT_TRUE(autosaveIfDue(s)) << "pen-up: at once";
  ASSERT_TRUE(saveDocument(s, s.documentPath));
  s.recoveryWriter->wait();
  EXPECT_FALSE(std::filesystem::exists(s.recoveryPath)) << "no late write brings the recovery file back";
  EXPECT_FALSE(std::filesystem::exists(s.recoveryPath + ".origin"));

  // A recovery path that cannot be written: the warning comes at a later call, and it is tried again.
  s.recoveryPath = "/dev/null/no/recovery.msketch.json";
  beginStroke(s, {100, 10}, 0, 1, 0, 0);
  extendStroke(s, {140, 50}, 0.1, 0.5, 0, 0);
  endStroke(s);
  s.now = 10;
  ASSERT_TRUE(autosaveIfDue(s));
  s.recoveryWriter->wait();
  const size_t before = s.messages.size();
  s.now = 11.5;
  EXPECT_TRUE(autosaveIfDue(s)) << "the failed autosave is due again";
  ASSERT_GT(s.messages.size(), before);
  EXPECT_NE(s.messages[before].text.find("Autosave failed"), std::string::npos) << s.messages[before].text;
  s.recoveryWriter->wait();
}

TEST(LiveStrokeRecovery, AStrokeBeingDrawnIsInTheRecoveryFileAndComesBack) {
  AppState s = ms::test::withRecoveryFile("ui-live-stroke", 1);
  s.now = 10;
  s.lastAutosaveTime = 9.5;
  s.penDown = true;
  beginStroke(s, {100, 100}, 0, 0.8, 0, 0);
  for (int i = 1; i <= 40; ++i) extendStroke(s, {100.0 + 5 * i, 100.0 + 2 * i}, 0.01 * i, 0.8, 0, 0);
  EXPECT_FALSE(autosaveIfDue(s)) << "not before the interval";
  s.now = 10.6;
  ASSERT_TRUE(autosaveIfDue(s)) << "the stroke being drawn is autosaved at the interval";
  EXPECT_FALSE(std::filesystem::exists(s.recoveryPath + ".tmp"));
  s.now = 12;
  EXPECT_FALSE(autosaveIfDue(s)) << "it did not grow";
  const size_t atFirstSave = s.liveStroke->points.size();
  for (int i = 41; i <= 60; ++i) extendStroke(s, {100.0 + 5 * i, 100.0 + 2 * i}, 0.01 * i, 0.8, 0, 0);
  ASSERT_TRUE(autosaveIfDue(s));
  EXPECT_FALSE(s.dirty) << "a live stroke alone is no edit";
  // The crash: a new session finds the stroke, point for point.
  AppState t = ms::test::newSessionOn(s);
  ASSERT_TRUE(t.recoveryOffer);
  acceptRecovery(t);
  ASSERT_EQ(t.doc.initial.strokes.size(), 1u);
  const auto& got = t.doc.initial.strokes[0].points;
  const auto& drawn = s.liveStroke->points;
  ASSERT_EQ(got.size(), drawn.size());
  EXPECT_GT(got.size(), atFirstSave);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, drawn[i].x, 1e-3);
    EXPECT_NEAR(got[i].y, drawn[i].y, 1e-3);
    EXPECT_NEAR(got[i].t, drawn[i].t, 1e-3);
  }
  // Pen-up commits it (one stroke, saved at once); no duplicate in the file.
  s.penDown = false;
  endStroke(s);
  ASSERT_TRUE(autosaveIfDue(s));
  AppState u = ms::test::newSessionOn(s);
  ASSERT_TRUE(u.recoveryOffer);
  EXPECT_EQ(u.recoveryOffer->initial.strokes.size(), 1u);
}

TEST(LiveStrokeRecovery, ALineBeingDrawnIsRecoveredAsALineOfTheNearestJoint) {
  AppState s;
  s.doc.initial.joints[int(SketchJoint::root)] = Vec2{300, 300};
  s.doc.initial.joints[int(SketchJoint::r_wrist)] = Vec2{100, 200};
  s.layer = Layer::trajectories;
  beginStroke(s, {105, 195}, 0, 1, 0, 0);
  for (int i = 1; i <= 10; ++i) extendStroke(s, {105.0 + 10 * i, 195.0}, 0.02 * i, 1, 0, 0);
  SketchDocument d = documentWithLiveStroke(s);
  ASSERT_EQ(d.trajectories.size(), 1u);
  EXPECT_EQ(d.trajectories[0].joint, SketchJoint::r_wrist);
  EXPECT_EQ(d.trajectories[0].points.size(), s.liveStroke->points.size());
  EXPECT_TRUE(s.doc.trajectories.empty()) << "the document itself is unchanged";
  // A stroke dropped without an edit leaves the recovery file too.
  auto dir = ms::test::tempDir("ui-live-dropped");
  s.recoveryPath = (dir / "recovery.msketch.json").string();
  s.now = 5;
  ASSERT_TRUE(autosaveIfDue(s));
  s.liveStroke.reset();
  s.now = 7;
  ASSERT_TRUE(autosaveIfDue(s));
  auto back = loadSketch(s.recoveryPath);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->trajectories.empty());
}
