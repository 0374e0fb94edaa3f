// Test and benchmark support: a hand's wobble added to drawn trajectory
// lines, so the foot intent policy (refine/refine.h, "Foot policy") can be
// checked against a real pen and not only a perfect projection.
#pragma once

#include "sketch/document.h"

namespace ms {

// Displaces every point of every trajectory line by a smooth random 2D
// offset of the pen's time (InkPoint::t; the point's index / 30 s where the
// times do not increase): per line and axis, the sum of three sinusoids of
// random frequency in [minHz, maxHz] and random phase, scaled so the offset's
// RMS length is `rmsPx` (canvas px). Low-frequency on purpose: a hand drifts
// and corrects a few px a few times a second; it does not jump per sample.
// The figures are left as drawn. Deterministic for a given seed.
void addPenWobble(SketchDocument& sketch, double rmsPx, unsigned seed, double minHz = 1.0, double maxHz = 4.0);

}  // namespace ms
