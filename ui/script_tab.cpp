// The Script tab (ui/script_tab.h). Sections: state and commands | the text
// with its understood sentences | characters and objects | the timetable
// (Gantt chart) | the figures in the 3D view.
#include "ui/script_tab.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "motion/forward_kinematics.h"
#include "nl/motion_store.h"
#include "ui/commands.h"
#include "ui/flow_layout.h"
#include "ui/panels.h"
#include "ui/scene.h"

namespace ms::ui {

// ---- state and commands -------------------------------------------------

namespace {
nl::Scene defaultScene() {
  nl::Scene sc;
  sc.characters.push_back({"Neo", "human", {2.5, 0, 0}, -90, nl::Posture::standing, "male", ""});
  sc.characters.push_back({"Jack", "human", {0, 0, 0}, 90, nl::Posture::standing, "male", ""});
  sc.objects.push_back({"red bottle", {0.6, 0.9, -1.5}, 0.25, 0.5});
  return sc;
}

std::string frameSummary(const nl::QueryFrame& q) {
  std::string s = q.agent + " " + q.verb;
  if (!q.target.empty()) s += " -> " + q.target;
  if (!q.instrument.empty()) s += std::string(" with ") + q.instrument + (q.instrumentHeld ? " (held)" : "");
  if (!q.bodyPart.empty()) s += " in the " + q.bodyPart;
  for (const auto& a : q.adverbs) s += ", " + a;
  return s;
}
}  // namespace

ScriptTabState& scriptTabState(AppState& s) {
  if (!s.scriptTab) {
    s.scriptTab = std::make_shared<ScriptTabState>();
    s.scriptTab->text = "Neo waves to Jack. At the same time, Jack takes the red bottle. Jack hits Neo with it.";
    s.scriptTab->scene = defaultScene();
  }
  return *s.scriptTab;
}

void runScriptCommand(AppState& s) {
  ScriptTabState& t = scriptTabState(s);
  t.result.reset();
  t.animation.clear();
  t.positions.clear();
  t.playing = false;
  t.time = 0;
  if (!t.engine) {
    auto e = nl::ScriptEngine::create();
    if (!e) {
      t.status = e.error().str();
      postMessage(s, Message::error, "Script: " + t.status);
      return;
    }
    t.engine = std::move(*e);
  }
  if (!s.library) {
    t.status = "no library is open";
    postMessage(s, Message::error, "Script: " + t.status);
    return;
  }
  if (!t.db) {
    auto db = nl::loadMotionDatabase(*s.library);
    if (!db) {
      t.status = db.error().str();
      postMessage(s, Message::error, "Script: " + t.status);
      return;
    }
    t.db = std::move(*db);
  }
  auto r = t.engine->run(t.text, t.scene, *t.db, "the scene");
  if (!r) {
    t.status = r.error().str();
    postMessage(s, Message::error, "Script: " + t.status);
    return;
  }
  t.result = std::move(*r);
  auto anim = nl::synthesizeScript(*t.result, *s.library, *t.db);
  if (anim) {
    t.animation = std::move(*anim);
    for (const auto& a : t.animation) t.positions.push_back(clipPositions(a.clip));
  }
  int unhandled = int(t.result->understanding.unhandled.size() + t.result->schedule.unhandled.size());
  double end = 0;
  for (const auto& e : t.result->schedule.entries) end = std::max(end, e.end);
  char buf[256];
  std::snprintf(buf, sizeof buf, "Script: %zu query frames, %zu timetable entries, %d not made into motion, %.1f s",
                t.result->understanding.frames.size(), t.result->schedule.entries.size(), unhandled, end);
  t.status = buf + 8;
  postMessage(s, Message::info, buf);
  t.playing = !t.animation.empty();
  t.lastNow = -1;
}

// ---- the text and its sentences ----------------------------------------

namespace {
void drawSentences(ScriptTabState& t) {
  if (!t.result) return;
  const auto& u = t.result->understanding;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Sentences (green: understood and made into motion; amber: partly; red: none)");
  ImGui::PopStyleColor();
  for (size_t i = 0; i < u.sentences.size(); ++i) {
    const auto& sp = u.sentences[i];
    int made = 0, missing = 0;
    for (const auto& q : u.frames)
      if (q.sentence == int(i)) (t.result->schedule.mainEntry[size_t(q.id)] >= 0 ? made : missing)++;
    for (const auto& x : u.unhandled)
      if (x.sentence == int(i)) ++missing;
    ImVec4 col = missing == 0 && made > 0 ? ImVec4(0.45f, 0.85f, 0.45f, 1)
                 : made > 0               ? ImVec4(0.95f, 0.75f, 0.3f, 1)
                                          : ImVec4(0.95f, 0.4f, 0.35f, 1);
    ImGui::PushID(int(i));
    ImGui::PushStyleColor(ImGuiCol_Text, col);
    ImGui::TextWrapped("%s", sp.text.c_str());  // (wrapped: a long sentence in a narrow panel)
    ImGui::PopStyleColor();
    ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    ImGui::GetWindowDrawList()->AddLine(ImVec2(a.x, b.y), b, ImGui::GetColorU32(col), 1.5f);
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      for (const auto& q : u.frames)
        if (q.sentence == int(i)) {
          int e = t.result->schedule.mainEntry[size_t(q.id)];
          ImGui::Text("frame %d: %s", q.id, frameSummary(q).c_str());
          if (e >= 0) {
            const auto& en = t.result->schedule.entries[size_t(e)];
            ImGui::TextDisabled("   %s, %.2f-%.2f s", en.clip.empty() ? "procedural" : en.clip.c_str(), en.start,
                                en.end);
          }
        }
      for (const auto& x : u.unhandled)
        if (x.sentence == int(i))
          ImGui::TextColored(ImVec4(0.95f, 0.5f, 0.4f, 1), "%s: %s", x.verb.c_str(), x.reason.c_str());
      for (const auto& x : t.result->schedule.unhandled)
        if (x.sentence == int(i))
          ImGui::TextColored(ImVec4(0.95f, 0.5f, 0.4f, 1), "%s: %s", x.verb.c_str(), x.reason.c_str());
      ImGui::EndTooltip();
    }
    ImGui::PopID();
  }
}

// ---- characters and objects ---------------------------------------------

void drawSceneList(ScriptTabState& t) {
  if (!ImGui::CollapsingHeader("Characters and objects", ImGuiTreeNodeFlags_DefaultOpen)) return;
  static const char* postures[] = {"standing", "sitting", "lying"};
  int removeChar = -1, removeObj = -1;
  for (size_t i = 0; i < t.scene.characters.size(); ++i) {
    auto& c = t.scene.characters[i];
    ImGui::PushID(int(i));
    char name[64];
    std::snprintf(name, sizeof name, "%s", c.name.c_str());
    ImGui::SetNextItemWidth(80);
    if (ImGui::InputText("##name", name, sizeof name)) c.name = name;
    // (Each field on the same line while it fits the panel, else on the next.)
    flow(fieldWidth(110, "x z##p"));
    float pos[2] = {float(c.position.x), float(c.position.z)};
    ImGui::SetNextItemWidth(110);
    if (ImGui::DragFloat2("x z##p", pos, 0.05f)) c.position.x = pos[0], c.position.z = pos[1];
    flow(fieldWidth(55, "deg"));
    float facing = float(c.facingDeg);
    ImGui::SetNextItemWidth(55);
    if (ImGui::DragFloat("deg", &facing, 1.0f, -180, 180)) c.facingDeg = facing;
    flow(100);
    int p = int(c.posture);
    ImGui::SetNextItemWidth(100);
    if (ImGui::Combo("##posture", &p, postures, 3)) c.posture = nl::Posture(p);
    flow(buttonWidth("x"));
    if (ImGui::SmallButton("x")) removeChar = int(i);
    ImGui::PopID();
  }
  if (ImGui::SmallButton("+ character")) {
    nl::SceneCharacter c;
    c.name = "Person" + std::to_string(t.scene.characters.size() + 1);
    c.position = {double(t.scene.characters.size()) * 1.5, 0, 2};
    t.scene.characters.push_back(c);
  }
  for (size_t i = 0; i < t.scene.objects.size(); ++i) {
    auto& o = t.scene.objects[i];
    ImGui::PushID(1000 + int(i));
    char name[64];
    std::snprintf(name, sizeof name, "%s", o.name.c_str());
    ImGui::SetNextItemWidth(80);
    if (ImGui::InputText("##oname", name, sizeof name)) o.name = name;
    flow(fieldWidth(150, "xyz##op"));
    float pos[3] = {float(o.position.x), float(o.position.y), float(o.position.z)};
    ImGui::SetNextItemWidth(150);
    if (ImGui::DragFloat3("xyz##op", pos, 0.05f)) o.position = {pos[0], pos[1], pos[2]};
    flow(fieldWidth(45, "m"));
    float size = float(o.size);
    ImGui::SetNextItemWidth(45);
    if (ImGui::DragFloat("m", &size, 0.01f, 0.01f, 10)) o.size = size;
    flow(buttonWidth("x"));
    if (ImGui::SmallButton("x")) removeObj = int(i);
    ImGui::PopID();
  }
  if (ImGui::SmallButton("+ object"))
    t.scene.objects.push_back({"object" + std::to_string(t.scene.objects.size() + 1), {1, 0.8, 1}, 0.3, 1});
  if (removeChar >= 0 && t.scene.characters.size() > 1)
    t.scene.characters.erase(t.scene.characters.begin() + removeChar);
  if (removeObj >= 0) t.scene.objects.erase(t.scene.objects.begin() + removeObj);
}

// ---- the timetable ------------------------------------------------------

void drawGantt(ScriptTabState& t) {
  if (!t.result || !ImGui::CollapsingHeader("Timetable", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const auto& entries = t.result->schedule.entries;
  double end = 0.1;
  for (const auto& e : entries) end = std::max(end, e.end);
  float width = ImGui::GetContentRegionAvail().x, label = 70, row = 22;
  int n = int(t.result->scene.characters.size());
  ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  float scale = (width - label - 8) / float(end);
  float h = row * float(n) + 18;
  ImGui::InvisibleButton("gantt", ImVec2(width, h));
  bool hovered = ImGui::IsItemHovered();
  ImVec2 mouse = ImGui::GetMousePos();
  // Seconds along the top.
  for (int sec = 0; sec <= int(end); sec += std::max(1, int(end / 8))) {
    float x = o.x + label + float(sec) * scale;
    dl->AddLine(ImVec2(x, o.y + 14), ImVec2(x, o.y + h), IM_COL32(80, 80, 90, 120));
    char b[16];
    std::snprintf(b, sizeof b, "%ds", sec);
    dl->AddText(ImVec2(x + 2, o.y), IM_COL32(150, 150, 160, 255), b);
  }
  const nl::TimetableEntry* tip = nullptr;
  for (int c = 0; c < n; ++c) {
    const std::string& who = t.result->scene.characters[size_t(c)].name;
    float y = o.y + 16 + row * float(c);
    dl->AddText(ImVec2(o.x, y + 3), IM_COL32(220, 220, 220, 255), who.c_str());
    for (const auto& e : entries) {
      if (e.character != who) continue;
      ImVec2 a(o.x + label + float(e.start) * scale, y + 2), b(o.x + label + float(e.end) * scale, y + row - 3);
      // Motions from clips are solid; automatic ones lighter; procedural ones hatched.
      ImU32 fill = e.automatic ? IM_COL32(90, 130, 190, 200) : IM_COL32(230, 150, 60, 230);
      if (e.procedural) fill = e.automatic ? IM_COL32(110, 170, 140, 180) : IM_COL32(200, 110, 170, 220);
      dl->AddRectFilled(a, b, fill, 3);
      if (e.automatic) dl->AddRect(a, b, IM_COL32(200, 220, 255, 255), 3, 0, 1.0f);
      if (e.procedural)
        for (float x = a.x; x < b.x; x += 6)
          dl->AddLine(ImVec2(x, b.y), ImVec2(std::min(b.x, x + 4), a.y), IM_COL32(255, 255, 255, 70));
      if (b.x - a.x > 30) {
        dl->PushClipRect(a, b, true);
        dl->AddText(ImVec2(a.x + 3, a.y + 2), IM_COL32(20, 20, 20, 255), e.verb.c_str());
        dl->PopClipRect();
      }
      if (hovered && mouse.x >= a.x && mouse.x <= b.x && mouse.y >= a.y && mouse.y <= b.y) tip = &e;
    }
  }
  if (!t.animation.empty()) {
    float x = o.x + label + float(t.time) * scale;
    dl->AddLine(ImVec2(x, o.y + 12), ImVec2(x, o.y + h), IM_COL32(255, 240, 120, 255), 2);
  }
  if (tip) {
    ImGui::BeginTooltip();
    ImGui::Text("%s %s%s%s", tip->character.c_str(), tip->verb.c_str(), tip->automatic ? " (automatic)" : "",
                tip->procedural ? " (procedural)" : "");
    ImGui::Text("%s", tip->clip.empty() ? "made by the program" : tip->clip.c_str());
    ImGui::Text("%.2f - %.2f s, for frame %d", tip->start, tip->end, tip->forQuery);
    ImGui::EndTooltip();
  } else if (hovered && ImGui::IsMouseDown(0) && !t.animation.empty()) {
    t.time = std::clamp(double(mouse.x - o.x - label) / scale, 0.0, end);
  }
  ImGui::TextDisabled("orange: from the text; blue, outlined: automatic; hatched: procedural");
}
// The script box wraps its own lines (ImGui's text box does not): where a line
// is full, the space there becomes a line break, so the text keeps its length
// and the cursor its place; a line break typed or left from before is a space
// again first (a script's sentences end with their full stops). A word longer
// than the line stays whole.
void wrapScriptLines(char* buf, int len, float width) {
  for (int i = 0; i < len; ++i)
    if (buf[i] == '\n') buf[i] = ' ';
  ImFont* font = ImGui::GetFont();
  const float scale = ImGui::GetFontSize() / font->FontSize;
  const char* end = buf + len;
  for (char* p = buf; p < end;) {
    char* q = const_cast<char*>(font->CalcWordWrapPositionA(scale, p, end, width));
    if (q >= end) break;
    while (q < end && *q != ' ' && q > p) --q;  // back to the space the line breaks at
    if (q <= p || *q != ' ') {                    // one word fills the line: on past it
      q = p;
      while (q < end && *q != ' ') ++q;
      if (q >= end) break;
    }
    *q = '\n';
    p = q + 1;
  }
}
int rewrapOnEdit(ImGuiInputTextCallbackData* data) {
  wrapScriptLines(data->Buf, data->BufTextLen, *static_cast<const float*>(data->UserData));
  data->BufDirty = true;
  return 0;
}
}  // namespace

void drawScriptTab(AppState& s) {
  ScriptTabState& t = scriptTabState(s);
  if (t.playing && !t.animation.empty()) {
    double dt = t.lastNow < 0 ? 0 : s.now - t.lastNow;
    t.time += std::clamp(dt, 0.0, 0.1);
    double end = t.animation.front().clip.duration();
    if (t.time > end) t.time = 0;
  }
  t.lastNow = s.now;
  if (!t.animation.empty() && s.followRoot) {
    // Keep every character in view: the orbit centre on their mean root.
    Vec3 sum{};
    int n = 0;
    for (size_t c = 0; c < t.animation.size(); ++c) {
      const Clip& clip = t.animation[c].clip;
      int f = std::clamp(int(t.time / clip.frameTime), 0, clip.frameCount - 1);
      int root = s.roles ? std::max(0, (*s.roles)[SketchJoint::root]) : 0;
      const float* p = &t.positions[c][(size_t(f) * clip.jointCount() + size_t(root)) * 3];
      sum = sum + Vec3{p[0], 0, p[2]};
      ++n;
    }
    if (n) s.camera.target = Vec3{sum.x / n, 85, sum.z / n};
  }
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.45f, 1), "Script");
  ImGui::Separator();
  ImGui::TextWrapped(
      "Write what the characters do. Each action verb becomes a query frame; motions are found in the "
      "library, scheduled, and joined into one animation per character.");
  char buf[8192];
  std::snprintf(buf, sizeof buf, "%s", t.text.c_str());
  const ImGuiStyle& st = ImGui::GetStyle();
  float wrap = ImGui::GetContentRegionAvail().x - 2 * st.FramePadding.x - st.ScrollbarSize;
  wrapScriptLines(buf, int(std::strlen(buf)), wrap);  // (while the box is not being typed in, it shows this)
  if (ImGui::InputTextMultiline("##script", buf, sizeof buf, ImVec2(-1, 110), ImGuiInputTextFlags_CallbackEdit,
                                rewrapOnEdit, &wrap)) {
    t.text = buf;
    std::replace(t.text.begin(), t.text.end(), '\n', ' ');
  }
  if (ImGui::Button("Make animation")) runScriptCommand(s);
  ImGui::SameLine();
  ImGui::BeginDisabled(t.animation.empty());
  if (ImGui::Button(t.playing ? "Pause" : "Play")) t.playing = !t.playing;
  ImGui::EndDisabled();
  if (!t.status.empty()) ImGui::TextWrapped("%s", t.status.c_str());
  drawSentences(t);
  drawSceneList(t);
  drawGantt(t);
}

// ---- the figures in the 3D view -----------------------------------------

bool addScriptFigures(const AppState& s, Scene& scene) {
  if (s.tab != SideTab::script || !s.scriptTab || s.scriptTab->animation.empty()) return false;
  const ScriptTabState& t = *s.scriptTab;
  static const Rgba colors[] = {
      {0.95f, 0.62f, 0.25f, 1}, {0.45f, 0.7f, 0.95f, 1}, {0.6f, 0.9f, 0.5f, 1}, {0.9f, 0.5f, 0.8f, 1}};
  for (size_t c = 0; c < t.animation.size(); ++c) {
    const Clip& clip = t.animation[c].clip;
    int J = clip.jointCount();
    int f = std::clamp(int(t.time / clip.frameTime), 0, clip.frameCount - 1);
    std::vector<Vec3> pose(static_cast<size_t>(J));
    const float* p = &t.positions[c][size_t(f) * J * 3];
    for (int j = 0; j < J; ++j) pose[size_t(j)] = {p[3 * j], p[3 * j + 1], p[3 * j + 2]};
    std::vector<int> parents;
    for (const auto& j : clip.skeleton->joints) parents.push_back(j.parent);
    if (s.roles) {
      int bodyRoot = (*s.roles)[SketchJoint::root];
      if (bodyRoot > 0 && bodyRoot < J) parents[size_t(bodyRoot)] = -1;
    }
    Rgba col = colors[c % 4];
    addSkeleton(scene, pose, parents, {0.86f, 0.82f, 0.74f, 1}, col, 2.6, false);
  }
  // Objects as small markers (a two-point ribbon standing where each object is).
  double upm = 100;
  for (const auto& o : t.result->scene.objects) {
    Vec3 at = o.position * upm;
    addRibbon(scene, {at - Vec3{0, o.size * upm * 0.5, 0}, at + Vec3{0, o.size * upm * 0.5, 0}}, {0.9f, 0.3f, 0.3f, 1},
              3);
  }
  return true;
}

}  // namespace ms::ui
