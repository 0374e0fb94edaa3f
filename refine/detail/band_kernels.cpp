#include "refine/detail/band_kernels.h"

#include <atomic>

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

namespace {
std::atomic<const BandKernels*>& activeKernels() {
  static std::atomic<const BandKernels*> active{avx2BandKernels() ? avx2BandKernels() : &baselineBandKernels()};
  return active;
}
}  // namespace

const BandKernels& bandKernels() { return *activeKernels().load(std::memory_order_relaxed); }

void useBandKernels(const BandKernels& kernels) { activeKernels().store(&kernels, std::memory_order_relaxed); }

}  // namespace ms::refine_detail
