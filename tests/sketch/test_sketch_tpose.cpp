#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/joint_roles.h"
#include "sketch/joint_suggestion.h"
#include "sketch/tpose_figure.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

TEST(TPoseFigure, EmptyAndZeroLengthsLeaveJointsOut) {
  Figure f = tposeFigure({}, {100, 100}, 2);
  EXPECT_TRUE(f.has(SketchJoint::root));
  EXPECT_FALSE(f.has(SketchJoint::spine));
  std::vector<double> lengths(sketchBones().size(), 10.0);
  lengths[1] = 0;  // spine -> neck missing: neck and head left out
  f = tposeFigure(lengths, {0, 0}, 1);
  EXPECT_FALSE(f.has(SketchJoint::neck));
  EXPECT_FALSE(f.has(SketchJoint::head));
  EXPECT_TRUE(f.has(SketchJoint::l_wrist));
}

TEST(TPoseFigure, FromABandaiNamedSkeletonKeepsBoneLengthsAndTheCanonicalLayout) {
  auto clip = loadBvhClip(fixture::fixturePath("bow"));  // our own (testsupport/fixture_clips.h)
  ASSERT_TRUE(clip.ok()) << clip.error().str();
  auto roles = mapJointRoles(*clip->skeleton);
  ASSERT_TRUE(roles.ok()) << roles.error().str();
  auto lengths = restBoneLengths(*clip->skeleton, *roles);
  for (double height : {200.0, 420.0, 800.0}) {
    double scale = tposeScaleForHeight(lengths, height);
    Figure f = tposeFigure(lengths, {800, 500}, scale);
    for (int j = 0; j < kRequiredSketchJoints; ++j) ASSERT_TRUE(f.joints[j]) << sketchJointName(j);
    const auto& bones = sketchBones();
    for (size_t b = 0; b < 15; ++b) {
      auto [p, c] = bones[b];
      EXPECT_NEAR(length(f.at(c) - f.at(p)), lengths[b] * scale, 1e-9) << sketchJointName(c);
    }
    double top = 1e9, bottom = -1e9;
    for (auto& j : f.joints) if (j) top = std::min(top, j->y), bottom = std::max(bottom, j->y);
    EXPECT_NEAR(bottom - top, height, 1e-6);
    using J = SketchJoint;
    EXPECT_LT(f.at(J::head).y, f.at(J::neck).y);  // spine up (canvas y down)
    EXPECT_NEAR(f.at(J::head).x, f.at(J::root).x, 1e-9);
    EXPECT_NEAR(f.at(J::l_wrist).y, f.at(J::l_shoulder).y, 1e-9);  // arms horizontal
    EXPECT_GT(f.at(J::l_wrist).x, f.at(J::l_shoulder).x);           // facing the viewer: left on the right
    EXPECT_LT(f.at(J::r_wrist).x, f.at(J::r_shoulder).x);
    EXPECT_NEAR(f.at(J::l_ankle).x, f.at(J::l_hip).x, 1e-9);        // legs down
    EXPECT_GT(f.at(J::l_ankle).y, f.at(J::l_knee).y);
    EXPECT_EQ(f.strokes.size(), 15u);
  }
}

TEST(JointSuggestion, FitsTheTPoseToADrawnPostureAndSnapsToStrokeEnds) {
  auto doc = loadSketch(std::string(MS_UI_TEST_DATA) + "/wave.msketch.json");
  ASSERT_TRUE(doc.ok()) << doc.error().str();
  EXPECT_TRUE(suggestJoints(doc->tpose, Figure{}).joints[0] == std::nullopt);  // nothing drawn, nothing suggested
  for (const Figure* target : {&doc->initial, &doc->closing}) {
    Figure drawing;
    drawing.strokes = target->strokes;  // the strokes only, as freshly drawn
    JointSuggestion s = suggestJoints(doc->tpose, drawing);
    JointSuggestion fitOnly = suggestJoints(doc->tpose, drawing, 0);  // proportions fitted, no snapping
    auto features = strokeFeaturePoints(drawing);
    double err = 0, errTemplate = 0;
    int snapped = 0;
    for (int j = 0; j < kRequiredSketchJoints; ++j) {
      ASSERT_TRUE(s.joints[j]) << sketchJointName(j);
      err += length(*s.joints[j] - target->at(SketchJoint(j)));
      errTemplate += length(*fitOnly.joints[j] - target->at(SketchJoint(j)));
      if (s.snapped[j]) {
        ++snapped;
        double nearest = 1e9;
        for (auto f : features) nearest = std::min(nearest, length(f - *s.joints[j]));
        EXPECT_LT(nearest, 1e-9) << "a snapped joint lies on a stroke feature";
      }
    }
    EXPECT_GE(snapped, 10);
    EXPECT_LT(err, errTemplate) << "snapping to stroke features must beat the fitted proportions alone";
    EXPECT_LT(err / kRequiredSketchJoints, 60.0);
    std::printf("mean suggestion error %.1f px (fitted T-pose without snapping: %.1f px), %d snapped\n", err / 16,
                errTemplate / 16, snapped);
  }
}
