// `motionsketch puppet --replay R [--mapping M] [--mode puppet|marionette|walk] --out OUT.bvh [--json]`
// (docs/CONTRACTS.md): drives the puppet (puppet/puppet_engine.h) from a
// recorded device stream and writes the take as BVH on the standard Bandai
// Namco skeleton (the library's, else a shared BVH's, else built in).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "motion/bvh.h"
#include "motion/file_io.h"
#include "puppet/mapping_table.h"
#include "puppet/puppet_skeleton.h"
#include "puppet/session.h"

namespace ms::cli {

namespace {

struct PuppetArgs {
  std::string replay, mapping, mode = "marionette", limbs = "bullet", out, db, gloveProfile, trackerProfile, name;
  std::vector<double> offset;
  double fps = 30, ankleHeight = puppet::EngineOptions{}.ankleHeightCm;
  bool json = false;
};

int fail(const Error& e) {
  std::fprintf(stderr, "motionsketch puppet: %s\n", e.str().c_str());
  return kBadInput;
}

int runPuppet(const PuppetArgs& a) {
  using namespace ms::puppet;
  ReplayRunOptions o;
  auto mode = modeFromName(a.mode);
  if (!mode) return fail({"", 0, "--mode", "expected puppet, marionette or walk"});
  o.engine.mode = *mode;
  if (a.limbs != "bullet" && a.limbs != "kinematic") return fail({"", 0, "--limbs", "expected bullet or kinematic"});
  o.engine.limbs = a.limbs == "bullet" ? LimbModel::bullet : LimbModel::kinematic;
  if (!(a.fps > 0 && a.fps <= 1000)) return fail({"", 0, "--fps", "expected frames per second in (0, 1000]"});
  o.fps = a.fps;
  o.engine.ankleHeightCm = a.ankleHeight;
  if (!a.offset.empty()) {
    if (a.offset.size() != 3) return fail({"", 0, "--offset", "expected X,Y,Z in cm"});
    o.engine.calibration.positionOffsetCm = {a.offset[0], a.offset[1], a.offset[2]};
  }
  MappingSet mapping = defaultMapping();
  if (!a.mapping.empty()) {
    auto m = readMappingFile(a.mapping);
    if (!m) return fail(m.error());
    mapping = std::move(*m);
  }
  if (!a.gloveProfile.empty()) {
    auto text = readWholeFile(a.gloveProfile);
    if (!text) return fail(text.error());
    auto p = parseGloveProfile(*text, a.gloveProfile);
    if (!p) return fail(p.error());
    o.glove = std::move(*p);
  }
  if (!a.trackerProfile.empty()) {
    auto text = readWholeFile(a.trackerProfile);
    if (!text) return fail(text.error());
    auto p = parseTrackerProfile(*text, a.trackerProfile);
    if (!p) return fail(p.error());
    o.tracker = std::move(*p);
  }
  auto events = readReplayFile(a.replay);
  if (!events) return fail(events.error());
  if (!events->empty()) {
    double span = events->back().t - events->front().t;
    const double maxFrames = 500000;  // 4.6 hours at 30 fps, about 600 MB of take
    if (span * o.fps > maxFrames)
      return fail({a.replay, 0, "t",
                   "the replay spans " + std::to_string(span) + " s: more than " + std::to_string(int(maxFrames)) +
                       " frames at --fps"});
  }
  SkeletonSource sk = findPuppetSkeleton(resolveDb(a.db), defaultSharedDataDir());
  auto model = makeBodyModel(sk.skeleton);
  if (!model) return fail(model.error());
  o.takeName = a.name.empty() ? fileStem(a.out) : a.name;
  ReplayRunResult r = runReplay(*events, *model, mapping, o);
  if (r.frames == 0) {
    std::fprintf(stderr, "motionsketch puppet: %s: no samples, nothing to write\n", a.replay.c_str());
    return kNothing;
  }
  if (auto err = saveBvhFile(r.clip, a.out)) return fail(*err);
  const DecodeStats& d = r.decode;
  if (a.json) {
    nlohmann::json j = {{"frames", r.frames},
                        {"out", a.out},
                        {"fps", o.fps},
                        {"mode", a.mode},
                        {"limbs", a.limbs},
                        {"skeleton", sk.from},
                        {"samples", d.events},
                        {"glove_reports", d.gloveReports},
                        {"tracker_records", d.tracker.records},
                        {"reports_skipped", d.gloveReportsSkipped + d.tracker.badRecords},
                        {"tracker_bytes_skipped", d.tracker.bytesSkipped},
                        {"frames_feet_on_floor", r.framesFeetOnFloor},
                        {"frames_hands_on_floor", r.framesHandsOnFloor},
                        {"steps", r.steps},
                        {"timing_ms", {{"per_frame", r.perFrameMsMedian}, {"per_frame_max", r.perFrameMsMax}}}};
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%s: %d frames at %g fps (%s, %s limbs) from %lld samples; %.3f ms per frame (median)\n", a.out.c_str(),
                r.frames, o.fps, a.mode.c_str(), a.limbs.c_str(), d.events, r.perFrameMsMedian);
  }
  return kOk;
}

void addPuppetCommands(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<PuppetArgs>();
  auto* p = app.add_subcommand("puppet", "Drive the puppet from a recorded glove/tracker stream, write the take");
  p->add_option("--replay", args->replay, "device replay (*.glove.jsonl)")->required();
  p->add_option("--mapping", args->mapping, "puppet mapping tables (*.mapping.json); default built in");
  p->add_option("--mode", args->mode, "puppet | marionette | walk (default marionette)");
  p->add_option("--limbs", args->limbs,
                "marionette/walk limbs: bullet (physics, default) | kinematic (the paper's: hang straight, 2-link IK)");
  p->add_option("--out", args->out, "the take, BVH")->required();
  p->add_option("--db", args->db, "library whose skeleton the take uses (default $MOTIONSKETCH_DB, ...)");
  p->add_option("--fps", args->fps, "output frames per second (default 30)");
  p->add_option("--offset", args->offset, "calibration: tracker position taken as the origin, X,Y,Z cm (default 0)")
      ->delimiter(',');
  p->add_option("--ankle-height", args->ankleHeight, "height of an ankle standing on the floor, cm (default 1)");
  p->add_option("--glove-profile", args->gloveProfile, "glove report profile for hid lines (default 5DT Ultra 14)");
  p->add_option("--tracker-profile", args->trackerProfile, "tracker record profile for usb lines (default Polhemus)");
  p->add_option("--name", args->name, "take name (default the output's file stem)");
  p->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(p, [args] { return runPuppet(*args); });
}

}  // namespace

static const CommandFamily kFamily("puppet", &addPuppetCommands);

}  // namespace ms::cli
