// Everything the panels show or change, in one struct. The instance is owned
// by app/ (app/gui_main.cpp); panels (ui/*_panel.cpp) read it and change it
// only through the named commands of ui/commands.h, which also feed undo.
// Canvas pixels have y down; the 3D view is Y up in file units (cm).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "motion/library.h"
#include "recon/camera.h"
#include "sketch/document.h"
#include "sketch/edit_history.h"
#include "sketch/ink.h"
#include "ui/glove_tab_state.h"
#include "ui/view_math.h"

namespace ms {
struct SavedMotion;  // sketch/saved_motion.h
}

namespace ms::ui {

struct AppState;
struct ScriptTabState;  // ui/script_tab.h
struct KeysTabState;    // ui/keys_tab.h

enum class Layer { tpose, initial, closing, trajectories };
constexpr int kLayerCount = 4;
const char* layerName(Layer l);

enum class Tool { pen, eraser, label };
enum class SideTab { sketch, glove, script, search, keys };
enum class WorkflowStep { tpose = 0, postures = 1, labels = 2, trajectories = 3, findMotion = 4 };

// One pen/mouse sample as it arrived (every motion event, not once a frame).
struct PenSample {
  double screenX = 0, screenY = 0;  // window pixels (ImGui coordinates)
  double time = 0;                  // seconds, glfwGetTime clock
  double pressure = 1;              // 0..1
  double tiltX = 0, tiltY = 0;      // degrees
  bool eraser = false;              // the pen's eraser end
};

// A key press as it arrived (queued so a press and release within one frame
// still count). key: 'A'..'Z', ' ', kKeyEnter, kKeyEscape.
struct KeyPress {
  int key = 0;
  bool ctrl = false, shift = false;
};
constexpr int kKeyEnter = 13, kKeyEscape = 27;

// A row of the Find-motion result list: a ranked retrieval result as the
// window keeps it (retrieval/sketch_retrieval.h RetrievalResult, its clip
// resolved to an index into AppState::clips; filled by app/gui_retrieval.cpp).
struct ResultRow {
  int clipIndex = -1;  // index into AppState::clips
  int startFrame = 0, endFrame = 0;
  double score = 0;  // lower = better
  std::optional<SketchCamera> camera;  // for a mirrored result: of the mirrored segment
  bool mirrored = false;  // the clip's mirror image (motion/mirror.h, the other hand)
  bool closingLaidOut = false;  // found with the closing figure drawn beside the first (RetrievalResult::laidOutBy)
};
// A result's stick figure at its first, middle and last frame, projected
// through its camera (or from the front) and scaled into a unit box
// (x 0..3 for the three poses side by side, y 0..1 down), for the list.
struct ResultThumbnail {
  std::vector<std::vector<Vec2>> poses;  // 3 x joints
  std::vector<int> parents;              // bone to draw per joint (-1 none)
};
struct MotionEditor;  // ui/motion_edit.cpp
class RecoveryWriter;  // ui/recovery_writer.h
// How far a worker job has got: written by the worker, read by the UI
// thread. Units are the job's own (clips indexed); total 0 = not known yet.
struct JobProgress {
  std::atomic<long long> done{0}, total{0};
  // Set by the UI thread when the answer is no longer wanted (a newer query,
  // Cancel): the job may stop at its next check (its answer is dropped anyway).
  std::atomic<bool> cancel{false};
  bool cancelled() const { return cancel.load(std::memory_order_relaxed); }
  void set(long long d, long long t) {
    total.store(t, std::memory_order_relaxed);
    done.store(d, std::memory_order_relaxed);
  }
  double fraction() const;  // done / total clamped to 0..1; -1 while total is unknown
};

// Set by app/ when a retrieval library is linked; empty until then.
// It runs on a worker thread (startRetrieval) and may report progress there.
using RetrieveFunction = std::function<Expected<std::vector<ResultRow>>(const SketchDocument&, JobProgress&)>;

// A Find-motion search on a worker thread (ui/commands.h startRetrieval):
// the window keeps drawing; Cancel drops its answer.
struct RetrievalJob {
  std::thread worker;
  std::atomic<bool> done{false};
  bool cancelled = false;
  double startedAt = 0;  // AppState::now when started
  JobProgress progress;  // written by the worker
  std::optional<Expected<std::vector<ResultRow>>> answer;  // written by the worker before `done`
  ~RetrievalJob() {
    if (worker.joinable()) worker.join();
  }
};

// Histogram search (Search tab): ranked library clips for a query.
struct HistogramSearchHit {
  int clipIndex = -1;        // index into AppState::clips (resolved from `clip` when the answer lands)
  double dissimilarity = 0;  // lower = more alike
  std::string clip;          // the clip's name
  std::vector<float> histograms;  // its occurrence histograms (4 x division), empty when not known
};
struct HistogramQuery {
  int clipIndex = -1;                  // a library clip, or
  std::optional<int> resultStart, resultEnd;  // with clipIndex: only these frames (the sketch result), or
  std::string takePath;                // a take outside the library: a BVH file (e.g. a glove/puppet take)
  int division = 32;                   // 8 or 32
  bool paperMethod = false;            // eq. 4.2 on the paper's histograms instead of the default descriptor
};
struct HistogramSearchAnswer {
  std::vector<HistogramSearchHit> hits;
  std::vector<float> queryHistograms;  // 4 x division (l_wrist, r_wrist, l_ankle, r_ankle), eq. 4.1
};
// A search prepared on the UI thread (what it reads from AppState copied in),
// run on a worker thread: it may report progress, it must not touch AppState.
using HistogramSearchTask = std::function<Expected<HistogramSearchAnswer>(JobProgress&)>;
// Set by app/ (app/gui_search.cpp); empty when no search library is linked.
using HistogramSearchFunction = std::function<Expected<HistogramSearchTask>(const HistogramQuery&)>;
// Exact key-pose match: key poses are frames of library clips; the answer
// lists clips whose symbol sequence holds them in order, with the frames.
struct KeyPoseRef {
  int clipIndex = -1;
  int frame = 0;
};
struct KeyPoseHit {
  int clipIndex = -1;       // index into AppState::clips (resolved from `clip` when the answer lands)
  std::vector<int> frames;  // matched frame per key pose, increasing
  std::string clip;         // the clip's name
};
using KeyPoseSearchTask = std::function<Expected<std::vector<KeyPoseHit>>(JobProgress&)>;
using KeyPoseSearchFunction = std::function<Expected<KeyPoseSearchTask>(const std::vector<KeyPoseRef>&, int division)>;
// The four occurrence histograms of a library clip (4 x division), from an
// index already built; empty when none is (or a search holds it): never blocks.
using ClipHistogramFunction = std::function<std::vector<float>(int clipIndex, int division)>;

// A Search-tab search on a worker thread (ui/commands.h startSearchJob).
// The worker runs `work`, which leaves the function that installs its answer;
// pollSearchJob runs that on the UI thread, so results land whole, at a frame
// boundary. A newer search of the same kind supersedes this one: its answer
// is dropped, its progress.cancel is set (the search stops at its next check,
// app/gui_search.cpp: unless the newer one needs the index it is building,
// which it then finishes), and the newer one waits in SearchTabState::pending.
enum class SearchKind { histogram, keyPose };
using SearchFinish = std::function<void(AppState&)>;
using SearchWork = std::function<SearchFinish(JobProgress&)>;
struct SearchJob {
  SearchKind kind = SearchKind::histogram;
  std::string what;  // e.g. "dataset-1_walk_normal_001", for the panel
  std::thread worker;
  std::atomic<bool> done{false};
  JobProgress progress;
  bool superseded = false;  // a newer query of its kind, or Cancel: the answer is dropped
  double startedAt = 0;     // AppState::now when started
  SearchFinish finish;      // written by the worker before `done`
  ~SearchJob() {
    if (worker.joinable()) worker.join();
  }
};
struct PendingSearch {
  SearchKind kind = SearchKind::histogram;
  std::string what;
  SearchWork work;
};

struct SearchTabState {
  HistogramQuery query;
  bool queryFromResult = false;  // use the chosen sketch result as the query
  bool queryFromTake = false;    // use a take file (BVH) as the query
  std::string takePath;
  std::vector<HistogramSearchHit> hits;
  std::vector<float> queryHistograms, selectedHistograms;
  int selected = -1;
  std::string queryLabel;
  std::vector<KeyPoseRef> keyPoses;  // picked from the 3D view's clip and frame
  std::vector<KeyPoseHit> keyPoseHits;
  bool keyPoseSearched = false;
  std::unique_ptr<SearchJob> job;      // the running search, if any
  std::vector<PendingSearch> pending;  // waiting for it, at most one per kind (the newest)
};

// An offscreen cache for a panel's static drawing (the canvas's committed
// ink): redrawn only when its key changes, shown as one texture otherwise.
// Implemented over OpenGL by app/ (app/gui_layer_cache.cpp); without one
// (tests, headless) the canvas draws directly every frame.
class LayerCache {
 public:
  virtual ~LayerCache() = default;
  // fill draws in screen pixels into the given draw list (an ImDrawList*).
  // Returns the texture (an ImTextureID) covering origin..origin+size.
  virtual void* get(std::uint64_t key, Vec2 origin, Vec2 size, const std::function<void(void* drawList)>& fill) = 0;
};

// The Open / Save-as / Export dialog (ui/file_dialog.cpp).
struct FileBrowser {
  bool open = false, shown = false, saving = false;
  bool exporting = false;  // Export: lists *.png, *.exr, *.bvh, *.gltf, *.glb; the name's ending picks the format
  std::string folder, name;  // the folder listed, the file name typed or picked
  std::string listedFolder, listError;
  std::vector<std::string> dirs, files;  // sorted; files are *.msketch.json
};

struct AppState;

struct Message {
  enum Tier { info, warning, error } tier = info;
  std::string text;
  // What the message is about, so it goes when that changes: "" = the
  // status line only; a step's topic (messageTopic) shows it in that step
  // of the Sketch tab, and changing step or fixing the condition clears it.
  std::string topic;
  // AppState::docRevision when it was posted: a status-line message (no
  // topic) is about the sketch as it was then, and goes once it changes.
  std::uint64_t revision = 0;
  // The side tab the message is about, when it is one tab's (the Sketch
  // tab's refinement): the status line shows it only on that tab.
  std::optional<SideTab> tab;
};

// An action that replaces the document (New, Open, Quit) waiting for the
// user's answer because the sketch has unsaved changes (ui/commands.h
// replaceDocument): Save / Discard / Cancel.
struct PendingReplace {
  std::string what;  // e.g. "opening wave.msketch.json", for the prompt
  std::function<void(AppState&)> run;
  bool awaitingSave = false;  // Save chosen with no file yet: runs once the Save-as dialog saved
};

struct AppState {
  // --- document
  SketchDocument doc;
  EditHistory history;
  std::uint64_t docRevision = 0;  // bumped by every change of doc (edits, undo, open)
  std::string documentPath;  // "" = never saved
  std::string savePath;      // default target of Save when documentPath is empty (--save-path)
  bool dirty = false;  // changed since the last autosave / save (drives autosave; "unsaved" is hasUnsavedChanges)
  // The saved file's content: a hash of the sketch as serialized and of the
  // motion saved with it, at the last open, save or New (a new sketch: an
  // empty one). Unsaved = the document differs from it (undo back = saved).
  std::uint64_t savedContentHash = 0;
  bool savedContentKnown = false;
  std::uint64_t unsavedCheckedRevision = ~0ull, unsavedCheckedMotion = 0;  // cache of hasUnsavedChanges
  bool unsavedCached = false;
  std::optional<PendingReplace> pendingReplace;  // waiting for Save / Discard / Cancel
  std::optional<std::string> documentError;  // why the last open failed (shown in the window)
  // A new open error not yet shown: the left panel scrolls to its top, where the error is, when it next draws.
  bool revealDocumentError = false;

  // --- recovery
  std::string recoveryPath;        // autosave target
  double autosaveSeconds = 1.0;    // at most this much of an edit is lost to a crash
  bool autosaveAtPenUp = false;    // a stroke ended: autosave now, not at the next interval
  double lastAutosaveTime = 0;     // glfwGetTime clock
  bool autosavedSinceEdit = true;
  size_t liveStrokeAutosavedPoints = 0;  // points of liveStroke in the last autosave (a crash mid-stroke keeps them)
  // Writes the recovery file on a worker (set by app/); null: autosaveIfDue writes it at once (tests).
  std::shared_ptr<RecoveryWriter> recoveryWriter;
  std::optional<SketchDocument> recoveryOffer;  // found at start-up, awaiting the user's choice
  std::string recoveryOfferInfo;

  // --- canvas
  Layer layer = Layer::initial;
  bool penTimingForNewLines = false;  // new trajectory lines take their pace from the pen (Trajectory::penTiming)
  Tool tool = Tool::pen;
  CanvasView canvas;
  bool fitDrawingPending = false;  // fitDrawing before the panel had a size: the canvas panel does it
  double inkWidth = 3.5;          // pixels at full pressure
  double smoothing = 0.5;         // 0..1
  std::optional<Stroke> liveStroke;  // being drawn
  double liveStrokeStart = 0;
  InkSmoother smoother;
  std::deque<PenSample> penQueue;  // filled by the input callbacks, drained by the canvas
  bool penDown = false;            // mouse button / pen tip currently held on the canvas
  bool eraseRecorded = false;      // this eraser drag already has its undo step
  SketchJoint labelJoint = SketchJoint::root;  // the joint the label tool places next
  bool labelJointPicked = false;  // labelJoint was clicked in step 3's list: the next press grabs it from a crowd
  // Joints Suggest placed as guesses to check, per figure (tpose, initial,
  // closing); cleared when the user places or drags the joint.
  std::array<std::array<bool, kSketchJointCount>, 3> uncertainJoints{};
  std::optional<SketchJoint> draggingJoint;
  std::optional<int> draggingTrajectory;
  bool canvasHovered = false;
  LayerCache* inkCache = nullptr;  // owned by app/; may be null
  bool pointerSeen = false;        // the pointer has moved since start (hides cursor hints in headless shots)
  std::vector<KeyPress> keyPresses;  // filled by the key callback, drained by handleShortcuts

  // --- workflow
  WorkflowStep step = WorkflowStep::tpose;
  bool stepFolded = false;         // the open step's header clicked shut: the five headers in view (commands.h)
  double stepHeaderClickedAt = -1e9;  // AppState::now of the last click on a step's header (commands.h)
  double tposeHeightPixels = 420;  // canvas pixels, for "generate from library"
  SideTab tab = SideTab::sketch;

  // --- library and 3D view
  std::unique_ptr<Library> library;
  std::string libraryPath;
  std::optional<std::string> libraryMessage;  // e.g. how to import when empty
  std::vector<Clip> clips;
  std::optional<JointRoles> roles;  // of clips' skeleton
  int previewClip = -1;             // clip shown in the 3D view
  std::vector<float> previewPositions;  // frames x joints x 3 of previewClip
  double playTime = 0;              // seconds into the shown range
  int frame = 0;
  int rangeStart = 0, rangeEnd = 0;  // frames shown (inclusive), e.g. a retrieval result
  bool playing = false, loop = true, onionSkin = true, showRibbons = true;
  ViewCamera camera;
  std::optional<SketchCamera> sketchCamera;  // the recovered camera of the chosen result
  bool previewMirrored = false;     // previewPositions are of previewClip's mirror image (motion/mirror.h)
  bool previewEdited = false;       // previewPositions hold a refined motion over rangeStart..rangeEnd
  bool followRoot = true;           // keep the orbit centre on the body's root (a walk stays in view)
  bool cleanupCapture = true;       // refine the applied result after the capture's cleanup low-pass
                                    // (RefineOptions::sourceLowPassHz); off: the capture as it is

  // --- retrieval
  RetrieveFunction retrieve;
  std::unique_ptr<RetrievalJob> retrievalJob;  // the running search, if any
  std::vector<ResultRow> results;
  int chosenResult = -1;
  std::vector<ResultThumbnail> resultThumbnails;  // one per result, filled by runRetrieval
  // Results as you draw: once every figure is labelled, each finished edit
  // (pen-up, joint dropped) searches again (ui/commands.h searchAsYouDraw).
  bool resultsAsYouDraw = true;
  std::uint64_t editCount = 0;         // undoable edits made (not opening a file)
  std::uint64_t searchedAtEdit = 0;    // editCount the last search as you draw ran for

  // --- applied (refined) motion, edited by redrawing (ui/motion_edit.h)
  std::shared_ptr<MotionEditor> motionEditor;  // null until a result is applied
  // The motion saved with the opened sketch (sketch/saved_motion.h) while it
  // is not shown: restored once the library has its clip; written back on
  // save as long as no other motion replaced it (a library without the clip
  // does not lose it). Null once restored.
  std::shared_ptr<const SavedMotion> savedMotion;
  bool savedMotionTried = false;  // restoring it was tried (and failed, with a message)
  std::vector<std::shared_ptr<MotionEditor>> retiredEditors;  // dropped while refining; joined when done
  std::string dumpMotionPath;  // --dump-motion: every installed refined motion is written here as BVH

  // --- histogram search (Search tab)
  HistogramSearchFunction histogramSearch;
  ClipHistogramFunction clipHistograms;
  KeyPoseSearchFunction keyPoseSearch;
  SearchTabState search;
  std::shared_ptr<ScriptTabState> scriptTab;  // the Script tab (ui/script_tab.h), made on first use
  std::shared_ptr<KeysTabState> keysTab;      // the Keys tab (ui/keys_tab.h), made on first use

  // --- glove puppeteering (Glove tab)
  GloveTabState glove;

  // --- shell
  std::vector<Message> messages;  // newest last; the status bar shows the last
  bool quitRequested = false;     // window close asked; may prompt
  bool quitConfirmed = false;
  bool showSavePrompt = false, showOpenPrompt = false;
  FileBrowser browser;            // Open / Save-as / Export
  std::string pendingScreenshot;  // whole-window PNG, written by app/ after the frame
  std::string pendingCanvasPng;   // canvas-only PNG (File > Export canvas), written by app/ after the frame
  std::string lastExport;
  double now = 0;                 // seconds, set each frame
};

Figure& layerFigure(SketchDocument& doc, Layer l);  // tpose / initial / closing (trajectories -> initial)
const Figure& layerFigure(const SketchDocument& doc, Layer l);
int totalInkPoints(const SketchDocument& doc);

}  // namespace ms::ui
