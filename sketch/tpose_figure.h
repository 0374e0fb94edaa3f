// A front-view T-pose stick figure built from a skeleton's bone lengths
// (spine up, arms horizontal, legs down), for the T-pose step of the sketch
// workflow. The figure faces the viewer, so its left side (l_*) is on the
// canvas right. Canvas pixels, y down.
#pragma once

#include <vector>

#include "sketch/document.h"

namespace ms {

// boneLengths: one per sketchBones() entry, file units (restBoneLengths);
// 0 leaves that bone's child joint out. rootCanvas: where the root goes;
// pixelsPerUnit: canvas pixels per file unit (> 0). The figure gets its
// joints and one straight stroke per bone. Toes are left out: seen from the
// front they point at the viewer.
Figure tposeFigure(const std::vector<double>& boneLengths, Vec2 rootCanvas, double pixelsPerUnit);

// Canvas pixels per file unit so a figure of the given bone lengths is
// `heightPixels` tall from ankles to head.
double tposeScaleForHeight(const std::vector<double>& boneLengths, double heightPixels);

}  // namespace ms
