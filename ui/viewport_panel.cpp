// The 3D viewport (orbit with left drag, pan with middle drag, zoom with the
// wheel) with its toolbar, and the timeline under it.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "ui/commands.h"
#include "ui/elide.h"
#include "ui/flow_layout.h"
#include "ui/glove_tab.h"
#include "ui/image_export.h"
#include "ui/keys_tab.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"
#include "ui/script_tab.h"
#include "ui/scene_draw_list.h"
#include "ui/scene_raster.h"

namespace ms::ui {

bool exportViewportExr(AppState& s, const std::string& path, int width, int height) {
  RasterSceneRenderer r;
  r.render(buildViewportScene(s, true), s.camera, width, height);
  if (auto err = writeExr(path, r.image)) {
    postMessage(s, Message::error, "EXR export failed: " + err->str());
    return false;
  }
  s.lastExport = path;
  postMessage(s, Message::info, "Exported the 3D view to " + path + " (RGBA, Z, jointId)");
  return true;
}

void drawViewport(AppState& s) {
  // Toolbar: the camera buttons, the exports, the clip, the display options.
  if (ImGui::Button("Front"))
    s.camera.fixedRotation.reset(), s.camera.orthographic = false, s.camera.yawDegrees = 0, s.camera.pitchDegrees = 5;
  flow(buttonWidth("Side"));
  if (ImGui::Button("Side"))
    s.camera.fixedRotation.reset(), s.camera.orthographic = false, s.camera.yawDegrees = 90, s.camera.pitchDegrees = 5;
  flow(buttonWidth("Sketch camera"));
  ImGui::BeginDisabled(!s.sketchCamera);
  if (ImGui::Button("Sketch camera")) viewFromSketchCamera(s);
  ImGui::EndDisabled();
  if (!s.sketchCamera && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Available once a retrieval result gives the sketch's recovered camera");
  flow(buttonWidth("EXR..."));
  if (ImGui::Button("EXR...")) openExportBrowser(s, exportName(s, "view", ".exr"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Export the 3D view as OpenEXR (RGBA, Z, joint ids)");
  if (motionApplied(s)) {
    flow(buttonWidth("BVH..."));
    if (ImGui::Button("BVH...")) openExportBrowser(s, motionExportName(s));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Export the refined motion as BVH");
  }
  // The clip, then the display options, wrapping when the panel is narrow.
  if (!s.clips.empty() && !(s.tab == SideTab::keys && keysOpen(s))) {  // (the Keys tab shows its own motion)
    const float options = checkboxWidth("Onion") + checkboxWidth("Ribbons") + checkboxWidth("Follow") +
                          3 * ImGui::GetStyle().ItemSpacing.x;
    const float avail = ImGui::GetContentRegionAvail().x;
    const bool oneLine = avail - options >= 140;
    ImGui::SetNextItemWidth(oneLine ? avail - options : avail);
    const char* cur = s.previewClip >= 0 ? s.clips[s.previewClip].name.c_str() : "(none)";
    if (ImGui::BeginCombo("##clip", cur)) {
      for (int i = 0; i < int(s.clips.size()); ++i)
        if (ImGui::Selectable(s.clips[i].name.c_str(), i == s.previewClip)) showClip(s, i);
      ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered() && s.previewClip >= 0) ImGui::SetTooltip("%s", cur);
    if (oneLine) ImGui::SameLine();
  }
  ImGui::Checkbox("Onion", &s.onionSkin);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Faint poses at the start, thirds and end of the shown range");
  flow(checkboxWidth("Ribbons"));
  ImGui::Checkbox("Ribbons", &s.showRibbons);
  flow(checkboxWidth("Follow"));
  ImGui::Checkbox("Follow", &s.followRoot);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Keep the body centred: the orbit follows its root");

  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  if (size.x < 20 || size.y < 20) return;
  ImGui::InvisibleButton("viewport", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle);
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x - origin.x, my = io.MousePos.y - origin.y;  // the Glove tab's tracker drag:
  if (s.tab == SideTab::glove && ImGui::IsItemActivated() && ImGui::IsMouseDown(ImGuiMouseButton_Left))
    gloveBeginTrackerDrag(s, mx, my, size.x, size.y);
  if (s.glove.dragging && !ImGui::IsItemActive()) gloveEndTrackerDrag(s);
  if (s.glove.dragging)
    gloveDragTracker(s, mx, my, size.x, size.y);
  else if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0))
    s.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0))
    s.camera.panBy(io.MouseDelta.x, io.MouseDelta.y, size.y);
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) s.camera.zoomBy(io.MouseWheel);
  followRoot(s);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  dl->AddRectFilledMultiColor(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(44, 48, 58, 255),
                              IM_COL32(44, 48, 58, 255), IM_COL32(22, 24, 29, 255), IM_COL32(22, 24, 29, 255));
  DrawListSceneRenderer r;
  r.list = dl;
  r.origin = {origin.x, origin.y};
  r.render(buildViewportScene(s, false), s.camera, int(size.x), int(size.y));
  if (s.libraryMessage) {
    ImVec2 p(origin.x + 14, origin.y + 14);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), p, IM_COL32(255, 210, 120, 255), s.libraryMessage->c_str(),
                nullptr, size.x - 28);
  } else if (s.tab == SideTab::glove && !s.glove.livePositions.empty()) {
    // (Wrapped: an instruction, in a narrow view at 1024 px.)
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(origin.x + 10, origin.y + 8),
                IM_COL32(220, 225, 235, 230),
                s.glove.targetPositions.empty() ? "Glove puppet (live): drag it to move the tracker"
                                                : "Glove puppet (live), target pose in blue",
                nullptr, size.x - 20);
  } else if (s.tab == SideTab::script && s.scriptTab && !s.scriptTab->animation.empty()) {
    std::string label = "Script:";
    for (size_t c = 0; c < s.scriptTab->animation.size(); ++c)
      label += (c ? ", " : " ") + s.scriptTab->animation[c].character;
    const std::string shown =
        elideToWidth(label, size.x - 20, [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; });
    dl->AddText(ImVec2(origin.x + 10, origin.y + 8), IM_COL32(220, 225, 235, 230), shown.c_str());
  } else if (s.tab == SideTab::keys && keysOpen(s)) {
    const std::string label = "Through the keys: " + s.keysTab->sourceName + (s.keysTab->edited ? " (edited)" : "");
    const std::string shown =
        elideToWidth(label, size.x - 20, [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; });
    dl->AddText(ImVec2(origin.x + 10, origin.y + 8), IM_COL32(220, 225, 235, 230), shown.c_str());
  } else if (s.previewClip >= 0) {
    const char* what = motionApplied(s)      ? "Refined motion"
                       : s.chosenResult >= 0 ? "Retrieved motion"
                                             : "Library preview";
    char label[256];
    std::snprintf(label, sizeof label, "%s: %s%s", what, s.clips[s.previewClip].name.c_str(),
                  s.previewMirrored ? " (mirrored)" : "");
    const float room = size.x - 20 - (motionRefining(s) ? ImGui::CalcTextSize("refining...").x + 30 : 0);
    const std::string shown =
        elideToWidth(label, room, [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; });
    dl->AddText(ImVec2(origin.x + 10, origin.y + 8), IM_COL32(220, 225, 235, 230), shown.c_str());
    if (shown != label && ImGui::IsMouseHoveringRect(origin, ImVec2(origin.x + size.x, origin.y + 30)))
      ImGui::SetTooltip("%s", label);
  }
  if (motionRefining(s)) {
    const char* t = "refining...";
    ImVec2 ts = ImGui::CalcTextSize(t);
    ImVec2 p(origin.x + size.x - ts.x - 18, origin.y + 8);
    dl->AddRectFilled(ImVec2(p.x - 6, p.y - 3), ImVec2(p.x + ts.x + 6, p.y + ts.y + 3), IM_COL32(200, 140, 40, 230), 4);
    dl->AddText(p, IM_COL32(255, 255, 255, 255), t);
  }
  const char* hint = "drag: orbit   middle drag: pan   wheel: zoom";
  if (ImGui::CalcTextSize(hint).x > size.x - 20) hint = "drag: orbit  middle: pan  wheel: zoom";
  if (ImGui::CalcTextSize(hint).x <= size.x - 20)
    dl->AddText(ImVec2(origin.x + 10, origin.y + size.y - 22), IM_COL32(150, 155, 170, 200), hint);
  dl->PopClipRect();
}

void drawTimeline(AppState& s) {
  if (s.tab == SideTab::script && s.scriptTab && !s.scriptTab->animation.empty()) {
    // The script's animation plays here, not the Sketch tab's motion.
    ScriptTabState& t = *s.scriptTab;
    if (ImGui::Button(t.playing ? "Pause" : "Play", ImVec2(60, 0))) t.playing = !t.playing;
    ImGui::SameLine();
    const float end = float(t.animation.front().clip.duration());
    float now = float(t.time);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderFloat("##scripttime", &now, 0.0f, end, "%.2f s")) t.time = now;
    ImGui::TextDisabled("script: %.2f s of %.2f s", t.time, double(end));
    return;
  }
  if (s.previewClip < 0) {
    ImGui::TextDisabled("Timeline: no motion loaded");
    return;
  }
  if (ImGui::Button(s.playing ? "Pause" : "Play", ImVec2(60, 0))) s.playing = !s.playing;
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &s.loop);
  ImGui::SameLine();
  int f = s.frame;
  char counter[64];
  std::snprintf(counter, sizeof counter, "frame %d / %d", s.frame, s.rangeEnd);
  // The slider leaves room for the counter at its widest (the last frame's number).
  char widest[64];
  std::snprintf(widest, sizeof widest, "frame %d / %d", s.rangeEnd, s.rangeEnd);
  const float counterW = ImGui::CalcTextSize(widest).x + ImGui::GetStyle().ItemSpacing.x + 4;
  // Narrow: the counter goes to the next line with the times, the slider takes the row.
  const bool counterBeside = ImGui::GetContentRegionAvail().x - counterW >= 120;
  ImGui::SetNextItemWidth(counterBeside ? ImGui::GetContentRegionAvail().x - counterW : -1);
  if (ImGui::SliderInt("##frame", &f, s.rangeStart, s.rangeEnd)) setFrame(s, f);
  // The frames the last edit changed: a band along the slider's foot (the
  // rest of the motion is the one shown before the edit).
  const MotionEditInfo edit = motionEditInfo(s);
  if (!edit.editedFrames.empty() && s.rangeEnd > s.rangeStart) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const bool hovered = ImGui::IsItemHovered();
    auto x = [&](double frame) {
      return a.x + float((frame - s.rangeStart) / double(s.rangeEnd - s.rangeStart)) * (b.x - a.x);
    };
    std::string ranges;
    for (auto [first, last] : edit.editedFrames) {
      const int f0 = edit.startFrame + first, f1 = edit.startFrame + last;
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(x(f0 - 0.5), b.y - 4), ImVec2(x(f1 + 0.5), b.y),
                                                IM_COL32(60, 200, 120, 230), 1.0f);
      ranges += (ranges.empty() ? "" : ", ") + std::to_string(f0) + "-" + std::to_string(f1);
    }
    if (hovered) ImGui::SetTooltip("The last edit changed frames %s; the rest is the motion shown before it",
                                   ranges.c_str());
  }
  if (counterBeside) ImGui::SameLine();
  const Clip& c = s.clips[s.previewClip];
  auto measure = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  auto elidedText = [&](const std::string& full, bool disabled) {  // cut to the room left, whole on hover
    const std::string shown = elideToWidth(full, ImGui::GetContentRegionAvail().x, measure);
    disabled ? ImGui::TextDisabled("%s", shown.c_str()) : ImGui::TextUnformatted(shown.c_str());
    if (shown != full && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", full.c_str());
  };
  if (!counterBeside) {  // counter and times on one line
    std::snprintf(counter + std::strlen(counter), sizeof counter - std::strlen(counter), "   ");
  }
  if (counterBeside) elidedText(counter, false);
  char times[128];
  std::snprintf(times, sizeof times, "%.2f s of %.2f s at %.0f fps", (s.frame - s.rangeStart) * c.frameTime,
                (s.rangeEnd - s.rangeStart + 1) * c.frameTime, c.fps());
  elidedText(counterBeside ? std::string(times) : std::string(counter) + times, !counterBeside ? false : true);
}

}  // namespace ms::ui
