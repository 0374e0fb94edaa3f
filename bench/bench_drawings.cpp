// Drawings as people make them (issue 22): held-out sketches in the artist's
// own proportions (bench/artist_sketch.h: legs 20-50% shorter or longer,
// hips and shoulders narrower or wider, a longer torso; some drawn in the
// skeleton's proportions), a hand's noise on figures and lines, of
// performances the library does not hold (the drawn clip is left out),
// some mirrored. Each case is retrieved and its best result refined under
// each figure reading (refine/posture.h FigureReading: proportions, the
// default; positions, the previous default; paper), and judged as its user
// would: the 3D end poses against the true ones (mean bone angle in the
// body's heading frame, degrees), the feet against the floor the source
// stands on, and the 2D agreement.
// Usage: bench_drawings [--cases N] [--seed S] [--data DIR] [--artist-share F] [--mirror-share F]
//                       [--readings proportions,positions,paper] [--beside H [--beside-lines-stay]] [--layout 0|1]
//                       [--elevation-from-bones 0|1] [--habits 0|1|legs|...] [--dump-dir D] [--leg-splay 0|1]
//                       [--limb-lengthening 0|1] [--posture-hips 0|1] -> JSON on stdout
// --leg-splay 0: the figures read with the legs as drawn (RefineOptions::legSplayFromTpose and
// RetrievalOptions::proportions.legSplay off). --limb-lengthening 0: the limbs read as long as drawn
// (RefineOptions::limbLengtheningFromTpose and RetrievalOptions::proportions.limbLengthening off).
// --posture-hips 0|1: refinement reads the postures' narrowed hips or not (RefineOptions::
// postureHipsFromShoulders; retrieval's proportions.postureHips stays at its default, off).
// --habits 1: every drawing drawn with a hand's habits (artist_sketch.h DrawingHabits: legs splayed, hanging
// arms longer, the postures' hips narrower, shoulders sloping), the same drawings otherwise; each case
// reports its habit amounts; --habits legs|arms|hips|shoulders: that habit alone.
// --dump-dir D: each case's sketch written to D/case_N.msketch.json.
// --elevation-from-bones 0: the proportions reading keeps retrieval's view elevation
// (RefineOptions::elevationFromBones); each case reports view_turn_deg, how far the view was turned.
// --beside H: motions in place drawn with the closing figure H figure heights beside the first
// (artist_sketch.h DrawingOptions::besideInPlace). Besides the 3D pose and the floor, each case reports
// the root's added travel: the horizontal distance between the refined motion's root displacement (first
// to last frame) and the source segment's, cm (a closing figure drawn beside read as travel slides the body).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "bench/bench_stats.h"
#include "bench/artist_sketch.h"
#include "bench/habits_json.h"
#include "motion/bvh.h"
#include "refine/refine.h"
#include "retrieval/sketch_retrieval.h"

using namespace ms;

namespace {

using bench::median;
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

struct Tally {
  int n = 0, floorOk = 0, poseOk = 0, lowOk = 0, belowOk = 0;
  std::vector<double> pose, poseRetrieved, lift, below, endPx, linePx, readLinePx, angle, ms, jitterRatio;
  std::vector<double> addedTravel;
};

// The horizontal distance between two clips' root displacements from first to last frame.
double addedTravelCm(const Clip& refined, const Clip& source, int root) {
  return length(rootTravel(refined, root) - rootTravel(source, root));
}

}  // namespace

int main(int argc, char** argv) {
  int cases = 40;
  unsigned seed = 1;
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  bench::DrawingOptions drawing;
  std::string dumpDir;  // --dump-dir D: each case's sketch written to D/case_N.msketch.json
  bool layout = true;  // RetrievalOptions::layout (off: the figures' placement is always travel)
  bool elevationFromBones = RefineOptions{}.elevationFromBones;
  bool legSplay = RefineOptions{}.legSplayFromTpose;  // --leg-splay 0|1: retrieval's and refinement's alike
  bool limbLengthening = RefineOptions{}.limbLengtheningFromTpose;  // --limb-lengthening 0|1: the same
  bool postureHips = RefineOptions{}.postureHipsFromShoulders;      // --posture-hips 0|1: refinement's
  std::vector<std::string> readings = {"proportions", "positions", "paper"};
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--cases"))
      cases = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed"))
      seed = unsigned(std::atol(argv[++i]));
    else if (!std::strcmp(argv[i], "--data"))
      data = argv[++i];
    else if (!std::strcmp(argv[i], "--artist-share"))
      drawing.artistShare = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--mirror-share"))
      drawing.mirrorShare = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--beside"))
      drawing.besideInPlace = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--beside-lines-stay"))
      drawing.besideLinesFollow = false;
    else if (!std::strcmp(argv[i], "--dump-dir"))
      dumpDir = argv[++i];
    else if (!std::strcmp(argv[i], "--habits")) {
      if (!bench::parseHabitsFlag(argv[++i], drawing)) {
        std::fprintf(stderr, "bench_drawings: --habits takes 0, 1, legs, arms, hips or shoulders\n");
        return 2;
      }
    }
    else if (!std::strcmp(argv[i], "--layout"))
      layout = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--elevation-from-bones"))
      elevationFromBones = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--leg-splay"))
      legSplay = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--limb-lengthening"))
      limbLengthening = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--posture-hips"))
      postureHips = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--readings")) {
      readings.clear();
      std::stringstream ss(argv[++i]);
      for (std::string r; std::getline(ss, r, ',');) readings.push_back(r);
    }
  }
  std::vector<std::string> paths;
  if (std::filesystem::is_directory(data))
    for (const auto& e : std::filesystem::directory_iterator(data))
      if (e.path().extension() == ".bvh") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<Clip> clips;
  for (const auto& p : paths) {
    auto c = loadBvhClip(p);
    if (!c) {
      std::fprintf(stderr, "bench_drawings: %s\n", c.error().str().c_str());
      return 2;
    }
    clips.push_back(std::move(*c));
  }
  if (clips.empty()) {
    std::fprintf(stderr, "bench_drawings: no BVH clips in %s\n", data.c_str());
    return 2;
  }
  auto roles = mapJointRoles(*clips[0].skeleton);
  if (!roles) {
    std::fprintf(stderr, "bench_drawings: %s\n", roles.error().str().c_str());
    return 2;
  }
  std::mt19937 rng(seed);
  nlohmann::json out = {{"benchmark", "drawings"},
                        {"seed", seed},
                        {"artist_share", drawing.artistShare},
                        {"mirror_share", drawing.mirrorShare},
                        {"figure_jitter_px", drawing.figureJitterPx},
                        {"bone_error", drawing.boneError},
                        {"line_wobble_px", drawing.lineWobblePx},
                        {"beside", drawing.besideInPlace},
                        {"habits", drawing.habits ? (drawing.habitOnly.empty() ? "all" : drawing.habitOnly) : "none"},
                        {"elevation_from_bones", elevationFromBones},
                        {"leg_splay", legSplay},
                        {"limb_lengthening", limbLengthening},
                        {"posture_hips", postureHips},
                        {"cases", nlohmann::json::array()}};
  std::map<std::string, Tally> tally;
  int retrieved = 0, top1 = 0, top5 = 0;
  for (int q = 0; q < cases; ++q) {
    const Clip& b = clips[std::uniform_int_distribution<size_t>(0, clips.size() - 1)(rng)];
    const bench::Drawing d = bench::drawPerformance(b, *roles, rng, drawing);
    std::vector<Clip> others;
    for (const Clip& c : clips)
      if (c.name != b.name) others.push_back(c);
    SketchRetriever retriever = SketchRetriever::build(others);
    RetrievalOptions ro;
    ro.top = 5;
    ro.layout.enabled = layout;
    ro.proportions.legSplay = legSplay;
    ro.proportions.limbLengthening = limbLengthening;
    auto res = retriever.retrieve(d.doc, ro);
    nlohmann::json cj = {{"sketch_from", b.name},
                         {"frames", {d.startFrame, d.endFrame}},
                         {"mirrored", d.mirrored},
                         {"artist", d.artist},
                         {"beside", d.beside},
                         {"yaw_deg", d.yawDegrees},
                         {"elevation_deg", d.elevationDegrees},
                         {"lines", nlohmann::json::array()}};
    for (SketchJoint j : d.lines) cj["lines"].push_back(sketchJointName(j));
    if (d.artist)
      cj["style"] = {{"legs", d.style.legs}, {"arms", d.style.arms}, {"torso", d.style.torso},
                     {"head", d.style.head}, {"hips", d.style.hips}, {"shoulders", d.style.shoulders}};
    if (d.habits) cj["habits"] = bench::habitsJson(*d.habits);
    if (!dumpDir.empty()) saveSketch(d.doc, dumpDir + "/case_" + std::to_string(q) + ".msketch.json");
    if (!res || res->empty()) {
      cj["error"] = res ? "no result" : res.error().str();
      out["cases"].push_back(cj);
      continue;
    }
    ++retrieved;
    const std::string want = bench::actionClass(b.name);
    top1 += bench::actionClass(res->front().clip) == want;
    bool inTop5 = false;
    for (const RetrievalResult& r : *res) inTop5 = inTop5 || bench::actionClass(r.clip) == want;
    top5 += inTop5;
    const RetrievalResult& chosen = res->front();
    cj["retrieved"] = {{"clip", chosen.clip},
                       {"frames", {chosen.startFrame, chosen.endFrame}},
                       {"mirrored", chosen.mirrored},
                       {"closing_laid_out", chosen.laidOutBy.has_value()}};
    const Clip* a = nullptr;
    for (const auto& c : clips)
      if (c.name == chosen.clip) a = &c;
    const Clip segA = chosen.mirrored ? mirrorClip(subClip(*a, chosen.startFrame, chosen.endFrame))
                                      : subClip(*a, chosen.startFrame, chosen.endFrame);
    const int lastA = segA.frameCount - 1, lastT = d.truth.frameCount - 1;
    const double retrievedPose = 0.5 * (bench::poseAngleDegrees(segA, 0, d.truth, 0, *roles) +
                                        bench::poseAngleDegrees(segA, lastA, d.truth, lastT, *roles));
    cj["retrieved"]["pose_error_deg"] = retrievedPose;
    const std::vector<double> lowSource = bench::lowestJointHeights(segA);
    const double floor = *std::min_element(lowSource.begin(), lowSource.end());
    for (const std::string& name : readings) {
      RefineOptions o;
      if (name == "positions")
        o.posture.reading = FigureReading::Positions;
      else if (name == "paper")
        o.posture.reading = FigureReading::Paper;
      o.closingLaidOut = chosen.laidOutBy.has_value();  // as the program refines the result it found
      o.elevationFromBones = elevationFromBones;
      o.legSplayFromTpose = legSplay;
      o.limbLengtheningFromTpose = limbLengthening;
      o.postureHipsFromShoulders = postureHips;
      auto r = refineSegment(segA, *roles, d.doc, chosen.camera, o);
      if (!r) {
        cj[name] = {{"error", r.error().str()}};
        continue;
      }
      const RefineMetrics& m = r->metrics;
      const double pose = 0.5 * (bench::poseAngleDegrees(r->clip, 0, d.truth, 0, *roles) +
                                 bench::poseAngleDegrees(r->clip, lastA, d.truth, lastT, *roles));
      const std::vector<double> low = bench::lowestJointHeights(r->clip);
      const double lift = median(low) - median(lowSource);
      const double below = floor - *std::min_element(low.begin(), low.end());
      const double angle = 0.5 * (m.initialAgreement.meanAngleDegrees + m.closingAgreement.meanAngleDegrees);
      Tally& t = tally[name];
      ++t.n;
      t.lowOk += lift <= 3, t.belowOk += below <= 2, t.floorOk += lift <= 3 && below <= 2;
      t.poseOk += pose <= retrievedPose + 2;
      t.pose.push_back(pose), t.poseRetrieved.push_back(retrievedPose), t.lift.push_back(lift);
      t.below.push_back(below), t.endPx.push_back(std::max(m.initialErrorPx, m.closingErrorPx));
      t.linePx.push_back(m.trajectoryErrorPx), t.readLinePx.push_back(m.readTrajectoryErrorPx);
      t.angle.push_back(angle), t.ms.push_back(r->timing.totalMs);
      t.jitterRatio.push_back(m.jitter / std::max(m.sourceJitter, 1e-12));
      const double added = addedTravelCm(r->clip, segA, (*roles)[SketchJoint::root]);
      t.addedTravel.push_back(added);
      // Per posture bone (sketchBones() order), the end poses' mean angle to the true poses: refined and retrieved.
      nlohmann::json byBone = nlohmann::json::array();
      {
        const auto r0 = bench::poseBoneAnglesDegrees(r->clip, 0, d.truth, 0, *roles),
                   r1 = bench::poseBoneAnglesDegrees(r->clip, lastA, d.truth, lastT, *roles),
                   s0 = bench::poseBoneAnglesDegrees(segA, 0, d.truth, 0, *roles),
                   s1 = bench::poseBoneAnglesDegrees(segA, lastA, d.truth, lastT, *roles);
        for (size_t k = 0; k < r0.size() && k < r1.size() && k < s0.size() && k < s1.size(); ++k)
          byBone.push_back({0.5 * (r0[k] + r1[k]), 0.5 * (s0[k] + s1[k])});
      }
      cj[name] = {{"pose_error_deg", pose},
                  {"pose_error_by_bone_deg", byBone},
                  {"lowest_joint_lift_cm", lift},
                  {"below_floor_cm", below},
                  {"end_px", std::max(m.initialErrorPx, m.closingErrorPx)},
                  {"trajectory_px", m.trajectoryErrorPx},
                  {"read_trajectory_px", m.readTrajectoryErrorPx},
                  {"bone_angle_deg", angle},
                  {"unmet_bones", m.initialAgreement.unmet.size() + m.closingAgreement.unmet.size()},
                  {"unmet", {{"initial", m.initialAgreement.unmet}, {"closing", m.closingAgreement.unmet}}},
                  {"jitter_vs_source", m.jitter / std::max(m.sourceJitter, 1e-12)},
                  {"added_travel_cm", added},
                  {"view_turn_deg", ms::angle(conjugate(chosen.camera.rotation) * r->camera.rotation) * 180 / M_PI},
                  {"ms", r->timing.totalMs}};
    }
    out["cases"].push_back(cj);
    std::fprintf(stderr, "\r%d/%d", q + 1, cases);
  }
  std::fprintf(stderr, "\n");
  nlohmann::json summary = {{"retrieved_cases", retrieved},
                            {"first_result_same_action", retrieved ? double(top1) / retrieved : 0.0},
                            {"top5_same_action", retrieved ? double(top5) / retrieved : 0.0}};
  for (const auto& [name, t] : tally) {
    auto share = [&](int k) { return t.n ? double(k) / t.n : 0.0; };
    summary[name] = {{"cases", t.n},
                     {"feet_on_floor", share(t.floorOk)},
                     {"lowest_joint_within_3cm", share(t.lowOk)},
                     {"nothing_2cm_below_floor", share(t.belowOk)},
                     {"pose_no_worse_than_retrieved", share(t.poseOk)},
                     {"mean_pose_error_deg", mean(t.pose)},
                     {"mean_retrieved_pose_error_deg", mean(t.poseRetrieved)},
                     {"median_lowest_joint_lift_cm", median(t.lift)},
                     {"median_end_px", median(t.endPx)},
                     {"median_trajectory_px", median(t.linePx)},
                     {"median_read_trajectory_px", median(t.readLinePx)},
                     {"mean_bone_angle_deg", mean(t.angle)},
                     {"median_jitter_vs_source", median(t.jitterRatio)},
                     {"median_added_travel_cm", median(t.addedTravel)},
                     {"mean_added_travel_cm", mean(t.addedTravel)},
                     {"median_ms", median(t.ms)}};
  }
  out["summary"] = summary;
  std::cout << out.dump(1) << "\n";
  return 0;
}
