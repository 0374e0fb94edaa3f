// Foot contacts of a motion, from height and speed: a foot joint (ankle or
// toe) is planted at a frame when it is within `heightAboveLowest` of its
// lowest height in the clip and moves slower than `maxSpeed`.
#pragma once

#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"

namespace ms {

struct FootContactOptions {
  double heightAboveLowest = 5.0;  // file units (cm)
  double maxSpeed = 30.0;          // file units per second
};

struct FootContacts {
  std::vector<int> joints;                // skeleton joints checked (ankles, toes)
  std::vector<std::vector<char>> planted;  // [joint index][frame]
};

FootContacts detectFootContacts(const Clip& clip, const JointRoles& roles, const FootContactOptions& options = {});

// Mean horizontal (XZ) slide per frame of the feet over consecutive frames
// both planted in `contacts` (usually those of the source), file units.
double footSkate(const Clip& clip, const FootContacts& contacts);

}  // namespace ms
