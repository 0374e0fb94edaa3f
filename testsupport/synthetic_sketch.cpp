#include "testsupport/synthetic_sketch.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "motion/forward_kinematics.h"
#include "recon/pelvis_plane.h"

namespace ms {

Quat syntheticViewRotation(double yawDegrees, double elevationDegrees) {
  const double d = std::numbers::pi / 180;
  return rotationX(elevationDegrees * d) * rotationY(yawDegrees * d);
}

namespace {

using Joints = std::array<std::optional<Vec2>, kSketchJointCount>;

// Redraws a figure from the root outward with each bone scaled by its own
// factor (bone order of sketchBones() has parents first).
void scaleBones(Joints& j, std::mt19937& rng, double e) {
  if (e <= 0) return;
  std::uniform_real_distribution<double> u(1 - e, 1 + e);
  Joints out = j;
  for (auto [p, c] : sketchBones()) {
    if (!j[int(p)] || !j[int(c)]) continue;
    out[int(c)] = *out[int(p)] + (*j[int(c)] - *j[int(p)]) * u(rng);
  }
  j = out;
}

void jitter(Joints& j, std::mt19937& rng, double sigma) {
  if (sigma <= 0) return;
  std::normal_distribution<double> n(0, sigma);
  for (auto& p : j)
    if (p) p = Vec2{p->x + n(rng), p->y + n(rng)};
}

Figure toFigure(const Joints& j) {
  Figure f;
  f.joints = j;
  return f;
}

}  // namespace

void addFigureNoise(Figure& figure, std::mt19937& rng, double boneLengthError, double jitterPx) {
  scaleBones(figure.joints, rng, boneLengthError);
  jitter(figure.joints, rng, jitterPx);
}

Figure frontalTPose(const Clip& clip, const JointRoles& roles, int frame, double pxPerUnit, Vec2 rootCanvas) {
  // Torso bones keep their direction in the body's frontal plane; limbs
  // straight out / down.
  const double s = pxPerUnit;
  auto p0 = framePositions(clip, frame);
  auto at = [&](SketchJoint j) { return p0[roles[j]]; };
  Vec3 lateral = at(SketchJoint::l_hip) - at(SketchJoint::r_hip);
  lateral.y = 0;
  lateral = normalized(lateral);
  const Vec3 up{0, 1, 0};
  Joints tpose;
  tpose[int(SketchJoint::root)] = rootCanvas;
  for (auto [p, c] : sketchBones()) {
    if (!roles.has(p) || !roles.has(c)) continue;
    Vec3 v = at(c) - at(p);
    double len = length(v);
    Vec2 dir;  // view plane, y up
    switch (c) {
      case SketchJoint::l_elbow: case SketchJoint::l_wrist: dir = {1, 0}; break;
      case SketchJoint::r_elbow: case SketchJoint::r_wrist: dir = {-1, 0}; break;
      case SketchJoint::l_knee: case SketchJoint::l_ankle: case SketchJoint::r_knee: case SketchJoint::r_ankle:
        dir = {0, -1}; break;
      case SketchJoint::l_toe: case SketchJoint::r_toe: dir = {0, -1}; break;
      default: {
        // Frontal view: the character's left is the viewer's right (+x).
        Vec2 d{dot(v, lateral), dot(v, up)};
        dir = length(d) > 1e-9 ? d * (1 / length(d)) : Vec2{0, 1};
      }
    }
    Vec2 parent = *tpose[int(p)];
    tpose[int(c)] = Vec2{parent.x + dir.x * len * s, parent.y - dir.y * len * s};
  }
  return toFigure(tpose);
}

Expected<SyntheticSketch> syntheticSketchWithCamera(const Clip& clip, const JointRoles& roles, int start, int end,
                                                    double yawDegrees, double elevationDegrees,
                                                    const SketchNoise& noise, std::uint32_t seed) {
  if (!clip.skeleton || start < 0 || end <= start || end >= clip.frameCount)
    return Error{"", 0, "segment",
                 "frames " + std::to_string(start) + ".." + std::to_string(end) + " not inside clip '" + clip.name +
                     "' of " + std::to_string(clip.frameCount) + " frames"};
  std::mt19937 rng(seed);
  SyntheticSketch out;
  SketchDocument& doc = out.doc;
  doc.canvasWidth = noise.canvasWidth, doc.canvasHeight = noise.canvasHeight;
  const double s = noise.scalePxPerUnit;

  auto p0 = framePositions(clip, start);
  doc.tpose = frontalTPose(clip, roles, start, s, Vec2{doc.canvasWidth / 2, doc.canvasHeight * 0.55});
  addFigureNoise(doc.tpose, rng, noise.boneLengthError, noise.jointJitterPx);

  // Postures under the view; the figure placed on the canvas.
  SketchCamera cam{syntheticViewRotation(yawDegrees, elevationDegrees), s, {0, 0}};
  auto p1 = framePositions(clip, end);
  std::array<std::vector<Vec3>*, 2> poses = {&p0, &p1};
  double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
  std::vector<std::vector<Vec3>> paths;
  std::vector<SketchJoint> candidates = {SketchJoint::l_wrist, SketchJoint::r_wrist, SketchJoint::l_ankle,
                                         SketchJoint::r_ankle, SketchJoint::head, SketchJoint::root};
  std::vector<std::vector<Vec3>> world(candidates.size());
  for (int f = start; f <= end; ++f) {
    auto pf = framePositions(clip, f);
    for (size_t c = 0; c < candidates.size(); ++c) world[c].push_back(pf[roles[candidates[c]]]);
    for (int j = 0; j < kSketchJointCount; ++j)
      if (roles.joint[j] >= 0) {
        Vec2 q = cam.project(pf[roles.joint[j]]);
        minX = std::min(minX, q.x), maxX = std::max(maxX, q.x), minY = std::min(minY, q.y), maxY = std::max(maxY, q.y);
      }
  }
  const double margin = 40;
  std::uniform_real_distribution<double> u01(0, 1);
  double spanX = std::max(0.0, doc.canvasWidth - 2 * margin - (maxX - minX));
  double spanY = std::max(0.0, doc.canvasHeight - 2 * margin - (maxY - minY));
  double fx = noise.randomPlacement ? u01(rng) : 0.5, fy = noise.randomPlacement ? u01(rng) : 0.5;
  cam.offset = {margin + fx * spanX - minX, margin + fy * spanY - minY};
  out.camera = cam;
  for (int k = 0; k < 2; ++k) {
    Joints j;
    for (int i = 0; i < kSketchJointCount; ++i)
      if (roles.joint[i] >= 0) j[i] = cam.project((*poses[k])[roles.joint[i]]);
    Figure& f = k == 0 ? doc.initial : doc.closing;
    f = toFigure(j);
    addFigureNoise(f, rng, noise.boneLengthError, noise.jointJitterPx);
  }

  // Motion lines of the joints whose projected paths are longest.
  std::vector<std::pair<double, size_t>> lengths;
  for (size_t c = 0; c < candidates.size(); ++c) {
    double L = 0;
    for (size_t f = 1; f < world[c].size(); ++f) L += length(cam.project(world[c][f]) - cam.project(world[c][f - 1]));
    lengths.push_back({-L, c});
  }
  std::sort(lengths.begin(), lengths.end());
  std::normal_distribution<double> n(0, std::max(1e-12, noise.trajectoryJitterPx));
  for (int t = 0; t < std::min<int>(noise.trajectories, int(lengths.size())); ++t) {
    const auto& path = world[lengths[t].second];
    Trajectory tr;
    tr.joint = candidates[lengths[t].second];
    const int K = std::max(2, noise.trajectoryPoints);
    std::vector<double> ts(K);
    for (int k = 0; k < K; ++k) ts[k] = noise.unevenSampling && k > 0 && k < K - 1 ? u01(rng) : double(k) / (K - 1);
    std::sort(ts.begin(), ts.end());
    for (double tt : ts) {
      double x = tt * (path.size() - 1);
      size_t i = std::min(path.size() - 2, size_t(x));
      Vec2 q = cam.project(lerp(path[i], path[i + 1], x - double(i)));
      InkPoint ip;
      ip.x = q.x + (noise.trajectoryJitterPx > 0 ? n(rng) : 0);
      ip.y = q.y + (noise.trajectoryJitterPx > 0 ? n(rng) : 0);
      ip.t = tt * (end - start) * clip.frameTime;
      tr.points.push_back(ip);
    }
    doc.trajectories.push_back(std::move(tr));
    out.trajectoryJoints.push_back(candidates[lengths[t].second]);
  }
  return out;
}

}  // namespace ms
