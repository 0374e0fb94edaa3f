#include "sketch/layout_reading.h"

#include <algorithm>
#include <cmath>

namespace ms {

bool placementMayBeLayout(const SketchDocument& d, const LayoutSettings& s) {
  const double h = tposeFigureHeight(d.tpose);
  for (const Trajectory& t : d.trajectories) {
    if (t.points.empty()) continue;
    if (t.joint == SketchJoint::root) return false;
    const bool foot = t.joint == SketchJoint::l_ankle || t.joint == SketchJoint::r_ankle ||
                      t.joint == SketchJoint::l_toe || t.joint == SketchJoint::r_toe;
    const Vec2 span{t.points.back().x - t.points.front().x, t.points.back().y - t.points.front().y};
    if (foot && length(span) > s.besideShare * h) return false;
  }
  return true;
}

double tposeFigureHeight(const Figure& tpose) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& j : tpose.joints)
    if (j) lo = std::min(lo, j->y), hi = std::max(hi, j->y);
  return hi > lo ? hi - lo : 0.0;
}

std::optional<Vec2> layoutOffset(const SketchDocument& d, Vec2 motionTravel, const LayoutSettings& s) {
  if (!placementMayBeLayout(d, s) || !d.initial.has(SketchJoint::root) || !d.closing.has(SketchJoint::root))
    return std::nullopt;
  return layoutOffset(d.closing.at(SketchJoint::root) - d.initial.at(SketchJoint::root), motionTravel,
                      tposeFigureHeight(d.tpose), s);
}

std::optional<Vec2> layoutOffset(Vec2 drawnTravel, Vec2 motionTravel, double h, const LayoutSettings& s) {
  if (!(h > 0) || !std::isfinite(motionTravel.x) || !std::isfinite(motionTravel.y)) return std::nullopt;
  if (length(motionTravel) >= s.inPlaceShare * h) return std::nullopt;
  const Vec2 offset = drawnTravel - motionTravel;
  if (!(length(offset) > s.besideShare * h)) return std::nullopt;
  return offset;
}

std::vector<double> towardClosing(const SketchDocument& d, const std::vector<Vec2>& line, SketchJoint joint) {
  std::vector<double> u(line.size(), 0.0);
  double total = 0;
  for (size_t i = 1; i < line.size(); ++i) u[i] = total += length(line[i] - line[i - 1]);
  if (total > 0)
    for (double& x : u) x /= total;
  if (line.size() < 2 || !d.initial.has(joint) || !d.closing.has(joint)) return u;
  const Vec2 a = d.initial.at(joint), b = d.closing.at(joint);
  const double forward = length(line.front() - a) + length(line.back() - b);
  const double backward = length(line.front() - b) + length(line.back() - a);
  if (backward < forward)
    for (double& x : u) x = 1 - x;
  return u;
}

double lineShiftShare(Vec2 lineEnd, Vec2 closingJoint, Vec2 offset) {
  const double oo = dot(offset, offset);
  if (!(oo > 0)) return 0;
  return std::clamp(dot(lineEnd - (closingJoint - offset), offset) / oo, 0.0, 1.0);
}

SketchDocument laidOutReading(const SketchDocument& d, Vec2 offset) {
  SketchDocument out = d;
  for (auto& j : out.closing.joints)
    if (j) *j = *j - offset;
  for (size_t k = 0; k < out.trajectories.size(); ++k) {
    Trajectory& t = out.trajectories[k];
    std::vector<Vec2> line;
    for (const InkPoint& p : t.points) line.push_back({p.x, p.y});
    if (line.empty()) continue;
    const std::vector<double> u = towardClosing(d, line, t.joint);
    const Vec2 end = u.back() >= u.front() ? line.back() : line.front();
    const double share = d.closing.has(t.joint) ? lineShiftShare(end, d.closing.at(t.joint), offset) : 1.0;
    for (size_t i = 0; i < t.points.size(); ++i)
      t.points[i].x -= offset.x * u[i] * share, t.points[i].y -= offset.y * u[i] * share;
  }
  return out;
}

}  // namespace ms
