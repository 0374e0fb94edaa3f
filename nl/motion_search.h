// Motion search (paper 002, V.B): candidates by verb and agent (with its base
// characters), filtered by target/instrument presence and ranges, ranked by
// eq. 1:
//   E = w0 R(target params) + w1 R(instrument params) + w2 D(contact vertical)
//     + w3 D(contact horizontal) + w4 F(initial posture) + w5 A(adverbs) + w6 H(agent)
// Lower is better. Verbs without a motion of their own are looked for through
// WordNet: synonyms, then hypernyms ("stroll" -> walk), then motions whose
// verbs have the query verb as a hypernym ("hit" -> punch).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nl/lexicon.h"
#include "nl/motion_frame.h"
#include "nl/query.h"

namespace ms::nl {

// What the scene says about the query at the time the motion is executed.
struct SearchQuery {
  std::string verb;
  std::string agentType;  // the character's type in the hierarchy
  Posture posture = Posture::standing;
  std::vector<std::string> adverbs;
  std::string targetKind;  // "character", "object", "" none
  std::string targetName;
  std::optional<double> targetSize, targetWeight;  // metres, kilograms (objects)
  std::optional<double> contactHeight;             // metres above the ground (object, or a body part)
  std::string instrumentName;                      // "" none
  std::optional<double> instrumentSize, instrumentWeight;
  bool expand = true;  // look through WordNet when no motion has the verb itself
};

struct Candidate {
  int frame = -1;        // index into MotionDatabase::frames
  double score = 0;      // E of eq. 1
  double terms[7] = {};  // R_target, R_instrument, D_vertical, D_horizontal, F, A, H (unweighted)
  std::string via;       // "verb", "synonym", "hypernym", "hyponym"
};

struct SearchResult {
  std::vector<Candidate> ranked;  // best first; empty when nothing fits
  std::string reason;             // why nothing fits, when empty
};

SearchResult searchMotion(const MotionDatabase& db, const SearchQuery& q, const Lexicon* lexicon);

// Height of a body part on a standing adult, metres ("head" 1.6).
std::optional<double> bodyPartHeight(const std::string& part);

}  // namespace ms::nl
