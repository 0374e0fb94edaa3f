// Mirrored clips in sketch retrieval (retrieval/mirror_sketch.h): a drawing
// of the other hand finds the clip's mirror image, under a camera that
// projects the mirrored segment onto the drawing.
#include <gtest/gtest.h>

#include <random>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/mirror.h"
#include "retrieval/mirror_sketch.h"
#include "retrieval/sketch_retrieval.h"
#include "testsupport/synthetic_sketch.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"

using namespace ms;

namespace {

Quat randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Quat q{n(rng), n(rng), n(rng), n(rng)};
  const double l = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / l, q.x / l, q.y / l, q.z / l};
}

}  // namespace

// The mirrored camera shows a world point's mirror image (x -> -x) where the
// camera shows the point, reflected about the canvas's centre line; mirroring
// twice gives the camera and the sketch back.
TEST(MirrorSketch, MirroredCameraProjectsTheMirrorImageOntoTheMirroredCanvas) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-200, 200);
  const double width = 1600;
  for (int i = 0; i < 50; ++i) {
    SketchCamera c;
    c.rotation = randomRotation(rng), c.scale = 1.5 + 0.01 * i, c.offset = {700 + u(rng), 500 + u(rng)};
    const SketchCamera m = mirrorCamera(c, width);
    for (int k = 0; k < 5; ++k) {
      const Vec3 p{u(rng), u(rng), u(rng)};
      const Vec2 a = c.project(p), b = m.project({-p.x, p.y, p.z});
      EXPECT_NEAR(b.x, width - a.x, 1e-9);
      EXPECT_NEAR(b.y, a.y, 1e-9);
      EXPECT_NEAR(m.depth({-p.x, p.y, p.z}), c.depth(p), 1e-9);
    }
    const SketchCamera back = mirrorCamera(m, width);
    EXPECT_NEAR(back.rotation.y, c.rotation.y, 1e-15);
    EXPECT_NEAR(back.offset.x, c.offset.x, 1e-12);
  }
  SketchDocument d;
  d.canvasWidth = width;
  d.initial.set(SketchJoint::l_wrist, {100, 200});
  d.initial.set(SketchJoint::r_wrist, {300, 250});
  d.initial.set(SketchJoint::head, {200, 50});
  d.trajectories.push_back({SketchJoint::r_ankle, {{10, 20, 0, 1}, {30, 40, 0.1, 1}}, ""});
  const SketchDocument m = mirrorSketch(d);
  EXPECT_EQ(m.initial.at(SketchJoint::r_wrist).x, width - 100);
  EXPECT_EQ(m.initial.at(SketchJoint::l_wrist).y, 250);
  EXPECT_EQ(m.initial.at(SketchJoint::head).x, width - 200);
  EXPECT_EQ(m.trajectories[0].joint, SketchJoint::l_ankle);
  EXPECT_EQ(m.trajectories[0].points[1].x, width - 30);
  const SketchDocument back = mirrorSketch(m);
  EXPECT_EQ(back.initial.at(SketchJoint::l_wrist).x, 100);
  EXPECT_EQ(back.trajectories[0].joint, SketchJoint::r_ankle);
  EXPECT_EQ(mirrorPartner(SketchJoint::spine), SketchJoint::spine);
  EXPECT_EQ(mirrorPartner(SketchJoint::l_toe), SketchJoint::r_toe);
}

// A drawing of a library wave performed with the other hand (the mirror
// image of a segment) retrieves that clip, mirrored, first; its camera
// projects the mirrored segment's start frame onto the drawn initial figure.
// Without mirrored clips the same drawing does not find that clip's segment
// first.
TEST(MirroredRetrieval, AMirroredWaveFindsTheMirroredClipFirst) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  int found = 0, tried = 0, unmirroredSame = 0;
  for (const char* name : {"dataset-1_bye_normal_001", "dataset-1_byebye_normal_001", "dataset-1_bye_happy_001"}) {
    int c = -1;
    for (int i = 0; i < int(sh.clips.size()); ++i)
      if (sh.clips[i].name == name) c = i;
    ASSERT_GE(c, 0) << name;
    const Clip& clip = sh.clips[c];
    const int start = clip.frameCount / 3, end = std::min(clip.frameCount - 1, start + 50);
    SketchNoise noise;
    noise.jointJitterPx = 3, noise.boneLengthError = 0.05, noise.trajectoryJitterPx = 3;
    auto sk = syntheticSketchWithCamera(mirrorClip(clip), sh.roles, start, end, 30, 8, noise, 7);
    ASSERT_TRUE(sk.ok()) << sk.error().str();
    const SketchDocument& d = sk->doc;
    RetrievalOptions o;
    o.top = 5;
    auto res = sh.retriever().retrieve(d, o);
    ASSERT_TRUE(res.ok()) << res.error().str();
    ASSERT_FALSE(res->empty());
    ++tried;
    const RetrievalResult& r = res->front();
    if (r.clip == clip.name && r.mirrored &&
        std::min(r.endFrame, end) - std::max(r.startFrame, start) + 1 >= (end - start + 1) / 2) {
      ++found;
      const Clip shown = mirrorClip(subClip(clip, r.startFrame, r.endFrame));
      const auto p = framePositions(shown, 0);
      double err = 0;
      for (int j = 0; j < kPostureJoints; ++j)
        err += length(r.camera.project(p[sh.roles.joint[j]]) - d.initial.at(SketchJoint(j)));
      EXPECT_LT(err / kPostureJoints, 8.0) << name << ": mean pixel error of the mirrored result's camera";
    }
    o.includeMirrored = false;
    auto plain = sh.retriever().retrieve(d, o);
    ASSERT_TRUE(plain.ok());
    for (const RetrievalResult& q : *plain) EXPECT_FALSE(q.mirrored);
    if (!plain->empty() && plain->front().clip == clip.name) ++unmirroredSame;
  }
  EXPECT_EQ(found, tried);
  EXPECT_LT(unmirroredSame, tried);
}
