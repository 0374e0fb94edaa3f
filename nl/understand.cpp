// Sections: linkage preference | verbs of a sentence | subjects | arguments |
// pronouns | frames | the whole script (temporal constraints in temporal.cpp).
#include "nl/understand.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "nl/temporal.h"
#include "nl/tokens.h"
#include "nl/words.h"

namespace ms::nl {

namespace {

bool isVerbTag(const std::string& t) {
  if (t.empty()) return false;
  char c = t[0];
  return (c == 'v' || c == 'w' || c == 'q') && (t.size() == 1 || t[1] == '-');
}
bool isNounTag(const std::string& t) {
  return !t.empty() && (t[0] == 'n' || t[0] == 'p' || t[0] == 's' || t == "b" || t == "m" || t == "f" || t == "l");
}

// Per token: the tag and links of the chosen linkage.
struct Parsed {
  std::vector<std::string> tag;                                      // per token
  std::vector<bool> linked;                                          // per token
  std::vector<std::vector<std::pair<std::string, int>>> rightLinks;  // token -> (label, token to its right)
  std::vector<std::vector<std::pair<std::string, int>>> leftLinks;   // token -> (label, token to its left)
  std::vector<std::string> wordTag;                                  // per linkage word (for and.j-v etc.)
  Linkage linkage;
};

struct Context {
  const Lexicon& lex;
  const std::vector<Entity>& entities;
  const UnderstandOptions& options;
};

// A verb occurrence and what the analysis finds about it.
struct Clause {
  int verb = -1;          // token
  int aux = -1;           // a be/do/have/modal token before it, -1 none
  int particle = -1;      // token of a particle joined to the lemma
  int lateParticle = -1;  // the same, after the object ("picks the book up")
  std::string lemma;
  bool passive = false;
  bool stateBe = false;     // "is dead": be + adjective
  int infinitiveOf = -1;    // clause index of the verb governing "to <verb>"
  bool doIt = false;        // "does it (again, twice)"
  int subjectBegin = -1;    // first token of an explicit subject, -1 none
  std::vector<int> agents;  // entity indices
  int objectSubject = -1;   // entity: an object as subject ("the door opens")
  std::string unknownSubject;
  int argBegin = 0, argEnd = 0;  // tokens [begin, end)
  std::string marker;            // subordinator or sync word before the clause
  int repeat = 1;
};

struct Discourse {
  std::vector<int> mentioned;              // entity indices, most recent last
  std::vector<int> lastGroup;              // last group of two or more characters named together
  std::vector<int> lastAgents;             // agents of the previous clause
  std::vector<int> lastTargets;            // character targets of the previous clause
  std::map<int, std::string> genderGuess;  // from Link Grammar's given-name lists (.m / .f)
  std::map<int, int> holding;              // character entity -> object entity
  std::map<int, int> lastFrameOf;          // character entity -> its last frame id
  void mention(int e) {
    mentioned.erase(std::remove(mentioned.begin(), mentioned.end(), e), mentioned.end());
    mentioned.push_back(e);
  }
};

// ---- linkage preference -------------------------------------------------

double linkagePreference(const Linkage& l, const Sentence& s, const Lexicon& lex) {
  double score = 3.0 * l.nullCount;
  for (size_t i = 1; i < l.words.size(); ++i) {
    const LinkWord& w = l.words[i];
    if (w.token < 0 || w.token >= int(s.tokens.size())) continue;
    const Token& t = s.tokens[w.token];
    if (t.entity >= 0 && (isVerbTag(w.tag) || w.tag == "a" || w.tag == "e")) score += 5;
    if (t.entity < 0 && isNounTag(w.tag) && w.token > 0) {
      const std::string& prev = s.tokens[w.token - 1].lower;
      bool bare = !words::isDeterminer(prev) && s.tokens[w.token - 1].entity < 0;
      if (bare && (prev == "and" || words::isSubjectPronoun(prev)) && !lex.verbLemma(t.lower).empty()) score += 2;
    }
  }
  return score;
}

Parsed parseSentence(const Sentence& s, const LinkParser& parser, const Lexicon& lex) {
  std::vector<std::string> toks;
  for (const auto& t : s.tokens) toks.push_back(t.text);
  Parsed p;
  p.linkage = parser.parse(toks, [&](const Linkage& l) { return linkagePreference(l, s, lex); });
  size_t n = s.tokens.size();
  p.tag.assign(n, "");
  p.linked.assign(n, false);
  p.rightLinks.assign(n, {});
  p.leftLinks.assign(n, {});
  for (const auto& w : p.linkage.words) {
    p.wordTag.push_back(w.tag);
    if (w.token < 0 || w.token >= int(n)) continue;
    if (p.tag[w.token].empty()) p.tag[w.token] = w.tag;
    p.linked[w.token] = p.linked[w.token] || w.linked;
  }
  for (const auto& k : p.linkage.links) {
    int a = p.linkage.words[k.left].token, b = p.linkage.words[k.right].token;
    if (a >= 0 && b >= 0 && a != b) {
      p.rightLinks[a].push_back({k.label, b});
      p.leftLinks[b].push_back({k.label, a});
    }
  }
  return p;
}

// ---- verbs of a sentence ------------------------------------------------

bool isFunctionWord(const std::string& w) {
  return words::isDeterminer(w) || words::isPreposition(w) || words::isPronoun(w) || words::isSubordinator(w) ||
         w == "and" || w == "or" || w == "but" || w == "then" || w == "not" || words::isModal(w);
}

bool hasLink(const Parsed& p, int from, const char* prefix, int to) {
  for (const auto& [label, t] : p.rightLinks[from])
    if (t == to && label.rfind(prefix, 0) == 0) return true;
  return false;
}

// True when token i is a verb: Link Grammar's tag, or (a word it left
// unlinked or called a noun where a verb must stand) WordNet's word class.
bool verbToken(const Sentence& s, const Parsed& p, const Lexicon& lex, int i) {
  const Token& t = s.tokens[i];
  if (t.entity >= 0 || t.punctuation || isFunctionWord(t.lower)) return false;
  if (isVerbTag(p.tag[i])) return true;
  if (words::isBodyPart(t.lower)) return false;
  if (lex.verbLemma(t.lower).empty()) return false;
  int prev = i - 1;
  while (prev >= 0 && (s.tokens[prev].lower.ends_with("ly") || words::isTemporalAdverb(s.tokens[prev].lower))) --prev;
  bool afterSubject = prev < 0
                          ? false
                          : (s.tokens[prev].entity >= 0 && s.tokens[prev].entityHead && s.tokens[prev].entity < 1000) ||
                                words::isSubjectPronoun(s.tokens[prev].lower) || s.tokens[prev].lower == "and" ||
                                s.tokens[prev].lower == "then" || s.tokens[prev].lower == "to";
  if (!afterSubject) return false;
  if (prev >= 0 && s.tokens[prev].lower == "to" && (prev == 0 || !isVerbTag(p.tag[prev - 1]))) {
    // "to <word>" after a noun ("walks to door") is a preposition's object.
    bool verbBefore = false;
    for (int k = prev - 1; k >= 0 && !verbBefore; --k) verbBefore = isVerbTag(p.tag[k]);
    if (!verbBefore) return false;
  }
  // A noun Link Grammar linked as a noun phrase (after a determiner) stays a noun.
  if (isNounTag(p.tag[i]) && p.linked[i]) {
    const std::string& before = s.tokens[prev].lower;
    if (before != "and" && before != "then" && !words::isSubjectPronoun(before) && !(s.tokens[prev].entity >= 0))
      return false;
    // "Jack walks" read as a noun phrase: accept; "the walks": refused above.
  }
  return true;
}

// ---- the analysis of one sentence --------------------------------------

class SentenceAnalysis {
 public:
  SentenceAnalysis(const Context& c, const Sentence& s, const Parsed& p, Discourse& d, int index)
      : c_(c), s_(s), p_(p), d_(d), index_(index) {}

  std::vector<Clause> clauses() {
    findVerbs();
    for (size_t k = 0; k < cl_.size(); ++k) findSubject(int(k));
    for (size_t k = 0; k < cl_.size(); ++k) findRange(int(k));
    return cl_;
  }

 private:
  const Token& tok(int i) const { return s_.tokens[i]; }
  int size() const { return int(s_.tokens.size()); }

  void findVerbs() {
    std::vector<bool> forced(size_t(size()), false);
    for (int i = 0; i < size(); ++i) {
      if (!forced[size_t(i)] && !verbToken(s_, p_, c_.lex, i)) continue;
      const std::string& w = tok(i).lower;
      // Auxiliaries: be/do/have/modals before another verb.
      int next = i + 1;
      while (next < size() && (tok(next).lower == "not" || tok(next).lower.ends_with("ly") ||
                               tok(next).lower == "being" || tok(next).lower == "been"))
        ++next;
      bool nextVerb = next < size() && verbToken(s_, p_, c_.lex, next) && !words::isBeForm(tok(next).lower);
      // "is walking", "was hit": a participle Link Grammar tags .g or .v-d.
      if (!nextVerb && next < size() && tok(next).entity < 0 && !c_.lex.verbLemma(tok(next).lower).empty() &&
          (p_.tag[next] == "g" || p_.tag[next] == "v-d" || p_.tag[next] == "w-d" || p_.tag[next] == "q-d") &&
          !words::isBeForm(tok(next).lower))
        nextVerb = true;
      if (nextVerb && (words::isBeForm(w) || words::isHaveForm(w) || words::isModal(w) || words::isDoForm(w)))
        forced[size_t(next)] = true;
      if ((words::isBeForm(w) || words::isHaveForm(w) || words::isModal(w)) && nextVerb) {
        pendingAux_ = i;
        continue;
      }
      if (words::isDoForm(w) && next < size() && (tok(i + 1).lower == "not" || nextVerb)) {
        pendingAux_ = i;
        continue;
      }
      Clause k;
      k.verb = i;
      k.aux = pendingAux_;
      pendingAux_ = -1;
      k.lemma = c_.lex.verbLemma(w);
      if (k.lemma.empty()) k.lemma = w;
      if (words::isBeForm(w)) {
        k.lemma = "be";
        k.stateBe = true;
      }
      if (k.aux >= 0 && words::isBeForm(tok(k.aux).lower) &&
          (p_.tag[i] == "v-d" || p_.tag[i] == "w-d" || p_.tag[i] == "q-d" || (!w.ends_with("ing") && w != k.lemma)))
        k.passive = true;
      if (words::isDoForm(w) && i + 1 < size() &&
          (tok(i + 1).lower == "it" || tok(i + 1).lower == "so" || tok(i + 1).lower == "that" ||
           (tok(i + 1).lower == "the" && i + 2 < size() && tok(i + 2).lower == "same")))
        k.doIt = true;
      // Particle: Link Grammar's K link, or a WordNet collocation right after the verb.
      int q = i + 1;
      if (q < size() && words::isParticle(tok(q).lower) && !k.doIt) {
        bool kLink = hasLink(p_, i, "K", q);
        bool beforePrep = q + 1 < size() && (words::isPreposition(tok(q + 1).lower) && tok(q + 1).lower != "the");
        bool joins = !words::isDirection(tok(q).lower) || tok(q).lower == "up" || tok(q).lower == "down";
        if ((kLink || c_.lex.hasVerbCollocation(k.lemma, tok(q).lower)) && !beforePrep && joins &&
            c_.lex.hasVerbCollocation(k.lemma, tok(q).lower)) {
          k.lemma += " " + tok(q).lower;
          k.particle = q;
        }
      }
      // Infinitive: "to <verb>" after a verb.
      int to = i - 1;
      while (to >= 0 && tok(to).lower.ends_with("ly")) --to;
      if (to >= 1 && tok(to).lower == "to" && !cl_.empty()) {
        int gov = int(cl_.size()) - 1;
        bool between = true;
        for (int t = cl_[gov].verb + 1; t < to; ++t)
          if (tok(t).punctuation || tok(t).lower == "and") between = false;
        if (between) k.infinitiveOf = gov;
      }
      // Gerund after an aspectual verb ("starts walking").
      if (w.ends_with("ing") && !cl_.empty() && cl_.back().verb == i - 1 && words::isAspectual(cl_.back().lemma))
        k.infinitiveOf = int(cl_.size()) - 1;
      // A particle after the object: "picks the book up".
      if (k.particle < 0 && !k.doIt) {
        for (int t = i + 1; t < size() && t < i + 6; ++t) {
          if (tok(t).punctuation || verbToken(s_, p_, c_.lex, t) || words::isSubordinator(tok(t).lower)) break;
          bool last = t + 1 >= size() || tok(t + 1).punctuation || tok(t + 1).lower == "and";
          if (last && (tok(t).lower == "up" || tok(t).lower == "down") && t > i + 1 &&
              c_.lex.hasVerbCollocation(k.lemma, tok(t).lower)) {
            k.lemma += " " + tok(t).lower;
            k.lateParticle = t;
          }
        }
      }
      cl_.push_back(std::move(k));
    }
  }

  // Entities of a noun phrase ending at (or containing) token i: "Jack and Neo" gives both.
  std::vector<int> groupBefore(int i) {
    std::vector<int> g;
    while (i >= 0) {
      if (tok(i).entity >= 0) {
        int e = tok(i).entity;
        if (std::find(g.begin(), g.end(), e) == g.end()) g.insert(g.begin(), e);
        while (i >= 0 && tok(i).entity == e) --i;
        if (i >= 0 && tok(i).lower == "the") --i;
        // "Jack and Neo", "Jack, Neo and Trinity": names of one kind joined.
        if (i > 0 && (tok(i).lower == "and" || tok(i).lower == ",") && tok(i - 1).entity >= 0) {
          int other = tok(i - 1).entity;
          bool sameKind = c_.entities[other].character == c_.entities[e].character;
          if (sameKind && (tok(i).lower == "and" || c_.entities[e].character)) {
            --i;
            continue;
          }
        }
        break;
      }
      break;
    }
    return g;
  }

  void findSubject(int k) {
    Clause& cl = cl_[k];
    int head = cl.aux >= 0 ? cl.aux : cl.verb;
    if (cl.infinitiveOf >= 0) {
      cl.agents = cl_[cl.infinitiveOf].agents;
      cl.objectSubject = cl_[cl.infinitiveOf].objectSubject;
      return;
    }
    // Link Grammar's subject link (S*) to the verb, its auxiliary, or the
    // "and" that joins it with another verb (VJ links).
    int subj = -1;
    for (int target : {head, cl.verb}) {
      for (const auto& [label, t] : p_.leftLinks[target])
        if (label[0] == 'S' && label.rfind("SJ", 0) != 0 && label.rfind("SI", 0) != 0 && t < target) subj = t;
      if (subj >= 0) break;
    }
    // Positional: the words right before the verb (adverbs skipped).
    int i = head - 1;
    while (i >= 0 && (tok(i).lower.ends_with("ly") || words::isTemporalAdverb(tok(i).lower) || p_.tag[i] == "e" ||
                      words::isModal(tok(i).lower)))
      --i;
    if (subj < 0 && i >= 0 && (tok(i).entity >= 0 || words::isPronoun(tok(i).lower))) subj = i;
    if (subj < 0 && i >= 0 && !tok(i).punctuation && tok(i).lower != "and" && tok(i).lower != "then" &&
        tok(i).lower != "or" && !words::isSubordinator(tok(i).lower) && !isVerbTag(p_.tag[i]) && k == 0 &&
        !words::isPreposition(tok(i).lower)) {
      // A noun before the verb that is no entity: an unknown agent.
      bool capital = std::isupper(static_cast<unsigned char>(tok(i).text[0])) != 0;
      int det = i - 1;
      bool hasDet = det >= 0 && words::isDeterminer(tok(det).lower);
      if (capital || hasDet) {
        cl.unknownSubject = (hasDet ? tok(det).text + " " : std::string()) + tok(i).text;
        cl.subjectBegin = hasDet ? det : i;
        return;
      }
    }
    if (subj >= 0 && subj < head) {
      if (tok(subj).lower == "and" || p_.tag[subj].rfind("j", 0) == 0) {
        // "Jack, Neo and Trinity bow": the names joined before the verb.
        int last = -1;
        for (int t = subj + 1; t < head; ++t)
          if (tok(t).entity >= 0) last = t;
        if (last >= 0) {
          cl.agents = groupBefore(last);
          cl.subjectBegin = subj;
          while (cl.subjectBegin > 0 &&
                 (tok(cl.subjectBegin - 1).entity >= 0 || tok(cl.subjectBegin - 1).lower == "and" ||
                  tok(cl.subjectBegin - 1).lower == "," || tok(cl.subjectBegin - 1).lower == "the"))
            --cl.subjectBegin;
        }
        if (cl.agents.empty()) subj = i;
      }
      if (cl.agents.empty() && tok(subj).entity >= 0) {
        cl.agents = groupBefore(subj);
        cl.subjectBegin = subj;
        while (cl.subjectBegin > 0 &&
               (tok(cl.subjectBegin - 1).entity >= 0 || tok(cl.subjectBegin - 1).lower == "and" ||
                tok(cl.subjectBegin - 1).lower == "the"))
          --cl.subjectBegin;
      } else if (cl.agents.empty() && words::isPronoun(tok(subj).lower)) {
        cl.agents = resolveSubjectPronoun(tok(subj).lower, cl.lemma);
        cl.subjectBegin = subj;
      } else if (cl.agents.empty() && !words::isPronoun(tok(subj).lower) && tok(subj).entity < 0 && k == 0 &&
                 !isVerbTag(p_.tag[subj]) && !tok(subj).punctuation && !words::isPreposition(tok(subj).lower) &&
                 !words::isSubordinator(tok(subj).lower)) {
        bool capital = std::isupper(static_cast<unsigned char>(tok(subj).text[0])) != 0;
        bool hasDet = subj > 0 && words::isDeterminer(tok(subj - 1).lower);
        if (capital || hasDet) {
          cl.unknownSubject = (hasDet ? tok(subj - 1).text + " " : std::string()) + tok(subj).text;
          cl.subjectBegin = hasDet ? subj - 1 : subj;
          return;
        }
      }
    }
    // Objects as subjects ("the door opens").
    if (!cl.agents.empty() && !c_.entities[cl.agents[0]].character) {
      cl.objectSubject = cl.agents[0];
      cl.agents.clear();
      return;
    }
    if (cl.agents.empty()) {
      // Shared subject ("... and smiles"), else the previous agents.
      if (k > 0)
        cl.agents = cl_[k - 1].agents, cl.objectSubject = cl_[k - 1].objectSubject;
      else
        cl.agents = d_.lastAgents;
    }
    for (int a : cl.agents) {
      d_.mention(a);
      if (cl.subjectBegin >= 0 && tok(cl.subjectBegin).entity == a) {
        const std::string& g = p_.tag[cl.subjectBegin];
        if (g == "m") d_.genderGuess[a] = "male";
        if (g == "f") d_.genderGuess[a] = "female";
      }
    }
    if (cl.agents.size() > 1) d_.lastGroup = cl.agents;
  }

  std::string genderOf(int e) const {
    if (!c_.entities[e].gender.empty()) return c_.entities[e].gender;
    auto it = d_.genderGuess.find(e);
    return it == d_.genderGuess.end() ? "" : it->second;
  }
  bool compatible(int e, const std::string& pronoun) const {
    if (!c_.entities[e].character) return false;
    std::string g = genderOf(e);
    if (pronoun == "he" || pronoun == "him" || pronoun == "himself" || pronoun == "his") return g != "female";
    if (pronoun == "she" || pronoun == "her" || pronoun == "herself" || pronoun == "hers") return g != "male";
    return true;
  }
  std::vector<int> allCharacters() const {
    std::vector<int> out;
    for (size_t e = 0; e < c_.entities.size(); ++e)
      if (c_.entities[e].character) out.push_back(int(e));
    return out;
  }

 public:
  std::vector<int> resolveSubjectPronoun(const std::string& w, const std::string& lemma) {
    if (w == "they" || w == "everyone" || w == "everybody") {
      if (w == "they" && d_.lastGroup.size() > 1) return d_.lastGroup;
      return allCharacters();
    }
    if (w == "it" || w == "this" || w == "that") return {};
    // "Jack hits Neo. He falls.": a reaction's subject is the one acted on.
    if (words::isReaction(lemma))
      for (int t : d_.lastTargets)
        if (compatible(t, w)) return {t};
    for (int a : d_.lastAgents)
      if (compatible(a, w)) return {a};
    for (auto it = d_.mentioned.rbegin(); it != d_.mentioned.rend(); ++it)
      if (compatible(*it, w)) return {*it};
    for (int e : allCharacters())
      if (compatible(e, w)) return {e};
    return {};
  }
  // Object pronouns: the last compatible entity other than the agent (reflexives: the agent).
  std::vector<int> resolveObjectPronoun(const std::string& w, const std::vector<int>& agents) {
    if (w == "himself" || w == "herself" || w == "themselves") return agents;
    if (w == "it" || w == "itself" || w == "this" || w == "that") {
      for (auto it = d_.mentioned.rbegin(); it != d_.mentioned.rend(); ++it)
        if (!c_.entities[*it].character) return {*it};
      for (int a : agents)
        if (d_.holding.count(a)) return {d_.holding[a]};
      return {};
    }
    auto isAgent = [&](int e) { return std::find(agents.begin(), agents.end(), e) != agents.end(); };
    if (w == "them") {
      if (d_.lastGroup.size() > 1) {
        std::vector<int> g;
        for (int e : d_.lastGroup)
          if (!isAgent(e)) g.push_back(e);
        if (!g.empty()) return g;
      }
      std::vector<int> g;
      for (int e : allCharacters())
        if (!isAgent(e)) g.push_back(e);
      return g;
    }
    for (auto it = d_.mentioned.rbegin(); it != d_.mentioned.rend(); ++it)
      if (!isAgent(*it) && compatible(*it, w)) return {*it};
    for (int e : allCharacters())  // nobody named yet: the scene's first that fits
      if (!isAgent(e) && compatible(e, w)) return {e};
    return {};
  }

 private:
  // The clause's arguments run from after the verb to where the next clause starts.
  void findRange(int k) {
    Clause& cl = cl_[k];
    cl.argBegin = (cl.particle >= 0 ? cl.particle : cl.verb) + 1;
    int end = size();
    if (k + 1 < int(cl_.size())) {
      const Clause& nx = cl_[k + 1];
      end = nx.subjectBegin >= 0 && nx.subjectBegin > cl.verb ? nx.subjectBegin : (nx.aux >= 0 ? nx.aux : nx.verb);
      if (nx.infinitiveOf == k) {
        int t = (nx.aux >= 0 ? nx.aux : nx.verb) - 1;
        while (t > cl.verb && tok(t).lower != "to") --t;
        if (t > cl.verb) end = t;
      }
    }
    for (int t = cl.argBegin; t < end; ++t) {
      const std::string& w = tok(t).lower;
      if (words::isSubordinator(w) && !(w == "as" && t + 1 < end && words::isDeterminer(tok(t + 1).lower))) {
        end = t;
        break;
      }
      if ((w == "and" || w == "or" || w == "then" || tok(t).punctuation) && t + 1 < size()) {
        // "and" before another clause (not "the cup and the book").
        bool nextClause = false;
        for (int u = t + 1; u < end + 1 && u < size(); ++u) {
          if (tok(u).lower == "then" || tok(u).lower.ends_with("ly")) continue;
          nextClause = u == end;
          break;
        }
        if (nextClause || w == "then") {
          end = t;
          break;
        }
      }
    }
    cl.argEnd = std::max(cl.argBegin, end);
    // The marker: a subordinator or sync phrase between the previous clause's verb and this one.
    int from = k > 0 ? cl_[k - 1].verb + 1 : 0;
    int to = cl.subjectBegin >= 0 && cl.subjectBegin < cl.verb ? cl.subjectBegin : (cl.aux >= 0 ? cl.aux : cl.verb);
    for (int t = from; t < to; ++t) {
      const std::string& w = tok(t).lower;
      if (words::isSubordinator(w) && !(w == "as" && t + 1 < size() && words::isDeterminer(tok(t + 1).lower)))
        cl.marker = w == "whilst" ? "while" : (w == "till" ? "until" : w);
      if (w == "meanwhile" || w == "simultaneously" || w == "concurrently" ||
          (w == "same" && t > 0 && tok(t - 1).lower == "the" && t + 1 < size() && tok(t + 1).lower == "time"))
        cl.marker = "at the same time";
      if (w == "then" || w == "afterwards" || w == "afterward" || w == "later" ||
          (w == "that" && t > 0 && tok(t - 1).lower == "after"))
        cl.marker = cl.marker == "after" ? "then" : (cl.marker.empty() ? "then" : cl.marker);
    }
    // "at the same time" / "simultaneously" after the verb also synchronises.
    for (int t = cl.argBegin; t < cl.argEnd; ++t) {
      const std::string& w = tok(t).lower;
      if (w == "simultaneously" || (w == "same" && t + 1 < size() && tok(t + 1).lower == "time"))
        cl.marker = "at the same time";
    }
  }

  const Context& c_;
  const Sentence& s_;
  const Parsed& p_;
  Discourse& d_;
  int index_;
  std::vector<Clause> cl_;
  int pendingAux_ = -1;
};

// ---- arguments ----------------------------------------------------------

struct Arguments {
  std::vector<int> objects1, objects2;  // bare noun phrases, in order (each may list several joined by "and")
  std::vector<int> placeTargets;        // "to the door", "at Neo"
  size_t firstPlaceGroup = 0;           // how many of placeTargets the first phrase names ("to Neo and Jack")
  std::vector<int> withTargets;         // "with Neo" (a character)
  std::vector<int> instruments;         // "with the knife"
  std::string bodyPart;
  std::vector<std::string> adverbs;
  bool reciprocal = false;  // "each other"
  int repeat = 1;
  std::vector<std::string> unknownNouns;  // nouns that name nothing in the scene
  std::string unknownName;                // a capitalised name WordNet does not know ("Morpheus")
};

}  // namespace

// Everything below needs the analysis class; kept in this file for the shared helpers.
namespace {

Arguments readArguments(const Context& c, const Sentence& s, const Parsed& p, SentenceAnalysis& an, const Clause& cl) {
  Arguments a;
  std::string prep;
  int bareCount = 0;
  bool lastWasBare = false;
  const auto& tk = s.tokens;
  bool conj = false;
  auto add = [&](std::vector<int> es) {
    if (es.empty()) return;
    bool joined = conj;
    conj = false;
    if (prep.empty()) {
      if (lastWasBare && joined && bareCount > 0) {
        auto& v = bareCount == 1 ? a.objects1 : a.objects2;
        v.insert(v.end(), es.begin(), es.end());
        return;
      }
      ++bareCount;
      auto& v = bareCount == 1 ? a.objects1 : a.objects2;
      if (bareCount <= 2) v.insert(v.end(), es.begin(), es.end());
      lastWasBare = true;
    } else if (prep == "with") {
      for (int e : es) (c.entities[e].character ? a.withTargets : a.instruments).push_back(e);
    } else if (prep == "from" || prep == "off" || prep == "out" || prep == "of" || prep == "about" || prep == "for" ||
               prep == "without") {
      // a source, a topic: no role in the motion
    } else {
      if (a.placeTargets.empty() || (joined && a.firstPlaceGroup == a.placeTargets.size()))
        a.firstPlaceGroup += es.size();
      a.placeTargets.insert(a.placeTargets.end(), es.begin(), es.end());
    }
  };
  for (int t = cl.argBegin; t < cl.argEnd; ++t) {
    const Token& k = tk[t];
    const std::string& w = k.lower;
    if (k.punctuation) {
      prep.clear();
      lastWasBare = false;
      continue;
    }
    if (w == "and" || w == "or") {
      conj = true;
      continue;
    }
    if (w == "each" && t + 1 < cl.argEnd && tk[t + 1].lower == "other") {
      a.reciprocal = true;
      ++t;
      continue;
    }
    if (int n = words::repetitionWord(w)) {
      bool times = t + 1 < cl.argEnd && tk[t + 1].lower == "times";
      if (w == "twice" || w == "thrice" || times) {
        a.repeat = n;
        if (times) ++t;
        continue;
      }
    }
    if (k.entity >= 0) {
      int e = k.entity;
      while (t + 1 < cl.argEnd && tk[t + 1].entity == e) ++t;
      add({e});
      continue;
    }
    if (words::isPronoun(w) && w != "this" && w != "that") {
      add(an.resolveObjectPronoun(w, cl.agents));
      continue;
    }
    if (words::isBodyPart(w) && (!prep.empty() || (t > 0 && words::isPossessive(tk[t - 1].lower)))) {
      // "in the head", "his face": the part; a possessive names whose.
      bool sideBack = w == "back" && prep.empty();
      if (!sideBack) {
        a.bodyPart = w;
        if (t > 0 && words::isPossessive(tk[t - 1].lower) && prep.empty() && a.objects1.empty())
          add(an.resolveObjectPronoun(tk[t - 1].lower == "his" ? "him" : (tk[t - 1].lower == "her" ? "her" : "them"),
                                      cl.agents));
        prep.clear();
        continue;
      }
    }
    if (words::isPreposition(w) &&
        !(words::isDirection(w) && (t + 1 >= cl.argEnd || words::isPreposition(tk[t + 1].lower)))) {
      if (w == "front" || w == "next") continue;
      prep = w;
      if ((w == "in" || w == "next") && t + 2 < cl.argEnd && (tk[t + 1].lower == "front" || tk[t + 1].lower == "to")) {
        prep = "to";
        t += (tk[t + 1].lower == "front" && t + 2 < cl.argEnd && tk[t + 2].lower == "of") ? 2 : 1;
      }
      lastWasBare = false;
      continue;
    }
    if (words::isDirection(w)) {
      if (std::find(a.adverbs.begin(), a.adverbs.end(), w) == a.adverbs.end()) a.adverbs.push_back(w);
      continue;
    }
    if (words::isDeterminer(w)) continue;
    // A person's name the scene does not have: Link Grammar's given-name
    // lists (.m .f .b), or a capitalised word nobody knows.
    const std::string& tg = p.tag[size_t(t)];
    if (t > 0 && std::isupper(static_cast<unsigned char>(k.text[0])) && a.unknownName.empty() &&
        (tg == "m" || tg == "f" || tg == "b" ||
         (tg.empty() && !c.lex.is(w, WordClass::noun) && !c.lex.is(w, WordClass::verb) &&
          !c.lex.is(w, WordClass::adverb) && !c.lex.is(w, WordClass::adjective))))
      a.unknownName = k.text;
    bool adverb = p.tag[t] == "e" || (w.ends_with("ly") && c.lex.is(w, WordClass::adverb));
    if (adverb && !words::isTemporalAdverb(w)) {
      a.adverbs.push_back(w);
      continue;
    }
    if (words::isTemporalAdverb(w) || w == "time" || w == "same" || w == "times") continue;
    if (isNounTag(p.tag[t]) || c.lex.is(w, WordClass::noun)) {
      // A noun the scene does not have: remembered, no role.
      if (!c.lex.is(w, WordClass::adjective) || isNounTag(p.tag[t])) a.unknownNouns.push_back(k.text);
      lastWasBare = false;
    }
  }
  return a;
}

std::vector<std::string> adverbsBefore(const Context& c, const Sentence& s, const Parsed& p, const Clause& cl) {
  std::vector<std::string> out;
  int from = cl.subjectBegin >= 0 && cl.subjectBegin < cl.verb ? cl.subjectBegin : std::max(0, cl.verb - 3);
  for (int t = from; t < cl.verb; ++t) {
    const std::string& w = s.tokens[t].lower;
    if (s.tokens[t].entity >= 0 || words::isTemporalAdverb(w)) continue;
    if (p.tag[t] == "e" || (w.ends_with("ly") && c.lex.is(w, WordClass::adverb))) out.push_back(w);
  }
  return out;
}

}  // namespace

// ---- the whole script ---------------------------------------------------

namespace {

// A scene made from the text: capitalised words before a verb become characters.
void addImplicitCharacters(Sentence& s, Scene& scene, std::vector<Entity>& entities, const Lexicon& lexicon) {
  for (size_t t = 0; t < s.tokens.size(); ++t) {
    Token& k = s.tokens[t];
    if (k.entity >= 0 || k.punctuation || !std::isupper(static_cast<unsigned char>(k.text[0]))) continue;
    if (isFunctionWord(k.lower) || words::isTemporalAdverb(k.lower) || k.lower.ends_with("ly")) continue;
    if (t == 0 && (lexicon.is(k.lower, WordClass::verb) || lexicon.is(k.lower, WordClass::adverb)) &&
        !lexicon.is(k.lower, WordClass::noun))
      continue;
    SceneCharacter ch;
    ch.name = k.text;
    ch.position = {2.0 * double(scene.characters.size()), 0, 0};
    scene.characters.push_back(ch);
    entities = sceneEntities(scene);
    markEntities(s, entities);
  }
}

// Why clause k is not made into motion (empty: it is an action): an
// intention's object, a state, a non-action verb (by the word lists, or by
// WordNet: its most frequent sense is mental or a state, and none of its
// first senses is a bodily motion or contact), an aspectual verb framing
// the next, an object as subject.
std::string notAnAction(const std::vector<Clause>& clauses, size_t k, const Sentence& s, const Context& c) {
  const Clause& cl = clauses[k];
  const bool known = c.options.knownMotion && c.options.knownMotion(cl.lemma);
  if (cl.infinitiveOf >= 0 && words::isIntention(clauses[cl.infinitiveOf].lemma))
    return "not done: what \"" + clauses[cl.infinitiveOf].lemma + "\" is about";
  if (cl.stateBe) return "a state of the scene (\"" + s.text + "\"), not an action";
  if (const char* why = words::nonActionReason(cl.lemma)) {
    if (!known) return std::string("\"") + cl.lemma + "\": " + why;
  } else if (!known && !cl.doIt) {
    auto fields = c.lex.verbFields(cl.lemma, 3);
    std::string field = fields.empty() ? "" : fields[0];
    bool physical = false;
    for (const auto& f : fields)
      physical = physical || f == "body" || f == "contact" || f == "motion" || f == "possession" ||
                 f == "competition" || f == "consumption" || f == "creation";
    if ((field == "cognition" || field == "emotion" || field == "stative") && !physical)
      return "\"" + cl.lemma + "\": WordNet files it under verb." + field + ", not a motion";
  }
  const bool governsInfinitive = k + 1 < clauses.size() && clauses[k + 1].infinitiveOf == int(k);
  if (governsInfinitive && words::isAspectual(cl.lemma))
    return "\"" + cl.lemma + "\" frames the action that follows it";
  if (cl.objectSubject >= 0)
    return "\"" + c.entities[cl.objectSubject].name + "\" is an object; objects' motions are not made";
  return "";
}

// Roles (paper V.A): two bare nouns give target and instrument; a transfer's
// object with a place is the instrument; "with" an object is the instrument.
void assignRoles(const Clause& cl, const Arguments& a, const std::vector<Entity>& entities,
                 const std::vector<int>& passiveTargets, std::vector<int>& targets, std::vector<int>& instruments) {
  instruments = a.instruments;
  if (!passiveTargets.empty()) targets = passiveTargets;
  if (!a.objects1.empty() && !a.objects2.empty()) {
    targets = a.objects1;
    instruments.insert(instruments.begin(), a.objects2.begin(), a.objects2.end());
  } else if (!a.objects1.empty() && !a.placeTargets.empty() && words::isTransfer(cl.lemma) &&
             !entities[a.objects1.front()].character) {
    instruments.insert(instruments.begin(), a.objects1.begin(), a.objects1.end());
    targets = {a.placeTargets.front()};
  } else if (!a.objects1.empty()) {
    if (targets.empty()) targets = a.objects1;
  } else if (!a.placeTargets.empty()) {
    // "bows to Trinity and Jack": every name of the first phrase.
    if (targets.empty())
      targets.assign(a.placeTargets.begin(),
                     a.placeTargets.begin() + std::ptrdiff_t(std::max<size_t>(1, a.firstPlaceGroup)));
  }
  if (targets.empty() && !a.withTargets.empty()) targets = a.withTargets;
}

// (agent, target) per query frame: each agent on each target, or around the
// group for "each other".
std::vector<std::pair<int, int>> agentTargetPairs(const std::vector<int>& agents, const std::vector<int>& targets,
                                                  bool reciprocal) {
  std::vector<std::pair<int, int>> pairs;
  if (reciprocal && agents.size() > 1) {
    for (size_t x = 0; x < agents.size(); ++x) pairs.push_back({agents[x], agents[(x + 1) % agents.size()]});
    return pairs;
  }
  for (int ag : agents) {
    if (targets.empty()) pairs.push_back({ag, -1});
    for (int t : targets)
      if (t != ag || agents.size() == 1) pairs.push_back({ag, t});
  }
  return pairs;
}

// Holding: taking verbs pick the target object up; releasing verbs put it
// down (a giving verb hands it to its target character).
void updateHolding(Discourse& d, int agent, const QueryFrame& last, const std::vector<Entity>& entities) {
  if (words::isTaking(last.verb) && last.targetKind == "object") {
    for (size_t e = 0; e < entities.size(); ++e)
      if (entities[e].name == last.target) d.holding[agent] = int(e);
  } else if (words::isReleasing(last.verb) && d.holding.count(agent)) {
    int held = d.holding[agent];
    d.holding.erase(agent);
    if ((last.verb == "give" || last.verb == "hand" || last.verb == "pass" || last.verb == "hand over") &&
        last.targetKind == "character")
      for (size_t e = 0; e < entities.size(); ++e)
        if (entities[e].name == last.target) d.holding[int(e)] = held;
  }
}

// The script read sentence by sentence into u.
class ScriptReader {
 public:
  ScriptReader(Scene& scene, const LinkParser& parser, const Lexicon& lexicon, const UnderstandOptions& options)
      : scene_(scene),
        parser_(parser),
        lexicon_(lexicon),
        options_(options),
        entities_(sceneEntities(scene)),
        c_{lexicon, entities_, options} {
    for (const auto& ch : scene.characters)
      if (!ch.holding.empty())
        for (size_t e = 0; e < entities_.size(); ++e)
          if (!entities_[e].character && entities_[e].name == ch.holding)
            d_.holding[int(&ch - &scene.characters[0])] = int(e);
  }
  Expected<Understanding> read(const std::string& text) {
    std::vector<Sentence> sentences = splitSentences(text);
    for (size_t si = 0; si < sentences.size(); ++si)
      if (auto ok = readSentence(sentences[si], int(si)); !ok) return ok.error();
    u_.constraints = temporalConstraints(steps_);
    return std::move(u_);
  }

 private:
  Error sentenceError(int si, const std::string& what) const {
    return Error{options_.sceneFile, 0, "sentence " + std::to_string(si + 1), what};
  }
  Expected<bool> readSentence(Sentence& s, int si) {
    markEntities(s, entities_);
    if (scene_.implicit) addImplicitCharacters(s, scene_, entities_, lexicon_);
    Parsed p = parseSentence(s, parser_, lexicon_);
    SentenceAnalysis an(c_, s, p, d_, si);
    std::vector<Clause> clauses = an.clauses();
    SentenceSpan span{s.charBegin, s.charEnd, s.text, 0, 0};
    if (clauses.empty()) unhandled(span, si, "", "no verb found");
    for (size_t k = 0; k < clauses.size(); ++k) {
      Clause& cl = clauses[k];
      if (!cl.unknownSubject.empty())
        return sentenceError(si,
                             "\"" + cl.unknownSubject + "\" is not a character of the scene (in \"" + s.text + "\")");
      if (std::string why = notAnAction(clauses, k, s, c_); !why.empty()) {
        const bool intention = cl.infinitiveOf >= 0 && words::isIntention(clauses[cl.infinitiveOf].lemma);
        unhandled(span, si, cl.stateBe && !intention ? "be" : cl.lemma, why);
        continue;
      }
      Arguments a = readArguments(c_, s, p, an, cl);
      if (!a.unknownName.empty() && !scene_.implicit)
        return sentenceError(
            si, "\"" + a.unknownName + "\" is not a character or object of the scene (in \"" + s.text + "\")");
      for (const auto& adv : adverbsBefore(c_, s, p, cl))
        if (std::find(a.adverbs.begin(), a.adverbs.end(), adv) == a.adverbs.end())
          a.adverbs.insert(a.adverbs.begin(), adv);
      readClause(s, si, int(k), cl, a, span);
    }
    u_.sentences.push_back(span);
    return true;
  }
  void unhandled(SentenceSpan& span, int si, const std::string& verb, const std::string& reason) {
    u_.unhandled.push_back({si, span.text, verb, reason, -1});
    ++span.unhandled;
  }
  // One action clause into query frames (one per agent and target, repeated).
  void readClause(const Sentence& s, int si, int k, const Clause& cl, Arguments& a, SentenceSpan& span) {
    std::vector<int> agents = cl.agents;
    // Passive: "Neo is hit by Jack"; the "by" phrase went to placeTargets.
    std::vector<int> passiveTargets;
    if (cl.passive) {
      passiveTargets = agents;
      agents.clear();
      for (int e : a.placeTargets)
        if (entities_[e].character) agents.push_back(e);
      a.placeTargets.clear();
    }
    if (agents.empty()) {
      unhandled(span, si, cl.lemma,
                cl.passive ? "a state of the scene (passive without \"by\": no one acts), not an action"
                           : "no agent: no character of the scene performs it");
      return;
    }
    // "does it twice": the agent's last action again.
    std::vector<QueryFrame> repeatOf;
    if (cl.doIt) {
      for (int ag : agents)
        if (auto it = d_.lastFrameOf.find(ag); it != d_.lastFrameOf.end()) repeatOf.push_back(u_.frames[it->second]);
      if (repeatOf.empty()) {
        unhandled(span, si, "do", "\"does it\" refers to no earlier action");
        return;
      }
    }
    std::vector<int> targets, instruments;
    assignRoles(cl, a, entities_, passiveTargets, targets, instruments);
    StepInfo step;
    step.sentence = si;
    step.marker = cl.marker;
    step.clauseInSentence = k;
    step.multiAgent = agents.size() > 1;
    for (auto [ag, tg] : agentTargetPairs(agents, targets, a.reciprocal)) {
      std::vector<QueryFrame> made;
      if (cl.doIt) {
        for (const auto& r : repeatOf)
          if (r.agent == entities_[ag].name) made.push_back(r);
      } else {
        made.push_back(queryFrame(cl, a, ag, tg, instruments));
      }
      for (int r = 0; r < std::max(a.repeat, 1); ++r)
        for (QueryFrame q : made) {
          q.id = int(u_.frames.size());
          q.sentence = si;
          q.step = int(steps_.size());
          q.charBegin = s.tokens[cl.verb].charBegin;
          q.charEnd = s.tokens[cl.particle >= 0 ? cl.particle : cl.verb].charEnd;
          q.words = s.text.substr(size_t(q.charBegin - s.charBegin), size_t(q.charEnd - q.charBegin));
          step.frames.push_back(q.id);
          step.agentOf.push_back(ag);
          d_.lastFrameOf[ag] = q.id;
          u_.frames.push_back(q);
          ++span.frames;
        }
      updateHolding(d_, ag, u_.frames.back(), entities_);  // entity index == character index (characters first)
    }
    for (int t : targets) d_.mention(t);
    for (int t : instruments) d_.mention(t);
    d_.lastAgents = agents;
    d_.lastTargets.clear();
    for (int t : targets)
      if (entities_[t].character) d_.lastTargets.push_back(t);
    if (!step.frames.empty()) steps_.push_back(std::move(step));
  }
  QueryFrame queryFrame(const Clause& cl, const Arguments& a, int agent, int target,
                        const std::vector<int>& instruments) {
    QueryFrame q;
    q.agent = entities_[agent].name;
    q.verb = cl.lemma;
    if (target >= 0) {
      q.target = entities_[target].name;
      q.targetKind = entities_[target].character ? "character" : "object";
    }
    if (!instruments.empty()) q.instrument = entities_[instruments.front()].name;
    if (q.instrument.empty() && words::usesHeldObject(cl.lemma) && d_.holding.count(agent)) {
      q.instrument = entities_[d_.holding[agent]].name;
      q.instrumentHeld = true;
    }
    q.adverbs = a.adverbs;
    q.bodyPart = q.targetKind == "character" || q.target.empty() ? a.bodyPart : "";
    return q;
  }

  Scene& scene_;
  const LinkParser& parser_;
  const Lexicon& lexicon_;
  const UnderstandOptions& options_;
  std::vector<Entity> entities_;
  Context c_;
  Discourse d_;
  Understanding u_;
  std::vector<StepInfo> steps_;
};

}  // namespace

Expected<Understanding> understandScript(const std::string& text, Scene& scene, const LinkParser& parser,
                                         const Lexicon& lexicon, const UnderstandOptions& options) {
  return ScriptReader(scene, parser, lexicon, options).read(text);
}

}  // namespace ms::nl
