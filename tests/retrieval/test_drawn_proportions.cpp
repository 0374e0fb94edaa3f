// The drawing read in the library's proportions (retrieval/drawn_proportions.h):
// a figure drawn with the artist's legs, arms, torso and hips becomes the
// figure the library's proportions give, bone directions and foreshortening
// kept; a figure drawn in the library's proportions, or within the
// drawing's imprecision of them, is left as drawn; lines follow their joint.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motion/joint_roles.h"
#include "retrieval/drawn_proportions.h"
#include "retrieval/sketch_retrieval.h"

using namespace ms;

namespace {

// 3D posture bone lengths (file units, sketchBones() order), roughly a person's.
const std::array<double, 15> kLengths = {25, 16, 7, 16, 24, 22, 16, 24, 22, 7, 39, 41, 7, 39, 41};

// Each bone of `dir` (unit 2D directions, canvas y down) drawn at
// `pxPerUnit` times its length times `factor[b]` times `foreshorten[b]`,
// from the root at (800, 500); toes 10 px below the ankles.
Figure chain(const std::array<Vec2, 15>& dir, const std::array<double, 15>& factor,
             const std::array<double, 15>& foreshorten, double pxPerUnit) {
  Figure f;
  f.set(SketchJoint::root, {800, 500});
  const auto& bones = sketchBones();
  for (size_t b = 0; b < bones.size(); ++b) {
    auto [p, c] = bones[b];
    if (b >= 15) {
      f.set(c, f.at(p) + Vec2{0, 10});
      continue;
    }
    f.set(c, f.at(p) + dir[b] * (pxPerUnit * kLengths[b] * factor[b] * foreshorten[b]));
  }
  return f;
}

std::array<Vec2, 15> tposeDirections() {
  // root-spine, spine-neck, neck-head up; shoulders, arms out; hips out; legs down.
  const Vec2 up{0, -1}, down{0, 1}, left{1, 0}, right{-1, 0};
  return {up, up, up, left, left, left, right, right, right, left, down, down, right, down, down};
}

std::array<Vec2, 15> randomDirections(std::mt19937& rng) {
  std::array<Vec2, 15> d;
  std::uniform_real_distribution<double> a(0, 2 * M_PI);
  for (Vec2& v : d) {
    const double t = a(rng);
    v = {std::cos(t), std::sin(t)};
  }
  return d;
}

double boneLength(const Figure& f, int b) {
  auto [p, c] = sketchBones()[b];
  return length(f.at(c) - f.at(p));
}

SketchDocument drawing(const std::array<double, 15>& factor, const std::array<Vec2, 15>& d0,
                       const std::array<Vec2, 15>& d1, const std::array<double, 15>& foreshorten) {
  std::array<double, 15> ones;
  ones.fill(1);
  SketchDocument doc;
  doc.tpose = chain(tposeDirections(), factor, ones, 2.0);
  doc.initial = chain(d0, factor, foreshorten, 2.0);
  doc.closing = chain(d1, factor, ones, 2.0);
  Trajectory line;
  line.joint = SketchJoint::l_ankle;
  for (int i = 0; i <= 10; ++i) {
    const Vec2 p =
        doc.initial.at(SketchJoint::l_ankle) * (1 - i / 10.0) + doc.closing.at(SketchJoint::l_ankle) * (i / 10.0);
    InkPoint q;
    q.x = p.x, q.y = p.y;
    line.points.push_back(q);
  }
  doc.trajectories.push_back(line);
  return doc;
}

}  // namespace

TEST(DrawnProportions, ArtistFigureGetsTheLibrarysLengthsAndKeepsItsDirections) {
  std::mt19937 rng(5);
  const std::array<Vec2, 15> d0 = randomDirections(rng), d1 = randomDirections(rng);
  std::array<double, 15> foreshorten;
  for (double& f : foreshorten) f = std::uniform_real_distribution<double>(0.3, 1)(rng);
  // Legs 0.6x, arms 1.15x, torso 1.3x, hips 0.75x, shoulders 1.25x, head 1.4x.
  const std::array<double, 15> artist = {1.3,  1.3,  1.4, 1.25, 1.15, 1.15, 1.25, 1.15,
                                         1.15, 0.75, 0.6, 0.6,  0.75, 0.6,  0.6};
  const SketchDocument drawn = drawing(artist, d0, d1, foreshorten);
  const SketchDocument read = inLibraryProportions(drawn, kLengths, 0, 0);  // no tolerance: exact
  const DrawnProportions k = drawnProportions(drawn.tpose, kLengths, 0, 0);
  EXPECT_GT(k.boneFactor[10], 1.4);  // the short legs lengthened
  EXPECT_LT(k.boneFactor[2], 0.7);   // the long head shortened
  // With the default tolerance the correction is 10% less each way.
  EXPECT_NEAR(drawnProportions(drawn.tpose, kLengths, 0.1, 0).boneFactor[10], k.boneFactor[10] / 1.1, 1e-9);
  // Every bone: its drawn direction, its foreshortening, and the library's
  // length relative to the thigh's (one scale for the whole figure).
  for (const Figure* f : {&read.initial, &read.closing, &read.tpose}) {
    const Figure& src = f == &read.initial ? drawn.initial : f == &read.closing ? drawn.closing : drawn.tpose;
    const double thigh = boneLength(read.tpose, 10) / kLengths[10];
    for (int b = 0; b < 15; ++b) {
      auto [p, c] = sketchBones()[b];
      const Vec2 u = f->at(c) - f->at(p), v = src.at(c) - src.at(p);
      EXPECT_NEAR(u.x * v.y - u.y * v.x, 0, 1e-6 * length(u) * length(v)) << "bone " << b;
      EXPECT_GT(dot(u, v), 0) << "bone " << b;
      const double fs = f == &read.initial ? foreshorten[b] : 1.0;
      EXPECT_NEAR(boneLength(*f, b) / (thigh * kLengths[b] * fs), 1, 1e-6) << "bone " << b;
    }
  }
  EXPECT_EQ(read.initial.at(SketchJoint::root).x, drawn.initial.at(SketchJoint::root).x);  // the root stays
  // The ankle's line moved with the ankle at both ends.
  const auto& line = read.trajectories[0].points;
  EXPECT_NEAR(line.front().x, read.initial.at(SketchJoint::l_ankle).x, 1e-9);
  EXPECT_NEAR(line.back().y, read.closing.at(SketchJoint::l_ankle).y, 1e-9);
  // Toes keep their drawn offset from the (moved) ankle.
  const Vec2 toe = read.initial.at(SketchJoint::l_toe) - read.initial.at(SketchJoint::l_ankle);
  EXPECT_NEAR(toe.y, 10, 1e-9);
}

TEST(DrawnProportions, LibraryProportionsAndSmallDeviationsAreLeftAsDrawn) {
  std::mt19937 rng(6);
  const std::array<Vec2, 15> d0 = randomDirections(rng), d1 = randomDirections(rng);
  std::array<double, 15> ones, slight;
  ones.fill(1);
  slight.fill(1);
  for (int b : {10, 11, 13, 14}) slight[b] = 1.05;  // legs 5% long: within a 10% tolerance
  for (const auto& factor : {ones, slight}) {
    const SketchDocument drawn = drawing(factor, d0, d1, ones);
    const SketchDocument read = inLibraryProportions(drawn, kLengths, 0.1, 0);
    for (int j = 0; j < kSketchJointCount; ++j) {
      EXPECT_NEAR(read.initial.at(SketchJoint(j)).x, drawn.initial.at(SketchJoint(j)).x, 1e-6);
      EXPECT_NEAR(read.closing.at(SketchJoint(j)).y, drawn.closing.at(SketchJoint(j)).y, 1e-6);
    }
  }
  // The same 5% with no tolerance is corrected.
  const SketchDocument drawn = drawing(slight, d0, d1, ones);
  EXPECT_GT(std::abs(inLibraryProportions(drawn, kLengths, 0, 0).initial.at(SketchJoint::l_ankle).x -
                     drawn.initial.at(SketchJoint::l_ankle).x),
            0.5);
  // A short part of a small figure is mostly jitter: 8 px of jitter leave
  // hips of 2 x 11 px drawn 20% narrow as drawn.
  std::array<double, 15> hips = ones;
  hips[9] = hips[12] = 0.8;
  const SketchDocument narrow = drawing(hips, d0, d1, ones);
  EXPECT_NEAR(drawnProportions(narrow.tpose, kLengths, 0.1, 8).boneFactor[9], 1, 1e-9);
  EXPECT_GT(drawnProportions(narrow.tpose, kLengths, 0.1, 0).boneFactor[9], 1.1);
}

namespace ms {
namespace {
TEST(RetrievalOptionsValidation, ABadFieldIsNamedAndTheDefaultsPass) {
  EXPECT_FALSE(validateRetrievalOptions(RetrievalOptions{}).has_value());
  RetrievalOptions o;
  o.top = 0;
  auto e = validateRetrievalOptions(o);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "options.top");
  o = {};
  o.fit.jointSigmaPx = 0;
  ASSERT_TRUE(validateRetrievalOptions(o).has_value());
  EXPECT_EQ(validateRetrievalOptions(o)->field, "options.fit.jointSigmaPx");
  o = {};
  o.terms.position = -2;
  ASSERT_TRUE(validateRetrievalOptions(o).has_value());
  EXPECT_EQ(validateRetrievalOptions(o)->field, "options.terms.position");
}
}  // namespace
}  // namespace ms
