// Key poses: interpolation through keys, extraction, concatenation
// (motion/key_poses.h, motion/key_extract.h, motion/concat.h) on our fixture
// clips (testsupport/fixture_clips.h) and, where a bar is about captured motion, real ones.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/concat.h"
#include "motion/forward_kinematics.h"
#include "motion/key_extract.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
// A fixture clip of our own ("walk", testsupport/fixture_clips.h) or a shared one ("dataset-1_...").
Clip realClip(const std::string& name) {
  if (name.rfind("dataset-1_", 0) != 0) return fixture::loaded(name);
  auto c = loadBvhClip(ms::test::sharedDataDir() + "/" + name + ".bvh");
  EXPECT_TRUE(c.ok()) << name;
  return c.ok() ? *c : Clip{};
}

struct Rigged {
  Clip clip;
  JointRoles roles;
  FootRig rig;
  std::vector<std::uint8_t> planted;
};
Rigged rigged(const std::string& name) {
  Rigged r;
  r.clip = realClip(name);
  auto roles = mapJointRoles(*r.clip.skeleton);
  EXPECT_TRUE(roles.ok());
  r.roles = *roles;
  auto rig = footRig(r.roles);
  EXPECT_TRUE(rig.has_value());
  r.rig = *rig;
  r.planted = detectPlantedFeet(r.clip, r.rig);
  return r;
}

Vec3 worldAt(const Clip& c, int f, int j) { return framePositions(c, f)[j]; }
double horizontal(Vec3 d) { return std::hypot(d.x, d.z); }

double largestRootStep(const Clip& c, int root) {
  double m = 0;
  for (int f = 1; f < c.frameCount; ++f) m = std::max(m, length(worldAt(c, f, root) - worldAt(c, f - 1, root)));
  return m;
}

const char* kClips[] = {"walk", "bow", "wave", "run"};
const char* kRealClips[] = {"dataset-1_walk_normal_001", "dataset-1_bow_normal_001", "dataset-1_byebye_normal_001",
                            "dataset-1_run_normal_001"};
}  // namespace

TEST(KeyPoses, InvalidAndDegenerateInputs) {
  // No frames: no keys; one frame: that frame; no parts: an error.
  Clip empty;
  EXPECT_TRUE(extractKeyPoses(empty, nullptr, {}).keys.empty());
  auto none = concatenateParts(std::span<const Clip>{}, {}, nullptr);
  EXPECT_FALSE(none.ok());
  Clip walk = realClip("walk");
  Clip one = subClip(walk, 5, 5);
  EXPECT_EQ(extractKeyPoses(one, nullptr, {}).keys, std::vector<int>{0});
  // A negative or over-long cross-fade and another skeleton are refused, named.
  Clip shortPart = subClip(walk, 0, 4);
  std::vector<Clip> parts = {walk, shortPart};
  ConcatOptions o;
  o.blendFrames = 10;
  auto tooLong = concatenateParts(parts, o, nullptr);
  ASSERT_FALSE(tooLong.ok());
  EXPECT_EQ(tooLong.error().field, "--blend");
  o.blendFrames = -1;
  EXPECT_FALSE(concatenateParts(parts, o, nullptr).ok());
  auto other = std::make_shared<Skeleton>(*walk.skeleton);
  other->joints[3].name = "SomethingElse";
  Clip alien = walk;
  alien.skeleton = other;
  std::vector<Clip> mixed = {walk, alien};
  auto bad = concatenateParts(mixed, {}, nullptr);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("skeleton"), std::string::npos);
  // A single key holds its pose over the whole motion.
  std::vector<int> k1 = {7};
  Clip held = buildKeyPoseClip(keyPoseTrack(walk, k1), nullptr);
  ASSERT_EQ(held.frameCount, walk.frameCount);
  for (int f : {0, 50, walk.frameCount - 1}) EXPECT_LT(length(worldAt(held, f, 5) - worldAt(walk, 7, 5)), 1e-9);
}

TEST(KeyPoses, TheMotionPassesEveryKeyAndEveryFrameAsKeyIsTheClip) {
  for (const char* name : kClips) {
    Rigged r = rigged(name);
    std::vector<int> keys;
    for (int f = 0; f < r.clip.frameCount; f += 9) keys.push_back(f);
    if (keys.back() != r.clip.frameCount - 1) keys.push_back(r.clip.frameCount - 1);
    for (KeyTangents t :
         {KeyTangents::catmullRom, KeyTangents::fivePoint, KeyTangents::captured, KeyTangents::capturedSides}) {
      KeyInterpolationOptions o;
      o.tangents = t;
      Clip b = buildKeyPoseClip(keyPoseTrack(r.clip, keys, r.planted, t, &r.rig), &r.rig, o);
      ASSERT_EQ(b.frameCount, r.clip.frameCount);
      for (int f : keys)
        for (int j = 0; j < b.jointCount(); ++j)
          ASSERT_LT(length(worldAt(b, f, j) - worldAt(r.clip, f, j)), 1e-6) << name << " key " << f;
      for (const Quat& q : b.rotations) ASSERT_NEAR(dot(q, q), 1.0, 1e-9);
    }
    std::vector<int> all(r.clip.frameCount);
    for (int f = 0; f < r.clip.frameCount; ++f) all[f] = f;
    Clip same = buildKeyPoseClip(keyPoseTrack(r.clip, all, r.planted, KeyTangents::capturedSides, &r.rig), &r.rig);
    EXPECT_LT(maxJointDistance(same, r.clip), 1e-6) << name;
  }
}

TEST(KeyPoses, TheRootPathIsSmoothThroughKeys) {
  MS_REQUIRE_SHARED_DATA();  // the slack is measured on a captured walk
  // At a key the root's velocity does not jump: the change of step there is
  // no larger than the capture's own change of step at that frame, plus a bit.
  Rigged r = rigged("dataset-1_walk_normal_001");
  const int root = motionRootJoint(r.clip, &r.roles);
  // capturedSides: the capture's own velocities each side (within 0.5 cm/frame^2); fitted: each
  // side's tangent fitted to its segment, so the velocity may change at a key by what the fits
  // differ, within 1 cm/frame^2 of the capture's change on this walk.
  std::vector<int> keys = {0, 12, 24, 36, 48, 60, 72, r.clip.frameCount - 1};
  for (auto [tangents, slack] : {std::pair{KeyTangents::capturedSides, 0.5}, std::pair{KeyTangents::fitted, 1.0}}) {
    KeyInterpolationOptions o;
    o.tangents = tangents;
    Clip b = buildKeyPoseClip(keyPoseTrack(r.clip, keys, r.planted, tangents), &r.rig, o);
    for (size_t i = 1; i + 1 < keys.size(); ++i) {
      const int f = keys[i];
      auto accel = [&](const Clip& c) {
        return length(worldAt(c, f + 1, root) - worldAt(c, f, root) * 2.0 + worldAt(c, f - 1, root));
      };
      EXPECT_LT(accel(b), accel(r.clip) + slack) << "key " << f << " tangents " << int(tangents);
    }
  }
}

TEST(KeyPoses, ExtractedKeysReproduceEveryJointWithinTheTolerance) {
  for (const char* name : kClips) {
    Rigged r = rigged(name);
    for (double tol : {1.0, 2.0, 4.0}) {
      KeyExtractionOptions o;
      o.maxError = tol;
      o.method = KeyExtractionMethod::greedyPrune;
      KeyExtraction x = extractKeyPoses(r.clip, &r.rig, r.planted, o);
      ASSERT_GE(x.keys.size(), 2u);
      EXPECT_EQ(x.keys.front(), 0);
      EXPECT_EQ(x.keys.back(), r.clip.frameCount - 1);
      EXPECT_TRUE(std::is_sorted(x.keys.begin(), x.keys.end()));
      EXPECT_LE(x.maxError, tol);
      // The motion keys build makes from those keys (the same interpolation).
      Clip b = buildKeyPoseClip(keyPoseTrack(r.clip, x.keys, r.planted, KeyTangents::fitted, &r.rig), &r.rig);
      const double err = maxJointDistance(b, r.clip);
      EXPECT_LE(err, tol + 1e-9) << name << " tolerance " << tol;
      EXPECT_NEAR(err, x.maxError, 1e-9);
      // Pruning never adds keys; the other methods hold the tolerance too.
      o.method = KeyExtractionMethod::greedy;
      EXPECT_LE(x.keys.size(), extractKeyPoses(r.clip, &r.rig, r.planted, o).keys.size());
      o.method = KeyExtractionMethod::bottomUp;
      KeyExtraction bu = extractKeyPoses(r.clip, &r.rig, r.planted, o);
      Clip bb = buildKeyPoseClip(keyPoseTrack(r.clip, bu.keys, r.planted, KeyTangents::fitted, &r.rig), &r.rig);
      EXPECT_LE(maxJointDistance(bb, r.clip), tol + 1e-9);
      EXPECT_EQ(bu.keys.front(), 0);
      EXPECT_EQ(bu.keys.back(), r.clip.frameCount - 1);
      o.method = KeyExtractionMethod::fewest;
      const size_t fewest = extractKeyPoses(r.clip, &r.rig, r.planted, o).keys.size();
      EXPECT_EQ(fewest, std::min(x.keys.size(), bu.keys.size()));
      // The shortest path holds the tolerance with no more keys than either search (at 4 cm its
      // reach on the bow makes it slow: 1 and 2 cm only).
      if (tol > 2) continue;
      o.method = KeyExtractionMethod::shortestPath;
      KeyExtraction sp = extractKeyPoses(r.clip, &r.rig, r.planted, o);
      Clip bs = buildKeyPoseClip(keyPoseTrack(r.clip, sp.keys, r.planted, KeyTangents::fitted, &r.rig), &r.rig);
      EXPECT_LE(maxJointDistance(bs, r.clip), tol + 1e-9) << name;
      EXPECT_NEAR(maxJointDistance(bs, r.clip), sp.maxError, 1e-9) << name;
      EXPECT_LE(sp.keys.size(), fewest) << name << " tolerance " << tol;
      EXPECT_EQ(sp.keys.front(), 0);
      EXPECT_EQ(sp.keys.back(), r.clip.frameCount - 1);
    }
  }
}

TEST(KeyPoses, FittedTangentsFollowTheCaptureCloserThanItsOwnVelocities) {
  // The same keys (every 8th frame): each segment's tangents fitted to the frames between its keys
  // leave a smaller largest joint error than the capture's one-sided velocities at the keys.
  MS_REQUIRE_SHARED_DATA();  // about captured motion
  for (const char* name : kRealClips) {
    Rigged r = rigged(name);
    std::vector<int> keys;
    for (int f = 0; f < r.clip.frameCount - 1; f += 8) keys.push_back(f);
    keys.push_back(r.clip.frameCount - 1);
    double err[2];
    int i = 0;
    for (KeyTangents t : {KeyTangents::capturedSides, KeyTangents::fitted}) {
      KeyInterpolationOptions o;
      o.tangents = t;
      err[i++] =
          maxJointDistance(buildKeyPoseClip(keyPoseTrack(r.clip, keys, r.planted, t, &r.rig), &r.rig, o), r.clip);
    }
    EXPECT_LT(err[1], err[0]) << name;
  }
}

TEST(KeyPoses, FewerKeysForLooserTolerancesAndAQuarterOfAWalkAt2cm) {
  MS_REQUIRE_SHARED_DATA();
  for (const char* name : {"dataset-1_walk_normal_001", "dataset-1_bow_normal_001", "dataset-1_guide_normal_001"}) {
    Rigged r = rigged(name);
    size_t previous = r.clip.frameCount + 1;
    for (double tol : {0.5, 1.0, 2.0, 4.0, 8.0}) {
      KeyExtractionOptions o;
      o.maxError = tol;
      const size_t n = extractKeyPoses(r.clip, &r.rig, r.planted, o).keys.size();
      EXPECT_LE(n, previous) << name << " " << tol;
      previous = n;
      if (tol == 2.0) EXPECT_LE(4 * n, size_t(r.clip.frameCount)) << name << ": " << n << " keys";
    }
  }
}

TEST(KeyPoses, AFootPlantedAtTwoKeysStaysPlantedBetweenThem) {
  Rigged r = rigged("walk");
  const int n = r.clip.frameCount;
  int tested = 0;
  for (int side = 0; side < 2; ++side) {
    const int ankle = r.rig.legs[side].end;
    for (int f = 1; f < n - 1; ++f) {
      if (!r.planted[size_t(f) * 2 + side] || r.planted[size_t(f - 1) * 2 + side]) continue;
      int e = f;
      while (e + 1 < n && r.planted[size_t(e + 1) * 2 + side]) ++e;
      if (e - f < 8 || e >= n - 1) continue;
      std::vector<int> keys = {0, f, e, n - 1};
      KeyInterpolationOptions held, free;
      free.holdPlantedFeet = false;
      auto track = keyPoseTrack(r.clip, keys, r.planted, KeyTangents::capturedSides, &r.rig);
      Clip a = buildKeyPoseClip(track, &r.rig, held), b = buildKeyPoseClip(track, &r.rig, free);
      auto drift = [&](const Clip& c) {
        double m = 0;
        for (int g = f; g <= e; ++g) m = std::max(m, horizontal(worldAt(c, g, ankle) - worldAt(c, f, ankle)));
        return m;
      };
      const Vec3 d = worldAt(r.clip, e, ankle) - worldAt(r.clip, f, ankle);
      EXPECT_LE(drift(a), horizontal(d) + 0.05) << "run " << f << ".." << e;
      EXPECT_LE(drift(a), drift(b) + 1e-9);
      ++tested;
      f = e;
    }
  }
  EXPECT_GT(tested, 2);
}

TEST(KeyPoses, RebuildingAroundAnEditedKeyEqualsBuildingAfresh) {
  Rigged r = rigged("walk");
  std::vector<int> keys = {0, 10, 20, 30, 45, 60, 80, 95, 108, r.clip.frameCount - 1};
  for (KeyTangents t :
       {KeyTangents::catmullRom, KeyTangents::fivePoint, KeyTangents::captured, KeyTangents::capturedSides}) {
    KeyInterpolationOptions o;
    o.tangents = t;
    KeyPoseTrack track = keyPoseTrack(r.clip, keys, r.planted, t, &r.rig);
    Clip c = buildKeyPoseClip(track, &r.rig, o);
    for (int key : {0, 4, 9}) {
      const int elbow = r.roles[SketchJoint::r_elbow];
      track.keyRotations(key)[elbow] = normalized(axisAngle({0, 0, 1}, 0.4) * track.keyRotations(key)[elbow]);
      rebuildAroundKey(track, key, &r.rig, o, c);
      EXPECT_LT(maxJointDistance(c, buildKeyPoseClip(track, &r.rig, o)), 1e-9) << "key " << key;
    }
  }
}

TEST(Concat, ABAHasTheContractsFramesNoRootJumpAndCarriesOn) {
  Rigged a = rigged("walk");
  Clip b = realClip("bow");
  const int root = motionRootJoint(a.clip, &a.roles);
  std::vector<Clip> parts = {a.clip, b, a.clip};
  ConcatOptions o;
  o.blendFrames = 10;
  auto r = concatenateParts(parts, o, &a.roles);
  ASSERT_TRUE(r.ok()) << r.error().str();
  const Clip& c = r->clip;
  EXPECT_EQ(c.frameCount, 2 * a.clip.frameCount + b.frameCount - 2 * 10);
  ASSERT_EQ(r->seams.size(), 2u);
  EXPECT_EQ(r->seams[0], a.clip.frameCount - 10);
  EXPECT_EQ(r->seams[1], a.clip.frameCount + b.frameCount - 20);
  const double ownStep = std::max(largestRootStep(a.clip, root), largestRootStep(b, root));
  EXPECT_LE(largestRootStep(c, root), ownStep + 1.0);
  // The second walk starts where the bow ended (not at the capture's origin)
  // and goes on as far as the first one went.
  const int s2 = r->seams[1];
  const Vec3 bowEnd = worldAt(c, s2, root);
  EXPECT_GT(horizontal(bowEnd - worldAt(a.clip, 0, root)), 100.0);
  const double walked = horizontal(worldAt(a.clip, a.clip.frameCount - 1, root) - worldAt(a.clip, 0, root));
  const double walkedAgain = horizontal(worldAt(c, c.frameCount - 1, root) - bowEnd);
  EXPECT_NEAR(walkedAgain, walked, 0.1 * walked + 5.0);
  // Facing: the second walk starts facing the way the bow ended.
  EXPECT_NEAR(std::remainder(headingYaw(c, s2, a.roles) - headingYaw(c, s2 - 1, a.roles), 2 * M_PI), 0.0, 0.1);
}

TEST(Concat, ABAOfSeveralKindsCarriesOnWhereBEnded) {
  MS_REQUIRE_SHARED_DATA();
  // The checks on clips of other kinds: the contract's frame count, no root step longer
  // than the sources' own + 1 cm, and the second A going as far, from where B ended.
  const std::pair<const char*, const char*> pairs[] = {{"dataset-1_run_angry_001", "dataset-1_byebye_happy_001"},
                                                       {"dataset-1_dash_old_001", "dataset-1_walk-back_sad_001"},
                                                       {"dataset-1_walk-left_proud_001", "dataset-1_guide_tired_001"},
                                                       {"dataset-1_kick_normal_001", "dataset-1_punch_normal_001"}};
  for (auto [an, bn] : pairs) {
    Rigged a = rigged(an);
    Clip b = realClip(bn);
    const int root = motionRootJoint(a.clip, &a.roles);
    std::vector<Clip> parts = {a.clip, b, a.clip};
    ConcatOptions o;
    o.blendFrames = 10;
    auto r = concatenateParts(parts, o, &a.roles);
    ASSERT_TRUE(r.ok()) << an << " " << bn;
    const Clip& c = r->clip;
    EXPECT_EQ(c.frameCount, 2 * a.clip.frameCount + b.frameCount - 2 * 10) << an;
    const double ownStep = std::max(largestRootStep(a.clip, root), largestRootStep(b, root));
    EXPECT_LE(largestRootStep(c, root), ownStep + 1.0) << an << " " << bn;
    const int s2 = r->seams[1];
    const Vec3 start2 = worldAt(c, s2, root);
    // B's last frames (before the fade) lead to where the second A starts: the step there is an own step.
    EXPECT_LE(horizontal(start2 - worldAt(c, s2 - 1, root)), ownStep + 1.0) << an;
    const double walked = horizontal(worldAt(a.clip, a.clip.frameCount - 1, root) - worldAt(a.clip, 0, root));
    const double walkedAgain = horizontal(worldAt(c, c.frameCount - 1, root) - start2);
    EXPECT_NEAR(walkedAgain, walked, 0.1 * walked + 5.0) << an << " " << bn;
  }
}

TEST(Concat, OtherFrameRatesAreResampledAndTheFramesStillAddUp) {
  Rigged a = rigged("walk");
  Clip b60 = resample(realClip("wave"), 60);
  std::vector<Clip> parts = {a.clip, b60};
  auto r = concatenateParts(parts, {}, &a.roles);
  ASSERT_TRUE(r.ok());
  const int bAt30 = resample(b60, a.clip.fps()).frameCount;
  EXPECT_EQ(r->clip.frameCount, a.clip.frameCount + bAt30 - 10);
  EXPECT_NEAR(r->clip.frameTime, a.clip.frameTime, 1e-12);
}

TEST(Concat, PlantedFeetDoNotSlideAcrossASeam) {
  Rigged a = rigged("walk");
  Clip b = realClip("run");
  std::vector<Clip> parts = {a.clip, b};
  double skate[2] = {0, 0};
  for (int hold = 0; hold < 2; ++hold) {
    ConcatOptions o;
    o.blendFrames = 12;
    o.holdFeet = hold;
    auto r = concatenateParts(parts, o, &a.roles);
    ASSERT_TRUE(r.ok());
    const Clip& c = r->clip;
    const auto planted = detectPlantedFeet(c, a.rig);
    const int s = r->seams[0];
    for (int side = 0; side < 2; ++side) {
      const int ankle = a.rig.legs[side].end;
      for (int f = s; f < s + o.blendFrames; ++f)
        if (planted[size_t(f) * 2 + side] && planted[size_t(f + 1) * 2 + side])
          skate[hold] += horizontal(worldAt(c, f + 1, ankle) - worldAt(c, f, ankle));
    }
  }
  EXPECT_LE(skate[1], skate[0] + 1e-9);
  EXPECT_LT(skate[1], 3.0);
}
