// INTERNAL to refine/: the normal matrix of the spline solve
// (detail/spline_solve.cpp) and its factorisation, without a dense N x N.
//
// The unknowns are `blocks` control blocks of `blockSize` values, then
// `extra` values (the movable plants). A frame's residuals touch four
// consecutive controls, so block (i, j) of the control part A is non-zero
// only for |i - j| <= bandwidth (3); a plant couples to the controls of its
// run's frames (dense B) and to other plants (dense C):
//
//   M = [ A    B ]      A: blocks * blockSize square, block-banded, SPD
//       [ B^T  C ]      B: A's size x extra;  C: extra x extra
//
// Cholesky of A by blocks (right-looking; the band has no fill), then the
// plants by their Schur complement S = C - B^T A^-1 B (small, dense):
// O(blocks * bandwidth^2 * blockSize^3) instead of a sparse factorisation of
// the assembled matrix. Only the lower triangle is stored. The block
// arithmetic is detail/band_kernels.h's, in an AVX2 + FMA build where the
// processor has both (half the factorisation time of the baseline build).
#pragma once

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <vector>

#include "refine/detail/band_kernels.h"

namespace ms::refine_detail {

struct BlockBandMatrix {
  int blocks = 0, blockSize = 0, bandwidth = 0, extra = 0;
  std::vector<Eigen::MatrixXd> band;  // band[i * (bandwidth + 1) + d] = block (i, i - d), d = 0..bandwidth
  Eigen::MatrixXd coupling;           // B
  Eigen::MatrixXd corner;             // C (lower triangle used)

  BlockBandMatrix() = default;
  BlockBandMatrix(int blocks, int blockSize, int bandwidth, int extra);
  int size() const { return blocks * blockSize + extra; }
  int controlSize() const { return blocks * blockSize; }
  Eigen::MatrixXd& block(int i, int d) { return band[size_t(i) * (bandwidth + 1) + d]; }
  const Eigen::MatrixXd& block(int i, int d) const { return band[size_t(i) * (bandwidth + 1) + d]; }
  void setZero();
  // Adds v at (r, c) when r >= c (flat indices; the lower triangle is what
  // is stored, so a caller adding a symmetric pair adds it both ways).
  void accumulateLower(int r, int c, double v);
  // M x (the symmetric matrix).
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;
  // Entry (r, c), r >= c, of the lower triangle.
  double lower(int r, int c) const;
  // (row, column) of the lower triangle's non-zero entries and of the whole
  // diagonal, column by column.
  std::vector<std::pair<int, int>> lowerPattern() const;
};

class BlockBandCholesky {
 public:
  // Factors M with its diagonal d replaced by d (1 + lambda) + epsilon (the
  // Levenberg-Marquardt damping); false when that is not positive definite.
  bool factor(const BlockBandMatrix& m, double lambda, double epsilon);
  // M^-1 rhs for the last factored M.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;

 private:
  BandShape shape_;
  int extra_ = 0;
  std::vector<double> factor_;           // L of A, by detail/band_kernels.h's layout
  Eigen::MatrixXd coupling_;             // B
  Eigen::LLT<Eigen::MatrixXd> schur_;    // of S = C - B^T A^-1 B = C - (L^-1 B)^T (L^-1 B)
};

}  // namespace ms::refine_detail
