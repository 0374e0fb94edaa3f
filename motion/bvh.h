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

constexpr int kMaxBvhJoints = 10000;
constexpr long long kMaxBvhFrames = 50'000'000;

struct BvhData {
  std::shared_ptr<Skeleton> skeleton;
  double frameTime = 0;  // seconds
  int frameCount = 0;
  std::vector<double> channels;  // frameCount x skeleton->channelCount(), file units / degrees
};

// `fileName` is used only in error messages.
Expected<BvhData> parseBvh(std::string_view text, const std::string& fileName);
Expected<BvhData> readBvhFile(const std::string& path);
// Reads a BVH file into a clip named after the file stem.
Expected<Clip> loadBvhClip(const std::string& path);

std::string writeBvh(const Skeleton& skeleton, double frameTime, int frameCount, const std::vector<double>& channels);
std::string writeBvh(const Clip& clip);
// Atomic write of a clip as BVH.
std::optional<Error> saveBvhFile(const Clip& clip, const std::string& path);

}  // namespace ms
