// One puppet update -- decode a raw glove report and a tracker transfer,
// map, step the solver (Bullet or kinematic), IK, ground contact -- timed
// per mode over a synthetic 120 Hz session (the tracker bobbing between 150
// and 30 cm, pitching, fingers curling). Prints JSON: median, p99 and worst
// milliseconds per update. Built-in Bandai Namco skeleton; one thread.
//   build/release/bench/bench_puppet [--updates N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "puppet/puppet_engine.h"
#include "puppet/puppet_skeleton.h"
#include "puppet/replay.h"

using namespace ms;
using namespace ms::puppet;

namespace {

std::vector<std::uint8_t> gloveReport(double curl) {
  std::vector<std::uint8_t> r(64, 0);
  for (int i = 0; i < 16; ++i) {
    auto v = std::int16_t(std::lround(curl * 4096));
    r[2 * i] = std::uint8_t(std::uint16_t(v) >> 8), r[2 * i + 1] = std::uint8_t(v & 0xff);
  }
  return r;
}

nlohmann::json runMode(Mode mode, LimbModel limbs, int updates, const BodyModel& model) {
  EngineOptions o;
  o.mode = mode;
  o.limbs = limbs;
  PuppetEngine engine(model, defaultMapping(), o);
  TrackerProfile tp;
  InputDecoder decoder(fiveDtUltra14Profile(), tp);
  PuppetInput in;
  const double dt = 1.0 / 120;
  std::vector<double> ms;
  ms.reserve(updates);
  for (int i = 0; i < updates; ++i) {
    double t = i * dt;
    ReplayEvent e;
    e.t = t;
    e.hid = gloveReport(0.5 + 0.5 * std::sin(t * 2.1));
    std::array<float, 3> p, eul;
    toDeviceAxes(tp, {0, 90 + 60 * std::sin(t * 0.9), mode == Mode::walk ? 10.0 : 0.0},
                 {30 * std::sin(t * 0.7), 0, 0}, p, eul);
    e.usb = encodeTrackerRecord(tp, 1, p, eul);
    auto start = std::chrono::steady_clock::now();
    decoder.apply(e, in);
    engine.update(in, dt);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  return {{"mode", modeName(mode)},
          {"limbs", mode == Mode::puppet ? "none" : limbs == LimbModel::bullet ? "bullet" : "kinematic"},
          {"updates", updates},
          {"median_ms", sorted[sorted.size() / 2]},
          {"p99_ms", sorted[size_t(sorted.size() * 0.99)]},
          {"worst_ms", sorted.back()},
          {"worst_after_first_ms", *std::max_element(ms.begin() + 1, ms.end())}};
}

}  // namespace

int main(int argc, char** argv) {
  int updates = 20000;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--updates")) updates = std::max(10, std::atoi(argv[i + 1]));
  auto model = makeBodyModel(builtinBandaiSkeleton());
  if (!model) {
    std::fprintf(stderr, "%s\n", model.error().str().c_str());
    return 2;
  }
  nlohmann::json out = {{"benchmark", "puppet update (parse, map, step, IK, ground contact)"},
                        {"rate_hz", 120},
                        {"hardware_threads", std::thread::hardware_concurrency()},
                        {"targets_ms", {{"median", 0.2}, {"worst", 1.0}}}};
  out["results"] = nlohmann::json::array();
  for (auto [m, l] : {std::pair{Mode::puppet, LimbModel::kinematic}, std::pair{Mode::marionette, LimbModel::kinematic},
                      std::pair{Mode::marionette, LimbModel::bullet}, std::pair{Mode::walk, LimbModel::kinematic}})
    out["results"].push_back(runMode(m, l, updates, *model));
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
