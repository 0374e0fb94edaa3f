#include "nl/tokens.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

namespace ms::nl {

namespace {
std::string lowerOf(const std::string& s) {
  std::string r = s;
  for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

bool wordChar(unsigned char c) { return std::isalnum(c) || c == '\'' || c == '-' || c >= 0x80; }

std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::istringstream in(lowerOf(name));
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

void tokenize(Sentence& s) {
  const std::string& t = s.text;
  size_t i = 0;
  while (i < t.size()) {
    unsigned char c = static_cast<unsigned char>(t[i]);
    if (wordChar(c) && c != '\'' && c != '-') {
      size_t j = i;
      while (j < t.size() && wordChar(static_cast<unsigned char>(t[j]))) ++j;
      while (j > i && (t[j - 1] == '\'' || t[j - 1] == '-')) --j;
      Token k;
      k.text = t.substr(i, j - i);
      k.lower = lowerOf(k.text);
      if (k.lower.size() > 2 && (k.lower.ends_with("'s") || k.lower.ends_with("’s")))
        k.lower = k.lower.substr(0, k.lower.size() - 2);
      k.charBegin = s.charBegin + int(i);
      k.charEnd = s.charBegin + int(j);
      s.tokens.push_back(std::move(k));
      i = j;
    } else if (c == ',' || c == ';' || c == ':') {
      Token k;
      k.text = k.lower = std::string(1, char(c));
      k.punctuation = true;
      k.charBegin = s.charBegin + int(i);
      k.charEnd = k.charBegin + 1;
      s.tokens.push_back(std::move(k));
      ++i;
    } else {
      ++i;
    }
  }
}
}  // namespace

std::vector<Sentence> splitSentences(const std::string& text) {
  std::vector<Sentence> out;
  size_t start = 0;
  auto flush = [&](size_t end) {
    size_t b = start, e = end;
    while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
    if (e > b) {
      Sentence s;
      s.text = text.substr(b, e - b);
      s.charBegin = int(b);
      s.charEnd = int(e);
      tokenize(s);
      if (!s.tokens.empty()) out.push_back(std::move(s));
    }
    start = end + 1;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    bool decimal = c == '.' && i > 0 && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i - 1])) &&
                   std::isdigit(static_cast<unsigned char>(text[i + 1]));
    if ((c == '.' && !decimal) || c == '!' || c == '?' || c == '\n') {
      // Keep the mark inside the sentence text (end = i + 1) but split after it.
      flush(c == '\n' ? i : i + 1);
      start = i + 1;
    }
  }
  flush(text.size());
  return out;
}

std::vector<Entity> sceneEntities(const Scene& scene) {
  std::vector<Entity> out;
  for (const auto& c : scene.characters) out.push_back({c.name, true, c.gender});
  for (const auto& o : scene.objects) out.push_back({o.name, false, ""});
  return out;
}

void markEntities(Sentence& s, const std::vector<Entity>& entities) {
  std::vector<std::pair<std::vector<std::string>, int>> names;
  std::map<std::string, std::vector<int>> byHead;
  for (size_t e = 0; e < entities.size(); ++e) {
    auto w = words(entities[e].name);
    if (w.empty()) continue;
    if (!entities[e].character && w.size() > 1) byHead[w.back()].push_back(int(e));
    names.emplace_back(std::move(w), int(e));
  }
  std::stable_sort(names.begin(), names.end(),
                   [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  auto& tk = s.tokens;
  for (size_t i = 0; i < tk.size(); ++i) {
    if (tk[i].entity >= 0 || tk[i].punctuation) continue;
    for (const auto& [w, e] : names) {
      if (i + w.size() > tk.size()) continue;
      bool match = true;
      for (size_t k = 0; k < w.size() && match; ++k) match = tk[i + k].entity < 0 && tk[i + k].lower == w[k];
      if (!match) continue;
      for (size_t k = 0; k < w.size(); ++k) tk[i + k].entity = e;
      tk[i + w.size() - 1].entityHead = true;
      i += w.size() - 1;
      break;
    }
  }
  // "the bottle" for "red bottle": the last word alone, where one object has it.
  for (size_t i = 0; i < tk.size(); ++i) {
    if (tk[i].entity >= 0) continue;
    auto it = byHead.find(tk[i].lower);
    if (it == byHead.end() || it->second.size() != 1) continue;
    tk[i].entity = it->second.front();
    tk[i].entityHead = true;
  }
}

}  // namespace ms::nl
