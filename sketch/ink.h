// Ink as the pen moves: streaming smoothing of raw pen samples, stroke width
// from pressure, and the eraser's hit test. Canvas pixels, y down.
#pragma once

#include <vector>

#include "sketch/document.h"

namespace ms {

// Streaming smoother: each raw sample pulls the ink point part of the way
// toward it, more when the pen moves fast (fast strokes stay crisp, slow
// wobbly ones get smoothed). strength 0 = raw, 1 = heaviest (never frozen).
struct InkSmoother {
  double strength = 0.5;  // 0..1
  bool started = false;
  InkPoint last;

  void begin() { started = false; }
  // Returns the smoothed point for one raw sample (time, pressure, tilt pass through).
  InkPoint add(const InkPoint& raw);
};

// Whole-stroke smoothing (the same filter run over a finished stroke, with the
// last raw point kept so the stroke still ends where the pen lifted).
std::vector<InkPoint> smoothStroke(const std::vector<InkPoint>& raw, double strength);

// Drops points closer than minSpacing pixels to the previous kept point
// (the first and last are always kept). Keeps files small at high pen rates.
std::vector<InkPoint> thinStroke(const std::vector<InkPoint>& points, double minSpacing);

// Ink width in pixels for a pressure 0..1: from 35% of baseWidth at no
// pressure up to baseWidth at full pressure.
double inkWidth(double pressure, double baseWidth);

// Total polyline length in pixels.
double strokeLength(const std::vector<InkPoint>& points);

// Distance in pixels from p to the nearest segment of the polyline (a
// single point counts as a segment of length 0); infinity when empty.
double distanceToPolyline(const std::vector<InkPoint>& points, Vec2 p);

// Indices of the strokes of `figure` that pass within radius pixels of p.
std::vector<int> strokesNear(const Figure& figure, Vec2 p, double radius);

}  // namespace ms
