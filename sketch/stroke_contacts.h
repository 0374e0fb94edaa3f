// Stroke ends that touch or cross another stroke (a hand on the thigh, a foot
// on the other leg, an arm stroke ending on the body) pulled back until they
// are clear of it, so that a raster of the ink keeps their line ends. An end
// that meets another stroke's end is a joint drawn bone by bone and stays.
// Canvas pixels, y down.
#pragma once

#include <vector>

#include "sketch/document.h"

namespace ms {

struct ContactTolerances {
  double touch = 8;   // px: an end's last `reach` px this close to another stroke touch it
  double gap = 11;    // px: how far clear of every other stroke the pulled-back end is
  double joint = 12;  // px: another stroke's end this close to the end makes it a joint (left alone)
  double reach = 24;  // px: how far back from the end a touch or a crossing is looked for
  // Ends that meet another stroke's end are pulled back too (hands clasped, a fist resting on the chest where
  // other strokes end), still only where the strokes stay as connected without that contact.
  bool freeMeetingEnds = false;
};

struct FreedEnd {
  Vec2 cut;  // where the stroke now ends
  Vec2 pen;  // where the pen ended it
};

// Every stroke's points (densified to steps of at most 1 px where pulled
// back, else the pen's own), its touching ends pulled back; an end is never
// pulled back by more than half its stroke, and only where the strokes stay as connected without that contact
// (an arm stroke ending on the body is its attachment). Stroke `leaveOut`
// (-1: none; the head's loop) is neither changed nor touched, and an end at
// it (the neck) stays; it comes back empty.
// freed (optional): the ends pulled back.
std::vector<std::vector<Vec2>> strokesWithFreedEnds(const Figure& f, int leaveOut, const ContactTolerances& tol,
                                                    std::vector<FreedEnd>* freed = nullptr);

}  // namespace ms
