#include "sketch/stroke_head.h"

#include <algorithm>
#include <cmath>

#include "sketch/ink.h"

namespace ms {

namespace {
struct Box {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  void add(Vec2 p) { lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)}; }
  double diagonal() const { return length(hi - lo); }
};

// Summed absolute turning along the stroke, radians (steps under 1 px merged).
double turning(const Stroke& s) {
  std::vector<Vec2> p;
  for (const InkPoint& q : s.points)
    if (p.empty() || length(Vec2{q.x, q.y} - p.back()) >= 1.0) p.push_back({q.x, q.y});
  double sum = 0;
  for (size_t i = 2; i < p.size(); ++i) {
    const Vec2 a = p[i - 1] - p[i - 2], b = p[i] - p[i - 1];
    sum += std::abs(std::atan2(a.x * b.y - a.y * b.x, dot(a, b)));
  }
  return sum;
}

// Kasa's algebraic circle fit: x^2 + y^2 + D x + E y + F = 0 in least squares.
bool fitCircle(const Stroke& s, Vec2& centre, double& radius) {
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sz = 0, sxz = 0, syz = 0;
  const double n = double(s.points.size());
  for (const InkPoint& q : s.points) {
    const double z = q.x * q.x + q.y * q.y;
    sx += q.x, sy += q.y, sxx += q.x * q.x, syy += q.y * q.y, sxy += q.x * q.y, sz += z, sxz += q.x * z, syz += q.y * z;
  }
  // Normal equations of [x y 1] [D E F]^T = -z.
  const double a[3][3] = {{sxx, sxy, sx}, {sxy, syy, sy}, {sx, sy, n}};
  const double b[3] = {-sxz, -syz, -sz};
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (std::abs(det) < 1e-12) return false;
  auto solve = [&](int col) {
    double m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = c == col ? b[r] : a[r][c];
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
           det;
  };
  const double D = solve(0), E = solve(1), F = solve(2);
  centre = {-D / 2, -E / 2};
  const double r2 = centre.x * centre.x + centre.y * centre.y - F;
  if (r2 <= 0) return false;
  radius = std::sqrt(r2);
  return true;
}

// A loop of the figure's upper part: its circle and its misfit (RMS distance from the circle over the
// radius), when the points turn `turn` radians or more than 0.65 times round, fit a circle and go round it.
std::optional<std::pair<DrawnHead, double>> loopOf(const Stroke& s, double turn, double height) {
  Box b;
  for (const InkPoint& q : s.points) b.add({q.x, q.y});
  DrawnHead h;
  const double extent = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y);
  // Turning 0.65 times round or more (an open circle too: it must also fit a circle and go round it, below).
  if (turn <= 1.3 * M_PI || extent > 0.4 * height || !fitCircle(s, h.centre, h.radius)) return std::nullopt;
  if (h.radius > extent) return std::nullopt;  // not round
  double misfit = 0;                           // a jittery bent limb turns a lot too
  for (const InkPoint& q : s.points) misfit += std::pow(length(Vec2{q.x, q.y} - h.centre) - h.radius, 2);
  misfit = std::sqrt(misfit / double(s.points.size())) / h.radius;
  if (misfit > 0.2) return std::nullopt;
  bool around[12] = {};  // and it goes round its centre: 270 degrees of 30-degree sectors or more
  for (const InkPoint& q : s.points)
    around[int(std::floor((std::atan2(q.y - h.centre.y, q.x - h.centre.x) + M_PI) / (M_PI / 6))) % 12] = true;
  if (std::count(std::begin(around), std::end(around), true) < 9) return std::nullopt;
  return std::pair{h, misfit};
}
// A head filled in with a scribble (a zigzag or a hatching): a stroke that turns back and forth twice round or
// more, no wider than 0.4 of the figure's height, about as wide as tall, whose length fills its box (over four
// times its width: a drawn circle's is about three). Its circle is the box's.
std::optional<DrawnHead> filledIn(const Stroke& s, const Box& b, double turn, double height) {
  const double w = b.hi.x - b.lo.x, h = b.hi.y - b.lo.y;
  if (turn < 4 * M_PI || std::max(w, h) > 0.4 * height || std::min(w, h) < 0.6 * std::max(w, h) ||
      strokeLength(s.points) < 4 * std::max(w, h))
    return std::nullopt;
  DrawnHead head;
  head.centre = (b.lo + b.hi) * 0.5, head.radius = (w + h) / 4;
  return head;
}
// Heads drawn as a closed chain of 3 to 5 strokes of the upper part (a box of four lines): each stroke's end
// within 8 px of the next one's, the last back at the first's start, the whole no wider than 0.3 of the figure's
// height and a loop (loopOf). Each with its misfit.
std::vector<std::pair<DrawnHead, double>> chainedLoops(const Figure& f, const std::vector<size_t>& pieces,
                                                       double height) {
  std::vector<std::pair<DrawnHead, double>> out;
  auto at = [&](size_t i, bool back) {
    const InkPoint& q = back ? f.strokes[i].points.back() : f.strokes[i].points.front();
    return Vec2{q.x, q.y};
  };
  for (size_t start : pieces) {
    Stroke chain = f.strokes[start];
    std::vector<int> used{int(start)};
    while (used.size() < 5) {
      const Vec2 end{chain.points.back().x, chain.points.back().y};
      double nearest = 8;
      std::optional<std::pair<size_t, bool>> next;  // the stroke, and whether it is taken from its back
      for (size_t i : pieces)
        for (bool back : {false, true})
          if (std::find(used.begin(), used.end(), int(i)) == used.end() && length(at(i, back) - end) < nearest)
            nearest = length(at(i, back) - end), next = {i, back};
      if (!next) break;
      std::vector<InkPoint> more = f.strokes[next->first].points;
      if (next->second) std::reverse(more.begin(), more.end());
      chain.points.insert(chain.points.end(), more.begin(), more.end());
      used.push_back(int(next->first));
      const Vec2 first{chain.points.front().x, chain.points.front().y}, last{more.back().x, more.back().y};
      if (used.size() < 3 || length(last - first) >= 8) continue;
      Box b;
      for (const InkPoint& q : chain.points) b.add({q.x, q.y});
      if (std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y) > 0.3 * height ||
          *std::min_element(used.begin(), used.end()) != int(start))  // (each chain once, from its first stroke)
        break;
      if (auto loop = loopOf(chain, turning(chain), height)) {
        std::sort(used.begin(), used.end());
        loop->first.stroke = used.front(), loop->first.strokes = used;
        out.push_back(*loop);
      }
      break;
    }
  }
  return out;
}
}  // namespace

std::optional<DrawnHead> headFromStrokes(const Figure& figure) {
  Box all;
  for (const Stroke& s : figure.strokes)
    for (const InkPoint& q : s.points) all.add({q.x, q.y});
  const double height = all.hi.y - all.lo.y;
  if (figure.strokes.size() < 2 || height <= 0) return std::nullopt;
  std::optional<DrawnHead> best;
  double bestMisfit = 0;
  auto consider = [&](const DrawnHead& h, double misfit) {
    // The roundest (a bent arm drawn in one stroke can pass for a loop too), the topmost of equally round ones.
    if (!best || misfit < bestMisfit - 0.02 || (misfit < bestMisfit + 0.02 && h.centre.y < best->centre.y))
      best = h, bestMisfit = misfit;
  };
  std::vector<size_t> arcs;    // curved strokes in the upper part: a head drawn in pieces
  std::vector<size_t> pieces;  // every stroke of the upper part that is no loop or dot
  std::vector<double> turns(figure.strokes.size(), 0);
  for (size_t i = 0; i < figure.strokes.size(); ++i) {
    const Stroke& s = figure.strokes[i];
    if (s.points.empty()) continue;
    Box b;
    for (const InkPoint& q : s.points) b.add({q.x, q.y});
    if (b.lo.y - all.lo.y > 0.4 * height) continue;  // not in the upper part (hands may be raised above it)
    if (b.diagonal() < std::max(0.05 * height, 4.0)) {
      DrawnHead h;
      h.stroke = int(i), h.strokes = {int(i)};
      h.dot = true, h.centre = (b.lo + b.hi) * 0.5, h.radius = std::max(1.0, b.diagonal() / 2);
      consider(h, 0.05);  // a dot's misfit, relative to its size
      continue;
    }
    turns[i] = turning(s);
    if (auto loop = loopOf(s, turns[i], height)) {
      loop->first.stroke = int(i), loop->first.strokes = {int(i)};
      consider(loop->first, loop->second);
    } else if (auto filled = filledIn(s, b, turns[i], height)) {
      filled->stroke = int(i), filled->strokes = {int(i)};
      consider(*filled, 0.15);  // (less round than a drawn circle)
    } else {
      if (turns[i] > 0.5 * M_PI) arcs.push_back(i);
      pieces.push_back(i);
    }
  }
  // No loop in one stroke: two arcs that go round together (a sketchy hand draws a head in pieces).
  if (!best || best->dot)
    for (size_t a = 0; a < arcs.size(); ++a)
      for (size_t b = a + 1; b < arcs.size(); ++b) {
        Stroke both = figure.strokes[arcs[a]];
        const auto& more = figure.strokes[arcs[b]].points;
        both.points.insert(both.points.end(), more.begin(), more.end());
        auto loop = loopOf(both, turns[arcs[a]] + turns[arcs[b]], height);
        if (!loop) continue;
        // (Going round together, each arc's ends lie on the other, within half the circle's radius: two
        // wobbly bones in a V go round nothing.)
        const auto& p = figure.strokes[arcs[a]].points;
        auto onOther = [&](const std::vector<InkPoint>& from, const std::vector<InkPoint>& to) {
          for (const InkPoint* e : {&from.front(), &from.back()})
            if (distanceToPolyline(to, {e->x, e->y}) >= 0.5 * loop->first.radius) return false;
          return true;
        };
        if (!onOther(p, more) || !onOther(more, p)) continue;
        loop->first.stroke = int(arcs[a]), loop->first.strokes = {int(arcs[a]), int(arcs[b])};
        consider(loop->first, loop->second);
      }
  if (!best || best->dot)  // a box of strokes (counted a little less round than it is)
    for (const auto& [h, misfit] : chainedLoops(figure, pieces, height)) consider(h, misfit + 0.05);
  // The head drawn over again (a second loop, or an arc, along the first): every point of a stroke within a
  // quarter of the radius of its circle, a quarter of the way round it or more.
  if (best && !best->dot)
    for (size_t i = 0; i < figure.strokes.size(); ++i) {
      const auto& p = figure.strokes[i].points;
      if (p.size() < 3 || std::find(best->strokes.begin(), best->strokes.end(), int(i)) != best->strokes.end())
        continue;
      bool on = true, around[12] = {};
      for (size_t k = 0; k < p.size() && on; ++k) {
        const Vec2 d = Vec2{p[k].x, p[k].y} - best->centre;
        on = std::abs(length(d) - best->radius) < 0.25 * best->radius;
        around[int(std::floor((std::atan2(d.y, d.x) + M_PI) / (M_PI / 6))) % 12] = true;
      }
      if (on && std::count(std::begin(around), std::end(around), true) >= 3) best->strokes.push_back(int(i));
    }
  if (best) std::sort(best->strokes.begin(), best->strokes.end()), best->stroke = best->strokes.front();
  return best;
}

}  // namespace ms
