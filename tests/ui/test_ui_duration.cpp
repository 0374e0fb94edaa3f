// The Sketch tab's motion duration (step 4, SketchDocument::durationSeconds): an undoable edit of the
// document that the search sees, and that refreshes the results as a stroke does.
#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "../test_util.h"
#include "ui/commands.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;

TEST(UiDuration, SettingTheDurationIsUndoableAndTheSearchAsYouDrawRunsWithIt) {
  AppState s;
  ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  ASSERT_FALSE(s.doc.durationSeconds.has_value()) << "the test sketch has no duration";
  s.resultsAsYouDraw = true;
  s.tab = SideTab::sketch;
  s.clips.emplace_back();  // a library to search (an empty one is not searched as you draw)
  int calls = 0;
  std::optional<double> seen;
  s.retrieve = [&](const SketchDocument& d, JobProgress&) -> Expected<std::vector<ResultRow>> {
    ++calls;
    seen = d.durationSeconds;
    return std::vector<ResultRow>{};
  };
  auto searchNow = [&] {
    searchAsYouDraw(s);
    while (s.retrievalJob) pollRetrieval(s), std::this_thread::yield();
  };
  searchNow();
  const int before = calls;
  EXPECT_FALSE(seen.has_value());

  setSketchDuration(s, 1.6);
  ASSERT_TRUE(s.doc.durationSeconds.has_value());
  EXPECT_DOUBLE_EQ(*s.doc.durationSeconds, 1.6);
  EXPECT_EQ(s.history.undoLabel(), "Set duration 1.60 s");
  EXPECT_TRUE(hasUnsavedChanges(s));
  searchNow();
  EXPECT_EQ(calls, before + 1) << "the results refresh after the change, as after a stroke";
  ASSERT_TRUE(seen.has_value()) << "the search is given the duration";
  EXPECT_DOUBLE_EQ(*seen, 1.6);

  const auto editsNow = s.editCount;
  setSketchDuration(s, 1.6);   // the same: no edit
  setSketchDuration(s, -2.0);  // out of range: ignored
  setSketchDuration(s, 1e6);
  EXPECT_EQ(s.editCount, editsNow);
  EXPECT_DOUBLE_EQ(*s.doc.durationSeconds, 1.6);

  setSketchDuration(s, std::nullopt);
  EXPECT_FALSE(s.doc.durationSeconds.has_value());
  EXPECT_EQ(s.history.undoLabel(), "Duration: any");
  undo(s);
  ASSERT_TRUE(s.doc.durationSeconds.has_value()) << "undo brings the duration back";
  EXPECT_DOUBLE_EQ(*s.doc.durationSeconds, 1.6);
  undo(s);
  EXPECT_FALSE(s.doc.durationSeconds.has_value()) << "and then the sketch as opened";
  searchNow();
  EXPECT_FALSE(seen.has_value()) << "the search after undo runs without it";
  // Written with the sketch.
  setSketchDuration(s, 2.25);
  auto back = parseSketch(serializeSketch(s.doc), "x.json");
  ASSERT_TRUE(back.ok()) << back.error().str();
  ASSERT_TRUE(back->durationSeconds.has_value());
  EXPECT_DOUBLE_EQ(*back->durationSeconds, 2.25);
}
