// Which skeleton a take is written on: the standard Bandai Namco hierarchy
// (docs/CONTRACTS.md), taken from the library when it has one, else from a
// BVH under the shared data folder, else a built-in copy of that hierarchy,
// so the puppet works without any data.
#pragma once

#include <memory>
#include <string>

#include "motion/skeleton.h"

namespace ms::puppet {

// The Bandai Namco hierarchy (22 joints, 6 channels each, Z X Y rotations,
// 5 end sites), offsets in cm as in ../shared/data/bandai-namco-1.
std::shared_ptr<const Skeleton> builtinBandaiSkeleton();

struct SkeletonSource {
  std::shared_ptr<const Skeleton> skeleton;
  std::string from;  // "library", the BVH path, or "built-in"
};
// dbPath: a library file (not created when absent; may be empty). sharedDir:
// a folder searched recursively for *.bvh (may be empty). The first skeleton
// with the Bandai Namco joints wins.
SkeletonSource findPuppetSkeleton(const std::string& dbPath, const std::string& sharedDir);
// $MS_SHARED_DIR, else the build's ../shared/data.
std::string defaultSharedDataDir();

}  // namespace ms::puppet
