// Shared by the editing tests: the stroke an artist draws over part of a line.
#pragma once

#include <cmath>
#include <vector>

#include "sketch/ink.h"

namespace ms::test {

// Points `from`..`to` (fractions of the point count) of `line`, raised by up
// to `height` px (canvas y up; negative lowers) in a half sine: an overdraw
// that leaves and rejoins the line where it starts and ends.
inline std::vector<InkPoint> bumpStroke(const std::vector<InkPoint>& line, double from, double to, double height) {
  const size_t i0 = size_t(from * line.size()), i1 = size_t(to * line.size());
  std::vector<InkPoint> stroke;
  for (size_t i = i0; i <= i1 && i < line.size(); ++i) {
    InkPoint p = line[i];
    p.y -= height * std::sin(M_PI * double(i - i0) / double(i1 - i0));
    stroke.push_back(p);
  }
  return stroke;
}

}  // namespace ms::test
