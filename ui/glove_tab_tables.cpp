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
#include "ui/flow_layout.h"
#include "ui/glove_tab.h"

namespace ms::ui {

namespace {
const char* kFingerNames[puppet::kGloveAngles] = {"Thumb base", "Thumb tip", "Index base", "Index tip",   "Third base",
                                                  "Third tip",  "Ring base", "Ring tip",   "Little base", "Little tip"};
int currentTable(const GloveTabState& g) { return std::clamp(g.glove.state.table, 0, g.tables.tableCount() - 1); }
// The tab's status line, also posted as a message; returns `ok`.
bool tell(AppState& s, Message::Tier tier, std::string text, bool ok = true) {
  s.glove.status = std::move(text);
  postMessage(s, tier, s.glove.status);
  return ok;
}
// After a tables file was saved or loaded: the error, else "Saved N tables to F" (`done`, `where`).
bool tellTablesFile(AppState& s, const std::optional<Error>& err, const char* done, const char* where) {
  const GloveTabState& g = s.glove;
  if (err) return tell(s, Message::error, err->str(), false);
  return tell(s, Message::info,
              std::string(done) + " " + std::to_string(g.tables.tableCount()) + " tables " + where + " " + g.tablePath);
}
}  // namespace

void gloveNextTable(AppState& s) {
  GloveTabState& g = s.glove;
  g.glove.state.table = (currentTable(g) + 1) % g.tables.tableCount();
  tell(s, Message::info, "Table: " + g.tables.table(g.glove.state.table).name);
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
  return tell(s, Message::info, "Pair " + std::to_string(g.pairs.size()) + " added (" + label + ")");
}

bool gloveLearnTable(AppState& s) {
  GloveTabState& g = s.glove;
  int t = currentTable(g);
  auto l = g.pairs.learn(g.tables.table(t), g.lambda);
  if (!l) return tell(s, Message::warning, l.error().message, false);
  g.tables.replaceTable(t, l->table);
  g.fitReport = puppet::fitReportText(l->report, g.tables.mapping().joints);
  return tell(s, Message::info, "Learnt table \"" + g.tables.table(t).name + "\": " + g.fitReport);
}

bool gloveSaveTables(AppState& s) { return tellTablesFile(s, s.glove.tables.save(s.glove.tablePath), "Saved", "to"); }

bool gloveLoadTables(AppState& s) {
  return tellTablesFile(s, s.glove.tables.load(s.glove.tablePath), "Loaded", "from");
}

// ---------------------------------------------------------------- widgets
namespace {

void inputString(const char* label, std::string& v, float width) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", v.c_str());
  ImGui::SetNextItemWidth(width);
  if (ImGui::InputText(label, buf, sizeof buf)) v = buf;
}

// A combo of `count` names; picking one sets `current`.
template <typename NameOf>
void nameCombo(const char* label, int& current, int count, NameOf nameOf) {
  ImGui::SetNextItemWidth(-90);
  if (!ImGui::BeginCombo(label, nameOf(current).c_str())) return;
  for (int i = 0; i < count; ++i) {
    ImGui::PushID(i);
    if (ImGui::Selectable(nameOf(i).c_str(), i == current)) current = i;
    ImGui::PopID();
  }
  ImGui::EndCombo();
}

void drawTableList(AppState& s) {
  GloveTabState& g = s.glove;
  const int t = currentTable(g);
  int picked = t;
  nameCombo("Table", picked, g.tables.tableCount(),
            [&](int i) -> const std::string& { return g.tables.table(i).name; });
  if (picked != t) g.glove.state.table = picked;
  // (The row wraps in a narrow panel: at 1024 px Redo went under the scroll bar.)
  if (ImGui::Button("New")) g.glove.state.table = g.tables.newTable("table");
  flow(buttonWidth("Duplicate"));
  if (ImGui::Button("Duplicate")) g.glove.state.table = g.tables.duplicateTable(t);
  flow(buttonWidth("Delete"));
  if (ImGui::Button("Delete")) {
    if (auto err = g.tables.deleteTable(t))
      g.status = err->message;
    else
      g.glove.state.table = std::min(t, g.tables.tableCount() - 1);
  }
  flow(buttonWidth("Undo"));
  ImGui::BeginDisabled(!g.tables.canUndo());
  if (ImGui::Button("Undo")) g.tables.undo();
  ImGui::EndDisabled();
  flow(buttonWidth("Redo"));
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
  nameCombo("Joint", g.editJoint, puppet::kPuppetJoints, [&](int j) -> const std::string& { return names[size_t(j)]; });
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
      nameCombo("Clip", g.targetClip, int(s.clips.size()),
                [&](int i) -> const std::string& { return s.clips[size_t(i)].name; });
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
