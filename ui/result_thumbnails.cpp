// Stick-figure thumbnails of Find-motion results: the segment's first,
// middle and last frame, seen through the result's recovered camera (so
// they look like the sketch) or from the front, side by side in a box.
#include <imgui.h>

#include <algorithm>

#include "motion/forward_kinematics.h"
#include "ui/panels.h"

namespace ms::ui {

ResultThumbnail makeResultThumbnail(const Clip& clip, const JointRoles* roles, int startFrame, int endFrame,
                                    const std::optional<SketchCamera>& camera) {
  ResultThumbnail t;
  if (clip.frameCount <= 0 || !clip.skeleton) return t;
  int J = clip.jointCount();
  for (const auto& j : clip.skeleton->joints) t.parents.push_back(j.parent);
  // Only the body: joints above the one that carries it (Bandai Namco's
  // static joint_Root) would stretch the box to the origin.
  int bodyRoot = roles ? (*roles)[SketchJoint::root] : -1;
  std::vector<bool> inBody(J, bodyRoot < 0);
  if (bodyRoot >= 0) {
    t.parents[bodyRoot] = -1;
    for (int j = 0; j < J; ++j)
      for (int k = j; k >= 0; k = clip.skeleton->joints[k].parent)
        if (k == bodyRoot) { inBody[j] = true; break; }
  }
  for (int j = 0; j < J; ++j)
    if (!inBody[j]) t.parents[j] = -1;
  int a = std::clamp(startFrame, 0, clip.frameCount - 1), b = std::clamp(endFrame, a, clip.frameCount - 1);
  double top = 1e300, bottom = -1e300;
  for (int f : {a, (a + b) / 2, b}) {
    std::vector<Vec3> world = framePositions(clip, f);
    std::vector<Vec2> pose(J);
    for (int j = 0; j < J; ++j) pose[j] = camera ? camera->project(world[j]) : Vec2{world[j].x, -world[j].y};
    for (int j = 0; j < J; ++j)
      if (inBody[j]) top = std::min(top, pose[j].y), bottom = std::max(bottom, pose[j].y);
    t.poses.push_back(std::move(pose));
  }
  double h = std::max(1e-9, bottom - top);
  for (size_t k = 0; k < t.poses.size(); ++k) {
    double lo = 1e300, hi = -1e300;
    for (int j = 0; j < J; ++j)
      if (inBody[j]) lo = std::min(lo, t.poses[k][j].x), hi = std::max(hi, t.poses[k][j].x);
    double cx = 0.5 * (lo + hi);
    // 5% margin top and bottom; each pose centred in its cell.
    for (auto& p : t.poses[k]) p = {double(k) + 0.5 + 0.9 * (p.x - cx) / h, 0.05 + 0.9 * (p.y - top) / h};
  }
  return t;
}

void drawResultThumbnail(void* drawList, const ResultThumbnail& t, Vec2 origin, Vec2 size) {
  auto* dl = static_cast<ImDrawList*>(drawList);
  ImVec2 o(float(origin.x), float(origin.y)), e(float(origin.x + size.x), float(origin.y + size.y));
  dl->AddRectFilled(o, e, IM_COL32(30, 33, 40, 255), 3);
  if (t.poses.empty()) return;
  double cell = std::min(size.x / double(t.poses.size()), size.y);
  double x0 = origin.x + 0.5 * (size.x - cell * t.poses.size());
  const ImU32 colours[3] = {IM_COL32(110, 160, 240, 255), IM_COL32(200, 200, 210, 255), IM_COL32(240, 140, 90, 255)};
  for (size_t k = 0; k < t.poses.size(); ++k) {
    const auto& p = t.poses[k];
    auto at = [&](int j) { return ImVec2(float(x0 + p[j].x * cell), float(origin.y + p[j].y * cell)); };
    for (int j = 0; j < int(p.size()) && j < int(t.parents.size()); ++j)
      if (t.parents[j] >= 0) dl->AddLine(at(t.parents[j]), at(j), colours[std::min<size_t>(k, 2)], 1.5f);
  }
}

}  // namespace ms::ui
