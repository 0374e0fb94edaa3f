// Quality measures of a motion against a sketch (pixels on the canvas, file
// units in 3D).
#pragma once

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "refine/line_timing.h"
#include "sketch/document.h"
#include "sketch/figure_reading.h"

#include <string>
#include <vector>

namespace ms {

// RMS distance between the projected canonical joints of `frame` and the
// figure's joints, over joints present in both (0 if none), px.
double figureErrorPx(const Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                     const SketchCamera& camera);

// A drawn bone's tolerance, from the drawing's own imprecision
// (sketch/figure_reading.h): its direction is known to within
// atan(1.5 sqrt(2) jitter / drawn length) + 0.1 degree, its foreshortening
// to within lengthSigma + 1.5 sqrt(2) jitter / T-pose length + 0.002.
struct BoneTolerance {
  double angleRad = 0;
  double foreshortening = 0;
};
BoneTolerance boneTolerance(const DrawnBone& bone, const DrawingImprecision& imprecision);

// How a posture agrees with a figure read in the drawing's own proportions:
// per drawn posture bone (the 15 of the stick figure), the
// projected bone's direction and foreshortening (projected length over the
// scale times its 3D length) against the drawn ones (the foreshortening
// capped at 1: no bone is longer than itself).
struct FigureAgreement {
  int bones = 0;                        // bones compared
  double meanAngleDegrees = 0;          // mean |projected - drawn direction|
  double meanForeshorteningError = 0;   // mean |projected - drawn foreshortening|
  std::vector<std::string> unmet;       // bones over 1 degree or 0.03 beyond their tolerance, "l_knee-l_ankle"
};
FigureAgreement figureAgreement(const Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                                const Figure& tpose, const SketchCamera& camera,
                                const DrawingImprecision& imprecision);

// RMS over all trajectories and frames of |projected joint - matched drawn
// point|, where frame f is matched to the drawn line by `lineTiming` from
// `timing`'s projected path (refine/line_timing.h, refine/trajectory.h;
// `timing` is the source segment, the same frame count as `clip`).
// Trajectories on unmapped joints are skipped.
// `kept` (RefineOptions::keptLineTimes): the lines' kept timing, as the solve had it.
double trajectoryErrorPx(const Clip& clip, const Clip& timing, const JointRoles& roles,
                         const SketchDocument& sketch, const SketchCamera& camera,
                         const LineTimingOptions& lineTiming = {}, const LineTimes& kept = {});

// Trajectory `index`'s kept timing as arc lengths along its line oriented
// by orientedSketchLine against `timingPath` (its joint's projected source
// path); empty when none is kept for it or it has not one value per frame.
// A line timed from the pen gets its other frames paced by the pen
// (refine/pen_timing.h).
std::vector<double> keptArcsAlongOrientedLine(const LineTimes& kept, size_t index, const SketchDocument& sketch,
                                              const std::vector<Vec2>& timingPath);
// The same without a time correspondence: RMS over trajectories and frames
// of the projected joint's distance to the nearest point of its drawn line
// (a lower bound of every correspondence's error).
double trajectoryNearestErrorPx(const Clip& clip, const JointRoles& roles, const SketchDocument& sketch,
                                const SketchCamera& camera);

// Projected path of one skeleton joint over every frame, px.
std::vector<Vec2> projectedPath(const Clip& clip, int joint, const SketchCamera& camera);

// Mean magnitude of the third difference of world joint positions over all
// joints and frames, file units per frame^3 (0 below 4 frames).
double jitter(const Clip& clip);
// The same per joint (over frames), one per skeleton joint; jitter() is their mean.
std::vector<double> jointJitter(const Clip& clip);

// Largest change of any bone length (parent-child world distance) below
// `rootJoint` between two clips of the same skeleton, file units. The
// root's own offset is its translation, which refinement moves.
double maxBoneLengthChange(const Clip& a, const Clip& b, int rootJoint);

}  // namespace ms
