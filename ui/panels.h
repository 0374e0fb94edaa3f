// The panels of the main window. Each reads AppState and changes it only
// through ui/commands.h. drawMainWindow lays them out:
//   menu bar | left: side tabs (Sketch workflow, Glove, Script, Search)
//            | centre: pen canvas | right: 3D viewport over the timeline
//   status bar; modal prompts (recovery, unsaved changes, paths).
#pragma once

#include "ui/app_state.h"
#include "ui/scene.h"

namespace ms::ui {

struct Layout {
  float leftWidth = 330;        // pixels (unscaled)
  float rightFraction = 0.36f;  // of the width right of the left panel
  float uiScale = 1.0f;         // HiDPI content scale
};

void drawMainWindow(AppState& s, Layout& layout);

void drawMenuBar(AppState& s);
void drawSideTabs(AppState& s);
void drawWorkflow(AppState& s);  // the Sketch tab
void drawCanvas(AppState& s);
void drawViewport(AppState& s);
void drawTimeline(AppState& s);
void drawStatusBar(AppState& s);
void drawPrompts(AppState& s);
void handleShortcuts(AppState& s);

// The 3D view's content for the current frame (grid, skeleton, onion skin,
// ribbons of bound trajectories). No ImGui; used on screen and for EXR.
Scene buildViewportScene(const AppState& s, bool withJointIds);
// Writes the current 3D view (width x height) as OpenEXR (R, G, B, A, Z, jointId).
bool exportViewportExr(AppState& s, const std::string& path, int width, int height);

// Open / Save-as dialog: openFileBrowser shows it; drawFileBrowser (every
// frame) returns the chosen path once.
void openFileBrowser(AppState& s, bool saving);
// The name an export is offered under: the sketch's own name and what is
// exported ("walk.bvh", "walk_canvas.png" for what "canvas"), or `what`
// alone for an untitled sketch ("canvas.png"; the motion: "refined.bvh").
std::string exportName(const AppState& s, const std::string& what, const std::string& extension);
inline std::string motionExportName(const AppState& s) {
  return s.documentPath.empty() ? "refined.bvh" : exportName(s, "", ".bvh");
}
// Export: the same browser, the name field holding `defaultName` (its ending picks the format).
void openExportBrowser(AppState& s, const std::string& defaultName);
std::optional<std::string> drawFileBrowser(AppState& s);

// Find-motion result thumbnails (ui/result_thumbnails.cpp).
ResultThumbnail makeResultThumbnail(const Clip& clip, const JointRoles* roles, int startFrame, int endFrame,
                                    const std::optional<SketchCamera>& camera);
void drawResultThumbnail(void* drawList, const ResultThumbnail& t, Vec2 origin, Vec2 size);  // an ImDrawList*

// Layer colours (0..255 RGB), shared by canvas, panels and tests.
struct LayerColor { int r, g, b; };
LayerColor layerColor(Layer l);

}  // namespace ms::ui
