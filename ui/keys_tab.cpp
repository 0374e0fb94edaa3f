// The Keys tab's state and commands (ui/keys_tab.h), no ImGui. Sections:
// opening a motion | rebuilding | edits with undo | saving | playback |
// the figures in the 3D view.
#include "ui/keys_tab.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "motion/bvh.h"
#include "motion/bvh_layout.h"
#include "motion/clip_ops.h"
#include "motion/concat.h"
#include "motion/forward_kinematics.h"
#include "motion/gltf_write.h"
#include "motion/hash.h"
#include "motion/key_edit.h"
#include "motion/key_extract.h"
#include "motion/mirror.h"
#include "ui/app_state.h"
#include "ui/commands.h"
#include "ui/motion_edit.h"
#include "ui/scene.h"

namespace ms::ui {

KeysTabState& keysTabState(AppState& s) {
  if (!s.keysTab) s.keysTab = std::make_shared<KeysTabState>();
  return *s.keysTab;
}

bool keysOpen(const AppState& s) { return s.keysTab && s.keysTab->track.keyCount() > 0; }

// ---- rebuilding -----------------------------------------------------------

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

const FootRig* rigOf(const KeysTabState& t) { return t.rig ? &*t.rig : nullptr; }

// The whole motion through the keys (after the key frames changed).
void rebuildAll(KeysTabState& t) {
  const auto t0 = Clock::now();
  t.motion = buildKeyPoseClip(t.track, rigOf(t), t.interpolation);
  t.motion.name = t.sourceName;
  t.positions = clipPositions(t.motion);
  t.keyPoses.clear();
  for (int k = 0; k < t.track.keyCount(); ++k) t.keyPoses.push_back(keyWorldPositions(t.track, k));
  t.selected = std::clamp(t.selected, 0, t.track.keyCount() - 1);
  t.frame = std::clamp(t.frame, 0, std::max(0, t.motion.frameCount - 1));
  t.lastRebuildMs = msSince(t0);
}

// The frames that depend on one edited key (a drag: live).
void rebuildAroundSelected(KeysTabState& t) {
  const auto t0 = Clock::now();
  rebuildAroundKey(t.track, t.selected, rigOf(t), t.interpolation, t.motion);
  clipPositions(t.motion, t.positions);
  t.keyPoses[size_t(t.selected)] = keyWorldPositions(t.track, t.selected);
  t.lastRebuildMs = msSince(t0);
}

// Every change of the keys: unsaved, and due for autosave when it is saved with the sketch.
void touch(AppState& s, KeysTabState& t) {
  ++t.revision;
  if (t.libraryClip.empty()) return;
  s.dirty = true;
  s.autosavedSinceEdit = false;
}

void record(AppState& s, KeysTabState& t, const std::string& label) {
  t.undoStack.push_back({label, t.track, t.selected, t.edited});
  if (t.undoStack.size() > 200) t.undoStack.erase(t.undoStack.begin());
  t.redoStack.clear();
  t.edited = true;
  touch(s, t);
}

std::string jointName(const KeysTabState& t, int joint) {
  if (t.roles)
    for (int j = 0; j < kSketchJointCount; ++j)
      if ((*t.roles)[SketchJoint(j)] == joint) return jointDisplayName(SketchJoint(j));
  return joint >= 0 && joint < t.track.jointCount() ? t.track.skeleton->joints[joint].name : "joint";
}

void centreCamera(KeysTabState& t) {
  if (t.selected < 0 || t.keyPoses.empty()) return;
  const Vec3 root = t.keyPoses[size_t(t.selected)][size_t(std::max(t.bodyRoot, 0))];
  t.camera.target = {root.x, 85, root.z};
}
}  // namespace

// ---- opening a motion -----------------------------------------------------

// The library clip whose skeleton `motion` is on (the same one, or one alike joint by joint), or "".
static std::string skeletonClipOf(const AppState& s, const Clip& motion) {
  for (const Clip& c : s.clips)
    if (c.skeleton == motion.skeleton) return c.name;
  for (const Clip& c : s.clips) {
    if (!c.skeleton || c.jointCount() != motion.jointCount()) continue;
    bool same = true;
    for (int j = 0; j < c.jointCount() && same; ++j) {
      const Joint &a = c.skeleton->joints[size_t(j)], &b = motion.skeleton->joints[size_t(j)];
      same = a.name == b.name && a.parent == b.parent && a.channels.size() == b.channels.size() &&
             length(a.offset - b.offset) < 1e-9;
    }
    if (same) return c.name;
  }
  return "";
}

bool keysOpenMotion(AppState& s, const Clip& motion, const std::string& name) {
  KeysTabState& t = keysTabState(s);
  if (motion.frameCount < 2 || !motion.skeleton) {
    t.status = "'" + name + "' has fewer than two frames: nothing to make key poses of";
    postMessage(s, Message::warning, "Keys: " + t.status);
    return false;
  }
  const auto t0 = Clock::now();
  t.sourceName = name;
  t.source = motion;
  // A motion of its own on a library clip's skeleton (keysOpenClip / keysOpenShown say otherwise).
  t.libraryClip = skeletonClipOf(s, motion);
  t.sourceFirst = t.sourceLast = -1;
  t.sourceMirrored = false;
  t.sourceCarried = true;
  t.pending.reset();  // another motion replaces the keys read with the sketch
  ++t.revision;
  t.roles.reset();
  t.rig.reset();
  t.bodyRoot = -1;
  t.planted.clear();
  if (auto roles = mapJointRoles(*motion.skeleton)) {
    t.roles = *roles;
    t.rig = footRig(*roles);
    t.bodyRoot = (*roles)[SketchJoint::root];
  }
  if (t.rig) t.planted = detectPlantedFeet(motion, *t.rig);
  t.parents.clear();
  for (const auto& j : motion.skeleton->joints) t.parents.push_back(j.parent);
  if (t.bodyRoot > 0) t.parents[size_t(t.bodyRoot)] = -1;  // a static joint above the hips is no bone
  KeyExtractionOptions o;
  o.maxError = t.maxError;
  o.interpolation = t.interpolation;
  const KeyExtraction x = extractKeyPoses(motion, rigOf(t), t.planted, o);
  t.extractionError = x.maxError;
  t.track = keyPoseTrack(motion, x.keys, t.planted, t.interpolation.tangents, rigOf(t));
  t.undoStack.clear();
  t.redoStack.clear();
  t.edited = false;
  t.selected = t.track.keyCount() > 2 ? 1 : 0;
  t.dragJoint = t.hoverJoint = t.timelineDragKey = -1;
  t.playing = false;
  rebuildAll(t);
  t.frame = t.track.frames[size_t(t.selected)];
  t.time = t.frame * t.motion.frameTime;
  centreCamera(t);
  t.seams.clear();
  t.saveName = name + "_keys";
  for (char& c : t.saveName)
    if (c == ' ' || c == '/' || c == '\\' || c == '(' || c == ')') c = '_';
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d key poses of %d frames (largest joint error %.2f cm) in %.0f ms",
                t.track.keyCount(), motion.frameCount, x.maxError, msSince(t0));
  t.status = buf;
  postMessage(s, Message::info, "Keys: " + name + ": " + t.status);
  return true;
}

bool keysOpenClip(AppState& s, int clipIndex) {
  if (clipIndex < 0 || clipIndex >= int(s.clips.size())) return false;
  if (!keysOpenMotion(s, s.clips[size_t(clipIndex)], s.clips[size_t(clipIndex)].name)) return false;
  s.keysTab->libraryClip = s.clips[size_t(clipIndex)].name;
  s.keysTab->sourceCarried = false;
  return true;
}

bool keysOpenShown(AppState& s) {
  if (auto refined = shownRefinedMotion(s)) return keysOpenMotion(s, *refined, refined->name);
  if (s.previewClip < 0 || s.previewClip >= int(s.clips.size())) {
    postMessage(s, Message::warning, "Keys: the 3D view shows no motion to open");
    return false;
  }
  const Clip& c = s.clips[size_t(s.previewClip)];
  const int first = std::clamp(s.rangeStart, 0, c.frameCount - 1),
            last = std::clamp(s.rangeEnd, first, c.frameCount - 1);
  Clip part = first == 0 && last == c.frameCount - 1 ? c : subClip(c, first, last);
  std::string name = c.name;
  if (part.frameCount != c.frameCount) name += "_f" + std::to_string(first) + "-" + std::to_string(last);
  if (s.previewMirrored) part = mirrorClip(part), name += "_mirrored";
  if (!keysOpenMotion(s, part, name)) return false;
  KeysTabState& t = *s.keysTab;
  t.libraryClip = c.name;
  t.sourceCarried = false;
  if (part.frameCount != c.frameCount) t.sourceFirst = first, t.sourceLast = last;
  t.sourceMirrored = s.previewMirrored;
  return true;
}

void keysExtract(AppState& s) {
  if (!keysOpen(s)) return;
  KeysTabState& t = *s.keysTab;
  record(s, t, "Extract key poses");
  KeyExtractionOptions o;
  o.maxError = t.maxError;
  o.interpolation = t.interpolation;
  const KeyExtraction x = extractKeyPoses(t.source, rigOf(t), t.planted, o);
  t.extractionError = x.maxError;
  t.track = keyPoseTrack(t.source, x.keys, t.planted, t.interpolation.tangents, rigOf(t));
  rebuildAll(t);
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d key poses at %.1f cm (largest joint error %.2f cm)", t.track.keyCount(),
                t.maxError, x.maxError);
  t.status = buf;
  postMessage(s, Message::info, std::string("Keys: ") + buf);
}

// ---- edits ------------------------------------------------------------------

void keysSelect(AppState& s, int key) {
  if (!keysOpen(s)) return;
  KeysTabState& t = *s.keysTab;
  if (key < 0 || key >= t.track.keyCount()) return;
  const bool changed = key != t.selected;
  t.selected = key;
  t.playing = false;
  keysSetFrame(s, t.track.frames[size_t(key)]);
  centreCamera(t);
  if (changed)
    postMessage(s, Message::info,
                "Keys: key " + std::to_string(key + 1) + " of " + std::to_string(t.track.keyCount()) +
                    " selected (frame " + std::to_string(t.track.frames[size_t(key)]) + ")");
}

void keysSetFrame(AppState& s, int frame) {
  if (!keysOpen(s)) return;
  KeysTabState& t = *s.keysTab;
  t.frame = std::clamp(frame, 0, t.motion.frameCount - 1);
  t.time = t.frame * t.motion.frameTime;
}

void keysBeginDrag(AppState& s, int joint) {
  if (!keysOpen(s)) return;
  KeysTabState& t = *s.keysTab;
  if (t.selected < 0 || !isDraggableJoint(rigOf(t), t.bodyRoot, joint)) return;
  record(s, t, "Drag " + jointName(t, joint));
  t.dragJoint = joint;
  t.playing = false;
}

void keysDragTo(AppState& s, Vec3 target) {
  if (!keysOpen(s) || s.keysTab->dragJoint < 0) return;
  KeysTabState& t = *s.keysTab;
  if (!dragKeyJoint(t.track, t.selected, t.dragJoint, target, rigOf(t), t.bodyRoot)) return;
  rebuildAroundSelected(
      t);  // (touched at the drag's start and end, not per move: the unsaved check serializes the sketch)
}

void keysEndDrag(AppState& s) {
  if (!keysOpen(s) || s.keysTab->dragJoint < 0) return;
  KeysTabState& t = *s.keysTab;
  char buf[256];
  std::snprintf(buf, sizeof buf, "dragged the %s of key %d (frame %d); motion rebuilt in %.2f ms",
                jointName(t, t.dragJoint).c_str(), t.selected + 1, t.track.frames[size_t(t.selected)], t.lastRebuildMs);
  t.status = buf;
  postMessage(s, Message::info, std::string("Keys: ") + buf);
  t.dragJoint = -1;
  touch(s, t);
}

bool keysAddKey(AppState& s) {
  if (!keysOpen(s)) return false;
  KeysTabState& t = *s.keysTab;
  if (keyAtFrame(t.track, t.frame) >= 0) {
    t.status = "frame " + std::to_string(t.frame) + " is a key already";
    return false;
  }
  KeyPoseTrack added = t.track;
  const int k = insertKey(added, t.motion, t.frame, t.planted, rigOf(t));
  if (k < 0) return false;
  record(s, t, "Add key");
  t.track = std::move(added);
  t.selected = k;
  rebuildAll(t);
  t.status = "added key " + std::to_string(k + 1) + " at frame " + std::to_string(t.frame);
  postMessage(s, Message::info, "Keys: " + t.status);
  return true;
}

bool keysRemoveKey(AppState& s) {
  if (!keysOpen(s)) return false;
  KeysTabState& t = *s.keysTab;
  if (t.selected <= 0 || t.selected >= t.track.keyCount() - 1) {
    t.status = "the first and the last key stay";
    return false;
  }
  record(s, t, "Remove key");
  const int frame = t.track.frames[size_t(t.selected)];
  removeKey(t.track, t.selected);
  t.selected -= 1;
  rebuildAll(t);
  t.status = "removed the key at frame " + std::to_string(frame);
  postMessage(s, Message::info, "Keys: " + t.status);
  return true;
}

bool keysMoveKey(AppState& s, int frame) {
  if (!keysOpen(s)) return false;
  KeysTabState& t = *s.keysTab;
  if (t.selected < 0 || frame == t.track.frames[size_t(t.selected)]) return false;
  KeyPoseTrack moved = t.track;
  if (!moveKey(moved, t.selected, frame)) {
    t.status = "a key moves only between its neighbours";
    return false;
  }
  // Steps of one timeline drag (or of repeated buttons) are one undo step.
  if (t.timelineDragKey < 0 || !t.moveRecorded) record(s, t, "Move key");
  t.moveRecorded = true;
  t.track = std::move(moved);
  rebuildAll(t);
  keysSetFrame(s, frame);
  t.status = "key " + std::to_string(t.selected + 1) + " moved to frame " + std::to_string(frame);
  return true;
}

void keysUndo(AppState& s) {
  if (!s.keysTab || s.keysTab->undoStack.empty()) return;
  KeysTabState& t = *s.keysTab;
  KeysTabState::Snapshot snap = std::move(t.undoStack.back());
  t.undoStack.pop_back();
  t.redoStack.push_back({snap.label, t.track, t.selected, t.edited});
  t.track = std::move(snap.track);
  t.selected = snap.selected;
  t.edited = snap.edited;
  t.dragJoint = -1;
  rebuildAll(t);
  touch(s, t);
  t.status = "undid " + snap.label;
  postMessage(s, Message::info, "Keys: " + t.status);
}

void keysRedo(AppState& s) {
  if (!s.keysTab || s.keysTab->redoStack.empty()) return;
  KeysTabState& t = *s.keysTab;
  KeysTabState::Snapshot snap = std::move(t.redoStack.back());
  t.redoStack.pop_back();
  t.undoStack.push_back({snap.label, t.track, t.selected, t.edited});
  t.track = std::move(snap.track);
  t.selected = snap.selected;
  t.edited = snap.edited;
  rebuildAll(t);
  touch(s, t);
  t.status = "redid " + snap.label;
  postMessage(s, Message::info, "Keys: " + t.status);
}

// ---- saving -------------------------------------------------------------------

namespace {
// The motion as written: on the library clip's own hierarchy when it came from one.
Clip motionToWrite(const AppState& s, const KeysTabState& t, const std::string& name) {
  Clip out = t.motion;
  out.name = name;
  if (s.library)
    for (const Clip& c : s.clips)
      if (c.name == t.source.name && c.skeleton == t.source.skeleton) {
        if (auto own = s.library->clipSkeleton(c.name)) out = withOwnHierarchy(out, *own);
        break;
      }
  return out;
}
}  // namespace

bool keysSaveToLibrary(AppState& s) {
  if (!keysOpen(s)) return false;
  KeysTabState& t = *s.keysTab;
  std::string name = t.saveName;
  for (char& c : name)
    if (c == '/' || c == '\\' || c == ' ') c = '_';
  if (name.empty() || name.size() > 200) {
    t.status = "give the new clip a name (at most 200 characters)";
    postMessage(s, Message::warning, "Keys: " + t.status);
    return false;
  }
  if (!s.library) {
    t.status = "no library is open";
    postMessage(s, Message::error, "Keys: " + t.status);
    return false;
  }
  if (s.library->findClip(name)) {
    t.status = "the library has a clip named '" + name + "' already: choose another name";
    postMessage(s, Message::warning, "Keys: " + t.status);
    return false;
  }
  std::filesystem::path dir = std::filesystem::path(s.libraryPath).parent_path();
  if (dir.empty() || s.libraryPath.find("://") != std::string::npos) dir = std::filesystem::temp_directory_path();
  dir /= "keys";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (dir / (name + ".bvh")).string();
  if (auto err = saveBvhFile(motionToWrite(s, t, name), path)) {
    t.status = err->str();
    postMessage(s, Message::error, "Keys: " + t.status);
    return false;
  }
  ImportReport r = s.library->import({path});
  if (!r.failed.empty()) {
    t.status = "saved " + path + " but the library refused it: " + r.failed[0].error;
    postMessage(s, Message::error, "Keys: " + t.status);
    return false;
  }
  // Appended, so the indices of the clips shown elsewhere stay.
  if (auto c = s.library->loadClip(name)) {
    finishRetrievalBeforeClipsChange(s);
    s.clips.push_back(std::move(*c));
  }
  t.status = "saved \"" + name + "\" (" + std::to_string(t.motion.frameCount) + " frames, " +
             std::to_string(t.track.keyCount()) + " keys) into the library";
  postMessage(s, Message::info, "Keys: " + t.status + ": " + path);
  return true;
}

bool keysExport(AppState& s, const std::string& path) {
  if (!keysOpen(s)) return false;
  KeysTabState& t = *s.keysTab;
  const Clip out = motionToWrite(s, t, std::filesystem::path(path).stem().string());
  const bool gltf = isGltfPath(path);
  if (auto err = gltf ? saveGltfFile(out, path) : saveBvhFile(out, path)) {
    postMessage(s, Message::error, std::string("Keys: ") + (gltf ? "glTF" : "BVH") + " export failed: " + err->str());
    return false;
  }
  s.lastExport = path;
  t.status = "exported to " + path;
  postMessage(s, Message::info, "Keys: exported the key-pose motion to " + path);
  return true;
}

// ---- the sequence editor ---------------------------------------------------------

bool keysAddPart(AppState& s, int clipIndex) {
  KeysTabState& t = keysTabState(s);
  if (clipIndex >= 0 && clipIndex < int(s.clips.size())) {
    t.parts.push_back({s.clips[size_t(clipIndex)].name, s.clips[size_t(clipIndex)]});
  } else if (clipIndex < 0 && keysOpen(s)) {
    Clip c = t.motion;
    c.name = t.sourceName + (t.edited ? " (edited)" : "");
    t.parts.push_back({c.name, std::move(c)});
  } else {
    return false;
  }
  t.status = "part " + std::to_string(t.parts.size() - 1) + ": " + t.parts.back().name;
  return true;
}

void keysRemovePart(AppState& s, int part) {
  KeysTabState& t = keysTabState(s);
  if (part >= 0 && part < int(t.parts.size())) t.parts.erase(t.parts.begin() + part);
}

namespace {
// "0,1,1,0" -> ids into `parts` entries; an error names the bad item.
std::optional<std::string> parseSequence(const std::string& text, int partCount, std::vector<int>& ids) {
  ids.clear();
  size_t p = 0;
  while (p <= text.size()) {
    size_t q = text.find(',', p);
    if (q == std::string::npos) q = text.size();
    std::string item = text.substr(p, q - p);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    char* end = nullptr;
    const long id = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || !end || *end != 0)
      return "sequence item " + std::to_string(ids.size() + 1) + " '" + item + "' is not a part id (e.g. 0,1,1,0)";
    if (id < 0 || id >= partCount)
      return "sequence item " + std::to_string(ids.size() + 1) + ": no part " + std::to_string(id) + " (ids 0.." +
             std::to_string(partCount - 1) + ")";
    ids.push_back(int(id));
    p = q + 1;
  }
  return std::nullopt;
}
}  // namespace

bool keysBuildSequence(AppState& s) {
  KeysTabState& t = keysTabState(s);
  std::vector<int> ids;
  if (t.parts.empty()) {
    t.status = "add parts first";
    return false;
  }
  if (auto err = parseSequence(t.sequenceText, int(t.parts.size()), ids)) {
    t.status = *err;
    postMessage(s, Message::warning, "Keys: " + t.status);
    return false;
  }
  std::vector<Clip> clips;
  std::string name = "sequence";
  for (int id : ids) clips.push_back(t.parts[size_t(id)].clip), name += "_" + std::to_string(id);
  ConcatOptions o;
  o.blendFrames = std::max(0, t.blendFrames);
  std::optional<JointRoles> roles;
  if (auto r = mapJointRoles(*clips.front().skeleton)) roles = *r;
  auto joined = concatenateParts(clips, o, roles ? &*roles : nullptr);
  if (!joined) {
    t.status = joined.error().str();
    postMessage(s, Message::warning, "Keys: " + t.status);
    return false;
  }
  joined->clip.name = name;
  if (!keysOpenMotion(s, joined->clip, name)) return false;
  t.seams = joined->seams;
  std::string seams;
  for (int f : t.seams) seams += (seams.empty() ? "" : ", ") + std::to_string(f);
  t.status = "sequence of " + std::to_string(ids.size()) + " parts, " + std::to_string(joined->clip.frameCount) +
             " frames, seams at " + (seams.empty() ? "none" : seams) + "; " + t.status;
  postMessage(s, Message::info, "Keys: " + t.status);
  return true;
}

// ---- playback -------------------------------------------------------------------

void keysTogglePlay(AppState& s) {
  if (!keysOpen(s)) return;
  KeysTabState& t = *s.keysTab;
  t.playing = !t.playing;
  if (t.playing && t.frame >= t.motion.frameCount - 1) t.time = 0, t.frame = 0;
  if (t.playing) postMessage(s, Message::info, "Keys: playing " + t.sourceName);
}

void keysAdvance(AppState& s, double dt) {
  if (!keysOpen(s) || !s.keysTab->playing) return;
  KeysTabState& t = *s.keysTab;
  const double length = t.motion.frameCount * t.motion.frameTime;
  t.time += dt;
  if (t.time >= length) {
    if (t.loop) {
      t.time = std::fmod(t.time, length);
    } else {
      t.time = length - t.motion.frameTime;
      t.playing = false;
    }
  }
  t.frame = std::clamp(int(t.time / t.motion.frameTime), 0, t.motion.frameCount - 1);
}

// ---- saved with the sketch ----------------------------------------------------------

std::optional<SavedKeys> keysToSave(const AppState& s) {
  if (!s.keysTab) return std::nullopt;
  const KeysTabState& t = *s.keysTab;
  if (t.pending) return t.pending;
  if (!keysOpen(s) || !t.edited || t.libraryClip.empty()) return std::nullopt;
  SavedKeys k;
  k.clip = t.libraryClip;
  k.joints = t.track.jointCount();
  k.maxError = t.maxError;
  k.selected = std::max(0, t.selected);
  k.frames = t.track.frames;
  k.rotations = t.track.rotations;
  k.translations = t.track.translations;
  k.name = t.sourceName;
  k.tangents = t.interpolation.tangents == KeyTangents::capturedSides ? "captured-sides" : "fitted";
  k.planted = t.track.planted;
  // Each key's tangents as they are (an inserted key's came from the motion shown, not the source).
  const size_t n = t.track.frames.size() * size_t(k.joints);
  if (t.track.rotationTangents.size() == n && t.track.rotationInTangents.size() == n &&
      t.track.translationTangents.size() == n && t.track.translationInTangents.size() == n) {
    k.rotationOut = t.track.rotationTangents;
    k.rotationIn = t.track.rotationInTangents;
    k.translationOut = t.track.translationTangents;
    k.translationIn = t.track.translationInTangents;
  }
  if (t.sourceCarried) {
    k.sourceFrameTime = t.source.frameTime;
    k.sourceRotations = t.source.rotations;
    k.sourceTranslations = t.source.translations;
  } else {
    k.rangeFirst = t.sourceFirst;
    k.rangeLast = t.sourceLast;
    k.mirrored = t.sourceMirrored;
  }
  return k;
}

std::uint64_t keysSaveIdentity(const AppState& s) {
  if (!s.keysTab) return 0;
  const KeysTabState& t = *s.keysTab;
  if (t.pending) return 0x51ed27e9ull | 1;
  if (!keysOpen(s) || !t.edited || t.libraryClip.empty()) return 0;
  // The content that would be written (not an edit count: undoing back to the saved keys is saved), hashed
  // once per change. The selected key is left out: selecting is no edit.
  Fnv1aWords state;
  state.add(t.revision);
  state.add(std::uint64_t(std::hash<std::string>{}(t.libraryClip)));
  state.add(std::uint64_t(t.sourceFirst + 1) << 32 | std::uint64_t(t.sourceLast + 1));
  state.add(std::uint64_t(t.sourceCarried) << 1 | std::uint64_t(t.sourceMirrored));
  state.add(std::uint64_t(t.interpolation.tangents == KeyTangents::fitted));
  state.add(t.maxError);
  if (t.hashedState == (state.value() | 1)) return t.savedContentHash;
  std::optional<SavedKeys> k = keysToSave(s);
  if (!k) return 0;
  k->selected = 0;
  t.hashedState = state.value() | 1;
  t.savedContentHash = std::uint64_t(std::hash<std::string>{}(extrasWithSavedKeys("", &*k))) | 1;
  return t.savedContentHash;
}

std::string keysSourceDescription(const KeysTabState& t) {
  if (t.libraryClip.empty()) return "Edits are not saved with the sketch: no library clip has this skeleton";
  std::string what;
  if (t.sourceCarried)
    what = "with the motion itself (on the skeleton of " + t.libraryClip + ")";
  else if (t.sourceFirst >= 0)
    what = "as keys of frames " + std::to_string(t.sourceFirst) + "-" + std::to_string(t.sourceLast) + " of " +
           t.libraryClip;
  else
    what = "as keys of the library clip " + t.libraryClip;
  if (t.sourceMirrored) what += ", mirrored";
  return "Edits are saved with the sketch (and autosaved) " + what;
}

namespace {
// The motion the saved keys were made from, or nullopt (with the reason) when this library cannot give it.
std::optional<Clip> savedSource(const AppState& s, const SavedKeys& k, std::string& why) {
  const Clip* c = nullptr;
  for (const Clip& l : s.clips)
    if (l.name == k.clip) c = &l;
  if (!c || c->jointCount() != k.joints) {
    why = "which this library does not have (or not with that skeleton)";
    return std::nullopt;
  }
  Clip src;
  if (k.carriesSource()) {
    src.skeleton = c->skeleton;
    src.name = k.name.empty() ? c->name : k.name;
    src.frameTime = k.sourceFrameTime;
    src.frameCount = k.sourceFrames();
    src.rotations = k.sourceRotations;
    src.translations = k.sourceTranslations;
  } else if (k.rangeFirst >= 0) {
    if (k.rangeLast >= c->frameCount) {
      why = "whose frames " + std::to_string(k.rangeFirst) + ".." + std::to_string(k.rangeLast) +
            " this library's clip does not have";
      return std::nullopt;
    }
    src = subClip(*c, k.rangeFirst, k.rangeLast);
  } else {
    src = *c;
  }
  if (k.mirrored) src = mirrorClip(src);
  if (k.frames.back() >= src.frameCount) {
    why = "whose key frames go beyond its " + std::to_string(src.frameCount) + " frames";
    return std::nullopt;
  }
  return src;
}
}  // namespace

void takeSavedKeysOf(AppState& s, SketchDocument& doc, const std::string& fileName) {
  const bool printView = s.keysTab && s.keysTab->printView;
  s.keysTab.reset();  // the Keys tab's work belonged to the sketch replaced
  auto k = takeSavedKeys(doc.extras, fileName);
  if (!k) return;
  if (!*k) {
    postMessage(s, Message::warning, "Ignoring the key poses saved with the sketch: " + k->error().str());
    return;
  }
  const SavedKeys& saved = **k;
  KeysTabState& t = keysTabState(s);
  t.printView = printView;
  std::string why;
  const std::optional<Clip> source = savedSource(s, saved, why);
  if (!source) {
    t.pending = saved;
    postMessage(
        s, Message::warning,
        "The key poses saved with the sketch are of '" + saved.clip + "', " + why + "; they are kept in the sketch");
    return;
  }
  t.maxError = saved.maxError;
  t.interpolation.tangents = saved.tangents == "fitted" ? KeyTangents::fitted : KeyTangents::capturedSides;
  const std::string name = saved.name.empty() ? source->name : saved.name;
  if (!keysOpenMotion(s, *source, name)) return;
  t.libraryClip = saved.clip;
  t.sourceCarried = saved.carriesSource();
  t.sourceFirst = saved.rangeFirst;
  t.sourceLast = saved.rangeLast;
  t.sourceMirrored = saved.mirrored;
  t.track = keyPoseTrack(t.source, saved.frames, t.planted, t.interpolation.tangents, rigOf(t));
  t.track.rotations = saved.rotations;
  t.track.translations = saved.translations;
  if (saved.planted.size() == t.track.planted.size()) t.track.planted = saved.planted;
  if (saved.hasTangents()) {  // exactly what was left (else: from the source, as version 1 did)
    t.track.rotationTangents = saved.rotationOut;
    t.track.rotationInTangents = saved.rotationIn;
    t.track.translationTangents = saved.translationOut;
    t.track.translationInTangents = saved.translationIn;
  }
  t.selected = saved.selected;
  t.edited = true;
  rebuildAll(t);
  t.frame = t.track.frames[size_t(t.selected)];
  t.time = t.frame * t.motion.frameTime;
  centreCamera(t);
  t.status = "the key poses saved with the sketch: " + std::to_string(t.track.keyCount()) + " keys of " + t.sourceName;
  postMessage(s, Message::info, "Keys: " + t.status);
}

// ---- the figures in the 3D view ---------------------------------------------------

bool addKeysFigures(const AppState& s, Scene& scene) {
  if (s.tab != SideTab::keys || !keysOpen(s)) return false;
  const KeysTabState& t = *s.keysTab;
  const int J = t.motion.jointCount();
  auto poseAt = [&](int f) {
    std::vector<Vec3> p(static_cast<size_t>(J));
    const float* q = &t.positions[size_t(f) * J * 3];
    for (int j = 0; j < J; ++j) p[size_t(j)] = {q[3 * j], q[3 * j + 1], q[3 * j + 2]};
    return p;
  };
  if (t.bodyRoot >= 0) {  // the root's path, and a tick at every key
    std::vector<Vec3> path;
    for (int f = 0; f < t.motion.frameCount; ++f) {
      Vec3 r = poseAt(f)[size_t(t.bodyRoot)];
      path.push_back({r.x, 0.5, r.z});
    }
    addRibbon(scene, path, {0.55f, 0.75f, 1.0f, 0.8f}, 0.8);
    for (int k = 0; k < t.track.keyCount(); ++k) {
      const Vec3 r = path[size_t(t.track.frames[size_t(k)])];
      scene.primitives.push_back({ScenePrimitive::Ball, r, r, k == t.selected ? 3.0 : 1.8,
                                  k == t.selected ? Rgba{0.95f, 0.62f, 0.25f, 1} : Rgba{0.7f, 0.8f, 1.0f, 0.9f}, -1});
    }
  }
  addSkeleton(scene, poseAt(t.frame), t.parents, {0.86f, 0.82f, 0.74f, 1}, {0.95f, 0.62f, 0.25f, 1}, 2.6, false);
  return true;
}

}  // namespace ms::ui
