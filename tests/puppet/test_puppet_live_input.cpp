// The Glove tab's device logic without hardware (puppet/live_input.h): a
// ThreadedDevice over a fake HID transport the test plugs and unplugs;
// reports drive the fingers, unplugging is reported (the take recorded so
// far stays and recording goes on), replugging resumes; a saved calibration
// applies to the glove's sensors; a replay opens or names its bad line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "puppet/live_input.h"
#include "puppet/puppet_engine.h"
#include "puppet/puppet_skeleton.h"
#include "puppet/take.h"

namespace ms::puppet {
namespace {

// A 5DT-style 64-byte report: 16 big-endian int16 sensor values, value = counts / 4096.
std::vector<std::uint8_t> report(double allSensors) {
  std::vector<std::uint8_t> r(64, 0);
  auto v = std::int16_t(allSensors * 4096);
  for (int i = 0; i < 16; ++i)
    r[size_t(2 * i)] = std::uint8_t(std::uint16_t(v) >> 8), r[size_t(2 * i + 1)] = std::uint8_t(v);
  return r;
}

struct FakeGlove {
  std::mutex mu;
  std::deque<std::vector<std::uint8_t>> queue;
  bool present = true;
  void push(std::vector<std::uint8_t> r) {
    std::lock_guard<std::mutex> l(mu);
    queue.push_back(std::move(r));
  }
  void plug(bool p) {
    std::lock_guard<std::mutex> l(mu);
    present = p;
  }
};

class FakeHid : public Transport {
 public:
  explicit FakeHid(FakeGlove* g) : g_(g) {}
  bool open(std::string* err) override {
    std::lock_guard<std::mutex> l(g_->mu);
    if (!g_->present && err) *err = "absent";
    return g_->present;
  }
  void close() override {}
  int read(std::uint8_t* buf, int size, int) override {
    {
      std::lock_guard<std::mutex> l(g_->mu);
      if (!g_->present) return -1;
      if (!g_->queue.empty()) {
        auto r = std::move(g_->queue.front());
        g_->queue.pop_front();
        int n = std::min(size, int(r.size()));
        std::copy(r.begin(), r.begin() + n, buf);
        return n;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return 0;
  }

 private:
  FakeGlove* g_;
};

// Opens the fake glove as a threaded HID device under the choice c.
void openFakeGlove(LiveInput& li, FakeGlove& glove, const DeviceChoice& c) {
  li.open(std::make_unique<ThreadedDevice>("fake", ThreadedDevice::Kind::hid, std::make_unique<FakeHid>(&glove), 64),
          c);
}

// Polls until `done` or 5 s; returns whether the connection changed on some poll.
template <class F>
bool pollUntil(LiveInput& li, PuppetInput& in, F done) {
  bool changed = false;
  for (int i = 0; i < 500 && !done(); ++i) {
    changed |= li.poll(0, in);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  changed |= li.poll(0, in);
  return changed;
}

TEST(PuppetLiveInput, AGloveDrivesTheFingersAndAnUnplugIsToldWhileTheTakeGoesOn) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model);
  PuppetEngine engine(*model, defaultMapping(), EngineOptions{});
  TakeRecorder take(*model, 1.0 / 30);
  FakeGlove glove;
  LiveInput li;
  EXPECT_TRUE(li.isVirtual());
  DeviceChoice c;
  c.kind = DeviceChoice::Kind::hidGlove;
  c.label = "Fake 5DT";
  c.vendorId = 0x5d70, c.productId = 0x0001, c.serial = "S1";
  EXPECT_EQ(c.key(), "5d70:0001:S1");
  openFakeGlove(li, glove, c);
  EXPECT_FALSE(li.isVirtual());
  PuppetInput in;
  double t = 0;
  auto record = [&] {
    engine.update(in, 1.0 / 30);
    take.add(engine.pose(), t, in);
    t += 1.0 / 30;
  };
  glove.push(report(0.5));  // default calibration: 0..1 -> 0..90 degrees
  pollUntil(li, in, [&] { return li.events() >= 1; });
  ASSERT_EQ(li.events(), 1);
  EXPECT_NEAR(in.fingersDeg[0], 45, 0.1);
  ASSERT_EQ(li.lastSensors().size(), 16u);
  for (int i = 0; i < 10; ++i) record();
  // Unplugged: the change is reported once, in words the tab shows; the take keeps its frames.
  glove.plug(false);
  bool changed = pollUntil(li, in, [&] { return !li.status().connected; });
  EXPECT_TRUE(changed);
  EXPECT_FALSE(li.status().connected);
  EXPECT_NE(li.message().find("Fake 5DT unplugged"), std::string::npos) << li.message();
  EXPECT_NE(li.message().find("take keeps"), std::string::npos) << li.message();
  EXPECT_FALSE(li.poll(0, in));          // told once
  for (int i = 0; i < 5; ++i) record();  // recording goes on, holding the last hand
  EXPECT_EQ(take.frames(), 15);
  EXPECT_NEAR(in.fingersDeg[0], 45, 0.1);
  // Plugged back: reconnected, reports flow again.
  glove.plug(true);
  glove.push(report(1.0));
  changed = pollUntil(li, in, [&] { return li.status().connected && li.events() >= 2; });
  EXPECT_TRUE(changed);
  EXPECT_NE(li.message().find("reconnected"), std::string::npos) << li.message();
  EXPECT_NEAR(in.fingersDeg[3], 90, 0.1);
  record();
  EXPECT_EQ(take.frames(), 16);
  EXPECT_EQ(li.status().disconnects, 1);
  // A calibration (flat 0.2, fist 0.6 on every sensor) maps the glove's range to 0..90.
  SensorCalibration cal{std::vector<double>(16, 0.2), std::vector<double>(16, 0.6)};
  EXPECT_FALSE(li.setGloveCalibration({{0.1}, {0.2}}));  // another glove's sensor count
  ASSERT_TRUE(li.setGloveCalibration(cal));
  glove.push(report(0.4));
  pollUntil(li, in, [&] { return li.events() >= 3; });
  EXPECT_NEAR(in.fingersDeg[0], 45, 0.1);
  li.close();
  EXPECT_TRUE(li.isVirtual());
  EXPECT_EQ(li.current().key(), "virtual");
}

// A glove streaming at 240 Hz while the tab polls at about 60 Hz: every
// report is applied, none dropped (counted), and the take records its frames
// meanwhile with the newest hand.
TEST(PuppetLiveInput, EveryReportOfA240HzStreamIsAppliedWhileTheTabPollsSlower) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model);
  PuppetEngine engine(*model, defaultMapping(), EngineOptions{});
  TakeRecorder take(*model, 1.0 / 30);
  FakeGlove glove;
  LiveInput li;
  DeviceChoice c;
  c.kind = DeviceChoice::Kind::hidGlove;
  c.label = "Fake 5DT";
  openFakeGlove(li, glove, c);
  const int reports = 480;  // two seconds at 240 Hz
  std::thread stream([&] {
    for (int k = 1; k <= reports; ++k) {
      glove.push(report(double(k % 100) / 100));
      std::this_thread::sleep_for(std::chrono::microseconds(4167));
    }
  });
  PuppetInput in;
  double t = 0;
  for (int i = 0; i < 1000 && li.events() < reports; ++i) {
    li.poll(t, in);
    engine.update(in, 1.0 / 30);
    take.add(engine.pose(), t, in);
    t += 1.0 / 30;
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
  stream.join();
  li.poll(t, in);
  EXPECT_EQ(li.events(), reports);
  EXPECT_NEAR(in.fingersDeg[0], 90.0 * (reports % 100) / 100, 0.1);  // the last report's hand
  EXPECT_GT(take.frames(), 0);
  EXPECT_TRUE(li.status().connected);
}

TEST(PuppetLiveInput, AReplayOpensOrNamesItsBadLine) {
  auto dir = std::filesystem::temp_directory_path() / ("ms_live_input_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string good = (dir / "good.glove.jsonl").string(), bad = (dir / "bad.glove.jsonl").string();
  std::ofstream(good)
      << "{\"t\": 0, \"fingers\": [10,10,80,80,0,0,0,0,0,0]}\n{\"t\": 0.1, \"tracker\": {\"pos\": [0, 120, 5]}}\n";
  std::ofstream(bad) << "{\"t\": 0}\n{\"t\": \"x\"}\n";
  LiveInput li;
  DeviceChoice c;
  c.kind = DeviceChoice::Kind::replay;
  c.path = bad;
  c.label = "Replay bad";
  auto err = li.open(c, 100);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->file, bad);
  EXPECT_EQ(err->line, 2);
  EXPECT_TRUE(li.isVirtual());  // the old device stays
  c.path = good;
  EXPECT_EQ(c.key(), "replay:" + good);
  ASSERT_FALSE(li.open(c, 100));
  PuppetInput in;
  li.poll(100.05, in);
  EXPECT_EQ(in.fingersDeg[2], 80);
  EXPECT_NE(in.trackerPosCm.y, 120);
  li.poll(100.2, in);
  EXPECT_EQ(in.trackerPosCm.y, 120);
  EXPECT_EQ(li.events(), 2);
  std::filesystem::remove_all(dir);
}

TEST(PuppetLiveInput, VirtualGloveCalibrationMapsTheSlidersRange) {
  SensorCalibration c{std::vector<double>(10, 10), std::vector<double>(10, 70)};
  c.fist[9] = c.flat[9];  // no range: passes through
  GloveAngles raw;
  raw.fill(40);
  GloveAngles a = calibratedAngles(c, raw);
  EXPECT_NEAR(a[0], 45, 1e-9);
  EXPECT_EQ(a[9], 40);
  raw.fill(0);
  EXPECT_EQ(calibratedAngles(c, raw)[0], 0);
  raw.fill(100);
  EXPECT_EQ(calibratedAngles(c, raw)[0], 90);
}

}  // namespace
}  // namespace ms::puppet
