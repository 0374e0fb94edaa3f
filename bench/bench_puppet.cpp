// One puppet update -- decode a raw glove report and a tracker transfer,
// map, step the solver (Bullet or kinematic), IK, ground contact -- timed
// per mode over a synthetic 120 Hz session (the tracker bobbing between 150
// and 30 cm, pitching, fingers curling). Prints JSON: median, p99 and worst
// milliseconds per update, wall clock and this thread's CPU time (the CPU
// time leaves out preemption by other processes, which dominates the wall
// clock's worst case on a loaded machine), how many updates were preempted
// (wall - CPU > 0.5 ms), and heap allocations per update (after the first
// 100). Built-in Bandai Namco skeleton; one thread.
//   build/release/bench/bench_puppet [--updates N]
#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <ctime>
#include <new>
#include <thread>

#include "motion/forward_kinematics.h"
#include "puppet/puppet_engine.h"
#include "puppet/puppet_skeleton.h"
#include "puppet/replay.h"
#include "puppet/session.h"

// Heap allocations on this (the only) thread, counted while `g_counting`; volatile so that the
// stores around the timed region are not merged away.
static volatile long long g_allocs = 0;
static volatile bool g_counting = false;
void* operator new(std::size_t n) {
  if (g_counting) g_allocs = g_allocs + 1;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace ms;
using namespace ms::puppet;

namespace {

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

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
  std::vector<double> ms, cpu;
  ms.reserve(updates);
  cpu.reserve(updates);
  long long preempted = 0;
  for (int i = 0; i < updates; ++i) {
    double t = i * dt;
    ReplayEvent e;
    e.t = t;
    e.hid = gloveReport(0.5 + 0.5 * std::sin(t * 2.1));
    std::array<float, 3> p, eul;
    toDeviceAxes(tp, {0, 90 + 60 * std::sin(t * 0.9), mode == Mode::walk ? 10.0 : 0.0}, {30 * std::sin(t * 0.7), 0, 0},
                 p, eul);
    e.usb = encodeTrackerRecord(tp, 1, p, eul);
    if (i == 100) g_allocs = 0;
    g_counting = i >= 100;
    double cpu0 = threadCpuMs();
    auto start = std::chrono::steady_clock::now();
    decoder.apply(e, in);
    engine.update(in, dt);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    cpu.push_back(threadCpuMs() - cpu0);
    g_counting = false;
    if (ms.back() - cpu.back() > 0.5) ++preempted;
  }
  g_counting = false;
  std::vector<double> sorted = ms, cpuSorted = cpu;
  std::sort(sorted.begin(), sorted.end());
  std::sort(cpuSorted.begin(), cpuSorted.end());
  return {{"mode", modeName(mode)},
          {"limbs", mode == Mode::puppet         ? "none"
                    : limbs == LimbModel::bullet ? "bullet"
                                                 : "kinematic"},
          {"updates", updates},
          {"median_ms", sorted[sorted.size() / 2]},
          {"p99_ms", sorted[size_t(sorted.size() * 0.99)]},
          {"worst_ms", sorted.back()},
          {"worst_after_first_ms", *std::max_element(ms.begin() + 1, ms.end())},
          {"cpu_median_ms", cpuSorted[cpuSorted.size() / 2]},
          {"cpu_p99_ms", cpuSorted[size_t(cpuSorted.size() * 0.99)]},
          {"cpu_worst_after_first_ms", *std::max_element(cpu.begin() + 1, cpu.end())},
          {"preempted_updates", preempted},
          {"allocations_per_update", updates > 100 ? double(g_allocs) / (updates - 100) : 0.0}};
}

// The two marionette limb models side by side on the checks' situations, by FK of the take.
nlohmann::json compareLimbs(const BodyModel& model) {
  auto run = [&](LimbModel limbs, auto at, double seconds) {
    std::vector<ReplayEvent> ev;
    for (int i = 0; i <= int(seconds * 60); ++i) {
      ReplayEvent e;
      e.t = i / 60.0;
      PuppetInput in = at(e.t);
      e.fingers = in.fingersDeg, e.trackerPos = in.trackerPosCm, e.trackerEuler = in.trackerEulerDeg;
      ev.push_back(e);
    }
    ReplayRunOptions o;
    o.engine.mode = Mode::marionette;
    o.engine.limbs = limbs;
    return runReplay(ev, model, defaultMapping(), o).clip;
  };
  auto joint = [](const Clip& c, int f, const char* n) { return framePositions(c, f)[c.skeleton->find(n)]; };
  nlohmann::json out = nlohmann::json::object();
  for (LimbModel l : {LimbModel::bullet, LimbModel::kinematic}) {
    nlohmann::json r;
    Clip lower = run(
        l,
        [](double t) {
          PuppetInput in;
          in.trackerPosCm = {0, t < 2 ? 150 - 55 * t : 40.0, 0};
          return in;
        },
        3.5);
    int last = lower.frameCount - 1;
    Vec3 hip = joint(lower, last, "UpperLeg_L"), knee = joint(lower, last, "LowerLeg_L"),
         ankle = joint(lower, last, "Foot_L");
    Vec3 u = normalized(hip - knee), v = normalized(ankle - knee);
    r["lowered_ankle_y_cm"] = ankle.y;
    r["lowered_knee_y_cm"] = knee.y;
    r["lowered_knee_angle_deg"] = std::acos(std::clamp(dot(u, v), -1.0, 1.0)) * 180 / M_PI;
    Clip curl = run(
        l,
        [](double t) {
          PuppetInput in;
          in.trackerPosCm = {0, 150, 0};
          in.fingersDeg[2] = in.fingersDeg[3] = std::min(90.0, 90 * t);
          return in;
        },
        3);
    last = curl.frameCount - 1;
    r["curl_hand_above_shoulder_cm"] = joint(curl, last, "Hand_L").y - joint(curl, last, "UpperArm_L").y;
    // A sudden 40-degree pitch held: how far the hands still travel in the second after the torso stopped.
    Clip pitch = run(
        l,
        [](double t) {
          PuppetInput in;
          in.trackerPosCm = {0, 140, 0};
          in.trackerEulerDeg = {t < 1 ? 0.0 : 40.0, 0, 0};
          return in;
        },
        3);
    double travel = 0;
    for (int f = 31; f < 61 && f + 1 < pitch.frameCount; ++f)
      travel += length(joint(pitch, f + 1, "Hand_L") - joint(pitch, f, "Hand_L"));
    r["pitch_hand_travel_after_stop_cm"] = travel;
    out[l == LimbModel::bullet ? "bullet" : "kinematic"] = r;
  }
  return out;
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
  out["limb_models"] = compareLimbs(*model);
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
