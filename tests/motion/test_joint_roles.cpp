#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/joint_roles.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {
Skeleton chain(const std::vector<std::string>& names) {
  Skeleton s;
  for (size_t i = 0; i < names.size(); ++i) s.joints.push_back({names[i], i == 0 ? -1 : 0, {0, 1, 0}, {}, false, {}});
  return s;
}
const std::vector<std::string> kCmu = {"Hips",      "LowerBack",     "Spine",        "Spine1",       "Neck",
                                       "Neck1",     "Head",          "LeftShoulder", "LeftArm",      "LeftForeArm",
                                       "LeftHand",  "RightShoulder", "RightArm",     "RightForeArm", "RightHand",
                                       "LHipJoint", "LeftUpLeg",     "LeftLeg",      "LeftFoot",     "LeftToeBase",
                                       "RHipJoint", "RightUpLeg",    "RightLeg",     "RightFoot",    "RightToeBase"};
}  // namespace

TEST(JointRoles, CmuNames) {
  Skeleton s = chain(kCmu);
  auto r = mapJointRoles(s);
  ASSERT_TRUE(r.ok()) << r.error().str();
  EXPECT_EQ(s.joints[(*r)[SketchJoint::root]].name, "Hips");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::spine]].name, "Spine1");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::l_shoulder]].name, "LeftArm");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::l_elbow]].name, "LeftForeArm");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::r_wrist]].name, "RightHand");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::l_hip]].name, "LeftUpLeg");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::l_knee]].name, "LeftLeg");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::r_ankle]].name, "RightFoot");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::r_toe]].name, "RightToeBase");
}

TEST(JointRoles, MixamoPrefix) {
  std::vector<std::string> names;
  for (const auto& n : kCmu)
    if (n != "LowerBack" && n != "Spine1" && n != "Neck1" && n.find("HipJoint") == std::string::npos)
      names.push_back("mixamorig:" + n);
  names.push_back("mixamorig:Spine2");
  Skeleton s = chain(names);
  auto r = mapJointRoles(s);
  ASSERT_TRUE(r.ok()) << r.error().str();
  EXPECT_EQ(s.joints[(*r)[SketchJoint::spine]].name, "mixamorig:Spine2");
  EXPECT_EQ(s.joints[(*r)[SketchJoint::l_wrist]].name, "mixamorig:LeftHand");
}

TEST(JointRoles, MissingJointsAreListedAndOverridesWin) {
  Skeleton s = chain({"Hips", "Chest", "Neck", "Head", "Bob"});
  auto r = mapJointRoles(s);
  ASSERT_FALSE(r.ok());
  for (const char* j : {"l_shoulder", "l_elbow", "r_wrist", "l_hip", "r_ankle"})
    EXPECT_NE(r.error().message.find(j), std::string::npos) << j;
  EXPECT_EQ(r.error().message.find("root"), std::string::npos);

  Skeleton full = chain(kCmu);
  full.joints.push_back({"Weird", 0, {}, {}, false, {}});
  auto o = mapJointRoles(full, {{SketchJoint::l_wrist, "Weird"}});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(full.joints[(*o)[SketchJoint::l_wrist]].name, "Weird");
  auto bad = mapJointRoles(full, {{SketchJoint::l_wrist, "Nope"}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("Nope"), std::string::npos);
}

TEST(JointRoles, OverrideFile) {
  auto dir = ms::test::tempDir("roles");
  std::string p = (dir / "roles.json").string();
  FILE* f = fopen(p.c_str(), "w");
  fputs(R"({"format": "motionsketch.roles", "version": 1, "joints": {"l_wrist": "Weird", "x_foo": "A"}})", f);
  fclose(f);
  auto r = readRoleOverrides(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "joints.x_foo");
}

TEST(JointRoles, BandaiNamcoSkeleton) {
  auto d = readBvhFile(fixture::fixturePath("walk"));  // the Bandai Namco joint names
  ASSERT_TRUE(d.ok());
  auto r = mapJointRoles(*d->skeleton);
  ASSERT_TRUE(r.ok()) << r.error().str();
  const char* expect[kSketchJointCount] = {"Hips",   "Chest",      "Neck",       "Head",   "UpperArm_L", "LowerArm_L",
                                           "Hand_L", "UpperArm_R", "LowerArm_R", "Hand_R", "UpperLeg_L", "LowerLeg_L",
                                           "Foot_L", "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_L",     "Toes_R"};
  for (int i = 0; i < kSketchJointCount; ++i) EXPECT_EQ(d->skeleton->joints[r->joint[i]].name, expect[i]) << i;
  auto lengths = restBoneLengths(*d->skeleton, *r);
  for (size_t i = 0; i < 15; ++i) EXPECT_GT(lengths[i], 1.0) << i;
}
