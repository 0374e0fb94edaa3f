// Query frames and temporal constraints (paper 002, sections V.A and VI.A),
// the result of understanding a script against its scene.
#pragma once

#include <string>
#include <vector>

namespace ms::nl {

// One action verb of the text, for one agent (paper V.A).
struct QueryFrame {
  int id = 0;                        // index in Understanding::frames, text order
  std::string agent;                 // a scene character's name
  std::string verb;                  // lemma ("wave", "pick up")
  std::string target;                // scene character or object name; "" none
  std::string targetKind;            // "character", "object" or "" (none)
  std::string instrument;            // scene object name; "" none
  bool instrumentHeld = false;       // instrument taken from what the agent holds, not from the text
  std::vector<std::string> adverbs;  // lower case, as written ("angrily", "back")
  std::string bodyPart;              // "head" in "hits him in the head"; "" none
  int sentence = 0;                  // 0-based sentence index
  int step = 0;                      // the verb occurrence it comes from (several frames may share one)
  int charBegin = 0, charEnd = 0;    // the verb's bytes in the script text
  std::string words;                 // the verb as written
};

enum class ConstraintType { serial, sync };

// serial: frame `a` ends before frame `b` starts. sync: frame `b` starts
// `offset` seconds after frame `a` starts (offset set after the search for
// contact synchronisation, rule 4).
struct TemporalConstraint {
  ConstraintType type = ConstraintType::serial;
  int a = 0, b = 0;
  double offset = 0;
  std::string rule;  // "text order", "after", "before", "at the same time", "while", "shared verb", "contact"
};

struct Unhandled {
  int sentence = 0;
  std::string sentenceText;
  std::string verb;     // lemma, "" when the sentence as a whole is not understood
  std::string reason;   // why no motion is made
  int queryFrame = -1;  // the frame, when one was made but has no motion
};

struct SentenceSpan {
  int charBegin = 0, charEnd = 0;  // bytes of the script text
  std::string text;
  int frames = 0;     // query frames made from it
  int unhandled = 0;  // verbs of it not made into motion
};

struct Understanding {
  std::vector<QueryFrame> frames;
  std::vector<TemporalConstraint> constraints;
  std::vector<Unhandled> unhandled;
  std::vector<SentenceSpan> sentences;
};

}  // namespace ms::nl
