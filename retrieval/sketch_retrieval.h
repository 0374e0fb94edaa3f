// Sketch to motion segments (paper 001, section 4): from a sketch's T-pose,
// initial and closing figures and trajectory lines, the library segments
// whose projections match, ranked.
//
// Two methods over the same flat per-frame store (posture_store.h):
//  - paper:   the method as written. Every frame is re-projected under both
//             recovered pelvis normals of each figure with the alignment
//             R_y(-b')R_x(a')R_x(-a)R_y(b) built per frame; hits are frames
//             with Dist < threshold (default 10), clustered per clip (one
//             representative per run of neighbouring hits); segments run
//             from an initial representative to a later closing one within
//             the maximum duration; every trajectory line must reach
//             similarity >= threshold (0.7) against its joint's projected
//             path (median filter, turning angles, TAD).
//             score = initial_distance + closing_distance.
//  - improved (`--method default`): the drawing first read in the library's
//             proportions (drawn_proportions.h: per bone its drawn direction
//             and foreshortening against the T-pose, the library's length);
//             then a coarse SIMD pass over the canonical
//             store under 14 view yaws relative to the body (every 30
//             degrees, 45 above 200,000 frames, plus the recovered normals' yaws: robust to a badly
//             drawn pelvis) with a joint-position distance about the
//             figures' centroids; per-clip local minima of the initial
//             figure (the best `budget.initialCandidates`), the closing figure only
//             over the frames that can close their segments; views refined
//             per candidate (yaw, elevation) and one camera per segment for
//             both figures; trajectories resampled by arc length before TAD
//             plus a position term. No absolute threshold: it ranks.
//             Closing frames are scored only for the best `budget.pairedCandidates`
//             initial candidates by their refined distance.
//             initial/closing distance = terms.paperDistance * Dist
//               + terms.centroid * mean joint offset about the centroid
//               + terms.boneVector * mean bone-vector offset (both % of
//               the T-pose figure's height)
//               + terms.feet * the drawn feet against the projected ones
//               (where the drawing has both toes and its legs are long
//               against its jitter; ScoreTerms::feet, feetFloor);
//             score = initial + closing + terms.trajectory * (1 - similarity)
//               + terms.position * mean trajectory offset / figure height
//               + the over-short costs (segment_prior.h, nats):
//                 prior.durationWeight * max(0, ln(prior.durationSeconds / D))
//                 + prior.speedWeight * sum over lines of max(0, ln((drawn + F) / (path + F)))
//               + the travel costs (segment_prior.h, which joints move):
//                 prior.unlinedTravelWeight * per unlined root / wrist / ankle
//                 max(0, ln((path + F) / (longest line + F)) - ln prior.travelMargin)
//                 + prior.lineOverrunWeight * per line max(0, ln((path + F) / (drawn + F)) - ln prior.travelMargin)
//               (with a duration T asked for, RetrievalOptions::durationSeconds or
//               the sketch's: prior.targetWeight * max(0, |ln(D / T)| - ln prior.targetTolerance)
//               in place of the first, and closing frames searched only within a
//               factor prior.targetWindow of T)
//               (D the segment's duration; drawn / path the line's and its
//               joint's projected path's lengths, F = prior.speedFloor * figure
//               height: lines on still joints cost nothing). The over-short costs stop a 0.2 s
//               segment between two alike frames answering a long sketch whose
//               two figures look alike, without forbidding quick motions;
//               0 = off.
//             Re-ranking: the best `fit.candidates` segments by that score get
//             one camera (yaw, elevation, scale, offset) fitted to both
//             figures and the lines at once (segment_fit.h); score +=
//             fit.weight * the fit's negative log-likelihood, and they rank
//             before the rest.
#pragma once

#include <atomic>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "recon/camera.h"
#include "recon/pelvis_plane.h"
#include "retrieval/posture_distance.h"
#include "retrieval/posture_store.h"
#include "sketch/document.h"
#include "sketch/layout_reading.h"

namespace ms {

enum class RetrievalMethod { paper, improved };
const char* retrievalMethodName(RetrievalMethod m);  // "paper" / "default"

// The default method's groups of settings (RetrievalOptions below).
struct MirrorSettings {
  // A clip's mirror image showing the same segment as a better result of
  // that clip (overlapping by half) is left out unless its score is within
  // this of that result's (both fit).
  double duplicateMargin = 1;
  // Added to a mirrored segment's score (a drawing that fits a clip and a
  // mirror image about as well is taken as the clip).
  double cost = 5;
};

struct ProportionSettings {
  // The drawing read in the library's proportions (drawn_proportions.h: each
  // posture bone keeps its drawn direction and its foreshortening against
  // the T-pose and gets the library's length; lines move with their joints).
  bool library = true;
  // A part drawn within this share of the library's length (plus its joints'
  // jitter, fit.jointSigmaPx) is left as drawn (drawn_proportions.h).
  double tolerance = 0.1;
  // Read so, the legs are first turned back by the T-pose's leg splay
  // (sketch/figure_reading.h readLegSplay, withoutLegSplay): a hand's habit,
  // not a pose.
  bool legSplay = true;
  // Read so, a posture limb drawn longer than the T-pose's past the drawing's imprecision is read shorter by
  // that (sketch/figure_reading.h readLimbLengthening): a foreshortening above 1 is the hand's, not a pose.
  bool limbLengthening = true;
  // Read so, the postures' hips drawn narrower than the T-pose's while their shoulders show the body frontal
  // are read that much wider (sketch/figure_reading.h readPostureHipNarrowing). Off: on retrieval it cost a
  // walk without habits (bench/RESULTS.md, session 23); refinement reads them (RefineOptions).
  bool postureHips = false;
};

// Soft preferences against over-short segments and for the joints that the
// drawing shows moving (segment_prior.h), added to the score before the
// re-ranking picks its segments (so they also decide which segments are
// fitted); nats, like the fit's cost. A weight of 0 turns its term off.
//   duration: durationWeight * max(0, ln(durationSeconds / D))
//   speed:    prior.speedWeight * sum over lines of max(0, ln((drawn + F) / (path + F))),
//             lengths of the resampled line and projected path, pixels,
//             F = prior.speedFloor * the T-pose figure's height
//   travel:   an unlined root, wrist or ankle travelling more than
//             travelMargin times the longest drawn line (unlinedTravelWeight),
//             and a drawn line's joint travelling more than that times the
//             line (lineOverrunWeight)
struct SegmentPriorSettings {
  double durationWeight = 6;
  double durationSeconds = 1.0;
  // With a duration asked for (RetrievalOptions::durationSeconds or the
  // sketch's): segment_prior.h targetDurationCost,
  //   targetWeight * max(0, |ln(D / T)| - ln targetTolerance),
  // in place of the over-short duration cost, and closing frames searched
  // only between T / targetWindow and T * targetWindow after the initial
  // frame (within minDurationSeconds .. maxDurationSeconds).
  double targetWeight = 50;
  double targetTolerance = 1.2;  // a ratio >= 1: a guess within this factor costs nothing (1.3: 4 nats)
  double targetWindow = 2;       // a ratio > 1
  double speedWeight = 5;
  double speedFloor = 0.05;
  double unlinedTravelWeight = 40;
  double lineOverrunWeight = 40;
  double travelMargin = 1.5;
};

// How many candidates each pass keeps (speed against recall).
struct SearchBudget {
  int initialCandidates = 400;     // per-clip local minima of the coarse initial distance kept
  int closingCandidates = 8;       // local minima of the closing distance per initial candidate
  int pairedCandidates = 300;      // initial candidates (best by refined distance) whose closing frames are
                                   // scored; 0 = all
  int viewsPerCandidate = 3;       // refined views of an initial candidate tried on its closing frames
  int viewsWithDistance = 8;       // refined views (best by the centroid term) that also get the paper's Dist
  int coarseYaws = 0;              // view yaws of the coarse pass (every 360 / n degrees) plus the 2 normals';
                                   // 0 = 12 up to 200,000 frames, 8 above (speed)
  int coarseStride = 0;            // frames between coarse samples; 0 = 1 up to 200,000 frames, 2 above
  int trajectoryCandidates = 150;  // segments (best by posture) whose trajectories are compared
};

struct ViewSearch {
  double coarseElevationDegrees = 10;                        // view elevation of the coarse yaw search (pass A)
  double yawRefineDegrees = 20;                              // yaw refined around the coarse best (+-), step 10 degrees
  std::vector<double> elevationRefineDegrees = {0, 10, 20};  // elevations tried in the refinement
};

// Weights of the score's terms (the header comment's formula).
struct ScoreTerms {
  double paperDistance = 0.6;  // on the paper's Dist in the initial / closing distance
  double centroid = 1;         // on the mean joint offset about the centroid, % of figure height
  // On the bone term of the initial / closing distance (percent of the
  // T-pose figure's height, mean over the 15 posture bones, like the
  // centroid term): |sketched bone / scale - projected bone|.
  double boneVector = 1;
  // On the feet term of the initial / closing distance, where the drawing has
  // both toes in both postures (sketches without toes: no term): per foot,
  // the drawn ankle -> toe vector against the projected one (scaled as the
  // drawing's legs are), min(feetCap, |difference|^2 / (2 * 2 sigma^2)) with
  // sigma = fit.jointSigmaPx (ankle and toe each carry the drawing's jitter).
  // A foot pointing along the line of sight is short on the canvas and its
  // direction adds little: only the difference of the two vectors counts.
  double feet = 2;
  double feetCap = 12;     // per foot, so a foot drawn wrong costs at most this
  // Only a drawing whose feet can tell their direction has the term: its T-pose's mean drawn leg (hip ->
  // knee -> ankle) at least feetFloor times the jitter the T-pose shows (sketch/figure_reading.h
  // estimateImprecision). A foot is about a fifth of a leg, and the front / back difference it carries is
  // a fraction of the foot (2 sin(elevation) of it); under that, jitter decides which way a foot points.
  double feetFloor = 60;
  double trajectory = 10;  // on (1 - similarity)
  double position = 15;    // on mean trajectory offset / figure height
};

// Re-ranking (segment_fit.h): the best `candidates` segments by the score
// get one camera fitted jointly to both figures and the lines;
// score += weight * the fit's cost (a negative log-likelihood).
struct FitRerank {
  int candidates = 30;  // 0 = off
  double weight = 1;
  double jointSigmaPx = 8;   // drawn joint jitter assumed by the fit
  double lineSigmaPx = 10;   // drawn trajectory point jitter assumed by the fit
  double lineWeight = 1;     // on the lines' part of the fit's cost
  double scaleSigma = 0.05;  // relative error of the T-pose's scale
  int iterations = 6;
  int linePoints = 40;  // drawn points per line in the fit (more are thinned; each line weighs as this many)
  int pathPoints = 48;  // frames of a segment's path the lines are warped onto (evenly spaced, about)
};

// A closing figure laid out beside the first (sketch/layout_reading.h): for a
// drawing without a root line, a candidate that stays in place while the
// closing figure lies away from where it ends is scored with the closing
// figure and the lines moved back by that offset, its placement free in the
// fit, at `cost` nats added before the fit (the drawing said less about
// where it ends). A drawing without lines has no term for the root's travel
// before the fit, so the best `candidates` read as laid out are fitted too,
// at `costWithoutLines`: only the two postures tell the readings apart.
struct LayoutReading {
  bool enabled = true;  // off: the figures' placement is always the root's travel (bench side by side)
  double cost = 25;
  double costWithoutLines = 120;
  int candidates = 10;
  LayoutSettings shares;
};

struct RetrievalOptions {
  RetrievalMethod method = RetrievalMethod::improved;
  int top = 10;                               // results returned, >= 1
  std::optional<PostureWeights> weights;      // w1, w2, w3; default: the sketch's settings
  std::optional<double> trajectoryThreshold;  // paper: accept similarity >= this; default: the sketch's (0.7)
  double postureThreshold = 10;               // paper: a frame is a hit when Dist < this
  double turningEpsilon = 0.5;                // cost 0 when |dsin| + |dcos| < epsilon
  int medianWindow = 5;                       // points, for the drawn trajectory
  int trajectorySamples = 24;                 // default: arc-length resampling before TAD
  double maxDurationSeconds = 10;             // initial to closing frame
  // How long the drawn motion takes (seconds, > 0), default method only:
  // segments scored by how far their duration is from it and closing frames
  // searched around it (SegmentPriorSettings::target*). Default: the
  // sketch's "duration"; neither: any duration, as without one.
  std::optional<double> durationSeconds;
  // Default: the shortest segment (initial to closing frame). A drawing of
  // two postures and motion lines is a motion, not a still; without it a
  // pair of nearly equal adjacent frames (0.03 s) could outrank the segment
  // the lines draw, and refinement needs at least 3 frames. 0.2 s = 6
  // frames at 30 fps.
  double minDurationSeconds = 0.2;
  int clusterGapFrames = 3;  // paper: hits this close form one cluster
  int threads = 2;
  // Progress of the posture pass over every frame (the part that grows with
  // the library), when set: *total gets frames x sketches searched (2 with
  // the mirrored drawing), *done each clip's frames once compared. The
  // candidates' scoring and fits after it are not counted.
  std::atomic<long long>* progressDone = nullptr;
  std::atomic<long long>* progressTotal = nullptr;
  // Mirrored clips (motion/mirror.h) searched too, both methods: the
  // drawing's mirror image matched against the clips (mirror_sketch.h);
  // their results have `mirrored` set. Default method: both halves'
  // candidates share the candidate budgets. Off: the library's clips only.
  bool includeMirrored = true;
  // The default method's settings, grouped.
  MirrorSettings mirror;
  ProportionSettings proportions;
  SegmentPriorSettings prior;
  SearchBudget budget;
  ViewSearch views;
  ScoreTerms terms;
  FitRerank fit;
  LayoutReading layout;
};

// An error naming the first field of `options` out of its range
// ("options.top: must be >= 1, got 0"); SketchRetriever::retrieve returns it.
std::optional<Error> validateRetrievalOptions(const RetrievalOptions& options);

struct RetrievalResult {
  std::string clip;
  int startFrame = 0, endFrame = 0;  // clip frames, 0-based, inclusive
  double score = 0;                  // lower is better (see the header comment)
  double initialDistance = 0;        // initial figure vs start frame (the method's distance, above)
  double closingDistance = 0;        // closing figure vs end frame
  double trajectorySimilarity = 1;   // min over the trajectory lines (1 when none)
  Vec3 pelvisNormal;                 // paper: the recovered sketch normal used; default: the start
                                     // frame's pelvis normal under the camera (view coordinates)
  // The view under which the clip's world positions project onto the
  // drawing: start frame aligned to the initial figure, scale from the
  // T-pose; anchored at the roots (paper) or the joint centroids (default).
  // For a mirrored result: the view under which the mirrored segment's
  // world positions (mirrorClip(subClip(clip, startFrame, endFrame)))
  // project onto the drawing.
  SketchCamera camera;
  // The match is the clip's mirror image (motion/mirror.h: the other hand);
  // `clip` names the library clip it mirrors.
  bool mirrored = false;
  // Scored with its closing figure laid out beside the first (LayoutReading): the canvas offset of the drawn
  // closing figure from where this segment ends under `camera`. Refine it with RefineOptions::closingLaidOut.
  std::optional<Vec2> laidOutBy;
};

struct RetrievalStats {
  double totalMs = 0, postureMs = 0, segmentMs = 0, trajectoryMs = 0;
  double rerankMs = 0;  // default method: the camera fits of the best segments (part of segmentMs)
  long long framesCompared = 0;  // frame x normal x figure projections
  int initialHits = 0, closingHits = 0, candidateSegments = 0;
  std::array<Vec3, 2> initialNormals, closingNormals;
  std::vector<std::string> notes;  // clamped pelvis, edge-on figure, ...
};

struct RetrieverBuildOptions {
  PelvisPivot pivot = PelvisPivot::spine;
  int threads = 2;
  std::atomic<long long>* progressDone = nullptr;  // as PostureStoreOptions
  std::atomic<long long>* progressTotal = nullptr;
};

class SketchRetriever {
 public:
  // Builds the per-frame store from a library's clips (Library::loadAllClips()).
  static SketchRetriever build(std::span<const Clip> clips, const RetrieverBuildOptions& options = {});
  // Over a store built elsewhere (e.g. appended in parts for a large library).
  static SketchRetriever fromStore(PostureStore store);

  // Errors (field names the joint): missing joints (validateSketch), joints
  // far outside the canvas, a zero-length T-pose bone, a pelvis with no plane.
  Expected<std::vector<RetrievalResult>> retrieve(const SketchDocument& sketch, const RetrievalOptions& options,
                                                  RetrievalStats* stats = nullptr,
                                                  const std::string& fileName = "") const;

  const PostureStore& store() const { return store_; }
  // Mean 3D posture bone lengths of the library (file units), for the scale.
  const std::array<double, 15>& meanBoneLengths() const { return meanBoneLengths_; }

 private:
  PostureStore store_;
  std::array<double, 15> meanBoneLengths_{};
};

// The checks retrieve() makes before touching the library: missing joints
// (validateSketch), joints far outside the canvas (more than 20 canvas widths
// or heights beyond its edges, or not finite), T-pose bones of zero length on
// the canvas. The field names the joint, e.g. "tpose.joints.l_elbow".
std::optional<Error> checkSketchForRetrieval(const SketchDocument& sketch, const std::string& fileName = "");

// Projected 2D posture joints (view units, y up) of a store frame under a
// world->view rotation: the 16 posture joints relative to the root.
std::array<Vec2, kPostureJoints> projectStoreFrame(const PostureStore& store, int frame, Quat worldToView);

}  // namespace ms
