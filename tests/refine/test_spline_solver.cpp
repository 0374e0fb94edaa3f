// The spline solve's fast path (closed-form chain Jacobians,
// detail/chain_jacobian.h; block-banded Cholesky with the plants by Schur
// complement, detail/block_band.h) against what it replaced: Ceres autodiff
// of the same functors, a dense LLT of the assembled matrix, and the whole
// solve with RefineOptions::splineReferenceSolver (autodiff + Eigen's
// SimplicialLDLT) on real clips.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <memory>
#include <random>

#include "../test_util.h"
#include "motion/forward_kinematics.h"
#include "refine/detail/block_band.h"
#include "refine/detail/chain_jacobian.h"
#include "refine/detail/cost_functors.h"
#include "refine/detail/displacement_spline.h"
#include "refine/detail/frame_deltas.h"
#include "refine/refine.h"
#include "random_chain.h"
#include "refine_case.h"

using namespace ms;
using namespace ms::refine_detail;

namespace {

// root -> spine -> chest -> shoulder -> elbow -> wrist, every joint rotated.
Clip randomChain(std::mt19937& rng) {
  return test::randomChainClip(rng, {{0, 90, 0}, {0, 12, 1}, {0, 14, -1}, {15, 10, 2}, {25, 0, 0}, {22, 0, 0}}, 1, 0.4);
}

}  // namespace

TEST(SplineSolver, ClosedFormChainJacobianEqualsAutodiff) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 0.5);
  SketchCamera sc;
  sc.rotation = normalized(Quat{0.9, 0.1, 0.4, 0.05});
  sc.scale = 5.5;
  sc.offset = {800, 600};
  const CameraParams cam = CameraParams::from(sc);
  for (int trial = 0; trial < 20; ++trial) {
    Clip c = randomChain(rng);
    // Some joints inactive (folded into the anchor or fixed links).
    std::vector<char> active = {char(trial % 2), 1, char(trial % 3 != 0), 1, 1, 0};
    // Some with the root turned and its child counter-rotated (a hip line's pelvis).
    const int counter = trial % 4 == 1 ? 1 : -1;
    Chain chain = buildChain(c, 0, 0, 5, active, counter);
    ASSERT_EQ(chain.links[0].leverOnly, counter >= 0);
    const int blocks = 1 + int(chain.blockJoints.size());
    std::vector<double> values(3 * blocks);
    // Small and large deltas (the series branch of J_r below 1e-4 rad too).
    for (double& v : values) v = trial < 3 ? 1e-6 * n(rng) : n(rng);
    std::vector<const double*> p;
    for (int b = 0; b < blocks; ++b) p.push_back(values.data() + 3 * b);
    double x[3], J[3 * 3 * (kMaxChainLinks + 1)];
    chainTargetJacobian(chain, p.data(), x, J);
    // Autodiff of the depth functor row by row gives d(view(x))/dp; use the
    // plant functor instead (r = x - y, so dr/dp = dx/dp exactly).
    std::unique_ptr<ceres::CostFunction> plantCost(MovablePlantResidual::Create(chain, 1.0));
    std::vector<double> zeroPlant(3, 0.0);
    p.push_back(zeroPlant.data());
    double r[3], ad[kMaxChainLinks + 2][9];
    double* jp[kMaxChainLinks + 2];
    for (int b = 0; b <= blocks; ++b) jp[b] = ad[b];
    ASSERT_TRUE(plantCost->Evaluate(p.data(), r, jp));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x[k], r[k], 1e-9);
    for (int b = 0; b < blocks; ++b)
      for (int k = 0; k < 3; ++k)
        for (int q = 0; q < 3; ++q)
          EXPECT_NEAR(J[k * 3 * blocks + 3 * b + q], ad[b][3 * k + q], 1e-8) << "trial " << trial << " block " << b;
    // And the projection through the camera: ProjectedJointResidual's value.
    std::unique_ptr<ceres::CostFunction> proj(ProjectedJointResidual::Create(chain, cam, {0, 0}, 1.0));
    p.pop_back();
    double c2[2];
    ASSERT_TRUE(proj->Evaluate(p.data(), c2, nullptr));
    double cx[2];
    cam.project(x, cx);
    EXPECT_NEAR(c2[0], cx[0], 1e-9);
    EXPECT_NEAR(c2[1], cx[1], 1e-9);
    // The deltas written into the clip (applyFrameDeltas) put the joint where the chain says.
    FrameDeltas d(c.skeleton->jointCount());
    for (int k = 0; k < 3; ++k) d.translation()[k] = values[k];
    for (size_t b = 0; b < chain.blockJoints.size(); ++b)
      for (int k = 0; k < 3; ++k) d.rotation(chain.blockJoints[b])[k] = values[3 * (b + 1) + k];
    Clip applied = c;
    applyFrameDeltas(applied, 0, 0, active, d, counter);
    const Vec3 fk = framePositions(applied, 0)[5];
    EXPECT_NEAR(fk.x, x[0], 1e-9) << "trial " << trial;
    EXPECT_NEAR(fk.y, x[1], 1e-9) << "trial " << trial;
    EXPECT_NEAR(fk.z, x[2], 1e-9) << "trial " << trial;
  }
}

TEST(SplineSolver, BlockBandCholeskySolvesLikeDenseLlt) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  const int blocks = 9, bs = 6, bw = 3, extra = 9;
  // M = J^T J + I with J's rows touching 4 consecutive blocks (a frame) and
  // some plant columns, as the spline solve builds it.
  const int N = blocks * bs + extra;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(200, N);
  for (int row = 0; row < 200; ++row) {
    const int first = row % (blocks - bw);
    for (int c = first * bs; c < (first + bw + 1) * bs; ++c) J(row, c) = n(rng);
    if (row % 3 == 0)
      for (int c = blocks * bs + (row / 3) % 3 * 3; c < blocks * bs + (row / 3) % 3 * 3 + 3; ++c) J(row, c) = n(rng);
  }
  Eigen::MatrixXd dense = J.transpose() * J + Eigen::MatrixXd::Identity(N, N);
  BlockBandMatrix m(blocks, bs, bw, extra);
  for (int r = 0; r < N; ++r)
    for (int c = 0; c <= r; ++c)
      if (dense(r, c) != 0 && (r >= blocks * bs || c >= blocks * bs || r / bs - c / bs <= bw))
        m.accumulateLower(r, c, dense(r, c));
  Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(N, [&] { return n(rng); });
  EXPECT_LT((m.multiply(x) - dense * x).norm(), 1e-9 * (dense * x).norm());
  const double lambda = 0.3;
  Eigen::MatrixXd damped = dense;
  damped.diagonal() = damped.diagonal() * (1 + lambda) + Eigen::VectorXd::Constant(N, 1e-9);
  BlockBandCholesky chol;
  ASSERT_TRUE(chol.factor(m, lambda, 1e-9));
  Eigen::VectorXd got = chol.solve(x), want = damped.llt().solve(x);
  EXPECT_LT((got - want).norm(), 1e-9 * want.norm());
  // Not positive definite: reported, not a wrong answer.
  BlockBandMatrix bad = m;
  bad.block(4, 0)(2, 2) = -1e6;
  EXPECT_FALSE(chol.factor(bad, 0, 0));
}

namespace {

// Max world joint distance between two clips over all frames (cm).
double maxJointDistance(const Clip& a, const Clip& b) {
  double worst = 0;
  for (int f = 0; f < a.frameCount; ++f) {
    auto pa = framePositions(a, f), pb = framePositions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) worst = std::max(worst, length(pa[j] - pb[j]));
  }
  return worst;
}

void expectSameAsReferenceSolver(const test::RefineCase& c) {
  RefineOptions fast, ref;
  ref.splineReferenceSolver = true;
  auto a = refineSegment(c.source, c.roles, c.sketch, c.camera, fast);
  auto b = refineSegment(c.source, c.roles, c.sketch, c.camera, ref);
  ASSERT_TRUE(a.ok() && b.ok());
  // The refinement moves joints by tens of cm; the two solvers take the same
  // steps up to rounding, so they agree to far below a pixel.
  const double moved = maxJointDistance(a->clip, c.source);
  EXPECT_GT(moved, 5.0);
  EXPECT_LT(maxJointDistance(a->clip, b->clip), 0.05) << "moved " << moved;
  EXPECT_NEAR(a->metrics.trajectoryErrorPx, b->metrics.trajectoryErrorPx, 0.02);
  EXPECT_NEAR(a->metrics.jitter, b->metrics.jitter, 0.01 * b->metrics.jitter);
}

}  // namespace

TEST(SplineSolver, SameSolutionAsTheReferenceSolverOnRealClips) {
  MS_REQUIRE_SHARED_DATA();
  // Arm lines (torso freed), and a foot line with movable plants (the Schur part).
  expectSameAsReferenceSolver(test::makeRefineCase("dataset-1_punch_normal_001", "dataset-1_punch_normal_002",
                                                   {SketchJoint::r_wrist, SketchJoint::l_wrist}, 30, 10));
  expectSameAsReferenceSolver(test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001",
                                                   {SketchJoint::r_wrist, SketchJoint::l_ankle}, 60, 5));
}

TEST(SplineSolver, AdaptiveKnotsKeepTheSplineAndShortenSpansWhereTheDensityIsHigh) {
  const int n = 60;
  // Constant density: the uniform spline.
  DisplacementSpline uniform = makeDisplacementSpline(n, 3),
                     flat = makeDisplacementSpline(n, 3, std::vector<double>(n, 2.0));
  ASSERT_EQ(uniform.controls, flat.controls);
  for (int f = 0; f < n; ++f) {
    EXPECT_EQ(uniform.firstControl[f], flat.firstControl[f]);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(uniform.weights[f][i], flat.weights[f][i], 1e-9);
  }
  // Density 8x higher over frames 20..29: more knots there, none shorter than the minimum span.
  std::vector<double> density(n, 1.0);
  for (int f = 20; f < 30; ++f) density[f] = 8;
  uniform = makeDisplacementSpline(n, 5);
  DisplacementSpline s = makeDisplacementSpline(n, 5, density, 2.0);
  EXPECT_EQ(s.controls, uniform.controls);
  int inside = 0, uniformInside = 0;
  for (size_t k = 4; k + 4 < s.knots.size(); ++k) {
    const double f = s.knots[k] * (n - 1), fu = uniform.knots[k] * (n - 1);
    inside += f >= 20 && f < 30;
    uniformInside += fu >= 20 && fu < 30;
    EXPECT_GE((s.knots[k] - s.knots[k - 1]) * (n - 1), 2.0 - 1e-9);
  }
  EXPECT_GE((1.0 - s.knots[s.knots.size() - 5]) * (n - 1), 2.0 - 1e-9);
  EXPECT_GE(inside, 2 * uniformInside);
  // Still a partition of unity, non-negative, with the ends interpolated.
  for (int f = 0; f < n; ++f) {
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(s.weights[f][i], -1e-12);
      sum += s.weights[f][i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  EXPECT_NEAR(s.weights[0][0], 1.0, 1e-12);
  EXPECT_NEAR(s.weights[n - 1][3], 1.0, 1e-12);
}

TEST(SplineSolver, DenserAdaptiveKnotsFollowTheLinesCloserWithoutAddingJitter) {
  MS_REQUIRE_SHARED_DATA();
  // The walk of bench_refine: a wrist and an ankle line from a happier walk.
  auto c = test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001",
                                {SketchJoint::r_wrist, SketchJoint::l_ankle}, 60, 5);
  RefineOptions fine, coarse;  // coarse: the previous default, a control every 5 frames, uniform knots
  coarse.splineSpacingFrames = 5;
  coarse.splineAdaptiveKnots = 0;
  fine.splineLineRounds = coarse.splineLineRounds = 0;  // the weights as set, on both sides
  auto now = refineSegment(c.source, c.roles, c.sketch, c.camera, fine);
  auto before = refineSegment(c.source, c.roles, c.sketch, c.camera, coarse);
  ASSERT_TRUE(now.ok() && before.ok());
  // Measured after the merge with adaptive posture limits and the noise foot
  // rule: 4.58 px against 6.02 px (the bar is 5 px).
  EXPECT_LT(now->metrics.trajectoryErrorPx, 5.0);
  EXPECT_LT(now->metrics.trajectoryErrorPx, 0.85 * before->metrics.trajectoryErrorPx)
      << now->metrics.trajectoryErrorPx << " vs " << before->metrics.trajectoryErrorPx;
  EXPECT_LT(now->metrics.jitter, 1.1 * before->metrics.jitter);
  EXPECT_LT(now->metrics.maxBoneLengthChange, 1e-6);
}

TEST(SplineSolver, ShortenedStepsReachTheSameMotionInFewerIterations) {
  MS_REQUIRE_SHARED_DATA();
  // bench_refine's walk: the lines and the priors pull against each other,
  // and full Gauss-Newton steps overshoot (gain ratios 0.2-0.4) for many
  // iterations. Measured under the local blend: 61 iterations in all (the
  // two postures included) with shortened steps, 71 without; the same
  // trajectory error and jitter. Under the default blend (refine/blend.h)
  // this walk takes 64 iterations against 66, while bench_refine's five
  // cases still take 300 against 328 and 36-39 ms against 52-54 ms median
  // with shortened steps.
  auto c = test::makeRefineCase("dataset-1_walk_normal_001", "dataset-1_walk_happy_001",
                                {SketchJoint::r_wrist, SketchJoint::l_ankle}, 60, 5);
  RefineOptions shortened, full;
  shortened.blendSpace = full.blendSpace = BlendSpace::Local;
  shortened.sourceLowPassHz = full.sourceLowPassHz = 0;  // measured on the capture as it is
  full.splineStepLength = false;
  auto a = refineSegment(c.source, c.roles, c.sketch, c.camera, shortened);
  auto b = refineSegment(c.source, c.roles, c.sketch, c.camera, full);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT(a->iterations, b->iterations - 5);
  EXPECT_LT(a->metrics.trajectoryErrorPx, b->metrics.trajectoryErrorPx + 0.3);
  EXPECT_LT(a->metrics.jitter, 1.05 * b->metrics.jitter);
  EXPECT_LT(a->metrics.trajectoryErrorPx, 5.0);
}

TEST(SplineSolver, OneOrTwoThreadsGiveTheSameMotion) {
  MS_REQUIRE_SHARED_DATA();
  // threads 2 adjusts the closing posture on a second thread and times the
  // lines meanwhile: the same arithmetic as on one thread.
  auto c = test::makeRefineCase("dataset-1_punch_normal_001", "dataset-1_punch_normal_002",
                                {SketchJoint::r_wrist, SketchJoint::l_wrist}, 30, 10);
  RefineOptions one, two;
  one.threads = 1, two.threads = 2;
  auto a = refineSegment(c.source, c.roles, c.sketch, c.camera, one);
  auto b = refineSegment(c.source, c.roles, c.sketch, c.camera, two);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_GT(maxJointDistance(a->clip, c.source), 5.0);
  EXPECT_LT(maxJointDistance(a->clip, b->clip), 1e-9);
  EXPECT_EQ(a->iterations, b->iterations);
}
