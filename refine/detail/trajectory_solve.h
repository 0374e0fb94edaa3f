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
  std::vector<Vec2> drawn;         // the drawn polyline, px, oriented (orientedSketchLine, refine/trajectory.h)
  std::vector<double> kept;        // empty, or per frame the kept arc length along `drawn` (NaN: timed anew;
                                   // refine/line_timing.h)
};

// Which joints the mid-frame solve moves: the canonical limb joints above
// each trajectory joint and planted foot (1), and with `freeTorso`, for a
// line on an arm or the head, the spine, chest and clavicle above it
// (kTorsoJoint: its posture prior is weights.torsoPostureScale heavier, so
// the back moves only where the arm cannot reach). With `torsoLines`
// (RefineOptions::freeTorsoForTorsoLines), a line on the torso itself frees
// what moves it: on a shoulder or the neck, the clavicle, chest and spine
// below it; on the chest (spine role), the spine joints below it; on a hip,
// the root rotation (the pelvis turns) -- all kTorsoJoint. Without it such
// a line has only the body translation, shared with every other line. The
// root rotation is free only for a hip line.
constexpr char kTorsoJoint = 2;
std::vector<char> midFrameActiveJoints(const Skeleton& s, const JointRoles& roles,
                                       const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                                       bool freeTorso, bool torsoLines = false);
// Where the root rotation is active (a hip line), the root's child towards
// the chest, which counter-rotates so the upper body keeps its world
// orientation while the pelvis turns (buildChain's counterChild,
// applyFrameDeltas); else -1.
int pelvisCounterChild(const Skeleton& s, const JointRoles& roles, const std::vector<char>& active);

// Continuity-constrained refinement, all frames in one sparse problem;
// frames 0 and n-1 stay as they are. Returns Ceres iterations.
// `timing` (the source segment) fixes which drawn point each frame matches.
int solveContinuity(Clip& clip, const Clip& timing, const JointRoles& roles,
                    const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                    const SketchCamera& camera, const RefineOptions& options);

// Continuity-constrained refinement on a smooth low-dimensional displacement
// (detail/displacement_spline.h): per-joint rotation deltas and the body
// translation delta are cubic B-splines with a control every
// options.splineSpacingFrames frames; trajectory, depth and plant residuals
// at every frame (detail/spline_solve.cpp). Frames 0 and n-1 stay as they
// are.
// `cancelRequested` (RefineCall): asked before each iteration; the solve
// stops where it is once it answers true.
TrajectorySolveReport solveContinuitySpline(Clip& clip, const Clip& timing, const JointRoles& roles,
                                            const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                                            const SketchCamera& camera, const RefineOptions& options,
                                            const std::function<bool()>& cancelRequested = {});

// The paper's baseline: direct positional IK of each frame on its own.
int solvePerFrame(Clip& clip, const Clip& timing, const JointRoles& roles,
                  const std::vector<TrajectoryTarget>& targets, const SketchCamera& camera,
                  const RefineOptions& options);

// ---- helpers shared by the solves ----

struct FrameDeltas;
struct Chain;

// Parameter blocks of a chain cost: the translation delta, then the chain's
// active joints' rotation deltas.
std::vector<double*> chainBlocks(FrameDeltas& d, const Chain& c);
// Clamps every active rotation delta to [-limit, limit] per axis.
void clampRotations(FrameDeltas& d, const std::vector<char>& active, double limit);
// Drawn point matched to each frame by the timing clip's projected path.
// (options.lineTiming, refine/line_timing.h).
std::vector<std::vector<Vec2>> matchTargets(const Clip& timing, const JointRoles& roles,
                                            const std::vector<TrajectoryTarget>& targets, const SketchCamera& camera,
                                            const LineTimingOptions& lineTiming);
// The contacts a continuity solve plants: none without options.plantFeet,
// else the source's under the foot intent policy (detail/foot_intent.h,
// options.drawnFeetOverridePlants), which may also set a kept plant's frames
// of `matched` to one drawn point.
FootContacts footPolicy(const FootContacts& source, const Clip& timing, const JointRoles& roles,
                        const std::vector<TrajectoryTarget>& targets, std::vector<std::vector<Vec2>>& matched,
                        const SketchCamera& camera, const RefineOptions& options);
// `feet` with every whole-segment plant the adjusted end poses of `ends`
// contradict split in two (options.endPlantGapCm; detail/foot_intent.h).
FootContacts endConsistentPlants(const FootContacts& feet, const Clip& ends, const RefineOptions& options);
// Canonical joints moved by the active joints or the body translation (they
// carry the depth term).
std::vector<int> trackedJoints(const Skeleton& s, const JointRoles& roles, const std::vector<char>& active);

// One contact run of one foot joint: frames first..last planted.
struct ContactRun {
  int foot = -1;            // index into FootContacts::joints
  int first = 0, last = 0;  // frames, inclusive
  bool touchesEnd = false;  // includes frame 0 or n-1 (whose pose is fixed)
  int anchorFrame = 0;      // the end frame it touches, else its middle frame
  Vec3 plant;               // the foot's position at anchorFrame in `positions`
  Vec3 lastPlant;           // a run over the whole segment: the foot's position at its last frame
};
// positions[f][joint]: world joint positions of the reference motion.
std::vector<ContactRun> contactRuns(const FootContacts& feet, const std::vector<std::vector<Vec3>>& positions);
// Where the run holds the foot at `frame`: its plant, except over a run of
// the whole segment, whose two end poses (fixed by posture adjustment) may
// put the foot a little apart (up to RefineOptions::endPlantGapCm; farther
// runs are split, detail/foot_intent.h). That run moves from the first end's
// position to the last's by a smoothstep over the run, instead of holding
// the first and meeting the last in one frame (a pop of up to 2 cm, and the
// jitter of it).
Vec3 runPlantAt(const ContactRun& run, int frame);

}  // namespace ms::refine_detail
