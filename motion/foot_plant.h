// The legs of a skeleton as two-bone chains, and which feet are planted at
// each frame of a clip (from the ankle's height and speed, as
// refine/foot_contact.h does for refinement).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "motion/two_bone_ik.h"

namespace ms {

// Legs: [0] left, [1] right; hip (upper), knee (middle), ankle (end).
// Arms likewise (shoulder, elbow, wrist); invalid chains where unmapped.
struct FootRig {
  std::array<TwoBoneChain, 2> legs;
  std::array<TwoBoneChain, 2> arms;
  // Limb i: legs 0, 1, then arms 2, 3.
  const TwoBoneChain& limb(int i) const { return i < 2 ? legs[i] : arms[i - 2]; }
};
constexpr int kLimbCount = 4;

// Empty when the roles lack a hip, knee or ankle.
std::optional<FootRig> footRig(const JointRoles& roles);

struct PlantOptions {
  double heightAboveLowest = 5.0;  // cm (file units) above the ankle's lowest height in the clip
  double maxSpeed = 30.0;          // cm per second of the ankle
};

// Per frame, two flags (left, right): frames x 2, 1 = planted.
std::vector<std::uint8_t> detectPlantedFeet(const Clip& clip, const FootRig& rig, const PlantOptions& options = {});

}  // namespace ms
