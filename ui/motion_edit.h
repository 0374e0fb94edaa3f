// Applying a Find-motion result and editing it by redrawing (issue 5,
// paper 001 section 5). Applying refines the chosen segment to the sketch
// (refine/redraw.h's EditSession holds the source segment, roles, camera and
// options). From then on the refined motion follows the document: whenever
// the parts that refinement reads change (the initial and closing joints,
// the trajectory lines), the segment is re-refined from its source on a
// worker thread and the 3D view shows the result when it lands. The input
// never waits for it.
//
// Undo and redo are the document's: every refined motion is kept by the
// document state it was refined for, so undoing an overdraw brings back the
// previous stroke and, at once, the motion that went with it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sketch/document.h"
#include "sketch/saved_keys.h"
#include "sketch/saved_motion.h"
#include "ui/app_state.h"

namespace ms::ui {

// Refines the chosen result (s.chosenResult) to the sketch; the motion shows
// when refinement lands. Needs a result with a camera and joint roles. With
// the sketch's duration, the segment is first played over it where that keeps
// the motion what it is (refine/refine.h retimeSegment, as `refine
// --duration`), and edits refine on from the retimed segment. Changing the
// duration while a motion is applied (or undoing the change) plays the
// segment over the new one and refines it again afresh, as Apply would (the
// motions kept for undo under the old timing are forgotten).
bool applyChosenResult(AppState& s);
// Refines the applied segment again as if first applied: over the sketch's
// duration, every frame, the lines timed anew, nothing kept of the shown
// motion (edits keep it where their stroke was not; after many edits their
// seams add up).
void refineAfresh(AppState& s);
// Stops editing: the 3D view goes back to the unrefined library clip.
void dropAppliedMotion(AppState& s);
bool motionApplied(const AppState& s);
// A motion is applied from frames startFrame..endFrame of clip `clipIndex` (mirrored or not): showing that
// segment keeps it.
bool appliedMotionIs(const AppState& s, int clipIndex, int startFrame, int endFrame, bool mirrored);
// A motion is applied and the 3D view shows its clip (s.previewClip, frames s.rangeStart..s.rangeEnd: the
// segment's, or as many as the motion has when it was played over the sketch's duration).
bool appliedMotionShown(const AppState& s);
// Turns the capture's cleanup low-pass (AppState::cleanupCapture) on or off;
// an applied motion is refined again under the new setting (the motions
// refined under the old one are forgotten, and a refinement still running
// under it is not shown).
void setCaptureCleanup(AppState& s, bool on);
bool motionRefining(const AppState& s);  // a refinement is running on the worker
// Once a frame: restores the motion saved with the sketch (once the library
// has its clip; a sketch edited since it was refined is refined on from it
// as an edit), collects a finished refinement, starts the next one when the
// document changed, installs cached motions (undo / redo) at once.
void updateMotionEdit(AppState& s);
// Waits for a running refinement (at exit).
void finishMotionEdit(AppState& s);
// The motion saving the sketch writes with it (refine/saved_motion.h): the
// shown refined motion, else the one read with the sketch and not restored
// (AppState::savedMotion); null when there is none.
std::shared_ptr<const SavedMotion> motionToSave(const AppState& s);
// What identifies the motion saving would write (0 = none): the shown
// refined motion's clip, range, cleanup and the sketch it was refined for,
// or the one read with the sketch and not restored. For telling unsaved
// changes without serializing the motion.
std::uint64_t motionToSaveIdentity(const AppState& s);
// The sketch document as saving writes it: s.doc with its "motion".
SketchDocument documentToSave(const AppState& s);
// What documentToSave adds to s.doc's extras: the motion and the Keys tab's
// edits, as objects (cheap to take on the UI thread; withSavedBlocks turns
// them into JSON, which the autosave does on its worker).
struct SavedBlocks {
  std::shared_ptr<const SavedMotion> motion;
  std::optional<SavedKeys> keys;
};
SavedBlocks blocksToSave(const AppState& s);
SketchDocument withSavedBlocks(SketchDocument d, const SavedBlocks& blocks);
// Takes the saved motion out of a document just read (it is not part of the
// sketch the user edits) into AppState::savedMotion, to be restored by
// updateMotionEdit once the library has its clip; a malformed one is
// reported and dropped, the sketch still opens.
void takeSavedMotionOf(AppState& s, SketchDocument& doc, const std::string& fileName);
// Writes the shown refined motion on the source skeleton (atomic): glTF 2.0
// when the path ends in .gltf or .glb (motion/gltf_write.h), else BVH.
bool exportMotion(AppState& s, const std::string& path);
// The shown refined motion (named <clip>_refined), or nullopt when none is shown.
std::optional<Clip> shownRefinedMotion(const AppState& s);

// What the panels show about the applied motion.
struct MotionEditInfo {
  bool applied = false, refining = false;
  bool shown = false;            // a refined motion is shown (refined, or opened with the sketch)
  double refiningSeconds = 0;    // how long the running refinement has run
  int refinements = 0;           // completed refinements since applying
  double lastRefineMs = 0;       // wall time of the last one
  double initialErrorPx = 0, closingErrorPx = 0, trajectoryErrorPx = 0;
  int lines = 0;  // the sketch's trajectory lines (none: the summary says nothing of lines)
  // Each end figure read in the drawing's proportions (refine/metrics.h
  // FigureAgreement): bones compared (0: not compared), their mean angle to
  // the drawn bones in degrees, and the bones left unmet in the user's words
  // ("left knee-ankle").
  int initialBones = 0, closingBones = 0;
  double initialAngleDegrees = 0, closingAngleDegrees = 0;
  std::vector<std::string> initialUnmet, closingUnmet;
  // The closing figure was read as drawn beside the first, the motion in place (RefineResult::laidOutBy).
  bool closingLaidOut = false;
  std::string clipName;
  int startFrame = 0, endFrame = 0;  // the refined segment's first and last frame in the clip
  // The sketch's duration the motion was applied for (none: no duration); the segment's own seconds and those
  // it plays over (equal when not retimed); why it was not retimed (refine.h SegmentRetiming).
  std::optional<double> durationAsked;
  double segmentSeconds = 0, playedSeconds = 0;
  std::string durationNote;
  // The shown motion's frames (0 = the segment's first) the last edit
  // changed, fully or in part (RefineResult::editWeights), as [first, last]
  // ranges; empty when the motion was refined without keeping any of the
  // previous one (a first refinement, a moved figure joint, a line added or
  // removed).
  std::vector<std::pair<int, int>> editedFrames;
};
MotionEditInfo motionEditInfo(const AppState& s);

// How the shown motion agrees with the drawing, for the user: the bones'
// angle to each figure and the lines' distance ("bones 3.1° / 4.2° from the
// figures, lines 4.0 px", the lines left out when there are none), then what was left unmet (named up to two bones a
// figure, else counted: "not met: left knee-ankle on the initial posture, 5
// bones of the closing"); the end poses in pixels where no figure was
// compared. unmetBonesList names them all, a line per figure ("" if none).
std::string refinementSummary(const MotionEditInfo& info);
std::string unmetBonesList(const MotionEditInfo& info);
// What became of the sketch's duration, for the user ("" without one): "Played over 2.40 s for the duration
// (the motion's own 1.97 s)", or "Duration not applied: " and why.
std::string durationSummary(const MotionEditInfo& info);
std::string lowerFirst(std::string text);  // "Played ..." -> "played ..." (after a semicolon)
// How the summary reads: met (every drawn bone met), close (some left unmet,
// both figures' mean bone angle within kCloseSummaryDegrees: the pose looks
// as drawn, a loose drawing's bones beyond their precision), off (a figure's
// mean angle beyond it: the motion visibly differs from the drawing).
enum class SummaryTone { met, close, off };
constexpr double kCloseSummaryDegrees = 8;
SummaryTone refinementTone(const MotionEditInfo& info);

// The parts of a sketch refinement reads (figure joints, trajectory lines
// with their joints and points), hashed: equal keys give equal motions.
std::uint64_t refinementKey(const SketchDocument& doc);

// Pen-up on the trajectory layer while a motion is applied: how the stroke
// changes the document. Which line it overdraws or redraws, if any, is
// sketch/stroke_edit.h classifyLineStroke's; an overdrawn line's new points
// come from refine/redraw.h overdrawLine, a redrawn line's are the stroke's.
struct TrajectoryStrokeEdit {
  enum Kind { newLine, overdraw, redraw } kind = newLine;  // as LineStrokeTarget::Kind
  int trajectory = -1;
  std::vector<InkPoint> points;  // the line's new points (overdraw / redraw)
};
TrajectoryStrokeEdit classifyTrajectoryStroke(const SketchDocument& doc, const std::vector<InkPoint>& stroke,
                                              double snapCanvas);

}  // namespace ms::ui
