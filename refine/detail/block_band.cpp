#include "refine/detail/block_band.h"

#include <algorithm>
#include <cassert>

namespace ms::refine_detail {

BlockBandMatrix::BlockBandMatrix(int b, int bs, int bw, int e)
    : blocks(b), blockSize(bs), bandwidth(bw), extra(e),
      band(size_t(b) * (bw + 1), Eigen::MatrixXd::Zero(bs, bs)),
      coupling(Eigen::MatrixXd::Zero(b * bs, e)), corner(Eigen::MatrixXd::Zero(e, e)) {}

void BlockBandMatrix::setZero() {
  for (Eigen::MatrixXd& m : band) m.setZero();
  coupling.setZero();
  corner.setZero();
}

void BlockBandMatrix::accumulateLower(int r, int c, double v) {
  if (r < c) return;
  const int nc = controlSize();
  if (r >= nc) {
    if (c >= nc) corner(r - nc, c - nc) += v;
    else coupling(c, r - nc) += v;
    return;
  }
  const int bi = r / blockSize, bj = c / blockSize;
  assert(bi - bj <= bandwidth);
  block(bi, bi - bj)(r - bi * blockSize, c - bj * blockSize) += v;
}

Eigen::VectorXd BlockBandMatrix::multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
  const int bs = blockSize, nc = controlSize();
  for (int i = 0; i < blocks; ++i)
    for (int d = 0; d <= bandwidth && d <= i; ++d) {
      const Eigen::MatrixXd& m = block(i, d);
      if (d == 0) {
        y.segment(i * bs, bs) += m.selfadjointView<Eigen::Lower>() * x.segment(i * bs, bs);
      } else {
        y.segment(i * bs, bs) += m * x.segment((i - d) * bs, bs);
        y.segment((i - d) * bs, bs) += m.transpose() * x.segment(i * bs, bs);
      }
    }
  if (extra > 0) {
    y.head(nc) += coupling * x.tail(extra);
    y.tail(extra) += coupling.transpose() * x.head(nc) + corner.selfadjointView<Eigen::Lower>() * x.tail(extra);
  }
  return y;
}

double BlockBandMatrix::lower(int r, int c) const {
  const int nc = controlSize();
  if (r >= nc) return c >= nc ? corner(r - nc, c - nc) : coupling(c, r - nc);
  const int bi = r / blockSize, bj = c / blockSize;
  if (bi - bj > bandwidth) return 0;
  return block(bi, bi - bj)(r - bi * blockSize, c - bj * blockSize);
}

std::vector<std::pair<int, int>> BlockBandMatrix::lowerPattern() const {
  std::vector<std::pair<int, int>> p;
  const int n = size();
  for (int c = 0; c < n; ++c) {
    const int last = c < controlSize() ? std::min(n, (c / blockSize + bandwidth + 1) * blockSize) : n;
    for (int r = c; r < last; ++r)
      if (r == c || lower(r, c) != 0) p.push_back({r, c});
    if (c < controlSize())
      for (int r = controlSize(); r < n; ++r)
        if (last <= r && lower(r, c) != 0) p.push_back({r, c});
  }
  return p;
}

bool BlockBandCholesky::factor(const BlockBandMatrix& m, double lambda, double epsilon) {
  blocks_ = m.blocks, blockSize_ = m.blockSize, bandwidth_ = m.bandwidth, extra_ = m.extra;
  const int W = bandwidth_ + 1;
  factor_ = m.band;
  auto L = [&](int i, int d) -> Eigen::MatrixXd& { return factor_[size_t(i) * W + d]; };
  for (int i = 0; i < blocks_; ++i) {
    Eigen::MatrixXd& D = L(i, 0);
    D.diagonal() = D.diagonal() * (1 + lambda) + Eigen::VectorXd::Constant(blockSize_, epsilon);
  }
  for (int i = 0; i < blocks_; ++i) {
    Eigen::LLT<Eigen::MatrixXd> llt(L(i, 0));
    if (llt.info() != Eigen::Success) return false;
    L(i, 0) = llt.matrixL();
    const auto Lii = L(i, 0).triangularView<Eigen::Lower>();
    for (int d = 1; d <= bandwidth_ && i + d < blocks_; ++d)  // L_ji = A_ji L_ii^-T
{
      Eigen::MatrixXd t = L(i + d, d).transpose();
      Lii.solveInPlace(t);
      L(i + d, d) = t.transpose();
    }
    for (int d1 = 1; d1 <= bandwidth_ && i + d1 < blocks_; ++d1)  // A_jl -= L_ji L_li^T, i < l <= j
      for (int d2 = 1; d2 <= d1; ++d2) {
        if (d1 == d2) L(i + d1, 0).selfadjointView<Eigen::Lower>().rankUpdate(L(i + d1, d1), -1.0);
        else L(i + d1, d1 - d2).noalias() -= L(i + d1, d1) * L(i + d2, d2).transpose();
      }
  }
  if (extra_ == 0) return true;
  coupling_ = m.coupling;
  Eigen::MatrixXd S = m.corner.selfadjointView<Eigen::Lower>();
  S.diagonal() = S.diagonal() * (1 + lambda) + Eigen::VectorXd::Constant(extra_, epsilon);
  // Y = L^-1 B column group by column group (3 per plant): a plant's rows
  // start at its run's first control, and L^-1 fills only downward.
  const int nc = blocks_ * blockSize_;
  Eigen::MatrixXd Y = coupling_;
  std::vector<int> first(extra_, blocks_);
  for (int c = 0; c < extra_; ++c)
    for (int r = 0; r < nc; ++r)
      if (Y(r, c) != 0) {
        first[c] = r / blockSize_;
        break;
      }
  for (int c0 = 0; c0 < extra_;) {
    int c1 = c0 + 1;
    while (c1 < extra_ && first[c1] == first[c0]) ++c1;
    if (first[c0] < blocks_) bandSolveInPlace(Y.middleCols(c0, c1 - c0), false, first[c0]);
    c0 = c1;
  }
  S.noalias() -= Y.transpose() * Y;
  schur_.compute(S);
  return schur_.info() == Eigen::Success;
}

void BlockBandCholesky::bandSolveInPlace(Eigen::Ref<Eigen::MatrixXd> x, bool back, int firstBlock) const {
  const int bs = blockSize_, W = bandwidth_ + 1;
  auto L = [&](int i, int d) -> const Eigen::MatrixXd& { return factor_[size_t(i) * W + d]; };
  for (int j = firstBlock; j < blocks_; ++j) {  // L y = x
    for (int d = 1; d <= bandwidth_ && j - d >= firstBlock; ++d) x.middleRows(j * bs, bs).noalias() -= L(j, d) * x.middleRows((j - d) * bs, bs);
    L(j, 0).triangularView<Eigen::Lower>().solveInPlace(x.middleRows(j * bs, bs));
  }
  if (!back) return;
  for (int i = blocks_ - 1; i >= 0; --i) {  // L^T z = y
    for (int d = 1; d <= bandwidth_ && i + d < blocks_; ++d)
      x.middleRows(i * bs, bs).noalias() -= L(i + d, d).transpose() * x.middleRows((i + d) * bs, bs);
    L(i, 0).triangularView<Eigen::Lower>().transpose().solveInPlace(x.middleRows(i * bs, bs));
  }
}

Eigen::VectorXd BlockBandCholesky::solve(const Eigen::VectorXd& rhs) const {
  const int nc = blocks_ * blockSize_;
  Eigen::MatrixXd z = rhs.head(nc);
  bandSolveInPlace(z, true);
  if (extra_ == 0) return z;
  // y = S^-1 (b_p - B^T A^-1 b_c), then x_c = A^-1 (b_c - B y).
  Eigen::VectorXd x(nc + extra_);
  x.tail(extra_) = schur_.solve(rhs.tail(extra_) - coupling_.transpose() * z);
  Eigen::MatrixXd w = rhs.head(nc) - coupling_ * x.tail(extra_);
  bandSolveInPlace(w, true);
  x.head(nc) = w;
  return x;
}

}  // namespace ms::refine_detail
