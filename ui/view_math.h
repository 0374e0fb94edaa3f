// Pure view math for the two views, no ImGui or OpenGL:
//   CanvasView - screen <-> canvas pixels with pan, zoom and rotation;
//   ViewCamera - the 3D viewport's orbit camera (Y up, file units, e.g. cm).
#pragma once

#include <optional>

#include "motion/math.h"

namespace ms::ui {

// Canvas pixels (x right, y down) to screen pixels: the canvas centre lands
// at the panel centre plus `pan`, scaled by fitScale * zoom and turned by
// rotationDegrees (clockwise on screen).
struct CanvasView {
  Vec2 pan;                    // screen pixels
  double zoom = 1.0;           // > 0, relative to fitting the canvas in the panel
  double rotationDegrees = 0;  // canvas rotation on screen
  // Set from the panel every frame.
  Vec2 panelOrigin, panelSize;    // screen pixels
  Vec2 canvasSize{1600, 1000};    // canvas pixels

  double fitScale() const;        // screen pixels per canvas pixel at zoom 1
  double scale() const { return fitScale() * zoom; }
  Vec2 toScreen(Vec2 canvas) const;
  Vec2 toCanvas(Vec2 screen) const;
  // Zooms by `factor` keeping the canvas point under `screenAnchor` fixed.
  void zoomAbout(Vec2 screenAnchor, double factor);
  // Unrotated, centred on the canvas rectangle lo..hi (canvas pixels), which
  // fills the panel as the canvas does at zoom 1. False (the view unchanged)
  // before the panel has a size or for an empty rectangle.
  bool showCanvasRect(Vec2 lo, Vec2 hi);
};

struct ProjectedPoint {
  double x = 0, y = 0;  // viewport pixels, y down
  double depth = 0;     // distance in front of the camera, file units (> 0 visible)
  bool visible = false;
};

struct ViewCamera {
  Vec3 target{0, 90, 0};  // orbit centre, file units
  double yawDegrees = 35, pitchDegrees = 12;
  double distance = 400;       // file units from target
  double fovYDegrees = 40;
  bool orthographic = false;
  std::optional<Quat> fixedRotation;  // world -> view (e.g. the sketch's recovered camera)

  Quat rotation() const;  // world -> view; the view looks along -Z, Y up
  ProjectedPoint project(Vec3 world, double width, double height) const;
  // The world point at viewport pixel (x, y) and `depth` in front of the
  // camera (as project gives it): project(unproject(x, y, d)) = (x, y, d).
  Vec3 unproject(double x, double y, double depth, double width, double height) const;
  // Screen radius in pixels of a world radius at the given depth.
  double pixelRadius(double worldRadius, double depth, double height) const;
  // Orbit / pan / zoom by mouse deltas in pixels.
  void orbit(double dxPixels, double dyPixels);
  void panBy(double dxPixels, double dyPixels, double height);
  void zoomBy(double wheelSteps);
};

}  // namespace ms::ui
