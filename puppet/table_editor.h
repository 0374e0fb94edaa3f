// Editing a set of puppet mapping tables (eq. 3.1-3.3, puppet/mapping_table.h)
// with undo: coefficients, limits, new / duplicate / rename / delete, load and
// save as the table JSON format (atomic write). No GUI here; the Glove tab
// draws it. Every successful edit bumps revision() so a view knows to push the
// set into the engine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "puppet/mapping_table.h"

namespace ms::puppet {

class TableEditor {
 public:
  explicit TableEditor(MappingSet m = defaultMapping());

  const MappingSet& mapping() const { return m_; }
  int tableCount() const { return int(m_.tables.size()); }
  const MappingTable& table(int t) const { return m_.tables[size_t(t)]; }
  std::uint64_t revision() const { return revision_; }

  // One coefficient: row = joint * 3 + axis, col 0..9 a finger weight, 10 the initial value b.
  // Consecutive changes of the same cell (a drag) are one undo step. False when out of range
  // or not finite.
  bool setCoefficient(int table, int row, int col, double value);
  bool setLimits(int table, double minDeg, double maxDeg);  // minDeg <= maxDeg, finite
  // New tables go last; they return their index. A new table is all zeros (the standing pose).
  int newTable(const std::string& name);
  int duplicateTable(int table);
  // Names must be non-empty and unique; an Error says why not.
  std::optional<Error> renameTable(int table, const std::string& name);
  std::optional<Error> deleteTable(int table);          // refuses the last one
  bool replaceTable(int table, const MappingTable& t);  // keeps the old name
  void replaceAll(MappingSet m);                        // e.g. a loaded file (undoable)

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

  std::optional<Error> save(const std::string& path) const;  // atomic; Error names the file
  std::optional<Error> load(const std::string& path);        // replaces the set on success only

  // A unique name from `base` ("base", "base 2", ...).
  std::string uniqueName(const std::string& base) const;

 private:
  void push(int cellKey);  // snapshot before an edit; cellKey >= 0 merges with the same key
  bool hasTable(int t) const { return t >= 0 && t < tableCount(); }
  // Undo and redo: the current set goes onto `to`, the last of `from` becomes current.
  bool step(std::vector<MappingSet>& from, std::vector<MappingSet>& to);
  MappingSet m_;
  std::vector<MappingSet> undo_, redo_;
  int lastKey_ = -1;
  std::uint64_t revision_ = 0;
};

}  // namespace ms::puppet
