#include "refine/fit_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "motion/forward_kinematics.h"
#include "refine/metrics.h"

namespace ms {

namespace {

struct Pairs {
  std::vector<Vec3> world;
  std::vector<Vec2> canvas;
  std::vector<int> figure;  // 0 initial, 1 closing
};

// Closed-form scale and offset for one rotation; rms = inf if the best
// scale is not positive (that rotation would mirror the figure). With
// maxScale > 0 the scale is kept within [minScale, maxScale]. With
// `placeEach` the scale is fitted to both figures' shapes, each about its
// own centroid, the offset places the initial figure, and rms measures the
// shapes (each figure at its best placement); otherwise one offset for all.
CameraFit fitForRotation(const Pairs& p, double yawDeg, double elevDeg, bool placeEach, double minScale,
                         double maxScale) {
  CameraFit fit;
  fit.yawDegrees = yawDeg, fit.elevationDegrees = elevDeg;
  fit.camera.rotation = axisAngle({1, 0, 0}, elevDeg * M_PI / 180) * axisAngle({0, 1, 0}, yawDeg * M_PI / 180);
  const size_t n = p.world.size();
  std::vector<Vec2> a(n);
  auto group = [&](size_t i) { return placeEach ? p.figure[i] : 0; };
  Vec2 am[2] = {}, cm[2] = {};
  int count[2] = {0, 0};
  for (size_t i = 0; i < n; ++i) {
    Vec3 v = fit.camera.toView(p.world[i]);
    a[i] = {v.x, -v.y};
    const int g = group(i);
    am[g] = am[g] + a[i], cm[g] = cm[g] + p.canvas[i], ++count[g];
  }
  for (int g = 0; g < 2; ++g)
    if (count[g]) am[g] = am[g] * (1.0 / count[g]), cm[g] = cm[g] * (1.0 / count[g]);
  double num = 0, den = 0;
  for (size_t i = 0; i < n; ++i) {
    const int g = group(i);
    num += dot(a[i] - am[g], p.canvas[i] - cm[g]), den += dot(a[i] - am[g], a[i] - am[g]);
  }
  double s = den > 0 ? num / den : 0;
  if (s > 0 && maxScale > 0) s = std::clamp(s, minScale, maxScale);  // a mirroring rotation stays out
  if (!(s > 0)) {
    fit.rmsPx = std::numeric_limits<double>::infinity();
    return fit;
  }
  fit.camera.scale = s;
  const int g0 = count[0] ? 0 : 1;  // the initial figure places the camera (the closing one if alone)
  fit.camera.offset = cm[g0] - am[g0] * s;
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const int g = group(i);
    Vec2 d = (a[i] - am[g]) * s - (p.canvas[i] - cm[g]);
    sum += dot(d, d);
  }
  fit.rmsPx = std::sqrt(sum / n);
  fit.joints = int(n);
  return fit;
}

}  // namespace

Expected<CameraFit> fitSketchCamera(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                    const CameraFitOptions& options) {
  if (segment.frameCount < 1) return Error{"", 0, "segment", "has no frames"};
  Pairs p;
  std::pair<int, const Figure*> ends[2] = {{0, &sketch.initial}, {segment.frameCount - 1, &sketch.closing}};
  for (auto [frame, fig] : ends) {
    std::vector<Vec3> P = framePositions(segment, frame);
    for (int k = 0; k < kSketchJointCount; ++k) {
      if (!roles.has(SketchJoint(k)) || !fig->has(SketchJoint(k))) continue;
      p.world.push_back(P[roles[SketchJoint(k)]]);
      p.canvas.push_back(fig->at(SketchJoint(k)));
      p.figure.push_back(fig == &sketch.initial ? 0 : 1);
    }
  }
  if (p.world.size() < 3)
    return Error{"", 0, "initial.joints", "need at least 3 drawn joints to fit the camera, have " +
                                              std::to_string(p.world.size())};
  // The T-pose's scale: drawn bone lengths over the rest pose's.
  double tposeScale = 0;
  if (options.scaleFromTPose && segment.skeleton) {
    const std::vector<double> rest = restBoneLengths(*segment.skeleton, roles);
    const auto& bones = sketchBones();
    double drawn = 0, world = 0;
    int used = 0;
    for (size_t b = 0; b < bones.size() && b < rest.size(); ++b) {
      auto [x, y] = bones[b];
      if (!(rest[b] > 0) || !sketch.tpose.has(x) || !sketch.tpose.has(y)) continue;
      drawn += length(sketch.tpose.at(y) - sketch.tpose.at(x)), world += rest[b], ++used;
    }
    if (used >= 3 && world > 0 && drawn > 0) tposeScale = drawn / world;
  }
  const double minScale = tposeScale * (1 - options.tposeScaleTolerance);
  const double maxScale = tposeScale * (1 + options.tposeScaleTolerance);
  CameraFit best;
  best.rmsPx = std::numeric_limits<double>::infinity();
  for (double yaw = 0; yaw < 360; yaw += 5)
    for (double elev = -45; elev <= 75; elev += 5) {
      CameraFit f = fitForRotation(p, yaw, elev, options.placeEachFigure, minScale, maxScale);
      if (f.rmsPx < best.rmsPx) best = f;
    }
  const double y0 = best.yawDegrees, e0 = best.elevationDegrees;
  for (double dy = -5; dy <= 5; dy += 0.25)
    for (double de = -5; de <= 5; de += 0.25) {
      CameraFit f = fitForRotation(p, y0 + dy, e0 + de, options.placeEachFigure, minScale, maxScale);
      if (f.rmsPx < best.rmsPx) best = f;
    }
  if (!std::isfinite(best.rmsPx)) return Error{"", 0, "initial.joints", "no camera maps the segment onto the sketch"};
  return best;
}

SketchCamera cameraReachingSketch(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                  const SketchCamera& camera, double maxGrowth) {
  if (segment.frameCount < 1 || !(camera.scale > 0) || !segment.skeleton) return camera;
  const Skeleton& s = *segment.skeleton;
  double growth = 1;
  std::pair<int, const Figure*> ends[2] = {{0, &sketch.initial}, {segment.frameCount - 1, &sketch.closing}};
  for (auto [frame, fig] : ends) {
    std::vector<Vec3> P = framePositions(segment, frame);
    for (auto [a, b] : sketchBones()) {
      if (!roles.has(a) || !roles.has(b) || !fig->has(a) || !fig->has(b)) continue;
      // Reach of the bone: the links from b's joint up to a's.
      const int top = roles[a];
      double reach = 0;
      int j = roles[b];
      for (; j >= 0 && j != top; j = s.joints[j].parent)
        if (s.joints[j].parent >= 0) reach += length(P[j] - P[s.joints[j].parent]);
      if (j != top || !(reach > 1e-9)) continue;  // a is not an ancestor of b
      growth = std::max(growth, length(fig->at(b) - fig->at(a)) / (reach * camera.scale));
    }
  }
  if (growth <= 1) return camera;
  SketchCamera grown = camera;
  grown.scale = camera.scale * std::min(growth * 1.01, maxGrowth);
  // Keep the first frame's joint centroid in place.
  std::vector<Vec3> P = framePositions(segment, 0);
  Vec3 c{};
  int n = 0;
  for (int k = 0; k < kSketchJointCount; ++k)
    if (roles.has(SketchJoint(k))) c = c + P[roles[SketchJoint(k)]], ++n;
  if (n == 0) return grown;
  c = c * (1.0 / n);
  grown.offset = grown.offset + (camera.project(c) - grown.project(c));
  return grown;
}

namespace {
// One drawn bone of an end figure, its 3D bone fixed.
struct ViewBone {
  Vec3 bone;  // world
  DrawnBone drawn;
  BoneTolerance tol;
};

// The robust cost of the bones seen through `rotation`: per bone, the direction
// error beyond its tolerance (weighted down for a bone drawn nearly end-on, as
// in posture adjustment) and the foreshortening error beyond its, each under
// s^2 log(1 + e^2 / s^2).
double viewCost(const std::vector<ViewBone>& bones, const Quat& rotation) {
  constexpr double s2 = 0.2 * 0.2;  // rad^2 (and foreshortening^2): beyond ~11 degrees a bone counts less and less
  auto rho = [](double e) { return s2 * std::log1p(e * e / s2); };
  double cost = 0;
  for (const ViewBone& b : bones) {
    const Vec3 v = rotate(rotation, b.bone);
    const Vec2 u{v.x, -v.y};
    const double lu = length(u), full = length(b.bone);
    const Vec2 d = b.drawn.direction;
    const double angle = lu > 1e-12 ? std::abs(std::atan2(u.x * d.y - u.y * d.x, u.x * d.x + u.y * d.y)) : 0.0;
    const double weight = std::min(1.0, b.drawn.foreshortening / 0.3);
    cost += rho(weight * std::max(0.0, angle - b.tol.angleRad));
    cost += rho(std::max(0.0, std::abs(lu / full - std::min(b.drawn.foreshortening, 1.0)) - b.tol.foreshortening));
  }
  return cost;
}
}  // namespace

SketchCamera elevationFromDrawnBones(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                     const SketchCamera& camera, const DrawingImprecision& imprecision,
                                     double maxDegrees, double* turnDegrees) {
  if (turnDegrees) *turnDegrees = 0;
  if (segment.frameCount < 1 || !segment.skeleton || !(maxDegrees > 0)) return camera;
  std::vector<ViewBone> bones;
  const std::pair<int, const Figure*> ends[2] = {{0, &sketch.initial}, {segment.frameCount - 1, &sketch.closing}};
  for (auto [frame, fig] : ends) {
    const std::vector<Vec3> P = framePositions(segment, frame);
    for (int k = 0; k < 15; ++k) {  // the stick figure's bones, as posture adjustment reads them
      auto [a, b] = sketchBones()[k];
      if (!roles.has(a) || !roles.has(b)) continue;
      const std::optional<DrawnBone> drawn = readDrawnBone(*fig, sketch.tpose, a, b);
      const Vec3 bone = P[roles[b]] - P[roles[a]];
      if (!drawn || !(length(bone) > 1e-9)) continue;
      bones.push_back({bone, *drawn, boneTolerance(*drawn, imprecision)});
    }
  }
  if (bones.size() < 8) return camera;
  const double step = 0.25;
  double best = 0, bestCost = viewCost(bones, camera.rotation);
  for (double t = step; t <= maxDegrees + 1e-9; t += step)
    for (double turn : {-t, t}) {
      const double c = viewCost(bones, axisAngle({1, 0, 0}, turn * M_PI / 180) * camera.rotation);
      if (c < bestCost - 1e-12) best = turn, bestCost = c;
    }
  SketchCamera turned = camera;
  turned.rotation = normalized(axisAngle({1, 0, 0}, best * M_PI / 180) * camera.rotation);
  if (turnDegrees) *turnDegrees = best;
  return turned;
}

}  // namespace ms
