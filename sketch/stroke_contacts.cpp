#include "sketch/stroke_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sketch/ink.h"

namespace ms {

namespace {
std::vector<Vec2> densified(const Stroke& s) {
  std::vector<Vec2> out;
  for (size_t i = 0; i < s.points.size(); ++i) {
    const Vec2 b{s.points[i].x, s.points[i].y};
    if (!out.empty()) {
      const Vec2 a = out.back();
      const int n = std::max(1, int(std::ceil(length(b - a))));
      for (int j = 1; j < n; ++j) out.push_back(a + (b - a) * (double(j) / n));
    }
    out.push_back(b);
  }
  return out;
}
double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return length(p - (a + ab * t));
}
// Whether two densified polylines come within tol of each other (their boxes first).
bool near(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
  auto box = [](const std::vector<Vec2>& v) {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const Vec2& p : v)
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    return std::pair{lo, hi};
  };
  const auto [alo, ahi] = box(a);
  const auto [blo, bhi] = box(b);
  if (alo.x > bhi.x + tol || blo.x > ahi.x + tol || alo.y > bhi.y + tol || blo.y > ahi.y + tol) return false;
  for (const Vec2& p : a)
    for (size_t i = 0; i < b.size(); ++i)
      if (segmentDistance(p, b[i], b[i + 1 < b.size() ? i + 1 : i]) < tol) return true;
  return false;
}
// The distance from p to the half of the stroke away from its end `end` (0: the front).
double farHalfDistance(const Stroke& stroke, int end, Vec2 p) {
  const auto& own = stroke.points;
  const size_t half = own.size() / 2;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = end == 0 ? half : 0; i + 1 < (end == 0 ? own.size() : half + 1); ++i)
    d = std::min(d, segmentDistance(p, {own[i].x, own[i].y}, {own[i + 1].x, own[i + 1].y}));
  return d;
}
}  // namespace

std::vector<std::vector<Vec2>> strokesWithFreedEnds(const Figure& f, int leaveOut, const ContactTolerances& tol,
                                                    std::vector<FreedEnd>* freed) {
  const int n = int(f.strokes.size());
  std::vector<std::vector<Vec2>> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    if (k != leaveOut) out[size_t(k)] = densified(f.strokes[size_t(k)]);
  auto others = [&](int k, Vec2 p) {
    double d = std::numeric_limits<double>::infinity();
    for (int b = 0; b < n; ++b)
      if (b != k && b != leaveOut) d = std::min(d, distanceToPolyline(f.strokes[size_t(b)].points, p));
    return d;
  };
  auto nearOtherEnd = [&](int k, Vec2 e) {
    for (int b = 0; b < n; ++b) {
      const auto& p = f.strokes[size_t(b)].points;
      if (b == k || b == leaveOut || p.empty()) continue;
      if (length(Vec2{p.front().x, p.front().y} - e) < tol.joint ||
          length(Vec2{p.back().x, p.back().y} - e) < tol.joint)
        return true;
    }
    return false;
  };
  // Candidate cuts: (stroke, which end, how many points), the end farthest from the ink's centre first.
  struct Cut {
    int stroke, end, count;
    double fromCentre;
  };
  Vec2 centre{0, 0};
  int count = 0;
  for (const auto& pts : out)
    for (const Vec2& p : pts) centre = centre + p, ++count;
  if (count) centre = centre * (1.0 / count);
  std::vector<Cut> cuts;
  for (int k = 0; k < n; ++k) {
    const std::vector<Vec2>& pts = out[size_t(k)];
    if (k == leaveOut || pts.size() < 2) continue;
    const int m = int(pts.size());  // about 1 px apart: index ~ arc length
    for (int end = 0; end < 2; ++end) {
      auto at = [&](int i) { return end == 0 ? pts[size_t(i)] : pts[size_t(m - 1 - i)]; };
      if (!tol.freeMeetingEnds && nearOtherEnd(k, at(0))) continue;
      // An end at the stroke left out (the head's loop: the neck) is where it belongs.
      if (leaveOut >= 0 && distanceToPolyline(f.strokes[size_t(leaveOut)].points, at(0)) < tol.joint) continue;
      // (Freeing meeting ends, the stroke's own far half counts too: arms drawn in one stroke, hands clasped.)
      auto away = [&](Vec2 p) {
        const double d = others(k, p);
        return tol.freeMeetingEnds ? std::min(d, farHalfDistance(f.strokes[size_t(k)], end, p)) : d;
      };
      int touched = -1;
      for (int i = 0; i < std::min(m, int(tol.reach) + 1); ++i)
        if (away(at(i)) < tol.touch) touched = i;
      if (touched < 0) continue;
      int clear = touched;
      while (clear < m && away(at(clear)) < tol.gap) ++clear;
      if (clear <= 0.5 * m) cuts.push_back({k, end, clear, length(at(0) - centre)});
    }
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.fromCentre > b.fromCentre; });
  // A cut is made only where the strokes stay as connected without that contact: an end that is a stroke's
  // only attachment (an arm stroke ending on the body, the body ending on a stroke through both legs) stays.
  std::vector<int> front(static_cast<size_t>(n), 0), back(static_cast<size_t>(n), 0);
  auto piece = [&](int k) {
    const auto& p = out[size_t(k)];
    return std::vector<Vec2>(p.begin() + front[size_t(k)], p.end() - back[size_t(k)]);
  };
  auto endsMeet = [&](int a, int b) {  // a joint drawn bone by bone connects too
    const auto &p = f.strokes[size_t(a)].points, &q = f.strokes[size_t(b)].points;
    for (const InkPoint* u : {&p.front(), &p.back()})
      for (const InkPoint* v : {&q.front(), &q.back()})
        if (std::hypot(u->x - v->x, u->y - v->y) < tol.joint) return true;
    return false;
  };
  auto components = [&]() {
    std::vector<std::vector<Vec2>> pieces(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
      if (k != leaveOut) pieces[size_t(k)] = piece(k);
    std::vector<int> label(static_cast<size_t>(n), -1);
    int c = 0;
    for (int k = 0; k < n; ++k) {
      if (k == leaveOut || pieces[size_t(k)].empty() || label[size_t(k)] >= 0) continue;
      std::vector<int> stack{k};
      label[size_t(k)] = c;
      while (!stack.empty()) {
        const int a = stack.back();
        stack.pop_back();
        for (int b = 0; b < n; ++b)
          if (label[size_t(b)] < 0 && b != leaveOut && !pieces[size_t(b)].empty() &&
              (near(pieces[size_t(a)], pieces[size_t(b)], tol.touch) || endsMeet(a, b)))
            label[size_t(b)] = c, stack.push_back(b);
      }
      ++c;
    }
    return c;
  };
  const int before = components();
  for (const Cut& c : cuts) {
    const int m = int(out[size_t(c.stroke)].size());
    int& mine = c.end == 0 ? front[size_t(c.stroke)] : back[size_t(c.stroke)];
    const int other = c.end == 0 ? back[size_t(c.stroke)] : front[size_t(c.stroke)];
    if (c.count + other >= m - 1) continue;
    mine = c.count;
    if (components() > before) mine = 0;
    const auto& pts = out[size_t(c.stroke)];
    if (mine && freed)
      freed->push_back(c.end == 0 ? FreedEnd{pts[size_t(mine)], pts.front()}
                                  : FreedEnd{pts[pts.size() - 1 - size_t(mine)], pts.back()});
  }
  for (int k = 0; k < n; ++k) {
    if (k == leaveOut) continue;
    if (front[size_t(k)] + back[size_t(k)] > 0) {
      out[size_t(k)] = piece(k);
    } else {  // the pen's own points (a raster of a densified line differs by a pixel here and there)
      out[size_t(k)].clear();
      for (const InkPoint& q : f.strokes[size_t(k)].points) out[size_t(k)].push_back({q.x, q.y});
    }
  }
  return out;
}

}  // namespace ms
