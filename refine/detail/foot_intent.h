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

// One line judged over one contact run (what decided keptRuns / droppedRuns).
struct FootRunJudgement {
  int joint = -1, first = 0, last = 0;  // the run: its foot joint and frames
  int lineJoint = -1;                   // the joint the line is drawn on
  bool beyondSource = false;            // measured beyond the source's own path (else the drawn points)
  double travelPx = 0, spreadPx = 0, slackPx = 0, noisePx = 0;
  bool still = false;
};

struct FootIntent {
  FootContacts contacts;  // the source's contacts minus the runs a drawn line moves
  int keptRuns = 0;       // runs of a foot with a line, kept as plants
  int droppedRuns = 0;    // runs of a foot with a line, dropped (the foot follows the line)
  std::vector<FootRunJudgement> judgements;
};

// A foot "has a line" when a trajectory is drawn on its ankle or toe (either
// joint's line counts for both joints of that foot). For each contact run of
// such a foot joint: if every line of that foot is still over the run (the
// rule of options.drawnFootStillness, refine/refine.h "Foot policy": runStill
// below; a line on the foot's other joint gets half the ankle-to-toe length
// of slack, as the foot can pivot on a planted toe or heel), the run stays a
// plant and the line on that very joint is matched to its mean over the run
// at every frame of the run (one target for one plant); otherwise the run is
// dropped. Runs of feet without a line are kept unchanged. matched[t][f]:
// drawn point per target and frame (px), from matchTargets; changed in
// place. `sourceClip`: the source segment (foot lengths).
FootIntent resolveFootIntent(const FootContacts& source, const Clip& sourceClip, const JointRoles& roles,
                             const std::vector<TrajectoryTarget>& targets, std::vector<std::vector<Vec2>>& matched,
                             const SketchCamera& camera, const RefineOptions& options);

// How much a sequence of points moves over frames first..last (px); the
// policy measures a line's matched points less the source's projected path
// of the line's joint (what the line asks beyond the source's own motion).
struct RunMotion {
  double travel = 0;  // |displacement| of their least-squares straight-line fit in time, first to last frame
  double spread = 0;  // farthest point from their mean
};
RunMotion drawnRunMotion(const std::vector<Vec2>& points, int first, int last);

// Whether a line with that motion over a run (of its matched points less
// the source's path under LineNoise, of the matched points themselves under
// ConstantCm, as before), pen noise `noisePx` (detail/line_noise.h) and pivot
// slack `slackPx` is still:
//   LineNoise:  max(travel, spread) - slack <= floorCm * pxPerCm + noiseFactor * noisePx;
//   ConstantCm: spread - slack <= stationaryCm * pxPerCm.
bool runStill(const RunMotion& motion, double noisePx, double slackPx, double pxPerCm, const RefineOptions& options);

// A contact run over the whole segment touches frames 0 and n-1, whose poses
// posture adjustment fixed; when the foot stands more than `maxGapCm` apart
// (horizontally, file units) in those two poses of `ends`, one plant cannot
// hold at both ends (anchored at frame 0 it would jump at the last frame).
// Such a run is split: its middle third is released (the foot steps there)
// and each end keeps a plant of its own. Other runs are unchanged.
FootContacts releaseContradictedPlants(const FootContacts& contacts, const Clip& ends, double maxGapCm);

}  // namespace ms::refine_detail
