// The motion saved with a sketch (sketch/saved_motion.h): written into the
// document's extras, read back exactly, other unknown keys kept, and every
// malformed field named.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sketch/document.h"
#include "sketch/saved_motion.h"

using namespace ms;

namespace {
// A 3-frame motion of 2 joints, the first with position channels, with
// numbers that print with every digit.
SavedMotion smallMotion() {
  SavedMotion m;
  m.clip = "dataset-1_walk_old_001";
  m.startFrame = 10, m.endFrame = 12;
  m.skeletonHash = 0x9f2c00000000abcdull;
  m.joints = 2;
  m.lowPassHz = 6;
  m.sketchKey = 0xfedcba9876543210ull;
  m.camera = {{std::sqrt(0.5), 0, std::sqrt(0.5), 0}, 1.0 / 3.0, {800.125, 0.1 + 0.2}};
  m.refinedCamera = {{1, 0, 0, 0}, 2.0 / 3.0, {-1e-17, 5e300}};
  m.positionJoints = {"Hips"};
  for (int f = 0; f < 3; ++f) {
    const double a = 0.1 * f + 1e-13;
    m.rotations.push_back({std::cos(a), std::sin(a), 0, 0});
    m.rotations.push_back({std::cos(a / 3), 0, 0, std::sin(a / 3)});
    m.positions.push_back({f / 7.0, 93.000000000001, -f * 1e-9});
  }
  m.lineTimes = {{false, {0, 12.5 / 3, 40}}, {true, {}}};
  return m;
}

void expectSame(const SavedMotion& a, const SavedMotion& b) {
  EXPECT_EQ(a.clip, b.clip);
  EXPECT_EQ(a.startFrame, b.startFrame);
  EXPECT_EQ(a.endFrame, b.endFrame);
  EXPECT_EQ(a.skeletonHash, b.skeletonHash);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.lowPassHz, b.lowPassHz);
  EXPECT_EQ(a.sketchKey, b.sketchKey);
  for (auto [x, y] : {std::pair{&a.camera, &b.camera}, std::pair{&a.refinedCamera, &b.refinedCamera}}) {
    EXPECT_EQ(x->rotation.w, y->rotation.w);
    EXPECT_EQ(x->rotation.y, y->rotation.y);
    EXPECT_EQ(x->scale, y->scale);
    EXPECT_EQ(x->offset.x, y->offset.x);
    EXPECT_EQ(x->offset.y, y->offset.y);
  }
  EXPECT_EQ(a.positionJoints, b.positionJoints);
  ASSERT_EQ(a.rotations.size(), b.rotations.size());
  for (size_t i = 0; i < a.rotations.size(); ++i) {
    EXPECT_EQ(a.rotations[i].w, b.rotations[i].w);
    EXPECT_EQ(a.rotations[i].x, b.rotations[i].x);
    EXPECT_EQ(a.rotations[i].z, b.rotations[i].z);
  }
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(a.positions[i].x, b.positions[i].x);
    EXPECT_EQ(a.positions[i].y, b.positions[i].y);
    EXPECT_EQ(a.positions[i].z, b.positions[i].z);
  }
  ASSERT_EQ(a.lineTimes.size(), b.lineTimes.size());
  for (size_t k = 0; k < a.lineTimes.size(); ++k) {
    EXPECT_EQ(a.lineTimes[k].fromLast, b.lineTimes[k].fromLast);
    EXPECT_EQ(a.lineTimes[k].arc, b.lineTimes[k].arc);
  }
  EXPECT_EQ(a.refinedFor.has_value(), b.refinedFor.has_value());
  EXPECT_EQ(a.mirrored, b.mirrored);
  EXPECT_EQ(a.closingLaidOut, b.closingLaidOut);
  EXPECT_EQ(a.retimedFrames, b.retimedFrames);
}

SketchDocument someSketch() {
  SketchDocument d;
  d.initial.joints[int(SketchJoint::root)] = Vec2{400, 540};
  d.trajectories.push_back({SketchJoint::r_wrist, {{100, 100, 0, 1, 0, 0}, {200, 150.5, 0.1, 0.5, 0, 0}}, ""});
  d.extras = R"({"studio_tag": {"take": 7}})";
  return d;
}

// The error reading `motion` (JSON text) in a document gives, as "field: message".
std::string errorOf(const std::string& motion) {
  std::string extras = R"({"motion": )" + motion + "}";
  auto m = takeSavedMotion(extras, "x.msketch.json");
  if (!m) return "no motion";
  if (m->ok()) return "ok";
  EXPECT_EQ(m->error().file, "x.msketch.json");
  EXPECT_TRUE(extras.empty()) << "the key is taken out all the same";
  return m->error().field + ": " + m->error().message;
}
}  // namespace

TEST(SavedMotion, ASketchFileCarriesTheMotionExactlyAndKeepsItsOtherKeys) {
  SketchDocument d = someSketch();
  const SavedMotion m = smallMotion();
  d.extras = extrasWithSavedMotion(d.extras, &m);
  // Through the file's text, as saving and opening go.
  auto back = parseSketch(serializeSketch(d), "saved.msketch.json");
  ASSERT_TRUE(back.ok()) << back.error().str();
  EXPECT_NE(back->extras.find("studio_tag"), std::string::npos);
  auto read = takeSavedMotion(back->extras, "saved.msketch.json");
  ASSERT_TRUE(read && read->ok()) << (read ? read->error().str() : "none");
  expectSame(m, **read);
  EXPECT_EQ(nlohmann::json::parse(back->extras), nlohmann::json::parse(R"({"studio_tag": {"take": 7}})"))
      << "taking the motion leaves the other unknown keys";
  // Taken once, it is gone; removing it from extras that lack it changes nothing.
  EXPECT_FALSE(takeSavedMotion(back->extras));
  EXPECT_EQ(extrasWithSavedMotion(back->extras, nullptr), back->extras);
  EXPECT_EQ(extrasWithSavedMotion("", nullptr), "");
  // Setting it again replaces the one there.
  SavedMotion other = m;
  other.clip = "dataset-1_run_old_001";
  std::string twice = extrasWithSavedMotion(extrasWithSavedMotion("", &m), &other);
  auto latest = takeSavedMotion(twice);
  ASSERT_TRUE(latest && latest->ok());
  EXPECT_EQ((*latest)->clip, "dataset-1_run_old_001");
}

// A mirrored motion (refined from the segment's mirror image) says so;
// files without the key, as written before it, read as not mirrored, and a
// motion that is not mirrored is written without it.
TEST(SavedMotion, MirroredIsKeptAndAbsentMeansNot) {
  SavedMotion m = smallMotion();
  const nlohmann::json plain = nlohmann::json::parse(extrasWithSavedMotion("", &m))["motion"];
  EXPECT_FALSE(plain.contains("mirrored"));
  std::string extras = R"({"motion": )" + plain.dump() + "}";
  auto read = takeSavedMotion(extras);
  ASSERT_TRUE(read && read->ok());
  EXPECT_FALSE((*read)->mirrored);
  m.mirrored = true;
  extras = extrasWithSavedMotion("", &m);
  EXPECT_EQ(nlohmann::json::parse(extras)["motion"]["mirrored"], true);
  auto back = takeSavedMotion(extras);
  ASSERT_TRUE(back && back->ok());
  EXPECT_TRUE((*back)->mirrored);
  expectSame(m, **back);
}

// So is a motion refined with its closing figure read as drawn beside the
// first (sketch/layout_reading.h): written only when true.
TEST(SavedMotion, AClosingFigureLaidOutIsKeptAndAbsentMeansNot) {
  SavedMotion m = smallMotion();
  EXPECT_FALSE(nlohmann::json::parse(extrasWithSavedMotion("", &m))["motion"].contains("closing_laid_out"));
  m.closingLaidOut = true;
  std::string extras = extrasWithSavedMotion("", &m);
  EXPECT_EQ(nlohmann::json::parse(extras)["motion"]["closing_laid_out"], true);
  auto back = takeSavedMotion(extras);
  ASSERT_TRUE(back && back->ok());
  EXPECT_TRUE((*back)->closingLaidOut);
  expectSame(m, **back);
}

// A motion played over the sketch's duration (refine.h retimeSegment) has
// its own frame count: written as retimed_frames, its frames and line
// timings that many; absent (files before it, or not retimed), the
// segment's. A bad count is an error naming the field.
TEST(SavedMotion, AMotionRetimedToTheDurationKeepsItsFrameCountAndAbsentMeansTheSegments) {
  SavedMotion m = smallMotion();  // frames 10..12
  EXPECT_FALSE(nlohmann::json::parse(extrasWithSavedMotion("", &m))["motion"].contains("retimed_frames"));
  EXPECT_EQ(m.frameCount(), 3);
  m.retimedFrames = 5;  // played slower: two frames more
  for (int f = 3; f < 5; ++f) {
    m.rotations.push_back({std::cos(0.1 * f), std::sin(0.1 * f), 0, 0});
    m.rotations.push_back({1, 0, 0, 0});
    m.positions.push_back({f / 7.0, 93, 0});
  }
  m.lineTimes = {{false, {0, 1, 2.5, 30, 40}}, {true, {}}};
  ASSERT_EQ(m.frameCount(), 5);
  EXPECT_EQ(m.segmentFrames(), 3);
  SketchDocument d = someSketch();
  d.extras = extrasWithSavedMotion(d.extras, &m);
  auto file = parseSketch(serializeSketch(d), "timed.msketch.json");
  ASSERT_TRUE(file.ok()) << file.error().str();
  EXPECT_EQ(nlohmann::json::parse(file->extras)["motion"]["retimed_frames"], 5);
  EXPECT_EQ(nlohmann::json::parse(file->extras)["motion"]["frames"].size(), 5u);
  auto back = takeSavedMotion(file->extras, "timed.msketch.json");
  ASSERT_TRUE(back && back->ok()) << (back ? back->error().str() : "none");
  expectSame(m, **back);
  EXPECT_EQ((*back)->frameCount(), 5);

  const nlohmann::json good = nlohmann::json::parse(extrasWithSavedMotion("", &m))["motion"];
  auto with = [&](const char* key, const nlohmann::json& v) {
    nlohmann::json j = good;
    j[key] = v;
    return errorOf(j.dump());
  };
  EXPECT_EQ(with("retimed_frames", 5), "ok");
  EXPECT_EQ(with("retimed_frames", "5"), "motion.retimed_frames: expected an integer");
  EXPECT_EQ(with("retimed_frames", 2.5), "motion.retimed_frames: expected an integer");
  EXPECT_EQ(with("retimed_frames", 1), "motion.retimed_frames: expected an integer in 2..1073741824");
  EXPECT_EQ(with("retimed_frames", 4), "motion.frames: expected 4 values, found 5")
      << "the frames are as many as the motion's count";
  {
    nlohmann::json j = good;
    j.erase("retimed_frames");  // the segment's 3 frames, not the 5 written
    EXPECT_EQ(errorOf(j.dump()), "motion.frames: expected 3 values, found 5");
  }
  nlohmann::json shortArc = good;
  shortArc["line_times"][0]["arc"] = nlohmann::json::array({0, 1, 2});
  EXPECT_EQ(errorOf(shortArc.dump()), "motion.line_times[0].arc: expected 5 values (one per frame) or none");
}

TEST(SavedMotion, TheSketchAnEditWasRefinedForTravelsWithIt) {
  SavedMotion m = smallMotion();
  SketchDocument before = someSketch();
  before.extras.clear();
  before.trajectories[0].points.push_back({260.25, 170, 0.2, 1, 0, 0});
  m.refinedFor = before;
  SketchDocument d = someSketch();
  d.extras = extrasWithSavedMotion(d.extras, &m);
  auto back = parseSketch(serializeSketch(d), "saved.msketch.json");
  ASSERT_TRUE(back.ok());
  auto read = takeSavedMotion(back->extras);
  ASSERT_TRUE(read && read->ok()) << read->error().str();
  ASSERT_TRUE((*read)->refinedFor);
  EXPECT_EQ(serializeSketch(*(*read)->refinedFor), serializeSketch(before));
}

TEST(SavedMotion, AMalformedMotionIsAnErrorNamingItsField) {
  const SavedMotion m = smallMotion();
  const nlohmann::json good = nlohmann::json::parse(extrasWithSavedMotion("", &m))["motion"];
  ASSERT_EQ(errorOf(good.dump()), "ok");
  auto with = [&](const std::string& pointer, const nlohmann::json& v) {
    nlohmann::json j = good;
    j[nlohmann::json::json_pointer(pointer)] = v;
    return errorOf(j.dump());
  };
  auto without = [&](const std::string& key) {
    nlohmann::json j = good;
    j.erase(key);
    return errorOf(j.dump());
  };
  EXPECT_EQ(errorOf("[1, 2]"), "motion: expected an object");
  EXPECT_EQ(without("clip"), "motion.clip: missing");
  EXPECT_EQ(with("/clip", 3), "motion.clip: expected a clip name");
  EXPECT_EQ(with("/start_frame", -1), "motion.start_frame: expected an integer in 0..1073741824");
  EXPECT_EQ(with("/end_frame", 11), "motion.end_frame: expected at least 2 frames after start_frame");
  EXPECT_EQ(with("/skeleton_hash", "12g4"), "motion.skeleton_hash: expected hexadecimal digits");
  EXPECT_EQ(with("/skeleton_hash", 12), "motion.skeleton_hash: expected a hexadecimal string");
  EXPECT_EQ(with("/low_pass_hz", -2), "motion.low_pass_hz: expected 0 or more");
  EXPECT_EQ(with("/camera/scale", 0), "motion.camera.scale: expected a positive number");
  EXPECT_EQ(with("/refined_camera/rotation", nlohmann::json::array({1, 1, 0, 0})),
            "motion.refined_camera.rotation: expected unit quaternions (w, x, y, z)");
  EXPECT_EQ(with("/camera/offset", nlohmann::json::array({1})), "motion.camera.offset: expected 2 values, found 1");
  EXPECT_EQ(with("/frames/1/rotations/4", 2.0), "motion.frames[1].rotations: expected unit quaternions (w, x, y, z)");
  EXPECT_EQ(with("/frames/2/rotations", nlohmann::json::array({1, 0, 0, 0})),
            "motion.frames[2].rotations: expected 8 values, found 4");
  EXPECT_EQ(with("/frames/0/positions/1", "93"), "motion.frames[0].positions: expected a finite number");
  EXPECT_EQ(with("/position_joints/0", 5), "motion.position_joints[0]: expected a joint name");
  {
    nlohmann::json j = good;
    j["frames"].erase(2);
    EXPECT_EQ(errorOf(j.dump()), "motion.frames: expected 3 values, found 2");
  }
  EXPECT_EQ(with("/line_times/0/arc", nlohmann::json::array({0, 1})),
            "motion.line_times[0].arc: expected 3 values (one per frame) or none");
  EXPECT_EQ(with("/line_times/1/from_last", 1), "motion.line_times[1].from_last: expected true or false");
  EXPECT_EQ(with("/mirrored", "yes"), "motion.mirrored: expected true or false");
  EXPECT_EQ(with("/closing_laid_out", 1), "motion.closing_laid_out: expected true or false");
  EXPECT_EQ(
      with("/refined_for", nlohmann::json::object({{"format", "motionsketch.sketch"}, {"version", 99}})).substr(0, 26),
      "motion.refined_for.version");
  // Counts claimed beyond what the file holds cost nothing: 5001 empty
  // frames of 100000 joints are an error at the first frame.
  {
    nlohmann::json j = good;
    j["end_frame"] = 10 + 5000;
    j["joints"] = 100000;
    j["frames"] = nlohmann::json::array();
    for (int i = 0; i <= 5000; ++i) j["frames"].push_back(nlohmann::json::object());
    EXPECT_EQ(errorOf(j.dump()), "motion.frames[0].rotations: missing");
  }
  // Extras without a motion, or not an object, have none to take.
  std::string none = R"({"studio_tag": 1})";
  EXPECT_FALSE(takeSavedMotion(none));
  std::string garbage = "not json";
  EXPECT_FALSE(takeSavedMotion(garbage));
}
