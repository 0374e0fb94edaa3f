#include "sketch/edit_history.h"

#include <utility>

namespace ms {

void EditHistory::record(const std::string& label, const SketchDocument& doc) {
  undoStack.push_back({label, doc});
  if (limit > 0 && int(undoStack.size()) > limit) undoStack.erase(undoStack.begin());
  redoStack.clear();
}

namespace {
// Undo and redo are one move: the top of `from` becomes the document, and
// the document it replaces goes on `to` under the same label.
bool swapTop(std::vector<EditHistory::Entry>& from, std::vector<EditHistory::Entry>& to, SketchDocument& doc) {
  if (from.empty()) return false;
  EditHistory::Entry e = std::move(from.back());
  from.pop_back();
  to.push_back({e.label, std::move(doc)});
  doc = std::move(e.before);
  return true;
}
}  // namespace

bool EditHistory::undo(SketchDocument& doc) { return swapTop(undoStack, redoStack, doc); }

bool EditHistory::redo(SketchDocument& doc) { return swapTop(redoStack, undoStack, doc); }

}  // namespace ms
