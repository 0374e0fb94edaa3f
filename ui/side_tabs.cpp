// Side tabs: Sketch (the workflow) and the three tabs later issues fill.
// Until then each says plainly what it will do.
#include <imgui.h>

#include "ui/commands.h"
#include "ui/panels.h"

namespace ms::ui {

namespace {
void placeholder(const char* title, const char* what, const char* status) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.45f, 1), "%s", title);
  ImGui::Separator();
  ImGui::TextWrapped("%s", what);
  ImGui::Spacing();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", status);
  ImGui::PopStyleColor();
}
}  // namespace

void drawSideTabs(AppState& s) {
  if (!ImGui::BeginTabBar("sidetabs")) return;
  struct TabDef {
    SideTab tab;
    const char* name;
  } tabs[] = {{SideTab::sketch, "Sketch"}, {SideTab::glove, "Glove"}, {SideTab::script, "Script"}, {SideTab::search, "Search"}};
  for (const auto& t : tabs) {
    ImGuiTabItemFlags flags = 0;
    if (s.tab == t.tab && ImGui::GetFrameCount() < 3) flags |= ImGuiTabItemFlags_SetSelected;
    if (!ImGui::BeginTabItem(t.name, nullptr, flags)) continue;
    if (ImGui::GetFrameCount() >= 3) s.tab = t.tab;
    ImGui::BeginChild("tabbody");
    switch (t.tab) {
      case SideTab::sketch: drawWorkflow(s); break;
      case SideTab::glove:
        placeholder("Glove puppeteering",
                    "Drive the character live with a data glove (5DT, P5) and a 6-DOF tracker (Polhemus): "
                    "finger bends move the limbs like a puppet or a marionette, the tracker moves the body. "
                    "Record a take as a clip and refine it on the timeline.",
                    "Coming with the glove issue. No device is read yet.");
        break;
      case SideTab::script:
        placeholder("Script",
                    "Type what the character does (\"A man walks to the door, then waves twice\"). "
                    "Sentences become query frames with timing; matching motions from the library are "
                    "scheduled on a timetable and joined into one clip.",
                    "Coming with the script issue.");
        break;
      case SideTab::search:
        placeholder("Histogram search",
                    "Find library motions by example: wrist and ankle positions are quantised into "
                    "occurrence histograms and compared, with an exact key-pose match to refine the hits. "
                    "Results open in the 3D view.",
                    "Coming with the histogram search issue.");
        if (s.library) ImGui::TextDisabled("Library ready: %d clips loaded.", int(s.clips.size()));
        break;
    }
    ImGui::EndChild();
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

}  // namespace ms::ui
