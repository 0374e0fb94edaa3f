#include "testsupport/refine_sketch.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "testsupport/synthetic_sketch.h"

namespace ms {

SketchCamera cameraForClip(const Clip& clip, int frame, double yawDeg, double elevDeg, double heightPx, double W,
                           double H) {
  SketchCamera cam;
  cam.rotation = axisAngle({1, 0, 0}, elevDeg * M_PI / 180) * axisAngle({0, 1, 0}, yawDeg * M_PI / 180);
  std::vector<Vec3> P = framePositions(clip, frame);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  Vec3 centre{};
  for (const Vec3& p : P) {
    Vec3 v = cam.toView(p);
    lo = std::min(lo, v.y), hi = std::max(hi, v.y);
    centre = centre + v * (1.0 / P.size());
  }
  cam.scale = heightPx / std::max(hi - lo, 1e-6);
  cam.offset = {W / 2 - cam.scale * centre.x, H / 2 + cam.scale * (lo + hi) / 2};
  return cam;
}

namespace {
Figure figureOf(const std::vector<Vec3>& P, const JointRoles& roles, const SketchCamera& cam) {
  Figure f;
  for (int k = 0; k < kSketchJointCount; ++k)
    if (roles.has(SketchJoint(k))) f.set(SketchJoint(k), cam.project(P[roles[SketchJoint(k)]]));
  return f;
}
}  // namespace

SketchDocument sketchFromClip(const Clip& clip, const JointRoles& roles, const SketchCamera& cam,
                              const std::vector<SketchJoint>& trajectoryJoints, double W, double H) {
  SketchDocument doc;
  doc.canvasWidth = W, doc.canvasHeight = H;
  // Upright and frontal, as an artist draws it (the rest pose of these
  // files lies along +X), at the camera's scale, centred on the canvas.
  doc.tpose = frontalTPose(clip, roles, 0, cam.scale, Vec2{W / 2, H / 2});
  doc.initial = figureOf(framePositions(clip, 0), roles, cam);
  doc.closing = figureOf(framePositions(clip, clip.frameCount - 1), roles, cam);
  for (SketchJoint j : trajectoryJoints) {
    if (!roles.has(j)) continue;
    Trajectory t;
    t.joint = j;
    for (int f = 0; f < clip.frameCount; ++f) {
      Vec2 p = cam.project(framePositions(clip, f)[roles[j]]);
      t.points.push_back({p.x, p.y, f * clip.frameTime, 1.0});
    }
    doc.trajectories.push_back(std::move(t));
  }
  return doc;
}

void alignClipTo(Clip& clip, const Clip& reference, const JointRoles& roles) {
  double yaw = headingYaw(reference, 0, roles) - headingYaw(clip, 0, roles);
  int root = roles[SketchJoint::root];
  transformClip(clip, yaw, {});
  Vec3 d = framePositions(reference, 0)[root] - framePositions(clip, 0)[root];
  d.y = 0;  // keep each clip on its own floor
  transformClip(clip, 0, d);
}

Clip perturbJoints(const Clip& clip, const JointRoles& roles, const std::vector<SketchJoint>& joints, double ampDeg) {
  Clip out = clip;
  const Skeleton& s = *clip.skeleton;
  const int root = roles[SketchJoint::root];
  std::vector<char> mark(s.jointCount(), 0);
  for (SketchJoint sj : joints) {
    if (!roles.has(sj)) continue;
    for (int j = s.joints[roles[sj]].parent; j >= 0 && j != root; j = s.joints[j].parent) mark[j] = 1;
  }
  const double amp = ampDeg * M_PI / 180;
  for (int f = 0; f < clip.frameCount; ++f) {
    double phase = 2 * M_PI * f / std::max(1, clip.frameCount - 1);
    for (int j = 0; j < s.jointCount(); ++j) {
      if (!mark[j]) continue;
      Quat q = axisAngle({1, 0, 0}, amp * std::sin(phase + j)) * axisAngle({0, 0, 1}, amp * std::cos(phase + 2 * j));
      out.rotation(f, j) = normalized(clip.rotation(f, j) * q);
    }
  }
  return out;
}

void moveClosingFigure(SketchDocument& sketch, Vec2 by, bool linesFollow) {
  for (auto& j : sketch.closing.joints)
    if (j) *j = *j + by;
  if (!linesFollow) return;
  for (Trajectory& t : sketch.trajectories)
    for (size_t i = 0; i < t.points.size(); ++i) {
      const double share = t.points.size() > 1 ? double(i) / double(t.points.size() - 1) : 1.0;
      t.points[i].x += by.x * share, t.points[i].y += by.y * share;
    }
}

Vec2 rootTravel(const Clip& clip, int rootJoint) {
  const Vec3 d =
      framePositions(clip, clip.frameCount - 1)[size_t(rootJoint)] - framePositions(clip, 0)[size_t(rootJoint)];
  return Vec2{d.x, d.z};
}

}  // namespace ms
