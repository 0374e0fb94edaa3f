#include "motion/text_limits.h"

namespace ms {

std::optional<Error> checkJsonDepth(std::string_view text, const std::string& file, int maxDepth) {
  int depth = 0, line = 1;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth)
        return Error{file, line, "",
                     "JSON nests deeper than " + std::to_string(maxDepth) + " levels (the limit; docs/limits.md)"};
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
    }
  }
  return std::nullopt;
}

}  // namespace ms
