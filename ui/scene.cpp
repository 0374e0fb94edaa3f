#include "ui/scene.h"

#include <cmath>

namespace ms::ui {

void addGroundGrid(Scene& scene, double spacing, double halfExtent, Vec3 around) {
  int n = int(std::floor(halfExtent / spacing));
  // Lines stay at world multiples of spacing; the patch moves with `around`.
  long cx = std::lround(around.x / spacing), cz = std::lround(around.z / spacing);
  auto alpha = [](long k) { return k == 0 ? 0.55f : (k % 5 == 0 ? 0.35f : 0.18f); };
  double x0 = (cx - n) * spacing, x1 = (cx + n) * spacing, z0 = (cz - n) * spacing, z1 = (cz + n) * spacing;
  for (int i = -n; i <= n; ++i) {
    double x = (cx + i) * spacing, z = (cz + i) * spacing;
    scene.primitives.push_back(
        {ScenePrimitive::Line, {x, 0, z0}, {x, 0, z1}, 0, {0.75f, 0.78f, 0.85f, alpha(cx + i)}, -1});
    scene.primitives.push_back(
        {ScenePrimitive::Line, {x0, 0, z}, {x1, 0, z}, 0, {0.75f, 0.78f, 0.85f, alpha(cz + i)}, -1});
  }
}

void addSkeleton(Scene& scene, const std::vector<Vec3>& world, const std::vector<int>& parents, Rgba bone,
                 Rgba joint, double boneRadius, bool withIds) {
  for (size_t j = 0; j < world.size() && j < parents.size(); ++j) {
    int p = parents[j];
    if (p >= 0 && length(world[j] - world[p]) > 1e-6)
      scene.primitives.push_back({ScenePrimitive::Bone, world[p], world[j], boneRadius, bone, withIds ? p : -1});
  }
  for (size_t j = 0; j < world.size(); ++j)
    scene.primitives.push_back({ScenePrimitive::Ball, world[j], world[j], boneRadius * 1.25, joint,
                                withIds ? int(j) : -1});
}

void addRibbon(Scene& scene, const std::vector<Vec3>& path, Rgba color, double radius) {
  for (size_t i = 1; i < path.size(); ++i) {
    double t = double(i) / path.size();
    Rgba c = color;
    c.a *= float(0.35 + 0.65 * std::sin(M_PI * t));
    scene.primitives.push_back({ScenePrimitive::Line, path[i - 1], path[i], radius, c, -1});
  }
}

}  // namespace ms::ui
