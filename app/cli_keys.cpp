// `motionsketch keys extract`, `keys build` and `concat` (docs/CONTRACTS.md,
// docs/keys.md): key poses of a motion, the motion interpolated through
// chosen key frames, and motions joined with cross-fades.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli.h"
#include "motion/bvh.h"
#include "motion/concat.h"
#include "motion/gltf_write.h"
#include "motion/key_extract.h"
#include "motion/library.h"

namespace ms::cli {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

int fail(const Error& e) {
  std::fprintf(stderr, "motionsketch: %s\n", e.str().c_str());
  return kBadInput;
}

bool looksLikeFile(const std::string& q) {
  return q.size() > 4 && (q.ends_with(".bvh") || q.ends_with(".BVH") || std::filesystem::exists(q));
}

// A BVH path, else a clip of the library (opened once, only when needed).
struct ClipSource {
  std::string db;
  std::unique_ptr<Library> lib;
  Expected<Clip> load(const std::string& item, const std::string& field) {
    if (looksLikeFile(item)) return loadBvhClip(item);
    if (!lib) {
      auto l = Library::open(resolveDb(db));
      if (!l) return l.error();
      lib = std::move(*l);
    }
    if (!lib->findClip(item))
      return Error{"", 0, field, "'" + item + "' is neither a clip in " + lib->path() + " nor a BVH file"};
    return lib->loadClip(item);
  }
};

// "3,10,25" -> numbers; the field is named in the error.
Expected<std::vector<int>> parseIntList(const std::string& text, const std::string& field) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(tok, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != tok.size())
      return Error{"", 0, field, "'" + tok + "' is not a whole number (expected e.g. 0,12,30)"};
    out.push_back(v);
  }
  if (out.empty()) return Error{"", 0, field, "empty list"};
  return out;
}

std::optional<Error> writeMotion(const Clip& c, const std::string& out) {
  return isGltfPath(out) ? saveGltfFile(c, out) : saveBvhFile(c, out);
}

struct Rigging {
  std::optional<JointRoles> roles;
  std::optional<FootRig> rig;
};
Rigging rigging(const Skeleton& s) {
  Rigging r;
  auto roles = mapJointRoles(s);
  if (roles) {
    r.roles = *roles;
    r.rig = footRig(*roles);
  } else {
    std::fprintf(stderr, "motionsketch: no joint roles (%s); feet are not held\n", roles.error().str().c_str());
  }
  return r;
}

KeyTangents tangentsNamed(const std::string& name) {
  return name == "captured-sides" ? KeyTangents::capturedSides : KeyTangents::fitted;
}
constexpr const char* kTangentsHelp =
    "fitted (default: each segment's end tangents fitted to the capture between its keys) or captured-sides "
    "(the capture's own velocities either side of each key); keys build must be given the same as keys extract";

// --- keys extract ---------------------------------------------------------

struct KeysArgs {
  std::string clip, db, keys, out, method = "auto", tangents = "fitted";
  double maxError = 2.0;
  bool json = false, noFeet = false;
};

int runExtract(const KeysArgs& a) {
  if (!(a.maxError > 0)) return fail(Error{"", 0, "--max-error", "must be a positive distance (cm)"});
  ClipSource src{a.db, nullptr};
  auto clip = src.load(a.clip, "CLIP_OR_BVH");
  if (!clip) return fail(clip.error());
  auto t0 = Clock::now();
  Rigging rig = rigging(*clip->skeleton);
  KeyExtractionOptions o;
  o.maxError = a.maxError;
  o.method = a.method == "greedy"          ? KeyExtractionMethod::greedy
             : a.method == "bottom-up"     ? KeyExtractionMethod::bottomUp
             : a.method == "fewest"        ? KeyExtractionMethod::fewest
             : a.method == "auto"          ? KeyExtractionMethod::automatic
             : a.method == "shortest-path" ? KeyExtractionMethod::shortestPath
                                           : KeyExtractionMethod::greedyPrune;
  o.interpolation.holdPlantedFeet = !a.noFeet;
  o.interpolation.tangents = tangentsNamed(a.tangents);
  std::vector<std::uint8_t> planted;
  if (rig.rig && !a.noFeet) planted = detectPlantedFeet(*clip, *rig.rig);
  KeyExtraction x = extractKeyPoses(*clip, rig.rig ? &*rig.rig : nullptr, planted, o);
  const double ms = msSince(t0);
  if (a.json) {
    std::cout << nlohmann::json{{"clip", clip->name},
                                {"frames", clip->frameCount},
                                {"keys", x.keys},
                                {"key_count", x.keys.size()},
                                {"max_error_cm", x.maxError},
                                {"worst_frame", x.worstFrame},
                                {"tolerance_cm", a.maxError},
                                {"method", a.method},
                                {"tangents", a.tangents},
                                {"timing_ms", {{"extract", ms}}}}
                     .dump()
              << "\n";
  } else {
    std::printf("%s: %zu keys of %d frames (largest joint error %.2f cm at frame %d, tolerance %.2f)\n",
                clip->name.c_str(), x.keys.size(), clip->frameCount, x.maxError, x.worstFrame, a.maxError);
    for (size_t i = 0; i < x.keys.size(); ++i) std::printf("%s%d", i ? "," : "", x.keys[i]);
    std::printf("\n");
  }
  return kOk;
}

// --- keys build -----------------------------------------------------------

int runBuild(const KeysArgs& a) {
  ClipSource src{a.db, nullptr};
  auto clip = src.load(a.clip, "CLIP_OR_BVH");
  if (!clip) return fail(clip.error());
  auto keys = parseIntList(a.keys, "--keys");
  if (!keys) return fail(keys.error());
  for (size_t i = 0; i < keys->size(); ++i) {
    const int f = (*keys)[i];
    if (f < 0 || f >= clip->frameCount)
      return fail(Error{
          "", 0, "--keys",
          "frame " + std::to_string(f) + " is outside the clip (0.." + std::to_string(clip->frameCount - 1) + ")"});
    if (i > 0 && f <= (*keys)[i - 1])
      return fail(
          Error{"", 0, "--keys",
                "frames must increase (" + std::to_string((*keys)[i - 1]) + " then " + std::to_string(f) + ")"});
  }
  auto t0 = Clock::now();
  Rigging rig = rigging(*clip->skeleton);
  std::vector<std::uint8_t> planted;
  if (rig.rig && !a.noFeet) planted = detectPlantedFeet(*clip, *rig.rig);
  KeyInterpolationOptions o;
  o.holdPlantedFeet = !a.noFeet;
  o.tangents = tangentsNamed(a.tangents);
  KeyPoseTrack track = keyPoseTrack(*clip, *keys, planted, o.tangents, rig.rig ? &*rig.rig : nullptr);
  Clip built = buildKeyPoseClip(track, rig.rig ? &*rig.rig : nullptr, o);
  built.name = std::filesystem::path(a.out).stem().string();
  const double ms = msSince(t0);
  int worst = 0;
  const double err = maxJointDistance(*clip, built, &worst);
  if (auto e = writeMotion(built, a.out)) return fail(*e);
  if (a.json)
    std::cout << nlohmann::json{{"clip", clip->name},
                                {"frames", built.frameCount},
                                {"out", a.out},
                                {"keys", *keys},
                                {"max_error_cm", err},
                                {"worst_frame", worst},
                                {"timing_ms", {{"build", ms}}}}
                     .dump()
              << "\n";
  else
    std::printf("%s: %d frames through %zu keys, largest joint error %.2f cm (frame %d)\n", a.out.c_str(),
                built.frameCount, keys->size(), err, worst);
  return kOk;
}

// --- concat ---------------------------------------------------------------

struct ConcatArgs {
  std::vector<std::string> items;
  std::string sequence, db, out;
  int blend = 10;
  bool json = false, noFeet = false;
};

int runConcat(const ConcatArgs& a) {
  if (a.blend < 0) return fail(Error{"", 0, "--blend", "must be 0 or more frames"});
  ClipSource src{a.db, nullptr};
  std::vector<Clip> table;
  for (size_t i = 0; i < a.items.size(); ++i) {
    auto c = src.load(a.items[i], "ITEM " + std::to_string(i));
    if (!c) return fail(c.error());
    table.push_back(std::move(*c));
  }
  std::vector<int> order;
  if (a.sequence.empty()) {
    for (size_t i = 0; i < table.size(); ++i) order.push_back(int(i));
  } else {
    auto s = parseIntList(a.sequence, "--sequence");
    if (!s) return fail(s.error());
    for (int id : *s)
      if (id < 0 || id >= int(table.size()))
        return fail(
            Error{"", 0, "--sequence",
                  "id " + std::to_string(id) + " is not in the table (0.." + std::to_string(table.size() - 1) + ")"});
    order = *s;
  }
  std::vector<Clip> parts;
  for (int id : order) parts.push_back(table[id]);
  auto t0 = Clock::now();
  Rigging rig = rigging(*parts[0].skeleton);
  ConcatOptions o;
  o.blendFrames = a.blend;
  o.holdFeet = !a.noFeet;
  auto r = concatenateParts(parts, o, rig.roles ? &*rig.roles : nullptr);
  if (!r) return fail(r.error());
  const double ms = msSince(t0);
  r->clip.name = std::filesystem::path(a.out).stem().string();
  if (auto e = writeMotion(r->clip, a.out)) return fail(*e);
  if (a.json) {
    nlohmann::json parts_json = nlohmann::json::array();
    for (size_t i = 0; i < parts.size(); ++i)
      parts_json.push_back({{"id", order[i]}, {"clip", parts[i].name}, {"frames", parts[i].frameCount}});
    std::cout << nlohmann::json{{"frames", r->clip.frameCount},
                                {"out", a.out},
                                {"seams", r->seams},
                                {"blend", a.blend},
                                {"parts", parts_json},
                                {"timing_ms", {{"concat", ms}}}}
                     .dump()
              << "\n";
  } else {
    std::printf("%s: %d frames from %zu parts, seams at", a.out.c_str(), r->clip.frameCount, parts.size());
    for (int s : r->seams) std::printf(" %d", s);
    std::printf("\n");
  }
  return kOk;
}

void addKeysCommands(CLI::App& app, Registry& reg) {
  auto* keys = app.add_subcommand("keys", "Key poses of a motion: extract them, build a motion through them");
  keys->require_subcommand(1);
  auto ka = std::make_shared<KeysArgs>();
  auto* ex = keys->add_subcommand("extract", "The fewest key frames whose interpolation reproduces every joint");
  ex->add_option("clip", ka->clip, "A library clip name or a BVH file")->required();
  ex->add_option("--db", ka->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  ex->add_option("--max-error", ka->maxError, "Largest joint distance allowed at any frame, cm (default 2)");
  ex->add_option("--method", ka->method,
                 "auto (default: greedy-prune, then shortest-path where it is affordable, the fewer kept), "
                 "shortest-path (dynamic programme, the fewest keys), greedy-prune, greedy (no pruning pass), "
                 "bottom-up (merging), fewest (greedy-prune and bottom-up, the fewer keys kept)")
      ->check(CLI::IsMember({"auto", "shortest-path", "greedy-prune", "greedy", "bottom-up", "fewest"}));
  ex->add_option("--tangents", ka->tangents, kTangentsHelp)->check(CLI::IsMember({"fitted", "captured-sides"}));
  ex->add_flag("--no-feet", ka->noFeet, "Do not hold planted feet between keys");
  ex->add_flag("--json", ka->json, "Print one JSON object on stdout");
  reg.add(ex, [ka] { return runExtract(*ka); });

  auto kb = std::make_shared<KeysArgs>();
  auto* bu = keys->add_subcommand("build", "The motion interpolated through the clip's poses at the given frames");
  bu->add_option("clip", kb->clip, "A library clip name or a BVH file")->required();
  bu->add_option("--keys", kb->keys, "Key frames, increasing, 0-based: F1,F2,...")->required();
  bu->add_option("--db", kb->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  bu->add_option("--out", kb->out, "Output file: .bvh, or .gltf / .glb for glTF 2.0")->required();
  bu->add_option("--tangents", kb->tangents, kTangentsHelp)->check(CLI::IsMember({"fitted", "captured-sides"}));
  bu->add_flag("--no-feet", kb->noFeet, "Do not hold planted feet between keys");
  bu->add_flag("--json", kb->json, "Print one JSON object on stdout");
  reg.add(bu, [kb] { return runBuild(*kb); });

  auto ca = std::make_shared<ConcatArgs>();
  auto* cc = app.add_subcommand("concat", "Join motions with cross-fades, each continuing where the last ended");
  cc->add_option("items", ca->items, "Clip names or BVH files (with --sequence: the id table 0, 1, ...)")->required();
  cc->add_option("--sequence", ca->sequence, "Ids into the ITEMs, in playing order: I,J,...");
  cc->add_option("--blend", ca->blend, "Frames of each cross-fade (default 10)");
  cc->add_option("--db", ca->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  cc->add_option("--out", ca->out, "Output file: .bvh, or .gltf / .glb for glTF 2.0")->required();
  cc->add_flag("--no-feet", ca->noFeet, "Do not hold planted feet across the seams");
  cc->add_flag("--json", ca->json, "Print one JSON object on stdout");
  reg.add(cc, [ca] { return runConcat(*ca); });
}

}  // namespace

static const CommandFamily kFamily("keys", &addKeysCommands);

}  // namespace ms::cli
