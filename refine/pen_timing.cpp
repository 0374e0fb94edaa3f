#include "refine/pen_timing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>


namespace ms {

namespace {

// The line's arc length and pen time at every point, both cumulative.
struct PenLine {
  std::vector<double> arc, time;

  explicit PenLine(const std::vector<InkPoint>& p) : arc(p.size(), 0.0), time(p.size(), 0.0) {
    for (size_t i = 1; i < p.size(); ++i) {
      arc[i] = arc[i - 1] + std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
      const double dt = p[i].t - p[i - 1].t;
      time[i] = time[i - 1] + (std::isfinite(dt) ? std::clamp(dt, 0.0, kMaxPenStepSeconds) : 0.0);
    }
  }
  double length() const { return arc.empty() ? 0 : arc.back(); }
  double duration() const { return time.empty() ? 0 : time.back(); }

  // Linear interpolation of `to` at the place where `from` reaches v
  // (from non-decreasing; the first such place).
  static double lookup(const std::vector<double>& from, const std::vector<double>& to, double v) {
    if (v <= from.front()) return to.front();
    if (v >= from.back()) return to.back();
    const size_t i = size_t(std::lower_bound(from.begin(), from.end(), v) - from.begin());
    const double span = from[i] - from[i - 1];
    const double w = span > 0 ? (v - from[i - 1]) / span : 1.0;
    return to[i - 1] + (to[i] - to[i - 1]) * w;
  }
  double arcAt(double penTime) const { return lookup(time, arc, penTime); }
  double timeAt(double arcLength) const { return lookup(arc, time, arcLength); }
};

}  // namespace

LineTime penPacedLineTime(const Trajectory& t, int frames, bool runsBackward, const LineTime& keptTime) {
  const PenLine line(t.points);
  if (frames < 2 || t.points.size() < 2 || !(line.duration() > 0)) return keptTime;
  const double L = line.length();
  const bool haveKept = int(keptTime.arc.size()) == frames;
  // Kept places as drawn; the two end frames at the line's ends.
  std::vector<double> arc(size_t(frames), std::numeric_limits<double>::quiet_NaN());
  if (haveKept) arc = measuredFrom(keptTime, false, L).arc;
  arc.front() = runsBackward ? L : 0.0;
  arc.back() = runsBackward ? 0.0 : L;
  for (int f = 1; f < frames - 1;) {
    if (!std::isnan(arc[size_t(f)])) {
      ++f;
      continue;
    }
    int g = f;
    while (g < frames - 1 && std::isnan(arc[size_t(g)])) ++g;  // frames f .. g - 1 are timed anew
    const double ta = line.timeAt(std::clamp(arc[size_t(f - 1)], 0.0, L));
    const double tb = line.timeAt(std::clamp(arc[size_t(g)], 0.0, L));
    for (int k = f; k < g; ++k) {
      const double w = double(k - (f - 1)) / double(g - (f - 1));
      arc[size_t(k)] = line.arcAt(ta + (tb - ta) * w);
    }
    f = g;
  }
  return {arc, false};
}

}  // namespace ms
