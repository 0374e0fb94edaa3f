#include "refine/trajectory.h"

#include <algorithm>

namespace ms {

std::vector<Vec2> strokePolyline(const std::vector<InkPoint>& points) {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const InkPoint& p : points) out.push_back({p.x, p.y});
  return out;
}

std::vector<double> arcFractions(const std::vector<Vec2>& path) {
  std::vector<double> u(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) u[i] = u[i - 1] + length(path[i] - path[i - 1]);
  double total = path.empty() ? 0.0 : u.back();
  if (total > 0)
    for (double& x : u) x /= total;
  return u;
}

Vec2 pointAtArcFraction(const std::vector<Vec2>& line, const std::vector<double>& frac, double u) {
  if (line.empty()) return {};
  if (line.size() == 1 || frac.back() <= 0) return line.front();
  u = std::clamp(u, 0.0, 1.0);
  size_t i = std::upper_bound(frac.begin(), frac.end(), u) - frac.begin();
  if (i == 0) return line.front();
  if (i >= line.size()) return line.back();
  double span = frac[i] - frac[i - 1];
  double t = span > 0 ? (u - frac[i - 1]) / span : 0.0;
  return line[i - 1] + (line[i] - line[i - 1]) * t;
}

std::vector<Vec2> matchByArcFraction(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn) {
  std::vector<double> pu = arcFractions(path), du = arcFractions(drawn);
  std::vector<Vec2> out(path.size());
  for (size_t f = 0; f < path.size(); ++f) out[f] = pointAtArcFraction(drawn, du, pu[f]);
  return out;
}

namespace {
// Reverses `drawn` when its last point is nearer path's first point than its own first point is.
void orientToStartNear(std::vector<Vec2>& drawn, const std::vector<Vec2>& path) {
  if (!path.empty() && drawn.size() > 1 &&
      length(drawn.back() - path.front()) < length(drawn.front() - path.front()))
    std::reverse(drawn.begin(), drawn.end());
}
}  // namespace

std::vector<Vec2> correspondingPoints(const std::vector<Vec2>& path, const std::vector<Vec2>& drawnIn) {
  std::vector<Vec2> drawn = drawnIn;
  orientToStartNear(drawn, path);
  return matchByArcFraction(path, drawn);
}

bool sketchLineRunsBackward(const Trajectory& t, const SketchDocument& sketch, const std::vector<Vec2>& sourcePath) {
  if (t.points.size() < 2) return false;
  const Vec2 first{t.points.front().x, t.points.front().y}, last{t.points.back().x, t.points.back().y};
  const bool a = sketch.initial.has(t.joint), b = sketch.closing.has(t.joint);
  if (!a && !b)
    return !sourcePath.empty() && length(last - sourcePath.front()) < length(first - sourcePath.front());
  double forward = 0, backward = 0;
  if (a) {
    forward += length(first - sketch.initial.at(t.joint));
    backward += length(last - sketch.initial.at(t.joint));
  }
  if (b) {
    forward += length(last - sketch.closing.at(t.joint));
    backward += length(first - sketch.closing.at(t.joint));
  }
  return backward < forward;
}

std::vector<Vec2> orientedSketchLine(const Trajectory& t, const SketchDocument& sketch,
                                     const std::vector<Vec2>& sourcePath) {
  std::vector<Vec2> drawn = strokePolyline(t.points);
  if (sketchLineRunsBackward(t, sketch, sourcePath)) std::reverse(drawn.begin(), drawn.end());
  return drawn;
}

double trajectorySquaredError(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn) {
  std::vector<Vec2> target = correspondingPoints(path, drawn);
  double sum = 0;
  for (size_t f = 0; f < path.size(); ++f) sum += dot(path[f] - target[f], path[f] - target[f]);
  return sum;
}

}  // namespace ms
