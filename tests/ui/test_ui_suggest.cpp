// "Suggest missing joints" on the T-pose (from the strokes alone) and on a
// posture; its word shows in step 3 and goes when the step changes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sketch/document.h"
#include "sketch/facing.h"
#include "ui/commands.h"

using namespace ms;
using namespace ms::ui;

namespace {
void stroke(AppState& s, std::vector<Vec2> pts) {
  beginStroke(s, pts[0], 0, 1, 0, 0);
  for (size_t i = 1; i < pts.size(); ++i) {
    const Vec2 a = pts[i - 1], b = pts[i];
    for (int k = 1; k <= 12; ++k) extendStroke(s, a + (b - a) * (k / 12.0), 0.01 * double(i * 12 + k), 1, 0, 0);
  }
  endStroke(s);
}
void stickFigure(AppState& s, double cx) {  // a round head, a body line, arms across, legs down
  std::vector<Vec2> head;
  for (int i = 0; i <= 40; ++i) head.push_back({cx + 40 * std::sin(i * M_PI / 20), 280 - 40 * std::cos(i * M_PI / 20)});
  stroke(s, head);
  stroke(s, {{cx, 320}, {cx, 500}});
  stroke(s, {{cx - 170, 340}, {cx + 170, 340}});
  stroke(s, {{cx - 40, 700}, {cx - 25, 520}, {cx, 500}, {cx + 25, 520}, {cx + 40, 700}});
}
}  // namespace

TEST(UiSuggest, TheTPoseIsLabelledFromItsStrokes) {
  AppState s;
  s.smoothing = 0;
  setStep(s, WorkflowStep::tpose);
  stickFigure(s, 300);
  setStep(s, WorkflowStep::labels);
  setLayer(s, Layer::tpose);
  acceptJointSuggestions(s, Layer::tpose);
  for (int j = 0; j < kRequiredSketchJoints; ++j) EXPECT_TRUE(s.doc.tpose.joints[j]) << sketchJointName(j);
  const Message* m = latestMessage(s, stepTopic(WorkflowStep::labels));
  ASSERT_TRUE(m);
  EXPECT_NE(m->text.find("Placed 16 joints"), std::string::npos) << m->text;
  EXPECT_EQ(m->text.find("T-pose joints"), std::string::npos) << "no longer refused on the T-pose";
  // Where a person would put them: hands at the arm line's ends, feet at the legs' ends, the root where they meet.
  EXPECT_NEAR(s.doc.tpose.at(SketchJoint::l_wrist).x, 470, 6);
  EXPECT_NEAR(s.doc.tpose.at(SketchJoint::r_wrist).x, 130, 6);
  EXPECT_NEAR(s.doc.tpose.at(SketchJoint::l_ankle).y, 700, 6);
  EXPECT_GT(s.doc.tpose.at(SketchJoint::l_ankle).x, s.doc.tpose.at(SketchJoint::r_ankle).x)
      << "the character's left on the right";
  EXPECT_NEAR(s.doc.tpose.at(SketchJoint::root).y, 500, 8);
  EXPECT_NEAR(s.doc.tpose.at(SketchJoint::head).y, 280, 8);
  // The posture from the T-pose's proportions; arms hanging on their strokes, not level in mid-air.
  setLayer(s, Layer::initial);
  stickFigure(s, 800);
  s.doc.initial.strokes.erase(s.doc.initial.strokes.begin() + 2);  // the arm line, replaced by two hanging arms
  stroke(s, {{800, 340}, {760, 420}, {750, 500}});
  stroke(s, {{800, 340}, {840, 420}, {850, 500}});
  acceptJointSuggestions(s, Layer::initial);
  ASSERT_TRUE(s.doc.initial.has(SketchJoint::l_wrist));
  EXPECT_NEAR(s.doc.initial.at(SketchJoint::l_wrist).y, 500, 6) << "the wrist at the hanging arm's end";
  EXPECT_NEAR(s.doc.initial.at(SketchJoint::l_elbow).x, 840, 8) << "the elbow at the arm's bend";
  EXPECT_NEAR(s.doc.initial.at(SketchJoint::l_elbow).y, 420, 8);
  // The step's word goes with the step.
  setStep(s, WorkflowStep::trajectories);
  EXPECT_FALSE(latestMessage(s, stepTopic(WorkflowStep::labels)));
}

// One press of Suggest in step 3 labels every drawn figure, the T-pose first, whichever figure is on show,
// and one Ctrl+Z takes all of it back.
TEST(UiSuggest, OnePressLabelsEveryFigureAndOneUndoTakesItBack) {
  AppState s;
  s.smoothing = 0;
  setStep(s, WorkflowStep::tpose);
  stickFigure(s, 300);
  for (auto [layer, cx] : {std::pair{Layer::initial, 800.0}, std::pair{Layer::closing, 1250.0}}) {
    setLayer(s, layer);
    stickFigure(s, cx);
    layerFigure(s.doc, layer).strokes.erase(layerFigure(s.doc, layer).strokes.begin() + 2);  // arms hanging instead
    stroke(s, {{cx, 340}, {cx - 40, 420}, {cx - 50, 500}});
    stroke(s, {{cx, 340}, {cx + 40, 420}, {cx + 50, 500}});
  }
  setStep(s, WorkflowStep::labels);
  setLayer(s, Layer::closing);  // the user looks at the closing posture and presses Suggest
  const size_t undoBefore = s.history.undoStack.size();
  suggestJointsOnEveryFigure(s);
  for (Layer l : {Layer::tpose, Layer::initial, Layer::closing})
    for (int j = 0; j < kRequiredSketchJoints; ++j)
      EXPECT_TRUE(layerFigure(s.doc, l).joints[j]) << layerName(l) << " " << sketchJointName(j);
  EXPECT_EQ(s.history.undoStack.size(), undoBefore + 1) << "one undo step";
  EXPECT_NEAR(s.doc.tpose.at(SketchJoint::l_wrist).x, 470, 6) << "the T-pose's hand at its arm line's end";
  EXPECT_NEAR(s.doc.initial.at(SketchJoint::l_wrist).y, 500, 6) << "a posture's hand at its hanging arm's end";
  EXPECT_NEAR(s.doc.closing.at(SketchJoint::r_wrist).x, 1200, 6);
  const Message* m = latestMessage(s, stepTopic(WorkflowStep::labels));
  ASSERT_TRUE(m);
  for (const char* what : {"16 on the T-pose", "16 on the initial posture", "16 on the closing posture"})
    EXPECT_NE(m->text.find(what), std::string::npos) << m->text;
  suggestJointsOnEveryFigure(s);  // all placed: a word, no edit
  EXPECT_EQ(s.history.undoStack.size(), undoBefore + 1);
  undo(s);
  for (Layer l : {Layer::tpose, Layer::initial, Layer::closing})
    EXPECT_FALSE(layerFigure(s.doc, l).has(SketchJoint::root)) << layerName(l);
}

TEST(UiSuggest, AFigureThatDoesNotReadSaysWhyAndGuessesAreMarked) {
  AppState s;
  setStep(s, WorkflowStep::labels);
  setLayer(s, Layer::tpose);
  stroke(s, {{100, 100}, {300, 100}});  // one line: no figure
  acceptJointSuggestions(s, Layer::tpose);
  const Message* m = latestMessage(s, stepTopic(WorkflowStep::labels));
  ASSERT_TRUE(m);
  EXPECT_NE(m->text.find("hands and both feet"), std::string::npos) << m->text;
  // A guess placed by hand is no longer a guess.
  s.uncertainJoints[0][int(SketchJoint::head)] = true;
  setJoint(s, Layer::tpose, SketchJoint::head, {200, 50});
  EXPECT_FALSE(s.uncertainJoints[0][int(SketchJoint::head)]);
  EXPECT_FALSE(latestMessage(s, stepTopic(WorkflowStep::labels))) << "placing a joint answers the message";
}

#include <atomic>
#include <thread>

// Results as you draw: a finished edit of a complete sketch searches again
// on the worker; opening a file, an incomplete sketch or a held pen do not.
TEST(UiSuggest, ResultsRefreshAfterEachEditOnceTheSketchIsComplete) {
  AppState s;
  std::atomic<int> calls{0};
  s.retrieve = [&calls](const SketchDocument&, JobProgress&) -> Expected<std::vector<ResultRow>> {
    ++calls;
    ResultRow r;
    r.score = 2.5;
    return std::vector<ResultRow>{r};
  };
  auto settle = [&] {
    searchAsYouDraw(s);
    while (s.retrievalJob) pollRetrieval(s), std::this_thread::yield();
  };
  ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  settle();
  EXPECT_EQ(calls.load(), 0) << "opening is not an edit";
  setJoint(s, Layer::initial, SketchJoint::l_wrist, s.doc.initial.at(SketchJoint::l_wrist) + Vec2{1, 1}, "Move joint");
  settle();
  EXPECT_EQ(calls.load(), 0) << "an empty library is not searched at every edit (Find motion says it is empty)";
  EXPECT_TRUE(
      std::none_of(s.messages.begin(), s.messages.end(), [](const auto& m) { return m.tier == Message::error; }));
  s.clips.emplace_back();  // a library to search
  setLayer(s, Layer::trajectories);
  stroke(s, {s.doc.initial.at(SketchJoint::head), s.doc.initial.at(SketchJoint::head) + Vec2{80, -40}});
  s.penDown = true;
  searchAsYouDraw(s);
  EXPECT_FALSE(s.retrievalJob) << "not while the pen is down";
  s.penDown = false;
  settle();
  EXPECT_EQ(calls.load(), 1);
  ASSERT_EQ(s.results.size(), 1u);
  settle();
  EXPECT_EQ(calls.load(), 1) << "once per edit";
  setJoint(s, Layer::initial, SketchJoint::l_wrist, s.doc.initial.at(SketchJoint::l_wrist) + Vec2{5, 5}, "Move joint");
  settle();
  EXPECT_EQ(calls.load(), 2) << "a joint dropped elsewhere searches again";
  clearJoint(s, Layer::closing, SketchJoint::head);
  settle();
  EXPECT_EQ(calls.load(), 2) << "an incomplete sketch is not searched";
  s.resultsAsYouDraw = false;
  undo(s);
  settle();
  EXPECT_EQ(calls.load(), 2) << "off: only Find motion searches";
}

// Step 3 says which way the labelled figure faces; Flip turns it round, undoably, its "?" marks following the joints.
TEST(UiSuggest, FlipSwapsTheSidesAndUndoBringsThemBack) {
  AppState s;
  s.smoothing = 0;
  setStep(s, WorkflowStep::tpose);
  stickFigure(s, 300);
  setStep(s, WorkflowStep::labels);
  setLayer(s, Layer::tpose);
  flipFigureSides(s, Layer::tpose);  // nothing labelled yet: a word, no edit
  EXPECT_FALSE(s.doc.tpose.has(SketchJoint::root));
  ASSERT_TRUE(latestMessage(s, stepTopic(WorkflowStep::labels)));
  EXPECT_NE(latestMessage(s, stepTopic(WorkflowStep::labels))->text.find("Label the figure first"), std::string::npos);
  acceptJointSuggestions(s, Layer::tpose);
  ASSERT_EQ(figureFacing(s.doc.tpose), Facing::towardViewer);
  const Figure before = s.doc.tpose;
  const auto flagsBefore = s.uncertainJoints[int(Layer::tpose)];
  flipFigureSides(s, Layer::tpose);
  EXPECT_EQ(figureFacing(s.doc.tpose), Facing::awayFromViewer);
  EXPECT_EQ(s.doc.tpose.at(SketchJoint::l_wrist).x, before.at(SketchJoint::r_wrist).x);
  EXPECT_EQ(s.uncertainJoints[int(Layer::tpose)][int(SketchJoint::l_hip)], flagsBefore[int(SketchJoint::r_hip)]);
  EXPECT_NE(latestMessage(s, stepTopic(WorkflowStep::labels))->text.find("away from you"), std::string::npos);
  undo(s);
  EXPECT_EQ(figureFacing(s.doc.tpose), Facing::towardViewer);
  EXPECT_EQ(s.doc.tpose.at(SketchJoint::l_wrist).x, before.at(SketchJoint::l_wrist).x);
}

// A side view (walk48's jump, in the air, as Suggest labelled it: its arms' sides the other way round from the
// drawer's) faces neither way on the screen; step 3 says "side on", and Flip still swaps its sides, undoably.
TEST(UiSuggest, ASideViewFigureSaysSideOnAndFlips) {
  auto doc = loadSketch(std::string(MS_UI_TEST_DATA) + "/walk48/mouse_jump3_suggested.msketch.json");
  ASSERT_TRUE(doc.ok()) << doc.error().str();
  AppState s;
  s.doc = *doc;
  setStep(s, WorkflowStep::labels);
  setLayer(s, Layer::closing);
  ASSERT_EQ(figureFacing(s.doc.closing), Facing::unknown) << "this check needs a figure facing neither way";
  EXPECT_EQ(facingDisplay(s.doc.closing), "side on");
  const Figure before = s.doc.closing;
  flipFigureSides(s, Layer::closing);
  EXPECT_EQ(s.doc.closing.at(SketchJoint::l_wrist).x, before.at(SketchJoint::r_wrist).x);
  EXPECT_EQ(s.doc.closing.at(SketchJoint::r_shoulder).y, before.at(SketchJoint::l_shoulder).y);
  ASSERT_TRUE(latestMessage(s, stepTopic(WorkflowStep::labels)));
  EXPECT_NE(latestMessage(s, stepTopic(WorkflowStep::labels))->text.find("left and right swapped"), std::string::npos);
  undo(s);
  EXPECT_EQ(s.doc.closing.at(SketchJoint::l_wrist).x, before.at(SketchJoint::l_wrist).x);
  EXPECT_EQ(facingDisplay(Figure{}), "not known yet");
}

// Flip's note stays in step 3 while another figure is chosen there; it names the figure it turned (it said "the
// figure faces away from you" under the initial posture's "Facing: towards you" after the closing was flipped).
TEST(UiSuggest, FlipsNoteNamesTheFigureItTurned) {
  auto doc = loadSketch(std::string(MS_UI_TEST_DATA) + "/walk59/mouse_walk1_suggested.msketch.json");
  ASSERT_TRUE(doc.ok()) << doc.error().str();
  AppState s;
  s.doc = *doc;
  setStep(s, WorkflowStep::labels);
  ASSERT_EQ(figureFacing(s.doc.closing), Facing::towardViewer) << "this check needs the walk as Suggest read it";
  flipFigureSides(s, Layer::closing);
  setLayer(s, Layer::initial);
  ASSERT_TRUE(latestMessage(s, stepTopic(WorkflowStep::labels)));
  const std::string note = latestMessage(s, stepTopic(WorkflowStep::labels))->text;
  EXPECT_NE(note.find("Flipped the closing posture: it faces away from you"), std::string::npos) << note;
  EXPECT_EQ(note.find("the figure"), std::string::npos) << note;
}

// A joint on top of another (walk59's side-view run: the neck Suggest put where the arms start, on a shoulder; a
// knee dragged onto the other knee to swap them) is grabbed when it was clicked in step 3's list just before;
// else the press grabs the nearest as before, and a listed joint out of reach or not placed changes nothing.
TEST(UiSuggest, AJointClickedInTheListIsGrabbedFromUnderAnother) {
  Figure f;
  f.joints[int(SketchJoint::neck)] = Vec2{400, 205};
  f.joints[int(SketchJoint::l_shoulder)] = Vec2{400, 205};
  f.joints[int(SketchJoint::r_shoulder)] = Vec2{402, 210};
  EXPECT_EQ(jointUnderPress(f, {400, 205}, 37, SketchJoint::neck), SketchJoint::neck);
  EXPECT_EQ(jointUnderPress(f, {402, 210}, 37, SketchJoint::neck), SketchJoint::neck);
  EXPECT_EQ(jointUnderPress(f, {400, 205}, 37, SketchJoint::l_shoulder), SketchJoint::l_shoulder);
  EXPECT_EQ(jointUnderPress(f, {402, 210}, 37), SketchJoint::r_shoulder);
  EXPECT_EQ(jointUnderPress(f, {402, 210}, 37, SketchJoint::head), SketchJoint::r_shoulder);
  EXPECT_EQ(jointUnderPress(f, {402, 260}, 37, SketchJoint::neck), std::nullopt);
}

// A press grabs the placed joint it is on, not the last in joint order of those within reach: a side view's
// shoulders 7 px apart (walk48's crouch), l_ before r_ in joint order.
TEST(UiSuggest, APressGrabsTheNearestJoint) {
  Figure f;
  f.joints[int(SketchJoint::l_shoulder)] = Vec2{485, 300};
  f.joints[int(SketchJoint::r_shoulder)] = Vec2{478, 300};
  f.joints[int(SketchJoint::root)] = Vec2{470, 338};
  EXPECT_EQ(jointUnderPress(f, {485, 300}, 37), SketchJoint::l_shoulder);
  EXPECT_EQ(jointUnderPress(f, {477, 301}, 37), SketchJoint::r_shoulder);
  EXPECT_EQ(jointUnderPress(f, {471, 330}, 37), SketchJoint::root);
  EXPECT_EQ(jointUnderPress(f, {600, 300}, 37), std::nullopt);
  SketchDocument d;
  d.trajectories.resize(2);
  d.trajectories[0].points = {{100, 100, 0, 1}, {200, 100, 1, 1}};
  d.trajectories[1].points = {{108, 100, 0, 1}, {200, 200, 1, 1}};
  EXPECT_EQ(lineStartUnderPress(d, {101, 100}, 37), 0);
  EXPECT_EQ(lineStartUnderPress(d, {107, 100}, 37), 1);
  EXPECT_EQ(lineStartUnderPress(d, {300, 300}, 37), std::nullopt);
}

namespace {
// Suggest afresh on each figure of tests/ui/data/DIR/mouse_NAME_suggested.msketch.json (its joints cleared):
// how many joints land within 37 canvas px (10 screen px at the 1024x600 window's default zoom) of
// mouse_NAME_meant.json, and how many figures need at most two corrections. Prints the joints to correct.
struct MeantCount {
  int within = 0, joints = 0, figuresWithin = 0, figures = 0;
};
MeantCount labelledAsMeant(const std::string& dir, std::initializer_list<const char*> names) {
  MeantCount c;
  for (const char* name : names) {
    const std::string base = std::string(MS_UI_TEST_DATA) + "/" + dir + "/mouse_" + name;
    auto doc = loadSketch(base + "_suggested.msketch.json");
    EXPECT_TRUE(doc.ok()) << doc.error().str();
    if (!doc.ok()) continue;
    std::ifstream in(base + "_meant.json");
    const nlohmann::json meant = nlohmann::json::parse(in)["meant"];
    AppState s;
    s.doc = *doc;
    for (Layer l : {Layer::tpose, Layer::initial, Layer::closing})
      for (auto& j : layerFigure(s.doc, l).joints) j.reset();
    setStep(s, WorkflowStep::labels);
    suggestJointsOnEveryFigure(s);
    for (auto [l, key] : {std::pair{Layer::tpose, "tpose"}, std::pair{Layer::initial, "initial"},
                          std::pair{Layer::closing, "closing"}}) {
      std::string off;
      int offCount = 0;
      for (int j = 0; j < kRequiredSketchJoints; ++j) {
        const nlohmann::json& m = meant[key][sketchJointName(j)];
        const Figure& f = layerFigure(s.doc, l);
        const double d = f.joints[j] ? length(*f.joints[j] - Vec2{m[0].get<double>(), m[1].get<double>()}) : 1e9;
        const bool near = d <= 37;
        c.within += near, ++c.joints;
        if (!near) off += std::string(" ") + sketchJointName(j) + " " + std::to_string(int(std::lround(d))), ++offCount;
      }
      c.figuresWithin += offCount <= 2, ++c.figures;
      std::printf("%s/%s %s: %d to correct:%s\n", dir.c_str(), name, key, offCount, off.c_str());
    }
  }
  return c;
}
}  // namespace

// Three sketches mouse-drawn at 1024x600 by a person who had not seen the program (the walk35 walk-through,
// tests/ui/data/walk35: a wave, a jump and a kick, each in its own style), their joints cleared and suggested
// again with one press: each joint against where its drawer meant it. "To correct" is more than 37 canvas px
// off, 10 screen px in the window's default view of the paper. Issue 25's bar is at most two per figure.
TEST(UiSuggest, SketchesDrawnByANewUserAreLabelledNearlyAsMeant) {
  const MeantCount c = labelledAsMeant("walk35", {"wave1", "jump2", "kick3"});
  EXPECT_EQ(c.joints, 144);
  // Measured when the sketches came (main at 30d8862, label32's rules): 125 of 144 (wave1's T-pose elbow 37.4 px
  // off), 6 of 9 figures within the bar; over it wave1's T-pose (shoulders and elbows out along the arm line),
  // jump2's initial (caret arms: shoulders and elbows down the arms), kick3's initial (root and hips down the leg
  // drawn with the body).
  // label37 (a leg drawn as its own stroke from the body line puts the root where it starts): 130 of 144, 7 of 9;
  // kick3's three figures all within the bar, wave1's T-pose and jump2's initial still over it.
  // label42 (a level-armed T-pose read without a template narrows the standard figure's shoulders where the hands'
  // reach and the head are both small for the torso): 142 of 144, 9 of 9; jump2's T-pose 2 to correct.
  EXPECT_GE(c.within, 142);
  EXPECT_GE(c.figuresWithin, 9);
}

// walk39's three sketches drawn with the mouse in the 1024x600 window, in styles of their own (the notes in the
// meant files): a front-view wave with the arms as one stroke through the shoulders, a side-view run with each
// arm drawn from the hand inward and the legs as one stroke foot to foot, a front-view guard and punch with the
// arms from the hand inward (the guard's as narrow V's).
TEST(UiSuggest, SketchesDrawnInAnotherStyleAreLabelledNearlyAsMeant) {
  const MeantCount c = labelledAsMeant("walk39", {"wave1", "run2", "punch3"});
  EXPECT_EQ(c.joints, 144);
  // Measured when the sketches came (main at c97a183): 136 of 144 joints, 9 of 9 figures within the bar. The
  // wave's three figures all as meant; the run's T-pose has its left knee 40 canvas px low along the leg, and
  // its side-view postures put both shoulders 43-76 px below where the arms meet the body line (one down the body
  // line, one down the back arm); the guard's elbows sit 38-46 px above the V's tips (2 on the initial, 1 on the
  // closing). The same with label40's side-view reading merged (main at 73539a1): these arms are drawn one stroke
  // each, not on one path.
  // label57 (an arm drawn from the neck hanging beside the body line read along its own stroke, its shoulder where
  // it passes the T-pose's shoulders' height): 139 of 144 (the run's l_shoulder on both postures now within 37 px).
  EXPECT_GE(c.within, 139);
  EXPECT_GE(c.figuresWithin, 9);
}

// walk48's three sketches mouse-drawn at 1024x600 in a hurry, with the same habits in every figure (the notes in the
// meant files): legs splayed as an inverted V, the postures' arms hanging longer than the T-pose's, shoulders
// sloping down, a small head; a front-view walk, a three-quarter-view front kick, a side-view jump.
TEST(UiSuggest, SketchesDrawnWithHurriedHabitsAreLabelledNearlyAsMeant) {
  const MeantCount c = labelledAsMeant("walk48", {"walk1", "kick2", "jump3"});
  EXPECT_EQ(c.joints, 144);
  // Measured when the sketches came (main at 06592b5): 129 of 144 joints, 8 of 9 figures within the bar, as the
  // drawer counted them at first sight in the window. On the straight legs of the inverted V the hips go some
  // 20 screen px down the legs and the knees halfway from there to the feet, 10-16 px below the legs' middles
  // (1-2 a figure, the jump's T-pose hip too); the jump's crouch puts both shoulders 40 px down the hanging arms
  // (their elbows 18-20 px low, the arms' sides the other way round from the drawer's), its leap one shoulder and
  // elbow 31 and 14 px down an arm. The same with side47's side-view rules merged (main at 54ea543).
  // label50 (a leg drawn straight from the root has its hip a little way down it, its knee at the T-pose's
  // root-to-knee share from the root): 135 of 144, 8 of 9; the three T-poses and the kick's initial 0 to correct.
  // label57 (an arm drawn from the neck hanging beside the body line, merged with it in the ink, read along its own
  // stroke, its shoulder where it passes the T-pose's shoulders' height): 139 of 144, 9 of 9 (the crouch 6 -> 2:
  // its wrists, the arms' sides the other way round from the drawer's).
  EXPECT_GE(c.within, 139);
  EXPECT_GE(c.figuresWithin, 9);
}

// walk59's three sketches mouse-drawn at 1024x600 by a fourth new user (the notes in the meant files): a walk in a
// three-quarter view from behind-left in few long strokes, a side-view run in one stroke per bone, a front-view
// wave with the left hand in the drawer's own proportions (a short torso, long legs).
TEST(UiSuggest, SketchesDrawnFromBehindAndInOwnProportionsAreLabelledAsMeasured) {
  const MeantCount c = labelledAsMeant("walk59", {"walk1", "run2", "wave3"});
  EXPECT_EQ(c.joints, 144);
  // Measured when the sketches came (main at a6ff1b9), as the drawer counted them at first sight in the window:
  // 87 of 144 joints, 1 of 9 figures within the bar (the run's T-pose). The walk's postures are read facing the
  // viewer (left and right of the arms and legs swapped; Flip puts the arms right, and the closing's crossed legs
  // then need their ankles and knees swapped), and one knee per figure sits 20 px below the root instead of at the
  // leg's middle (10 and 11 to correct, the T-pose 3). The run's side-view postures give the forward arm and the
  // forward leg the same side (arm and leg swing opposite: 7 and 8), and put the neck where the arms start. The
  // wave's short torso is not read: the root 36-39 px down the legs below where the left leg's stroke starts, the
  // hips with it, the spine and knees 17-22 px low (6 on each figure). The same with label57's and label58's rules
  // merged (main at f6046f9).
  // label61 (a leg stroke started up the body line's lower half, beyond its third, where the body line runs on into
  // the other leg and both pen lines pass through the merged stem's foot, puts the root there): 105 of 144, 4 of 9;
  // the wave's three figures 0 to correct.
  EXPECT_GE(c.within, 105);
  EXPECT_GE(c.figuresWithin, 4);
}
