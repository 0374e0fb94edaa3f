// The motion library: clips, their skeletons and the secondary data later
// stages compute (features, histograms, motion frames), behind one store
// interface with two implementations chosen by the location given to
// Library::open (--db / $MOTIONSKETCH_DB):
//   a path             an SQLite file (motion/library_sqlite.h), the embedded default
//   postgresql://...   a PostgreSQL server through libpq (motion/library_pg.h; also postgres://)
//
// SQLite schema (version 2, PRAGMA user_version; versions and migrations in
// motion/library_schema.h):
//   meta(key, value)                                   format = motionsketch.library
//   skeletons(id, hash UNIQUE, joints, hierarchy)      hierarchy = BVH text, 0 frames: the motion space
//                                                      (Skeleton::hash), shared by clips
//   clips(id, name UNIQUE, source_path, content_hash, skeleton_id, frame_time,
//         frames, labels JSON, channels BLOB,          channels = frames x C float64 (little-endian)
//         hierarchy)                                   the clip's own BVH hierarchy (OFFSETs, End Sites)
//   clip_data(clip_id, kind, version, data BLOB)      secondary data, per kind
// The server schema is the same in spirit (docs/formats.md).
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
  bool unreachable = false;  // stopped: the library server went away (or timed out) mid-import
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

// One import's view of a clip already stored (Library::knownClips).
struct KnownClip {
  std::uint64_t hash = 0;
  std::string sourcePath;
  bool hasHierarchy = false;
};

class Library {
 public:
  // Opens a library: a file path (motion/library_schema.h: modes, version
  // check, migration; ":memory:" works for tests; the default creates the
  // file) or a postgresql:// URI (motion/library_pg.h).
  static Expected<std::unique_ptr<Library>> open(const std::string& location, LibraryMode mode = LibraryMode::create);
  virtual ~Library() = default;
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  // Printable location: the file path, or the server URI without any password.
  const std::string& path() const { return path_; }
  // Cannot write: a read-only open or file, or a server role without write rights.
  bool readOnly() const { return readOnly_; }
  int schemaVersion() const { return version_; }

  // Imports every *.bvh under each path (a file or a folder, recursively).
  ImportReport import(const std::vector<std::string>& paths, const ImportOptions& options = {});

  virtual LibraryInfo info() const = 0;
  virtual std::vector<ClipRecord> clips() const = 0;
  virtual std::optional<ClipRecord> findClip(const std::string& name) const = 0;
  virtual Expected<Clip> loadClip(const std::string& name) const = 0;
  // Every clip, decoded; clips of one skeleton share one Skeleton object.
  virtual std::vector<Clip> loadAllClips() const = 0;
  // The clip's own hierarchy as imported (its OFFSETs, End Sites, channel
  // order); for a clip imported before schema 2, the library skeleton's.
  // Same joints and channels as the clip's library skeleton.
  virtual Expected<std::shared_ptr<const Skeleton>> clipSkeleton(const std::string& name) const = 0;
  // Every skeleton, by ClipRecord::skeletonId (parsed once each).
  virtual std::map<std::int64_t, std::shared_ptr<const Skeleton>> skeletons() const = 0;

  // Secondary data per clip and kind ("histogram8", "features", ...);
  // dropped when the clip is re-imported with new content.
  virtual void putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes) = 0;
  virtual std::optional<std::string> getData(std::int64_t clipId, const std::string& kind, int version) const = 0;
  // Many rows in one transaction (one disk sync instead of one per row).
  // An error naming the library and what failed when the rows could not be
  // stored (none is; a read-only library stores nothing and reports nothing).
  virtual std::optional<Error> putDataMany(const std::vector<ClipDataRow>& rows) = 0;
  // The error of the last putDataMany, kept for callers that do not see its
  // result (a search index built through the library); nullopt after one that stored its rows.
  const std::optional<Error>& dataWriteFailure() const { return dataWriteFailure_; }

  // The last error of a store that can lose its connection (the server
  // store after open), else nullopt. Reads that failed returned empty.
  virtual std::optional<Error> failure() const { return std::nullopt; }

 protected:
  Library(std::string path, int version, bool readOnly)
      : path_(std::move(path)), version_(version), readOnly_(readOnly) {}
  // The store side of import(). storeClip writes one parsed file in its own
  // transaction; an error text on failure. Under the write lock it looks
  // again at the clip of that name (another import may have stored it
  // meanwhile): same content -> `unchanged`; another file's other content ->
  // refused as a clash unless `replace`. `busy`: the write lock was held past
  // the wait; `unreachable`: the server went away. Both stop the import.
  enum class Stored { written, replaced, unchanged, clash, busy, unreachable };
  virtual std::optional<std::string> storeClip(const ParsedFile& r, bool replace, Stored& outcome) = 0;
  // Every stored clip by name (source paths absolute), read once per import.
  virtual std::map<std::string, KnownClip> knownClips() const = 0;
  // Why import() refuses a read-only library.
  virtual std::string readOnlyReason() const { return "the library file is read-only: nothing imported"; }

  std::string path_;
  std::optional<Error> dataWriteFailure_;
  int version_ = 0;
  bool readOnly_ = false;
};

// Whether a --db location names a server ("postgresql://" or "postgres://").
bool isServerLocation(const std::string& location);
// A location fit to print: a server URI without its password (user:pw@ and
// ?password=...); a file path as it is.
std::string printableLocation(const std::string& location);

// $MOTIONSKETCH_DB, else $XDG_DATA_HOME/motionsketch/library.sqlite, else
// ~/.local/share/motionsketch/library.sqlite (its folder is created).
std::string defaultLibraryPath();

// Decodes a stored clip: its channels blob (frames x channelCount float64)
// against the hierarchy text it was stored with. An Error (naming `where`)
// for any mismatch; never reads beyond the blob.
Expected<Clip> decodeStoredClip(const std::string& hierarchy, double frameTime, long long frames,
                                const std::string& blob, const std::string& where);

}  // namespace ms
