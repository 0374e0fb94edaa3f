// INTERNAL to refine/: the foot intent policy (refine/refine.h, "Foot
// policy"): which source contact runs stay plants when the sketch has a line
// on that foot, and the one drawn target a kept plant is matched to.
#pragma once

#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "motion/math.h"
#include "recon/camera.h"
#include "refine/detail/trajectory_solve.h"
#include "refine/foot_contact.h"

namespace ms::refine_detail {

struct FootIntent {
  FootContacts contacts;  // the source's contacts minus the runs a drawn line moves
  int keptRuns = 0;       // runs of a foot with a line, kept as plants
  int droppedRuns = 0;    // runs of a foot with a line, dropped (the foot follows the line)
};

// A foot "has a line" when a trajectory is drawn on its ankle or toe (either
// joint's line counts for both joints of that foot). For each contact run of
// such a foot joint: if every line of that foot is stationary over the run
// (each matched drawn point within `stationaryCm` * camera.scale px of the
// run's mean; a line on the foot's other joint gets half the ankle-to-toe
// length of slack more, as the foot can pivot on a planted toe or heel),
// the run stays a plant and the line on that very joint is
// matched to its mean over the run at every frame of the run (one target for
// one plant); otherwise the run is dropped. Runs of feet without a line are
// kept unchanged. matched[t][f]: drawn point per target and frame (px),
// from matchTargets; changed in place. `sourceClip`: the source segment (foot lengths).
FootIntent resolveFootIntent(const FootContacts& source, const Clip& sourceClip, const JointRoles& roles,
                             const std::vector<TrajectoryTarget>& targets, std::vector<std::vector<Vec2>>& matched,
                             const SketchCamera& camera, double stationaryCm);

// A contact run over the whole segment touches frames 0 and n-1, whose poses
// posture adjustment fixed; when the foot stands more than `maxGapCm` apart
// (horizontally, file units) in those two poses of `ends`, one plant cannot
// hold at both ends (anchored at frame 0 it would jump at the last frame).
// Such a run is split: its middle third is released (the foot steps there)
// and each end keeps a plant of its own. Other runs are unchanged.
FootContacts releaseContradictedPlants(const FootContacts& contacts, const Clip& ends, double maxGapCm);

}  // namespace ms::refine_detail
