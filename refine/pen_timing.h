// Timing from the pen (Trajectory::penTiming): a line drawn with it on gives
// the motion the pace the hand drew it at, slow where the hand drew slowly,
// instead of a pace from the line's shape and the source motion
// (refine/line_timing.h). Frame f of an n-frame segment takes the drawn point
// the pen had reached at the share f / (n - 1) of the line's drawing time
// (from the end at the initial figure). Pen time is the sum of the points'
// time steps, each clamped to [0, kMaxPenStepSeconds]: a pause in the middle
// of a line holds the joint there, a pause longer than that is not a longer
// hold, and the pieces an overdraw spliced in (their own strokes' clocks)
// keep their own pace. Kept frames (an edit's, refine/redraw.h) stay where
// they are; the frames between two kept ones are paced by the pen between
// them. Units: px, seconds, frames.
#pragma once

#include "refine/line_timing.h"
#include "sketch/document.h"

namespace ms {

inline constexpr double kMaxPenStepSeconds = 0.25;

// `t`'s timing for `frames` frames (>= 2), measured along the line as drawn
// (fromLast = false). `runsBackward`: the segment starts at the line's last
// point (sketchLineRunsBackward). `kept`: empty, or one arc per frame (NaN:
// timed anew). A line without pen time (every step 0) returns `kept` as it is.
LineTime penPacedLineTime(const Trajectory& t, int frames, bool runsBackward, const LineTime& kept = {});

}  // namespace ms
