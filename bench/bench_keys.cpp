// Key poses: extraction of a 1,000-frame motion (greedy insertion + pruning,
// 2 cm), rebuilding a 300-frame motion after one key's edit
// (rebuildAroundKey) and building it whole, and the share of frames kept
// over every clip of the library at 2 cm. Prints one JSON object.
// Data: ../shared/data/bandai-namco-1 (Bandai Namco, 30 fps, cm).
// Usage: bench_keys [--repeat N] [--max-error CM] [--method auto|fewest|greedy-prune|bottom-up|greedy|shortest-path]
//        [--tangents fitted|captured-sides] [--per-clip]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/bench_stats.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/concat.h"
#include "motion/forward_kinematics.h"
#include "motion/key_extract.h"

using namespace ms;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
double cpuMs() { return 1000.0 * double(std::clock()) / CLOCKS_PER_SEC; }
using bench::median;
}  // namespace

int main(int argc, char** argv) {
  int repeat = 7;
  double tol = 2.0;
  KeyExtractionMethod method = KeyExtractionMethod::automatic;
  std::string methodName = "auto", tangentsName = "fitted";
  KeyTangents tangents = KeyTangents::fitted;
  bool perClip = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--per-clip") perClip = true;
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat") repeat = std::max(1, std::atoi(argv[++i]));
    if (a == "--max-error") tol = std::atof(argv[++i]);
    if (a == "--method") {
      const std::string m = argv[++i];
      method = m == "greedy"          ? KeyExtractionMethod::greedy
               : m == "bottom-up"     ? KeyExtractionMethod::bottomUp
               : m == "fewest"        ? KeyExtractionMethod::fewest
               : m == "auto"          ? KeyExtractionMethod::automatic
               : m == "shortest-path" ? KeyExtractionMethod::shortestPath
                                      : KeyExtractionMethod::greedyPrune;
      methodName = m;
    }
    if (a == "--tangents") {
      tangentsName = argv[++i];
      tangents = tangentsName == "captured-sides" ? KeyTangents::capturedSides : KeyTangents::fitted;
    }
  }
  const std::string dir = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data/";
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "bench_keys: no data at %s\n", dir.c_str());
    return 2;
  }
  std::vector<Clip> walks;
  for (const char* n : {"dataset-1_walk_normal_001", "dataset-1_walk_happy_001", "dataset-1_walk_sad_001",
                        "dataset-1_walk_old_001", "dataset-1_walk_proud_001"}) {
    auto c = loadBvhClip(dir + n + ".bvh");
    if (!c) return std::fprintf(stderr, "%s\n", c.error().str().c_str()), 2;
    walks.push_back(*c);
  }
  auto roles = mapJointRoles(*walks[0].skeleton);
  auto rig = footRig(*roles);
  auto joined = concatenateParts(walks, {}, &*roles);
  Clip thousand = subClip(joined->clip, 0, 999);

  KeyExtractionOptions o;
  o.maxError = tol;
  o.method = method;
  o.interpolation.tangents = tangents;
  std::vector<double> wall, cpu;
  KeyExtraction x;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = Clock::now();
    const double c0 = cpuMs();
    const auto planted = detectPlantedFeet(thousand, *rig);
    x = extractKeyPoses(thousand, &*rig, planted, o);
    wall.push_back(msSince(t0));
    cpu.push_back(cpuMs() - c0);
  }

  // One 195-frame walk (the library's walk_normal_001), as the Keys tab opens it.
  std::vector<double> walkCpu;
  KeyExtraction xw;
  for (int r = 0; r < repeat; ++r) {
    const double c0 = cpuMs();
    const auto planted = detectPlantedFeet(walks[0], *rig);
    xw = extractKeyPoses(walks[0], &*rig, planted, o);
    walkCpu.push_back(cpuMs() - c0);
  }

  // 300 frames: one key edited, rebuilt around it; and the whole build.
  Clip three = subClip(thousand, 0, 299);
  const auto planted300 = detectPlantedFeet(three, *rig);
  KeyExtraction x300 = extractKeyPoses(three, &*rig, planted300, o);
  KeyPoseTrack track = keyPoseTrack(three, x300.keys, planted300, tangents, &*rig);
  Clip built = buildKeyPoseClip(track, &*rig, o.interpolation);
  std::vector<double> rebuild, whole;
  const int wrist = (*roles)[SketchJoint::r_elbow];
  for (int r = 0; r < repeat * 10; ++r) {
    const int key = 1 + r % std::max(1, track.keyCount() - 2);
    track.keyRotations(key)[wrist] = normalized(axisAngle({0, 0, 1}, 0.01) * track.keyRotations(key)[wrist]);
    auto t0 = Clock::now();
    rebuildAroundKey(track, key, &*rig, o.interpolation, built);
    rebuild.push_back(msSince(t0));
    t0 = Clock::now();
    Clip again = buildKeyPoseClip(track, &*rig, o.interpolation);
    whole.push_back(msSince(t0));
  }

  // The library at the tolerance: share of frames kept per clip.
  nlohmann::json classes = nlohmann::json::object();
  std::map<std::string, std::vector<double>> shares;
  double worstError = 0;
  nlohmann::json clipRows = nlohmann::json::array();
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".bvh") continue;
    auto c = loadBvhClip(e.path().string());
    if (!c) continue;
    const auto planted = detectPlantedFeet(*c, *rig);
    KeyExtraction k = extractKeyPoses(*c, &*rig, planted, o);
    Clip b = buildKeyPoseClip(keyPoseTrack(*c, k.keys, planted, tangents, &*rig), &*rig, o.interpolation);
    int at = 0;
    const double built = maxJointDistance(*c, b, &at);
    worstError = std::max(worstError, built);
    std::string name = c->name.substr(c->name.find('_') + 1);
    name = name.substr(0, name.find('_'));
    if (perClip) {
      // The joint of the largest error at that frame.
      const auto pc = framePositions(*c, at), pb = framePositions(b, at);
      int worstJoint = 0;
      for (int j = 1; j < int(pc.size()); ++j)
        if (length(pc[j] - pb[j]) > length(pc[worstJoint] - pb[worstJoint])) worstJoint = j;
      clipRows.push_back({{"clip", c->name},
                          {"class", name},
                          {"frames", c->frameCount},
                          {"keys", k.keys.size()},
                          {"share", double(k.keys.size()) / c->frameCount},
                          {"built_error_cm", built},
                          {"worst_frame", at},
                          {"worst_joint", c->skeleton->joints[worstJoint].name}});
    }
    shares[name].push_back(double(k.keys.size()) / c->frameCount);
  }
  for (auto& [name, v] : shares) {
    std::sort(v.begin(), v.end());
    int over = int(std::count_if(v.begin(), v.end(), [](double s) { return s > 0.25; }));
    classes[name] = {
        {"clips", v.size()}, {"median_share", v[v.size() / 2]}, {"max_share", v.back()}, {"over_a_quarter", over}};
  }
  nlohmann::json out = {
      {"machine", "shared 2-core host (other builds running); medians of the runs"},
      {"data", "bandai-namco-1"},
      {"max_error_cm", tol},
      {"method", methodName},
      {"tangents", tangentsName},
      {"extract_1000_frames",
       {{"frames", thousand.frameCount},
        {"keys", x.keys.size()},
        {"max_error_cm", x.maxError},
        {"wall_ms_median", median(wall)},
        {"cpu_ms_median", median(cpu)},
        {"wall_ms_min", *std::min_element(wall.begin(), wall.end())}}},
      {"extract_walk", {{"frames", walks[0].frameCount}, {"keys", xw.keys.size()}, {"cpu_ms_median", median(walkCpu)}}},
      {"edit_300_frames",
       {{"keys", track.keyCount()},
        {"rebuild_around_key_ms_median", median(rebuild)},
        {"build_whole_ms_median", median(whole)}}},
      {"library", {{"largest_rebuilt_error_cm", worstError}, {"classes", classes}}}};
  if (perClip) out["clips"] = clipRows;
  std::cout << out.dump(2) << "\n";
  return 0;
}
