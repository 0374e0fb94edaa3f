#include <gtest/gtest.h>

#include <random>

#include "recon/camera.h"

using namespace ms;

// Projection then unprojection at the same depth gives the point back, and
// the canvas y axis points down.
TEST(SketchCamera, ProjectUnprojectRoundTrip) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  for (int i = 0; i < 100; ++i) {
    SketchCamera cam{normalized(Quat{n(rng), n(rng), n(rng), n(rng)}), 2.5 + std::abs(n(rng)), {800, 500}};
    Vec3 p{n(rng) * 50, n(rng) * 50, n(rng) * 50};
    Vec3 back = cam.unproject(cam.project(p), cam.depth(p));
    EXPECT_NEAR(length(back - p), 0, 1e-9);
  }
  SketchCamera id{{}, 2, {100, 100}};
  EXPECT_LT(id.project({0, 10, 0}).y, 100);  // up in 3D is up on the canvas (smaller y)
  EXPECT_GT(id.project({10, 0, 0}).x, 100);
}
