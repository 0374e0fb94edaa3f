#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "recon/pelvis_plane.h"
#include "recon/sketch_view.h"

using namespace ms;

namespace {
// A pelvis in its own frame (facing +Z, Y up, the character's left at +X):
// pivot above the hip line, hips at +-w.
struct Pelvis {
  Vec3 pivot, left, right;
};
Pelvis bodyPelvis(double pivotHeight) { return {{0, pivotHeight, 0}, {9, 0, 0.5}, {-9, 0, 0.5}}; }
Vec3 frontNormal(const Pelvis& p) { return pelvisNormal(p.pivot, p.left, p.right); }
}  // namespace

// Invalid inputs and what each must produce.
TEST(PelvisPlane, InvalidInputs) {
  // Non-positive template distances: an error naming the T-pose.
  auto bad = recoverPelvisNormals({0, 0}, {1, 0}, {-1, 0}, {0, 1, 2});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "tpose");
  // All three points on one line with no depth: no plane.
  auto flat = recoverPelvisNormals({0, 0}, {5, 0}, {-5, 0}, {5, 5, 10});
  ASSERT_FALSE(flat.ok());
  EXPECT_EQ(flat.error().field, "pelvis");
  // Foreshortened past the T-pose: clamped (depth 0) and reported, still two normals.
  auto clamp = recoverPelvisNormals({0, 20}, {12, 0}, {-9, 0}, {10, 10, 18});
  ASSERT_TRUE(clamp.ok());
  EXPECT_TRUE(clamp->clamped);
  EXPECT_NEAR(length(clamp->normals[0]), 1, 1e-12);
}

// The paper's equations: a pelvis projected (scaled orthographic) under a
// known orientation gives its normal back among the two recovered ones, for
// both pivots (waist 2.5 cm above the hips as in Bandai Namco, or the chest).
TEST(PelvisPlane, ProjectedPoseRecoversItsNormal) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi), pitch(-0.6, 0.6), sc(1, 4);
  for (double height : {2.5, 25.0}) {
    Pelvis body = bodyPelvis(height);
    PelvisTemplate t{length(body.left - body.pivot), length(body.right - body.pivot), length(body.left - body.right)};
    int found = 0;
    for (int i = 0; i < 500; ++i) {
      Quat q = rotationX(pitch(rng)) * rotationY(yaw(rng));
      double s = sc(rng);
      auto px = [&](Vec3 p) {
        Vec3 v = rotate(q, p);
        return Vec2{s * v.x + 300, s * v.y + 200};
      };
      PelvisTemplate ts{t.dLeft * s, t.dRight * s, t.dLeftRight * s};
      auto rec = recoverPelvisNormals(px(body.pivot), px(body.left), px(body.right), ts);
      ASSERT_TRUE(rec.ok());
      EXPECT_FALSE(rec->clamped);
      Vec3 truth = rotate(q, frontNormal(body));
      double best = std::min(length(rec->normals[0] - truth), length(rec->normals[1] - truth));
      EXPECT_LT(best, 1e-6) << "height " << height << " sample " << i;
      found += best < 1e-6;
      // The two normals are mirror images in depth (the orthographic ambiguity) up to sign.
      Vec3 m{rec->normals[1].x, rec->normals[1].y, -rec->normals[1].z};
      EXPECT_LT(std::min(length(m - rec->normals[0]), length(m + rec->normals[0])), 1e-6);
    }
    EXPECT_EQ(found, 500);
  }
}

TEST(PelvisPlane, EdgeOnFigureIsReported) {
  Pelvis body = bodyPelvis(25);
  PelvisTemplate t{length(body.left - body.pivot), length(body.right - body.pivot), length(body.left - body.right)};
  Quat q = rotationY(std::numbers::pi / 2);  // seen from the side: the plane contains the view direction
  auto px = [&](Vec3 p) {
    Vec3 v = rotate(q, p);
    return Vec2{v.x, v.y};
  };
  auto rec = recoverPelvisNormals(px(body.pivot), px(body.left), px(body.right), t);
  ASSERT_TRUE(rec.ok());
  EXPECT_TRUE(rec->edgeOn);
}

// R_x(-alpha) R_y(beta) n = +Z, and the paper's alignment takes the
// recovered normal onto the database one (its conjugate the other way).
TEST(PelvisPlane, AlignmentRotations) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) {
    Vec3 a = normalized(Vec3{n(rng), n(rng), n(rng)}), b = normalized(Vec3{n(rng), n(rng), n(rng)});
    Vec3 z = rotate(toReferenceZ(normalAngles(a)), a);
    EXPECT_NEAR(z.z, 1, 1e-9);
    Quat r = alignmentRotation(a, b);
    EXPECT_LT(length(rotate(r, a) - b), 1e-9);
    EXPECT_LT(length(rotate(conjugate(r), b) - a), 1e-9);
  }
  // A pure yaw difference gives a pure yaw.
  Vec3 front{0, 0, 1}, side{1, 0, 0};
  Quat r = alignmentRotation(front, side);
  EXPECT_LT(length(rotate(r, Vec3{0, 1, 0}) - Vec3{0, 1, 0}), 1e-9);
}

TEST(SketchView, TposeScaleAndZeroLengthBone) {
  // A T-pose figure at 3 px per unit with unit bones everywhere.
  Figure f;
  std::vector<double> bones3D(17, 10.0);
  f.set(SketchJoint::root, {500, 500});
  for (auto [p, c] : sketchBones()) {
    if (isOptional(c)) continue;
    Vec2 d = int(c) % 2 ? Vec2{30, 0} : Vec2{0, -30};
    f.set(c, f.at(p) + d);
  }
  auto s = tposeScale(f, bones3D, "t.msketch.json");
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(*s, 3, 1e-12);
  f.set(SketchJoint::l_elbow, f.at(SketchJoint::l_shoulder));
  auto bad = tposeScale(f, bones3D, "t.msketch.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "tpose.joints.l_elbow");
  EXPECT_NE(bad.error().str().find("t.msketch.json"), std::string::npos);
}

TEST(SketchView, AnchoredCameraPutsTheAnchorOnThePixel) {
  SketchCamera c = anchoredCamera(rotationY(0.7), 2.5, {10, 90, -400}, {321, 654});
  Vec2 p = c.project({10, 90, -400});
  EXPECT_NEAR(p.x, 321, 1e-9);
  EXPECT_NEAR(p.y, 654, 1e-9);
}
