#include "refine/detail/band_kernels.h"

#include <cstdlib>
#include <cstring>

#define MS_BAND_KERNELS_NAMESPACE baseline
#define MS_BAND_KERNELS_NAME "baseline"
#include "refine/detail/band_kernels.inl"

namespace ms::refine_detail {

#if MS_AVX2_BAND_KERNELS
namespace avx2 {
extern const BandKernels kernels;  // detail/band_kernels_avx2.cpp
}
#endif

const BandKernels& baselineBandKernels() { return baseline::kernels; }

const BandKernels* avx2BandKernels() {
#if MS_AVX2_BAND_KERNELS
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return &avx2::kernels;
#endif
  return nullptr;
}

const BandKernels& bandKernels() {
  static const BandKernels& chosen = []() -> const BandKernels& {
    const char* forced = std::getenv("MS_BAND_KERNELS");
    const BandKernels* fast = avx2BandKernels();
    return fast && !(forced && !std::strcmp(forced, "baseline")) ? *fast : baselineBandKernels();
  }();
  return chosen;
}

}  // namespace ms::refine_detail
