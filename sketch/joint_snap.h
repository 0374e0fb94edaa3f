// Joint suggestions snapped to stroke crossings as well as stroke ends and
// corners: where an arm stroke crosses the body stroke is where the chest
// (or the hips, the neck) most likely is. Canvas pixels, y down.
// (sketch/joint_suggestion.h gives the fitted positions and the end/corner
// features; the label tool's Suggest command, ui/commands.cpp, uses both.)
#pragma once

#include <vector>

#include "sketch/document.h"
#include "sketch/joint_suggestion.h"

namespace ms {

// Points where two strokes of the figure cross, or one stroke crosses
// itself (segments that are not neighbours). Crossings closer than
// mergeRadius are merged into one.
std::vector<Vec2> strokeCrossings(const Figure& figure, double mergeRadius = 6);

// suggestJoints' fitted positions, each snapped to a stroke feature
// (crossing, end or corner) within snapRadius; features are handed out
// nearest pair first, each to one joint.
JointSuggestion suggestJointsSnapped(const Figure& template_, const Figure& drawing, double snapRadius = 40);

}  // namespace ms
