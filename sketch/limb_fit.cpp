#include "sketch/limb_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

namespace {
std::vector<Vec2> resample(const std::vector<Vec2>& path, double step) {
  std::vector<Vec2> out{path.front()};
  double carry = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const double l = length(b - a);
    double d = step - carry;
    while (d <= l) out.push_back(a + (b - a) * (d / l)), d += step;
    carry = l - (d - step);
  }
  if (length(out.back() - path.back()) > 0.25 * step) out.push_back(path.back());
  return out;
}
double pointToSegment2(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  const Vec2 d = p - (a + ab * t);
  return dot(d, d);
}
}  // namespace

LimbJoints fitLimb(const std::vector<Vec2>& path, const LimbPrior& prior, const std::vector<Vec2>& strokeEnds,
                   double junctionSkip, double noise) {
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) total += length(path[i] - path[i - 1]);
  const double step = std::max(total / 100.0, 0.5);
  std::vector<Vec2> s = resample(path, step);
  {  // The hand's wobble smoothed out (a window of about 3% of the limb), corners kept.
    const std::vector<Vec2> raw = s;
    const int w = 1 + int(s.size()) / 50;
    for (int k = 1; k + 1 < int(s.size()); ++k) {
      Vec2 sum{0, 0};
      int c = 0;
      for (int q = std::max(0, k - w); q <= std::min(int(s.size()) - 1, k + w); ++q) sum = sum + raw[q], ++c;
      s[k] = sum * (1.0 / c);
    }
  }
  const int n = int(s.size());
  LimbJoints out;
  if (n < 6) {
    out.base = s[std::min(n - 1, 1)], out.mid = s[std::min(n - 1, n / 2)];
    return out;
  }
  const int skip = int(std::ceil(junctionSkip / step));  // the thinning bends the ink at the junction
  // err[a][b]: the squared distances of samples a..b to the chord a-b, times the step (px^3). Each from prefix
  // sums of the samples' coordinates, their squares and products (the distance to the chord's line), plus
  // what samples past the chord's ends add (a path that turns back on itself).
  std::vector<double> sx(n + 1, 0), sy(n + 1, 0), sxx(n + 1, 0), syy(n + 1, 0), sxy(n + 1, 0);
  for (int k = 0; k < n; ++k)
    sx[k + 1] = sx[k] + s[k].x, sy[k + 1] = sy[k] + s[k].y, sxx[k + 1] = sxx[k] + s[k].x * s[k].x,
           syy[k + 1] = syy[k] + s[k].y * s[k].y, sxy[k + 1] = sxy[k] + s[k].x * s[k].y;
  std::vector<double> err(size_t(n) * n, 0.0);
  for (int a = 0; a < n; ++a)
    for (int b = a + 2; b < n; ++b) {
      const Vec2 d = s[b] - s[a];
      const double l2 = dot(d, d);
      if (l2 < 1e-9) {
        double e = 0;
        for (int k = a + 1; k < b; ++k) e += pointToSegment2(s[k], s[a], s[b]);
        err[size_t(a) * n + b] = e * step;
        continue;
      }
      // Sum over k in (a, b) of cross(d, s[k] - s[a])^2 / l2, with u = x - ax, v = y - ay.
      const int m = b - a - 1, lo = a + 1, hi = b;
      const double ax = s[a].x, ay = s[a].y;
      const double suu = sxx[hi] - sxx[lo] - 2 * ax * (sx[hi] - sx[lo]) + m * ax * ax;
      const double svv = syy[hi] - syy[lo] - 2 * ay * (sy[hi] - sy[lo]) + m * ay * ay;
      const double suv = sxy[hi] - sxy[lo] - ax * (sy[hi] - sy[lo]) - ay * (sx[hi] - sx[lo]) + m * ax * ay;
      const double e = d.x * d.x * svv + d.y * d.y * suu - 2 * d.x * d.y * suv;
      double past = 0;
      // A sample projecting past an end of the chord (at t < 0 or t > l2 along it) is farther from the segment
      // than from its line by (t - clamp(t, 0, l2))^2 / l2 squared px.
      for (int k = lo; k < hi; ++k) {
        const double t = (s[k].x - ax) * d.x + (s[k].y - ay) * d.y;
        if (t < 0)
          past += t * t;
        else if (t > l2)
          past += (t - l2) * (t - l2);
      }
      err[size_t(a) * n + b] = std::max(0.0, (e + past) / l2) * step;
    }
  // A stroke end on the path, away from both ends, pulls a joint to it.
  std::vector<double> cue(n, 0.0);
  for (const Vec2& e : strokeEnds) {
    int nearest = -1;
    double best = 16;  // within 4 px of the path
    for (int k = 0; k < n; ++k)
      if (double d = dot(s[k] - e, s[k] - e); d < best) best = d, nearest = k;
    if (nearest < 0 || nearest < 0.06 * n || nearest > 0.94 * n) continue;
    for (int k = 0; k < n; ++k) {
      const double d = length(s[k] - e);
      cue[k] = std::max(cue[k], std::exp(-(d / 3) * (d / 3)));
    }
  }
  const double fitScale = 1.0 / (noise * noise * 10.0);
  const double sigmaBase = std::max(0.08 * total, 4.0), sigmaRatio = 0.12;
  const int gap = std::max(2, n / 10);
  auto inkEnergy = [&](int i, int j) {
    return (err[size_t(std::min(skip, i)) * n + i] + err[size_t(i) * n + j] + err[size_t(j) * n + n - 1]) * fitScale -
           2 * cue[i] - 2 * cue[j];
  };
  auto priorEnergy = [&](int i, int j) {
    const double sb = i * step, ratio = (j - i) / double(n - 1 - i);
    const double zb = (sb - prior.baseAt) / sigmaBase, zr = (ratio - prior.midRatio) / sigmaRatio;
    return zb * zb + zr * zr;
  };
  double best = std::numeric_limits<double>::max();
  int bi = 1, bj = n / 2;
  for (int i = 1; i + 2 * gap < n; ++i)
    for (int j = i + gap; j + gap < n; ++j)
      if (const double e = inkEnergy(i, j) + priorEnergy(i, j); e < best) best = e, bi = i, bj = j;
  // The ink decides a joint when moving it a tenth of the limb away costs more than the prior can explain.
  auto pinned = [&](bool base) {
    double worst = std::numeric_limits<double>::max();
    const int at = base ? bi : bj;
    for (int k = 1; k < n - 1; ++k) {
      if (std::abs(k - at) < n / 10) continue;
      const int i = base ? k : bi, j = base ? bj : k;
      if (j - i < 2) continue;
      worst = std::min(worst, inkEnergy(i, j) - inkEnergy(bi, bj));
    }
    return worst > 1.0;
  };
  out.baseFromInk = pinned(true), out.midFromInk = pinned(false);
  // Where the ink says nothing (the line turns by under 10 degrees there and no stroke end pins it), the
  // wobble must not decide: the joint goes where the proportions put it (the base at its expected arc
  // length, the mid at its ratio from there).
  auto turn = [](Vec2 a, Vec2 b, Vec2 c) {
    const Vec2 u = b - a, v = c - b;
    return std::abs(std::atan2(u.x * v.y - u.y * v.x, dot(u, v)));
  };
  const double straight = 10 * M_PI / 180;
  const bool baseStraight = turn(s[std::min(skip, bi - 1)], s[bi], s[bj]) < straight;
  const bool midStraight = turn(s[bi], s[bj], s[n - 1]) < straight;
  const double straightAt = prior.straightBaseAt >= 0 ? prior.straightBaseAt : prior.baseAt;
  if (!out.baseFromInk && baseStraight) bi = std::clamp(int(std::lround(straightAt / step)), 1, n - 3);
  if (!out.midFromInk && midStraight) bj = bi + int(std::lround(prior.midRatio * (n - 1 - bi)));
  bj = std::clamp(bj, bi + 1, n - 2);
  out.base = s[bi], out.mid = s[bj];
  return out;
}

}  // namespace ms
