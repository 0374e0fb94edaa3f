// Shared by the sketch and UI tests: pen strokes and a drawn stick figure
// made of straight pieces (canvas pixels, y down; 10 ms between points).
#pragma once

#include <initializer_list>
#include <vector>

#include "sketch/document.h"

namespace ms::test {

// Points along the corners' segments, perSegment to a segment, and the last corner.
inline std::vector<InkPoint> polyline(std::initializer_list<Vec2> corners, int perSegment) {
  std::vector<InkPoint> out;
  std::vector<Vec2> c(corners);
  for (size_t k = 0; k + 1 < c.size(); ++k)
    for (int i = 0; i < perSegment; ++i) {
      Vec2 p = c[k] + (c[k + 1] - c[k]) * (double(i) / perSegment);
      out.push_back({p.x, p.y, 0.01 * out.size(), 1, 0, 0});
    }
  out.push_back({c.back().x, c.back().y, 0.01 * out.size(), 1, 0, 0});
  return out;
}

// A straight stroke from a to b in n steps (n + 1 points).
inline Stroke lineStroke(Vec2 a, Vec2 b, int n) { return Stroke{polyline({a, b}, n), ""}; }

// Head to hips, arms across at y = 230, two legs from the hips.
inline Figure crossedStickFigure() {
  Figure f;
  f.strokes = {lineStroke({500, 100}, {500, 400}, 30), lineStroke({400, 230}, {600, 230}, 20),
               lineStroke({500, 400}, {450, 550}, 15), lineStroke({500, 400}, {550, 550}, 15)};
  return f;
}
// A T-pose template of the same figure's joints.
inline Figure stickTemplate() {
  Figure t;
  t.set(SketchJoint::head, {0, 0});
  t.set(SketchJoint::neck, {0, 20});
  t.set(SketchJoint::spine, {0, 75});
  t.set(SketchJoint::l_wrist, {100, 75});
  t.set(SketchJoint::r_wrist, {-100, 75});
  t.set(SketchJoint::root, {0, 150});
  t.set(SketchJoint::l_ankle, {50, 225});
  t.set(SketchJoint::r_ankle, {-50, 225});
  return t;
}

}  // namespace ms::test
