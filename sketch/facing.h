// Which way a labelled stick figure faces, read from its left and right
// labels, and the flip that turns it round. Front view (facing you): the
// character's left (l_*) is on the canvas right. Canvas pixels, y down.
#pragma once

#include "sketch/document.h"

namespace ms {

enum class Facing { unknown, towardViewer, awayFromViewer };

// By the l_/r_ pairs labelled on both sides (shoulders, elbows, wrists,
// hips, knees, ankles, toes): most with the left joint on the canvas right:
// toward the viewer; most the other way: away; a tie or none: unknown.
Facing figureFacing(const Figure& figure);

// The user's words: "towards you", "away from you", "not known yet".
const char* facingWords(Facing facing);

// Swaps the positions of every l_/r_ pair (a joint labelled on one side only
// moves to the other name). The strokes are kept. Applying it twice gives the figure back.
void flipSides(Figure& figure);

// The joint with the other side's name (l_wrist <-> r_wrist); a centre joint itself.
SketchJoint mirrorJoint(SketchJoint joint);

}  // namespace ms
