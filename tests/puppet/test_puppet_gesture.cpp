// Table switching by a held hand shape: fires once per hold, after the hold time, with hysteresis.
#include <gtest/gtest.h>

#include "puppet/gesture.h"

namespace ms::puppet {
namespace {

GloveAngles thumbsUp(double curl = 85, double thumb = 5) {
  GloveAngles h;
  h.fill(curl);
  h[0] = h[1] = thumb;
  return h;
}

// Feeds a constant hand from t0 to t1 at 120 Hz; returns how many times it fired.
int feed(GestureDetector& d, double t0, double t1, const GloveAngles& h) {
  int fired = 0;
  for (double t = t0; t < t1; t += 1.0 / 120) fired += d.update(t, h);
  return fired;
}

TEST(PuppetGesture, AHeldShapeFiresOnceAfterTheHoldTime) {
  GestureDetector d;
  EXPECT_EQ(feed(d, 0, 1, GloveAngles{}), 0);  // open hand
  int firedAt = -1;
  for (int i = 0; i < 240; ++i)
    if (d.update(1 + i / 120.0, thumbsUp())) {
      EXPECT_EQ(firedAt, -1) << "fired twice in one hold";
      firedAt = i;
    }
  ASSERT_GE(firedAt, 0);
  EXPECT_NEAR(firedAt / 120.0, 0.4, 1.5 / 120);
}

TEST(PuppetGesture, AShortHoldDoesNotFire) {
  GestureDetector d;
  EXPECT_EQ(feed(d, 0, 0.3, thumbsUp()), 0);
  EXPECT_EQ(feed(d, 0.3, 0.5, GloveAngles{}), 0);
  EXPECT_EQ(feed(d, 0.5, 0.8, thumbsUp()), 0);  // the hold starts again
  EXPECT_EQ(feed(d, 0.8, 1.0, thumbsUp()), 1);
}

TEST(PuppetGesture, HysteresisNeedsAClearRelease) {
  GestureDetector d;
  EXPECT_EQ(feed(d, 0, 1, thumbsUp()), 1);
  // Wobbling just outside the tight shape (curl 65 < 70, but not below 50) does not re-arm.
  EXPECT_EQ(feed(d, 1, 1.5, thumbsUp(65)), 0);
  EXPECT_FALSE(d.armed());
  EXPECT_EQ(feed(d, 1.5, 2.5, thumbsUp()), 0);
  // Opening the hand re-arms; the next hold fires again.
  EXPECT_EQ(feed(d, 2.5, 2.6, GloveAngles{}), 0);
  EXPECT_TRUE(d.armed());
  EXPECT_EQ(feed(d, 2.6, 3.5, thumbsUp()), 1);
}

TEST(PuppetGesture, AFistIsNotTheGestureNorIsAnOpenThumbAlone) {
  GestureDetector d;
  GloveAngles fist;
  fist.fill(90);
  EXPECT_EQ(feed(d, 0, 2, fist), 0);  // the thumb must be open
  GloveAngles thumbOnly{};
  EXPECT_EQ(feed(d, 2, 4, thumbOnly), 0);
  HandShape indexPoint = thumbsUpShape();
  indexPoint.want[2] = indexPoint.want[3] = HandShape::Finger::open;  // a configurable shape
  indexPoint.want[0] = indexPoint.want[1] = HandShape::Finger::any;
  GestureDetector p(indexPoint);
  GloveAngles point = fist;
  point[2] = point[3] = 0;
  EXPECT_EQ(feed(p, 0, 1, point), 1);
  EXPECT_EQ(feed(p, 1, 2, fist), 0);  // the index curled back: released, not fired
  EXPECT_TRUE(p.armed());
}

}  // namespace
}  // namespace ms::puppet
