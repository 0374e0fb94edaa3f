// BVH export layouts. `source` writes a clip on its own hierarchy (the one it
// was imported with: its OFFSETs, End Sites, channel order). `common` writes
// the layout every reader (Blender, MotionBuilder, three.js BVHLoader) takes
// the same way: six channels on each root (position, then the source's
// rotation order), three rotations on every other joint, root OFFSET zero and
// the other OFFSETs the bone vectors. A root with a single child whose
// translation moves (the Bandai Namco "joint_Root" above "Hips") is folded
// into that child, which becomes the root; a non-root joint's translation
// that varies over frames is written as its mean (the largest miss is
// reported).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "motion/clip.h"
#include "motion/error.h"

namespace ms {

enum class BvhLayout { source, common };
Expected<BvhLayout> bvhLayoutFromName(const std::string& name);  // "source" | "common"

// The clip on `own` (same joints and channels as the clip's skeleton, by
// Skeleton::hash) so its export keeps that hierarchy; the clip unchanged
// when `own` is null or does not match.
Clip withOwnHierarchy(const Clip& clip, std::shared_ptr<const Skeleton> own);

struct CommonLayoutResult {
  Clip clip;
  double maxTranslationMiss = 0;         // file units: largest distance from a varying joint translation to its mean
  std::vector<std::string> foldedRoots;  // names of roots folded into their child
};
// Same joint world positions as `clip` in every frame (within maxTranslationMiss).
CommonLayoutResult commonLayoutClip(const Clip& clip);

// Writes `clip` in `layout`, atomically (motion/file_io.h rules for the path).
std::optional<Error> saveBvhFileAs(const Clip& clip, const std::string& path, BvhLayout layout);

}  // namespace ms
