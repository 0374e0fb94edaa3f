// Nothing lost: actions that replace the document ask first when the sketch
// differs from its saved file, and "unsaved" is the content, not an edit count.
#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.h"
#include "ui/commands.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;
using ms::test::drawLine;

namespace {
const std::string kWave = std::string(MS_UI_TEST_DATA) + "/wave.msketch.json";
}  // namespace

TEST(UiUnsaved, UndoingBackToTheSavedStateIsNotUnsaved) {
  AppState s;
  EXPECT_FALSE(hasUnsavedChanges(s)) << "a fresh empty sketch";
  drawLine(s, {100, 100}, {300, 150}, 20);
  EXPECT_TRUE(hasUnsavedChanges(s));
  undo(s);
  EXPECT_TRUE(s.dirty) << "the edit flag still says changed";
  EXPECT_FALSE(hasUnsavedChanges(s)) << "but the content is the saved (empty) one again";
  redo(s);
  EXPECT_TRUE(hasUnsavedChanges(s));

  ASSERT_TRUE(openDocument(s, kWave));
  EXPECT_FALSE(hasUnsavedChanges(s));
  setLayer(s, Layer::closing);
  const size_t before = s.doc.closing.strokes.size();
  drawLine(s, {400, 400}, {500, 450}, 10);
  ASSERT_EQ(s.doc.closing.strokes.size(), before + 1);
  const auto& drawn = s.doc.closing.strokes.back().points;
  beginErase(s);
  eraseAt(s, {drawn[drawn.size() / 2].x, drawn[drawn.size() / 2].y}, 4);
  ASSERT_EQ(s.doc.closing.strokes.size(), before) << "the eraser took the stroke";
  EXPECT_FALSE(hasUnsavedChanges(s)) << "drawn and erased: the file's content again";
  undo(s);
  EXPECT_TRUE(hasUnsavedChanges(s)) << "the stroke is back, still not in the file";
  undo(s);
  EXPECT_FALSE(hasUnsavedChanges(s));

  const auto dir = ms::test::tempDir("ui-unsaved-save");
  drawLine(s, {10, 10}, {60, 60}, 8);
  ASSERT_TRUE(saveDocument(s, (dir / "a.msketch.json").string()));
  EXPECT_FALSE(hasUnsavedChanges(s));
  undo(s);
  EXPECT_TRUE(hasUnsavedChanges(s)) << "undo past the save differs from the file";
}

TEST(UiUnsaved, NewAndOpenAskFirstAndCancelKeepsTheStroke) {
  AppState s;
  setStep(s, WorkflowStep::postures);
  drawLine(s, {100, 100}, {300, 150}, 20);
  ASSERT_EQ(s.doc.initial.strokes.size(), 1u);

  requestNew(s);
  ASSERT_TRUE(s.pendingReplace) << "New with unsaved work must ask";
  EXPECT_EQ(s.doc.initial.strokes.size(), 1u) << "nothing replaced before the answer";
  EXPECT_NE(s.pendingReplace->what.find("new"), std::string::npos);
  requestOpen(s, kWave);  // a second request while asking is ignored
  resolvePendingReplace(s, UnsavedChoice::cancel);
  EXPECT_FALSE(s.pendingReplace);
  EXPECT_EQ(s.doc.initial.strokes.size(), 1u) << "Cancel keeps the stroke";
  EXPECT_TRUE(hasUnsavedChanges(s));

  requestOpen(s, kWave);
  ASSERT_TRUE(s.pendingReplace);
  EXPECT_NE(s.pendingReplace->what.find("wave.msketch.json"), std::string::npos);
  EXPECT_EQ(s.doc.initial.strokes.size(), 1u);
  resolvePendingReplace(s, UnsavedChoice::discard);
  EXPECT_EQ(s.documentPath, kWave) << "Discard opens";
  EXPECT_FALSE(hasUnsavedChanges(s));

  // Nothing unsaved: New runs at once, back to step 1 on the T-pose layer.
  setStep(s, WorkflowStep::trajectories);
  requestNew(s);
  EXPECT_FALSE(s.pendingReplace);
  EXPECT_TRUE(s.doc.initial.strokes.empty());
  EXPECT_EQ(s.step, WorkflowStep::tpose);
  EXPECT_EQ(s.layer, Layer::tpose);
  EXPECT_EQ(s.tool, Tool::pen);
}

TEST(UiUnsaved, SaveAtThePromptSavesThenReplaces) {
  const auto dir = ms::test::tempDir("ui-unsaved-prompt");
  AppState s;
  s.savePath = (dir / "kept.msketch.json").string();
  drawLine(s, {100, 100}, {300, 150}, 20);
  requestNew(s);
  ASSERT_TRUE(s.pendingReplace);
  resolvePendingReplace(s, UnsavedChoice::save);
  EXPECT_FALSE(s.pendingReplace);
  EXPECT_TRUE(s.doc.initial.strokes.empty()) << "saved, then New ran";
  auto kept = loadSketch(s.savePath);
  ASSERT_TRUE(kept) << kept.error().str();
  EXPECT_EQ(kept->initial.strokes.size(), 1u) << "the stroke is in the file";

  // No file at all: Save goes through the Save-as dialog; the action waits for it.
  AppState t;
  drawLine(t, {100, 100}, {300, 150}, 20);
  requestQuit(t);
  ASSERT_TRUE(t.pendingReplace);
  EXPECT_FALSE(t.quitConfirmed);
  resolvePendingReplace(t, UnsavedChoice::save);
  ASSERT_TRUE(t.pendingReplace);
  EXPECT_TRUE(t.pendingReplace->awaitingSave);
  EXPECT_TRUE(t.showSavePrompt);
  EXPECT_FALSE(t.quitConfirmed);
  ASSERT_TRUE(saveDocument(t, (dir / "dialog.msketch.json").string()));
  EXPECT_TRUE(t.quitConfirmed) << "quit once the dialog saved";
  EXPECT_FALSE(t.pendingReplace);

  // Quit with nothing unsaved does not ask; Cancel at the prompt takes back the quit request.
  AppState u;
  requestQuit(u);
  EXPECT_TRUE(u.quitConfirmed);
  AppState v;
  drawLine(v, {1, 1}, {50, 50}, 5);
  requestQuit(v);
  resolvePendingReplace(v, UnsavedChoice::cancel);
  EXPECT_FALSE(v.quitRequested);
  EXPECT_FALSE(v.quitConfirmed);
}

#include "ui/elide.h"

// Labels that do not fit are cut with "..." at a character boundary.
TEST(UiElide, CutsToTheRoomAtACharacterBoundary) {
  auto sevenPx = [](const std::string& t) {  // 7 px per UTF-8 character
    float n = 0;
    for (unsigned char c : t) n += (c & 0xC0) != 0x80 ? 7.f : 0.f;
    return n;
  };
  EXPECT_EQ(elideToWidth("walk_normal_001", 200, sevenPx), "walk_normal_001");
  const std::string cut = elideToWidth("walk_normal_001", 70, sevenPx);
  EXPECT_EQ(cut, "walk_no...");
  EXPECT_LE(sevenPx(cut), 70);
  const std::string accents = elideToWidth("d\xc3\xa9j\xc3\xa0 vu, again", 50, sevenPx);  // "déjà vu, again"
  EXPECT_EQ(accents, "d\xc3\xa9j\xc3\xa0...");
  EXPECT_EQ(elideToWidth("abc", 5, sevenPx), "...") << "no room: only the dots";
}
