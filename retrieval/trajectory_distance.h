// Trajectory comparison filter (paper 001, section 4.2): median filter,
// turning-angle representation, the turning-angle distance TAD and the
// similarity 1 - TAD / max(m, n). Points are 2D (any unit, any y sense, as
// long as both trajectories use the same).
#pragma once

#include <span>
#include <vector>

#include "motion/math.h"

namespace ms {

// Median of each coordinate over a window of `window` points (odd, >= 1)
// centred on each point; the window shrinks at the ends. Same length out.
std::vector<Vec2> medianFilter(std::span<const Vec2> points, int window);

// Turning angles of consecutive points: (sin theta_i, cos theta_i) with
// sin = dy / L, cos = dx / L, L the distance between points i and i+1.
// Consecutive points closer than `minStep` are skipped (no direction). One
// entry per kept step.
struct TurningAngle {
  double sin = 0, cos = 1;
};
std::vector<TurningAngle> turningAngles(std::span<const Vec2> points, double minStep = 1e-9);

// TAD(S1, S2), the paper's recursion evaluated bottom-up as dynamic
// programming over suffixes (O(n m) time, O(m) memory):
//   TAD = 0 (m = n = 0), m (n = 0), n (m = 0),
//         cost(s1_1, s2_1) + min{TAD(S1, Rest S2), TAD(Rest S1, S2), TAD(Rest S1, Rest S2)}
//   cost = 0 if |sin1 - sin2| + |cos1 - cos2| < epsilon else 1.
double turningAngleDistance(std::span<const TurningAngle> a, std::span<const TurningAngle> b, double epsilon);

// similarity = 1 - TAD / max(m, n); 1 for two empty sequences.
double turningAngleSimilarity(std::span<const TurningAngle> a, std::span<const TurningAngle> b, double epsilon);

// `count` (>= 2) points evenly spaced along the polyline by arc length.
std::vector<Vec2> resampleByArcLength(std::span<const Vec2> points, int count);

// Polyline length.
double pathLength(std::span<const Vec2> points);

}  // namespace ms
