#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/forward_kinematics.h"

using namespace ms;

namespace {

const char* kSmall =
    "HIERARCHY\r\n"
    "ROOT Hips\r\n{\r\n\tOFFSET 0 0 0\r\n\tCHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\r\n"
    "  JOINT  Chest\n  {\n    OFFSET   0 10 0\n    CHANNELS 3 Xrotation Zrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n"
    "  JOINT Leg\n  {\n    OFFSET 2 -1e1 0\n    CHANNELS 1 Zrotation\n"
    "    JOINT Foot\n    {\n    OFFSET 0 -10 +0.0\n    CHANNELS 0\n    End Site\n    {\n    OFFSET 0 0 3\n    }\n  }\n "
    " }\n"
    "}\n"
    "MOTION\nFrames:\t3\nFrame Time: 3.3333333e-2\n"
    "1 2 3 10 20 30 5 6 7 45\n"
    "\t1.5  2 3 -10 -20 -30 5 6 7 -45  \r\n"
    "0 0 0 0 0 0 0 0 0 0\n";

std::string replace(std::string s, const std::string& a, const std::string& b) {
  size_t p = s.find(a);
  if (p != std::string::npos) s.replace(p, a.size(), b);
  return s;
}

}  // namespace

TEST(Bvh, ParsesOddSpacingChannelOrdersAndEndSites) {
  auto d = parseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(d.ok()) << d.error().str();
  const Skeleton& s = *d->skeleton;
  ASSERT_EQ(s.jointCount(), 4);
  EXPECT_EQ(s.joints[1].name, "Chest");
  EXPECT_EQ(s.joints[2].parent, 0);
  EXPECT_EQ(s.joints[3].parent, 2);
  EXPECT_TRUE(s.joints[1].hasEndSite);
  EXPECT_TRUE(s.joints[3].hasEndSite);
  EXPECT_DOUBLE_EQ(s.joints[2].offset.y, -10);
  EXPECT_EQ(s.channelCount(), 10);
  EXPECT_EQ(d->frameCount, 3);
  EXPECT_NEAR(d->frameTime, 1.0 / 30, 1e-6);
  EXPECT_DOUBLE_EQ(d->channels[10], 1.5);
}

TEST(Bvh, WriteThenReadKeepsChannels) {
  auto d = parseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(d.ok());
  Clip c = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
  std::string text = writeBvh(c);
  auto e = parseBvh(text, "written.bvh");
  ASSERT_TRUE(e.ok()) << e.error().str();
  ASSERT_EQ(e->channels.size(), d->channels.size());
  for (size_t i = 0; i < d->channels.size(); ++i) EXPECT_NEAR(e->channels[i], d->channels[i], 1e-4) << i;
  EXPECT_EQ(e->skeleton->hash(), d->skeleton->hash());
}

TEST(Bvh, HugeValuesSurviveAWriteAndReadBack) {
  // Found by the fuzzer: a value too long for the fixed 6-decimal form was
  // written as whatever the buffer held.
  auto d = parseBvh(replace(kSmall, "1 2 3 10", "1.5555555555555555e98 2 -3e300 10"), "huge.bvh");
  ASSERT_TRUE(d.ok()) << d.error().str();
  Clip c = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
  auto e = parseBvh(writeBvh(c), "written.bvh");
  ASSERT_TRUE(e.ok()) << e.error().str();
  ASSERT_EQ(e->channels.size(), d->channels.size());
  for (size_t i = 0; i < d->channels.size(); ++i)
    EXPECT_NEAR(e->channels[i], d->channels[i], 1e-4 * std::max(1.0, std::abs(d->channels[i]))) << i;
}

// Every kind of broken file: an error naming the file and a line, quickly.
TEST(Bvh, BrokenFilesGiveErrorsWithFileAndLine) {
  const std::string ok = kSmall;
  struct Case {
    std::string name, text, expect;
  };
  std::vector<Case> cases = {
      {"empty", "", "HIERARCHY"},
      {"no root", "HIERARCHY\nJOINT x\n", "ROOT"},
      {"truncated hierarchy", ok.substr(0, 120), ""},
      {"truncated motion", ok.substr(0, ok.size() - 25), "truncated"},
      {"short frame line", replace(ok, "0 0 0 0 0 0 0 0 0 0", "0 0 0"), "expected 10"},
      {"long frame line", replace(ok, "0 0 0 0 0 0 0 0 0 0", "0 0 0 0 0 0 0 0 0 0 0"), "expected 10"},
      {"unknown channel", replace(ok, "Zrotation Yrotation", "Wrotation Yrotation"), "unknown channel"},
      {"repeated channel", replace(ok, "Xrotation Zrotation Yrotation", "Xrotation Xrotation Yrotation"), "repeated"},
      {"non numeric", replace(ok, "1 2 3 10", "1 two 3 10"), "expected a number"},
      {"nan", replace(ok, "1 2 3 10", "1 nan 3 10"), "not finite"},
      {"inf", replace(ok, "1 2 3 10", "1 inf 3 10"), "not finite"},
      {"negative frames", replace(ok, "Frames:\t3", "Frames: -3"), "negative"},
      {"absurd frames", replace(ok, "Frames:\t3", "Frames: 99999999999"), "absurd"},
      {"astronomic frames", replace(ok, "Frames:\t3", "Frames: 155555555555555555555555555555555"), "absurd"},
      {"fractional frames", replace(ok, "Frames:\t3", "Frames: 2.5"), "whole"},
      {"huge frames", replace(ok, "Frames:\t3", "Frames: 40000000"), "limit of 200000 frames"},
      {"bad frame time", replace(ok, "3.3333333e-2", "zero"), "number"},
      {"zero frame time", replace(ok, "3.3333333e-2", "0"), "positive"},
      {"duplicate joint", replace(ok, "JOINT Leg", "JOINT Chest"), "duplicate"},
      {"too many channels", replace(ok, "CHANNELS 1 Zrotation", "CHANNELS 9 Zrotation"), "channel count"},
      {"extra frame", ok + "1 2 3 4 5 6 7 8 9 10\n", "more frame lines"},
      {"missing offset", replace(ok, "OFFSET   0 10 0", "0 10 0"), "OFFSET"},
      {"bad offset", replace(ok, "OFFSET   0 10 0", "OFFSET 0 x 0"), "OFFSET"},
      {"missing brace", replace(ok, "  JOINT  Chest\n  {", "  JOINT  Chest\n"), "'{'"},
      {"brace in a name", replace(ok, "JOINT Leg", "JOINT Leg{{"), "contains a brace"},
      {"no motion", ok.substr(0, ok.find("MOTION")), "MOTION"},
  };
  std::string many = "HIERARCHY\nROOT r0\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 1; i <= 10001; ++i) many += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  cases.push_back({"too many joints", many, "more than 10000 joints"});
  for (const auto& c : cases) {
    auto t0 = std::chrono::steady_clock::now();
    auto d = parseBvh(c.text, "broken.bvh");
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_FALSE(d.ok()) << c.name;
    EXPECT_EQ(d.error().file, "broken.bvh") << c.name;
    EXPECT_GT(d.error().line, 0) << c.name << ": " << d.error().str();
    EXPECT_NE(d.error().message.find(c.expect), std::string::npos) << c.name << ": " << d.error().str();
    EXPECT_LT(s, 1.0) << c.name;
  }
}

// Random corruption of a valid file never crashes; parse is total.
TEST(Bvh, RandomCorruptionNeverCrashes) {
  std::mt19937 rng(7);
  std::string ok = kSmall;
  for (int i = 0; i < 3000; ++i) {
    std::string t = ok;
    int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      size_t p = rng() % t.size();
      switch (rng() % 3) {
        case 0:
          t[p] = char(rng() % 256);
          break;
        case 1:
          t.erase(p, 1 + rng() % 10);
          break;
        default:
          t.insert(p, 1, " \n{}-.e9"[rng() % 8]);
      }
      if (t.empty()) t = "x";
    }
    auto d = parseBvh(t, "fuzz.bvh");
    if (!d.ok())
      EXPECT_FALSE(d.error().message.empty());
    else
      EXPECT_EQ(d->channels.size(), size_t(d->frameCount) * d->skeleton->channelCount());
  }
}

// Inputs that once crashed a fuzzer stay here as regression tests.
TEST(Bvh, FuzzRegressionsAreRejectedCleanly) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MS_TEST_DATA_DIR) + "/fuzz/regressions")) {
    if (e.path().extension() != ".bvh") continue;
    auto d = readBvhFile(e.path().string());
    if (!d.ok()) {
      EXPECT_GT(d.error().line, 0) << d.error().str();
    }
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(Bvh, RealLibraryFilesParseAndRoundTrip) {
  MS_REQUIRE_SHARED_DATA();
  int files = 0;
  long long frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(ms::test::sharedDataDir())) {
    if (e.path().extension() != ".bvh") continue;
    auto d = readBvhFile(e.path().string());
    ASSERT_TRUE(d.ok()) << d.error().str();
    EXPECT_EQ(d->skeleton->jointCount(), 22);
    ++files;
    frames += d->frameCount;
    if (files <= 5) {
      Clip c = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
      auto back = parseBvh(writeBvh(c), "rt.bvh");
      ASSERT_TRUE(back.ok());
      Clip c2 = clipFromChannels(back->skeleton, back->frameTime, back->frameCount, back->channels);
      // Same motion: world positions agree (channels may differ by Euler aliasing).
      auto p1 = clipPositions(c), p2 = clipPositions(c2);
      double worst = 0;
      for (size_t i = 0; i < p1.size(); ++i) worst = std::max(worst, double(std::abs(p1[i] - p2[i])));
      EXPECT_LT(worst, 1e-3);
      // And the channels themselves within 1e-4 (these files keep the middle
      // Euler angle within +-90 degrees, so no aliasing).
      int far = 0;
      for (size_t i = 0; i < d->channels.size(); ++i) far += std::abs(d->channels[i] - back->channels[i]) > 1e-4;
      EXPECT_EQ(far, 0);
    }
  }
  EXPECT_EQ(files, 174);
  EXPECT_EQ(frames, 31914);
}
