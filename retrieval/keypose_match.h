// Exact key-pose search (paper 000, section 4.3): a few key poses are
// symbolised like any frame (one symbol per feature joint); a clip matches
// when its symbol sequence contains those symbol sets in the given order
// (other frames may come between them). The match reports, per key pose, the
// earliest frame that completes the ordered match.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"

namespace ms {

// One key pose: a symbol per feature joint (l_wrist, r_wrist, l_ankle, r_ankle).
using KeyPoseSymbols = std::array<std::uint8_t, 4>;

struct KeyPoseMatch {
  int index = 0;            // clip index in the searched collection
  std::string clip;
  std::vector<int> frames;  // frame matched for each key pose, increasing
};

// Symbols of the given frames of `poses` (each frame is one key pose; empty =
// every frame), division 8 or 32, with the division points of the clip like
// any library clip (its first frame's standing pose). Taking key poses as
// frames of a whole clip gives exactly that clip's stored symbols.
Expected<std::vector<KeyPoseSymbols>> keyPoseSymbols(const Clip& poses, int division,
                                                     const std::vector<int>& frames = {});

// Earliest in-order match of `poses` in a symbol sequence (frames x 4); empty if none.
std::vector<int> matchKeyPoseSequence(const std::uint8_t* symbols, int frames,
                                      const std::vector<KeyPoseSymbols>& poses);

}  // namespace ms
