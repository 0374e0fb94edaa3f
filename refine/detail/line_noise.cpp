#include "refine/detail/line_noise.h"

#include <algorithm>
#include <cmath>

namespace ms::refine_detail {

double drawnLineNoisePx(const std::vector<Vec2>& line, double windowPx) {
  const int n = int(line.size());
  if (n < 5) return 0.0;
  std::vector<double> arc(n, 0.0);
  for (int i = 1; i < n; ++i) arc[i] = arc[i - 1] + length(line[i] - line[i - 1]);
  std::vector<double> residuals;
  int lo = 0, hi = 0;  // window [lo, hi] around i, both moving forward with i
  for (int i = 0; i < n; ++i) {
    while (arc[i] - arc[lo] > windowPx) ++lo;
    while (hi + 1 < n && arc[hi + 1] - arc[i] <= windowPx) ++hi;
    if (hi - lo < 4) continue;
    Vec2 c{0, 0};
    for (int j = lo; j <= hi; ++j) c = c + line[j];
    c = c * (1.0 / (hi - lo + 1));
    double sxx = 0, sxy = 0, syy = 0;
    for (int j = lo; j <= hi; ++j) {
      const Vec2 d = line[j] - c;
      sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
    }
    // Principal axis of the 2x2 scatter: angle 0.5 atan2(2 sxy, sxx - syy).
    const double a = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const Vec2 normal{-std::sin(a), std::cos(a)};
    residuals.push_back(std::abs(dot(line[i] - c, normal)));
  }
  if (residuals.empty()) return 0.0;
  std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
  return 1.4826 * residuals[residuals.size() / 2];
}

}  // namespace ms::refine_detail
