// INTERNAL to refine/: step 3 of refinement, the frames between the ends.
#pragma once

#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "refine/foot_contact.h"
#include "refine/refine.h"

namespace ms::refine_detail {

struct TrajectoryTarget {
  int joint = -1;                  // skeleton joint
  std::vector<Vec2> drawn;         // the drawn polyline, px
};

// Which joints the mid-frame solve moves: the limb joints above each
// trajectory joint and planted foot (not the torso: spine and above root),
// so a wrist line moves the arm and the body translation, not the back.
std::vector<char> midFrameActiveJoints(const Skeleton& s, const JointRoles& roles,
                                       const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts);

// Continuity-constrained refinement, all frames in one sparse problem;
// frames 0 and n-1 stay as they are. Returns Ceres iterations.
// `timing` (the source segment) fixes which drawn point each frame matches.
int solveContinuity(Clip& clip, const Clip& timing, const JointRoles& roles,
                    const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                    const SketchCamera& camera, const RefineOptions& options);

// The paper's baseline: direct positional IK of each frame on its own.
int solvePerFrame(Clip& clip, const Clip& timing, const JointRoles& roles,
                  const std::vector<TrajectoryTarget>& targets, const SketchCamera& camera,
                  const RefineOptions& options);

}  // namespace ms::refine_detail
