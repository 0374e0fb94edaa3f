// Editing by redrawing (paper 001, section 5, Figure 9): after a result is
// applied the artist overdraws part of a trajectory line, redraws it whole,
// or drags a joint of the initial or closing figure, and the 3D motion
// follows. Every edit re-refines the *source* segment against the edited
// sketch (so edits never accumulate drift) and pushes the previous state on
// an undo stack.
#pragma once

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

enum class EditedFigure { Initial, Closing };

struct EditState {
  SketchDocument sketch;
  RefineResult result;
};

struct EditSession {
  Clip source;  // the retrieved segment, never modified
  JointRoles roles;
  SketchCamera camera;
  RefineOptions options;
  EditState current;
  std::vector<EditState> undoStack;  // most recent last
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
