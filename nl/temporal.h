// Temporal constraints from the text (paper 002, VI.A rules 1-3; rule 4,
// contact synchronisation, needs the searched motions: applyContactSync).
#pragma once

#include <string>
#include <vector>

#include "nl/query.h"

namespace ms::nl {

// One verb occurrence: its frames (several agents of one verb are synchronised;
// several targets or repetitions follow one another).
struct StepInfo {
  int sentence = 0;
  int clauseInSentence = 0;
  std::string marker;  // "after", "before", "while", "as", "when", "once", "until", "at the same time", "then", ""
  bool multiAgent = false;
  std::vector<int> frames;   // frame ids, text order
  std::vector<int> agentOf;  // entity of each frame's agent
};

// Rule 1: serial in text order; rule 2: "after"/"before"/"when" put the
// subordinate clause first/last; rule 3: "while", "as", "at the same time",
// "meanwhile" synchronise (offset 0), replacing the serial constraint.
std::vector<TemporalConstraint> temporalConstraints(const std::vector<StepInfo>& steps);

}  // namespace ms::nl
