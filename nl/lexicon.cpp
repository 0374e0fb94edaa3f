#include "nl/lexicon.h"

#include <wn.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <set>

namespace ms::nl {

namespace {
std::mutex& wordnetMutex() {
  static std::mutex m;
  return m;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string spaced(const char* w) {
  std::string s = lower(w);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::string underscored(std::string s) {
  std::replace(s.begin(), s.end(), ' ', '_');
  return lower(s);
}

// WordNet takes char*; keep a writable copy.
struct CStr {
  std::vector<char> buf;
  explicit CStr(const std::string& s) : buf(s.begin(), s.end()) { buf.push_back(0); }
  char* get() { return buf.data(); }
};

void addUnique(std::vector<std::string>& out, std::set<std::string>& seen, const std::string& w) {
  if (seen.insert(w).second) out.push_back(w);
}

const char* kVerbFields[] = {"body",        "change",     "cognition", "communication", "competition",
                             "consumption", "contact",    "creation",  "emotion",       "motion",
                             "perception",  "possession", "social",    "stative",       "weather"};
}  // namespace

static bool isUncached(const std::string& word, WordClass cls);
static bool collocationUncached(const std::string& verb, const std::string& particle);

Expected<std::shared_ptr<Lexicon>> Lexicon::open() {
  std::lock_guard<std::mutex> lock(wordnetMutex());
  static bool opened = false, ok = false;
  if (!opened) {
    opened = true;
    ok = wninit() == 0;
  }
  if (!ok) return Error{"", 0, "wordnet", "WordNet data not found (Debian package wordnet-base, /usr/share/wordnet)"};
  return std::shared_ptr<Lexicon>(new Lexicon());
}

std::string Lexicon::verbLemma(const std::string& word) const {
  std::string w = underscored(word);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = lemmaCache_.find(w);
    if (it != lemmaCache_.end()) return it->second;
  }
  std::string lemma;
  {
    std::lock_guard<std::mutex> lock(wordnetMutex());
    CStr c(w);
    if (char* base = morphstr(c.get(), VERB))
      lemma = spaced(base);
    else if (in_wn(c.get(), VERB))
      lemma = spaced(w.c_str());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  lemmaCache_[w] = lemma;
  return lemma;
}

bool Lexicon::is(const std::string& word, WordClass cls) const {
  return !cached("i|" + word + "|" + std::to_string(int(cls)), [&] {
            return isUncached(word, cls) ? std::vector<std::string>{"1"} : std::vector<std::string>{};
          }).empty();
}

bool Lexicon::hasVerbCollocation(const std::string& verb, const std::string& particle) const {
  return !cached("c|" + verb + "|" + particle, [&] {
            return collocationUncached(verb, particle) ? std::vector<std::string>{"1"} : std::vector<std::string>{};
          }).empty();
}

static bool isUncached(const std::string& word, WordClass cls) {
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(word));
  int pos = int(cls);
  if (in_wn(c.get(), pos)) return true;
  return morphstr(c.get(), pos) != nullptr;
}

static bool collocationUncached(const std::string& verb, const std::string& particle) {
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(verb + "_" + particle));
  return in_wn(c.get(), VERB) != 0;
}

std::string Lexicon::verbField(const std::string& lemma) const {
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(lemma));
  SynsetPtr s = findtheinfo_ds(c.get(), VERB, SYNS, 1);
  std::string field;
  if (s) {
    int f = s->fnum - 29;
    if (f >= 0 && f < int(std::size(kVerbFields))) field = kVerbFields[f];
    free_syns(s);
  }
  return field;
}

static std::vector<std::string> verbFieldsUncached(const std::string& lemma, int senses) {
  std::vector<std::string> out;
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(lemma));
  SynsetPtr head = findtheinfo_ds(c.get(), VERB, SYNS, ALLSENSES);
  int k = 0;
  for (SynsetPtr s = head; s && k < senses; s = s->nextss, ++k) {
    int f = s->fnum - 29;
    out.push_back(f >= 0 && f < int(std::size(kVerbFields)) ? kVerbFields[f] : "");
  }
  if (head) free_syns(head);
  return out;
}

static std::vector<std::string> verbSynonymsUncached(const std::string& lemma, int senses) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  addUnique(out, seen, lower(lemma));
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(lemma));
  SynsetPtr head = findtheinfo_ds(c.get(), VERB, SYNS, ALLSENSES);
  int k = 0;
  for (SynsetPtr s = head; s && k < senses; s = s->nextss, ++k)
    for (int i = 0; i < s->wcount; ++i) addUnique(out, seen, spaced(s->words[i]));
  if (head) free_syns(head);
  return out;
}

static std::vector<std::string> verbHypernymsUncached(const std::string& lemma, int depth, int senses) {
  std::vector<std::string> out;
  std::set<std::string> seen{lower(lemma)};
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(lemma));
  SynsetPtr head = findtheinfo_ds(c.get(), VERB, HYPERPTR, ALLSENSES);
  // Breadth first over the hypernym trees of the first senses.
  std::vector<SynsetPtr> level;
  int k = 0;
  for (SynsetPtr s = head; s && k < senses; s = s->nextss, ++k) level.push_back(s->ptrlist);
  for (int d = 0; d < depth && !level.empty(); ++d) {
    std::vector<SynsetPtr> next;
    for (SynsetPtr l : level)
      for (SynsetPtr s = l; s; s = s->nextss) {
        for (int i = 0; i < s->wcount; ++i) addUnique(out, seen, spaced(s->words[i]));
        if (s->ptrlist) next.push_back(s->ptrlist);
      }
    level = std::move(next);
  }
  if (head) free_syns(head);
  return out;
}

static std::vector<std::string> adverbRelativesUncached(const std::string& adverb) {
  std::vector<std::string> out;
  std::set<std::string> seen{lower(adverb)};
  std::lock_guard<std::mutex> lock(wordnetMutex());
  CStr c(underscored(adverb));
  if (SynsetPtr head = findtheinfo_ds(c.get(), ADV, SYNS, ALLSENSES)) {
    int k = 0;
    for (SynsetPtr s = head; s && k < 2; s = s->nextss, ++k)
      for (int i = 0; i < s->wcount; ++i) addUnique(out, seen, spaced(s->words[i]));
    free_syns(head);
  }
  CStr c2(underscored(adverb));
  if (SynsetPtr head = findtheinfo_ds(c2.get(), ADV, PERTPTR, ALLSENSES)) {
    for (SynsetPtr s = head; s; s = s->nextss)
      for (SynsetPtr p = s->ptrlist; p; p = p->nextss)
        for (int i = 0; i < p->wcount; ++i) addUnique(out, seen, spaced(p->words[i]));
    free_syns(head);
  }
  return out;
}

std::vector<std::string> Lexicon::verbFields(const std::string& lemma, int senses) const {
  return cached("f|" + lemma + "|" + std::to_string(senses), [&] { return verbFieldsUncached(lemma, senses); });
}

std::vector<std::string> Lexicon::verbSynonyms(const std::string& lemma, int senses) const {
  return cached("s|" + lemma + "|" + std::to_string(senses), [&] { return verbSynonymsUncached(lemma, senses); });
}

std::vector<std::string> Lexicon::verbHypernyms(const std::string& lemma, int depth, int senses) const {
  return cached("h|" + lemma + "|" + std::to_string(depth) + "|" + std::to_string(senses),
                [&] { return verbHypernymsUncached(lemma, depth, senses); });
}

std::vector<std::string> Lexicon::adverbRelatives(const std::string& adverb) const {
  return cached("a|" + adverb, [&] { return adverbRelativesUncached(adverb); });
}

std::vector<std::string> Lexicon::cached(const std::string& key,
                                         const std::function<std::vector<std::string>()>& make) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = listCache_.find(key);
    if (it != listCache_.end()) return it->second;
  }
  auto v = make();
  std::lock_guard<std::mutex> lock(mutex_);
  return listCache_.emplace(key, std::move(v)).first->second;
}

}  // namespace ms::nl
