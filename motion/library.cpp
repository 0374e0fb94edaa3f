// Sections: SQLite helpers; open/schema; import (parallel parse + FK, one
// writer transaction); queries; secondary data; default path.
#include "motion/library.h"

#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cmath>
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
#include "motion/text_limits.h"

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

std::vector<std::string> parseLabels(const std::string& json) {
  std::vector<std::string> out;
  if (checkJsonDepth(json, "")) return out;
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
  auto text = readWholeFile(side.string(), 1 << 20);
  if (!text || checkJsonDepth(*text, side.string())) return out;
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

}  // namespace

struct ParsedFile {
  std::string file;        // as found
  std::string sourcePath;  // absolute, stored
  std::uint64_t hash = 0;
  bool unchanged = false;
  bool nameClash = false;
  std::optional<BvhData> data;
  std::string error;
  std::vector<float> positions;  // FK, frames x joints x 3
  std::vector<std::string> labels;
};

// --- open ------------------------------------------------------------------

Expected<std::unique_ptr<Library>> Library::open(const std::string& path, LibraryMode mode) {
  if (mode == LibraryMode::create && path != ":memory:" && !path.empty()) {
    std::error_code ec;
    fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
  }
  auto opened = openLibraryDatabase(path, mode);
  if (!opened) return opened.error();
  return std::unique_ptr<Library>(new Library(opened->db, path, opened->version, opened->readOnly));
}

Library::~Library() { sqlite3_close(db_); }

// --- import ----------------------------------------------------------------

namespace {
std::string absolutePath(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal().string() : a.string();
}

struct KnownClip {
  std::uint64_t hash = 0;
  std::string sourcePath;
  bool hasHierarchy = false;
};

std::vector<std::string> collectBvhFiles(const std::vector<std::string>& paths, ImportReport& report) {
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
  return files;
}

// Reads, hashes and parses one file (worker thread).
ParsedFile parseFile(const std::string& file, const std::map<std::string, KnownClip>& known, bool replace) {
  ParsedFile r;
  r.file = file;
  r.sourcePath = absolutePath(file);
  auto text = readBvhText(file);
  if (!text) {
    r.error = text.error().str();
    return r;
  }
  Fnv1a h;
  h.add(text->data(), text->size());
  r.hash = h.value();
  auto k = known.find(fileStem(file));
  if (k != known.end() && k->second.hash == r.hash && k->second.hasHierarchy) {
    r.unchanged = true;
    return r;
  }
  if (k != known.end() && k->second.hash != r.hash && k->second.sourcePath != r.sourcePath && !replace) {
    r.nameClash = true;
    r.error = file + ": clip name '" + fileStem(file) + "' is already in the library, from " +
              k->second.sourcePath + ", with other content: not replaced (rename the file, or import with --replace)";
    return r;
  }
  auto d = parseBvh(*text, file);
  if (!d) {
    r.error = d.error().str();
    return r;
  }
  Clip c = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
  r.positions = clipPositions(c);
  r.labels = sidecarLabels(file);
  r.data = std::move(*d);
  return r;
}
}  // namespace

std::optional<std::string> Library::storeClip(const ParsedFile& r, bool replace, Stored& outcome) {
  auto fail = [&](const char* what) {
    std::string msg = std::string(what) + ": " + sqlite3_errmsg(db_);
    exec(db_, "ROLLBACK");
    return std::optional<std::string>(r.file + ": " + msg);
  };
  outcome = Stored::written;
  if (sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK)
    return r.file + ": cannot start writing (" + sqlite3_errmsg(db_) + ")";
  bool replacing = false;
  {
    Stmt cur(db_, "SELECT content_hash, source_path, hierarchy IS NOT NULL FROM clips WHERE name=?");
    cur.bind(1, fileStem(r.file));
    if (cur.step()) {
      const std::string stored = cur.text(1);
      const bool samePath = (fs::path(stored).is_absolute() ? stored : absolutePath(stored)) == r.sourcePath;
      if (std::uint64_t(cur.i64(0)) == r.hash && cur.i64(2) != 0) {
        exec(db_, "ROLLBACK");
        outcome = Stored::unchanged;
        return std::nullopt;
      }
      if (std::uint64_t(cur.i64(0)) != r.hash && !samePath) {
        if (!replace) {
          exec(db_, "ROLLBACK");
          outcome = Stored::clash;
          return r.file + ": clip name '" + fileStem(r.file) + "' is already in the library, from " + stored +
                 ", with other content: not replaced (rename the file, or import with --replace)";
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
      add.bind(1, std::int64_t(sh)).bind(2, std::int64_t(sk.jointCount())).bind(3, writeBvh(sk, r.data->frameTime, 0, {}));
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

ImportReport Library::import(const std::vector<std::string>& paths, const ImportOptions& options) {
  ImportReport report;
  if (readOnly_) {
    report.failed.push_back({path_, "the library file is read-only: nothing imported"});
    return report;
  }
  std::vector<std::string> files = collectBvhFiles(paths, report);

  std::map<std::string, KnownClip> known;
  {
    Stmt s(db_, "SELECT name, content_hash, source_path, hierarchy IS NOT NULL FROM clips");
    // Libraries of schema 1 stored paths as given (maybe relative): taken from the current folder.
    while (s.step())
      known[s.text(0)] = {std::uint64_t(s.i64(1)),
                          fs::path(s.text(2)).is_absolute() ? s.text(2) : absolutePath(s.text(2)), s.i64(3) != 0};
  }
  // Two files with one stem would collide on the clip name: first wins.
  std::map<std::string, std::string> stemOwner;
  std::vector<char> duplicate(files.size(), 0);
  for (size_t i = 0; i < files.size(); ++i) {
    auto [it, fresh] = stemOwner.emplace(fileStem(files[i]), files[i]);
    if (!fresh) duplicate[i] = 1;
  }

  const int n = int(files.size());
  std::vector<ParsedFile> results(n);
  std::vector<char> ready(n, 0);
  std::mutex m;
  std::condition_variable cv;
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i; (i = next.fetch_add(1)) < n;) {
      ParsedFile r;
      if (duplicate[i]) {
        r.file = files[i];
        r.nameClash = true;
        r.error = files[i] + ": clip name '" + fileStem(files[i]) + "' is already taken by " +
                  stemOwner.at(fileStem(files[i])) + " in this import";
      } else {
        r = parseFile(files[i], known, options.replace);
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

  for (int i = 0; i < n; ++i) {
    ParsedFile r;
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return ready[i] != 0; });
      r = std::move(results[i]);
    }
    if (!r.error.empty()) {
      report.failed.push_back({r.file, r.error, r.nameClash});
    } else if (r.unchanged) {
      ++report.skipped;
    } else {
      Stored outcome;
      if (auto e = storeClip(r, options.replace, outcome)) {
        report.failed.push_back({r.file, *e, outcome == Stored::clash});
        if ((sqlite3_errcode(db_) & 0xff) == SQLITE_BUSY) {
          // Another writer held the lock past the wait: stop instead of waiting once per file.
          report.failed.push_back({path_, std::string(kLibraryBusyMessage) + ": import stopped after " +
                                              std::to_string(i) + " of " + std::to_string(n) +
                                              " files; run it again to do the rest"});
          report.busy = true;
          next.store(n);
          break;
        }
      } else if (outcome == Stored::unchanged) {
        ++report.skipped;  // stored meanwhile by another import
      } else {
        ++report.imported;
        report.replaced += outcome == Stored::replaced;
        report.frames += r.data->frameCount;
      }
    }
    if (options.progress) options.progress(i + 1, n, r.file);
  }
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
  return d && d->frameCount == 0 ? std::shared_ptr<const Skeleton>(d->skeleton) : nullptr;
}

std::optional<Clip> decodeClip(const ClipRecord& r, std::shared_ptr<const Skeleton> sk, const std::string& blob) {
  if (!sk || !(r.frameTime > 0) || !std::isfinite(r.frameTime) || r.frameCount < 0 || r.frameCount > kMaxBvhFrames)
    return std::nullopt;
  const size_t C = size_t(sk->channelCount());
  if (blob.size() != size_t(r.frameCount) * C * sizeof(double)) return std::nullopt;
  std::vector<double> ch(blob.size() / sizeof(double));
  if (!blob.empty()) std::memcpy(ch.data(), blob.data(), blob.size());
  for (double v : ch)
    if (!std::isfinite(v)) return std::nullopt;
  Clip c = clipFromChannels(sk, r.frameTime, r.frameCount, ch);
  c.name = r.name;
  c.labels = r.labels;
  return c;
}
}  // namespace

Expected<Clip> decodeStoredClip(const std::string& hierarchy, double frameTime, long long frames,
                                const std::string& blob, const std::string& where) {
  auto sk = parseBvh(hierarchy, where + " hierarchy");
  if (!sk) return sk.error();
  if (sk->frameCount != 0) return Error{where, 0, "hierarchy", "a stored hierarchy holds no frames"};
  if (frames < 0 || frames > kMaxBvhFrames) return Error{where, 0, "frames", "frame count out of range"};
  ClipRecord r;
  r.name = where;
  r.frameTime = frameTime;
  r.frameCount = int(frames);
  auto c = decodeClip(r, std::shared_ptr<const Skeleton>(sk->skeleton), blob);
  if (!c) return Error{where, 0, "channels", "stored motion is damaged (size, frame time or values)"};
  return *c;
}

Expected<Clip> Library::loadClip(const std::string& name) const {
  // The clip's own hierarchy where it was stored (schema 2), else its skeleton's.
  const std::string own = version_ >= 2 ? "COALESCE(c.hierarchy, k.hierarchy)" : "k.hierarchy";
  Stmt s(db_,
         ("SELECT c.id, c.name, c.source_path, c.content_hash, c.skeleton_id, c.frame_time, c.frames, c.labels,"
          " c.channels, " + own + " FROM clips c JOIN skeletons k ON k.id = c.skeleton_id WHERE c.name=?").c_str());
  s.bind(1, name);
  if (!s.step()) return Error{path_, 0, "", "no clip named '" + name + "' in the library"};
  ClipRecord r = readRecord(s);
  auto c = decodeClip(r, skeletonFromHierarchy(s.text(9)), s.blob(8));
  if (!c) return Error{path_, 0, "clips." + name, "stored motion is damaged"};
  return *c;
}

Expected<std::shared_ptr<const Skeleton>> Library::clipSkeleton(const std::string& name) const {
  const std::string own = version_ >= 2 ? "COALESCE(c.hierarchy, k.hierarchy)" : "k.hierarchy";
  Stmt s(db_, ("SELECT " + own + " FROM clips c JOIN skeletons k ON k.id = c.skeleton_id WHERE c.name=?").c_str());
  s.bind(1, name);
  if (!s.step()) return Error{path_, 0, "", "no clip named '" + name + "' in the library"};
  auto sk = skeletonFromHierarchy(s.text(0));
  if (!sk) return Error{path_, 0, "clips." + name + ".hierarchy", "stored hierarchy is damaged"};
  return sk;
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
  if (readOnly_) return;  // secondary data is recomputed by whoever needs it
  Stmt s(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
  s.bind(1, clipId).bind(2, kind).bind(3, std::int64_t(version)).bindBlob(4, bytes.data(), bytes.size());
  s.run();
}

void Library::putDataMany(const std::vector<ClipDataRow>& rows) {
  if (rows.empty() || readOnly_) return;
  if (sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) return;
  {
    Stmt s(db_, "INSERT OR REPLACE INTO clip_data(clip_id, kind, version, data) VALUES(?,?,?,?)");
    for (const auto& r : rows) {
      s.reset();
      s.bind(1, r.clipId).bind(2, r.kind).bind(3, std::int64_t(r.version)).bindBlob(4, r.bytes.data(), r.bytes.size());
      s.run();
    }
  }
  if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) exec(db_, "ROLLBACK");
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
