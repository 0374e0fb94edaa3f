#include "retrieval/histogram_scan.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ms {

ScanLayout scanLayout(const DescriptorLayout& layout) {
  ScanLayout s;
  for (int b = 0; b < int(layout.blocks.size()); ++b) s.block.push_back(b);
  std::stable_sort(s.block.begin(), s.block.end(),
                   [&](int a, int b) { return layout.blocks[a].weight > layout.blocks[b].weight; });
  for (int p : s.block) {
    const auto& b = layout.blocks[p];
    s.offsets.push_back(s.stride);
    s.sizes.push_back(b.size);
    s.weights.push_back(b.weight / (255.f * layout.weightSum));
    s.chunks.push_back((b.size + 15) / 16);
    s.stride += s.chunks.back() * 16;
  }
  s.weights4 = s.weights;
  s.weights4.resize((s.weights.size() + 3) / 4 * 4, 0.f);
  return s;
}

void quantiseDescriptor(const float* d, const DescriptorLayout& layout, const ScanLayout& scan, std::uint8_t* out) {
  std::memset(out, 0, scan.stride);
  for (size_t p = 0; p < scan.block.size(); ++p) {
    const auto& blk = layout.blocks[scan.block[p]];
    for (int j = 0; j < blk.size; ++j) {
      float v = std::clamp(d[blk.offset + j], 0.f, 1.f);
      out[scan.offsets[p] + j] = std::uint8_t(std::lround(v * 255.f));
    }
  }
}

#if defined(__SSE2__)
namespace {
// Sum of squared byte differences of one block as 4 int32 partial sums.
inline __m128i blockSquares(const std::uint8_t* a, const std::uint8_t* b, int chunks) {
  __m128i acc = _mm_setzero_si128(), zero = _mm_setzero_si128();
  for (int i = 0; i < chunks; ++i) {
    __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + 16 * i));
    __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 16 * i));
    __m128i lo = _mm_sub_epi16(_mm_unpacklo_epi8(x, zero), _mm_unpacklo_epi8(y, zero));
    __m128i hi = _mm_sub_epi16(_mm_unpackhi_epi8(x, zero), _mm_unpackhi_epi8(y, zero));
    acc = _mm_add_epi32(acc, _mm_add_epi32(_mm_madd_epi16(lo, lo), _mm_madd_epi16(hi, hi)));
  }
  return acc;
}
}  // namespace

float scanDissimilarity(const std::uint8_t* q, const std::uint8_t* t, const ScanLayout& scan, float bound) {
  // Four blocks at a time: their partial sums transposed into one vector of
  // four block sums, then four square roots at once.
  __m128 total = _mm_setzero_ps();
  const int nb = int(scan.offsets.size());
  for (int b = 0; b < nb; b += 4) {
    __m128i a[4];
    for (int k = 0; k < 4; ++k) {
      int i = b + k;
      a[k] = i < nb ? blockSquares(q + scan.offsets[i], t + scan.offsets[i], scan.chunks[i]) : _mm_setzero_si128();
    }
    __m128i t0 = _mm_unpacklo_epi32(a[0], a[1]), t1 = _mm_unpackhi_epi32(a[0], a[1]);
    __m128i t2 = _mm_unpacklo_epi32(a[2], a[3]), t3 = _mm_unpackhi_epi32(a[2], a[3]);
    __m128i s01 = _mm_add_epi32(t0, t1), s23 = _mm_add_epi32(t2, t3);
    __m128i sums = _mm_add_epi32(_mm_unpacklo_epi64(s01, s23), _mm_unpackhi_epi64(s01, s23));
    __m128 w = _mm_loadu_ps(&scan.weights4[b]);
    total = _mm_add_ps(total, _mm_mul_ps(w, _mm_sqrt_ps(_mm_cvtepi32_ps(sums))));
    if (b + 4 < nb) {
      alignas(16) float r[4];
      _mm_store_ps(r, total);
      float partial = (r[0] + r[1]) + (r[2] + r[3]);
      if (partial > bound) return partial;
    }
  }
  alignas(16) float r[4];
  _mm_store_ps(r, total);
  return (r[0] + r[1]) + (r[2] + r[3]);
}
#else
float scanDissimilarity(const std::uint8_t* q, const std::uint8_t* t, const ScanLayout& scan, float bound) {
  float total = 0;
  for (size_t b = 0; b < scan.offsets.size(); ++b) {
    std::uint32_t s = 0;
    for (int i = 0; i < scan.chunks[b] * 16; ++i) {
      int e = int(q[scan.offsets[b] + i]) - int(t[scan.offsets[b] + i]);
      s += std::uint32_t(e * e);
    }
    total += scan.weights[b] * std::sqrt(float(s));
    if (total > bound) return total;
  }
  return total;
}
#endif

}  // namespace ms
