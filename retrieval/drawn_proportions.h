// The drawing read in the library's proportions (issue 22; paper 001,
// section 3: a drawn bone's length against the same bone in the T-pose).
// An artist draws legs, arms, torso, head, hips and shoulders longer or
// shorter than the skeleton's, consistently across one drawing; the T-pose
// figure shows by how much. Each posture bone keeps its drawn 2D direction
// and its foreshortening (drawn length / drawn T-pose length) and gets the
// library's length for that part: the figures are rebuilt from the root,
// bone by bone, in canvas pixels at the T-pose's scale (tposeScale). Each
// trajectory line moves with its joint (the joint's shift at the initial
// figure blended to its shift at the closing one along the line). The root
// and its line stay where they are drawn.
#pragma once

#include <array>

#include "sketch/document.h"
#include "sketch/figure_reading.h"

namespace ms {

// Part factors: the library's length over the drawn one, per part (torso,
// head, shoulders, arms, hips, legs), each over the part's bones of both
// sides, clamped to [0.4, 2.5]; 1 = drawn in the library's proportions.
// A part drawn within the drawing's own imprecision of the library's length
// is taken as drawn, not as the artist's proportion: only the rest is
// corrected, k = exp(sign(ln k0) * max(0, |ln k0| - ln(1 + t))), with
// t = tolerance + 2 * jitterPx * sqrt(n) / (the part's drawn length, n bones)
// (a short part, hips or shoulders, of a small figure is mostly jitter).
struct DrawnProportions {
  std::array<double, 15> boneFactor{};  // per posture bone (sketchBones() order), from its part
};

// From the T-pose figure and the library's mean 3D posture bone lengths
// (file units). The T-pose must have all posture joints and no zero-length
// bone (checkSketchForRetrieval).
DrawnProportions drawnProportions(const Figure& tpose, const std::array<double, 15>& boneLengths3D,
                                  double tolerance = 0.1, double jitterPx = 8);

// The sketch with its T-pose, initial and closing figures rebuilt in the
// library's proportions, and its lines moved with their joints (above).
// Strokes, settings and canvas unchanged; toes follow their ankle. The hand's
// habits in `habits` are taken off first (sketch/figure_reading.h
// withoutHandsHabits: the postures' narrowed hips, limbs drawn longer than the
// T-pose's, the leg splay, each beyond the drawing's own imprecision); a
// drawing without them reads as without.
SketchDocument inLibraryProportions(const SketchDocument& sketch, const std::array<double, 15>& boneLengths3D,
                                    double tolerance = 0.1, double jitterPx = 8, const HandsHabits& habits = {});

}  // namespace ms
