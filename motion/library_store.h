// Internal to ms_motion: what the two library stores (library_sqlite.cpp,
// library_pg.cpp) share with the import pipeline of library.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/bvh.h"
#include "motion/library.h"

namespace ms {

// One BVH file read, hashed and parsed by an import worker.
struct ParsedFile {
  std::string file;        // as found
  std::string sourcePath;  // absolute, stored
  std::uint64_t hash = 0;
  bool unchanged = false;
  bool nameClash = false;
  std::optional<BvhData> data;
  std::string error;
  std::vector<float> positions;  // FK, frames x joints x 3
  std::vector<std::string> labels;
};

// `p` absolute and normalised (symlinks resolved where they exist).
std::string absoluteLibraryPath(const std::string& p);
// A stored labels JSON array; [] for anything else.
std::vector<std::string> parseLabelsJson(const std::string& json);
// The message of a refused clip-name clash.
std::string clipNameClashMessage(const std::string& file, const std::string& storedFrom);
// A stored hierarchy (0 frames) parsed, or null when damaged.
std::shared_ptr<const Skeleton> skeletonFromHierarchy(const std::string& text);
// A stored clip decoded against its skeleton; nullopt when the blob does not fit.
std::optional<Clip> decodeClipBlob(const ClipRecord& r, std::shared_ptr<const Skeleton> sk, const std::string& blob);

}  // namespace ms
