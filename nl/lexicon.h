// WordNet 3.0 (Debian wordnet-dev): verb lemmas, word classes, synonyms and
// hypernyms. WordNet keeps static buffers, so every call here takes one
// process-wide lock; results of verb look-ups are cached.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "motion/error.h"

namespace ms::nl {

enum class WordClass { noun = 1, verb = 2, adjective = 3, adverb = 4 };

class Lexicon {
 public:
  // Opens WordNet once per process (wninit); error when its data is missing.
  static Expected<std::shared_ptr<Lexicon>> open();

  // Base form of a verb form ("hits" -> "hit", "took" -> "take"), lower case;
  // "" when WordNet knows no verb of that form.
  std::string verbLemma(const std::string& word) const;
  bool is(const std::string& word, WordClass c) const;  // base form or inflection known in that class
  // "walk up" style collocations: true when WordNet has "pick_up" as a verb.
  bool hasVerbCollocation(const std::string& verb, const std::string& particle) const;
  // Lexicographer file of the verb's most frequent sense: "motion", "contact",
  // "cognition", "stative", ... ("" when unknown).
  std::string verbField(const std::string& lemma) const;
  // The same for each of the first `senses` senses, most frequent first.
  std::vector<std::string> verbFields(const std::string& lemma, int senses = 3) const;
  // Words of the verb's first `senses` synsets, the lemma first (spaces for '_').
  std::vector<std::string> verbSynonyms(const std::string& lemma, int senses = 3) const;
  // Words of the hypernym synsets up to `depth` levels above the first
  // `senses` senses ("punch" -> "hit", "strike", ...), nearest first.
  std::vector<std::string> verbHypernyms(const std::string& lemma, int depth = 2, int senses = 3) const;
  // Synonyms of an adverb and the adjective it derives from ("happily" -> "happy", "merrily", ...).
  std::vector<std::string> adverbRelatives(const std::string& adverb) const;

 private:
  Lexicon() = default;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::string> lemmaCache_;
  // Results of the list look-ups, by "kind|word|senses|depth" (WordNet reads its files each time).
  mutable std::map<std::string, std::vector<std::string>> listCache_;
  std::vector<std::string> cached(const std::string& key, const std::function<std::vector<std::string>()>& make) const;
};

}  // namespace ms::nl
