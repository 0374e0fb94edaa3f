// A closing figure laid out beside the first (issue 22): people draw the
// last posture of a motion in place next to the first, not over it, so the
// distance between the figures is the page's layout, not the root's travel.
//
// Without a root line the drawing does not say which it is; the motion
// does. A motion that stays in place (its root moves less than
// `inPlaceShare` of the T-pose figure's height on the canvas) whose closing
// figure lies more than `besideShare` of that height from where the motion
// puts it (the drawn travel of the root, closing minus initial figure, less
// the motion's own) is read as laid out: the closing figure is moved back by
// that offset and every line with it, by the share of its arc drawn so far
// (a line drawn from the first figure to the closing one was drawn toward
// the closing figure's place). Retrieval scores candidates in place under
// this reading, against the reading as placed (retrieval/sketch_retrieval.h
// LayoutReading); a result found so is refined against it
// (refine/refine.h RefineOptions::closingLaidOut), so the body is not slid
// across the floor to reach a figure drawn beside it.
#pragma once

#include <optional>
#include <vector>

#include "motion/math.h"
#include "sketch/document.h"

namespace ms {

struct LayoutSettings {
  double inPlaceShare = 0.3;  // the motion's projected root travel, share of the T-pose figure's height
  double besideShare = 0.25;  // the closing figure this far (same share) from where the motion puts it
};

// Whether the figures' placement may be a layout: the drawing has no root line, and no foot line whose ends lie
// more than `besideShare` of the T-pose figure's height apart (a foot drawn going the distance takes the body
// there: feet stay near the body).
bool placementMayBeLayout(const SketchDocument& d, const LayoutSettings& s = {});

// The height of the T-pose figure's joints on the canvas (pixels; 0 when it has none).
double tposeFigureHeight(const Figure& tpose);

// The closing figure's offset that is layout, not travel, for a motion whose
// root moves by `motionTravel` on the canvas between the two figures' frames;
// nullopt when the drawing is read as placed (a root line or a foot line
// going the distance, a travelling motion, a closing figure near where the
// motion puts it, or root joints missing).
std::optional<Vec2> layoutOffset(const SketchDocument& d, Vec2 motionTravel, const LayoutSettings& s = {});
// The same from the figures' drawn root travel (closing minus initial) and the T-pose figure's height, for a
// drawing whose placement may be a layout (placementMayBeLayout).
std::optional<Vec2> layoutOffset(Vec2 drawnTravel, Vec2 motionTravel, double figureHeight,
                                 const LayoutSettings& s = {});

// The drawing with its closing figure moved by -offset and each line by
// -offset times its arc fraction toward the closing figure (a line drawn
// from the closing figure back to the first, by the arc left to draw) times
// the share of the offset its end there carries (lineShiftShare).
SketchDocument laidOutReading(const SketchDocument& d, Vec2 offset);

// How much of a layout offset a line's end toward the closing figure carries, 0..1: 1 where it ends at the
// closing figure's joint as drawn (the line drawn on to the figure beside), 0 where it ends where that joint is
// read (the line drawn about the first figure), between by its projection on the offset.
double lineShiftShare(Vec2 lineEnd, Vec2 closingJoint, Vec2 offset);

// The arc fraction toward the closing figure at each point of a line on
// `joint` (0 at the initial figure's end): the line's own direction, or its
// reverse when it starts nearer the closing figure's joint.
std::vector<double> towardClosing(const SketchDocument& d, const std::vector<Vec2>& line, SketchJoint joint);

}  // namespace ms
