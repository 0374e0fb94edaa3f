#include "sketch/edit_history.h"

#include <utility>

namespace ms {

void EditHistory::record(const std::string& label, const SketchDocument& doc) {
  undoStack.push_back({label, doc});
  if (limit > 0 && int(undoStack.size()) > limit) undoStack.erase(undoStack.begin());
  redoStack.clear();
}

bool EditHistory::undo(SketchDocument& doc) {
  if (undoStack.empty()) return false;
  Entry e = std::move(undoStack.back());
  undoStack.pop_back();
  redoStack.push_back({e.label, std::move(doc)});
  doc = std::move(e.before);
  return true;
}

bool EditHistory::redo(SketchDocument& doc) {
  if (redoStack.empty()) return false;
  Entry e = std::move(redoStack.back());
  redoStack.pop_back();
  undoStack.push_back({e.label, std::move(doc)});
  doc = std::move(e.before);
  return true;
}

}  // namespace ms
