#include "sketch/outlined_torso.h"

#include <algorithm>
#include <cmath>

#include "sketch/ink.h"

namespace ms {

namespace {
using J = SketchJoint;

struct Outline {
  int stroke = -1;
  double top = 0, height = 0;
  Vec2 nearHead;  // the outline's point nearest the head's centre
};

// The stroke that outlines a torso under the head, if one does.
std::optional<Outline> findOutline(const Figure& f, const DrawnHead& head) {
  std::optional<Outline> best;
  for (size_t i = 0; i < f.strokes.size(); ++i) {
    const auto& p = f.strokes[i].points;
    if (p.size() < 4 || std::find(head.strokes.begin(), head.strokes.end(), int(i)) != head.strokes.end()) continue;
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    double area = 0;  // shoelace, closed from the last point back to the first
    for (size_t k = 0; k < p.size(); ++k) {
      const InkPoint &a = p[k], &b = p[(k + 1) % p.size()];
      lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)}, hi = {std::max(hi.x, a.x), std::max(hi.y, a.y)};
      area += a.x * b.y - b.x * a.y;
    }
    const double w = hi.x - lo.x, h = hi.y - lo.y;
    const Vec2 front{p.front().x, p.front().y}, back{p.back().x, p.back().y};
    // Closed or nearly (a fifth of its size), tall, not a sliver (a bone traced there and back), under the head.
    if (length(front - back) > std::max(10.0, 0.2 * std::max(w, h)) || h < 2.4 * head.radius ||
        std::abs(area) / 2 < 0.5 * M_PI * head.radius * head.radius || lo.y < head.centre.y)
      continue;
    Outline o{int(i), lo.y, h, front};
    for (size_t k = 1; k < p.size(); ++k) {  // (on its segments: a box's top edge may be one)
      const Vec2 a{p[k - 1].x, p[k - 1].y}, ab = Vec2{p[k].x, p[k].y} - a;
      const double t = dot(ab, ab) > 0 ? std::clamp(dot(head.centre - a, ab) / dot(ab, ab), 0.0, 1.0) : 0;
      if (length(a + ab * t - head.centre) < length(o.nearHead - head.centre)) o.nearHead = a + ab * t;
    }
    if (length(o.nearHead - head.centre) > head.radius + std::max(10.0, 0.25 * h)) continue;
    if (!best || h > best->height) best = o;
  }
  return best;
}

Stroke lineThrough(const std::vector<Vec2>& pts) {  // pen samples every ~3 px
  Stroke s;
  double t = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const int n = std::max(1, int(length(pts[i] - pts[i - 1]) / 3));
    for (int k = 0; k < n; ++k) {
      const Vec2 q = pts[i - 1] + (pts[i] - pts[i - 1]) * (double(k) / n);
      s.points.push_back({q.x, q.y, t += 0.01, 1});
    }
  }
  if (!pts.empty()) s.points.push_back({pts.back().x, pts.back().y, t + 0.01, 1});
  return s;
}
}  // namespace

std::optional<Figure> withOutlinedTorsoAsLines(const Figure& drawing, const DrawnHead& head, const Figure& templ) {
  const std::optional<Outline> o = findOutline(drawing, head);
  if (!o) return std::nullopt;
  const auto& outline = drawing.strokes[size_t(o->stroke)].points;
  // Where the limbs leave it: per stroke the end on the outline (the upper one when both are: a hand resting on
  // it), not a line up to the head (a neck).
  const double near = std::max(6.0, 0.04 * o->height);
  std::vector<Vec2> legs, arms;
  for (size_t i = 0; i < drawing.strokes.size(); ++i) {
    const auto& p = drawing.strokes[i].points;
    if (int(i) == o->stroke || p.size() < 2 ||
        std::find(head.strokes.begin(), head.strokes.end(), int(i)) != head.strokes.end())
      continue;
    const Vec2 a{p.front().x, p.front().y}, b{p.back().x, p.back().y};
    const bool onA = distanceToPolyline(outline, a) < near, onB = distanceToPolyline(outline, b) < near;
    if (!onA && !onB) continue;
    const Vec2 at = onA && onB ? (a.y < b.y ? a : b) : onA ? a : b, other = at.x == a.x && at.y == a.y ? b : a;
    if (length(other - head.centre) < head.radius + near) continue;  // the neck
    (at.y > o->top + 0.5 * o->height ? legs : arms).push_back(at);
  }
  if (legs.size() != 2 || arms.size() > 2) return std::nullopt;
  const Vec2 top = o->nearHead, hips = (legs[0] + legs[1]) * 0.5;
  if (hips.y - top.y < 1e-9) return std::nullopt;
  // The root above the hips by the template's drop for the drawn hips' width.
  const Vec2 tl = templ.at(J::l_hip), tr = templ.at(J::r_hip);
  const double templWidth = std::max(1e-9, std::abs(tl.x - tr.x));
  const double drop =
      std::clamp(((tl.y + tr.y) / 2 - templ.at(J::root).y) / templWidth * std::abs(legs[0].x - legs[1].x), 0.0,
                 0.5 * (hips.y - top.y));
  auto onMidline = [&](double y) { return top + (hips - top) * ((y - top.y) / (hips.y - top.y)); };
  const Vec2 root = onMidline(hips.y - drop);
  Figure out = drawing;
  std::vector<Vec2> midline{top};
  if (!arms.empty()) {
    double y = 0;
    for (const Vec2& a : arms) y += a.y / double(arms.size());
    const Vec2 chest = onMidline(std::clamp(y, top.y, root.y - 0.25 * (root.y - top.y)));
    midline.push_back(chest);
    for (const Vec2& a : arms) out.strokes.push_back(lineThrough({chest, a}));
  }
  midline.push_back(root);
  out.strokes[size_t(o->stroke)] = lineThrough(midline);
  for (const Vec2& l : legs) out.strokes.push_back(lineThrough({root, l}));
  return out;
}

}  // namespace ms
