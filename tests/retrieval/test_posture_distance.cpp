#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "motion/joint_roles.h"
#include "retrieval/posture_distance.h"
#include "retrieval/posture_kernel.h"

using namespace ms;

namespace {
std::array<Vec2, kPostureJoints> randomFigure(std::mt19937& rng) {
  std::normal_distribution<double> d(0, 40);
  std::array<Vec2, kPostureJoints> j;
  for (auto& p : j) p = {d(rng), d(rng)};
  return j;
}
std::array<double, 15> lengthsOf(const std::array<Vec2, kPostureJoints>& j) {
  std::array<double, 15> l;
  for (int b = 0; b < 15; ++b) l[b] = length(j[int(sketchBones()[b].second)] - j[int(sketchBones()[b].first)]);
  return l;
}
}  // namespace

TEST(PostureDistance, AngleDifferenceOnTheCircle) {
  EXPECT_NEAR(angleDifference(3.1, -3.1), 2 * std::numbers::pi - 6.2, 1e-12);
  EXPECT_NEAR(angleDifference(0.5, 0.2), 0.3, 1e-12);
  EXPECT_NEAR(angleDifference(0, std::numbers::pi), std::numbers::pi, 1e-12);
}

// Dist(P, P) = 0; Dist is unchanged by moving or uniformly scaling one
// figure together with its reference lengths; each term responds to its weight.
TEST(PostureDistance, Properties) {
  std::mt19937 rng(2);
  for (int i = 0; i < 100; ++i) {
    auto j = randomFigure(rng);
    auto ref = lengthsOf(j);
    for (double& l : ref) l *= 1.3;
    PostureFeatures a = postureFeatures(j, ref);
    EXPECT_NEAR(postureDistance(a, a, {}), 0, 1e-12);
    auto moved = j;
    auto refScaled = ref;
    for (auto& p : moved) p = p * 2.5 + Vec2{100, -40};
    for (double& l : refScaled) l *= 2.5;
    EXPECT_NEAR(postureDistance(postureFeatures(moved, refScaled), a, {}), 0, 1e-9);
    auto other = randomFigure(rng);
    PostureFeatures b = postureFeatures(other, ref);
    EXPECT_GT(postureDistance(a, b, {}), 0);
    EXPECT_NEAR(postureDistance(a, b, {0, 0, 0}), 0, 1e-12);
    double full = postureDistance(a, b, {1, 1, 1});
    double parts =
        postureDistance(a, b, {1, 0, 0}) + postureDistance(a, b, {0, 1, 0}) + postureDistance(a, b, {0, 0, 1});
    EXPECT_NEAR(full, parts, 1e-9);
  }
}

// Bone angles are measured against +Y: a bone pointing up has angle 0.
TEST(PostureDistance, BoneAngleAgainstY) {
  std::array<Vec2, kPostureJoints> j{};
  for (int i = 0; i < kPostureJoints; ++i) j[i] = {0, double(i + 1)};
  j[0] = {0, 0};
  j[int(SketchJoint::spine)] = {0, 10};
  std::array<double, 15> ref;
  ref.fill(1);
  auto f = postureFeatures(j, ref);
  EXPECT_NEAR(f.angle[0], 0, 1e-12);  // root -> spine straight up
  EXPECT_NEAR(f.ratio[0], 10, 1e-12);
}

TEST(PostureKernel, FastAtan2) {
  std::mt19937 rng(4);
  std::normal_distribution<float> d(0, 10);
  for (int i = 0; i < 10000; ++i) {
    float y = d(rng), x = d(rng);
    EXPECT_NEAR(fastAtan2(y, x), std::atan2(y, x), 2e-5f);
  }
  EXPECT_NEAR(fastAtan2(0, -1), float(std::numbers::pi), 1e-5f);
  EXPECT_NEAR(fastAtan2(1, 0), float(std::numbers::pi / 2), 1e-5f);
}

// The one-pass float-atan2 distance of the default method equals
// Dist(postureFeatures(...)) up to the float atan2's error.
TEST(PostureDistance, FastEqualsReference) {
  std::mt19937 rng(5);
  PostureWeights w{1.0, 0.7, 1.3};
  for (int i = 0; i < 300; ++i) {
    auto a = randomFigure(rng), b = randomFigure(rng);
    auto refA = lengthsOf(a), refB = lengthsOf(b);
    for (double& l : refA) l *= 1.2;
    PostureFeatures sketch = postureFeatures(b, refB);
    const double slow = postureDistance(postureFeatures(a, refA), sketch, w);
    const double fast = postureDistanceFast(a, refA, sketch, w);
    EXPECT_NEAR(fast, slow, 1e-3 * (1 + slow));
  }
  // Identical figures: 0.
  auto a = randomFigure(rng);
  auto ref = lengthsOf(a);
  EXPECT_NEAR(postureDistanceFast(a, ref, postureFeatures(a, ref), w), 0, 1e-3);
}
