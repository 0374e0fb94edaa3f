// The Ceres cost functors against finite differences (ceres::GradientChecker),
// on a small synthetic arm at random poses and deltas.
#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <memory>
#include <cmath>
#include <random>

#include "motion/clip.h"
#include "refine/detail/cost_functors.h"
#include "refine/detail/displacement_spline.h"
#include "random_chain.h"

using namespace ms;
using namespace ms::refine_detail;

namespace {

// root -> spine -> shoulder -> elbow -> wrist, 5 joints, every joint rotated.
Clip randomArm(std::mt19937& rng) {
  return test::randomChainClip(rng, {{0, 90, 0}, {0, 20, 0}, {15, 10, 2}, {25, 0, 0}, {22, 0, 0}}, 2, 0.3);
}

SketchCamera someCamera() {
  SketchCamera cam;
  cam.rotation = normalized(Quat{0.9, 0.1, 0.4, 0.05});
  cam.scale = 5.5;
  cam.offset = {800, 600};
  return cam;
}

// Random parameter values for every block of a cost function.
std::vector<std::vector<double>> randomBlocks(const ceres::CostFunction& cost, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 0.15);
  std::vector<std::vector<double>> v;
  for (int size : cost.parameter_block_sizes()) {
    v.emplace_back(size);
    for (double& x : v.back()) x = n(rng);
  }
  return v;
}

// Relative tolerance 1e-4: the checker's finite differences (step 1e-6
// relative) agree with exact derivatives to ~1e-5 on these functions; a
// wrong derivative term shows up as an error of order 1.
void expectJacobiansMatch(const ceres::CostFunction* cost, std::mt19937& rng, const char* what) {
  ceres::NumericDiffOptions nd;
  ceres::GradientChecker checker(cost, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), nd);
  for (int trial = 0; trial < 5; ++trial) {
    auto blocks = randomBlocks(*cost, rng);
    std::vector<double*> ptrs;
    for (auto& b : blocks) ptrs.push_back(b.data());
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(ptrs.data(), 1e-4, &results)) << what << ": " << results.error_log;
  }
  delete cost;
}

std::vector<char> allActive(int n) { return std::vector<char>(n, 1); }

}  // namespace

TEST(CostFunctors, ChainFollowsForwardKinematicsAtZeroDelta) {
  std::mt19937 rng(1);
  Clip c = randomArm(rng);
  Chain chain = buildChain(c, 1, 0, 4, allActive(5));
  ASSERT_EQ(chain.links.size(), 5u);
  ASSERT_EQ(chain.blockJoints.size(), 4u);  // the wrist's own rotation does not move it
  std::vector<double> zeros(3 * 5, 0.0);
  std::vector<const double*> p;
  for (int b = 0; b < 5; ++b) p.push_back(zeros.data() + 3 * b);
  double out[15];
  chainPositions(chain, p.data(), out);
  std::vector<Vec3> world(5);
  {
    std::vector<Quat> W(5);
    Vec3 pos{};
    Quat rot{};
    for (int j = 0; j < 5; ++j) {
      pos = j == 0 ? c.translation(1, 0) : pos + rotate(rot, c.translation(1, j));
      rot = j == 0 ? c.rotation(1, 0) : rot * c.rotation(1, j);
      world[j] = pos;
    }
  }
  for (int j = 0; j < 5; ++j)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[3 * j + k], world[j][k], 1e-9);
}

TEST(CostFunctors, InactiveLinksFoldIntoTheAnchor) {
  std::mt19937 rng(2);
  Clip c = randomArm(rng);
  std::vector<char> active = {0, 0, 1, 1, 0};
  Chain chain = buildChain(c, 0, 0, 4, active);
  EXPECT_EQ(chain.links.front().joint, 2);
  EXPECT_EQ(chain.blockJoints, (std::vector<int>{2, 3}));
}

TEST(CostFunctors, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(3);
  Clip c = randomArm(rng);
  CameraParams cam = CameraParams::from(someCamera());
  Chain wrist = buildChain(c, 0, 0, 4, allActive(5));
  Chain wristNext = buildChain(c, 1, 0, 4, allActive(5));
  expectJacobiansMatch(ProjectedJointResidual::Create(wrist, cam, {700, 400}, 1.0), rng, "projected joint");
  // The angle residual is atan2 of the projected and sketched directions:
  // sketch the bone 0.4 rad off its projection, away from the +-pi cut.
  {
    std::vector<double> zeros(15, 0.0);
    std::vector<const double*> p;
    for (int b = 0; b < 5; ++b) p.push_back(zeros.data() + 3 * b);
    double P[15];
    chainPositions(wrist, p.data(), P);
    SketchCamera sc = someCamera();
    Vec2 u = sc.project({P[12], P[13], P[14]}) - sc.project({P[9], P[10], P[11]});
    Vec2 v{std::cos(0.4) * u.x - std::sin(0.4) * u.y, std::sin(0.4) * u.x + std::cos(0.4) * u.y};
    expectJacobiansMatch(BoneAngleResidual::Create(wrist, 3, cam, v, 20.0), rng, "bone angle");
  }
  expectJacobiansMatch(LimbRatioResidual::Create(wrist, 2, 3, cam, 0.9, 5.0), rng, "limb ratio");
  expectJacobiansMatch(DepthChangeResidual::Create(wrist, cam, 10.0, 0.5), rng, "depth");
  expectJacobiansMatch(FootPlantResidual::Create(wrist, {1, 2, 3}, 6.0), rng, "plant");
  expectJacobiansMatch(VelocityChangeResidual::Create(wrist, wristNext, {0.5, -1, 2}, 3.0), rng, "velocity");
  expectJacobiansMatch(DeltaPriorResidual::Create(2.0), rng, "prior");
  expectJacobiansMatch(DeltaVelocityChangeResidual::Create(200.0), rng, "velocity change");
}

TEST(CostFunctors, ProjectedJointResidualIsZeroOnItsOwnProjection) {
  std::mt19937 rng(4);
  Clip c = randomArm(rng);
  SketchCamera cam = someCamera();
  Chain wrist = buildChain(c, 0, 0, 4, allActive(5));
  std::vector<double> zeros(15, 0.0);
  std::vector<const double*> p;
  for (int b = 0; b < 5; ++b) p.push_back(zeros.data() + 3 * b);
  double P[15];
  chainPositions(wrist, p.data(), P);
  Vec2 target = cam.project({P[12], P[13], P[14]});
  std::unique_ptr<ceres::CostFunction> cost(ProjectedJointResidual::Create(wrist, CameraParams::from(cam), target, 1));
  double r[2];
  ASSERT_TRUE(cost->Evaluate(p.data(), r, nullptr));
  EXPECT_NEAR(r[0], 0, 1e-9);
  EXPECT_NEAR(r[1], 0, 1e-9);
}

TEST(CostFunctors, MovablePlantAndItsPriorMatchFiniteDifferences) {
  std::mt19937 rng(5);
  Clip c = randomArm(rng);
  Chain wrist = buildChain(c, 0, 0, 4, allActive(5));
  ceres::CostFunction* plant = MovablePlantResidual::Create(wrist, 6.0);
  ASSERT_EQ(plant->parameter_block_sizes().size(), 6u);  // translation, 4 rotations, plant
  expectJacobiansMatch(plant, rng, "movable plant");
  expectJacobiansMatch(PlantPriorResidual::Create({1, 2, 3}, 0.3, 3.0), rng, "plant prior");
}

TEST(CostFunctors, MovablePlantIsZeroWhenThePlantIsTheFoot) {
  std::mt19937 rng(6);
  Clip c = randomArm(rng);
  Chain wrist = buildChain(c, 0, 0, 4, allActive(5));
  std::vector<double> zeros(18, 0.0);
  std::vector<const double*> p;
  for (int b = 0; b < 5; ++b) p.push_back(zeros.data() + 3 * b);
  double P[15];
  chainPositions(wrist, p.data(), P);
  double y[3] = {P[12], P[13], P[14]};
  p.push_back(y);
  std::unique_ptr<ceres::CostFunction> cost(MovablePlantResidual::Create(wrist, 6.0));
  double r[3];
  ASSERT_TRUE(cost->Evaluate(p.data(), r, nullptr));
  for (double x : r) EXPECT_NEAR(x, 0, 1e-9);
  y[1] += 1.0;  // 1 cm above the foot: -6 in y
  ASSERT_TRUE(cost->Evaluate(p.data(), r, nullptr));
  EXPECT_NEAR(r[1], -6.0, 1e-9);
}

TEST(DisplacementSpline, IsAPartitionOfUnityInterpolatingTheEndsAndReproducingLines) {
  DisplacementSpline s = makeDisplacementSpline(60, 5);
  EXPECT_EQ(s.controls, 12 + 3);  // ceil(59 / 5) spans
  // Greville abscissae as control values reproduce u (linear precision).
  const int m = s.controls - 3;
  std::vector<double> knots(4, 0.0);
  for (int i = 1; i < m; ++i) knots.push_back(double(i) / m);
  for (int i = 0; i < 4; ++i) knots.push_back(1.0);
  std::vector<double> greville(s.controls);
  for (int i = 0; i < s.controls; ++i) greville[i] = (knots[i + 1] + knots[i + 2] + knots[i + 3]) / 3;
  for (int f = 0; f < 60; ++f) {
    double sum = 0, value = 0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(s.weights[f][i], -1e-12);
      sum += s.weights[f][i];
      value += s.weights[f][i] * greville[s.firstControl[f] + i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "frame " << f;
    EXPECT_NEAR(value, f / 59.0, 1e-12) << "frame " << f;
    EXPECT_GE(s.firstControl[f], 0);
    EXPECT_LE(s.firstControl[f] + 3, s.controls - 1);
  }
  EXPECT_EQ(s.firstControl[0], 0);
  EXPECT_NEAR(s.weights[0][0], 1.0, 1e-12);
  EXPECT_EQ(s.firstControl[59] + 3, s.controls - 1);
  EXPECT_NEAR(s.weights[59][3], 1.0, 1e-12);
  EXPECT_EQ(makeDisplacementSpline(3, 5).controls, 4);  // one span
}
