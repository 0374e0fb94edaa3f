// Wires histogram search (retrieval/histogram_search.h) into the Search tab.
// One index per (division, method), built on first use from the open
// library (reading the histograms stored at import, computing any missing).
//
// Searches run on a worker thread (ui/commands.h startSearchJob): what a
// search reads from the AppState (the query clip, the library's location,
// the clip count) is copied when it is prepared on the UI thread; the worker
// reads the library through its own connection, so the UI thread's
// connection (the Glove tab saving a take, the Script tab) is never shared
// across threads. The indexes and that connection are guarded by one mutex;
// the UI thread only try-locks it (clipHistograms), it never waits.
//
// A search no longer wanted (ui::JobProgress::cancel: a newer query, Cancel)
// stops at its next check: each clip of an index build, and before the
// query. An index build goes on, though, while a newer prepared search needs
// that same index (a claim, below): its work is not thrown away.
#include "app/gui_search.h"

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/library.h"
#include "retrieval/histogram_search.h"

namespace ms::app {

namespace {
using IndexKey = std::pair<int, bool>;  // division, paper method
using Claim = std::shared_ptr<const int>;

struct SearchCache {
  std::mutex mutex;
  std::string location;              // of the library the indexes were built from
  size_t clipCount = 0;              // its clip count then (a saved take adds one: rebuilt)
  std::unique_ptr<Library> library;  // the worker's own connection
  std::map<IndexKey, std::unique_ptr<HistogramIndex>> indexes;

  // The index each prepared, not yet finished search needs: a claim lives
  // as long as its task (a dropped query's claim expires with it).
  std::mutex claimsMutex;
  std::vector<std::pair<IndexKey, std::weak_ptr<const int>>> claims;
  Claim claim(IndexKey key) {
    std::lock_guard<std::mutex> lock(claimsMutex);
    std::erase_if(claims, [](const auto& c) { return c.second.expired(); });
    auto c = std::make_shared<const int>(0);
    claims.emplace_back(key, c);
    return c;
  }
  bool claimedByAnother(IndexKey key, const Claim& mine) {
    std::lock_guard<std::mutex> lock(claimsMutex);
    for (const auto& [k, w] : claims)
      if (k == key)
        if (auto c = w.lock(); c && c != mine) return true;
    return false;
  }
};

struct Cancelled {};  // thrown out of an index build's progress callback
Error cancelledError() { return Error{"", 0, "", "search cancelled"}; }

// Holds cache.mutex. Reports the build's clips done on `progress`; a build
// stops (nullopt) on progress.cancel unless another search claims its index.
std::optional<Expected<const HistogramIndex*>> indexFor(SearchCache& cache, const std::string& location,
                                                        size_t clipCount, int division, bool paper,
                                                        ui::JobProgress& progress, const Claim& claim) {
  if (cache.location != location || cache.clipCount != clipCount || !cache.library) {
    cache.indexes.clear();
    cache.library.reset();
    auto lib = Library::open(location, LibraryMode::readWrite);
    if (!lib) return lib.error();
    cache.library = std::move(*lib);
    cache.location = location;
    cache.clipCount = clipCount;
  }
  const IndexKey key{division, paper};
  auto it = cache.indexes.find(key);
  if (it == cache.indexes.end()) {
    HistogramSearchOptions o;
    o.division = division;
    o.method = paper ? HistogramMethod::paper : HistogramMethod::improved;
    o.progress = [&](int done, int total) {
      progress.set(done, total);
      if (progress.cancelled() && !cache.claimedByAnother(key, claim)) throw Cancelled{};
    };
    std::optional<Expected<HistogramIndex>> built;
    try {
      built = HistogramIndex::build(*cache.library, o);  // (nothing is stored before its last clip)
    } catch (const Cancelled&) {
      return std::nullopt;
    }
    if (!*built) return Expected<const HistogramIndex*>(built->error());
    if (const auto& f = cache.library->dataWriteFailure())  // the search goes on; the next one computes them again
      std::fprintf(stderr, "motionsketch: warning: %s\n", f->str().c_str());
    it = cache.indexes.emplace(key, std::make_unique<HistogramIndex>(std::move(**built))).first;
  }
  return Expected<const HistogramIndex*>(it->second.get());
}

std::vector<float> occurrenceOf(const HistogramIndex& index, const std::string& clip) {
  auto d = index.histograms(clip);
  return d ? d->occurrence : std::vector<float>{};
}
}  // namespace

void wireHistogramSearch(ui::AppState& s) {
  auto cache = std::make_shared<SearchCache>();
  s.histogramSearch = [&s, cache](const ui::HistogramQuery& q) -> Expected<ui::HistogramSearchTask> {
    if (!s.library) return Error{"", 0, "", "no library is open"};
    std::shared_ptr<const Clip> part;  // the sketch result's frames of a library clip
    std::string name;                  // or the library clip searched by name
    if (q.takePath.empty()) {
      if (q.clipIndex < 0 || q.clipIndex >= int(s.clips.size())) return Error{"", 0, "query", "no query clip"};
      const Clip& clip = s.clips[q.clipIndex];
      if (q.resultStart)
        part = std::make_shared<Clip>(subClip(clip, *q.resultStart, q.resultEnd.value_or(clip.frameCount - 1)));
      else
        name = clip.name;
    }
    return ui::HistogramSearchTask([cache, q, part, name, location = s.libraryPath, clipCount = s.clips.size(),
                                    claim = cache->claim({q.division, q.paperMethod})](
                                       ui::JobProgress& progress) -> Expected<ui::HistogramSearchAnswer> {
      std::lock_guard<std::mutex> lock(cache->mutex);
      auto found = indexFor(*cache, location, clipCount, q.division, q.paperMethod, progress, claim);
      if (!found || progress.cancelled()) return cancelledError();
      auto& index = *found;
      if (!index) return index.error();
      Expected<std::vector<HistogramHit>> hits = Error{};
      std::vector<float> queryHistograms;
      if (!q.takePath.empty() || part) {
        Clip take;
        if (!part) {  // a take outside the library (errors name the file and line)
          auto loaded = loadBvhClip(q.takePath);
          if (!loaded) return loaded.error();
          take = std::move(*loaded);
        }
        const Clip& query = part ? *part : take;
        hits = (*index)->queryByClip(query, 50);
        if (auto d = computeClipHistograms(query, (*index)->options())) queryHistograms = d->occurrence;
      } else {
        // A whole library clip is searched by name, so it is left out of its own results.
        hits = (*index)->queryByName(name, 50);
        queryHistograms = occurrenceOf(**index, name);
      }
      if (!hits) return hits.error();
      ui::HistogramSearchAnswer a;
      for (const auto& h : *hits) a.hits.push_back({-1, h.dissimilarity, h.clip, (*index)->data(h.index).occurrence});
      a.queryHistograms = std::move(queryHistograms);
      return a;
    });
  };
  s.keyPoseSearch = [&s, cache](const std::vector<ui::KeyPoseRef>& refs,
                                int division) -> Expected<ui::KeyPoseSearchTask> {
    if (!s.library) return Error{"", 0, "", "no library is open"};
    std::vector<std::pair<std::shared_ptr<const Clip>, int>> poses;  // clip and frame per key pose
    for (const auto& r : refs) {
      if (r.clipIndex < 0 || r.clipIndex >= int(s.clips.size())) return Error{"", 0, "key pose", "no such clip"};
      poses.emplace_back(std::make_shared<Clip>(s.clips[r.clipIndex]), r.frame);
    }
    return ui::KeyPoseSearchTask([cache, poses, division, location = s.libraryPath, clipCount = s.clips.size(),
                                  claim = cache->claim({division, false})](
                                     ui::JobProgress& progress) -> Expected<std::vector<ui::KeyPoseHit>> {
      std::vector<KeyPoseSymbols> symbols;
      for (const auto& [clip, frame] : poses) {
        if (progress.cancelled()) return cancelledError();
        auto sym = keyPoseSymbols(*clip, division, {frame});
        if (!sym) return sym.error();
        symbols.insert(symbols.end(), sym->begin(), sym->end());
      }
      std::lock_guard<std::mutex> lock(cache->mutex);
      auto found = indexFor(*cache, location, clipCount, division, false, progress, claim);
      if (!found || progress.cancelled()) return cancelledError();
      auto& index = *found;
      if (!index) return index.error();
      std::vector<ui::KeyPoseHit> out;
      for (const auto& m : (*index)->matchKeyPoses(symbols)) out.push_back({-1, m.frames, m.clip});
      return out;
    });
  };
  s.clipHistograms = [&s, cache](int clipIndex, int division) -> std::vector<float> {
    std::unique_lock<std::mutex> lock(cache->mutex, std::try_to_lock);
    if (!lock.owns_lock() || clipIndex < 0 || clipIndex >= int(s.clips.size())) return {};
    for (bool paper : {false, true}) {
      auto it = cache->indexes.find({division, paper});
      if (it != cache->indexes.end()) return occurrenceOf(*it->second, s.clips[clipIndex].name);
    }
    return {};
  };
}

}  // namespace ms::app
