// How to wire retrieval when retrieval/sketch_retrieval.h lands: inside the
// #if below, build a SketchRetriever over s.clips once (after openLibrary),
// and set
//   s.retrieve = [&s, retriever](const SketchDocument& doc) -> Expected<std::vector<ui::RetrievalResult>> {
//     auto ranked = retriever->retrieve(doc, {});           // clip, start, end, score, camera
//     convert each to ui::RetrievalResult{clipIndex, startFrame, endFrame, score, camera};
//   };
// Nothing else changes: the Find-motion step, the result list, the 3D view and
// "Sketch camera" already read AppState::results / sketchCamera.
#include "app/gui_retrieval.h"

namespace ms::app {

void wireRetrieval(ui::AppState& s) {
  (void)s;  // retrieval/sketch_retrieval.h is not in this build yet
}

}  // namespace ms::app
