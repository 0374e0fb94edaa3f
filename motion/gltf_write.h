// A clip on its skeleton as glTF 2.0: one node per joint in the skeleton's
// hierarchy (node i = joint i, named like the joint; the rest pose of frame
// 0 as each node's TRS), one scene with the root joints, and one animation
// with a LINEAR rotation sampler per joint and a LINEAR translation sampler
// per joint with position channels (the root), keyed at t = f * frameTime.
// No mesh or skin: importers show the joint hierarchy (Blender: empties).
// Positions are written in metres (glTF's unit): file units times
// `metresPerUnit` (0.01 for the centimetres of Bandai Namco).
#pragma once

#include <optional>
#include <string>

#include "motion/clip.h"
#include "motion/error.h"

namespace ms {

struct GltfWriteOptions {
  double metresPerUnit = 0.01;
};

// The .gltf text (JSON with the buffer embedded as a base64 data URI), or the
// .glb bytes when `binary`.
Expected<std::string> gltfFromClip(const Clip& clip, bool binary, const GltfWriteOptions& options = {});

// Writes `path` atomically (motion/file_io.h): binary glTF when the path ends
// in ".glb", else text glTF. Errors name the path.
std::optional<Error> saveGltfFile(const Clip& clip, const std::string& path, const GltfWriteOptions& options = {});

// True for paths ending in ".gltf" or ".glb" (any case).
bool isGltfPath(const std::string& path);

}  // namespace ms
