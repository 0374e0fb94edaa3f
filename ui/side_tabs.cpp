// Side tabs: Sketch (the workflow), Glove (ui/glove_tab.cpp), Script
// (ui/script_tab.cpp), Search (below) and Keys (ui/keys_panel.cpp).
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/commands.h"
#include "ui/elide.h"
#include "ui/flow_layout.h"
#include "ui/glove_tab.h"
#include "ui/keys_tab.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"
#include "ui/script_tab.h"

namespace ms::ui {

// Four histograms (l_wrist, r_wrist, l_ankle, r_ankle) of `h` (4 x division).
static void histogramPlots(const char* id, const std::vector<float>& h, int division, float width) {
  static const char* names[4] = {"left wrist", "right wrist", "left ankle", "right ankle"};
  if (int(h.size()) < 4 * division) {
    ImGui::TextDisabled("(no histograms)");
    return;
  }
  float top = 0;
  for (float v : h) top = std::max(top, v);
  for (int j = 0; j < 4; ++j) {
    ImGui::PushID(j);
    ImGui::PlotHistogram("##h", h.data() + j * division, division, 0, names[j], 0.0f, top * 1.05f,
                         ImVec2(width, 46));
    ImGui::PopID();
  }
  (void)id;
}

// Exact key-pose match: pick frames in the 3D view, find clips holding them in order.
static void drawKeyPoseSearch(AppState& s) {
  SearchTabState& t = s.search;
  if (!t.keyPoses.empty()) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Exact key-pose match")) return;
  ImGui::TextWrapped("Scrub the 3D view to a pose and add it, or take the sketch's initial and closing postures; "
                     "clips whose quantised wrists and ankles pass through every key pose in order are listed "
                     "with the frames.");
  if (ImGui::Button("Add 3D view frame")) addKeyPoseFromView(s);
  ImGui::SameLine();
  ImGui::BeginDisabled(s.chosenResult < 0);
  if (ImGui::Button("From sketch figures")) keyPosesFromSketch(s);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("The initial and closing figures, as the 3D postures of the chosen Find-motion result");
  ImGui::EndDisabled();
  ImGui::BeginDisabled(t.keyPoses.empty());
  if (ImGui::Button("Match")) startKeyPoseSearch(s);
  ImGui::SameLine();
  if (ImGui::Button("Clear")) clearKeyPoses(s);
  ImGui::EndDisabled();
  for (size_t k = 0; k < t.keyPoses.size(); ++k)
    ImGui::BulletText("%s frame %d", s.clips[t.keyPoses[k].clipIndex].name.c_str(), t.keyPoses[k].frame);
  if (!t.keyPoseSearched) return;
  if (t.keyPoseHits.empty()) ImGui::TextDisabled("No clip holds these key poses in order.");
  ImGui::BeginChild("keyhits", ImVec2(0, std::min(120.0f, 20.0f + 18.0f * float(t.keyPoseHits.size()))), true);
  for (size_t i = 0; i < t.keyPoseHits.size(); ++i) {
    const KeyPoseHit& h = t.keyPoseHits[i];
    std::string frames;
    for (int f : h.frames) frames += (frames.empty() ? "" : ", ") + std::to_string(f);
    std::string line = s.clips[h.clipIndex].name + "  @ " + frames;
    ImGui::PushID(int(i));
    if (ImGui::Selectable(line.c_str(), false) && !h.frames.empty())
      showClip(s, h.clipIndex, h.frames.front(), h.frames.back());
    ImGui::PopID();
  }
  ImGui::EndChild();
}

// The running search: what, how far (the index build's clips), Cancel.
static void drawSearchProgress(AppState& s) {
  const SearchJob* job = s.search.job.get();
  if (!searchJobRunning(s) || !job) return;
  const double f = job->progress.fraction();
  char overlay[64];
  if (f >= 0)
    std::snprintf(overlay, sizeof overlay, "%.0f%% (%lld of %lld clips)", 100 * f, job->progress.done.load(),
                  job->progress.total.load());
  else
    std::snprintf(overlay, sizeof overlay, "%.1f s", s.now - job->startedAt);
  const PendingSearch* next = s.search.pending.empty() ? nullptr : &s.search.pending.back();
  if (job->superseded && next)
    ImGui::TextDisabled("Searching: %s (after the index this search builds)", next->what.c_str());
  else
    ImGui::TextDisabled("Searching: %s", job->what.c_str());
  ImGui::ProgressBar(f >= 0 ? float(f) : 0.0f, ImVec2(-70, 0), overlay);
  ImGui::SameLine();
  if (ImGui::Button("Cancel##search")) cancelSearchJob(s);
}

static void drawSearchTab(AppState& s) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.45f, 1), "Histogram search");
  ImGui::Separator();
  if (!s.histogramSearch || s.clips.empty()) {
    ImGui::TextWrapped(
        "Find library motions by example: wrist and ankle positions are quantised into occurrence "
        "histograms and compared. %s",
        s.clips.empty() ? "The library is empty: import a BVH folder first." : "Not available in this build.");
    return;
  }
  SearchTabState& t = s.search;
  ImGui::TextDisabled("Query");
  if (ImGui::RadioButton("Library clip", !t.queryFromResult && !t.queryFromTake))
    t.queryFromResult = false, t.queryFromTake = false;
  flow(checkboxWidth("Sketch result"));  // (the row wraps in a narrow panel)
  if (ImGui::RadioButton("Sketch result", t.queryFromResult)) t.queryFromResult = true, t.queryFromTake = false;
  flow(checkboxWidth("Take"));
  if (ImGui::RadioButton("Take", t.queryFromTake)) t.queryFromTake = true, t.queryFromResult = false;
  if (t.queryFromTake) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, "%s", t.takePath.c_str());
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputTextWithHint("##takepath", "path of a take (.bvh)", buf, sizeof buf)) t.takePath = buf;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("A recorded take outside the library, as BVH (a take the Glove tab recorded)");
  } else if (!t.queryFromResult) {
    const char* cur = t.query.clipIndex >= 0 && t.query.clipIndex < int(s.clips.size())
                          ? s.clips[t.query.clipIndex].name.c_str() : "(pick a clip)";
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##queryclip", cur)) {
      for (int i = 0; i < int(s.clips.size()); ++i)
        if (ImGui::Selectable(s.clips[i].name.c_str(), i == t.query.clipIndex)) t.query.clipIndex = i;
      ImGui::EndCombo();
    }
  } else if (s.chosenResult < 0 && !appliedMotionShown(s)) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("No sketch result chosen yet (Sketch tab, step 5).");
    ImGui::PopStyleColor();
  } else if (s.chosenResult < 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    const MotionEditInfo applied = motionEditInfo(s);  // (the segment, not the retimed motion's frames)
    ImGui::TextWrapped("The sketch's motion: %s frames %d-%d", s.clips[size_t(s.previewClip)].name.c_str(),
                       applied.startFrame, applied.endFrame);
    ImGui::PopStyleColor();
  }
  ImGui::RadioButton("32 subspaces", &t.query.division, 32);
  ImGui::SameLine();
  ImGui::RadioButton("8 octants", &t.query.division, 8);
  ImGui::Checkbox("Paper's method (eq. 4.2)", &t.query.paperMethod);
  if (ImGui::Button("Search", ImVec2(-1, 0))) startHistogramSearch(s);
  drawSearchProgress(s);
  drawKeyPoseSearch(s);
  if (t.hits.empty()) return;

  ImGui::Spacing();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Results for %s", t.queryLabel.c_str());
  ImGui::PopStyleColor();
  ImGui::BeginChild("hits", ImVec2(0, 150), true);
  // Names that do not fit are cut with "...", whole on hover.
  auto measure = [](const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; };
  const float room = ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x;
  for (int i = 0; i < int(t.hits.size()); ++i) {
    const auto& h = t.hits[i];
    char line[256];
    std::snprintf(line, sizeof line, "%2d. %.3f  %s", i + 1, h.dissimilarity, s.clips[h.clipIndex].name.c_str());
    const std::string shown = elideToWidth(line, room, measure);
    ImGui::PushID(i);
    if (ImGui::Selectable(shown.c_str(), t.selected == i)) selectSearchHit(s, i);
    if (shown != line && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", line);
    ImGui::PopID();
  }
  ImGui::EndChild();
  if (t.selected >= 0 && ImGui::Button("Search from this result", ImVec2(-1, 0))) searchFromSelectedHit(s);

  float w = (ImGui::GetContentRegionAvail().x - 8) * 0.5f;
  ImGui::Columns(2, "hist", false);
  ImGui::TextDisabled("query");
  histogramPlots("q", t.queryHistograms, t.query.division, w);
  ImGui::NextColumn();
  ImGui::TextDisabled("%s", t.selected >= 0 ? "selected result" : "select a result");
  if (t.selected >= 0) histogramPlots("r", t.selectedHistograms, t.query.division, w);
  ImGui::Columns(1);
}

void drawSideTabs(AppState& s) {
  // Five tabs in a narrow panel (1024 px window): tighter tab padding, so no name is cut.
  const bool narrow = ImGui::GetContentRegionAvail().x < 340 * ImGui::GetIO().FontGlobalScale;
  if (narrow) ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4, ImGui::GetStyle().FramePadding.y));
  const bool open = ImGui::BeginTabBar("sidetabs");
  if (narrow) ImGui::PopStyleVar();
  if (!open) return;
  struct TabDef {
    SideTab tab;
    const char* name;
  } tabs[] = {{SideTab::sketch, "Sketch"},
              {SideTab::glove, "Glove"},
              {SideTab::script, "Script"},
              {SideTab::search, "Search"},
              {SideTab::keys, "Keys"}};
  for (const auto& t : tabs) {
    ImGuiTabItemFlags flags = 0;
    if (s.tab == t.tab && ImGui::GetFrameCount() < 3) flags |= ImGuiTabItemFlags_SetSelected;
    if (t.tab == SideTab::search && s.glove.openSearchTab) flags |= ImGuiTabItemFlags_SetSelected;
    if (!ImGui::BeginTabItem(t.name, nullptr, flags)) continue;
    if (ImGui::GetFrameCount() >= 3) s.tab = t.tab;
    if (t.tab == SideTab::search) s.glove.openSearchTab = false;
    ImGui::BeginChild("tabbody");
    switch (t.tab) {
      case SideTab::sketch: drawWorkflow(s); break;
      case SideTab::glove: drawGloveTab(s); break;
      case SideTab::script: drawScriptTab(s); break;
      case SideTab::search: drawSearchTab(s); break;
      case SideTab::keys: drawKeysTab(s); break;
    }
    ImGui::EndChild();
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

}  // namespace ms::ui
