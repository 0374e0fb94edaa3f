#include "ui/scene_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms::ui {

namespace {
struct Target {
  RasterImage& img;
  void plot(int x, int y, float z, Rgba c, int id, bool writeDepth) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    size_t i = size_t(y) * img.width + x;
    if (z >= img.depth[i] && writeDepth) return;
    if (!writeDepth && z >= img.depth[i]) return;
    float* p = &img.rgba[i * 4];
    for (int k = 0; k < 3; ++k) p[k] = p[k] * (1 - c.a) + (&c.r)[k] * c.a;
    p[3] = std::max(p[3], c.a);
    if (writeDepth) {
      img.depth[i] = z;
      img.jointId[i] = float(id);
    }
  }
};
}  // namespace

void RasterSceneRenderer::render(const Scene& scene, const ViewCamera& cam, int width, int height) {
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * height * 4, 0);
  for (size_t i = 0; i < size_t(width) * height; ++i) {
    image.rgba[i * 4 + 0] = background.r;
    image.rgba[i * 4 + 1] = background.g;
    image.rgba[i * 4 + 2] = background.b;
    image.rgba[i * 4 + 3] = background.a;
  }
  image.depth.assign(size_t(width) * height, std::numeric_limits<float>::infinity());
  image.jointId.assign(size_t(width) * height, -1);
  Target t{image};
  // Opaque solids first (depth-tested and written), then lines blended on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& prim : scene.primitives) {
      bool solid = prim.kind != ScenePrimitive::Line;
      if ((pass == 0) != solid) continue;
      ProjectedPoint a = cam.project(prim.a, width, height);
      ProjectedPoint b = prim.kind == ScenePrimitive::Ball ? a : cam.project(prim.b, width, height);
      if (!a.visible || !b.visible) continue;
      double ra =
          prim.kind == ScenePrimitive::Line && prim.radius <= 0 ? 0.6 : cam.pixelRadius(prim.radius, a.depth, height);
      double rb = prim.kind == ScenePrimitive::Bone ? 0.6 * cam.pixelRadius(prim.radius, b.depth, height)
                  : prim.kind == ScenePrimitive::Line && prim.radius <= 0 ? 0.6
                  : cam.pixelRadius(prim.radius, b.depth, height);
      double r = std::max(ra, rb);
      int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - r))),
          x1 = std::min(width - 1, int(std::ceil(std::max(a.x, b.x) + r)));
      int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - r))),
          y1 = std::min(height - 1, int(std::ceil(std::max(a.y, b.y) + r)));
      double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          double px = x + 0.5 - a.x, py = y + 0.5 - a.y;
          double s = l2 > 0 ? std::clamp((px * dx + py * dy) / l2, 0.0, 1.0) : 0.0;
          double ex = px - s * dx, ey = py - s * dy;
          double rad = ra + (rb - ra) * s;
          double d2 = ex * ex + ey * ey;
          if (d2 > rad * rad) continue;
          // Shade as a tube / sphere lit from the upper left.
          double nz = std::sqrt(std::max(0.0, 1.0 - d2 / std::max(rad * rad, 1e-9)));
          double nx = rad > 0 ? ex / rad : 0, ny = rad > 0 ? ey / rad : 0;
          double light = std::clamp(0.35 + 0.65 * (0.6 * nz - 0.45 * nx - 0.55 * ny), 0.15, 1.0);
          Rgba c = prim.color;
          if (solid) c.r *= float(light), c.g *= float(light), c.b *= float(light);
          float z = float(a.depth + (b.depth - a.depth) * s - (solid ? nz * prim.radius : 0));
          t.plot(x, y, z, c, prim.jointId, solid);
        }
    }
  }
}

}  // namespace ms::ui
