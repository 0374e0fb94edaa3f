// Adaptive joint limits of posture adjustment (refine/posture.h): closing
// figures drawn from one clip, adjusted onto the last frame of a segment of
// another (the clip pairs of bench_refine_heldout --seed 202 where the fixed
// box of 60 degrees per axis stopped 5-24 px short, seen from views where it
// stops 7-12 px short here), and the hinge term that keeps widened elbows
// and knees from bending backwards.
#include <gtest/gtest.h>

#include <ceres/rotation.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "refine/fit_camera.h"
#include "refine/metrics.h"
#include "refine/posture.h"
#include "refine/refine.h"
#include "testsupport/refine_sketch.h"

using namespace ms;

namespace {

struct EndCase {
  Clip source;  // the retrieved segment
  JointRoles roles;
  SketchDocument sketch;  // drawn from the other clip's segment
  SketchCamera camera;    // fitted to the segment's ends, as `motionsketch refine --clip` does
};

EndCase makeEndCase(const std::string& a, int a0, int a1, const std::string& b, int b0, int b1, double yaw,
                    double elevation) {
  EndCase c;
  auto ca = loadBvhClip(test::sharedDataDir() + "/" + a + ".bvh");
  auto cb = loadBvhClip(test::sharedDataDir() + "/" + b + ".bvh");
  EXPECT_TRUE(ca.ok() && cb.ok());
  c.roles = *mapJointRoles(*ca->skeleton);
  c.source = subClip(*ca, a0, a1);
  Clip drawn = subClip(*cb, b0, b1);
  alignClipTo(drawn, c.source, c.roles);
  c.sketch = sketchFromClip(drawn, c.roles, cameraForClip(drawn, 0, yaw, elevation, 1000.0),
                            {SketchJoint::l_wrist, SketchJoint::r_ankle});
  auto fit = fitSketchCamera(c.source, c.roles, c.sketch);
  EXPECT_TRUE(fit.ok());
  c.camera = cameraReachingSketch(c.source, c.roles, c.sketch, fit->camera);
  return c;
}

// The options refineSegment gives posture adjustment (RefineOptions::jointLimitDegrees).
PostureOptions refinePostureOptions() {
  PostureOptions o;
  o.jointLimitDegrees = RefineOptions{}.jointLimitDegrees;
  return o;
}

// Per-axis rotation vector of source^-1 * adjusted for every joint, degrees: the largest component.
double largestRotationChangeDegrees(const Clip& source, const Clip& adjusted, int frame, int* joint = nullptr) {
  double worst = 0;
  for (int j = 0; j < source.skeleton->jointCount(); ++j) {
    Quat d = normalized(conjugate(source.rotation(frame, j)) * adjusted.rotation(frame, j));
    if (d.w < 0) d = Quat{-d.w, -d.x, -d.y, -d.z};
    double q[4] = {d.w, d.x, d.y, d.z}, v[3];
    ceres::QuaternionToAngleAxis(q, v);
    for (double x : v)
      if (std::abs(x) * 180 / M_PI > worst) worst = std::abs(x) * 180 / M_PI, joint ? *joint = j : 0;
  }
  return worst;
}

const SketchJoint kLimbs[4][3] = {{SketchJoint::l_shoulder, SketchJoint::l_elbow, SketchJoint::l_wrist},
                                  {SketchJoint::r_shoulder, SketchJoint::r_elbow, SketchJoint::r_wrist},
                                  {SketchJoint::l_hip, SketchJoint::l_knee, SketchJoint::l_ankle},
                                  {SketchJoint::r_hip, SketchJoint::r_knee, SketchJoint::r_ankle}};

// Angle between the upper and lower bone of a limb (0 = straight), degrees.
double bendDegrees(const Clip& clip, int frame, const JointRoles& roles, SketchJoint top, SketchJoint mid,
                   SketchJoint end) {
  std::vector<Vec3> P = framePositions(clip, frame);
  Vec3 u = P[roles[mid]] - P[roles[top]], l = P[roles[end]] - P[roles[mid]];
  return std::acos(std::clamp(dot(u, l) / (length(u) * length(l)), -1.0, 1.0)) * 180 / M_PI;
}

// A bent elbow or knee bends about the same side in the parent bone's frame
// as the source's (it does not bend backwards): the bend normal (upper x
// lower bone) in the upper bone's local frame, source vs adjusted. Only
// where both bend by more than 20 degrees.
bool bendsTheSameWay(const Clip& source, const Clip& adjusted, int frame, const JointRoles& roles, SketchJoint top,
                     SketchJoint mid, SketchJoint end) {
  auto localNormal = [&](const Clip& c) {
    std::vector<Vec3> P = framePositions(c, frame);
    std::vector<Quat> W = frameRotations(c, frame);
    Vec3 u = P[roles[mid]] - P[roles[top]], l = P[roles[end]] - P[roles[mid]];
    Vec3 n = cross(u, l);
    return rotate(conjugate(W[roles[top]]), n * (1.0 / std::max(length(n), 1e-12)));
  };
  if (bendDegrees(source, frame, roles, top, mid, end) < 20 || bendDegrees(adjusted, frame, roles, top, mid, end) < 20)
    return true;
  return dot(localNormal(source), localNormal(adjusted)) > 0;
}

void expectClosingReached(const EndCase& c, double fixedBoxAtLeastPx) {
  const int last = c.source.frameCount - 1;
  // The posture solve before adaptive limits: a fixed box, hinges free.
  PostureOptions fixedBox = refinePostureOptions();
  fixedBox.adaptiveLimitMaxDegrees = 0;
  fixedBox.hingeSide = 0;
  Clip boxed = c.source, adapted = c.source;
  PostureReport before = adjustPosture(boxed, last, c.roles, c.sketch.closing, c.camera, fixedBox);
  PostureReport after = adjustPosture(adapted, last, c.roles, c.sketch.closing, c.camera, refinePostureOptions());
  // The closing figure is far from the segment's last frame.
  EXPECT_GT(after.errorBeforePx, 50);
  // The fixed box stops short of it; the adaptive limits reach it.
  EXPECT_GT(before.errorAfterPx, fixedBoxAtLeastPx);
  EXPECT_LT(after.errorAfterPx, 3.0) << "fixed box " << before.errorAfterPx;
  EXPECT_GE(after.limitRounds, 1);
  EXPECT_EQ(before.limitRounds, 0);
  // Bone lengths are the source's.
  EXPECT_LT(maxBoneLengthChange(c.source, adapted, c.roles[SketchJoint::root]), 1e-6);
  // No rotation left the widest kept limit; the fixed box kept its own.
  const PostureOptions o = refinePostureOptions();
  int worstJoint = -1;
  EXPECT_LE(largestRotationChangeDegrees(c.source, adapted, last, &worstJoint), o.adaptiveLimitMaxDegrees + 0.5)
      << c.source.skeleton->joints[std::max(worstJoint, 0)].name;
  EXPECT_LE(after.widestLimitDegrees, o.adaptiveLimitMaxDegrees + 1e-9);
  EXPECT_LE(largestRotationChangeDegrees(c.source, boxed, last), o.jointLimitDegrees + 0.5);
  // Elbows and knees neither fold onto themselves nor bend backwards.
  for (const auto& l : kLimbs) {
    EXPECT_LT(bendDegrees(adapted, last, c.roles, l[0], l[1], l[2]), 150) << sketchJointName(l[1]);
    EXPECT_TRUE(bendsTheSameWay(c.source, adapted, last, c.roles, l[0], l[1], l[2]))
        << sketchJointName(l[1]) << " bends backwards";
  }
}

}  // namespace

TEST(PostureLimits, ACallsClosingFigureIsReachedFromABowsLastFrame) {
  MS_REQUIRE_SHARED_DATA();
  // Fixed box: 7.2 px (the right elbow, pressed on its bound, cannot unbend).
  EndCase c = makeEndCase("dataset-1_bow_childish_001", 56, 97, "dataset-1_call_normal_001", 29, 96, 150, 8);
  expectClosingReached(c, 5.0);
}

TEST(PostureLimits, ALaterCallPoseIsReachedFromAnEarlierBowEnd) {
  MS_REQUIRE_SHARED_DATA();
  // Fixed box: 11.9 px.
  EndCase c = makeEndCase("dataset-1_bow_childish_001", 56, 88, "dataset-1_call_normal_001", 52, 114, 60, 8);
  expectClosingReached(c, 8.0);
}

TEST(PostureLimits, ACallsClosingFigureIsReachedFromAByebyesLastFrame) {
  MS_REQUIRE_SHARED_DATA();
  // Fixed box: 7.0 px.
  EndCase c = makeEndCase("dataset-1_byebye_happy_001", 12, 103, "dataset-1_call_normal_002", 16, 89, 180, 8);
  expectClosingReached(c, 5.0);
}

TEST(PostureLimits, ARespondsClosingFigureIsReachedFromAShortWalkSegment) {
  MS_REQUIRE_SHARED_DATA();
  // A 6-frame walk segment retrieved for a respond sketch; fixed box: 7.7 px.
  EndCase c = makeEndCase("dataset-1_walk-left_happy_001", 141, 147, "dataset-1_respond_normal_001", 17, 103, 180, 8);
  expectClosingReached(c, 5.0);
}

TEST(PostureLimits, AReachedFigureLeavesTheBoxAsItWas) {
  MS_REQUIRE_SHARED_DATA();
  // The initial figure of the same pair is reached inside the box: no round widens it.
  EndCase c = makeEndCase("dataset-1_bow_childish_001", 56, 97, "dataset-1_call_normal_001", 29, 96, 97.8, 7.9);
  Clip adapted = c.source, boxed = c.source;
  PostureOptions fixedBox = refinePostureOptions();
  fixedBox.adaptiveLimitMaxDegrees = 0;
  PostureReport a = adjustPosture(adapted, 0, c.roles, c.sketch.initial, c.camera, refinePostureOptions());
  PostureReport b = adjustPosture(boxed, 0, c.roles, c.sketch.initial, c.camera, fixedBox);
  EXPECT_LT(a.errorAfterPx, 1.0);
  EXPECT_EQ(a.limitRounds, 0);
  EXPECT_DOUBLE_EQ(a.errorAfterPx, b.errorAfterPx);
  EXPECT_DOUBLE_EQ(a.widestLimitDegrees, refinePostureOptions().jointLimitDegrees);
}

TEST(PostureLimits, WidenedElbowsKeepTheSideTheyBendTo) {
  MS_REQUIRE_SHARED_DATA();
  // With more room and no hinge term, the bow's right elbow reaches the
  // call's arm by bending backwards through straight.
  EndCase c = makeEndCase("dataset-1_bow_childish_001", 56, 97, "dataset-1_call_normal_001", 29, 96, 150, 8);
  const int last = c.source.frameCount - 1;
  PostureOptions free = refinePostureOptions();
  free.hingeSide = 0;
  Clip hinged = c.source, unhinged = c.source;
  PostureReport h = adjustPosture(hinged, last, c.roles, c.sketch.closing, c.camera, refinePostureOptions());
  adjustPosture(unhinged, last, c.roles, c.sketch.closing, c.camera, free);
  const auto& arm = kLimbs[1];
  EXPECT_FALSE(bendsTheSameWay(c.source, unhinged, last, c.roles, arm[0], arm[1], arm[2]));
  EXPECT_TRUE(bendsTheSameWay(c.source, hinged, last, c.roles, arm[0], arm[1], arm[2]));
  EXPECT_LT(h.errorAfterPx, 3.0);
}
