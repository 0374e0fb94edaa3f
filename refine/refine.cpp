#include "refine/refine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <tuple>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "refine/blend.h"
#include "refine/detail/foot_intent.h"
#include "refine/detail/frame_deltas.h"
#include "refine/detail/trajectory_solve.h"
#include "refine/fit_camera.h"
#include "refine/metrics.h"
#include "refine/trajectory.h"
#include "sketch/figure_reading.h"
#include "sketch/layout_reading.h"

namespace ms {

namespace {
// Trajectory `index` of the sketch as the solve's target: its skeleton joint,
// its line oriented from frame 0's end, and the line's kept timing along it;
// `runsBackward` (when given): whether that orientation reverses the line.
refine_detail::TrajectoryTarget lineTarget(const SketchDocument& sketch, size_t index, const Clip& source,
                                           const JointRoles& roles, const SketchCamera& camera, const LineTimes& kept,
                                           bool* runsBackward = nullptr) {
  const Trajectory& t = sketch.trajectories[index];
  const std::vector<Vec2> path = projectedPath(source, roles[t.joint], camera);
  if (runsBackward) *runsBackward = sketchLineRunsBackward(t, sketch, path);
  return {roles[t.joint], orientedSketchLine(t, sketch, path), keptArcsAlongOrientedLine(kept, index, sketch, path)};
}

// Height of the floor the source stands on: its lowest joint over the segment
// (file units, Y up).
double sourceFloor(const Clip& source) {
  double floor = std::numeric_limits<double>::infinity();
  for (int f = 0; f < source.frameCount; ++f)
    for (const Vec3& p : framePositions(source, f)) floor = std::min(floor, p.y);
  return floor;
}

// The sketch's lines read relative to the body (FigureReading::Proportions):
// where the adjusted end poses put a line's joint differs from where the
// figure drew it by the artist's proportions, so each line is moved by that
// offset at its two ends, blended along its arc, and keeps its shape.
SketchDocument linesReadOnTheBody(const SketchDocument& sketch, const Clip& ends, const JointRoles& roles,
                                  const SketchCamera& camera, const std::vector<bool>& backward) {
  SketchDocument read = sketch;
  const std::vector<Vec3> first = framePositions(ends, 0), last = framePositions(ends, ends.frameCount - 1);
  size_t target = 0;
  for (Trajectory& t : read.trajectories) {
    if (!roles.has(t.joint) || t.points.size() < 2) continue;
    const bool runsBackward = target < backward.size() && backward[target];
    ++target;
    const int j = roles[t.joint];
    const Vec2 d0 = sketch.initial.has(t.joint) ? camera.project(first[j]) - sketch.initial.at(t.joint) : Vec2{0, 0};
    const Vec2 d1 = sketch.closing.has(t.joint) ? camera.project(last[j]) - sketch.closing.at(t.joint) : Vec2{0, 0};
    const std::vector<double> u = arcFractions(strokePolyline(t.points));
    for (size_t i = 0; i < t.points.size(); ++i) {
      const double w = runsBackward ? 1 - u[i] : u[i];
      const Vec2 d = d0 * (1 - w) + d1 * w;
      t.points[i].x += d.x, t.points[i].y += d.y;
    }
  }
  return read;
}

// `times` (per trajectory of `from`, arcs along its lines) as arcs along the
// lines of `to`, whose trajectories hold as many points each: a frame stays
// at the same place between the same two points (linesReadOnTheBody moves
// points, never adds or drops them). A line whose point count differs is
// timed afresh.
LineTimes onLinesOf(const LineTimes& times, const SketchDocument& from, const SketchDocument& to) {
  LineTimes out(times.size());
  for (size_t i = 0; i < times.size() && i < from.trajectories.size() && i < to.trajectories.size(); ++i) {
    const std::vector<InkPoint>& a = from.trajectories[i].points;
    const std::vector<InkPoint>& b = to.trajectories[i].points;
    if (a.size() != b.size() || a.size() < 2) continue;
    std::vector<double> sa(a.size(), 0.0), sb(b.size(), 0.0);
    for (size_t k = 1; k < a.size(); ++k) {
      sa[k] = sa[k - 1] + std::hypot(a[k].x - a[k - 1].x, a[k].y - a[k - 1].y);
      sb[k] = sb[k - 1] + std::hypot(b[k].x - b[k - 1].x, b[k].y - b[k - 1].y);
    }
    const bool fromLast = times[i].fromLast;
    out[i].fromLast = fromLast;
    for (double s : times[i].arc) {
      if (std::isfinite(s)) {
        const double first = std::clamp(fromLast ? sa.back() - s : s, 0.0, sa.back());
        const size_t k = std::min<size_t>(std::upper_bound(sa.begin(), sa.end(), first) - sa.begin(), sa.size() - 1);
        const double seg = sa[k] - sa[k - 1], t = seg > 0 ? (first - sa[k - 1]) / seg : 1.0;
        const double mapped = sb[k - 1] + t * (sb[k] - sb[k - 1]);
        s = fromLast ? sb.back() - mapped : mapped;
      }
      out[i].arc.push_back(s);
    }
  }
  return out;
}

// Read in the drawing's proportions, where the figures stand is their roots,
// not their joints' centroid (which the artist's proportions move): the
// camera's offset moves by the mean of the two ends' drawn root less the
// source's projected root. Rotation and scale are kept.
SketchCamera placedOnRoots(const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                           SketchCamera camera) {
  const int root = roles[SketchJoint::root];
  Vec2 shift{0, 0};
  int n = 0;
  if (sketch.initial.has(SketchJoint::root))
    shift = shift + (sketch.initial.at(SketchJoint::root) - camera.project(framePositions(source, 0)[root])), ++n;
  if (sketch.closing.has(SketchJoint::root))
    shift = shift + (sketch.closing.at(SketchJoint::root) -
                     camera.project(framePositions(source, source.frameCount - 1)[root])),
    ++n;
  if (n) camera.offset = camera.offset + shift * (1.0 / n);
  return camera;
}

// How precisely the drawing was made (sketch/figure_reading.h), with a
// second witness: a T-pose whose bones keep the skeleton's proportions
// bone for bone (an exact projection) was drawn to that precision, however
// unequal the skeleton's own left and right limbs are.
DrawingImprecision drawingImprecision(const Figure& tpose, const Clip& source, const JointRoles& roles,
                                      double* skeletonAgreement = nullptr) {
  DrawingImprecision imp = estimateImprecision(tpose);
  if (skeletonAgreement) *skeletonAgreement = std::numeric_limits<double>::infinity();
  const std::vector<Vec3> P = framePositions(source, 0);
  std::vector<double> ratio;
  double drawn = 0, full = 0;
  for (int k = 0; k < 15; ++k) {
    auto [a, b] = sketchBones()[k];
    if (!roles.has(a) || !roles.has(b) || !tpose.has(a) || !tpose.has(b)) continue;
    const double l2 = length(tpose.at(b) - tpose.at(a)), l3 = length(P[roles[b]] - P[roles[a]]);
    if (!(l3 > 1e-9)) continue;
    ratio.push_back(l2 / l3), drawn += l2, full += l3;
  }
  if (ratio.size() < 8 || !(drawn > 0)) return imp;
  const double scale = drawn / full;
  double e2 = 0;
  for (double r : ratio) e2 += (r / scale - 1) * (r / scale - 1);
  const double agreement = std::sqrt(e2 / double(ratio.size()));
  if (skeletonAgreement) *skeletonAgreement = agreement;
  imp.lengthSigma = std::min(imp.lengthSigma, agreement);
  return imp;
}

// See refineSegment: a T-pose this close to the skeleton's proportions is a projection of it.
constexpr double kProjectionAgreement = 0.02;

// How refineSegment reads the drawing: the figure reading, the drawing's
// imprecision and the camera. Read in the drawing's proportions, the camera's
// scale is the T-pose's: it is not grown to make a drawn bone reachable. A
// T-pose whose bones keep the skeleton's proportions to within
// kProjectionAgreement (RMS of each bone's drawn over 3D length against their
// mean) is a projection of this skeleton, drawn to the pixel: its joints are
// read where they are drawn (FigureReading::Positions).
struct DrawingRead {
  FigureReading reading = FigureReading::Proportions;
  DrawingImprecision imprecision;
  SketchCamera camera;
};
DrawingRead readDrawing(const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                        const SketchCamera& givenCamera, const RefineOptions& o) {
  DrawingRead d;
  double skeletonAgreement = 0;
  d.imprecision = drawingImprecision(sketch.tpose, source, roles, &skeletonAgreement);
  d.reading = o.posture.reading == FigureReading::Proportions && skeletonAgreement <= kProjectionAgreement
                  ? FigureReading::Positions
                  : o.posture.reading;
  if (d.reading == FigureReading::Proportions) {
    // The view's elevation as the drawn bones show it (RefineOptions::elevationFromBones).
    const SketchCamera view =
        o.elevationFromBones ? elevationFromDrawnBones(source, roles, sketch, givenCamera, d.imprecision) : givenCamera;
    d.camera = placedOnRoots(source, roles, sketch, view);
  } else {
    d.camera = o.growCameraToReach ? cameraReachingSketch(source, roles, sketch, givenCamera) : givenCamera;
  }
  return d;
}

// Where a frame puts a joint below the floor by more than `slack`, the body
// is raised by the depth (eased in and out over a few frames), never lowered.
void liftAboveFloor(Clip& clip, double floor, double slack, int root) {
  const int n = clip.frameCount;
  std::vector<double> deficit(n, 0.0);
  bool any = false;
  for (int f = 0; f < n; ++f) {
    double low = std::numeric_limits<double>::infinity();
    for (const Vec3& p : framePositions(clip, f)) low = std::min(low, p.y);
    deficit[f] = std::max(0.0, floor - slack - low);
    any = any || deficit[f] > 0;
  }
  if (!any) return;
  const int reach = 4;
  std::vector<double> lift(n, 0.0);
  for (int f = 0; f < n; ++f)
    for (int g = std::max(0, f - reach); g <= std::min(n - 1, f + reach); ++g) {
      const double ease = 0.5 + 0.5 * std::cos(M_PI * std::abs(f - g) / (reach + 1));
      lift[f] = std::max(lift[f], deficit[g] * (std::abs(f - g) <= 1 ? 1.0 : ease));
    }
  for (int f = 0; f < n; ++f) clip.translation(f, root).y += lift[f];
}
}  // namespace

const char* refineMethodName(RefineMethod m) {
  switch (m) {
    case RefineMethod::PaperPerFrame:
      return "paper-perframe";
    case RefineMethod::ContinuityFrames:
      return "continuity-frames";
    case RefineMethod::Continuity:
      break;
  }
  return "continuity";
}

Expected<RefineMethod> refineMethodFromName(const std::string& name) {
  if (name == "continuity") return RefineMethod::Continuity;
  if (name == "paper-perframe" || name == "paper") return RefineMethod::PaperPerFrame;
  if (name == "continuity-frames") return RefineMethod::ContinuityFrames;
  return Error{"", 0, "method",
               "unknown refine method '" + name + "' (expected continuity, continuity-frames or paper-perframe)"};
}

std::optional<Error> validateRefineOptions(const RefineOptions& o) {
  auto bad = [](const std::string& field, const std::string& what) {
    return std::optional<Error>(Error{"", 0, "options." + field, what});
  };
  auto check = [&](double v, const char* field, double low, bool strict) -> std::optional<Error> {
    if (!std::isfinite(v) || (strict ? !(v > low) : !(v >= low)))
      return bad(field, std::string("must be a finite number ") + (strict ? "> " : ">= ") + std::to_string(low) +
                            ", got " + std::to_string(v));
    return std::nullopt;
  };
  const PostureOptions& p = o.posture;
  const TrajectoryWeights& w = o.weights;
  const std::tuple<double, const char*, double, bool> ranges[] = {
      {o.sourceLowPassHz, "sourceLowPassHz", 0, false},
      {o.jointLimitDegrees, "jointLimitDegrees", 0, true},
      {o.drawnFootStationaryCm, "drawnFootStationaryCm", 0, false},
      {o.drawnFootNoiseFactor, "drawnFootNoiseFactor", 0, false},
      {o.drawnFootFloorCm, "drawnFootFloorCm", 0, false},
      {o.endPlantGapCm, "endPlantGapCm", 0, false},
      {o.splineSpacingFrames, "splineSpacingFrames", 0, true},
      {o.splineAdaptiveKnots, "splineAdaptiveKnots", 0, false},
      {o.splineLineTolerancePx, "splineLineTolerancePx", 0, false},
      {o.splineTolerance, "splineTolerance", 0, false},
      {o.contacts.heightAboveLowest, "contacts.heightAboveLowest", 0, false},
      {o.contacts.maxSpeed, "contacts.maxSpeed", 0, false},
      {o.lineTiming.sourcePace, "lineTiming.sourcePace", 0, false},
      {o.lineTiming.holdSpeed, "lineTiming.holdSpeed", 0, false},
      {w.trajectory, "weights.trajectory", 0, false},
      {w.posture, "weights.posture", 0, false},
      {w.depth, "weights.depth", 0, false},
      {w.velocity, "weights.velocity", 0, false},
      {w.translationVelocityScale, "weights.translationVelocityScale", 0, false},
      {w.rootShift, "weights.rootShift", 0, false},
      {w.torsoPostureScale, "weights.torsoPostureScale", 0, false},
      {w.torsoVelocityScale, "weights.torsoVelocityScale", 0, false},
      {w.footPlant, "weights.footPlant", 0, false},
      {w.footPlantSpline, "weights.footPlantSpline", 0, false},
      {w.plantPriorHorizontal, "weights.plantPriorHorizontal", 0, false},
      {w.plantPriorVertical, "weights.plantPriorVertical", 0, false},
      {p.drawnDirection, "posture.drawnDirection", 0, false},
      {p.drawnForeshortening, "posture.drawnForeshortening", 0, false},
      {p.drawnFootHold, "posture.drawnFootHold", 0, false},
      {p.belowFloor, "posture.belowFloor", 0, false},
      {p.bodyHeight, "posture.bodyHeight", 0, false},
      {p.angleProximal, "posture.angleProximal", 0, false},
      {p.angleDistal, "posture.angleDistal", 0, false},
      {p.ratio, "posture.ratio", 0, false},
      {p.joint, "posture.joint", 0, false},
      {p.prior, "posture.prior", 0, false},
      {p.drawnPrior, "posture.drawnPrior", 0, false},
      {p.rootShift, "posture.rootShift", 0, false},
      {p.adaptiveLimitAbovePx, "posture.adaptiveLimitAbovePx", 0, false},
      {p.adaptiveLimitStepDegrees, "posture.adaptiveLimitStepDegrees", 0, false},
      {p.adaptiveLimitMaxDegrees, "posture.adaptiveLimitMaxDegrees", 0, false},
      {p.hingeSide, "posture.hingeSide", 0, false},
      {p.hingeMinBendDegrees, "posture.hingeMinBendDegrees", 0, false},
      {p.functionTolerance, "posture.functionTolerance", 0, false},
      {p.footHeight, "posture.footHeight", 0, false}};
  for (const auto& [v, field, low, strict] : ranges)
    if (auto e = check(v, field, low, strict)) return e;
  const std::pair<int, const char*> counts[] = {{o.maxIterations, "maxIterations"},
                                                {o.splineLineRounds, "splineLineRounds"},
                                                {o.splineMaxIterations, "splineMaxIterations"},
                                                {o.lineTiming.maxIterations, "lineTiming.maxIterations"},
                                                {p.adaptiveLimitRounds, "posture.adaptiveLimitRounds"},
                                                {p.maxIterations, "posture.maxIterations"}};
  for (auto [v, field] : counts)
    if (v < 0) return bad(field, "must be >= 0, got " + std::to_string(v));
  if (o.threads < 1) return bad("threads", "must be >= 1, got " + std::to_string(o.threads));
  return std::nullopt;
}

RefineMetrics measureRefinement(const Clip& source, const Clip& refined, const JointRoles& roles,
                                const SketchDocument& sketch, const SketchCamera& camera,
                                const FootContactOptions& contactOptions) {
  RefineOptions o;
  o.contacts = contactOptions;
  return measureRefinement(source, refined, roles, sketch, camera, o);
}

namespace {
RefineMetrics measureAsRead(const Clip& source, const Clip& refined, const JointRoles& roles,
                            const SketchDocument& sketch, const SketchCamera& camera, const RefineOptions& options,
                            const LineTimes& keptLineTimes) {
  const FootContactOptions& contactOptions = options.contacts;
  RefineMetrics m;
  m.initialErrorPx = figureErrorPx(refined, 0, roles, sketch.initial, camera);
  m.closingErrorPx = figureErrorPx(refined, refined.frameCount - 1, roles, sketch.closing, camera);
  m.trajectoryErrorPx =
      trajectoryErrorPx(refined, source, roles, sketch, camera, options.lineTiming, keptLineTimes);
  m.trajectoryArcFractionErrorPx =
      trajectoryErrorPx(refined, source, roles, sketch, camera, {LineTiming::ArcFraction}, keptLineTimes);
  m.trajectoryNearestErrorPx = trajectoryNearestErrorPx(refined, roles, sketch, camera);
  m.jitter = jitter(refined);
  m.sourceJitter = jitter(source);
  FootContacts contacts = detectFootContacts(source, roles, contactOptions);
  m.footSkateCm = footSkate(refined, contacts);
  m.sourceFootSkateCm = footSkate(source, contacts);
  // The plants the foot policy keeps (detail/foot_intent.h), from the lines on mapped joints.
  FootContacts kept = contacts;
  if (options.drawnFeetOverridePlants) {
    std::vector<refine_detail::TrajectoryTarget> targets;
    for (size_t i = 0; i < sketch.trajectories.size(); ++i)
      if (const Trajectory& t = sketch.trajectories[i]; roles.has(t.joint) && t.points.size() >= 2)
        targets.push_back(lineTarget(sketch, i, source, roles, camera, keptLineTimes));
    auto matched = refine_detail::matchTargets(source, roles, targets, camera, options.lineTiming);
    kept = refine_detail::resolveFootIntent(contacts, source, roles, targets, matched, camera, options).contacts;
  }
  if (options.plantFeet) kept = refine_detail::endConsistentPlants(kept, refined, options);
  m.keptPlantSkateCm = footSkate(refined, kept);
  m.sourceKeptPlantSkateCm = footSkate(source, kept);
  m.maxBoneLengthChange = maxBoneLengthChange(source, refined, roles[SketchJoint::root]);
  const DrawingImprecision imprecision = drawingImprecision(sketch.tpose, source, roles);
  m.initialAgreement = figureAgreement(refined, 0, roles, sketch.initial, sketch.tpose, camera, imprecision);
  m.closingAgreement =
      figureAgreement(refined, refined.frameCount - 1, roles, sketch.closing, sketch.tpose, camera, imprecision);
  return m;
}

}  // namespace

namespace {
// The hand's habits refinement takes off the drawing (RefineOptions::postureHipsFromShoulders,
// limbLengtheningFromTpose, legSplayFromTpose), and whether it does (the Proportions reading only).
HandsHabits handsHabits(const RefineOptions& o) {
  return {o.postureHipsFromShoulders, o.limbLengtheningFromTpose, o.legSplayFromTpose};
}
bool readsHandsHabits(const RefineOptions& o) {
  return handsHabits(o).any() && o.posture.reading == FigureReading::Proportions;
}
}  // namespace

// The drawn root's travel less `source`'s seen through `camera`.
std::optional<Vec2> closingLayoutOffset(const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                                        const SketchCamera& camera, const RefineOptions& options) {
  if (!options.closingLaidOut || !roles.has(SketchJoint::root) || source.frameCount < 1 ||
      !sketch.initial.has(SketchJoint::root) || !sketch.closing.has(SketchJoint::root))
    return std::nullopt;
  const int root = roles[SketchJoint::root];
  const Vec2 travel = camera.project(framePositions(source, source.frameCount - 1)[size_t(root)]) -
                      camera.project(framePositions(source, 0)[size_t(root)]);
  return sketch.closing.at(SketchJoint::root) - sketch.initial.at(SketchJoint::root) - travel;
}

RefineMetrics measureRefinement(const Clip& source, const Clip& refined, const JointRoles& roles,
                                const SketchDocument& sketch, const SketchCamera& camera, const RefineOptions& options,
                                const LineTimes& keptLineTimes) {
  const std::optional<Vec2> offset = closingLayoutOffset(source, roles, sketch, camera, options);
  const SketchDocument laidOut = offset ? laidOutReading(sketch, *offset) : SketchDocument{};
  const SketchDocument& drawn = offset ? laidOut : sketch;
  // Read as refineSegment reads it (RefineOptions::legSplayFromTpose and the other habits).
  if (readsHandsHabits(options)) {
    const SketchDocument read = withoutHandsHabits(drawn, handsHabits(options));
    return measureAsRead(source, refined, roles, read, camera, options, onLinesOf(keptLineTimes, drawn, read));
  }
  return measureAsRead(source, refined, roles, drawn, camera, options, keptLineTimes);
}

namespace {
// The sketch's lines as solve targets, each with whether its oriented line
// runs from the last point drawn; an error names the line's field.
struct DrawnLines {
  std::vector<refine_detail::TrajectoryTarget> targets;
  std::vector<bool> backward;
};
Expected<DrawnLines> drawnLines(const SketchDocument& sketch, const Clip& source, const JointRoles& roles,
                                const SketchCamera& camera, const LineTimes& kept) {
  DrawnLines lines;
  const Skeleton& s = *source.skeleton;
  for (size_t i = 0; i < sketch.trajectories.size(); ++i) {
    const Trajectory& t = sketch.trajectories[i];
    std::string field = "trajectories[" + std::to_string(i) + "]";
    if (!roles.has(t.joint))
      return Error{"", 0, field + ".joint",
                   std::string("joint '") + sketchJointName(t.joint) + "' is not mapped on this skeleton"};
    if (!refine_detail::isDescendantOrSelf(s, roles[t.joint], roles[SketchJoint::root]))
      return Error{"", 0, field + ".joint", "joint is not below the root joint"};
    if (t.points.size() < 2) return Error{"", 0, field + ".points", "needs at least 2 points"};
    bool backward = false;
    lines.targets.push_back(lineTarget(sketch, i, source, roles, camera, kept, &backward));
    lines.backward.push_back(backward);
  }
  return lines;
}

// The end postures adjusted on a copy of the segment (its frames 0 and n-1).
// Feet planted in the source at an end frame stay on the floor there
// (PostureOptions::footHeight).
struct EndPostures {
  Clip ends;
  PostureDrawing drawing;
  PostureReport initial, closing;
};
EndPostures adjustEndPostures(const Clip& source, const Clip& segment, const JointRoles& roles,
                              const SketchDocument& sketch, const DrawingRead& drawn,
                              const FootContacts& sourceContacts,
                              const std::vector<refine_detail::TrajectoryTarget>& targets, const RefineOptions& o) {
  EndPostures e{segment, {}, {}, {}};
  const int last = segment.frameCount - 1;
  PostureOptions po = o.posture;
  po.reading = drawn.reading;
  po.jointLimitDegrees = o.jointLimitDegrees;
  auto holdsAt = [&](int frame) {
    std::vector<FootHold> holds;
    if (!o.plantFeet) return holds;
    const std::vector<Vec3> P = framePositions(segment, frame);
    for (size_t k = 0; k < sourceContacts.joints.size(); ++k)
      if (sourceContacts.planted[k][frame]) holds.push_back({sourceContacts.joints[k], P[sourceContacts.joints[k]].y});
    return holds;
  };
  const std::vector<FootHold> holdsFirst = holdsAt(0), holdsLast = holdsAt(last);
  e.drawing.tpose = &sketch.tpose;
  e.drawing.imprecision = drawn.imprecision;
  if (o.plantFeet) e.drawing.floorHeight = sourceFloor(source);
  // The two are independent problems on different frames of `ends`
  // (disjoint memory): with options.threads >= 2 the closing one runs on a
  // second thread.
  auto closingPosture = [&] {
    e.closing = adjustPosture(e.ends, last, roles, sketch.closing, drawn.camera, po, holdsLast, e.drawing);
  };
  std::thread closingThread;
  if (o.threads >= 2) closingThread = std::thread(closingPosture);
  e.initial = adjustPosture(e.ends, 0, roles, sketch.initial, drawn.camera, po, holdsFirst, e.drawing);
  // The lines' timing depends on the segment alone: found here while the
  // closing posture runs, it is remembered for the solve (line_timing.cpp).
  if (o.threads >= 2 && drawn.reading != FigureReading::Proportions)
    (void)refine_detail::matchTargets(source, roles, targets, drawn.camera, o.lineTiming);
  if (o.threads >= 2)
    closingThread.join();
  else
    closingPosture();
  return e;
}

// The trajectory solve of options.method on r.clip (the blended motion).
void solveLines(RefineResult& r, const Clip& source, const JointRoles& roles,
                const std::vector<refine_detail::TrajectoryTarget>& targets, const FootContacts& sourceContacts,
                const SketchCamera& camera, const RefineOptions& o, const std::function<bool()>& cancelRequested) {
  if (targets.empty() && !o.plantFeet) return;
  if (o.method == RefineMethod::PaperPerFrame) {
    r.trajectorySolve.iterations = refine_detail::solvePerFrame(r.clip, source, roles, targets, camera, o);
  } else if (o.method == RefineMethod::ContinuityFrames) {
    r.trajectorySolve.iterations =
        refine_detail::solveContinuity(r.clip, source, roles, targets, sourceContacts, camera, o);
  } else {
    r.trajectorySolve = refine_detail::solveContinuitySpline(r.clip, source, roles, targets, sourceContacts, camera, o,
                                                             cancelRequested);
  }
}

// r.metrics, with the lines as read (`read`, or the sketch's own; `kept` along
// the sketch's lines, `keptOnRead` along read's).
void measureResult(RefineResult& r, const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                   const SketchDocument& read, const RefineOptions& o, const LineTimes& kept,
                   const LineTimes& keptOnRead) {
  r.metrics = measureAsRead(source, r.clip, roles, sketch, r.camera, o, kept);
  if (!read.trajectories.empty())
    r.metrics.readTrajectoryErrorPx =
        trajectoryErrorPx(r.clip, source, roles, read, r.camera, o.lineTiming, keptOnRead);
  else
    r.metrics.readTrajectoryErrorPx = r.metrics.trajectoryErrorPx;
}
}  // namespace

bool isRefineCancelled(const Error& e) { return e.field == "cancel"; }

namespace {
// refineSegment on the sketch as it is read (laid out or not).
Expected<RefineResult> refineAsRead(const Clip& source, const JointRoles& roles, const SketchDocument& drawnSketch,
                                    const SketchCamera& givenCamera, const RefineOptions& options,
                                    const RefineCall& call) {
  // The hand's habits the drawing shows taken off first (RefineOptions::legSplayFromTpose and the others).
  const bool unsplay = readsHandsHabits(options);
  const SketchDocument unsplayed = unsplay ? withoutHandsHabits(drawnSketch, handsHabits(options)) : SketchDocument{};
  const SketchDocument& sketch = unsplay ? unsplayed : drawnSketch;
  // Kept timings are along the lines as drawn; carried onto the lines as read and back at the end.
  const LineTimes keptLineTimes = unsplay ? onLinesOf(call.keptLineTimes, drawnSketch, sketch) : call.keptLineTimes;
  const auto cancelled = [&] { return call.cancelRequested && call.cancelRequested(); };
  const Error cancelledError{"", 0, "cancel", "the refinement was cancelled"};
  // The lines' timings are asked for several times in one refinement.
  LineTimingMemo ownMemo;
  RefineOptions o = options;
  if (!o.lineTiming.memo) o.lineTiming.memo = &ownMemo;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  if (!source.skeleton) return Error{"", 0, "segment", "clip has no skeleton"};
  if (source.frameCount < 3)
    return Error{"", 0, "segment", "needs at least 3 frames, has " + std::to_string(source.frameCount)};
  if (!roles.has(SketchJoint::root)) return Error{"", 0, "roles.root", "the root joint is not mapped"};
  if (!(givenCamera.scale > 0)) return Error{"", 0, "camera.scale", "must be > 0"};
  if (auto e = validateRefineOptions(options)) return *e;
  if (cancelled()) return cancelledError;
  auto t0 = Clock::now();
  // Every method refines the cleaned-up capture (RefineOptions::sourceLowPassHz).
  // What the capture as given decides stays the capture's: the feet's
  // contacts, the lines' timing (each frame's drawn point, from the source's
  // own pace and stillness), the camera's growth and the metrics. Found on
  // the filtered segment, contact runs moved by a frame where the filter
  // blurs the feet's landing, and the minimum-jerk timing often chose
  // another correspondence (docs/refine.md).
  Clip segment = source;
  lowPassClip(segment, o.sourceLowPassHz);
  const DrawingRead drawn = readDrawing(source, roles, sketch, givenCamera, o);
  const bool byProportions = drawn.reading == FigureReading::Proportions;
  const SketchCamera& camera = drawn.camera;
  auto lines = drawnLines(sketch, source, roles, camera, keptLineTimes);
  if (!lines) return lines.error();
  std::vector<refine_detail::TrajectoryTarget>& targets = lines->targets;

  RefineResult r;
  r.camera = camera;
  r.reading = drawn.reading;
  const FootContacts sourceContacts = detectFootContacts(source, roles, o.contacts);
  EndPostures e = adjustEndPostures(source, segment, roles, sketch, drawn, sourceContacts, targets, o);
  if (cancelled()) return cancelledError;
  r.initialPosture = e.initial, r.closingPosture = e.closing;
  r.iterations += e.initial.iterations + e.closing.iterations;
  // Read in the drawing's proportions, the lines are followed relative to
  // the body (linesReadOnTheBody), their kept timing carried onto them.
  SketchDocument read;
  LineTimes keptOnRead;
  if (byProportions && !targets.empty()) {
    read = linesReadOnTheBody(sketch, e.ends, roles, camera, lines->backward);
    keptOnRead = onLinesOf(keptLineTimes, sketch, read);
    targets.clear();
    for (size_t i = 0; i < read.trajectories.size(); ++i)
      targets.push_back(lineTarget(read, i, source, roles, camera, keptOnRead));
  }
  auto t1 = Clock::now();
  const int last = segment.frameCount - 1;
  r.clip = blendToEndPoses(segment, keyPoseAt(e.ends, 0), keyPoseAt(e.ends, last), o.blendSpace, &roles);
  auto t2 = Clock::now();
  if (cancelled()) return cancelledError;
  solveLines(r, source, roles, targets, sourceContacts, camera, o, call.cancelRequested);
  if (cancelled()) return cancelledError;  // (the spline solve stops early when asked)
  r.iterations += r.trajectorySolve.iterations;
  if (byProportions && o.plantFeet) liftAboveFloor(r.clip, e.drawing.floorHeight, 0.5, roles[SketchJoint::root]);
  auto t3 = Clock::now();
  r.timing = {ms(t0, t3), ms(t0, t1), ms(t1, t2), ms(t2, t3)};
  measureResult(r, source, roles, sketch, read, o, keptLineTimes, keptOnRead);
  // Where each frame was along each line (what an edit keeps; remembered
  // from the solve's own timing, line_timing.cpp), along the lines as drawn.
  for (size_t i = 0; i < targets.size(); ++i)
    r.lineTimes.push_back(
        {timeDrawnLineArcs(source, roles, targets[i].joint, camera, targets[i].drawn, o.lineTiming, targets[i].kept),
         lines->backward[i]});
  if (!read.trajectories.empty()) r.lineTimes = onLinesOf(r.lineTimes, read, sketch);
  if (unsplay) r.lineTimes = onLinesOf(r.lineTimes, sketch, drawnSketch);
  return r;
}

}  // namespace

Expected<RefineResult> refineSegment(const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                                     const SketchCamera& camera, const RefineOptions& options, const RefineCall& call) {
  if (!(camera.scale > 0)) return Error{"", 0, "camera.scale", "must be > 0"};
  const std::optional<Vec2> offset = closingLayoutOffset(source, roles, sketch, camera, options);
  if (!offset) return refineAsRead(source, roles, sketch, camera, options, call);
  auto r = refineAsRead(source, roles, laidOutReading(sketch, *offset), camera, options, call);
  if (r) r->laidOutBy = *offset;
  return r;
}

SegmentRetiming retimeSegment(const Clip& segment, std::optional<double> seconds, double maxFactor) {
  SegmentRetiming r;
  r.fromSeconds = r.toSeconds = (segment.frameCount - 1) * segment.frameTime;
  if (!seconds) return r;
  char text[200];
  const double ratio = *seconds / std::max(r.fromSeconds, 1e-9);
  if (segment.frameCount < 3 || !(*seconds > 0)) {
    r.note = "the motion is too short to retime; kept as it is";
  } else if (std::abs(std::log(ratio)) <= std::log(1.02)) {
    std::snprintf(text, sizeof text, "the motion lasts %.2f s, within 2%% of the %.2f s asked for; kept as it is",
                  r.fromSeconds, *seconds);
    r.note = text;
  } else if (std::abs(std::log(ratio)) > std::log(std::max(maxFactor, 1.0))) {
    std::snprintf(text, sizeof text,
                  "the motion lasts %.2f s; %.2f s would play it %.2fx %s, and more than %.2gx changes the motion: "
                  "kept at %.2f s",
                  r.fromSeconds, *seconds, ratio > 1 ? ratio : 1 / ratio, ratio > 1 ? "slower" : "faster", maxFactor,
                  r.fromSeconds);
    r.note = text;
  } else {
    r.clip = retime(segment, *seconds);
    r.toSeconds = (r.clip->frameCount - 1) * r.clip->frameTime;
  }
  return r;
}

}  // namespace ms
