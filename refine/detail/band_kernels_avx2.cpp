// detail/band_kernels.inl for AVX2 + FMA: this file alone is compiled with
// -mavx2 -mfma (refine/CMakeLists.txt), and its code runs only where
// bandKernels() found both on the processor.
//
// Eigen is a header library: every function this file instantiates would
// share its name with the baseline copy another file instantiates, and the
// linker keeps one of the two. Renaming Eigen's namespace here keeps this
// file's Eigen apart (its own code, its own 32-byte alignment).
#define Eigen ms_avx2_eigen
#include "refine/detail/band_kernels.h"
#define MS_BAND_KERNELS_NAMESPACE avx2
#define MS_BAND_KERNELS_NAME "avx2"
#include "refine/detail/band_kernels.inl"
