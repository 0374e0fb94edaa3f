// View math, the software renderer's depth and joint-id channels, EXR
// export, and the pen valuator decoding.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <cmath>
#include <random>

#include "../test_util.h"
#include "app/gui_pen.h"
#include "ui/image_export.h"
#include "ui/scene_raster.h"
#include "ui/view_math.h"

using namespace ms;
using namespace ms::ui;

// A rectangle shown by showCanvasRect lies in the panel, centred, and fills
// it along one side as the canvas does at zoom 1 (94%).
TEST(CanvasView, AShownRectangleFillsThePanelCentred) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    CanvasView v;
    v.panelOrigin = {300 * u(rng), 40};
    v.panelSize = {400 + 800 * u(rng), 300 + 600 * u(rng)};
    v.pan = {100 * u(rng), -100 * u(rng)};
    v.zoom = 0.2 + 3 * u(rng);
    v.rotationDegrees = 90 * u(rng);
    const Vec2 lo{-6000 * u(rng), -3000 * u(rng)}, hi = lo + Vec2{100 + 9000 * u(rng), 100 + 4000 * u(rng)};
    ASSERT_TRUE(v.showCanvasRect(lo, hi));
    EXPECT_EQ(v.rotationDegrees, 0);
    const Vec2 a = v.toScreen(lo), b = v.toScreen(hi), mid = v.toScreen((lo + hi) * 0.5);
    const Vec2 centre = v.panelOrigin + v.panelSize * 0.5;
    EXPECT_NEAR(mid.x, centre.x, 1e-6);
    EXPECT_NEAR(mid.y, centre.y, 1e-6);
    for (Vec2 p : {a, b}) {
      EXPECT_GE(p.x, v.panelOrigin.x - 1e-6);
      EXPECT_LE(p.x, v.panelOrigin.x + v.panelSize.x + 1e-6);
      EXPECT_GE(p.y, v.panelOrigin.y - 1e-6);
      EXPECT_LE(p.y, v.panelOrigin.y + v.panelSize.y + 1e-6);
    }
    if (v.zoom > 0.05 && v.zoom < 40) {
      EXPECT_NEAR(std::max((b.x - a.x) / v.panelSize.x, (b.y - a.y) / v.panelSize.y), 0.94, 1e-9);
    }
  }
  CanvasView unsized;
  EXPECT_FALSE(unsized.showCanvasRect({0, 0}, {100, 100}));
  CanvasView v;
  v.panelSize = {800, 600};
  EXPECT_FALSE(v.showCanvasRect({5, 5}, {5, 5}));
  EXPECT_EQ(v.zoom, 1.0);
}

TEST(CanvasView, ScreenAndCanvasAreInversesAndZoomKeepsTheAnchor) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    CanvasView v;
    v.panelOrigin = {300 + 50 * u(rng), 40};
    v.panelSize = {800 + 100 * u(rng), 700};
    v.pan = {100 * u(rng), 100 * u(rng)};
    v.zoom = std::exp(u(rng));
    v.rotationDegrees = 180 * u(rng);
    Vec2 c{800 + 700 * u(rng), 500 + 400 * u(rng)};
    Vec2 back = v.toCanvas(v.toScreen(c));
    EXPECT_NEAR(back.x, c.x, 1e-9);
    EXPECT_NEAR(back.y, c.y, 1e-9);
    Vec2 anchor{600 + 100 * u(rng), 400 + 100 * u(rng)};
    Vec2 under = v.toCanvas(anchor);
    v.zoomAbout(anchor, 1.5);
    Vec2 after = v.toScreen(under);
    EXPECT_NEAR(after.x, anchor.x, 1e-6);
    EXPECT_NEAR(after.y, anchor.y, 1e-6);
  }
  CanvasView v;
  v.panelSize = {800, 500};
  Vec2 centre = v.toScreen({800, 500});
  EXPECT_NEAR(centre.x, 400, 1e-9);  // canvas centre at panel centre
  EXPECT_NEAR(centre.y, 250, 1e-9);
}

TEST(ViewCamera, TargetAtCentreUpIsUpAndNearerIsLarger) {
  ViewCamera c;
  for (double yaw : {0.0, 45.0, 170.0})
    for (double pitch : {-30.0, 0.0, 40.0}) {
      c.yawDegrees = yaw, c.pitchDegrees = pitch;
      ProjectedPoint p = c.project(c.target, 800, 600);
      EXPECT_NEAR(p.x, 400, 1e-9);
      EXPECT_NEAR(p.y, 300, 1e-9);
      EXPECT_NEAR(p.depth, c.distance, 1e-9);
      EXPECT_LT(c.project(c.target + Vec3{0, 10, 0}, 800, 600).y, 300);  // Y up is screen up
    }
  ProjectedPoint behind =
      c.project(c.target + ms::rotate(conjugate(c.rotation()), Vec3{0, 0, 2 * c.distance}), 800, 600);
  EXPECT_FALSE(behind.visible);
  EXPECT_GT(c.pixelRadius(5, 100, 600), c.pixelRadius(5, 400, 600));
}

TEST(ViewCamera, UnprojectInvertsProjectAndKeepsTheDepth) {
  // What the key view's drags rely on: the point under the pointer at a
  // joint's depth projects back to the pointer, at that depth.
  ViewCamera c;
  c.target = {30, 90, -50};
  for (bool ortho : {false, true})
    for (double yaw : {0.0, 35.0, 200.0})
      for (double pitch : {-20.0, 12.0, 60.0}) {
        c.orthographic = ortho, c.yawDegrees = yaw, c.pitchDegrees = pitch;
        for (Vec3 w : {Vec3{30, 90, -50}, Vec3{80, 150, 10}, Vec3{-40, 0, -120}}) {
          const ProjectedPoint p = c.project(w, 800, 600);
          ASSERT_TRUE(p.visible);
          const Vec3 back = c.unproject(p.x, p.y, p.depth, 800, 600);
          EXPECT_LT(length(back - w), 1e-9);
          const ProjectedPoint moved = c.project(c.unproject(p.x + 40, p.y - 25, p.depth, 800, 600), 800, 600);
          EXPECT_NEAR(moved.x, p.x + 40, 1e-9);
          EXPECT_NEAR(moved.y, p.y - 25, 1e-9);
          EXPECT_NEAR(moved.depth, p.depth, 1e-9);
        }
      }
}

TEST(RasterRenderer, DepthAndJointIdChannelsAndExrRoundTrip) {
  Scene scene;
  addGroundGrid(scene, 50, 200);
  std::vector<Vec3> pose = {{0, 90, 0}, {0, 130, 0}, {0, 160, 0}, {25, 90, 0}};
  addSkeleton(scene, pose, {-1, 0, 1, 0}, {0.8f, 0.8f, 0.8f, 1}, {1, 0.5f, 0.2f, 1}, 2.5, true);
  ViewCamera cam;
  cam.target = {0, 110, 0};
  cam.yawDegrees = 0, cam.pitchDegrees = 0;
  RasterSceneRenderer r;
  r.render(scene, cam, 320, 240);
  const RasterImage& im = r.image;
  ASSERT_EQ(im.depth.size(), 320u * 240u);
  for (int j = 0; j < 4; ++j) {
    ProjectedPoint p = cam.project(pose[j], 320, 240);
    size_t i = size_t(int(p.y)) * 320 + int(p.x);
    EXPECT_EQ(im.jointId[i], float(j)) << "joint " << j;
    EXPECT_NEAR(im.depth[i], cam.distance, 4.0);
  }
  EXPECT_TRUE(std::isinf(im.depth[5]));  // top-left corner: empty
  EXPECT_EQ(im.jointId[5], -1.0f);
  auto dir = ms::test::tempDir("ui-exr");
  std::string path = (dir / "view.exr").string();
  ASSERT_FALSE(writeExr(path, im));
  Imf::InputFile in(path.c_str());
  std::vector<std::string> names;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) names.push_back(it.name());
  for (const char* c : {"A", "B", "G", "R", "Z", "jointId"})
    EXPECT_NE(std::find(names.begin(), names.end(), c), names.end()) << c;
  std::vector<float> ids(320 * 240);
  Imf::FrameBuffer fb;
  fb.insert("jointId", Imf::Slice(Imf::FLOAT, (char*)ids.data(), sizeof(float), sizeof(float) * 320));
  in.setFrameBuffer(fb);
  in.readPixels(0, 239);
  EXPECT_EQ(ids, im.jointId);
  EXPECT_TRUE(writeExr((dir / "no-such-dir" / "x.exr").string(), im).has_value());
}

TEST(RasterRenderer, ExrColourIsLinearLight) {
  RasterImage im;
  im.width = 2, im.height = 1;
  im.rgba = {0.5f, 1.0f, 0.0f, 0.25f, 0.04f, 0.2f, 0.8f, 1.0f};  // display (sRGB) colours
  im.depth = {1, 2};
  im.jointId = {-1, 0};
  auto dir = ms::test::tempDir("ui-exr-linear");
  std::string path = (dir / "linear.exr").string();
  ASSERT_FALSE(writeExr(path, im));
  Imf::InputFile in(path.c_str());
  std::vector<float> rgba(8);
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int k = 0; k < 4; ++k)
    fb.insert(names[k], Imf::Slice(Imf::FLOAT, (char*)(rgba.data() + k), 4 * sizeof(float), 8 * sizeof(float)));
  in.setFrameBuffer(fb);
  in.readPixels(0, 0);
  EXPECT_NEAR(rgba[0], 0.21404f, 1e-4) << "sRGB 0.5 is 21.4% linear light";
  EXPECT_NEAR(rgba[1], 1.0f, 1e-6);
  EXPECT_NEAR(rgba[2], 0.0f, 1e-6);
  EXPECT_NEAR(rgba[3], 0.25f, 1e-6) << "alpha is not a colour";
  EXPECT_NEAR(rgba[4], 0.04f / 12.92f, 1e-6) << "the linear toe";
  EXPECT_NEAR(rgba[6], 0.60383f, 1e-4);
  // Devices are refused, not replaced.
  EXPECT_TRUE(writeExr("/dev/full", im).has_value());
  EXPECT_TRUE(writePng("/dev/full", 1, 1, {0, 0, 0, 255}).has_value());
  std::filesystem::remove_all(dir);
}

TEST(PenValuators, PackedValuesFollowTheMaskBits) {
  app::PenDevice d;
  d.pressure = {2, 0, 2048};
  d.tiltX = {3, -64, 63};
  d.tiltY = {4, -64, 63};
  // Valuators 0, 1 (x, y), 2 (pressure) and 4 (tilt y) present; 3 absent.
  unsigned char mask[1] = {0b00010111};
  double values[4] = {1000, 2000, 1024, -20};
  app::PenReading prev;
  prev.tiltX = 11;
  app::PenReading r = app::decodePenValuators(d, mask, 1, values, 4, prev);
  EXPECT_DOUBLE_EQ(r.pressure, 0.5);
  EXPECT_DOUBLE_EQ(r.tiltX, 11);  // absent: keeps the previous reading
  EXPECT_DOUBLE_EQ(r.tiltY, -20);
  EXPECT_FALSE(r.eraser);
  // Pressure beyond the range is clamped; a second mask byte is read.
  d.pressure = {9, 0, 1000};
  d.eraser = true;
  unsigned char mask2[2] = {0b00000001, 0b00000010};
  double values2[2] = {5, 4000};
  r = app::decodePenValuators(d, mask2, 2, values2, 2, {});
  EXPECT_DOUBLE_EQ(r.pressure, 1.0);
  EXPECT_TRUE(r.eraser);
  // Fewer values than set bits: stops without reading past the array.
  r = app::decodePenValuators(d, mask2, 2, values2, 1, {});
  EXPECT_DOUBLE_EQ(r.pressure, 1.0);  // default, valuator 9 not reached
}
