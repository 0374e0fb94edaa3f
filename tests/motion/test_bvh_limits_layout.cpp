// BVH limits refused from the header, and the common export layout.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/bvh_layout.h"
#include "motion/forward_kinematics.h"

using namespace ms;
namespace fs = std::filesystem;

TEST(BvhLimits, AFileClaimingMoreFramesThanTheLimitIsRefusedFromItsHeader) {
  auto dir = ms::test::tempDir("bvh-limit");
  const std::string head =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
      "Yrotation\n  End Site\n  {\n    OFFSET 0 10 0\n  }\n}\nMOTION\nFrames: 2000000\nFrame Time: 0.0333\n";
  {
    std::ofstream f(dir / "long.bvh");
    f << head;
    for (int i = 0; i < 1000; ++i) f << "0 0 0 0 0 0\n";
  }
  for (auto r : {readBvhText((dir / "long.bvh").string()).ok()
                     ? std::optional<Error>()
                     : std::optional<Error>(readBvhText((dir / "long.bvh").string()).error()),
                 readBvhFile((dir / "long.bvh").string()).ok()
                     ? std::optional<Error>()
                     : std::optional<Error>(readBvhFile((dir / "long.bvh").string()).error())}) {
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->line, 12) << r->str();
    EXPECT_NE(r->message.find("limit of 200000 frames"), std::string::npos) << r->str();
  }
  // Within the frame limit but beyond the value limit (frames x channels).
  std::string wide = "HIERARCHY\n";
  for (int j = 0; j < 200; ++j)
    wide += std::string(j ? "JOINT" : "ROOT") + " j" + std::to_string(j) +
            "\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int j = 0; j < 200; ++j) wide += "}\n";
  wide += "MOTION\nFrames: 190000\nFrame Time: 0.01\n";
  auto w = parseBvh(wide, "wide.bvh");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("values per clip"), std::string::npos) << w.error().str();
  fs::remove_all(dir);
}

TEST(BvhLayout, TheCommonLayoutPlacesEveryJointWhereTheSourceDoes) {
  MS_REQUIRE_SHARED_DATA();
  auto clip = loadBvhClip(ms::test::sharedDataDir() + "/dataset-1_bow_normal_001.bvh");
  ASSERT_TRUE(clip.ok());
  auto common = commonLayoutClip(*clip);
  ASSERT_EQ(common.foldedRoots, std::vector<std::string>{"joint_Root"});
  const Skeleton& s = *common.clip.skeleton;
  for (const Joint& j : s.joints) {
    if (j.parent < 0) {
      EXPECT_EQ(j.channels.size(), 6u) << j.name;
      EXPECT_EQ(length(j.offset), 0.0) << j.name;
    } else {
      EXPECT_EQ(j.channels.size(), 3u) << j.name;
      for (Channel c : j.channels) EXPECT_TRUE(isRotation(c)) << j.name;
    }
  }
  // Written and read back as any reader would: the same joint positions.
  auto back = parseBvh(writeBvh(common.clip), "common.bvh");
  ASSERT_TRUE(back.ok()) << back.error().str();
  Clip read = clipFromChannels(back->skeleton, back->frameTime, back->frameCount, back->channels);
  auto a = clipPositions(*clip), b = clipPositions(read);
  const int J = clip->jointCount(), K = read.jointCount();
  ASSERT_EQ(K, J - 1);
  double worst = 0;
  for (int f = 0; f < clip->frameCount; ++f)
    for (int k = 0; k < K; ++k)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, double(std::abs(a[(size_t(f) * J + k + 1) * 3 + c] - b[(size_t(f) * K + k) * 3 + c])));
  EXPECT_LT(worst, 0.01 + common.maxTranslationMiss) << "cm";
  EXPECT_LT(common.maxTranslationMiss, 0.01);
}
