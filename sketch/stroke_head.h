// The head of a stick figure found among its strokes: a loop (a circle,
// drawn closed, open or overlapping itself, or filled in with a scribble) or a
// dot (a tap or a tiny scribble), near the top of the figure. Canvas pixels, y down.
#pragma once

#include <optional>
#include <vector>

#include "sketch/document.h"

namespace ms {

struct DrawnHead {
  Vec2 centre;
  double radius = 0;  // px: the circle's (least-squares fit), or the dot's half extent
  bool dot = false;
  int stroke = -1;           // index into Figure::strokes (the first of `strokes`)
  std::vector<int> strokes;  // every stroke the head is drawn in, in order (two arcs; a loop drawn over again)
};

// The roundest loop (of one stroke, else of two curved strokes together; a head filled in with a scribble counts
// as a loop a little less round than a circle), else a dot; with the strokes that go over its circle again.
std::optional<DrawnHead> headFromStrokes(const Figure& figure);

}  // namespace ms
