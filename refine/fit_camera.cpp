#include "refine/fit_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "motion/forward_kinematics.h"

namespace ms {

namespace {

struct Pairs {
  std::vector<Vec3> world;
  std::vector<Vec2> canvas;
};

// Closed-form scale and offset for one rotation; rms = inf if the best
// scale is not positive (that rotation would mirror the figure).
CameraFit fitForRotation(const Pairs& p, double yawDeg, double elevDeg) {
  CameraFit fit;
  fit.yawDegrees = yawDeg, fit.elevationDegrees = elevDeg;
  fit.camera.rotation = axisAngle({1, 0, 0}, elevDeg * M_PI / 180) * axisAngle({0, 1, 0}, yawDeg * M_PI / 180);
  const size_t n = p.world.size();
  std::vector<Vec2> a(n);
  Vec2 am{}, cm{};
  for (size_t i = 0; i < n; ++i) {
    Vec3 v = fit.camera.toView(p.world[i]);
    a[i] = {v.x, -v.y};
    am = am + a[i] * (1.0 / n);
    cm = cm + p.canvas[i] * (1.0 / n);
  }
  double num = 0, den = 0;
  for (size_t i = 0; i < n; ++i) num += dot(a[i] - am, p.canvas[i] - cm), den += dot(a[i] - am, a[i] - am);
  double s = den > 0 ? num / den : 0;
  if (!(s > 0)) {
    fit.rmsPx = std::numeric_limits<double>::infinity();
    return fit;
  }
  fit.camera.scale = s;
  fit.camera.offset = cm - am * s;
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    Vec2 d = fit.camera.project(p.world[i]) - p.canvas[i];
    sum += dot(d, d);
  }
  fit.rmsPx = std::sqrt(sum / n);
  fit.joints = int(n);
  return fit;
}

}  // namespace

Expected<CameraFit> fitSketchCamera(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch) {
  if (segment.frameCount < 1) return Error{"", 0, "segment", "has no frames"};
  Pairs p;
  std::pair<int, const Figure*> ends[2] = {{0, &sketch.initial}, {segment.frameCount - 1, &sketch.closing}};
  for (auto [frame, fig] : ends) {
    std::vector<Vec3> P = framePositions(segment, frame);
    for (int k = 0; k < kSketchJointCount; ++k) {
      if (!roles.has(SketchJoint(k)) || !fig->has(SketchJoint(k))) continue;
      p.world.push_back(P[roles[SketchJoint(k)]]);
      p.canvas.push_back(fig->at(SketchJoint(k)));
    }
  }
  if (p.world.size() < 3)
    return Error{"", 0, "initial.joints", "need at least 3 drawn joints to fit the camera, have " +
                                              std::to_string(p.world.size())};
  CameraFit best;
  best.rmsPx = std::numeric_limits<double>::infinity();
  for (double yaw = 0; yaw < 360; yaw += 5)
    for (double elev = -45; elev <= 75; elev += 5) {
      CameraFit f = fitForRotation(p, yaw, elev);
      if (f.rmsPx < best.rmsPx) best = f;
    }
  const double y0 = best.yawDegrees, e0 = best.elevationDegrees;
  for (double dy = -5; dy <= 5; dy += 0.25)
    for (double de = -5; de <= 5; de += 0.25) {
      CameraFit f = fitForRotation(p, y0 + dy, e0 + de);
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

}  // namespace ms
