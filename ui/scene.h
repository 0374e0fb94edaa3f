// What the 3D viewport shows, as plain primitives (file units, Y up), built
// without ImGui or OpenGL, and the small renderer interface that draws them:
// scene_draw_list.cpp (ImGui draw list, on screen) and scene_raster.cpp
// (software rasteriser giving colour, depth and joint id for EXR export).
#pragma once

#include <cstdint>
#include <vector>

#include "motion/math.h"
#include "ui/view_math.h"

namespace ms::ui {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;  // 0..1, straight alpha
};

struct ScenePrimitive {
  enum Kind : std::uint8_t { Line, Bone, Ball } kind = Line;
  Vec3 a, b;              // Line/Bone: ends; Ball: centre in a
  double radius = 0;      // Bone: radius at a (tapers to 60% at b); Ball: radius; Line: 0 = hairline
  Rgba color;
  int jointId = -1;       // skeleton joint index for the id channel, -1 = none
};

struct Scene {
  std::vector<ScenePrimitive> primitives;
};

// Draws a scene for a camera into a viewport of width x height pixels.
class SceneRenderer {
 public:
  virtual ~SceneRenderer() = default;
  virtual void render(const Scene& scene, const ViewCamera& camera, int width, int height) = 0;
};

// Ground grid on Y = 0: lines at world multiples of `spacing` within
// +-halfExtent of `around` (x, z), so the patch moves with the view.
void addGroundGrid(Scene& scene, double spacing, double halfExtent, Vec3 around = {});
// Shaded bones (parent -> child) and joints of one pose (#joints world positions).
void addSkeleton(Scene& scene, const std::vector<Vec3>& world, const std::vector<int>& parents, Rgba bone,
                 Rgba joint, double boneRadius, bool withIds);
// A joint's path as a ribbon of bones (drawn thick, in `color`), fading at the ends.
void addRibbon(Scene& scene, const std::vector<Vec3>& path, Rgba color, double radius);

}  // namespace ms::ui
