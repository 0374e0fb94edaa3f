// Edits of key poses (motion/key_edit.h) on a walk (testsupport/fixture_clips.h): dragging a wrist,
// an ankle and the root of one key, adding, removing and moving keys, and
// the motion rebuilt after each.
#include <gtest/gtest.h>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/forward_kinematics.h"
#include "motion/key_edit.h"
#include "motion/key_extract.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
struct Walk {
  Clip clip;
  JointRoles roles;
  FootRig rig;
  std::vector<std::uint8_t> planted;
  KeyPoseTrack track;
  Clip built;
};

Walk walk() {
  Walk w;
  auto c = loadBvhClip(fixture::fixturePath("walk"));
  EXPECT_TRUE(c.ok());
  w.clip = *c;
  w.roles = *mapJointRoles(*w.clip.skeleton);
  w.rig = *footRig(w.roles);
  w.planted = detectPlantedFeet(w.clip, w.rig);
  KeyExtraction x = extractKeyPoses(w.clip, &w.rig, w.planted);
  w.track = keyPoseTrack(w.clip, x.keys, w.planted, KeyTangents::capturedSides, &w.rig);
  w.built = buildKeyPoseClip(w.track, &w.rig);
  return w;
}

double largestDifference(const Clip& a, const Clip& b, int firstFrame, int lastFrame) {
  double m = 0;
  for (int f = firstFrame; f <= lastFrame; ++f) {
    auto pa = framePositions(a, f), pb = framePositions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) m = std::max(m, length(pa[j] - pb[j]));
  }
  return m;
}
}  // namespace

TEST(KeyEdit, InvalidEditsChangeNothing) {
  Walk w = walk();
  const KeyPoseTrack before = w.track;
  const int K = w.track.keyCount(), root = w.roles[SketchJoint::root], head = w.roles[SketchJoint::head];
  ASSERT_GE(K, 4);
  EXPECT_FALSE(dragKeyJoint(w.track, -1, root, {}, &w.rig, root));
  EXPECT_FALSE(dragKeyJoint(w.track, K, root, {}, &w.rig, root));
  EXPECT_FALSE(dragKeyJoint(w.track, 1, head, {}, &w.rig, root));  // not a limb end nor the root
  EXPECT_FALSE(dragKeyJoint(w.track, 1, w.roles[SketchJoint::l_wrist], {}, nullptr, root));  // no rig
  EXPECT_FALSE(isDraggableJoint(&w.rig, root, -1));
  EXPECT_EQ(insertKey(w.track, w.built, w.track.frames[1], w.planted, &w.rig), -1);  // already a key
  EXPECT_EQ(insertKey(w.track, w.built, -1, w.planted, &w.rig), -1);
  EXPECT_EQ(insertKey(w.track, w.built, w.clip.frameCount, w.planted, &w.rig), -1);
  EXPECT_FALSE(removeKey(w.track, 0));      // the first key stays
  EXPECT_FALSE(removeKey(w.track, K - 1));  // and the last
  EXPECT_FALSE(removeKey(w.track, K));
  EXPECT_FALSE(moveKey(w.track, 1, w.track.frames[0]));  // onto its neighbour
  EXPECT_FALSE(moveKey(w.track, 1, w.track.frames[2]));
  EXPECT_FALSE(moveKey(w.track, K - 1, w.clip.frameCount));
  EXPECT_EQ(w.track.frames, before.frames);
  EXPECT_EQ(w.track.translations.size(), before.translations.size());
  for (size_t i = 0; i < before.rotations.size(); ++i) ASSERT_EQ(w.track.rotations[i].w, before.rotations[i].w);
}

TEST(KeyEdit, DraggedWristReachesItsTargetAndOnlyNearbyFramesChange) {
  Walk w = walk();
  const int wrist = w.roles[SketchJoint::l_wrist], root = w.roles[SketchJoint::root];
  const int key = w.track.keyCount() / 2, frame = w.track.frames[key];
  const std::vector<Vec3> before = keyWorldPositions(w.track, key);
  const Quat wristR = frameRotations(w.built, frame)[wrist];
  const Vec3 target = before[wrist] + Vec3{0, 15, 8};  // raise the hand 15 cm, 8 cm forward
  auto left = dragKeyJoint(w.track, key, wrist, target, &w.rig, root);
  ASSERT_TRUE(left);
  EXPECT_LT(*left, 0.1);
  const std::vector<Vec3> after = keyWorldPositions(w.track, key);
  EXPECT_LT(length(after[wrist] - target), 0.1);
  // The rest of the body outside the left arm stays where it was.
  for (SketchJoint j : {SketchJoint::root, SketchJoint::head, SketchJoint::r_wrist, SketchJoint::l_ankle,
                        SketchJoint::r_ankle, SketchJoint::l_shoulder})
    EXPECT_LT(length(after[w.roles[j]] - before[w.roles[j]]), 1e-6) << sketchJointName(j);

  Clip live = w.built;
  rebuildAroundKey(w.track, key, &w.rig, {}, live);
  // The rebuilt motion passes through the edited key, the hand turned as before.
  EXPECT_LT(length(framePositions(live, frame)[wrist] - target), 0.1);
  const Quat r = frameRotations(live, frame)[wrist];
  EXPECT_GT(std::abs(dot(Vec3{r.x, r.y, r.z}, Vec3{wristR.x, wristR.y, wristR.z}) + r.w * wristR.w), 0.9999);
  // A live rebuild is the whole build, and it leaves frames far from the key alone.
  EXPECT_LT(largestDifference(live, buildKeyPoseClip(w.track, &w.rig), 0, w.clip.frameCount - 1), 1e-6);
  const int reach = tangentReach({}) + 1;
  const int farBefore = w.track.frames[std::max(0, key - reach - 1)];
  EXPECT_LT(largestDifference(live, w.built, 0, farBefore), 1e-9);
  EXPECT_GT(largestDifference(live, w.built, frame, frame), 10.0);
}

TEST(KeyEdit, DraggedRootMovesTheWholeBody) {
  Walk w = walk();
  const int root = w.roles[SketchJoint::root];
  const std::vector<Vec3> before = keyWorldPositions(w.track, 2);
  const Vec3 shift{0, -6, 4};
  ASSERT_TRUE(dragKeyJoint(w.track, 2, root, before[root] + shift, &w.rig, root));
  const std::vector<Vec3> after = keyWorldPositions(w.track, 2);
  for (SketchJoint j : {SketchJoint::root, SketchJoint::head, SketchJoint::l_wrist, SketchJoint::r_ankle})
    EXPECT_LT(length(after[w.roles[j]] - (before[w.roles[j]] + shift)), 1e-6) << sketchJointName(j);
}

TEST(KeyEdit, AnAnkleOutOfReachStopsAtFullStretch) {
  Walk w = walk();
  const int ankle = w.roles[SketchJoint::r_ankle], root = w.roles[SketchJoint::root];
  const std::vector<Vec3> before = keyWorldPositions(w.track, 1);
  auto left = dragKeyJoint(w.track, 1, ankle, before[ankle] + Vec3{0, -200, 0}, &w.rig, root);
  ASSERT_TRUE(left);
  EXPECT_GT(*left, 50.0);  // the leg cannot reach 2 m below the floor
  const std::vector<Vec3> after = keyWorldPositions(w.track, 1);
  EXPECT_LT(after[ankle].y, before[ankle].y);  // but it stretched down
}

TEST(KeyEdit, AddedKeyKeepsTheMotionRemovedKeyIsTheBuildWithoutIt) {
  Walk w = walk();
  // A frame in the middle of the longest segment.
  int seg = 0;
  for (int k = 0; k + 1 < w.track.keyCount(); ++k)
    if (w.track.frames[k + 1] - w.track.frames[k] > w.track.frames[seg + 1] - w.track.frames[seg]) seg = k;
  const int frame = (w.track.frames[seg] + w.track.frames[seg + 1]) / 2;
  ASSERT_GT(w.track.frames[seg + 1] - w.track.frames[seg], 2);
  KeyPoseTrack added = w.track;
  const int k = insertKey(added, w.built, frame, w.planted, &w.rig);
  ASSERT_EQ(k, seg + 1);
  EXPECT_EQ(added.frames[k], frame);
  ASSERT_EQ(added.keyCount(), w.track.keyCount() + 1);
  EXPECT_EQ(added.rotationInTangents.size(), size_t(added.keyCount()) * added.jointCount());
  EXPECT_EQ(added.planted.size(), size_t(added.keyCount()) * 2);
  const Clip withKey = buildKeyPoseClip(added, &w.rig);
  const double change = largestDifference(withKey, w.built, 0, w.clip.frameCount - 1);
  // Within the extraction's tolerance (2 cm; 1.3 cm on the captured walk this test used before).
  EXPECT_LT(change, 2.0) << "adding a key at the motion's own pose moved a joint by " << change << " cm";
  EXPECT_LT(largestDifference(withKey, w.built, frame, frame), 1e-6);
  // Removing it again gives back the track before, and its motion exactly.
  ASSERT_TRUE(removeKey(added, k));
  EXPECT_EQ(added.frames, w.track.frames);
  EXPECT_LT(largestDifference(buildKeyPoseClip(added, &w.rig), w.built, 0, w.clip.frameCount - 1), 1e-9);
}

TEST(KeyEdit, MovedKeyHoldsItsPoseAtItsNewFrame) {
  Walk w = walk();
  int key = -1;
  for (int k = 1; k + 1 < w.track.keyCount() && key < 0; ++k)
    if (w.track.frames[k + 1] - w.track.frames[k] > 2) key = k;
  ASSERT_GE(key, 0);
  const int to = w.track.frames[key] + 1;
  ASSERT_TRUE(moveKey(w.track, key, to));
  EXPECT_EQ(w.track.frames[key], to);
  EXPECT_EQ(keyAtFrame(w.track, to), key);
  const Clip moved = buildKeyPoseClip(w.track, &w.rig);
  const std::vector<Vec3> pose = keyWorldPositions(w.track, key), shown = framePositions(moved, to);
  const int wrist = w.roles[SketchJoint::r_wrist];
  EXPECT_LT(length(pose[wrist] - shown[wrist]), 1e-6);
}
