// "Generate T-pose from library skeleton": a frontal, left-right symmetric
// stick figure (the character's left on the canvas right).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/joint_roles.h"
#include "ui/commands.h"

using namespace ms;
using namespace ms::ui;

TEST(UiGenerateTPose, TheFigureIsSymmetricAndFrontal) {
  const std::string dir = ms::test::sharedDataDir();
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "shared motion data absent (" << dir << ")";
  std::string file;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".bvh") {
      file = e.path().string();
      break;
    }
  ASSERT_FALSE(file.empty());
  auto clip = loadBvhClip(file);
  ASSERT_TRUE(clip) << clip.error().str();
  auto roles = mapJointRoles(*clip->skeleton);
  ASSERT_TRUE(roles) << roles.error().str();
  AppState s;
  s.clips.push_back(std::move(*clip));
  s.roles = *roles;
  ASSERT_TRUE(generateTPoseFromLibrary(s));
  const Figure& f = s.doc.tpose;
  const double cx = f.at(SketchJoint::root).x, height = s.tposeHeightPixels;
  for (SketchJoint j : {SketchJoint::spine, SketchJoint::neck, SketchJoint::head})
    EXPECT_NEAR(f.at(j).x, cx, 1e-6) << sketchJointName(j) << " off the centre line";
  const std::pair<SketchJoint, SketchJoint> pairs[] = {
      {SketchJoint::l_shoulder, SketchJoint::r_shoulder}, {SketchJoint::l_elbow, SketchJoint::r_elbow},
      {SketchJoint::l_wrist, SketchJoint::r_wrist},       {SketchJoint::l_hip, SketchJoint::r_hip},
      {SketchJoint::l_knee, SketchJoint::r_knee},         {SketchJoint::l_ankle, SketchJoint::r_ankle}};
  for (auto [l, r] : pairs) {
    ASSERT_TRUE(f.has(l) && f.has(r)) << sketchJointName(l);
    EXPECT_GT(f.at(l).x, cx) << "the character's left is on the canvas right";
    EXPECT_NEAR(f.at(l).x - cx, cx - f.at(r).x, 0.005 * height) << sketchJointName(l) << " mirrored";
    EXPECT_NEAR(f.at(l).y, f.at(r).y, 0.005 * height) << sketchJointName(l) << " level with its mirror";
  }
  // Frontal: the legs hang straight under the hips, the arms level with the shoulders' ends.
  EXPECT_NEAR(f.at(SketchJoint::l_ankle).x, f.at(SketchJoint::l_hip).x, 1e-6);
  EXPECT_NEAR(f.at(SketchJoint::l_wrist).y, f.at(SketchJoint::l_shoulder).y, 1e-6);
  // On the canvas and as tall as asked.
  double top = 1e300, bottom = -1e300;
  for (const auto& j : f.joints)
    if (j) top = std::min(top, j->y), bottom = std::max(bottom, j->y);
  EXPECT_NEAR(bottom - top, height, 1.0);
  EXPECT_GT(top, 0);
  EXPECT_LT(bottom, s.doc.canvasHeight);
}
