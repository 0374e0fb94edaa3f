// Named commands over the application state: every change a panel makes
// goes through one of these, and every document edit records undo.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "ui/app_state.h"
#include "ui/motion_edit.h"

namespace ms::ui {

// topic: what the message is about (Message::topic); "" = the status line only.
void postMessage(AppState& s, Message::Tier tier, std::string text, std::string topic = "");
// The same for a message about the Sketch tab's applied motion (Message::tab): refining, refined, failed.
void postSketchTabMessage(AppState& s, Message::Tier tier, std::string text);
void clearMessages(AppState& s, const std::string& topic);  // the condition was fixed, or the step changed
const char* stepTopic(WorkflowStep step);                    // a step's messages show in that step
const Message* latestMessage(const AppState& s, const std::string& topic);  // null when none
// What the status line shows: the newest message, unless it has no topic and
// the sketch changed since it was posted ("Saved x", "New sketch: ..." are
// stale after the next stroke), or it is another side tab's (Message::tab);
// null when nothing current is left to say.
const Message* statusLineMessage(const AppState& s);
// The topic of the failed-open message; Dismiss (and a later New or Open) clears it.
inline constexpr const char* kOpenErrorTopic = "open-error";
void dismissDocumentError(AppState& s);
// What the failed-open box says about the canvas: a new empty sketch, or the one the user had, unchanged.
std::string documentErrorNote(const AppState& s);
// The status line's counts, each noun agreeing with its number: "1 ink point   2 lines   library: 1 clip".
std::string statusCounts(const AppState& s);
// A joint as the user reads it: "left elbow" for l_elbow (the character's left).
std::string jointDisplayName(SketchJoint j);
// A bone named by its joints in the user's words: "l_knee-l_ankle" -> "left knee-ankle"
// (a name it cannot read is returned as it is).
std::string boneDisplayName(const std::string& bone);
// What a sketch still needs before Find motion, in the user's words (one
// line per figure: "The T-pose still needs: root, neck, ... (click on the
// figure to place them)"); "" when it is complete.
std::string missingForSearch(const SketchDocument& d);

// --- document edits (all undoable)
void beginStroke(AppState& s, Vec2 canvas, double time, double pressure, double tiltX, double tiltY);
void extendStroke(AppState& s, Vec2 canvas, double time, double pressure, double tiltX, double tiltY);
void endStroke(AppState& s);  // commits the live stroke to the active layer ("Draw stroke")
void beginErase(AppState& s);  // at the start of an eraser drag: the drag is one undo step
void eraseAt(AppState& s, Vec2 canvas, double radiusCanvas);  // removes strokes under the eraser
void setJoint(AppState& s, Layer layer, SketchJoint j, Vec2 canvas, const std::string& label = "Place joint");
void clearJoint(AppState& s, Layer layer, SketchJoint j);
void acceptJointSuggestions(AppState& s, Layer layer);  // fills one figure's missing joints from its strokes
// Suggest in step 3: every drawn figure with a required joint missing, the
// T-pose first (the postures are then read with its proportions), in one
// undo step; one message saying what was placed and which are guesses.
void suggestJointsOnEveryFigure(AppState& s);
// Swaps the figure's left and right labels (sketch/facing.h flipSides): the
// figure then faces the other way. Undoable; a figure without labels is left.
void flipFigureSides(AppState& s, Layer layer);
// Which way step 3 says the figure faces: "towards you", "away from you" (sketch/facing.h), "side on" when its
// left and right joints are placed but neither side is clearly on the screen's right (a side view: Flip still
// swaps them), "not known yet" when no left or right joint is placed.
std::string facingDisplay(const Figure& f);
void clearLayer(AppState& s, Layer layer);
void rebindTrajectory(AppState& s, int trajectory, SketchJoint j);
// The joint of `f` a line starting at `p` is drawn for: the nearest, or of joints within `tie` canvas px of the
// nearest the one lines are most often drawn for (the root before a hip on it, then hands, feet, the head);
// `distance` gets the nearest's distance. The root when `f` has no joint.
SketchJoint lineJointAt(const Figure& f, Vec2 p, double tie, double* distance = nullptr);
// The placed joint of `f` a press at `p` (canvas px) grabs: the nearest within `radius`, nullopt when none is
// (two joints a few pixels apart, as a side view's shoulders: the one pressed on, whatever their order). Where
// `chosen` (the joint picked in step 3's list) is placed within `radius` it wins over a nearer one: a joint on top
// of another (a side view's neck on its shoulder, a knee dragged onto the other) can be picked and moved.
std::optional<SketchJoint> jointUnderPress(const Figure& f, Vec2 p, double radius,
                                           std::optional<SketchJoint> chosen = std::nullopt);
// The line of `d` whose start a press at `p` grabs: the nearest start within `radius`, nullopt when none is.
std::optional<int> lineStartUnderPress(const SketchDocument& d, Vec2 p, double radius);
void setTrajectoryPenTiming(AppState& s, int trajectory, bool on);  // undoable (Trajectory::penTiming)
// How long the motion takes (SketchDocument::durationSeconds; nullopt: any), undoable; a value out of
// (0, kMaxSketchDurationSeconds] or the same as now is ignored. Results refresh as after a stroke.
void setSketchDuration(AppState& s, std::optional<double> seconds);
bool generateTPoseFromLibrary(AppState& s);  // needs a loaded library skeleton
void undo(AppState& s);
void redo(AppState& s);

// --- selection (not undoable)
void setLayer(AppState& s, Layer l);
void setTool(AppState& s, Tool t);
void setStep(AppState& s, WorkflowStep step);
// The step a document just put in place (--open, File > Open, a recovered autosave, New) starts on: where it
// needs work. Step 3 (the labels) once the T-pose and the initial posture are drawn (ink or a root), labelled or
// not; before that step 2 when the T-pose has its root, else step 1 (a T-pose of ink alone may be unfinished).
// Every way of replacing the document opens it through this, so the same sketch shows the same step however it
// came; a motion saved with the sketch then moves on to step 5 once it is shown.
WorkflowStep stepDocumentNeeds(const SketchDocument& d);
// A click on a step's header in the left panel: another step's opens that step (setStep); the open step's own
// folds it shut, or opens it again, so all five headers fit the panel (a 1024x600 window hides steps 4 and 5
// under step 3's joint list). Any step change opens the step.
void clickStepHeader(AppState& s, WorkflowStep step);
// Whether a click now goes past the step's controls: one within half a second of a click on a step's header,
// which moved the panel (the rest of a double-click, or a quick second click, would land on whatever control
// came under the pointer, such as step 3's Flip).
bool stepContentIgnoresClick(const AppState& s, bool clicked);
void nextLabelJoint(AppState& s);  // advances labelJoint to the next missing joint of the layer

// --- files
// Whether the document differs from the saved file (its content, not an
// edit count: undoing back to the saved state is no unsaved change).
bool hasUnsavedChanges(AppState& s);
// Runs `run` (an action that replaces the document: New, Open, Quit) now
// when nothing is unsaved, else keeps it in s.pendingReplace for the
// user's answer (the prompt of drawPrompts, or resolvePendingReplace).
// `what` names it for the prompt ("opening x.msketch.json").
void replaceDocument(AppState& s, std::string what, std::function<void(AppState&)> run);
void markDocumentSaved(AppState& s);  // the document as it is now is the saved file's content
enum class UnsavedChoice { save, discard, cancel };
// Save: saves (to the sketch's file, else --save-path, else the Save-as
// dialog, the action running once it saved), then runs the action;
// Discard runs it; Cancel drops it, the document untouched.
void resolvePendingReplace(AppState& s, UnsavedChoice c);
// The File menu's New / Open (after choosing the file) / Quit, through replaceDocument.
void requestNew(AppState& s);
void requestOpen(AppState& s, const std::string& path);
void requestQuit(AppState& s);
void newDocument(AppState& s);  // at once, unsaved changes or not; back to step 1 (the T-pose)
// Errors go to documentError, never a crash (the sketch and its step then stay); an opened sketch starts on
// stepDocumentNeeds.
bool openDocument(AppState& s, const std::string& path);
// View > Fit canvas: the whole paper in view, unrotated; New does it (not the
// last sketch's zoom or fitted view). Open keeps the view for a drawing inside the paper.
void fitCanvas(AppState& s);
// View > Fit drawing: the view shows every figure joint, stroke and line (the
// canvas when there are none); until the canvas panel has a size it is done
// there (fitDrawingPending). openDocument does it for a drawing that leaves
// the canvas (a dash drawn from its start pose's place ends beyond it).
void fitDrawing(AppState& s);
// The rectangle (canvas pixels, lo and hi corners) of every figure joint,
// stroke point and line point of the document, leaving out points far
// outside the canvas (farOutsideCanvas); nullopt when it has none.
std::optional<std::pair<Vec2, Vec2>> drawingBounds(const SketchDocument& d);
bool saveDocument(AppState& s, const std::string& path);  // "" = documentPath, else savePath
// Writes recoveryPath when due: an edit not autosaved yet, or a stroke still
// being drawn that grew since the last autosave (every autosaveSeconds; a
// finished stroke at once, at pen-up). With s.recoveryWriter the write is
// handed to its worker (true = handed over; a failure shows at a later call).
bool autosaveIfDue(AppState& s);
// What the recovery file holds: the document as saved, plus the stroke being
// drawn, placed as pen-up would place it (its layer's strokes, a new
// trajectory line, or an overdraw of one when a motion is applied).
SketchDocument documentWithLiveStroke(const AppState& s);
// What the autosave takes on the UI thread (copies: the document with the
// live stroke, the motion and keys as objects) and what its worker makes of
// it: renderRecovery(recoverySnapshot(s)) == serializeSketch(documentWithLiveStroke(s)).
struct RecoverySnapshot {
  SketchDocument document;
  SavedBlocks blocks;
};
RecoverySnapshot recoverySnapshot(const AppState& s);
std::string renderRecovery(const RecoverySnapshot& snapshot);
// Removes the recovery file and its ".origin" (after a write in flight ends,
// dropping a queued one): saving, discarding the offer, a clean quit.
void removeRecoveryFiles(AppState& s);
void checkRecovery(AppState& s);                          // at start-up: offer the recovery file
void acceptRecovery(AppState& s);                         // the autosave replaces the sketch, on stepDocumentNeeds
void discardRecovery(AppState& s);

// --- library and 3D view
void openLibrary(AppState& s, const std::string& path);  // loads clips; sets libraryMessage when empty
// `mirrored`: the clip's mirror image (motion/mirror.h).
void showClip(AppState& s, int clipIndex, int startFrame = 0, int endFrame = -1, bool mirrored = false);
void advancePlayback(AppState& s, double dt);
void setFrame(AppState& s, int frame);
void viewFromSketchCamera(AppState& s);
void followRoot(AppState& s);  // with s.followRoot: the orbit centre moves with the body root (x, z)
void runRetrieval(AppState& s);          // searches now (start-up flags, tests)
void startRetrieval(AppState& s);        // searches on a worker thread (the Find motion button)
void pollRetrieval(AppState& s);         // each frame: shows a finished search's results
// Before AppState::clips changes: the running search (its worker reads the
// clips) is waited for and its results shown, indexed by the clips it read.
void finishRetrievalBeforeClipsChange(AppState& s);
// Each frame: with s.resultsAsYouDraw, searches again after an edit once the
// sketch is complete (not while the pen is down, a search runs, or a motion
// is applied); the best result shows in the 3D view when it lands.
void searchAsYouDraw(AppState& s);
void cancelRetrieval(AppState& s);       // drops the running search's answer
bool retrievalRunning(const AppState& s);
void chooseResult(AppState& s, int index);
// Search tab: runs the query in s.search.query (or the chosen sketch result,
// or the take); results and histograms land in s.search; errors go to the
// status bar. run*: now (start-up flags, tests); start*: on a worker thread
// (the buttons), the window keeps drawing, the answer lands in pollSearchJob.
void runHistogramSearch(AppState& s);
void startHistogramSearch(AppState& s);
void selectSearchHit(AppState& s, int index);  // shows it in the 3D view, shows its histograms
void searchFromSelectedHit(AppState& s);       // the selected hit becomes the query (on a worker)
void addKeyPoseFromView(AppState& s);          // the 3D view's clip and frame become a key pose
// The chosen sketch result's first and last frames (the 3D postures of the
// initial and closing figures) become the key poses.
void keyPosesFromSketch(AppState& s);
void clearKeyPoses(AppState& s);
void runKeyPoseSearch(AppState& s);
void startKeyPoseSearch(AppState& s);
// The Search tab's worker job (SearchJob): starts `work` now, or, while a
// search runs, marks a running one of the same kind superseded (its answer
// is dropped; its progress.cancel asks it to stop) and queues `work`
// (replacing a queued one of that kind) to start when the running one ends.
void startSearchJob(AppState& s, SearchKind kind, std::string what, SearchWork work);
void pollSearchJob(AppState& s);           // each frame: installs a finished search's answer, starts the next
void cancelSearchJob(AppState& s);         // drops the running search's answer and any queued search
bool searchJobRunning(const AppState& s);  // a search whose answer will land runs or waits

}  // namespace ms::ui
