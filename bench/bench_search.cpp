// Histogram search: building the histograms (per 1,000 frames, with and
// without forward kinematics) and query time over 10,000 clips made from the
// real Bandai Namco clips plus variants (random sub-clips at 0.8x-1.25x speed).
// Prints one JSON object.
// Usage: bench_search [DATA_DIR] [--clips N] [--queries Q]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <time.h>

#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/library.h"
#include "retrieval/histogram_quantise.h"
#include "retrieval/histogram_search.h"

using namespace ms;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

static double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// CPU time of this thread, ms (the machine is shared: wall time includes waiting).
static double cpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

int main(int argc, char** argv) {
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  int target = 10000, queries = 200;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--clips" && i + 1 < argc) target = std::atoi(argv[++i]);
    else if (a == "--queries" && i + 1 < argc) queries = std::atoi(argv[++i]);
    else data = a;
  }
  if (!fs::is_directory(data)) {
    std::fprintf(stderr, "bench_search: no data at %s\n", data.c_str());
    return 2;
  }
  std::vector<Clip> real;
  for (const auto& e : fs::directory_iterator(data))
    if (e.path().extension() == ".bvh")
      if (auto c = loadBvhClip(e.path().string())) real.push_back(std::move(*c));
  std::sort(real.begin(), real.end(), [](const Clip& a, const Clip& b) { return a.name < b.name; });
  long long realFrames = 0;
  for (const auto& c : real) realFrames += c.frameCount;
  auto roles = mapJointRoles(*real[0].skeleton);
  if (!roles) return 2;

  nlohmann::json out = {{"clips_real", real.size()}, {"frames_real", realFrames}};

  // Building per 1,000 frames over the real clips: forward kinematics alone,
  // body-local motion (FK + centre of mass + frame), and the full stored data per method.
  {
    const int reps = 3;
    std::vector<double> fkCpu, fk, local, paper32, improved32, histOnly, improved32cpu, localCpu, histOnlyCpu;
    for (int r = 0; r < reps; ++r) {
      auto t0 = Clock::now();
      double f0 = cpuMs();
      for (const auto& c : real) {
        auto p = clipPositions(c);
        if (p.empty()) std::abort();
      }
      fk.push_back(msSince(t0));
      fkCpu.push_back(cpuMs() - f0);
      t0 = Clock::now();
      double c0 = cpuMs();
      std::vector<BodyLocalMotion> ms;
      for (const auto& c : real) ms.push_back(bodyLocalMotion(c, *roles));
      local.push_back(msSince(t0));
      localCpu.push_back(cpuMs() - c0);
      t0 = Clock::now();
      double h0 = cpuMs();
      for (const auto& m : ms) {
        auto s = symbolSequence(m, 32);
        auto h = occurrenceHistograms(s.data(), m.frameCount, 32);
        auto d = improvedDescriptor(m, 32);
        if (d.empty() || h.empty()) std::abort();
      }
      histOnly.push_back(msSince(t0));
      histOnlyCpu.push_back(cpuMs() - h0);
      for (auto method : {HistogramMethod::paper, HistogramMethod::improved}) {
        HistogramSearchOptions o;
        o.method = method;
        t0 = Clock::now();
        double c1 = cpuMs();
        for (const auto& c : real)
          if (!computeClipHistograms(c, o)) std::abort();
        (method == HistogramMethod::paper ? paper32 : improved32).push_back(msSince(t0));
        if (method == HistogramMethod::improved) improved32cpu.push_back(cpuMs() - c1);
      }
    }
    double k = 1000.0 / double(realFrames);
    out["build_ms_per_1000_frames"] = {
        {"forward_kinematics", median(fk) * k},
        {"body_local_motion_incl_fk", median(local) * k},
        {"histograms_from_body_local_motion", median(histOnly) * k},
        {"paper_32_total_incl_fk", median(paper32) * k},
        {"default_32_total_incl_fk", median(improved32) * k},
        {"forward_kinematics_cpu", median(fkCpu) * k},
        {"body_local_motion_incl_fk_cpu", median(localCpu) * k},
        {"histograms_from_body_local_motion_cpu", median(histOnlyCpu) * k},
        {"default_32_total_incl_fk_cpu", median(improved32cpu) * k},
        {"note", "total = what import / first search pays per clip: FK, centre of mass, body frame, symbols, "
                 "occurrence histograms and (default) the improved descriptor; one thread"}};
  }

  // What `library import` pays for the search data: storeSearchData on a
  // freshly imported library (both divisions, the paper's symbols and
  // histograms and the default descriptor, from the stored FK positions, one
  // transaction), on one thread (CPU time) and on every core (wall time).
  {
    std::vector<double> oneCpu, oneWall, allWall;
    long long frames = 0;
    for (int r = 0; r < 3; ++r)
      for (int threads : {1, 0}) {
        auto lib = Library::open(":memory:");
        if (!lib) std::abort();
        (*lib)->import({data});
        auto t0 = Clock::now();
        double c0 = cpuMs();
        auto rep = storeSearchData(**lib, threads);
        double wall = msSince(t0), cpu = cpuMs() - c0;
        if (rep.computed == 0 || !rep.skipped.empty()) std::abort();
        frames = rep.frames;
        if (threads == 1) {
          oneCpu.push_back(cpu);
          oneWall.push_back(wall);
        } else {
          allWall.push_back(wall);
        }
      }
    double k = 1000.0 / double(frames);
    out["import_search_data_ms_per_1000_frames"] = {
        {"one_thread_cpu", median(oneCpu) * k},
        {"one_thread_wall", median(oneWall) * k},
        {"all_threads_wall", median(allWall) * k},
        {"note", "storeSearchData after import: decode clips, body-local motion once per clip from the stored "
                 "positions, symbols + occurrence histograms + default descriptor for 8 and 32 divisions, stored "
                 "in one transaction; the bar (paper 000 issue) is 1 ms per 1,000 frames"}};
  }

  // 10,000 clips: the real ones plus variants (sub-clip of 40-100 % of the
  // clip, resampled to 0.8x-1.25x speed).
  std::mt19937 rng(12345);
  std::vector<std::string> names;
  auto variant = [&](int i) -> Clip {
    const Clip& src = real[i % real.size()];
    if (i < int(real.size())) return src;
    std::uniform_real_distribution<double> frac(0.4, 1.0), speed(0.8, 1.25), u(0, 1);
    int len = std::max(10, int(src.frameCount * frac(rng)));
    int first = int(u(rng) * std::max(0, src.frameCount - len));
    Clip c = subClip(src, first, first + len - 1);
    c.frameTime *= speed(rng);  // replay faster / slower, then back to 30 fps
    c = resample(c, 30.0);
    c.name = src.name + "~v" + std::to_string(i);
    return c;
  };
  nlohmann::json perMethod = nlohmann::json::object();
  std::vector<std::pair<std::string, HistogramSearchOptions>> configs;
  for (int div : {8, 32})
    for (auto method : {HistogramMethod::paper, HistogramMethod::improved}) {
      HistogramSearchOptions o;
      o.division = div;
      o.method = method;
      configs.push_back(
          {std::string(method == HistogramMethod::paper ? "paper" : "default") + "_" + std::to_string(div), o});
    }
  std::vector<HistogramIndex> indexes;
  for (auto& [n, o] : configs) indexes.emplace_back(o);
  long long variantFrames = 0;
  double variantBuildMs = 0;
  for (int i = 0; i < target; ++i) {
    Clip c = variant(i);
    variantFrames += c.frameCount;
    for (size_t k = 0; k < configs.size(); ++k) {
      auto t0 = Clock::now();
      auto d = computeClipHistograms(c, configs[k].second);
      variantBuildMs += msSince(t0);
      if (!d) return 2;
      indexes[k].add(c.name, std::move(*d));
    }
  }
  out["index"] = {{"clips", target}, {"frames", variantFrames}};
  for (size_t k = 0; k < configs.size(); ++k) {
    const auto& ix = indexes[k];
    std::vector<double> t, cpu;
    std::uniform_int_distribution<int> pick(0, ix.size() - 1);
    size_t sink = 0;
    for (int q = 0; q < queries; ++q) {
      int i = pick(rng);
      auto t0 = Clock::now();
      double c0 = cpuMs();
      auto hits = ix.queryByIndex(i, 10);
      cpu.push_back(cpuMs() - c0);
      t.push_back(msSince(t0));
      sink += hits.size();
    }
    double mean = 0;
    for (double v : t) mean += v;
    mean /= t.size();
    perMethod[configs[k].first] = {{"query_ms_median", median(t)}, {"query_ms_mean", mean},
                                   {"query_cpu_ms_median", median(cpu)},
                                   {"descriptor_floats", ix.layout().size}, {"results", sink / queries}};
  }
  out["query_top10_over_index"] = perMethod;
  // Exact key-pose match over the same 10,000 clips: three frames of a walk.
  {
    const auto& ix = indexes[3];
    auto w = ix.find("dataset-1_walk_normal_001");
    int wi = w.value_or(0);
    const auto& s = ix.data(wi).symbols;
    int n = ix.data(wi).frames;
    std::vector<KeyPoseSymbols> poses;
    for (int f : {0, n / 3, 2 * n / 3}) poses.push_back({s[f * 4], s[f * 4 + 1], s[f * 4 + 2], s[f * 4 + 3]});
    std::vector<double> t;
    size_t found = 0;
    for (int r = 0; r < 20; ++r) {
      auto t0 = Clock::now();
      found = ix.matchKeyPoses(poses).size();
      t.push_back(msSince(t0));
    }
    out["keypose_match"] = {{"poses", 3}, {"ms_median", median(t)}, {"matching_clips", found}};
  }
  out["threads"] = 1;
  std::cout << out.dump(2) << "\n";
  return 0;
}
