// The drawn feet (ankle -> toe) in the default method's figure distance
// (sketch_retrieval.h ScoreTerms::feet): a walk drawn along the line of
// sight (from in front or behind) has a stick figure that a walk-back, or a
// run, seen the other way round nearly repeats (front and back views differ
// by the knees, and a mirrored clip takes the left-right swap); the feet,
// pointing at the camera or away, tell them apart. A sketch without toes
// reads as without the term.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/artist_sketch.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "recon/pelvis_plane.h"
#include "retrieval/posture_distance.h"
#include "retrieval/sketch_retrieval.h"
#include "sketch/figure_reading.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"
#include "testsupport/refine_sketch.h"

using namespace ms;

TEST(FeetTerm, FootCostIsTheDifferenceUnderTheJitter) {
  // (0, 8) px apart with 8 px per joint: 64 / (4 * 64) = 0.25.
  EXPECT_NEAR(footCost({10, 0}, {10, 8}, 8, 100), 0.25, 1e-12);
  EXPECT_EQ(footCost({3, -4}, {3, -4}, 8, 100), 0);
  // Capped: a foot drawn the wrong way costs at most the cap.
  EXPECT_EQ(footCost({80, 0}, {-80, 0}, 8, 12), 12);
  // Foreshortened: two short feet pointing opposite ways cost less than two long ones turned by 30 degrees.
  const double shortOpposite = footCost({0, 6}, {0, -6}, 8, 100);
  const double longTurned = footCost({80, 0}, {80 * std::cos(0.52), 80 * std::sin(0.52)}, 8, 100);
  EXPECT_LT(shortOpposite, longTurned);
}

namespace {

// The angle (degrees) between the line of sight and the body's pelvis normal at the drawing's first frame,
// front or back: 0 when the body faces the camera or turns its back on it.
double offLineOfSight(const bench::Drawing& d, const JointRoles& roles) {
  const std::vector<Vec3> P = framePositions(d.truth, 0);
  const Vec3 n = pelvisNormal(P[roles[SketchJoint::spine]], P[roles[SketchJoint::l_hip]], P[roles[SketchJoint::r_hip]]);
  const Vec3 v = rotate(cameraForClip(d.truth, 0, d.yawDegrees, d.elevationDegrees, 1000.0).rotation, n);
  return std::atan2(std::abs(v.x), std::abs(v.z)) * 180 / M_PI;
}

// An exact sketch of frames 10-70 of the shared library's walk_musical_002, 20 degrees round, a root line.
SketchDocument musicalWalkSketch(const test::SharedLibrary& sh) {
  const Clip* walk = nullptr;
  for (const Clip& c : sh.clips)
    if (c.name == "dataset-1_walk_musical_002") walk = &c;
  EXPECT_NE(walk, nullptr);
  if (!walk) return {};
  const Clip seg = subClip(*walk, 10, 70);
  return sketchFromClip(seg, sh.roles, cameraForClip(seg, 0, 20, 10, 1000.0), {SketchJoint::root});
}

// The same results, in the same order, with the same scores.
void expectSameResults(const std::vector<RetrievalResult>& a, const std::vector<RetrievalResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].clip, b[k].clip);
    EXPECT_EQ(a[k].startFrame, b[k].startFrame);
    EXPECT_EQ(a[k].score, b[k].score);
  }
}

}  // namespace

// One performer's two walks held out (the library keeps the performer's walk-back, walk-left, walk-right
// and run), drawn as the bench draws (bench/artist_sketch.h: own proportions, mirror images, the hand's
// noise); the drawings within 25 degrees of the line of sight. Without the feet term 7 of these 10 find a
// walk first (one the performer's walk-back, two the performer's run); with it all 10.
TEST(FeetTerm, WalksDrawnAlongTheLineOfSightFindWalks) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  std::vector<Clip> library, performances;
  for (const Clip& c : sh.clips)
    (c.name.find("_walk_proud_") != std::string::npos ? performances : library).push_back(c);
  ASSERT_EQ(performances.size(), 2u);
  const SketchRetriever retriever = SketchRetriever::build(library);
  std::mt19937 rng(1);
  const bench::DrawingOptions dopt;
  int cases = 0, walks = 0;
  for (int k = 0; k < 40; ++k) {
    const Clip& b = performances[size_t(k) % performances.size()];
    const bench::Drawing d = bench::drawPerformance(b, sh.roles, rng, dopt);
    if (offLineOfSight(d, sh.roles) > 25) continue;
    ASSERT_TRUE(d.doc.initial.has(SketchJoint::l_toe) && d.doc.closing.has(SketchJoint::r_toe));
    RetrievalOptions o;
    o.top = 5;
    auto res = retriever.retrieve(d.doc, o);
    ASSERT_TRUE(res.ok()) << res.error().str();
    ASSERT_FALSE(res->empty());
    const std::string first = bench::actionClass(res->front().clip);
    ++cases;
    walks += first == "walk" || first == "walk-left" || first == "walk-right";
    EXPECT_NE(first, "walk-back") << b.name << " " << d.startFrame << "-" << d.endFrame << " yaw " << d.yawDegrees
                                  << ": first " << res->front().clip;
  }
  EXPECT_GE(cases, 8);
  EXPECT_GE(walks, cases - 1);
}

TEST(FeetTerm, ASketchWithoutToesReadsAsWithoutTheTerm) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  SketchDocument doc = musicalWalkSketch(sh);
  ASSERT_TRUE(doc.tpose.has(SketchJoint::root)) << "no walk_musical_002 in the library";
  for (Figure* f : {&doc.tpose, &doc.initial, &doc.closing})
    for (SketchJoint toe : {SketchJoint::l_toe, SketchJoint::r_toe}) f->joints[int(toe)].reset();
  RetrievalOptions with, without;
  with.top = without.top = 5;
  without.terms.feet = 0;
  ASSERT_GT(with.terms.feet, 0);
  auto a = sh.retriever().retrieve(doc, with), b = sh.retriever().retrieve(doc, without);
  ASSERT_TRUE(a.ok() && b.ok());
  expectSameResults(*a, *b);
}

// A drawing whose T-pose shows a jitter too large against its legs (ScoreTerms::feetFloor) reads as without
// the feet term; the same drawing with the floor at 0 has the term.
TEST(FeetTerm, FeetTooShortForTheJitterReadAsWithoutTheTerm) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  SketchDocument doc = musicalWalkSketch(sh);
  ASSERT_TRUE(doc.tpose.has(SketchJoint::root)) << "no walk_musical_002 in the library";
  using J = SketchJoint;
  ASSERT_TRUE(doc.tpose.has(J::l_hip) && doc.tpose.has(J::l_knee) && doc.tpose.has(J::l_ankle));
  const double leg = length(doc.tpose.at(J::l_knee) - doc.tpose.at(J::l_hip)) +
                     length(doc.tpose.at(J::l_ankle) - doc.tpose.at(J::l_knee));
  // Each elbow and knee off its limb's line by leg / 30: a jitter of about leg / 37 (figure_reading.h).
  const double off = leg / 30;
  for (J m : {J::l_knee, J::r_knee}) doc.tpose.joints[int(m)] = doc.tpose.at(m) + Vec2{off, 0};
  for (J m : {J::l_elbow, J::r_elbow}) doc.tpose.joints[int(m)] = doc.tpose.at(m) + Vec2{0, off};
  ASSERT_LT(leg, RetrievalOptions{}.terms.feetFloor * estimateImprecision(doc.tpose).jitterPx);
  RetrievalOptions with, without, floorless;
  with.top = without.top = floorless.top = 5;
  without.terms.feet = 0;
  floorless.terms.feetFloor = 0;
  auto a = sh.retriever().retrieve(doc, with), b = sh.retriever().retrieve(doc, without);
  auto c = sh.retriever().retrieve(doc, floorless);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  expectSameResults(*a, *b);
  ASSERT_FALSE(c->empty());
  EXPECT_NE(c->front().score, a->front().score);
}
