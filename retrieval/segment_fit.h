// Joint camera fit of one candidate segment to the whole sketch, for the
// default method's re-ranking of its best segments.
//
// One scaled orthographic camera (recon/camera.h) is fitted to BOTH posture
// figures and the trajectory lines at once by a few Levenberg-Marquardt
// steps over 5 parameters: a yaw about world +Y (before the view), an
// elevation about view +X (after), log scale and the 2D canvas offset:
//
//   worldToView = R_x(de) * W0 * R_y(dy),  scale = s0 * exp(ls),  offset = o
//
// The cost is a negative log-likelihood under the noise an artist's drawing
// carries (all residuals in canvas pixels, divided by their sigma):
//   bones  each of the 15 posture bones of each figure, sketched minus
//          projected, split along the projected bone (sigma^2 =
//          tol^2 / 3 * len^2 + 2 sigma_j^2: a drawn length off by up to
//          +-tol, uniform) and across it (sigma^2 = 2 sigma_j^2);
//   roots  each figure's root against the projected root (sigma_j): the
//          closing figure's placement relative to the initial one is the
//          root's travel under the same camera;
//   lines  every drawn (median-filtered) trajectory point against the
//          projected path of its joint at the frame a monotone time warp
//          assigns it (first point to the first frame, last to the last;
//          sigma_line), the warp solved by dynamic programming at the
//          start and after the first steps;
//   scale  log(scale / s0) against the T-pose's scale (sigma_scale).
// A closing figure laid out beside the first (SegmentSketch::closingLaidOut)
// has no root residual, and the lines are read moved back with it.
// Residuals of a figure are in pixels, so the fit is blind to where on the
// canvas the figure lies; the scale follows both figures and the lines
// instead of the noisy T-pose alone.
#pragma once

#include <array>
#include <vector>

#include "motion/math.h"
#include "recon/camera.h"
#include "retrieval/posture_distance.h"

namespace ms {

// The drawing, canvas pixels (y down).
struct SegmentSketch {
  std::array<std::array<Vec2, kPostureJoints>, 2> figure;  // initial, closing: 16 posture joints
  std::vector<std::vector<Vec2>> lines;                    // drawn trajectory points, in drawing order
  std::vector<double> lineWeights;                         // per line, on its part of the cost (empty: 1 each)
  // The closing figure read as laid out beside the first (sketch/layout_reading.h): its placement is free (no
  // root residual), and each line point is read less the closing figure's layout offset (drawn minus projected
  // closing root) times its towardClosing share (per line, per point: 0 at the initial figure, 1 at the closing).
  bool closingLaidOut = false;
  std::vector<std::vector<double>> towardClosing;
};

// The candidate segment, world coordinates (file units).
struct SegmentPoses {
  std::array<std::array<Vec3, kPostureJoints>, 2> figure;  // start frame, end frame
  std::vector<std::vector<Vec3>> paths;                    // per line: its joint at every (sampled) frame, in order
};

struct SegmentFitOptions {
  double jointSigmaPx = 8;         // jitter of a drawn joint
  double boneTolerance = 0.15;     // drawn bone lengths off by up to this fraction
  double lineSigmaPx = 10;         // jitter of a drawn trajectory point (after the median filter)
  double scaleSigma = 0.05;        // relative error of the T-pose's scale
  double lineWeight = 1;           // on the lines' part of the cost
  int iterations = 6;              // Levenberg-Marquardt steps
  int rewarpSteps = 1000;          // steps after which the time warp is re-solved (then kept; re-solving
                                   // after every step measured 1 point of hit@1 better)
};

struct SegmentFit {
  SketchCamera camera;
  double cost = 0;  // 0.5 * sum of squared normalised residuals (all terms, lines weighted)
  double boneCost = 0, rootCost = 0, lineCost = 0, scaleCost = 0;  // its parts (lineCost weighted)
  int iterations = 0;
};

// Fits the camera from `start` (its scale is also s0, the prior's centre).
SegmentFit fitSegmentCamera(const SegmentSketch& sketch, const SegmentPoses& poses, const SketchCamera& start,
                            const SegmentFitOptions& options = {});

// The monotone time warp of the lines term: for drawn points q (n >= 1) and
// a projected path p (m >= 1), indices a[0] = 0 <= a[1] <= ... <= a[n-1] =
// m - 1 minimising sum |q_i - p_a(i)|^2 (n == 1: the nearest of the two
// ends is not asked for; a[0] = 0). Returns the assignment; `cost` gets the
// sum of squared distances.
std::vector<int> monotoneAssignment(const std::vector<Vec2>& drawn, const std::vector<Vec2>& path,
                                    double* cost = nullptr);

}  // namespace ms
