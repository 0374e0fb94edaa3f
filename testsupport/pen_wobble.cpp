#include "testsupport/pen_wobble.h"

#include <cmath>
#include <random>

namespace ms {

void addPenWobble(SketchDocument& sketch, double rmsPx, unsigned seed, double minHz, double maxHz) {
  if (rmsPx <= 0) return;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> frequency(minHz, maxHz), phase(0, 2 * M_PI);
  // Three unit sinusoids per axis: each axis has RMS sqrt(3/2) a, the 2D
  // offset's RMS length sqrt(3) a.
  const double a = rmsPx / std::sqrt(3.0);
  for (Trajectory& line : sketch.trajectories) {
    double hz[2][3], ph[2][3];
    for (int axis = 0; axis < 2; ++axis)
      for (int k = 0; k < 3; ++k) hz[axis][k] = frequency(rng), ph[axis][k] = phase(rng);
    bool timed = line.points.size() >= 2;
    for (size_t i = 1; i < line.points.size(); ++i) timed = timed && line.points[i].t > line.points[i - 1].t;
    for (size_t i = 0; i < line.points.size(); ++i) {
      InkPoint& p = line.points[i];
      const double t = timed ? p.t : double(i) / 30.0;
      double d[2] = {0, 0};
      for (int axis = 0; axis < 2; ++axis)
        for (int k = 0; k < 3; ++k) d[axis] += a * std::sin(2 * M_PI * hz[axis][k] * t + ph[axis][k]);
      p.x += d[0];
      p.y += d[1];
    }
  }
}

}  // namespace ms
