#include "sketch/ink.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

InkPoint InkSmoother::add(const InkPoint& raw) {
  if (!started) {
    started = true;
    last = raw;
    return raw;
  }
  double s = std::clamp(strength, 0.0, 1.0);
  double dist = std::hypot(raw.x - last.x, raw.y - last.y);
  // Speed adaptation: a jump of 30 px or more is followed almost fully.
  double follow = std::clamp(dist / 30.0, 0.0, 1.0);
  double alpha = std::clamp((1.0 - 0.85 * s) + follow * 0.85 * s * 0.5, 0.05, 1.0);
  InkPoint out = raw;
  out.x = last.x + (raw.x - last.x) * alpha;
  out.y = last.y + (raw.y - last.y) * alpha;
  last = out;
  return out;
}

std::vector<InkPoint> smoothStroke(const std::vector<InkPoint>& raw, double strength) {
  std::vector<InkPoint> out;
  out.reserve(raw.size());
  InkSmoother s;
  s.strength = strength;
  for (const auto& p : raw) out.push_back(s.add(p));
  if (raw.size() > 1) out.back() = raw.back();
  return out;
}

std::vector<InkPoint> thinStroke(const std::vector<InkPoint>& points, double minSpacing) {
  if (points.size() <= 2) return points;
  std::vector<InkPoint> out{points.front()};
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    const auto& a = out.back();
    if (std::hypot(points[i].x - a.x, points[i].y - a.y) >= minSpacing) out.push_back(points[i]);
  }
  out.push_back(points.back());
  return out;
}

double inkWidth(double pressure, double baseWidth) {
  return baseWidth * (0.35 + 0.65 * std::clamp(pressure, 0.0, 1.0));
}

double strokeLength(const std::vector<InkPoint>& points) {
  double len = 0;
  for (size_t i = 1; i < points.size(); ++i)
    len += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  return len;
}

static double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double l2 = dot(ab, ab);
  double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return length(p - (a + ab * t));
}

double distanceToPolyline(const std::vector<InkPoint>& points, Vec2 p) {
  if (points.empty()) return std::numeric_limits<double>::infinity();
  if (points.size() == 1) return length(p - Vec2{points[0].x, points[0].y});
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < points.size(); ++i)
    best = std::min(best, pointSegmentDistance(p, {points[i - 1].x, points[i - 1].y}, {points[i].x, points[i].y}));
  return best;
}

std::vector<int> strokesNear(const Figure& figure, Vec2 p, double radius) {
  std::vector<int> out;
  for (int i = 0; i < int(figure.strokes.size()); ++i)
    if (distanceToPolyline(figure.strokes[i].points, p) <= radius) out.push_back(i);
  return out;
}

}  // namespace ms
