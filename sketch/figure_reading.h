// How a drawn figure is read: a person's stick figure has its own
// proportions, so a posture bone is read relative to the same bone in the
// drawing's T-pose (paper 001, section 3: length ratios against the T-pose),
// never by its absolute length or its joint's position. Canvas pixels, y down.
#pragma once

#include <optional>

#include "sketch/document.h"

namespace ms {

// A posture bone as drawn: its 2D direction and its foreshortening, the
// drawn length over the same bone's length in the T-pose (1 = in the image
// plane; the artist's proportions cancel).
struct DrawnBone {
  Vec2 direction;             // unit, canvas (y down)
  double foreshortening = 1;  // drawn length / T-pose length, >= 0 (a hand may draw it over 1)
  double lengthPx = 0;        // drawn length in the posture
  double tposeLengthPx = 0;   // drawn length in the T-pose
};

// The bone parent -> child of `figure` read against `tpose`; none when a
// joint is missing in either or the T-pose bone is under 1 px.
std::optional<DrawnBone> readDrawnBone(const Figure& figure, const Figure& tpose, SketchJoint parent,
                                       SketchJoint child);

// How precisely a drawing was made, estimated from its own T-pose: a T-pose's
// left and right limbs are equally long and straight, so what differs is the
// hand's. `lengthSigma` (fraction): sqrt(2) x the RMS of (L_left - L_right) /
// (L_left + L_right) over upper arms, forearms, thighs and shins;
// `jitterPx`: the RMS distance of each elbow and knee from the line through
// its limb's ends, divided by 1.22 (a middle joint's offset from the line of
// two jittered ends). Both 0 for an exact projection. Missing joints leave
// their pair out; no pair at all gives the defaults below.
struct DrawingImprecision {
  double lengthSigma = 0.08;
  double jitterPx = 4;
};
DrawingImprecision estimateImprecision(const Figure& tpose);

}  // namespace ms
