#include <gtest/gtest.h>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
// A fixture clip of our own ("walk", testsupport/fixture_clips.h) or a shared one ("dataset-1_...").
Clip realClip(const std::string& name) {
  if (name.rfind("dataset-1_", 0) != 0) return fixture::loaded(name);
  auto c = loadBvhClip(ms::test::sharedDataDir() + "/" + name + ".bvh");
  EXPECT_TRUE(c.ok());
  return c.ok() ? *c : Clip{};
}
double maxPoseDistance(const Clip& a, int fa, const Clip& b, int fb) {
  auto pa = framePositions(a, fa), pb = framePositions(b, fb);
  double m = 0;
  for (size_t j = 0; j < pa.size(); ++j) m = std::max(m, length(pa[j] - pb[j]));
  return m;
}
}  // namespace

TEST(ClipOps, ResampleKeepsDurationAndPoses) {
  Clip c = realClip("walk");
  Clip r = resample(c, 60);
  EXPECT_EQ(r.frameCount, (c.frameCount - 1) * 2 + 1);
  EXPECT_NEAR(r.frameTime, 1.0 / 60, 1e-12);
  for (int f = 0; f < c.frameCount; f += 7)
    EXPECT_LT(maxPoseDistance(c, f, r, 2 * f), 1e-2);  // Frame Time 0.0333333 is not exactly 1/30
  Clip back = resample(r, c.fps());
  EXPECT_EQ(back.frameCount, c.frameCount);
  EXPECT_LT(maxPoseDistance(c, 11, back, 11), 1e-3);
}

TEST(ClipOps, ConcatenateCrossFadesAndContinuesRoot) {
  Clip a = realClip("walk");
  Clip b = realClip("run");
  auto roles = mapJointRoles(*a.skeleton);
  ASSERT_TRUE(roles.ok());
  const int n = 10;
  auto c = concatenate(a, b, n, &*roles);
  ASSERT_TRUE(c.ok()) << c.error().str();
  EXPECT_EQ(c->frameCount, a.frameCount + b.frameCount - n);
  // Before the overlap the result is a.
  EXPECT_LT(maxPoseDistance(*c, a.frameCount - n - 1, a, a.frameCount - n - 1), 1e-9);
  // The root does not jump anywhere: every step is no bigger than the
  // largest step inside either source clip (plus a margin).
  int root = (*roles)[SketchJoint::root];
  auto stepMax = [&](const Clip& x) {
    double m = 0;
    for (int f = 1; f < x.frameCount; ++f) {
      Vec3 d = framePositions(x, f)[root] - framePositions(x, f - 1)[root];
      m = std::max(m, std::hypot(d.x, d.z));
    }
    return m;
  };
  EXPECT_LT(stepMax(*c), 1.5 * std::max(stepMax(a), stepMax(b)));
  // After the overlap, poses are b's (moved rigidly): same relative joint layout.
  auto pc = framePositions(*c, c->frameCount - 1), pb = framePositions(b, b.frameCount - 1);
  EXPECT_NEAR(length(pc[roles->joint[6]] - pc[root]), length(pb[roles->joint[6]] - pb[root]), 1e-6);
}

TEST(ClipOps, KeyPoseExtractionAndInterpolationReconstruct) {
  Clip c = realClip("kick");
  auto keys = extractKeyFrames(c, 4.0);
  ASSERT_GE(keys.size(), 2u);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), c.frameCount - 1);
  EXPECT_LT(keys.size(), size_t(c.frameCount) / 3) << "a few keys should describe the take";
  std::vector<KeyPose> kp;
  for (int f : keys) kp.push_back(keyPoseAt(c, f));
  Clip r = interpolateKeyPoses(c.skeleton, kp, c.frameTime);
  ASSERT_EQ(r.frameCount, c.frameCount);
  // Passes through the keys exactly, and stays near the original between them.
  for (int f : keys) EXPECT_LT(maxPoseDistance(c, f, r, f), 1e-6);
  double worst = 0;
  for (int f = 0; f < c.frameCount; ++f) worst = std::max(worst, maxPoseDistance(c, f, r, f));
  EXPECT_LT(worst, 12.0);  // cm; the tolerance is on linear interpolation, the spline stays close
  // Tighter tolerance gives more keys.
  EXPECT_GT(extractKeyFrames(c, 1.0).size(), keys.size());
}

TEST(ClipOps, SubClipAndTransform) {
  Clip c = realClip("bow");
  Clip s = subClip(c, 10, 19);
  EXPECT_EQ(s.frameCount, 10);
  EXPECT_LT(maxPoseDistance(c, 10, s, 0), 1e-12);
  Clip t = s;
  transformClip(t, M_PI / 2, {100, 0, 0});
  auto a = framePositions(s, 3), b = framePositions(t, 3);
  for (size_t j = 0; j < a.size(); ++j) {
    EXPECT_NEAR(b[j].x, a[j].z + 100, 1e-6);
    EXPECT_NEAR(b[j].z, -a[j].x, 1e-6);
    EXPECT_NEAR(b[j].y, a[j].y, 1e-6);
  }
}

namespace {
// One joint turning about a fixed axis by angle(t) degrees and moving along
// x by position(t) cm, at 30 fps.
template <typename Angle, typename Position>
Clip oneJointClip(int frames, Angle angle, Position position) {
  auto s = std::make_shared<Skeleton>();
  Joint j;
  j.name = "root";
  j.parent = -1;
  s->joints.push_back(j);
  Clip c = restClip(s, frames, 1.0 / 30);
  for (int f = 0; f < frames; ++f) {
    const double t = f / 30.0;
    c.rotation(f, 0) = axisAngle(normalized(Vec3{0.3, 1, 0.2}), angle(t) * M_PI / 180);
    c.translation(f, 0) = {position(t), 0, 0};
  }
  return c;
}
double angleAt(const Clip& c, int f) {
  return 2 * std::atan2(std::sqrt(c.rotation(f, 0).x * c.rotation(f, 0).x + c.rotation(f, 0).y * c.rotation(f, 0).y +
                                  c.rotation(f, 0).z * c.rotation(f, 0).z),
                        c.rotation(f, 0).w) * 180 / M_PI;
}
}  // namespace

TEST(ClipOps, LowPassKeepsSteadyMotionAndItsEnds) {
  // A steady turn and a steady glide are linear in time: the Gaussian and the
  // odd reflection beyond the ends keep them, the end frames included.
  Clip c = oneJointClip(40, [](double t) { return 10 + 90 * t; }, [](double t) { return 5 + 120 * t; });
  Clip f = c;
  lowPassClip(f, 6);
  for (int k = 0; k < c.frameCount; ++k) {
    EXPECT_NEAR(angleAt(f, k), angleAt(c, k), 1e-9) << k;
    EXPECT_NEAR(f.translation(k, 0).x, c.translation(k, 0).x, 1e-9) << k;
  }
  Clip off = c;
  lowPassClip(off, 0);
  for (int k = 0; k < c.frameCount; ++k) EXPECT_EQ(angleAt(off, k), angleAt(c, k));
}

TEST(ClipOps, LowPassFallsToHalfPowerAtItsCutoff) {
  // Sinusoids of 1, 6 and 12 Hz through the 6 Hz filter: measured in the
  // middle of a long clip, their amplitude is kept, falls to 1/sqrt(2), and
  // falls to a quarter (Gaussian: 2^-4 of the power at twice the cutoff).
  for (double hz : {1.0, 6.0, 12.0}) {
    Clip c = oneJointClip(300, [&](double t) { return 20 + 5 * std::sin(2 * M_PI * hz * t); },
                          [&](double t) { return 3 * std::sin(2 * M_PI * hz * t); });
    lowPassClip(c, 6);
    double amplitude = 0;
    for (int k = 100; k < 200; ++k) amplitude = std::max(amplitude, std::abs(c.translation(k, 0).x) / 3);
    const double expected = std::pow(0.5, hz * hz / 72);  // exp(-ln 2 (f / fc)^2 / 2)
    EXPECT_NEAR(amplitude, expected, hz > 5 ? 0.05 : 0.01) << hz << " Hz";
    double rotation = 0;
    for (int k = 100; k < 200; ++k) rotation = std::max(rotation, std::abs(angleAt(c, k) - 20) / 5);
    EXPECT_NEAR(rotation, expected, hz > 5 ? 0.05 : 0.01) << hz << " Hz";
  }
}

TEST(ClipOps, LowPassOfCapturedMotionMovesItLittle) {
  MS_REQUIRE_SHARED_DATA();
  for (const char* name : {"dataset-1_walk_normal_001", "dataset-1_punch_normal_001", "dataset-1_dash_proud_001"}) {
    Clip c = realClip(name), f = c;
    lowPassClip(f, 6);
    double worst = 0;
    for (int k = 0; k < c.frameCount; ++k) worst = std::max(worst, maxPoseDistance(c, k, f, k));
    std::printf("%s: the 6 Hz cleanup moves a joint at most %.2f cm\n", name, worst);
    // A bone's offset (a translation that never changes) is kept to the bit.
    int fixedJoints = 0;
    for (int j = 0; j < c.jointCount(); ++j) {
      bool fixed = true;
      for (int k = 1; k < c.frameCount && fixed; ++k)
        fixed = c.translation(k, j).x == c.translation(0, j).x && c.translation(k, j).y == c.translation(0, j).y &&
                c.translation(k, j).z == c.translation(0, j).z;
      if (!fixed) continue;
      ++fixedJoints;
      for (int k = 0; k < c.frameCount; ++k) {
        EXPECT_EQ(f.translation(k, j).x, c.translation(k, j).x);
        EXPECT_EQ(f.translation(k, j).y, c.translation(k, j).y);
        EXPECT_EQ(f.translation(k, j).z, c.translation(k, j).z);
      }
    }
    EXPECT_GT(fixedJoints, 10) << name;
    EXPECT_GT(worst, 0.01) << name;  // it does filter
    EXPECT_LT(worst, 5.0) << name;
  }
}
