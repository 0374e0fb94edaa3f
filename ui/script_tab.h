// The Script tab: a script's text, the scene's characters and objects, the
// understood sentences, the timetable as a per-character Gantt chart, and the
// synthesised animation played in the 3D view. State of its own, held by
// AppState::scriptTab; the work is done by nl/ (ScriptEngine, synthesis).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nl/motion_frame.h"
#include "nl/scene.h"
#include "nl/script.h"
#include "nl/synthesis.h"

namespace ms::ui {

struct AppState;
struct Scene;

struct ScriptTabState {
  std::string text;                          // the script being edited
  nl::Scene scene;                           // characters and objects, edited in the list
  std::unique_ptr<nl::ScriptEngine> engine;  // dictionaries, loaded on first use
  std::optional<nl::MotionDatabase> db;      // motion frames of the open library
  std::optional<nl::ScriptResult> result;    // the last run
  std::vector<nl::CharacterAnimation> animation;
  std::vector<std::vector<float>> positions;  // per character: frames x joints x 3 (file units)
  std::string status;                         // last outcome, shown under the buttons
  bool playing = false;
  double time = 0;  // seconds into the animation
  double lastNow = -1;
  int hoveredFrame = -1;  // query frame under the mouse
};

ScriptTabState& scriptTabState(AppState& s);
// Runs the script against the scene and the library; synthesises the animation.
void runScriptCommand(AppState& s);
void drawScriptTab(AppState& s);
// The script's characters at the current time, for the 3D view.
bool addScriptFigures(const AppState& s, Scene& scene);  // true when it added them

}  // namespace ms::ui
