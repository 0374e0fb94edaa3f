// Replay lines, glove reports and tracker records: invalid inputs first, then
// golden bytes through the same decoder a live device feeds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "puppet/glove_report.h"
#include "puppet/replay.h"
#include "puppet/tracker_record.h"

namespace ms::puppet {
namespace {

TEST(PuppetReplay, BadLinesNameFileLineAndField) {
  struct Case {
    const char* line;
    const char* field;
  } cases[] = {
      {"not json", ""},
      {"[1, 2]", ""},
      {"{\"fingers\": [0,0,0,0,0,0,0,0,0,0]}", "t"},
      {"{\"t\": \"soon\"}", "t"},
      {"{\"t\": 0.1, \"fingers\": [1, 2, 3]}", "fingers"},
      {"{\"t\": 0.1, \"fingers\": [0,0,0,0,0,0,0,0,0,\"x\"]}", "fingers[9]"},
      {"{\"t\": 0.1, \"tracker\": 5}", "tracker"},
      {"{\"t\": 0.1, \"tracker\": {}}", "tracker"},
      {"{\"t\": 0.1, \"tracker\": {\"pos\": [0, 1]}}", "tracker.pos"},
      {"{\"t\": 0.1, \"tracker\": {\"pos\": [0, 1, 2], \"euler\": [0, null, 0]}}", "tracker.euler[1]"},
      {"{\"t\": 0.1, \"hid\": \"0g\"}", "hid"},
      {"{\"t\": 0.1, \"usb\": \"abc\"}", "usb"},
      {"{\"t\": 0.1, \"usb\": 12}", "usb"},
      {"{\"t\": 0.1, \"table\": -1}", "table"},
  };
  for (const auto& c : cases) {
    std::string text = "{\"t\": 0}\n\n" + std::string(c.line) + "\n";
    auto r = parseReplay(text, "take.glove.jsonl");
    ASSERT_FALSE(r.ok()) << c.line;
    EXPECT_EQ(r.error().file, "take.glove.jsonl");
    EXPECT_EQ(r.error().line, 3) << c.line;
    EXPECT_EQ(r.error().field, c.field) << c.line;
  }
  auto back = parseReplay("{\"t\": 1}\n{\"t\": 0.5}\n", "f");
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.error().line, 2);
}

TEST(PuppetReplay, LinesRoundTripAndUnknownKeysAreKept) {
  PuppetInput in;
  in.fingersDeg = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  in.trackerPosCm = {1.5, 120, -3};
  in.trackerEulerDeg = {40, -10, 5};
  auto r = parseReplay(replayLine(0.25, in) + "\n{\"t\": 0.5, \"note\": \"x\", \"hid\": \"00 01:02\"}\n", "f");
  ASSERT_TRUE(r.ok()) << r.error().str();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].fingers->at(9), 10);
  EXPECT_EQ((*r)[0].trackerPos->y, 120);
  EXPECT_EQ((*r)[0].trackerEuler->x, 40);
  EXPECT_EQ(*(*r)[1].hid, (std::vector<std::uint8_t>{0, 1, 2}));
}

std::vector<std::uint8_t> fiveDtReport(const std::vector<double>& values) {
  std::vector<std::uint8_t> r(64, 0);
  for (size_t i = 0; i < values.size(); ++i) {
    auto v = std::int16_t(std::lround(values[i] * 4096));
    r[2 * i] = std::uint8_t(std::uint16_t(v) >> 8);
    r[2 * i + 1] = std::uint8_t(std::uint16_t(v) & 0xff);
  }
  return r;
}

TEST(PuppetGloveReport, FiveDtReportsDecodeBigEndianSignedAndScaled) {
  GloveProfile p = fiveDtUltra14Profile();
  std::vector<double> v(16, 0.0);
  v[3] = 0.5, v[4] = 1.0, v[0] = -0.25;  // index near half, index far full, thumb negative
  auto s = parseGloveReport(p, fiveDtReport(v));
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ((*s)[3], 0.5);
  EXPECT_DOUBLE_EQ((*s)[0], -0.25);
  GloveAngles a = gloveAngles(p, *s);
  EXPECT_DOUBLE_EQ(a[2], 45);  // index proximal
  EXPECT_DOUBLE_EQ(a[3], 90);
  EXPECT_DOUBLE_EQ(a[0], 0);  // clamped at the flat hand
  // The 5-sensor glove drives both joints of a finger from one sensor.
  GloveAngles b = gloveAngles(fiveDtUltra5Profile(), *s);
  EXPECT_DOUBLE_EQ(b[2], b[3]);
  EXPECT_DOUBLE_EQ(b[2], 45);
  // Truncated, too long, or another report id: skipped.
  auto r = fiveDtReport(v);
  EXPECT_FALSE(parseGloveReport(p, std::span(r).first(63)));
  r.push_back(0);
  EXPECT_FALSE(parseGloveReport(p, r));
  EXPECT_FALSE(parseGloveReport(p, {}));
  EXPECT_EQ(fiveDtProfileForProduct(0x0011).fingerSensor[2], 3);
  EXPECT_NE(fiveDtProfileForProduct(0x0011).name.find("left"), std::string::npos);
}

TEST(PuppetGloveReport, ProfilesRoundTripAndBadFieldsAreNamed) {
  GloveProfile p = fiveDtUltra14Profile();
  calibrateGlove(p, std::vector<double>(16, 0.1), std::vector<double>(16, 0.6));
  auto back = parseGloveProfile(gloveProfileToJson(p), "g.json");
  ASSERT_TRUE(back.ok()) << back.error().str();
  EXPECT_EQ(back->sensors.size(), 16u);
  EXPECT_EQ(back->fingerSensor, p.fingerSensor);
  EXPECT_DOUBLE_EQ(back->fist[5], 0.6);
  std::vector<double> s(16, 0.35);
  EXPECT_NEAR(gloveAngles(*back, s)[2], 45, 1e-9);
  // A little-endian, unsigned, one-byte profile with a report id.
  auto q = parseGloveProfile(R"({"format":"motionsketch.glove_profile","version":1,"report_id":1,
      "sensors":[{"offset":0,"width":1,"signed":false,"scale":0.015625},{"offset":1,"width":2,"endian":"little","signed":false,"scale":1}],
      "fingers":[0,0,1,1,-1,-1,-1,-1,-1,-1],"fist":[1,1000]})",
                             "p5.json");
  ASSERT_TRUE(q.ok()) << q.error().str();
  std::vector<std::uint8_t> rep = {1, 32, 0xf4, 0x01};
  auto v = parseGloveReport(*q, rep);
  ASSERT_TRUE(v);
  EXPECT_DOUBLE_EQ((*v)[0], 0.5);
  EXPECT_DOUBLE_EQ((*v)[1], 500);
  rep[0] = 2;
  EXPECT_FALSE(parseGloveReport(*q, rep));
  struct Bad {
    const char* json;
    const char* field;
  } bad[] = {
      {R"({"format":"x","version":1})", "format"},
      {R"({"format":"motionsketch.glove_profile","version":2})", "version"},
      {R"({"format":"motionsketch.glove_profile","version":1,"sensors":[]})", "sensors"},
      {R"({"format":"motionsketch.glove_profile","version":1,"sensors":[{"offset":0,"width":3}]})", "sensors[0].width"},
      {R"({"format":"motionsketch.glove_profile","version":1,"sensors":[{"offset":0}],"fingers":[0,0,0,0,0,0,0,0,0,5]})",
       "fingers[9]"},
  };
  for (const auto& b : bad) {
    auto r = parseGloveProfile(b.json, "p.json");
    ASSERT_FALSE(r.ok()) << b.json;
    EXPECT_EQ(r.error().field, b.field);
  }
}

TEST(PuppetTrackerRecord, ResynchronisesOnTheTagAndCountsGarbage) {
  TrackerProfile p;
  std::vector<std::uint8_t> stream = {'x', 'L', 'Y', 0xff};  // garbage, and a tag with no record
  std::vector<std::pair<Vec3, Vec3>> sent = {{{1, 120, -5}, {40, 10, -3}}, {{-20, 80.5, 30}, {-5, 170, 2}}};
  for (auto [pos, eul] : sent) {
    std::array<float, 3> dp, de;
    toDeviceAxes(p, pos, eul, dp, de);
    auto rec = encodeTrackerRecord(p, 1, dp, de);
    stream.insert(stream.end(), rec.begin(), rec.end());
    stream.push_back('\r'), stream.push_back('\n');  // item 1 between records
  }
  auto last = encodeTrackerRecord(p, 1, {0, 0, 0}, {0, 0, 0});
  stream.insert(stream.end(), last.begin(), last.begin() + 10);  // truncated
  TrackerParseStats stats;
  auto recs = parseTrackerRecords(p, stream, &stats);
  ASSERT_EQ(recs.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(recs[i].positionCm.x, sent[i].first.x, 1e-4);
    EXPECT_NEAR(recs[i].positionCm.y, sent[i].first.y, 1e-4);
    EXPECT_NEAR(recs[i].eulerDeg.y, sent[i].second.y, 1e-4);
    EXPECT_EQ(recs[i].station, 1);
  }
  EXPECT_EQ(stats.records, 2);
  EXPECT_GE(stats.bytesSkipped, 4);
  EXPECT_GE(stats.badRecords, 2);  // the tag with an impossible size, the truncated tail
  // The same bytes fed in pieces of 3 give the same records.
  TrackerStreamParser parser(p);
  std::vector<TrackerRecord> pieces;
  for (size_t i = 0; i < stream.size(); i += 3)
    parser.feed(std::span(stream).subspan(i, std::min<size_t>(3, stream.size() - i)), pieces);
  parser.finish(pieces);
  EXPECT_EQ(pieces.size(), 2u);
}

TEST(PuppetTrackerRecord, DecoderFeedsRawLinesThroughTheSameParsers) {
  TrackerProfile tp;
  std::array<float, 3> dp, de;
  toDeviceAxes(tp, {3, 140, 7}, {20, 0, 0}, dp, de);
  auto rec = encodeTrackerRecord(tp, 1, dp, de);
  std::vector<double> v(16, 0.0);
  v[6] = v[7] = 1.0;
  std::string text = "{\"t\": 0, \"usb\": \"" + toHex(std::vector<std::uint8_t>(rec.begin(), rec.begin() + 12)) +
                     "\"}\n{\"t\": 0.01, \"usb\": \"" + toHex(std::vector<std::uint8_t>(rec.begin() + 12, rec.end())) +
                     "\"}\n{\"t\": 0.02, \"hid\": \"" + toHex(fiveDtReport(v)) +
                     "\"}\n{\"t\": 0.03, \"hid\": \"0102\"}\n";
  auto events = parseReplay(text, "raw.glove.jsonl");
  ASSERT_TRUE(events.ok()) << events.error().str();
  InputDecoder d(fiveDtUltra14Profile(), tp);
  PuppetInput in;
  for (const auto& e : *events) d.apply(e, in);
  EXPECT_NEAR(in.trackerPosCm.y, 140, 1e-4);
  EXPECT_NEAR(in.trackerEulerDeg.x, 20, 1e-4);
  EXPECT_DOUBLE_EQ(in.fingersDeg[4], 90);  // middle finger from sensors 6, 7
  EXPECT_DOUBLE_EQ(in.fingersDeg[5], 90);
  EXPECT_EQ(d.stats().gloveReports, 1);
  EXPECT_EQ(d.stats().gloveReportsSkipped, 1);
  EXPECT_EQ(d.stats().tracker.records, 1);
}

// Inputs that once failed a fuzzer: a chance tag inside a record, told apart the same way whether
// the bytes come at once or in pieces.
TEST(PuppetTrackerRecord, FuzzRegressionsParseAlikeWholeAndInPieces) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MS_PUPPET_FUZZ_DIR) + "/regressions")) {
    if (e.path().filename().string().rfind("tracker_", 0) != 0) continue;
    std::ifstream f(e.path(), std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(bytes.empty());
    TrackerProfile p;
    std::span<const std::uint8_t> body(bytes.data() + 1, bytes.size() - 1);
    auto whole = parseTrackerRecords(p, body);
    TrackerStreamParser parser(p);
    std::vector<TrackerRecord> pieces;
    size_t piece = 1 + bytes[0] % 64;
    for (size_t i = 0; i < body.size(); i += piece)
      parser.feed(body.subspan(i, std::min(piece, body.size() - i)), pieces);
    parser.finish(pieces);
    EXPECT_EQ(pieces.size(), whole.size()) << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

}  // namespace
}  // namespace ms::puppet
