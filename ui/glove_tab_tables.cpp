// The Glove tab's Tables and Learn pages: the puppet mapping tables (eq.
// 3.1-3.3) edited with the figure updating live (puppet/table_editor.h), and a
// table learnt from demonstrated pairs (puppet/demo_pairs.h): a held hand
// pose with a target pose shown beside the figure (a library clip frame, or
// the figure's pose frozen). Commands first, then the widgets.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "puppet/puppet_pose.h"
#include "ui/commands.h"
#include "ui/glove_tab.h"

namespace ms::ui {

namespace {
const char* kFingerNames[puppet::kGloveAngles] = {"Thumb base", "Thumb tip", "Index base", "Index tip",   "Third base",
                                                  "Third tip",  "Ring base", "Ring tip",   "Little base", "Little tip"};
int currentTable(const GloveTabState& g) { return std::clamp(g.glove.state.table, 0, g.tables.tableCount() - 1); }
}  // namespace

void gloveNextTable(AppState& s) {
  GloveTabState& g = s.glove;
  g.glove.state.table = (currentTable(g) + 1) % g.tables.tableCount();
  g.status = "Table: " + g.tables.table(g.glove.state.table).name;
  postMessage(s, Message::info, g.status);
}

void gloveUpdateTarget(AppState& s) {
  GloveTabState& g = s.glove;
  g.target.reset();
  g.targetPositions.clear();
  if (!g.model) return;
  if (g.targetSource == 0) {
    if (s.clips.empty()) return;
    g.targetClip = std::clamp(g.targetClip, 0, int(s.clips.size()) - 1);
    const Clip& c = s.clips[size_t(g.targetClip)];
    g.targetFrame = std::clamp(g.targetFrame, 0, std::max(0, c.frameCount - 1));
    auto a = puppet::puppetAnglesFromFrame(*g.model, g.tables.mapping().joints, c, g.targetFrame);
    if (!a) return;
    g.target = *a;
  } else {
    if (!g.frozenTarget) return;
    g.target = g.frozenTarget;
  }
  // Drawn beside the figure (to its right), standing on the floor, facing the same way.
  auto rows = puppet::puppetRowsOfJoints(*g.model, g.tables.mapping().joints);
  puppet::Pose p;
  Vec3 hips = g.livePositions.empty() ? Vec3{} : g.livePositions[size_t(g.model->j.hips)];
  puppet::applyPuppetAngles(*g.model, rows, *g.target, Quat{},
                            {hips.x - 90, g.model->standingHipsHeight + g.options.ankleHeightCm, hips.z}, p);
  puppet::posePositions(*g.model, p, g.targetPositions);
  double lowest = 0;
  for (const Vec3& q : g.targetPositions) lowest = std::min(lowest, q.y);
  for (Vec3& q : g.targetPositions) q.y -= lowest;
}

bool gloveAddPair(AppState& s) {
  GloveTabState& g = s.glove;
  gloveUpdateTarget(s);
  if (!g.target) {
    g.status =
        g.targetSource == 0 ? "No target: the library has no clips" : "No target: freeze the figure's pose first";
    return false;
  }
  std::string label = g.targetSource == 0
                          ? s.clips[size_t(g.targetClip)].name + " frame " + std::to_string(g.targetFrame)
                          : "frozen pose";
  g.pairs.add(g.input.fingersDeg, *g.target, label);
  char buf[128];
  std::snprintf(buf, sizeof buf, "Pair %d added (%s)", g.pairs.size(), label.c_str());
  g.status = buf;
  postMessage(s, Message::info, buf);
  return true;
}

bool gloveLearnTable(AppState& s) {
  GloveTabState& g = s.glove;
  int t = currentTable(g);
  auto l = g.pairs.learn(g.tables.table(t), g.lambda);
  if (!l) {
    g.status = l.error().message;
    postMessage(s, Message::warning, g.status);
    return false;
  }
  g.tables.replaceTable(t, l->table);
  g.fitReport = puppet::fitReportText(l->report, g.tables.mapping().joints);
  g.status = "Learnt table \"" + g.tables.table(t).name + "\": " + g.fitReport;
  postMessage(s, Message::info, g.status);
  return true;
}

bool gloveSaveTables(AppState& s) {
  GloveTabState& g = s.glove;
  if (auto err = g.tables.save(g.tablePath)) {
    g.status = err->str();
    postMessage(s, Message::error, g.status);
    return false;
  }
  g.status = "Saved " + std::to_string(g.tables.tableCount()) + " tables to " + g.tablePath;
  postMessage(s, Message::info, g.status);
  return true;
}

bool gloveLoadTables(AppState& s) {
  GloveTabState& g = s.glove;
  if (auto err = g.tables.load(g.tablePath)) {
    g.status = err->str();
    postMessage(s, Message::error, g.status);
    return false;
  }
  g.status = "Loaded " + std::to_string(g.tables.tableCount()) + " tables from " + g.tablePath;
  postMessage(s, Message::info, g.status);
  return true;
}

// ---------------------------------------------------------------- widgets
namespace {

void inputString(const char* label, std::string& v, float width) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", v.c_str());
  ImGui::SetNextItemWidth(width);
  if (ImGui::InputText(label, buf, sizeof buf)) v = buf;
}

void drawTableList(AppState& s) {
  GloveTabState& g = s.glove;
  int t = currentTable(g);
  ImGui::SetNextItemWidth(-90);
  if (ImGui::BeginCombo("Table", g.tables.table(t).name.c_str())) {
    for (int i = 0; i < g.tables.tableCount(); ++i) {
      ImGui::PushID(i);
      if (ImGui::Selectable(g.tables.table(i).name.c_str(), i == t)) g.glove.state.table = i;
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  if (ImGui::Button("New")) g.glove.state.table = g.tables.newTable("table");
  ImGui::SameLine();
  if (ImGui::Button("Duplicate")) g.glove.state.table = g.tables.duplicateTable(t);
  ImGui::SameLine();
  if (ImGui::Button("Delete")) {
    if (auto err = g.tables.deleteTable(t))
      g.status = err->message;
    else
      g.glove.state.table = std::min(t, g.tables.tableCount() - 1);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!g.tables.canUndo());
  if (ImGui::Button("Undo")) g.tables.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!g.tables.canRedo());
  if (ImGui::Button("Redo")) g.tables.redo();
  ImGui::EndDisabled();
  if (g.glove.state.table < 0) g.glove.state.table = t;
  inputString("##rename", g.renameBuffer, -90);
  ImGui::SameLine();
  if (ImGui::Button("Rename")) {
    if (auto err = g.tables.renameTable(currentTable(g), g.renameBuffer))
      g.status = "Rename: " + err->message;
    else
      g.status = "Renamed to \"" + g.renameBuffer + "\"";
  }
}

void drawRowEditor(AppState& s) {
  GloveTabState& g = s.glove;
  int t = currentTable(g);
  const auto& names = g.tables.mapping().joints;
  ImGui::SetNextItemWidth(-90);
  if (ImGui::BeginCombo("Joint", names[size_t(g.editJoint)].c_str())) {
    for (int j = 0; j < puppet::kPuppetJoints; ++j)
      if (ImGui::Selectable(names[size_t(j)].c_str(), j == g.editJoint)) g.editJoint = j;
    ImGui::EndCombo();
  }
  ImGui::RadioButton("x (pitch)", &g.editAxis, 0);
  ImGui::SameLine();
  ImGui::RadioButton("y (turn)", &g.editAxis, 1);
  ImGui::SameLine();
  ImGui::RadioButton("z (roll)", &g.editAxis, 2);
  const int row = g.editJoint * 3 + g.editAxis;
  const auto& pi = g.tables.table(t).pi[size_t(row)];
  ImGui::TextDisabled("deg per deg of finger bend; now %.1f deg", g.engine ? g.engine->lastPuppetAngles()[row] : 0.0);
  for (int k = 0; k < puppet::kGloveAngles; ++k) {
    float v = float(pi[size_t(k)]);
    ImGui::SetNextItemWidth(-90);
    if (ImGui::DragFloat(kFingerNames[k], &v, 0.01f, -3, 3, "%.2f")) g.tables.setCoefficient(t, row, k, v);
  }
  float b = float(pi[puppet::kGloveAngles]);
  ImGui::SetNextItemWidth(-90);
  if (ImGui::DragFloat("Initial deg", &b, 0.5f, -180, 180, "%.1f")) g.tables.setCoefficient(t, row, 10, b);
  float lim[2] = {float(g.tables.table(t).minDeg), float(g.tables.table(t).maxDeg)};
  ImGui::SetNextItemWidth(-90);
  if (ImGui::DragFloat2("Limits deg", lim, 0.5f, -180, 180, "%.0f"))
    g.tables.setLimits(t, lim[0], std::max(lim[0], lim[1]));
}

}  // namespace

void drawGloveTablesPage(AppState& s) {
  GloveTabState& g = s.glove;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Each joint angle = the ten finger bends times their weights + an initial value (eq. 3.1).");
  ImGui::PopStyleColor();
  drawTableList(s);
  ImGui::Separator();
  drawRowEditor(s);
  ImGui::Separator();
  inputString("File", g.tablePath, -90);
  if (ImGui::Button("Load")) gloveLoadTables(s);
  ImGui::SameLine();
  if (ImGui::Button("Save")) gloveSaveTables(s);
  ImGui::SameLine();
  ImGui::Checkbox("Thumbs-up switches", &g.gestureSwitch);
  ImGui::Separator();
  drawGloveFingerSliders(g);
}

void drawGloveLearnPage(AppState& s) {
  GloveTabState& g = s.glove;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Hold a hand pose for the target shown beside the figure, add the pair; after a few, learn.");
  ImGui::PopStyleColor();
  ImGui::RadioButton("Library frame", &g.targetSource, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Frozen pose", &g.targetSource, 1);
  if (g.targetSource == 0) {
    if (s.clips.empty()) {
      ImGui::TextDisabled("The library has no clips");
    } else {
      g.targetClip = std::clamp(g.targetClip, 0, int(s.clips.size()) - 1);
      ImGui::SetNextItemWidth(-90);
      if (ImGui::BeginCombo("Clip", s.clips[size_t(g.targetClip)].name.c_str())) {
        for (int i = 0; i < int(s.clips.size()); ++i) {
          ImGui::PushID(i);
          if (ImGui::Selectable(s.clips[size_t(i)].name.c_str(), i == g.targetClip)) g.targetClip = i;
          ImGui::PopID();
        }
        ImGui::EndCombo();
      }
      ImGui::SetNextItemWidth(-90);
      ImGui::SliderInt("Frame", &g.targetFrame, 0, std::max(0, s.clips[size_t(g.targetClip)].frameCount - 1));
    }
  } else if (ImGui::Button("Freeze the figure's pose") && g.engine) {
    g.frozenTarget = g.engine->lastPuppetAngles();
  }
  drawGloveFingerSliders(g);
  if (ImGui::Button("Add pair")) gloveAddPair(s);
  ImGui::SameLine();
  ImGui::Text("%d pairs", g.pairs.size());
  ImGui::SameLine();
  if (ImGui::Button("Clear pairs")) g.pairs.clear(), g.fitReport.clear();
  ImGui::SetNextItemWidth(-90);
  ImGui::DragFloat("Prior weight", &g.lambda, 1, 0, 1e6, "%.0f", ImGuiSliderFlags_Logarithmic);
  if (ImGui::Button("Learn table")) gloveLearnTable(s);
  ImGui::SameLine();
  ImGui::TextDisabled("into \"%s\" (Undo on Tables)", g.tables.table(currentTable(g)).name.c_str());
  if (!g.fitReport.empty()) ImGui::TextWrapped("Fit: %s", g.fitReport.c_str());
  for (int i = 0; i < g.pairs.size(); ++i) {
    ImGui::PushID(i);
    if (ImGui::SmallButton("x")) {
      g.pairs.remove(i);
      ImGui::PopID();
      break;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%d. %s", i + 1, g.pairs.label(i).c_str());
    ImGui::PopID();
  }
}

}  // namespace ms::ui
