#include "refine/redraw.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

namespace {

// Index of the line point nearest to p, and its distance.
std::pair<size_t, double> nearestPoint(const std::vector<InkPoint>& line, const InkPoint& p) {
  size_t best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < line.size(); ++i) {
    double d = std::hypot(line[i].x - p.x, line[i].y - p.y);
    if (d < bestD) bestD = d, best = i;
  }
  return {best, bestD};
}

std::optional<Error> apply(EditSession& s, SketchDocument edited) {
  auto r = refineSegment(s.source, s.roles, edited, s.camera, s.options);
  if (!r) return r.error();
  s.undoStack.push_back(std::move(s.current));
  s.current = {std::move(edited), std::move(*r)};
  return std::nullopt;
}

std::optional<Error> checkTrajectory(const EditSession& s, int t, const std::vector<InkPoint>& stroke) {
  if (t < 0 || t >= int(s.current.sketch.trajectories.size()))
    return Error{"", 0, "trajectories[" + std::to_string(t) + "]", "no such trajectory"};
  if (stroke.size() < 2) return Error{"", 0, "stroke", "needs at least 2 points"};
  return std::nullopt;
}

}  // namespace

std::vector<InkPoint> overdrawLine(const std::vector<InkPoint>& line, const std::vector<InkPoint>& strokeIn,
                                   double snapPx) {
  if (line.empty() || strokeIn.empty()) return strokeIn;
  auto [a, da] = nearestPoint(line, strokeIn.front());
  auto [b, db] = nearestPoint(line, strokeIn.back());
  if (da > snapPx || db > snapPx || a == b) return strokeIn;
  std::vector<InkPoint> stroke = strokeIn;
  if (a > b) {
    std::swap(a, b);
    std::reverse(stroke.begin(), stroke.end());
  }
  std::vector<InkPoint> out(line.begin(), line.begin() + a);
  out.insert(out.end(), stroke.begin(), stroke.end());
  out.insert(out.end(), line.begin() + b + 1, line.end());
  return out;
}

Expected<EditSession> startEditSession(Clip source, const JointRoles& roles, const SketchDocument& sketch,
                                       const SketchCamera& camera, const RefineOptions& options) {
  auto r = refineSegment(source, roles, sketch, camera, options);
  if (!r) return r.error();
  EditSession s{std::move(source), roles, camera, options, {sketch, std::move(*r)}, {}};
  return s;
}

std::optional<Error> overdrawTrajectory(EditSession& s, int t, const std::vector<InkPoint>& stroke, double snapPx) {
  if (auto e = checkTrajectory(s, t, stroke)) return e;
  SketchDocument edited = s.current.sketch;
  edited.trajectories[t].points = overdrawLine(edited.trajectories[t].points, stroke, snapPx);
  return apply(s, std::move(edited));
}

std::optional<Error> redrawTrajectory(EditSession& s, int t, const std::vector<InkPoint>& stroke) {
  if (auto e = checkTrajectory(s, t, stroke)) return e;
  SketchDocument edited = s.current.sketch;
  edited.trajectories[t].points = stroke;
  return apply(s, std::move(edited));
}

std::optional<Error> dragFigureJoint(EditSession& s, EditedFigure which, SketchJoint joint, Vec2 position) {
  SketchDocument edited = s.current.sketch;
  Figure& fig = which == EditedFigure::Initial ? edited.initial : edited.closing;
  if (!fig.has(joint))
    return Error{"", 0, std::string(which == EditedFigure::Initial ? "initial" : "closing") + ".joints." +
                            sketchJointName(joint),
                 "the figure has no such joint"};
  fig.set(joint, position);
  return apply(s, std::move(edited));
}

bool undoEdit(EditSession& s) {
  if (s.undoStack.empty()) return false;
  s.current = std::move(s.undoStack.back());
  s.undoStack.pop_back();
  return true;
}

}  // namespace ms
