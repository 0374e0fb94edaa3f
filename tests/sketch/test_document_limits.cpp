// Hostile sketch files (issue 21): refused naming the file and the limit,
// in bounded memory, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_util.h"
#include "sketch/document.h"

using namespace ms;

namespace {
std::string withTrajectories(int lines, int pointsEach) {
  std::string s = R"({"format": "motionsketch.sketch", "version": 1, "trajectories": [)";
  for (int l = 0; l < lines; ++l) {
    s += std::string(l ? "," : "") + R"({"joint": "r_wrist", "points": [)";
    for (int i = 0; i < pointsEach; ++i) s += std::string(i ? "," : "") + "[1,2,0,1]";
    s += "]}";
  }
  return s + "]}";
}
}  // namespace

TEST(SketchLimits, DeepNestingIsRefusedNamingTheFile) {
  std::string deep = R"({"format": "motionsketch.sketch", "version": 1, "x": )";
  deep += std::string(100000, '[') + std::string(100000, ']') + "}";
  auto d = parseSketch(deep, "deep.msketch.json");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().file, "deep.msketch.json");
  EXPECT_NE(d.error().message.find("deeper than 64"), std::string::npos) << d.error().str();
  // Brackets inside strings do not count.
  std::string quoted = R"({"format": "motionsketch.sketch", "version": 1, "note": ")" + std::string(1000, '[') + "\"}";
  EXPECT_TRUE(parseSketch(quoted, "q.msketch.json").ok());
}

TEST(SketchLimits, TooManyLinesOrPointsAreRefusedNamingTheLimit) {
  auto lines = parseSketch(withTrajectories(2000, 2), "lines.msketch.json");
  ASSERT_FALSE(lines.ok());
  EXPECT_EQ(lines.error().field, "trajectories");
  EXPECT_NE(lines.error().message.find("limit of 64"), std::string::npos) << lines.error().str();
  auto longStroke = parseSketch(withTrajectories(1, kMaxStrokePoints + 1), "long.msketch.json");
  ASSERT_FALSE(longStroke.ok());
  EXPECT_NE(longStroke.error().message.find("per stroke"), std::string::npos) << longStroke.error().str();
  auto many = parseSketch(withTrajectories(20, 15000), "many.msketch.json");
  ASSERT_FALSE(many.ok());
  EXPECT_NE(many.error().message.find("points in one sketch"), std::string::npos) << many.error().str();
  EXPECT_TRUE(parseSketch(withTrajectories(3, 1000), "ok.msketch.json").ok());
}

TEST(SketchLimits, AFileBeyondTheSizeLimitIsRefusedBeforeItIsRead) {
  auto dir = ms::test::tempDir("sketch-size");
  auto p = dir / "huge.msketch.json";
  {
    std::ofstream f(p);
    f << R"({"format": "motionsketch.sketch", "version": 1, "pad": ")";
    f << std::string(size_t(kMaxSketchFileBytes), ' ') << "\"}";
  }
  auto d = loadSketch(p.string());
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().file, p.string());
  EXPECT_NE(d.error().message.find("limit"), std::string::npos);
  std::filesystem::remove_all(dir);
}
