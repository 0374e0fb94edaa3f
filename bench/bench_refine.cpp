// Benchmark of sketch-based refinement (issue 5): a 60-frame segment of clip
// A refined to a sketch drawn from the projection of a different clip B (or
// of A with perturbed joints), with two trajectory lines, a 1000 px high
// figure. Both methods on the same input; median time of the default.
// Data: ../shared/data/bandai-namco-1 (Bandai Namco, 30 fps, cm).
// Usage: bench_refine [--repeats N] [--threads T]   -> JSON on stdout
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "refine/refine.h"
#include "refine/synthetic_sketch.h"

using namespace ms;

namespace {

struct Case {
  std::string a, b;  // b empty = A perturbed
  std::vector<SketchJoint> lines;
  double yaw, elevation;
};

nlohmann::json metricsJson(const RefineResult& r) {
  const RefineMetrics& m = r.metrics;
  return {{"initial_error_px", m.initialErrorPx}, {"closing_error_px", m.closingErrorPx},
          {"trajectory_error_px", m.trajectoryErrorPx}, {"jitter", m.jitter}, {"source_jitter", m.sourceJitter},
          {"foot_skate_cm", m.footSkateCm}, {"source_foot_skate_cm", m.sourceFootSkateCm},
          {"max_bone_length_change_cm", m.maxBoneLengthChange}, {"iterations", r.iterations},
          {"timing_ms", {{"total", r.timing.totalMs}, {"posture", r.timing.postureMs},
                         {"blend", r.timing.blendMs}, {"trajectory", r.timing.trajectoryMs}}}};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 15, threads = 1;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[++i]);
  }
  const std::string dir = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data/";
  const std::vector<Case> cases = {
      {"dataset-1_punch_normal_001", "dataset-1_punch_normal_002", {SketchJoint::r_wrist, SketchJoint::l_wrist}, 30, 10},
      {"dataset-1_walk_normal_001", "dataset-1_walk_happy_001", {SketchJoint::r_wrist, SketchJoint::l_ankle}, 60, 5},
      {"dataset-1_bye_normal_001", "dataset-1_bye_happy_001", {SketchJoint::r_wrist, SketchJoint::l_wrist}, -20, 0},
      {"dataset-1_slash_normal_001", "dataset-1_slash_normal_002", {SketchJoint::r_wrist, SketchJoint::r_ankle}, 45, 15},
      {"dataset-1_kick_normal_001", "", {SketchJoint::r_ankle, SketchJoint::r_wrist}, 80, 10},
  };
  nlohmann::json out = {{"benchmark", "refine"},
                        {"machine", {{"hardware_threads", std::thread::hardware_concurrency()}}},
                        {"data", "bandai-namco-1"}, {"segment_frames", 60}, {"figure_height_px", 1000},
                        {"ceres_threads", threads}, {"repeats", repeats}, {"cases", nlohmann::json::array()}};
  std::vector<double> allTimes;
  for (const Case& c : cases) {
    auto a = loadBvhClip(dir + c.a + ".bvh");
    if (!a) {
      std::fprintf(stderr, "bench_refine: %s\n", a.error().str().c_str());
      return 2;
    }
    auto roles = mapJointRoles(*a->skeleton);
    if (!roles) {
      std::fprintf(stderr, "bench_refine: %s\n", roles.error().str().c_str());
      return 2;
    }
    int startA = a->frameCount / 3;
    Clip segA = subClip(*a, startA, startA + 59);
    Clip segB;
    std::string bName = c.b;
    if (c.b.empty()) {
      segB = perturbJoints(segA, *roles, {SketchJoint::l_wrist, SketchJoint::r_wrist, SketchJoint::l_ankle,
                                          SketchJoint::r_ankle, SketchJoint::head}, 12.0);
      bName = c.a + " (perturbed 12 deg)";
    } else {
      auto b = loadBvhClip(dir + c.b + ".bvh");
      if (!b) {
        std::fprintf(stderr, "bench_refine: %s\n", b.error().str().c_str());
        return 2;
      }
      int startB = std::min(b->frameCount / 3, b->frameCount - 60);
      segB = subClip(*b, startB, startB + 59);
      alignClipTo(segB, segA, *roles);
    }
    SketchCamera cam = cameraForClip(segA, 0, c.yaw, c.elevation, 1000.0);
    SketchDocument doc = sketchFromClip(segB, *roles, cam, c.lines);

    nlohmann::json cj = {{"source", c.a}, {"sketch_from", bName}, {"yaw_deg", c.yaw},
                         {"elevation_deg", c.elevation}, {"lines", nlohmann::json::array()}};
    for (SketchJoint j : c.lines) cj["lines"].push_back(sketchJointName(j));
    RefineOptions opt;
    opt.threads = threads;
    auto unedited = measureRefinement(segA, segA, *roles, doc, cam, opt.contacts);
    cj["unedited"] = {{"initial_error_px", unedited.initialErrorPx}, {"closing_error_px", unedited.closingErrorPx},
                      {"trajectory_error_px", unedited.trajectoryErrorPx}, {"jitter", unedited.jitter},
                      {"foot_skate_cm", unedited.footSkateCm}};
    std::vector<double> times;
    RefineResult best;
    for (int r = 0; r < std::max(1, repeats); ++r) {
      auto res = refineSegment(segA, *roles, doc, cam, opt);
      if (!res) {
        std::fprintf(stderr, "bench_refine: %s\n", res.error().str().c_str());
        return 2;
      }
      times.push_back(res->timing.totalMs);
      best = std::move(*res);
    }
    cj["continuity"] = metricsJson(best);
    cj["continuity"]["median_ms"] = median(times);
    allTimes.insert(allTimes.end(), times.begin(), times.end());
    RefineOptions base = opt;
    base.method = RefineMethod::PaperPerFrame;
    auto pb = refineSegment(segA, *roles, doc, cam, base);
    cj["paper_perframe"] = metricsJson(*pb);
    cj["jitter_ratio_baseline_over_continuity"] = pb->metrics.jitter / std::max(best.metrics.jitter, 1e-12);
    cj["jitter_ratio_continuity_over_source"] = best.metrics.jitter / std::max(best.metrics.sourceJitter, 1e-12);
    out["cases"].push_back(cj);
  }
  out["median_ms_all_cases"] = median(allTimes);
  std::cout << out.dump(2) << "\n";
  return 0;
}
