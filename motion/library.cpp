// Sections: shared helpers; open (which store); import (parallel parse + FK,
// one writer transaction per file through the store); decoding; locations.
#include "motion/library.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "motion/hash.h"
#include "motion/library_pg.h"
#include "motion/library_sqlite.h"
#include "motion/library_store.h"
#include "motion/text_limits.h"

namespace fs = std::filesystem;

namespace ms {

// --- shared helpers --------------------------------------------------------

std::string absoluteLibraryPath(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal().string() : a.string();
}

std::vector<std::string> parseLabelsJson(const std::string& json) {
  std::vector<std::string> out;
  if (checkJsonDepth(json, "")) return out;
  auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_array())
    for (auto& v : j)
      if (v.is_string()) out.push_back(v.get<std::string>());
  return out;
}

std::string clipNameClashMessage(const std::string& file, const std::string& storedFrom) {
  return file + ": clip name '" + fileStem(file) + "' is already in the library, from " + storedFrom +
         ", with other content: not replaced (rename the file, or import with --replace)";
}

namespace {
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

// --- open ------------------------------------------------------------------

Expected<std::unique_ptr<Library>> Library::open(const std::string& location, LibraryMode mode) {
  if (isServerLocation(location)) return openPgLibrary(location, mode);
  return openSqliteLibrary(location, mode);
}

// --- import ----------------------------------------------------------------

namespace {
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
  r.sourcePath = absoluteLibraryPath(file);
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
    r.error = clipNameClashMessage(file, k->second.sourcePath);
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

ImportReport Library::import(const std::vector<std::string>& paths, const ImportOptions& options) {
  ImportReport report;
  if (readOnly_) {
    report.failed.push_back({path_, readOnlyReason()});
    return report;
  }
  std::vector<std::string> files = collectBvhFiles(paths, report);
  const std::map<std::string, KnownClip> known = knownClips();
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
      Stored outcome = Stored::written;
      if (auto e = storeClip(r, options.replace, outcome)) {
        report.failed.push_back({r.file, *e, outcome == Stored::clash});
        if (outcome == Stored::busy || outcome == Stored::unreachable) {
          // Another writer held the lock past the wait, or the server is gone: stop instead of failing every file.
          const std::string why = outcome == Stored::busy ? kLibraryBusyMessage : kLibraryUnreachableMessage;
          report.failed.push_back({path_, why + ": import stopped after " + std::to_string(i) + " of " +
                                              std::to_string(n) + " files; run it again to do the rest"});
          (outcome == Stored::busy ? report.busy : report.unreachable) = true;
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

// --- decoding --------------------------------------------------------------

std::shared_ptr<const Skeleton> skeletonFromHierarchy(const std::string& text) {
  auto d = parseBvh(text, "library skeleton");
  return d && d->frameCount == 0 ? std::shared_ptr<const Skeleton>(d->skeleton) : nullptr;
}

std::optional<Clip> decodeClipBlob(const ClipRecord& r, std::shared_ptr<const Skeleton> sk, const std::string& blob) {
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
  auto c = decodeClipBlob(r, std::shared_ptr<const Skeleton>(sk->skeleton), blob);
  if (!c) return Error{where, 0, "channels", "stored motion is damaged (size, frame time or values)"};
  return *c;
}

// --- locations -------------------------------------------------------------

bool isServerLocation(const std::string& location) {
  return location.rfind("postgresql://", 0) == 0 || location.rfind("postgres://", 0) == 0;
}

std::string printableLocation(const std::string& location) {
  if (!isServerLocation(location)) return location;
  const size_t scheme = location.find("://") + 3;
  std::string out = location.substr(0, scheme);
  // Userinfo ends at the last '@' before the path, query or fragment.
  size_t authorityEnd = location.find_first_of("/?#", scheme);
  if (authorityEnd == std::string::npos) authorityEnd = location.size();
  std::string authority = location.substr(scheme, authorityEnd - scheme);
  if (size_t at = authority.rfind('@'); at != std::string::npos) {
    std::string user = authority.substr(0, at);
    if (size_t colon = user.find(':'); colon != std::string::npos) user.resize(colon);
    authority = user + "@" + authority.substr(at + 1);
  }
  out += authority;
  std::string rest = location.substr(authorityEnd);
  if (size_t q = rest.find('?'); q != std::string::npos) {
    std::string path = rest.substr(0, q), kept;
    std::string query = rest.substr(q + 1), fragment;
    if (size_t h = query.find('#'); h != std::string::npos) fragment = query.substr(h), query.resize(h);
    size_t pos = 0;
    while (pos <= query.size()) {
      size_t amp = query.find('&', pos);
      std::string kv = query.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
      std::string key = kv.substr(0, kv.find('='));
      std::transform(key.begin(), key.end(), key.begin(), ::tolower);
      if (!kv.empty() && key != "password") kept += (kept.empty() ? "" : "&") + kv;
      if (amp == std::string::npos) break;
      pos = amp + 1;
    }
    rest = path + (kept.empty() ? "" : "?" + kept) + fragment;
  }
  return out + rest;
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
