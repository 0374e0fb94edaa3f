// Scaled orthographic camera of a sketch (paper 001, section 4.1): the view
// looks along -Z with Y up; canvas pixels have x right and y down.
//
//   view   = rotation * world                    (file units, e.g. cm)
//   canvas = (scale * view.x + offset.x, -scale * view.y + offset.y)
//
// `rotation` aligns a 3D pose to the drawing (it includes the body's turn
// toward the viewer); depth is view.z (larger = nearer the viewer).
#pragma once

#include "motion/math.h"

namespace ms {

struct SketchCamera {
  Quat rotation;       // world -> view
  double scale = 1.0;  // canvas pixels per file unit, > 0
  Vec2 offset;         // canvas pixel where the view origin lands

  Vec3 toView(Vec3 world) const { return ms::rotate(rotation, world); }
  Vec2 project(Vec3 world) const {
    Vec3 v = toView(world);
    return {scale * v.x + offset.x, -scale * v.y + offset.y};
  }
  double depth(Vec3 world) const { return toView(world).z; }
  // The world point at a canvas pixel and view depth.
  Vec3 unproject(Vec2 canvas, double viewDepth) const {
    Vec3 v{(canvas.x - offset.x) / scale, -(canvas.y - offset.y) / scale, viewDepth};
    return ms::rotate(conjugate(rotation), v);
  }
};

}  // namespace ms
