// Editing by redrawing (paper 001, section 5, Figure 9): after a result is
// applied the artist overdraws part of a trajectory line, redraws it whole,
// or drags a joint of the initial or closing figure, and the 3D motion
// follows. Every edit re-refines the *source* segment against the edited
// sketch (so edits never accumulate drift) and pushes the previous state on
// an undo stack.
//
// An edit keeps the lines' timing where it did not touch them
// (carryLineTimes): after an overdraw, the frames on the parts of the line
// before and after the new stroke stay where they were along it, and only
// the frames on the replaced part are timed again, across the new stroke.
// Timed afresh instead, the whole line is re-timed to its new length and
// the motion moves outside the edit too. And where no line was re-timed, the
// motion stays the one shown before the edit (EditOptions::keepMotion): the
// new refinement is cross-faded into it over a few frames beside the
// re-timed ones, so an overdraw changes the motion where the stroke is and
// nowhere else (bench_refine_heldout --redraw 1 measures each way).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "refine/refine.h"
#include "sketch/document.h"

namespace ms {

// Overdraw: the new stroke replaces the part of `line` between the line
// points nearest to the stroke's first and last points, when both are
// within `snapPx` of the line (the stroke is reversed if drawn against the
// line's direction). Otherwise the stroke replaces the whole line.
std::vector<InkPoint> overdrawLine(const std::vector<InkPoint>& line, const std::vector<InkPoint>& stroke,
                                   double snapPx = 30.0);

// The timing a line keeps across an edit: `before` was timed as `times`,
// `after` is the edited line. Where `after` keeps before's first and last
// points (an overdraw), frames on the kept start keep their places, frames on
// the kept end keep theirs (moved along by the middle's change of length),
// and frames on the replaced part are NaN: timed anew across the new part.
// A longer new part needs the motion to go faster there: the frames timed
// anew may cross it at most twice as fast, on average, as they crossed the
// line before (a joint that held still counted at the line's mean speed);
// beyond that, kept frames beside it are timed anew too, alternately on
// either side. An unchanged line keeps `times`; a line that keeps neither end
// (redrawn whole) keeps nothing (empty arc).
LineTime carryLineTime(const std::vector<InkPoint>& before, const LineTime& times,
                       const std::vector<InkPoint>& after, int easeFrames = 0);
// Per trajectory of `after`: carried from `before`'s trajectory of the same
// index, joint and pen timing (Trajectory::penTiming), else nothing kept.
LineTimes carryLineTimes(const SketchDocument& before, const LineTimes& times, const SketchDocument& after,
                         int easeFrames = 0);

enum class EditedFigure { Initial, Closing };

struct EditState {
  SketchDocument sketch;
  RefineResult result;
};

// How an edit treats what it did not touch.
struct EditOptions {
  bool keepLineTiming = true;  // the lines keep their timing where the edit left them alone (carryLineTimes)
  int timingEaseFrames = 2;    // keepLineTiming: frames beside the re-timed ones timed anew too (carryLineTimes)
  bool keepMotion = true;      // with keepLineTiming: frames on which no line was re-timed keep the previous
                               // motion, when the end figures are unchanged (not after a figure's joint moved)
  int fadeFrames = 8;          // keepMotion: the new motion fades into the previous one over this many frames
  // keepMotion: a fade where a line's joint, faded, strays more than this
  // from between the two motions' projections (px) moves outward, the new
  // motion taking more frames, until it does not (0: the fade stays beside
  // the re-timed frames).
  double fadeTolerancePx = 3.0;
};

// Refines `source` to the edited sketch as an edit of `previous`: the state
// shown before it, refined from the same source, camera and options (null:
// a first refinement, refineSegment as it is). The result's metrics are the
// cross-faded motion's, measured along its lines' timing (lineTimes) as
// restoreSavedMotion measures it (the session's too); when the motion was
// kept, RefineResult::editWeights says per frame how much of it changed.
// `cancelRequested`: as RefineCall's.
Expected<RefineResult> refineEdit(const Clip& source, const JointRoles& roles, const SketchCamera& camera,
                                  const RefineOptions& options, const EditState* previous,
                                  const SketchDocument& edited, const EditOptions& edit = {},
                                  const std::function<bool()>& cancelRequested = {});

struct EditSession {
  Clip source;  // the retrieved segment, never modified
  JointRoles roles;
  SketchCamera camera;
  RefineOptions options;
  EditState current;
  std::vector<EditState> undoStack;  // most recent last
  EditOptions edit;
  // The lines' timings, remembered across edits (options.lineTiming.memo
  // points here).
  std::shared_ptr<LineTimingMemo> timingMemo = std::make_shared<LineTimingMemo>();
};

// Refines `source` to `sketch` and starts a session on the result.
Expected<EditSession> startEditSession(Clip source, const JointRoles& roles, const SketchDocument& sketch,
                                       const SketchCamera& camera, const RefineOptions& options = {});

// Each edit returns an Error (and changes nothing) for a bad trajectory
// index, an empty stroke, or a joint the figure does not have.
std::optional<Error> overdrawTrajectory(EditSession& s, int trajectory, const std::vector<InkPoint>& stroke,
                                        double snapPx = 30.0);
std::optional<Error> redrawTrajectory(EditSession& s, int trajectory, const std::vector<InkPoint>& stroke);
std::optional<Error> dragFigureJoint(EditSession& s, EditedFigure figure, SketchJoint joint, Vec2 canvasPosition);
// Restores the state before the last edit; false when there is none.
bool undoEdit(EditSession& s);

}  // namespace ms
