#include "nl/motion_store.h"

#include <sqlite3.h>

#include <map>
#include <set>

#include "nl/clip_description.h"

namespace ms::nl {

namespace {
using nlohmann::json;

const char* kSchema =
    "CREATE TABLE IF NOT EXISTS nl_motion_frames(id TEXT PRIMARY KEY, clip TEXT, content_hash INTEGER, frame TEXT);"
    "CREATE TABLE IF NOT EXISTS nl_characters(name TEXT PRIMARY KEY, base TEXT, overrides TEXT);";

struct Db {
  sqlite3* db = nullptr;
  ~Db() {
    if (db) sqlite3_close(db);
  }
};

bool openDb(const std::string& path, Db& d, bool write) {
  if (path.empty() || path == ":memory:") return false;
  int flags = write ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
  if (sqlite3_open_v2(path.c_str(), &d.db, flags, nullptr) != SQLITE_OK) return false;
  sqlite3_busy_timeout(d.db, 5000);
  return true;
}

bool exec(sqlite3* db, const char* sql) { return sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == SQLITE_OK; }

std::string columnText(sqlite3_stmt* st, int i) {
  const unsigned char* t = sqlite3_column_text(st, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

bool putFrame(sqlite3* db, const MotionFrame& f, std::uint64_t hash) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, "INSERT OR REPLACE INTO nl_motion_frames(id, clip, content_hash, frame) VALUES(?,?,?,?)",
                         -1, &st, nullptr) != SQLITE_OK)
    return false;
  std::string js = motionFrameToJson(f).dump();
  sqlite3_bind_text(st, 1, f.id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, f.clip.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st, 3, sqlite3_int64(hash));
  sqlite3_bind_text(st, 4, js.c_str(), -1, SQLITE_TRANSIENT);
  bool ok = sqlite3_step(st) == SQLITE_DONE;
  sqlite3_finalize(st);
  return ok;
}

bool putCharacter(sqlite3* db, const CharacterType& c) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, "INSERT OR REPLACE INTO nl_characters(name, base, overrides) VALUES(?,?,?)", -1, &st,
                         nullptr) != SQLITE_OK)
    return false;
  std::string ov = json(c.overrides).dump();
  sqlite3_bind_text(st, 1, c.name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, c.base.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 3, ov.c_str(), -1, SQLITE_TRANSIENT);
  bool ok = sqlite3_step(st) == SQLITE_DONE;
  sqlite3_finalize(st);
  return ok;
}
}  // namespace

Expected<MotionDatabase> loadMotionDatabase(const Library& library, MotionStoreReport* report) {
  MotionStoreReport rep;
  MotionDatabase db;
  Db d;
  bool canWrite = openDb(library.path(), d, true) && exec(d.db, kSchema);
  if (!canWrite) {
    Db r;
    if (d.db) sqlite3_close(d.db), d.db = nullptr;
    if (openDb(library.path(), r, false)) std::swap(d.db, r.db);
    rep.stored = false;
  }
  // Stored rows.
  struct Row {
    std::uint64_t hash;
    MotionFrame frame;
  };
  std::map<std::string, std::vector<Row>> byClip;
  std::vector<MotionFrame> userFrames;
  if (d.db) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(d.db, "SELECT id, clip, content_hash, frame FROM nl_motion_frames ORDER BY id", -1, &st,
                           nullptr) == SQLITE_OK) {
      while (sqlite3_step(st) == SQLITE_ROW) {
        std::string id = columnText(st, 0);
        json j = json::parse(columnText(st, 3), nullptr, false);
        auto f = motionFrameFromJson(j, "nl_motion_frames[" + id + "].frame");
        if (!f) return Error{library.path(), 0, f.error().field, f.error().message};
        if (f->userDefined)
          userFrames.push_back(*f);
        else
          byClip[columnText(st, 1)].push_back({std::uint64_t(sqlite3_column_int64(st, 2)), *f});
      }
      sqlite3_finalize(st);
    }
    if (sqlite3_prepare_v2(d.db, "SELECT name, base, overrides FROM nl_characters ORDER BY rowid", -1, &st, nullptr) ==
        SQLITE_OK) {
      while (sqlite3_step(st) == SQLITE_ROW) {
        CharacterType c{columnText(st, 0), columnText(st, 1), {}};
        json ov = json::parse(columnText(st, 2), nullptr, false);
        if (ov.is_array())
          for (const auto& v : ov)
            if (v.is_string()) c.overrides.push_back(v.get<std::string>());
        db.characters.push_back(std::move(c));
      }
      sqlite3_finalize(st);
    }
  }
  if (db.characters.empty()) {
    db.characters = defaultCharacters();
    if (canWrite) {
      exec(d.db, "BEGIN");
      for (const auto& c : db.characters) putCharacter(d.db, c);
      exec(d.db, "COMMIT");
    }
  }
  // Every library clip: its stored frames when the clip is unchanged, else described anew.
  std::vector<std::pair<MotionFrame, std::uint64_t>> fresh;
  for (const auto& rec : library.clips()) {
    auto it = byClip.find(rec.name);
    if (it != byClip.end() && !it->second.empty() && it->second.front().hash == rec.contentHash) {
      for (auto& r : it->second) db.frames.push_back(r.frame);
      rep.loaded += int(it->second.size());
      continue;
    }
    auto described = describeClipByName(rec.name);
    if (described.empty()) continue;
    auto clip = library.loadClip(rec.name);
    if (!clip) continue;
    for (auto& f : described) {
      measureClip(*clip, f);
      fresh.push_back({f, rec.contentHash});
      db.frames.push_back(f);
      ++rep.described;
    }
  }
  if (canWrite && !fresh.empty()) {
    exec(d.db, "BEGIN");
    for (const auto& [f, h] : fresh) rep.stored = putFrame(d.db, f, h) && rep.stored;
    exec(d.db, "COMMIT");
  }
  // A person's frames replace described ones of the same id.
  for (auto& u : userFrames) {
    int i = db.indexOf(u.id);
    if (i >= 0)
      db.frames[size_t(i)] = u;
    else
      db.frames.push_back(u);
  }
  if (report) *report = rep;
  return db;
}

std::optional<Error> storeMotionFrame(const std::string& libraryPath, const MotionFrame& frame) {
  Db d;
  if (!openDb(libraryPath, d, true) || !exec(d.db, kSchema))
    return Error{libraryPath, 0, "", "cannot open for writing"};
  if (!putFrame(d.db, frame, 0)) return Error{libraryPath, 0, "nl_motion_frames", sqlite3_errmsg(d.db)};
  return std::nullopt;
}

std::optional<Error> storeCharacterType(const std::string& libraryPath, const CharacterType& type) {
  Db d;
  if (!openDb(libraryPath, d, true) || !exec(d.db, kSchema))
    return Error{libraryPath, 0, "", "cannot open for writing"};
  if (!putCharacter(d.db, type)) return Error{libraryPath, 0, "nl_characters", sqlite3_errmsg(d.db)};
  return std::nullopt;
}

}  // namespace ms::nl
