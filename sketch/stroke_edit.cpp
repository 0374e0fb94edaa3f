#include "sketch/stroke_edit.h"

#include <cmath>
#include <utility>

namespace ms {

namespace {
// Nearest line vertex to p (refine/redraw.h overdrawLine's own test) and its distance.
std::pair<size_t, double> nearestVertex(const std::vector<InkPoint>& line, const InkPoint& p) {
  size_t best = 0;
  double bestD = 1e300;
  for (size_t i = 0; i < line.size(); ++i)
    if (double d = std::hypot(line[i].x - p.x, line[i].y - p.y); d < bestD) bestD = d, best = i;
  return {best, bestD};
}
}  // namespace

LineStrokeTarget classifyLineStroke(const std::vector<Trajectory>& lines, const std::vector<InkPoint>& stroke,
                                    double snap) {
  LineStrokeTarget out;
  if (stroke.size() < 2) return out;
  double bestOver = 1e300, bestRedraw = 1e300;
  int over = -1, redrawIdx = -1;
  for (int t = 0; t < int(lines.size()); ++t) {
    const auto& line = lines[t].points;
    if (line.size() < 2) continue;
    auto [ia, da] = nearestVertex(line, stroke.front());
    auto [ib, db] = nearestVertex(line, stroke.back());
    // Both ends on the line, at different places along it: overdraw.
    if (da <= snap && db <= snap && ia != ib && da + db < bestOver) bestOver = da + db, over = t;
    // Starts at the line's start and leaves it: a new version of the line.
    double ds = std::hypot(line.front().x - stroke.front().x, line.front().y - stroke.front().y);
    if (ds <= snap && db > snap && ds < bestRedraw) bestRedraw = ds, redrawIdx = t;
  }
  if (over >= 0)
    out = {LineStrokeTarget::overdraw, over};
  else if (redrawIdx >= 0)
    out = {LineStrokeTarget::redraw, redrawIdx};
  return out;
}

}  // namespace ms
