// Suggested joint positions for a freshly drawn posture: the T-pose
// figure's joints, fitted to the drawing's extent (same height, centred),
// each snapped to the nearest stroke feature (stroke end or corner) within
// a radius, so the user mostly confirms or drags. Canvas pixels, y down.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "sketch/document.h"

namespace ms {

// Stroke ends and corners (turn of more than cornerDegrees over a few
// points) of every stroke of the figure.
std::vector<Vec2> strokeFeaturePoints(const Figure& figure, double cornerDegrees = 50);

struct JointSuggestion {
  std::array<std::optional<Vec2>, kSketchJointCount> joints;  // canvas pixels
  std::array<bool, kSketchJointCount> snapped{};               // true where moved onto a stroke feature
};

// template_: a figure with joints (normally the T-pose); drawing: the figure
// whose strokes were drawn. Joints the template lacks stay empty; with no
// strokes nothing is suggested.
JointSuggestion suggestJoints(const Figure& template_, const Figure& drawing, double snapRadius = 40);

}  // namespace ms
