// Sections: errors; validate; migrate; open.
#include "motion/library_schema.h"

#include <sys/stat.h>

#include <map>
#include <set>

namespace ms {
namespace {

// --- errors ----------------------------------------------------------------

bool isBusy(int rc) { return (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED; }

Error sqliteError(const std::string& path, sqlite3* db, int rc, const std::string& what) {
  if (isBusy(rc))
    return Error{path, 0, "",
                 std::string(kLibraryBusyMessage) + ": another program holds its write lock (" + what +
                     "); try again when it has finished"};
  if ((rc & 0xff) == SQLITE_NOTADB) return Error{path, 0, "", "not a motionsketch library (not an SQLite database)"};
  return Error{path, 0, "", what + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc))};
}

int stepOnce(sqlite3* db, const char* sql, std::string* firstColumn = nullptr, long long* firstInt = nullptr) {
  sqlite3_stmt* s = nullptr;
  int rc = sqlite3_prepare_v2(db, sql, -1, &s, nullptr);
  if (rc != SQLITE_OK) return rc;
  rc = sqlite3_step(s);
  if (rc == SQLITE_ROW) {
    if (firstColumn) {
      auto p = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
      *firstColumn = p ? p : "";
    }
    if (firstInt) *firstInt = sqlite3_column_int64(s, 0);
  }
  sqlite3_finalize(s);
  return rc == SQLITE_ROW || rc == SQLITE_DONE ? SQLITE_OK : rc;
}

// --- validate --------------------------------------------------------------

// Columns every version needs, by table; version 2 adds clips.hierarchy.
const std::map<std::string, std::vector<std::string>>& requiredColumns() {
  static const std::map<std::string, std::vector<std::string>> cols = {
      {"meta", {"key", "value"}},
      {"skeletons", {"id", "hash", "joints", "hierarchy"}},
      {"clips",
       {"id", "name", "source_path", "content_hash", "skeleton_id", "frame_time", "frames", "labels", "channels"}},
      {"clip_data", {"clip_id", "kind", "version", "data"}}};
  return cols;
}

Expected<std::set<std::string>> columnsOf(sqlite3* db, const std::string& path, const std::string& table) {
  std::set<std::string> out;
  sqlite3_stmt* s = nullptr;
  std::string sql = "SELECT name FROM pragma_table_info('" + table + "')";
  int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr);
  if (rc != SQLITE_OK) return sqliteError(path, db, rc, "cannot read the schema");
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) out.insert(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) return sqliteError(path, db, rc, "cannot read the schema");
  return out;
}

}  // namespace

Expected<int> validateLibrarySchema(sqlite3* db, const std::string& path) {
  long long userVersion = 0, tables = 0;
  if (int rc = stepOnce(db, "PRAGMA user_version", nullptr, &userVersion); rc != SQLITE_OK)
    return sqliteError(path, db, rc, "cannot read the library");
  if (int rc = stepOnce(db, "SELECT COUNT(*) FROM sqlite_master", nullptr, &tables); rc != SQLITE_OK)
    return sqliteError(path, db, rc, "cannot read the library");
  if (userVersion > kLibrarySchemaVersion)
    return Error{path, 0, "",
                 "made by a newer motionsketch (library schema version " + std::to_string(userVersion) +
                     "; this program reads versions up to " + std::to_string(kLibrarySchemaVersion) + ")"};
  if (tables == 0 && userVersion == 0) return 0;
  std::string format, metaVersion;
  auto metaCols = columnsOf(db, path, "meta");
  if (!metaCols) return metaCols.error();
  if (metaCols->count("key") && metaCols->count("value")) {
    stepOnce(db, "SELECT value FROM meta WHERE key='format'", &format);
    stepOnce(db, "SELECT value FROM meta WHERE key='version'", &metaVersion);
  }
  if (format != "motionsketch.library")
    return Error{path, 0, "", "not a motionsketch library (an SQLite file without motionsketch's tables)"};
  int version = int(userVersion);
  if (version == 0) {
    // Libraries of schema 1 predate user_version; meta.version says which.
    int v = std::atoi(metaVersion.c_str());
    if (v > kLibrarySchemaVersion)
      return Error{path, 0, "", "made by a newer motionsketch (library schema version " + metaVersion + ")"};
    version = 1;
  }
  for (const auto& [table, cols] : requiredColumns()) {
    auto have = columnsOf(db, path, table);
    if (!have) return have.error();
    if (have->empty()) return Error{path, 0, table, "damaged motionsketch library: table '" + table + "' is missing"};
    for (const auto& c : cols)
      if (!have->count(c))
        return Error{path, 0, table + "." + c,
                     "damaged motionsketch library: table '" + table + "' lacks column '" + c + "'"};
  }
  if (version >= 2) {
    auto have = columnsOf(db, path, "clips");
    if (!have) return have.error();
    if (!have->count("hierarchy"))
      return Error{path, 0, "clips.hierarchy", "damaged motionsketch library: table 'clips' lacks column 'hierarchy'"};
  }
  return version;
}

// --- migrate ---------------------------------------------------------------

namespace {
const char* kCreateSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE skeletons(
  id INTEGER PRIMARY KEY, hash INTEGER UNIQUE NOT NULL, joints INTEGER NOT NULL, hierarchy TEXT NOT NULL);
CREATE TABLE clips(
  id INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, source_path TEXT NOT NULL,
  content_hash INTEGER NOT NULL, skeleton_id INTEGER NOT NULL REFERENCES skeletons(id),
  frame_time REAL NOT NULL, frames INTEGER NOT NULL, labels TEXT NOT NULL, channels BLOB NOT NULL,
  hierarchy TEXT);
CREATE TABLE clip_data(
  clip_id INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE, kind TEXT NOT NULL,
  version INTEGER NOT NULL, data BLOB NOT NULL, PRIMARY KEY(clip_id, kind));
INSERT INTO meta VALUES('format', 'motionsketch.library');
INSERT INTO meta VALUES('version', '2');
PRAGMA user_version = 2;
)sql";

// Version 1 -> 2: each clip's own hierarchy, NULL for clips imported before
// (they export with their skeleton's hierarchy until re-imported; the next
// import of their unchanged files fills it in).
const char* kMigrate1To2 = R"sql(
ALTER TABLE clips ADD COLUMN hierarchy TEXT;
UPDATE meta SET value = '2' WHERE key = 'version';
PRAGMA user_version = 2;
)sql";
}  // namespace

std::optional<Error> migrateLibrarySchema(sqlite3* db, const std::string& path, int from) {
  if (from >= kLibrarySchemaVersion) return std::nullopt;
  int rc = sqlite3_exec(db, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) return sqliteError(path, db, rc, "cannot start the schema update");
  // Another process may have migrated or created it meanwhile: check again under the lock.
  auto now = validateLibrarySchema(db, path);
  if (!now) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    return now.error();
  }
  const char* sql = *now == 0 ? kCreateSchema : *now == 1 ? kMigrate1To2 : nullptr;
  if (sql) {
    char* msg = nullptr;
    rc = sqlite3_exec(db, sql, nullptr, nullptr, &msg);
    if (rc != SQLITE_OK) {
      std::string m = msg ? msg : sqlite3_errstr(rc);
      sqlite3_free(msg);
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      return sqliteError(
          path, nullptr, rc,
          std::string(*now == 0 ? "cannot create the library" : "cannot update the library schema") + " (" + m + ")");
    }
  }
  rc = sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    return sqliteError(path, db, rc, "cannot write the library");
  }
  return std::nullopt;
}

// --- open ------------------------------------------------------------------

namespace {
std::string fileUri(const std::string& path, const char* query) {
  std::string u = "file:";
  for (char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", unsigned(static_cast<unsigned char>(c)));
      u += buf;
    } else {
      u += c;
    }
  }
  return u + query;
}

void closeDb(sqlite3*& db) {
  sqlite3_close(db);
  db = nullptr;
}
}  // namespace

Expected<OpenedDatabase> openLibraryDatabase(const std::string& path, LibraryMode mode) {
  if (path.empty()) return Error{"", 0, "--db", "empty library path"};
  const bool memory = path == ":memory:";
  struct stat st;
  const bool exists = memory || ::stat(path.c_str(), &st) == 0;
  if (!exists && mode != LibraryMode::create)
    return Error{path, 0, "",
                 std::string(kLibraryMissingMessage) + " here (create one with: motionsketch library import DIR --db " +
                     path + ")"};
  if (exists && !memory && !S_ISREG(st.st_mode)) return Error{path, 0, "", "not a motionsketch library (not a file)"};

  OpenedDatabase out;
  int flags = SQLITE_OPEN_URI | (mode == LibraryMode::readOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) |
              (mode == LibraryMode::create ? SQLITE_OPEN_CREATE : 0);
  std::string name = memory ? path : fileUri(path, "");
  int rc = sqlite3_open_v2(name.c_str(), &out.db, flags, nullptr);
  if (rc != SQLITE_OK) {
    Error e = sqliteError(path, out.db, rc, "cannot open the library");
    closeDb(out.db);
    return e;
  }
  sqlite3_extended_result_codes(out.db, 1);
  // Readers wait briefly (in WAL mode they are not blocked by a writer);
  // writers wait for another import's or search's file transaction to end.
  sqlite3_busy_timeout(out.db, mode == LibraryMode::readOnly ? 5000 : 30000);
  auto version = validateLibrarySchema(out.db, path);
  if (!version && mode == LibraryMode::readOnly &&
      (version.error().message.find("unable to open") != std::string::npos ||
       version.error().message.find("readonly") != std::string::npos)) {
    // A WAL library in a folder we cannot write (no -shm file can be made): read it as immutable.
    closeDb(out.db);
    if (sqlite3_open_v2(fileUri(path, "?immutable=1").c_str(), &out.db, SQLITE_OPEN_URI | SQLITE_OPEN_READONLY,
                        nullptr) == SQLITE_OK)
      version = validateLibrarySchema(out.db, path);
  }
  if (!version) {
    closeDb(out.db);
    return version.error();
  }
  if (*version == 0 && mode != LibraryMode::create) {
    closeDb(out.db);
    return Error{path, 0, "",
                 std::string(kLibraryMissingMessage) +
                     " in this empty file (create one with: motionsketch library import DIR --db " + path + ")"};
  }
  out.readOnly = mode == LibraryMode::readOnly || sqlite3_db_readonly(out.db, "main") == 1;
  out.version = *version;
  if (!out.readOnly) {
    if (*version < kLibrarySchemaVersion) {
      if (auto e = migrateLibrarySchema(out.db, path, *version)) {
        closeDb(out.db);
        return *e;
      }
      out.version = kLibrarySchemaVersion;
    }
    // WAL: readers are never blocked by a writer. Set after validation, so a
    // foreign or newer file is never changed.
    sqlite3_exec(out.db, "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr);
    sqlite3_exec(out.db, "PRAGMA synchronous=NORMAL", nullptr, nullptr, nullptr);
  } else if (*version < kLibrarySchemaVersion && *version != 1) {
    closeDb(out.db);
    return Error{path, 0, "",
                 "library schema version " + std::to_string(*version) + " cannot be read without migrating it"};
  }
  sqlite3_exec(out.db, "PRAGMA foreign_keys=ON", nullptr, nullptr, nullptr);
  sqlite3_exec(out.db, "PRAGMA mmap_size=268435456", nullptr, nullptr, nullptr);
  return out;
}

}  // namespace ms
