// Semantic analysis (paper 002, V.A and VI.A): script text and scene to
// query frames, temporal constraints and the verbs left unhandled.
#pragma once

#include <functional>
#include <string>

#include "motion/error.h"
#include "nl/lexicon.h"
#include "nl/link_parser.h"
#include "nl/query.h"
#include "nl/scene.h"

namespace ms::nl {

struct UnderstandOptions {
  // True when the motion database names a motion so (a verb WordNet files
  // under cognition or states is still taken as an action then).
  std::function<bool(const std::string& lemma)> knownMotion;
  // With a scene made up from the text (Scene::implicit), unknown proper
  // names become characters instead of errors.
  std::string sceneFile;  // named in errors
};

// Errors (exit 2 on the command line): a sentence whose agent is a name that
// is neither a character nor an object of the scene ("sentence 2: 'Morpheus'
// is not a character of the scene").
Expected<Understanding> understandScript(const std::string& text, Scene& scene, const LinkParser& parser,
                                         const Lexicon& lexicon, const UnderstandOptions& options = {});

}  // namespace ms::nl
