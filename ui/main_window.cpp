// Main window layout and the shell around the panels: menu bar, status
// bar, keyboard shortcuts and the modal prompts (recovery, unsaved changes,
// open / save-as / export paths).
#include <imgui.h>

#include <algorithm>

#include "motion/gltf_write.h"
#include "ui/commands.h"
#include "ui/elide.h"
#include "ui/glove_tab.h"
#include "ui/keys_tab.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"

namespace ms::ui {

namespace {
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                         ImGuiWindowFlags_NoSavedSettings;

void place(float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(std::max(w, 10.f), std::max(h, 10.f)));
}

}  // namespace

void drawMenuBar(AppState& s) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) requestNew(s);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) s.showOpenPrompt = true;
    if (ImGui::MenuItem("Save", "Ctrl+S")) saveDocument(s, "");
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) s.showSavePrompt = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Export canvas PNG...")) openExportBrowser(s, exportName(s, "canvas", ".png"));
    if (ImGui::MenuItem("Export 3D view EXR...")) openExportBrowser(s, exportName(s, "view", ".exr"));
    if (ImGui::MenuItem("Export refined motion (BVH / glTF)...", nullptr, false, motionApplied(s)))
      openExportBrowser(s, motionExportName(s));
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(s);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    std::string u = "Undo " + s.history.undoLabel(), r = "Redo " + s.history.redoLabel();
    if (s.tab == SideTab::keys && s.keysTab) {  // the Keys tab's own edits
      const KeysTabState& k = *s.keysTab;
      u = "Undo " + (k.undoStack.empty() ? std::string() : k.undoStack.back().label);
      r = "Redo " + (k.redoStack.empty() ? std::string() : k.redoStack.back().label);
      if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, !k.undoStack.empty())) keysUndo(s);
      if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, !k.redoStack.empty())) keysRedo(s);
    } else {
      if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, s.history.canUndo())) undo(s);
      if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, s.history.canRedo())) redo(s);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Clear active layer")) clearLayer(s, s.layer);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit canvas")) fitCanvas(s);
    if (ImGui::MenuItem("Fit drawing")) fitDrawing(s);
    if (ImGui::MenuItem("Rotate canvas 15 deg")) s.canvas.rotationDegrees += 15;
    ImGui::EndMenu();
  }
  std::string title =
      (s.documentPath.empty() ? std::string("untitled sketch") : s.documentPath) + (hasUnsavedChanges(s) ? "  *" : "");
  float w = ImGui::CalcTextSize(title.c_str()).x;
  ImGui::SameLine(std::max(ImGui::GetWindowWidth() - w - 20, 300.0f));
  ImGui::TextDisabled("%s", title.c_str());
  ImGui::EndMainMenuBar();
}

void drawStatusBar(AppState& s) {
  const float countsX = std::max(ImGui::GetWindowWidth() - 430, 200.0f);
  const Message* m = statusLineMessage(s);
  const std::string text =
      m ? m->text
      : s.tab == SideTab::sketch
          ? "Ready. Wheel zooms, middle drag pans, right drag turns the canvas."  // (whole at 1024 px wide)
          : "Ready.";
  std::string line = text;  // on one line, cut to the room left of the counts; the whole text on hover
  std::replace(line.begin(), line.end(), '\n', ' ');
  const std::string shown = elideToWidth(line, countsX - ImGui::GetCursorPosX() - 12,
                                         [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; });
  if (m) {
    ImVec4 col = m->tier == Message::error     ? ImVec4(1, 0.45f, 0.4f, 1)
                 : m->tier == Message::warning ? ImVec4(1, 0.8f, 0.4f, 1)
                                               : ImVec4(0.75f, 0.8f, 0.88f, 1);
    ImGui::TextColored(col, "%s", shown.c_str());
  } else {
    ImGui::TextDisabled("%s", shown.c_str());
  }
  if (shown != line && ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  ImGui::SameLine(countsX);
  ImGui::TextDisabled("%s", statusCounts(s).c_str());
}

void handleShortcuts(AppState& s) {
  ImGuiIO& io = ImGui::GetIO();
  std::vector<KeyPress> keys;
  keys.swap(s.keyPresses);
  if (io.WantTextInput) return;
  for (const KeyPress& k : keys) {
    if (s.recoveryOffer) {  // the recovery prompt takes Enter / Escape first
      if (k.key == kKeyEnter) acceptRecovery(s);
      if (k.key == kKeyEscape) discardRecovery(s);
      continue;
    }
    if (s.pendingReplace && !s.pendingReplace->awaitingSave && !k.ctrl) {  // the unsaved-changes prompt
      if (k.key == kKeyEnter) resolvePendingReplace(s, UnsavedChoice::save);
      if (k.key == kKeyEscape) resolvePendingReplace(s, UnsavedChoice::cancel);
      continue;
    }
    if (k.ctrl) {
      if (k.key == 'S' && k.shift) s.showSavePrompt = true;
      else if (k.key == 'S') saveDocument(s, "");
      if (k.key == 'O') s.showOpenPrompt = true;
      if (k.key == 'N') requestNew(s);
      if (k.key == 'Q') requestQuit(s);
      const bool keys = s.tab == SideTab::keys && s.keysTab;  // the Keys tab undoes its own edits
      if (k.key == 'Z') k.shift ? (keys ? keysRedo(s) : redo(s)) : (keys ? keysUndo(s) : undo(s));
      if (k.key == 'Y') keys ? keysRedo(s) : redo(s);
      continue;
    }
    if (k.key == 'P') setTool(s, Tool::pen);
    if (k.key == 'E') setTool(s, Tool::eraser);
    if (k.key == 'L') setTool(s, Tool::label);
    if (k.key == 'T' && s.tab == SideTab::glove && s.glove.options.mode == puppet::Mode::puppet) gloveNextTable(s);
    if (k.key == ' ') {
      if (s.tab == SideTab::keys && keysOpen(s)) keysTogglePlay(s);
      else s.playing = !s.playing;
    }
  }
}

void drawPrompts(AppState& s) {
  if (s.recoveryOffer) ImGui::OpenPopup("Recover sketch?");
  if (ImGui::BeginPopupModal("Recover sketch?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(460);
    ImGui::TextUnformatted(s.recoveryOfferInfo.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Spacing();
    if (ImGui::Button("Recover (Enter)", ImVec2(160, 0))) acceptRecovery(s);
    ImGui::SameLine();
    if (ImGui::Button("Discard (Esc)", ImVec2(140, 0))) discardRecovery(s);
    if (!s.recoveryOffer) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  // The window's close button asks like Ctrl+Q.
  if (s.quitRequested && !s.quitConfirmed && !s.pendingReplace) requestQuit(s);
  // Saved meanwhile (Ctrl+S at the prompt): the question no longer applies.
  if (s.pendingReplace && !s.pendingReplace->awaitingSave && !hasUnsavedChanges(s))
    resolvePendingReplace(s, UnsavedChoice::discard);
  // Save chosen without a file, and the Save-as dialog closed without saving: nothing happens.
  if (s.pendingReplace && s.pendingReplace->awaitingSave && !s.showSavePrompt && !s.browser.open && !s.browser.shown)
    resolvePendingReplace(s, UnsavedChoice::cancel);
  if (s.pendingReplace && !s.pendingReplace->awaitingSave) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (!s.pendingReplace || s.pendingReplace->awaitingSave) {
      ImGui::CloseCurrentPopup();
    } else {
      ImGui::Text("The sketch has changes that are not saved.");
      ImGui::Text("Save them before %s?", s.pendingReplace->what.c_str());
      ImGui::Spacing();
      if (ImGui::Button("Save (Enter)", ImVec2(130, 0))) resolvePendingReplace(s, UnsavedChoice::save);
      ImGui::SameLine();
      if (ImGui::Button("Discard changes", ImVec2(150, 0))) resolvePendingReplace(s, UnsavedChoice::discard);
      ImGui::SameLine();
      if (ImGui::Button("Cancel (Esc)", ImVec2(120, 0))) resolvePendingReplace(s, UnsavedChoice::cancel);
      if (!s.pendingReplace || s.pendingReplace->awaitingSave) ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (s.showOpenPrompt || s.showSavePrompt)
    openFileBrowser(s, s.showSavePrompt), s.showOpenPrompt = s.showSavePrompt = false;
  if (auto path = drawFileBrowser(s)) {
    const std::string& p = *path;
    auto endsWith = [&](const char* e) { return p.size() > 4 && p.substr(p.size() - 4) == e; };
    if (s.browser.exporting) {
      if (endsWith(".exr")) exportViewportExr(s, p, 960, 720);
      else if ((endsWith(".bvh") || isGltfPath(p)) && s.tab == SideTab::keys && keysOpen(s)) keysExport(s, p);
      else if (endsWith(".bvh") || isGltfPath(p)) exportMotion(s, p);
      else s.pendingCanvasPng = p;
    } else if (s.browser.saving) {
      saveDocument(s, p);
    } else {
      requestOpen(s, p);
    }
  }
}

namespace {
// A draggable vertical bar between two panels; returns the drag in pixels.
float splitter(const char* id, float x, float y, float h) {
  const float w = 6;
  ImGui::SetNextWindowPos(ImVec2(x - w * 0.5f, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  float dx = 0;
  // Not kPanelFlags: ImGui puts NoBringToFrontOnFocus windows at the bottom,
  // and the bar must lie above the panels it separates.
  if (ImGui::Begin(id, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoTitleBar |
                                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBackground)) {
    ImGui::InvisibleButton("##bar", ImVec2(w, h));
    bool active = ImGui::IsItemActive(), hovered = ImGui::IsItemHovered();
    if (active || hovered) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (active) dx = ImGui::GetIO().MouseDelta.x;
    ImU32 col = active    ? IM_COL32(120, 160, 230, 255)
                : hovered ? IM_COL32(100, 110, 130, 255)
                          : IM_COL32(70, 74, 84, 255);
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(x - 1.5f, y), ImVec2(x + 1.5f, y + h), col);
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
  return dx;
}
}  // namespace

void drawMainWindow(AppState& s, Layout& layout) {
  updateMotionEdit(s);
  searchAsYouDraw(s);
  handleShortcuts(s);
  drawMenuBar(s);
  ImGuiIO& io = ImGui::GetIO();
  float top = ImGui::GetFrameHeight();
  float statusH = ImGui::GetFrameHeightWithSpacing() + 6;
  float W = io.DisplaySize.x, H = io.DisplaySize.y - top - statusH;
  // A narrow window (1024 px) gives the canvas and 3D view their share first.
  float left = std::clamp(layout.leftWidth * layout.uiScale, 200.0f, std::max(W * (W < 1400 ? 0.3f : 0.45f), 200.0f));
  float rest = W - left;
  float right = std::clamp(rest * layout.rightFraction, 200.0f, rest * 0.6f);
  float centre = rest - right;
  float timelineH = ImGui::GetFrameHeightWithSpacing() * 2 + 24;

  place(0, top, left, H);
  if (ImGui::Begin("Workflow", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar)) drawSideTabs(s);
  ImGui::End();

  place(left, top, centre, H);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  if (ImGui::Begin("Canvas", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                          ImGuiWindowFlags_NoScrollWithMouse))
    s.tab == SideTab::keys ? drawKeyView(s) : drawCanvas(s);
  ImGui::End();
  ImGui::PopStyleVar();

  place(left + centre, top, right, H - timelineH);
  if (ImGui::Begin("3D view", nullptr, kPanelFlags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse))
    drawViewport(s);
  ImGui::End();

  place(left + centre, top + H - timelineH, right, timelineH);
  if (ImGui::Begin("Timeline", nullptr, kPanelFlags | ImGuiWindowFlags_NoScrollbar))
    s.tab == SideTab::keys&& keysOpen(s) ? drawKeysTimeline(s) : drawTimeline(s);
  ImGui::End();

  place(0, top + H, W, statusH);
  if (ImGui::Begin("Status", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
    drawStatusBar(s);
  ImGui::End();

  // Splitters: left panel | canvas | 3D view; the layout is saved with the window size.
  if (float dx = splitter("##split_left", left, top, H); dx != 0)
    layout.leftWidth = std::clamp((left + dx) / layout.uiScale, 200.0f / layout.uiScale, W * 0.45f / layout.uiScale);
  if (float dx = splitter("##split_right", left + centre, top, H); dx != 0)
    layout.rightFraction = std::clamp((right - dx) / std::max(rest, 1.0f), 0.15f, 0.6f);

  drawPrompts(s);
}

}  // namespace ms::ui
