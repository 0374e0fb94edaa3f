#include "retrieval/posture_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>


namespace ms {

ViewRows viewRows(Quat q) {
  Mat3 m = toMatrix(q);
  ViewRows v;
  for (int k = 0; k < 3; ++k) v.x[k] = float(m.m[0][k]), v.y[k] = float(m.m[1][k]);
  return v;
}

namespace {
constexpr float kPi = std::numbers::pi_v<float>;

// GCC vector extensions: 8 frames per operation (one AVX register; two SSE
// registers in the baseline clone).
typedef float v8 __attribute__((vector_size(32)));
typedef int v8i __attribute__((vector_size(32)));
typedef short v8s __attribute__((vector_size(16)));

[[gnu::always_inline]] inline v8 splat(float x) { return v8{x, x, x, x, x, x, x, x}; }
[[gnu::always_inline]] inline v8 vabs(v8 x) { return (v8)((v8i)x & 0x7fffffff); }
[[gnu::always_inline]] inline v8 vmin(v8 a, v8 b) { return a < b ? a : b; }
[[gnu::always_inline]] inline v8 vmax(v8 a, v8 b) { return a > b ? a : b; }
typedef float v4 __attribute__((vector_size(16)));
// Two SSE square roots (SSE is the x86-64 baseline, so both clones have it).
[[gnu::always_inline]] inline v8 vsqrt(v8 x) {
  v4 lo = {x[0], x[1], x[2], x[3]}, hi = {x[4], x[5], x[6], x[7]};
  lo = __builtin_ia32_sqrtps(lo), hi = __builtin_ia32_sqrtps(hi);
  return v8{lo[0], lo[1], lo[2], lo[3], hi[0], hi[1], hi[2], hi[3]};
}

// atan2(y, x), polynomial on [0, 1] and octant fix-ups by selects.
[[gnu::always_inline]] inline v8 vatan2(v8 y, v8 x) {
  v8 ax = vabs(x), ay = vabs(y);
  v8 mn = vmin(ax, ay), mx = vmax(ax, ay);
  v8 a = mn / (mx + splat(1e-30f));
  v8 s = a * a;
  const v8 poly = (((splat(-0.0134804700f) * s + 0.0574773140f) * s - 0.1212390710f) * s + 0.1956359250f) * s -
                  0.3329946540f;
  v8 r = poly * s * a + a;
  r = ay > ax ? splat(0.5f * kPi) - r : r;
  r = x < splat(0.f) ? splat(kPi) - r : r;
  return (v8)((v8i)r | ((v8i)y & (int)0x80000000));
}

[[gnu::always_inline]] inline float atan2Inline(float y, float x) { return vatan2(splat(y), splat(x))[0]; }

constexpr int kBlock = 64;
constexpr int kLanes = 8;

// One block of up to kBlock sampled frames, already gathered into `q`
// (27 rows: x, y, z of the 9 non-root coarse joints), under every view:
// per frame the minimum distance and the view giving it.
__attribute__((target_clones("avx2", "default"))) void runCoarseBlock(const std::int16_t (*q)[kBlock], int count,
                                                                       float quantum, const ViewRows* views, int nViews,
                                                                       const float* tx, const float* ty, float* outMin,
                                                                       std::uint8_t* outView) {
  const v8 invCount = splat(1.f / kCoarseJointCount);
  for (int base = 0; base < count; base += kLanes) {
    v8 x[kCoarseJointCount], y[kCoarseJointCount], z[kCoarseJointCount];
    for (int i = 1; i < kCoarseJointCount; ++i) {
      v8s X, Y, Z;
      std::memcpy(&X, q[(i - 1) * 3] + base, sizeof X);
      std::memcpy(&Y, q[(i - 1) * 3 + 1] + base, sizeof Y);
      std::memcpy(&Z, q[(i - 1) * 3 + 2] + base, sizeof Z);
      x[i] = __builtin_convertvector(X, v8), y[i] = __builtin_convertvector(Y, v8),
      z[i] = __builtin_convertvector(Z, v8);
    }
    v8 best = splat(3.4e38f), bestView = splat(0.f);
    for (int w = 0; w < nViews; ++w) {
      const ViewRows& view = views[w];
      const v8 ax = splat(view.x[0] * quantum), bx = splat(view.x[1] * quantum), cx = splat(view.x[2] * quantum);
      const v8 ay = splat(view.y[0] * quantum), by = splat(view.y[1] * quantum), cy = splat(view.y[2] * quantum);
      v8 u[kCoarseJointCount], v[kCoarseJointCount];
      u[0] = v[0] = splat(0.f);  // the root (kCoarseJoints[0])
      v8 mu = u[0], mv = u[0];
      for (int i = 1; i < kCoarseJointCount; ++i) {
        u[i] = ax * x[i] + bx * y[i] + cx * z[i], v[i] = ay * x[i] + by * y[i] + cy * z[i];
        mu += u[i], mv += v[i];
      }
      mu *= invCount, mv *= invCount;
      v8 acc = splat(0.f);
      for (int i = 0; i < kCoarseJointCount; ++i) {
        v8 ex = u[i] - mu - tx[i], ey = v[i] - mv - ty[i];
        acc += vsqrt(ex * ex + ey * ey);
      }
      bestView = acc < best ? splat(float(w)) : bestView;
      best = vmin(acc, best);
    }
    const int n = std::min(kLanes, count - base);
    for (int k = 0; k < n; ++k) outMin[base + k] = best[k], outView[base + k] = std::uint8_t(bestView[k]);
  }
}

}  // namespace

void coarseDistanceRun(const PostureStore& store, int begin, int end, int stride, std::span<const ViewRows> views,
                       const std::array<float, kCoarseJointCount>& targetX,
                       const std::array<float, kCoarseJointCount>& targetY, float* outMin, std::uint8_t* outView) {
  alignas(32) std::int16_t q[27][kBlock];
  stride = std::max(1, stride);
  const int samples = (end - begin + stride - 1) / stride;
  for (int k0 = 0; k0 < samples; k0 += kBlock) {
    const int count = std::min(kBlock, samples - k0);
    for (int i = 1; i < kCoarseJointCount; ++i)
      for (int a = 0; a < 3; ++a) {
        const std::int16_t* row = store.canonical[(kCoarseJoints[i] - 1) * 3 + a].data() + begin + size_t(k0) * stride;
        std::int16_t* dst = q[(i - 1) * 3 + a];
        if (stride == 1) std::memcpy(dst, row, sizeof q[0]);  // rows are padded (kStorePadding)
        else {
          for (int k = 0; k < count; ++k) dst[k] = row[size_t(k) * stride];
          for (int k = count; k < kBlock; ++k) dst[k] = 0;
        }
      }
    runCoarseBlock(q, count, store.quantum, views.data(), int(views.size()), targetX.data(), targetY.data(),
                   outMin + k0, outView + k0);
  }
}

float fastAtan2(float y, float x) { return atan2Inline(y, x); }

}  // namespace ms
