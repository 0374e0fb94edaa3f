// The pen canvas: paper, layers (active one in full colour, the others
// faint), joints, trajectories with arrowheads, the live stroke, and the
// input that turns pen samples into commands.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "motion/hash.h"
#include "sketch/ink.h"
#include "ui/commands.h"
#include "ui/elide.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"

namespace ms::ui {

LayerColor layerColor(Layer l) {
  switch (l) {
    case Layer::tpose: return {110, 120, 140};
    case Layer::initial: return {36, 104, 214};
    case Layer::closing: return {214, 84, 36};
    case Layer::trajectories: return {24, 150, 84};
  }
  return {0, 0, 0};
}

namespace {
ImU32 rgba(LayerColor c, float a) { return IM_COL32(c.r, c.g, c.b, int(255 * a)); }
ImVec2 iv(Vec2 v) { return ImVec2(float(v.x), float(v.y)); }

void drawInk(ImDrawList* dl, const CanvasView& v, const std::vector<InkPoint>& pts, ImU32 col, double baseWidth) {
  if (pts.empty()) return;
  double scale = v.scale();
  if (pts.size() == 1) {
    dl->AddCircleFilled(iv(v.toScreen({pts[0].x, pts[0].y})), float(0.5 * inkWidth(pts[0].pressure, baseWidth) * scale),
                        col);
    return;
  }
  Vec2 prev = v.toScreen({pts[0].x, pts[0].y});
  for (size_t i = 1; i < pts.size(); ++i) {
    Vec2 cur = v.toScreen({pts[i].x, pts[i].y});
    float w = float(std::max(1.0, inkWidth(0.5 * (pts[i].pressure + pts[i - 1].pressure), baseWidth) * scale));
    dl->AddLine(iv(prev), iv(cur), col, w);
    prev = cur;
  }
}

void drawArrowhead(ImDrawList* dl, const CanvasView& v, const std::vector<InkPoint>& pts, ImU32 col) {
  if (pts.size() < 2) return;
  Vec2 tip = v.toScreen({pts.back().x, pts.back().y});
  // Direction over the last ~12 screen pixels of the stroke.
  Vec2 from = tip;
  for (int i = int(pts.size()) - 2; i >= 0; --i) {
    from = v.toScreen({pts[i].x, pts[i].y});
    if (length(tip - from) > 12) break;
  }
  Vec2 d = tip - from;
  double l = length(d);
  if (l < 1e-6) return;
  d = d * (1.0 / l);
  Vec2 n{-d.y, d.x};
  double s = 12;
  dl->AddTriangleFilled(iv(tip + d * 3), iv(tip - d * s + n * (s * 0.55)), iv(tip - d * s - n * (s * 0.55)), col);
}

void drawFigure(ImDrawList* dl, const AppState& s, Layer layer, float alpha) {
  const Figure& f = layerFigure(s.doc, layer);
  LayerColor c = layerColor(layer);
  for (const auto& st : f.strokes) drawInk(dl, s.canvas, st.points, rgba(c, alpha), s.inkWidth);
  // Joints: a ring per labelled joint; names only on the active layer, each
  // put where it overlaps the names placed before it and the joint rings least.
  bool active = layer == s.layer;
  std::vector<ImVec4> taken;  // x0, y0, x1, y1 of names and rings
  for (int j = 0; j < kSketchJointCount; ++j)
    if (f.joints[j]) {
      ImVec2 q = iv(s.canvas.toScreen(*f.joints[j]));
      taken.push_back(ImVec4(q.x - 5, q.y - 5, q.x + 5, q.y + 5));
    }
  if (active && s.step == WorkflowStep::labels) {
    // The sides as read: the character's left limbs blue, its right orange (the step's small figure's colours).
    for (auto [a, b] : sketchBones()) {
      const char side = sketchJointName(int(b))[0];
      if (!f.has(a) || !f.has(b) || sketchJointName(int(b))[1] != '_') continue;
      const ImU32 col = side == 'l' ? IM_COL32(90, 200, 255, 200) : IM_COL32(255, 160, 90, 200);
      dl->AddLine(iv(s.canvas.toScreen(f.at(a))), iv(s.canvas.toScreen(f.at(b))), col, 4.0f);
    }
  }
  for (int j = 0; j < kSketchJointCount; ++j) {
    if (!f.joints[j]) continue;
    Vec2 p = *f.joints[j];
    if (active && s.draggingJoint && int(*s.draggingJoint) == j) continue;
    ImVec2 q = iv(s.canvas.toScreen(p));
    float r = active ? 5.5f : 3.5f;
    dl->AddCircleFilled(q, r, IM_COL32(255, 255, 255, int(230 * alpha)));
    dl->AddCircle(q, r, rgba(c, alpha), 16, 2.0f);
    if (active && s.step == WorkflowStep::labels) {
      // Name on the side away from the body's centre line first, so left and right names do not collide.
      const char* name = sketchJointName(j);
      float fs = ImGui::GetFontSize() * 0.8f;
      float w = ImGui::GetFont()->CalcTextSizeA(fs, 1e9f, 0, name).x;
      bool right = !f.has(SketchJoint::root) || p.x >= f.at(SketchJoint::root).x;
      if (j <= int(SketchJoint::head)) right = true;
      const float out = right ? 1.f : -1.f, side = right ? q.x + 8 : q.x - 8 - w, cx = q.x - w * 0.5f;
      // Beside the ring, then above and below it in rows (joints along one arm line are closer than a
      // name is long), then further out to the side.
      const ImVec2 tries[] = {{side, q.y - fs * 0.5f}, {side, q.y - fs * 1.4f}, {side, q.y + fs * 0.4f},
                              {cx, q.y - 7 - fs},      {cx, q.y + 7},           {cx, q.y - 8 - 2 * fs},
                              {cx, q.y + 8 + fs},      {q.x + out * 22 + (right ? 0 : -w), q.y - fs * 0.5f},
                              {right ? q.x - 8 - w : q.x + 8, q.y - fs * 0.5f}};
      // Inside the canvas's window (a name is not cut at its edge), overlapping as little as it can.
      const ImVec2 lo = dl->GetClipRectMin(), hi = dl->GetClipRectMax();
      auto cost = [&](ImVec2 t) {
        const ImVec4 r(t.x, t.y, t.x + w, t.y + fs);
        float c = (r.x < lo.x || r.z > hi.x || r.y < lo.y || r.w > hi.y) ? 1e6f : 0.0f;
        for (const ImVec4& o : taken)
          c += std::max(0.0f, std::min(r.z, o.z) - std::max(r.x, o.x)) *
               std::max(0.0f, std::min(r.w, o.w) - std::max(r.y, o.y));
        return c;
      };
      ImVec2 at = tries[0];
      float best = cost(at);
      for (const ImVec2& t : tries)
        if (const float c = cost(t); c < best) best = c, at = t;
      taken.push_back(ImVec4(at.x, at.y, at.x + w, at.y + fs));
      // A name pushed away from its ring by crowded neighbours is joined to it by a thin line, so it does not read
      // as the name of the ring it landed beside.
      const ImVec2 near(std::clamp(q.x, at.x - 1, at.x + w + 1), std::clamp(q.y, at.y, at.y + fs));
      if (const float gap = std::hypot(near.x - q.x, near.y - q.y); gap > r + 5) {
        const ImVec2 edge(q.x + (near.x - q.x) * (r + 1.5f) / gap, q.y + (near.y - q.y) * (r + 1.5f) / gap);
        dl->AddLine(edge, near, IM_COL32(110, 116, 135, 210), 1.3f);
      }
      dl->AddRectFilled(ImVec2(at.x - 1, at.y), ImVec2(at.x + w + 1, at.y + fs), IM_COL32(250, 248, 242, 170), 2);
      dl->AddText(ImGui::GetFont(), fs, at, IM_COL32(60, 64, 80, 230), name);
    }
  }
}

void drawPaper(ImDrawList* dl, const CanvasView& v) {
  Vec2 w = v.canvasSize;
  ImVec2 c[4] = {iv(v.toScreen({0, 0})), iv(v.toScreen({w.x, 0})), iv(v.toScreen({w.x, w.y})),
                 iv(v.toScreen({0, w.y}))};
  ImVec2 sh(4, 5);
  dl->AddQuadFilled(ImVec2(c[0].x + sh.x, c[0].y + sh.y), ImVec2(c[1].x + sh.x, c[1].y + sh.y),
                    ImVec2(c[2].x + sh.x, c[2].y + sh.y), ImVec2(c[3].x + sh.x, c[3].y + sh.y), IM_COL32(0, 0, 0, 70));
  dl->AddQuadFilled(c[0], c[1], c[2], c[3], IM_COL32(250, 248, 242, 255));
  // Light 100 px grid helps keep proportions.
  for (double x = 100; x < w.x; x += 100)
    dl->AddLine(iv(v.toScreen({x, 0})), iv(v.toScreen({x, w.y})), IM_COL32(200, 205, 215, 90));
  for (double y = 100; y < w.y; y += 100)
    dl->AddLine(iv(v.toScreen({0, y})), iv(v.toScreen({w.x, y})), IM_COL32(200, 205, 215, 90));
}

// Everything on the canvas that changes only with the document or the view:
// drawn every frame, or once into s.inkCache until its key changes.
void drawCommittedInk(ImDrawList* dl, const AppState& s, ImVec2 origin, ImVec2 size) {
  dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(58, 61, 68, 255));
  drawPaper(dl, s.canvas);
  // Faint references first, active layer last and in full colour.
  for (Layer l : {Layer::tpose, Layer::initial, Layer::closing})
    if (l != s.layer) drawFigure(dl, s, l, s.layer == Layer::trajectories && l == Layer::initial ? 0.55f : 0.22f);
  if (s.layer != Layer::trajectories) drawFigure(dl, s, s.layer, 1.0f);
  float trajAlpha = s.layer == Layer::trajectories ? 1.0f : 0.45f;
  LayerColor tc = layerColor(Layer::trajectories);
  for (const auto& t : s.doc.trajectories) {
    drawInk(dl, s.canvas, t.points, rgba(tc, trajAlpha), s.inkWidth);
    drawArrowhead(dl, s.canvas, t.points, rgba(tc, trajAlpha));
    if (!t.points.empty()) {
      ImVec2 q = iv(s.canvas.toScreen({t.points[0].x, t.points[0].y}));
      dl->AddCircle(q, 6, rgba(tc, trajAlpha), 16, 2);
      if (s.layer == Layer::trajectories) dl->AddText(ImVec2(q.x + 8, q.y + 2), rgba(tc, 1), sketchJointName(t.joint));
    }
  }
}

std::uint64_t inkCacheKey(const AppState& s) {
  Fnv1aWords h;
  for (double v :
       {double(s.docRevision), double(s.layer), double(s.step), double(s.tool), s.canvas.pan.x, s.canvas.pan.y,
        s.canvas.zoom, s.canvas.rotationDegrees, s.canvas.panelOrigin.x, s.canvas.panelOrigin.y, s.canvas.panelSize.x,
        s.canvas.panelSize.y, s.inkWidth, s.draggingJoint ? double(*s.draggingJoint) : -1.0})
    h.add(v);
  return h.value();
}

void handleInput(AppState& s, bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  CanvasView& v = s.canvas;
  Vec2 mouse{io.MousePos.x, io.MousePos.y};
  // View: wheel zooms about the cursor, middle drag pans, right drag rotates.
  if (hovered && io.MouseWheel != 0) v.zoomAbout(mouse, std::pow(1.15, io.MouseWheel));
  if (hovered && ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0))
    v.pan = v.pan + Vec2{io.MouseDelta.x, io.MouseDelta.y};
  if (hovered && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0)) v.rotationDegrees += io.MouseDelta.x * 0.3;

  double pickRadius = 10.0 / v.scale();  // 10 screen pixels, in canvas pixels
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !s.penDown) {
    Vec2 c = v.toCanvas(mouse);
    bool eraser = s.tool == Tool::eraser || (!s.penQueue.empty() && s.penQueue.back().eraser);
    s.penDown = true;
    beginErase(s);
    // Rebinding by dragging a line's start; while a motion is applied the pen
    // draws there instead (a stroke from a line's start redraws the line).
    if (s.layer == Layer::trajectories && !eraser && !motionApplied(s))
      s.draggingTrajectory = lineStartUnderPress(s.doc, c, pickRadius);
    if (s.tool == Tool::label && s.layer != Layer::trajectories) {
      const auto picked = s.labelJointPicked ? std::optional(s.labelJoint) : std::nullopt;
      s.labelJointPicked = false;
      s.draggingJoint = jointUnderPress(layerFigure(s.doc, s.layer), c, pickRadius, picked);
      if (!s.draggingJoint) {
        setJoint(s, s.layer, s.labelJoint, c);
        nextLabelJoint(s);
      }
    } else if (!s.draggingTrajectory && !eraser) {
      double pressure = s.penQueue.empty() ? 1.0 : s.penQueue.back().pressure;
      beginStroke(s, c, io.MouseClickedTime[0] > 0 ? s.now : s.now, pressure, 0, 0);
    }
    s.penQueue.clear();
  }
  if (s.penDown) {
    bool eraser = s.tool == Tool::eraser;
    for (const PenSample& p : s.penQueue) {
      Vec2 c = v.toCanvas({p.screenX, p.screenY});
      if (eraser || p.eraser) eraseAt(s, c, 8.0 / v.scale());
      else if (s.liveStroke) extendStroke(s, c, p.time, p.pressure, p.tiltX, p.tiltY);
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      Vec2 c = v.toCanvas(mouse);
      if (s.draggingJoint) setJoint(s, s.layer, *s.draggingJoint, c, "Move joint");
      if (s.draggingTrajectory) {
        double bestD = 1e300;
        const SketchJoint best = lineJointAt(s.doc.initial, c, 6.0 / v.scale(), &bestD);
        if (bestD < 1e300) rebindTrajectory(s, *s.draggingTrajectory, best);
      }
      s.draggingJoint.reset();
      s.draggingTrajectory.reset();
      endStroke(s);
      s.penDown = false;
    }
  }
  s.penQueue.clear();
}
}  // namespace

namespace {
// Where an empty layer's hint goes (its top-left, screen pixels): the paper's
// centre, unless ink of the other layers lies there; then below the ink,
// above it, or at the panel's foot, so the hint never covers a stroke.
ImVec2 hintPlace(const AppState& s, Vec2 textSize, ImVec2 origin, ImVec2 size) {
  const Vec2 centre = s.canvas.toScreen(s.canvas.canvasSize * 0.5);
  Vec2 lo{1e30, 1e30}, hi{-1e30, -1e30};
  auto take = [&](const std::vector<InkPoint>& pts) {
    for (const InkPoint& p : pts) {
      const Vec2 q = s.canvas.toScreen({p.x, p.y});
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    }
  };
  for (Layer l : {Layer::tpose, Layer::initial, Layer::closing})
    for (const Stroke& st : layerFigure(s.doc, l).strokes) take(st.points);
  for (const Trajectory& t : s.doc.trajectories) take(t.points);
  const double pad = 12, x = centre.x - textSize.x * 0.5;
  auto clear = [&](double y) { return y + textSize.y + pad < lo.y || y - pad > hi.y || lo.x > hi.x; };
  const double panelTop = origin.y + 40, panelFoot = origin.y + size.y - textSize.y - 10;  // (below the badge)
  // On the page where it is in view, else beside it, never across its edge.
  const double pageTop = s.canvas.toScreen({0, 0}).y, pageBottom = s.canvas.toScreen(s.canvas.canvasSize).y;
  for (double y : {centre.y - textSize.y * 0.5, hi.y + pad + 1, lo.y - pad - textSize.y - 1})
    if (clear(y) && y >= std::max(panelTop, pageTop + 6) && y <= std::min(panelFoot, pageBottom - textSize.y - 6))
      return ImVec2(float(x), float(y));
  for (double y : {pageBottom + 6, pageTop - textSize.y - 6})
    if (y >= panelTop && y <= panelFoot) return ImVec2(float(x), float(y));
  for (double y : {centre.y - textSize.y * 0.5, hi.y + pad + 1, lo.y - pad - textSize.y - 1})
    if (clear(y) && y >= panelTop && y <= panelFoot) return ImVec2(float(x), float(y));
  return ImVec2(float(x), float(panelFoot));
}
}  // namespace

void drawCanvas(AppState& s) {
  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  if (size.x < 50 || size.y < 50) return;
  s.canvas.panelOrigin = {origin.x, origin.y};
  s.canvas.panelSize = {size.x, size.y};
  s.canvas.canvasSize = {s.doc.canvasWidth, s.doc.canvasHeight};
  if (s.fitDrawingPending) fitDrawing(s);
  ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
                                             ImGuiButtonFlags_MouseButtonRight);
  bool hovered = ImGui::IsItemHovered() || s.penDown;
  s.canvasHovered = hovered;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  if (s.inkCache) {
    void* tex = s.inkCache->get(inkCacheKey(s), s.canvas.panelOrigin, s.canvas.panelSize,
                                [&](void* list) { drawCommittedInk(static_cast<ImDrawList*>(list), s, origin, size); });
    dl->AddImage(tex, origin, ImVec2(origin.x + size.x, origin.y + size.y), ImVec2(0, 1), ImVec2(1, 0));
  } else {
    drawCommittedInk(dl, s, origin, size);
  }
  bool layerEmpty = s.layer == Layer::trajectories ? s.doc.trajectories.empty()
                                                   : layerFigure(s.doc, s.layer).strokes.empty() &&
                                                         !layerFigure(s.doc, s.layer).has(SketchJoint::root);
  if (layerEmpty && !s.liveStroke && !s.documentError) {
    const char* hint = s.layer == Layer::tpose
                           ? "Draw the T-pose here with the pen, or generate it from the library (left panel)"
                       : s.layer == Layer::trajectories ? "Draw a line starting at a joint of the initial posture"
                       : s.layer == Layer::closing
                           ? "Draw the last posture where the character ends up: over the first for a motion in "
                             "place (a wave, a bow), further along for a walk"
                           : "Draw the posture here with the pen";
    const float wrap = std::min(ImGui::CalcTextSize(hint).x, size.x - 40);  // wrapped in a narrow panel
    const ImVec2 ts = ImGui::CalcTextSize(hint, nullptr, false, wrap);
    const ImVec2 at = hintPlace(s, Vec2{ts.x, ts.y}, origin, size);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), at, IM_COL32(150, 150, 160, 255), hint, nullptr, wrap);
  }
  if (s.liveStroke) {
    LayerColor lc = layerColor(s.layer);
    drawInk(dl, s.canvas, s.liveStroke->points, rgba(lc, 1), s.inkWidth);
  }
  handleInput(s, hovered);
  ImGuiIO& io = ImGui::GetIO();
  if (s.draggingJoint) dl->AddCircleFilled(io.MousePos, 6, rgba(layerColor(s.layer), 1));
  if (!s.penQueue.empty()) s.pointerSeen = true;
  hovered = hovered && s.pointerSeen;
  if (hovered && s.tool == Tool::label && s.layer != Layer::trajectories && !s.draggingJoint)
    dl->AddText(ImVec2(io.MousePos.x + 12, io.MousePos.y + 10), IM_COL32(20, 20, 30, 255),
                sketchJointName(s.labelJoint));
  if (hovered && s.tool == Tool::eraser) dl->AddCircle(io.MousePos, 8, IM_COL32(200, 40, 40, 220), 20, 1.5f);
  // Layer badge, top-left of the canvas area.
  LayerColor lc = layerColor(s.layer);
  char badge[160];
  std::snprintf(badge, sizeof badge, "%s  -  %s", layerName(s.layer),
                s.tool == Tool::pen ? "Pen" : s.tool == Tool::eraser ? "Eraser" : "Label joints");
  ImVec2 bp(origin.x + 10, origin.y + 10), ts = ImGui::CalcTextSize(badge);
  dl->AddRectFilled(bp, ImVec2(bp.x + ts.x + 20, bp.y + ts.y + 10), IM_COL32(lc.r, lc.g, lc.b, 235), 5);
  dl->AddText(ImVec2(bp.x + 10, bp.y + 5), IM_COL32(255, 255, 255, 255), badge);
  if (s.documentError) {  // one line right of the badge; the whole error and its Dismiss are in the left panel
    const std::string line = s.documentError->substr(0, s.documentError->find(":\n")) + "  (see the left panel)";
    const std::string shown = elideToWidth(line, size.x - ts.x - 70,
                                           [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; });
    ImVec2 ep(bp.x + ts.x + 30, bp.y), es = ImGui::CalcTextSize(shown.c_str());
    dl->AddRectFilled(ep, ImVec2(ep.x + es.x + 20, ep.y + es.y + 10), IM_COL32(150, 36, 36, 235), 5);
    dl->AddText(ImVec2(ep.x + 10, ep.y + 5), IM_COL32(255, 255, 255, 255), shown.c_str());
  }
  dl->PopClipRect();
}

}  // namespace ms::ui
