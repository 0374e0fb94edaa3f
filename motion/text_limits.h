// Limits checked on a file's text before a parser builds anything from it,
// so hostile input is refused in bounded memory and stack (docs/limits.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "motion/error.h"

namespace ms {

// Deepest nesting of [ ] and { } a JSON file of ours may have. Our own
// documents nest at most 9 deep (a saved motion's refined_for sketch).
constexpr int kMaxJsonDepth = 64;

// Scans JSON text (strings skipped, escapes honoured) without parsing it.
// Returns an Error naming `file` and the line where nesting first exceeds
// maxDepth; nullopt when the text stays within it. Malformed text is left
// for the parser to report.
std::optional<Error> checkJsonDepth(std::string_view text, const std::string& file, int maxDepth = kMaxJsonDepth);

}  // namespace ms
