// The Keys tab's work saved with its sketch (ui/keys_tab.h): the library
// clip whose key poses were edited, the key frames and each key's local pose,
// under the sketch document's top-level key "keys" (one of its unknown keys
// to readers that do not know it, kept on save), so saving, autosave and
// recovery keep the edited keys.
//
//   "keys": {"clip": "dataset-1_walk_normal_001", "joints": 22, "max_error": 2,
//            "selected": 3, "frames": [0, 3, 9, ...],
//            "poses": [{"rotations": [w, x, y, z, ... per joint],
//                       "translations": [x, y, z, ... per joint]}, ...]}  (one per key)
//
// Numbers are written exactly (shortest round trip).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "motion/math.h"

namespace ms {

struct SavedKeys {
  std::string clip;  // library clip name
  int joints = 0;
  double maxError = 2;             // cm, the extraction tolerance
  int selected = 0;                // selected key
  std::vector<int> frames;         // key frames, strictly increasing, >= 0
  std::vector<Quat> rotations;     // keys x joints, local
  std::vector<Vec3> translations;  // keys x joints, local (file units)
};

// A sketch document's extras (JSON text of its unknown keys) with "keys" set
// to `k`, or removed when null.
std::string extrasWithSavedKeys(const std::string& extras, const SavedKeys* k);
// Takes "keys" out of `extras`. Empty when there is none; an Error naming the
// file and the field (e.g. "keys.poses[3].rotations") when it is malformed.
std::optional<Expected<SavedKeys>> takeSavedKeys(std::string& extras, const std::string& fileName = "");

}  // namespace ms
