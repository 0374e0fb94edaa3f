// A torso drawn as an outline (a rounded body, a box, a dress) read as a stick figure's torso: the outline is
// one closed or nearly closed stroke under the head, over 1.2 head diameters tall, with both legs leaving its
// lower half. The figure comes back with that stroke replaced by the lines a stick figure has there: its
// midline from the outline's point nearest the head down to the root, lines from the root out to where the legs
// leave the outline (the hips) and from the chest (the midline at the height where the arms leave it) out to the
// arms (the shoulders). The root lies on the midline above where the legs leave by the template's drop from the
// root to the hips, for the hips' drawn width. Canvas pixels, y down.
#pragma once

#include <optional>

#include "sketch/document.h"
#include "sketch/stroke_head.h"

namespace ms {

// templ: a labelled figure (the T-pose, or standard proportions). None: no outlined torso. The outline's stroke
// keeps its index (the midline), the other new lines come after every stroke of `drawing`.
std::optional<Figure> withOutlinedTorsoAsLines(const Figure& drawing, const DrawnHead& head, const Figure& templ);

}  // namespace ms
