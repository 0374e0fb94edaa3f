#include "retrieval/trajectory_distance.h"

#include <algorithm>
#include <cmath>

namespace ms {

std::vector<Vec2> medianFilter(std::span<const Vec2> p, int window) {
  int n = int(p.size()), half = std::max(0, window / 2);
  std::vector<Vec2> out(p.size());
  std::vector<double> xs, ys;
  for (int i = 0; i < n; ++i) {
    int h = std::min({half, i, n - 1 - i});  // symmetric window, shrinking at the ends
    xs.clear(), ys.clear();
    for (int k = i - h; k <= i + h; ++k) xs.push_back(p[k].x), ys.push_back(p[k].y);
    std::nth_element(xs.begin(), xs.begin() + h, xs.end());
    std::nth_element(ys.begin(), ys.begin() + h, ys.end());
    out[i] = {xs[h], ys[h]};
  }
  return out;
}

std::vector<TurningAngle> turningAngles(std::span<const Vec2> p, double minStep) {
  std::vector<TurningAngle> out;
  size_t i = 0;
  for (size_t k = 1; k < p.size(); ++k) {
    Vec2 d = p[k] - p[i];
    double L = length(d);
    if (L < minStep) continue;
    out.push_back({d.y / L, d.x / L});
    i = k;
  }
  return out;
}

double turningAngleDistance(std::span<const TurningAngle> a, std::span<const TurningAngle> b, double epsilon) {
  const int n = int(a.size()), m = int(b.size());
  // next[j] = TAD(Rest^(i+1) S1, Rest^j S2), cur[j] = TAD(Rest^i S1, Rest^j S2).
  std::vector<double> next(m + 1), cur(m + 1);
  for (int j = 0; j <= m; ++j) next[j] = m - j;  // S1 exhausted: the rest of S2
  for (int i = n - 1; i >= 0; --i) {
    cur[m] = n - i;  // S2 exhausted: the rest of S1
    for (int j = m - 1; j >= 0; --j) {
      double c = std::abs(a[i].sin - b[j].sin) + std::abs(a[i].cos - b[j].cos) < epsilon ? 0.0 : 1.0;
      cur[j] = c + std::min({cur[j + 1], next[j], next[j + 1]});
    }
    std::swap(cur, next);
  }
  return next[0];
}

double turningAngleSimilarity(std::span<const TurningAngle> a, std::span<const TurningAngle> b, double epsilon) {
  size_t mx = std::max(a.size(), b.size());
  if (mx == 0) return 1;
  return 1.0 - turningAngleDistance(a, b, epsilon) / double(mx);
}

double pathLength(std::span<const Vec2> p) {
  double s = 0;
  for (size_t i = 1; i < p.size(); ++i) s += length(p[i] - p[i - 1]);
  return s;
}

std::vector<Vec2> resampleByArcLength(std::span<const Vec2> p, int count) {
  std::vector<Vec2> out;
  if (p.empty() || count < 2) return out;
  double total = pathLength(p);
  if (total <= 0) return std::vector<Vec2>(size_t(count), p[0]);
  out.reserve(count);
  size_t seg = 1;
  double before = 0;  // arc length at p[seg - 1]
  for (int k = 0; k < count; ++k) {
    double s = total * k / (count - 1);
    while (seg + 1 < p.size() && before + length(p[seg] - p[seg - 1]) < s) before += length(p[seg] - p[seg - 1]), ++seg;
    double L = length(p[seg] - p[seg - 1]);
    double t = L > 0 ? std::clamp((s - before) / L, 0.0, 1.0) : 0.0;
    out.push_back(p[seg - 1] + (p[seg] - p[seg - 1]) * t);
  }
  return out;
}

}  // namespace ms
