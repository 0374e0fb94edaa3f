#include "refine/detail/block_band.h"

#include "refine/detail/band_kernels.h"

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
  shape_ = {m.blocks, m.blockSize, m.bandwidth};
  extra_ = m.extra;
  const int bs = shape_.blockSize, B = bs * bs;
  factor_.resize(m.band.size() * size_t(B));
  for (size_t k = 0; k < m.band.size(); ++k) std::copy(m.band[k].data(), m.band[k].data() + B, &factor_[k * B]);
  for (int i = 0; i < shape_.blocks; ++i) {
    double* D = &factor_[size_t(i) * (shape_.bandwidth + 1) * B];
    for (int e = 0; e < bs; ++e) D[e * (bs + 1)] = D[e * (bs + 1)] * (1 + lambda) + epsilon;
  }
  const BandKernels& kernels = bandKernels();
  if (!kernels.factor(factor_.data(), shape_)) return false;
  if (extra_ == 0) return true;
  coupling_ = m.coupling;
  Eigen::MatrixXd S = m.corner;
  S.diagonal() = S.diagonal() * (1 + lambda) + Eigen::VectorXd::Constant(extra_, epsilon);
  // Y = L^-1 B column group by column group (3 per plant): a plant's rows
  // start at its run's first control, and L^-1 fills only downward.
  const int nc = shape_.rows();
  Eigen::MatrixXd Y = coupling_;
  std::vector<int> first(extra_, shape_.blocks);
  for (int c = 0; c < extra_; ++c)
    for (int r = 0; r < nc; ++r)
      if (Y(r, c) != 0) {
        first[c] = r / bs;
        break;
      }
  for (int c0 = 0; c0 < extra_;) {
    int c1 = c0 + 1;
    while (c1 < extra_ && first[c1] == first[c0]) ++c1;
    if (first[c0] < shape_.blocks)
      kernels.solve(factor_.data(), shape_, Y.col(c0).data(), c1 - c0, nc, first[c0], false);
    c0 = c1;
  }
  kernels.subtractGram(Y.data(), nc, extra_, S.data());  // S = C - (L^-1 B)^T (L^-1 B), lower triangle
  schur_.compute(S);
  return schur_.info() == Eigen::Success;
}

Eigen::VectorXd BlockBandCholesky::solve(const Eigen::VectorXd& rhs) const {
  const int nc = shape_.rows();
  const BandKernels& kernels = bandKernels();
  Eigen::VectorXd z = rhs.head(nc);
  kernels.solve(factor_.data(), shape_, z.data(), 1, nc, 0, true);
  if (extra_ == 0) return z;
  // y = S^-1 (b_p - B^T A^-1 b_c), then x_c = A^-1 (b_c - B y).
  Eigen::VectorXd x(nc + extra_);
  x.tail(extra_) = schur_.solve(rhs.tail(extra_) - coupling_.transpose() * z);
  Eigen::VectorXd w = rhs.head(nc) - coupling_ * x.tail(extra_);
  kernels.solve(factor_.data(), shape_, w.data(), 1, nc, 0, true);
  x.head(nc) = w;
  return x;
}

}  // namespace ms::refine_detail
