// INTERNAL to refine/: the dense arithmetic of detail/block_band.cpp (the
// block-band Cholesky factor and its triangular solves) on raw column-major
// storage, so that it can be compiled twice: for baseline x86-64
// (band_kernels.cpp) and for AVX2 + FMA (band_kernels_avx2.cpp), taken when
// the processor has them. The rest of the program stays baseline x86-64:
// Debian's Ceres is built so, and Eigen objects crossing into it with another
// alignment break it (-march=native aborts the program).
//
// Band layout: block (i, i - d), d = 0..bandwidth, is blockSize x blockSize
// column-major at band + (i * (bandwidth + 1) + d) * blockSize^2, the order of
// BlockBandMatrix::band. Only lower triangles of the diagonal blocks are read.
#pragma once

namespace ms::refine_detail {

struct BandShape {
  int blocks = 0, blockSize = 0, bandwidth = 0;
  int rows() const { return blocks * blockSize; }
};

struct BandKernels {
  const char* name;  // "baseline" or "avx2"
  // In place: the band of a symmetric positive definite A -> the band of its
  // Cholesky factor L (A = L L^T; the band has no fill). False when A is not
  // positive definite.
  bool (*factor)(double* band, BandShape shape);
  // x: shape.rows() x cols, column-major with leading dimension ld, zero
  // above block firstBlock. In place: L^-1 x; with back, then L^-T of that
  // (so A^-1 x).
  void (*solve)(const double* band, BandShape shape, double* x, int cols, int ld, int firstBlock, bool back);
  // The lower triangle of S (cols x cols, column-major) minus Y^T Y
  // (Y rows x cols, column-major).
  void (*subtractGram)(const double* y, int rows, int cols, double* s);
};

const BandKernels& baselineBandKernels();
// The AVX2 + FMA build; nullptr when it was not built or this processor
// lacks AVX2 or FMA.
const BandKernels* avx2BandKernels();
// The build the solves use: avx2BandKernels() where there is one, else the
// baseline, unless useBandKernels chose another.
const BandKernels& bandKernels();
// The build the solves use from now on (benchmarks measure the baseline so).
void useBandKernels(const BandKernels& kernels);

}  // namespace ms::refine_detail
