// Carnegie Mellon's Link Grammar (Debian liblink-grammar-dev, English
// dictionary from link-grammar-dictionaries-en). The dictionary is loaded
// once; parsing is thread-safe with the shared dictionary.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "motion/error.h"

namespace ms::nl {

struct LinkWord {
  std::string text;    // the word as written, without Link Grammar's subscript
  std::string tag;     // the subscript: "v", "v-d", "n", "b", "r", "j-v", ... ("" when none)
  bool linked = true;  // false for a word the linkage leaves out (a null word)
  int token = -1;      // index of the caller's token this word came from
};

struct Link {
  std::string label;        // "Ss*s", "Os", "MVp", ...
  int left = 0, right = 0;  // word indices (0 = LEFT-WALL)
};

struct Linkage {
  std::vector<LinkWord> words;  // words[0] is LEFT-WALL
  std::vector<Link> links;
  int nullCount = 0;
  double cost = 0;  // Link Grammar's disjunct cost
  bool empty() const { return words.empty(); }
};

class LinkParser {
 public:
  // Loads the English dictionary (about 0.1 s); error when it is missing.
  static Expected<std::shared_ptr<LinkParser>> open();
  ~LinkParser();
  LinkParser(const LinkParser&) = delete;
  LinkParser& operator=(const LinkParser&) = delete;

  // Parses one sentence given as tokens (joined with spaces). Linkages
  // without null words are tried first, then with as many as needed; among
  // at most `maxLinkages`, the one with the lowest `preference` (the caller's
  // score; Link Grammar's cost breaks ties) is returned. Words are aligned to
  // the tokens (LinkWord::token). Empty when nothing parsed.
  Linkage parse(const std::vector<std::string>& tokens, const std::function<double(const Linkage&)>& preference,
                int maxLinkages = 40) const;

 private:
  LinkParser() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ms::nl
