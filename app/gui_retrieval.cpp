// Wires the sketch retriever (retrieval/sketch_retrieval.h) into the
// Find-motion step. The retriever's per-frame store is built on the first
// search from the clips the window loaded, and rebuilt when they change.
#include "app/gui_retrieval.h"

#include <memory>

#include "retrieval/sketch_retrieval.h"

namespace ms::app {

void wireRetrieval(ui::AppState& s) {
  struct Cache {
    std::unique_ptr<SketchRetriever> retriever;
    const Clip* builtFrom = nullptr;
    size_t clipCount = 0;
  };
  auto cache = std::make_shared<Cache>();
  s.retrieve = [&s, cache](const SketchDocument& doc,
                           ui::JobProgress& progress) -> Expected<std::vector<ui::ResultRow>> {
    if (s.clips.empty())
      return Error{"", 0, "", "the library is empty: import a folder of BVH files (motionsketch library import DIR)"};
    if (!cache->retriever || cache->builtFrom != s.clips.data() || cache->clipCount != s.clips.size()) {
      RetrieverBuildOptions build;  // the first search: the per-frame store's clips, as progress
      build.progressDone = &progress.done;
      build.progressTotal = &progress.total;
      cache->retriever = std::make_unique<SketchRetriever>(SketchRetriever::build(s.clips, build));
      cache->builtFrom = s.clips.data();
      cache->clipCount = s.clips.size();
    }
    RetrievalOptions opt;
    opt.top = 10;
    progress.set(0, 0);  // then the posture pass over every frame
    opt.progressDone = &progress.done;
    opt.progressTotal = &progress.total;
    auto ranked = cache->retriever->retrieve(doc, opt);
    if (!ranked) return ranked.error();
    std::vector<ui::ResultRow> out;
    for (const RetrievalResult& r : *ranked) {
      ui::ResultRow u;
      for (size_t i = 0; i < s.clips.size(); ++i)
        if (s.clips[i].name == r.clip) u.clipIndex = int(i);
      if (u.clipIndex < 0) continue;
      u.startFrame = r.startFrame;
      u.endFrame = r.endFrame;
      u.score = r.score;
      u.camera = r.camera;
      u.mirrored = r.mirrored;
      u.closingLaidOut = r.laidOutBy.has_value();
      out.push_back(u);
    }
    return out;
  };
}

}  // namespace ms::app
