// The whole script pipeline (paper 002, Fig. 2): understanding, motion
// search and scheduling, as the `motionsketch script` command and the Script
// tab use it. Dictionaries are loaded once per ScriptEngine.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "motion/error.h"
#include "motion/library.h"
#include "nl/lexicon.h"
#include "nl/link_parser.h"
#include "nl/motion_frame.h"
#include "nl/query.h"
#include "nl/scene.h"
#include "nl/schedule.h"

namespace ms::nl {

struct ScriptResult {
  Scene scene;  // as used (made up from the text when none was given)
  Understanding understanding;
  Schedule schedule;
  double parseMs = 0, scheduleMs = 0;
  std::vector<std::string> warnings;  // e.g. a character type the hierarchy lacks (taken as its root, "human")
};

class ScriptEngine {
 public:
  // Loads Link Grammar's English dictionary and WordNet.
  static Expected<std::unique_ptr<ScriptEngine>> create();
  const LinkParser& parser() const { return *parser_; }
  const Lexicon& lexicon() const { return *lexicon_; }

  // Errors: an agent that is not in the scene (named). A character type the
  // hierarchy lacks is taken as "human", with a warning naming it.
  // `sceneFile` only names the scene in messages.
  Expected<ScriptResult> run(const std::string& text, const Scene& scene, const MotionDatabase& db,
                             const std::string& sceneFile = "", const ScheduleOptions& options = {}) const;

 private:
  std::shared_ptr<LinkParser> parser_;
  std::shared_ptr<Lexicon> lexicon_;
};

// The contract's JSON (docs/CONTRACTS.md, "Script output").
nlohmann::json scriptResultToJson(const ScriptResult& r, const MotionDatabase& db);
nlohmann::json queryFrameToJson(const QueryFrame& q);

}  // namespace ms::nl
