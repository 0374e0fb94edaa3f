#include "sketch/figure_reading.h"

#include <cmath>

namespace ms {

std::optional<DrawnBone> readDrawnBone(const Figure& figure, const Figure& tpose, SketchJoint parent,
                                       SketchJoint child) {
  if (!figure.has(parent) || !figure.has(child) || !tpose.has(parent) || !tpose.has(child)) return std::nullopt;
  const double full = length(tpose.at(child) - tpose.at(parent));
  if (!(full >= 1.0)) return std::nullopt;
  const Vec2 v = figure.at(child) - figure.at(parent);
  DrawnBone b;
  b.lengthPx = length(v);
  b.tposeLengthPx = full;
  b.foreshortening = b.lengthPx / full;
  b.direction = b.lengthPx > 1e-9 ? v * (1.0 / b.lengthPx) : Vec2{0, 0};
  return b;
}

DrawingImprecision estimateImprecision(const Figure& t) {
  using J = SketchJoint;
  const J limbs[4][2][3] = {{{J::l_shoulder, J::l_elbow, J::l_wrist}, {J::r_shoulder, J::r_elbow, J::r_wrist}},
                            {{J::l_hip, J::l_knee, J::l_ankle}, {J::r_hip, J::r_knee, J::r_ankle}},
                            {{J::l_shoulder, J::l_elbow, J::l_wrist}, {J::r_shoulder, J::r_elbow, J::r_wrist}},
                            {{J::l_hip, J::l_knee, J::l_ankle}, {J::r_hip, J::r_knee, J::r_ankle}}};
  auto has = [&](const J* l) { return t.has(l[0]) && t.has(l[1]) && t.has(l[2]); };
  double len2 = 0, off2 = 0;
  int lenN = 0, offN = 0;
  // Rows 0-1: the proximal bones (k = 0) and rows 2-3 the distal ones (k = 1).
  for (int row = 0; row < 4; ++row) {
    const J* a = limbs[row][0];
    const J* b = limbs[row][1];
    if (!has(a) || !has(b)) continue;
    const int k = row < 2 ? 0 : 1;
    const double la = length(t.at(a[k + 1]) - t.at(a[k])), lb = length(t.at(b[k + 1]) - t.at(b[k]));
    if (la + lb < 2.0) continue;
    const double e = (la - lb) / (la + lb);
    len2 += e * e, ++lenN;
  }
  for (int row = 0; row < 2; ++row)
    for (const J* l : limbs[row]) {
      if (!has(l)) continue;
      const Vec2 s = t.at(l[0]), w = t.at(l[2]), m = t.at(l[1]);
      const Vec2 d = w - s;
      const double L = length(d);
      if (L < 2.0) continue;
      const double off = std::abs(d.x * (m.y - s.y) - d.y * (m.x - s.x)) / L;
      off2 += off * off, ++offN;
    }
  DrawingImprecision out;
  if (lenN > 0) out.lengthSigma = std::sqrt(2.0) * std::sqrt(len2 / lenN);
  if (offN > 0) out.jitterPx = std::sqrt(off2 / offN) / 1.22;
  return out;
}

}  // namespace ms
