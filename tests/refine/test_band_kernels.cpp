// The block-band kernels (refine/detail/band_kernels.h) against a dense LLT of
// the same matrix, in each build this processor can run (baseline, and AVX2 +
// FMA where it has them), and the two builds against each other.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>
#include <vector>

#include "refine/detail/band_kernels.h"

using namespace ms::refine_detail;

namespace {

struct BandCase {
  BandShape shape;
  Eigen::MatrixXd dense;      // the symmetric positive definite band matrix
  std::vector<double> band;   // its blocks in the kernels' layout
};

// A random symmetric band matrix made positive definite by its diagonal
// (Gershgorin: every off-diagonal entry within 0.5 / blockSize, the diagonal
// 2 bandwidth + 2), built by blocks: the largest case (21 blocks of 45) stays
// quick under the sanitizers.
BandCase randomBand(int blocks, int blockSize, int bandwidth, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 / blockSize, 0.5 / blockSize);
  BandCase c;
  c.shape = {blocks, blockSize, bandwidth};
  const int N = c.shape.rows(), W = bandwidth + 1, B = blockSize * blockSize;
  c.dense = Eigen::MatrixXd::Zero(N, N);
  c.band.assign(size_t(blocks) * W * B, 0.0);
  for (int i = 0; i < blocks; ++i)
    for (int d = 0; d <= bandwidth && d <= i; ++d) {
      Eigen::MatrixXd m = Eigen::MatrixXd::NullaryExpr(blockSize, blockSize, [&] { return u(rng); });
      if (d == 0)
        m = (m + m.transpose()).eval() * 0.5 + Eigen::MatrixXd::Identity(blockSize, blockSize) * (2.0 * bandwidth + 2);
      c.dense.block(i * blockSize, (i - d) * blockSize, blockSize, blockSize) = m;
      c.dense.block((i - d) * blockSize, i * blockSize, blockSize, blockSize) = m.transpose();
      Eigen::Map<Eigen::MatrixXd> block(&c.band[(size_t(i) * W + d) * B], blockSize, blockSize);
      block = m;
      if (d == 0) block.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);  // must not be read
    }
  return c;
}

std::vector<const BandKernels*> runnableKernels() {
  std::vector<const BandKernels*> k{&baselineBandKernels()};
  if (avx2BandKernels()) k.push_back(avx2BandKernels());
  return k;
}

}  // namespace

TEST(BandKernels, FactorAndSolveLikeADenseLlt) {
  if (!avx2BandKernels()) std::printf("this processor has no AVX2 + FMA: checking the baseline kernels only\n");
  // Block sizes with and without a whole number of 4-wide vectors, and the
  // size of the punch's spline solve (15 slots of 3).
  for (int blockSize : {3, 7, 13, 45})
    for (const BandKernels* kernels : runnableKernels()) {
      SCOPED_TRACE(std::string(kernels->name) + " kernels, block size " + std::to_string(blockSize));
      BandCase c = randomBand(9, blockSize, 3, 11 + blockSize);
      const int N = c.shape.rows();
      ASSERT_TRUE(kernels->factor(c.band.data(), c.shape));
      const Eigen::MatrixXd L = c.dense.llt().matrixL();
      const int W = c.shape.bandwidth + 1, B = blockSize * blockSize;
      double worst = 0;
      for (int i = 0; i < c.shape.blocks; ++i)
        for (int d = 0; d <= c.shape.bandwidth && d <= i; ++d) {
          Eigen::MatrixXd got = Eigen::Map<Eigen::MatrixXd>(&c.band[(size_t(i) * W + d) * B], blockSize, blockSize);
          Eigen::MatrixXd want = L.block(i * blockSize, (i - d) * blockSize, blockSize, blockSize);
          if (d == 0) got = got.triangularView<Eigen::Lower>(), want = want.triangularView<Eigen::Lower>();
          worst = std::max(worst, (got - want).cwiseAbs().maxCoeff());
        }
      EXPECT_LT(worst, 1e-10 * L.cwiseAbs().maxCoeff());

      // Three right-hand sides in a leading dimension wider than the rows;
      // the first two start at block 2 (zero above it).
      std::mt19937 rng(3);
      std::normal_distribution<double> n(0, 1);
      const int ld = N + 5;
      Eigen::MatrixXd x = Eigen::MatrixXd::NullaryExpr(ld, 3, [&] { return n(rng); });
      x.topRows(2 * blockSize).leftCols(2).setZero();
      const Eigen::MatrixXd rhs = x.topRows(N);
      kernels->solve(c.band.data(), c.shape, x.data(), 2, ld, 2, true);
      kernels->solve(c.band.data(), c.shape, x.col(2).data(), 1, ld, 0, true);
      EXPECT_LT((x.topRows(N) - c.dense.llt().solve(rhs)).norm(), 1e-9 * rhs.norm());
      // Forward only: L^-1 x.
      Eigen::VectorXd y = rhs.col(2);
      kernels->solve(c.band.data(), c.shape, y.data(), 1, N, 0, false);
      EXPECT_LT((L * y - rhs.col(2)).norm(), 1e-9 * rhs.col(2).norm());

      // S - Y^T Y on the lower triangle, the upper left as it was.
      const Eigen::MatrixXd Y = Eigen::MatrixXd::NullaryExpr(N, 5, [&] { return n(rng); });
      Eigen::MatrixXd S = Eigen::MatrixXd::NullaryExpr(5, 5, [&] { return n(rng); });
      const Eigen::MatrixXd before = S;
      kernels->subtractGram(Y.data(), N, 5, S.data());
      const Eigen::MatrixXd want = before - Y.transpose() * Y;
      EXPECT_LT(
          (Eigen::MatrixXd(S.triangularView<Eigen::Lower>()) - Eigen::MatrixXd(want.triangularView<Eigen::Lower>()))
              .norm(),
          1e-10 * want.norm());
      EXPECT_EQ(Eigen::MatrixXd(S.triangularView<Eigen::StrictlyUpper>()),
                Eigen::MatrixXd(before.triangularView<Eigen::StrictlyUpper>()));
    }
}

TEST(BandKernels, ANonPositiveDefiniteBandIsReported) {
  for (const BandKernels* kernels : runnableKernels()) {
    SCOPED_TRACE(kernels->name);
    BandCase c = randomBand(6, 7, 3, 2);
    const int B = 7 * 7, W = 4;
    c.band[(size_t(3) * W) * B + 2 * 7 + 2] = -1e6;  // a diagonal entry of block (3, 3)
    EXPECT_FALSE(kernels->factor(c.band.data(), c.shape));
  }
}

TEST(BandKernels, TheChosenBuildIsTheFastestThisProcessorRuns) {
  const BandKernels* avx2 = avx2BandKernels();
  EXPECT_EQ(&bandKernels(), avx2 ? avx2 : &baselineBandKernels());
  // Both builds give the same factor to rounding.
  if (!avx2) GTEST_SKIP() << "this processor has no AVX2 + FMA (or the build has no AVX2 kernels)";
  BandCase a = randomBand(21, 45, 3, 9), b = a;
  ASSERT_TRUE(baselineBandKernels().factor(a.band.data(), a.shape));
  ASSERT_TRUE(avx2->factor(b.band.data(), b.shape));
  double worst = 0, scale = 0;
  for (size_t k = 0; k < a.band.size(); ++k)
    if (a.band[k] < 1e299)
      worst = std::max(worst, std::abs(a.band[k] - b.band[k])), scale = std::max(scale, std::abs(a.band[k]));
  EXPECT_LT(worst, 1e-12 * scale);
}
