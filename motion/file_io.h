// Whole-file reads and atomic writes (write to a temporary beside the
// target, flush, rename), so a crash never leaves a half-written file.
#pragma once

#include <string>

#include "motion/error.h"

namespace ms {

Expected<std::string> readWholeFile(const std::string& path);
// On failure returns an Error naming the path; the old file is untouched.
std::optional<Error> writeFileAtomic(const std::string& path, const std::string& data);
// File name without folders and without its last extension ("a/b/walk.bvh" -> "walk").
std::string fileStem(const std::string& path);

}  // namespace ms
