// Speed of sketch retrieval (`retrieve`: both normals / the yaw set, every
// frame, trajectory filter) over the Bandai Namco library (31,914 frames) and
// over a library of 1,000,000 frames built from the real clips (mirrored,
// time-warped and re-timed copies), default method and `--method paper` in
// the same process on the same sketches, with their ratio. Queries are
// synthetic sketches of random segments (medium noise). Prints one JSON object.
// Usage: bench_retrieve [--data DIR] [--queries N] [--big-frames N] [--paper-big-queries N] [--threads T]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "motion/clip_ops.h"
#include "motion/library.h"
#include "motion/mirror.h"
#include "retrieval/sketch_retrieval.h"
#include "testsupport/synthetic_sketch.h"

using namespace ms;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Left-right mirror: x -> -x, the _L and _R joints swapped.
Clip mirrored(const Clip& c) {
  const Skeleton& s = *c.skeleton;
  std::vector<int> other(s.jointCount());
  for (int j = 0; j < s.jointCount(); ++j) {
    std::string n = s.joints[j].name, m = n;
    auto swapSuffix = [&](const char* a, const char* b) {
      if (n.size() > 2 && n.compare(n.size() - 2, 2, a) == 0) m = n.substr(0, n.size() - 2) + b;
    };
    swapSuffix("_L", "_R");
    swapSuffix("_R", "_L");
    int k = s.find(m);
    other[j] = k >= 0 ? k : j;
  }
  Clip out = c;
  out.name = c.name + "_mirror";
  const int J = c.jointCount();
  for (int f = 0; f < c.frameCount; ++f)
    for (int j = 0; j < J; ++j) {
      Vec3 t = c.translation(f, other[j]);
      Quat q = c.rotation(f, other[j]);
      out.translation(f, j) = {-t.x, t.y, t.z};
      out.rotation(f, j) = {q.w, q.x, -q.y, -q.z};
    }
  return out;
}

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string s;
  std::getline(f, s);
  return s;
}

struct Query {
  SketchDocument doc;
  std::string clip;
  int start, end;
};

struct MethodRun {
  std::vector<double> totalMs, postureMs, segmentMs, trajectoryMs;
  int hit5 = 0;
};

MethodRun runQueries(const SketchRetriever& r, const std::vector<Query>& qs, RetrievalMethod m, int threads,
                     size_t limit, bool mirrored = true) {
  MethodRun out;
  for (size_t i = 0; i < qs.size() && i < limit; ++i) {
    RetrievalOptions o;
    o.method = m, o.top = 5, o.threads = threads, o.includeMirrored = mirrored;
    RetrievalStats st;
    auto res = r.retrieve(qs[i].doc, o, &st);
    if (!res) continue;
    out.totalMs.push_back(st.totalMs), out.postureMs.push_back(st.postureMs), out.segmentMs.push_back(st.segmentMs),
        out.trajectoryMs.push_back(st.trajectoryMs);
    for (const auto& x : *res)
      if (x.clip == qs[i].clip && !x.mirrored &&
          2 * (std::min(x.endFrame, qs[i].end) - std::max(x.startFrame, qs[i].start) + 1) >=
              qs[i].end - qs[i].start + 1) {
        ++out.hit5;
        break;
      }
  }
  return out;
}

nlohmann::json summary(const MethodRun& r) {
  return {{"median_ms", median(r.totalMs)},
          {"median_coarse_pass_ms", median(r.postureMs)},
          {"median_segments_ms", median(r.segmentMs)},
          {"median_ranking_ms", median(r.trajectoryMs)},
          {"max_ms", r.totalMs.empty() ? 0 : *std::max_element(r.totalMs.begin(), r.totalMs.end())},
          {"queries", r.totalMs.size()},
          {"hit_at_5", r.totalMs.empty() ? 0 : double(r.hit5) / r.totalMs.size()}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  int queries = 20, paperBig = 2, threads = 2;
  long long bigFrames = 1000000;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--queries" && i + 1 < argc) queries = std::atoi(argv[++i]);
    else if (a == "--big-frames" && i + 1 < argc) bigFrames = std::atoll(argv[++i]);
    else if (a == "--paper-big-queries" && i + 1 < argc) paperBig = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else {
      std::fprintf(
          stderr,
          "usage: bench_retrieve [--data DIR] [--queries N] [--big-frames N] [--paper-big-queries N] [--threads T]\n");
      return 2;
    }
  }
  if (!std::filesystem::is_directory(data)) {
    std::fprintf(stderr, "bench_retrieve: no data at %s\n", data.c_str());
    return 2;
  }
  nlohmann::json out;
  out["machine"] = {{"hardware_threads", std::thread::hardware_concurrency()}, {"threads", threads},
                    {"load_average_at_start", loadAverage()}};
  auto lib = Library::open(":memory:");
  (*lib)->import({data});
  std::vector<Clip> clips = (*lib)->loadAllClips();
  auto roles = *mapJointRoles(*clips[0].skeleton);

  std::mt19937 rng(17);
  std::vector<Query> qs;
  while (int(qs.size()) < queries) {
    const Clip& c = clips[std::uniform_int_distribution<size_t>(0, clips.size() - 1)(rng)];
    int len = std::min(c.frameCount - 1, std::uniform_int_distribution<int>(20, 90)(rng));
    int start = std::uniform_int_distribution<int>(0, c.frameCount - 1 - len)(rng);
    SketchNoise noise;
    noise.jointJitterPx = 6, noise.boneLengthError = 0.10, noise.trajectoryJitterPx = 6;
    auto doc = syntheticSketch(c, roles, start, start + len, std::uniform_real_distribution<double>(0, 360)(rng),
                               std::uniform_real_distribution<double>(-5, 20)(rng), noise, rng());
    if (doc) qs.push_back({std::move(*doc), c.name, start, start + len});
  }

  // The real library.
  auto t0 = Clock::now();
  SketchRetriever small = SketchRetriever::build(clips, {PelvisPivot::spine, threads});
  double buildSmall = msSince(t0);
  runQueries(small, qs, RetrievalMethod::improved, threads, 2);  // warm-up
  // Mirrored clips at build time instead of query time: the library and
  // its mirror images in one store (twice the frames), searched without
  // mirroring the drawing.
  t0 = Clock::now();
  std::vector<Clip> withMirrors = clips;
  for (const Clip& c : clips) withMirrors.push_back(mirrorClip(c));
  SketchRetriever doubled = SketchRetriever::build(withMirrors, {PelvisPivot::spine, threads});
  const double buildDoubled = msSince(t0);
  // Interleaved by query (same load for every variant): mirrored at query
  // time (the default), no mirrored clips, mirrored at build time.
  MethodRun d, dn, db;
  for (size_t i = 0; i < qs.size(); ++i) {
    const std::vector<Query> one = {qs[i]};
    auto add = [](MethodRun& into, const MethodRun& r) {
      for (size_t k = 0; k < r.totalMs.size(); ++k)
        into.totalMs.push_back(r.totalMs[k]), into.postureMs.push_back(r.postureMs[k]),
            into.segmentMs.push_back(r.segmentMs[k]), into.trajectoryMs.push_back(r.trajectoryMs[k]);
      into.hit5 += r.hit5;
    };
    add(d, runQueries(small, one, RetrievalMethod::improved, threads, 1, true));
    add(dn, runQueries(small, one, RetrievalMethod::improved, threads, 1, false));
    add(db, runQueries(doubled, one, RetrievalMethod::improved, threads, 1, false));
  }
  MethodRun p = runQueries(small, qs, RetrievalMethod::paper, threads, qs.size());
  out["library_31914"] = {{"frames", small.store().frames},
                          {"build_ms", buildSmall},
                          {"bytes_per_frame", double(small.store().featureBytes()) / small.store().frames},
                          {"default", summary(d)},
                          {"default_without_mirrored", summary(dn)},
                          {"default_mirrored_at_build", summary(db)},
                          {"mirrored_at_build_frames", doubled.store().frames},
                          {"mirrored_at_build_build_ms", buildDoubled},
                          {"paper", summary(p)},
                          {"paper_over_default", median(p.totalMs) / std::max(1e-9, median(d.totalMs))}};
  std::fprintf(
      stderr,
      "31,914 frames: default %.1f ms (without mirrored %.1f, mirrored at build %.1f), paper %.1f ms (median)\n",
      median(d.totalMs), median(dn.totalMs), median(db.totalMs), median(p.totalMs));

  // A million frames: the clips and their mirrors, time-warped (resampled by
  // a factor, then played at 30 fps again) until the count is reached.
  t0 = Clock::now();
  PostureStore big;
  long long frames = 0;
  for (int copy = 0; frames < bigFrames; ++copy) {
    double factor = 0.7 + 0.05 * copy;  // 0.7x, 0.75x, ... of the original speed
    std::vector<Clip> part;
    for (const Clip& c : clips) {
      if (frames >= bigFrames) break;
      for (int m = 0; m < 2 && frames < bigFrames; ++m) {
        Clip w = resample(m ? mirrored(c) : c, c.fps() * factor);
        w.frameTime = c.frameTime;  // re-timed: same frames played at the original rate
        w.name = c.name + (m ? "_mirror" : "") + "_warp" + std::to_string(copy);
        if (frames + w.frameCount > bigFrames) w = subClip(w, 0, int(bigFrames - frames) - 1), w.name += "_cut";
        frames += w.frameCount;
        part.push_back(std::move(w));
      }
    }
    if (!appendPostureStore(big, buildPostureStore(part, {PelvisPivot::spine, threads}))) {
      std::fprintf(stderr, "bench_retrieve: parts of the big store disagree\n");
      return 1;
    }
    std::fprintf(stderr, "\rbuilding %lld frames", frames);
  }
  std::fprintf(stderr, "\n");
  double buildBig = msSince(t0);
  SketchRetriever large = SketchRetriever::fromStore(std::move(big));
  runQueries(large, qs, RetrievalMethod::improved, threads, 1);  // warm-up
  MethodRun dl = runQueries(large, qs, RetrievalMethod::improved, threads, qs.size());
  MethodRun dln = runQueries(large, qs, RetrievalMethod::improved, threads, qs.size(), false);
  MethodRun pl = runQueries(large, qs, RetrievalMethod::paper, threads, size_t(paperBig));
  out["library_1M"] = {{"frames", large.store().frames},
                       {"build_ms", buildBig},
                       {"bytes_per_frame", double(large.store().featureBytes()) / large.store().frames},
                       {"default", summary(dl)},
                       {"default_without_mirrored", summary(dln)},
                       {"paper", summary(pl)},
                       {"paper_over_default", median(pl.totalMs) / std::max(1e-9, median(dl.totalMs))},
                       {"note", "hit_at_5 counts only the original clip; its warped copies are near-duplicates"}};
  out["machine"]["load_average_at_end"] = loadAverage();
  std::cout << out.dump(2) << "\n";
  return 0;
}
