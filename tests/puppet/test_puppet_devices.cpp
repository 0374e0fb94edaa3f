// The backend interface with fakes (no hardware here): a transport that is
// unplugged and plugged again, replay and virtual backends, takes and their
// journal.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "motion/forward_kinematics.h"
#include "puppet/device.h"
#include "puppet/puppet_skeleton.h"
#include "puppet/session.h"
#include "puppet/take.h"

namespace ms::puppet {
namespace {

// Gives `first` reports, then reports the device gone, is absent for two opens, then gives more.
class FakeTransport : public Transport {
 public:
  explicit FakeTransport(int first, int after) : first_(first), after_(after) {}
  bool open(std::string* error) override {
    ++opens;
    if (gone_ && absentOpens_ < 2) {
      ++absentOpens_;
      if (error) *error = "absent";
      return false;
    }
    return true;
  }
  void close() override {}
  int read(std::uint8_t* buf, int size, int) override {
    if (sent_ == first_ && !gone_) {
      gone_ = true;
      return -1;
    }
    if (sent_ >= first_ + after_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return 0;
    }
    for (int i = 0; i < size; ++i) buf[i] = std::uint8_t(sent_);
    ++sent_;
    return size;
  }
  std::atomic<int> opens{0};

 private:
  int first_, after_, sent_ = 0, absentOpens_ = 0;
  bool gone_ = false;
};

TEST(PuppetDevices, UnplugKeepsWhatWasReadAndTheDeviceComesBack) {
  auto t = std::make_unique<FakeTransport>(5, 7);
  ThreadedDevice dev("fake glove", ThreadedDevice::Kind::hid, std::move(t), 64);
  std::vector<ReplayEvent> got;
  for (int i = 0; i < 500 && got.size() < 12; ++i) {
    dev.poll(0, got);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  DeviceStatus s = dev.status();
  dev.stop();
  ASSERT_EQ(got.size(), 12u);
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(got[i].hid);
    EXPECT_EQ((*got[i].hid)[0], i) << "no report lost or repeated across the unplug";
  }
  EXPECT_EQ(s.disconnects, 1);
  EXPECT_TRUE(s.connected);
  EXPECT_EQ(s.message, "reconnected");
}

TEST(PuppetDevices, ReplayAndVirtualBackendsDeliverEvents) {
  auto ev = parseReplay("{\"t\": 10}\n{\"t\": 10.5, \"table\": 1}\n{\"t\": 11}\n", "r");
  ASSERT_TRUE(ev.ok());
  ReplayBackend r(*ev, 100);
  std::vector<ReplayEvent> out;
  r.poll(100.6, out);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[1].t, 100.5);
  r.poll(200, out);
  EXPECT_EQ(out.size(), 3u);
  EXPECT_TRUE(r.finished());
  VirtualGlove v;
  v.state.fingersDeg[2] = 45;
  out.clear();
  v.poll(1, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fingers->at(2), 45);
}

TEST(PuppetDevices, TakeJournalReplaysToTheSameTake) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model.ok());
  std::string journal = (std::filesystem::temp_directory_path() / "ms_puppet_journal.glove.jsonl").string();
  EngineOptions o;
  o.mode = Mode::marionette;
  o.limbs = LimbModel::kinematic;
  PuppetEngine e(*model, defaultMapping(), o);
  TakeRecorder take(*model, 1.0 / 30);
  ASSERT_FALSE(take.startJournal(journal));
  PuppetInput in;
  for (int f = 0; f < 45; ++f) {
    in.trackerPosCm = {0, 150 - 2.0 * f, 0.5 * f};
    in.fingersDeg[2] = in.fingersDeg[3] = 2.0 * f;
    e.update(in, 1.0 / 30);
    take.add(e.pose(), f / 30.0, in);
  }
  take.flushJournal();
  Clip c = take.clip("live");
  EXPECT_EQ(c.frameCount, 45);
  EXPECT_EQ(take.clip("trim", 10, 19).frameCount, 10);
  auto events = readReplayFile(journal);
  ASSERT_TRUE(events.ok()) << events.error().str();
  ReplayRunOptions ro;
  ro.engine = o;
  ReplayRunResult r = runReplay(*events, *model, defaultMapping(), ro);
  ASSERT_EQ(r.frames, 45);
  for (int f : {0, 20, 44}) {
    auto a = framePositions(c, f), b = framePositions(r.clip, f);
    for (size_t j = 0; j < a.size(); ++j) ASSERT_NEAR(length(a[j] - b[j]), 0, 1e-6) << f;
  }
  std::filesystem::remove(journal);
}

}  // namespace
}  // namespace ms::puppet
