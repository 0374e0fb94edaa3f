// Drawn trajectory lines against projected joint paths.
//
// Correspondence (used by the solve and by the metric; which one is
// RefineOptions::lineTiming, refine/line_timing.h: the minimum-jerk timing by
// default, the arc fraction below as LineTiming::ArcFraction): a drawn line is taken
// to span the whole segment. It is oriented (orientedSketchLine) to run from
// the initial figure's joint to the closing figure's: the end poses are
// fitted to those figures, so frame 0 starts there. Only where neither figure
// has the joint is it oriented to start at the end nearer the source path's
// frame 0 (a line whose motion returns near its start, a punch, could
// otherwise be matched backwards). Both the drawn polyline and the
// projected joint path of the *source* segment (the retrieved motion, before
// any change) are parameterised by normalised arc length u in [0, 1]. Frame f,
// at arc fraction u_f of the source path, corresponds to the drawn line's
// point at the same fraction u_f: the motion keeps the source's timing along
// its path (a joint that holds still is matched to one place) and takes the
// drawn shape. The correspondence depends only on source, sketch and camera,
// so every method is measured against the same points. The trajectory error
// of a refined clip is the RMS over frames of |refined path(f) - drawn(u_f)|.
// (Until the orientation by the end figures, a line was oriented by nearness
// to the source path's frame 0 alone, in the metric too; the definition is
// otherwise unchanged. bench_refine's punch measured 26.4 px that way, with
// the solve following the line backwards.)
#pragma once

#include <vector>

#include "motion/math.h"
#include "sketch/document.h"

namespace ms {

std::vector<Vec2> strokePolyline(const std::vector<InkPoint>& points);
// Normalised arc length at each vertex (0 .. 1; all 0 for a path of no length).
std::vector<double> arcFractions(const std::vector<Vec2>& path);
// The point at arc fraction u (clamped to [0, 1]) along a polyline.
Vec2 pointAtArcFraction(const std::vector<Vec2>& line, const std::vector<double>& lineFractions, double u);
// The drawn point matched to every frame of the path (path.size() points),
// the line first oriented to start at the end nearer path.front().
std::vector<Vec2> correspondingPoints(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn);
// The same for a line already oriented (first point = frame 0's end).
std::vector<Vec2> matchByArcFraction(const std::vector<Vec2>& path, const std::vector<Vec2>& orientedDrawn);
// The polyline of `t` oriented from the sketch's initial figure joint to its
// closing figure joint (whichever of them has t.joint; both: the orientation
// with the smaller sum of end distances); if neither has it, from the end
// nearer sourcePath.front(). px.
std::vector<Vec2> orientedSketchLine(const Trajectory& t, const SketchDocument& sketch,
                                     const std::vector<Vec2>& sourcePath);
// Whether orientedSketchLine runs `t` from its last point as drawn.
bool sketchLineRunsBackward(const Trajectory& t, const SketchDocument& sketch, const std::vector<Vec2>& sourcePath);
// Sum of squared distances |path(f) - drawn(u_f)|^2 over frames.
double trajectorySquaredError(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn);

}  // namespace ms
