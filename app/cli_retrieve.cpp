// `motionsketch retrieve SKETCH [--db F] [--top K] [--method paper|default]
// [--duration S] [--duration-prior W] [--speed-weight W] [--json]`:
// sketch to ranked motion segments (docs/retrieval.md).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "motion/library.h"
#include "retrieval/sketch_retrieval.h"
#include "sketch/document.h"

namespace ms::cli {

namespace {

struct RetrieveArgs {
  std::string sketch, db, method = "default", pivot = "spine";
  int top = 10, threads = 2, rerank = RetrievalOptions{}.fit.candidates;
  double threshold = 10;
  double durationPrior = RetrievalOptions{}.prior.durationWeight, speedWeight = RetrievalOptions{}.prior.speedWeight;
  std::optional<double> trajectoryThreshold;
  std::optional<double> duration;  // seconds; overrides the sketch's "duration"
  bool json = false, noMirrored = false;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

int runRetrieve(const RetrieveArgs& a) {
  auto doc = loadSketch(a.sketch);
  if (!doc) {
    std::fprintf(stderr, "motionsketch: %s\n", doc.error().str().c_str());
    return kBadInput;
  }
  if (auto e = applyDurationOption(a.duration, *doc)) {
    std::fprintf(stderr, "motionsketch: %s\n", e->str().c_str());
    return kBadInput;
  }
  if (auto e = checkSketchForRetrieval(*doc, a.sketch)) {
    std::fprintf(stderr, "motionsketch: %s\n", e->str().c_str());
    return kBadInput;
  }
  auto t0 = Clock::now();
  int status = kOk;
  auto lib = openLibraryForCommand(a.db, LibraryMode::readOnly, status);
  if (!lib) return status;
  std::vector<Clip> clips = (*lib)->loadAllClips();
  double loadMs = msSince(t0);
  if (auto f = (*lib)->failure()) {
    std::fprintf(stderr, "motionsketch: %s\n", f->str().c_str());
    return kBadInput;
  }
  if (clips.empty()) {
    std::fprintf(stderr, "motionsketch: %s: the library is empty (motionsketch library import DIR)\n",
                 (*lib)->path().c_str());
    return kNothing;
  }
  auto t1 = Clock::now();
  RetrieverBuildOptions bo;
  bo.pivot = a.pivot == "root" ? PelvisPivot::root : PelvisPivot::spine;
  bo.threads = a.threads;
  SketchRetriever retriever = SketchRetriever::build(clips, bo);
  double buildMs = msSince(t1);

  RetrievalOptions o;
  o.method = a.method == "paper" ? RetrievalMethod::paper : RetrievalMethod::improved;
  o.top = a.top, o.threads = a.threads, o.postureThreshold = a.threshold;
  o.fit.candidates = a.rerank;
  o.includeMirrored = !a.noMirrored;
  o.trajectoryThreshold = a.trajectoryThreshold;
  o.prior.durationWeight = a.durationPrior, o.prior.speedWeight = a.speedWeight;
  RetrievalStats st;
  auto res = retriever.retrieve(*doc, o, &st, a.sketch);
  if (!res) {
    std::fprintf(stderr, "motionsketch: %s\n", res.error().str().c_str());
    return kBadInput;
  }
  for (const auto& n : st.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  if (a.json) {
    nlohmann::json j;
    j["method"] = retrievalMethodName(o.method);
    j["pelvis_pivot"] = pelvisPivotName(bo.pivot);
    j["frames"] = retriever.store().frames;
    j["results"] = nlohmann::json::array();
    for (const auto& r : *res) {
      const auto& c = r.camera;
      j["results"].push_back({{"clip", r.clip},
                              {"start_frame", r.startFrame},
                              {"end_frame", r.endFrame},
                              {"score", r.score},
                              {"initial_distance", r.initialDistance},
                              {"closing_distance", r.closingDistance},
                              {"trajectory_similarity", r.trajectorySimilarity},
                              {"mirrored", r.mirrored},
                              {"closing_laid_out", r.laidOutBy.has_value()},
                              {"pelvis_normal", {r.pelvisNormal.x, r.pelvisNormal.y, r.pelvisNormal.z}},
                              {"camera",
                               {{"rotation", {c.rotation.w, c.rotation.x, c.rotation.y, c.rotation.z}},
                                {"scale", c.scale},
                                {"offset", {c.offset.x, c.offset.y}}}}});
    }
    j["timing_ms"] = {{"total", st.totalMs},          {"posture", st.postureMs},
                      {"segments", st.segmentMs},     {"trajectory", st.trajectoryMs},
                      {"rerank", st.rerankMs},
                      {"load_library", loadMs},        {"build_features", buildMs}};
    j["candidates"] = {{"initial", st.initialHits}, {"closing", st.closingHits}, {"segments", st.candidateSegments}};
    j["notes"] = st.notes;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%zu results (%s method, %.1f ms over %d frames)\n", res->size(), retrievalMethodName(o.method),
                st.totalMs, retriever.store().frames);
    for (size_t i = 0; i < res->size(); ++i) {
      const auto& r = (*res)[i];
      std::printf("%2zu  %-40s frames %4d-%4d  score %7.3f  initial %6.3f  closing %6.3f  trajectory %.2f%s%s\n", i,
                  r.clip.c_str(), r.startFrame, r.endFrame, r.score, r.initialDistance, r.closingDistance,
                  r.trajectorySimilarity, r.mirrored ? "  mirrored" : "", r.laidOutBy ? "  closing beside" : "");
    }
  }
  return res->empty() ? kNothing : kOk;
}

void addRetrieveCommands(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<RetrieveArgs>();
  auto* cmd = app.add_subcommand("retrieve", "Sketch to ranked motion segments of the library");
  cmd->add_option("sketch", args->sketch, "Sketch document (*.msketch.json)")->required();
  cmd->add_option("--db", args->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  cmd->add_option("--top", args->top, "Results to return")->check(CLI::PositiveNumber);
  cmd->add_option("--method", args->method, "paper (section 4 as written) or default (improved)")
      ->check(CLI::IsMember({"paper", "default"}));
  cmd->add_option("--pelvis-pivot", args->pivot, "Pelvis plane through the hips and: spine (default) or root (paper)")
      ->check(CLI::IsMember({"spine", "root"}));
  cmd->add_option("--threshold", args->threshold, "Paper method: posture distance threshold of a hit");
  cmd->add_option("--trajectory-threshold", args->trajectoryThreshold,
                  "Trajectory similarity to accept (default: the sketch's, 0.7)");
  cmd->add_option("--threads", args->threads, "Search threads")->check(CLI::PositiveNumber);
  cmd->add_option("--rerank", args->rerank,
                  "Default method: best segments re-ranked by a camera fit to the whole sketch (0 = off)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration-prior", args->durationPrior,
                  "Default method: cost (nats) of a segment shorter than 1 s, per ln(1 s / duration) (0 = off)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option(
         "--speed-weight", args->speedWeight,
         "Default method: cost (nats) of lines drawn longer than the segment's paths, per ln of the ratio (0 = off)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--duration", args->duration,
                  "How long the motion takes, seconds (default: the sketch's \"duration\", else any)");
  cmd->add_flag("--no-mirrored", args->noMirrored, "Search the library's clips only, not their mirror images");
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(cmd, [args] { return runRetrieve(*args); });
}

}  // namespace

static const CommandFamily kFamily("retrieve", &addRetrieveCommands);

}  // namespace ms::cli
