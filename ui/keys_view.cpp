// The Keys tab's centre panel (a strip of key-pose thumbnails over the key
// view, where the selected key's wrists, ankles and root are dragged) and
// its timeline under the 3D view (play, the frame, a marker per key, dragged
// to move the key in time). Sections: helpers | strip | key view | timeline.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "motion/key_edit.h"
#include "ui/app_state.h"
#include "ui/commands.h"
#include "ui/elide.h"
#include "ui/flow_layout.h"
#include "ui/keys_tab.h"
#include "ui/scene.h"
#include "ui/scene_draw_list.h"

namespace ms::ui {

namespace {
// ---- helpers ---------------------------------------------------------------

const Rgba kBone{0.86f, 0.82f, 0.74f, 1}, kJoint{0.95f, 0.62f, 0.25f, 1};

void fillBackground(ImDrawList* dl, ImVec2 a, ImVec2 b) {
  dl->AddRectFilledMultiColor(a, b, IM_COL32(44, 48, 58, 255), IM_COL32(44, 48, 58, 255), IM_COL32(22, 24, 29, 255),
                              IM_COL32(22, 24, 29, 255));
}

// The joints a drag can move, with their screen places in the key view.
struct Handle {
  int joint = -1;
  ImVec2 at;
  double depth = 0;
};
std::vector<Handle> handles(const KeysTabState& t, const ViewCamera& cam, ImVec2 origin, ImVec2 size) {
  std::vector<Handle> out;
  if (t.selected < 0) return out;
  const std::vector<Vec3>& pose = t.keyPoses[size_t(t.selected)];
  for (int j = 0; j < int(pose.size()); ++j) {
    if (!isDraggableJoint(t.rig ? &*t.rig : nullptr, t.bodyRoot, j)) continue;
    const ProjectedPoint p = cam.project(pose[size_t(j)], size.x, size.y);
    if (p.visible) out.push_back({j, ImVec2(origin.x + float(p.x), origin.y + float(p.y)), p.depth});
  }
  return out;
}

std::string handleName(const KeysTabState& t, int joint) {
  if (t.roles)
    for (int j = 0; j < kSketchJointCount; ++j)
      if ((*t.roles)[SketchJoint(j)] == joint) return sketchJointName(SketchJoint(j));
  return std::to_string(joint);
}

std::string handleDisplayName(const KeysTabState& t, int joint) {
  if (t.roles)
    for (int j = 0; j < kSketchJointCount; ++j)
      if ((*t.roles)[SketchJoint(j)] == joint) return jointDisplayName(SketchJoint(j));
  return std::to_string(joint);
}

// ---- strip ------------------------------------------------------------------

// Every key pose side by side, each in its own small view from the key
// view's angle; a click selects the key.
void drawStrip(AppState& s, KeysTabState& t, float height) {
  const float thumbW = 58, pad = 4;
  ImGui::SetNextWindowContentSize(ImVec2(t.track.keyCount() * (thumbW + pad) + pad, 0));
  ImGui::BeginChild("keystrip", ImVec2(0, height), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 base = ImGui::GetCursorScreenPos();
  const float thumbH = height - ImGui::GetStyle().ScrollbarSize - 4;
  const float labelH = ImGui::GetTextLineHeight();
  for (int k = 0; k < t.track.keyCount(); ++k) {
    const ImVec2 a(base.x + pad + k * (thumbW + pad), base.y + 2), b(a.x + thumbW, a.y + thumbH);
    ImGui::SetCursorScreenPos(a);
    ImGui::PushID(k);
    if (ImGui::InvisibleButton("thumb", ImVec2(thumbW, thumbH))) keysSelect(s, k);
    const bool hovered = ImGui::IsItemHovered();
    ImGui::PopID();
    if (!ImGui::IsRectVisible(a, b)) continue;
    fillBackground(dl, a, b);
    ViewCamera cam = t.camera;
    const Vec3 root = t.keyPoses[size_t(k)][size_t(std::max(t.bodyRoot, 0))];
    cam.target = {root.x, 88, root.z};
    cam.distance = 330;
    cam.orthographic = false;
    dl->PushClipRect(a, b, true);
    Scene scene;
    const bool sel = k == t.selected;
    addSkeleton(scene, t.keyPoses[size_t(k)], t.parents, kBone, sel ? kJoint : Rgba{0.55f, 0.7f, 0.95f, 1}, 3.2, false);
    DrawListSceneRenderer r;
    r.list = dl;
    r.origin = {a.x, a.y};
    r.render(scene, cam, int(thumbW), int(thumbH - labelH));
    char label[16];
    std::snprintf(label, sizeof label, "%d", t.track.frames[size_t(k)]);
    const float lw = ImGui::CalcTextSize(label).x;
    dl->AddText(ImVec2(a.x + (thumbW - lw) * 0.5f, b.y - labelH - 1), IM_COL32(200, 205, 215, 255), label);
    dl->PopClipRect();
    const ImU32 border = sel       ? IM_COL32(242, 158, 64, 255)
                         : hovered ? IM_COL32(140, 160, 200, 255)
                                   : IM_COL32(70, 74, 84, 255);
    dl->AddRect(a, b, border, 3, 0, sel ? 2.5f : 1.0f);
    if (hovered) ImGui::SetTooltip("Key %d of %d, frame %d", k + 1, t.track.keyCount(), t.track.frames[size_t(k)]);
  }
  // Keep the selected key in sight when it changes (keyboard, timeline, undo).
  const float selX = pad + t.selected * (thumbW + pad);
  if (selX < ImGui::GetScrollX() || selX + thumbW > ImGui::GetScrollX() + ImGui::GetWindowWidth())
    if (!ImGui::IsWindowHovered()) ImGui::SetScrollX(std::max(0.0f, selX - ImGui::GetWindowWidth() * 0.5f));
  ImGui::EndChild();
}

// ---- key view -----------------------------------------------------------------

Scene keyViewScene(const KeysTabState& t) {
  Scene scene;
  addGroundGrid(scene, 50, 500, t.camera.target);
  const int K = t.track.keyCount();
  for (int k = 0; k < K; ++k) {
    if (k == t.selected) continue;
    const bool neighbour = std::abs(k - t.selected) == 1;
    if (neighbour && t.showNeighbours) {
      const Rgba c = k < t.selected ? Rgba{0.45f, 0.65f, 1.0f, 0.45f} : Rgba{1.0f, 0.55f, 0.45f, 0.45f};
      addSkeleton(scene, t.keyPoses[size_t(k)], t.parents, c, c, 2.0, false);
    } else if (!t.hideOthers) {
      const Rgba c{0.7f, 0.74f, 0.82f, 0.16f};
      addSkeleton(scene, t.keyPoses[size_t(k)], t.parents, c, c, 1.5, false);
    }
  }
  if (t.selected >= 0) addSkeleton(scene, t.keyPoses[size_t(t.selected)], t.parents, kBone, kJoint, 2.6, false);
  return scene;
}

void keyViewInput(AppState& s, KeysTabState& t, ImVec2 origin, ImVec2 size, const std::vector<Handle>& hs) {
  ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  t.hoverJoint = -1;
  float best = 14;  // pixels: how near the pointer a joint is grabbed
  for (const Handle& h : hs) {
    const float d = std::hypot(io.MousePos.x - h.at.x, io.MousePos.y - h.at.y);
    if (d < best) best = d, t.hoverJoint = h.joint;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && t.hoverJoint >= 0) {
    for (const Handle& h : hs)
      if (h.joint == t.hoverJoint) {
        t.grabDepth = h.depth;
        const Vec3 at = t.camera.unproject(io.MousePos.x - origin.x, io.MousePos.y - origin.y, h.depth, size.x, size.y);
        t.grabOffset = t.keyPoses[size_t(t.selected)][size_t(h.joint)] - at;
      }
    keysBeginDrag(s, t.hoverJoint);
  }
  if (t.dragJoint >= 0) {
    if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
      const Vec3 at =
          t.camera.unproject(io.MousePos.x - origin.x, io.MousePos.y - origin.y, t.grabDepth, size.x, size.y);
      keysDragTo(s, at + t.grabOffset);
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) keysEndDrag(s);
    return;
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0))
    t.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0))
    t.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0))
    t.camera.panBy(io.MouseDelta.x, io.MouseDelta.y, size.y);
  if (hovered && io.MouseWheel != 0) t.camera.zoomBy(io.MouseWheel);
}

// --print-key-view: the draggable joints' window pixels, printed when they change.
void printHandles(KeysTabState& t, const std::vector<Handle>& hs) {
  if (!t.printView || t.dragJoint >= 0) return;
  std::string line = "key view: key " + std::to_string(t.selected + 1) + " frame " +
                     std::to_string(t.track.frames[size_t(t.selected)]);
  for (const Handle& h : hs) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "  %s %d %d", handleName(t, h.joint).c_str(), int(std::lround(h.at.x)),
                  int(std::lround(h.at.y)));
    line += buf;
  }
  if (line == t.printedViewKey) return;
  t.printedViewKey = line;
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}
}  // namespace

void drawKeyView(AppState& s) {
  ImGui::SetCursorPos(ImVec2(10, 8));
  if (!keysOpen(s)) {
    ImGui::PushTextWrapPos(ImGui::GetContentRegionAvail().x - 10);
    ImGui::TextDisabled(
        "Key poses: open a motion in the Keys tab (left). Its key poses show here side by side "
        "and along its path; drag a key's wrists, ankles or hips to edit it.");
    ImGui::PopTextWrapPos();
    return;
  }
  KeysTabState& t = *s.keysTab;
  const std::string title = t.sourceName + (t.edited ? " (edited)" : "");
  const float optionsW = checkboxWidth("Neighbours") + checkboxWidth("Hide others") + 20;
  const float room = ImGui::GetContentRegionAvail().x - optionsW - 10;
  auto measure = [](const std::string& x) { return ImGui::CalcTextSize(x.c_str()).x; };
  if (room > 80) {
    const std::string shown = elideToWidth(title, room, measure);
    ImGui::TextUnformatted(shown.c_str());
    if (shown != title && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", title.c_str());
    ImGui::SameLine(ImGui::GetContentRegionAvail().x + ImGui::GetCursorPosX() - optionsW + 10);
  } else {
    ImGui::SetCursorPosX(10);
  }
  ImGui::Checkbox("Neighbours", &t.showNeighbours);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The keys before (blue) and after (red) the selected one, faint");
  ImGui::SameLine();
  ImGui::Checkbox("Hide others", &t.hideOthers);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Hide the other key poses along the path");
  ImGui::SetCursorPosX(0);
  drawStrip(s, t, 104);

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  if (size.x < 40 || size.y < 40) return;
  ImGui::InvisibleButton(
      "keyview", size,
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle | ImGuiButtonFlags_MouseButtonRight);
  const std::vector<Handle> hs = handles(t, t.camera, origin, size);
  keyViewInput(s, t, origin, size, hs);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  dl->PushClipRect(origin, end, true);
  fillBackground(dl, origin, end);
  DrawListSceneRenderer r;
  r.list = dl;
  r.origin = {origin.x, origin.y};
  r.render(keyViewScene(t), t.camera, int(size.x), int(size.y));
  for (const Handle& h : handles(t, t.camera, origin, size)) {  // after the drag's rebuild: where they are now
    const bool hot = h.joint == t.hoverJoint || h.joint == t.dragJoint;
    dl->AddCircle(h.at, hot ? 10.0f : 7.0f, hot ? IM_COL32(255, 230, 120, 255) : IM_COL32(120, 220, 160, 230), 20,
                  hot ? 2.5f : 1.5f);
  }
  char label[160];
  std::snprintf(label, sizeof label, "Key %d of %d, frame %d", t.selected + 1, t.track.keyCount(),
                t.track.frames[size_t(t.selected)]);
  dl->AddText(ImVec2(origin.x + 10, origin.y + 8), IM_COL32(230, 232, 240, 240), label);
  const char* hint = t.dragJoint >= 0 ? "release to drop the joint"
                                      : "drag a ringed joint: edit the key   drag elsewhere: orbit   wheel: zoom";
  if (ImGui::CalcTextSize(hint).x > size.x - 20) hint = t.dragJoint >= 0 ? "release to drop" : "drag a ring: edit key";
  dl->AddText(ImVec2(origin.x + 10, end.y - 22), IM_COL32(150, 155, 170, 220), hint);
  dl->PopClipRect();
  if (t.hoverJoint >= 0 && t.dragJoint < 0 && ImGui::IsItemHovered())
    ImGui::SetTooltip("Drag the %s", handleDisplayName(t, t.hoverJoint).c_str());
  printHandles(t, handles(t, t.camera, origin, size));
}

// ---- timeline ---------------------------------------------------------------------

void drawKeysTimeline(AppState& s) {
  KeysTabState& t = *s.keysTab;
  if (ImGui::Button(t.playing ? "Pause" : "Play", ImVec2(60, 0))) keysTogglePlay(s);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &t.loop);
  ImGui::SameLine();
  char counter[96];
  std::snprintf(counter, sizeof counter, "frame %d / %d   %d keys", t.frame, t.motion.frameCount - 1,
                t.track.keyCount());
  const std::string shown = elideToWidth(counter, ImGui::GetContentRegionAvail().x,
                                         [](const std::string& x) { return ImGui::CalcTextSize(x.c_str()).x; });
  ImGui::TextUnformatted(shown.c_str());

  // The bar: frames left to right, a diamond per key, the play head.
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = std::clamp(ImGui::GetContentRegionAvail().y, 12.0f, 22.0f);
  if (w < 20) return;
  ImGui::InvisibleButton("keybar", ImVec2(w, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const int N = std::max(1, t.motion.frameCount - 1);
  auto xOf = [&](int f) { return a.x + 7 + (w - 14) * float(f) / float(N); };
  auto frameOf = [&](float x) { return std::clamp(int(std::lround((x - a.x - 7) / (w - 14) * N)), 0, N); };
  const float mid = a.y + h * 0.5f;
  dl->AddRectFilled(ImVec2(a.x, a.y + 3), ImVec2(a.x + w, a.y + h - 3), IM_COL32(34, 37, 45, 255), 3);
  ImGuiIO& io = ImGui::GetIO();
  int hot = -1;
  for (int k = 0; k < t.track.keyCount(); ++k)
    if (std::abs(io.MousePos.x - xOf(t.track.frames[size_t(k)])) < 5 && std::abs(io.MousePos.y - mid) < h * 0.5f)
      hot = k;
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    if (hot >= 0) {
      keysSelect(s, hot);
      t.timelineDragKey = hot, t.moveRecorded = false;
    } else {
      keysSetFrame(s, frameOf(io.MousePos.x));
      t.playing = false;
    }
  }
  if (ImGui::IsItemActive() && t.timelineDragKey < 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0))
    keysSetFrame(s, frameOf(io.MousePos.x));
  if (t.timelineDragKey >= 0) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      const int f = frameOf(io.MousePos.x);
      if (f != t.track.frames[size_t(t.selected)]) keysMoveKey(s, f);
    } else {
      if (t.moveRecorded) postMessage(s, Message::info, "Keys: " + t.status);
      t.timelineDragKey = -1;
    }
  }
  for (int k = 0; k < t.track.keyCount(); ++k) {
    const float x = xOf(t.track.frames[size_t(k)]);
    const float r = k == t.selected ? 6.0f : 4.5f;
    const ImU32 c = k == t.selected ? IM_COL32(242, 158, 64, 255)
                    : k == hot      ? IM_COL32(200, 215, 240, 255)
                                    : IM_COL32(140, 165, 215, 255);
    dl->AddQuadFilled(ImVec2(x, mid - r), ImVec2(x + r, mid), ImVec2(x, mid + r), ImVec2(x - r, mid), c);
  }
  for (int f : t.seams) {  // a sequence's seams (where each cross-fade begins), over the diamonds
    const float x = xOf(f);
    dl->AddRectFilled(ImVec2(x - 1.5f, a.y), ImVec2(x + 1.5f, a.y + h), IM_COL32(235, 70, 70, 255));
  }
  const float px = xOf(t.frame);
  dl->AddLine(ImVec2(px, a.y), ImVec2(px, a.y + h), IM_COL32(255, 255, 255, 220), 2);
  if (ImGui::IsItemHovered() && hot >= 0)
    ImGui::SetTooltip("Key %d, frame %d: click to select, drag to move it in time", hot + 1,
                      t.track.frames[size_t(hot)]);
}

}  // namespace ms::ui
