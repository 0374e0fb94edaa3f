// The Keys tab's work saved with its sketch (ui/keys_tab.h): the motion whose
// key poses were edited, the key frames and each key's local pose and
// tangents, under the sketch document's top-level key "keys" (one of its
// unknown keys to readers that do not know it, kept on save), so saving,
// autosave and recovery keep the edited keys.
//
//   "keys": {"clip": "dataset-1_walk_normal_001", "joints": 22, "max_error": 2,
//            "selected": 3, "frames": [0, 3, 9, ...],
//            "poses": [{"rotations": [w, x, y, z, ... per joint],
//                       "translations": [x, y, z, ... per joint],
//                       "planted": [0, 1],                                   (optional)
//                       "rotation_out": [x, y, z, ... per joint], "rotation_in": [...],
//                       "translation_out": [...], "translation_in": [...]}, ...],  (optional, all four)
//            "name": "...", "tangents": "fitted",                              (optional)
//            "range": [first, last], "mirrored": true,                         (optional)
//            "source": {"frame_time": 0.0333, "frames": [{"rotations": [...],
//                                                          "translations": [...]}, ...]}}  (optional)
//
// The source motion the keys were made from: the library clip `clip` whole
// (version 1), its frames `range` (inclusive) mirrored or not, or the
// motion carried in `source` (a refined motion, a sequence, ...: `clip` then
// names the library clip whose skeleton it is on). Tangents: rad / frame in
// the joint's frame, file units / frame; absent: derived from the source by
// `tangents` ("fitted" or "captured-sides"; absent: "captured-sides", what
// version 1 was built with). Numbers are written exactly (shortest round trip).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "motion/math.h"

namespace ms {

struct SavedKeys {
  std::string clip;  // library clip name (the source, or the source's skeleton when `source` is carried)
  int joints = 0;
  double maxError = 2;             // cm, the extraction tolerance
  int selected = 0;                // selected key
  std::vector<int> frames;         // key frames, strictly increasing, >= 0
  std::vector<Quat> rotations;     // keys x joints, local
  std::vector<Vec3> translations;  // keys x joints, local (file units)
  // --- optional (all empty / absent in version 1)
  std::string name;                                 // the motion's name in the Keys tab
  std::string tangents;                             // "fitted", "captured-sides" or "" (= captured-sides)
  std::vector<std::uint8_t> planted;                // keys x 2 (left, right foot), or empty
  std::vector<Vec3> rotationOut, rotationIn;        // keys x joints each, or empty
  std::vector<Vec3> translationOut, translationIn;  // keys x joints each, or empty
  int rangeFirst = -1, rangeLast = -1;              // clip frames first..last (inclusive); -1: the whole clip
  bool mirrored = false;                            // the range's mirror image
  double sourceFrameTime = 0;                       // > 0: the source is carried (sourceRotations, ...)
  std::vector<Quat> sourceRotations;                // source frames x joints, local
  std::vector<Vec3> sourceTranslations;             // source frames x joints
  bool hasTangents() const { return !rotationOut.empty(); }
  bool carriesSource() const { return sourceFrameTime > 0; }
  int sourceFrames() const { return joints > 0 ? int(sourceRotations.size() / size_t(joints)) : 0; }
};

// A sketch document's extras (JSON text of its unknown keys) with "keys" set
// to `k`, or removed when null.
std::string extrasWithSavedKeys(const std::string& extras, const SavedKeys* k);
// Takes "keys" out of `extras`. Empty when there is none; an Error naming the
// file and the field (e.g. "keys.poses[3].rotations") when it is malformed.
std::optional<Expected<SavedKeys>> takeSavedKeys(std::string& extras, const std::string& fileName = "");

}  // namespace ms
