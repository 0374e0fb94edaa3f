#include "nl/link_parser.h"

#include <link-grammar/link-includes.h>

#include <cctype>
#include <cstdio>
#include <mutex>

namespace ms::nl {

struct LinkParser::Impl {
  Dictionary dict = nullptr;
  ~Impl() {
    if (dict) dictionary_delete(dict);
  }
};

namespace {
void quietHandler(lg_errinfo*, void*) {}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "waves.v" -> ("waves", "v"); "Neo[!<CAPITALIZED-WORDS>]" -> ("Neo", "");
// "[drinks]" (a null word) -> ("drinks", "", unlinked).
LinkWord splitWord(const std::string& raw) {
  LinkWord w;
  std::string s = raw;
  if (s.size() > 2 && s.front() == '[' && s.back() == ']') {
    w.linked = false;
    s = s.substr(1, s.size() - 2);
  }
  size_t br = s.find('[');
  if (br != std::string::npos && br > 0) s = s.substr(0, br);
  size_t dot = s.rfind('.');
  if (dot != std::string::npos && dot > 0 && dot + 1 < s.size()) {
    std::string tag = s.substr(dot + 1);
    bool ok = std::isalpha(static_cast<unsigned char>(tag[0]));
    for (char c : tag) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '-');
    if (ok) {
      w.tag = tag;
      s = s.substr(0, dot);
    }
  }
  w.text = s;
  return w;
}

// Assigns each word to the token it lies in, walking both in order.
void alignWords(Linkage& l, const std::vector<std::string>& tokens) {
  size_t t = 0, used = 0;  // token, characters of it consumed
  for (size_t i = 1; i < l.words.size(); ++i) {
    std::string w = lower(l.words[i].text);
    if (w == "left-wall" || w == "right-wall") continue;
    size_t scan = t, scanUsed = used;
    bool found = false;
    for (int tries = 0; scan < tokens.size() && tries < 3; ++tries) {
      std::string tok = lower(tokens[scan]).substr(scanUsed);
      if (!w.empty() && tok.compare(0, w.size(), w) == 0) {
        l.words[i].token = int(scan);
        scanUsed += w.size();
        if (scanUsed >= tokens[scan].size()) {
          ++scan;
          scanUsed = 0;
        }
        t = scan;
        used = scanUsed;
        found = true;
        break;
      }
      ++scan;
      scanUsed = 0;
    }
    if (!found && t < tokens.size()) l.words[i].token = int(t);
  }
}
}  // namespace

Expected<std::shared_ptr<LinkParser>> LinkParser::open() {
  static std::once_flag once;
  std::call_once(once, [] { lg_error_set_handler(quietHandler, nullptr); });
  std::shared_ptr<LinkParser> p(new LinkParser());
  p->impl_ = std::make_unique<Impl>();
  p->impl_->dict = dictionary_create_lang("en");
  if (!p->impl_->dict)
    return Error{"", 0, "link-grammar", "English dictionary not found (Debian package link-grammar-dictionaries-en)"};
  return p;
}

LinkParser::~LinkParser() = default;

Linkage LinkParser::parse(const std::vector<std::string>& tokens,
                          const std::function<double(const Linkage&)>& preference, int maxLinkages) const {
  std::string text;
  for (const auto& t : tokens) text += (text.empty() ? "" : " ") + t;
  Linkage best;
  if (text.empty()) return best;
  Parse_Options opts = parse_options_create();
  parse_options_set_verbosity(opts, 0);
  parse_options_set_linkage_limit(opts, maxLinkages);
  parse_options_set_max_parse_time(opts, 2);
  parse_options_set_spell_guess(opts, 0);
  parse_options_set_display_morphology(opts, 0);
  Sentence sent = sentence_create(text.c_str(), impl_->dict);
  if (sent && sentence_split(sent, opts) == 0) {
    parse_options_set_min_null_count(opts, 0);
    parse_options_set_max_null_count(opts, 0);
    int n = sentence_parse(sent, opts);
    if (n <= 0) {
      parse_options_set_min_null_count(opts, 1);
      parse_options_set_max_null_count(opts, sentence_length(sent));
      n = sentence_parse(sent, opts);
    }
    double bestScore = 1e300;
    int nulls = sentence_null_count(sent);
    for (int i = 0; i < n && i < maxLinkages; ++i) {
      ::Linkage lk = linkage_create(i, sent, opts);
      if (!lk) continue;
      Linkage l;
      l.nullCount = nulls;
      l.cost = linkage_disjunct_cost(lk);
      for (int w = 0; w < int(linkage_get_num_words(lk)); ++w) l.words.push_back(splitWord(linkage_get_word(lk, w)));
      for (int k = 0; k < int(linkage_get_num_links(lk)); ++k)
        l.links.push_back(
            {linkage_get_link_label(lk, k), int(linkage_get_link_lword(lk, k)), int(linkage_get_link_rword(lk, k))});
      linkage_delete(lk);
      alignWords(l, tokens);
      double score = (preference ? preference(l) : 0.0) + 0.1 * l.cost + 0.001 * i;
      if (score < bestScore) {
        bestScore = score;
        best = std::move(l);
      }
    }
  }
  if (sent) sentence_delete(sent);
  parse_options_delete(opts);
  return best;
}

}  // namespace ms::nl
