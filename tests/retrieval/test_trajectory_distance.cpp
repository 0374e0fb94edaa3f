#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "retrieval/trajectory_distance.h"

using namespace ms;

namespace {
// The paper's recursion, literally (exponential; small inputs only).
double tadRecursive(std::span<const TurningAngle> a, std::span<const TurningAngle> b, double eps) {
  if (a.empty() && b.empty()) return 0;
  if (b.empty()) return double(a.size());
  if (a.empty()) return double(b.size());
  double c = std::abs(a[0].sin - b[0].sin) + std::abs(a[0].cos - b[0].cos) < eps ? 0 : 1;
  return c + std::min({tadRecursive(a, b.subspan(1), eps), tadRecursive(a.subspan(1), b, eps),
                       tadRecursive(a.subspan(1), b.subspan(1), eps)});
}
std::vector<Vec2> randomWalk(std::mt19937& rng, int n) {
  std::normal_distribution<double> d(0, 10);
  std::vector<Vec2> p{{0, 0}};
  for (int i = 1; i < n; ++i) p.push_back(p.back() + Vec2{d(rng), d(rng)});
  return p;
}
}  // namespace

// Invalid / degenerate inputs: empty sequences, repeated points.
TEST(TurningAngle, DegenerateInputs) {
  std::vector<TurningAngle> none, three(3);
  EXPECT_EQ(turningAngleDistance(none, none, 0.5), 0);
  EXPECT_EQ(turningAngleDistance(three, none, 0.5), 3);  // n = 0: m
  EXPECT_EQ(turningAngleDistance(none, three, 0.5), 3);  // m = 0: n
  EXPECT_EQ(turningAngleSimilarity(none, none, 0.5), 1);
  std::vector<Vec2> still{{1, 1}, {1, 1}, {1, 1}};
  EXPECT_TRUE(turningAngles(still).empty());  // no direction between equal points
  EXPECT_TRUE(medianFilter(std::vector<Vec2>{}, 5).empty());
  EXPECT_TRUE(resampleByArcLength(std::vector<Vec2>{}, 5).empty());
}

TEST(TurningAngle, AnglesOfALine) {
  std::vector<Vec2> p{{0, 0}, {3, 4}, {6, 8}};
  auto t = turningAngles(p);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0].sin, 0.8, 1e-12);  // sin = dy / L
  EXPECT_NEAR(t[0].cos, 0.6, 1e-12);  // cos = dx / L
}

// TAD of a line with itself is 0 and its similarity 1, for any line.
TEST(TurningAngle, LineWithItself) {
  std::mt19937 rng(5);
  for (int i = 0; i < 50; ++i) {
    auto p = randomWalk(rng, 5 + i);
    auto t = turningAngles(p);
    EXPECT_EQ(turningAngleDistance(t, t, 0.01), 0);
    EXPECT_EQ(turningAngleSimilarity(t, t, 0.01), 1);
  }
}

// The dynamic programme equals the paper's recursion.
TEST(TurningAngle, DynamicProgrammeEqualsRecursion) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> len(0, 7);
  for (int i = 0; i < 200; ++i) {
    auto a = turningAngles(randomWalk(rng, len(rng) + 1)), b = turningAngles(randomWalk(rng, len(rng) + 1));
    for (double eps : {0.3, 0.8, 1.5})
      EXPECT_EQ(turningAngleDistance(a, b, eps), tadRecursive(a, b, eps)) << i;
  }
}

// Similarity falls as a line is bent: a straight line against an L.
TEST(TurningAngle, BentLineIsLessSimilar) {
  std::vector<Vec2> line, bent;
  for (int i = 0; i <= 20; ++i) line.push_back({double(i), 0});
  for (int i = 0; i <= 10; ++i) bent.push_back({double(i), 0});
  for (int i = 1; i <= 10; ++i) bent.push_back({10, double(i)});
  double s = turningAngleSimilarity(turningAngles(line), turningAngles(bent), 0.5);
  EXPECT_NEAR(s, 0.5, 1e-12);  // half the steps turn by 90 degrees
}

TEST(MedianFilter, RemovesASpikeKeepsALine) {
  std::vector<Vec2> p;
  for (int i = 0; i < 11; ++i) p.push_back({double(i), 2.0 * i});
  auto same = medianFilter(p, 5);
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(length(same[i] - p[i]), 0, 1e-12);
  p[5].y += 100;  // window 6, 8, 110, 12, 14: the median ignores the spike
  auto f = medianFilter(p, 5);
  EXPECT_NEAR(f[5].y, 12, 1e-12);
}

TEST(Resample, EvenArcLength) {
  std::vector<Vec2> p{{0, 0}, {1, 0}, {10, 0}};
  auto r = resampleByArcLength(p, 11);
  ASSERT_EQ(r.size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(r[i].x, double(i), 1e-12);
  EXPECT_NEAR(pathLength(r), 10, 1e-12);
}
