// Skeleton: joint hierarchy with rest offsets and the BVH channel layout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motion/math.h"

namespace ms {

enum class Channel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

const char* channelName(Channel c);
inline bool isRotation(Channel c) { return c >= Channel::Xrotation; }
inline int channelAxis(Channel c) { return static_cast<int>(c) % 3; }  // 0=X 1=Y 2=Z

struct Joint {
  std::string name;
  int parent = -1;                // index of the parent joint; -1 for a root; parents come first
  Vec3 offset;                    // rest offset from the parent, file units (cm for Bandai Namco)
  std::vector<Channel> channels;  // in file order; 0, 3 or 6 entries (other counts allowed)
  bool hasEndSite = false;
  Vec3 endSite;  // End Site offset when hasEndSite
};

struct Skeleton {
  std::vector<Joint> joints;  // parents before children

  int jointCount() const { return static_cast<int>(joints.size()); }
  // -1 if absent.
  int find(const std::string& name) const;
  // Total number of channels per frame.
  int channelCount() const;
  // Index of a joint's first channel within a frame's channel vector.
  std::vector<int> channelOffsets() const;
  // True if joint j has position channels (they replace its rest offset).
  bool hasPositionChannels(int j) const;
  // Content hash of the hierarchy (names, parents, channels, and offsets
  // except those that position channels replace): equal hashes = same motion space.
  std::uint64_t hash() const;
};

// Rest pose (all rotations identity, translations = offsets) world positions, #joints.
std::vector<Vec3> restPositions(const Skeleton& s);

}  // namespace ms
