// Motion synthesis: a timetable to one animation per character, on the
// library's skeleton and in its units. Clips are placed at their start times,
// turned and moved to where and how the character stands, cross-faded into
// one another; locomotion is looped along its path so the root arrives where
// the scene says; procedural turns rotate the held pose; a procedural reach
// bends the arm onto the object by two-bone IK on the held (standing) pose;
// between motions the last pose is held.
#pragma once

#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/library.h"
#include "nl/script.h"

namespace ms::nl {

struct CharacterAnimation {
  std::string character;
  Clip clip;  // frameCount = ceil(duration * fps) + 1, same for every character
};

struct SynthesisOptions {
  double fps = 30;
  int blendFrames = 6;  // cross-fade at each seam
};

// Error when the library has none of the clips (or no clip at all for a pose).
Expected<std::vector<CharacterAnimation>> synthesizeScript(const ScriptResult& r, const Library& library,
                                                           const MotionDatabase& db,
                                                           const SynthesisOptions& options = {});

}  // namespace ms::nl
