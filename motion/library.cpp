// Sections: SQLite helpers; open/schema; import (parallel parse + FK, one
// writer transaction); queries; secondary data; default path.
#include "motion/library.h"

#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "motion/bvh.h"
#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "motion/hash.h"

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
  Stmt& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Stmt& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Stmt& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& bindBlob(int i, const void* p, size_t n) {
    sqlite3_bind_blob64(s_, i, p, n, SQLITE_TRANSIENT);
    return *this;
  }
  bool step() { return sqlite3_step(s_) == SQLITE_ROW; }
  int run() { return sqlite3_step(s_); }
  void reset() {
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

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE IF NOT EXISTS skeletons(
  id INTEGER PRIMARY KEY, hash INTEGER UNIQUE NOT NULL, joints INTEGER NOT NULL, hierarchy TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS clips(
  id INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, source_path TEXT NOT NULL,
  content_hash INTEGER NOT NULL, skeleton_id INTEGER NOT NULL REFERENCES skeletons(id),
  frame_time REAL NOT NULL, frames INTEGER NOT NULL, labels TEXT NOT NULL, channels BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS clip_data(
  clip_id INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE, kind TEXT NOT NULL,
  version INTEGER NOT NULL, data BLOB NOT NULL, PRIMARY KEY(clip_id, kind));
INSERT OR IGNORE INTO meta VALUES('format', 'motionsketch.library');
INSERT OR IGNORE INTO meta VALUES('version', '1');
)sql";

std::vector<std::string> parseLabels(const std::string& json) {
  std::vector<std::string> out;
  auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_array())
    for (auto& v : j)
      if (v.is_string()) out.push_back(v.get<std::string>());
  return out;
}

// Labels from a sidecar "<stem>.json" of flat key/values ({"content": 6}),
// as "key=value" strings.
std::vector<std::string> sidecarLabels(const fs::path& bvh) {
  fs::path side = bvh;
  side.replace_extension(".json");
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_regular_file(side, ec)) return out;
  auto text = readWholeFile(side.string());
  if (!text) return out;
  auto j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object()) return out;
  for (auto& [k, v] : j.items()) {
    if (v.is_string())
      out.push_back(k + "=" + v.get<std::string>());
    else if (v.is_number() || v.is_boolean())
      out.push_back(k + "=" + v.dump());
  }
  return out;
}

struct Parsed {
  std::string file;
  std::uint64_t hash = 0;
  bool unchanged = false;
  std::optional<BvhData> data;
  std::string error;
  std::vector<float> positions;  // FK, frames x joints x 3
  std::vector<std::string> labels;
};

}  // namespace

// --- open ------------------------------------------------------------------

Expected<std::unique_ptr<Library>> Library::open(const std::string& path) {
  if (path != ":memory:") {
    std::error_code ec;
    fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close(db);
    return Error{path, 0, "", "cannot open library: " + msg};
  }
  sqlite3_busy_timeout(db, 5000);
  exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON; PRAGMA mmap_size=1073741824;");
  char* err = nullptr;
  if (sqlite3_exec(db, kSchema, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "schema error";
    sqlite3_free(err);
    sqlite3_close(db);
    return Error{path, 0, "", "not a motionsketch library (" + msg + ")"};
  }
  {
    Stmt s(db, "SELECT value FROM meta WHERE key='format'");
    if (!s || !s.step() || s.text(0) != "motionsketch.library") {
      sqlite3_close(db);
      return Error{path, 0, "", "not a motionsketch library"};
    }
  }
  return std::unique_ptr<Library>(new Library(db, path));
}

Library::~Library() { sqlite3_close(db_); }

// --- import ----------------------------------------------------------------

ImportReport Library::import(const std::vector<std::string>& paths, const ImportOptions& options) {
  ImportReport report;
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else if (fs::is_directory(p, ec)) {
      for (auto it = fs::recursive_directory_iterator(p, fs::directory_options::skip_permission_denied, ec);
           it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) break;
        if (!it->is_regular_file(ec)) continue;
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (ext == ".bvh") files.push_back(it->path().string());
      }
    } else {
      report.failed.push_back({p, "no such file or folder"});
    }
  }
  std::sort(files.begin(), files.end());

  // Known clips: name -> hash.
  std::map<std::string, std::uint64_t> known;
  {
    Stmt s(db_, "SELECT name, content_hash FROM clips");
    while (s.step()) known[s.text(0)] = std::uint64_t(s.i64(1));
  }
  // Two files with one stem would collide on the clip name: first wins.
  std::map<std::string, std::string> stemOwner;
  std::vector<char> duplicate(files.size(), 0);
  for (size_t i = 0; i < files.size(); ++i) {
    auto [it, fresh] = stemOwner.emplace(fileStem(files[i]), files[i]);
    if (!fresh) duplicate[i] = 1;
  }

  const int n = int(files.size());
  std::vector<Parsed> results(n);
  std::vector<char> ready(n, 0);
  std::mutex m;
  std::condition_variable cv;
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i; (i = next.fetch_add(1)) < n;) {
      Parsed r;
      r.file = files[i];
      if (duplicate[i]) {
        r.error = "clip name '" + fileStem(files[i]) + "' is already taken by " + stemOwner.at(fileStem(files[i]));
      } else if (auto text = readWholeFile(files[i]); !text) {
        r.error = text.error().str();
      } else {
        Fnv1a h;
        h.add(text->data(), text->size());
        r.hash = h.value();
        auto k = known.find(fileStem(files[i]));
        if (k != known.end() && k->second == r.hash) {
          r.unchanged = true;
        } else if (auto d = parseBvh(*text, files[i]); !d) {
          r.error = d.error().str();
        } else {
          Clip c = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
          r.positions = clipPositions(c);
          r.labels = sidecarLabels(files[i]);
          r.data = std::move(*d);
        }
      }
      std::lock_guard<std::mutex> lock(m);
      results[i] = std::move(r);
      ready[i] = 1;
      cv.notify_all();
    }
  };
  int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads && n > 0; ++t) pool.emplace_back(work);

  exec(db_, "BEGIN");
  Stmt findSkel(db_, "SELECT id FROM skeletons WHERE hash=?");
  Stmt addSkel(db_, "INSERT INTO skeletons(hash, joints, hierarchy) VALUES(?,?,?)");
  Stmt delClip(db_, "DELETE FROM clips WHERE name=?");
  Stmt addClip(db_,
               "INSERT INTO clips(name, source_path, content_hash, skeleton_id, frame_time, frames, labels, channels)"
               " VALUES(?,?,?,?,?,?,?,?)");
  Stmt addData(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
  std::map<std::uint64_t, std::int64_t> skelIds;
  for (int i = 0; i < n; ++i) {
    Parsed r;
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return ready[i] != 0; });
      r = std::move(results[i]);
    }
    if (!r.error.empty()) {
      report.failed.push_back({r.file, r.error});
    } else if (r.unchanged) {
      ++report.skipped;
    } else {
      const Skeleton& sk = *r.data->skeleton;
      std::uint64_t sh = sk.hash();
      std::int64_t sid;
      if (auto it = skelIds.find(sh); it != skelIds.end()) {
        sid = it->second;
      } else {
        findSkel.reset();
        findSkel.bind(1, std::int64_t(sh));
        if (findSkel.step()) {
          sid = findSkel.i64(0);
        } else {
          addSkel.reset();
          addSkel.bind(1, std::int64_t(sh))
              .bind(2, std::int64_t(sk.jointCount()))
              .bind(3, writeBvh(sk, r.data->frameTime, 0, {}));
          addSkel.run();
          sid = sqlite3_last_insert_rowid(db_);
        }
        skelIds[sh] = sid;
      }
      std::string name = fileStem(r.file);
      delClip.reset();
      delClip.bind(1, name);
      delClip.run();
      nlohmann::json labels = r.labels;
      addClip.reset();
      addClip.bind(1, name).bind(2, r.file).bind(3, std::int64_t(r.hash)).bind(4, sid);
      addClip.bind(5, r.data->frameTime).bind(6, std::int64_t(r.data->frameCount)).bind(7, labels.dump());
      addClip.bindBlob(8, r.data->channels.data(), r.data->channels.size() * sizeof(double));
      if (addClip.run() != SQLITE_DONE) {
        report.failed.push_back({r.file, std::string("cannot store: ") + sqlite3_errmsg(db_)});
      } else {
        std::int64_t cid = sqlite3_last_insert_rowid(db_);
        addData.reset();
        addData.bind(1, cid).bind(2, std::string("positions_f32")).bind(3, std::int64_t(1));
        addData.bindBlob(4, r.positions.data(), r.positions.size() * sizeof(float));
        addData.run();
        ++report.imported;
        report.frames += r.data->frameCount;
      }
    }
    if (options.progress) options.progress(i + 1, n, r.file);
  }
  exec(db_, "COMMIT");
  for (auto& t : pool) t.join();
  return report;
}

// --- queries ---------------------------------------------------------------

LibraryInfo Library::info() const {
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
  r.labels = parseLabels(s.text(7));
  return r;
}
constexpr const char* kRecordColumns = "id, name, source_path, content_hash, skeleton_id, frame_time, frames, labels";
}  // namespace

std::vector<ClipRecord> Library::clips() const {
  std::vector<ClipRecord> out;
  Stmt s(db_, (std::string("SELECT ") + kRecordColumns + " FROM clips ORDER BY name").c_str());
  while (s.step()) out.push_back(readRecord(s));
  return out;
}

std::optional<ClipRecord> Library::findClip(const std::string& name) const {
  Stmt s(db_, (std::string("SELECT ") + kRecordColumns + " FROM clips WHERE name=?").c_str());
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return readRecord(s);
}

namespace {
std::shared_ptr<const Skeleton> skeletonFromHierarchy(const std::string& text) {
  auto d = parseBvh(text, "library skeleton");
  return d ? std::shared_ptr<const Skeleton>(d->skeleton) : nullptr;
}

std::optional<Clip> decodeClip(const ClipRecord& r, std::shared_ptr<const Skeleton> sk, const std::string& blob) {
  if (!sk) return std::nullopt;
  size_t C = size_t(sk->channelCount());
  if (blob.size() != size_t(r.frameCount) * C * sizeof(double)) return std::nullopt;
  std::vector<double> ch(blob.size() / sizeof(double));
  std::memcpy(ch.data(), blob.data(), blob.size());
  Clip c = clipFromChannels(sk, r.frameTime, r.frameCount, ch);
  c.name = r.name;
  c.labels = r.labels;
  return c;
}
}  // namespace

Expected<Clip> Library::loadClip(const std::string& name) const {
  Stmt s(db_,
         "SELECT c.id, c.name, c.source_path, c.content_hash, c.skeleton_id, c.frame_time, c.frames, c.labels,"
         " c.channels, k.hierarchy FROM clips c JOIN skeletons k ON k.id = c.skeleton_id WHERE c.name=?");
  s.bind(1, name);
  if (!s.step()) return Error{path_, 0, "", "no clip named '" + name + "' in the library"};
  ClipRecord r = readRecord(s);
  auto c = decodeClip(r, skeletonFromHierarchy(s.text(9)), s.blob(8));
  if (!c) return Error{path_, 0, "clips." + name, "stored motion is damaged"};
  return *c;
}

std::map<std::int64_t, std::shared_ptr<const Skeleton>> Library::skeletons() const {
  std::map<std::int64_t, std::shared_ptr<const Skeleton>> skels;
  Stmt s(db_, "SELECT id, hierarchy FROM skeletons");
  while (s.step()) skels[s.i64(0)] = skeletonFromHierarchy(s.text(1));
  return skels;
}

std::vector<Clip> Library::loadAllClips() const {
  auto skels = skeletons();
  std::vector<Clip> out;
  Stmt s(db_, (std::string("SELECT ") + kRecordColumns + ", channels FROM clips ORDER BY name").c_str());
  while (s.step()) {
    ClipRecord r = readRecord(s);
    if (auto c = decodeClip(r, skels[r.skeletonId], s.blob(8))) out.push_back(std::move(*c));
  }
  return out;
}

// --- secondary data --------------------------------------------------------

void Library::putData(std::int64_t clipId, const std::string& kind, int version, const std::string& bytes) {
  Stmt s(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
  s.bind(1, clipId).bind(2, kind).bind(3, std::int64_t(version)).bindBlob(4, bytes.data(), bytes.size());
  s.run();
}

void Library::putDataMany(const std::vector<ClipDataRow>& rows) {
  if (rows.empty()) return;
  exec(db_, "BEGIN IMMEDIATE");
  {
    Stmt s(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
    for (const auto& r : rows) {
      s.reset();
      s.bind(1, r.clipId).bind(2, r.kind).bind(3, std::int64_t(r.version)).bindBlob(4, r.bytes.data(), r.bytes.size());
      s.run();
    }
  }
  exec(db_, "COMMIT");
}

std::optional<std::string> Library::getData(std::int64_t clipId, const std::string& kind, int version) const {
  Stmt s(db_, "SELECT data FROM clip_data WHERE clip_id=? AND kind=? AND version=?");
  s.bind(1, clipId).bind(2, kind).bind(3, std::int64_t(version));
  if (!s.step()) return std::nullopt;
  return s.blob(0);
}

// --- default path ----------------------------------------------------------

std::string defaultLibraryPath() {
  if (const char* e = std::getenv("MOTIONSKETCH_DB"); e && *e) return e;
  fs::path base;
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x)
    base = x;
  else if (const char* h = std::getenv("HOME"); h && *h)
    base = fs::path(h) / ".local" / "share";
  else
    base = fs::current_path();
  fs::path dir = base / "motionsketch";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return (dir / "library.sqlite").string();
}

}  // namespace ms
