// Demonstrated pairs for learning a puppet mapping table (beyond the paper,
// issue 19): the hand pose held (ten glove angles, degrees) and the puppet
// angles the figure should take for it (a library clip frame through
// puppetAnglesFromFrame, or the pose shown now). learn() is learnTable's
// ridge regression toward the current table.
#pragma once

#include <string>
#include <vector>

#include "motion/error.h"
#include "puppet/mapping_table.h"

namespace ms::puppet {

class PairSet {
 public:
  void add(const GloveAngles& hand, const PuppetAngles& pose, std::string label);
  bool remove(int i);
  void clear();
  int size() const { return int(pairs_.size()); }
  const std::vector<DemoPair>& pairs() const { return pairs_; }
  const std::string& label(int i) const { return labels_[size_t(i)]; }

  struct Learned {
    MappingTable table;
    FitReport report;
  };
  // Error when there is no pair or lambda is not >= 0; the table keeps the prior's name and limits.
  Expected<Learned> learn(const MappingTable& prior, double lambda) const;

 private:
  std::vector<DemoPair> pairs_;
  std::vector<std::string> labels_;
};

// "3 pairs: RMS 0.42 deg, max 1.3 deg (UpperArm_L x), condition 2.1e+03".
std::string fitReportText(const FitReport& r, const std::vector<std::string>& jointNames);

}  // namespace ms::puppet
