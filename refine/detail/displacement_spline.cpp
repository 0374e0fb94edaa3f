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

DisplacementSpline makeDisplacementSpline(int frames, double spacing) {
  DisplacementSpline s;
  s.frames = frames;
  const int m = std::max(1, int(std::ceil((frames - 1) / std::max(spacing, 1e-9) - 1e-9)));
  s.controls = m + 3;
  std::vector<double> knots;
  for (int i = 0; i < 4; ++i) knots.push_back(0.0);
  for (int i = 1; i < m; ++i) knots.push_back(double(i) / m);
  for (int i = 0; i < 4; ++i) knots.push_back(1.0);
  s.firstControl.resize(frames);
  s.weights.resize(frames);
  for (int f = 0; f < frames; ++f) {
    double u = frames > 1 ? double(f) / (frames - 1) : 0.0;
    int k = std::min(int(std::floor(u * m)), m - 1);  // knot span [k/m, (k+1)/m)
    int span = k + 3;                                   // its index in `knots`
    s.firstControl[f] = span - 3;
    s.weights[f] = basisFunctions(knots, span, u);
  }
  return s;
}

}  // namespace ms::refine_detail
