// Whole-file reads and atomic writes (write to a temporary beside the
// target, flush, rename), so a crash never leaves a half-written file.
//
// Output paths: a symlink is followed to the file it names (that file is
// replaced, the link stays); a path naming anything but a regular file or
// nothing (a device such as /dev/full, a FIFO, a socket, a folder) is
// refused with an Error, and nothing is written.
#pragma once

#include <functional>
#include <limits>
#include <string>

#include "motion/error.h"

namespace ms {

// Reads a regular file (or a FIFO / device as a stream) whole. A file larger
// than maxBytes is refused before it is read, naming the limit.
Expected<std::string> readWholeFile(const std::string& path,
                                    long long maxBytes = std::numeric_limits<long long>::max());
// On failure returns an Error naming the path; the old file is untouched.
std::optional<Error> writeFileAtomic(const std::string& path, const std::string& data);
// For writers that take a file name (image libraries): `write` writes the
// temporary it is given; on success it is flushed and renamed over the
// target, on failure removed. Same target rules as writeFileAtomic.
std::optional<Error> writeFileAtomicWith(const std::string& path,
                                         const std::function<std::optional<Error>(const std::string& tmp)>& write);
// The file an output path will replace: symlinks followed (up to 40 links),
// checked to be a regular file or absent. Error when it is neither.
Expected<std::string> outputTarget(const std::string& path);
// File name without folders and without its last extension ("a/b/walk.bvh" -> "walk").
std::string fileStem(const std::string& path);

}  // namespace ms
