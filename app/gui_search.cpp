// Wires histogram search (retrieval/histogram_search.h) into the Search tab.
// One index per (division, method), built on first use from the open
// library (reading the histograms stored at import, computing any missing).
#include "app/gui_search.h"

#include <map>
#include <memory>

#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "retrieval/histogram_search.h"

namespace ms::app {

void wireHistogramSearch(ui::AppState& s) {
  struct Cache {
    std::map<std::pair<int, bool>, std::unique_ptr<HistogramIndex>> indexes;
    const Library* builtFor = nullptr;
  };
  auto cache = std::make_shared<Cache>();
  auto indexFor = [&s, cache](int division, bool paper) -> Expected<const HistogramIndex*> {
    if (!s.library) return Error{"", 0, "", "no library is open"};
    if (cache->builtFor != s.library.get()) {
      cache->indexes.clear();
      cache->builtFor = s.library.get();
    }
    auto key = std::make_pair(division, paper);
    auto it = cache->indexes.find(key);
    if (it == cache->indexes.end()) {
      HistogramSearchOptions o;
      o.division = division;
      o.method = paper ? HistogramMethod::paper : HistogramMethod::improved;
      auto built = HistogramIndex::build(*s.library, o);
      if (!built) return built.error();
      it = cache->indexes.emplace(key, std::make_unique<HistogramIndex>(std::move(*built))).first;
    }
    return it->second.get();
  };
  auto clipIndexOf = [&s](const std::string& name) {
    for (size_t i = 0; i < s.clips.size(); ++i)
      if (s.clips[i].name == name) return int(i);
    return -1;
  };
  s.histogramSearch = [&s, indexFor, clipIndexOf](const ui::HistogramQuery& q) -> Expected<ui::HistogramSearchAnswer> {
    auto index = indexFor(q.division, q.paperMethod);
    if (!index) return index.error();
    Clip query;
    Expected<std::vector<HistogramHit>> hits = Error{};
    if (!q.takePath.empty()) {
      // A take outside the library (errors name the file and line).
      auto take = loadBvhClip(q.takePath);
      if (!take) return take.error();
      query = std::move(*take);
      hits = (*index)->queryByClip(query, 50);
    } else {
      if (q.clipIndex < 0 || q.clipIndex >= int(s.clips.size())) return Error{"", 0, "query", "no query clip"};
      const Clip& clip = s.clips[q.clipIndex];
      query = q.resultStart ? subClip(clip, *q.resultStart, q.resultEnd.value_or(clip.frameCount - 1)) : clip;
      // A whole library clip is searched by name, so it is left out of its own results.
      hits = q.resultStart ? (*index)->queryByClip(query, 50) : (*index)->queryByName(clip.name, 50);
    }
    if (!hits) return hits.error();
    ui::HistogramSearchAnswer a;
    for (const auto& h : *hits) {
      int ci = clipIndexOf(h.clip);
      if (ci >= 0) a.hits.push_back({ci, h.dissimilarity});
    }
    HistogramSearchOptions o = (*index)->options();
    if (auto d = computeClipHistograms(query, o)) a.queryHistograms = d->occurrence;
    return a;
  };
  s.keyPoseSearch = [&s, indexFor, clipIndexOf](const std::vector<ui::KeyPoseRef>& refs,
                                                 int division) -> Expected<std::vector<ui::KeyPoseHit>> {
    auto index = indexFor(division, false);
    if (!index) return index.error();
    std::vector<KeyPoseSymbols> poses;
    for (const auto& r : refs) {
      if (r.clipIndex < 0 || r.clipIndex >= int(s.clips.size())) return Error{"", 0, "key pose", "no such clip"};
      auto sym = keyPoseSymbols(s.clips[r.clipIndex], division, {r.frame});
      if (!sym) return sym.error();
      poses.insert(poses.end(), sym->begin(), sym->end());
    }
    std::vector<ui::KeyPoseHit> out;
    for (const auto& m : (*index)->matchKeyPoses(poses)) {
      int ci = clipIndexOf(m.clip);
      if (ci >= 0) out.push_back({ci, m.frames});
    }
    return out;
  };
  s.clipHistograms = [&s, indexFor](int clipIndex, int division) -> std::vector<float> {
    auto index = indexFor(division, false);
    if (!index || clipIndex < 0 || clipIndex >= int(s.clips.size())) return {};
    auto d = (*index)->histograms(s.clips[clipIndex].name);
    return d ? d->occurrence : std::vector<float>{};
  };
}

}  // namespace ms::app
