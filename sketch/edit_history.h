// Undo/redo of every edit of a sketch document (strokes, labels, layer
// changes). Each edit records a snapshot of the document before it, named
// for the menu ("Undo Draw stroke"). Snapshots are whole documents: simple
// and always right; a 10,000-point sketch is about 0.5 MB per snapshot, and
// the history keeps at most `limit` of them.
#pragma once

#include <string>
#include <vector>

#include "sketch/document.h"

namespace ms {

struct EditHistory {
  struct Entry {
    std::string label;     // what the edit did, e.g. "Draw stroke"
    SketchDocument before;  // the document before the edit (undo) or after it (redo)
  };
  std::vector<Entry> undoStack, redoStack;
  int limit = 200;

  // Call before applying an edit to `doc`; clears the redo stack.
  void record(const std::string& label, const SketchDocument& doc);
  bool canUndo() const { return !undoStack.empty(); }
  bool canRedo() const { return !redoStack.empty(); }
  // Label of the edit undo / redo would revert / reapply ("" if none).
  std::string undoLabel() const { return undoStack.empty() ? "" : undoStack.back().label; }
  std::string redoLabel() const { return redoStack.empty() ? "" : redoStack.back().label; }
  // Replace doc with the previous / next state; false if there is none.
  bool undo(SketchDocument& doc);
  bool redo(SketchDocument& doc);
  void clear() { undoStack.clear(); redoStack.clear(); }
};

}  // namespace ms
