// INTERNAL to refine/: how much a drawn line wobbles about its own course,
// the pen's noise, so the foot intent policy (detail/foot_intent.h) can tell
// a foot line that holds still up to the hand's wobble from one that travels.
#pragma once

#include <vector>

#include "motion/math.h"

namespace ms::refine_detail {

// Pen noise of a polyline (px). At every vertex, the vertices within
// `windowPx` of arc length either side (at least 4 besides it, else the
// vertex is skipped: where the pen moves fast the window holds too few) get a
// straight-line fit (principal axis through their centroid), and the vertex's
// distance from that line is its residual. The noise is a robust scale of the
// residuals: 1.4826 x their median (the standard deviation for Gaussian
// residuals), so a few sharp corners of a clean line do not count as noise.
// A clean line (a projected motion) measures ~0; a hand's low-frequency
// wobble of RMS a px measures about a / 2 to a (its component across the
// local course). 0 for lines with fewer than 5 vertices or no window filled.
double drawnLineNoisePx(const std::vector<Vec2>& line, double windowPx = 20.0);

}  // namespace ms::refine_detail
