#include "refine/metrics.h"

#include <algorithm>
#include <cmath>

#include "motion/forward_kinematics.h"
#include "refine/detail/frame_deltas.h"
#include "refine/pen_timing.h"
#include "refine/trajectory.h"
#include "sketch/ink.h"

namespace ms {

double figureErrorPx(const Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                     const SketchCamera& camera) {
  std::vector<Vec3> P = framePositions(clip, frame);
  double sum = 0;
  int count = 0;
  for (int s = 0; s < kSketchJointCount; ++s) {
    if (!roles.has(SketchJoint(s)) || !figure.has(SketchJoint(s))) continue;
    Vec2 d = camera.project(P[roles[SketchJoint(s)]]) - figure.at(SketchJoint(s));
    sum += dot(d, d);
    ++count;
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

namespace {
// A bone counts as unmet this far beyond its tolerance (a solve stops at
// the tolerance's edge): 1 degree, 0.03 of its length.
constexpr double kUnmetAngleRad = M_PI / 180, kUnmetForeshortening = 0.03;
}  // namespace

BoneTolerance boneTolerance(const DrawnBone& b, const DrawingImprecision& imp) {
  const double jitter = 1.5 * std::sqrt(2.0) * imp.jitterPx;
  BoneTolerance t;
  t.angleRad = std::atan2(jitter, std::max(b.lengthPx, 1.0)) + 0.1 * M_PI / 180;
  t.foreshortening = imp.lengthSigma + jitter / std::max(b.tposeLengthPx, 1.0) + 0.002;
  return t;
}

FigureAgreement figureAgreement(const Clip& clip, int frame, const JointRoles& roles, const Figure& figure,
                                const Figure& tpose, const SketchCamera& camera, const DrawingImprecision& imp) {
  FigureAgreement a;
  const std::vector<Vec3> P = framePositions(clip, frame);
  for (int k = 0; k < 15; ++k) {  // the stick figure's bones (a frontal T-pose shows no foot's length)
    auto [parent, child] = sketchBones()[k];
    if (!roles.has(parent) || !roles.has(child)) continue;
    const std::optional<DrawnBone> drawn = readDrawnBone(figure, tpose, parent, child);
    if (!drawn) continue;
    const Vec3 bone = P[roles[child]] - P[roles[parent]];
    const double full = camera.scale * length(bone);
    if (!(full > 1e-9)) continue;
    const Vec2 u = camera.project(P[roles[child]]) - camera.project(P[roles[parent]]);
    const double lu = length(u);
    const double angle = lu > 1e-9 && drawn->lengthPx > 1e-9
                             ? std::abs(std::atan2(u.x * drawn->direction.y - u.y * drawn->direction.x,
                                                   u.x * drawn->direction.x + u.y * drawn->direction.y))
                             : 0.0;
    const double fore = std::abs(lu / full - std::min(drawn->foreshortening, 1.0));
    const BoneTolerance tol = boneTolerance(*drawn, imp);
    ++a.bones;
    a.meanAngleDegrees += angle * 180 / M_PI;
    a.meanForeshorteningError += fore;
    if (angle > tol.angleRad + kUnmetAngleRad || fore > tol.foreshortening + kUnmetForeshortening)
      a.unmet.push_back(std::string(sketchJointName(parent)) + "-" + sketchJointName(child));
  }
  if (a.bones) a.meanAngleDegrees /= a.bones, a.meanForeshorteningError /= a.bones;
  return a;
}

std::vector<Vec2> projectedPath(const Clip& clip, int joint, const SketchCamera& camera) {
  std::vector<Vec2> path(clip.frameCount);
  for (int f = 0; f < clip.frameCount; ++f) path[f] = camera.project(framePositions(clip, f)[joint]);
  return path;
}

std::vector<double> keptArcsAlongOrientedLine(const LineTimes& kept, size_t index, const SketchDocument& sketch,
                                              const std::vector<Vec2>& timingPath) {
  if (index >= sketch.trajectories.size()) return {};
  const Trajectory& t = sketch.trajectories[index];
  const bool backward = sketchLineRunsBackward(t, sketch, timingPath);
  LineTime time = index < kept.size() && kept[index].arc.size() == timingPath.size() ? kept[index] : LineTime{};
  if (t.penTiming) time = penPacedLineTime(t, int(timingPath.size()), backward, time);
  if (time.arc.size() != timingPath.size()) return {};
  return measuredFrom(time, backward, strokeLength(t.points)).arc;
}

double trajectoryErrorPx(const Clip& clip, const Clip& timing, const JointRoles& roles,
                         const SketchDocument& sketch, const SketchCamera& camera, const LineTimingOptions& lineTiming,
                         const LineTimes& kept) {
  double sum = 0;
  long count = 0;
  for (size_t i = 0; i < sketch.trajectories.size(); ++i) {
    const Trajectory& t = sketch.trajectories[i];
    if (!roles.has(t.joint) || t.points.size() < 2) continue;
    std::vector<Vec2> path = projectedPath(clip, roles[t.joint], camera);
    std::vector<Vec2> timingPath = projectedPath(timing, roles[t.joint], camera);
    std::vector<Vec2> target = timeDrawnLine(timing, roles, roles[t.joint], camera,
                                             orientedSketchLine(t, sketch, timingPath), lineTiming,
                                             keptArcsAlongOrientedLine(kept, i, sketch, timingPath));
    for (size_t f = 0; f < path.size(); ++f) sum += dot(path[f] - target[f], path[f] - target[f]);
    count += clip.frameCount;
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

double trajectoryNearestErrorPx(const Clip& clip, const JointRoles& roles, const SketchDocument& sketch,
                                const SketchCamera& camera) {
  double sum = 0;
  long count = 0;
  for (const Trajectory& t : sketch.trajectories) {
    if (!roles.has(t.joint) || t.points.size() < 2) continue;
    const std::vector<Vec2> line = strokePolyline(t.points);
    for (const Vec2& p : projectedPath(clip, roles[t.joint], camera)) {
      double best = 1e300;
      for (size_t i = 1; i < line.size(); ++i) {
        const Vec2 a = line[i - 1], d = line[i] - a;
        const double dd = dot(d, d), u = dd > 0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
        const Vec2 q = a + d * u;
        best = std::min(best, dot(p - q, p - q));
      }
      sum += best;
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

std::vector<double> jointJitter(const Clip& clip) {
  const int n = clip.frameCount, J = clip.jointCount();
  std::vector<double> out(J, 0.0);
  if (n < 4) return out;
  std::vector<float> P = clipPositions(clip);
  for (int f = 0; f + 3 < n; ++f)
    for (int j = 0; j < J; ++j) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        auto at = [&](int g) { return double(P[(size_t(g) * J + j) * 3 + k]); };
        double d = at(f + 3) - 3 * at(f + 2) + 3 * at(f + 1) - at(f);
        d2 += d * d;
      }
      out[j] += std::sqrt(d2);
    }
  for (double& v : out) v /= double(n - 3);
  return out;
}

double jitter(const Clip& clip) {
  const std::vector<double> perJoint = jointJitter(clip);
  double sum = 0;
  for (double v : perJoint) sum += v;
  return perJoint.empty() || clip.frameCount < 4 ? 0.0 : sum / double(perJoint.size());
}

double maxBoneLengthChange(const Clip& a, const Clip& b, int rootJoint) {
  const Skeleton& s = *a.skeleton;
  double worst = 0;
  int n = std::min(a.frameCount, b.frameCount);
  for (int f = 0; f < n; ++f) {
    std::vector<Vec3> pa = framePositions(a, f), pb = framePositions(b, f);
    for (int j = 0; j < s.jointCount(); ++j) {
      int p = s.joints[j].parent;
      if (p < 0 || j == rootJoint || !refine_detail::isDescendantOrSelf(s, j, rootJoint)) continue;
      worst = std::max(worst, std::abs(length(pa[j] - pa[p]) - length(pb[j] - pb[p])));
    }
  }
  return worst;
}

}  // namespace ms
