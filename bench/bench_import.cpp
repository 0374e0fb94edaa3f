// Import of the Bandai Namco library (parse, FK, store) and forward
// kinematics of the whole library. Prints one JSON object.
// Usage: bench_import [DATA_DIR] [--repeat N]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "motion/forward_kinematics.h"
#include "motion/library.h"

using namespace ms;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  int repeat = 5;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else
      data = a;
  }
  if (!fs::is_directory(data)) {
    std::fprintf(stderr, "bench_import: no data at %s\n", data.c_str());
    return 2;
  }
  auto tmp = fs::temp_directory_path() / "motionsketch-bench-import";
  std::vector<double> importMs;
  ImportReport last;
  for (int r = 0; r < 3; ++r) {
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    auto lib = Library::open((tmp / "lib.sqlite").string());
    auto t0 = Clock::now();
    last = (*lib)->import({data});
    importMs.push_back(ms_since(t0));
  }
  auto lib = Library::open((tmp / "lib.sqlite").string());
  auto t0 = Clock::now();
  auto clips = (*lib)->loadAllClips();
  double loadMs = ms_since(t0);
  long long frames = 0;
  std::vector<std::vector<float>> out;
  for (auto& c : clips) {
    frames += c.frameCount;
    out.emplace_back(size_t(c.frameCount) * c.jointCount() * 3);
  }
  // FK of the whole library, single thread and both cores.
  std::vector<double> fk1, fk2;
  for (int r = 0; r < repeat; ++r) {
    auto t1 = Clock::now();
    for (size_t i = 0; i < clips.size(); ++i) clipPositions(clips[i], out[i]);
    fk1.push_back(ms_since(t1));
    auto t2 = Clock::now();
    unsigned T = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> th;
    for (unsigned t = 0; t < T; ++t)
      th.emplace_back([&, t] {
        for (size_t i = t; i < clips.size(); i += T) clipPositions(clips[i], out[i]);
      });
    for (auto& x : th) x.join();
    fk2.push_back(ms_since(t2));
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  nlohmann::json j = {
      {"benchmark", "import"},
      {"machine", {{"cores", std::thread::hardware_concurrency()}}},
      {"data", data},
      {"clips", last.imported},
      {"frames", last.frames},
      {"import_ms_median", median(importMs)},
      {"import_ms_runs", importMs},
      {"load_all_clips_ms", loadMs},
      {"fk_library_ms_single_thread", median(fk1)},
      {"fk_library_ms_all_cores", median(fk2)},
      {"fk_frames", frames},
      {"goal", {{"import_ms", 3000}, {"fk_library_ms", 30}}},
  };
  std::cout << j.dump(1) << "\n";
  fs::remove_all(tmp);
  return 0;
}
