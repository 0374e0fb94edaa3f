#include "retrieval/histogram_eval.h"

#include <algorithm>
#include <numeric>

namespace ms {

TierEvaluation evaluateTiers(const std::vector<std::string>& labels,
                             const std::function<float(int, int)>& dissimilarity) {
  TierEvaluation ev;
  const int n = int(labels.size());
  std::map<std::string, int> size;
  for (const auto& l : labels)
    if (!l.empty()) ++size[l];
  for (const auto& [name, k] : size)
    if (k < 2) ev.excludedClasses.push_back(name);
  std::vector<int> order(n);
  std::vector<float> dist(n);
  for (int q = 0; q < n; ++q) {
    const std::string& cls = labels[q];
    if (cls.empty()) continue;
    int k = size[cls];
    if (k < 2) continue;
    for (int t = 0; t < n; ++t) dist[t] = t == q ? 0.f : dissimilarity(q, t);
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
    order.erase(order.begin() + q);  // the query itself is left out
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dist[a] < dist[b]; });
    int first = 0, second = 0;
    for (int r = 0; r < int(order.size()) && r < 2 * (k - 1); ++r) {
      bool hit = labels[order[r]] == cls;
      if (hit && r < k - 1) ++first;
      if (hit) ++second;
    }
    TierScores& s = ev.classes[cls];
    s.firstTier += double(first) / (k - 1);
    s.secondTier += double(second) / (k - 1);
    s.nearestNeighbor += labels[order[0]] == cls ? 1 : 0;
    s.count += 1;
  }
  for (auto& [name, s] : ev.classes) {
    ev.all.firstTier += s.firstTier;
    ev.all.secondTier += s.secondTier;
    ev.all.nearestNeighbor += s.nearestNeighbor;
    ev.all.count += s.count;
    s.firstTier /= s.count;
    s.secondTier /= s.count;
    s.nearestNeighbor /= s.count;
  }
  if (ev.all.count > 0) {
    ev.all.firstTier /= ev.all.count;
    ev.all.secondTier /= ev.all.count;
    ev.all.nearestNeighbor /= ev.all.count;
  }
  for (int i = 0; i < n; ++i)
    if (labels[i].empty()) ev.unlabelled.push_back(i);
  return ev;
}

}  // namespace ms
