// The motion-frame database kept in the library file: tables of its own,
// created when missing, beside the library's (motion/library.h):
//   nl_motion_frames(id TEXT PRIMARY KEY, clip TEXT, content_hash INTEGER, frame TEXT)   frame = JSON
//   nl_characters(name TEXT PRIMARY KEY, base TEXT, overrides TEXT)                      overrides = JSON list
// Frames are described from the clip names (clip_description.h) and measured
// from the clips once; a row whose clip changed is described again, a row a
// person wrote ("user": true) is kept as written.
#pragma once

#include <string>

#include "motion/error.h"
#include "motion/library.h"
#include "nl/motion_frame.h"

namespace ms::nl {

struct MotionStoreReport {
  int described = 0;   // frames made and measured in this call
  int loaded = 0;      // frames read back as stored
  bool stored = true;  // false when the file could not be written (then kept in memory only)
};

// Loads (describing and storing what is missing) the database for a library.
Expected<MotionDatabase> loadMotionDatabase(const Library& library, MotionStoreReport* report = nullptr);

// Writes a frame or a character type into the library's tables (replacing one of the same id/name).
std::optional<Error> storeMotionFrame(const std::string& libraryPath, const MotionFrame& frame);
std::optional<Error> storeCharacterType(const std::string& libraryPath, const CharacterType& type);

}  // namespace ms::nl
