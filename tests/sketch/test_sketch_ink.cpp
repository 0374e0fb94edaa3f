#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sketch/edit_history.h"
#include "sketch/ink.h"

using namespace ms;

namespace {
std::vector<InkPoint> noisyLine(int n, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, noise);
  std::vector<InkPoint> p;
  for (int i = 0; i < n; ++i) p.push_back({i * 2.0, 100 + g(rng), i * 0.005, 0.5, 0, 0});
  return p;
}
double roughness(const std::vector<InkPoint>& p) {  // mean |second difference| of y
  double s = 0;
  for (size_t i = 2; i < p.size(); ++i) s += std::abs(p[i].y - 2 * p[i - 1].y + p[i - 2].y);
  return s / (p.size() - 2);
}
}  // namespace

TEST(InkSmoothing, InvalidAndEdgeInputs) {
  EXPECT_TRUE(smoothStroke({}, 0.5).empty());
  auto one = smoothStroke({{3, 4, 0, 0.2}}, 0.9);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].x, 3);
  // Strength outside 0..1 is clamped, never producing NaN.
  for (double s : {-3.0, 7.0})
    for (const auto& p : smoothStroke(noisyLine(50, 2, 1), s)) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  EXPECT_TRUE(std::isinf(distanceToPolyline({}, {0, 0})));
}

TEST(InkSmoothing, StrengthZeroIsRawAndMoreStrengthIsSmoother) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    auto raw = noisyLine(200, 3, seed);
    auto none = smoothStroke(raw, 0);
    for (size_t i = 0; i < raw.size(); ++i) EXPECT_DOUBLE_EQ(none[i].y, raw[i].y);
    double r0 = roughness(raw), r5 = roughness(smoothStroke(raw, 0.5)), r9 = roughness(smoothStroke(raw, 0.9));
    EXPECT_LT(r5, r0 * 0.8) << seed;
    EXPECT_LT(r9, r5) << seed;
    // Ends stay where the pen touched down and lifted; time and pressure pass through.
    auto sm = smoothStroke(raw, 0.9);
    EXPECT_DOUBLE_EQ(sm.front().x, raw.front().x);
    EXPECT_DOUBLE_EQ(sm.back().y, raw.back().y);
    for (size_t i = 0; i < raw.size(); ++i) {
      EXPECT_EQ(sm[i].t, raw[i].t);
      EXPECT_EQ(sm[i].pressure, raw[i].pressure);
    }
  }
}

TEST(InkSmoothing, FastMovesAreFollowedCloserThanSlowOnes) {
  InkSmoother slow, fast;
  slow.strength = fast.strength = 0.8;
  slow.add({0, 0}), fast.add({0, 0});
  InkPoint a = slow.add({4, 0}), b = fast.add({60, 0});
  EXPECT_LT(a.x / 4, b.x / 60);
}

TEST(InkGeometry, WidthThinningDistanceAndHits) {
  EXPECT_LT(inkWidth(0, 4), inkWidth(0.5, 4));
  EXPECT_DOUBLE_EQ(inkWidth(1, 4), 4);
  EXPECT_DOUBLE_EQ(inkWidth(3, 4), 4);
  auto raw = noisyLine(500, 0.1, 3);
  auto thin = thinStroke(raw, 10);
  EXPECT_LT(thin.size(), raw.size() / 3);
  EXPECT_DOUBLE_EQ(thin.back().x, raw.back().x);
  for (size_t i = 2; i + 1 < thin.size(); ++i)
    EXPECT_GE(std::hypot(thin[i].x - thin[i - 1].x, thin[i].y - thin[i - 1].y), 10);
  std::vector<InkPoint> sq = {{0, 0}, {10, 0}, {10, 10}};
  EXPECT_DOUBLE_EQ(strokeLength(sq), 20);
  EXPECT_NEAR(distanceToPolyline(sq, {5, 3}), 3, 1e-12);
  EXPECT_NEAR(distanceToPolyline(sq, {13, 5}), 3, 1e-12);
  Figure f;
  f.strokes = {{sq, ""}, {{{100, 100}, {110, 100}}, ""}};
  EXPECT_EQ(strokesNear(f, {5, 1}, 2), std::vector<int>{0});
  EXPECT_EQ(strokesNear(f, {105, 104}, 5), std::vector<int>{1});
  EXPECT_TRUE(strokesNear(f, {50, 50}, 5).empty());
}

TEST(EditHistory, UndoRedoRestoreEveryStateExactly) {
  std::mt19937 rng(7);
  SketchDocument doc;
  EditHistory h;
  std::vector<std::string> states{serializeSketch(doc)};
  for (int i = 0; i < 40; ++i) {
    h.record("Draw stroke", doc);
    doc.initial.strokes.push_back({noisyLine(1 + rng() % 20, 1, i), ""});
    if (i % 5 == 0) doc.tpose.set(SketchJoint::l_wrist, {double(i), 2.0 * i});
    states.push_back(serializeSketch(doc));
  }
  for (int i = 40; i > 0; --i) {
    ASSERT_TRUE(h.undo(doc));
    EXPECT_EQ(serializeSketch(doc), states[i - 1]) << i;
  }
  EXPECT_FALSE(h.undo(doc));
  for (int i = 1; i <= 40; ++i) {
    ASSERT_TRUE(h.redo(doc));
    EXPECT_EQ(serializeSketch(doc), states[i]);
  }
  EXPECT_FALSE(h.redo(doc));
  // A new edit after undo drops the redo branch.
  h.undo(doc);
  h.record("Place joint", doc);
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.undoLabel(), "Place joint");
}

TEST(EditHistory, KeepsAtMostLimitEntries) {
  EditHistory h;
  h.limit = 5;
  SketchDocument doc;
  for (int i = 0; i < 12; ++i) {
    h.record("edit " + std::to_string(i), doc);
    doc.canvasWidth += 1;
  }
  EXPECT_EQ(h.undoStack.size(), 5u);
  int n = 0;
  while (h.undo(doc)) ++n;
  EXPECT_EQ(n, 5);
  EXPECT_EQ(doc.canvasWidth, 1600 + 7);  // the oldest 7 edits can no longer be undone
}
