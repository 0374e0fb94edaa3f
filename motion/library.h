// The motion library: one SQLite file holding clips, their skeletons and the
// secondary data later stages compute (features, histograms, motion frames).
//
// Schema (version 1):
//   skeletons(id, hash UNIQUE, joints, hierarchy)      hierarchy = BVH text, 0 frames
//   clips(id, name UNIQUE, source_path, content_hash, skeleton_id, frame_time,
//         frames, labels JSON, channels BLOB)           channels = frames x C float64
//   clip_data(clip_id, kind, version, data BLOB)      secondary data, per kind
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
};

struct ImportReport {
  int imported = 0;  // new or changed clips written
  int skipped = 0;   // unchanged (same content hash)
  std::vector<ImportFailure> failed;
  long long frames = 0;  // frames of the clips imported in this run
};

struct ImportOptions {
  int threads = 0;  // 0 = hardware concurrency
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

struct LibraryInfo {
  int clips = 0;
  long long frames = 0;
  int skeletons = 0;
};

class Library {
 public:
  // Opens (creating if needed) a library file. ":memory:" works for tests.
  static Expected<std::unique_ptr<Library>> open(const std::string& path);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  const std::string& path() const { return path_; }

  // Imports every *.bvh under each path (a file or a folder, recursively).
  ImportReport import(const std::vector<std::string>& paths, const ImportOptions& options = {});

  LibraryInfo info() const;
  std::vector<ClipRecord> clips() const;
  std::optional<ClipRecord> findClip(const std::string& name) const;
  Expected<Clip> loadClip(const std::string& name) const;
  // Every clip, decoded; clips of one skeleton share one Skeleton object.
  std::vector<Clip> loadAllClips() const;
  // Every skeleton, by ClipRecord::skeletonId (parsed once each).
  std::map<std::int64_t, std::shared_ptr<const Skeleton>> skeletons() const;

  // Secondary data per clip and kind ("histogram8", "features", ...);
  // dropped when the clip is re-imported with new content.
  void putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes);
  std::optional<std::string> getData(std::int64_t clipId, const std::string& kind, int version) const;
  // Many rows in one transaction (one disk sync instead of one per row).
  void putDataMany(const std::vector<ClipDataRow>& rows);

 private:
  explicit Library(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_;
  std::string path_;
};

// $MOTIONSKETCH_DB, else $XDG_DATA_HOME/motionsketch/library.sqlite, else
// ~/.local/share/motionsketch/library.sqlite (its folder is created).
std::string defaultLibraryPath();

}  // namespace ms
