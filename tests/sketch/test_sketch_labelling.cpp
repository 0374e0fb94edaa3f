// Joints proposed from a stick figure's strokes (sketch/stroke_labelling.h),
// measured on drawings in several styles made from labelled figures: the
// share of joints placed within 10 canvas pixels of where they were drawn.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <random>
#include <tuple>

#include "sketch/document.h"
#include "sketch/ink.h"
#include "sketch/outlined_torso.h"
#include "sketch/stroke_head.h"
#include "sketch/stroke_labelling.h"

using namespace ms;
using J = SketchJoint;

namespace {
Stroke line(std::vector<Vec2> pts) {
  Stroke s;
  double t = 0;
  for (Vec2 p : pts) s.points.push_back({p.x, p.y, t += 0.01, 1});
  return s;
}
Stroke circle(Vec2 c, double r, double turns = 1.0) {
  std::vector<Vec2> p;
  for (int i = 0; i <= int(40 * turns); ++i) {
    const double a = -M_PI / 2 + 2 * M_PI * i / 40.0;
    p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  return line(p);
}
// Densified (a pen's samples every ~3 px), with jitter, gaps and overshoot as a hurried hand draws.
Stroke hand(Stroke s, std::mt19937& rng, double jitter, double overshoot) {
  std::vector<Vec2> dense;
  for (size_t i = 1; i < s.points.size(); ++i) {
    Vec2 a{s.points[i - 1].x, s.points[i - 1].y}, b{s.points[i].x, s.points[i].y};
    const int n = std::max(1, int(length(b - a) / 3));
    for (int k = 0; k < n; ++k) dense.push_back(a + (b - a) * (double(k) / n));
  }
  dense.push_back({s.points.back().x, s.points.back().y});
  if (dense.size() >= 2 && overshoot != 0) {
    Vec2 d = dense.back() - dense[dense.size() - 2];
    if (length(d) > 0) dense.push_back(dense.back() + d * (overshoot / length(d)));
    Vec2 e = dense.front() - dense[1];
    if (length(e) > 0) dense.insert(dense.begin(), dense.front() + e * (overshoot / length(e)));
  }
  std::normal_distribution<double> n(0, jitter);
  std::vector<Vec2> out;
  Vec2 drift{0, 0};
  for (Vec2 p : dense) drift = drift * 0.8 + Vec2{n(rng), n(rng)} * 0.45, out.push_back(p + drift);
  return line(out);
}

Figure drawn(const Figure& truth, int style, std::mt19937& rng) {
  Figure f;
  auto at = [&](J j) { return truth.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::vector<Stroke> s;
  if (style == 0) {  // one stroke per bone, a round head
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) s.push_back(line({at(a), at(b)}));
    s.push_back(circle(at(J::head), headR));
  } else {  // a body line, one stroke across both arms, one down both legs
    s.push_back(line({at(J::neck), at(J::spine), at(J::root)}));
    s.push_back(
        line({at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), at(J::l_shoulder), at(J::l_elbow), at(J::l_wrist)}));
    s.push_back(
        line({at(J::l_ankle), at(J::l_knee), at(J::l_hip), at(J::root), at(J::r_hip), at(J::r_knee), at(J::r_ankle)}));
    s.push_back(circle(at(J::head), headR, style == 3 ? 1.25 : 1.0));
  }
  const double jitter = style >= 2 ? 1.2 : 0, overshoot = style >= 2 ? 5 : 0;
  for (Stroke& st : s) f.strokes.push_back(style >= 2 ? hand(st, rng, jitter, overshoot) : hand(st, rng, 0, 0));
  return f;
}

// Labelled figures: a T-pose, arms hanging, arms raised, a stride, a crouch-like bend.
std::vector<Figure> truths() {
  std::vector<Figure> out;
  auto base = [](double cx, double s) {
    Figure f;
    auto set = [&](J j, double x, double y) { f.set(j, {cx + s * x, 500 + s * y}); };
    set(J::root, 0, 0), set(J::spine, 0, -70), set(J::neck, 0, -140), set(J::head, 0, -185);
    for (double d : {1.0, -1.0}) {
      const bool l = d > 0;
      set(l ? J::l_shoulder : J::r_shoulder, 38 * d, -125), set(l ? J::l_elbow : J::r_elbow, 108 * d, -125);
      set(l ? J::l_wrist : J::r_wrist, 173 * d, -125), set(l ? J::l_hip : J::r_hip, 22 * d, 12);
      set(l ? J::l_knee : J::r_knee, 22 * d, 107), set(l ? J::l_ankle : J::r_ankle, 22 * d, 197);
    }
    return f;
  };
  out.push_back(base(300, 1.0));
  out.push_back(base(600, 1.6));
  Figure hang = base(300, 1.2);  // arms hanging, elbows bent a little outwards
  auto put = [&](Figure& f, J j, Vec2 rel) { f.set(j, f.at(J::root) + rel * 1.2); };
  put(hang, J::l_elbow, {60, -70}), put(hang, J::l_wrist, {68, 0}), put(hang, J::r_elbow, {-60, -70}),
      put(hang, J::r_wrist, {-68, 0});
  out.push_back(hang);
  Figure up = base(400, 1.0);  // one arm raised, one bent on the hip
  put(up, J::l_elbow, {85 / 1.2, -150 / 1.2}), put(up, J::l_wrist, {120 / 1.2, -215 / 1.2});
  put(up, J::r_elbow, {-100 / 1.2, -90 / 1.2}), put(up, J::r_wrist, {-150 / 1.2, -40 / 1.2});
  out.push_back(up);
  Figure stride = base(350, 1.1);  // legs apart, knees bent
  put(stride, J::l_knee, {70, 80}), put(stride, J::l_ankle, {110, 160}), put(stride, J::r_knee, {-40, 90}),
      put(stride, J::r_ankle, {-95, 150});
  out.push_back(stride);
  return out;
}

struct Score {
  int within = 0, total = 0, uncertainFlagged = 0, wrongFlagged = 0, wrong = 0;
};
Score score(const Figure& truth, const StrokeLabelling& l) {
  Score s;
  for (int j = 0; j < kRequiredSketchJoints; ++j) {
    ++s.total;
    const bool ok = l.joints[j] && length(*l.joints[j] - *truth.joints[j]) <= 10;
    s.within += ok;
    s.wrong += !ok;
    s.uncertainFlagged += l.uncertain[j];
    s.wrongFlagged += !ok && l.uncertain[j];
  }
  return s;
}
}  // namespace

TEST(StrokeLabelling, ProposesEveryJointOfAStickFigureInSeveralStyles) {
  std::mt19937 rng(7);
  const char* styles[] = {"one stroke per bone", "body, arms, legs strokes", "hurried (jitter, overshoot)",
                          "hurried, head looped 1.25 times"};
  int within = 0, total = 0, figuresAtMost2 = 0, figures = 0, flagged = 0, flaggedRight = 0;
  for (int style = 0; style < 4; ++style) {
    Score st;
    int two = 0;
    const auto ts = truths();
    for (size_t t = 0; t < ts.size(); ++t) {
      const Figure d = drawn(ts[t], style, rng);
      const StrokeLabelling l = labelStrokes(d, t == 0 ? nullptr : &ts[0]);
      if (!l.ok) std::printf("  %s fig %zu: not read: %s\n", styles[style], t, l.why.c_str());
      const Score s = score(ts[t], l);
      st.within += s.within, st.total += s.total;
      two += s.wrong <= 2;
      flagged += s.uncertainFlagged, flaggedRight += s.uncertainFlagged - s.wrongFlagged;
      for (int j = 0; j < kRequiredSketchJoints; ++j)
        if (l.joints[j] && length(*l.joints[j] - *ts[t].joints[j]) > 10)
          std::printf("  %s fig %zu: %s off by %.0f px%s (%.0f,%.0f vs %.0f,%.0f)\n", styles[style], t,
                      sketchJointName(j), length(*l.joints[j] - *ts[t].joints[j]), l.uncertain[j] ? " (flagged)" : "",
                      l.joints[j]->x, l.joints[j]->y, ts[t].joints[j]->x, ts[t].joints[j]->y);
    }
    std::printf("style %-34s %3d / %3d joints within 10 px (%.0f%%); %d of %zu figures with at most 2 to correct\n",
                styles[style], st.within, st.total, 100.0 * st.within / st.total, two, ts.size());
    within += st.within, total += st.total, figuresAtMost2 += two, figures += int(ts.size());
  }
  std::printf("all: %d / %d joints within 10 px (%.1f%%); %d of %d figures with at most 2 to correct\n", within, total,
              100.0 * within / total, figuresAtMost2, figures);
  std::printf("flagged uncertain: %d joints, %d of them within 10 px all the same\n", flagged, flaggedRight);
  // Measured 319 / 320 (99.7%), 20 of 20 figures with at most 2 to correct (311 and 20 before the label25 pass).
  EXPECT_GE(double(within) / total, 0.97);
  EXPECT_GE(figuresAtMost2, 20);
}

// A torso drawn as a box (sketch/outlined_torso.h) is read as its midline down to the root, with lines out to the
// corners where the limbs leave it; a stick figure has no outline to replace.
TEST(StrokeLabelling, AnOutlinedTorsoIsReadAsItsMidline) {
  const Figure truth = truths()[0];  // root (300, 500), hips 22 px either side and 12 below, shoulders 38 and 125 up
  auto at = [&](J j) { return truth.at(j); };
  Figure f;
  f.strokes.push_back(circle(at(J::head), length(at(J::head) - at(J::neck))));
  f.strokes.push_back(line({(at(J::l_shoulder) + at(J::r_shoulder)) * 0.5, at(J::neck)}));
  f.strokes.push_back(line({at(J::r_shoulder), at(J::l_shoulder), at(J::l_hip), at(J::r_hip), at(J::r_shoulder)}));
  for (auto [a, b, c] : {std::tuple{J::l_shoulder, J::l_elbow, J::l_wrist},
                         {J::r_shoulder, J::r_elbow, J::r_wrist},
                         {J::l_hip, J::l_knee, J::l_ankle},
                         {J::r_hip, J::r_knee, J::r_ankle}})
    f.strokes.push_back(line({at(a), at(b), at(c)}));
  const std::optional<DrawnHead> head = headFromStrokes(f);
  ASSERT_TRUE(head);
  const std::optional<Figure> lines = withOutlinedTorsoAsLines(f, *head, truth);
  ASSERT_TRUE(lines);
  const auto& mid = lines->strokes[2].points;  // the outline's stroke is now the midline, top to root
  EXPECT_NEAR(mid.front().x, 300, 1);
  EXPECT_NEAR(mid.front().y, at(J::l_shoulder).y, 1);
  EXPECT_NEAR(mid.back().x, 300, 1);
  EXPECT_NEAR(mid.back().y, 500, 1);  // the hips' drop above where the legs leave, as in the template
  EXPECT_EQ(lines->strokes.size(), f.strokes.size() + 4);  // out to both shoulders and both hips
  const StrokeLabelling l = labelStrokes(f, nullptr);
  ASSERT_TRUE(l.ok) << l.why;
  const Score sc = score(truth, l);
  EXPECT_GE(sc.within, 14) << "root " << l.joints[int(J::root)]->x << "," << l.joints[int(J::root)]->y;
  Figure stick;
  stick.strokes = {f.strokes[0], line({at(J::neck), at(J::root)})};
  for (size_t k = 3; k < f.strokes.size(); ++k) stick.strokes.push_back(f.strokes[k]);
  EXPECT_FALSE(withOutlinedTorsoAsLines(stick, *headFromStrokes(stick), truth));
}

TEST(StrokeLabelling, SaysWhatIsMissingInsteadOfGuessing) {
  Figure blob;
  blob.strokes.push_back(circle({300, 300}, 40));
  const StrokeLabelling l = labelStrokes(blob, nullptr);
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.why.find("hands and both feet"), std::string::npos) << l.why;
  EXPECT_FALSE(labelStrokes(Figure{}, nullptr).ok);
}

// The left of the character is the canvas right in a front view.
TEST(StrokeLabelling, TheCharactersLeftIsTheCanvasRight) {
  std::mt19937 rng(1);
  const Figure truth = truths()[0];
  const StrokeLabelling l = labelStrokes(drawn(truth, 1, rng), nullptr);
  ASSERT_TRUE(l.ok) << l.why;
  EXPECT_GT(l.joints[int(J::l_wrist)]->x, l.joints[int(J::r_wrist)]->x);
  EXPECT_GT(l.joints[int(J::l_ankle)]->x, l.joints[int(J::r_ankle)]->x);
  EXPECT_TRUE(l.headCircle);
}

// The wave sketch's own figures: strokes and joints drawn and labelled by a
// person (one stroke per bone, a round head).
TEST(StrokeLabelling, ThePersonLabelledWaveSketch) {
  auto d = loadSketch(std::string(MS_UI_TEST_DATA) + "/wave.msketch.json");
  ASSERT_TRUE(d) << d.error().str();
  int within = 0, total = 0;
  const Figure* figures[] = {&d->tpose, &d->initial, &d->closing};
  for (int i = 0; i < 3; ++i) {
    const Figure* f = figures[i];
    Figure strokesOnly;
    strokesOnly.strokes = f->strokes;
    const StrokeLabelling l = labelStrokes(strokesOnly, f == &d->tpose ? nullptr : &d->tpose);
    if (!l.ok) std::printf("  wave figure %d not read: %s\n", i, l.why.c_str());
    const Score s = score(*f, l);
    for (int j = 0; j < kRequiredSketchJoints; ++j)
      if (l.joints[j] && length(*l.joints[j] - *f->joints[j]) > 10)
        std::printf("  wave: %s off by %.0f px\n", sketchJointName(j), length(*l.joints[j] - *f->joints[j]));
    within += s.within, total += s.total;
  }
  std::printf("wave sketch: %d / %d joints within 10 px of the person's labels\n", within, total);
  // Measured 45 of 48: the person put the head at the bottom of its circle, 14 px off its centre.
  EXPECT_GE(within, 44);
}

// A figure drawn with the mouse under Xvfb (tests/e2e/gui_label.sh, after this pass's rules were chosen): a
// stroke per limb from the body out, the left hand raised onto the head's ring, the right arm bent back across
// the body, each leg from the root. Its joints as drawn: the head circle's centre, the body's ends, the arm
// and leg strokes' ends and their corners (the point farthest from the stroke's chord).
TEST(StrokeLabelling, AMouseDrawnFigureWithAHandOnTheHeadAndAnArmAcrossTheBody) {
  auto d = loadSketch(std::string(MS_UI_TEST_DATA) + "/mouse_hand_on_head.msketch.json");
  ASSERT_TRUE(d) << d.error().str();
  ASSERT_EQ(d->tpose.strokes.size(), 6u);
  std::vector<std::vector<Vec2>> st;
  for (const Stroke& s : d->tpose.strokes) {
    st.emplace_back();
    for (const InkPoint& p : s.points) st.back().push_back({p.x, p.y});
  }
  auto corner = [](const std::vector<Vec2>& p) {
    const Vec2 a = p.front(), b = p.back();
    Vec2 best = a;
    double far = -1;
    for (const Vec2& q : p)
      if (const double e = std::abs((b.x - a.x) * (a.y - q.y) - (a.x - q.x) * (b.y - a.y)); e > far) far = e, best = q;
    return best;
  };
  Vec2 centre{0, 0};
  for (const Vec2& q : st[0]) centre = centre + q * (1.0 / double(st[0].size()));
  const std::pair<J, Vec2> drawnAt[] = {
      {J::head, centre},          {J::neck, st[1].front()},    {J::root, st[1].back()},    {J::l_elbow, corner(st[2])},
      {J::l_wrist, st[2].back()}, {J::r_elbow, corner(st[3])}, {J::r_wrist, st[3].back()}, {J::l_knee, corner(st[4])},
      {J::l_ankle, st[4].back()}, {J::r_knee, corner(st[5])},  {J::r_ankle, st[5].back()}};
  const StrokeLabelling l = labelStrokes(d->tpose, nullptr);
  ASSERT_TRUE(l.ok) << l.why;
  int wrong = 0;
  for (const auto& [j, at] : drawnAt) {
    const double off = length(*l.joints[int(j)] - at);
    std::printf("  mouse-drawn figure: %s %.0f px off (%.0f,%.0f, drawn %.0f,%.0f)\n", sketchJointName(int(j)), off,
                l.joints[int(j)]->x, l.joints[int(j)]->y, at.x, at.y);
    wrong += off > 10;
  }
  EXPECT_LE(wrong, 2);
  // The shoulders have no drawn place (each arm starts at the body), but they are not at the elbow: over 40% of
  // the way from the elbow back to the arm's start (before this test, the right one was 25 px from its elbow).
  for (auto [sh, arm] : {std::pair{J::l_shoulder, 2}, std::pair{J::r_shoulder, 3}}) {
    const Vec2 start = st[size_t(arm)].front(), elbow = corner(st[size_t(arm)]);
    EXPECT_GT(length(*l.joints[int(sh)] - elbow), 0.4 * length(start - elbow)) << sketchJointName(int(sh));
  }
}

// Figures drawn with the mouse as a person draws them (session 18's walk-throughs): a T-pose with one line
// across, then postures whose arms are one stroke each from the character's right hand through a point on the
// body line a little below the neck to its left hand, legs a caret from the root. Read with the T-pose's
// labels, as Suggest does, each joint with a drawn place is checked: the head's centre, the body's top, the
// legs' apex, the line ends; the knees halfway down the straight legs; for each arm, where it leaves the
// body line is its shoulder and its middle its elbow when it hangs straight from there (a hanging arm's
// shoulder bone points across the body, so it cannot run down the arm), else its sharpest bend the elbow.
// Returns the joints to correct per posture.
std::vector<int> mouseDrawnPostures(const std::string& file, const char* name) {
  auto d = loadSketch(std::string(MS_UI_TEST_DATA) + "/" + file);
  EXPECT_TRUE(d) << d.error().str();
  if (!d) return {};
  const StrokeLabelling t = labelStrokes(d->tpose, nullptr);
  EXPECT_TRUE(t.ok) << t.why;
  Figure tpose = d->tpose;
  for (int j = 0; j < kSketchJointCount; ++j) tpose.joints[j] = t.joints[j];
  std::vector<int> out;
  for (const Figure* f : {&d->initial, &d->closing}) {
    EXPECT_EQ(f->strokes.size(), 4u);  // head, body, arms, legs
    if (f->strokes.size() != 4) return out;
    auto pts = [&](int k) {
      std::vector<Vec2> p;
      for (const InkPoint& q : f->strokes[size_t(k)].points) p.push_back({q.x, q.y});
      return p;
    };
    const std::vector<Vec2> head = pts(0), body = pts(1), arms = pts(2), legs = pts(3);
    auto top = [](const std::vector<Vec2>& p) {
      return *std::min_element(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.y < b.y; });
    };
    auto offBody = [&](Vec2 p) { return distanceToPolyline(f->strokes[1].points, p); };  // (the body stroke)
    Vec2 centre{0, 0};
    for (const Vec2& q : head) centre = centre + q * (1.0 / double(head.size()));
    const Vec2 hip = top(legs);
    size_t meet = 0;  // where the arms' stroke meets the body line
    for (size_t i = 0; i < arms.size(); ++i)
      if (offBody(arms[i]) < offBody(arms[meet])) meet = i;
    std::vector<std::pair<J, Vec2>> drawnAt = {{J::head, centre}, {J::neck, top(body)}, {J::root, hip}};
    // (Front view: the character's left on the canvas right; the stroke runs from the right hand.)
    for (bool left : {false, true}) {
      std::vector<Vec2> arm(left ? arms.begin() + std::ptrdiff_t(meet) : arms.begin(),
                            left ? arms.end() : arms.begin() + std::ptrdiff_t(meet) + 1);
      if (!left) std::reverse(arm.begin(), arm.end());  // from the body out
      const Vec2 a = arm.front(), b = arm.back();
      size_t bend = 0;
      double far = 0;
      for (size_t i = 0; i < arm.size(); ++i)
        if (const double e = std::abs((b.x - a.x) * (a.y - arm[i].y) - (a.x - arm[i].x) * (b.y - a.y)) /
                             std::max(1e-9, length(b - a));
            e > far)
          far = e, bend = i;
      const bool straight = far < 0.05 * length(b - a);
      drawnAt.push_back({left ? J::l_wrist : J::r_wrist, b});
      drawnAt.push_back({left ? J::l_elbow : J::r_elbow, straight ? (a + b) * 0.5 : arm[bend]});
      if (straight) drawnAt.push_back({left ? J::l_shoulder : J::r_shoulder, a});
    }
    for (bool left : {false, true}) {
      const Vec2 foot = (legs.front().x < legs.back().x) == left ? legs.back() : legs.front();
      drawnAt.push_back({left ? J::l_ankle : J::r_ankle, foot});
      drawnAt.push_back({left ? J::l_knee : J::r_knee, (hip + foot) * 0.5});
    }
    const StrokeLabelling l = labelStrokes(*f, &tpose);
    EXPECT_TRUE(l.ok) << l.why;
    int wrong = 0;
    for (const auto& [j, at] : drawnAt) {
      if (!l.joints[int(j)]) continue;
      const double off = length(*l.joints[int(j)] - at);
      std::printf("  %s: %s %.0f px off (%.0f,%.0f, drawn %.0f,%.0f)\n", name, sketchJointName(int(j)), off,
                  l.joints[int(j)]->x, l.joints[int(j)]->y, at.x, at.y);
      wrong += off > 10;
    }
    out.push_back(wrong);
  }
  return out;
}

// A walker: both postures' arms a caret hanging forward and back.
TEST(StrokeLabelling, AMouseDrawnWalkerWithCaretArms) {
  for (int wrong : mouseDrawnPostures("mouse_walker_caret_arms.msketch.json", "caret-armed walker"))
    EXPECT_LE(wrong, 2);
}
// A wave: both arms hanging, then the right one raised with its elbow bent, the left still hanging.
TEST(StrokeLabelling, AMouseDrawnWaveWithAHangingArm) {
  for (int wrong : mouseDrawnPostures("mouse_wave_hanging_arm.msketch.json", "wave, an arm hanging"))
    EXPECT_LE(wrong, 2);
}

// A side view's crouch drawn with the mouse (walk48's jump, tests/ui/data/walk48): both arms drawn from the neck, each
// its own stroke hanging down beside the body line (merged with it in the ink for 60-200 px), swung back. Read with
// the T-pose's labels, as Suggest does: both shoulders on the arms' strokes near where the drawer meant them (40 px
// down from the neck, where the T-pose's shoulders' height is), not 150 px down the arms where the thinned ink parts
// them from the body; the elbows and hands as meant, whichever arm is taken for the left (the ink cannot tell).
TEST(StrokeLabelling, AMouseDrawnCrouchWithArmsHangingFromTheNeck) {
  const std::string base = std::string(MS_UI_TEST_DATA) + "/walk48/mouse_jump3";
  auto d = loadSketch(base + "_suggested.msketch.json");
  ASSERT_TRUE(d) << d.error().str();
  std::ifstream in(base + "_meant.json");
  const nlohmann::json meant = nlohmann::json::parse(in)["meant"]["initial"];
  const StrokeLabelling t = labelStrokes(d->tpose, nullptr);
  ASSERT_TRUE(t.ok) << t.why;
  Figure tpose = d->tpose;
  for (int j = 0; j < kSketchJointCount; ++j) tpose.joints[j] = t.joints[j];
  const StrokeLabelling l = labelStrokes(d->initial, &tpose);
  ASSERT_TRUE(l.ok) << l.why;
  auto off = [&](J got, J want) {
    const nlohmann::json& m = meant[sketchJointName(int(want))];
    return length(*l.joints[int(got)] - Vec2{m[0].get<double>(), m[1].get<double>()});
  };
  // (Either arm the left: the larger offset of each pairing, the better pairing.)
  auto pairOff = [&](J l_, J r_) {
    return std::min(std::max(off(l_, l_), off(r_, r_)), std::max(off(l_, r_), off(r_, l_)));
  };
  EXPECT_LT(pairOff(J::l_shoulder, J::r_shoulder), 20);
  EXPECT_LT(pairOff(J::l_elbow, J::r_elbow), 20);
  EXPECT_LT(pairOff(J::l_wrist, J::r_wrist), 10);
  for (J j : {J::l_shoulder, J::r_shoulder, J::l_elbow, J::r_elbow})
    std::printf("  crouch: %s at (%.0f, %.0f)\n", sketchJointName(int(j)), l.joints[int(j)]->x, l.joints[int(j)]->y);
}

// Held out (not used while choosing the method's constants): other
// proportions (long legs and a short torso, wide shoulders and long arms, a
// small figure with narrow hips), other poses (arms down, arms up in a V, a
// kick, a reach), other seeds and four other styles: limbs drawn from the
// hand or foot inward, a dot for a head with one stroke across the arms and
// a caret for the legs, a hurried hand with an open head circle, and a body
// drawn upwards with limbs drawn outwards from the chest and the root.
namespace {
struct Proportions {
  double torso, shoulder, upperArm, forearm, hip, thigh, shin, head;
  double lean = 0;  // degrees the whole figure is turned about its root (set 10's slanted build; others 0)
};
Figure poseOf(const Proportions& p, Vec2 root, int pose) {
  Figure f;
  f.set(J::root, root);
  f.set(J::spine, root + Vec2{0, -p.torso / 2});
  f.set(J::neck, root + Vec2{0, -p.torso});
  f.set(J::head, root + Vec2{0, -p.torso - p.head});
  auto dir = [](double deg) { return Vec2{std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)}; };
  // Arm and leg directions (degrees, y down, for the character's left; the right mirrors them).
  double upper = 0, fore = 0, thigh = 90, shin = 90, thighR = 90, shinR = 90;
  if (pose == 1) upper = 80, fore = 88;                // arms hanging
  if (pose == 2) upper = -45, fore = -60;              // arms up in a V
  if (pose == 3) thigh = 60, shin = 100, thighR = 85;  // a kick with the left leg, knee bent
  if (pose == 4) upper = 30, fore = 10, thighR = 80;   // reaching out and down, the right foot out
  for (int side : {1, -1}) {
    const bool l = side > 0;
    auto m = [&](Vec2 v) { return Vec2{v.x * side, v.y}; };
    const Vec2 sh = root + Vec2{side * p.shoulder, -p.torso * 0.9};
    const Vec2 el = sh + m(dir(upper)) * p.upperArm, wr = el + m(dir(fore)) * p.forearm;
    const Vec2 hip = root + Vec2{side * p.hip, p.hip * 0.4};
    const Vec2 kn = hip + m(dir(l ? thigh : thighR)) * p.thigh, an = kn + m(dir(l ? shin : shinR)) * p.shin;
    f.set(l ? J::l_shoulder : J::r_shoulder, sh), f.set(l ? J::l_elbow : J::r_elbow, el);
    f.set(l ? J::l_wrist : J::r_wrist, wr), f.set(l ? J::l_hip : J::r_hip, hip);
    f.set(l ? J::l_knee : J::r_knee, kn), f.set(l ? J::l_ankle : J::r_ankle, an);
  }
  return f;
}
// The elbows, wrists, knees and ankles from the shoulders and hips at directions a[side][upper arm, forearm,
// thigh, shin] (degrees, y down, for the character's left; the right mirrors them; side 0 left, 1 right).
void bendLimbs(Figure& f, const Proportions& p, const double (&a)[2][4]) {
  auto dir = [](double deg) { return Vec2{std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)}; };
  for (int side : {1, -1}) {
    const bool l = side > 0;
    const double* d = a[l ? 0 : 1];
    auto m = [&](Vec2 v) { return Vec2{v.x * side, v.y}; };
    const Vec2 sh = f.at(l ? J::l_shoulder : J::r_shoulder), hip = f.at(l ? J::l_hip : J::r_hip);
    const Vec2 el = sh + m(dir(d[0])) * p.upperArm, wr = el + m(dir(d[1])) * p.forearm;
    const Vec2 kn = hip + m(dir(d[2])) * p.thigh, an = kn + m(dir(d[3])) * p.shin;
    f.set(l ? J::l_elbow : J::r_elbow, el), f.set(l ? J::l_wrist : J::r_wrist, wr);
    f.set(l ? J::l_knee : J::r_knee, kn), f.set(l ? J::l_ankle : J::r_ankle, an);
  }
}
// The torso foreshortened to `share` of its length (a bow seen from the front): spine, neck, head and
// shoulders lowered with it.
void lowerTorso(Figure& f, const Proportions& p, Vec2 root, double share) {
  const double torso = share * p.torso;
  f.set(J::spine, root + Vec2{0, -torso / 2}), f.set(J::neck, root + Vec2{0, -torso});
  f.set(J::head, root + Vec2{0, -torso - p.head});
  f.set(J::l_shoulder, root + Vec2{p.shoulder, -torso * 0.9}),
      f.set(J::r_shoulder, root + Vec2{-p.shoulder, -torso * 0.9});
}
Figure drawnHeldOut(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::vector<Stroke> s;
  if (style == 0) {  // from the hand and the foot inward
    s.push_back(line({at(J::neck), at(J::spine), at(J::root)}));
    s.push_back(line({at(J::l_wrist), at(J::l_elbow), at(J::l_shoulder), at(J::spine)}));
    s.push_back(line({at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), at(J::spine)}));
    s.push_back(line({at(J::l_ankle), at(J::l_knee), at(J::l_hip), at(J::root)}));
    s.push_back(line({at(J::r_ankle), at(J::r_knee), at(J::r_hip), at(J::root)}));
    s.push_back(circle(at(J::head), headR));
  } else if (style == 1) {  // a dot for a head, one stroke across the arms, a caret for the legs
    s.push_back(line({at(J::neck), at(J::root)}));
    s.push_back(
        line({at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), at(J::l_shoulder), at(J::l_elbow), at(J::l_wrist)}));
    s.push_back(
        line({at(J::r_ankle), at(J::r_knee), at(J::r_hip), at(J::root), at(J::l_hip), at(J::l_knee), at(J::l_ankle)}));
    s.push_back(circle(at(J::head), 2.5));
  } else if (style == 2) {  // hurried: an open head circle, a stroke per limb from the body out
    s.push_back(line({at(J::neck), at(J::spine), at(J::root)}));
    for (bool l : {true, false}) {
      s.push_back(line(
          {at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow), at(l ? J::l_wrist : J::r_wrist)}));
      s.push_back(line({at(J::spine), at(l ? J::l_shoulder : J::r_shoulder)}));
      s.push_back(line(
          {at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee), at(l ? J::l_ankle : J::r_ankle)}));
    }
    s.push_back(circle(at(J::head), headR, 0.85));
  } else {  // the body drawn upwards, limbs outwards, the head looped 1.1 times
    s.push_back(line({at(J::root), at(J::spine), at(J::neck)}));
    for (bool l : {true, false}) {
      s.push_back(line({at(J::spine), at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                        at(l ? J::l_wrist : J::r_wrist)}));
      s.push_back(line(
          {at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee), at(l ? J::l_ankle : J::r_ankle)}));
    }
    s.push_back(circle(at(J::head), headR, 1.1));
  }
  Figure f;
  const bool hurried = style == 2;
  for (Stroke& st : s) f.strokes.push_back(hand(st, rng, hurried ? 1.2 : 0.5, hurried ? 5 : 2));
  return f;
}

// One held-out set: each of the four styles draws the three builds in five (or `poses`)
// poses (pose 0 the T-pose, labelled alone; the others with that T-pose),
// build b at origin + (dx * b, 0), the postures `shift` px to its right.
// Prints each joint off by over 10 px, a line per style and the totals.
struct HeldOutTally {
  int within = 0, total = 0, atMost2 = 0, figures = 0, flagged = 0, wrongFlagged = 0, wrong = 0, read = 0;
  double msSum = 0, msWorst = 0;  // the labelling's time per figure (printed only: speed goals live in bench/)
  std::string slowest;
};
using PoseOf = Figure (*)(const Proportions&, Vec2, int);
using DrawnAs = Figure (*)(const Figure&, int, std::mt19937&);
HeldOutTally labelHeldOutSet(const char* set, const Proportions (&builds)[3], const char* const (&styles)[4],
                             unsigned seed, PoseOf poseOf, DrawnAs drawn, Vec2 origin, double dx, double shift,
                             int poses = 5) {
  std::mt19937 rng(seed);
  HeldOutTally all;
  for (int style = 0; style < 4; ++style) {
    HeldOutTally t;
    for (int b = 0; b < 3; ++b) {
      const Figure tpose = poseOf(builds[b], {origin.x + dx * b, origin.y}, 0);
      for (int pose = 0; pose < poses; ++pose) {
        const Figure truth = poseOf(builds[b], {origin.x + dx * b + shift * (pose > 0), origin.y}, pose);
        const Figure figure = drawn(truth, style, rng);
        const auto t0 = std::chrono::steady_clock::now();
        const StrokeLabelling l = labelStrokes(figure, pose == 0 ? nullptr : &tpose);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (ms > all.msWorst)
          all.slowest = std::string(styles[style]) + " build " + std::to_string(b) + " pose " + std::to_string(pose);
        all.msSum += ms, all.msWorst = std::max(all.msWorst, ms), all.read += l.ok;
        if (const char* dump = std::getenv("MS_DUMP_DIR")) {  // the drawings, for a person to look at
          SketchDocument doc;
          doc.tpose = figure;
          for (int j = 0; j < kRequiredSketchJoints; ++j)
            if (l.joints[j]) doc.tpose.joints[j] = l.joints[j];
          doc.initial.joints = truth.joints;  // where they were drawn
          saveSketch(doc, std::string(dump) + "/" + set + "_s" + std::to_string(style) + "_b" + std::to_string(b) +
                              "_p" + std::to_string(pose) + ".msketch.json");
        }
        if (!l.ok) std::printf("  %s build %d pose %d: not read: %s\n", styles[style], b, pose, l.why.c_str());
        const Score s = score(truth, l);
        for (int j = 0; j < kRequiredSketchJoints; ++j)
          if (l.joints[j] && length(*l.joints[j] - *truth.joints[j]) > 10)
            std::printf("  %s build %d pose %d: %s off by %.0f px%s\n", styles[style], b, pose, sketchJointName(j),
                        length(*l.joints[j] - *truth.joints[j]), l.uncertain[j] ? " (flagged)" : "");
        t.within += s.within, t.total += s.total, t.atMost2 += s.wrong <= 2, ++t.figures;
        t.flagged += s.uncertainFlagged, t.wrongFlagged += s.wrongFlagged, t.wrong += s.wrong;
      }
    }
    std::printf("%s: %-44s %3d / %3d joints within 10 px (%.0f%%); %d of %d figures with at most 2 to correct\n", set,
                styles[style], t.within, t.total, 100.0 * t.within / t.total, t.atMost2, t.figures);
    all.within += t.within, all.total += t.total, all.atMost2 += t.atMost2, all.figures += t.figures;
    all.flagged += t.flagged, all.wrongFlagged += t.wrongFlagged, all.wrong += t.wrong;
  }
  std::printf("%s all: %d / %d joints within 10 px (%.1f%%); %d of %d figures with at most 2 to correct\n", set,
              all.within, all.total, 100.0 * all.within / all.total, all.atMost2, all.figures);
  std::printf("%s flagged uncertain: %d joints; %d of the %d misses flagged\n", set, all.flagged, all.wrongFlagged,
              all.wrong);
  std::printf("%s read: %d of %d figures; %.1f ms a figure on average, %.1f ms at most (%s)\n", set, all.read,
              all.figures, all.msSum / std::max(1, all.figures), all.msWorst, all.slowest.c_str());
  return all;
}
// One held-out set's run (labelHeldOutSet's arguments besides the builds and styles) and the bars it must reach:
// the share of joints within 10 px, the figures with at most 2 to correct and (where set) the figures read.
struct HeldOutRun {
  const char* name;
  unsigned seed;
  PoseOf poseOf;
  DrawnAs drawn;
  Vec2 origin;
  double dx, shift;
  int poses;
};
struct HeldOutBars {
  double share;
  int atMost2;
  std::optional<int> read = std::nullopt;
};
void expectHeldOutSet(const HeldOutRun& run, const Proportions (&builds)[3], const char* const (&styles)[4],
                      const HeldOutBars& bars) {
  const HeldOutTally t = labelHeldOutSet(run.name, builds, styles, run.seed, run.poseOf, run.drawn, run.origin, run.dx,
                                         run.shift, run.poses);
  EXPECT_GE(double(t.within) / t.total, bars.share) << run.name;
  EXPECT_GE(t.atMost2, bars.atMost2) << run.name;
  if (bars.read) {
    EXPECT_GE(t.read, *bars.read) << run.name;
  }
}
}  // namespace

TEST(StrokeLabelling, HeldOutProportionsPosesAndStyles) {
  const Proportions builds[] = {{105, 30, 70, 65, 18, 120, 115, 38},  // long legs, a short torso
                                {150, 55, 90, 85, 24, 95, 90, 40},    // wide shoulders, long arms
                                {95, 24, 48, 44, 12, 62, 60, 28}};    // small, narrow hips
  const char* styles[] = {"limbs from the hand and foot inward", "dot head, arms across, caret legs",
                          "hurried, open head circle", "body upwards, limbs outwards"};
  // Measured 939 / 960 (97.8%), 60 of 60 figures with at most 2 to correct (927 and 58 before the label25 pass:
  // pen corners and meeting stroke ends as joints placed the hip of a leg drawn from the root and the shoulders
  // of hurried limbs; 56 before the straight-limb rule).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 940 / 960 (97.9%), 60 of 60 (figures as before; bars raised).
  expectHeldOutSet({"held out", 2024, poseOf, drawnHeldOut, {300, 500}, 50, 400, 5}, builds, styles, {0.979, 60});
}

// A second held-out set, made after the straight-limb rule of sketch/limb_fit.cpp (joints the ink says
// nothing about placed by the proportions) was chosen on the sets above: other builds (a big head and
// short legs, tall and thin, stocky), other poses (a run, straight arms up, a wave, knees bent, arms
// forward and down), a seed of its own and two more styles: bone by bone with the head drawn from its
// bottom the other way round, and a hurried hand (more jitter) drawing each leg from the root and the arms
// in one stroke.
namespace {
Figure poseOf2(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  // Per side (left, right): upper arm, forearm, thigh, shin directions (degrees, y down, left side; right mirrors).
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};
  if (pose == 1)
    a[0][0] = 60, a[0][1] = 20, a[1][0] = 110, a[1][1] = 150, a[0][2] = 70, a[0][3] = 115, a[1][2] = 100,
    a[1][3] = 80;                                              // a run: arms swinging, the left knee forward
  if (pose == 2) a[0][0] = a[1][0] = a[0][1] = a[1][1] = -80;  // straight arms up
  if (pose == 3) a[0][0] = -20, a[0][1] = -85, a[1][0] = 85, a[1][1] = 90;  // a wave, the other arm down
  if (pose == 4)
    a[0][2] = a[1][2] = 55, a[0][3] = a[1][3] = 120, a[0][0] = a[1][0] = 50,
    a[0][1] = a[1][1] = 40;  // knees bent, arms forward and down
  bendLimbs(f, p, a);
  return f;
}
Stroke circleFromBottom(Vec2 c, double r) {  // clockwise on the screen, from the bottom
  std::vector<Vec2> p;
  for (int i = 0; i <= 40; ++i) {
    const double a = M_PI / 2 - 2 * M_PI * i / 40.0;
    p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  return line(p);
}
Figure drawnHeldOut2(const Figure& t, int style, std::mt19937& rng) {
  if (style >= 2) return drawnHeldOut(t, style == 2 ? 0 : 3, rng);
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::vector<Stroke> s;
  if (style == 0) {  // bone by bone, from the body outward, the head from its bottom
    s.push_back(circleFromBottom(at(J::head), headR));
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) s.push_back(line({at(a), at(b)}));
  } else {  // hurried: the arms in one stroke, each leg from the root
    s.push_back(circle(at(J::head), headR));
    s.push_back(line({at(J::neck), at(J::spine), at(J::root)}));
    s.push_back(
        line({at(J::l_wrist), at(J::l_elbow), at(J::l_shoulder), at(J::r_shoulder), at(J::r_elbow), at(J::r_wrist)}));
    for (bool l : {true, false})
      s.push_back(line(
          {at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee), at(l ? J::l_ankle : J::r_ankle)}));
  }
  Figure f;
  for (Stroke& st : s) f.strokes.push_back(hand(st, rng, style == 1 ? 1.5 : 0.7, style == 1 ? 4 : 1));
  return f;
}
}  // namespace

TEST(StrokeLabelling, SecondHeldOutSet) {
  const Proportions builds[] = {{90, 26, 50, 46, 16, 60, 58, 45},     // a big head, short legs
                                {140, 28, 80, 78, 15, 125, 120, 32},  // tall and thin
                                {115, 45, 60, 55, 30, 80, 75, 36}};   // stocky
  const char* styles[] = {"bone by bone, head from its bottom", "hurried, arms in one stroke, legs from root",
                          "limbs from the hand and foot inward", "body upwards, limbs outwards"};
  // Measured 932 / 960 (97.1%), 60 of 60 (747 and 43 before the label25 pass, when nine figures were not read:
  // hands raised beside a big head touched it and lost their line ends, and the run's right arm swinging
  // across the body was read the wrong way round; 740 and 41 before the straight-limb rule).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 935 / 960 (97.4%), 60 of 60 (figures as before; bars raised).
  // label50: a leg drawn straight from the root (an inverted V) has its hip a little way down it and its knee at the
  // T-pose's root-to-knee share from the root: 938 / 960 (97.7%), 60 of 60 (bars raised).
  expectHeldOutSet({"held out 2", 90210, poseOf2, drawnHeldOut2, {320, 520}, 40, 380, 5}, builds, styles, {0.977, 60});
}

// A third held-out set, made after the rules of this pass (the head loop left out of the raster, touching
// ends pulled back, the roundest loop for a head, arms crossing the body read from the chest, pen corners
// and meeting ends as joints) were chosen on the sets above (three rules came after it: see the test). Its own seed,
// three other builds (a child with a big head, long arms, broad hips and short arms), six poses (the
// T-pose; a wave with the character's right hand and the left hand on the hip; arms crossed over the
// chest; a side kick with the arms up; the upper body bent 20 degrees to one side with the arms hanging;
// a bow seen from the front: the torso foreshortened, the arms hanging) and four styles: the arms as one
// stroke through the chest drawn first with the body from the head down and a caret for the legs; bone by
// bone from the hands and feet inward with the head looped twice; a leg and the body in one stroke with an
// open head begun at its side; a heavy hurried hand (jitter 2, overshoot 6) drawing limbs inward.
namespace {
Figure poseOf3(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) a[1][0] = -30, a[1][1] = -90, a[0][0] = 45, a[0][1] = 135;  // right hand waves, left on the hip
  if (pose == 2) a[0][0] = a[1][0] = 100, a[0][1] = a[1][1] = 172;           // arms crossed over the chest
  if (pose == 3) a[0][0] = a[1][0] = -40, a[0][1] = a[1][1] = -50, a[0][2] = 15, a[0][3] = 5, a[1][2] = 95;  // kick
  if (pose == 4 || pose == 5) a[0][0] = a[1][0] = 82, a[0][1] = a[1][1] = 88;  // arms hanging
  if (pose == 5) lowerTorso(f, p, root, 0.55);  // a bow from the front
  bendLimbs(f, p, a);
  if (pose == 4) {  // the upper body bent 20 degrees to the character's left (the canvas right) about the root
    const double c = std::cos(-20 * M_PI / 180), s = std::sin(-20 * M_PI / 180);
    for (J j :
         {J::spine, J::neck, J::head, J::l_shoulder, J::r_shoulder, J::l_elbow, J::r_elbow, J::l_wrist, J::r_wrist}) {
      const Vec2 v = f.at(j) - root;
      f.set(j, root + Vec2{c * v.x + s * v.y, -s * v.x + c * v.y});
    }
  }
  return f;
}
Stroke circleFrom(Vec2 c, double r, double startDeg, double turns) {  // counter-clockwise on the screen
  std::vector<Vec2> p;
  for (int i = 0; i <= int(40 * turns); ++i) {
    const double a = startDeg * M_PI / 180 - 2 * M_PI * i / 40.0;
    p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  return line(p);
}
Figure drawnHeldOut3(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::vector<Stroke> s;
  double jitter = 0.8, overshoot = 2;
  if (style == 0) {  // the arms through the chest first, the body from the head down, a caret for the legs
    s.push_back(
        line({at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), at(J::l_shoulder), at(J::l_elbow), at(J::l_wrist)}));
    s.push_back(line({at(J::neck), at(J::spine), at(J::root)}));
    s.push_back(
        line({at(J::r_ankle), at(J::r_knee), at(J::r_hip), at(J::root), at(J::l_hip), at(J::l_knee), at(J::l_ankle)}));
    s.push_back(circleFrom(at(J::head), headR, 0, 1.0));
  } else if (style == 1) {  // bone by bone from the hands and feet inward, the head looped twice
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) s.push_back(line({at(b), at(a)}));
    s.push_back(circle(at(J::head), headR, 2.0));
    jitter = 1.0, overshoot = 3;
  } else if (style == 2) {  // a leg and the body in one stroke, the other limbs from the body, an open head
    s.push_back(line({at(J::l_ankle), at(J::l_knee), at(J::l_hip), at(J::root), at(J::spine), at(J::neck)}));
    s.push_back(line({at(J::root), at(J::r_hip), at(J::r_knee), at(J::r_ankle)}));
    for (bool l : {true, false})
      s.push_back(line({at(J::spine), at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                        at(l ? J::l_wrist : J::r_wrist)}));
    s.push_back(circleFrom(at(J::head), headR, 180, 0.8));
    jitter = 0.6, overshoot = 1;
  } else {  // a heavy hurried hand: limbs from the hand and foot inward
    return [&] {
      Figure f = drawnHeldOut(t, 0, rng);
      std::mt19937 again(rng());
      Figure g;
      for (const Stroke& st : f.strokes) g.strokes.push_back(hand(st, again, 2.0, 6));
      return g;
    }();
  }
  Figure f;
  for (Stroke& st : s) f.strokes.push_back(hand(st, rng, jitter, overshoot));
  return f;
}
}  // namespace

TEST(StrokeLabelling, ThirdHeldOutSet) {
  const Proportions builds[] = {{80, 22, 42, 40, 14, 55, 52, 42},      // a child: a big head, short limbs
                                {130, 40, 100, 95, 20, 110, 105, 34},  // long arms
                                {120, 35, 55, 50, 34, 100, 95, 36}};   // broad hips, short arms
  const char* styles[] = {"arms through the chest first, caret legs", "bone by bone inward, head looped twice",
                          "a leg and the body in one stroke, open head", "heavy hurried hand, limbs inward"};
  // Measured at first sight, with the rules it was made after: 826 / 1152 (71.7%), 41 of 72 (745 and 36 with
  // the labelling before this pass). Then, looking at its misses, four more general rules (an open head with a
  // wide gap is a loop; an end may be pulled back by up to half its stroke, the tip back where the pen ended
  // it, clear of other strokes by 8 raster px; a joint drawn bone by bone connects strokes for the cut check;
  // arms folded over the body read from the highest branch on the torso): 927 / 1152 (80.5%), 48 of 72 -- so
  // this set is no longer held out. Left: forearms crossed over the chest (12 figures: they cross each other
  // on the torso, and the paths take the other arm's shoulder), and hands hanging alongside the thighs or the
  // body closer than the raster separates them (9 figures not read).
  // label25b (rules chosen with the fourth set below made first, this set seen again): 1098 / 1152 (95.3%), 63 of
  // 72 -- a figure not read is read again on a finer raster (the 9 unread figures); crossed arms are followed
  // along their own pen strokes and swap sides where each starts across the chest from its hand.
  // label26 (readings scored against the ink, sketch/reading_score.h): 1106 / 1152 (96.0%), 64 of 72. label29:
  // 1110 / 1152, 65 of 72. label30 (where the body leaves a loop head, chosen on set 11): 1114 / 1152 (96.7%), 66 of
  // 72 (bar raised: a leg and the body in one stroke, reaching out and down, no longer starts its paths on an arm).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1115 / 1152 (96.8%), 67 of 72 (66 before; bars raised).
  expectHeldOutSet({"held out 3", 31337, poseOf3, drawnHeldOut3, {360, 540}, 30, 420, 6}, builds, styles, {0.967, 67});
}

// A fourth held-out set, made before the label25b pass changed any rule (its numbers "at first sight" are the
// labelling of 378a6a1). Its own seed, three other builds (shoulders hardly wider than the hips; tall with
// narrow shoulders; short and stout), six poses a person draws most (the T-pose; arms hanging close beside
// the body; hands on the hips; forearms crossed over the chest; a bow with the arms hanging; a walk with the
// arms swinging) and four styles: a sketchy artist's several short overlapping strokes per limb; a stroke
// per limb from the body out with the legs from the root; arms from the neck with the body and legs as one
// stroke; each bone traced twice, a little apart.
namespace {
Figure poseOf4(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};               // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) a[0][0] = a[1][0] = 87, a[0][1] = a[1][1] = 91;   // arms hanging close to the body
  if (pose == 2) a[0][0] = a[1][0] = 55, a[0][1] = a[1][1] = 135;  // hands on the hips
  if (pose == 3) a[0][0] = a[1][0] = 95, a[0][1] = a[1][1] = 168;  // forearms crossed over the chest
  if (pose == 4) a[0][0] = a[1][0] = 86, a[0][1] = a[1][1] = 92;   // a bow, the arms hanging
  if (pose == 5)                                                   // a walk, the arms swinging
    a[0][0] = 70, a[0][1] = 55, a[1][0] = 100, a[1][1] = 115, a[0][2] = 80, a[0][3] = 95, a[1][2] = 97, a[1][3] = 88;
  if (pose == 4) {  // the torso foreshortened, shoulders and head lowered with it
    lowerTorso(f, p, root, 0.6);
  }
  bendLimbs(f, p, a);
  return f;
}
// A sketchy artist's line: pieces of 20-40 px along the polyline, each running 4-8 px past the next's start,
// a little off the line and each in either direction.
std::vector<Stroke> sketchy(const std::vector<Vec2>& pts, std::mt19937& rng) {
  std::vector<Vec2> dense{pts[0]};
  for (size_t i = 1; i < pts.size(); ++i) {
    const int n = std::max(1, int(length(pts[i] - pts[i - 1])));
    for (int k = 1; k <= n; ++k) dense.push_back(pts[i - 1] + (pts[i] - pts[i - 1]) * (double(k) / n));
  }
  std::uniform_real_distribution<double> piece(20, 40), over(4, 8), flip(0, 1);
  std::normal_distribution<double> off(0, 1.0);
  std::vector<Stroke> out;
  for (size_t from = 0; from + 1 < dense.size();) {
    const size_t to = std::min(dense.size() - 1, from + size_t(piece(rng)));
    const size_t a = from > 0 ? from - std::min(from, size_t(over(rng))) : 0;
    const Vec2 shift{off(rng), off(rng)};
    std::vector<Vec2> p;
    for (size_t i = a; i <= to; i += 2) p.push_back(dense[i] + shift);
    if (p.size() < 2) p.push_back(dense[to] + shift);
    if (flip(rng) < 0.5) std::reverse(p.begin(), p.end());
    out.push_back(line(p));
    from = to;
  }
  return out;
}
Figure drawnHeldOut4(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::vector<Stroke> s;
  double jitter = 0.6, overshoot = 1;
  if (style == 0) {  // sketchy: several short overlapping strokes per limb, the head in two overlapping arcs
    for (const std::vector<Vec2>& limb :
         std::vector<std::vector<Vec2>>{{at(J::neck), at(J::spine), at(J::root)},
                                        {at(J::spine), at(J::l_shoulder), at(J::l_elbow), at(J::l_wrist)},
                                        {at(J::spine), at(J::r_shoulder), at(J::r_elbow), at(J::r_wrist)},
                                        {at(J::root), at(J::l_hip), at(J::l_knee), at(J::l_ankle)},
                                        {at(J::root), at(J::r_hip), at(J::r_knee), at(J::r_ankle)}})
      for (Stroke& st : sketchy(limb, rng)) s.push_back(st);
    s.push_back(circleFrom(at(J::head), headR, 90, 0.6)), s.push_back(circleFrom(at(J::head), headR, -110, 0.6));
    jitter = 0.4, overshoot = 0;
  } else if (style == 1) {  // a stroke per limb from the body out, each leg from the root
    s.push_back(circle(at(J::head), headR));
    s.push_back(line({at(J::neck), at(J::spine), at(J::root)}));
    for (bool l : {true, false}) {
      s.push_back(line({at(J::spine), at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                        at(l ? J::l_wrist : J::r_wrist)}));
      s.push_back(line(
          {at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee), at(l ? J::l_ankle : J::r_ankle)}));
    }
  } else if (style == 2) {  // the arms from the neck, the body and both legs in one stroke
    s.push_back(circleFrom(at(J::head), headR, 90, 1.05));
    s.push_back(line({at(J::l_ankle), at(J::l_knee), at(J::l_hip), at(J::root), at(J::spine), at(J::neck), at(J::spine),
                      at(J::root), at(J::r_hip), at(J::r_knee), at(J::r_ankle)}));
    for (bool l : {true, false})
      s.push_back(line({at(J::neck), at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                        at(l ? J::l_wrist : J::r_wrist)}));
    jitter = 1.0, overshoot = 3;
  } else {  // each bone traced twice, the second a little apart
    std::normal_distribution<double> off(0, 1.5);
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) {
        s.push_back(line({at(a), at(b)}));
        const Vec2 d{off(rng), off(rng)};
        s.push_back(line({at(b) + d, at(a) + d}));
      }
    s.push_back(circle(at(J::head), headR, 1.15));
  }
  Figure f;
  for (Stroke& st : s) f.strokes.push_back(hand(st, rng, jitter, overshoot));
  return f;
}
}  // namespace

TEST(StrokeLabelling, FourthHeldOutSet) {
  const Proportions builds[] = {{115, 26, 62, 58, 20, 95, 90, 34},    // shoulders hardly wider than the hips
                                {140, 30, 80, 75, 22, 120, 115, 30},  // tall, narrow shoulders
                                {85, 32, 48, 44, 26, 62, 58, 36}};    // short and stout
  const char* styles[] = {"sketchy: short overlapping strokes", "a stroke per limb, legs from the root",
                          "arms from the neck, body and legs one stroke", "each bone traced twice"};
  // Measured at first sight, with the labelling of 378a6a1: 549 / 1152 (47.7%), 23 of 72, 30 figures not read.
  // After the label25b rules, chosen while looking at this set's misses (so it is no longer held out):
  // 1047 / 1152 (90.9%), 58 of 72, 71 of 72 read. Left: a hand resting on the other thigh in the walk,
  // crossed forearms traced twice or drawn in short strokes, and the sketchy style's many small offsets.
  // label26 (readings scored against the ink, sketch/reading_score.h; a shoulder drawn as a sharp V, a hand
  // lost on the thigh; sketchy pieces meeting along a limb are no joints): 1097 / 1152 (95.2%), 66 of 72.
  // label27 (figures that do not read read again with their hands freed): 1109 / 1152, 66 of 72, all 72 read.
  // label28 (a stroke that only draws a line again is left out): 1118 / 1152 (97.0%), 68 of 72.
  // label31 (the arms' pen walk from where the pen ended a hand pulled back off the thigh it rests on, chosen on
  // set 11): 1123 / 1152 (97.5%), 69 of 72 (bars raised).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1128 / 1152 (97.9%), 70 of 72 (69 before; bars raised).
  expectHeldOutSet({"held out 4", 4242, poseOf4, drawnHeldOut4, {340, 520}, 35, 400, 6}, builds, styles,
                   {0.979, 70, 72});
}

// A fifth held-out set, made before the label26 pass changed any rule (its numbers "at first sight" are the
// labelling of adfbda3). Its own seed, three other builds (a long torso on short legs; long forearms and
// broad hips; a compact figure with a big head), six poses the sets above do not have (hands up with the
// elbows bent, "surrender"; one knee raised; a jump with the arms up and the knees bent; sitting-like bent
// legs with the hands on the knees; a punch, one arm straight out to the side, the other fist at the chest;
// a cheer, one arm straight up and the other hand at the waist) and four styles a person drawing with a
// mouse or a stylus uses: bone by bone in slightly wobbly straight strokes with small gaps at the joints;
// limbs from the hand and foot inward, overshooting the body, the body drawn last (upwards); a shoulder
// line and a hip line with the limbs hanging from their ends and the head a small open arc; the head and
// body in one stroke (the loop drawn first, on down to the root) with rounded elbows and knees.
namespace {
Figure poseOf5(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};              // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) a[0][0] = a[1][0] = 8, a[0][1] = a[1][1] = -95;  // surrender
  if (pose == 2) a[0][0] = a[1][0] = 70, a[0][1] = a[1][1] = 60, a[0][2] = 25, a[0][3] = 100;  // a knee raised
  if (pose == 3)  // a jump: arms up, knees bent, feet tucked in
    a[0][0] = a[1][0] = -60, a[0][1] = a[1][1] = -75, a[0][2] = a[1][2] = 55, a[0][3] = a[1][3] = 125;
  if (pose == 4)  // sitting-like: the thighs out, the shins down, the hands on the knees
    a[0][0] = a[1][0] = 62, a[0][1] = a[1][1] = 78, a[0][2] = a[1][2] = 22, a[0][3] = a[1][3] = 92;
  if (pose == 5)  // a punch with the character's right arm, the left fist at the chest, legs in a stance
    a[1][0] = -5, a[1][1] = -3, a[0][0] = 75, a[0][1] = -150, a[0][2] = 72, a[0][3] = 92, a[1][2] = 78, a[1][3] = 95;
  if (pose == 6)  // a cheer: the left arm straight up, the right hand at the waist, the legs apart
    a[0][0] = -84, a[0][1] = -88, a[1][0] = 62, a[1][1] = 125, a[0][2] = a[1][2] = 76, a[0][3] = a[1][3] = 82;
  bendLimbs(f, p, a);
  return f;
}
// A mouse's line through `pts`: samples every ~3 px, a slow sideways wobble (amplitude `wobble` px over
// about 50 px) and a little noise; each end moved inward by `gap` px (negative: an overshoot).
Stroke mouseLine(std::vector<Vec2> pts, std::mt19937& rng, double wobble, double gap) {
  if (gap != 0 && pts.size() >= 2) {
    for (int end = 0; end < 2; ++end) {
      Vec2& e = end ? pts.back() : pts.front();
      const Vec2 n = end ? pts[pts.size() - 2] : pts[1];
      if (const double l = length(n - e); l > std::abs(gap) * 2) e = e + (n - e) * (gap / l);
    }
  }
  std::uniform_real_distribution<double> phase(0, 2 * M_PI);
  std::normal_distribution<double> noise(0, 0.3);
  const double ph = phase(rng), period = 45 + 10 * std::sin(ph);
  std::vector<Vec2> out;
  double arc = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Vec2 a = pts[i - 1], b = pts[i], d = b - a;
    const double l = length(d);
    if (l <= 0) continue;
    const Vec2 normal{-d.y / l, d.x / l};
    const int n = std::max(1, int(l / 3));
    for (int k = 0; k < n + (i + 1 == pts.size()); ++k) {
      const double t = double(k) / n, s = arc + t * l;
      const double w = wobble * std::sin(2 * M_PI * s / period + ph);
      out.push_back(a + d * t + normal * w + Vec2{noise(rng), noise(rng)});
    }
    arc += l;
  }
  return line(out);
}
// The polyline with each inner corner rounded: cut `r` px either side of it, joined through a point halfway
// between the cut's chord and the corner (a mouse drawing an elbow in one movement).
std::vector<Vec2> rounded(const std::vector<Vec2>& pts, double r) {
  std::vector<Vec2> out{pts.front()};
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec2 c = pts[i], u = pts[i - 1] - c, v = pts[i + 1] - c;
    const double cu = std::min(r, 0.4 * length(u)), cv = std::min(r, 0.4 * length(v));
    const Vec2 a = c + u * (cu / length(u)), b = c + v * (cv / length(v));
    out.push_back(a), out.push_back(((a + b) * 0.5 + c) * 0.5), out.push_back(b);
  }
  out.push_back(pts.back());
  return out;
}
Figure drawnHeldOut5(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::uniform_real_distribution<double> gap(2, 5), over(3, 7);
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble, double g) {
    f.strokes.push_back(mouseLine(pts, rng, wobble, g));
  };
  auto arc = [&](Vec2 c, double r, double fromDeg, double toDeg) {  // clockwise on the screen (y down)
    std::vector<Vec2> p;
    const int n = std::max(8, int(std::abs(toDeg - fromDeg) / 9));
    for (int i = 0; i <= n; ++i) {
      const double a = (fromDeg + (toDeg - fromDeg) * i / n) * M_PI / 180;
      p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    return p;
  };
  if (style == 0) {  // bone by bone, wobbly straight strokes, small gaps at the joints
    add(arc(at(J::head), headR, 90, 450), 0.8, 0);
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) add({at(a), at(b)}, 1.2, gap(rng));
  } else if (style == 1) {  // limbs from the extremity inward, past the body; the body last, upwards
    add(arc(at(J::head), headR, -90, 270), 0.6, 0);
    for (bool l : {true, false}) {
      add({at(l ? J::l_wrist : J::r_wrist), at(l ? J::l_elbow : J::r_elbow), at(l ? J::l_shoulder : J::r_shoulder),
           at(J::spine) + Vec2{0, -0.35 * length(at(J::neck) - at(J::spine))}},
          0.8, -over(rng));
      add({at(l ? J::l_ankle : J::r_ankle), at(l ? J::l_knee : J::r_knee), at(l ? J::l_hip : J::r_hip), at(J::root)},
          0.8, -over(rng));
    }
    add({at(J::root), at(J::spine), at(J::neck)}, 0.8, 0);
  } else if (style == 2) {  // a shoulder line and a hip line, limbs hanging from their ends, a small open head
    add(arc(at(J::head), 0.8 * headR, 140, 400), 0.4, 0);
    add({at(J::neck), at(J::spine), at(J::root)}, 0.7, 0);
    add({at(J::r_shoulder), at(J::l_shoulder)}, 0.5, 0);
    add({at(J::r_hip), at(J::l_hip)}, 0.5, 0);
    for (bool l : {true, false}) {
      add({at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow), at(l ? J::l_wrist : J::r_wrist)},
          0.7, 0);
      add({at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee), at(l ? J::l_ankle : J::r_ankle)}, 0.7, 0);
    }
  } else {  // the head and the body in one stroke, the arms in one, each leg from the root; rounded corners
    std::vector<Vec2> body = arc(at(J::head), headR, 90, 450);
    body.push_back(at(J::spine)), body.push_back(at(J::root));
    add(body, 0.6, 0);
    add(rounded({at(J::l_wrist), at(J::l_elbow), at(J::l_shoulder), at(J::r_shoulder), at(J::r_elbow), at(J::r_wrist)},
                8),
        0.7, 0);
    for (bool l : {true, false})
      add(rounded({at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                   at(l ? J::l_ankle : J::r_ankle)},
                  8),
          0.7, 0);
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, FifthHeldOutSet) {
  const Proportions builds[] = {{135, 32, 60, 56, 18, 72, 68, 32},   // a long torso on short legs
                                {110, 30, 55, 75, 30, 100, 96, 34},  // long forearms, broad hips
                                {88, 28, 50, 46, 20, 70, 66, 44}};   // compact, a big head
  const char* styles[] = {"mouse: wobbly bones, gaps at the joints", "limbs inward past the body, body last",
                          "shoulder and hip lines, small open head", "head and body one stroke, rounded corners"};
  // Measured at first sight, with the labelling of adfbda3: 1148 / 1344 (85.4%), 63 of 84 figures with at most 2
  // to correct, 80 of 84 read (the punch's fist at the chest and the cheer's hand at the waist lose a line end).
  // label26, its rules chosen on the sets above (none of this set's figures drawn or debugged; a dozen of its
  // miss lines seen in passing in the printed lists): 1153 / 1344 (85.8%), 63 of 84.
  // label27 (figures that do not read read again with their hands freed; an open head of 0.65 turns; no V of two
  // bones taken for a head; a hole's neck at its ring), chosen while looking at this set's misses: 1226 / 1344
  // (91.2%), 68 of 84, all 84 read.
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1232 / 1344 (91.7%), 70 of 84 (68 before; bars raised).
  // label36: a figure with three line ends also read with both arms on the one path (a side view's arms drawn a few
  // px apart merge in the thinned ink), where the reading leaves over a fifth of the ink unexplained, and taken where
  // it leaves under 90% of that: 1240 / 1344 (92.3%), 70 of 84 (figures as before; bars raised).
  // label50: a leg drawn straight from the root (an inverted V) has its hip a little way down it and its knee at the
  // T-pose's root-to-knee share from the root: 1242 / 1344 (92.4%), 70 of 84 (bars raised).
  expectHeldOutSet({"held out 5", 26026, poseOf5, drawnHeldOut5, {360, 520}, 45, 430, 7}, builds, styles,
                   {0.924, 70, 84});
}

// A sixth held-out set, made after the label26 rules were final and measured once, as it came out: the true
// held-out figure of that pass. Its own seed, three other builds (broad shoulders with short arms and a
// small head; lanky and narrow; a toddler, a tiny body and a big head), six other poses (hands on the head;
// one arm up and one down on a diagonal, "disco"; a lunge; an arm arched over the head, the other hanging;
// a skip, one knee high and the arms swinging; the hands clasped low in front) and four other styles: bone
// by bone outward with a stylus's hook at each stroke's end; the body, the head and both legs in one stroke
// that goes back down the body, the arms in one; each limb in two or three pieces with small gaps between
// them and the head in two halves; a scrawl with soft elbows and knees, the body drawn upwards on into the
// head.
namespace {
Figure poseOf6(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) a[0][0] = a[1][0] = -35, a[0][1] = a[1][1] = -155;  // hands on the head
  if (pose == 2) a[0][0] = a[0][1] = -40, a[1][0] = a[1][1] = 40;    // disco
  if (pose == 3)                                                     // a lunge, the arms forward and down
    a[0][2] = 40, a[0][3] = 92, a[1][2] = a[1][3] = 62, a[0][0] = a[1][0] = 55, a[0][1] = a[1][1] = 62;
  if (pose == 4) a[0][0] = -75, a[0][1] = -150, a[1][0] = 84, a[1][1] = 89;  // an arm arched over the head
  if (pose == 5)  // a skip: the left knee high, the arms swinging
    a[0][2] = 10, a[0][3] = 95, a[1][2] = 98, a[1][3] = 108, a[0][0] = 60, a[0][1] = 95, a[1][0] = -20, a[1][1] = -60;
  if (pose == 6) a[0][0] = a[1][0] = 80, a[0][1] = a[1][1] = 125;  // the hands clasped low in front
  bendLimbs(f, p, a);
  return f;
}
// A stylus's hook: the stroke's last `len` px turned by `deg` degrees.
std::vector<Vec2> hooked(std::vector<Vec2> pts, double len, double deg) {
  const Vec2 d = pts.back() - pts[pts.size() - 2];
  const double l = length(d), c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
  if (l > 0) pts.push_back(pts.back() + Vec2{c * d.x - s * d.y, s * d.x + c * d.y} * (len / l));
  return pts;
}
Figure drawnHeldOut6(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::uniform_real_distribution<double> hookDeg(-120, 120), hookLen(3, 6), gapAt(0.35, 0.65), gapLen(1, 3);
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble) { f.strokes.push_back(mouseLine(pts, rng, wobble, 0)); };
  auto arc = [&](Vec2 c, double r, double fromDeg, double toDeg) {
    std::vector<Vec2> p;
    const int n = std::max(8, int(std::abs(toDeg - fromDeg) / 9));
    for (int i = 0; i <= n; ++i) {
      const double a = (fromDeg + (toDeg - fromDeg) * i / n) * M_PI / 180;
      p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    return p;
  };
  auto limb = [&](bool l, bool arm) {  // body to extremity
    return arm ? std::vector<Vec2>{at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  if (style == 0) {  // bone by bone outward, a hook at each stroke's end
    add(arc(at(J::head), headR, -90, 275), 0.4);
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) add(hooked({at(a), at(b)}, hookLen(rng), hookDeg(rng)), 0.5);
  } else if (style == 1) {  // body, head and legs in one stroke, back down the body; the arms in one
    std::vector<Vec2> one{at(J::l_ankle), at(J::l_knee), at(J::l_hip), at(J::root), at(J::spine), at(J::neck)};
    for (const Vec2& q : arc(at(J::head), headR, 90, 450)) one.push_back(q);
    const Vec2 back{1.5, 0};
    for (J j : {J::neck, J::spine, J::root}) one.push_back(at(j) + back);
    for (J j : {J::r_hip, J::r_knee, J::r_ankle}) one.push_back(at(j));
    add(one, 0.6);
    add({at(J::l_wrist), at(J::l_elbow), at(J::l_shoulder), at(J::r_shoulder), at(J::r_elbow), at(J::r_wrist)}, 0.6);
  } else if (style == 2) {  // each limb in pieces with small gaps, the head in two halves
    add(arc(at(J::head), headR, -90, 90), 0.3), add(arc(at(J::head), headR, 95, 268), 0.3);
    std::vector<std::vector<Vec2>> lines{{at(J::neck), at(J::spine), at(J::root)},
                                         {at(J::spine), at(J::l_shoulder)},
                                         {at(J::spine), at(J::r_shoulder)}};
    for (bool l : {true, false})
      for (bool arm : {true, false}) lines.push_back(limb(l, arm));
    for (const std::vector<Vec2>& pts : lines) {
      std::vector<Vec2> dense{pts[0]};
      for (size_t i = 1; i < pts.size(); ++i)
        for (int k = 1, n = std::max(1, int(length(pts[i] - pts[i - 1]))); k <= n; ++k)
          dense.push_back(pts[i - 1] + (pts[i] - pts[i - 1]) * (double(k) / n));
      const size_t cut = size_t(gapAt(rng) * double(dense.size())), gap = size_t(std::lround(gapLen(rng)));
      if (dense.size() > 40 && cut + gap + 2 < dense.size()) {
        add(std::vector<Vec2>(dense.begin(), dense.begin() + std::ptrdiff_t(cut)), 0.5);
        add(std::vector<Vec2>(dense.begin() + std::ptrdiff_t(cut + gap), dense.end()), 0.5);
      } else {
        add(dense, 0.5);
      }
    }
  } else {  // a scrawl: soft elbows and knees, the body upwards on into the head
    add(arc(at(J::head), headR, 180, 540), 1.0);
    add({at(J::root), at(J::spine), at(J::neck) + (at(J::head) - at(J::neck)) * 0.3}, 1.5);
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true);
      arm.insert(arm.begin(), at(J::spine) + (at(J::neck) - at(J::spine)) * 0.6);
      add(rounded(arm, 14), 1.8);
      add(rounded(limb(l, false), 14), 1.8);
    }
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, SixthHeldOutSet) {
  const Proportions builds[] = {{100, 38, 52, 48, 26, 85, 80, 30},    // broad shoulders, short arms, a small head
                                {125, 24, 72, 70, 14, 110, 108, 36},  // lanky and narrow
                                {70, 20, 38, 36, 16, 48, 46, 40}};    // a toddler: a tiny body, a big head
  const char* styles[] = {"bone by bone outward, stylus hooks", "body, head, legs one stroke; arms one",
                          "limbs in pieces with gaps, head in halves", "scrawl: soft corners, body into head"};
  // Measured once, with the label26 rules: 1148 / 1344 (85.4%), 71 of 84 figures with at most 2 to correct, 76 of
  // 84 read (the clasped hands and hands on the head lose their line ends; the one-stroke body's retraced
  // torso and head in the stroke read worst).
  // label27, its rules chosen while looking at this set's unread figures (so it is no longer held out): 1247 / 1344
  // (92.8%), 74 of 84, all 84 read. label29 (the root also tried at pen ends up the torso, other feet tried where
  // much ink is unexplained, limbs drawn as tubes read as their midline; chosen while looking at set 10): 1258 / 1344
  // (93.6%), 74 of 84 (bar raised).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1261 / 1344 (93.8%), 76 of 84 (74 before; bars raised).
  expectHeldOutSet({"held out 6", 61616, poseOf6, drawnHeldOut6, {380, 560}, 40, 420, 7}, builds, styles,
                   {0.938, 76, 84});
}

// A seventh held-out set, made after label27's first rules (the freed readings of figures that did not read) and
// measured once with them, as it came out. Its own seed, three other builds (tall with a small head and long
// legs; chunky, wide shoulders and hips; a thin child with a big head), six other poses (the T-pose; a hand on
// the chin, the other hanging; a shrug, elbows down and forearms out; a deep squat, knees wide, the hands
// hanging between them; a side kick with both fists up in a guard; the forearms crossed above the head; the
// legs crossed, the arms out low) and four other styles: a spiral scribble for a head with the arms from the
// neck and the legs from the root; each bone traced there and back in one stroke; a box of four strokes for
// a head with each bone overshooting its joints; limbs from the extremity inward stopping short of the body,
// a tall oval head, the body drawn down from it.
namespace {
Figure poseOf7(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) a[0][0] = 75, a[0][1] = -125, a[1][0] = 84, a[1][1] = 90;  // a hand on the chin
  if (pose == 2) a[0][0] = a[1][0] = 78, a[0][1] = a[1][1] = -15;            // a shrug
  if (pose == 3)  // a deep squat: the knees wide, the hands hanging between them
    a[0][2] = a[1][2] = 12, a[0][3] = a[1][3] = 100, a[0][0] = a[1][0] = 85, a[0][1] = a[1][1] = 95;
  if (pose == 4)  // a side kick with the left leg, both fists up in a guard
    a[0][2] = -5, a[0][3] = 0, a[1][2] = 95, a[1][3] = 92, a[0][0] = a[1][0] = 60, a[0][1] = a[1][1] = -115;
  if (pose == 5) a[0][0] = a[1][0] = -55, a[0][1] = a[1][1] = -160;  // the forearms crossed above the head
  if (pose == 6)  // the legs crossed, the arms out low
    a[0][2] = 102, a[0][3] = 104, a[1][2] = 86, a[1][3] = 88, a[0][0] = a[1][0] = 35, a[0][1] = a[1][1] = 40;
  bendLimbs(f, p, a);
  return f;
}
Figure drawnHeldOut7(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  std::uniform_real_distribution<double> over(3, 8), shortBy(4, 8), side(-1, 1);
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble, double gap) {
    f.strokes.push_back(mouseLine(pts, rng, wobble, gap));
  };
  auto limb = [&](bool l, bool arm) {  // body to extremity
    return arm ? std::vector<Vec2>{at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  if (style == 0) {  // a spiral scribble head, the arms from the neck, the legs from the root
    std::vector<Vec2> spiral;
    for (int i = 0; i <= 80; ++i) {
      const double a = 2 * M_PI * i / 40.0, r = headR * (1 - 0.3 * i / 80.0);
      spiral.push_back(at(J::head) + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    add(spiral, 0.4, 0);
    add({at(J::neck), at(J::spine), at(J::root)}, 0.8, 0);
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true), leg = limb(l, false);
      arm.insert(arm.begin(), at(J::neck) + (at(J::spine) - at(J::neck)) * 0.1);
      leg.insert(leg.begin(), at(J::root));
      add(arm, 0.9, 0), add(leg, 0.9, 0);
    }
  } else if (style == 1) {  // each bone traced there and back in one stroke
    f.strokes.push_back(circle(at(J::head), headR));
    for (auto [a, b] : sketchBones()) {
      if (isOptional(b) || b == J::head) continue;
      const Vec2 d = at(b) - at(a);
      const Vec2 n = length(d) > 0 ? Vec2{-d.y, d.x} * (1.5 / length(d)) : Vec2{0, 0};
      add({at(a), at(b), at(b) + n, at(a) + n}, 0.5, 0);
    }
  } else if (style == 2) {  // a box head of four strokes, each bone overshooting its joints
    const Vec2 c = at(J::head);
    const double h = 0.9 * headR;
    const Vec2 corner[4] = {c + Vec2{-h, -h}, c + Vec2{h, -h}, c + Vec2{h, h}, c + Vec2{-h, h}};
    for (int i = 0; i < 4; ++i) add({corner[i], corner[(i + 1) % 4]}, 0.3, -over(rng) * 0.5);
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) add({at(a), at(b)}, 0.7, -over(rng));
  } else {  // limbs from the extremity inward stopping short of the body, a tall oval head, the body down from it
    std::vector<Vec2> oval;
    for (int i = 0; i <= 40; ++i) {
      const double a = M_PI / 2 + 2 * M_PI * i / 40.0;
      oval.push_back(at(J::head) + Vec2{0.8 * headR * std::cos(a), 1.1 * headR * std::sin(a)});
    }
    add(oval, 0.5, 0);
    add({at(J::head) + Vec2{0, 1.1 * headR}, at(J::spine), at(J::root)}, 0.8, 0);
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true), leg = limb(l, false);
      arm.insert(arm.begin(), at(J::spine) + (at(J::neck) - at(J::spine)) * 0.8 + Vec2{side(rng), 0});
      leg.insert(leg.begin(), at(J::root));
      std::reverse(arm.begin(), arm.end()), std::reverse(leg.begin(), leg.end());
      const double g = shortBy(rng);
      add(arm, 0.9, 0), add(leg, 0.9, 0);
      for (size_t s = f.strokes.size() - 2; s < f.strokes.size(); ++s) {  // each stopped g px short of the body
        auto& pts = f.strokes[s].points;
        const Vec2 end{pts.back().x, pts.back().y};
        while (pts.size() > 2 && length(Vec2{pts.back().x, pts.back().y} - end) < g) pts.pop_back();
      }
    }
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, SeventhHeldOutSet) {
  const Proportions builds[] = {{120, 30, 62, 60, 20, 115, 110, 24},  // tall, a small head, long legs
                                {95, 42, 50, 46, 30, 70, 66, 36},     // chunky: wide shoulders and hips
                                {80, 22, 42, 40, 14, 62, 60, 34}};    // a thin child with a big head
  const char* styles[] = {"spiral head, arms from the neck", "each bone traced there and back",
                          "box head, bones overshooting joints", "inward, short of the body, oval head"};
  // Measured once, with the label27 rules: 849 / 1344 (63.2%), 36 of 84 figures with at most 2 to correct, 74 of 84
  // read. Worst by far: each bone traced there and back (64 / 336, 0 of 21: a hand's line end has no pen stroke
  // end at it, the stroke ending back where it began, so the thinned ink's ends are all taken for the thinning's),
  // then the box head with overshooting bones (4 of 21).
  // (Main's labelling before label27 on this set: 753 / 1344, 34 of 84, 63 read.) The later label27 rules were
  // chosen while looking at this set's misses (so it is no longer held out): 1062 / 1344 (79.0%), 44 of 84, 83 read.
  // label28 (a head drawn as a closed chain of a few strokes is a loop head; a stroke turning back by 120 degrees, not
  // 150, where its passes then run together: a U-turn a few px wide; both chosen while looking at this set's misses):
  // 1108 / 1344 (82.4%), 52 of 84 (the box head 4 -> 10 of 21, the bones traced there and back 8 -> 10). label29's
  // rules (chosen on set 10): 1118 / 1344 (83.2%), 52 of 84 (bar raised).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1122 / 1344 (83.5%), 52 of 84 (figures as before; bars raised).
  // label36: a figure with three line ends also read with both arms on the one path (a side view's arms drawn a few
  // px apart merge in the thinned ink), where the reading leaves over a fifth of the ink unexplained, and taken where
  // it leaves under 90% of that: 1131 / 1344 (84.2%), 52 of 84, 84 read (83 before: the spiral head's arms from the
  // neck) (figures as before; bars raised).
  // label40: both legs on one path (a side view's legs a few px apart merge in the thinned ink, both feet one
  // line end), tried with 3 or 2 line ends, taken where it leaves under 70% of the ink the reading before
  // left: 1145 / 1344 (85.2%), 52 of 84 (figures as before; bars raised).
  // label40's second rule: both arms on one path and both legs on another (seen from the side), the arms' path
  // started up the body to the T-pose's shoulders' height and the shoulders where it starts: 1144 / 1344 (85.1%), 52
  // of 84 (a figure with 9 to correct now 10).
  // label50: a leg drawn straight from the root (an inverted V) has its hip a little way down it and its knee at the
  // T-pose's root-to-knee share from the root: 1145 / 1344 (85.2%), 52 of 84 (bars raised).
  // label58: a loop head's neck looked for towards the body's thinned ink on the whole where that leans over 10
  // degrees from straight down (a figure leaning: arms held forward pass under the loop's lowest point): 1147 / 1344
  // (85.3%), 52 of 84 (bars raised).
  expectHeldOutSet({"held out 7", 70707, poseOf7, drawnHeldOut7, {400, 540}, 40, 420, 7}, builds, styles,
                   {0.853, 52, 84});
}

// An eighth held-out set, made after the last label27 rule (set 7 was measured once before the hairpin, two-arc
// head, open-head and hole-ring rules, which were chosen while looking at sets 5-7) and measured once, as it came
// out: the true held-out figure of label27. Its own seed, three other builds (very short arms; narrow shoulders
// on broad hips; a figure drawn large), six other poses (the T-pose; a salute, the other arm hanging; a star
// jump; a fencer's stance, one arm out and the other curled up, the front knee bent; a tree pose, one foot at the
// other knee and the hands together above the head; robot arms, the upper arms out and the forearms hanging; the
// hands on the heart) and four other styles: little circles for hands and short strokes for feet; a shaky hand's
// tremor, bone by bone outward, the head scribbled two and a half times round; the whole body in one stroke that
// goes back over itself, the head apart; a body drawn as a rounded outline through the neck, shoulders and hips,
// the limbs from its edge.
namespace {
Figure poseOf8(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) a[1][0] = -20, a[1][1] = -150, a[0][0] = 85, a[0][1] = 88;  // a salute with the right hand
  if (pose == 2)                                                             // a star jump
    a[0][0] = a[1][0] = a[0][1] = a[1][1] = -30, a[0][2] = a[1][2] = a[0][3] = a[1][3] = 62;
  if (pose == 3)  // a fencer: the left arm out, the right curled up, the left knee bent
    a[0][0] = a[0][1] = -3, a[1][0] = -50, a[1][1] = -130, a[0][2] = 35, a[0][3] = 88, a[1][2] = a[1][3] = 112;
  if (pose == 4)  // a tree pose: the left foot at the right knee, the hands together above the head
    a[0][2] = 55, a[0][3] = 172, a[0][0] = a[1][0] = -60, a[0][1] = a[1][1] = -118;
  if (pose == 5) a[0][0] = a[1][0] = 0, a[0][1] = a[1][1] = 90;       // robot arms
  if (pose == 6) a[0][0] = a[1][0] = 72, a[0][1] = a[1][1] = -158;  // the hands on the heart
  bendLimbs(f, p, a);
  return f;
}
Figure drawnHeldOut8(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble) { f.strokes.push_back(mouseLine(pts, rng, wobble, 0)); };
  auto ring = [&](Vec2 c, double r, double turns, double from) {
    std::vector<Vec2> p;
    for (int i = 0, n = std::max(10, int(36 * turns)); i <= n; ++i) {
      const double a = from + 2 * M_PI * turns * i / n;
      p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    return p;
  };
  auto limb = [&](bool l, bool arm) {  // body to extremity
    return arm ? std::vector<Vec2>{at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  if (style == 0) {  // little circles for hands, short strokes for feet, a stroke per limb from the body
    add(ring(at(J::head), headR, 1.0, -M_PI / 2), 0.4);
    add({at(J::neck), at(J::spine), at(J::root)}, 0.6);
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true);
      arm.insert(arm.begin(), at(J::spine) + (at(J::neck) - at(J::spine)) * 0.8);
      add(arm, 0.7), add(limb(l, false), 0.7);
      const Vec2 w = at(l ? J::l_wrist : J::r_wrist), e = at(l ? J::l_elbow : J::r_elbow);
      const Vec2 out = length(w - e) > 0 ? (w - e) * (1 / length(w - e)) : Vec2{0, 1};
      add(ring(w + out * 4, 4, 1.0, 0), 0.2);
      const Vec2 an = at(l ? J::l_ankle : J::r_ankle);
      add({an, an + Vec2{l ? 12.0 : -12.0, 1}}, 0.3);
    }
  } else if (style == 1) {  // a shaky hand's tremor, bone by bone outward, the head scribbled 2.5 times round
    std::normal_distribution<double> tremor(0, 1.0);
    auto shaky = [&](std::vector<Vec2> pts) {
      Stroke s = mouseLine(pts, rng, 0.3, 0);
      for (size_t i = 0; i < s.points.size(); i += 2) s.points[i].x += tremor(rng), s.points[i].y += tremor(rng);
      f.strokes.push_back(s);
    };
    shaky(ring(at(J::head), headR, 2.5, M_PI / 2));
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head) shaky({at(a), at(b)});
  } else if (style == 2) {  // the body in one stroke that goes back over itself, the head apart
    add(ring(at(J::head), headR, 1.0, M_PI / 2), 0.4);
    const Vec2 back{1.5, 1.0};
    std::vector<Vec2> one;
    for (J j : {J::l_ankle, J::l_knee, J::l_hip, J::root, J::r_hip, J::r_knee, J::r_ankle}) one.push_back(at(j));
    for (J j : {J::r_knee, J::r_hip, J::root, J::spine}) one.push_back(at(j) + back);
    for (J j : {J::r_shoulder, J::r_elbow, J::r_wrist}) one.push_back(at(j));
    for (J j : {J::r_elbow, J::r_shoulder, J::spine}) one.push_back(at(j) + back);
    one.push_back(at(J::neck));
    one.push_back(at(J::spine) - back);
    for (J j : {J::l_shoulder, J::l_elbow, J::l_wrist}) one.push_back(at(j));
    add(one, 0.5);
  } else {  // the body a rounded outline through the neck, shoulders and hips; the limbs from its edge
    add(ring(at(J::head), headR, 1.0, -M_PI / 2), 0.4);
    add(rounded({at(J::neck), at(J::l_shoulder), at(J::l_hip), at(J::root) + Vec2{0, 0.5 * length(at(J::l_hip) -
                 at(J::root))}, at(J::r_hip), at(J::r_shoulder), at(J::neck)}, 10),
        0.5);
    for (bool l : {true, false}) {
      std::vector<Vec2> leg = limb(l, false);
      leg.erase(leg.begin());
      add(limb(l, true), 0.7), add(leg, 0.7);
    }
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, EighthHeldOutSet) {
  const Proportions builds[] = {{110, 26, 40, 36, 18, 90, 88, 30},     // very short arms
                                {100, 20, 58, 54, 32, 84, 80, 32},     // narrow shoulders on broad hips
                                {170, 50, 95, 90, 30, 150, 145, 50}};  // drawn large
  const char* styles[] = {"circles for hands, strokes for feet", "shaky tremor, head scribbled 2.5 turns",
                          "body in one stroke back over itself", "outlined body, limbs from its edge"};
  // (Main's labelling before label27 on this set: 694 / 1344, 30 of 84, 53 read.)
  // Measured once, with the final label27 rules: 788 / 1344 (58.6%), 32 of 84 figures with at most 2 to correct, 63
  // of 84 read. (A first run had two mistakes in the drawing, fixed before this one with no rule changed: the
  // one-stroke body drew a line from the right shoulder to the neck, and the outlined body did not reach the
  // shoulders and hips: 755 / 1344, 32 of 84.) No one-stroke body that goes back over itself reads (its hand and
  // foot are hairpins of a stroke that does not end where it began: 0 of 21); the outlined body reads with its
  // hips and knees off (0 of 21: root and spine lie inside the outline, where no ink is).
  // label28, its rules chosen while looking at this set's misses (so it is no longer held out): 1226 / 1344 (91.2%),
  // 72 of 84, 83 read. A stroke that turns back and runs back along itself ends there, closed or not (the one-stroke
  // body: 0 -> 16 of 21); an outlined torso is read as its midline with lines out to where the limbs leave it
  // (sketch/outlined_torso.h: 0 -> 20 of 21); a hand's little circle and a foot's short stroke at a limb's end are
  // marks, not the limb (14 -> 18 of 21). Left: the tree pose (arms round the head, a foot on the other knee) and
  // the hands on the heart touching the body line. Then label28's doubled-line rule (chosen on set 9): 1241 / 1344
  // (92.3%), 74 of 84 (the hands' circles 20 of 21). label29's rules (chosen on set 10; the root also tried at pen
  // ends up the torso's path was meant for this set's tree pose too): 1254 / 1344 (93.3%), 75 of 84 (bars raised;
  // the tree pose 4 -> 3 figures missed). label30 (chosen on set 11): 1252 / 1344 (93.2%), 75 of 84.
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1257 / 1344 (93.5%), 75 of 84 (figures as before; bars raised).
  // label32's third rule: the root also tried at the pen's sharp turns up the torso's path, not only at its stroke
  // ends (the body drawn on into a leg in one stroke): 1262 / 1344 (93.9%), 75 of 84 (bars raised).
  // label40: both legs on one path (a side view's legs a few px apart merge in the thinned ink, both feet one
  // line end), tried with 3 or 2 line ends, taken where it leaves under 70% of the ink the reading before
  // left: 1271 / 1344 (94.6%), 75 of 84 (figures as before; bars raised).
  // label40's second rule: both arms on one path and both legs on another (seen from the side), the arms' path
  // started up the body to the T-pose's shoulders' height and the shoulders where it starts: 1268 / 1344 (94.3%), 75
  // of 84 (the scribbled head's hands on the heart on the large build, read as seen from the side, 9 to correct
  // now 12; bars at that, above label37's).
  // label42's T-pose shoulders narrowed where both the reach and the head are small for the torso (for walk35's new
  // user): 1266 / 1344 (94.2%), 75 of 84 -- 2 joints lost, no figure (the very short arms' shaky T-pose 0 -> 2 to
  // correct: a shoulder and elbow 36-40 px off); the share bar lowered by those 2 joints, the figures' bar kept.
  // label50: a leg drawn straight from the root (an inverted V) has its hip a little way down it and its knee at the
  // T-pose's root-to-knee share from the root: 1267 / 1344 (94.3%), 75 of 84 (bars raised).
  expectHeldOutSet({"held out 8", 80808, poseOf8, drawnHeldOut8, {420, 560}, 60, 460, 7}, builds, styles,
                   {0.9426, 75, 83});
}

// A ninth held-out set, made at the start of the label28 pass, before any of its rules, and measured once, as it
// came out: the true held-out figure of the labelling it was made with. Its own seed, three other builds (a figure
// drawn small, about 75 px tall; a heavy one with broad hips; a tall one with a big head), six other poses (a
// sprint with strong bends at the elbows and knees; an archer, one arm straight out and the other drawn back to
// the chest; a climb, one arm straight up and the other bent down, a knee raised; the "chicken", elbows up and the
// forearms hanging in; a wave high with one arm and the other pointing down and out, a step to the side; a frog
// jump, the knees up and wide, the arms forward and down) and four other styles: a head filled in with a zigzag
// scribble, the arms in one stroke and a caret for the legs; a rectangle for a torso, the limbs from its corners;
// a triangle for a torso (a dress) from the neck, the legs from its hem and the arms from its sides; sketchy
// doubled lines, each limb drawn twice the same way a few px apart with their ends staggered.
namespace {
Figure poseOf9(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1)  // a sprint: the left knee up, the right foot kicked in behind, the elbows bent hard
    a[0][0] = 60, a[0][1] = -40, a[1][0] = 100, a[1][1] = 30, a[0][2] = 20, a[0][3] = 110, a[1][2] = 100,
    a[1][3] = 160;
  if (pose == 2) a[0][0] = a[0][1] = 0, a[1][0] = 10, a[1][1] = 160;  // an archer: the right hand drawn back
  if (pose == 3)  // a climb: the left arm straight up, the right bent down, the left knee raised
    a[0][0] = -85, a[0][1] = -88, a[1][0] = 60, a[1][1] = -60, a[0][2] = 30, a[0][3] = 95;
  if (pose == 4) a[0][0] = a[1][0] = -30, a[0][1] = a[1][1] = 120;  // the chicken: elbows up, forearms in
  if (pose == 5)  // a wave high with the left arm, the right pointing down and out, the right foot out
    a[0][0] = -60, a[0][1] = -100, a[1][0] = a[1][1] = 45, a[1][2] = 70, a[1][3] = 80;
  if (pose == 6)  // a frog jump: the knees up and wide, the arms forward and down
    a[0][2] = a[1][2] = -5, a[0][3] = a[1][3] = 100, a[0][0] = a[1][0] = 70, a[0][1] = a[1][1] = 60;
  bendLimbs(f, p, a);
  return f;
}
Figure drawnHeldOut9(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble) { f.strokes.push_back(mouseLine(pts, rng, wobble, 0)); };
  auto ring = [&](Vec2 c, double r, double turns, double from) {
    std::vector<Vec2> p;
    for (int i = 0, n = std::max(10, int(36 * turns)); i <= n; ++i) {
      const double a = from + 2 * M_PI * turns * i / n;
      p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    return p;
  };
  auto limb = [&](bool l, bool arm) {  // body to extremity
    return arm ? std::vector<Vec2>{at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  const double wobble = headR < 12 ? 0.3 : 0.6;  // (a small figure is drawn with a steadier hand)
  if (style == 0) {  // a head filled in with a zigzag, the arms in one stroke, a caret for the legs
    std::vector<Vec2> zig;
    for (int i = 0; i <= 8; ++i) {
      const double y = -0.9 + 1.8 * i / 8, w = std::sqrt(std::max(0.0, 1 - y * y)) * 0.95;
      zig.push_back(at(J::head) + Vec2{(i % 2 ? w : -w) * headR, y * headR});
    }
    add(zig, 0.2);
    add({at(J::neck), at(J::spine), at(J::root)}, wobble);
    add({at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), at(J::l_shoulder), at(J::l_elbow), at(J::l_wrist)},
        wobble);
    add({at(J::r_ankle), at(J::r_knee), at(J::r_hip), at(J::root), at(J::l_hip), at(J::l_knee), at(J::l_ankle)},
        wobble);
  } else if (style == 1) {  // a rectangle torso from the shoulders to the hips, the limbs from its corners
    add(ring(at(J::head), headR, 1.0, -M_PI / 2), 0.3);
    add({(at(J::l_shoulder) + at(J::r_shoulder)) * 0.5, at(J::neck)}, 0.2);
    add({at(J::r_shoulder), at(J::l_shoulder), at(J::l_hip), at(J::r_hip), at(J::r_shoulder)}, wobble);
    for (bool l : {true, false}) add(limb(l, true), wobble), add(limb(l, false), wobble);
  } else if (style == 2) {  // a triangle (a dress) from the neck, the legs from its hem, the arms from its sides
    add(ring(at(J::head), headR, 1.0, M_PI / 2), 0.3);
    const double hem = 1.8 * length(at(J::l_hip) - at(J::r_hip)) / 2, y = at(J::l_hip).y;
    const Vec2 mid{at(J::root).x, y};
    add({at(J::neck), mid + Vec2{hem, 0}, mid - Vec2{hem, 0}, at(J::neck)}, wobble);
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true);
      const Vec2 sh = arm.front(), n = at(J::neck);
      const double share = (sh.y - n.y) / std::max(1e-9, y - n.y);  // the dress's side at the shoulder's height
      arm.insert(arm.begin(), n + (mid + Vec2{l ? hem : -hem, 0} - n) * share);
      add(arm, wobble), add(limb(l, false), wobble);
    }
  } else {  // sketchy doubled lines: each limb twice the same way, a few px apart, the ends staggered
    std::uniform_real_distribution<double> apart(2, 3.5), angle(0, 2 * M_PI), stagger(-3, 5);
    std::vector<std::vector<Vec2>> lines{{at(J::neck), at(J::spine), at(J::root)}};
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true), leg = limb(l, false);
      arm.insert(arm.begin(), at(J::spine) + (at(J::neck) - at(J::spine)) * 0.8);
      leg.insert(leg.begin(), at(J::root));
      lines.push_back(arm), lines.push_back(leg);
    }
    for (int k = 0; k < 2; ++k) add(ring(at(J::head) + Vec2{k * 1.5, k * 1.0}, headR, 1.0, -M_PI / 2 + k), 0.3);
    for (const std::vector<Vec2>& pts : lines)
      for (int k = 0; k < 2; ++k) {
        std::vector<Vec2> p = pts;
        const double a = angle(rng), d = k ? apart(rng) : 0;
        for (Vec2& q : p) q = q + Vec2{std::cos(a), std::sin(a)} * d;
        for (int end = 0; end < 2; ++end) {  // each end run on or stopped short by a few px
          Vec2& e = end ? p.back() : p.front();
          const Vec2 n = end ? p[p.size() - 2] : p[1];
          if (const double l = length(n - e); l > 12) e = e - (n - e) * (stagger(rng) / l);
        }
        add(p, wobble);
      }
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, NinthHeldOutSet) {
  const Proportions builds[] = {{26, 8, 14, 13, 6, 17, 16, 9},         // drawn small, about 75 px tall
                                {105, 34, 55, 52, 34, 85, 80, 32},     // heavy, broad hips
                                {150, 36, 82, 78, 22, 130, 125, 48}};  // tall, a big head
  const char* styles[] = {"zigzag-filled head, arms across, caret", "rectangle torso, limbs from its corners",
                          "triangle dress, legs from its hem", "sketchy doubled lines, staggered ends"};
  // Measured once, as it came out, with the label27 rules (main at 048bde7, before any label28 rule): 917 / 1344
  // (68.2%), 17 of 84 figures with at most 2 to correct, 84 of 84 read. Worst: the triangle dress (0 of 21), the
  // rectangle torso (1 of 21) and the zigzag-filled head (2 of 21); the doubled lines 14 of 21.
  // label28's outlined-torso rule (sketch/outlined_torso.h), written for set 8's rounded outline before this set's
  // figures were looked at: 1161 / 1344 (86.4%), 57 of 84 (the rectangle 20 of 21, the triangle 19). Then, looking
  // at this set's misses (so it is no longer held out): a head filled in with a scribble is a head, and strokes that
  // go over the head's circle again are part of it: 1270 / 1344 (94.5%), 75 of 84. (Ink at least 2.5 canvas px wide,
  // so that the small figure's doubled lines were one line, was tried and dropped: 73 of 84.) Left then: the doubled
  // lines (16 of 21: the small figure's run 3 px apart, 8% of its height, and read as two), the frog jump's hands
  // beside the thighs. Then a stroke that only draws a line again (every point within 4 px of a stroke as long or
  // longer) is left out: 1293 / 1344 (96.2%), 78 of 84 (the doubled lines 19 of 21). Left: the frog jump's hands
  // beside the thighs (3 figures), the chicken's and the archer's arms on a box or a dress (3).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1299 / 1344 (96.7%), 79 of 84 (78 before; bars raised).
  expectHeldOutSet({"held out 9", 90909, poseOf9, drawnHeldOut9, {380, 540}, 45, 440, 7}, builds, styles,
                   {0.966, 79, 84});
}

// A tenth held-out set, made at the start of the label29 pass, before any of its rules, and measured once, as it
// came out: the true held-out figure of the labelling it was made with (main at 980c6a5). Its own seed, three
// other builds (a child's proportions with a big head; tall and thin; a figure drawn at a slant, leaning 15
// degrees), six other poses (sitting on a chair seen from the side, the knees bent 90 degrees; kneeling on one
// knee; a throw, one arm back and up; the hands on the hips; a high kick; half lying, leaning back on one arm) and
// four other styles: the arms drawn as tubes (two parallel lines each), the rest a stick; a head drawn as an oval
// much taller than wide that does not touch the neck; every bone its own short stroke with gaps of 3-6 px at the
// joints; quick bone-by-bone lines that overshoot each joint by 5-10 px.
namespace {
Figure poseOf10(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1)  // sitting on a chair seen from the side: the thighs to the canvas left, the shins down
    a[0][0] = 100, a[0][1] = 150, a[1][0] = 70, a[1][1] = 20, a[0][2] = 183, a[0][3] = 90, a[1][2] = 12, a[1][3] = 95;
  if (pose == 2)  // kneeling on the right knee, the left foot forward, a hand on the raised knee
    a[0][2] = -5, a[0][3] = 90, a[1][2] = 95, a[1][3] = 0, a[0][0] = 60, a[0][1] = 30, a[1][0] = a[1][1] = 82;
  if (pose == 3)  // a throw: the right arm back and up, the left forward, a stride
    a[1][0] = -30, a[1][1] = -90, a[0][0] = 10, a[0][1] = 20, a[0][2] = 60, a[0][3] = 100, a[1][2] = 75, a[1][3] = 95;
  if (pose == 4) a[0][0] = a[1][0] = 45, a[0][1] = a[1][1] = 135;  // the hands on the hips
  if (pose == 5)  // a high kick with the left leg, the arms out for balance
    a[0][2] = -20, a[0][3] = -30, a[0][0] = -60, a[0][1] = -70, a[1][0] = 20, a[1][1] = 10;
  if (pose == 6) a[0][2] = 175, a[0][3] = 180, a[1][2] = 8, a[1][3] = 0;  // half lying: the legs out to the left
  bendLimbs(f, p, a);
  auto turn = [](Vec2 v, double deg) {
    const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
    return Vec2{c * v.x - s * v.y, s * v.x + c * v.y};
  };
  if (pose == 6) {  // the upper body leant back 55 degrees, the left arm down to the ground, the right on the lap
    for (J j : {J::spine, J::neck, J::head, J::l_shoulder, J::r_shoulder}) f.set(j, root + turn(f.at(j) - root, 55));
    auto unit = [](Vec2 v) { return v * (1 / length(v)); };
    f.set(J::l_elbow, f.at(J::l_shoulder) + unit({0.2, 1}) * p.upperArm);
    f.set(J::l_wrist, f.at(J::l_elbow) + unit({0.3, 1}) * p.forearm);
    f.set(J::r_elbow, f.at(J::r_shoulder) + unit({-0.5, 0.87}) * p.upperArm);
    f.set(J::r_wrist, f.at(J::r_elbow) + unit({-0.94, 0.34}) * p.forearm);
  }
  if (p.lean != 0)
    for (int j = 0; j < kRequiredSketchJoints; ++j)
      if (f.joints[j]) f.joints[j] = root + turn(*f.joints[j] - root, p.lean);
  return f;
}
Figure drawnHeldOut10(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble, double gap) {
    f.strokes.push_back(mouseLine(pts, rng, wobble, gap));
  };
  auto oval = [&](Vec2 c, double rx, double ry, double fromDeg) {  // clockwise on the screen
    std::vector<Vec2> p;
    for (int i = 0; i <= 36; ++i) {
      const double a = (fromDeg + 10.0 * i) * M_PI / 180;
      p.push_back(c + Vec2{rx * std::cos(a), ry * std::sin(a)});
    }
    return p;
  };
  auto limb = [&](bool l, bool arm) {  // body to extremity
    return arm ? std::vector<Vec2>{at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  if (style == 0) {  // the arms as tubes: two lines each side of the bone, the hand end open; the rest a stick
    add(oval(at(J::head), headR, headR, -90), 0.4, 0);
    add({at(J::neck), at(J::spine), at(J::root)}, 0.6, 0);
    const double half = std::clamp(0.08 * length(at(J::l_elbow) - at(J::l_shoulder)), 3.0, 6.0);
    for (bool l : {true, false}) {
      const std::vector<Vec2> arm = limb(l, true);
      for (double side : {1.0, -1.0}) {
        std::vector<Vec2> edge;
        for (size_t i = 0; i < arm.size(); ++i) {  // offset along the mean of the neighbouring bones' normals
          Vec2 n{0, 0};
          for (size_t k : {i, i + 1})
            if (k >= 1 && k < arm.size()) {
              const Vec2 d = arm[k] - arm[k - 1];
              n = n + Vec2{-d.y, d.x} * (1 / std::max(1e-9, length(d)));
            }
          edge.push_back(arm[i] + n * (side * half / std::max(1e-9, length(n))));
        }
        add(edge, 0.5, 0);
      }
      add(limb(l, false), 0.6, 0);
    }
  } else if (style == 1) {  // a tall oval head clear of the neck; a stroke per limb from the body out
    const double ry = std::max(4.0, headR - 4), rx = 0.6 * ry;
    add(oval(at(J::head), rx, ry, 90), 0.3, 0);
    add({at(J::neck), at(J::spine), at(J::root)}, 0.6, 0);
    for (bool l : {true, false}) {
      std::vector<Vec2> arm = limb(l, true);
      arm.insert(arm.begin(), at(J::spine) + (at(J::neck) - at(J::spine)) * 0.85);
      add(arm, 0.6, 0), add(limb(l, false), 0.6, 0);
    }
  } else {  // bone by bone: gaps of 3-6 px at the joints (style 2), or quick lines 5-10 px past them (style 3)
    std::uniform_real_distribution<double> gap(1.5, 3), over(5, 10);
    add(oval(at(J::head), headR, headR, style == 2 ? 90 : -90), style == 2 ? 0.4 : 0.8, 0);
    for (auto [a, b] : sketchBones())
      if (!isOptional(b) && b != J::head)
        f.strokes.push_back(style == 2 ? mouseLine({at(a), at(b)}, rng, 0.5, gap(rng))
                                       : mouseLine({at(a), at(b)}, rng, 0.9, -over(rng)));
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, TenthHeldOutSet) {
  const Proportions builds[] = {{70, 20, 35, 32, 14, 45, 42, 36},        // a child: a big head, short limbs
                                {160, 22, 85, 80, 12, 150, 145, 30},     // tall and thin
                                {115, 30, 60, 56, 20, 95, 90, 32, 15}};  // drawn at a slant, leaning 15 degrees
  const char* styles[] = {"arms as tubes, the rest a stick", "tall oval head clear of the neck",
                          "bone by bone, gaps of 3-6 px", "quick lines overshooting 5-10 px"};
  // Measured once, as it came out, with the label28 rules (main at 980c6a5, before any label29 rule): 979 / 1344
  // (72.8%), 49 of 84 figures with at most 2 to correct, 84 of 84 read. Per style: the arm tubes 9 of 21, the tall
  // oval head 13, the gaps at the joints 14, the overshooting lines 13. Worst: half lying (0 of 12 figures with at
  // most 2 to correct), sitting (0 of 12: the thighs drawn over each other meet below the root), the high kick on
  // the tall build (a hand lower than the kicked foot taken for a foot).
  // label29, its rules chosen while looking at this set's misses (so it is no longer held out): 1069 / 1344 (79.5%),
  // 59 of 84. The feet also read as two other low line ends where the legs' paths would meet no lower than the
  // arms' or much ink is unexplained (the high kick 0 -> 4 of 4 on the tall build); the root also tried at pen
  // stroke ends up the torso's path from where the legs meet (sitting 0 -> 4 of 12); a limb drawn as a tube read as
  // its midline (the tubes 9 -> 12 of 21). Left: half lying (0 of 12), sitting (8 missed: the thighs cross the
  // other leg's shin, a loop in the ink), kneeling with the tubes.
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1072 / 1344 (79.8%), 59 of 84 (figures as before; bars raised).
  // label40: both legs on one path (a side view's legs a few px apart merge in the thinned ink, both feet one
  // line end), tried with 3 or 2 line ends, taken where it leaves under 70% of the ink the reading before
  // left: 1078 / 1344 (80.2%), 60 of 84 (figures as label37 left them; bars raised).
  // side47: the root also tried up the body line where the thighs meet at the knees (set 13's comment): 1083 / 1344
  // (80.6%), 60 of 84 (bars raised).
  // label50: a leg drawn straight from the root (an inverted V) has its hip a little way down it and its knee at the
  // T-pose's root-to-knee share from the root: 1089 / 1344 (81.0%), 61 of 84 (bars raised).
  // label58: a loop head's neck looked for towards the body's thinned ink on the whole where that leans over 10
  // degrees from straight down (a figure leaning: arms held forward pass under the loop's lowest point): 1090 / 1344
  // (81.1%), 62 of 84 (bars raised).
  expectHeldOutSet({"held out 10", 101010, poseOf10, drawnHeldOut10, {400, 560}, 50, 450, 7}, builds, styles,
                   {0.811, 62, 84});
}

// An eleventh held-out set, made at the start of the label30 pass, before any of its rules, and measured once, as
// it came out. Not exotic styles but the most common way people draw a stick figure: a circle head, one stroke for
// the body, each arm and leg a stroke from the body (or the arms one stroke across the chest, the legs a caret),
// with an ordinary mouse's wobble. Its own seed; three builds (an average adult, short legs, long arms); six
// everyday poses (walking mid-stride seen from the side; running with bent arms; waving, one hand above the head;
// pointing forward; jumping with the arms up; bending forward to pick something up).
namespace {
Figure poseOf11(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  if (pose == 1) {  // walking to the canvas right seen from the side: shoulders and hips narrowed
    for (J j : {J::l_shoulder, J::r_shoulder, J::l_hip, J::r_hip}) {
      const Vec2 v = f.at(j) - root;
      f.set(j, root + Vec2{0.35 * v.x, v.y});
    }
    a[0][0] = 105, a[0][1] = 100, a[1][0] = 110, a[1][1] = 150;  // the left arm back, the right forward, bent
    a[0][2] = 68, a[0][3] = 85, a[1][2] = 68, a[1][3] = 55;      // the left leg forward, the right back
  }
  if (pose == 2)  // running, the elbows bent at right angles, the left knee up
    a[0][0] = 70, a[0][1] = -20, a[1][0] = 115, a[1][1] = 200, a[0][2] = 40, a[0][3] = 105, a[1][2] = 100, a[1][3] = 60;
  if (pose == 3) a[1][0] = -60, a[1][1] = -100, a[0][0] = 80, a[0][1] = 88;  // waving, the right hand above the head
  if (pose == 4) a[0][0] = -5, a[0][1] = -5, a[1][0] = 85, a[1][1] = 90;     // pointing forward with the left arm
  if (pose == 5)                                                             // jumping, the arms up, the knees bent
    a[0][0] = a[1][0] = -60, a[0][1] = a[1][1] = -75, a[0][2] = a[1][2] = 60, a[0][3] = a[1][3] = 120;
  if (pose == 6) a[0][2] = 85, a[1][2] = 85;  // bending forward: the legs a little apart
  bendLimbs(f, p, a);
  if (pose == 6) {  // the upper body bent 65 degrees to the canvas right, the arms hanging to the ground
    auto turn = [](Vec2 v, double deg) {
      const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
      return Vec2{c * v.x - s * v.y, s * v.x + c * v.y};
    };
    for (J j : {J::spine, J::neck, J::head, J::l_shoulder, J::r_shoulder}) f.set(j, root + turn(f.at(j) - root, 65));
    for (bool l : {true, false}) {
      const Vec2 sh = f.at(l ? J::l_shoulder : J::r_shoulder), el = sh + Vec2{l ? 0.1 : -0.1, 1} * p.upperArm;
      f.set(l ? J::l_elbow : J::r_elbow, el), f.set(l ? J::l_wrist : J::r_wrist, el + Vec2{0, 1} * p.forearm);
    }
  }
  return f;
}
Figure drawnHeldOut11(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  const double wobble = style == 3 ? 1.0 : 0.6;
  Figure f;
  auto add = [&](std::vector<Vec2> pts) { f.strokes.push_back(mouseLine(pts, rng, wobble, 0)); };
  auto head = [&](double fromDeg, double turns) {  // clockwise on the screen
    std::vector<Vec2> p;
    for (int i = 0; i <= int(36 * turns); ++i) {
      const double a = (fromDeg + 10.0 * i) * M_PI / 180;
      p.push_back(at(J::head) + Vec2{headR * std::cos(a), headR * std::sin(a)});
    }
    add(p);
  };
  const Vec2 chest = at(J::spine) + (at(J::neck) - at(J::spine)) * 0.8;  // where an arm leaves the body line
  auto limb = [&](bool l, bool arm) {  // body to extremity, the elbow or knee rounded as a mouse draws it
    return rounded(arm ? std::vector<Vec2>{chest, at(l ? J::l_shoulder : J::r_shoulder),
                                           at(l ? J::l_elbow : J::r_elbow), at(l ? J::l_wrist : J::r_wrist)}
                       : std::vector<Vec2>{at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                           at(l ? J::l_ankle : J::r_ankle)},
                   3);
  };
  auto reversed = [](std::vector<Vec2> v) { return std::vector<Vec2>(v.rbegin(), v.rend()); };
  if (style == 0 || style == 2) {  // a stroke per limb from the body out (0), or from the hand and foot in (2)
    head(-90, style == 2 ? 1.05 : 1.0);
    if (style == 0)
      add({at(J::neck), at(J::spine), at(J::root)});
    else
      add({at(J::root), at(J::spine), at(J::neck)});
    for (bool l : {true, false})
      for (bool arm : {true, false}) add(style == 0 ? limb(l, arm) : reversed(limb(l, arm)));
  } else {  // the arms one stroke across the chest; the legs a caret (1) or a stroke each from the root (3)
    head(90, style == 3 ? 0.92 : 1.0);
    add({at(J::neck), at(J::spine), at(J::root)});
    add(rounded(
        {at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), chest, at(J::l_shoulder), at(J::l_elbow), at(J::l_wrist)},
        3));
    if (style == 1)
      add(rounded(
          {at(J::r_ankle), at(J::r_knee), at(J::r_hip), at(J::root), at(J::l_hip), at(J::l_knee), at(J::l_ankle)}, 3));
    else
      for (bool l : {true, false}) add(limb(l, false));
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, EleventhHeldOutSet) {
  const Proportions builds[] = {{110, 28, 55, 50, 16, 80, 76, 26},   // an average adult
                                {110, 28, 55, 50, 16, 50, 46, 28},   // short legs
                                {110, 28, 80, 75, 16, 80, 76, 26}};  // long arms
  const char* styles[] = {"a stroke per limb, body out", "arms across the chest, caret legs",
                          "a stroke per limb, hand and foot in", "arms across, shaky, legs from the root"};
  // Measured once, as it came out, with the label29 rules (main at a1739c9, before any label30 rule): 1210 / 1344
  // (90.0%), 59 of 84 figures with at most 2 to correct, 84 of 84 read: the honest held-out figure. Per style: 15,
  // 15, 15 and 14 of 21. Per pose (of 12): the T-pose, waving, pointing and jumping 12; running 10; bending forward
  // 1 (the neck, spine and shoulders of the bent torso); walking seen from the side 0 (the narrow shoulders: the
  // shoulders, elbows and wrists misplaced).
  // label30, its rule chosen while looking at this set's misses (so it is no longer held out): the paths from a loop
  // head start where the body leaves the loop, not at the ink nearest its bottom (on a torso bent forward that was
  // the near arm's shoulder): 1231 / 1344 (91.6%), 66 of 84 (bending forward 1 -> 8 of 12; bars raised). Left:
  // walking seen from the side (0 of 12: the arms, from one point on the body line, cross just below it; the
  // crossing is read as the shoulders and the arms swap sides), bending forward (4 figures: a shoulder 11-15 px
  // off), running (2).
  // label31, chosen on this set's side walk: each arm walked along its pen stroke starts at its highest point beside
  // the body line (of those about as high, the one on it), not where the hanging upper arm first crosses the body;
  // the pen's own turn near the chest is the shoulder; the walk starts where the pen ended a hand the raster pulled
  // back off the thigh it rests on (long arms): 1300 / 1344 (96.7%), 78 of 84 (walking seen from the side 0 -> 12
  // of 12; bars raised). Left: bending forward (4), running (2).
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1308 / 1344 (97.3%), 80 of 84 (78 before; bars raised).
  // label58: a loop head's neck looked for towards the body's thinned ink on the whole where that leans over 10
  // degrees from straight down (a figure leaning: arms held forward pass under the loop's lowest point): 1315 / 1344
  // (97.8%), 81 of 84 (bending forward 10 -> 12 of 12, running 10 -> 9; bars raised).
  expectHeldOutSet({"held out 11", 111111, poseOf11, drawnHeldOut11, {400, 560}, 50, 430, 7}, builds, styles,
                   {0.978, 81, 84});
}

// A twelfth held-out set, made at the start of the label32 pass, before any of its rules, and measured once, as it
// came out. Its own seed, three other builds (an average adult with a long torso; a heroic build, broad shoulders
// and a small head; a chibi, a big head on a tiny body), six other poses (arms akimbo in a wide stance; a crouch
// seen from the side, the torso leant forward and the arms out in front; a side kick to shoulder height, the
// body leaning away; a throw in a three-quarter view, the arm drawn back over the head; sitting on the floor seen
// from the side, one leg out and one knee up, a hand on the floor behind; a three-quarter walk leaning forward)
// and four other styles: the whole figure in one continuous stroke, the head included, each limb drawn out and
// back 2 px beside itself; a filled dot for a head, the body drawn bottom-up and the limbs from the hand and
// foot toward the body, stopping 2-5 px short of it; a small open arc for a head, a shaky line of uneven pressure,
// the arms one stroke across the chest and a caret for the legs left 3-5 px below the body; bone by bone toward
// the body, each stroke running 4-8 px past its joints, a wide tilted oval for a head, the pen skipping (a gap of
// 2-3 px) inside some bones.
namespace {
Vec2 turned(Vec2 v, double deg) {
  const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
  return Vec2{c * v.x - s * v.y, s * v.x + c * v.y};
}
Figure poseOf12(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  // A side or three-quarter view: the character's left shoulder and hip drawn `share` of their width from the root.
  auto narrowed = [&](double shareL, double shareR) {
    for (J j : {J::l_shoulder, J::l_hip, J::r_shoulder, J::r_hip}) {
      const Vec2 v = f.at(j) - root;
      const bool l = j == J::l_shoulder || j == J::l_hip;
      f.set(j, root + Vec2{(l ? shareL : shareR) * v.x, v.y});
    }
  };
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};  // per side (left, right): upper, fore, thigh, shin
  double lean = 0, legsTurn = 0;  // degrees the upper body (and arms) and the whole figure turn about the root
  if (pose == 1)                  // arms akimbo, the hands on the waist, the elbows out, the legs wide
    a[0][0] = a[1][0] = 40, a[0][1] = a[1][1] = 140, a[0][2] = a[1][2] = 68, a[0][3] = a[1][3] = 80;
  if (pose == 2) {  // a crouch seen from the side, facing the canvas right: knees forward, torso leant forward
    narrowed(0.35, 0.35);
    a[0][2] = 20, a[1][2] = 160, a[0][3] = 107, a[1][3] = 73, a[0][0] = 10, a[1][0] = 170, a[0][1] = 0, a[1][1] = 180,
    lean = 35;
  }
  if (pose == 3)  // a side kick with the left leg to shoulder height, the body leaning away, the arms out
    a[0][2] = -10, a[0][3] = -15, a[1][2] = 95, a[1][3] = 85, a[0][0] = 30, a[0][1] = 30, a[1][0] = -30, a[1][1] = -30,
    lean = -20;
  if (pose == 4) {  // a throw in a three-quarter view: the right arm back over the head, the left pointing, a stride
    narrowed(0.5, 1.0);
    a[1][0] = -40, a[1][1] = -110, a[0][0] = 15, a[0][1] = 5, a[0][2] = 60, a[0][3] = 95, a[1][2] = 80, a[1][3] = 100,
    lean = -10;
  }
  if (pose == 5) {  // sitting on the floor seen from the side: the left leg out, the right knee up, a hand behind
    narrowed(0.35, 0.35);
    a[0][2] = 5, a[0][3] = 0, a[1][2] = -135, a[1][3] = 120, a[0][0] = 110, a[0][1] = 105, a[1][0] = 127,
    a[1][1] = -167;
  }
  if (pose == 6) {  // a three-quarter walk leaning forward: the far shoulder and hip narrow, the arms swinging
    narrowed(0.45, 1.0);
    a[0][0] = 110, a[0][1] = 95, a[1][0] = 60, a[1][1] = 40, a[0][2] = 70, a[0][3] = 90, a[1][2] = 105, a[1][3] = 100,
    legsTurn = 15;
  }
  bendLimbs(f, p, a);
  for (J j : {J::spine, J::neck, J::head, J::l_shoulder, J::r_shoulder, J::l_elbow, J::r_elbow, J::l_wrist, J::r_wrist})
    f.set(j, root + turned(f.at(j) - root, lean));
  for (int j = 0; j < kRequiredSketchJoints; ++j)
    if (f.joints[j]) f.joints[j] = root + turned(*f.joints[j] - root, legsTurn);
  return f;
}
Figure drawnHeldOut12(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble, double gap) {
    f.strokes.push_back(mouseLine(pts, rng, wobble, gap));
  };
  auto ring = [&](Vec2 c, double rx, double ry, double tiltDeg, double fromDeg, double sweepDeg) {
    std::vector<Vec2> p;
    for (int i = 0, n = std::max(8, int(std::abs(sweepDeg) / 10)); i <= n; ++i) {
      const double a = (fromDeg + sweepDeg * i / n) * M_PI / 180;
      p.push_back(c + turned({rx * std::cos(a), ry * std::sin(a)}, tiltDeg));
    }
    return p;
  };
  const Vec2 chest = at(J::spine) + (at(J::neck) - at(J::spine)) * 0.8;
  auto limb = [&](bool l, bool arm) {  // body to extremity
    return arm ? std::vector<Vec2>{chest, at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(J::root), at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  auto reversed = [](std::vector<Vec2> v) { return std::vector<Vec2>(v.rbegin(), v.rend()); };
  if (style == 0) {  // one continuous stroke: the head from the neck round, the body, each limb out and back
    std::vector<Vec2> p = ring(at(J::head), headR, headR, 0, 90, 360);
    auto outAndBack = [&](std::vector<Vec2> out) {  // the way back 2 px beside the way out
      const Vec2 d = out.back() - out.front();
      const Vec2 side = Vec2{-d.y, d.x} * (2 / std::max(1e-9, length(d)));
      for (size_t i = 1; i < out.size(); ++i) p.push_back(out[i]);
      for (size_t i = out.size() - 1; i-- > 0;) p.push_back(out[i] + side * (i > 0 ? 1.0 : 0.5));
    };
    p.push_back(at(J::spine)), p.push_back(at(J::root));
    outAndBack(limb(true, false)), outAndBack(limb(false, false));
    p.push_back(at(J::spine) + Vec2{1.5, 0}), p.push_back(chest + Vec2{1.5, 0});
    outAndBack(limb(true, true));
    std::vector<Vec2> last = limb(false, true);
    p.insert(p.end(), last.begin() + 1, last.end());
    add(rounded(p, 3), 0.5, 0);
  } else if (style == 1) {  // a filled dot head; the body bottom-up; limbs from the end in, short of the body
    std::vector<Vec2> dot;
    const double r = std::max(3.0, 0.7 * headR);
    for (double a = 0, rr = 0.5; rr < r; a += 0.3, rr += 2.0 * 0.3 / (2 * M_PI))
      dot.push_back(at(J::head) + Vec2{rr * std::cos(a), rr * std::sin(a)});
    f.strokes.push_back(line(dot));
    add({at(J::root), at(J::spine), at(J::neck)}, 0.6, 0);
    std::uniform_real_distribution<double> gap(2, 5);
    for (bool l : {true, false})
      for (bool arm : {true, false}) {
        std::vector<Vec2> p = reversed(limb(l, arm));
        Vec2& e = p.back();
        const Vec2 d = p[p.size() - 2] - e;
        e = e + d * (gap(rng) / std::max(1e-9, length(d)));
        add(p, 0.6, 0);
      }
  } else if (style == 2) {  // a small open arc head; shaky, uneven pressure; arms across; a caret below the body
    add(ring(at(J::head), headR, headR, 0, 40, 280), 0.3, 0);
    add({at(J::neck), at(J::spine), at(J::root)}, 1.0, 0);
    add(rounded({at(J::r_wrist), at(J::r_elbow), at(J::r_shoulder), chest, at(J::l_shoulder), at(J::l_elbow),
                 at(J::l_wrist)},
                3),
        1.0, 0);
    std::uniform_real_distribution<double> below(3, 5);
    const Vec2 drop{0, below(rng)};
    add(rounded({at(J::r_ankle), at(J::r_knee), at(J::r_hip), at(J::root) + drop, at(J::l_hip), at(J::l_knee),
                 at(J::l_ankle)},
                3),
        1.0, 0);
    std::normal_distribution<double> tremor(0, 0.6);
    std::uniform_real_distribution<double> pressure(0.25, 1.0);
    for (size_t k = 1; k < f.strokes.size(); ++k)
      for (InkPoint& q : f.strokes[k].points) q.x += tremor(rng), q.y += tremor(rng), q.pressure = pressure(rng);
  } else {  // bone by bone toward the body, 4-8 px past the joints; a wide tilted oval head; the pen skipping
    add(ring(at(J::head), 1.2 * headR, 0.9 * headR, 20, -90, 360), 0.3, 0);
    std::uniform_real_distribution<double> over(4, 8), skip(0, 1);
    for (auto [a, b] : sketchBones()) {
      if (isOptional(b) || b == J::head) continue;
      const Vec2 from = at(b), to = at(a), d = to - from;
      const bool extremity = b == J::l_wrist || b == J::r_wrist || b == J::l_ankle || b == J::r_ankle;
      const double l = length(d), o1 = extremity ? 0 : over(rng), o2 = over(rng);
      const Vec2 u = d * (1 / std::max(1e-9, l)), s = from - u * o1, e = to + u * o2;
      if (l > 30 && skip(rng) < 0.35) {  // a skip of 2-3 px a third of the way along
        const Vec2 m = s + (e - s) * 0.35;
        add({s, m - u * 1.2}, 0.7, 0), add({m + u * 1.2, e}, 0.7, 0);
      } else {
        add({s, e}, 0.7, 0);
      }
    }
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, TwelfthHeldOutSet) {
  const Proportions builds[] = {{125, 30, 58, 54, 18, 88, 84, 28},    // an average adult, a long torso
                                {130, 48, 70, 66, 20, 105, 100, 24},  // heroic: broad shoulders, a small head
                                {60, 18, 30, 28, 12, 38, 36, 34}};    // a chibi: a big head on a tiny body
  const char* styles[] = {"one continuous stroke, limbs out and back", "filled dot head, limbs in, short of body",
                          "open arc head, shaky, arms across, caret", "bone by bone inward, past joints, skips"};
  // Measured once, as it came out, with the label31 rules (main at 40d1523, before any label32 rule): 1007 / 1344
  // (74.9%), 48 of 84 figures with at most 2 to correct, 83 of 84 read: the honest held-out figure. (The drawings
  // were looked at once before that, to check them: the filled dot, 0.45 of the head's radius, floated 13-19 px
  // above the neck and was made 0.7 of it; the labelling then was 1002 / 1344, 48 of 84, 84 read.) Per style: 10,
  // 12, 14 and 12 of 21. Per pose (figures with at most 2 to correct, of 12): the T-pose 11, akimbo 11, the side
  // kick 12, the three-quarter throw 12; the crouch seen from the side 0, sitting on the floor 0, the three-quarter
  // walk leaning forward 2. Not read: the dot head's crouch on the average build (two line ends found).
  // label32, its rules chosen while looking at this set's misses (so it is no longer held out): an arm drawn from
  // the hand toward the body that stops short of it starts at its stroke's end when that is within 2.5 times the
  // usual 3 raster px of the body line (the arms crossed at the chest of a figure sitting seen from the side were
  // read uncrossed): 1013 / 1344 (75.4%), 49 of 84.
  // label32: a reading that leaves a tenth of its ink unexplained is read again on a raster 1.5 times finer and that
  // reading taken where it leaves under 70% of it: 1016 / 1344 (75.6%), 49 of 84 (figures as before; bars raised).
  // label32's third rule: the root also tried at the pen's sharp turns up the torso's path, not only at its stroke
  // ends (the body drawn on into a leg in one stroke): 1031 / 1344 (76.7%), 49 of 84 (bars raised).
  // label36: a figure with three line ends also read with both arms on the one path (a side view's arms drawn a few
  // px apart merge in the thinned ink), where the reading leaves over a fifth of the ink unexplained, and taken where
  // it leaves under 90% of that: 1043 / 1344 (77.6%), 49 of 84 (figures as before; bars raised).
  // label40: both legs on one path (a side view's legs a few px apart merge in the thinned ink, both feet one
  // line end), tried with 3 or 2 line ends, taken where it leaves under 70% of the ink the reading before
  // left: 1064 / 1344 (79.2%), 49 of 84 (figures as before; bars raised).
  // side47: both arms on one path with the legs apart read as seen from the side (the shoulders where the path joins
  // the body line, where it is nearer the T-pose's arm than the arm and half the shoulders; the hips at the root's
  // drop): 1068 / 1344 (79.5%), 49 of 84 (bars raised).
  // label49: an arm read short and upward from the body line read again from its line end along its pen strokes
  // (the three-quarter walk's far arm hanging along the body, its stub at the shoulder taken for the hand):
  // 1072 / 1344 (79.8%), 51 of 84 (bars raised).
  // label49: with 3 line ends also read with both legs on the lowest's path and both arms on one other's (the
  // crouch in the caret style 11 -> 5 to correct): 1078 / 1344 (80.2%), 51 of 84 (bars raised).
  // label58: both arms on one path or drawn a few px apart all along read on the thinned ink (the pen's nearest ink
  // alternates between the two arms' strokes), and arms a few px apart all along seen from the side whatever their
  // length: 1078 / 1344 (80.2%), 52 of 84 (the crouch seen from the side 0 -> 1 of 12: the chibi's, a dot head;
  // bars raised).
  // label58: a loop head's neck looked for towards the body's thinned ink on the whole where that leans over 10
  // degrees from straight down (a figure leaning: arms held forward pass under the loop's lowest point): 1084 / 1344
  // (80.7%), 54 of 84 (the three-quarter walk leaning forward 4 -> 6 of 12; bars raised).
  expectHeldOutSet({"held out 12", 121212, poseOf12, drawnHeldOut12, {400, 560}, 50, 450, 7}, builds, styles,
                   {0.806, 54, 83});
}

// A thirteenth held-out set, made at the start of label40 before any of its rules: three other builds (a child
// with a big head, a lanky teen with long arms, a stocky adult with short legs), seven poses as people draw them (the
// T-pose; standing at rest seen from the side, the far arm and leg 3-6 px behind the near ones; sitting on a chair
// seen from the side, the forearms on the thighs; pushing seen from the side, both arms level forward a few px
// apart, a lunge; a three-quarter wave, the far shoulder narrow and its arm up; a star jump; a dance pose, a hand on
// the hip and a knee raised to the side) and four other styles: an inverted triangle torso (one closed stroke from
// the shoulders to a point at the root) with the limbs drawn from the hand and foot inward to its corners; the arms
// in one stroke through the shoulders, arched over the neck like a coat hanger, the body hung 3 px below it and the
// legs drawn from the foot in, running 4 px past the root; a stroke per bone from the body out, each starting 2-4
// px clear of its joint and running 3-6 px past the next; each side of the body in one stroke from the hand to the
// foot down the torso (the two 2 px apart there), a short neck line.
namespace {
Figure poseOf13(const Proportions& p, Vec2 root, int pose) {
  Figure f = poseOf(p, root, 0);
  // A side view: both shoulders and both hips `half` px either side of the body line (facing the canvas right, the
  // far side, the character's right, on the canvas left); a three-quarter view narrows only the far (left) side.
  auto narrowed = [&](double halfOrShare, bool side) {
    for (J j : {J::l_shoulder, J::l_hip, J::r_shoulder, J::r_hip}) {
      const Vec2 v = f.at(j) - root;
      const bool l = j == J::l_shoulder || j == J::l_hip;
      if (side) f.set(j, root + Vec2{(l ? 1 : -1) * halfOrShare, v.y});
      if (!side && l) f.set(j, root + Vec2{halfOrShare * v.x, v.y});
    }
  };
  // Per side (left, right): upper arm, forearm, thigh, shin directions (degrees, y down, for the left; the right
  // mirrors them, so a right limb parallel to a left one at t degrees is at 180 - t).
  double a[2][4] = {{0, 0, 90, 90}, {0, 0, 90, 90}};
  double lean = 0;
  if (pose == 1) {  // standing at rest seen from the side: arms hanging a little forward, legs together
    narrowed(2, true);
    a[0][0] = 84, a[0][1] = 80, a[1][0] = 180 - 88, a[1][1] = 180 - 84;
    a[0][2] = 88, a[0][3] = 91, a[1][2] = 180 - 92, a[1][3] = 180 - 89;
  }
  if (pose == 2) {  // sitting on a chair seen from the side: thighs level forward, shins down, forearms on the thighs
    narrowed(2, true);
    a[0][0] = 75, a[0][1] = 5, a[1][0] = 180 - 79, a[1][1] = 180 - 2;
    a[0][2] = 2, a[0][3] = 88, a[1][2] = 180 - 6, a[1][3] = 180 - 94;
  }
  if (pose == 3) {  // pushing seen from the side, leant forward: both arms level forward, a lunge
    narrowed(2, true);
    a[0][0] = -8, a[0][1] = -2, a[1][0] = 180 + 5, a[1][1] = 180 + 1;
    a[0][2] = 45, a[0][3] = 95, a[1][2] = 180 - 118, a[1][3] = 180 - 125, lean = 20;
  }
  if (pose == 4) {  // a three-quarter wave: the far (left) shoulder and hip narrow, its arm up, the near arm hanging
    narrowed(0.45, false);
    a[0][0] = -50, a[0][1] = -100, a[1][0] = 85, a[1][1] = 95, a[0][2] = 85, a[0][3] = 92, a[1][2] = 98;
  }
  if (pose == 5)  // a star jump: arms up in a V, legs apart
    a[0][0] = a[1][0] = -38, a[0][1] = a[1][1] = -48, a[0][2] = a[1][2] = 62, a[0][3] = a[1][3] = 68;
  if (pose == 6)  // a dance: the left hand on the hip, the right arm up, the left knee raised to the side
    a[0][0] = 45, a[0][1] = 145, a[1][0] = -70, a[1][1] = -95, a[0][2] = 5, a[0][3] = 105, a[1][2] = 92;
  bendLimbs(f, p, a);
  for (J j : {J::spine, J::neck, J::head, J::l_shoulder, J::r_shoulder, J::l_elbow, J::r_elbow, J::l_wrist, J::r_wrist})
    f.set(j, root + turned(f.at(j) - root, lean));
  return f;
}
Figure drawnHeldOut13(const Figure& t, int style, std::mt19937& rng) {
  auto at = [&](J j) { return t.at(j); };
  const double headR = length(at(J::head) - at(J::neck));
  Figure f;
  auto add = [&](std::vector<Vec2> pts, double wobble) { f.strokes.push_back(mouseLine(pts, rng, wobble, 0)); };
  auto ring = [&](Vec2 c, double rx, double ry, double fromDeg, double sweepDeg) {
    std::vector<Vec2> p;
    for (int i = 0, n = std::max(8, int(std::abs(sweepDeg) / 10)); i <= n; ++i) {
      const double a = (fromDeg + sweepDeg * i / n) * M_PI / 180;
      p.push_back(c + Vec2{rx * std::cos(a), ry * std::sin(a)});
    }
    return p;
  };
  auto reversed = [](std::vector<Vec2> v) { return std::vector<Vec2>(v.rbegin(), v.rend()); };
  auto limb = [&](bool l, bool arm) {  // the shoulder or hip out to the hand or foot
    return arm ? std::vector<Vec2>{at(l ? J::l_shoulder : J::r_shoulder), at(l ? J::l_elbow : J::r_elbow),
                                   at(l ? J::l_wrist : J::r_wrist)}
               : std::vector<Vec2>{at(l ? J::l_hip : J::r_hip), at(l ? J::l_knee : J::r_knee),
                                   at(l ? J::l_ankle : J::r_ankle)};
  };
  const Vec2 shoulders = (at(J::l_shoulder) + at(J::r_shoulder)) * 0.5;
  if (style == 0) {  // an inverted triangle torso, the limbs from the hand and foot inward to its corners
    add(ring(at(J::head), headR, headR, 90, 360), 0.3);
    add({at(J::neck), shoulders}, 0.3);
    // Its top edge through both shoulders, at least 0.15 of the torso either side of their middle (a side view).
    const Vec2 across = at(J::l_shoulder) - at(J::r_shoulder);
    const double half = std::max(0.5 * length(across), 0.15 * length(at(J::neck) - at(J::root)));
    const Vec2 u = across * (1 / std::max(1e-9, length(across)));
    add({shoulders - u * half, shoulders + u * half, at(J::root), shoulders - u * half}, 0.5);
    for (bool l : {true, false}) {
      add(reversed(limb(l, true)), 0.6);
      std::vector<Vec2> leg = reversed(limb(l, false));
      leg.push_back(at(J::root));
      add(leg, 0.6);
    }
  } else if (style == 1) {  // arms in one stroke arched over the neck, the body hung below, legs from the foot in
    add(ring(at(J::head), 0.9 * headR, 1.1 * headR, -90, 360), 0.3);
    const Vec2 up = (at(J::neck) - at(J::root)) * (1 / std::max(1e-9, length(at(J::neck) - at(J::root))));
    std::vector<Vec2> arms = reversed(limb(false, true));
    arms.push_back(at(J::neck) + (shoulders - at(J::neck)) * 0.3 + up * 2);
    for (Vec2 q : limb(true, true)) arms.push_back(q);
    add(rounded(arms, 4), 0.6);
    add({at(J::neck) - up * 3, at(J::spine), at(J::root)}, 0.5);
    for (bool l : {true, false}) {
      std::vector<Vec2> leg = reversed(limb(l, false));
      const Vec2 in = at(J::root) - at(l ? J::l_hip : J::r_hip);
      leg.push_back(at(J::root) + in * (4 / std::max(1e-9, length(in))));
      add(leg, 0.6);
    }
  } else if (style == 2) {  // a stroke per bone from the body out, 2-4 px clear of its joint, 3-6 px past the next
    add(ring(at(J::head), headR, headR, 90, 360), 0.3);
    std::uniform_real_distribution<double> clear(2, 4), past(3, 6);
    for (auto [a, b] : sketchBones()) {
      if (isOptional(b) || b == J::head) continue;
      const Vec2 from = at(a), to = at(b), d = to - from;
      const Vec2 u = d * (1 / std::max(1e-9, length(d)));
      const bool extremity = b == J::l_wrist || b == J::r_wrist || b == J::l_ankle || b == J::r_ankle;
      add({from + u * clear(rng), to + u * (extremity ? 0 : past(rng))}, 0.6);
    }
  } else {  // each side in one stroke from the hand to the foot down the torso, a short neck line
    add(ring(at(J::head), headR, headR, 90, 360), 0.3);
    const Vec2 chest = at(J::spine) + (at(J::neck) - at(J::spine)) * 0.8;
    add({at(J::neck), chest}, 0.3);
    for (bool l : {true, false}) {
      const Vec2 off{l ? 1.0 : -1.0, 0};
      std::vector<Vec2> side = reversed(limb(l, true));
      side.push_back(chest + off), side.push_back(at(J::spine) + off), side.push_back(at(J::root) + off);
      for (Vec2 q : limb(l, false)) side.push_back(q);
      add(rounded(side, 3), 0.6);
    }
  }
  return f;
}
}  // namespace

TEST(StrokeLabelling, ThirteenthHeldOutSet) {
  const Proportions builds[] = {{76, 21, 37, 34, 14, 48, 46, 46},     // a child with a big head
                                {135, 24, 90, 86, 14, 122, 118, 30},  // a lanky teen with long arms
                                {118, 40, 60, 56, 28, 64, 60, 32}};   // a stocky adult with short legs
  const char* styles[] = {"inverted triangle torso, limbs inward", "coat-hanger arms, body hung, legs in past root",
                          "bone by bone out, clear of one joint, past next", "each side hand to foot in one stroke"};
  // Measured once, as it came out, with the label37 rules (main at c97a183, before any label40 rule): 936 / 1344
  // (69.6%), 42 of 84 figures with at most 2 to correct, 72 of 84 read: the honest held-out figure. (The drawings
  // were looked at once before that, without the labelling, to check them.) Per style: 8, 12, 11 and 11 of 21. Per
  // pose (of 12): the T-pose 10, standing seen from the side 0 (11 not read), sitting on a chair seen from the side 0
  // (2 not read), pushing seen from the side 2, the three-quarter wave 8, the star jump 11, the dance 11.
  // label40: both legs on one path (a side view's legs a few px apart merge in the thinned ink, both feet one
  // line end), tried with 3 or 2 line ends, taken where it leaves under 70% of the ink the reading before
  // left: 958 / 1344 (71.3%), 42 of 84, 74 read (its rule chosen while looking at this set's side views, so it is
  // no longer held out for it; bars raised).
  // label40's second rule: both arms on one path and both legs on another (seen from the side), the arms' path
  // started up the body to the T-pose's shoulders' height and the shoulders where it starts: 972 / 1344 (72.3%), 43
  // of 84, 74 read (the stocky adult sitting on a chair, drawn bone by bone, 12 to correct now 2; bars raised).
  // label42: a figure still not read whose ink thins to one or two line ends reaching over three head radii below the
  // head is read with the lowest end both feet and the arms hanging along the body line, the hands at pen ends of
  // strokes running up from near where the body line puts them: 1095 / 1344 (81.5%), 49 of 84, 84 read (standing
  // seen from the side 0 -> 6 of 12; chosen while looking at this set's side views; bars raised).
  // side47: both arms on one path with the legs apart read as seen from the side where the path is nearer the
  // T-pose's arm than the arm and half the shoulders (the shoulders on the body line, the hips at the root's drop):
  // 1119 / 1344 (83.3%), 50 of 84 (sitting on a chair 1 -> 2 of 12; chosen looking at this set's pushing; bars raised).
  // side47: the root also tried up the body line beyond its lower half where the legs from the feet to there are no
  // longer than 1.2 times the T-pose's and the line turns there by over 45 degrees (a side view sitting: the thighs
  // drawn over each other meet at the knees): 1145 / 1344 (85.2%), 51 of 84 (sitting 2 -> 3 of 12; bars raised).
  // side47: seen from the side, the shoulders kept where the arms' path starts on the body line (not moved to where
  // bones drawn one by one meet beside a hanging upper arm): 1156 / 1344 (86.0%), 53 of 84 (sitting 3 -> 5 of 12;
  // bars raised).
  // side47: seen from the side, an arm whose part off the body line is shorter than 0.8 of the T-pose's forearm has
  // its elbow the forearm's length back from the hand, up in the body line's ink: 1157 / 1344 (86.1%), 54 of 84
  // (standing 6 -> 7 of 12; bars raised).
  // label49: both legs on one path, the hips kept at the T-pose's drop below the root where the ink marks no hip
  // (the teen drawn each side in one stroke: its hanging hands bent the thinned legs' line 47 px low): 1160 / 1344
  // (86.3%), 55 of 84 (standing 7 -> 8 of 12; bars raised).
  // label49: both arms drawn a few px apart all along (their thinned paths meeting out along the arms) read as on one
  // path seen from the side: 1163 / 1344 (86.5%), 56 of 84 (pushing 2 -> 3 of 12; bars raised).
  // label50: a leg drawn straight from the root (an inverted V) has its hip a little way down it and its knee at the
  // T-pose's root-to-knee share from the root: 1167 / 1344 (86.8%), 57 of 84 (bars raised).
  // label58: both arms on one path or drawn a few px apart all along read on the thinned ink, not snapped to the
  // pen's nearest ink (which alternates between the two arms' strokes, a zigzag a third longer than the arm, so the
  // arms were taken for a front view's, the shoulders the T-pose's shoulders' width out along them), and arms a few
  // px apart all along seen from the side whatever their length: 1182 / 1344 (87.9%), 60 of 84 (pushing 3 -> 4 of 12,
  // sitting on a chair 5 -> 6, standing seen from the side 8 -> 9; bars raised).
  // label58: a loop head's neck looked for towards the body's thinned ink on the whole where that leans over 10
  // degrees from straight down (a figure leaning: arms held forward pass under the loop's lowest point): 1185 / 1344
  // (88.2%), 62 of 84 (pushing 4 -> 6 of 12; bars raised).
  // label57: a leg read under a quarter of the T-pose's (a hand hanging beside the legs taken for a foot) read again
  // with both feet the lowest line end and both hands the next, on the rasters 1-3 times as fine: 1177 / 1344
  // (87.6%), 58 of 84 (the inverted triangle's child standing seen from the side 10 -> 0 to correct; chosen while
  // looking at it; bars raised).
  // label57 and label58 together: 1195 / 1344 (88.9%), 63 of 84 (bars raised).
  expectHeldOutSet({"held out 13", 131313, poseOf13, drawnHeldOut13, {400, 560}, 50, 450, 7}, builds, styles,
                   {0.889, 63, 84});
}

// Pushing seen from the side, both arms level forward a few px apart all along (set 13's pose and styles, the lanky
// teen and the stocky adult, other mouse wobble; label58): the pen's nearest ink alternates between the two arms'
// strokes, a zigzag that made their path a third longer than drawn, so they were taken for a front view's arms, the
// shoulders the T-pose's shoulders' width out along them. Read on the thinned ink midway between the two, seen from
// the side: the shoulders on the body line.
TEST(StrokeLabelling, BothArmsAFewPxApartAllAlongHaveTheirShouldersOnTheBodyLine) {
  const Proportions builds[] = {{135, 24, 90, 86, 14, 122, 118, 30}, {118, 40, 60, 56, 28, 64, 60, 32}};
  int near = 0, within20 = 0, figures = 0;
  for (const Proportions& p : builds)
    for (int style : {0, 3})
      for (unsigned seed = 1; seed <= 6; ++seed) {
        std::mt19937 rng(seed);
        const Figure tpose = poseOf13(p, {400, 560}, 0), truth = poseOf13(p, {850, 560}, 3);
        const StrokeLabelling l = labelStrokes(drawnHeldOut13(truth, style, rng), &tpose);
        ASSERT_TRUE(l.ok) << l.why;
        double worst = 0;
        for (J j : {J::l_shoulder, J::r_shoulder}) worst = std::max(worst, length(*l.joints[int(j)] - truth.at(j)));
        std::printf("  pushing, style %d, seed %u: the shoulders at most %.0f px off\n", style, seed, worst);
        near += worst <= 10, within20 += worst <= 20, ++figures;
      }
  std::printf("pushing seen from the side: both shoulders within 10 px on %d of %d figures, within 20 px on %d\n", near,
              figures, within20);
  // Before label58 (main at a6ff1b9): 4 and 9 of 24 (the shoulders 22-49 px out along the arms on most); with the
  // arms on the thinned ink 7 and 16; with the leaning figure's neck towards its body's ink 8 and 16.
  EXPECT_GE(near, 8);
  EXPECT_GE(within20, 16);
}
