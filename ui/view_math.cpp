#include "ui/view_math.h"

#include <algorithm>
#include <cmath>

namespace ms::ui {

namespace {
constexpr double kDeg = M_PI / 180.0;
Vec2 rotate2(Vec2 v, double degrees) {
  double c = std::cos(degrees * kDeg), s = std::sin(degrees * kDeg);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
}  // namespace

double CanvasView::fitScale() const {
  if (canvasSize.x <= 0 || canvasSize.y <= 0 || panelSize.x <= 0 || panelSize.y <= 0) return 1.0;
  return 0.94 * std::min(panelSize.x / canvasSize.x, panelSize.y / canvasSize.y);
}

Vec2 CanvasView::toScreen(Vec2 canvas) const {
  Vec2 centre = panelOrigin + panelSize * 0.5 + pan;
  return centre + rotate2((canvas - canvasSize * 0.5) * scale(), rotationDegrees);
}

Vec2 CanvasView::toCanvas(Vec2 screen) const {
  Vec2 centre = panelOrigin + panelSize * 0.5 + pan;
  return canvasSize * 0.5 + rotate2(screen - centre, -rotationDegrees) * (1.0 / scale());
}

void CanvasView::zoomAbout(Vec2 screenAnchor, double factor) {
  Vec2 c = toCanvas(screenAnchor);
  zoom = std::clamp(zoom * factor, 0.05, 40.0);
  pan = pan + (screenAnchor - toScreen(c));
}

bool CanvasView::showCanvasRect(Vec2 lo, Vec2 hi) {
  const Vec2 size = hi - lo;
  if (panelSize.x <= 0 || panelSize.y <= 0 || !(size.x > 0 || size.y > 0)) return false;
  rotationDegrees = 0;
  const double wanted =
      0.94 * std::min(size.x > 0 ? panelSize.x / size.x : 1e300, size.y > 0 ? panelSize.y / size.y : 1e300);
  zoom = std::clamp(wanted / fitScale(), 0.05, 40.0);
  pan = ((lo + hi) * 0.5 - canvasSize * 0.5) * -scale();
  return true;
}

Quat ViewCamera::rotation() const {
  if (fixedRotation) return *fixedRotation;
  Quat yaw = axisAngle({0, 1, 0}, -yawDegrees * kDeg);
  Quat pitch = axisAngle({1, 0, 0}, pitchDegrees * kDeg);
  return pitch * yaw;
}

ProjectedPoint ViewCamera::project(Vec3 world, double width, double height) const {
  Vec3 v = ms::rotate(rotation(), world - target);
  double depth = distance - v.z;
  ProjectedPoint p;
  p.depth = depth;
  double f = 0.5 * height / std::tan(0.5 * fovYDegrees * kDeg);
  if (orthographic) {
    double s = f / distance;
    p.x = 0.5 * width + s * v.x;
    p.y = 0.5 * height - s * v.y;
    p.visible = true;
    return p;
  }
  p.visible = depth > 1e-3;
  if (!p.visible) return p;
  p.x = 0.5 * width + f * v.x / depth;
  p.y = 0.5 * height - f * v.y / depth;
  return p;
}

Vec3 ViewCamera::unproject(double x, double y, double depth, double width, double height) const {
  const double f = 0.5 * height / std::tan(0.5 * fovYDegrees * kDeg);
  const double k = orthographic ? distance / f : depth / f;  // world units per pixel
  const Vec3 v{(x - 0.5 * width) * k, -(y - 0.5 * height) * k, distance - depth};
  return target + ms::rotate(conjugate(rotation()), v);
}

double ViewCamera::pixelRadius(double worldRadius, double depth, double height) const {
  double f = 0.5 * height / std::tan(0.5 * fovYDegrees * kDeg);
  return orthographic ? f * worldRadius / distance : f * worldRadius / std::max(depth, 1e-3);
}

void ViewCamera::orbit(double dx, double dy) {
  fixedRotation.reset();
  yawDegrees += dx * 0.4;
  pitchDegrees = std::clamp(pitchDegrees + dy * 0.4, -89.0, 89.0);
}

void ViewCamera::panBy(double dx, double dy, double height) {
  double f = 0.5 * height / std::tan(0.5 * fovYDegrees * kDeg);
  double unitsPerPixel = distance / f;
  Quat inv = conjugate(rotation());
  target = target - ms::rotate(inv, Vec3{dx * unitsPerPixel, -dy * unitsPerPixel, 0});
}

void ViewCamera::zoomBy(double steps) { distance = std::clamp(distance * std::pow(0.88, steps), 20.0, 20000.0); }

}  // namespace ms::ui
