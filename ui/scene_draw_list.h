// Draws a Scene into an ImGui draw list (the on-screen 3D viewport):
// lines first, then bones and joints back to front, shaded as tubes and balls.
#pragma once

#include "ui/scene.h"

struct ImDrawList;

namespace ms::ui {

class DrawListSceneRenderer : public SceneRenderer {
 public:
  ImDrawList* list = nullptr;
  Vec2 origin;  // screen pixel of the viewport's top-left corner
  void render(const Scene& scene, const ViewCamera& camera, int width, int height) override;
};

}  // namespace ms::ui
