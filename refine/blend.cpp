#include "refine/blend.h"

#include <cassert>

namespace ms {

Clip blendToEndPoses(const Clip& source, const KeyPose& first, const KeyPose& last) {
  Clip out = source;
  const int n = source.frameCount, J = source.jointCount();
  assert(int(first.rotations.size()) == J && int(last.rotations.size()) == J);
  if (n == 0) return out;
  std::vector<Quat> d0(J), d1(J);
  std::vector<Vec3> t0(J), t1(J);
  for (int j = 0; j < J; ++j) {
    d0[j] = normalized(conjugate(source.rotation(0, j)) * first.rotations[j]);
    d1[j] = normalized(conjugate(source.rotation(n - 1, j)) * last.rotations[j]);
    t0[j] = first.translations[j] - source.translation(0, j);
    t1[j] = last.translations[j] - source.translation(n - 1, j);
  }
  for (int f = 0; f < n; ++f) {
    double x = n > 1 ? double(f) / (n - 1) : 0.0;
    double s = x * x * (3 - 2 * x);  // smoothstep: zero slope at both ends
    for (int j = 0; j < J; ++j) {
      Quat a = slerp(Quat{}, d0[j], 1 - s), b = slerp(Quat{}, d1[j], s);
      out.rotation(f, j) = normalized(source.rotation(f, j) * a * b);
      out.translation(f, j) = source.translation(f, j) + t0[j] * (1 - s) + t1[j] * s;
    }
  }
  return out;
}

}  // namespace ms
