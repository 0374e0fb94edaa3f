// `motionsketch refine SKETCH [--db F] [--result K] --out OUT.bvh [--json]`
// (docs/CONTRACTS.md): takes retrieval result K, refines it to the sketch
// (refine/refine.h) and writes the motion on the source skeleton: BVH, or
// glTF 2.0 when OUT ends in .gltf (embedded buffer) or .glb (binary),
// motion/gltf_write.h.
// `--clip NAME --start S --end E` names the segment directly instead; the
// camera is then fitted to the sketch's initial and closing figures.
#include <algorithm>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "motion/bvh.h"
#include "motion/bvh_layout.h"
#include "motion/clip_ops.h"
#include "motion/mirror.h"
#include "motion/gltf_write.h"
#include "motion/library.h"
#include "refine/fit_camera.h"
#include "refine/refine.h"
#include "retrieval/sketch_retrieval.h"
#include "sketch/document.h"

namespace ms::cli {

namespace {

struct RefineArgs {
  std::string sketch, db, out, clip, method = "continuity", lineTiming = "minimum-jerk", blend = "character",
                                    bvhLayout = "source";
  std::string figures = "proportions";
  int result = 0, start = -1, end = -1, threads = RefineOptions{}.threads;
  double lowPassHz = RefineOptions{}.sourceLowPassHz;
  std::optional<double> duration;  // seconds; overrides the sketch's "duration"
  bool json = false;
};

struct ChosenSegment {
  std::string clip;
  int start = 0, end = 0;  // inclusive frames of the library clip
  Clip segment;  // mirrorClip of the library segment when `mirrored`
  bool mirrored = false;
  bool closingLaidOut = false;  // retrieval found it with the closing figure drawn beside the first
  SketchCamera camera;
  double cameraFitPx = -1;  // RMS of the fitted camera; -1 when retrieval gave the camera
};

// The one place that asks retrieval (issue 4) for result K. Until the
// retrieval module is merged this reports that the segment must be named.
Expected<ChosenSegment> retrieveResult(const Library& lib, const SketchDocument& doc, int k, int threads,
                                       const std::string& sketchPath) {
  if (k < 0) return Error{sketchPath, 0, "--result", "must be 0 or more"};
  std::vector<Clip> clips = lib.loadAllClips();
  if (clips.empty())
    return Error{lib.path(), 0, "", "the library is empty; import BVH files with `motionsketch library import DIR`"};
  RetrieverBuildOptions build;
  build.threads = threads;
  SketchRetriever retriever = SketchRetriever::build(clips, build);
  RetrievalOptions opt;
  opt.top = k + 1;
  opt.threads = threads;
  auto results = retriever.retrieve(doc, opt, nullptr, sketchPath);
  if (!results) return results.error();
  if (int(results->size()) <= k)
    return Error{sketchPath, 0, "--result",
                 "retrieval found " + std::to_string(results->size()) + " result(s), result " + std::to_string(k) +
                     " requested"};
  const RetrievalResult& r = (*results)[size_t(k)];
  auto it = std::find_if(clips.begin(), clips.end(), [&](const Clip& c) { return c.name == r.clip; });
  if (it == clips.end()) return Error{lib.path(), 0, "", "retrieved clip '" + r.clip + "' is not in the library"};
  ChosenSegment c;
  c.clip = r.clip;
  c.start = r.startFrame;
  c.end = r.endFrame;
  c.segment = subClip(*it, r.startFrame, r.endFrame);
  // A mirrored result's camera projects the mirrored segment (the other
  // hand) onto the sketch: that is what is refined and written.
  c.mirrored = r.mirrored;
  if (r.mirrored) c.segment = mirrorClip(c.segment);
  c.camera = r.camera;
  c.closingLaidOut = r.laidOutBy.has_value();
  return c;
}

Expected<ChosenSegment> explicitSegment(const Library& lib, const SketchDocument& doc, const RefineArgs& a,
                                        const JointRoles*& rolesOut, Expected<JointRoles>& roles) {
  auto clip = lib.loadClip(a.clip);
  if (!clip) return Error{lib.path(), 0, "--clip", "no clip named '" + a.clip + "' in the library"};
  if (a.start < 0 || a.end <= a.start || a.end >= clip->frameCount)
    return Error{"", 0, "--start/--end",
                 "need 0 <= start < end < " + std::to_string(clip->frameCount) + " (frames of " + a.clip + "), got " +
                     std::to_string(a.start) + ".." + std::to_string(a.end)};
  roles = mapJointRoles(*clip->skeleton);
  if (!roles) return roles.error();
  rolesOut = &*roles;
  ChosenSegment c;
  c.clip = a.clip, c.start = a.start, c.end = a.end;
  c.segment = subClip(*clip, a.start, a.end);
  auto fit = fitSketchCamera(c.segment, *roles, doc);
  if (!fit) return fit.error();
  c.camera = fit->camera;
  c.cameraFitPx = fit->rmsPx;
  return c;
}

// refine --json's report of the refined motion `r` of `chosen` under `opt`; `asked`: the sketch's duration.
nlohmann::json refineReport(const RefineArgs& a, const ChosenSegment& chosen, const RefineResult& r,
                            const RefineOptions& opt, const SegmentRetiming& retiming, std::optional<double> asked) {
  const RefineMetrics& m = r.metrics;
  auto agreement = [](const FigureAgreement& f) {
    return nlohmann::json{{"bones", f.bones},
                          {"mean_bone_angle_deg", f.meanAngleDegrees},
                          {"mean_foreshortening_error", f.meanForeshorteningError},
                          {"unmet", f.unmet}};
  };
  return {{"clip", chosen.clip},
          {"start_frame", chosen.start},
          {"end_frame", chosen.end},
          {"mirrored", chosen.mirrored},
          {"closing_laid_out", r.laidOutBy.has_value()},
          {"out", a.out},
          {"bvh_layout", a.bvhLayout},
          {"method", refineMethodName(opt.method)},
          {"line_timing", lineTimingName(opt.lineTiming.mode)},
          {"blend", blendSpaceName(opt.blendSpace)},
          {"low_pass_hz", opt.sourceLowPassHz},
          {"duration",
           {{"asked", asked ? nlohmann::json(*asked) : nlohmann::json()},
            {"segment_seconds", retiming.fromSeconds},
            {"seconds", retiming.toSeconds},
            {"retimed", retiming.clip.has_value()},
            {"note", retiming.note}}},
          {"metrics",
           {{"initial_error_px", m.initialErrorPx},
            {"closing_error_px", m.closingErrorPx},
            {"trajectory_error_px", m.trajectoryErrorPx},
            {"trajectory_arc_fraction_error_px", m.trajectoryArcFractionErrorPx},
            {"trajectory_nearest_error_px", m.trajectoryNearestErrorPx},
            {"jitter", m.jitter},
            {"source_jitter", m.sourceJitter},
            {"foot_skate_cm", m.footSkateCm},
            {"source_foot_skate_cm", m.sourceFootSkateCm},
            {"max_bone_length_change", m.maxBoneLengthChange},
            {"read_trajectory_error_px", m.readTrajectoryErrorPx}}},
          {"figures",
           {{"reading", figureReadingName(r.reading)},
            {"asked", figureReadingName(opt.posture.reading)},
            {"initial", agreement(m.initialAgreement)},
            {"closing", agreement(m.closingAgreement)}}},
          {"camera",
           {{"scale", r.camera.scale},
            {"given_scale", chosen.camera.scale},
            {"fit_rms_px", chosen.cameraFitPx < 0 ? nlohmann::json() : nlohmann::json(chosen.cameraFitPx)}}},
          {"timing_ms",
           {{"total", r.timing.totalMs},
            {"posture", r.timing.postureMs},
            {"blend", r.timing.blendMs},
            {"trajectory", r.timing.trajectoryMs}}}};
}

int runRefine(const RefineArgs& a) {
  auto fail = [](const Error& e) {
    std::fprintf(stderr, "motionsketch refine: %s\n", e.str().c_str());
    return kBadInput;
  };
  auto doc = loadSketch(a.sketch);
  if (!doc) return fail(doc.error());
  if (auto e = applyDurationOption(a.duration, *doc)) return fail(*e);
  auto method = refineMethodFromName(a.method);
  if (!method) return fail(method.error());
  auto blend = blendSpaceFromName(a.blend);
  if (!blend) {
    Error e = blend.error();
    e.field = "--blend";
    return fail(e);
  }
  auto layout = bvhLayoutFromName(a.bvhLayout);
  if (!layout) return fail(layout.error());
  if (a.lineTiming != "minimum-jerk" && a.lineTiming != "arc-fraction")
    return fail(Error{"", 0, "--line-timing", "unknown '" + a.lineTiming + "' (minimum-jerk or arc-fraction)"});
  const std::optional<FigureReading> reading = figureReadingFromName(a.figures);
  if (!reading)
    return fail(Error{"", 0, "--figures", "unknown '" + a.figures + "' (proportions, positions or paper)"});
  int status = kOk;
  auto lib = openLibraryForCommand(a.db, LibraryMode::readOnly, status);
  if (!lib) return status;

  Expected<JointRoles> roles = Error{};
  const JointRoles* rolesPtr = nullptr;
  Expected<ChosenSegment> chosen = a.clip.empty() ? retrieveResult(**lib, *doc, a.result, a.threads, a.sketch)
                                                  : explicitSegment(**lib, *doc, a, rolesPtr, roles);
  if (!chosen) return fail(chosen.error());
  if (!rolesPtr) {
    roles = mapJointRoles(*chosen->segment.skeleton);
    if (!roles) return fail(roles.error());
  }

  RefineOptions opt;
  opt.method = *method;
  opt.threads = a.threads;
  opt.blendSpace = *blend;
  opt.sourceLowPassHz = a.lowPassHz;
  opt.posture.reading = *reading;
  opt.lineTiming.mode = a.lineTiming == "arc-fraction" ? LineTiming::ArcFraction : LineTiming::MinimumJerk;
  opt.closingLaidOut = chosen->closingLaidOut;
  // With a duration, the segment played over it before refinement where that is safe (refine.h retimeSegment).
  const SegmentRetiming retiming = retimeSegment(chosen->segment, doc->durationSeconds);
  if (!retiming.note.empty()) std::fprintf(stderr, "note: %s\n", retiming.note.c_str());
  auto r = refineSegment(retiming.segmentOr(chosen->segment), *roles, *doc, chosen->camera, opt);
  if (!r) {
    Error e = r.error();
    e.file = a.sketch;
    return fail(e);
  }
  r->clip.name = chosen->clip + (chosen->mirrored ? "_mirrored" : "") + "_refined";
  // On the source clip's own hierarchy (its OFFSETs and End Sites), not the library skeleton's.
  auto own = (*lib)->clipSkeleton(chosen->clip);
  if (own) r->clip = withOwnHierarchy(r->clip, *own);
  if (auto e = isGltfPath(a.out) ? saveGltfFile(r->clip, a.out) : saveBvhFileAs(r->clip, a.out, *layout))
    return fail(*e);

  const RefineMetrics& m = r->metrics;
  if (a.json) {
    std::cout << refineReport(a, *chosen, *r, opt, retiming, doc->durationSeconds).dump() << "\n";
  } else {
    std::printf("%s%s frames %d..%d refined (%s) -> %s\n  initial %.2f px, closing %.2f px, trajectories %.2f px, "
                "jitter %.3f (source %.3f)\n",
                chosen->clip.c_str(), chosen->mirrored ? " (mirrored)" : "", chosen->start, chosen->end,
                refineMethodName(*method), a.out.c_str(),
                m.initialErrorPx, m.closingErrorPx, m.trajectoryErrorPx, m.jitter, m.sourceJitter);
  }
  return kOk;
}

void addRefineCommands(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<RefineArgs>();
  auto* cmd = app.add_subcommand("refine", "Refine a retrieved motion segment to a sketch and write it as BVH or glTF");
  cmd->add_option("sketch", args->sketch, "Sketch document (*.msketch.json)")->required();
  cmd->add_option("--db", args->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  cmd->add_option("--result", args->result, "Retrieval result to refine (0 = best)");
  cmd->add_option("--out", args->out, "Output file: .bvh, or .gltf / .glb for glTF 2.0")->required();
  cmd->add_option("--bvh-layout", args->bvhLayout,
                  "source (default: the source clip's own hierarchy, channels and End Sites) or common (six channels "
                  "on the root, three rotations elsewhere, offsets as bone vectors: what every reader takes alike)");
  cmd->add_option("--duration", args->duration,
                  "How long the motion takes, seconds (default: the sketch's \"duration\"); retrieval looks for it "
                  "and the segment is retimed to it when within 1.5x of its own");
  cmd->add_option("--clip", args->clip, "Refine this library clip's segment instead of a retrieval result");
  cmd->add_option("--start", args->start, "First frame of the --clip segment (0-based)");
  cmd->add_option("--end", args->end, "Last frame of the --clip segment (inclusive)");
  cmd->add_option("--method", args->method,
                  "continuity (default: smooth spline displacement), continuity-frames (every frame's joints free) or "
                  "paper-perframe (the paper's per-frame IK)");
  cmd->add_option("--line-timing", args->lineTiming,
                  "minimum-jerk (default: each frame's point on a drawn line by the least jerk) or arc-fraction "
                  "(the source's pace along its own path)");
  cmd->add_option("--blend", args->blend,
                  "character (default: the end changes blended in the character frame) or local (on each joint's "
                  "own rotation, the previous blend)");
  cmd->add_option("--low-pass", args->lowPassHz,
                  "Cleanup low-pass of the retrieved segment before refining, Hz (default 6; 0 = the capture as "
                  "it is)")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--threads", args->threads,
                  "Threads for retrieval and refinement (default 2: the closing posture beside the initial one)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--figures", args->figures,
                  "How the end figures are read: proportions (default: each bone's direction and foreshortening "
                  "against the T-pose, feet on the floor), positions (the drawn joint positions, the previous "
                  "default) or paper (the paper's posture terms alone)");
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(cmd, [args] { return runRefine(*args); });
}

}  // namespace

static const CommandFamily kFamily("refine", &addRefineCommands);

}  // namespace ms::cli
