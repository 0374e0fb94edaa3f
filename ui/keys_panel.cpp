// The Keys tab's left panel: open a motion, the extraction tolerance, the
// selected key's buttons (add, remove, move in time), undo and redo, save to
// the library and export. Every button calls a command of ui/keys_tab.h.
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "ui/app_state.h"
#include "ui/commands.h"
#include "ui/flow_layout.h"
#include "ui/keys_tab.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"

namespace ms::ui {

namespace {
bool containsNoCase(const std::string& text, const std::string& part) {
  auto it = std::search(text.begin(), text.end(), part.begin(), part.end(),
                        [](char a, char b) { return std::tolower(unsigned(a)) == std::tolower(unsigned(b)); });
  return it != text.end();
}

// A section's grey heading over a full-width text field editing `value`.
void headedTextField(const char* heading, const char* id, const char* hint, std::string& value) {
  ImGui::TextDisabled("%s", heading);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", value.c_str());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint(id, hint, buf, sizeof buf)) value = buf;
}

void drawOpen(AppState& s, KeysTabState& t) {
  headedTextField("Open a motion", "##keysfilter", "filter library clips (e.g. walk)", t.pickFilter);
  const float rows = keysOpen(s) ? 3.5f : 8.5f;
  if (ImGui::BeginListBox("##keysclips", ImVec2(-1, ImGui::GetTextLineHeightWithSpacing() * rows))) {
    for (int i = 0; i < int(s.clips.size()); ++i) {
      const std::string& name = s.clips[size_t(i)].name;
      if (!t.pickFilter.empty() && !containsNoCase(name, t.pickFilter)) continue;
      ImGui::PushID(i);
      if (ImGui::Selectable(name.c_str(), keysOpen(s) && t.source.name == name && t.sourceName == name))
        keysOpenClip(s, i);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Open %s as key poses", name.c_str());
      ImGui::PopID();
    }
    ImGui::EndListBox();
  }
  const bool shown = s.previewClip >= 0 || motionApplied(s);
  ImGui::BeginDisabled(!shown);
  if (ImGui::Button("Open the 3D view's motion", ImVec2(-1, 0))) keysOpenShown(s);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "What the Sketch or Search tab shows in the 3D view: a refined motion, a retrieval result, "
        "a search hit or a library preview");
}

void drawKeyButtons(AppState& s, KeysTabState& t) {
  const int K = t.track.keyCount(), f = t.track.frames[size_t(t.selected)];
  ImGui::BeginDisabled(t.selected <= 0);
  if (ImGui::ArrowButton("##prevkey", ImGuiDir_Left)) keysSelect(s, t.selected - 1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(t.selected >= K - 1);
  if (ImGui::ArrowButton("##nextkey", ImGuiDir_Right)) keysSelect(s, t.selected + 1);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Previous / next key");
  ImGui::SameLine();
  ImGui::Text("Key %d of %d, frame %d", t.selected + 1, K, f);

  char add[48];
  std::snprintf(add, sizeof add, "Add key at frame %d", t.frame);
  ImGui::BeginDisabled(t.track.frames.end() != std::find(t.track.frames.begin(), t.track.frames.end(), t.frame));
  if (ImGui::Button(add)) keysAddKey(s);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("A new key holding the motion's pose at the timeline's frame");
  flow(buttonWidth("Remove key"));
  ImGui::BeginDisabled(t.selected <= 0 || t.selected >= K - 1);
  if (ImGui::Button("Remove key")) keysRemoveKey(s);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("The motion is interpolated over the key's place (the first and last key stay)");
  if (ImGui::Button("- 1 frame")) keysMoveKey(s, f - 1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Move the key earlier (or drag its diamond on the timeline)");
  flow(buttonWidth("+ 1 frame"));
  if (ImGui::Button("+ 1 frame")) keysMoveKey(s, f + 1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Move the key later (or drag its diamond on the timeline)");

  const std::string u = "Undo" + (t.undoStack.empty() ? std::string() : " " + t.undoStack.back().label);
  const std::string r = "Redo" + (t.redoStack.empty() ? std::string() : " " + t.redoStack.back().label);
  ImGui::BeginDisabled(t.undoStack.empty());
  if (ImGui::Button(u.c_str())) keysUndo(s);
  ImGui::EndDisabled();
  flow(buttonWidth(r.c_str()));
  ImGui::BeginDisabled(t.redoStack.empty());
  if (ImGui::Button(r.c_str())) keysRedo(s);
  ImGui::EndDisabled();
}

void drawSave(AppState& s, KeysTabState& t) {
  headedTextField("Save the motion through the keys", "##keysname", "new clip name", t.saveName);
  if (ImGui::Button("Save to library")) keysSaveToLibrary(s);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new clip of this name (BVH beside the library, imported)");
  flow(buttonWidth("Export BVH / glTF..."));
  if (ImGui::Button("Export BVH / glTF...")) openExportBrowser(s, (t.saveName.empty() ? "keys" : t.saveName) + ".bvh");
}
// Parts with their ids, a sequence of ids, the joined motion opened here.
void drawSequence(AppState& s, KeysTabState& t) {
  if (!ImGui::CollapsingHeader("Sequence of parts")) return;
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled(
      "Parts joined by a list of their ids, e.g. walk, jump, jump, walk = 0,1,1,0, with a "
      "cross-fade at each seam; each part starts where the last one ended.");
  ImGui::PopTextWrapPos();
  for (int i = 0; i < int(t.parts.size()); ++i) {
    ImGui::PushID(i);
    if (ImGui::SmallButton("x")) {
      keysRemovePart(s, i);
      ImGui::PopID();
      break;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Remove this part (the ids after it shift down)");
    ImGui::SameLine();
    ImGui::Text("%d  %s", i, t.parts[size_t(i)].name.c_str());
    ImGui::PopID();
  }
  const char* cur =
      t.partPick >= 0 && t.partPick < int(s.clips.size()) ? s.clips[size_t(t.partPick)].name.c_str() : "(library clip)";
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - buttonWidth("Add") - 8));
  if (ImGui::BeginCombo("##partpick", cur)) {
    for (int i = 0; i < int(s.clips.size()); ++i)
      if (ImGui::Selectable(s.clips[size_t(i)].name.c_str(), i == t.partPick)) t.partPick = i;
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(t.partPick < 0);
  if (ImGui::Button("Add")) keysAddPart(s, t.partPick);
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!keysOpen(s));
  if (ImGui::Button("Add the open motion as a part")) keysAddPart(s, -1);
  ImGui::EndDisabled();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", t.sequenceText.c_str());
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.5f));
  if (ImGui::InputTextWithHint("ids##seq", "0,1,1,0", buf, sizeof buf)) t.sequenceText = buf;
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.5f));
  ImGui::SliderInt("blend##seq", &t.blendFrames, 0, 30, "%d frames");
  ImGui::BeginDisabled(t.parts.empty());
  if (ImGui::Button("Join and open", ImVec2(-1, 0))) keysBuildSequence(s);
  ImGui::EndDisabled();
}
}  // namespace

void drawKeysTab(AppState& s) {
  KeysTabState& t = keysTabState(s);
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.45f, 1), "Key poses");
  ImGui::Separator();
  if (s.clips.empty()) {
    ImGui::TextWrapped(
        "A motion as its key poses, edited by dragging joints. The library is empty: import a BVH "
        "folder first.");
    return;
  }
  if (!keysOpen(s))
    ImGui::TextWrapped(
        "A motion as its key poses: the fewest frames that give back every joint within the "
        "tolerance. Drag a key's wrists, ankles or hips; the motion follows.");
  drawOpen(s, t);
  if (!keysOpen(s)) {
    drawSequence(s, t);
    return;
  }
  ImGui::Separator();
  ImGui::PushTextWrapPos(0);
  ImGui::Text("%s", t.sourceName.c_str());
  ImGui::TextDisabled("%d keys of %d frames%s", t.track.keyCount(), t.motion.frameCount, t.edited ? ", edited" : "");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", keysSourceDescription(t).c_str());
  ImGui::PopTextWrapPos();
  float tol = float(t.maxError);
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - buttonWidth("Extract") - 8));
  if (ImGui::SliderFloat("##tolerance", &tol, 0.5f, 10.0f, "tolerance %.1f cm")) t.maxError = tol;
  ImGui::SameLine();
  if (ImGui::Button("Extract")) keysExtract(s);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Key poses again from the opened motion at this tolerance (the edits are undoable)");
  ImGui::Separator();
  drawKeyButtons(s, t);
  ImGui::Separator();
  drawSave(s, t);
  ImGui::Separator();
  drawSequence(s, t);
  if (!t.status.empty()) {
    ImGui::Spacing();
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("%s", t.status.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace ms::ui
