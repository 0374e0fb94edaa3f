#include "puppet/demo_pairs.h"

#include <cmath>
#include <cstdio>

namespace ms::puppet {

void PairSet::add(const GloveAngles& hand, const PuppetAngles& pose, std::string label) {
  pairs_.push_back({hand, pose});
  labels_.push_back(std::move(label));
}

bool PairSet::remove(int i) {
  if (i < 0 || i >= size()) return false;
  pairs_.erase(pairs_.begin() + i);
  labels_.erase(labels_.begin() + i);
  return true;
}

void PairSet::clear() {
  pairs_.clear();
  labels_.clear();
}

Expected<PairSet::Learned> PairSet::learn(const MappingTable& prior, double lambda) const {
  if (pairs_.empty()) return Error{"", 0, "pairs", "add a pair first (a held hand pose and a target pose)"};
  if (!(lambda >= 0) || !std::isfinite(lambda)) return Error{"", 0, "lambda", "expected a number >= 0"};
  Learned l;
  l.table = learnTable(pairs_, lambda, prior, &l.report);
  l.table.name = prior.name;
  return l;
}

std::string fitReportText(const FitReport& r, const std::vector<std::string>& names) {
  std::string worst = "-";
  if (r.worstRow >= 0 && r.worstRow / 3 < int(names.size()))
    worst = names[size_t(r.worstRow / 3)] + " " + std::string(1, "xyz"[r.worstRow % 3]);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d pair%s: RMS %.2f deg, max %.2f deg (%s), condition %.3g", r.pairs,
                r.pairs == 1 ? "" : "s", r.rmsDeg, r.maxDeg, worst.c_str(), r.conditionNumber);
  return buf;
}

}  // namespace ms::puppet
