// Sketch-based motion refinement (paper 001, section 5): make a retrieved
// motion segment's projection agree with the sketch.
//
//   0. the segment's cleanup low-pass (RefineOptions::sourceLowPassHz, 6 Hz;
//      not in the paper, 0 turns it off);
//   1. posture adjustment of the first and last frames to the initial and
//      closing figures (refine/posture.h);
//   2. blending those end changes through the segment (refine/blend.h);
//   3. trajectory refinement of the frames in between against the drawn
//      trajectory lines (refine/trajectory.h), one of
//        - RefineMethod::Continuity (default, "continuity"): Delta_motion =
//          w1 Diff(TD) + w2 Delta_posture + w3 Diff(Z) + w4 Diff(V) plus
//          planted feet, solved for a smooth low-dimensional displacement:
//          every joint's rotation delta (and the body translation delta) is
//          a cubic B-spline with a control every `splineSpacingFrames`
//          frames on average, its knots closer where the drawn lines ask for
//          a fast-changing correction (`splineAdaptiveKnots`), evaluated at
//          every frame, with trajectory, depth and plant residuals at every
//          frame (refine/detail/displacement_spline.h);
//        - RefineMethod::ContinuityFrames ("continuity-frames"): the same
//          terms with every frame's every joint a free unknown (one sparse
//          Ceres problem over all frames; the previous default);
//        - RefineMethod::PaperPerFrame ("paper-perframe"): the direct
//          per-frame positional IK the paper shows flickering (its Figure 8 B),
//          kept as the baseline.
//
// Foot policy (Continuity and ContinuityFrames, `plantFeet`; how and why in
// docs/refine.md): a foot joint (ankle, toe) planted in the source
// (refine/foot_contact.h) is held still over each contact run at one plant
// position, a free 3D unknown per run with `movablePlants` (pulled toward the
// source's plant by weights.plantPriorHorizontal / plantPriorVertical), else
// the source's. A run touching frame 0 or n-1 keeps that end frame's
// position; a whole-segment run whose adjusted end poses put the foot more
// than `endPlantGapCm` apart is split, its middle third released
// (detail/foot_intent.h). With `drawnFeetOverridePlants`, a foot with a line
// on its ankle or toe keeps a run only where that line is still over it
// (`drawnFootStillness`); elsewhere the foot follows the line. Metrics:
// footSkateCm counts every source contact, keptPlantSkateCm only the kept ones.
//
// Units: canvas pixels (x right, y down) in 2D, the clip's file units (cm for
// Bandai Namco) in 3D, radians for rotation deltas. Only joint rotations and
// the root translation change: bone lengths are those of the source.
//
// Joint limits: every rotation may move, per axis of its local rotation
// vector, at most `jointLimitDegrees` from the source pose in the end posture
// adjustment and at most that again from the blended motion in trajectory
// refinement (box bounds; a penalty plus a final clamp in the all-frames
// solve). Posture adjustment may widen an axis the figure presses on, up to
// PostureOptions::adaptiveLimitMaxDegrees (refine/posture.h).
#pragma once

#include <functional>

#include <optional>
#include <string>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "refine/blend.h"
#include "refine/foot_contact.h"
#include "refine/line_timing.h"
#include "refine/metrics.h"
#include "refine/posture.h"
#include "sketch/document.h"

namespace ms {

enum class RefineMethod { Continuity, PaperPerFrame, ContinuityFrames };
// When a drawn foot line counts as still over a contact run (foot policy above).
enum class FootStillnessRule { LineNoise, ConstantCm };
const char* refineMethodName(RefineMethod m);  // "continuity", "paper-perframe", "continuity-frames"
Expected<RefineMethod> refineMethodFromName(const std::string& name);

// Weights of Delta_motion for the frames between the ends. Residual units:
// TD in px, depth in cm, velocity change in rad/frame^2 (second difference
// of a joint's rotation delta) and cm/frame^2 (body translation), posture in
// rad, plant in cm.
struct TrajectoryWeights {
  double trajectory = 1.0;   // w1, Diff(TD): projected joint vs drawn line point
  double posture = 1.0;      // w2, Delta_posture: rotation delta from the blended pose
  double depth = 0.1;        // w3, Diff(Z): view depth vs the blended motion
  double velocity = 200.0;   // w4, Diff(V): velocity change vs the blended motion
  double translationVelocityScale = 0.1;  // w4 factor for the body translation (per cm, not rad)
  double rootShift = 0.05;   // prior on the body translation delta
  double torsoPostureScale = 4.0;  // w2 factor for spine, chest and clavicle (RefineOptions::freeTorsoForArmLines)
  double torsoVelocityScale = 1.0;  // w4 factor for spine, chest and clavicle (Continuity)
  double footPlant = 6.0;    // planted foot vs its plant position (continuity-frames)
  double footPlantSpline = 10.0;  // the same in the spline solve (Continuity): its smooth displacement
                                  // cannot absorb per-frame corrections, so the plant needs more weight
  double plantPriorHorizontal = 0.3;  // movable plant vs the source's, across the floor (per cm)
  double plantPriorVertical = 3.0;    // movable plant vs the source's, in height (per cm)
};

struct RefineOptions {
  RefineMethod method = RefineMethod::Continuity;
  PostureOptions posture;
  // How the end changes are blended through the segment (refine/blend.h),
  // every method; Local is the previous blend (docs/refine.md compares them).
  BlendSpace blendSpace = BlendSpace::Character;
  // The retrieved segment is cleaned up by a low-pass filter before every
  // method (motion/clip_ops.h, lowPassClip: a Gaussian falling to 1/sqrt(2)
  // at this frequency), Hz; 0 = the capture as it is (the paper). Foot
  // contacts, the lines' timing and the metrics are the capture's as given
  // (docs/refine.md, "cleanup").
  double sourceLowPassHz = 6.0;
  TrajectoryWeights weights;
  double jointLimitDegrees = 60;  // per-axis bound of a rotation delta (see above)
  bool freeTorsoForArmLines = true;  // a line on an arm or the head also frees spine, chest, clavicle
                                     // (heavier prior: weights.torsoPostureScale); every method
  bool freeTorsoForTorsoLines = true;  // a line on a shoulder, the neck or the chest frees the clavicle, chest
                                       // and spine below it, a line on a hip the pelvis's rotation (the same
                                       // heavier prior; detail/trajectory_solve.h); every method. Without it
                                       // a torso line moves only the body translation.
  bool plantFeet = true;          // Continuity and ContinuityFrames
  bool movablePlants = true;      // foot policy (above); false pins plants to the source
  bool drawnFeetOverridePlants = true;  // foot policy (above): a foot line drawn moving drops the plant
  FootStillnessRule drawnFootStillness = FootStillnessRule::LineNoise;  // when a foot line is still over a run
  double drawnFootStationaryCm = 4.0;   // ConstantCm: every matched point within this (cm at the sketch's
                                        // scale) of the run's mean (the previous rule)
  double drawnFootNoiseFactor = 4.0;    // LineNoise: the run's drawn travel and spread within
  double drawnFootFloorCm = 1.0;        // floor (cm at the sketch's scale) + factor x the line's pen noise (px)
  double endPlantGapCm = 2.0;  // a plant over the whole segment whose adjusted end poses put the foot
                               // farther apart than this (cm) is split, its middle third released
                               // (detail/foot_intent.h, releaseContradictedPlants); <= 0 never splits
  FootContactOptions contacts;
  int maxIterations = 10;         // Ceres iterations of the ContinuityFrames solve
  double splineSpacingFrames = 3;  // Continuity: frames between displacement controls (on average, see below)
  double splineAdaptiveKnots = 0.5;  // Continuity: > 0 places the same number of knots closer where the lines'
                                     // needed correction changes fast, 0 = uniform (detail/displacement_spline.h;
                                     // the density is 1 + this * the residual speed over its mean)
  double splineLineTolerancePx = 5;  // Continuity: a line left farther than this (RMS, px) from the drawing
  int splineLineRounds = 2;          // gets twice the weight and the solve goes on, at most this many rounds
                                     // (0 = the weights as set; detail/spline_solve.cpp)
  LineTimingOptions lineTiming;   // every method: which drawn point each frame is pulled to (refine/line_timing.h)
  int splineMaxIterations = 25;   // Continuity: Levenberg-Marquardt iterations (most cases stop earlier, by tolerance)
  double splineTolerance = 5e-3;  // Continuity: stop when a step lowers the cost by less than this fraction
  bool splineStepLength = true;  // Continuity: shorten a step that overshoots to the least of the cost's
                                 // parabola along it (false = full steps, the previous solve)
  bool splineReferenceSolver = false;  // Continuity: the previous linear algebra and autodiff Jacobians (same
                                       // objective and steps, slower; detail/spline_solve.cpp): the tests check
                                       // the fast path against it, bench_refine --reference-solver 1 times it
  int threads = 2;  // >= 2: Ceres threads; the closing posture on a second thread while the initial
                    // posture and the lines' timing run (1: all on the calling thread)
  // Grow the camera's scale where a drawn end-figure bone is longer than the
  // segment's bone can reach under it (refine/fit_camera.h,
  // cameraReachingSketch): without it posture adjustment stops short of the
  // figure. The camera used is RefineResult::camera. Only for
  // FigureReading::Positions: read in proportions, the scale is the T-pose's.
  bool growCameraToReach = true;
  // Read in proportions, the view's elevation is the one the drawn bones show
  // (refine/fit_camera.h, elevationFromDrawnBones): retrieval fits its camera
  // to the joints' positions, which the artist's proportions move, and under
  // a wrong elevation posture adjustment tilts the pelvis and bends the knees
  // to draw the body as seen from the wrong height (docs/refine.md). The
  // camera used is RefineResult::camera.
  bool elevationFromBones = true;
  // Read in proportions, the figures' legs are first turned back by the
  // T-pose's leg splay (sketch/figure_reading.h readLegSplay,
  // withoutLegSplay; a hand's habit, not a pose), the lines moved along: the
  // bone targets, the view's elevation and the metrics see the legs under
  // the body. A T-pose drawn with its legs down reads as without.
  bool legSplayFromTpose = true;
  // Read in proportions, a posture limb drawn longer than the T-pose's past the drawing's imprecision is read
  // shorter by that first (sketch/figure_reading.h readLimbLengthening: a foreshortening above 1 is the
  // hand's), its lines moved along; a drawing without reads as without.
  bool limbLengtheningFromTpose = true;
  // Read in proportions, the postures' hips drawn narrower than the T-pose's while their shoulders show the
  // body frontal are read that much wider first (sketch/figure_reading.h readPostureHipNarrowing), the legs
  // and lines along; a drawing without reads as without.
  bool postureHipsFromShoulders = true;
  // The closing figure is drawn beside the first, not where the motion ends (the retrieval result it refines
  // was found so: RetrievalResult::laidOutBy; saved with the motion as `closing_laid_out`). See refineSegment.
  bool closingLaidOut = false;
};

// What one refinement is handed besides its settings.
struct RefineCall {
  // Editing (refine/redraw.h): per sketch trajectory, where each frame was
  // along the line in an earlier refinement (refine/line_timing.h LineTime;
  // empty or a wrong length: timed afresh). The solve and the metrics use it.
  // A line timed from the pen (Trajectory::penTiming) has its other frames
  // paced by the pen (refine/pen_timing.h).
  LineTimes keptLineTimes;
  // Cooperative cancel: asked (on the refining thread) between the stages and
  // between the spline solve's iterations; once it answers true the
  // refinement stops and refineSegment returns the Error of
  // isRefineCancelled. Empty: never cancelled. Must be cheap and thread-safe
  // (e.g. reads a std::atomic<bool>).
  std::function<bool()> cancelRequested;
};

// The Error a cancelled refinement returns (field "cancel").
bool isRefineCancelled(const Error& e);

// Quality of a refined segment against its sketch.
// An error naming the first field of `options` out of its range
// ("options.splineSpacingFrames: must be ... > 0"); refineSegment returns it.
std::optional<Error> validateRefineOptions(const RefineOptions& options);

struct RefineMetrics {
  double initialErrorPx = 0;     // RMS, projected frame 0 joints vs initial figure
  double closingErrorPx = 0;     // RMS, projected last frame joints vs closing figure
  double trajectoryErrorPx = 0;  // RMS over all trajectories and frames (refine/trajectory.h), each frame
                                 // against its drawn point under options.lineTiming (refine/line_timing.h)
  double trajectoryArcFractionErrorPx = 0;  // the same under LineTiming::ArcFraction (the previous definition)
  double trajectoryNearestErrorPx = 0;      // each frame against the nearest point of its line (no timing)
  double jitter = 0;             // mean |third difference| of world joint positions, cm/frame^3
  double sourceJitter = 0;       // the same for the unedited source segment
  double footSkateCm = 0;        // mean horizontal foot slide per frame while the source was planted
  double sourceFootSkateCm = 0;
  // The same over the plants the foot policy keeps (a foot line drawn moving
  // drops its runs: following the line there is the edit, not skating).
  double keptPlantSkateCm = 0;
  double sourceKeptPlantSkateCm = 0;
  double maxBoneLengthChange = 0;  // max |bone length - source bone length| over frames, file units
  // The lines as read (PostureOptions::reading Proportions: moved onto the
  // body by the artist's proportions at their ends, refine.cpp
  // linesReadOnTheBody; otherwise as drawn), RMS px like trajectoryErrorPx.
  double readTrajectoryErrorPx = 0;
  // Each end figure read in the drawing's proportions (refine/metrics.h):
  // the 2D bone-angle agreement and the bones left unmet.
  FigureAgreement initialAgreement, closingAgreement;
};

struct RefineTiming {
  double totalMs = 0, postureMs = 0, blendMs = 0, trajectoryMs = 0;
};

// What the continuity spline solve did (RefineMethod::Continuity; the other
// methods fill iterations alone).
struct TrajectorySolveReport {
  int iterations = 0;  // Levenberg-Marquardt iterations
  int attempts = 0;    // damped systems solved
  int shortenedSteps = 0;
  int unknowns = 0, plants = 0;
  size_t nonZeros = 0;  // of the reference path's normal matrix (0 on the fast path)
  double evaluateMs = 0, factorMs = 0, trialMs = 0, totalMs = 0;
};

struct RefineResult {
  Clip clip;  // same skeleton, frame count and frame time as the source segment
  SketchCamera camera;  // the camera the motion was refined and measured under (see growCameraToReach)
  // How the end figures were read: options.posture.reading, except that a
  // T-pose in the skeleton's own proportions (each drawn bone within 2% RMS
  // of its 3D length times their common scale: an exact projection) is read
  // by Positions under Proportions.
  FigureReading reading = FigureReading::Proportions;
  RefineMetrics metrics;
  RefineTiming timing;
  int iterations = 0;  // Ceres iterations over all solves
  PostureReport initialPosture, closingPosture;
  TrajectorySolveReport trajectorySolve;
  LineTimes lineTimes;  // per sketch trajectory: where each frame was matched along it (what an edit keeps)
  std::vector<double> editWeights;  // refineEdit keeping the motion (refine/redraw.h): per frame, how much of
                                    // the new refinement it took (0: the previous motion); empty otherwise
  // With RefineOptions::closingLaidOut: the canvas offset the closing figure and the lines were moved back by
  // before refining and measuring (sketch/layout_reading.h); nullopt when read as placed.
  std::optional<Vec2> laidOutBy;
};

// Refines `segment` (e.g. subClip of a library clip) to the sketch seen
// through `camera`. The segment needs at least 3 frames; figure joints that
// are absent or unmapped are left out; a trajectory on an unmapped joint or
// with fewer than 2 points is an error naming "trajectories[i]".
// Trajectory lines are taken to span the whole segment (first point near
// frame 0's joint); see refine/trajectory.h for the correspondence.
// With options.closingLaidOut (a retrieval result found laid out,
// RetrievalResult::laidOutBy) the closing figure is read as drawn beside the
// first (sketch/layout_reading.h): refinement and its metrics work on
// laidOutReading(sketch, laidOutBy), laidOutBy the drawn root's travel less
// the segment's, so the body is not slid toward it; measureRefinement with
// those options reads it the same way.
Expected<RefineResult> refineSegment(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                     const SketchCamera& camera, const RefineOptions& options = {},
                                     const RefineCall& call = {});

// With options.closingLaidOut, the offset refineSegment moves the closing
// figure back by (RefineResult::laidOutBy); nullopt otherwise.
std::optional<Vec2> closingLayoutOffset(const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                                        const SketchCamera& camera, const RefineOptions& options);

// The metrics of any motion against a sketch (refined is compared with source
// for jitter, skating and bone lengths).
RefineMetrics measureRefinement(const Clip& source, const Clip& refined, const JointRoles& roles,
                                const SketchDocument& sketch, const SketchCamera& camera,
                                const FootContactOptions& contacts = {});
// The same with the contact options and foot policy of `options` and the
// lines' kept timing (RefineCall::keptLineTimes; pen-timed lines paced by
// the pen), as refineSegment measures its result.
RefineMetrics measureRefinement(const Clip& source, const Clip& refined, const JointRoles& roles,
                                const SketchDocument& sketch, const SketchCamera& camera,
                                const RefineOptions& options, const LineTimes& keptLineTimes = {});

// A sketch's duration (SketchDocument::durationSeconds) applied to a retrieved segment before refinement: the
// segment is played faster or slower (motion/clip_ops.h retime) only while that keeps the motion what it was,
// within `maxFactor` of its own duration (a walk slowed much further reads as slow motion, not a slower
// walk); otherwise it keeps its timing and `note` says why, in the user's words. Within 2% nothing changes.
// `refine --duration` and the window's Apply both refine segmentOr(segment).
struct SegmentRetiming {
  std::optional<Clip> clip;  // the retimed segment, when retimed
  double fromSeconds = 0, toSeconds = 0;
  std::string note;  // when not retimed: why (empty without a duration)
  const Clip& segmentOr(const Clip& segment) const { return clip ? *clip : segment; }  // what is refined
};
SegmentRetiming retimeSegment(const Clip& segment, std::optional<double> seconds, double maxFactor = 1.5);

}  // namespace ms
