// The motion library: one SQLite file holding clips, their skeletons and the
// secondary data later stages compute (features, histograms, motion frames).
//
// Schema (version 2, PRAGMA user_version; versions and migrations in
// motion/library_schema.h):
//   meta(key, value)                                   format = motionsketch.library
//   skeletons(id, hash UNIQUE, joints, hierarchy)      hierarchy = BVH text, 0 frames: the motion space
//                                                      (Skeleton::hash), shared by clips
//   clips(id, name UNIQUE, source_path, content_hash, skeleton_id, frame_time,
//         frames, labels JSON, channels BLOB,          channels = frames x C float64 (little-endian)
//         hierarchy)                                   the clip's own BVH hierarchy (OFFSETs, End Sites)
//   clip_data(clip_id, kind, version, data BLOB)      secondary data, per kind
//
// Imports commit one transaction per file: a killed import keeps every file
// it finished and the next run does the rest. A clip name already taken by a
// clip of other content from another file is refused unless
// ImportOptions::replace; the same file changed is re-imported.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/library_schema.h"

struct sqlite3;

namespace ms {

struct ClipRecord {
  std::int64_t id = 0;
  std::string name;        // BVH file stem, unique in a library
  std::string sourcePath;  // as found at import
  std::uint64_t contentHash = 0;
  std::int64_t skeletonId = 0;
  double frameTime = 0;  // seconds
  int frameCount = 0;
  std::vector<std::string> labels;
};

struct ImportFailure {
  std::string file;
  std::string error;
  bool nameClash = false;  // refused: the clip name is taken by another file's clip
};

struct ImportReport {
  int imported = 0;  // new or changed clips written
  int skipped = 0;   // unchanged (same content hash)
  int replaced = 0;  // of `imported`: clips that replaced another file's clip of the same name (--replace)
  std::vector<ImportFailure> failed;
  long long frames = 0;  // frames of the clips imported in this run
  bool busy = false;     // stopped: another program held the library's write lock past the wait
};

struct ImportOptions {
  int threads = 0;       // 0 = hardware concurrency
  bool replace = false;  // a clip of another file with the same name is replaced instead of refused
  // Called after each file: (files done, files total, current file).
  std::function<void(int, int, const std::string&)> progress;
};

// One row of secondary data (Library::putDataMany).
struct ClipDataRow {
  std::int64_t clipId = 0;
  std::string kind;
  int version = 0;
  std::string bytes;
};

struct ParsedFile;  // library.cpp

struct LibraryInfo {
  int clips = 0;
  long long frames = 0;
  int skeletons = 0;
};

class Library {
 public:
  // Opens a library file (motion/library_schema.h: modes, version check,
  // migration). ":memory:" works for tests. The default creates the file.
  static Expected<std::unique_ptr<Library>> open(const std::string& path, LibraryMode mode = LibraryMode::create);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  const std::string& path() const { return path_; }
  bool readOnly() const { return readOnly_; }
  int schemaVersion() const { return version_; }

  // Imports every *.bvh under each path (a file or a folder, recursively).
  ImportReport import(const std::vector<std::string>& paths, const ImportOptions& options = {});

  LibraryInfo info() const;
  std::vector<ClipRecord> clips() const;
  std::optional<ClipRecord> findClip(const std::string& name) const;
  Expected<Clip> loadClip(const std::string& name) const;
  // Every clip, decoded; clips of one skeleton share one Skeleton object.
  std::vector<Clip> loadAllClips() const;
  // The clip's own hierarchy as imported (its OFFSETs, End Sites, channel
  // order); for a clip imported before schema 2, the library skeleton's.
  // Same joints and channels as the clip's library skeleton.
  Expected<std::shared_ptr<const Skeleton>> clipSkeleton(const std::string& name) const;
  // Every skeleton, by ClipRecord::skeletonId (parsed once each).
  std::map<std::int64_t, std::shared_ptr<const Skeleton>> skeletons() const;

  // Secondary data per clip and kind ("histogram8", "features", ...);
  // dropped when the clip is re-imported with new content.
  void putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes);
  std::optional<std::string> getData(std::int64_t clipId, const std::string& kind, int version) const;
  // Many rows in one transaction (one disk sync instead of one per row).
  void putDataMany(const std::vector<ClipDataRow>& rows);

 private:
  Library(sqlite3* db, std::string path, int version, bool readOnly)
      : db_(db), path_(std::move(path)), version_(version), readOnly_(readOnly) {}
  // Writes one parsed file in its own transaction; an error text on failure.
  // Under the write lock it looks again at the clip of that name (another
  // import may have stored it meanwhile): same content -> `unchanged`;
  // another file's other content -> refused as a clash unless `replace`.
  enum class Stored { written, replaced, unchanged, clash };
  std::optional<std::string> storeClip(const ParsedFile& r, bool replace, Stored& outcome);
  sqlite3* db_;
  std::string path_;
  int version_ = 0;
  bool readOnly_ = false;
};

// $MOTIONSKETCH_DB, else $XDG_DATA_HOME/motionsketch/library.sqlite, else
// ~/.local/share/motionsketch/library.sqlite (its folder is created).
std::string defaultLibraryPath();

// Decodes a stored clip: its channels blob (frames x channelCount float64)
// against the hierarchy text it was stored with. An Error (naming `where`)
// for any mismatch; never reads beyond the blob.
Expected<Clip> decodeStoredClip(const std::string& hierarchy, double frameTime, long long frames,
                                const std::string& blob, const std::string& where);

}  // namespace ms
