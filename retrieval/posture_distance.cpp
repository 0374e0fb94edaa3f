#include "retrieval/posture_distance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "motion/joint_roles.h"
#include "retrieval/posture_kernel.h"

namespace ms {

namespace {
// Width and height of the figure's bounding box. A figure seen exactly
// edge-on can have a (near) zero-width box; each side is kept at least a
// tenth of the other so the division stays finite.
Vec2 boundingBoxSides(std::span<const Vec2, kPostureJoints> j) {
  double minX = j[0].x, maxX = j[0].x, minY = j[0].y, maxY = j[0].y;
  for (const Vec2& p : j) {
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  }
  double w = maxX - minX, h = maxY - minY, big = std::max({w, h, 1e-12});
  return {std::max(w, 0.1 * big), std::max(h, 0.1 * big)};
}
}  // namespace

double angleDifference(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2 * std::numbers::pi);
  return d > std::numbers::pi ? 2 * std::numbers::pi - d : d;
}

double footCost(Vec2 projected, Vec2 drawn, double sigmaPx, double cap) {
  const Vec2 d = projected - drawn;
  const double s2 = std::max(sigmaPx * sigmaPx, 1e-12);
  return std::min(cap, (d.x * d.x + d.y * d.y) / (4 * s2));
}

PostureFeatures postureFeatures(std::span<const Vec2, kPostureJoints> j, std::span<const double, 15> ref) {
  PostureFeatures f;
  const auto& bones = sketchBones();
  for (int b = 0; b < 15; ++b) {
    Vec2 d = j[int(bones[b].second)] - j[int(bones[b].first)];
    f.angle[b] = std::atan2(d.x, d.y);  // angle to +Y
    f.ratio[b] = ref[b] > 0 ? length(d) / ref[b] : 0;
  }
  const Vec2 box = boundingBoxSides(j);
  for (int i = 1; i < kPostureJoints; ++i) f.relative[i - 1] = {(j[i].x - j[0].x) / box.x, (j[i].y - j[0].y) / box.y};
  return f;
}

double postureDistance(const PostureFeatures& p, const PostureFeatures& s, const PostureWeights& w) {
  double angles = 0, ratios = 0, positions = 0;
  for (int i = 0; i < 15; ++i) {
    angles += angleDifference(s.angle[i], p.angle[i]);
    ratios += std::abs(s.ratio[i] - p.ratio[i]);
    positions += length(s.relative[i] - p.relative[i]);
  }
  return w.boneAngle * angles + w.lengthRatio * ratios + w.position * positions;
}

double postureDistanceFast(std::span<const Vec2, kPostureJoints> j, std::span<const double, 15> ref,
                           const PostureFeatures& s, const PostureWeights& w) {
  const auto& bones = sketchBones();
  double angles = 0, ratios = 0, positions = 0;
  for (int b = 0; b < 15; ++b) {
    const Vec2 d = j[int(bones[b].second)] - j[int(bones[b].first)];
    double a = std::abs(double(fastAtan2(float(d.x), float(d.y))) - s.angle[b]);
    if (a > std::numbers::pi) a = 2 * std::numbers::pi - a;
    angles += a;
    ratios += std::abs(s.ratio[b] - (ref[b] > 0 ? length(d) / ref[b] : 0));
  }
  const Vec2 box = boundingBoxSides(j);
  const double iw = 1 / box.x, ih = 1 / box.y;
  for (int i = 1; i < kPostureJoints; ++i)
    positions += length(s.relative[i - 1] - Vec2{(j[i].x - j[0].x) * iw, (j[i].y - j[0].y) * ih});
  return w.boneAngle * angles + w.lengthRatio * ratios + w.position * positions;
}

}  // namespace ms
