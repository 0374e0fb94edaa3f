#include "retrieval/drawn_proportions.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "motion/joint_roles.h"
#include "sketch/figure_reading.h"

namespace ms {

namespace {

// Parts of the 15 posture bones (sketchBones() order): root-spine and
// spine-neck the torso, neck-head the head, spine-shoulders, upper and
// lower arms, root-hips, thighs and shins.
constexpr std::array<int, 15> kPart = {0, 0, 1, 2, 3, 3, 2, 3, 3, 4, 5, 5, 4, 5, 5};
constexpr int kParts = 6;

Figure rebuilt(const Figure& f, const DrawnProportions& p) {
  Figure out = f;
  const auto& bones = sketchBones();
  for (size_t b = 0; b < bones.size(); ++b) {
    auto [parent, child] = bones[b];
    if (!f.has(parent) || !f.has(child) || !out.has(parent)) continue;
    const double k = b < 15 ? p.boneFactor[b] : 1;  // toes: as drawn, on the moved ankle
    out.set(child, out.at(parent) + (f.at(child) - f.at(parent)) * k);
  }
  return out;
}

}  // namespace

DrawnProportions drawnProportions(const Figure& tpose, const std::array<double, 15>& L, double tolerance,
                                  double jitterPx) {
  const auto& bones = sketchBones();
  std::array<double, 15> drawn{};
  double sumDrawn = 0, sum3D = 0;
  for (int b = 0; b < 15; ++b) {
    auto [p, c] = bones[b];
    drawn[b] = tpose.has(p) && tpose.has(c) ? length(tpose.at(c) - tpose.at(p)) : 0;
    sumDrawn += drawn[b], sum3D += L[b];
  }
  const double scale = sum3D > 0 ? sumDrawn / sum3D : 1;  // tposeScale
  std::array<double, kParts> want{}, have{}, count{};
  for (int b = 0; b < 15; ++b) want[kPart[b]] += scale * L[b], have[kPart[b]] += drawn[b], count[kPart[b]] += 1;
  DrawnProportions out;
  for (int b = 0; b < 15; ++b) {
    const int part = kPart[b];
    const double k0 = have[part] > 1e-9 ? std::clamp(want[part] / have[part], 0.4, 2.5) : 1.0;
    const double t =
        std::max(0.0, tolerance) + 2 * std::max(0.0, jitterPx) * std::sqrt(count[part]) / std::max(have[part], 1e-9);
    const double l = std::log(k0), dead = std::log1p(t);
    out.boneFactor[b] = std::exp(std::copysign(std::max(0.0, std::abs(l) - dead), l));
  }
  return out;
}

SketchDocument inLibraryProportions(const SketchDocument& drawn, const std::array<double, 15>& L, double tolerance,
                                    double jitterPx, const HandsHabits& habits) {
  const SketchDocument d = withoutHandsHabits(drawn, habits);
  const DrawnProportions p = drawnProportions(d.tpose, L, tolerance, jitterPx);
  SketchDocument out = d;
  out.tpose = rebuilt(d.tpose, p);
  out.initial = rebuilt(d.initial, p);
  out.closing = rebuilt(d.closing, p);
  for (Trajectory& t : out.trajectories) {
    const SketchJoint j = t.joint;
    if (t.points.size() < 2 || !d.initial.has(j) || !d.closing.has(j)) continue;
    const Vec2 d0 = out.initial.at(j) - d.initial.at(j), d1 = out.closing.at(j) - d.closing.at(j);
    const size_t n = t.points.size();
    for (size_t i = 0; i < n; ++i) {
      const double s = double(i) / double(n - 1);
      t.points[i].x += d0.x * (1 - s) + d1.x * s, t.points[i].y += d0.y * (1 - s) + d1.y * s;
    }
  }
  return out;
}

}  // namespace ms
