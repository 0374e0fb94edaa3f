// The autosave's cost on the UI thread (ui/commands.h autosaveIfDue): the
// wave sketch with a saved motion the size of a refined walk (199 frames of
// a Bandai Namco clip's joints), autosaved while a stroke is drawn, written
// at once (no RecoveryWriter: the JSON, the write and its fsync on the
// calling thread, as before issue 21's change) and handed to the worker
// (ui/recovery_writer.h: only the snapshot on the calling thread). Prints
// one JSON object; milliseconds, medians over --repeat runs.
// Usage: bench_autosave [--repeat N] [--frames F]
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/bench_stats.h"
#include "motion/bvh.h"
#include "ui/commands.h"
#include "ui/recovery_writer.h"

using namespace ms;
using Clock = std::chrono::steady_clock;

namespace {
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
using bench::median;

// A saved motion of `frames` frames with the rotations and root positions of a real clip.
std::shared_ptr<const SavedMotion> motionOf(const Clip& c, int frames) {
  auto m = std::make_shared<SavedMotion>();
  m->clip = c.name;
  m->startFrame = 0;
  m->endFrame = std::min(frames, c.frameCount) - 1;
  m->joints = c.jointCount();
  m->positionJoints = {c.skeleton->joints[0].name};
  for (int f = 0; f < m->frameCount(); ++f) {
    for (int j = 0; j < m->joints; ++j) m->rotations.push_back(c.rotation(f, j));
    m->positions.push_back(c.translation(f, 0));
  }
  return m;
}
}  // namespace

int main(int argc, char** argv) {
  int repeat = 30, frames = 199;
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat")
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--frames")
      frames = std::max(2, std::atoi(argv[++i]));
  }
  const std::string clipPath =
      std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data/dataset-1_walk-back_childish_001.bvh";
  auto clip = loadBvhClip(clipPath);
  if (!clip) {
    std::fprintf(stderr, "bench_autosave: %s\n", clip.error().str().c_str());
    return 1;
  }
  const auto dir = std::filesystem::temp_directory_path() / ("bench-autosave-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ui::AppState s;
  if (!ui::openDocument(s, std::string(MS_SOURCE_DIR) + "/tests/ui/data/wave.msketch.json")) return 1;
  s.savedMotion = motionOf(*clip, frames);
  s.savedMotionTried = true;
  s.recoveryPath = (dir / "recovery.msketch.json").string();
  s.autosaveSeconds = 1;
  s.penDown = true;
  ui::beginStroke(s, {100, 100}, 0, 1, 0, 0);
  std::vector<double> sync, handOver, worker;
  size_t bytes = 0;
  for (int r = 0; r < 2 * repeat; ++r) {
    const bool async = r % 2;
    if (async && !s.recoveryWriter) s.recoveryWriter = std::make_shared<ui::RecoveryWriter>();
    if (!async) s.recoveryWriter.reset();
    ui::extendStroke(s, {100.0 + r, 100.0 + 0.5 * r}, 0.01 * r, 1, 0, 0);  // the stroke grew: due
    s.now += 1.5;
    const auto t0 = Clock::now();
    if (!ui::autosaveIfDue(s)) return 1;
    (async ? handOver : sync).push_back(msSince(t0));
    if (async) {
      s.recoveryWriter->wait();
      worker.push_back(s.recoveryWriter->stats().lastMs);
    }
    bytes = std::filesystem::file_size(s.recoveryPath);
  }
  s.recoveryWriter.reset();
  std::filesystem::remove_all(dir);
  nlohmann::json out = {
      {"frames", s.savedMotion->frameCount()},         {"joints", s.savedMotion->joints},
      {"recovery_file_kb", double(bytes) / 1024},      {"repeat", repeat},
      {"ui_thread_ms_written_at_once", median(sync)},  {"ui_thread_ms_handed_to_worker", median(handOver)},
      {"worker_ms_render_write_fsync", median(worker)}};
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
