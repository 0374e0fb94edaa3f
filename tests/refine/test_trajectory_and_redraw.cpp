// Arc-length correspondence, overdrawing a line, blending end changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip.h"
#include "motion/forward_kinematics.h"
#include "refine/blend.h"
#include "refine/metrics.h"
#include "refine/redraw.h"
#include "refine/trajectory.h"

using namespace ms;

namespace {
std::vector<InkPoint> line(std::vector<Vec2> pts) {
  std::vector<InkPoint> out;
  for (Vec2 p : pts) out.push_back({p.x, p.y, 0, 1});
  return out;
}
}  // namespace

TEST(Trajectory, ArcFractionsAreNormalisedAndMonotone) {
  std::vector<Vec2> p = {{0, 0}, {3, 4}, {3, 4}, {6, 8}};
  auto u = arcFractions(p);
  EXPECT_DOUBLE_EQ(u.front(), 0);
  EXPECT_DOUBLE_EQ(u[1], 0.5);
  EXPECT_DOUBLE_EQ(u[2], 0.5);
  EXPECT_DOUBLE_EQ(u.back(), 1);
  EXPECT_EQ(arcFractions({{1, 1}, {1, 1}}), (std::vector<double>{0, 0}));
}

TEST(Trajectory, PointAtArcFractionInterpolatesAndClamps) {
  std::vector<Vec2> l = {{0, 0}, {10, 0}, {10, 10}};
  auto u = arcFractions(l);
  Vec2 a = pointAtArcFraction(l, u, 0.25), b = pointAtArcFraction(l, u, 0.75);
  EXPECT_NEAR(a.x, 5, 1e-12);
  EXPECT_NEAR(b.y, 5, 1e-12);
  EXPECT_NEAR(pointAtArcFraction(l, u, -1).x, 0, 1e-12);
  EXPECT_NEAR(pointAtArcFraction(l, u, 2).y, 10, 1e-12);
}

TEST(Trajectory, CorrespondenceKeepsThePathsTimingAndOrientsTheLine) {
  // Path moves slowly then fast along x; the drawn line is the same segment
  // drawn backwards and shifted down by 7 px.
  std::vector<Vec2> path = {{0, 0}, {1, 0}, {2, 0}, {10, 0}};
  std::vector<Vec2> drawn = {{10, 7}, {0, 7}};
  auto m = correspondingPoints(path, drawn);
  ASSERT_EQ(m.size(), 4u);
  for (size_t f = 0; f < 4; ++f) {
    EXPECT_NEAR(m[f].x, path[f].x, 1e-9);
    EXPECT_NEAR(m[f].y, 7, 1e-9);
  }
}

TEST(Redraw, OverdrawReplacesTheSpanBetweenLeavingAndRejoining) {
  auto old = line({{0, 0}, {10, 0}, {20, 0}, {30, 0}, {40, 0}});
  auto stroke = line({{11, 1}, {20, 30}, {29, -1}});
  auto out = overdrawLine(old, stroke, 5);
  ASSERT_EQ(out.size(), 1u + 3u + 1u);
  EXPECT_EQ(out[0].x, 0);
  EXPECT_EQ(out[2].y, 30);
  EXPECT_EQ(out[4].x, 40);
}

TEST(Redraw, OverdrawAgainstTheLineDirectionIsReversed) {
  auto old = line({{0, 0}, {10, 0}, {20, 0}, {30, 0}});
  auto out = overdrawLine(old, line({{21, 0}, {15, 20}, {9, 0}}), 5);
  ASSERT_EQ(out.size(), 1u + 3u + 1u);
  EXPECT_EQ(out[1].x, 9);
  EXPECT_EQ(out[3].x, 21);
}

TEST(Redraw, StrokeFarFromTheLineReplacesItWhole) {
  auto old = line({{0, 0}, {10, 0}, {20, 0}});
  auto stroke = line({{0, 100}, {20, 100}});
  auto out = overdrawLine(old, stroke, 5);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].y, 100);
}

namespace {
// A straight line x = 0..100 px, one point per px, and a timing of 21
// frames crossing it at 5 px per frame.
std::vector<InkPoint> straightLine() {
  std::vector<Vec2> pts;
  for (int x = 0; x <= 100; ++x) pts.push_back({double(x), 0});
  return line(pts);
}
LineTime evenTiming() {
  LineTime t;
  for (int f = 0; f <= 20; ++f) t.arc.push_back(5.0 * f);
  return t;
}
// The straight line with its points 40..60 replaced by a detour up to
// `height` px and back (overdrawLine's result), and that detour's length.
std::vector<InkPoint> withDetour(double height, double& detourLength) {
  std::vector<Vec2> detour;
  for (int y = 0; y <= int(height); ++y) detour.push_back({40, double(y)});
  for (int x = 41; x <= 59; ++x) detour.push_back({double(x), height});
  for (int y = int(height); y >= 0; --y) detour.push_back({60, double(y)});
  detourLength = 2 * height + 20;
  const auto old = straightLine();
  return overdrawLine(old, line(detour), 1.0);
}
}  // namespace

TEST(Redraw, AnOverdrawKeepsTheTimingOfTheLineItLeftAlone) {
  const auto old = straightLine();
  const LineTime t = evenTiming();
  // Unchanged: the timing as it was, bit for bit.
  LineTime same = carryLineTime(old, t, old);
  EXPECT_EQ(same.arc, t.arc);
  // A detour 5 px high over x = 40..60 (length 30 instead of 20).
  double detour = 0;
  const auto edited = withDetour(5, detour);
  ASSERT_EQ(edited.size(), 40u + (6 + 19 + 6) + 40u);
  const LineTime c = carryLineTime(old, t, edited);
  ASSERT_EQ(c.arc.size(), t.arc.size());
  EXPECT_FALSE(c.fromLast);
  // The detour leaves the line at x = 40 and rejoins it at x = 60. Frames
  // 0..8 (x <= 40) lie on the kept start: unchanged. Frames 12..20 (x >= 60)
  // on the kept end: moved along by the 10 px the detour adds. Frames 9..11
  // lay on the replaced part: timed anew.
  const double shift = 40 + detour - 60;
  ASSERT_EQ(shift, 10);
  for (int f = 0; f <= 8; ++f) EXPECT_EQ(c.arc[f], t.arc[f]) << f;
  for (int f = 9; f <= 11; ++f) EXPECT_TRUE(std::isnan(c.arc[f])) << f;
  for (int f = 12; f <= 20; ++f) EXPECT_NEAR(c.arc[f], t.arc[f] + shift, 1e-9) << f;
  // The same measured from the line's last point (a line oriented backwards:
  // frame 0 at x = 100).
  LineTime back;
  for (int f = 0; f <= 20; ++f) back.arc.push_back(5.0 * f);
  back.fromLast = true;
  const LineTime cb = carryLineTime(old, back, edited);
  ASSERT_EQ(cb.arc.size(), back.arc.size());
  EXPECT_TRUE(cb.fromLast);
  for (int f = 0; f <= 8; ++f) EXPECT_EQ(cb.arc[f], back.arc[f]) << f;  // x >= 60, measured from x = 100
  for (int f = 9; f <= 11; ++f) EXPECT_TRUE(std::isnan(cb.arc[f])) << f;
  for (int f = 12; f <= 20; ++f) EXPECT_NEAR(cb.arc[f], back.arc[f] + shift, 1e-9) << f;
}

TEST(Redraw, ThePaceEasesIntoTheRetimedPart) {
  // The 5 px detour of the test above, with two frames of ease: frames 7..13
  // are timed anew instead of 9..11; the rest is kept as without it.
  const auto old = straightLine();
  const LineTime t = evenTiming();
  double detour = 0;
  const auto edited = withDetour(5, detour);
  const LineTime plain = carryLineTime(old, t, edited), eased = carryLineTime(old, t, edited, 2);
  ASSERT_EQ(eased.arc.size(), t.arc.size());
  for (int f = 0; f <= 20; ++f) {
    if (f >= 7 && f <= 13) EXPECT_TRUE(std::isnan(eased.arc[f])) << f;
    else EXPECT_EQ(eased.arc[f], plain.arc[f]) << f;
  }
  // Near the line's ends the ease stops at the first and last frames.
  double longDetour = 0;
  const LineTime all = carryLineTime(old, t, withDetour(60, longDetour), 2);
  EXPECT_EQ(all.arc.front(), 0.0);
  EXPECT_NEAR(all.arc.back(), t.arc.back() + longDetour - 20, 1e-9);
  // An unchanged line keeps its timing, eased or not.
  EXPECT_EQ(carryLineTime(old, t, old, 2).arc, t.arc);
}

TEST(Redraw, ALongerDetourTakesTimeFromTheFramesBesideIt) {
  const auto old = straightLine();
  const LineTime t = evenTiming();
  // 20 px high: 60 px where there were 20. Frames 8..12 crossed 20 px (x 40
  // to 60) and would now cross 60, three times as fast. Two kept frames on
  // either side are timed anew too: frames 6..14 cross 80 px where they
  // crossed 40.
  double detour = 0;
  const LineTime c = carryLineTime(old, t, withDetour(20, detour));
  ASSERT_EQ(c.arc.size(), t.arc.size());
  for (int f = 0; f <= 20; ++f) EXPECT_EQ(std::isnan(c.arc[f]), f >= 7 && f <= 13) << f;
  // A detour as long as the whole line: every frame is timed anew but the ends.
  const LineTime all = carryLineTime(old, t, withDetour(60, detour));
  ASSERT_EQ(all.arc.size(), t.arc.size());
  EXPECT_EQ(all.arc.front(), 0.0);
  for (int f = 1; f < 20; ++f) EXPECT_TRUE(std::isnan(all.arc[f])) << f;
}

TEST(Redraw, ALineRedrawnWholeOrOnAnotherJointKeepsNoTiming) {
  const auto old = straightLine();
  const LineTime t = evenTiming();
  EXPECT_TRUE(carryLineTime(old, t, line({{0, 50}, {100, 50}})).arc.empty());
  SketchDocument a, b;
  a.trajectories.resize(2);
  a.trajectories[0].joint = SketchJoint::r_wrist, a.trajectories[1].joint = SketchJoint::l_ankle;
  a.trajectories[0].points = a.trajectories[1].points = old;
  b = a;
  b.trajectories[1].joint = SketchJoint::r_ankle;
  b.trajectories.push_back(a.trajectories[0]);
  b.trajectories.back().joint = SketchJoint::head;
  const LineTimes carried = carryLineTimes(a, {t, t}, b);
  ASSERT_EQ(carried.size(), 3u);
  EXPECT_EQ(carried[0].arc, t.arc);
  EXPECT_TRUE(carried[1].arc.empty()) << "another joint";
  EXPECT_TRUE(carried[2].arc.empty()) << "a new line";
}

TEST(Blend, EndsAreTheNewPosesAndTheMiddleIsBetween) {
  auto s = std::make_shared<Skeleton>();
  Joint root;
  root.name = "root";
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                   Channel::Xrotation, Channel::Yrotation};
  s->joints.push_back(root);
  Joint child;
  child.name = "child";
  child.parent = 0;
  child.offset = {0, 10, 0};
  s->joints.push_back(child);
  Clip src = restClip(s, 11, 1.0 / 30);
  KeyPose first = keyPoseAt(src, 0), last = keyPoseAt(src, 10);
  first.rotations[1] = axisAngle({0, 0, 1}, 0.8);
  last.translations[0] = {5, 0, 0};
  Clip out = blendToEndPoses(src, first, last);
  EXPECT_NEAR(angle(conjugate(out.rotation(0, 1)) * first.rotations[1]), 0, 1e-9);
  EXPECT_NEAR(out.translation(10, 0).x, 5, 1e-9);
  EXPECT_NEAR(out.translation(0, 0).x, 0, 1e-9);
  // Halfway both changes are half applied (smoothstep(0.5) = 0.5).
  EXPECT_NEAR(angle(out.rotation(5, 1)), 0.4, 1e-9);
  EXPECT_NEAR(out.translation(5, 0).x, 2.5, 1e-9);
  for (int f = 1; f < 11; ++f) EXPECT_GE(out.translation(f, 0).x, out.translation(f - 1, 0).x);
}

TEST(Trajectory, LineIsOrientedByTheEndFiguresNotBySourcePathNearness) {
  // A punch: the wrist goes out and comes back near where it started. The
  // source path starts nearer the drawn line's last point, but the initial
  // figure's wrist is at the first: the line must not be matched backwards.
  SketchDocument doc;
  Trajectory t;
  t.joint = SketchJoint::r_wrist;
  t.points = line({{0, 0}, {100, 0}, {8, 0}});
  doc.initial.set(SketchJoint::r_wrist, {1, 1});
  doc.closing.set(SketchJoint::r_wrist, {9, 2});
  std::vector<Vec2> source = {{7, 3}, {60, 3}, {6, 3}};
  EXPECT_EQ(correspondingPoints(source, strokePolyline(t.points)).front().x, 8);  // by nearness: backwards
  std::vector<Vec2> oriented = orientedSketchLine(t, doc, source);
  EXPECT_EQ(oriented.front().x, 0);
  EXPECT_EQ(matchByArcFraction(source, oriented).front().x, 0);
  EXPECT_NEAR(matchByArcFraction(source, oriented).back().x, 8, 1e-9);

  // Drawn the other way round: reversed to start at the initial figure.
  std::reverse(t.points.begin(), t.points.end());
  EXPECT_EQ(orientedSketchLine(t, doc, source).front().x, 0);
  // Only the closing figure has the joint: it decides alone.
  SketchDocument closingOnly;
  closingOnly.closing.set(SketchJoint::r_wrist, {1, 1});
  EXPECT_EQ(orientedSketchLine(t, closingOnly, source).back().x, 0);
  // Neither figure: the end nearer the source path's frame 0 comes first.
  EXPECT_EQ(orientedSketchLine(t, SketchDocument{}, source).front().x, 8);
}

TEST(Blend, BothSpacesEndAtTheNewPosesAndCharacterKeepsAnUnchangedChildsRotation) {
  // A chain root - upper - lower - tip with a moving source; the new end poses
  // turn `upper` only (its local rotation), so under Character (here without
  // roles: the world's frame) `lower` changes exactly as `upper` does and
  // keeps its source rotation throughout.
  auto s = std::make_shared<Skeleton>();
  auto add = [&](const char* name, int parent, Vec3 offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    if (parent < 0) j.channels.insert(j.channels.begin(), {Channel::Xposition, Channel::Yposition, Channel::Zposition});
    s->joints.push_back(j);
  };
  add("root", -1, {0, 0, 0});
  add("upper", 0, {0, 10, 0});
  add("lower", 1, {0, 10, 0});
  add("tip", 2, {0, 10, 0});
  Clip src = restClip(s, 21, 1.0 / 30);
  for (int f = 0; f < 21; ++f)
    for (int j = 0; j < 4; ++j)
      src.rotation(f, j) = axisAngle(normalized(Vec3{0.3 * j + 0.1, 1.0, 0.2 * f}), 0.05 * f + 0.2 * j);
  KeyPose first = keyPoseAt(src, 0), last = keyPoseAt(src, 20);
  first.rotations[1] = normalized(first.rotations[1] * axisAngle({0, 0, 1}, 0.7));
  last.rotations[1] = normalized(last.rotations[1] * axisAngle({1, 0, 0}, -0.5));
  last.rotations[0] = normalized(axisAngle({0, 1, 0}, 0.4) * last.rotations[0]);
  for (BlendSpace space : {BlendSpace::Character, BlendSpace::Local}) {
    SCOPED_TRACE(blendSpaceName(space));
    Clip out = blendToEndPoses(src, first, last, space);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(angle(conjugate(out.rotation(0, j)) * first.rotations[j]), 0, 1e-9);
      EXPECT_NEAR(angle(conjugate(out.rotation(20, j)) * last.rotations[j]), 0, 1e-9);
    }
    for (int f = 1; f < 20; ++f) {
      // Unchanged joints below a changed one: their own rotation is the source's.
      // (1e-6: the angle of a near-identity quaternion, by acos, rounds to ~1e-8.)
      EXPECT_NEAR(angle(conjugate(out.rotation(f, 2)) * src.rotation(f, 2)), 0, 1e-6) << f;
      EXPECT_NEAR(angle(conjugate(out.rotation(f, 3)) * src.rotation(f, 3)), 0, 1e-6) << f;
      // The changed one moves smoothly between its two end changes.
      EXPECT_GT(angle(conjugate(out.rotation(f, 1)) * src.rotation(f, 1)), 0.01) << f;
    }
  }
  EXPECT_TRUE(blendSpaceFromName("character") && blendSpaceFromName("local"));
  EXPECT_EQ(blendSpaceFromName("world").error().field, "blend");
}

TEST(Blend, AChangeStaysWithTheBodyAsItTurns) {
  MS_REQUIRE_SHARED_DATA();
  // A walk turned progressively by 90 degrees about the vertical, its right
  // upper arm turned 40 degrees the same way (on its own rotation) at both
  // ends: in between, the arm stays turned about 40 degrees relative to the
  // pelvis. In the world's frame (no roles) the two ends' changes have axes
  // 90 degrees apart, and mid-way the change is smaller and about another axis.
  auto clip = loadBvhClip(ms::test::sharedDataDir() + "/dataset-1_walk_normal_001.bvh");
  ASSERT_TRUE(clip) << clip.error().str();
  auto roles = mapJointRoles(*clip->skeleton);
  ASSERT_TRUE(roles) << roles.error().str();
  Clip src = subClip(*clip, 20, 79);
  const int n = src.frameCount, hips = (*roles)[SketchJoint::root], arm = clip->skeleton->find("UpperArm_R");
  ASSERT_GE(arm, 0);
  for (int f = 0; f < n; ++f)
    src.rotation(f, hips) = normalized(axisAngle({0, 1, 0}, M_PI / 2 * f / (n - 1)) * src.rotation(f, hips));
  const Quat raise = axisAngle({0, 0, 1}, 40 * M_PI / 180);
  KeyPose first = keyPoseAt(src, 0), last = keyPoseAt(src, n - 1);
  first.rotations[arm] = normalized(first.rotations[arm] * raise);
  last.rotations[arm] = normalized(last.rotations[arm] * raise);
  // The arm's change relative to the pelvis at frame f, degrees.
  auto change = [&](const Clip& c, int f) {
    const std::vector<Quat> a = frameRotations(src, f), b = frameRotations(c, f);
    return angle(conjugate(conjugate(a[hips]) * a[arm]) * (conjugate(b[hips]) * b[arm])) * 180 / M_PI;
  };
  const Clip character = blendToEndPoses(src, first, last, BlendSpace::Character, &*roles);
  const Clip local = blendToEndPoses(src, first, last, BlendSpace::Local, &*roles);
  const Clip world = blendToEndPoses(src, first, last, BlendSpace::Character, nullptr);
  for (int f : {0, n / 4, n / 2, 3 * n / 4, n - 1}) {
    // Measured 37.9-40: the arm swings, so the same change on its own
    // rotation at both ends is two slightly different changes in the body's
    // frame, and between them the blend is a little smaller.
    EXPECT_NEAR(change(character, f), 40, 3) << f;
    EXPECT_NEAR(change(local, f), 40, 1e-6) << f;
  }
  EXPECT_LT(change(world, n / 2), 30);  // measured 23.4
}

TEST(Blend, TheCharacterFrameAddsLessJitterToCapturedMotion) {
  MS_REQUIRE_SHARED_DATA();
  // The same end changes (an arm raised, a forearm and a knee bent, the back
  // turned) blended through segments of captured clips: in the body's
  // heading frame the captured wobble keeps moving the limbs as it did, so
  // the blend adds less of it than the local blend does (measured: 1.5%
  // against 23% of the source's jitter, mean over 8 segments).
  double added[2] = {0, 0};
  int segments = 0;
  for (const char* name : {"dataset-1_walk_normal_001", "dataset-1_bye_normal_001", "dataset-1_punch_normal_001",
                           "dataset-1_bow_active_001", "dataset-1_dash_normal_001", "dataset-1_byebye_happy_001"}) {
    auto clip = loadBvhClip(ms::test::sharedDataDir() + "/" + name + ".bvh");
    ASSERT_TRUE(clip) << clip.error().str();
    const Skeleton& s = *clip->skeleton;
    auto roles = mapJointRoles(s);
    ASSERT_TRUE(roles) << roles.error().str();
    for (int start : {10, 70}) {
      const int n = 60;
      if (start + n > clip->frameCount) continue;
      Clip seg = subClip(*clip, start, start + n - 1);
      KeyPose first = keyPoseAt(seg, 0), last = keyPoseAt(seg, n - 1);
      auto turn = [&](KeyPose& k, const char* joint, Vec3 axis, double radians) {
        const int j = s.find(joint);
        ASSERT_GE(j, 0) << joint;
        k.rotations[j] = normalized(k.rotations[j] * axisAngle(normalized(axis), radians));
      };
      turn(first, "UpperArm_R", {0, 0, 1}, 0.6);
      turn(first, "LowerArm_L", {0, 1, 0}, -0.5);
      turn(first, "LowerLeg_R", {1, 0, 0}, 0.4);
      turn(last, "UpperArm_R", {1, 0, 1}, -0.5);
      turn(last, "Spine", {0, 1, 0}, 0.3);
      turn(last, "LowerLeg_L", {1, 0, 0}, 0.5);
      const double source = jitter(seg);
      ASSERT_GT(source, 0);
      for (BlendSpace space : {BlendSpace::Character, BlendSpace::Local}) {
        const double ratio = jitter(blendToEndPoses(seg, first, last, space, &*roles)) / source;
        added[space == BlendSpace::Local] += ratio - 1;
        std::printf("%s %d %s: jitter %.3fx the source's\n", name, start, blendSpaceName(space), ratio);
      }
      ++segments;
    }
  }
  ASSERT_GE(segments, 8);
  const double character = added[0] / segments, local = added[1] / segments;
  std::printf("added jitter, mean over %d segments: character %.3f, local %.3f of the source's\n", segments, character,
              local);
  EXPECT_LT(character, 0.5 * local);
}
