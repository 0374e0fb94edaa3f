// Retrieval measures of paper 000, section 4.4.2 (after Osada et al.):
// first tier, second tier and nearest neighbour, per class and over all
// queries. Every clip of a class with at least two clips is a query against
// all other clips; single-clip classes cannot be queried and are left out of
// the averages (they still take part as non-matching targets).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ms {

struct TierScores {
  double firstTier = 0;        // mean over queries of (hits in top k-1) / (k-1), k = class size
  double secondTier = 0;       // mean over queries of (hits in top 2(k-1)) / (k-1)
  double nearestNeighbor = 0;  // fraction of queries whose top match is of their class
  int count = 0;               // queries (= clips of the class)
};

struct TierEvaluation {
  std::map<std::string, TierScores> classes;  // queried classes only
  TierScores all;                             // mean over every query (as the paper's "All motion classes")
  std::vector<std::string> excludedClasses;   // classes with a single clip
  std::vector<int> unlabelled;                // items with no class (not queried, still targets)
};

// labels[i] = class of item i ("" = unlabelled); dissimilarity(q, t) for q != t.
TierEvaluation evaluateTiers(const std::vector<std::string>& labels,
                             const std::function<float(int query, int target)>& dissimilarity);

}  // namespace ms
