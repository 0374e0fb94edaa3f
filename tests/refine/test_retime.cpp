// A sketch's duration applied to the segment before refinement (refine.h retimeSegment, motion/clip_ops.h
// retime): played over the asked-for time at the clip's own frame rate, ends kept, only within 1.5x.
#include <gtest/gtest.h>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/joint_roles.h"
#include "refine/refine.h"
#include "refine/saved_motion.h"
#include "testsupport/fixture_clips.h"
#include "testsupport/refine_sketch.h"

using namespace ms;

namespace {
double poseGap(const Clip& a, int fa, const Clip& b, int fb) {
  const auto p = framePositions(a, fa), q = framePositions(b, fb);
  double worst = 0;
  for (size_t j = 0; j < p.size(); ++j) worst = std::max(worst, length(p[j] - q[j]));
  return worst;
}
// The same rotations, bit for bit.
bool sameRotations(const std::vector<Quat>& a, const std::vector<Quat>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].w != b[i].w || a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return true;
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

// Refined from the retimed segment, the motion saved with the sketch records its frame count
// (SavedMotion::retimedFrames) and is restored from the library's segment, retimed again first: the same motion,
// frame for frame, and the same numbers. A segment of another length is an error naming the field.
TEST(Retime, AMotionRefinedRetimedIsSavedWithItsFrameCountAndRestoredFromTheLibrarySegment) {
  const Clip walk = subClip(fixture::clip("walk"), 0, 30);  // 1 s at 30 fps
  const JointRoles roles = *mapJointRoles(*walk.skeleton);
  const SketchCamera cam = cameraForClip(walk, 0, 20, 5, 600);
  const SketchDocument sketch = sketchFromClip(walk, roles, cam, {SketchJoint::r_wrist});
  const SegmentRetiming retiming = retimeSegment(walk, 1.3);
  ASSERT_TRUE(retiming.clip.has_value()) << retiming.note;
  const Clip& played = retiming.segmentOr(walk);
  ASSERT_EQ(played.frameCount, 40);
  const RefineOptions options;
  auto r = refineSegment(played, roles, sketch, cam, options);
  ASSERT_TRUE(r.ok()) << r.error().str();
  const SavedMotion m = savedMotionOf("walk", 0, 30, cam, options.sourceLowPassHz, 1, *r, nullptr, &played);
  EXPECT_EQ(m.retimedFrames, 40);
  EXPECT_EQ(m.frameCount(), 40);
  EXPECT_EQ(m.segmentFrames(), 31);
  const Clip again = savedMotionSegment(m, walk);
  ASSERT_EQ(again.frameCount, 40);
  EXPECT_TRUE(sameRotations(again.rotations, played.rotations)) << "retimed exactly as at Apply";
  auto back = restoreSavedMotion(m, walk, roles, sketch, options);
  ASSERT_TRUE(back.ok()) << back.error().str();
  ASSERT_EQ(back->clip.frameCount, 40);
  EXPECT_TRUE(sameRotations(back->clip.rotations, r->clip.rotations));
  EXPECT_LT(poseGap(back->clip, 39, r->clip, 39), 1e-9);
  EXPECT_EQ(back->metrics.closingErrorPx, r->metrics.closingErrorPx);
  EXPECT_EQ(back->metrics.trajectoryErrorPx, r->metrics.trajectoryErrorPx);
  // Not retimed: saved without the count, restored from the segment as it is.
  auto plain = refineSegment(walk, roles, sketch, cam, options);
  ASSERT_TRUE(plain.ok());
  const SavedMotion p = savedMotionOf("walk", 0, 30, cam, options.sourceLowPassHz, 1, *plain, nullptr, &walk);
  EXPECT_EQ(p.retimedFrames, 0);
  EXPECT_TRUE(sameRotations(savedMotionSegment(p, walk).rotations, walk.rotations));
  // The library's segment is not the one saved: an error naming end_frame; a count that is not the frames'
  // (a file edited by hand) is an error too.
  auto shorter = restoreSavedMotion(m, subClip(walk, 0, 29), roles, sketch, options);
  ASSERT_FALSE(shorter.ok());
  EXPECT_EQ(shorter.error().field, "motion.end_frame");
  SavedMotion wrong = m;
  wrong.retimedFrames = 42;
  auto bad = restoreSavedMotion(wrong, walk, roles, sketch, options);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "motion.frames");
}
