// Soft preferences of the default method's ranking against over-short
// segments (docs/retrieval.md, "Over-short segments"). Both are negative
// log-priors in nats, the units of the camera fit's cost (segment_fit.h), so
// they add to a segment's score; both are 0 at weight 0 and never forbid a
// segment.
//
// Duration: a drawing of two postures and motion lines is rarely a motion of
// a fifth of a second. Below `priorSeconds` the prior density falls as a
// power of the duration, p(D) ~ (D / D0)^w, flat above:
//   cost = w * max(0, ln(D0 / D)).
// A 0.3 s punch against a 1 s segment pays w * 1.2, a 0.2 s answer to a wave
// w * 1.6: a soft preference that a clearly better posture match overrides.
//
// Speed: a segment whose joint travels a much shorter projected path than
// the line drawn for it must be pushed several times faster by refinement.
// The speed-up r = (drawn + floor) / (path + floor), lengths in canvas
// pixels, the floor (a share of the figure's height) making lines on still
// joints (both lengths short) cost nothing; p(r) ~ r^-w for r > 1:
//   cost = w * max(0, ln r)   (a line drawn shorter than the path is free).
//
// Travel (which joints move): an artist draws lines on the joints that move.
// A joint among the root, wrists and ankles that has no line but whose
// projected path is much longer than the longest drawn line speaks against
// the segment: with r = (path + floor) / (longest drawn + floor),
//   cost = w * max(0, ln r - ln margin).
// The same for a drawn line whose joint's path is much longer than it
// (the reverse of the speed cost): w * max(0, ln((path + F) / (drawn + F)) - ln margin).
//
// Target duration (the animator says how long the motion takes, T): a
// person's guess is good to some factor, so the log ratio costs nothing
// within the tolerance and grows linearly beyond it:
//   cost = w * max(0, |ln(D / T)| - ln tolerance).
#pragma once

namespace ms {

// seconds: the segment's duration (initial to closing frame), > 0.
double durationPriorCost(double seconds, double weight, double priorSeconds);

// drawnPx, pathPx: a line's length and its joint's projected path length
// (canvas pixels); floorPx > 0.
double lineSpeedCost(double drawnPx, double pathPx, double floorPx, double weight);

// referencePx: the longest drawn line (unlined joint) or the line itself;
// pathPx: the joint's projected path; margin >= 1 (a ratio).
double travelOverrunCost(double referencePx, double pathPx, double floorPx, double margin, double weight);

// seconds, targetSeconds > 0; tolerance >= 1 (a ratio).
double targetDurationCost(double seconds, double targetSeconds, double tolerance, double weight);

}  // namespace ms
