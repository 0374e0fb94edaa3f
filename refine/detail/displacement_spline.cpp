#include "refine/detail/displacement_spline.h"

#include <algorithm>
#include <cmath>

namespace ms::refine_detail {

namespace {

// Non-zero cubic basis functions at u in knot span `span` (The NURBS Book,
// algorithm A2.2): N[span-3 .. span] in out[0..3].
std::array<double, 4> basisFunctions(const std::vector<double>& knots, int span, double u) {
  std::array<double, 4> N{1, 0, 0, 0};
  double left[4], right[4];
  for (int j = 1; j <= 3; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      double denom = right[r + 1] + left[j - r];
      double t = denom != 0 ? N[r] / denom : 0.0;
      N[r] = saved + right[r + 1] * t;
      saved = left[j - r] * t;
    }
    N[j] = saved;
  }
  return N;
}

}  // namespace

namespace {

int spanCount(int frames, double spacing) {
  return std::max(1, int(std::ceil((frames - 1) / std::max(spacing, 1e-9) - 1e-9)));
}

DisplacementSpline splineOnKnots(int frames, std::vector<double> interior) {
  DisplacementSpline s;
  s.frames = frames;
  const int m = int(interior.size()) + 1;
  s.controls = m + 3;
  for (int i = 0; i < 4; ++i) s.knots.push_back(0.0);
  for (double k : interior) s.knots.push_back(k);
  for (int i = 0; i < 4; ++i) s.knots.push_back(1.0);
  s.firstControl.resize(frames);
  s.weights.resize(frames);
  for (int f = 0; f < frames; ++f) {
    const double u = frames > 1 ? double(f) / (frames - 1) : 0.0;
    int k = 0;  // knot span [knots[k + 3], knots[k + 4]), the last one closed
    while (k + 1 < m && u >= s.knots[k + 4]) ++k;
    const int span = k + 3;  // its index in `knots`
    s.firstControl[f] = span - 3;
    s.weights[f] = basisFunctions(s.knots, span, u);
  }
  return s;
}

}  // namespace

DisplacementSpline makeDisplacementSpline(int frames, double spacing) {
  const int m = spanCount(frames, spacing);
  std::vector<double> interior;
  for (int i = 1; i < m; ++i) interior.push_back(double(i) / m);
  return splineOnKnots(frames, interior);
}

DisplacementSpline makeDisplacementSpline(int frames, double spacing, const std::vector<double>& density,
                                          double minSpanFrames) {
  const int m = spanCount(frames, spacing);
  if (frames < 3 || int(density.size()) != frames) return makeDisplacementSpline(frames, spacing);
  // Cumulative density over frame intervals (trapezoids), u = f / (frames - 1).
  std::vector<double> cum(frames, 0.0);
  for (int f = 1; f < frames; ++f) cum[f] = cum[f - 1] + 0.5 * (density[f - 1] + density[f]);
  const double total = cum.back();
  const double minSpan = std::min(minSpanFrames, (frames - 1) / double(m)) / (frames - 1);
  std::vector<double> interior;
  int f = 1;
  for (int i = 1; i < m; ++i) {
    const double target = total * i / m;
    while (f < frames - 1 && cum[f] < target) ++f;
    const double t = cum[f] > cum[f - 1] ? (target - cum[f - 1]) / (cum[f] - cum[f - 1]) : 1.0;
    interior.push_back((f - 1 + std::clamp(t, 0.0, 1.0)) / (frames - 1));
  }
  // Spans at least minSpan: forward then backward passes.
  for (int i = 0; i < m - 1; ++i) interior[i] = std::max(interior[i], (i == 0 ? 0.0 : interior[i - 1]) + minSpan);
  for (int i = m - 2; i >= 0; --i) interior[i] = std::min(interior[i], (i == m - 2 ? 1.0 : interior[i + 1]) - minSpan);
  return splineOnKnots(frames, interior);
}

}  // namespace ms::refine_detail
