// The Keys tab (issue 23, paper 000 section 2): a motion seen as its key
// poses and edited through them. The left panel opens a motion (a library
// clip, or whatever the 3D view shows: a search hit, a retrieval result, a
// refined motion) and holds the edit buttons; the centre panel shows every
// key pose along the path over a strip of thumbnails, the selected key
// solid with its neighbours faint, and its wrists, ankles and root dragged
// with the mouse (two-bone IK, motion/key_edit.h); the timeline under the
// 3D view marks the keys, and the 3D view plays the motion through them.
// State of its own, held by AppState::keysTab; the work is done by motion/
// (extractKeyPoses, rebuildAroundKey, buildKeyPoseClip, key_edit.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/foot_plant.h"
#include "motion/joint_roles.h"
#include "motion/key_poses.h"
#include "sketch/document.h"
#include "sketch/saved_keys.h"
#include "ui/view_math.h"

namespace ms::ui {

struct AppState;
struct Scene;

struct KeysTabState {
  // --- the motion opened
  std::string sourceName;  // what was opened, for the panel and the default save name
  // Where the source comes from, so its edited keys are saved with the sketch (sketch/saved_keys.h):
  // the library clip `libraryClip` whole, its frames sourceFirst..sourceLast (mirrored or not), or,
  // with sourceCarried, a motion of its own (a refined motion, a sequence) on that clip's skeleton,
  // written into the sketch. "" = no library clip has its skeleton: not saved with the sketch.
  std::string libraryClip;
  int sourceFirst = -1, sourceLast = -1;  // -1: the whole clip
  bool sourceMirrored = false;
  bool sourceCarried = true;
  std::uint64_t revision = 0;        // bumped by every edit (unsaved changes, autosave)
  // keysSaveIdentity's cache: the hash of what keysToSave would write, for the state `hashedState`.
  mutable std::uint64_t hashedState = 0, savedContentHash = 0;
  std::optional<SavedKeys> pending;  // read with the sketch but not restored (no such clip): written back on save
  Clip source;                       // the motion as opened
  std::optional<JointRoles> roles;
  std::optional<FootRig> rig;
  int bodyRoot = -1;                  // the joint carrying the body (dragged to move it)
  std::vector<std::uint8_t> planted;  // source frames x 2 (detectPlantedFeet)
  double maxError = 2.0;              // cm, extraction tolerance
  double extractionError = 0;         // cm, the largest joint error of the extracted keys
  KeyInterpolationOptions interpolation;

  // --- the keys and the motion through them
  KeyPoseTrack track;
  Clip motion;                              // buildKeyPoseClip(track)
  std::vector<float> positions;             // motion's frames x joints x 3
  std::vector<std::vector<Vec3>> keyPoses;  // per key, #joints world positions
  std::vector<int> parents;                 // bones to draw (the body root has none above it)
  int selected = -1;                        // selected key
  bool edited = false;                      // the keys differ from the extraction
  double lastRebuildMs = 0;                 // wall time of the last rebuild after an edit

  // --- undo: snapshots of the track, like the sketch's EditHistory
  struct Snapshot {
    std::string label;
    KeyPoseTrack track;
    int selected = -1;
    bool edited = false;  // the keys differed from the extraction then (undo brings "nothing to save" back)
  };
  std::vector<Snapshot> undoStack, redoStack;

  // --- the key view (centre panel)
  ViewCamera camera;
  int dragJoint = -1;          // joint being dragged in the selected key
  int hoverJoint = -1;         // draggable joint under the mouse
  Vec3 grabOffset;             // the dragged joint minus the pointer's point (file units)
  double grabDepth = 0;        // the dragged joint's depth in the view at the press
  bool showNeighbours = true;  // the keys before and after the selected one, faint
  bool hideOthers = false;     // the other keys hidden (the paper's ContainerBox)
  int timelineDragKey = -1;    // key being dragged along the timeline
  bool moveRecorded = false;   // that drag's undo step is recorded

  // --- playback
  bool playing = false, loop = true;
  double time = 0;  // seconds into the motion
  int frame = 0;

  // --- the sequence editor: parts with ids (their place in the table), an
  // id sequence, joined by concatenateParts (motion/concat.h) into a motion
  // opened here, its seams marked on the timeline
  struct Part {
    std::string name;
    Clip clip;
  };
  std::vector<Part> parts;
  std::string sequenceText = "0,1,0";  // ids, comma separated
  int blendFrames = 10;
  std::vector<int> seams;  // of the open motion when it is a sequence: first frame of each cross-fade
  int partPick = -1;       // library clip chosen to add as a part

  std::string saveName;        // Save to library: the new clip's name
  std::string status;          // the last outcome, shown in the panel
  std::string pickFilter;      // the clip picker's filter text
  bool printView = false;      // --print-key-view: print the draggable joints' screen places (tests)
  std::string printedViewKey;  // what was printed last (printed again when it changes)
};

KeysTabState& keysTabState(AppState& s);
bool keysOpen(const AppState& s);  // a motion is open in the Keys tab

// --- commands (no ImGui): the panels and tests drive the tab through these
bool keysOpenClip(AppState& s, int clipIndex);  // a library clip
bool keysOpenShown(AppState& s);                // what the 3D view shows (a refined motion, a result, a hit)
bool keysOpenMotion(AppState& s, const Clip& motion, const std::string& name);
void keysExtract(AppState& s);  // key poses again from the source at maxError (undoable)
void keysSelect(AppState& s, int key);
void keysSetFrame(AppState& s, int frame);
// A drag of the selected key's joint: begin records undo, each move
// rebuilds the motion around the key (live), end finishes the step.
void keysBeginDrag(AppState& s, int joint);
void keysDragTo(AppState& s, Vec3 target);
void keysEndDrag(AppState& s);
bool keysAddKey(AppState& s);              // at the current frame
bool keysRemoveKey(AppState& s);           // the selected key
bool keysMoveKey(AppState& s, int frame);  // the selected key to this frame
void keysUndo(AppState& s);
void keysRedo(AppState& s);
bool keysSaveToLibrary(AppState& s);  // as a new clip named saveName (BVH beside the library, imported)
bool keysExport(AppState& s, const std::string& path);  // BVH, or glTF for .gltf/.glb
bool keysAddPart(AppState& s, int clipIndex);           // a library clip, -1: the open motion (as edited)
void keysRemovePart(AppState& s, int part);
// Joins the parts in sequenceText's order with blendFrames cross-fades and
// opens the result; false (with the reason in status) for a bad sequence.
bool keysBuildSequence(AppState& s);
void keysAdvance(AppState& s, double dt);  // playback
void keysTogglePlay(AppState& s);

// --- saved with the sketch (sketch/saved_keys.h)
// The edited keys of a library clip (or the ones read and not restored); nullopt when none.
std::optional<SavedKeys> keysToSave(const AppState& s);
std::uint64_t keysSaveIdentity(const AppState& s);
// How the open motion's edited keys are kept with the sketch, in words (the panel's tooltip).
std::string keysSourceDescription(const KeysTabState& t);  // what keysToSave would write changes it (0 = none)
// After a sketch was read: takes its "keys" out of doc.extras and opens them
// in the Keys tab (a malformed or unknown one is reported, the sketch still opens).
void takeSavedKeysOf(AppState& s, SketchDocument& doc, const std::string& fileName);

// --- drawing
void drawKeysTab(AppState& s);       // left panel
void drawKeyView(AppState& s);       // centre panel: thumbnails strip and the key view
void drawKeysTimeline(AppState& s);  // under the 3D view: play, frames, key markers
// The motion through the keys at the current frame, for the 3D view; true when it added it.
bool addKeysFigures(const AppState& s, Scene& scene);

}  // namespace ms::ui
