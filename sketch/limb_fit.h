// A limb's two inner joints (shoulder and elbow, or hip and knee) placed on
// the ink path from the body's junction out to the tip: the three-segment
// polyline junction -> base -> mid -> tip that follows the path best, with a
// prior on where base and mid sit (a figure's proportions) and a pull to
// stroke ends lying on the path (a figure drawn one stroke per bone puts its
// joints there). Canvas pixels, y down.
#pragma once

#include <vector>

#include "motion/math.h"

namespace ms {

struct LimbPrior {
  double baseAt = 0;      // expected arc length from the junction to the base, px (> 0)
  double midRatio = 0.5;  // expected (mid - base) / (tip - base) along the path, 0..1
  // Where the ink says nothing of the base (a straight line from the junction), its arc length; < 0: baseAt.
  // (A hanging arm drawn from one point on the body: its shoulder bone crosses the body, so it is not on the
  // line down the arm.)
  double straightBaseAt = -1;
};

struct LimbJoints {
  Vec2 base, mid;
  bool baseFromInk = false, midFromInk = false;  // a corner or a stroke end decided it, not the prior alone
};

// path: polyline from the junction (front) to the tip (back), >= 2 points.
// strokeEnds: ends of strokes (the tip's own excluded or not: ends near the
// junction or the tip are ignored). junctionSkip: the path's first px that
// the fit ignores (where thinning bends the lines meeting at the junction).
// noise: the ink's wobble, px (> 0).
LimbJoints fitLimb(const std::vector<Vec2>& path, const LimbPrior& prior, const std::vector<Vec2>& strokeEnds,
                   double junctionSkip, double noise = 3.0);

}  // namespace ms
