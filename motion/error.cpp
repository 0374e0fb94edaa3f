#include "motion/error.h"

namespace ms {

std::string Error::str() const {
  std::string s;
  if (!file.empty()) s += file;
  if (line > 0) s += (s.empty() ? "line " : ":") + std::to_string(line);
  if (!s.empty()) s += ": ";
  if (!field.empty()) s += field + ": ";
  s += message;
  return s;
}

}  // namespace ms
