// INTERNAL to refine/: the low-dimensional displacement of the default
// continuity solve. Every solved quantity (a joint's rotation vector delta,
// the body translation delta) is a clamped uniform cubic B-spline over the
// segment's frames,
//
//   delta(f) = sum_i N_i(u_f) c_i,   u_f = f / (n - 1),
//
// with knots 0,0,0,0, 1/m, ..., (m-1)/m, 1,1,1,1 (m spans, m + 3 control
// points c_i) and m = ceil((n - 1) / spacing). At most four N_i are non-zero
// at a frame; they are >= 0 and sum to 1, so delta(f) stays inside the box of
// its control points (joint limits on controls bound every frame) and
// delta(0) = c_0, delta(n-1) = c_last (fixed at zero: the end frames are set
// by posture adjustment). A cubic spline's third difference is small and
// piecewise constant, so the displacement adds almost no jitter to the source.
#pragma once

#include <array>
#include <vector>

namespace ms::refine_detail {

struct DisplacementSpline {
  int frames = 0;
  int controls = 0;                             // m + 3
  std::vector<int> firstControl;                // per frame: index of the first of its 4 controls
  std::vector<std::array<double, 4>> weights;   // per frame: N_first .. N_first+3 at u_f
  std::vector<double> knots;                    // 0,0,0,0, interior, 1,1,1,1 (u = f / (frames - 1))
};

// spacingFrames > 0 (frames per span, rounded so spans are equal); frames >= 2.
DisplacementSpline makeDisplacementSpline(int frames, double spacingFrames);

// The same number of spans with the interior knots where the cumulative
// `density` (per frame, > 0; e.g. how fast the needed correction changes)
// reaches i / m of its total, so spans are shorter where it is high; spans
// stay at least `minSpanFrames` long. A constant density gives the uniform
// spline above.
DisplacementSpline makeDisplacementSpline(int frames, double spacingFrames, const std::vector<double>& density,
                                          double minSpanFrames = 2.0);

}  // namespace ms::refine_detail
