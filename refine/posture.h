// Posture adjustment of one frame to a sketched figure (paper 001, section 5,
// Figure 7): Delta_posture = w1 |theta - theta'| + w2 |alpha - alpha'|
// + w3 |S1/S2 - 1| over the limbs, where theta/alpha are the projected angles
// of a limb's proximal/distal bone and theta'/alpha' the sketched ones, and
// S1, S2 the distal/proximal length ratio projected and sketched. Angles of
// the torso and head bones enter with w1. The paper's term fixes only shape,
// not where the figure stands, so a positional term (projected joint vs
// sketched joint, px) is added with `joint` (0 gives the paper's term alone),
// and a small prior keeps the pose near the source where the 2D sketch
// leaves depth open. Solved with Ceres over local joint rotations and the
// root translation; bone lengths are unchanged.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "sketch/document.h"
#include "sketch/figure_reading.h"

namespace ms {

// What of a drawn figure the adjusted pose must meet.
//   Proportions (default): per drawn bone, its 2D direction and its
//     foreshortening against the drawing's T-pose (sketch/figure_reading.h),
//     each within the drawing's own imprecision (refine/metrics.h
//     boneTolerance; a dead zone, so the pose changes only as much as the
//     drawing asks), plus where the root stands (met across the view and in
//     depth, the body keeping its height); feet held
//     on the floor, no joint below it. The artist's proportions cancel: no
//     knee bends and no spine leans to meet a drawn length.
//   Positions: the drawn joint positions (`joint`) with the paper's terms,
//     the camera grown where a bone cannot reach (the previous default).
//   Paper: the paper's Delta_posture alone (angles and limb ratio, no joint
//     positions).
enum class FigureReading { Proportions, Positions, Paper };
const char* figureReadingName(FigureReading r);  // "proportions", "positions", "paper"
std::optional<FigureReading> figureReadingFromName(const std::string& name);

struct PostureOptions {
  FigureReading reading = FigureReading::Proportions;
  // Proportions: weights per radian of direction and per unit of
  // foreshortening beyond the tolerance, per cm of a held foot's height
  // change and of a joint below the floor.
  double drawnDirection = 20.0;
  double drawnForeshortening = 20.0;
  double drawnFootHold = 5.0;
  double belowFloor = 10.0;
  double drawnPrior = 2.0;  // Proportions: per radian of a joint's rotation change and per square root of the
                            // stick-figure bones it turns (a turn of the whole body costs more than a wrist's)
  double bodyHeight = 2.0;  // Proportions: per cm of the body's height change (the root's drawn place is met
                            // across the view and in depth; the feet decide the height)
  double angleProximal = 20.0;  // w1, per radian (upper arm, thigh; torso, neck)
  double angleDistal = 20.0;    // w2, per radian (forearm, shin)
  double ratio = 5.0;           // w3, per unit of S1/S2 - 1
  double joint = 1.0;           // per pixel of projected joint error
  double prior = 1.0;           // per radian of rotation change
  double rootShift = 0.01;      // per cm of root translation change
  double jointLimitDegrees = 45;  // per-axis box bound on each rotation change
  // Adaptive joint limits: when the solve ends farther than
  // adaptiveLimitAbovePx (RMS) from the figure with rotations on their
  // bound, only those axes get adaptiveLimitStepDegrees more room, up to
  // adaptiveLimitMaxDegrees from the source pose, and the solve goes on from
  // where it stopped (at most adaptiveLimitRounds times). A source elbow
  // bent 90 degrees cannot otherwise straighten to a drawn straight arm.
  // adaptiveLimitMaxDegrees <= jointLimitDegrees keeps the fixed box.
  double adaptiveLimitAbovePx = 1.0;
  double adaptiveLimitStepDegrees = 30;
  double adaptiveLimitMaxDegrees = 120;
  int adaptiveLimitRounds = 2;
  // Elbows and knees bend only to the side the source bends them (a hinge
  // does not bend backwards through straight): per unit of the sine of a
  // backwards bend. Joints the source bends by less than hingeMinBendDegrees
  // have no side to keep. 0 leaves the side free.
  double hingeSide = 200;
  double hingeMinBendDegrees = 10;
  int maxIterations = 30;
  double functionTolerance = 1e-7;  // Ceres: stop when a step lowers the cost by less than this fraction
  // Per cm of height change of a foot joint held on the floor (FootHold
  // below). The 2D figure leaves the body's depth open; a held foot fixes it
  // at the floor, so the adjusted end pose does not sink through the ground
  // while it moves to match the figure. 0 ignores the holds.
  double footHeight = 0.0;
  // How the same objective is evaluated. true (default): one Ceres residual
  // block per chain to a deepest sketched joint (wrist, toe, head), holding
  // the position, bone angle and limb ratio terms of the sketched joints on
  // it (one forward kinematics and one autodiff pass per chain). false: one
  // block per term, each on its own chain, as the paper lists them. Both
  // give the same sum of squares (bench_refine --posture-fused 0|1).
  bool fusedChains = true;
};

// A foot joint planted in the source at the adjusted frame: its world
// height (file units, Y up) should stay `height`.
struct FootHold {
  int joint = -1;  // skeleton joint (ankle or toe)
  double height = 0;
};

struct PostureReport {
  double errorBeforePx = 0, errorAfterPx = 0;  // RMS projected joint error
  int iterations = 0;
  int limitRounds = 0;              // solves with widened limits (PostureOptions::adaptiveLimit*)
  double widestLimitDegrees = 0;    // the widest per-axis bound of any solved rotation at the end
  int residualBlocks = 0;           // of the problem solved
  double lastSolveMs = 0;           // the last Ceres solve's time
};

// What the Proportions reading needs besides the figure: the drawing's
// T-pose (without it the figure is read by Positions), its imprecision and
// the floor's height (file units, Y up; NaN: no floor).
struct PostureDrawing {
  const Figure* tpose = nullptr;
  DrawingImprecision imprecision;
  double floorHeight = std::numeric_limits<double>::quiet_NaN();
};

// Adjusts frame `frame` of `clip` in place (rotations of the joints above
// the sketched joints, and the root translation) so its projection under
// `camera` matches `figure`. Joints absent from the figure are ignored.
PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                            const SketchCamera& camera, const PostureOptions& options = {});
// The same with feet held on the floor (options.footHeight, per hold).
PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                            const SketchCamera& camera, const PostureOptions& options,
                            const std::vector<FootHold>& holds);
// The same read as options.reading says, with the drawing's T-pose and floor.
PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                            const SketchCamera& camera, const PostureOptions& options,
                            const std::vector<FootHold>& holds, const PostureDrawing& drawing);

}  // namespace ms
