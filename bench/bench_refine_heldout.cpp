// Held-out benchmark of the whole `motionsketch refine SKETCH` path (issue 5):
// a sketch drawn from a random segment of clip B (a perfect artist's
// projection: random yaw all around, some elevation, a 1000 px high figure,
// two trajectory lines on random limb ends), retrieval over the library
// *without* B (so there is something to correct), then refinement of the best remaining result under retrieval's
// camera, exactly as the command does. Reports per case and the share of
// cases inside each of the bars, for the default method and the
// per-frame baseline on the same inputs. None of these cases is tuned on.
// Data: ../shared/data/bandai-namco-1 (Bandai Namco, 30 fps, cm).
// Usage: bench_refine_heldout [--cases N] [--seed S] [--data DIR] [--dump-dir DIR]   -> JSON on stdout
// (--dump-dir writes each case's sketch, case_NN.msketch.json, to run `motionsketch refine` on it against a
// library without the sketch's clip; the RefineOptions knobs of bench/refine_knobs.h change the default
// method's knobs, for both methods; --line-noise PX [--line-noise-seed S] adds a hand's low-frequency wobble to every
// drawn line, testsupport/pen_wobble.h; --figure-jitter PX and --bone-error F a hand's noise on the figures;
// --lines moving puts the two lines on the limb ends that travel farthest instead of two at random, --lines any on
// two distinct canonical joints at random (any of the 18: root, head, elbows, knees, toes too);
// --min-duration S retrieval's shortest segment; --duration-prior W, --duration-prior-seconds S, --speed-weight W,
// --speed-floor F retrieval's over-short segment costs (RetrievalOptions); --joint-jitter 1 adds, per case, the four
// joints whose jitter the edit raised most, [name, result, source, baseline]; --redraw 1 adds, per case, an overdraw of
// the middle of the first line (a bump of 4% of the figure's height between its arc fractions 0.35 and 0.65,
// refine/redraw.h) and how much of the motion it changed inside and outside the frames timed on that part, with
// --keep-timing 0 (re-time the whole line), --keep-motion 0 (re-refine every frame), --fade F,
// --fade-tolerance PX (EditOptions))
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "bench/bench_stats.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/mirror.h"
#include "refine/metrics.h"
#include "bench/refine_knobs.h"
#include "refine/refine.h"
#include "refine/line_timing.h"
#include "testsupport/pen_wobble.h"
#include "refine/redraw.h"
#include "refine/trajectory.h"
#include "testsupport/refine_sketch.h"
#include "retrieval/sketch_retrieval.h"
#include "testsupport/synthetic_sketch.h"

using namespace ms;

namespace {

using bench::median;

// Length of a polyline of points with .x and .y (canvas px).
template <class Points>
double polylineLength(const Points& pts) {
  double L = 0;
  for (size_t i = 1; i < pts.size(); ++i) L += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  return L;
}

// World positions of the canonical joints in every frame, file units.
std::vector<std::vector<Vec3>> canonicalPositions(const Clip& clip, const JointRoles& roles) {
  std::vector<std::vector<Vec3>> out;
  for (int f = 0; f < clip.frameCount; ++f) {
    const std::vector<Vec3> P = framePositions(clip, f);
    std::vector<Vec3> row;
    for (int j = 0; j < kSketchJointCount; ++j)
      if (roles.has(SketchJoint(j))) row.push_back(P[roles[SketchJoint(j)]]);
    out.push_back(std::move(row));
  }
  return out;
}

// Largest distance of a stroke point to a polyline, px.
double farthestFromPath(const std::vector<InkPoint>& stroke, const std::vector<Vec2>& path) {
  double farthest = 0;
  for (const InkPoint& q : stroke) {
    double best = 1e300;
    for (size_t i = 1; i < path.size(); ++i) {
      const Vec2 a = path[i - 1], d = path[i] - a, p{q.x, q.y};
      const double dd = dot(d, d), t = dd > 0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
      best = std::min(best, length(p - (a + d * t)));
    }
    farthest = std::max(farthest, best);
  }
  return farthest;
}

// --redraw 1: the artist overdraws the middle of the first line (its arc
// fractions 0.35 to 0.65) with a bump of 40 px (4% of the 1000 px figure)
// across that part's chord (refine/redraw.h overdrawTrajectory, under
// --keep-timing / --keep-motion: EditOptions). Frames whose drawn point, in the
// unedited refinement's timing, lies on that part are "inside"; frames at
// least 3 frames from every inside frame are "outside". Reports the RMS
// change of the canonical joints (cm) inside and outside and the largest
// outside (an edit is local when the outside barely moves), how far the
// outside frames' drawn points moved along the line (px), how far the stroke
// passes from the edited joint's new path (the largest distance of a stroke
// point, px: a motion that cuts across the bump leaves its top far away), the
// edited sketch's line error and jitter, and the redraw's time.
nlohmann::json measureOverdraw(const Clip& segA, const JointRoles& roles, const SketchDocument& doc,
                               const SketchCamera& camera, const RefineOptions& o, const EditOptions& edit) {
  const Trajectory& tr = doc.trajectories[0];
  const std::vector<Vec2> line = strokePolyline(tr.points);
  const std::vector<double> u = arcFractions(line);
  size_t ia = 0, ib = 0;
  while (ia + 1 < u.size() && u[ia] < 0.35) ++ia;
  while (ib + 1 < u.size() && u[ib] < 0.65) ++ib;
  const Vec2 chord = line[ib] - line[ia];
  const double chordLen = length(chord);
  if (ib <= ia + 1 || chordLen < 1.0) return {{"skipped", "the line's middle is too short"}};
  const Vec2 normal{-chord.y / chordLen, chord.x / chordLen};
  std::vector<InkPoint> stroke;
  for (size_t i = ia; i <= ib; ++i) {
    const double t = (u[i] - u[ia]) / std::max(u[ib] - u[ia], 1e-12);
    InkPoint p = tr.points[i];
    p.x += 40.0 * std::sin(M_PI * t) * normal.x, p.y += 40.0 * std::sin(M_PI * t) * normal.y;
    stroke.push_back(p);
  }
  auto session = startEditSession(segA, roles, doc, camera, o);
  if (!session) return {{"error", session.error().str()}};
  session->edit = edit;
  const auto t0 = std::chrono::steady_clock::now();
  if (auto e = overdrawTrajectory(*session, 0, stroke)) return {{"error", e->str()}};
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const RefineResult &was = session->undoStack.back().result, &now = session->current.result;
  // Each frame's place along the line as drawn, and its point, before and
  // after the edit: the timings the two refinements used.
  auto placesAlong = [](const std::vector<InkPoint>& pts, const LineTime& t, std::vector<double>& arc) {
    const std::vector<Vec2> l = strokePolyline(pts);
    const std::vector<double> frac = arcFractions(l);
    const double total = polylineLength(pts);
    arc = measuredFrom(t, false, total).arc;
    std::vector<Vec2> out;
    for (double x : arc) out.push_back(pointAtArcFraction(l, frac, total > 0 ? x / total : 0.0));
    return out;
  };
  std::vector<double> arcBefore, arcAfter;
  const std::vector<Vec2> timed = placesAlong(tr.points, was.lineTimes[0], arcBefore);
  const std::vector<Vec2> timedAfter =
      placesAlong(session->current.sketch.trajectories[0].points, now.lineTimes[0], arcAfter);
  const double lineLength = polylineLength(tr.points);
  const int n = segA.frameCount;
  std::vector<char> inside(n, 0);
  for (int f = 0; f < n; ++f) inside[f] = arcBefore[f] >= u[ia] * lineLength && arcBefore[f] <= u[ib] * lineLength;
  const auto P0 = canonicalPositions(was.clip, roles), P1 = canonicalPositions(now.clip, roles);
  const int joints = std::max<int>(1, int(P0[0].size()));
  double sIn = 0, sOut = 0, maxOut = 0, shift2 = 0;
  int nIn = 0, nOut = 0;
  for (int f = 0; f < n; ++f) {
    bool near = false;
    for (int g = std::max(0, f - 3); g <= std::min(n - 1, f + 3); ++g) near = near || inside[g];
    if (!inside[f] && !near) shift2 += dot(timedAfter[f] - timed[f], timedAfter[f] - timed[f]);
    for (int j = 0; j < int(P0[f].size()); ++j) {
      const Vec3 d = P1[f][j] - P0[f][j];
      const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
      if (inside[f]) sIn += d2, ++nIn;
      else if (!near) sOut += d2, ++nOut, maxOut = std::max(maxOut, std::sqrt(d2));
    }
  }
  return {{"ms", ms},
          {"inside_frames", nIn / joints},
          {"outside_frames", nOut / joints},
          {"inside_rms_cm", nIn ? std::sqrt(sIn / nIn) : 0.0},
          {"outside_rms_cm", nOut ? std::sqrt(sOut / nOut) : 0.0},
          {"outside_max_cm", maxOut},
          {"outside_target_shift_px", nOut ? std::sqrt(shift2 / (nOut / joints)) : 0.0},
          {"stroke_coverage_px", farthestFromPath(stroke, projectedPath(now.clip, roles[tr.joint], now.camera))},
          {"trajectory_px", now.metrics.trajectoryErrorPx},
          {"jitter_vs_source", now.metrics.jitter / std::max(now.metrics.sourceJitter, 1e-12)}};
}

}  // namespace

int main(int argc, char** argv) {
  int cases = 30;
  unsigned seed = 101;
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  RefineOptions def;  // the default method; the flags below change its knobs (diagnostics)
  double lineNoisePx = 0;  // --line-noise PX: a hand's wobble on every drawn line (testsupport/pen_wobble.h)
  unsigned lineNoiseSeed = 1;
  double figureJitterPx = 0, boneError = 0;  // --figure-jitter PX, --bone-error FRACTION: a hand's noise on the figures
  double minDuration = RetrievalOptions{}.minDurationSeconds;  // --min-duration S: retrieval's shortest segment
  RetrievalOptions retrievalKnobs;  // --duration-prior W, --duration-prior-seconds S, --speed-weight W, --speed-floor F
  bool jointBreakdown = false;  // --joint-jitter 1: per case, the joints whose jitter the edit raised most
  bool movingLines = false;  // --lines moving: on the two limb ends that travel farthest (default: two at random)
  bool anyLines = false;     // --lines any: on two distinct canonical joints at random, any of the 18
  bool redraw = false;       // --redraw 1: overdraw the middle of the first line and measure what changed where
  EditOptions edit;  // --keep-timing 0: the redraw times the edited line afresh; --keep-motion 0: it re-refines
                     // every frame; --fade F: frames of the fade (refine/redraw.h EditOptions)
  std::string dumpDir;  // where to write each case's sketch (case_NN.msketch.json), for the command line
  for (int i = 1; i + 1 < argc; ++i) {
    if (bench::parseRefineKnob(argv, i, def)) continue;
    if (!std::strcmp(argv[i], "--cases")) cases = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed")) seed = unsigned(std::atol(argv[++i]));
    else if (!std::strcmp(argv[i], "--data")) data = argv[++i];
    else if (!std::strcmp(argv[i], "--dump-dir")) dumpDir = argv[++i];
    else if (!std::strcmp(argv[i], "--min-duration")) minDuration = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--duration-prior")) retrievalKnobs.prior.durationWeight = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--duration-prior-seconds"))
      retrievalKnobs.prior.durationSeconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--speed-weight")) retrievalKnobs.prior.speedWeight = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--speed-floor")) retrievalKnobs.prior.speedFloor = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--joint-jitter")) jointBreakdown = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--redraw")) redraw = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--keep-timing")) edit.keepLineTiming = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--keep-motion")) edit.keepMotion = std::atoi(argv[++i]) != 0;
    else if (!std::strcmp(argv[i], "--fade")) edit.fadeFrames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--fade-tolerance")) edit.fadeTolerancePx = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--timing-ease")) edit.timingEaseFrames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--lines")) {
      ++i;
      movingLines = !std::strcmp(argv[i], "moving");
      anyLines = !std::strcmp(argv[i], "any");
    } else if (!std::strcmp(argv[i], "--line-noise")) lineNoisePx = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--line-noise-seed")) lineNoiseSeed = unsigned(std::atol(argv[++i]));
    else if (!std::strcmp(argv[i], "--figure-jitter")) figureJitterPx = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--bone-error")) boneError = std::atof(argv[++i]);
  }
  std::vector<Clip> clips;
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(data))
    if (e.path().extension() == ".bvh") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    auto c = loadBvhClip(p);
    if (!c) {
      std::fprintf(stderr, "bench_refine_heldout: %s\n", c.error().str().c_str());
      return 2;
    }
    clips.push_back(std::move(*c));
  }
  if (clips.empty()) {
    std::fprintf(stderr, "bench_refine_heldout: no BVH clips in %s\n", data.c_str());
    return 2;
  }
  auto roles = mapJointRoles(*clips[0].skeleton);
  if (!roles) {
    std::fprintf(stderr, "bench_refine_heldout: %s\n", roles.error().str().c_str());
    return 2;
  }
  const SketchJoint ends[] = {SketchJoint::l_wrist, SketchJoint::r_wrist, SketchJoint::l_ankle, SketchJoint::r_ankle};

  std::mt19937 rng(seed);
  nlohmann::json out = {
      {"benchmark", "refine_heldout"},
      {"seed", seed},
      {"figure_height_px", 1000},
      {"foot_stillness_rule", def.drawnFootStillness == FootStillnessRule::ConstantCm ? "constant" : "noise"},
      {"foot_stationary_cm", def.drawnFootStationaryCm},
      {"foot_noise_factor", def.drawnFootNoiseFactor},
      {"foot_floor_cm", def.drawnFootFloorCm},
      {"duration_prior", retrievalKnobs.prior.durationWeight},
      {"duration_prior_seconds", retrievalKnobs.prior.durationSeconds},
      {"speed_weight", retrievalKnobs.prior.speedWeight},
      {"speed_floor", retrievalKnobs.prior.speedFloor},
      {"line_noise_px", lineNoisePx},
      {"line_noise_seed", lineNoiseSeed},
      {"source_low_pass_hz", def.sourceLowPassHz},
      {"free_torso_for_torso_lines", def.freeTorsoForTorsoLines},
      {"lines", anyLines      ? "any"
                : movingLines ? "moving"
                              : "limb ends"},
      {"cases", nlohmann::json::array()}};
  struct Tally {
    int n = 0, end = 0, traj = 0, jitterSource = 0, jitterBaseline = 0, all = 0;
    std::vector<double> ms, trajPx, endPx, jitterRatio;
    std::map<std::string, std::vector<double>> redraw;  // --redraw 1: per measure, over the cases
  } t;
  for (int q = 0; q < cases; ++q) {
    const Clip& b = clips[std::uniform_int_distribution<size_t>(0, clips.size() - 1)(rng)];
    int len = std::min(std::uniform_int_distribution<int>(40, 90)(rng), b.frameCount - 1);
    int start = std::uniform_int_distribution<int>(0, b.frameCount - 1 - len)(rng);
    Clip segB = subClip(b, start, start + len);
    // The artist draws the T-pose beside the figures: move the segment so its
    // first frame stands where the rest pose stands (x, z of the root at 0).
    {
      Vec3 r0 = segB.translation(0, 0);
      transformClip(segB, 0.0, Vec3{-r0.x, 0.0, -r0.z});
    }
    double yaw = std::uniform_real_distribution<double>(0, 360)(rng);
    double elev = std::uniform_real_distribution<double>(0, 15)(rng);
    int l0 = std::uniform_int_distribution<int>(0, 3)(rng),
        l1 = (l0 + std::uniform_int_distribution<int>(1, 3)(rng)) % 4;
    std::vector<SketchJoint> lines = {ends[l0], ends[l1]};
    SketchCamera drawCam = cameraForClip(segB, 0, yaw, elev, 1000.0);
    if (anyLines) {
      // Lines on any two joints (own generator, so the segments and views are
      // those of the default cases).
      std::mt19937 pick(seed * 104729u + unsigned(q));
      const int count = kSketchJointCount;
      int a = std::uniform_int_distribution<int>(0, count - 1)(pick);
      int c = (a + std::uniform_int_distribution<int>(1, count - 1)(pick)) % count;
      lines = {SketchJoint(a), SketchJoint(c)};
    }
    if (movingLines) {
      // The artist draws lines for the joints that move: the two limb ends
      // whose projected paths are longest.
      std::vector<std::pair<double, SketchJoint>> travel;
      for (SketchJoint e : ends) travel.push_back({-polylineLength(projectedPath(segB, (*roles)[e], drawCam)), e});
      std::sort(travel.begin(), travel.end());
      lines = {travel[0].second, travel[1].second};
    }
    SketchDocument doc = sketchFromClip(segB, *roles, drawCam, lines);
    // A hand's noise on the three figures (its own generator, so the cases
    // drawn are the same with and without it; retrieval's addFigureNoise).
    if (figureJitterPx > 0 || boneError > 0) {
      std::mt19937 noise(seed * 7919u + unsigned(q));
      const SketchDocument clean = doc;
      for (Figure* f : {&doc.tpose, &doc.initial, &doc.closing}) addFigureNoise(*f, noise, boneError, figureJitterPx);
      // The artist draws each line on from the figures' joints: a line is
      // moved by its joint's noise on the initial figure at its start, on
      // the closing figure at its end, blended along its points.
      for (Trajectory& tr : doc.trajectories) {
        if (tr.points.size() < 2 || !clean.initial.has(tr.joint) || !clean.closing.has(tr.joint)) continue;
        const Vec2 d0 = doc.initial.at(tr.joint) - clean.initial.at(tr.joint);
        const Vec2 d1 = doc.closing.at(tr.joint) - clean.closing.at(tr.joint);
        for (size_t i = 0; i < tr.points.size(); ++i) {
          const double u = double(i) / double(tr.points.size() - 1);
          const Vec2 d = d0 * (1 - u) + d1 * u;
          tr.points[i].x += d.x, tr.points[i].y += d.y;
        }
      }
    }
    addPenWobble(doc, lineNoisePx, lineNoiseSeed + unsigned(q));
    if (!dumpDir.empty()) {
      char name[64];
      std::snprintf(name, sizeof name, "/case_%02d.msketch.json", q);
      if (auto e = saveSketch(doc, dumpDir + name))
        std::fprintf(stderr, "bench_refine_heldout: %s\n", e->str().c_str());
    }
    // A library without B (retrieval's candidate pruning would otherwise
    // spend its places on B's frames).
    std::vector<Clip> others;
    for (const Clip& c : clips)
      if (c.name != b.name) others.push_back(c);
    SketchRetriever retriever = SketchRetriever::build(others);
    RetrievalOptions ro = retrievalKnobs;
    ro.top = 1;
    ro.minDurationSeconds = minDuration;
    auto res = retriever.retrieve(doc, ro);
    nlohmann::json cj = {{"sketch_from", b.name}, {"frames", {start, start + len}}, {"yaw_deg", yaw},
                         {"elevation_deg", elev}, {"lines", {sketchJointName(lines[0]), sketchJointName(lines[1])}}};
    const RetrievalResult* chosen = res && !res->empty() ? &res->front() : nullptr;
    if (!chosen) {
      cj["error"] = res ? "no result" : res.error().str();
      out["cases"].push_back(cj);
      continue;
    }
    const Clip* a = nullptr;
    for (const auto& c : clips)
      if (c.name == chosen->clip) a = &c;
    Clip segA = subClip(*a, chosen->startFrame, chosen->endFrame);
    if (chosen->mirrored) segA = mirrorClip(segA);  // the result is the segment's mirror image
    cj["refined"] = {{"clip", chosen->clip}, {"frames", {chosen->startFrame, chosen->endFrame}},
                     {"mirrored", chosen->mirrored}};
    def.closingLaidOut = chosen->laidOutBy.has_value();  // as the program refines the result it found
    auto r = refineSegment(segA, *roles, doc, chosen->camera, def);
    RefineOptions base = def;
    base.method = RefineMethod::PaperPerFrame;
    auto p = refineSegment(segA, *roles, doc, chosen->camera, base);
    if (!r || !p) {
      cj["error"] = (!r ? r.error() : p.error()).str();
      out["cases"].push_back(cj);
      continue;
    }
    const RefineMetrics& m = r->metrics;
    const double endPx = std::max(m.initialErrorPx, m.closingErrorPx);
    const double jitterRatio = m.jitter / std::max(m.sourceJitter, 1e-12);
    const double baselineRatio = p->metrics.jitter / std::max(m.jitter, 1e-12);
    const RefineMetrics unedited = measureRefinement(segA, segA, *roles, doc, chosen->camera, def);
    cj["unedited"] = {{"end_px", std::max(unedited.initialErrorPx, unedited.closingErrorPx)},
                      {"trajectory_px", unedited.trajectoryErrorPx}};
    cj["continuity"] = {{"ms", r->timing.totalMs},
                        {"end_px", endPx},
                        {"trajectory_px", m.trajectoryErrorPx},
                        {"trajectory_arc_fraction_px", m.trajectoryArcFractionErrorPx},
                        {"trajectory_nearest_px", m.trajectoryNearestErrorPx},
                        {"jitter_vs_source", jitterRatio},
                        {"baseline_jitter_over_this", baselineRatio},
                        {"foot_skate_cm", m.footSkateCm},
                        {"source_foot_skate_cm", m.sourceFootSkateCm},
                        {"max_bone_length_change_cm", m.maxBoneLengthChange},
                        {"kept_plant_skate_cm", m.keptPlantSkateCm},
                        {"source_kept_plant_skate_cm", m.sourceKeptPlantSkateCm},
                        {"posture_ms", r->timing.postureMs}};
    // Diagnostics of the pair: the drawn clip's own jitter over the refined
    // source's (what following the drawing faithfully would bring), and per
    // line the drawn length over the source segment's projected path length
    // (how much faster the refined joint must travel).
    cj["sketch_jitter_vs_source"] = jitter(segB) / std::max(m.sourceJitter, 1e-12);
    nlohmann::json ratios = nlohmann::json::array();
    for (const Trajectory& tr : doc.trajectories)
      ratios.push_back(polylineLength(tr.points) /
                       std::max(polylineLength(projectedPath(segA, (*roles)[tr.joint], chosen->camera)), 1e-9));
    cj["line_over_path"] = ratios;
    if (jointBreakdown) {
      // The end postures and their blend alone (the sketch without its lines).
      SketchDocument ends = doc;
      ends.trajectories.clear();
      RefineOptions blendOnly = def;
      blendOnly.plantFeet = false;
      if (auto b = refineSegment(segA, *roles, ends, chosen->camera, blendOnly))
        cj["ends_and_blend_jitter_vs_source"] = b->metrics.jitter / std::max(m.sourceJitter, 1e-12);
      // The four joints whose jitter the edit raised most: result, source, baseline.
      const std::vector<double> jr = ms::jointJitter(r->clip), js = ms::jointJitter(segA),
                                jp = ms::jointJitter(p->clip);
      std::vector<int> order(jr.size());
      for (size_t j = 0; j < order.size(); ++j) order[j] = int(j);
      std::sort(order.begin(), order.end(), [&](int x, int y) { return jr[x] - js[x] > jr[y] - js[y]; });
      nlohmann::json jj = nlohmann::json::array();
      for (int k = 0; k < 4 && k < int(order.size()); ++k)
        jj.push_back({a->skeleton->joints[order[k]].name, jr[order[k]], js[order[k]], jp[order[k]]});
      cj["joint_jitter"] = jj;
    }
    if (redraw) {
      cj["redraw"] = measureOverdraw(segA, *roles, doc, chosen->camera, def, edit);
      if (cj["redraw"].contains("ms"))
        for (const char* k : {"ms", "outside_rms_cm", "outside_max_cm", "stroke_coverage_px", "trajectory_px"})
          t.redraw[k].push_back(cj["redraw"][k].get<double>());
    }
    cj["paper_perframe"] = {{"ms", p->timing.totalMs},
                            {"end_px", std::max(p->metrics.initialErrorPx, p->metrics.closingErrorPx)},
                            {"trajectory_px", p->metrics.trajectoryErrorPx}};
    out["cases"].push_back(cj);
    t.n++;
    bool okEnd = endPx <= 3, okTraj = m.trajectoryErrorPx <= 5, okJs = jitterRatio <= 1.5, okJb = baselineRatio >= 3;
    t.end += okEnd, t.traj += okTraj, t.jitterSource += okJs, t.jitterBaseline += okJb;
    t.all += okEnd && okTraj && okJs && okJb;
    t.ms.push_back(r->timing.totalMs), t.trajPx.push_back(m.trajectoryErrorPx), t.endPx.push_back(endPx);
    t.jitterRatio.push_back(jitterRatio);
    std::fprintf(stderr, "\r%d/%d", q + 1, cases);
  }
  std::fprintf(stderr, "\n");
  auto share = [&](int k) { return t.n ? double(k) / t.n : 0.0; };
  out["summary"] = {{"refined_cases", t.n},
                    {"within_end_3px", share(t.end)},
                    {"within_trajectory_5px", share(t.traj)},
                    {"jitter_within_1_5x_source", share(t.jitterSource)},
                    {"jitter_3x_below_baseline", share(t.jitterBaseline)},
                    {"within_all_bars", share(t.all)},
                    {"median_ms", median(t.ms)},
                    {"median_trajectory_px", median(t.trajPx)},
                    {"median_end_px", median(t.endPx)},
                    {"median_jitter_vs_source", median(t.jitterRatio)}};
  if (redraw) {
    nlohmann::json r = {{"keep_line_timing", edit.keepLineTiming}, {"keep_motion", edit.keepMotion},
                        {"fade_frames", edit.fadeFrames}, {"fade_tolerance_px", edit.fadeTolerancePx},
                        {"timing_ease_frames", edit.timingEaseFrames},
                        {"cases", t.redraw["ms"].size()}};
    for (const auto& [k, v] : t.redraw) r["median_" + k] = median(v);
    out["summary"]["redraw"] = r;
  }
  std::cout << out.dump(1) << "\n";
  return 0;
}
