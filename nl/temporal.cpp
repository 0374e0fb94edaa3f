#include "nl/temporal.h"

#include <algorithm>
#include <map>
#include <set>

namespace ms::nl {

namespace {
bool isSyncMarker(const std::string& m) { return m == "while" || m == "as" || m == "at the same time"; }
bool isFirstMarker(const std::string& m) { return m == "after" || m == "when" || m == "once"; }

// Frames of a step that start it and that end it.
std::vector<int> firstFrames(const StepInfo& s) {
  if (!s.multiAgent) return {s.frames.front()};
  std::vector<int> out;
  std::set<int> seen;
  for (size_t i = 0; i < s.frames.size(); ++i)
    if (seen.insert(s.agentOf[i]).second) out.push_back(s.frames[i]);
  return out;
}
std::vector<int> lastFrames(const StepInfo& s) {
  if (!s.multiAgent) return {s.frames.back()};
  std::map<int, int> last;
  for (size_t i = 0; i < s.frames.size(); ++i) last[s.agentOf[i]] = s.frames[i];
  std::vector<int> out;
  for (auto& [a, f] : last) out.push_back(f);
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

std::vector<TemporalConstraint> temporalConstraints(const std::vector<StepInfo>& steps) {
  std::vector<TemporalConstraint> out;
  auto serial = [&](const StepInfo& a, const StepInfo& b, const std::string& rule) {
    for (int x : lastFrames(a))
      for (int y : firstFrames(b)) out.push_back({ConstraintType::serial, x, y, 0.0, rule});
  };
  auto sync = [&](const StepInfo& a, const StepInfo& b, const std::string& rule) {
    out.push_back({ConstraintType::sync, firstFrames(a).front(), firstFrames(b).front(), 0.0, rule});
  };
  // Within a step: several agents start together, repetitions and several targets follow one another.
  for (const auto& s : steps) {
    auto starts = firstFrames(s);
    for (size_t i = 1; i < starts.size(); ++i)
      out.push_back({ConstraintType::sync, starts[0], starts[i], 0.0, "shared verb"});
    std::map<int, int> prev;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      auto it = prev.find(s.agentOf[i]);
      if (it != prev.end()) out.push_back({ConstraintType::serial, it->second, s.frames[i], 0.0, "text order"});
      prev[s.agentOf[i]] = s.frames[i];
    }
  }
  // Sentence by sentence: the order inside it, then how it joins the sentences before.
  std::vector<int> frontier;  // steps the next sentence follows by default
  size_t i = 0;
  while (i < steps.size()) {
    size_t j = i;
    while (j < steps.size() && steps[j].sentence == steps[i].sentence) ++j;
    // Precedence between the steps of this sentence, as step pairs (a before b) or sync.
    std::vector<std::vector<bool>> before(j - i, std::vector<bool>(j - i, false));
    std::vector<std::vector<bool>> synced(j - i, std::vector<bool>(j - i, false));
    for (size_t k = i + 1; k < j; ++k) {
      const StepInfo& prev = steps[k - 1];
      const StepInfo& cur = steps[k];
      size_t a = k - 1 - i, b = k - i;
      if (isSyncMarker(cur.marker) || isSyncMarker(prev.marker)) {
        sync(prev, cur, isSyncMarker(cur.marker) ? cur.marker : prev.marker);
        synced[a][b] = synced[b][a] = true;
      } else if (isFirstMarker(cur.marker)) {  // "X after Y": Y first (rule 2)
        serial(cur, prev, cur.marker);
        before[b][a] = true;
      } else if (prev.marker == "before" && k - 1 == i) {  // "Before Y, X": X first
        serial(cur, prev, "before");
        before[b][a] = true;
      } else {
        serial(prev, cur,
               cur.marker == "before" ? "before" : (isFirstMarker(prev.marker) ? prev.marker : "text order"));
        before[a][b] = true;
      }
    }
    // Sources (nothing before them in the sentence) and sinks (nothing after).
    std::vector<size_t> sources, sinks;
    for (size_t a = 0; a < j - i; ++a) {
      bool hasBefore = false, hasAfter = false;
      for (size_t b = 0; b < j - i; ++b) {
        hasBefore = hasBefore || before[b][a];
        hasAfter = hasAfter || before[a][b];
      }
      if (!hasBefore) sources.push_back(i + a);
      if (!hasAfter) sinks.push_back(i + a);
    }
    // Two steps synchronised with each other: only the first is a source.
    std::vector<size_t> src;
    for (size_t s : sources) {
      bool partnerEarlier = false;
      for (size_t t : src) partnerEarlier = partnerEarlier || synced[t - i][s - i];
      if (!partnerEarlier) src.push_back(s);
    }
    if (!frontier.empty()) {
      const StepInfo& first = steps[src.front()];
      if (first.marker == "at the same time" && first.clauseInSentence == 0) {
        sync(steps[frontier.back()], first, "at the same time");
        for (size_t s = 1; s < src.size(); ++s)
          for (int f : frontier) serial(steps[f], steps[src[s]], "text order");
        // What follows waits for both the synchronised pair and this sentence's ends.
        for (size_t s : sinks)
          if (std::find(frontier.begin(), frontier.end(), int(s)) == frontier.end()) frontier.push_back(int(s));
        i = j;
        continue;
      }
      for (size_t s : src)
        for (int f : frontier) serial(steps[f], steps[s], "text order");
    }
    frontier.clear();
    for (size_t s : sinks) frontier.push_back(int(s));
    i = j;
  }
  // Later constraints override earlier ones on the same pair (rules 2-3).
  std::vector<TemporalConstraint> unique;
  for (auto it = out.rbegin(); it != out.rend(); ++it) {
    bool dup = false;
    for (const auto& u : unique)
      dup = dup || (std::min(u.a, u.b) == std::min(it->a, it->b) && std::max(u.a, u.b) == std::max(it->a, it->b));
    if (!dup) unique.push_back(*it);
  }
  std::reverse(unique.begin(), unique.end());
  return unique;
}

}  // namespace ms::nl
