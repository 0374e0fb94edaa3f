// Named commands over the application state: every change a panel makes
// goes through one of these, and every document edit records undo.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "ui/app_state.h"

namespace ms::ui {

void postMessage(AppState& s, Message::Tier tier, std::string text);

// --- document edits (all undoable)
void beginStroke(AppState& s, Vec2 canvas, double time, double pressure, double tiltX, double tiltY);
void extendStroke(AppState& s, Vec2 canvas, double time, double pressure, double tiltX, double tiltY);
void endStroke(AppState& s);  // commits the live stroke to the active layer ("Draw stroke")
void beginErase(AppState& s);  // at the start of an eraser drag: the drag is one undo step
void eraseAt(AppState& s, Vec2 canvas, double radiusCanvas);  // removes strokes under the eraser
void setJoint(AppState& s, Layer layer, SketchJoint j, Vec2 canvas, const std::string& label = "Place joint");
void clearJoint(AppState& s, Layer layer, SketchJoint j);
void acceptJointSuggestions(AppState& s, Layer layer);  // fills the missing joints from suggestJoints
void clearLayer(AppState& s, Layer layer);
void rebindTrajectory(AppState& s, int trajectory, SketchJoint j);
bool generateTPoseFromLibrary(AppState& s);  // needs a loaded library skeleton
void undo(AppState& s);
void redo(AppState& s);

// --- selection (not undoable)
void setLayer(AppState& s, Layer l);
void setTool(AppState& s, Tool t);
void setStep(AppState& s, WorkflowStep step);
void nextLabelJoint(AppState& s);  // advances labelJoint to the next missing joint of the layer

// --- files
void newDocument(AppState& s);
bool openDocument(AppState& s, const std::string& path);  // errors go to documentError, never a crash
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
bool autosaveIfDue(AppState& s);                          // writes recoveryPath when dirty and due
void checkRecovery(AppState& s);                          // at start-up: offer the recovery file
void acceptRecovery(AppState& s);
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
void cancelRetrieval(AppState& s);       // drops the running search's answer
bool retrievalRunning(const AppState& s);
void chooseResult(AppState& s, int index);
// Search tab: runs the query in s.search.query (or the chosen sketch result);
// results and histograms land in s.search; errors go to the status bar.
void runHistogramSearch(AppState& s);
void selectSearchHit(AppState& s, int index);  // shows it in the 3D view, loads its histograms
void searchFromSelectedHit(AppState& s);       // the selected hit becomes the query
void addKeyPoseFromView(AppState& s);          // the 3D view's clip and frame become a key pose
// The chosen sketch result's first and last frames (the 3D postures of the
// initial and closing figures) become the key poses.
void keyPosesFromSketch(AppState& s);
void clearKeyPoses(AppState& s);
void runKeyPoseSearch(AppState& s);

}  // namespace ms::ui
