// The applied motion and its re-refinement on a worker thread (see
// ui/motion_edit.h). One refinement runs at a time; when the document moves
// on while it runs, the next one starts for the newest state once it lands.
#include "ui/motion_edit.h"
#include "ui/keys_tab.h"

#include "motion/bvh_layout.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/gltf_write.h"
#include "motion/hash.h"
#include "motion/mirror.h"
#include "refine/redraw.h"
#include "refine/saved_motion.h"
#include "sketch/ink.h"
#include "sketch/stroke_edit.h"
#include "ui/commands.h"

namespace ms::ui {

namespace {
// One refinement on the worker: inputs copied in, result out, `done` last.
struct RefineJob {
  std::uint64_t key = 0;
  int generation = 0;  // MotionEditor::generation when started
  SketchDocument doc;
  Expected<RefineResult> result = Error{"", 0, "", "not run"};
  double wallMs = 0;
  std::atomic<bool> done{false};
  std::atomic<bool> cancel{false};  // set by the GUI thread: the refinement stops at its next check
  std::chrono::steady_clock::time_point cancelledAt;  // GUI thread only
  std::chrono::steady_clock::time_point endedAt;      // by the worker, before `done`
};
}  // namespace

struct MotionEditor {
  int resultIndex = -1, clipIndex = -1, startFrame = 0, endFrame = 0;
  bool mirrored = false;  // the source is mirrorClip of the clip's segment (motion/mirror.h)
  // The sketch's duration the segment was timed for (at Apply, then as it changes; refine/refine.h
  // retimeSegment): the segment's own seconds and those it is played over (equal when not retimed), and why it
  // was not retimed (empty when it was, or without a duration).
  std::optional<double> durationAsked;
  double segmentSeconds = 0, playedSeconds = 0;
  std::string durationNote;
  Clip segment;         // the library's segment (mirrored when `mirrored`), before retiming
  EditSession session;  // source segment (retimed to the duration), roles, camera, options; current = the shown motion
  std::map<std::uint64_t, std::shared_ptr<const RefineResult>> byKey;  // every motion refined so far
  std::map<std::uint64_t, double> refineMsByKey;                       // and how long each took (ms)
  std::uint64_t shownKey = 0, failedKey = 0;
  bool hasShown = false;
  int generation = 0;  // bumped when the options change: older jobs' results are dropped
  int shownGeneration = 0;  // the generation the shown motion was refined under
  double shownLowPassHz = 0;  // the cleanup it was refined under
  bool afresh = false;        // the next refinement ignores the shown motion (refineAfresh)
  std::shared_ptr<RefineJob> job;  // running, or null
  std::thread worker;
  int refinements = 0;
  double lastRefineMs = 0;
  int framesWhileRefining = 0;         // UI frames drawn while the job ran
  double longestFrameGapMs = 0;        // longest time between two of them
  std::chrono::steady_clock::time_point lastFrame;
  std::chrono::steady_clock::time_point jobStarted;  // of the running job

  ~MotionEditor() {
    if (worker.joinable()) worker.join();
  }
};

namespace {
void mixFigureJoints(Fnv1aWords& h, const Figure& f) {
  for (const auto& j : f.joints) {
    if (j) h.add(j->x), h.add(j->y);
    else h.add(-1e300);
  }
}

// The segment's cleanup low-pass under AppState::cleanupCapture.
double cleanupHz(bool on) { return on ? RefineOptions{}.sourceLowPassHz : 0.0; }

void startJob(MotionEditor& e, const SketchDocument& doc, std::uint64_t key) {
  if (e.worker.joinable()) e.worker.join();  // the previous job is done (checked by the caller)
  auto job = std::make_shared<RefineJob>();
  job->key = key;
  job->generation = e.generation;
  job->doc = doc;
  e.job = job;
  e.framesWhileRefining = 0;
  e.longestFrameGapMs = 0;
  e.lastFrame = std::chrono::steady_clock::now();
  e.jobStarted = e.lastFrame;
  // An edit of the shown motion (refine/redraw.h, refineEdit): the lines keep
  // their timing where the document changed nothing of them, and the motion
  // stays where no line was re-timed. Not after the options changed: the
  // shown motion was refined under the old ones.
  std::optional<EditState> previous;
  if (e.hasShown && e.shownGeneration == e.generation && !e.afresh) previous = e.session.current;
  e.afresh = false;
  // Copies only: the worker never touches the application state.
  e.worker = std::thread([job, source = e.session.source, roles = e.session.roles, camera = e.session.camera,
                          options = e.session.options, edit = e.session.edit, previous = std::move(previous),
                          memo = e.session.timingMemo]() mutable {
    options.lineTiming.memo = memo.get();  // the lines' timings, remembered across edits
    const auto cancelled = [job = job.get()] { return job->cancel.load(std::memory_order_relaxed); };
    auto t0 = std::chrono::steady_clock::now();
    job->result =
        refineEdit(source, roles, camera, options, previous ? &*previous : nullptr, job->doc, edit, cancelled);
    job->endedAt = std::chrono::steady_clock::now();
    job->wallMs = std::chrono::duration<double, std::milli>(job->endedAt - t0).count();
    job->done.store(true, std::memory_order_release);
  });
}

// Shows `r` in the 3D view: the refined frames replace the shown range of
// the preview positions (same skeleton; a motion retimed to the sketch's
// duration has more or fewer frames than the segment, and the range ends
// where it ends).
void install(AppState& s, MotionEditor& e, std::uint64_t key, const std::shared_ptr<const RefineResult>& r) {
  if (s.previewClip != e.clipIndex || s.previewPositions.empty()) return;  // (showing another clip drops the editor)
  const Clip& c = s.clips[e.clipIndex];
  const size_t F = size_t(c.jointCount()) * 3;  // floats per frame
  std::vector<float> refined = clipPositions(r->clip);
  // The frames shown for the segment now: its own, or the last motion installed's.
  const long shown = long(e.endFrame - e.startFrame + 1) + long(s.previewPositions.size() / F) - c.frameCount;
  const auto at = s.previewPositions.begin() + long(e.startFrame * F);
  if (shown == r->clip.frameCount) {
    std::copy(refined.begin(), refined.end(), at);
  } else {
    s.previewPositions.erase(at, at + shown * long(F));
    s.previewPositions.insert(s.previewPositions.begin() + long(e.startFrame * F), refined.begin(), refined.end());
  }
  s.rangeStart = e.startFrame;
  s.rangeEnd = e.startFrame + r->clip.frameCount - 1;
  s.frame = std::clamp(s.frame, s.rangeStart, s.rangeEnd);
  s.playTime = std::min(s.playTime, (s.rangeEnd - s.rangeStart) * c.frameTime);
  s.previewEdited = true;
  e.shownKey = key;
  e.hasShown = true;
  e.shownGeneration = e.generation;
  e.shownLowPassHz = e.session.options.sourceLowPassHz;
  e.session.current = {s.doc, *r};
  s.sketchCamera = r->camera;  // "Sketch camera" looks as the motion was refined (the view the drawing shows)
  if (!s.dumpMotionPath.empty()) {
    Clip out = r->clip;
    out.name = c.name + "_refined";
    if (s.library)
      if (auto own = s.library->clipSkeleton(c.name)) out = withOwnHierarchy(out, *own);
    if (auto err = saveBvhFile(out, s.dumpMotionPath))
      postMessage(s, Message::error, "Motion dump failed: " + err->str());
    else postMessage(s, Message::info, "Motion written to " + s.dumpMotionPath);
  }
}
}  // namespace

std::uint64_t refinementKey(const SketchDocument& doc) {
  Fnv1aWords h;  // (saved with the motion: motion/hash.h keeps the scheme)
  mixFigureJoints(h, doc.initial);
  mixFigureJoints(h, doc.closing);
  h.add(double(doc.trajectories.size()));
  for (const auto& t : doc.trajectories) {
    h.add(double(int(t.joint)));
    h.add(double(t.points.size()));
    for (const auto& p : t.points) h.add(p.x), h.add(p.y);
    if (t.penTiming) {  // (lines timed by their shape keep the keys saved before pen timing existed)
      h.add(-1.0);
      for (const auto& p : t.points) h.add(p.t);
    }
  }
  return h.value();
}

bool motionApplied(const AppState& s) { return s.motionEditor != nullptr; }
bool motionRefining(const AppState& s) { return s.motionEditor && s.motionEditor->job; }
bool appliedMotionShown(const AppState& s) {
  return motionApplied(s) && s.previewClip >= 0 && s.previewClip < int(s.clips.size());
}

bool appliedMotionIs(const AppState& s, int clipIndex, int startFrame, int endFrame, bool mirrored) {
  if (!s.motionEditor) return false;
  const MotionEditor& e = *s.motionEditor;
  return e.clipIndex == clipIndex && e.startFrame == startFrame && e.endFrame == endFrame && e.mirrored == mirrored;
}

namespace {
void noteRetiming(MotionEditor& e, const SegmentRetiming& r, std::optional<double> asked) {
  e.durationAsked = asked;
  e.segmentSeconds = r.fromSeconds;
  e.playedSeconds = r.toSeconds;
  e.durationNote = r.note;
}

// The applied segment played over the sketch's duration now, as Apply plays it. True when that changes the
// frames refined from: the motions refined over the old ones are forgotten (undo / redo ones too) and the next
// refinement starts afresh (the shown motion stays until it lands).
bool retimeApplied(AppState& s, MotionEditor& e) {
  const SegmentRetiming r = retimeSegment(e.segment, s.doc.durationSeconds);
  noteRetiming(e, r, s.doc.durationSeconds);
  const Clip& source = r.segmentOr(e.segment);
  if (source.frameCount == e.session.source.frameCount) return false;  // (retime's frames follow from their count)
  e.session.source = source;
  ++e.generation;
  e.byKey.clear();
  e.shownKey = 0;
  e.failedKey = 0;
  e.afresh = true;
  return true;
}
}  // namespace

bool applyChosenResult(AppState& s) {
  if (s.chosenResult < 0 || s.chosenResult >= int(s.results.size())) {
    postMessage(s, Message::warning, "Choose a Find-motion result first");
    return false;
  }
  const ResultRow& r = s.results[s.chosenResult];
  if (!r.camera || !s.roles || r.clipIndex < 0 || r.clipIndex >= int(s.clips.size())) {
    postMessage(s, Message::warning, "This result cannot be refined (no recovered camera or joint roles)");
    return false;
  }
  if (r.endFrame - r.startFrame < 2) {
    postMessage(s, Message::warning, "This result is too short to refine (needs 3 frames)");
    return false;
  }
  dropAppliedMotion(s);
  s.savedMotion.reset();  // this motion replaces the one saved with the sketch
  auto e = std::make_shared<MotionEditor>();
  e->resultIndex = s.chosenResult;
  e->clipIndex = r.clipIndex;
  e->startFrame = r.startFrame;
  e->endFrame = r.endFrame;
  // A mirrored result refines the mirrored segment (its camera is that one's).
  e->mirrored = r.mirrored;
  Clip segment = subClip(s.clips[r.clipIndex], r.startFrame, r.endFrame);
  if (r.mirrored) segment = mirrorClip(segment);
  // Played over the sketch's duration where that keeps the motion what it is, as `refine --duration` does.
  const SegmentRetiming retiming = retimeSegment(segment, s.doc.durationSeconds);
  e->session.source = retiming.segmentOr(segment);
  noteRetiming(*e, retiming, s.doc.durationSeconds);
  e->segment = std::move(segment);
  e->session.roles = *s.roles;
  e->session.camera = *r.camera;
  e->session.options.sourceLowPassHz = cleanupHz(s.cleanupCapture);
  e->session.options.closingLaidOut = r.closingLaidOut;  // read as retrieval found it (refine/refine.h)
  s.motionEditor = e;
  showClip(s, r.clipIndex, r.startFrame, r.endFrame, r.mirrored);
  // Ready to edit: the pen on the trajectory layer overdraws lines.
  s.layer = Layer::trajectories;
  s.tool = Tool::pen;
  startJob(*e, s.doc, refinementKey(s.doc));
  const std::string duration = durationSummary(motionEditInfo(s));
  postSketchTabMessage(s, Message::info,
                       "Refining " + s.clips[r.clipIndex].name + (r.mirrored ? " (mirrored)" : "") + " to the sketch" +
                           (duration.empty() ? "" : "; " + lowerFirst(duration)) + "...");
  return true;
}

void setCaptureCleanup(AppState& s, bool on) {
  s.cleanupCapture = on;
  if (!s.motionEditor) return;
  MotionEditor& e = *s.motionEditor;
  const double hz = cleanupHz(on);
  if (e.session.options.sourceLowPassHz == hz) return;
  e.session.options.sourceLowPassHz = hz;
  ++e.generation;
  e.byKey.clear();  // undo / redo motions were refined under the old setting
  e.shownKey = 0;   // the shown motion stays until the new one lands
  e.failedKey = 0;
  postSketchTabMessage(
      s, Message::info,
      on ? "Refining again after the capture's 6 Hz cleanup..." : "Refining again on the capture as it is...");
}

void refineAfresh(AppState& s) {
  if (!s.motionEditor) return;
  MotionEditor& e = *s.motionEditor;
  e.afresh = true;
  e.shownKey = 0;  // (the shown motion stays until the new one lands)
  e.failedKey = 0;
  e.byKey.erase(refinementKey(s.doc));
  retimeApplied(s, e);  // as first applied: over the sketch's duration
  const std::string duration = durationSummary(motionEditInfo(s));
  postSketchTabMessage(s, Message::info,
                       "Refining the whole segment afresh, the lines timed anew" +
                           (duration.empty() ? "" : "; " + lowerFirst(duration)) + "...");
}

void dropAppliedMotion(AppState& s) {
  if (!s.motionEditor) return;
  const int start = s.motionEditor->startFrame, end = s.motionEditor->endFrame;  // (the range a retimed motion hid)
  // A running worker finishes on its own copies; joining it here would block,
  // so the editor is kept aside until its job is done.
  // Its answer would be dropped: the refinement is asked to stop (RefineCall::cancelRequested).
  if (s.motionEditor->job) {
    s.motionEditor->job->cancelledAt = std::chrono::steady_clock::now();
    s.motionEditor->job->cancel.store(true, std::memory_order_relaxed);
    s.retiredEditors.push_back(std::move(s.motionEditor));
  }
  s.motionEditor.reset();
  if (s.previewEdited && s.previewClip >= 0) {
    const int clip = s.previewClip;
    const bool mirrored = s.previewMirrored;
    s.previewClip = -1;  // forces showClip to recompute the positions
    showClip(s, clip, start, end, mirrored);
  }
  s.previewEdited = false;
}

namespace {
// What a restored motion says of the sketch's duration: as after Apply when
// it is timed as Apply would time it now (played over the duration, or at
// its own length and why); else (saved before Apply retimed, or with the
// duration changed since) how it was saved and what Refine afresh would do.
// The shown motion is the saved one: nothing is refined for a duration on opening.
void restoredRetiming(MotionEditor& e, const Clip& segment, std::optional<double> asked) {
  const SegmentRetiming now = retimeSegment(segment, asked);
  noteRetiming(e, now, asked);
  const int saved = e.session.source.frameCount;
  if (now.segmentOr(segment).frameCount == saved) return;
  char text[200];
  const double savedSeconds = (saved - 1) * segment.frameTime;
  const int n = saved == segment.frameCount
                    ? std::snprintf(text, sizeof text, "the motion was saved at its own %.2f s", savedSeconds)
                    : std::snprintf(text, sizeof text, "the motion was saved played over %.2f s", savedSeconds);
  if (now.clip)
    std::snprintf(text + n, sizeof text - n, "; Refine afresh plays it over %.2f s", now.toSeconds);
  else
    std::snprintf(text + n, sizeof text - n, "; Refine afresh keeps its own %.2f s", now.fromSeconds);
  e.playedSeconds = savedSeconds;
  e.durationNote = text;
}

// The motion saved with the sketch, shown as if it had just been refined:
// the same segment, camera and cleanup, and its lines' timing, so the next
// edit keeps what it would have kept before the sketch was closed.
void showSavedMotion(AppState& s) {
  s.savedMotionTried = true;
  const std::shared_ptr<const SavedMotion> saved = s.savedMotion;  // (reset below)
  const SavedMotion& m = *saved;
  auto fail = [&](const std::string& why) {
    postMessage(s, Message::warning, "The motion saved with the sketch is not shown: " + why +
                                         " (it stays in the file until another motion is applied)");
  };
  int ci = -1;
  for (int c = 0; c < int(s.clips.size()); ++c)
    if (s.clips[c].name == m.clip) ci = c;
  if (ci < 0) return fail("the library has no clip '" + m.clip + "'");
  if (m.endFrame >= s.clips[ci].frameCount)
    return fail("clip '" + m.clip + "' has " + std::to_string(s.clips[ci].frameCount) + " frames, the motion ends at " +
                std::to_string(m.endFrame));
  auto e = std::make_shared<MotionEditor>();
  e->clipIndex = ci;
  e->startFrame = m.startFrame;
  e->endFrame = m.endFrame;
  e->mirrored = m.mirrored;
  Clip segment = subClip(s.clips[ci], m.startFrame, m.endFrame);
  if (m.mirrored) segment = mirrorClip(segment);
  e->session.source = savedMotionSegment(m, segment);  // played over the duration, as it was refined
  e->segment = segment;
  e->session.roles = *s.roles;
  e->session.camera = sketchCameraOf(m.camera);
  e->session.options.sourceLowPassHz = m.lowPassHz;
  e->session.options.closingLaidOut = m.closingLaidOut;
  auto r = ms::restoreSavedMotion(m, segment, e->session.roles, s.doc, e->session.options);
  if (!r) return fail(r.error().str());
  restoredRetiming(*e, segment, s.doc.durationSeconds);
  dropAppliedMotion(s);
  s.cleanupCapture = m.lowPassHz > 0;
  showClip(s, ci, m.startFrame, m.endFrame, m.mirrored);  // (before the editor: showing another range drops one)
  s.sketchCamera = e->session.camera;  // the 3D view's "Sketch camera", as after choosing the result
  s.motionEditor = e;
  auto shown = std::make_shared<const RefineResult>(std::move(*r));
  e->byKey[m.sketchKey] = shown;
  install(s, *e, m.sketchKey, shown);
  if (m.refinedFor) e->session.current.sketch = *m.refinedFor;  // the next refinement edits from it
  s.step = WorkflowStep::findMotion;  // where Export and Unapply are
  s.layer = Layer::trajectories;
  s.tool = Tool::pen;
  s.savedMotion.reset();
  const std::string duration = durationSummary(motionEditInfo(s));
  postMessage(s, Message::info,
              "Showing the motion saved with the sketch: " + m.clip + (m.mirrored ? " (mirrored)" : "") + " frames " +
                  std::to_string(m.startFrame) + "-" + std::to_string(m.endFrame) +
                  (duration.empty() ? "" : "; " + lowerFirst(duration)));
}
}  // namespace

std::shared_ptr<const SavedMotion> motionToSave(const AppState& s) {
  if (s.motionEditor && s.motionEditor->hasShown) {
    const MotionEditor& e = *s.motionEditor;
    // Shown while an edit refines: the motion belongs to the sketch before it.
    const std::uint64_t key = refinementKey(e.session.current.sketch);
    const bool stale = key != refinementKey(s.doc);
    return std::make_shared<const SavedMotion>(savedMotionOf(s.clips[e.clipIndex].name, e.startFrame, e.endFrame,
                                                             e.session.camera, e.shownLowPassHz, key,
                                                             e.session.current.result,
                                                             stale ? &e.session.current.sketch : nullptr,
                                                             &e.session.source, e.mirrored));
  }
  return s.savedMotion;
}

namespace {
std::uint64_t refinedMotionIdentity(const AppState& s) {
  if (s.motionEditor && s.motionEditor->hasShown) {
    const MotionEditor& e = *s.motionEditor;
    Fnv1aWords h;
    for (double v : {double(e.clipIndex), double(e.startFrame), double(e.endFrame), double(e.mirrored),
                     e.shownLowPassHz, double(refinementKey(e.session.current.sketch))})
      h.add(v);
    return h.value() | 1;
  }
  if (!s.savedMotion) return 0;
  return std::uint64_t(reinterpret_cast<std::uintptr_t>(s.savedMotion.get())) | 1;
}
}  // namespace

std::uint64_t motionToSaveIdentity(const AppState& s) {
  // With the Keys tab's edits saved beside the motion (ui/keys_tab.h).
  return refinedMotionIdentity(s) ^ keysSaveIdentity(s);
}

SavedBlocks blocksToSave(const AppState& s) { return {motionToSave(s), keysToSave(s)}; }

SketchDocument withSavedBlocks(SketchDocument d, const SavedBlocks& b) {
  d.extras = extrasWithSavedMotion(d.extras, b.motion.get());
  d.extras = extrasWithSavedKeys(d.extras, b.keys ? &*b.keys : nullptr);
  return d;
}

SketchDocument documentToSave(const AppState& s) { return withSavedBlocks(s.doc, blocksToSave(s)); }

void takeSavedMotionOf(AppState& s, SketchDocument& doc, const std::string& fileName) {
  s.savedMotion.reset();
  s.savedMotionTried = false;
  auto m = takeSavedMotion(doc.extras, fileName);
  if (!m) return;
  if (!*m) {
    postMessage(s, Message::warning, "Ignoring the motion saved with the sketch: " + m->error().str());
    return;
  }
  s.savedMotion = std::make_shared<const SavedMotion>(std::move(**m));
}

void updateMotionEdit(AppState& s) {
  if (s.savedMotion && !s.savedMotionTried && !s.clips.empty() && s.roles) {
    const bool wasSaved = !hasUnsavedChanges(s);
    showSavedMotion(s);  // the motion read with the sketch, shown: still the saved file's content
    if (wasSaved) markDocumentSaved(s);
  }
  std::erase_if(s.retiredEditors, [](const auto& e) {
    if (!e->job->done.load(std::memory_order_acquire)) return false;
    if (!e->job->result && isRefineCancelled(e->job->result.error()))  // (a log line: the user was told at Cancel)
      std::fprintf(stderr, "motionsketch: refinement stopped on cancel after %.0f ms, %.0f ms after Cancel\n",
                   e->job->wallMs,
                   std::chrono::duration<double, std::milli>(e->job->endedAt - e->job->cancelledAt).count());
    return true;
  });
  if (!s.motionEditor) return;
  MotionEditor& e = *s.motionEditor;
  // The duration changed (step 4, or its undo): the motion is played over the new one, as Apply would.
  if (s.doc.durationSeconds != e.durationAsked && retimeApplied(s, e)) {
    const std::string d = durationSummary(motionEditInfo(s));
    postSketchTabMessage(s, Message::info,
                         d.empty() ? "Refining again at the motion's own length..."
                                   : "Refining again for the duration; " + lowerFirst(d) + "...");
  }
  if (e.job && !e.job->done.load(std::memory_order_acquire)) {
    auto now = std::chrono::steady_clock::now();
    e.longestFrameGapMs =
        std::max(e.longestFrameGapMs, std::chrono::duration<double, std::milli>(now - e.lastFrame).count());
    e.lastFrame = now;
    ++e.framesWhileRefining;
  }
  if (e.job && e.job->done.load(std::memory_order_acquire)) {
    auto job = std::move(e.job);
    e.worker.join();
    if (job->generation != e.generation) {
      // Refined under options since changed: refine again below.
    } else if (job->result) {
      auto r = std::make_shared<const RefineResult>(std::move(*job->result));
      e.byKey[job->key] = r;
      e.refineMsByKey[job->key] = job->wallMs;
      ++e.refinements;
      e.lastRefineMs = job->wallMs;
      if (job->key == refinementKey(s.doc)) {
        install(s, e, job->key, r);
        s.dirty = true, s.autosavedSinceEdit = false;  // saving writes the motion with the sketch
        const MotionEditInfo info = motionEditInfo(s);
        char line[160];
        std::snprintf(line, sizeof line, " (%.0f ms on the worker; %d frames drawn meanwhile, longest gap %.0f ms)",
                      job->wallMs, e.framesWhileRefining, e.longestFrameGapMs);
        std::string text = "Refined motion: " + refinementSummary(info) + line;
        if (const std::string d = durationSummary(info); !d.empty()) text += "; " + lowerFirst(d);
        if (!info.editedFrames.empty()) {
          text += "; the edit changed frames";
          for (size_t k = 0; k < info.editedFrames.size(); ++k)
            text += (k ? ", " : " ") + std::to_string(info.startFrame + info.editedFrames[k].first) + "-" +
                    std::to_string(info.startFrame + info.editedFrames[k].second);
          text += ", the rest kept";
        }
        postSketchTabMessage(s, Message::info, text);
      }
    } else {
      e.failedKey = job->key;
      postSketchTabMessage(s, Message::warning, "Refinement failed: " + job->result.error().str());
    }
  }
  if (e.job || s.penDown || s.draggingJoint) return;
  std::uint64_t key = refinementKey(s.doc);
  if (e.hasShown && key == e.shownKey) return;
  if (key == e.failedKey) return;
  if (auto it = e.byKey.find(key); it != e.byKey.end()) {
    install(s, e, key, it->second);  // undo / redo: the motion of that state, at once
    const auto ms = e.refineMsByKey.find(key);  // (its own time, not the undone edit's; 0: restored from the file)
    e.lastRefineMs = ms != e.refineMsByKey.end() ? ms->second : 0;
    return;
  }
  startJob(e, s.doc, key);
}

void finishMotionEdit(AppState& s) {
  if (s.motionEditor && s.motionEditor->worker.joinable()) s.motionEditor->worker.join();
  s.retiredEditors.clear();  // each joins its worker
}

bool exportMotion(AppState& s, const std::string& path) {
  if (!s.motionEditor || !s.motionEditor->hasShown) {
    postMessage(s, Message::warning, "No refined motion to export: apply a Find-motion result first");
    return false;
  }
  const MotionEditor& e = *s.motionEditor;
  Clip out = e.session.current.result.clip;
  out.name = s.clips[e.clipIndex].name + "_refined";
  // On the source clip's own hierarchy (its OFFSETs and End Sites), not the library skeleton's.
  if (s.library)
    if (auto own = s.library->clipSkeleton(s.clips[e.clipIndex].name)) out = withOwnHierarchy(out, *own);
  const bool gltf = isGltfPath(path);
  if (auto err = gltf ? saveGltfFile(out, path) : saveBvhFile(out, path)) {
    postMessage(s, Message::error, std::string(gltf ? "glTF" : "BVH") + " export failed: " + err->str());
    return false;
  }
  s.lastExport = path;
  postMessage(s, Message::info, "Exported the refined motion to " + path);
  return true;
}

std::optional<Clip> shownRefinedMotion(const AppState& s) {
  if (!s.motionEditor || !s.motionEditor->hasShown) return std::nullopt;
  const MotionEditor& e = *s.motionEditor;
  Clip out = e.session.current.result.clip;
  out.name = s.clips[e.clipIndex].name + "_refined";
  return out;
}

namespace {
std::string commaJoined(const std::vector<std::string>& names) {
  std::string out;
  for (size_t k = 0; k < names.size(); ++k) out += (k ? ", " : "") + names[k];
  return out;
}
}  // namespace

std::string refinementSummary(const MotionEditInfo& info) {
  char line[200], lines[48] = "";
  // In the drawing's words: the first and last poses against the two figures drawn, the paths against the lines.
  if (info.lines > 0) std::snprintf(lines, sizeof lines, ", paths %.1f px off your lines", info.trajectoryErrorPx);
  if (info.initialBones > 0 && info.closingBones > 0)
    std::snprintf(line, sizeof line, "poses %.1f\u00b0 / %.1f\u00b0 off your two figures%s", info.initialAngleDegrees,
                  info.closingAngleDegrees, lines);
  else
    std::snprintf(line, sizeof line, "poses %.1f / %.1f px off your two figures%s", info.initialErrorPx,
                  info.closingErrorPx, lines);
  std::string text = line, unmet;
  // On a pose that looks as drawn, bones left short of the drawing are what keeps it natural, not a failure.
  const char* lead =
      refinementTone(info) == SummaryTone::close ? "; kept natural, short of the drawing: " : "; not met: ";
  for (auto [names, figure] : {std::pair{&info.initialUnmet, "initial"}, {&info.closingUnmet, "closing"}}) {
    if (names->empty()) continue;
    unmet += unmet.empty() ? lead : ", ";
    unmet += names->size() <= 2 ? commaJoined(*names) + " on the " + figure + " posture"
                                : std::to_string(names->size()) + " bones of the " + figure + " posture";
  }
  return text + unmet + (info.closingLaidOut ? "; closing figure read as beside the first, in place" : "");
}

std::string durationSummary(const MotionEditInfo& info) {
  if (!info.durationNote.empty()) return "Duration not applied: " + info.durationNote;
  if (info.playedSeconds == info.segmentSeconds) return "";
  char text[160];
  std::snprintf(text, sizeof text, "Played over %.2f s for the duration (the motion's own %.2f s)", info.playedSeconds,
                info.segmentSeconds);
  return text;
}

std::string lowerFirst(std::string text) {
  if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = char(text[0] - 'A' + 'a');
  return text;
}

SummaryTone refinementTone(const MotionEditInfo& info) {
  if (info.initialUnmet.empty() && info.closingUnmet.empty()) return SummaryTone::met;
  if (info.initialBones == 0 || info.closingBones == 0) return SummaryTone::off;  // (compared by pixels)
  return std::max(info.initialAngleDegrees, info.closingAngleDegrees) <= kCloseSummaryDegrees ? SummaryTone::close
                                                                                              : SummaryTone::off;
}

std::string unmetBonesList(const MotionEditInfo& info) {
  std::string out;
  for (auto [names, figure] : {std::pair{&info.initialUnmet, "Initial"}, {&info.closingUnmet, "Closing"}}) {
    if (names->empty()) continue;
    if (!out.empty()) out += '\n';
    out += figure;
    out += " posture, not met: ";
    out += commaJoined(*names);
  }
  return out;
}

MotionEditInfo motionEditInfo(const AppState& s) {
  MotionEditInfo info;
  if (!s.motionEditor) return info;
  const MotionEditor& e = *s.motionEditor;
  info.applied = true;
  info.refining = e.job != nullptr;
  if (e.job)
    info.refiningSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - e.jobStarted).count();
  info.refinements = e.refinements;
  info.lastRefineMs = e.lastRefineMs;
  if (e.hasShown) {
    info.shown = true;
    const RefineMetrics& m = e.session.current.result.metrics;
    info.initialErrorPx = m.initialErrorPx, info.closingErrorPx = m.closingErrorPx,
    info.trajectoryErrorPx = m.trajectoryErrorPx;
    info.lines = int(s.doc.trajectories.size());
    info.initialBones = m.initialAgreement.bones, info.closingBones = m.closingAgreement.bones;
    info.initialAngleDegrees = m.initialAgreement.meanAngleDegrees;
    info.closingAngleDegrees = m.closingAgreement.meanAngleDegrees;
    for (const std::string& bone : m.initialAgreement.unmet) info.initialUnmet.push_back(boneDisplayName(bone));
    for (const std::string& bone : m.closingAgreement.unmet) info.closingUnmet.push_back(boneDisplayName(bone));
    info.closingLaidOut = e.session.current.result.laidOutBy.has_value();
    const std::vector<double>& w = e.session.current.result.editWeights;
    for (int f = 0; f < int(w.size()); ++f) {
      if (w[f] <= 0) continue;
      if (info.editedFrames.empty() || info.editedFrames.back().second != f - 1) info.editedFrames.push_back({f, f});
      else info.editedFrames.back().second = f;
    }
  }
  if (e.clipIndex >= 0 && e.clipIndex < int(s.clips.size())) info.clipName = s.clips[e.clipIndex].name;
  info.startFrame = e.startFrame;
  info.endFrame = e.endFrame;
  info.durationAsked = e.durationAsked;
  info.segmentSeconds = e.segmentSeconds;
  info.playedSeconds = e.playedSeconds;
  info.durationNote = e.durationNote;
  return info;
}

TrajectoryStrokeEdit classifyTrajectoryStroke(const SketchDocument& doc, const std::vector<InkPoint>& stroke,
                                              double snap) {
  static_assert(int(TrajectoryStrokeEdit::overdraw) == int(LineStrokeTarget::overdraw) &&
                int(TrajectoryStrokeEdit::redraw) == int(LineStrokeTarget::redraw));
  const LineStrokeTarget target = classifyLineStroke(doc.trajectories, stroke, snap);
  TrajectoryStrokeEdit out;
  out.kind = TrajectoryStrokeEdit::Kind(target.kind);
  out.trajectory = target.line;
  if (target.kind == LineStrokeTarget::overdraw)
    out.points = overdrawLine(doc.trajectories[target.line].points, stroke, snap);
  else if (target.kind == LineStrokeTarget::redraw)
    out.points = stroke;
  return out;
}

}  // namespace ms::ui
