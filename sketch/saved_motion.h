// The applied motion saved with its sketch (the file format; refine/
// saved_motion.h makes one from a refinement and restores it): the refined
// (and edited) motion the 3D view shows, with what it takes to go on editing
// it after the sketch is opened again (the segment it was refined from, the
// camera, the cleanup setting and the lines' timing). It lives in the sketch
// document under the top-level key "motion" (docs/CONTRACTS.md; it is one of
// the document's unknown keys to readers that do not know it, kept on save),
// so saving, autosave and recovery keep the motion with the strokes that
// made it: an edit's kept motion (refine/redraw.h) is not lost when the
// sketch is closed.
//
//   "motion": {"clip": "dataset-1_walk_old_001", "start_frame": 10, "end_frame": 70,
//              "mirrored": true,  (optional, false when absent: the segment's mirror image,
//                                  motion/mirror.h, was refined)
//              "closing_laid_out": true,  (optional, false when absent: the closing figure was read
//                                          as drawn beside the first, sketch/layout_reading.h)
//              "retimed_frames": 73,  (optional, absent when not retimed: the segment was played over this
//                                      many frames at its own frame rate, the sketch's duration, refine.h
//                                      retimeSegment; frames and line_times hold that many)
//              "skeleton_hash": "9f2c...", "joints": 24, "low_pass_hz": 6,
//              "sketch_key": "4be1...",  (the sketch state it was refined for)
//              "camera": {"rotation": [w, x, y, z], "scale": s, "offset": [x, y]},
//              "refined_camera": {...},  (the camera it was refined and measured under)
//              "position_joints": ["Hips"],  (joints with position channels)
//              "frames": [{"rotations": [w, x, y, z, ... per joint], "positions": [x, y, z, ... per position joint]}],
//              "line_times": [{"from_last": false, "arc": [... px per frame]}, ...],
//              "refined_for": {a sketch document}}  (only when saved while an edit refined: the
//                                                   sketch state the motion belongs to)
//
// Numbers are written exactly (shortest round trip), so the motion read back
// is the one that was shown, bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "motion/math.h"
#include "sketch/document.h"

namespace ms {

struct SavedCamera {  // recon/camera.h SketchCamera's fields
  Quat rotation;
  double scale = 1;
  Vec2 offset;
};

struct SavedLineTime {  // refine/line_timing.h LineTime's fields
  bool fromLast = false;
  std::vector<double> arc;  // one per frame, or none
};

struct SavedMotion {
  std::string clip;                  // library clip name (BVH file stem)
  int startFrame = 0, endFrame = 0;  // the refined segment of it, inclusive
  bool mirrored = false;             // refined from mirrorClip of that segment (motion/mirror.h)
  bool closingLaidOut = false;       // refined with the closing figure read as beside the first (RefineOptions)
  // The segment played over this many frames at its own rate before refinement (the sketch's duration,
  // refine/refine.h retimeSegment); 0: not retimed, the segment's own endFrame - startFrame + 1.
  int retimedFrames = 0;
  std::uint64_t skeletonHash = 0;    // Skeleton::hash() of the clip's skeleton
  int joints = 0;
  double lowPassHz = 0;              // RefineOptions::sourceLowPassHz it was refined under
  std::uint64_t sketchKey = 0;       // the program's key of the sketch state it belongs to
  SavedCamera camera;                // the camera refinement starts from
  SavedCamera refinedCamera;         // RefineResult::camera
  std::vector<std::string> positionJoints;  // joints with position channels, by name
  std::vector<Quat> rotations;              // frames x joints
  std::vector<Vec3> positions;              // frames x positionJoints
  std::vector<SavedLineTime> lineTimes;     // per sketch trajectory
  // The sketch it was refined for, when that is not the document it is saved
  // in (saved while an edit of it refined); sketchKey is that sketch's.
  std::optional<SketchDocument> refinedFor;
  int segmentFrames() const { return endFrame - startFrame + 1; }                         // of the library clip
  int frameCount() const { return retimedFrames > 0 ? retimedFrames : segmentFrames(); }  // of the motion
};

// A sketch document's top-level extras (JSON text of its unknown keys, as
// SketchDocument::extras) with "motion" set to `m`, or removed when null.
std::string extrasWithSavedMotion(const std::string& extras, const SavedMotion* m);
// Takes "motion" out of `extras`. Empty when there is none; an Error naming
// the file and the field (e.g. "motion.frames[3].rotations") when it is
// malformed (extras lose the key all the same).
std::optional<Expected<SavedMotion>> takeSavedMotion(std::string& extras, const std::string& fileName = "");

}  // namespace ms
