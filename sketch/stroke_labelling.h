// Joints proposed from the strokes of a stick figure: strokes that only draw a line again and marks at a limb's end (a
// hand's little circle, a foot's short stroke) are left out, a limb drawn as a tube (two lines side by side) is read as
// its midline, a torso drawn as an outline is read as a stick torso (sketch/outlined_torso.h), the ink is drawn into a
// raster, thinned to a one-pixel skeleton (OpenCV, Zhang-Suen), and the skeleton's ends and junctions are matched to
// the stick-figure topology: the head (a loop or dot stroke, sketch/stroke_head.h; else a hole in the ink at its top; a
// loop's neck towards the body's ink where the figure leans), the two lowest ends (ankles), the two other far ends
// (wrists); where the legs' paths meet is the root (at the pen's own stroke end or corner there), where the arms' paths
// meet the chest. Shoulders and elbows, hips and knees are fitted along each limb's path (sketch/limb_fit.h: its
// corners and stroke ends, else the proportions of a template figure: the T-pose's, or a standard one). Where that
// reading leaves ink unexplained, other readings of the arms (other hands, crossed or not, a shoulder at a sharp V's
// tip) are scored against the ink (sketch/reading_score.h) and a clearly better one taken; a last pass moves the inner
// joints onto pen corners near them. Where the whole reading leaves ink unexplained, the root is tried at pen stroke
// ends up the torso's path and other low line ends as the feet, a clearly better reading taken. A figure whose reading
// leaves much ink unexplained is read again on a finer raster, taken where that explains it clearly better. A figure
// that does not read is read again on finer rasters, then with its hands freed (ends meeting other strokes' ends pulled
// back, pen stroke ends the thinned ink lost taken as line ends), its hands then marked uncertain. Ink with three line
// ends is also read with both arms on one path (a side view's arms drawn over each other), taken where that explains
// the ink clearly better; ink with three or two line ends also with both legs on one path (a side view's legs drawn
// over each other), the root at the template's share of it, and where both pairs share, or the arms share at a side
// view's arm length (seen from the side), the shoulders on the body line. The root is also tried up the body line where
// it turns (thighs drawn over each other meeting at the knees). A figure still not read whose ink thins to one or two
// line ends well below a head (a side view standing at rest) is read with the lowest end both feet and the arms hanging
// along the body line, their hands at pen ends beside it, all marked uncertain. A T-pose read without a template has
// the standard shoulders narrowed where its reach and head are small for the torso. An arm read short and upward from
// the body line is read again from that line end down its pen strokes (a far arm hanging along the body, its hand lost
// in the body's ink), taken where that explains the ink clearly better; both arms drawn a few px apart all along are
// read as on one path (on the thinned ink, seen from the side); ink with three line ends also with both pairs each on
// one path. A leg drawn as one straight line from the root (an inverted V) has its hip a little way down it and its
// knee at the template's root-to-knee share from the root. An arm drawn from the neck hanging beside the body line,
// merged with it in the ink, is read along its own stroke, its shoulder where it passes the template's shoulders'
// height. A leg read under a quarter of the template's (a hand hanging beside the legs taken for a foot) is read again
// with both feet the lowest line end and both hands the next, taken where that finds a hand at the stub's foot. A
// leg drawn as its own stroke from the body line (the body drawn on into the other leg) has the root where it starts,
// looked for on the lower third of the body's path from where the thinned legs meet, or its lower half where the
// body line runs on into the other leg and both pen lines pass through where the thinned legs meet (a short torso on
// long legs: the narrow fork's merged stem a larger share of the path). Front
// view: the character's left (l_*) is the canvas right (sketch/facing.h flips it). Canvas pixels, y down.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sketch/document.h"

namespace ms {

struct StrokeLabelling {
  std::array<std::optional<Vec2>, kSketchJointCount> joints;  // the 16 required ones when ok
  std::array<bool, kSketchJointCount> uncertain{};            // a guess the user should check
  bool ok = false;                                            // the strokes read as a stick figure
  std::string why;                                            // when not ok: what was missing, in the user's words
  int ends = 0, junctions = 0;                                // of the thinned ink (for tests and messages)
  bool headCircle = false;                                    // the head was a drawn closed loop
};

// template_: a labelled figure whose proportions to use (the T-pose); null
// or unlabelled: standard stick-figure proportions.
StrokeLabelling labelStrokes(const Figure& drawing, const Figure* template_);

}  // namespace ms
