// Sections: SQLite helpers; open; import (the store side); queries;
// secondary data.
#include "motion/library_sqlite.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "motion/bvh.h"
#include "motion/file_io.h"
#include "motion/library_store.h"

namespace fs = std::filesystem;

namespace ms {
namespace {

// --- SQLite helpers --------------------------------------------------------

class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) s_ = nullptr;
  }
  ~Stmt() { sqlite3_finalize(s_); }
  explicit operator bool() const { return s_ != nullptr; }
  // A statement that failed to prepare steps to SQLITE_ERROR, never crashes.
  Stmt& bind(int i, std::int64_t v) {
    if (s_) sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Stmt& bind(int i, double v) {
    if (s_) sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Stmt& bind(int i, const std::string& v) {
    if (s_) sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& bindBlob(int i, const void* p, size_t n) {
    if (s_) sqlite3_bind_blob64(s_, i, p, n, SQLITE_TRANSIENT);
    return *this;
  }
  bool step() { return s_ && sqlite3_step(s_) == SQLITE_ROW; }
  int run() { return s_ ? sqlite3_step(s_) : SQLITE_ERROR; }
  void reset() {
    if (!s_) return;
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::int64_t i64(int c) { return sqlite3_column_int64(s_, c); }
  double dbl(int c) { return sqlite3_column_double(s_, c); }
  std::string text(int c) {
    auto p = reinterpret_cast<const char*>(sqlite3_column_text(s_, c));
    return p ? std::string(p, size_t(sqlite3_column_bytes(s_, c))) : std::string();
  }
  std::string blob(int c) {
    auto p = static_cast<const char*>(sqlite3_column_blob(s_, c));
    return p ? std::string(p, size_t(sqlite3_column_bytes(s_, c))) : std::string();
  }

 private:
  sqlite3_stmt* s_ = nullptr;
};

void exec(sqlite3* db, const char* sql) { sqlite3_exec(db, sql, nullptr, nullptr, nullptr); }

}  // namespace

// --- open ------------------------------------------------------------------

Expected<std::unique_ptr<Library>> openSqliteLibrary(const std::string& path, LibraryMode mode) {
  if (mode == LibraryMode::create && path != ":memory:" && !path.empty()) {
    std::error_code ec;
    fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
  }
  auto opened = openLibraryDatabase(path, mode);
  if (!opened) return opened.error();
  return std::unique_ptr<Library>(new SqliteLibrary(opened->db, path, opened->version, opened->readOnly));
}

SqliteLibrary::~SqliteLibrary() { sqlite3_close(db_); }

// --- import ----------------------------------------------------------------

std::map<std::string, KnownClip> SqliteLibrary::knownClips() const {
  std::map<std::string, KnownClip> known;
  Stmt s(db_, "SELECT name, content_hash, source_path, hierarchy IS NOT NULL FROM clips");
  // Libraries of schema 1 stored paths as given (maybe relative): taken from the current folder.
  while (s.step())
    known[s.text(0)] = {std::uint64_t(s.i64(1)),
                        fs::path(s.text(2)).is_absolute() ? s.text(2) : absoluteLibraryPath(s.text(2)), s.i64(3) != 0};
  return known;
}

std::optional<std::string> SqliteLibrary::storeClip(const ParsedFile& r, bool replace, Stored& outcome) {
  auto fail = [&](const char* what) {
    std::string msg = std::string(what) + ": " + sqlite3_errmsg(db_);
    if ((sqlite3_errcode(db_) & 0xff) == SQLITE_BUSY) outcome = Stored::busy;
    exec(db_, "ROLLBACK");
    return std::optional<std::string>(r.file + ": " + msg);
  };
  outcome = Stored::written;
  if (sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) {
    if ((sqlite3_errcode(db_) & 0xff) == SQLITE_BUSY) outcome = Stored::busy;
    return r.file + ": cannot start writing (" + sqlite3_errmsg(db_) + ")";
  }
  bool replacing = false;
  {
    Stmt cur(db_, "SELECT content_hash, source_path, hierarchy IS NOT NULL FROM clips WHERE name=?");
    cur.bind(1, fileStem(r.file));
    if (cur.step()) {
      const std::string stored = cur.text(1);
      const bool samePath = (fs::path(stored).is_absolute() ? stored : absoluteLibraryPath(stored)) == r.sourcePath;
      if (std::uint64_t(cur.i64(0)) == r.hash && cur.i64(2) != 0) {
        exec(db_, "ROLLBACK");
        outcome = Stored::unchanged;
        return std::nullopt;
      }
      if (std::uint64_t(cur.i64(0)) != r.hash && !samePath) {
        if (!replace) {
          exec(db_, "ROLLBACK");
          outcome = Stored::clash;
          return clipNameClashMessage(r.file, stored);
        }
        replacing = true;
      }
    }
  }
  const Skeleton& sk = *r.data->skeleton;
  const std::uint64_t sh = sk.hash();
  std::int64_t sid = 0;
  {
    Stmt find(db_, "SELECT id FROM skeletons WHERE hash=?");
    find.bind(1, std::int64_t(sh));
    if (find.step()) {
      sid = find.i64(0);
    } else {
      Stmt add(db_, "INSERT INTO skeletons(hash, joints, hierarchy) VALUES(?,?,?)");
      add.bind(1, std::int64_t(sh))
          .bind(2, std::int64_t(sk.jointCount()))
          .bind(3, writeBvh(sk, r.data->frameTime, 0, {}));
      if (add.run() != SQLITE_DONE) return fail("cannot store its skeleton");
      sid = sqlite3_last_insert_rowid(db_);
    }
  }
  const std::string name = fileStem(r.file);
  {
    Stmt del(db_, "DELETE FROM clips WHERE name=?");
    del.bind(1, name);
    if (del.run() != SQLITE_DONE) return fail(replacing ? "cannot replace the old clip" : "cannot update the clip");
  }
  const auto& ch = r.data->channels;
  Stmt add(db_,
           "INSERT INTO clips(name, source_path, content_hash, skeleton_id, frame_time, frames, labels, channels,"
           " hierarchy) VALUES(?,?,?,?,?,?,?,?,?)");
  add.bind(1, name).bind(2, r.sourcePath).bind(3, std::int64_t(r.hash)).bind(4, sid);
  add.bind(5, r.data->frameTime).bind(6, std::int64_t(r.data->frameCount)).bind(7, nlohmann::json(r.labels).dump());
  add.bindBlob(8, ch.empty() ? static_cast<const void*>("") : ch.data(), ch.size() * sizeof(double));
  add.bind(9, writeBvh(sk, r.data->frameTime, 0, {}));
  if (add.run() != SQLITE_DONE) return fail("cannot store");
  const std::int64_t cid = sqlite3_last_insert_rowid(db_);
  Stmt data(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
  data.bind(1, cid).bind(2, std::string("positions_f32")).bind(3, std::int64_t(1));
  data.bindBlob(4, r.positions.empty() ? static_cast<const void*>("") : r.positions.data(),
                r.positions.size() * sizeof(float));
  if (data.run() != SQLITE_DONE) return fail("cannot store its joint positions");
  if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) return fail("cannot commit");
  if (replacing) outcome = Stored::replaced;
  return std::nullopt;
}

// --- queries ---------------------------------------------------------------

LibraryInfo SqliteLibrary::info() const {
  LibraryInfo i;
  Stmt s(db_, "SELECT COUNT(*), COALESCE(SUM(frames), 0) FROM clips");
  if (s.step()) {
    i.clips = int(s.i64(0));
    i.frames = s.i64(1);
  }
  Stmt k(db_, "SELECT COUNT(*) FROM skeletons WHERE id IN (SELECT skeleton_id FROM clips)");
  if (k.step()) i.skeletons = int(k.i64(0));
  return i;
}

namespace {
ClipRecord readRecord(Stmt& s) {
  ClipRecord r;
  r.id = s.i64(0);
  r.name = s.text(1);
  r.sourcePath = s.text(2);
  r.contentHash = std::uint64_t(s.i64(3));
  r.skeletonId = s.i64(4);
  r.frameTime = s.dbl(5);
  r.frameCount = int(s.i64(6));
  r.labels = parseLabelsJson(s.text(7));
  return r;
}
constexpr const char* kRecordColumns = "id, name, source_path, content_hash, skeleton_id, frame_time, frames, labels";
}  // namespace

std::vector<ClipRecord> SqliteLibrary::clips() const {
  std::vector<ClipRecord> out;
  Stmt s(db_, (std::string("SELECT ") + kRecordColumns + " FROM clips ORDER BY name").c_str());
  while (s.step()) out.push_back(readRecord(s));
  return out;
}

std::optional<ClipRecord> SqliteLibrary::findClip(const std::string& name) const {
  Stmt s(db_, (std::string("SELECT ") + kRecordColumns + " FROM clips WHERE name=?").c_str());
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return readRecord(s);
}

Expected<Clip> SqliteLibrary::loadClip(const std::string& name) const {
  // The clip's own hierarchy where it was stored (schema 2), else its skeleton's.
  const std::string own = version_ >= 2 ? "COALESCE(c.hierarchy, k.hierarchy)" : "k.hierarchy";
  Stmt s(db_, ("SELECT c.id, c.name, c.source_path, c.content_hash, c.skeleton_id, c.frame_time, c.frames, c.labels,"
               " c.channels, " +
               own + " FROM clips c JOIN skeletons k ON k.id = c.skeleton_id WHERE c.name=?")
                  .c_str());
  s.bind(1, name);
  if (!s.step()) return Error{path_, 0, "", "no clip named '" + name + "' in the library"};
  ClipRecord r = readRecord(s);
  auto c = decodeClipBlob(r, skeletonFromHierarchy(s.text(9)), s.blob(8));
  if (!c) return Error{path_, 0, "clips." + name, "stored motion is damaged"};
  return *c;
}

Expected<std::shared_ptr<const Skeleton>> SqliteLibrary::clipSkeleton(const std::string& name) const {
  const std::string own = version_ >= 2 ? "COALESCE(c.hierarchy, k.hierarchy)" : "k.hierarchy";
  Stmt s(db_, ("SELECT " + own + " FROM clips c JOIN skeletons k ON k.id = c.skeleton_id WHERE c.name=?").c_str());
  s.bind(1, name);
  if (!s.step()) return Error{path_, 0, "", "no clip named '" + name + "' in the library"};
  auto sk = skeletonFromHierarchy(s.text(0));
  if (!sk) return Error{path_, 0, "clips." + name + ".hierarchy", "stored hierarchy is damaged"};
  return sk;
}

std::map<std::int64_t, std::shared_ptr<const Skeleton>> SqliteLibrary::skeletons() const {
  std::map<std::int64_t, std::shared_ptr<const Skeleton>> skels;
  Stmt s(db_, "SELECT id, hierarchy FROM skeletons");
  while (s.step()) skels[s.i64(0)] = skeletonFromHierarchy(s.text(1));
  return skels;
}

std::vector<Clip> SqliteLibrary::loadAllClips() const {
  auto skels = skeletons();
  std::vector<Clip> out;
  Stmt s(db_, (std::string("SELECT ") + kRecordColumns + ", channels FROM clips ORDER BY name").c_str());
  while (s.step()) {
    ClipRecord r = readRecord(s);
    if (auto c = decodeClipBlob(r, skels[r.skeletonId], s.blob(8))) out.push_back(std::move(*c));
  }
  return out;
}

// --- secondary data --------------------------------------------------------

void SqliteLibrary::putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes) {
  if (readOnly_) return;  // secondary data is recomputed by whoever needs it
  Stmt s(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
  s.bind(1, clipId).bind(2, kind).bind(3, std::int64_t(version)).bindBlob(4, bytes.data(), bytes.size());
  s.run();
}

std::optional<Error> SqliteLibrary::putDataMany(const std::vector<ClipDataRow>& rows) {
  if (rows.empty() || readOnly_) return std::nullopt;
  auto fail = [&](const std::string& what) {
    Error e{path_, 0, "clip_data",
            "cannot store " + std::to_string(rows.size()) + " rows of search data: " + what + " (" +
                sqlite3_errmsg(db_) + ")"};
    exec(db_, "ROLLBACK");
    dataWriteFailure_ = e;
    return std::optional<Error>(e);
  };
  if (sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) return fail("cannot start writing");
  {
    Stmt s(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
    for (const auto& r : rows) {
      s.reset();
      s.bind(1, r.clipId).bind(2, r.kind).bind(3, std::int64_t(r.version)).bindBlob(4, r.bytes.data(), r.bytes.size());
      if (s.run() != SQLITE_DONE)
        return fail("cannot write the row of clip " + std::to_string(r.clipId) + " " + r.kind);
    }
  }
  if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) return fail("cannot commit");
  dataWriteFailure_.reset();
  return std::nullopt;
}

std::optional<std::string> SqliteLibrary::getData(std::int64_t clipId, const std::string& kind, int version) const {
  Stmt s(db_, "SELECT data FROM clip_data WHERE clip_id=? AND kind=? AND version=?");
  s.bind(1, clipId).bind(2, kind).bind(3, std::int64_t(version));
  if (!s.step()) return std::nullopt;
  return s.blob(0);
}

}  // namespace ms
