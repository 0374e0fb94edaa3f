// Which step a sketch starts on when it replaces the document: --open, File > Open, a recovered autosave and
// New all put it where it needs work (stepDocumentNeeds), whatever step the user was in before.
#include <gtest/gtest.h>

#include <string>

#include "../test_util.h"
#include "sketch/document.h"
#include "ui/commands.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;
using ms::test::drawLine;

namespace {
const std::string kData = MS_UI_TEST_DATA;

// A fresh window state on step `step`, as a user who clicked its header.
AppState onStep(WorkflowStep step) {
  AppState s;
  setStep(s, step);
  return s;
}
}  // namespace

TEST(UiOpenStep, TheStepADocumentNeedsFollowsWhatIsDrawn) {
  SketchDocument d;
  EXPECT_EQ(stepDocumentNeeds(d), WorkflowStep::tpose) << "nothing drawn";
  d.tpose.joints[int(SketchJoint::root)] = Vec2{100, 100};  // a generated T-pose: joints, no ink
  EXPECT_EQ(stepDocumentNeeds(d), WorkflowStep::postures);
  d.tpose = {};
  d.tpose.strokes.push_back({{{10, 10}, {20, 30}}, ""});  // a T-pose of ink, not labelled: perhaps unfinished
  EXPECT_EQ(stepDocumentNeeds(d), WorkflowStep::tpose);
  d.initial.strokes.push_back({{{40, 10}, {50, 30}}, ""});
  EXPECT_EQ(stepDocumentNeeds(d), WorkflowStep::labels) << "both drawn, nothing labelled";
  d.closing.strokes.push_back({{{70, 10}, {80, 30}}, ""});
  EXPECT_EQ(stepDocumentNeeds(d), WorkflowStep::labels);
  d.tpose = {};
  EXPECT_EQ(stepDocumentNeeds(d), WorkflowStep::tpose) << "postures without a T-pose";
}

// File > Open puts the sketch on the step --open starts it on (both go through openDocument), not on the step the
// user happened to be in; a failed open leaves the step with the sketch.
TEST(UiOpenStep, FileOpenLandsOnTheStepTheSketchNeedsFromAnyStep) {
  const struct {
    const char* file;
    WorkflowStep expected;
  } cases[] = {
      {"wave.msketch.json", WorkflowStep::labels},  // labelled throughout, with lines
      {"walk48/mouse_jump3_suggested.msketch.json", WorkflowStep::labels},
      {"mouse_walker_caret_arms.msketch.json", WorkflowStep::labels},  // three figures drawn, no joint placed
      {"mouse_hand_on_head.msketch.json", WorkflowStep::tpose},        // only the T-pose drawn, not labelled
  };
  for (const auto& c : cases)
    for (int from = 0; from < 5; ++from) {
      AppState s = onStep(WorkflowStep(from));
      requestOpen(s, kData + "/" + c.file);  // File > Open, nothing unsaved: at once
      ASSERT_FALSE(s.documentError) << c.file;
      EXPECT_EQ(s.step, c.expected) << c.file << " opened from step " << from + 1;
      EXPECT_FALSE(s.stepFolded);
      if (c.expected == WorkflowStep::labels) {
        EXPECT_EQ(s.tool, Tool::label) << "step 3 labels: " << c.file;
        EXPECT_NE(s.layer, Layer::trajectories) << c.file;
      } else {
        EXPECT_EQ(s.layer, Layer::tpose) << "step 1 draws the T-pose: " << c.file;
        EXPECT_EQ(s.tool, Tool::pen);
      }
    }
  // A T-pose with its joints and nothing else (generated, or labelled first): step 2, the postures.
  const auto dir = ms::test::tempDir("ui-open-step-tpose");
  AppState generated;
  generated.doc.tpose.joints[int(SketchJoint::root)] = Vec2{300, 300};
  generated.doc.tpose.joints[int(SketchJoint::neck)] = Vec2{300, 200};
  ASSERT_TRUE(saveDocument(generated, (dir / "tpose.msketch.json").string()));
  AppState s5 = onStep(WorkflowStep::findMotion);
  requestOpen(s5, (dir / "tpose.msketch.json").string());
  EXPECT_EQ(s5.step, WorkflowStep::postures);
  EXPECT_EQ(s5.layer, Layer::initial) << "step 2 draws the first posture";
  AppState s = onStep(WorkflowStep::trajectories);
  drawLine(s, {100, 100}, {200, 160}, 10);
  requestOpen(s, kData + "/broken.msketch.json");
  resolvePendingReplace(s, UnsavedChoice::discard);
  ASSERT_TRUE(s.documentError);
  EXPECT_EQ(s.step, WorkflowStep::trajectories) << "the sketch stays, and so does its step";
}

// An open asked about (unsaved work) lands on the same step once the user lets it run.
TEST(UiOpenStep, AnOpenAfterTheUnsavedQuestionLandsOnTheSameStep) {
  AppState s = onStep(WorkflowStep::postures);
  drawLine(s, {100, 100}, {200, 160}, 10);
  setStep(s, WorkflowStep::findMotion);
  requestOpen(s, kData + "/wave.msketch.json");
  ASSERT_TRUE(s.pendingReplace);
  EXPECT_EQ(s.step, WorkflowStep::findMotion) << "nothing changes while asking";
  resolvePendingReplace(s, UnsavedChoice::discard);
  EXPECT_EQ(s.step, WorkflowStep::labels);
}

// A recovered autosave is opened like a file: a crash in step 2 of a sketch whose figures are drawn comes back on
// the labels (a new session starts on step 1); New goes back to step 1 from anywhere.
TEST(UiOpenStep, ARecoveredAutosaveAndNewChooseTheStepAsOpenDoes) {
  AppState crashed = ms::test::withRecoveryFile("ui-open-step-recovery", 30);
  setStep(crashed, WorkflowStep::tpose);
  drawLine(crashed, {100, 100}, {200, 300}, 10);  // step 1: the T-pose
  setStep(crashed, WorkflowStep::postures);
  drawLine(crashed, {500, 100}, {600, 300}, 10);
  ASSERT_TRUE(autosaveIfDue(crashed));
  AppState t = ms::test::newSessionOn(crashed);
  setStep(t, WorkflowStep::tpose);  // as the program starts
  ASSERT_TRUE(t.recoveryOffer);
  acceptRecovery(t);
  ASSERT_EQ(t.doc.initial.strokes.size(), 1u);
  EXPECT_EQ(t.step, WorkflowStep::labels);
  EXPECT_EQ(t.step, stepDocumentNeeds(t.doc));
  EXPECT_EQ(t.tool, Tool::label);

  for (int from = 0; from < 5; ++from) {
    AppState s = onStep(WorkflowStep(from));
    requestNew(s);
    EXPECT_EQ(s.step, WorkflowStep::tpose) << "New from step " << from + 1;
    EXPECT_EQ(s.layer, Layer::tpose);
    EXPECT_EQ(s.tool, Tool::pen);
  }
}

// The joint chosen in step 3's list is the old sketch's choice: opening another, or New, starts the list afresh
// (walk59: "> l_toe" stayed chosen on the next sketch, and its next press would have grabbed that joint).
TEST(UiOpenStep, TheJointChosenInTheListIsForgottenWithTheSketch) {
  AppState s;
  ASSERT_TRUE(openDocument(s, kData + "/wave.msketch.json"));
  const SketchJoint first = s.labelJoint;  // the first joint the sketch lacks (its toes) or the root
  s.labelJoint = SketchJoint::r_elbow, s.labelJointPicked = true;
  ASSERT_TRUE(openDocument(s, kData + "/wave.msketch.json"));
  EXPECT_FALSE(s.labelJointPicked);
  EXPECT_EQ(s.labelJoint, first);
  s.labelJoint = SketchJoint::l_toe, s.labelJointPicked = true;
  newDocument(s);
  EXPECT_FALSE(s.labelJointPicked);
  EXPECT_EQ(s.labelJoint, SketchJoint::root) << "a blank sketch's list starts at its first joint";
}
