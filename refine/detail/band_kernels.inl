// The body of detail/band_kernels.h, included by band_kernels.cpp (baseline)
// and band_kernels_avx2.cpp (AVX2 + FMA) into the namespace
// MS_BAND_KERNELS_NAMESPACE. Only Eigen and raw pointers: no standard
// container or other inline function that another file also instantiates,
// since the linker keeps one copy of each and might keep the AVX2 one.
#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace ms::refine_detail::MS_BAND_KERNELS_NAMESPACE {

namespace {

using Block = Eigen::Map<Eigen::MatrixXd>;  // unaligned: the storage is the caller's
using ConstBlock = Eigen::Map<const Eigen::MatrixXd>;
using Columns = Eigen::Map<Eigen::MatrixXd, Eigen::Unaligned, Eigen::OuterStride<>>;

bool factor(double* band, BandShape shape) {
  const int bs = shape.blockSize, W = shape.bandwidth + 1, n = shape.blocks;
  auto L = [&](int i, int d) { return Block(band + (long(i) * W + d) * bs * bs, bs, bs); };
  for (int i = 0; i < n; ++i) {
    Block Lii = L(i, 0);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Lii);  // in place, from the lower triangle
    if (llt.info() != Eigen::Success) return false;
    const auto upperT = ConstBlock(Lii.data(), bs, bs).transpose().triangularView<Eigen::Upper>();  // L_ii^T
    for (int d = 1; d <= shape.bandwidth && i + d < n; ++d) {  // L_ji = A_ji L_ii^-T
      Block Lji = L(i + d, d);
      upperT.solveInPlace<Eigen::OnTheRight>(Lji);
    }
    for (int d1 = 1; d1 <= shape.bandwidth && i + d1 < n; ++d1)  // A_jl -= L_ji L_li^T, i < l <= j
      for (int d2 = 1; d2 <= d1; ++d2) {
        if (d1 == d2) L(i + d1, 0).selfadjointView<Eigen::Lower>().rankUpdate(L(i + d1, d1), -1.0);
        else L(i + d1, d1 - d2).noalias() -= L(i + d1, d1) * L(i + d2, d2).transpose();
      }
  }
  return true;
}

void solve(const double* band, BandShape shape, double* xp, int cols, int ld, int firstBlock, bool back) {
  const int bs = shape.blockSize, W = shape.bandwidth + 1, n = shape.blocks;
  auto L = [&](int i, int d) { return ConstBlock(band + (long(i) * W + d) * bs * bs, bs, bs); };
  Columns x(xp, shape.rows(), cols, Eigen::OuterStride<>(ld));
  for (int j = firstBlock; j < n; ++j) {  // L y = x
    for (int d = 1; d <= shape.bandwidth && j - d >= firstBlock; ++d)
      x.middleRows(j * bs, bs).noalias() -= L(j, d) * x.middleRows((j - d) * bs, bs);
    L(j, 0).triangularView<Eigen::Lower>().solveInPlace(x.middleRows(j * bs, bs));
  }
  if (!back) return;
  for (int i = n - 1; i >= 0; --i) {  // L^T z = y
    for (int d = 1; d <= shape.bandwidth && i + d < n; ++d)
      x.middleRows(i * bs, bs).noalias() -= L(i + d, d).transpose() * x.middleRows((i + d) * bs, bs);
    L(i, 0).transpose().triangularView<Eigen::Upper>().solveInPlace(x.middleRows(i * bs, bs));
  }
}

void subtractGram(const double* y, int rows, int cols, double* s) {
  Block(s, cols, cols).selfadjointView<Eigen::Lower>().rankUpdate(ConstBlock(y, rows, cols).transpose(), -1.0);
}

}  // namespace

extern const BandKernels kernels;  // external linkage (a namespace-scope const is internal by default)
const BandKernels kernels{MS_BAND_KERNELS_NAME, &factor, &solve, &subtractGram};

}  // namespace ms::refine_detail::MS_BAND_KERNELS_NAMESPACE
