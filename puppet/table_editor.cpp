#include "puppet/table_editor.h"

#include <algorithm>
#include <cmath>

#include "motion/file_io.h"

namespace ms::puppet {

namespace {
constexpr size_t kUndoDepth = 200;
constexpr int kMaxTables = 64;  // the file format's limit
Error noTable(int t) { return Error{"", 0, "table", "no table " + std::to_string(t)}; }
}  // namespace

TableEditor::TableEditor(MappingSet m) : m_(std::move(m)) {
  if (m_.tables.empty()) m_ = defaultMapping();
}

void TableEditor::push(int cellKey) {
  ++revision_;
  redo_.clear();
  if (cellKey >= 0 && cellKey == lastKey_ && !undo_.empty()) return;  // the same drag goes on
  lastKey_ = cellKey;
  undo_.push_back(m_);
  if (undo_.size() > kUndoDepth) undo_.erase(undo_.begin());
}

bool TableEditor::setCoefficient(int t, int row, int col, double v) {
  if (!hasTable(t) || row < 0 || row >= kPiRows || col < 0 || col >= kPiCols || !std::isfinite(v))
    return false;
  if (m_.tables[size_t(t)].pi[size_t(row)][size_t(col)] == v) return true;
  push((t * kPiRows + row) * kPiCols + col);
  m_.tables[size_t(t)].pi[size_t(row)][size_t(col)] = v;
  return true;
}

bool TableEditor::setLimits(int t, double lo, double hi) {
  if (!hasTable(t) || !std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return false;
  push(-2 - t);  // a limits drag merges too (keys below -1)
  m_.tables[size_t(t)].minDeg = lo, m_.tables[size_t(t)].maxDeg = hi;
  return true;
}

std::string TableEditor::uniqueName(const std::string& base) const {
  auto taken = [&](const std::string& n) {
    return std::any_of(m_.tables.begin(), m_.tables.end(), [&](const MappingTable& t) { return t.name == n; });
  };
  std::string b = base.empty() ? "table" : base;
  if (!taken(b)) return b;
  for (int k = 2;; ++k)
    if (!taken(b + " " + std::to_string(k))) return b + " " + std::to_string(k);
}

int TableEditor::newTable(const std::string& name) {
  if (tableCount() >= kMaxTables) return -1;
  push(-1);
  MappingTable t;
  t.name = uniqueName(name);
  m_.tables.push_back(std::move(t));
  return tableCount() - 1;
}

int TableEditor::duplicateTable(int t) {
  if (!hasTable(t) || tableCount() >= kMaxTables) return -1;
  push(-1);
  MappingTable c = m_.tables[size_t(t)];
  c.name = uniqueName(c.name + " copy");
  m_.tables.push_back(std::move(c));
  return tableCount() - 1;
}

std::optional<Error> TableEditor::renameTable(int t, const std::string& name) {
  if (!hasTable(t)) return noTable(t);
  if (name.empty()) return Error{"", 0, "name", "a table needs a name"};
  for (int i = 0; i < tableCount(); ++i)
    if (i != t && m_.tables[size_t(i)].name == name) return Error{"", 0, "name", "\"" + name + "\" is taken"};
  if (m_.tables[size_t(t)].name == name) return std::nullopt;
  push(-1);
  m_.tables[size_t(t)].name = name;
  return std::nullopt;
}

std::optional<Error> TableEditor::deleteTable(int t) {
  if (!hasTable(t)) return noTable(t);
  if (tableCount() == 1) return Error{"", 0, "table", "the last table cannot be deleted"};
  push(-1);
  m_.tables.erase(m_.tables.begin() + t);
  return std::nullopt;
}

bool TableEditor::replaceTable(int t, const MappingTable& table) {
  if (!hasTable(t)) return false;
  push(-1);
  std::string name = m_.tables[size_t(t)].name;
  m_.tables[size_t(t)] = table;
  m_.tables[size_t(t)].name = name;
  return true;
}

void TableEditor::replaceAll(MappingSet m) {
  if (m.tables.empty()) return;
  push(-1);
  m_ = std::move(m);
}

bool TableEditor::step(std::vector<MappingSet>& from, std::vector<MappingSet>& to) {
  if (from.empty()) return false;
  to.push_back(std::move(m_));
  m_ = std::move(from.back());
  from.pop_back();
  lastKey_ = -1, ++revision_;
  return true;
}

bool TableEditor::undo() { return step(undo_, redo_); }
bool TableEditor::redo() { return step(redo_, undo_); }

std::optional<Error> TableEditor::save(const std::string& path) const {
  return writeFileAtomic(path, mappingToJson(m_));
}

std::optional<Error> TableEditor::load(const std::string& path) {
  auto m = readMappingFile(path);
  if (!m) return m.error();
  replaceAll(std::move(*m));
  return std::nullopt;
}

}  // namespace ms::puppet
