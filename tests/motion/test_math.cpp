#include <gtest/gtest.h>

#include <random>

#include "motion/clip.h"
#include "motion/math.h"

using namespace ms;

TEST(Math, QuaternionMatrixRoundTrip) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) {
    Quat q = normalized(Quat{n(rng), n(rng), n(rng), n(rng)});
    Quat r = fromMatrix(toMatrix(q));
    EXPECT_NEAR(std::abs(dot(q, r)), 1.0, 1e-9);
    Vec3 v{n(rng), n(rng), n(rng)};
    Mat3 m = toMatrix(q);
    Vec3 a = rotate(q, v);
    Vec3 b{m.m[0][0] * v.x + m.m[0][1] * v.y + m.m[0][2] * v.z, m.m[1][0] * v.x + m.m[1][1] * v.y + m.m[1][2] * v.z,
           m.m[2][0] * v.x + m.m[2][1] * v.y + m.m[2][2] * v.z};
    EXPECT_NEAR(length(a - b), 0, 1e-9);
  }
}

TEST(Math, SlerpEndsAndMidpoint) {
  Quat a = axisAngle({0, 1, 0}, 0.2), b = axisAngle({0, 1, 0}, 1.4);
  EXPECT_NEAR(std::abs(dot(slerp(a, b, 0), a)), 1, 1e-12);
  EXPECT_NEAR(std::abs(dot(slerp(a, b, 1), b)), 1, 1e-12);
  EXPECT_NEAR(std::abs(dot(slerp(a, b, 0.5), axisAngle({0, 1, 0}, 0.8))), 1, 1e-12);
}

// Every Tait-Bryan order: Euler -> quaternion -> Euler gives the same rotation.
TEST(Math, EulerRoundTripAllOrders) {
  const Channel ax[3] = {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-179, 179), mid(-89, 89);
  for (auto& o : orders) {
    Channel ch[3] = {ax[o[0]], ax[o[1]], ax[o[2]]};
    for (int i = 0; i < 300; ++i) {
      double deg[3] = {u(rng), mid(rng), u(rng)};
      Quat q = eulerToQuat(ch, deg, 3);
      double back[3];
      quatToEuler(q, ch, back);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], deg[k], 1e-7) << "order " << o[0] << o[1] << o[2];
    }
    // Gimbal lock still gives the same rotation.
    double lock[3] = {30, 90, 10};
    Quat q = eulerToQuat(ch, lock, 3);
    double back[3];
    quatToEuler(q, ch, back);
    EXPECT_NEAR(std::abs(dot(eulerToQuat(ch, back, 3), q)), 1, 1e-9);
  }
}
