#include "sketch/tpose_figure.h"

#include <cmath>

namespace ms {

namespace {
// Canvas direction (y down) of each bone in the canonical front-view T-pose.
Vec2 boneDirection(SketchJoint parent, SketchJoint child) {
  using J = SketchJoint;
  const double shoulderUp = std::sin(0.5), shoulderOut = std::cos(0.5);  // about 29 degrees above horizontal
  const double hipDown = std::sin(0.6), hipOut = std::cos(0.6);
  switch (child) {
    case J::spine: case J::neck: case J::head: return {0, -1};
    case J::l_shoulder: return {shoulderOut, -shoulderUp};
    case J::r_shoulder: return {-shoulderOut, -shoulderUp};
    case J::l_elbow: case J::l_wrist: return {1, 0};
    case J::r_elbow: case J::r_wrist: return {-1, 0};
    case J::l_hip: return {hipOut, hipDown};
    case J::r_hip: return {-hipOut, hipDown};
    default: return {0, 1};  // knees, ankles
  }
  (void)parent;
}
}  // namespace

Figure tposeFigure(const std::vector<double>& boneLengths, Vec2 rootCanvas, double pixelsPerUnit) {
  Figure f;
  f.set(SketchJoint::root, rootCanvas);
  const auto& bones = sketchBones();
  for (size_t b = 0; b < bones.size() && b < boneLengths.size(); ++b) {
    auto [parent, child] = bones[b];
    if (isOptional(child) || boneLengths[b] <= 0 || !f.has(parent)) continue;
    Vec2 a = f.at(parent);
    Vec2 c = a + boneDirection(parent, child) * (boneLengths[b] * pixelsPerUnit);
    f.set(child, c);
    Stroke s;
    s.points = {{a.x, a.y, 0, 1}, {c.x, c.y, 0.05, 1}};
    f.strokes.push_back(std::move(s));
  }
  return f;
}

double tposeScaleForHeight(const std::vector<double>& boneLengths, double heightPixels) {
  Figure unit = tposeFigure(boneLengths, {0, 0}, 1.0);
  double top = 0, bottom = 0;
  for (auto& j : unit.joints)
    if (j) top = std::min(top, j->y), bottom = std::max(bottom, j->y);
  double h = bottom - top;
  return h > 0 ? heightPixels / h : 1.0;
}

}  // namespace ms
