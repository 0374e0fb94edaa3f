// Sections: file names; open an existing copy; bulk pull; own writes.
#include "motion/library_pg_cache.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>

#include "motion/hash.h"
#include "motion/library_schema.h"

namespace fs = std::filesystem;

namespace ms::pg {

namespace {
bool run(sqlite3* db, const char* sql) { return sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == SQLITE_OK; }

// The copy's own record of where it came from (kept in its meta table).
std::optional<std::string> metaValue(sqlite3* db, const char* key) {
  sqlite3_stmt* s = nullptr;
  std::optional<std::string> out;
  if (sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = ?", -1, &s, nullptr) != SQLITE_OK) return out;
  sqlite3_bind_text(s, 1, key, -1, SQLITE_STATIC);
  if (sqlite3_step(s) == SQLITE_ROW) out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  sqlite3_finalize(s);
  return out;
}

bool setMeta(sqlite3* db, const char* key, const std::string& value) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", -1, &s, nullptr) != SQLITE_OK)
    return false;
  sqlite3_bind_text(s, 1, key, -1, SQLITE_STATIC);
  sqlite3_bind_text(s, 2, value.data(), int(value.size()), SQLITE_TRANSIENT);
  bool ok = sqlite3_step(s) == SQLITE_DONE;
  sqlite3_finalize(s);
  return ok;
}

// A prepared insert bound from one streamed server row (binary fields).
class Insert {
 public:
  Insert(sqlite3* db, const char* sql) { sqlite3_prepare_v2(db, sql, -1, &s_, nullptr); }
  ~Insert() { sqlite3_finalize(s_); }
  bool ok() const { return s_ != nullptr && ok_; }
  // kinds: 'i' int8/int4, 'd' float8, 't' text, 'b' bytea
  void row(const std::vector<Field>& f, const char* kinds) {
    if (!s_) return;
    sqlite3_reset(s_);
    for (int i = 0; kinds[i]; ++i) {
      const Field& v = f[size_t(i)];
      if (v.null)
        sqlite3_bind_null(s_, i + 1);
      else if (kinds[i] == 'i')
        sqlite3_bind_int64(s_, i + 1, v.i64());
      else if (kinds[i] == 'd')
        sqlite3_bind_double(s_, i + 1, v.f64());
      else if (kinds[i] == 't')
        sqlite3_bind_text(s_, i + 1, v.data, v.size, SQLITE_STATIC);
      else
        sqlite3_bind_blob(s_, i + 1, v.size ? v.data : "", v.size, SQLITE_STATIC);
    }
    if (sqlite3_step(s_) != SQLITE_DONE) ok_ = false;
  }

 private:
  sqlite3_stmt* s_ = nullptr;
  bool ok_ = true;
};

// Rows written after server version `since` (every row when since < 0) into
// `db`, inside the caller's transactions. Clip rows are never changed in
// place (a changed clip is a new row with a new id), so a clip is new here or
// gone from the server; gone clips (and their data) are deleted.
bool copyRows(Connection& c, sqlite3* db, long long since) {
  const std::string after = since < 0 ? "" : " WHERE changed > " + std::to_string(since);
  const char* verb = since < 0 ? "INSERT" : "INSERT OR REPLACE";
  bool ok = true;
  if (since >= 0) {
    run(db, "CREATE TEMP TABLE IF NOT EXISTS server_ids(id INTEGER PRIMARY KEY)");
    run(db, "DELETE FROM server_ids");
    Insert ids(db, "INSERT INTO server_ids(id) VALUES(?)");
    ok = c.stream("SELECT id FROM clips", {}, [&](const std::vector<Field>& f) { ids.row(f, "i"); }) && ids.ok() &&
         run(db, "DELETE FROM clip_data WHERE clip_id NOT IN (SELECT id FROM server_ids)") &&
         run(db, "DELETE FROM clips WHERE id NOT IN (SELECT id FROM server_ids)");
  }
  Insert sk(db, (std::string(verb) + " INTO skeletons(id, hash, joints, hierarchy) VALUES(?,?,?,?)").c_str());
  ok = ok &&
       c.stream("SELECT id, hash, joints, hierarchy FROM skeletons" + after, {},
                [&](const std::vector<Field>& f) { sk.row(f, "iiit"); }) &&
       sk.ok();
  Insert cl(db, (std::string(verb) +
                 " INTO clips(id, name, source_path, content_hash, skeleton_id, frame_time, frames, labels, "
                 "channels, hierarchy) VALUES(?,?,?,?,?,?,?,?,?,?)")
                    .c_str());
  ok = ok &&
       c.stream(
           "SELECT id, name, source_path, content_hash, skeleton_id, frame_time, frames, labels, channels,"
           " hierarchy FROM clips" +
               after,
           {}, [&](const std::vector<Field>& f) { cl.row(f, "ittiidittt"); }) &&
       cl.ok();
  Insert cd(db, (std::string(verb) + " INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)").c_str());
  ok = ok &&
       c.stream("SELECT clip_id, kind, version, data FROM clip_data" + after, {},
                [&](const std::vector<Field>& f) { cd.row(f, "itib"); }) &&
       cd.ok();
  return ok;
}
}  // namespace

// --- file names ------------------------------------------------------------

std::string localCopyFolder() {
  fs::path dir;
  if (const char* e = std::getenv("MOTIONSKETCH_CACHE_DIR"); e && *e)
    dir = e;
  else if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    dir = fs::path(x) / "motionsketch";
  else if (const char* h = std::getenv("HOME"); h && *h)
    dir = fs::path(h) / ".cache" / "motionsketch";
  else
    return "";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return ec ? "" : dir.string();
}

LocalCopy::LocalCopy(std::string libraryId, std::string where) : id_(std::move(libraryId)), where_(std::move(where)) {
  const std::string dir = localCopyFolder();
  Fnv1a h;
  h.add(where_.data(), where_.size());
  char name[64];
  std::snprintf(name, sizeof name, "pg-%016llx-", static_cast<unsigned long long>(h.value()));
  std::string safeId;
  for (char ch : id_)
    if (std::isalnum(static_cast<unsigned char>(ch))) safeId += ch;
  if (!dir.empty()) file_ = (fs::path(dir) / (name + safeId.substr(0, 32) + ".sqlite")).string();
}

// --- sync ------------------------------------------------------------------

std::optional<Error> LocalCopy::sync(Connection& c) {
  pulled_ = false;
  auto v = c.value("SELECT content_version FROM library_state");
  if (!v) return c.error("cannot read the library's version");
  const long long server = std::atoll(v->c_str());
  if (lib_ && version_ == server) {
    stale_ = false;
    return std::nullopt;
  }
  std::error_code ec;
  if (!lib_ && !file_.empty() && fs::exists(file_, ec)) {
    // Another program (or an earlier run) may have pulled this version, or an older one, already.
    auto opened = openLibraryDatabase(file_, LibraryMode::readWrite);
    if (opened) {
      auto lib = std::make_unique<SqliteLibrary>(opened->db, file_, opened->version, false);
      auto kept = metaValue(opened->db, "pg_content_version");
      if (metaValue(opened->db, "pg_library_id") == id_ && kept) {
        lib_ = std::move(lib);
        version_ = std::atoll(kept->c_str());
      }
    }
  }
  if (lib_ && version_ == server) {
    stale_ = false;
    return std::nullopt;
  }
  if (lib_ && version_ >= 0 && version_ < server) {
    if (auto e = update(c); !e)
      return std::nullopt;
    else if (c.failure() == Failure::unreachable || c.failure() == Failure::timeout)
      return e;
  }
  return pull(c);  // no copy, another library's, newer than the server (restored from a backup), or damaged
}

// --- incremental update ----------------------------------------------------

std::optional<Error> LocalCopy::update(Connection& c) {
  sqlite3* db = lib_->handle();
  auto fail = [&](Error e) {
    c.exec("ROLLBACK");
    run(db, "ROLLBACK");
    return std::optional<Error>(e);
  };
  if (!c.exec("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY")) return fail(c.error("cannot read the library"));
  auto v = c.value("SELECT content_version FROM library_state");
  if (!v) return fail(c.error("cannot read the library's version"));
  // Under the copy's write lock: another program may have brought it up meanwhile.
  if (!run(db, "BEGIN IMMEDIATE")) return fail(Error{where_, 0, "", "the local copy is busy"});
  auto kept = metaValue(db, "pg_content_version");
  const long long since = kept ? std::atoll(kept->c_str()) : -1;
  if (since < 0 || since > std::atoll(v->c_str()))
    return fail(Error{where_, 0, "", "the local copy does not fit the server"});
  if (!copyRows(c, db, since))
    return fail(c.failure() != Failure::none
                    ? c.error("cannot read the library")
                    : Error{where_, 0, "", "cannot write the local copy " + file_ + ": " + sqlite3_errmsg(db)});
  c.exec("COMMIT");
  if (!setMeta(db, "pg_content_version", *v) || !run(db, "COMMIT"))
    return fail(Error{where_, 0, "", "cannot write the local copy " + file_ + ": " + sqlite3_errmsg(db)});
  version_ = std::atoll(v->c_str());
  stale_ = false;
  pulled_ = true;
  return std::nullopt;
}

// --- bulk pull -------------------------------------------------------------

std::optional<Error> LocalCopy::pull(Connection& c) {
  static std::atomic<int> pulls{0};  // two opens in one process pull to two files
  const std::string tmp =
      file_.empty() ? ":memory:" : file_ + ".pull" + std::to_string(::getpid()) + "-" + std::to_string(pulls++);
  std::error_code ec;
  if (!file_.empty()) fs::remove(tmp, ec);
  auto opened = openLibraryDatabase(tmp, LibraryMode::create);
  if (!opened) return Error{where_, 0, "", "cannot make the local copy " + tmp + ": " + opened.error().message};
  sqlite3* db = opened->db;
  auto fail = [&](Error e) {
    c.exec("ROLLBACK");
    sqlite3_close(db);
    if (!file_.empty()) fs::remove(tmp, ec);
    return std::optional<Error>(e);
  };
  run(db, "PRAGMA synchronous=OFF");
  // One snapshot: the version read is the version of the rows read.
  if (!c.exec("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY")) return fail(c.error("cannot read the library"));
  auto v = c.value("SELECT content_version FROM library_state");
  if (!v) return fail(c.error("cannot read the library's version"));
  run(db, "BEGIN");
  bool ok = copyRows(c, db, -1);
  if (!ok)
    return fail(c.failure() != Failure::none
                    ? c.error("cannot read the library")
                    : Error{where_, 0, "", "cannot write the local copy " + tmp + ": " + sqlite3_errmsg(db)});
  c.exec("COMMIT");
  if (!setMeta(db, "pg_library_id", id_) || !setMeta(db, "pg_content_version", *v) || !run(db, "COMMIT"))
    return fail(Error{where_, 0, "", "cannot write the local copy " + tmp + ": " + sqlite3_errmsg(db)});
  if (!file_.empty()) {
    // Closing checkpoints the WAL: the renamed file is whole.
    sqlite3_close(db);
    fs::rename(tmp, file_, ec);
    if (ec) return Error{where_, 0, "", "cannot keep the local copy " + file_ + ": " + ec.message()};
    opened = openLibraryDatabase(file_, LibraryMode::readWrite);
    if (!opened) return Error{where_, 0, "", "cannot open the local copy " + file_ + ": " + opened.error().message};
    db = opened->db;
  }
  lib_ = std::make_unique<SqliteLibrary>(db, file_.empty() ? tmp : file_, opened->version, false);
  version_ = std::atoll(v->c_str());
  stale_ = false;
  pulled_ = true;
  return std::nullopt;
}

// --- own writes ------------------------------------------------------------

void LocalCopy::applied(long long version, const std::vector<ClipDataRow>& rows) {
  if (!lib_ || stale_ || version_ != version - 1) {
    stale_ = true;
    return;
  }
  if (lib_->putDataMany(rows)) {  // the copy lacks them: read it again from the server next time
    stale_ = true;
    return;
  }
  if (setMeta(lib_->handle(), "pg_content_version", std::to_string(version)))
    version_ = version;
  else
    stale_ = true;
}

}  // namespace ms::pg
