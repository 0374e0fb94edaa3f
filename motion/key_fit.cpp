#include "motion/key_fit.h"

#include <algorithm>

#include "motion/key_poses.h"

namespace ms {

void segmentLogs(const Clip& c, int a, int b, std::vector<Vec3>& logs) {
  const int J = c.jointCount();
  for (int f = a + 1 + int(logs.size() / size_t(std::max(1, J))); f <= b; ++f)
    for (int j = 0; j < J; ++j) logs.push_back(detail::relativeLog(c.rotation(a, j), c.rotation(f, j)));
}

void fitSegmentTangents(const Clip& c, int a, int b, const Vec3* pRotOut, const Vec3* pTraOut, const Vec3* pRotIn,
                        const Vec3* pTraIn, Vec3* rotOut, Vec3* traOut, Vec3* rotIn, Vec3* traIn, double ridge) {
  std::vector<Vec3> logs;
  segmentLogs(c, a, b, logs);
  fitSegmentTangentsFromLogs(c, a, b, logs.data(), pRotOut, pTraOut, pRotIn, pTraIn, rotOut, traOut, rotIn, traIn,
                             ridge);
}

void fitSegmentTangentsFromLogs(const Clip& c, int a, int b, const Vec3* logs, const Vec3* pRotOut, const Vec3* pTraOut,
                                const Vec3* pRotIn, const Vec3* pTraIn, Vec3* rotOut, Vec3* traOut, Vec3* rotIn,
                                Vec3* traIn, double ridge) {
  const int J = c.jointCount();
  const double dt = b - a;
  // Normal equations of min sum_i |e_i - A h10(u_i) - B h11(u_i)|^2 + l (|A - A0|^2 + |B - B0|^2),
  // A = dt * out-tangent of a, B = dt * in-tangent of b; one 2x2 matrix for every joint.
  double s11 = 0, s12 = 0, s22 = 0;
  for (int i = 1; i < b - a; ++i) {
    const double u = i / dt, u2 = u * u, u3 = u2 * u;
    const double h10 = u3 - 2 * u2 + u, h11 = u3 - u2;
    s11 += h10 * h10;
    s12 += h10 * h11;
    s22 += h11 * h11;
  }
  // The ridge scales with a whole segment's basis energy (dt/105 for each of h10, h11), so it
  // weighs the same against the data at every length.
  const double l = ridge * (dt / 105.0) + 1e-9;
  const double m11 = s11 + l, m22 = s22 + l, det = m11 * m22 - s12 * s12;
  auto solve = [&](Vec3 rA, Vec3 rB, Vec3& A, Vec3& B) {
    A = (rA * m22 - rB * s12) * (1.0 / det);
    B = (rB * m11 - rA * s12) * (1.0 / det);
  };
  for (int j = 0; j < J; ++j) {
    const Vec3 r = detail::relativeLog(c.rotation(a, j), c.rotation(b, j));
    const Vec3 A0 = pRotOut[j] * dt, B0 = pRotIn[j] * dt;
    Vec3 rA = A0 * l, rB = B0 * l;
    for (int i = 1; i < b - a; ++i) {
      const double u = i / dt, u2 = u * u, u3 = u2 * u;
      const Vec3 e = logs[size_t(i - 1) * J + j] - r * (-2 * u3 + 3 * u2);
      rA = rA + e * (u3 - 2 * u2 + u);
      rB = rB + e * (u3 - u2);
    }
    Vec3 A, B;
    solve(rA, rB, A, B);
    rotOut[j] = A * (1.0 / dt);
    rotIn[j] = B * (1.0 / dt);
    if (!c.skeleton->hasPositionChannels(j)) {
      traOut[j] = pTraOut[j];
      traIn[j] = pTraIn[j];
      continue;
    }
    const Vec3 ta = c.translation(a, j), tb = c.translation(b, j);
    const Vec3 T0 = pTraOut[j] * dt, U0 = pTraIn[j] * dt;
    Vec3 tA = T0 * l, tB = U0 * l;
    for (int i = 1; i < b - a; ++i) {
      const double u = i / dt, u2 = u * u, u3 = u2 * u;
      const Vec3 e = c.translation(a + i, j) - ta * (2 * u3 - 3 * u2 + 1) - tb * (-2 * u3 + 3 * u2);
      tA = tA + e * (u3 - 2 * u2 + u);
      tB = tB + e * (u3 - u2);
    }
    solve(tA, tB, A, B);
    traOut[j] = A * (1.0 / dt);
    traIn[j] = B * (1.0 / dt);
  }
}

}  // namespace ms
