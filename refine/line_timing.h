// When, along its drawn line, each frame of a segment should be: the time
// correspondence between a drawn trajectory line and the frames (used by the
// solve and by the trajectory metric, refine/trajectory.h).
//
// A drawn line has a shape but no timing. Two ways to give it one:
//  - LineTiming::ArcFraction: frame f, at arc fraction u_f of the source
//    segment's projected path of that joint, takes the drawn point at the
//    same fraction (the source's pace along its own path).
//  - LineTiming::MinimumJerk (default): the drawn arc length s_f of every
//    frame minimises the jerk of the target point gamma(s_f) (its third
//    difference, px / frame^3) plus a prior that keeps s_f near the source's
//    pace u_f L (weight `sourcePace` per px), s monotone, s_0 = 0 and
//    s_{n-1} = L, the ends on the end figures. Where the source's joint holds
//    still (`still` frames: slower than holdSpeed, a planted foot, a resting
//    hand) s_f stays u_f L, so the target holds still there exactly as under
//    the arc fraction: a walk's ankle line keeps its steps where the source's
//    feet are planted, and the foot policy's decisions are unchanged. A hand traces a path with the
//    least jerk (Flash & Hogan 1985): it slows where the path turns. Under
//    the arc fraction, a drawn line whose turns do not fall where the
//    source's path turns (a wave of another amplitude, a walk's arm swing of
//    another length) is crossed at full speed at its turn-arounds, and the
//    targets jerk 2-4x more than the clip the line was drawn from (bench
//    case walk: drawn clip's wrist path 5.4 px/f^3, arc-fraction targets
//    19.0). Solved with Ceres (one scalar per frame, banded).
//
// Kept timing (editing, refine/redraw.h): a line can carry where each frame
// was along it (a LineTime, from an earlier refinement). Kept frames stay
// at their places; frames marked NaN are timed anew between their kept
// neighbours by the same rule (the source's pace across that part, and
// under MinimumJerk the least jerk with the kept frames held). An overdraw
// keeps the frames on the parts of the line it did not touch, so the motion
// there stays as it was, and only the redrawn part is timed again.
// Units: px and frames.
#pragma once

#include <memory>
#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "motion/math.h"
#include "recon/camera.h"

namespace ms {

enum class LineTiming { ArcFraction, MinimumJerk };
const char* lineTimingName(LineTiming t);  // "arc-fraction" / "minimum-jerk"

class LineTimingMemo;

struct LineTimingOptions {
  LineTiming mode = LineTiming::MinimumJerk;
  double sourcePace = 0.1;  // MinimumJerk: weight of |s_f - u_f L| (px) against the jerk (px / frame^3)
  double holdSpeed = 0.3;   // file units per frame (cm; 9 cm/s, a resting hand): still below it. 1 cm/frame held
                            // a walk's wrists at their slow swing ends, where the timing matters (bench walk
                            // wrist 1.75x -> 1.71x the source's jitter at 0.3)
  int maxIterations = 30;
  // Remembers minimum-jerk answers for asks that repeat (null: each ask is
  // timed afresh). Its owner keeps it alive while the options are in use.
  LineTimingMemo* memo = nullptr;
};

// The last few minimum-jerk timings with their inputs: one refinement asks
// for each line's timing three times (the solve, the trajectory metric, the
// kept plants), a redraw again for the lines it left alone. Thread-safe.
class LineTimingMemo {
 public:
  LineTimingMemo();
  ~LineTimingMemo();
  LineTimingMemo(const LineTimingMemo&) = delete;
  LineTimingMemo& operator=(const LineTimingMemo&) = delete;
  bool find(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn, const LineTimingOptions& options,
            const std::vector<char>& still, const std::vector<double>& kept, std::vector<double>& out) const;
  void add(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn, const LineTimingOptions& options,
           const std::vector<char>& still, const std::vector<double>& kept, const std::vector<double>& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One line's timing: per frame, the arc length (px) of its drawn point along
// the line, measured from the line's first point as drawn, or from its last
// when `fromLast`. NaN: not kept (timed anew).
struct LineTime {
  std::vector<double> arc;
  bool fromLast = false;
};
// Per sketch trajectory (same index); an empty `arc` times that line afresh.
using LineTimes = std::vector<LineTime>;

// Arc lengths along `orientedDrawn` (px from its first point) of the drawn
// point matched to every frame of `sourcePath` (one per frame; frame 0 at 0,
// the last frame at the line's length). `orientedDrawn` runs from frame 0's
// end (orientedSketchLine). `still` (empty, or one per frame): where the
// source's joint holds still. `kept` (empty, or one per frame, measured along
// `orientedDrawn`): the frames' kept places, NaN where timed anew (the two
// end frames are always at the line's ends).
std::vector<double> timeDrawnLineArcs(const std::vector<Vec2>& sourcePath, const std::vector<Vec2>& orientedDrawn,
                                      const LineTimingOptions& options = {}, const std::vector<char>& still = {},
                                      const std::vector<double>& kept = {});
// The same as points on the line (one per frame).
std::vector<Vec2> timeDrawnLine(const std::vector<Vec2>& sourcePath, const std::vector<Vec2>& orientedDrawn,
                                const LineTimingOptions& options = {}, const std::vector<char>& still = {},
                                const std::vector<double>& kept = {});

// The same for skeleton joint `joint` of the source segment `timing` under
// `camera`: its projected path, and its still frames: speed below
// options.holdSpeed (central difference), and for an ankle or toe every
// frame where the source plants that foot's ankle or toe
// (detectFootContacts; a foot rolling on its planted toe lifts the ankle).
std::vector<Vec2> timeDrawnLine(const Clip& timing, const JointRoles& roles, int joint, const SketchCamera& camera,
                                const std::vector<Vec2>& orientedDrawn, const LineTimingOptions& options = {},
                                const std::vector<double>& kept = {});
std::vector<double> timeDrawnLineArcs(const Clip& timing, const JointRoles& roles, int joint,
                                      const SketchCamera& camera, const std::vector<Vec2>& orientedDrawn,
                                      const LineTimingOptions& options = {}, const std::vector<double>& kept = {});

// `t`'s arcs measured from the other end of a line `lineLength` px long
// (NaN stays NaN); `t` itself when fromLast already equals `fromLast`.
LineTime measuredFrom(const LineTime& t, bool fromLast, double lineLength);

}  // namespace ms
