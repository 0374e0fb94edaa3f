// Benchmark of sketch-based refinement (issue 5): a 60-frame segment of clip
// A refined to a sketch drawn from the projection of a different clip B (or
// of A with perturbed joints), with two trajectory lines, a 1000 px high
// figure. Every method on the same input (continuity = spline displacement,
// the default; continuity-frames = all frames' joints free, the previous
// default; paper-perframe = the paper's per-frame IK baseline), each with its
// median time over the repeats; "median_ms_all_cases" is the default's.
// Data: ../shared/data/bandai-namco-1 (Bandai Namco, 30 fps, cm).
// Usage: bench_refine [--repeats N] [--threads T] [knobs]   -> JSON on stdout
// (diagnostics: the RefineOptions knobs of bench/refine_knobs.h (--spacing, --iterations, --velocity,
// --foot-rule, --line-timing, ...) change the default method's, --extra-cases 1 adds held-out cases
// reported apart, --line-noise PX [--line-noise-seed S] a hand's low-frequency wobble on every drawn line,
// --fit-camera 1 the
// camera `refine --clip` fits instead of the drawing's, with --place-each-figure 0|1, --tpose-scale 0|1
// and --tpose-scale-tolerance F its options, --frames-method 0 skips continuity-frames: profiling)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "bench/bench_stats.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "refine/fit_camera.h"
#include "refine/metrics.h"
#include "bench/refine_knobs.h"
#include "refine/detail/band_kernels.h"
#include "refine/line_timing.h"
#include "refine/refine.h"
#include "testsupport/pen_wobble.h"
#include "testsupport/refine_sketch.h"

using namespace ms;

namespace {

struct Case {
  std::string a, b;  // b empty = A perturbed
  std::vector<SketchJoint> lines;
  double yaw, elevation;
};

nlohmann::json metricsJson(const RefineResult& r) {
  const RefineMetrics& m = r.metrics;
  return {{"initial_error_px", m.initialErrorPx},
          {"closing_error_px", m.closingErrorPx},
          {"trajectory_error_px", m.trajectoryErrorPx},
          {"trajectory_arc_fraction_px", m.trajectoryArcFractionErrorPx},
          {"trajectory_nearest_px", m.trajectoryNearestErrorPx},
          {"jitter", m.jitter},
          {"source_jitter", m.sourceJitter},
          {"foot_skate_cm", m.footSkateCm},
          {"source_foot_skate_cm", m.sourceFootSkateCm},
          {"kept_plant_skate_cm", m.keptPlantSkateCm},
          {"source_kept_plant_skate_cm", m.sourceKeptPlantSkateCm},
          {"max_bone_length_change_cm", m.maxBoneLengthChange},
          {"iterations", r.iterations},
          {"timing_ms",
           {{"total", r.timing.totalMs},
            {"posture", r.timing.postureMs},
            {"blend", r.timing.blendMs},
            {"trajectory", r.timing.trajectoryMs}}}};
}

using bench::median;

}  // namespace

int main(int argc, char** argv) {
  int repeats = 15, threads = RefineOptions{}.threads;
  bool extraCases = false;
  bool fitCamera = false;  // --fit-camera 1: refine under the camera fitted to the figures, as `refine --clip` does
  CameraFitOptions cameraFit;  // --place-each-figure 0|1
  bool framesMethod = true;  // --frames-method 0: skip continuity-frames (its fields repeat the default's)
  RefineOptions defaults;
  double lineNoisePx = 0;  // --line-noise PX: a hand's wobble on every drawn line (testsupport/pen_wobble.h)
  unsigned lineNoiseSeed = 1;
  for (int i = 1; i + 1 < argc; ++i) {
    if (bench::parseRefineKnob(argv, i, defaults)) continue;
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--line-noise")) lineNoisePx = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--line-noise-seed")) lineNoiseSeed = unsigned(std::atol(argv[++i]));
    else if (!std::strcmp(argv[i], "--extra-cases")) extraCases = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--fit-camera")) fitCamera = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--place-each-figure")) cameraFit.placeEachFigure = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--tpose-scale")) cameraFit.scaleFromTPose = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--tpose-scale-tolerance")) cameraFit.tposeScaleTolerance = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--frames-method")) framesMethod = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--band-kernels") && !std::strcmp(argv[++i], "baseline"))
      refine_detail::useBandKernels(refine_detail::baselineBandKernels());
  }
  const std::string dir = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data/";
  const std::vector<Case> cases = {
      {"dataset-1_punch_normal_001",
       "dataset-1_punch_normal_002",
       {SketchJoint::r_wrist, SketchJoint::l_wrist},
       30,
       10},
      {"dataset-1_walk_normal_001", "dataset-1_walk_happy_001", {SketchJoint::r_wrist, SketchJoint::l_ankle}, 60, 5},
      {"dataset-1_bye_normal_001", "dataset-1_bye_happy_001", {SketchJoint::r_wrist, SketchJoint::l_wrist}, -20, 0},
      {"dataset-1_slash_normal_001",
       "dataset-1_slash_normal_002",
       {SketchJoint::r_wrist, SketchJoint::r_ankle},
       45,
       15},
      {"dataset-1_kick_normal_001", "", {SketchJoint::r_ankle, SketchJoint::r_wrist}, 80, 10},
  };
  // --extra-cases 1: other clip pairs, lines and views, reported apart
  // ("extra_cases", "median_ms_extra_cases") and never used for tuning.
  const std::vector<Case> extra = {
      {"dataset-1_guide_normal_001", "dataset-1_guide_happy_001", {SketchJoint::r_wrist, SketchJoint::l_wrist}, 10, 5},
      {"dataset-1_run_normal_001", "dataset-1_run_active_001", {SketchJoint::l_wrist, SketchJoint::r_ankle}, 70, 5},
      {"dataset-1_bow_normal_001", "dataset-1_bow_proud_001", {SketchJoint::head, SketchJoint::r_wrist}, -40, 10},
      {"dataset-1_walk-left_normal_001",
       "dataset-1_walk-left_sad_001",
       {SketchJoint::l_wrist, SketchJoint::r_ankle},
       30,
       5},
      {"dataset-1_byebye_normal_001", "dataset-1_byebye_angry_001", {SketchJoint::r_wrist, SketchJoint::l_wrist}, 0, 0},
      {"dataset-1_dash_normal_001", "dataset-1_dash_tired_001", {SketchJoint::r_wrist, SketchJoint::l_ankle}, 90, 10},
  };
  nlohmann::json out = {
      {"benchmark", "refine"},
      {"machine", {{"hardware_threads", std::thread::hardware_concurrency()}}},
      {"data", "bandai-namco-1"},
      {"segment_frames", 60},
      {"figure_height_px", 1000},
      {"ceres_threads", threads},
      {"repeats", repeats},
      {"spline_spacing_frames", defaults.splineSpacingFrames},
      {"spline_adaptive_knots", defaults.splineAdaptiveKnots},
      {"spline_max_iterations", defaults.splineMaxIterations},
      {"frames_max_iterations", defaults.maxIterations},
      {"plant_feet", defaults.plantFeet},
      {"movable_plants", defaults.movablePlants},
      {"drawn_feet_override_plants", defaults.drawnFeetOverridePlants},
      {"drawn_foot_stationary_cm", defaults.drawnFootStationaryCm},
      {"velocity_weight", defaults.weights.velocity},
      {"free_torso_for_arm_lines", defaults.freeTorsoForArmLines},
      {"free_torso_for_torso_lines", defaults.freeTorsoForTorsoLines},
      {"source_low_pass_hz", defaults.sourceLowPassHz},
      {"torso_posture_scale", defaults.weights.torsoPostureScale},
      {"posture_fused_chains", defaults.posture.fusedChains},
      {"posture_function_tolerance", defaults.posture.functionTolerance},
      {"end_plant_gap_cm", defaults.endPlantGapCm},
      {"posture_foot_height", defaults.posture.footHeight},
      {"foot_stillness_rule", defaults.drawnFootStillness == FootStillnessRule::ConstantCm ? "constant" : "noise"},
      {"foot_noise_factor", defaults.drawnFootNoiseFactor},
      {"foot_floor_cm", defaults.drawnFootFloorCm},
      {"line_noise_px", lineNoisePx},
      {"line_noise_seed", lineNoiseSeed},
      {"posture_adaptive_limit_max_deg", defaults.posture.adaptiveLimitMaxDegrees},
      {"cases", nlohmann::json::array()}};
  std::vector<double> allTimes, allCpu, extraTimes, extraCpu, allMin, extraMin;
  std::vector<Case> allCases = cases;
  if (extraCases) allCases.insert(allCases.end(), extra.begin(), extra.end());
  for (size_t ci = 0; ci < allCases.size(); ++ci) {
    const Case& c = allCases[ci];
    const bool isExtra = ci >= cases.size();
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
    addPenWobble(doc, lineNoisePx, lineNoiseSeed + unsigned(ci));
    if (fitCamera) {
      auto fit = fitSketchCamera(segA, *roles, doc, cameraFit);
      if (!fit) {
        std::fprintf(stderr, "bench_refine: %s\n", fit.error().str().c_str());
        return 2;
      }
      cam = fit->camera;
    }

    nlohmann::json cj = {{"source", c.a}, {"sketch_from", bName}, {"yaw_deg", c.yaw},
                         {"elevation_deg", c.elevation}, {"lines", nlohmann::json::array()}};
    for (SketchJoint j : c.lines) cj["lines"].push_back(sketchJointName(j));
    RefineOptions opt = defaults;
    opt.threads = threads;
    auto unedited = measureRefinement(segA, segA, *roles, doc, cam, opt.contacts);
    cj["unedited"] = {{"initial_error_px", unedited.initialErrorPx}, {"closing_error_px", unedited.closingErrorPx},
                      {"trajectory_error_px", unedited.trajectoryErrorPx}, {"jitter", unedited.jitter},
                      {"foot_skate_cm", unedited.footSkateCm}};
    // Every method, `repeats` runs each; the last run's metrics, the median time.
    // Process CPU time beside wall time: on a shared, loaded machine it is
    // close to what a run takes on an idle one (all threads of the run counted).
    auto cpuMs = [] {
      timespec ts;
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
      return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
    };
    std::vector<double> cpuSpline, cpuFrames, cpuPaper, posturePerRun;
    auto runMethod = [&](RefineMethod method, std::vector<double>& times) -> std::optional<RefineResult> {
      std::vector<double>& cpu = method == RefineMethod::Continuity ? cpuSpline
                                 : method == RefineMethod::ContinuityFrames ? cpuFrames : cpuPaper;
      RefineOptions mo = opt;
      mo.method = method;
      std::optional<RefineResult> last;
      for (int r = 0; r < std::max(1, repeats); ++r) {
        // Each run times the lines anew (refineSegment's own memo), as a first refinement of a sketch does.
        const double c0 = cpuMs();
        auto res = refineSegment(segA, *roles, doc, cam, mo);
        cpu.push_back(cpuMs() - c0);
        if (!res) {
          std::fprintf(stderr, "bench_refine: %s\n", res.error().str().c_str());
          return std::nullopt;
        }
        times.push_back(res->timing.totalMs);
        if (method == RefineMethod::Continuity) posturePerRun.push_back(res->timing.postureMs);
        last = std::move(*res);
      }
      return last;
    };
    {  // Diagnostic: end postures and blending alone (no lines, no plants), how much jitter they add.
      SketchDocument endsOnly = doc;
      endsOnly.trajectories.clear();
      RefineOptions eo = opt;
      eo.plantFeet = false;
      auto ends = refineSegment(segA, *roles, endsOnly, cam, eo);
      if (ends)
        cj["ends_and_blend_only_jitter_vs_source"] = ends->metrics.jitter / std::max(ends->metrics.sourceJitter, 1e-12);
    }
    // The clip the sketch was drawn from: a line copied from a livelier
    // motion carries its higher jitter to whatever follows it.
    cj["drawn_from_jitter_vs_source"] = jitter(segB) / std::max(jitter(segA), 1e-12);
    std::vector<double> tSpline, tFrames, tPaper;
    auto spline = runMethod(RefineMethod::Continuity, tSpline);
    auto frames = framesMethod ? runMethod(RefineMethod::ContinuityFrames, tFrames) : spline;
    auto paper = runMethod(RefineMethod::PaperPerFrame, tPaper);
    if (!spline || !frames || !paper) return 2;
    (isExtra ? extraTimes : allTimes).insert((isExtra ? extraTimes : allTimes).end(), tSpline.begin(), tSpline.end());
    cj["continuity"] = metricsJson(*spline);
    cj["continuity"]["median_ms"] = median(tSpline);
    cj["continuity"]["median_cpu_ms"] = median(cpuSpline);
    cj["continuity"]["median_posture_ms"] = median(posturePerRun);
    // The fastest run: on a shared host other work only ever adds time, so
    // the least disturbed run is the steadiest figure to compare changes by.
    const double fastest = *std::min_element(tSpline.begin(), tSpline.end());
    cj["continuity"]["min_ms"] = fastest;
    cj["continuity"]["min_cpu_ms"] = *std::min_element(cpuSpline.begin(), cpuSpline.end());
    (isExtra ? extraMin : allMin).push_back(fastest);
    (isExtra ? extraCpu : allCpu).insert((isExtra ? extraCpu : allCpu).end(), cpuSpline.begin(), cpuSpline.end());
    cj["continuity_frames"] = metricsJson(*frames);
    cj["continuity_frames"]["median_ms"] = median(tFrames);
    cj["continuity_frames"]["median_cpu_ms"] = median(cpuFrames);
    cj["paper_perframe"] = metricsJson(*paper);
    cj["paper_perframe"]["median_ms"] = median(tPaper);
    cj["paper_perframe"]["median_cpu_ms"] = median(cpuPaper);
    auto ratio = [](double a, double b) { return a / std::max(b, 1e-12); };
    const RefineMetrics& sm = spline->metrics;
    cj["jitter_ratio_baseline_over_continuity"] = ratio(paper->metrics.jitter, sm.jitter);
    cj["jitter_ratio_continuity_over_source"] = ratio(sm.jitter, sm.sourceJitter);
    cj["jitter_ratio_baseline_over_continuity_frames"] = ratio(paper->metrics.jitter, frames->metrics.jitter);
    cj["jitter_ratio_continuity_frames_over_source"] = ratio(frames->metrics.jitter, sm.sourceJitter);
    // One line per case for reports: ms, trajectory px, end px, jitter ratios.
    cj["summary"] = {{"continuity",
                      {{"ms", median(tSpline)},
                       {"cpu_ms", median(cpuSpline)},
                       {"trajectory_px", sm.trajectoryErrorPx},
                       {"end_px", std::max(sm.initialErrorPx, sm.closingErrorPx)},
                       {"jitter_vs_source", ratio(sm.jitter, sm.sourceJitter)},
                       {"baseline_jitter_over_this", ratio(paper->metrics.jitter, sm.jitter)},
                       {"foot_skate_cm", sm.footSkateCm},
                       {"kept_plant_skate_cm", sm.keptPlantSkateCm},
                       {"source_kept_plant_skate_cm", sm.sourceKeptPlantSkateCm}}},
                     {"continuity_frames",
                      {{"ms", median(tFrames)},
                       {"cpu_ms", median(cpuFrames)},
                       {"trajectory_px", frames->metrics.trajectoryErrorPx},
                       {"end_px", std::max(frames->metrics.initialErrorPx, frames->metrics.closingErrorPx)},
                       {"jitter_vs_source", ratio(frames->metrics.jitter, sm.sourceJitter)},
                       {"baseline_jitter_over_this", ratio(paper->metrics.jitter, frames->metrics.jitter)},
                       {"foot_skate_cm", frames->metrics.footSkateCm},
                       {"kept_plant_skate_cm", frames->metrics.keptPlantSkateCm}}},
                     {"paper_perframe",
                      {{"ms", median(tPaper)},
                       {"cpu_ms", median(cpuPaper)},
                       {"trajectory_px", paper->metrics.trajectoryErrorPx},
                       {"end_px", std::max(paper->metrics.initialErrorPx, paper->metrics.closingErrorPx)},
                       {"jitter_vs_source", ratio(paper->metrics.jitter, sm.sourceJitter)},
                       {"foot_skate_cm", paper->metrics.footSkateCm},
                       {"kept_plant_skate_cm", paper->metrics.keptPlantSkateCm}}}};
    // Trajectory error of the default per line (which line limits a case).
    for (const Trajectory& t : doc.trajectories) {
      SketchDocument one = doc;
      one.trajectories = {t};
      cj["summary"]["continuity"]["per_line_px"][sketchJointName(t.joint)] =
          trajectoryErrorPx(spline->clip, segA, *roles, one, cam);
      cj["summary"]["paper_perframe"]["per_line_px"][sketchJointName(t.joint)] =
          trajectoryErrorPx(paper->clip, segA, *roles, one, cam);
    }
    out[isExtra ? "extra_cases" : "cases"].push_back(cj);
  }
  if (extraCases) {
    out["median_ms_extra_cases"] = median(extraTimes);
    out["median_cpu_ms_extra_cases"] = median(extraCpu);
    out["median_min_ms_extra_cases"] = median(extraMin);
  }
  out["median_ms_all_cases"] = median(allTimes);  // the default method (continuity)
  out["median_cpu_ms_all_cases"] = median(allCpu);
  out["median_min_ms_all_cases"] = median(allMin);  // per case its fastest run, then the median over cases
  std::cout << out.dump(2) << "\n";
  return 0;
}
