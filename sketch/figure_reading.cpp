#include "sketch/figure_reading.h"

#include <algorithm>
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

void turnSubtree(Figure& f, SketchJoint j, Vec2 pivot, double radians) {
  if (f.has(j)) {
    const Vec2 v = f.at(j) - pivot;
    const double c = std::cos(radians), s = std::sin(radians);
    f.set(j, pivot + Vec2{c * v.x - s * v.y, s * v.x + c * v.y});
  }
  for (auto [p, ch] : sketchBones())
    if (p == j) turnSubtree(f, ch, pivot, radians);
}

namespace {

using J = SketchJoint;
constexpr J kHips[2] = {J::l_hip, J::r_hip};

// -1 where leg k's hip lies left of the other's on the canvas, +1 right; 0 within 2 px.
double sideOf(const Figure& f, int k) {
  if (!f.has(J::l_hip) || !f.has(J::r_hip)) return 0;
  const double dx = f.at(kHips[k]).x - f.at(kHips[1 - k]).x;
  return std::abs(dx) > 2 ? (dx < 0 ? -1.0 : 1.0) : 0.0;
}

double spread(const Figure& f, J a, J b) { return f.has(a) && f.has(b) ? length(f.at(a) - f.at(b)) : 0; }

}  // namespace

LegSplay readLegSplay(const Figure& t, const DrawingImprecision& imp, double toleranceRad) {
  LegSplay out;
  for (J j : {J::l_hip, J::r_hip, J::l_ankle, J::r_ankle, J::l_shoulder, J::r_shoulder, J::l_wrist, J::r_wrist, J::neck,
              J::root})
    if (!t.has(j)) return out;
  // Down as the T-pose is read: perpendicular to its arms held out (each shoulder to its wrist: level
  // wherever the shoulders are drawn), on the side of its root from its neck.
  const Vec2 la = t.at(J::l_wrist) - t.at(J::l_shoulder), ra = t.at(J::r_shoulder) - t.at(J::r_wrist);
  if (!(length(la) > 1 && length(ra) > 1)) return out;
  const Vec2 across = la * (1.0 / length(la)) + ra * (1.0 / length(ra));
  if (!(length(across) > 0.5)) return out;  // arms not held out to either side
  Vec2 down = Vec2{-across.y, across.x} * (1.0 / length(across));
  const Vec2 body = t.at(J::root) - t.at(J::neck);
  if (down.x * body.x + down.y * body.y < 0) down = down * -1.0;
  for (int k = 0; k < 2; ++k) {
    const double side = sideOf(t, k);
    const Vec2 leg = t.at(k == 0 ? J::l_ankle : J::r_ankle) - t.at(kHips[k]);
    const double L = length(leg);
    if (side == 0 || !(L > 1)) continue;
    // Signed angle from `down` to the leg (canvas sense: + turns a downward bone to the left), outward > 0.
    const double turn = std::atan2(down.x * leg.y - down.y * leg.x, down.x * leg.x + down.y * leg.y);
    const double outward = -side * turn;
    const double dead = std::max(0.0, toleranceRad) + 2 * std::sqrt(2.0) * std::max(0.0, imp.jitterPx) / L;
    out.outwardRad[size_t(k)] = std::copysign(std::max(0.0, std::abs(outward) - dead), outward);
  }
  return out;
}

Figure withoutLegSplay(const Figure& f, const Figure& t, const LegSplay& splay) {
  Figure out = f;
  if (!splay.any() || !f.has(J::l_hip) || !f.has(J::r_hip)) return out;
  const double hips = spread(t, J::l_hip, J::r_hip), shoulders = spread(t, J::l_shoulder, J::r_shoulder);
  double shown = 0;
  if (hips > 1) shown = std::max(shown, spread(f, J::l_hip, J::r_hip) / hips);
  if (shoulders > 1) shown = std::max(shown, spread(f, J::l_shoulder, J::r_shoulder) / shoulders);
  shown = std::min(shown, 1.0);
  for (int k = 0; k < 2; ++k) {
    const double side = sideOf(f, k) != 0 ? sideOf(f, k) : sideOf(t, k);
    if (side == 0 || splay.outwardRad[size_t(k)] == 0) continue;
    turnSubtree(out, k == 0 ? J::l_knee : J::r_knee, f.at(kHips[k]), side * splay.outwardRad[size_t(k)] * shown);
  }
  return out;
}

SketchDocument withoutLegSplay(const SketchDocument& d, const LegSplay& splay) {
  SketchDocument out = d;
  if (!splay.any()) return out;
  out.tpose = withoutLegSplay(d.tpose, d.tpose, splay);
  out.initial = withoutLegSplay(d.initial, d.tpose, splay);
  out.closing = withoutLegSplay(d.closing, d.tpose, splay);
  moveLinesWithJoints(d, out);
  return out;
}

SketchDocument withoutItsLegSplay(const SketchDocument& d) {
  return withoutLegSplay(d, readLegSplay(d.tpose, estimateImprecision(d.tpose)));
}

namespace {

constexpr J kLimbs[4][3] = {{J::l_shoulder, J::l_elbow, J::l_wrist},
                            {J::r_shoulder, J::r_elbow, J::r_wrist},
                            {J::l_hip, J::l_knee, J::l_ankle},
                            {J::r_hip, J::r_knee, J::r_ankle}};

}  // namespace

void moveSubtree(Figure& f, J j, Vec2 by) {
  if (f.has(j)) f.set(j, f.at(j) + by);
  for (auto [p, ch] : sketchBones())
    if (p == j) moveSubtree(f, ch, by);
}

LimbLengthening readLimbLengthening(const Figure& f, const Figure& t, const DrawingImprecision& imp) {
  LimbLengthening out;
  for (int k = 0; k < 4; ++k) {
    std::array<double, 2> factor{1, 1};
    for (int b = 0; b < 2; ++b) {
      const std::optional<DrawnBone> bone = readDrawnBone(f, t, kLimbs[k][b], kLimbs[k][b + 1]);
      if (!bone) {
        factor = {1, 1};
        break;
      }
      const double bound =
          1 + std::sqrt(2.0) * std::max(0.0, imp.lengthSigma) + 2 * std::max(0.0, imp.jitterPx) / bone->tposeLengthPx;
      if (bone->foreshortening > bound) factor[size_t(b)] = bone->foreshortening / bound;
    }
    out.factor[size_t(k)] = factor;
  }
  return out;
}

Figure withoutLimbLengthening(const Figure& f, const LimbLengthening& l) {
  Figure out = f;
  for (int k = 0; k < 4; ++k) {
    const J* limb = kLimbs[k];
    if (!f.has(limb[0]) || !f.has(limb[1]) || !f.has(limb[2])) continue;
    for (int b = 0; b < 2; ++b) {
      const double by = l.factor[size_t(k)][size_t(b)];
      if (by == 1 || !(by > 0)) continue;
      // The bone as drawn, shortened, from where its parent joint now is.
      const Vec2 bone = f.at(limb[b + 1]) - f.at(limb[b]);
      moveSubtree(out, limb[b + 1], out.at(limb[b]) + bone * (1 / by) - out.at(limb[b + 1]));
    }
  }
  return out;
}

SketchDocument withoutItsLimbLengthening(const SketchDocument& d) {
  const DrawingImprecision imp = estimateImprecision(d.tpose);
  const LimbLengthening a = readLimbLengthening(d.initial, d.tpose, imp);
  const LimbLengthening b = readLimbLengthening(d.closing, d.tpose, imp);
  SketchDocument out = d;
  if (!a.any() && !b.any()) return out;
  out.initial = withoutLimbLengthening(d.initial, a);
  out.closing = withoutLimbLengthening(d.closing, b);
  moveLinesWithJoints(d, out);
  return out;
}

double readPostureHipNarrowing(const SketchDocument& d, const DrawingImprecision& imp, double frontalShare) {
  const Figure& t = d.tpose;
  const double hips = spread(t, J::l_hip, J::r_hip), shoulders = spread(t, J::l_shoulder, J::r_shoulder);
  if (!(hips > 1 && shoulders > 1) || !t.has(J::root)) return 1;
  double q = 0;
  for (const Figure* f : {&d.initial, &d.closing}) {
    const double s = spread(*f, J::l_shoulder, J::r_shoulder) / shoulders;
    if (!(s >= frontalShare) || !f->has(J::root)) continue;
    q = std::max(q, spread(*f, J::l_hip, J::r_hip) / hips / s);
  }
  if (!(q > 0)) return 1;
  const double jitter = std::max(0.0, imp.jitterPx);
  const double sigma = std::max(0.0, imp.lengthSigma);
  const double bound = 1 + std::sqrt(2 * sigma * sigma + 4 * jitter * jitter / (hips * hips) +
                                     4 * jitter * jitter / (shoulders * shoulders));
  return std::max(1.0, 1 / (q * bound));
}

SketchDocument withoutPostureHipNarrowing(const SketchDocument& d, double factor) {
  SketchDocument out = d;
  if (factor == 1 || !(factor > 0)) return out;
  for (Figure* f : {&out.initial, &out.closing}) {
    if (!f->has(J::root)) continue;
    const Vec2 root = f->at(J::root);
    for (J hip : kHips)
      if (f->has(hip)) moveSubtree(*f, hip, (f->at(hip) - root) * (factor - 1));
  }
  moveLinesWithJoints(d, out);
  return out;
}

SketchDocument withoutItsPostureHipNarrowing(const SketchDocument& d) {
  const double factor = readPostureHipNarrowing(d, estimateImprecision(d.tpose));
  return withoutPostureHipNarrowing(d, factor);
}

SketchDocument withoutHandsHabits(const SketchDocument& d, const HandsHabits& h) {
  SketchDocument out = h.postureHips ? withoutItsPostureHipNarrowing(d) : d;
  if (h.limbLengthening) out = withoutItsLimbLengthening(out);
  if (h.legSplay) out = withoutItsLegSplay(out);
  return out;
}

void moveLinesWithJoints(const SketchDocument& before, SketchDocument& after) {
  for (size_t k = 0; k < after.trajectories.size() && k < before.trajectories.size(); ++k) {
    Trajectory& tr = after.trajectories[k];
    const J j = tr.joint;
    if (tr.points.size() < 2 || !before.initial.has(j) || !before.closing.has(j) || !after.initial.has(j) ||
        !after.closing.has(j))
      continue;
    const Vec2 d0 = after.initial.at(j) - before.initial.at(j), d1 = after.closing.at(j) - before.closing.at(j);
    const size_t n = tr.points.size();
    for (size_t i = 0; i < n; ++i) {
      const double s = double(i) / double(n - 1);
      tr.points[i].x += d0.x * (1 - s) + d1.x * s, tr.points[i].y += d0.y * (1 - s) + d1.y * s;
    }
  }
}

}  // namespace ms
