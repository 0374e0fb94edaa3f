// BVH (Biovision hierarchy) reading and writing.
//
// Accepted: any channel order, 0..6 distinct channels on any joint, several
// roots, End Site, tabs / CRLF / odd spacing, joint names with spaces,
// Frame Time in any decimal float syntax. One frame per line.
// Position channels on a joint replace its OFFSET (the convention of the
// Bandai Namco and CMU exports). Rejected with a typed Error naming file,
// line and what was expected: truncated files, wrong value counts, unknown
// or repeated channels, non-numeric, NaN or infinite values, negative or
// absurd frame counts, duplicate joint names, more than kMaxBvhJoints joints.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/skeleton.h"

namespace ms {

// Limits (docs/limits.md): beyond them a file is refused from its header,
// before its frames are read, so memory stays bounded.
constexpr int kMaxBvhJoints = 10000;
constexpr long long kMaxBvhFrames = 200'000;        // 55 min at 60 fps
constexpr long long kMaxBvhValues = 20'000'000;     // frames x channels: 160 MB as doubles
constexpr long long kMaxBvhFileBytes = 640ll << 20;  // text; 32 bytes per value at the value limit

struct BvhData {
  std::shared_ptr<Skeleton> skeleton;
  double frameTime = 0;  // seconds
  int frameCount = 0;
  std::vector<double> channels;  // frameCount x skeleton->channelCount(), file units / degrees
};

// `fileName` is used only in error messages.
Expected<BvhData> parseBvh(std::string_view text, const std::string& fileName);
// The file's text, refused early (from its header, or its size) when it is
// beyond the limits above.
Expected<std::string> readBvhText(const std::string& path);
Expected<BvhData> readBvhFile(const std::string& path);
// Reads a BVH file into a clip named after the file stem.
Expected<Clip> loadBvhClip(const std::string& path);

std::string writeBvh(const Skeleton& skeleton, double frameTime, int frameCount, const std::vector<double>& channels);
std::string writeBvh(const Clip& clip);
// Atomic write of a clip as BVH.
std::optional<Error> saveBvhFile(const Clip& clip, const std::string& path);

}  // namespace ms
