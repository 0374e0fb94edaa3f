#include "ui/scene_draw_list.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace ms::ui {

namespace {
ImU32 color(Rgba c, float shade = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r * shade, c.g * shade, c.b * shade, c.a));
}
struct Item {
  double depth;
  const ScenePrimitive* prim;
  ProjectedPoint a, b;
};
}  // namespace

void DrawListSceneRenderer::render(const Scene& scene, const ViewCamera& cam, int width, int height) {
  if (!list) return;
  std::vector<Item> solids;
  solids.reserve(scene.primitives.size());
  auto at = [&](const ProjectedPoint& p) { return ImVec2(float(origin.x + p.x), float(origin.y + p.y)); };
  for (const auto& prim : scene.primitives) {
    ProjectedPoint a = cam.project(prim.a, width, height);
    ProjectedPoint b = prim.kind == ScenePrimitive::Ball ? a : cam.project(prim.b, width, height);
    if (!a.visible || !b.visible) continue;
    if (prim.kind == ScenePrimitive::Line) {
      float w = prim.radius <= 0 ? 1.0f : float(std::max(1.0, 2 * cam.pixelRadius(prim.radius, a.depth, height)));
      list->AddLine(at(a), at(b), color(prim.color), w);
      continue;
    }
    solids.push_back({std::max(a.depth, b.depth), &prim, a, b});
  }
  std::sort(solids.begin(), solids.end(), [](const Item& x, const Item& y) { return x.depth > y.depth; });
  for (const auto& it : solids) {
    const ScenePrimitive& p = *it.prim;
    float ra = float(cam.pixelRadius(p.radius, it.a.depth, height));
    if (p.kind == ScenePrimitive::Ball) {
      ImVec2 c = at(it.a);
      list->AddCircleFilled(c, ra, color(p.color, 0.55f), 20);
      list->AddCircleFilled(ImVec2(c.x - ra * 0.15f, c.y - ra * 0.15f), ra * 0.78f, color(p.color, 0.85f), 20);
      list->AddCircleFilled(ImVec2(c.x - ra * 0.35f, c.y - ra * 0.35f), ra * 0.3f, color(p.color, 1.15f), 12);
      continue;
    }
    float rb = 0.6f * float(cam.pixelRadius(p.radius, it.b.depth, height));
    ImVec2 a = at(it.a), b = at(it.b);
    float dx = b.x - a.x, dy = b.y - a.y, l = std::sqrt(dx * dx + dy * dy);
    if (l < 0.5f) continue;
    float nx = -dy / l, ny = dx / l;
    // Lit from the upper left: the side whose normal faces up-left is brighter.
    float facing = std::clamp(0.5f - 0.5f * (nx * 0.6f + ny * 0.8f), 0.0f, 1.0f);
    ImVec2 q[4] = {ImVec2(a.x + nx * ra, a.y + ny * ra), ImVec2(b.x + nx * rb, b.y + ny * rb),
                   ImVec2(b.x - nx * rb, b.y - ny * rb), ImVec2(a.x - nx * ra, a.y - ny * ra)};
    list->AddQuadFilled(q[0], q[1], q[2], q[3], color(p.color, 0.5f));
    float k = 0.45f;
    ImVec2 h[4] = {
        ImVec2(a.x + nx * ra * (0.9f - 2 * facing * k), a.y + ny * ra * (0.9f - 2 * facing * k)),
        ImVec2(b.x + nx * rb * (0.9f - 2 * facing * k), b.y + ny * rb * (0.9f - 2 * facing * k)),
        ImVec2(b.x - nx * rb * (0.9f - 2 * (1 - facing) * k), b.y - ny * rb * (0.9f - 2 * (1 - facing) * k)),
        ImVec2(a.x - nx * ra * (0.9f - 2 * (1 - facing) * k), a.y - ny * ra * (0.9f - 2 * (1 - facing) * k))};
    list->AddQuadFilled(h[0], h[1], h[2], h[3], color(p.color, 0.9f));
    list->AddLine(
        ImVec2((a.x + b.x) * 0.5f - dx * 0.3f + nx * ra * 0.2f, (a.y + b.y) * 0.5f - dy * 0.3f + ny * ra * 0.2f),
        ImVec2((a.x + b.x) * 0.5f + dx * 0.3f + nx * rb * 0.2f, (a.y + b.y) * 0.5f + dy * 0.3f + ny * rb * 0.2f),
        color(p.color, 1.2f), std::max(1.0f, rb * 0.35f));
  }
}

}  // namespace ms::ui
