// What a pen stroke drawn over a sketch's trajectory lines does to them, by
// its ends alone (canvas pixels): a stroke whose both ends lie within
// snapCanvas of a line, at different points of it, overdraws that line; one
// that starts within snapCanvas of a line's first point and ends away from
// the line redraws it whole; anything else is a new line. The nearest line
// wins (sum of the two end distances for an overdraw, the start distance for
// a redraw). The overdrawn line's new points are refine/redraw.h
// overdrawLine's business; ui/motion_edit.h classifyTrajectoryStroke joins the two.
#pragma once

#include <vector>

#include "sketch/document.h"

namespace ms {

struct LineStrokeTarget {
  enum Kind { newLine, overdraw, redraw } kind = newLine;
  int line = -1;  // index into the trajectories (overdraw / redraw)
};
LineStrokeTarget classifyLineStroke(const std::vector<Trajectory>& lines, const std::vector<InkPoint>& stroke,
                                    double snapCanvas);

}  // namespace ms
