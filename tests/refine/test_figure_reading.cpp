// Drawings as people make them: a figure in the artist's own proportions is
// read by its bones' directions and foreshortening against its T-pose
// (refine/posture.h FigureReading::Proportions), so refinement keeps a
// natural 3D pose and the feet on the floor instead of bending the body to
// meet drawn lengths.
#include <gtest/gtest.h>

#include <limits>

#include "../test_util.h"
#include "bench/artist_sketch.h"
#include "motion/bvh.h"
#include "refine/metrics.h"
#include "refine/refine.h"
#include "refine/saved_motion.h"
#include "sketch/figure_reading.h"
#include "sketch/layout_reading.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
Clip load(const std::string& name) {
  auto c = loadBvhClip(ms::test::sharedDataDir() + "/" + name + ".bvh");
  EXPECT_TRUE(c.ok());
  return c.ok() ? *c : Clip{};
}

// A sketch of `truth` as an artist of `style` draws it (exact, no noise),
// with lines on the root and the right ankle.
SketchDocument artistSketch(const Clip& truth, const JointRoles& roles, const bench::ArtistStyle& style,
                            SketchCamera& camera, double yaw,
                            const std::vector<SketchJoint>& lines = {SketchJoint::root, SketchJoint::r_ankle}) {
  camera = cameraForClip(truth, 0, yaw, 8, 1000.0);
  const Clip drawn = bench::withArtistProportions(truth, roles, style);
  return sketchFromClip(drawn, roles, camera, lines);
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Frames 40-99 of `walk` (`truth`) drawn as an artist of longer legs and torso draws them, 20 degrees round, lines
// on the root and the left wrist, with the hand's habits `h`.
SketchDocument walkDrawnWithHabits(const Clip& walk, const JointRoles& roles, const bench::DrawingHabits& h,
                                   Clip& truth, SketchCamera& camera) {
  truth = subClip(walk, 40, 99);
  bench::ArtistStyle style;
  style.legs = 1.2, style.torso = 1.1;
  SketchDocument sketch = artistSketch(truth, roles, style, camera, 20, {SketchJoint::root, SketchJoint::l_wrist});
  bench::applyDrawingHabits(sketch, h);
  return sketch;
}

// The mean angle (degrees) of `bones` (sketchBones() indices) of both end poses of `refined` against `truth`.
double endPoseBonesOff(const Clip& refined, const Clip& truth, const JointRoles& roles,
                       std::initializer_list<int> bones) {
  const int last = truth.frameCount - 1;
  const std::vector<double> a = bench::poseBoneAnglesDegrees(refined, 0, truth, 0, roles),
                            b = bench::poseBoneAnglesDegrees(refined, last, truth, last, roles);
  double sum = 0;
  for (int bone : bones) sum += a[size_t(bone)] + b[size_t(bone)];
  return sum / (2.0 * double(bones.size()));
}

// How far (cm) the refined motion's median lowest joint is from the performance's.
double lowestJointLift(const Clip& refined, const Clip& truth) {
  return std::abs(medianOf(bench::lowestJointHeights(refined)) - medianOf(bench::lowestJointHeights(truth)));
}
}  // namespace

TEST(FigureReading, ADrawnBoneIsItsDirectionAndForeshorteningAgainstTheTPose) {
  Figure tpose, posture;
  tpose.set(SketchJoint::l_hip, {100, 100});
  tpose.set(SketchJoint::l_knee, {100, 300});
  posture.set(SketchJoint::l_hip, {0, 0});
  posture.set(SketchJoint::l_knee, {60, 80});
  auto b = readDrawnBone(posture, tpose, SketchJoint::l_hip, SketchJoint::l_knee);
  ASSERT_TRUE(b.has_value());
  EXPECT_DOUBLE_EQ(b->foreshortening, 0.5);
  EXPECT_DOUBLE_EQ(b->direction.x, 0.6);
  EXPECT_DOUBLE_EQ(b->direction.y, 0.8);
  // A missing joint or a T-pose bone under a pixel: nothing to read.
  EXPECT_FALSE(readDrawnBone(posture, tpose, SketchJoint::l_knee, SketchJoint::l_ankle));
  tpose.set(SketchJoint::l_knee, {100, 100.5});
  EXPECT_FALSE(readDrawnBone(posture, tpose, SketchJoint::l_hip, SketchJoint::l_knee));
}

TEST(FigureReading, ATPoseTellsHowPreciselyItWasDrawn) {
  const Clip c = fixture::loaded("walk");  // our own (testsupport/fixture_clips.h)
  const JointRoles roles = *mapJointRoles(*c.skeleton);
  const Figure exact = frontalTPose(c, roles, 0, 2.5, {800, 500});
  const DrawingImprecision e = estimateImprecision(exact);
  EXPECT_LT(e.lengthSigma, 0.02);
  EXPECT_LT(e.jitterPx, 0.5);
  // A hand's noise shows, and more of it shows more.
  double sigma[2], jitter[2];
  for (int k = 0; k < 2; ++k) {
    double s = 0, j = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      Figure f = exact;
      std::mt19937 rng(seed);
      addFigureNoise(f, rng, k ? 0.15 : 0.05, k ? 8 : 2);
      const DrawingImprecision n = estimateImprecision(f);
      s += n.lengthSigma, j += n.jitterPx;
    }
    sigma[k] = s / 20, jitter[k] = j / 20;
  }
  EXPECT_GT(sigma[0], e.lengthSigma + 0.01);
  EXPECT_GT(sigma[1], sigma[0] * 1.8);
  EXPECT_GT(jitter[0], 0.8);
  EXPECT_GT(jitter[1], jitter[0] * 2.5);
  // No limbs at all: the defaults.
  EXPECT_DOUBLE_EQ(estimateImprecision(Figure{}).lengthSigma, DrawingImprecision{}.lengthSigma);
}

// A hand that splays the legs (an inverted V, bench/artist_sketch.h DrawingHabits) shows it in the T-pose: the
// splay is read against the T-pose's own arms, taken off every figure's legs about the hips as far as the
// figure shows its body frontally, and a T-pose drawn with its legs down (or within its own imprecision of
// down) reads as none.
TEST(FigureReading, ATPosesLegSplayIsReadAgainstItsArmsAndTakenOffTheLegs) {
  const Clip c = fixture::loaded("walk");
  const JointRoles roles = *mapJointRoles(*c.skeleton);
  const Figure straight = frontalTPose(c, roles, 0, 2.5, {800, 500});
  const DrawingImprecision exact{0, 0};
  EXPECT_FALSE(readLegSplay(straight, exact).any());
  // Turned as a whole on the canvas, it is still straight: the arms say where down is.
  Figure tilted = straight;
  for (int j = 0; j < kSketchJointCount; ++j) {
    if (!tilted.has(SketchJoint(j))) continue;
    const Vec2 v = tilted.at(SketchJoint(j)) - Vec2{800, 500};
    const double a = 10 * M_PI / 180;
    tilted.set(SketchJoint(j),
               Vec2{800 + std::cos(a) * v.x - std::sin(a) * v.y, 500 + std::sin(a) * v.x + std::cos(a) * v.y});
  }
  EXPECT_FALSE(readLegSplay(tilted, exact).any());
  // Legs splayed 20 degrees (the bench's habit): read as 20 less the tolerance, each leg away from the other.
  bench::DrawingHabits h;
  h.legSplayDegrees = 20;
  SketchDocument doc;
  doc.tpose = straight;
  doc.initial = doc.closing = straight;
  bench::applyDrawingHabits(doc, h);
  const LegSplay s = readLegSplay(doc.tpose, exact, 2 * M_PI / 180);
  EXPECT_NEAR(s.outwardRad[0] * 180 / M_PI, 18, 0.5);  // (the fixture's shoulders, not quite level)
  EXPECT_NEAR(s.outwardRad[1] * 180 / M_PI, 18, 0.5);
  // Within the drawing's imprecision it is none: 20 degrees of a 200 px leg is 70 px, a jitter of 30 px more.
  EXPECT_FALSE(readLegSplay(doc.tpose, DrawingImprecision{0, 30}, 2 * M_PI / 180).any());
  // Taken off, the legs are back to 2 degrees off down (the tolerance) and the other joints stay.
  const Figure back = withoutLegSplay(doc.initial, doc.tpose, s);
  for (auto [hip, ankle] :
       {std::pair{SketchJoint::l_hip, SketchJoint::l_ankle}, std::pair{SketchJoint::r_hip, SketchJoint::r_ankle}}) {
    const Vec2 leg = back.at(ankle) - back.at(hip);
    EXPECT_NEAR(std::abs(std::atan2(leg.x, leg.y)) * 180 / M_PI, 2, 0.5);
  }
  for (SketchJoint j : {SketchJoint::root, SketchJoint::l_hip, SketchJoint::neck, SketchJoint::r_wrist})
    EXPECT_EQ(back.at(j).x, doc.initial.at(j).x);
  // A side view shows no splay to take off; a straight T-pose changes nothing.
  Figure side = doc.initial;
  for (SketchJoint j : {SketchJoint::l_hip, SketchJoint::r_hip}) side.set(j, doc.initial.at(SketchJoint::root));
  for (SketchJoint j : {SketchJoint::l_shoulder, SketchJoint::r_shoulder})
    side.set(j, doc.initial.at(SketchJoint::neck));
  const Figure sideBack = withoutLegSplay(side, doc.tpose, s);
  EXPECT_EQ(sideBack.at(SketchJoint::l_ankle).x, side.at(SketchJoint::l_ankle).x);
  const SketchDocument none = withoutLegSplay(doc, readLegSplay(straight, exact));
  EXPECT_EQ(none.initial.at(SketchJoint::l_ankle).x, doc.initial.at(SketchJoint::l_ankle).x);
}

// The source segment is the performance drawn, so the honest refinement
// changes nearly nothing; drawn with long legs and a long torso, the
// positional reading bends and lifts the body to meet the drawn joints.
TEST(FigureReading, AnArtistsProportionsDoNotBendTheBody) {
  MS_REQUIRE_SHARED_DATA();
  const Clip walk = load("dataset-1_walk_normal_001");
  const JointRoles roles = *mapJointRoles(*walk.skeleton);
  const Clip truth = subClip(walk, 40, 99);
  bench::ArtistStyle style;
  style.legs = 1.4, style.torso = 1.25, style.hips = 1.2, style.head = 1.3;
  SketchCamera camera;
  const SketchDocument sketch = artistSketch(truth, roles, style, camera, 35);
  const std::vector<double> lowSource = bench::lowestJointHeights(truth);
  double pose[2], lift[2];
  int unmet = 0;
  for (int k = 0; k < 2; ++k) {
    RefineOptions o;
    o.posture.reading = k == 0 ? FigureReading::Proportions : FigureReading::Positions;
    auto r = refineSegment(truth, roles, sketch, camera, o);
    ASSERT_TRUE(r.ok()) << r.error().str();
    const int last = truth.frameCount - 1;
    pose[k] = 0.5 * (bench::poseAngleDegrees(r->clip, 0, truth, 0, roles) +
                     bench::poseAngleDegrees(r->clip, last, truth, last, roles));
    lift[k] = medianOf(bench::lowestJointHeights(r->clip)) - medianOf(lowSource);
    if (k == 0) {
      unmet = int(r->metrics.initialAgreement.unmet.size() + r->metrics.closingAgreement.unmet.size());
      EXPECT_EQ(r->camera.scale, camera.scale) << "the T-pose's scale, not grown";
      EXPECT_LT(r->metrics.initialAgreement.meanAngleDegrees, 2.0);
      EXPECT_LT(r->metrics.closingAgreement.meanAngleDegrees, 2.0);
    }
  }
  EXPECT_LT(pose[0], 3.0) << "read in proportions, the pose stays the one drawn";
  EXPECT_GT(pose[1], pose[0] + 3.0) << "the positional reading bends the body to meet the drawn lengths";
  EXPECT_LT(std::abs(lift[0]), 1.5) << "feet stay on the floor";
  EXPECT_LE(unmet, 2);
}

// A held-out walk drawn by a hand that splays the legs (22 degrees, in the T-pose and both postures alike,
// bench/artist_sketch.h DrawingHabits) and refined on its own performance: the splay the T-pose shows is the
// hand's, so the refined legs stay under the body, where reading the legs as drawn splays the 3D thighs.
TEST(FigureReading, AHandsLegSplayIsNotAPose) {
  MS_REQUIRE_SHARED_DATA();
  const Clip walk = load("dataset-1_walk_normal_001");
  const JointRoles roles = *mapJointRoles(*walk.skeleton);
  bench::DrawingHabits h;
  h.legSplayDegrees = 22;
  Clip truth;
  SketchCamera camera;
  const SketchDocument sketch = walkDrawnWithHabits(walk, roles, h, truth, camera);
  double legs[2];
  for (int k = 0; k < 2; ++k) {
    RefineOptions o;
    o.legSplayFromTpose = k == 0;
    auto r = refineSegment(truth, roles, sketch, camera, o);
    ASSERT_TRUE(r.ok()) << r.error().str();
    legs[k] = endPoseBonesOff(r->clip, truth, roles, {10, 11, 13, 14});  // thighs and shins
    if (k == 0) EXPECT_LT(lowestJointLift(r->clip, truth), 1.5) << "feet stay on the floor";
  }
  EXPECT_LT(legs[0], 4.0) << "the legs read under the body";
  EXPECT_GT(legs[1], legs[0] + 3.0) << "read as drawn, the legs splay in 3D";
}

// A hand that bunches the postures' hips at the root (bench/artist_sketch.h DrawingHabits, not in its T-pose):
// where a figure's shoulders show the body frontal, its hips narrower than the T-pose's are the hand's, read
// back out alike in both postures (the legs along); a side view says nothing, and a drawing without the habit
// (or within its own imprecision) reads as drawn.
TEST(FigureReading, ThePosturesNarrowedHipsAreTheHandsWhereTheShouldersShowTheBodyFrontal) {
  const Clip c = fixture::loaded("walk");
  const JointRoles roles = *mapJointRoles(*c.skeleton);
  SketchDocument doc;
  doc.tpose = doc.initial = doc.closing = frontalTPose(c, roles, 0, 2.5, {800, 500});
  const DrawingImprecision exact{0, 0};
  EXPECT_EQ(readPostureHipNarrowing(doc, exact), 1.0);
  bench::DrawingHabits h;
  h.postureHipSpread = 0.6;
  SketchDocument narrow = doc;
  bench::applyDrawingHabits(narrow, h);
  EXPECT_NEAR(readPostureHipNarrowing(narrow, exact), 1 / 0.6, 1e-9);
  const SketchDocument back = withoutPostureHipNarrowing(narrow, 1 / 0.6);
  for (SketchJoint j : {SketchJoint::l_hip, SketchJoint::r_ankle, SketchJoint::l_toe, SketchJoint::r_wrist}) {
    EXPECT_NEAR(back.initial.at(j).x, doc.initial.at(j).x, 1e-9) << sketchJointName(j);
    EXPECT_NEAR(back.closing.at(j).y, doc.closing.at(j).y, 1e-9) << sketchJointName(j);
  }
  EXPECT_EQ(back.tpose.at(SketchJoint::l_hip).x, narrow.tpose.at(SketchJoint::l_hip).x) << "the T-pose as drawn";
  // Only what lies beyond the drawing's imprecision: a jitter of 30 px, a large share of the spreads, leaves 0.6.
  EXPECT_EQ(readPostureHipNarrowing(narrow, DrawingImprecision{0, 30}), 1.0);
  // Shoulders drawn narrow too (the body turned): not the hand's.
  SketchDocument turned = narrow;
  for (Figure* f : {&turned.initial, &turned.closing})
    for (SketchJoint sh : {SketchJoint::l_shoulder, SketchJoint::r_shoulder})
      f->set(sh, f->at(SketchJoint::neck) + (f->at(sh) - f->at(SketchJoint::neck)) * 0.6);
  EXPECT_EQ(readPostureHipNarrowing(turned, exact), 1.0);
  // One posture frontal is enough; the drawing's q is its largest (the other counter-turned narrower still).
  SketchDocument one = narrow;
  for (SketchJoint sh : {SketchJoint::l_shoulder, SketchJoint::r_shoulder})
    one.closing.set(sh, one.closing.at(SketchJoint::neck));
  EXPECT_NEAR(readPostureHipNarrowing(one, exact), 1 / 0.6, 1e-9);
  const SketchDocument same = withoutItsPostureHipNarrowing(doc);
  EXPECT_EQ(same.initial.at(SketchJoint::l_ankle).x, doc.initial.at(SketchJoint::l_ankle).x);
}

// A hand that draws hanging arms longer than the T-pose's level ones (DrawingHabits): a bone past its
// T-pose length by more than the drawing's imprecision is the hand's, read back to that bound; bones within
// it, and the other limbs, stay as drawn.
TEST(FigureReading, ABoneDrawnLongerThanItsTPosesIsTheHands) {
  const Clip c = fixture::loaded("walk");
  const JointRoles roles = *mapJointRoles(*c.skeleton);
  const Figure tpose = frontalTPose(c, roles, 0, 2.5, {800, 500});
  Figure hanging = tpose;
  // The left arm hanging straight down, drawn 1.3 times as long; the right one level, as long as the T-pose's.
  using J = SketchJoint;
  const double upper = length(tpose.at(J::l_elbow) - tpose.at(J::l_shoulder)),
               fore = length(tpose.at(J::l_wrist) - tpose.at(J::l_elbow));
  hanging.set(J::l_elbow, tpose.at(J::l_shoulder) + Vec2{0, 1.3 * upper});
  hanging.set(J::l_wrist, hanging.at(J::l_elbow) + Vec2{0, 1.3 * fore});
  const DrawingImprecision imp{0.05, 2};
  const LimbLengthening l = readLimbLengthening(hanging, tpose, imp);
  const double boundUpper = 1 + std::sqrt(2.0) * 0.05 + 4 / upper;
  EXPECT_NEAR(l.factor[0][0], 1.3 / boundUpper, 1e-9);
  EXPECT_EQ(l.factor[1][0], 1.0);
  EXPECT_EQ(l.factor[2][1], 1.0);
  const Figure read = withoutLimbLengthening(hanging, l);
  EXPECT_NEAR(length(read.at(J::l_elbow) - read.at(J::l_shoulder)) / upper, boundUpper, 1e-9);
  EXPECT_NEAR(read.at(J::l_wrist).x, tpose.at(J::l_shoulder).x, 1e-9) << "each bone keeps its direction";
  EXPECT_EQ(read.at(J::r_wrist).x, hanging.at(J::r_wrist).x);
  // Within the imprecision: as drawn.
  EXPECT_FALSE(readLimbLengthening(hanging, tpose, DrawingImprecision{0.3, 2}).any());
  EXPECT_FALSE(readLimbLengthening(tpose, tpose, DrawingImprecision{0, 0}).any());
}

// A held-out walk drawn by a hand that bunches the postures' hips at the root (0.6 of their spread, not in the
// T-pose; bench/artist_sketch.h DrawingHabits), seen nearly from the front, refined on its own performance:
// the shoulders say the body has not turned, so the narrow hips are the hand's and the refined pelvis stays as
// the performance holds it, where reading the hips as drawn turns it.
TEST(FigureReading, AHandsNarrowPostureHipsAreNotATurnedPelvis) {
  MS_REQUIRE_SHARED_DATA();
  const Clip walk = load("dataset-1_walk_normal_001");
  const JointRoles roles = *mapJointRoles(*walk.skeleton);
  bench::DrawingHabits h;
  h.postureHipSpread = 0.6;
  Clip truth;
  SketchCamera camera;
  const SketchDocument sketch = walkDrawnWithHabits(walk, roles, h, truth, camera);
  double hips[2], unmet[2];
  for (int k = 0; k < 2; ++k) {
    RefineOptions o;
    o.postureHipsFromShoulders = k == 0;
    auto r = refineSegment(truth, roles, sketch, camera, o);
    ASSERT_TRUE(r.ok()) << r.error().str();
    hips[k] = endPoseBonesOff(r->clip, truth, roles, {9, 10, 12, 13});  // root-hips and thighs
    unmet[k] = 0;
    for (const FigureAgreement* g : {&r->metrics.initialAgreement, &r->metrics.closingAgreement})
      for (const std::string& u : g->unmet) unmet[k] += u == "root-l_hip" || u == "root-r_hip";
    if (k == 0) EXPECT_LT(lowestJointLift(r->clip, truth), 1.5) << "feet stay on the floor";
  }
  EXPECT_LT(hips[0], 3.0) << "the pelvis as performed";
  EXPECT_GT(hips[1], hips[0] + 2.0) << "read as drawn, the pelvis turns";
  EXPECT_LT(unmet[0], unmet[1]) << "the root-hip bones met where they are read as the hand's";
}

// Drawn in the skeleton's own proportions, exactly, a figure is met to the
// pixel as before.
TEST(FigureReading, AnExactProjectionIsStillMetToThePixel) {
  MS_REQUIRE_SHARED_DATA();
  const Clip walk = load("dataset-1_walk_normal_001");
  const JointRoles roles = *mapJointRoles(*walk.skeleton);
  const Clip truth = subClip(walk, 40, 99);
  const Clip source = perturbJoints(truth, roles, {SketchJoint::l_wrist, SketchJoint::r_knee}, 12);
  SketchCamera camera;
  const SketchDocument sketch = artistSketch(truth, roles, bench::ArtistStyle{}, camera, 120);
  auto r = refineSegment(source, roles, sketch, camera, RefineOptions{});
  ASSERT_TRUE(r.ok()) << r.error().str();
  EXPECT_LT(r->metrics.initialErrorPx, 3.0);
  EXPECT_LT(r->metrics.closingErrorPx, 3.0);
  EXPECT_TRUE(r->metrics.initialAgreement.unmet.empty());
}

namespace ms {
namespace {
TEST(RefineOptionsValidation, ABadFieldIsNamedAndTheDefaultsPass) {
  EXPECT_FALSE(validateRefineOptions(RefineOptions{}).has_value());
  RefineOptions o;
  o.splineSpacingFrames = 0;
  auto e = validateRefineOptions(o);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "options.splineSpacingFrames");
  o = {};
  o.posture.prior = -1;
  e = validateRefineOptions(o);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "options.posture.prior");
  o = {};
  o.weights.velocity = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(validateRefineOptions(o).has_value());
  EXPECT_EQ(validateRefineOptions(o)->field, "options.weights.velocity");
}
}  // namespace
}  // namespace ms

// A bow drawn as people often draw a motion in place: the closing figure
// beside the first, not over it, no root line. Read as the page's layout
// (RefineOptions::closingLaidOut, what retrieval found: sketch/layout_reading.h),
// the body bows where it stands; read as placed, it slides toward the figure.
TEST(FigureReading, AClosingFigureLaidOutBesideAMotionInPlaceDoesNotSlideTheBody) {
  MS_REQUIRE_SHARED_DATA();
  const Clip bow = load("dataset-1_bow_normal_001");
  const JointRoles roles = *mapJointRoles(*bow.skeleton);
  const Clip truth = subClip(bow, 20, 100);
  const SketchCamera camera = cameraForClip(truth, 0, 60, 8, 1000.0);
  SketchDocument sketch = sketchFromClip(truth, roles, camera, {SketchJoint::l_wrist, SketchJoint::r_wrist});
  const double h = tposeFigureHeight(sketch.tpose);
  const Vec2 beside{0.6 * h, 0};
  moveClosingFigure(sketch, beside);
  const int root = roles[SketchJoint::root], last = truth.frameCount - 1;
  auto travel = [&](const Clip& c) { return rootTravel(c, root); };
  RefineOptions laidOut, placed;
  laidOut.closingLaidOut = true;
  auto r = refineSegment(truth, roles, sketch, camera, laidOut);
  auto slid = refineSegment(truth, roles, sketch, camera, placed);
  ASSERT_TRUE(r.ok() && slid.ok());
  ASSERT_TRUE(r->laidOutBy.has_value());
  EXPECT_FALSE(slid->laidOutBy.has_value());
  EXPECT_NEAR(r->laidOutBy->x, beside.x, 0.05 * h);
  // The figures' distance, read as travel, is 0.6 of the body's height (about a metre).
  EXPECT_LT(length(travel(r->clip) - travel(truth)), 5.0) << "cm of root travel added";
  EXPECT_GT(length(travel(slid->clip) - travel(truth)), 30.0) << "read as placed, the body goes to the figure";
  EXPECT_LT(r->metrics.closingAgreement.meanAngleDegrees, 3.0) << "the closing figure is met where it stands";
  EXPECT_LT(r->metrics.closingErrorPx, 0.05 * h);
  EXPECT_LT(bench::poseAngleDegrees(r->clip, last, truth, last, roles), 3.0);
  // measureRefinement with the same options reads the drawing the same way,
  // and so does the motion saved with the sketch, restored under any options.
  const RefineMetrics m = measureRefinement(truth, r->clip, roles, sketch, r->camera, laidOut);
  EXPECT_NEAR(m.closingErrorPx, r->metrics.closingErrorPx, 1e-6);
  const SavedMotion saved = savedMotionOf("dataset-1_bow_normal_001", 20, 100, camera, 0, 7, *r, nullptr, &truth);
  EXPECT_TRUE(saved.closingLaidOut);
  auto restored = restoreSavedMotion(saved, truth, roles, sketch, placed);
  ASSERT_TRUE(restored.ok()) << restored.error().str();
  EXPECT_TRUE(restored->laidOutBy.has_value());
  EXPECT_NEAR(restored->metrics.closingErrorPx, r->metrics.closingErrorPx, 1e-6);
}

// Retrieval fits its camera to the drawn joints' positions, which the
// artist's proportions move, and its view elevation came out 5-12 degrees
// off on drawings of walks (bench/RESULTS.md, "the view's elevation from the
// drawn bones"). The body seen from the wrong height does not look like the
// drawing; posture adjustment tilted the pelvis and bent the knees to make
// it look so. Read in proportions, the view takes the elevation the drawn
// bones show, one for both figures, and the pose stays the one drawn.
TEST(FigureReading, AViewElevationOffIsTheViewsNotTheBodys) {
  MS_REQUIRE_SHARED_DATA();
  const Clip walk = load("dataset-1_walk_masculinity_002");
  const JointRoles roles = *mapJointRoles(*walk.skeleton);
  const Clip truth = subClip(walk, 60, 119);
  bench::ArtistStyle style;
  style.legs = 1.44, style.torso = 1.2, style.head = 1.4, style.hips = 0.93, style.shoulders = 1.1;
  SketchCamera drawnFrom;
  SketchDocument sketch =
      artistSketch(truth, roles, style, drawnFrom, 300, {SketchJoint::l_ankle, SketchJoint::r_ankle});
  std::mt19937 rng(7);
  for (Figure* f : {&sketch.tpose, &sketch.initial, &sketch.closing}) addFigureNoise(*f, rng, 0.04, 2);
  SketchCamera given = drawnFrom;  // as retrieval gives it: 10 degrees too low
  given.rotation = normalized(axisAngle({1, 0, 0}, -10 * M_PI / 180) * drawnFrom.rotation);
  const int last = truth.frameCount - 1;
  double pose[2], turn[2];
  for (int k = 0; k < 2; ++k) {
    RefineOptions o;
    o.elevationFromBones = k == 0;
    auto r = refineSegment(truth, roles, sketch, given, o);
    ASSERT_TRUE(r.ok()) << r.error().str();
    ASSERT_EQ(r->reading, FigureReading::Proportions);
    pose[k] = 0.5 * (bench::poseAngleDegrees(r->clip, 0, truth, 0, roles) +
                     bench::poseAngleDegrees(r->clip, last, truth, last, roles));
    turn[k] = angle(conjugate(given.rotation) * r->camera.rotation) * 180 / M_PI;
  }
  EXPECT_NEAR(turn[0], 10, 4) << "the view turned back toward the one drawn from";
  EXPECT_EQ(turn[1], 0);
  EXPECT_LT(pose[0], 3.0) << "the retrieved pose is the true one: it stays";
  EXPECT_GT(pose[1], pose[0] + 3.0) << "under the view as given, the body was tilted to look like the drawing";
}
