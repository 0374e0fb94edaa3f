// Feedback that does not go stale: the status line drops a message once the
// sketch changed after it, a failed open says what the canvas really holds
// and its Dismiss clears every trace of it, and a line drawn far from any joint
// is warned about in the step the user is in.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "../test_util.h"
#include "ui/commands.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;
using ms::test::drawLine;

namespace {
const std::string kWave = std::string(MS_UI_TEST_DATA) + "/wave.msketch.json";
const std::string kBroken = std::string(MS_UI_TEST_DATA) + "/broken.msketch.json";

std::string statusText(const AppState& s) {
  const Message* m = statusLineMessage(s);
  return m ? m->text : "";
}
}  // namespace

TEST(UiMessages, StatusLineMessageGoesOnceTheSketchChanges) {
  AppState s;
  newDocument(s);
  EXPECT_NE(statusText(s).find("New sketch"), std::string::npos) << statusText(s);
  drawLine(s, {100, 100}, {300, 150}, 20);
  EXPECT_EQ(statusText(s).find("New sketch"), std::string::npos)
      << "the T-pose has a stroke now: 'draw the T-pose' is stale, got: " << statusText(s);

  const auto dir = ms::test::tempDir("ui-messages-saved");
  const std::string path = (dir / "a.msketch.json").string();
  ASSERT_TRUE(saveDocument(s, path));
  EXPECT_NE(statusText(s).find("Saved"), std::string::npos) << statusText(s);
  // A step's word, then a step change that clears it: the older "Saved" may
  // come back only while it is still true.
  setStep(s, WorkflowStep::labels);
  postMessage(s, Message::warning, "about the labels", stepTopic(WorkflowStep::labels));
  EXPECT_EQ(statusText(s), "about the labels");
  setStep(s, WorkflowStep::postures);
  EXPECT_NE(statusText(s).find("Saved"), std::string::npos) << "nothing changed since the save";
  drawLine(s, {400, 400}, {500, 450}, 10);
  EXPECT_EQ(statusText(s).find("Saved"), std::string::npos)
      << "the sketch differs from the saved file now; got: " << statusText(s);
  undo(s);
  EXPECT_NE(statusText(s).find("Undid"), std::string::npos) << "undo says what it undid: " << statusText(s);
}

// The Sketch tab's refinement words ("Refined motion: bones ...") are about that tab: on the Glove, Script, Search
// and Keys tabs the status line does not show them; a word of no tab shows on every tab.
TEST(UiMessages, TheSketchTabsRefinementWordsStayOnTheSketchTab) {
  AppState s;
  postSketchTabMessage(s, Message::info, "Refined motion: bones 1.5\u00b0 / 1.5\u00b0 from the figures");
  EXPECT_EQ(statusText(s).rfind("Refined motion", 0), 0u) << statusText(s);
  for (SideTab other : {SideTab::glove, SideTab::script, SideTab::search, SideTab::keys}) {
    s.tab = other;
    EXPECT_EQ(statusText(s), "") << "another tab shows the Sketch tab's refinement";
  }
  s.tab = SideTab::sketch;
  EXPECT_EQ(statusText(s).rfind("Refined motion", 0), 0u) << "back on the Sketch tab: " << statusText(s);
  s.tab = SideTab::glove;
  postMessage(s, Message::info, "Exported the refined motion to x.bvh");
  EXPECT_EQ(statusText(s), "Exported the refined motion to x.bvh");
  s.tab = SideTab::sketch;
  EXPECT_EQ(statusText(s), "Exported the refined motion to x.bvh");
}

TEST(UiMessages, FailedOpenKeepsTheSketchSaysSoAndDismissClearsTheStatusLine) {
  AppState s;
  ASSERT_TRUE(openDocument(s, kWave));
  const int ink = int(s.doc.tpose.strokes.size() + s.doc.initial.strokes.size());
  ASSERT_GT(ink, 0);
  EXPECT_FALSE(openDocument(s, kBroken));
  ASSERT_TRUE(s.documentError.has_value());
  EXPECT_EQ(int(s.doc.tpose.strokes.size() + s.doc.initial.strokes.size()), ink) << "the sketch is kept";
  const std::string note = documentErrorNote(s);
  EXPECT_EQ(note.find("new, empty sketch"), std::string::npos) << note;
  EXPECT_NE(note.find("still open"), std::string::npos) << note;
  const Message* m = statusLineMessage(s);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->tier, Message::error);
  EXPECT_NE(m->text.find("broken.msketch.json"), std::string::npos);
  EXPECT_EQ(m->text.find(kBroken, m->text.find(kBroken) + 1), std::string::npos) << "the path once: " << m->text;

  dismissDocumentError(s);
  EXPECT_FALSE(s.documentError.has_value());
  m = statusLineMessage(s);
  EXPECT_TRUE(m == nullptr || m->text.find("Could not open") == std::string::npos)
      << "dismissed, yet the status line still says: " << m->text;

  AppState fresh;  // a failed open on an empty window: there the canvas is a new, empty sketch
  EXPECT_FALSE(openDocument(fresh, kBroken));
  EXPECT_NE(documentErrorNote(fresh).find("new, empty sketch"), std::string::npos);
  ASSERT_TRUE(openDocument(fresh, kWave));
  EXPECT_EQ(latestMessage(fresh, kOpenErrorTopic), nullptr) << "a good open clears the old failure";
}

TEST(UiMessages, LineFarFromAnyJointIsWarnedInTheStepTheUserIsIn) {
  AppState s;
  ASSERT_TRUE(openDocument(s, kWave));
  ASSERT_TRUE(s.doc.initial.joints[int(SketchJoint::root)].has_value());
  setStep(s, WorkflowStep::findMotion);
  setLayer(s, Layer::trajectories);  // step 5's "Lines" button
  // Far outside the figure: the nearest joint is hundreds of pixels away.
  const size_t before = s.doc.trajectories.size();
  drawLine(s, {s.doc.canvasWidth - 20, s.doc.canvasHeight - 20}, {s.doc.canvasWidth - 120, s.doc.canvasHeight - 60},
           12);
  ASSERT_EQ(s.doc.trajectories.size(), before + 1);
  const Message* m = latestMessage(s, stepTopic(WorkflowStep::findMotion));
  ASSERT_NE(m, nullptr) << "the warning must show in step 5, where the line was drawn";
  EXPECT_NE(m->text.find("far from it"), std::string::npos) << m->text;
}

// A new sketch starts with the whole paper in view: not the zoom, pan or
// fitted drawing of the sketch before, which left the paper's bottom cut off
// at 1024x600 in the walk-through (an Open keeps the view:
// UiCommands.ADrawingBeyondTheCanvasOpensWithAllOfItInView).
TEST(UiCanvasView, NewShowsTheWholePaper) {
  AppState s;
  s.canvas.panelOrigin = {308, 62}, s.canvas.panelSize = {456, 500};  // the 1024x600 layout's canvas panel
  const std::string beyond = std::string(MS_UI_TEST_DATA) + "/walk35/mouse_jump2_suggested.msketch.json";
  ASSERT_TRUE(openDocument(s, beyond));
  const bool fitted = s.fitDrawingPending || s.canvas.zoom != 1 || s.canvas.pan.x != 0 || s.canvas.pan.y != 0;
  ASSERT_TRUE(fitted) << "its arms reach above the paper: the view is fitted to the drawing";
  newDocument(s);
  EXPECT_FALSE(s.fitDrawingPending);
  EXPECT_EQ(s.canvas.zoom, 1.0);
  EXPECT_EQ(s.canvas.pan.x, 0.0);
  EXPECT_EQ(s.canvas.pan.y, 0.0);

  s.canvas.zoomAbout({500, 300}, 2.5);
  s.canvas.rotationDegrees = 15;
  ASSERT_NE(s.canvas.zoom, 1.0);
  newDocument(s);
  EXPECT_EQ(s.canvas.zoom, 1.0);
  EXPECT_EQ(s.canvas.rotationDegrees, 0.0);
}

// Results found while drawing in step 3 or 4: the word says where the list is
// (step 5), since the list is not on screen there.
TEST(UiMessages, ResultsFoundOutsideStep5SayWhereTheListIs) {
  AppState s;
  ASSERT_TRUE(openDocument(s, kWave));
  s.retrieve = [](const SketchDocument&, JobProgress&) -> Expected<std::vector<ResultRow>> {
    ResultRow r;
    r.clipIndex = -1;  // no library clip
    return std::vector<ResultRow>{r, r};
  };
  for (WorkflowStep st : {WorkflowStep::labels, WorkflowStep::findMotion}) {
    setStep(s, st);
    startRetrieval(s);
    while (s.retrievalJob) pollRetrieval(s), std::this_thread::yield();
    const Message* m = statusLineMessage(s);
    ASSERT_NE(m, nullptr);
    EXPECT_NE(m->text.find("2 motions found"), std::string::npos) << m->text;
    EXPECT_EQ(m->text.find("in step 5") != std::string::npos, st != WorkflowStep::findMotion) << m->text;
  }
}
