// Motion frames for the Bandai Namco clips ("dataset-1_<action>_<style>_NNN"):
// the verbs, roles and adverbs each clip can honestly be described by, and
// what is measured from the clip itself (duration, travel, turn, contacts).
#pragma once

#include <vector>

#include "motion/clip.h"
#include "nl/motion_frame.h"

namespace ms::nl {

// Frames for a clip by its name alone (no measurements yet); empty when the
// name is not one of the described actions. A style that is a kind of
// character (childish, feminine, old, ...) also gives a frame of that
// character type, without the style's adverbs.
std::vector<MotionFrame> describeClipByName(const std::string& clipName);

// Fills duration, travel, turn and the contact (time of the end-effector's
// farthest reach ahead, its height and distance) from the clip. Library units
// are taken as centimetres when the root stands higher than 10 units.
void measureClip(const Clip& clip, MotionFrame& frame);

// Library units per metre for a clip (100 for centimetres, 1 for metres).
double unitsPerMetre(const Clip& clip);

}  // namespace ms::nl
