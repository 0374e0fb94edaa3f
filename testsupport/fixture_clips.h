// Small motion clips of our own for the tests (no shared data needed): a
// procedural walk, run, wave, bow and kick on a Bandai-Namco-named skeleton
// (every canonical joint of docs/CONTRACTS.md, toes and end sites; cm, Y up,
// facing +Z, the character's left at +X), 30 fps. Walks and runs travel the
// root with the stance foot planted (its ankle stays put on the floor while it
// is the lower one); the others stand in place with both feet on the floor.
// Deterministic: the same bytes on every call.
#pragma once

#include <string>
#include <vector>

#include "motion/clip.h"

namespace ms::fixture {

// The fixture names: "walk" (4 s, about 4.1 m forward), "run" (2 s, about 4.7 m), "wave"
// (3 s, the right hand waving over the shoulder), "bow" (3 s), "kick" (2 s, the right leg).
const std::vector<std::string>& names();

// The clip of that name (name = the fixture name). Throws std::invalid_argument for other names.
Clip clip(const std::string& name);
// Its BVH text (root: 6 channels, Xposition Yposition Zposition Zrotation Xrotation Yrotation;
// every other joint 3 rotation channels in the order Z X Y).
std::string bvhText(const std::string& name);

// A folder holding every fixture as NAME.bvh, written once per process into
// the temp folder. fixturePath("walk") = dir() + "/walk.bvh".
const std::string& dir();
std::string fixturePath(const std::string& name);
// The clip read back from its file in dir() (BVH text, as a test of a real file
// would have it; named after the file stem). Throws std::runtime_error if it does not load.
Clip loaded(const std::string& name);

}  // namespace ms::fixture
