// How a drawn figure is read: a person's stick figure has its own
// proportions, so a posture bone is read relative to the same bone in the
// drawing's T-pose (paper 001, section 3: length ratios against the T-pose),
// never by its absolute length or its joint's position. Canvas pixels, y down.
#pragma once

#include <array>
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

// Turns joint j and every joint below it in the stick figure (sketchBones()) about `pivot` by `radians`
// (canvas: x right, y down; + turns a downward bone to the left).
void turnSubtree(Figure& f, SketchJoint j, Vec2 pivot, double radians);
// Moves joint j and every joint below it in the stick figure (sketchBones()) by `by`.
void moveSubtree(Figure& f, SketchJoint j, Vec2 by);

// A hand's leg splay (issue 22: legs drawn apart as an inverted V in every
// figure of a drawing), read from its T-pose: per leg (left, right), how far
// the drawn T-pose's leg (hip to ankle) is turned away from the other leg off
// the direction the library's T-pose has as the T-pose figure is read
// (frontal, arms held out level, legs straight down beside each other: the
// legs perpendicular to the arms, each arm from its shoulder to its wrist,
// wherever the shoulders are drawn), radians, canvas. Only
// what exceeds the drawing's own imprecision counts: a dead zone of
// toleranceRad + 2 sqrt(2) jitterPx / (the leg's drawn length) (a leg's
// direction from two joints each off by the jitter), the rest kept; a T-pose
// drawn with its legs down reads as no splay (both 0).
struct LegSplay {
  std::array<double, 2> outwardRad{};  // left, right; > 0 away from the other leg, < 0 toward it
  bool any() const { return outwardRad[0] != 0 || outwardRad[1] != 0; }
};
LegSplay readLegSplay(const Figure& tpose, const DrawingImprecision& imprecision,
                      double toleranceRad = 2 * 3.14159265358979323846 / 180);

// `figure` with each leg (knee, ankle, toe) turned about its hip back toward
// the other leg by its splay, scaled by how frontally the figure shows its
// body: the larger of its hips' and its shoulders' spread against the
// T-pose's (at most 1; a side view shows no splay to take off). A leg's side
// is where its hip lies from the other's on the canvas (the T-pose's where
// the hips are within 2 px). Unchanged when `splay` has none.
Figure withoutLegSplay(const Figure& figure, const Figure& tpose, const LegSplay& splay);

// The drawing with its T-pose, initial and closing figures read without the
// splay (above), each line moved with its joint (its shift at the initial
// figure blended to its shift at the closing one along the line; a toe's
// line with the toe). Unchanged when `splay` has none.
SketchDocument withoutLegSplay(const SketchDocument& sketch, const LegSplay& splay);
// The drawing without the splay its own T-pose shows (readLegSplay with estimateImprecision of its T-pose), as
// retrieval's and refinement's readings in proportions take it off.
SketchDocument withoutItsLegSplay(const SketchDocument& sketch);

// Limbs drawn longer than their T-pose's (issue 22: a hand that draws hanging arms longer than the T-pose's
// level ones). A bone's foreshortening (readDrawnBone) above 1 is no projection of the body: past the
// drawing's own imprecision, 1 + sqrt(2) lengthSigma + 2 jitterPx / (the bone's T-pose length) (its length
// in two figures, each from two joints), it is the hand's, and the bone lies in the picture plane. Per limb
// bone (upper arms, forearms, thighs, shins) the factor is its foreshortening over that bound (the bone read
// back to its bound), 1 where it is within it or a joint of the limb is missing. (One factor per limb, the
// larger of its two bones', read the other bone foreshortened where the hand had drawn it in the plane:
// bench/RESULTS.md.)
struct LimbLengthening {
  // Left arm, right arm, left leg, right leg; per limb its proximal and distal bone, >= 1.
  std::array<std::array<double, 2>, 4> factor{{{1, 1}, {1, 1}, {1, 1}, {1, 1}}};
  bool any() const {
    for (const auto& l : factor)
      if (l[0] != 1 || l[1] != 1) return true;
    return false;
  }
};
LimbLengthening readLimbLengthening(const Figure& figure, const Figure& tpose, const DrawingImprecision& imprecision);

// `figure` with each limb bone drawn `lengthening` times shorter, each from its parent joint's new place (the
// joints below follow; the toe keeps its bone). Unchanged when `lengthening` has none.
Figure withoutLimbLengthening(const Figure& figure, const LimbLengthening& lengthening);

// The drawing with its initial and closing figures read without the lengthening each shows against the
// T-pose (readLimbLengthening with estimateImprecision of the T-pose), lines moved with their joints
// (moveLinesWithJoints). Unchanged where no limb is drawn past its bound.
SketchDocument withoutItsLimbLengthening(const SketchDocument& sketch);

// The postures' hips drawn narrower than the T-pose's (issue 22: a hand that bunches the hips at the root in
// its standing figures, not in its T-pose). A posture's hips may be seen narrower because the body is turned;
// its shoulders say how far: a figure whose shoulders are drawn at least frontalShare as wide as the T-pose's
// counts, its hips' spread over the T-pose's against its shoulders' (q). The hand narrows the hips alike in
// both postures, the body's counter-turn differs between them, so the drawing's q is the largest of the
// figures that count; only what lies beyond the drawing's own imprecision is the hand's: q times 1 +
// sqrt(2 lengthSigma^2 + (2 jitterPx / the T-pose's hips' spread)^2 + (2 jitterPx / its shoulders' spread)^2)
// (four spreads, each a length from two joints, in two figures). The factor (>= 1) is how many times farther
// from the root the postures' hips are read; 1 when q is within that or no figure counts.
double readPostureHipNarrowing(const SketchDocument& sketch, const DrawingImprecision& imprecision,
                               double frontalShare = 0.8);

// The drawing with its initial and closing figures' hips (their legs along) `factor` times as far from the
// root, lines moved with their joints. Unchanged when `factor` is 1.
SketchDocument withoutPostureHipNarrowing(const SketchDocument& sketch, double factor);
// withoutPostureHipNarrowing by readPostureHipNarrowing with estimateImprecision of the T-pose.
SketchDocument withoutItsPostureHipNarrowing(const SketchDocument& sketch);

// Which of a hand's habits a reading takes off the drawing (each read from the drawing itself, above), and the
// drawing so read: the postures' hips first (their legs along), then the limbs' lengthening, then the leg
// splay. A drawing that shows none of them reads as drawn.
struct HandsHabits {
  bool postureHips = false;      // withoutItsPostureHipNarrowing
  bool limbLengthening = false;  // withoutItsLimbLengthening
  bool legSplay = false;         // withoutItsLegSplay
  bool any() const { return postureHips || limbLengthening || legSplay; }
};
SketchDocument withoutHandsHabits(const SketchDocument& sketch, const HandsHabits& habits);

// Each line of `after` (the lines of `before`, its figures read otherwise)
// moved with its joint: by the joint's shift from `before`'s initial figure
// to `after`'s, blended along the line's points to its shift at the closing
// figures. Lines whose joint either figure lacks stay.
void moveLinesWithJoints(const SketchDocument& before, SketchDocument& after);

}  // namespace ms
