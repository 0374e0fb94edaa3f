// Software rasteriser for a Scene: per pixel colour (RGBA, straight alpha),
// depth Z (distance from the camera in file units; +inf where empty) and
// joint id (-1 where no joint). Used for the OpenEXR export and in tests.
#pragma once

#include <vector>

#include "ui/scene.h"

namespace ms::ui {

struct RasterImage {
  int width = 0, height = 0;
  std::vector<float> rgba;   // height x width x 4, row 0 at the top
  std::vector<float> depth;  // height x width
  std::vector<float> jointId;  // height x width, -1 = none
};

class RasterSceneRenderer : public SceneRenderer {
 public:
  Rgba background{0.13f, 0.14f, 0.17f, 1};
  RasterImage image;
  void render(const Scene& scene, const ViewCamera& camera, int width, int height) override;
};

}  // namespace ms::ui
