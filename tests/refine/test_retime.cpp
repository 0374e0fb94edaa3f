// A sketch's duration applied to the segment before refinement (refine.h retimeSegment, motion/clip_ops.h
// retime): played over the asked-for time at the clip's own frame rate, ends kept, only within 1.5x.
#include <gtest/gtest.h>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "refine/refine.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
double poseGap(const Clip& a, int fa, const Clip& b, int fb) {
  const auto p = framePositions(a, fa), q = framePositions(b, fb);
  double worst = 0;
  for (size_t j = 0; j < p.size(); ++j) worst = std::max(worst, length(p[j] - q[j]));
  return worst;
}
}  // namespace

TEST(Retime, ASegmentIsPlayedOverTheDurationAskedForWithItsEndPosesKept) {
  const Clip walk = subClip(fixture::clip("walk"), 0, 60);  // 2 s at 30 fps
  const double own = (walk.frameCount - 1) * walk.frameTime;
  SegmentRetiming none = retimeSegment(walk, std::nullopt);
  EXPECT_FALSE(none.clip.has_value());
  EXPECT_TRUE(none.note.empty()) << "no duration, nothing to say";

  SegmentRetiming slower = retimeSegment(walk, own * 1.25);
  ASSERT_TRUE(slower.clip.has_value()) << slower.note;
  EXPECT_EQ(slower.clip->frameTime, walk.frameTime) << "the clip's own frame rate";
  EXPECT_EQ(slower.clip->frameCount, int(std::lround(own * 1.25 / walk.frameTime)) + 1);
  EXPECT_NEAR(slower.toSeconds, own * 1.25, walk.frameTime);
  EXPECT_LT(poseGap(slower.clip.value(), 0, walk, 0), 1e-9);
  EXPECT_LT(poseGap(slower.clip.value(), slower.clip->frameCount - 1, walk, walk.frameCount - 1), 1e-6);
  // Evenly: the same share of the time is the same share of the motion (frames that fall on source frames).
  const Clip& s = *slower.clip;
  int onSource = 0;
  for (int k = 1; k + 1 < s.frameCount; ++k)
    if (k * (walk.frameCount - 1) % (s.frameCount - 1) == 0) {
      ++onSource;
      EXPECT_LT(poseGap(s, k, walk, k * (walk.frameCount - 1) / (s.frameCount - 1)), 1e-6) << k;
    }
  EXPECT_GE(onSource, 2);

  SegmentRetiming faster = retimeSegment(walk, own / 1.4);
  ASSERT_TRUE(faster.clip.has_value()) << faster.note;
  EXPECT_LT(faster.clip->frameCount, walk.frameCount);

  SegmentRetiming tooSlow = retimeSegment(walk, own * 3);
  EXPECT_FALSE(tooSlow.clip.has_value());
  EXPECT_NE(tooSlow.note.find("kept at 2.00 s"), std::string::npos) << tooSlow.note;
  EXPECT_NE(tooSlow.note.find("slower"), std::string::npos) << tooSlow.note;
  SegmentRetiming same = retimeSegment(walk, own * 1.01);
  EXPECT_FALSE(same.clip.has_value()) << "within 2%: kept";
  EXPECT_NE(same.note.find("within 2%"), std::string::npos) << same.note;
}
