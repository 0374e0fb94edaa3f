#include "nl/motion_search.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ms::nl {

namespace {
bool hasVerb(const MotionFrame& f, const std::string& v) {
  return std::find(f.verbs.begin(), f.verbs.end(), v) != f.verbs.end();
}

// R: 0 at the range's centre, 1 at its edges (and beyond).
double rangeDistance(const Range& r, double v) {
  if (!r.set) return 0;
  double half = 0.5 * (r.hi - r.lo);
  if (half <= 0) return v == r.lo ? 0 : 1;
  return std::min(1.0, std::fabs(v - 0.5 * (r.lo + r.hi)) / half);
}

double roleDistance(const RoleSpec& m, bool queryHas, std::optional<double> size, std::optional<double> weight) {
  if (!m.present && !queryHas) return 0;
  if (m.present != queryHas) return 1;  // one side has the role, the other not
  double sum = 0;
  int n = 0;
  if (m.size.set && size) sum += rangeDistance(m.size, *size), ++n;
  if (m.weight.set && weight) sum += rangeDistance(m.weight, *weight), ++n;
  return n ? sum / n : 0;
}

bool kindFits(const std::string& frameKind, const std::string& queryKind) {
  return frameKind.empty() || frameKind == "any" || frameKind == queryKind;
}

bool adverbMatches(const std::string& q, const MotionFrame& f, const Lexicon* lex) {
  if (std::find(f.adverbs.begin(), f.adverbs.end(), q) != f.adverbs.end()) return true;
  if (!lex) return false;
  for (const auto& r : lex->adverbRelatives(q))
    for (const auto& a : f.adverbs)
      if (r == a) return true;
  return false;
}

// A: 0 when the adverbs match, 1 when not (the share of the query's adverbs
// the frame lacks). A direction the frame moves in (walk left) and the query
// does not ask for counts as a mismatch.
double adverbDistance(const std::vector<std::string>& qa, const MotionFrame& f, const Lexicon* lex) {
  static const std::set<std::string> directions{"back", "backward", "backwards", "left", "right", "sideways"};
  for (const auto& a : f.adverbs)
    if (directions.count(a)) {
      bool asked = false;
      for (const auto& q : qa) asked = asked || (directions.count(q) && adverbMatches(q, f, lex));
      if (!asked) return 1;
    }
  if (qa.empty()) return f.adverbs.empty() ? 0 : 1;
  int miss = 0;
  for (const auto& a : qa)
    if (!adverbMatches(a, f, lex)) ++miss;
  return double(miss) / double(qa.size());
}
}  // namespace

std::optional<double> bodyPartHeight(const std::string& p) {
  static const std::map<std::string, double> h = {
      {"head", 1.6},    {"face", 1.6},     {"forehead", 1.65}, {"nose", 1.58},    {"jaw", 1.52},    {"chin", 1.5},
      {"cheek", 1.55},  {"ear", 1.6},      {"eye", 1.62},      {"mouth", 1.55},   {"temple", 1.62}, {"neck", 1.45},
      {"throat", 1.45}, {"shoulder", 1.4}, {"chest", 1.3},     {"back", 1.25},    {"arm", 1.2},     {"arms", 1.2},
      {"elbow", 1.1},   {"ribs", 1.15},    {"side", 1.15},     {"stomach", 1.05}, {"belly", 1.0},   {"gut", 1.0},
      {"hip", 0.95},    {"groin", 0.85},   {"hand", 0.85},     {"hands", 0.85},   {"wrist", 0.85},  {"thigh", 0.7},
      {"leg", 0.6},     {"legs", 0.6},     {"knee", 0.5},      {"shin", 0.35},    {"ankle", 0.1},   {"foot", 0.05},
      {"feet", 0.05},   {"body", 1.2}};
  auto it = h.find(p);
  if (it == h.end()) return std::nullopt;
  return it->second;
}

namespace {

using Candidates = std::vector<std::pair<int, int>>;  // (frame, inheritance steps)

// Step 1: motion name and agent (the agent's type or a base of it), with
// overrides: a nearer type that overrides the verb hides its bases' motions.
Candidates candidatesFor(const MotionDatabase& db, const std::vector<std::string>& lineage,
                         const std::vector<std::string>& verbs) {
  Candidates out;
  for (size_t step = 0; step < lineage.size(); ++step) {
    bool hidden = false;
    for (size_t nearer = 0; nearer < step && !hidden; ++nearer)
      if (const CharacterType* c = db.character(lineage[nearer]))
        for (const auto& v : verbs)
          hidden = hidden || std::find(c->overrides.begin(), c->overrides.end(), v) != c->overrides.end();
    if (hidden) continue;
    for (size_t i = 0; i < db.frames.size(); ++i) {
      const MotionFrame& f = db.frames[i];
      if (f.agent != lineage[step]) continue;
      for (const auto& v : verbs)
        if (hasVerb(f, v)) {
          out.push_back({int(i), int(step)});
          break;
        }
    }
  }
  return out;
}

// Without a motion of the verb's own: its WordNet synonyms, then its
// hypernyms, then the motions whose verb is a hyponym of it (hit -> punch).
// `via` says which answered.
Candidates candidatesByWordNet(const MotionDatabase& db, const std::vector<std::string>& lineage,
                               const std::string& verb, const Lexicon& lex, std::string& via) {
  // Verbs too general to stand for a motion when reached through WordNet ("fall" is a kind of "go").
  static const std::set<std::string> kGeneral{"go",     "move",   "come",   "get",   "make", "do",    "be",
                                              "have",   "change", "travel", "act",   "take", "put",   "set",
                                              "give",   "cause",  "use",    "turn",  "hit",  "touch", "run",
                                              "strike", "show",   "direct", "guide", "walk", "step"};
  auto general = [&](const std::string& w) { return kGeneral.count(w) > 0; };
  std::vector<std::string> syn = lex.verbSynonyms(verb, 2);
  syn.erase(std::remove_if(syn.begin() + (syn.empty() ? 0 : 1), syn.end(), general), syn.end());
  Candidates cands = candidatesFor(db, lineage, syn);
  via = "synonym";
  if (cands.empty()) {
    auto hyper = lex.verbHypernyms(verb, 1, 2);
    hyper.erase(std::remove_if(hyper.begin(), hyper.end(), general), hyper.end());
    // "stroll" is a kind of "walk": a hypernym may be general itself when it is the whole answer.
    if (hyper.empty()) hyper = lex.verbHypernyms(verb, 1, 1);
    cands = candidatesFor(db, lineage, hyper);
    via = "hypernym";
  }
  if (cands.empty()) {
    std::set<std::string> names;
    for (const auto& f : db.frames)
      for (const auto& v : f.verbs) names.insert(v);
    std::vector<std::string> hypo;
    for (const auto& v : names) {
      auto hy = lex.verbHypernyms(v, 2, 2);
      if (std::find(hy.begin(), hy.end(), verb) != hy.end()) hypo.push_back(v);
    }
    cands = candidatesFor(db, lineage, hypo);
    via = "hyponym";
  }
  return cands;
}

// Step 2: why motion frame f does not fit the query's roles, ranges and
// contact height ("" when it fits; "-" when a named role is another thing,
// which says nothing about the motions in general).
std::string misfit(const MotionFrame& f, const SearchQuery& q) {
  const bool qTarget = !q.targetKind.empty(), qInstr = !q.instrumentName.empty();
  if (qTarget && !f.target.present) return "the motions found take no target";
  if (qInstr && !f.instrument.present) return "the motions found use no instrument";
  if (qTarget && !kindFits(f.target.kind, q.targetKind)) return "the motions found take a target of another kind";
  if (qTarget && !f.target.ref.empty() && f.target.ref != q.targetName) return "-";
  if (qInstr && !f.instrument.ref.empty() && f.instrument.ref != q.instrumentName) return "-";
  if (q.targetSize && !f.target.size.contains(*q.targetSize)) return "the target's size is outside the motions' ranges";
  if (q.targetWeight && !f.target.weight.contains(*q.targetWeight))
    return "the target's weight is outside the motions' ranges";
  if (q.instrumentSize && !f.instrument.size.contains(*q.instrumentSize))
    return "the instrument's size is outside the motions' ranges";
  if (q.instrumentWeight && !f.instrument.weight.contains(*q.instrumentWeight))
    return "the instrument's weight is outside the motions' ranges";
  if (q.contactHeight && f.contact && !f.contact->verticalRange.contains(*q.contactHeight))
    return "the contact height is outside the motions' reach";
  return "";
}

// Step 3: eq. 1, the weighted sum of the seven terms.
Candidate scored(const MotionFrame& f, int frame, int steps, int depth, const SearchQuery& q, const std::string& via,
                 const Lexicon* lex) {
  const bool qTarget = !q.targetKind.empty(), qInstr = !q.instrumentName.empty();
  Candidate c;
  c.frame = frame;
  c.via = via;
  c.terms[0] = roleDistance(f.target, qTarget, q.targetSize, q.targetWeight);
  c.terms[1] = roleDistance(f.instrument, qInstr, q.instrumentSize, q.instrumentWeight);
  c.terms[2] = (q.contactHeight && f.contact) ? std::min(1.0, std::fabs(f.contact->vertical - *q.contactHeight)) : 0;
  c.terms[3] = 0;  // the horizontal offset is taken up by the automatic approach (VI.C)
  c.terms[4] = f.initialPosture == q.posture ? 0 : 1;
  c.terms[5] = adverbDistance(q.adverbs, f, lex);
  c.terms[6] = double(steps) / double(depth);
  for (int k = 0; k < 7; ++k) c.score += f.weights[k] * c.terms[k];
  return c;
}

}  // namespace

SearchResult searchMotion(const MotionDatabase& db, const SearchQuery& q, const Lexicon* lex) {
  SearchResult res;
  std::vector<std::string> lineage = db.lineage(q.agentType);
  if (lineage.empty()) {
    res.reason = "character type \"" + q.agentType + "\" is not in the hierarchy";
    return res;
  }
  Candidates cands = candidatesFor(db, lineage, {q.verb});
  std::string via = "verb";
  // "walk over" without a motion of its own: its verb alone.
  if (cands.empty() && q.verb.find(' ') != std::string::npos)
    cands = candidatesFor(db, lineage, {q.verb.substr(0, q.verb.find(' '))});
  if (cands.empty() && lex && q.expand) cands = candidatesByWordNet(db, lineage, q.verb, *lex, via);
  if (cands.empty()) {
    res.reason = "no motion named \"" + q.verb + "\"" +
                 (lex ? " (nor a WordNet synonym, hypernym or hyponym of it)" : "") + " for a " + q.agentType;
    return res;
  }
  const int depth = std::max(1, int(lineage.size()) - 1);
  std::string excluded;
  for (auto [i, steps] : cands) {
    const MotionFrame& f = db.frames[i];
    if (std::string why = misfit(f, q); !why.empty()) {
      if (why != "-") excluded = why;
      continue;
    }
    res.ranked.push_back(scored(f, i, steps, depth, q, via, lex));
  }
  if (res.ranked.empty()) {
    res.reason = "motions named \"" + q.verb + "\" exist but none fits: " + excluded;
    return res;
  }
  std::stable_sort(res.ranked.begin(), res.ranked.end(), [&](const Candidate& a, const Candidate& b) {
    if (std::fabs(a.score - b.score) > 1e-9) return a.score < b.score;
    bool pa = db.frames[a.frame].verbs.front() == q.verb, pb = db.frames[b.frame].verbs.front() == q.verb;
    if (pa != pb) return pa;
    if (a.terms[6] != b.terms[6]) return a.terms[6] < b.terms[6];
    // Then the plainest: the fewest adverbs beyond those asked for.
    size_t ea = db.frames[a.frame].adverbs.size(), eb = db.frames[b.frame].adverbs.size();
    if (ea != eb) return ea < eb;
    return db.frames[a.frame].id < db.frames[b.frame].id;
  });
  return res;
}

}  // namespace ms::nl
