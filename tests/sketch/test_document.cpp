#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_util.h"
#include "sketch/document.h"

using namespace ms;

namespace {
std::string fullFigure(double dx) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (int i = 0; i < kRequiredSketchJoints; ++i) j[sketchJointName(i)] = {dx + i * 10.5, 300 + i * 3.25};
  return j.dump();
}
std::string sample() {
  return std::string(R"({"format": "motionsketch.sketch", "version": 1, "future_key": {"a": [1, 2]},)") +
         R"("canvas": {"width": 1600, "height": 1000, "dpi": 96},)" + R"("tpose": {"joints": )" + fullFigure(800) +
         R"(}, "initial": {"joints": )" + fullFigure(400) +
         R"(, "strokes": [{"points": [[1, 2, 0, 0.5], [3.25, 4, 0.016, 1, 10, -5]], "brush": "pencil"}]},)" +
         R"("closing": {"joints": )" + fullFigure(1200) + R"(, "strokes": []},)" +
         R"("trajectories": [{"joint": "r_ankle", "points": [[10, 20, 0, 1], [30, 40, 0.1, 0.8]], "color": "red"}],)" +
         R"("settings": {"posture_weights": [1, 2, 0.5], "trajectory_threshold": 0.65, "theme": "dark"}})";
}
}  // namespace

TEST(SketchDocument, InvalidInputsNameTheField) {
  struct Case {
    std::string text, field, message;
  };
  std::vector<Case> cases = {
      {"{", "", "not valid JSON"},
      {R"({"format": 1e99999})", "", "number overflow"},  // found by the fuzzer: threw out of the parser
      {"[1, 2]", "", "JSON object"},
      {R"({"version": 1})", "format", "motionsketch.sketch"},
      {R"({"format": "motionsketch.sketch"})", "version", "integer"},
      {R"({"format": "motionsketch.sketch", "version": 7})", "version", "7"},
      {R"({"format": "motionsketch.sketch", "version": 1, "canvas": {"width": -5}})", "canvas.width", "positive"},
      {R"({"format": "motionsketch.sketch", "version": 1, "initial": {"joints": {"l_knee": [1]}}})",
       "initial.joints.l_knee", "[x, y]"},
      {R"({"format": "motionsketch.sketch", "version": 1, "initial": {"strokes": [{"points": [[1, "a"]]}]}})",
       "initial.strokes[0].points[0]", "finite"},
      {R"({"format": "motionsketch.sketch", "version": 1, "trajectories": [{"joint": "l_foot", "points": []}]})",
       "trajectories[0].joint", "l_foot"},
      {R"({"format": "motionsketch.sketch", "version": 1, "trajectories": [{"joint": "l_ankle", "points": [[0, 0, 0, 3]]}]})",
       "trajectories[0].points[0]", "pressure"},
      {R"({"format": "motionsketch.sketch", "version": 1, "settings": {"posture_weights": [1, 2]}})",
       "settings.posture_weights", "3 numbers"},
  };
  for (const auto& c : cases) {
    auto d = parseSketch(c.text, "bad.msketch.json");
    ASSERT_FALSE(d.ok()) << c.text;
    EXPECT_EQ(d.error().file, "bad.msketch.json");
    EXPECT_EQ(d.error().field, c.field) << c.text << " -> " << d.error().str();
    EXPECT_NE(d.error().str().find(c.message), std::string::npos) << d.error().str();
    EXPECT_EQ(d.error().str().find("json.exception"), std::string::npos) << "in the user's words: " << d.error().str();
  }
}

TEST(SketchDocument, ValidationListsMissingJoints) {
  auto d = parseSketch(R"({"format": "motionsketch.sketch", "version": 1, "initial": {"joints": {"root": [1, 2]}}})",
                       "s.json");
  ASSERT_TRUE(d.ok()) << d.error().str();
  auto errs = validateSketch(*d, "s.json");
  EXPECT_EQ(errs.size(), size_t(3 * kRequiredSketchJoints - 1));
  bool found = false;
  for (const auto& e : errs) found |= e.str() == "s.json: initial.joints.l_knee: missing";
  EXPECT_TRUE(found);
  auto full = parseSketch(sample(), "full.json");
  ASSERT_TRUE(full.ok()) << full.error().str();
  EXPECT_TRUE(validateSketch(*full).empty());
}

TEST(SketchDocument, RoundTripIsExactAndKeepsUnknownKeys) {
  auto d = parseSketch(sample(), "a.json");
  ASSERT_TRUE(d.ok()) << d.error().str();
  EXPECT_EQ(d->initial.strokes.at(0).points.at(1).tiltX, 10);
  EXPECT_EQ(d->trajectories.at(0).joint, SketchJoint::r_ankle);
  EXPECT_DOUBLE_EQ(d->settings.postureWeights[1], 2);
  std::string once = serializeSketch(*d);
  auto d2 = parseSketch(once, "b.json");
  ASSERT_TRUE(d2.ok());
  EXPECT_EQ(serializeSketch(*d2), once);
  // Same JSON content as the input: every known and unknown key survives.
  auto in = nlohmann::json::parse(sample()), out = nlohmann::json::parse(once);
  EXPECT_EQ(out["future_key"], in["future_key"]);
  EXPECT_EQ(out["canvas"]["dpi"], 96);
  EXPECT_EQ(out["initial"]["strokes"][0]["brush"], "pencil");
  EXPECT_EQ(out["trajectories"][0]["color"], "red");
  EXPECT_EQ(out["settings"]["theme"], "dark");
  EXPECT_EQ(out["tpose"]["joints"], in["tpose"]["joints"]);
  EXPECT_EQ(out["initial"]["strokes"][0]["points"], in["initial"]["strokes"][0]["points"]);
}

TEST(SketchDocument, SaveIsAtomicAndLoads) {
  auto dir = ms::test::tempDir("sketch");
  auto d = parseSketch(sample(), "a.json");
  ASSERT_TRUE(d.ok());
  std::string p = (dir / "x.msketch.json").string();
  ASSERT_FALSE(saveSketch(*d, p).has_value());
  auto back = loadSketch(p);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(serializeSketch(*back), serializeSketch(*d));
  auto missing = loadSketch((dir / "none.json").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().str().find("none.json"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SketchDocument, ALinesPenTimingIsReadWrittenAndCheckedByName) {
  std::string text = sample();
  const std::string line = R"({"joint": "r_ankle", )";
  text.replace(text.find(line), line.size(), R"({"joint": "r_ankle", "timing": "pen", )");
  auto d = parseSketch(text, "a.json");
  ASSERT_TRUE(d.ok()) << d.error().str();
  EXPECT_TRUE(d->trajectories.at(0).penTiming);
  auto out = nlohmann::json::parse(serializeSketch(*d));
  EXPECT_EQ(out["trajectories"][0]["timing"], "pen");
  EXPECT_EQ(out["trajectories"][0]["color"], "red");
  // Shape timing is the default and is not written.
  d->trajectories[0].penTiming = false;
  EXPECT_FALSE(nlohmann::json::parse(serializeSketch(*d))["trajectories"][0].contains("timing"));
  auto shape = parseSketch(std::string(text).replace(text.find("\"pen\""), 5, "\"shape\""), "a.json");
  ASSERT_TRUE(shape.ok());
  EXPECT_FALSE(shape->trajectories[0].penTiming);
  for (const char* bad : {"\"pencil\"", "true", "1"}) {
    auto e = parseSketch(std::string(text).replace(text.find("\"pen\""), 5, bad), "a.json");
    ASSERT_FALSE(e.ok()) << bad;
    EXPECT_EQ(e.error().field, "trajectories[0].timing") << bad;
  }
}

TEST(SketchDocument, TheMotionsDurationIsOptionalReadWrittenAndCheckedByName) {
  const std::string head = R"({"format": "motionsketch.sketch", "version": 1)";
  auto none = parseSketch(head + "}", "d.msketch.json");
  ASSERT_TRUE(none.ok()) << none.error().str();
  EXPECT_FALSE(none->durationSeconds.has_value()) << "absent: any duration";
  EXPECT_EQ(serializeSketch(*none).find("\"duration\""), std::string::npos) << "absent stays absent";
  auto null = parseSketch(head + R"(, "duration": null})", "d.msketch.json");
  ASSERT_TRUE(null.ok()) << null.error().str();
  EXPECT_FALSE(null->durationSeconds.has_value()) << "null: any duration";

  auto d = parseSketch(head + R"(, "duration": 1.6})", "d.msketch.json");
  ASSERT_TRUE(d.ok()) << d.error().str();
  ASSERT_TRUE(d->durationSeconds.has_value());
  EXPECT_DOUBLE_EQ(*d->durationSeconds, 1.6);
  EXPECT_TRUE(d->extras.empty()) << "a known key, not an unknown one kept aside: " << d->extras;
  auto again = parseSketch(serializeSketch(*d), "d.msketch.json");
  ASSERT_TRUE(again.ok()) << again.error().str();
  ASSERT_TRUE(again->durationSeconds.has_value());
  EXPECT_EQ(*again->durationSeconds, 1.6) << "written exactly";
  EXPECT_EQ(serializeSketch(*again), serializeSketch(*d));
  again->durationSeconds.reset();
  auto cleared = parseSketch(serializeSketch(*again), "d.msketch.json");
  ASSERT_TRUE(cleared.ok());
  EXPECT_FALSE(cleared->durationSeconds.has_value());

  for (const std::string bad : {"0", "-1.5", "\"1.6 s\"", "[1.6]", "true", "1e9", "601"}) {
    auto e = parseSketch(head + R"(, "duration": )" + bad + "}", "d.msketch.json");
    ASSERT_FALSE(e.ok()) << bad;
    EXPECT_EQ(e.error().field, "duration") << bad << " -> " << e.error().str();
    EXPECT_NE(e.error().str().find("seconds"), std::string::npos) << e.error().str();
  }
  EXPECT_TRUE(parseSketch(head + R"(, "duration": 600})", "d.msketch.json").ok()) << "the limit itself is allowed";
}
