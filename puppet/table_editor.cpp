#include "puppet/table_editor.h"

#include <algorithm>
#include <cmath>

#include "motion/file_io.h"

namespace ms::puppet {

namespace {
constexpr size_t kUndoDepth = 200;
}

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
  if (t < 0 || t >= tableCount() || row < 0 || row >= kPiRows || col < 0 || col >= kPiCols || !std::isfinite(v))
    return false;
  if (m_.tables[size_t(t)].pi[size_t(row)][size_t(col)] == v) return true;
  push((t * kPiRows + row) * kPiCols + col);
  m_.tables[size_t(t)].pi[size_t(row)][size_t(col)] = v;
  return true;
}

bool TableEditor::setLimits(int t, double lo, double hi) {
  if (t < 0 || t >= tableCount() || !std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return false;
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
  if (tableCount() >= 64) return -1;  // the file format's limit
  push(-1);
  MappingTable t;
  t.name = uniqueName(name);
  m_.tables.push_back(std::move(t));
  return tableCount() - 1;
}

int TableEditor::duplicateTable(int t) {
  if (t < 0 || t >= tableCount() || tableCount() >= 64) return -1;
  push(-1);
  MappingTable c = m_.tables[size_t(t)];
  c.name = uniqueName(c.name + " copy");
  m_.tables.push_back(std::move(c));
  return tableCount() - 1;
}

std::optional<Error> TableEditor::renameTable(int t, const std::string& name) {
  if (t < 0 || t >= tableCount()) return Error{"", 0, "table", "no table " + std::to_string(t)};
  if (name.empty()) return Error{"", 0, "name", "a table needs a name"};
  for (int i = 0; i < tableCount(); ++i)
    if (i != t && m_.tables[size_t(i)].name == name) return Error{"", 0, "name", "\"" + name + "\" is taken"};
  if (m_.tables[size_t(t)].name == name) return std::nullopt;
  push(-1);
  m_.tables[size_t(t)].name = name;
  return std::nullopt;
}

std::optional<Error> TableEditor::deleteTable(int t) {
  if (t < 0 || t >= tableCount()) return Error{"", 0, "table", "no table " + std::to_string(t)};
  if (tableCount() == 1) return Error{"", 0, "table", "the last table cannot be deleted"};
  push(-1);
  m_.tables.erase(m_.tables.begin() + t);
  return std::nullopt;
}

bool TableEditor::replaceTable(int t, const MappingTable& table) {
  if (t < 0 || t >= tableCount()) return false;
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

bool TableEditor::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(m_));
  m_ = std::move(undo_.back());
  undo_.pop_back();
  lastKey_ = -1, ++revision_;
  return true;
}

bool TableEditor::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(m_));
  m_ = std::move(redo_.back());
  redo_.pop_back();
  lastKey_ = -1, ++revision_;
  return true;
}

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
