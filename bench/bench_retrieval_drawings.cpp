// Retrieval on drawings of performances the library does not hold
// (bench/artist_sketch.h): a random segment of a clip B drawn from a random
// view, in the artist's own proportions or the skeleton's, sometimes as its
// mirror image (the other hand), then retrieved from the library without B.
// Counts the share whose first result is the same action and whose top 5
// hold it, three ways:
//   same action (issue 22: "walk for a walk, run or dash for a run, a wave
//               of either hand for a wave"): actionClass, with walk-left and
//               walk-right (forward walks whose travel is 15-40 degrees off
//               the facing, the heading constant) counted as walk; walk-back
//               (travel reversed against the body) stays apart;
//   same label: actionClass as is (walk-left and walk-right apart, swapped
//               for a mirrored drawing or result), the stricter reading;
//   walk family: walk, walk-left, walk-right and walk-back all walk, looser.
// Per kind of drawing (artist: own proportions, not mirrored; exact:
// skeleton proportions, not mirrored; mirrored: mirrored, own proportions 3
// times in 4) and per method variant:
//   paper             --method paper (mirrored clips included)
//   previous          the default before branch retr: the drawing not read in the library's
//                     proportions, no travel costs (mirrored clips included)
//   previous_unmirrored  the same without mirrored clips
//   default           today's default (knobs from the command line)
// Clips whose action no other clip performs (dance-short, kick, respond) are
// not drawn: there is nothing of the same action to find. Prints one JSON object.
// --hold-out style leaves out, besides the drawn clip, every clip of its
// style (its performer's manner): a performer the library does not hold;
// --hold-out none keeps the drawn clip (what the scoring makes of a drawing
// whose own performance it holds). "by_action" gives the same counts per
// drawn action (the issue's reading). MS_EVAL_DUMP=FILE writes one JSON line
// per drawing and variant: the drawing (clip, frames, yaw, lined joints, how
// far its pose moves, what the drawn segment does: motionTraits, with its steps, cadence and vertical ranges:
// gaitTraits), the drawing itself ("sketch": the T-pose, initial and closing figures' joints and each line's
// points) and every result asked for (--top), the first 10 with their traits, for analysis; MS_TRAITS_OF=NAME
// prints the traits of every 1 s window of the clips whose name holds NAME, and exits. "by_visible_action" is
// "by_action" without the waves whose wrists do not go to and fro (reverse under twice at 0.02 body heights):
// their hand waves beyond the wrist, the stick figure's last joint, so no drawing shows them as a wave.
// --beside H: a motion in place (its root travelling under 0.3 figure
// heights on the canvas) is drawn with the closing figure H figure heights
// to the right of the first, as people lay two poses out side by side.
// --duration-guess F: each drawing carries a duration (SketchDocument::durationSeconds), the drawn segment's
// true one times a factor drawn log-uniformly from [1/F, F] (F = 1: exact), as an animator's guess of how long
// the motion takes; the factors come from their own generator (per seed), so the drawings are those without it.
// --duration-weight W, --duration-tolerance R, --duration-window R: SegmentPriorSettings::target*.
// Usage: bench_retrieval_drawings [--data DIR] [--seeds 1,2,3] [--clips N] [--variants paper,previous,...]
//        [--hold-out clip|style|none] [--beside H] [--duration-guess F] [--habits 0|1|legs|...]
//        [--library-proportions 0|1] [--leg-splay 0|1] [--limb-lengthening 0|1]
//        [--posture-hips 0|1] [--unlined-travel-weight W] [--line-overrun-weight W]
//        [--travel-margin R]
//        [--centroid-weight W] [--bone-vector-weight W] [--feet-weight W] [--feet-cap C]
//        [--paper-distance-weight W] [--fit-weight W]
//        [--fit-joint-sigma PX] [--fit-candidates N] [--fit-line-weight W] [--fit-scale-sigma S]
//        [--trajectory-candidates N] [--position-weight W] [--trajectory-weight W]
//        [--mirrored-cost C] [--initial-candidates N] [--paired-candidates N]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "bench/artist_sketch.h"
#include "bench/habits_json.h"
#include "motion/library.h"
#include "refine/metrics.h"  // (before artist_sketch.h, which uses projectedPath)
#include "retrieval/sketch_retrieval.h"

using namespace ms;

namespace {

// The action a reader sees: actionClass, with left and right walks swapped in a mirror image.
std::string seenAction(const std::string& clip, bool mirrored) {
  std::string c = bench::actionClass(clip);
  if (mirrored && c == "walk-left") return "walk-right";
  if (mirrored && c == "walk-right") return "walk-left";
  return c;
}
std::string walkFamily(const std::string& action) { return action.rfind("walk", 0) == 0 ? "walk" : action; }
// The issue's action: walk-left and walk-right are walks; walk-back is not.
std::string issueAction(const std::string& action) {
  return action == "walk-left" || action == "walk-right" ? "walk" : action;
}

// The store without clip k (its frames cut out, the later clips moved up).
PostureStore storeWithout(const PostureStore& s, int k) {
  PostureStore out;
  out.pivot = s.pivot, out.quantum = s.quantum;
  const StoredClip& cut = s.clips[k];
  const int b = cut.firstFrame, n = cut.frameCount;
  out.frames = s.frames - n;
  out.canonical.resize(s.canonical.size());
  for (size_t r = 0; r < s.canonical.size(); ++r) {
    const auto& row = s.canonical[r];
    auto& o = out.canonical[r];
    o.reserve(row.size() - n);
    o.insert(o.end(), row.begin(), row.begin() + b);
    o.insert(o.end(), row.begin() + b + n, row.end());  // with the padding
  }
  out.root.insert(out.root.end(), s.root.begin(), s.root.begin() + size_t(b) * 3);
  out.root.insert(out.root.end(), s.root.begin() + size_t(b + n) * 3, s.root.end());
  for (auto [src, dst] : {std::pair{&s.alpha, &out.alpha}, std::pair{&s.beta, &out.beta}}) {
    dst->insert(dst->end(), src->begin(), src->begin() + b);
    dst->insert(dst->end(), src->begin() + b + n, src->end());
  }
  for (int c = 0; c < int(s.clips.size()); ++c) {
    if (c == k) continue;
    StoredClip sc = s.clips[c];
    if (c > k) sc.firstFrame -= n;
    out.clips.push_back(sc);
  }
  return out;
}

// A gait's measures for the dump (F the segment's joint positions, h the body height, floorY the lowest ankle):
// steps, the extremes of the ankles' spread along the hips' facing (0.1 h hysteresis), each a foot's strike, and
// cadence, steps per second between the first and the last; vertical ranges in leg lengths (hip to knee to
// ankle, first frame), view-free as a drawing shows them (the views are 0-15 degrees from level): per wrist and
// the root its height less the line from its first frame's to its last frame's, the ankles' highest rise over
// floorY, and the larger height gap between the ankles at the two ends.
nlohmann::json gaitTraits(const std::vector<std::vector<Vec3>>& F, const JointRoles& roles, double frameTime, double h,
                          double floorY) {
  auto at = [&](const std::vector<Vec3>& P, SketchJoint j) { return P[size_t(roles[j])]; };
  std::vector<int> strikes;  // the extremes after the first (reversals, as the wrists' count)
  double lo = 1e300, hi = -1e300;
  int dir = 0, hiAt = 0, loAt = 0;
  for (int f = 0; f < int(F.size()); ++f) {
    const Vec3 lat = at(F[size_t(f)], SketchJoint::l_hip) - at(F[size_t(f)], SketchJoint::r_hip);
    const Vec3 facing = normalized(Vec3{-lat.z, 0, lat.x});
    const double v = dot(at(F[size_t(f)], SketchJoint::l_ankle) - at(F[size_t(f)], SketchJoint::r_ankle), facing);
    if (v > hi) hi = v, hiAt = f;
    if (v < lo) lo = v, loAt = f;
    if (dir >= 0 && v < hi - 0.1 * h) {
      if (dir > 0) strikes.push_back(hiAt);
      dir = -1, lo = v, loAt = f;
    } else if (dir <= 0 && v > lo + 0.1 * h) {
      if (dir < 0) strikes.push_back(loAt);
      dir = 1, hi = v, hiAt = f;
    }
  }
  const double cadence =
      strikes.size() >= 2 ? double(strikes.size() - 1) / ((strikes.back() - strikes.front()) * frameTime) : 0.0;
  const double leg = length(at(F[0], SketchJoint::l_hip) - at(F[0], SketchJoint::l_knee)) +
                     length(at(F[0], SketchJoint::l_knee) - at(F[0], SketchJoint::l_ankle));
  auto vrange = [&](SketchJoint j) {
    const double y0 = at(F.front(), j).y, y1 = at(F.back(), j).y;
    double lo = 1e300, hi = -1e300;
    for (size_t f = 0; f < F.size(); ++f) {
      const double v = at(F[f], j).y - (y0 + (y1 - y0) * double(f) / double(std::max<size_t>(1, F.size() - 1)));
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return (hi - lo) / leg;
  };
  double ankleRise = 0;
  for (const auto& P : F)
    ankleRise = std::max(
        {ankleRise, (at(P, SketchJoint::l_ankle).y - floorY) / leg, (at(P, SketchJoint::r_ankle).y - floorY) / leg});
  double endsDy = 0;
  for (const auto* P : {&F.front(), &F.back()})
    endsDy = std::max(endsDy, std::abs(at(*P, SketchJoint::l_ankle).y - at(*P, SketchJoint::r_ankle).y) / leg);
  return {{"steps", strikes.size()},
          {"cadence", cadence},
          {"wrist_vrange", std::max(vrange(SketchJoint::l_wrist), vrange(SketchJoint::r_wrist))},
          {"root_vrange", vrange(SketchJoint::root)},
          {"ankle_rise", ankleRise},
          {"ends_ankle_dy", endsDy}};
}

// What a segment does, for the dump's analysis (body height h: the head over the lowest ankle at its first
// frame): duration, root ground speed in h/s, the share of frames with both feet off the floor by 0.03 h,
// knee and elbow flexion (degrees, mean of both sides at both ends), the trunk's lean from vertical, and
// per wrist the reversals of its sideways and up-down motion about the chest in the hips' heading frame
// (extrema with 0.02 h hysteresis): a wave's hand goes to and fro, a guide's sweeps once.
nlohmann::json motionTraits(const Clip& c, const JointRoles& roles) {
  auto at = [&](const std::vector<Vec3>& P, SketchJoint j) { return P[size_t(roles[j])]; };
  std::vector<std::vector<Vec3>> F;
  for (int f = 0; f < c.frameCount; ++f) F.push_back(framePositions(c, f));
  const double h =
      at(F[0], SketchJoint::head).y - std::min(at(F[0], SketchJoint::l_ankle).y, at(F[0], SketchJoint::r_ankle).y);
  double floorY = 1e300;
  for (const auto& P : F) floorY = std::min({floorY, at(P, SketchJoint::l_ankle).y, at(P, SketchJoint::r_ankle).y});
  int flight = 0;
  for (const auto& P : F)
    flight += std::min(at(P, SketchJoint::l_ankle).y, at(P, SketchJoint::r_ankle).y) > floorY + 0.03 * h;
  auto angle = [](Vec3 a, Vec3 b) {
    return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) * 180 / M_PI;
  };
  double knee = 0, elbow = 0, lean = 0;
  for (const auto* P : {&F.front(), &F.back()}) {
    auto bend = [&](SketchJoint a, SketchJoint b, SketchJoint c) {
      return angle(at(*P, b) - at(*P, a), at(*P, c) - at(*P, b)) / 4;
    };
    knee += bend(SketchJoint::l_hip, SketchJoint::l_knee, SketchJoint::l_ankle) +
            bend(SketchJoint::r_hip, SketchJoint::r_knee, SketchJoint::r_ankle);
    elbow += bend(SketchJoint::l_shoulder, SketchJoint::l_elbow, SketchJoint::l_wrist) +
             bend(SketchJoint::r_shoulder, SketchJoint::r_elbow, SketchJoint::r_wrist);
    lean += angle(at(*P, SketchJoint::neck) - at(*P, SketchJoint::root), Vec3{0, 1, 0}) / 2;
  }
  nlohmann::json rev;
  for (SketchJoint w : {SketchJoint::l_wrist, SketchJoint::r_wrist}) {
    int n[2] = {0, 0};
    for (int axis = 0; axis < 2; ++axis) {
      double lo = 1e300, hi = -1e300;
      int dir = 0;
      for (const auto& P : F) {
        const Vec3 lat = at(P, SketchJoint::l_hip) - at(P, SketchJoint::r_hip);
        const Vec3 side = normalized(Vec3{lat.x, 0, lat.z});
        const Vec3 d = at(P, w) - at(P, SketchJoint::spine);
        const double v = axis == 0 ? dot(d, side) : d.y;
        hi = std::max(hi, v), lo = std::min(lo, v);
        if (dir >= 0 && v < hi - 0.02 * h)
          n[axis] += dir > 0, dir = -1, lo = v;
        else if (dir <= 0 && v > lo + 0.02 * h)
          n[axis] += dir < 0, dir = 1, hi = v;
      }
    }
    rev.push_back({n[0], n[1]});
  }
  double up = -1e300, upEnds = -1e300;  // the higher wrist over its shoulder, in h
  for (size_t f = 0; f < F.size(); ++f)
    for (auto [w, sh] : {std::pair{SketchJoint::l_wrist, SketchJoint::l_shoulder},
                         std::pair{SketchJoint::r_wrist, SketchJoint::r_shoulder}}) {
      const double v = (at(F[f], w).y - at(F[f], sh).y) / h;
      up = std::max(up, v);
      if (f == 0 || f + 1 == F.size()) upEnds = std::max(upEnds, v);
    }
  const Vec3 r0 = at(F.front(), SketchJoint::root), r1 = at(F.back(), SketchJoint::root);
  nlohmann::json out = gaitTraits(F, roles, c.frameTime, h, floorY);
  out.update(nlohmann::json{{"seconds", c.duration()},
                            {"speed", std::hypot(r1.x - r0.x, r1.z - r0.z) / h / c.duration()},
                            {"flight", double(flight) / c.frameCount},
                            {"knee", knee},
                            {"elbow", elbow},
                            {"lean", lean},
                            {"wrist_reversals", rev},
                            {"wrist_up", up},
                            {"wrist_up_ends", upEnds}});
  return out;
}

struct Tally {
  int n = 0, first = 0, top5 = 0, firstLabel = 0, top5Label = 0, firstWalk = 0, top5Walk = 0, firstMirrored = 0;
  double ms = 0;
  nlohmann::json json() const {
    auto share = [&](int k) { return n ? double(k) / n : 0.0; };
    return {{"cases", n},
            {"first_same_action", share(first)},
            {"top5_same_action", share(top5)},
            {"first_same_label", share(firstLabel)},
            {"top5_same_label", share(top5Label)},
            {"first_walk_family", share(firstWalk)},
            {"top5_walk_family", share(top5Walk)},
            {"first_result_mirrored", share(firstMirrored)},
            {"mean_ms", n ? ms / n : 0.0}};
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  std::vector<unsigned> seeds = {1, 2, 3};
  int clipsPerSeed = 24;
  bool besideLinesFollow = true;  // --beside-lines-stay: the lines drawn about the first figure
  bench::DrawingOptions habits;  // --habits 1|legs|...: drawings with a hand's habits (artist_sketch.h DrawingHabits)
  int lines = 2;                  // motion lines per drawing (artist_sketch.h DrawingOptions::lines)
  double beside = 0;              // motions in place drawn with the closing figure this far beside the first
  std::string holdOut = "clip";  // clip: the drawn clip left out; style: every clip of its style (another performer)
  RetrievalOptions now;  // today's default, knobs from the command line
  double durationGuess = 0;  // 0: drawings without a duration; else the guess's factor bound F >= 1
  std::vector<std::string> variants = {"paper", "previous", "previous_unmirrored", "default"};
  bool verbose = std::getenv("MS_EVAL_VERBOSE") != nullptr;
  std::FILE* dump = std::getenv("MS_EVAL_DUMP") ? std::fopen(std::getenv("MS_EVAL_DUMP"), "w") : nullptr;
  int asked = 5;  // results asked for (the counts use the first 5; more only show in the misses' ranks)
  auto list = [](const std::string& s) {
    std::vector<std::string> out;
    for (size_t p = 0; p <= s.size();) {
      size_t q = s.find(',', p);
      if (q == std::string::npos) q = s.size();
      if (q > p) out.push_back(s.substr(p, q - p));
      p = q + 1;
    }
    return out;
  };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: bench_retrieval_drawings [--data DIR] [--seeds 1,2,3] [--clips N] [--variants "
          "paper,previous,previous_unmirrored,default] [--top N] [--hold-out clip|style|none]\n"
          "  knobs of the default variant: "
          "--library-proportions 0|1 --leg-splay 0|1 --limb-lengthening 0|1 --posture-hips 0|1 "
          "--unlined-travel-weight W --line-overrun-weight W --travel-margin R --centroid-weight W "
          "--bone-vector-weight W --feet-weight W --feet-cap C --paper-distance-weight W --fit-weight W "
          "--fit-joint-sigma PX --fit-candidates N "
          "--fit-line-weight W --fit-scale-sigma S --trajectory-candidates N "
          "--position-weight W --trajectory-weight W --mirrored-cost C --initial-candidates N --paired-candidates N "
          "--layout 0|1 --layout-cost C --layout-cost-without-lines C [--beside H [--beside-lines-stay]] [--lines N]\n"
          "  [--habits 0|1|legs|arms|hips|shoulders]\n"
          "  [--duration-guess F [--duration-weight W --duration-tolerance R --duration-window R]]\n"
          "  MS_EVAL_VERBOSE=1 lists the misses on stderr. Prints one JSON object.\n");
      return 0;
    } else if (a == "--data")
      data = next();
    else if (a == "--seeds") {
      seeds.clear();
      for (const auto& s : list(next())) seeds.push_back(unsigned(std::stoul(s)));
    } else if (a == "--clips")
      clipsPerSeed = std::stoi(next());
    else if (a == "--beside")
      beside = std::stod(next());
    else if (a == "--habits") {
      if (!bench::parseHabitsFlag(next(), habits)) {
        std::fprintf(stderr, "bench_retrieval_drawings: --habits takes 0, 1, legs, arms, hips or shoulders\n");
        return 2;
      }
    }
    else if (a == "--lines")
      lines = std::stoi(next());
    else if (a == "--duration-guess") {
      durationGuess = std::stod(next());
      if (!(durationGuess >= 1)) {
        std::fprintf(stderr, "bench_retrieval_drawings: --duration-guess takes a factor >= 1\n");
        return 2;
      }
    } else if (a == "--duration-weight")
      now.prior.targetWeight = std::stod(next());
    else if (a == "--duration-tolerance")
      now.prior.targetTolerance = std::stod(next());
    else if (a == "--duration-window")
      now.prior.targetWindow = std::stod(next());
    else if (a == "--beside-lines-stay")
      besideLinesFollow = false;
    else if (a == "--hold-out") {
      holdOut = next();
      if (holdOut != "clip" && holdOut != "style" && holdOut != "none") {
        std::fprintf(stderr, "bench_retrieval_drawings: --hold-out takes clip, style or none, got '%s'\n",
                     holdOut.c_str());
        return 2;
      }
    }
    else if (a == "--centroid-weight")
      now.terms.centroid = std::stod(next());
    else if (a == "--bone-vector-weight")
      now.terms.boneVector = std::stod(next());
    else if (a == "--feet-weight")
      now.terms.feet = std::stod(next());
    else if (a == "--feet-cap")
      now.terms.feetCap = std::stod(next());
    else if (a == "--feet-floor")
      now.terms.feetFloor = std::stod(next());
    else if (a == "--paper-distance-weight")
      now.terms.paperDistance = std::stod(next());
    else if (a == "--fit-weight")
      now.fit.weight = std::stod(next());
    else if (a == "--fit-joint-sigma")
      now.fit.jointSigmaPx = std::stod(next());
    else if (a == "--position-weight")
      now.terms.position = std::stod(next());
    else if (a == "--trajectory-weight")
      now.terms.trajectory = std::stod(next());
    else if (a == "--mirrored-cost")
      now.mirror.cost = std::stod(next());
    else if (a == "--initial-candidates")
      now.budget.initialCandidates = std::stoi(next());
    else if (a == "--paired-candidates")
      now.budget.pairedCandidates = std::stoi(next());
    else if (a == "--library-proportions")
      now.proportions.library = std::stoi(next()) != 0;
    else if (a == "--leg-splay")
      now.proportions.legSplay = std::stoi(next()) != 0;
    else if (a == "--limb-lengthening")
      now.proportions.limbLengthening = std::stoi(next()) != 0;
    else if (a == "--posture-hips")
      now.proportions.postureHips = std::stoi(next()) != 0;
    else if (a == "--unlined-travel-weight")
      now.prior.unlinedTravelWeight = std::stod(next());
    else if (a == "--line-overrun-weight")
      now.prior.lineOverrunWeight = std::stod(next());
    else if (a == "--travel-margin")
      now.prior.travelMargin = std::stod(next());
    else if (a == "--fit-candidates")
      now.fit.candidates = std::stoi(next());
    else if (a == "--trajectory-candidates")
      now.budget.trajectoryCandidates = std::stoi(next());
    else if (a == "--fit-line-weight")
      now.fit.lineWeight = std::stod(next());
    else if (a == "--fit-scale-sigma")
      now.fit.scaleSigma = std::stod(next());
    else if (a == "--layout")
      now.layout.enabled = std::stoi(next()) != 0;
    else if (a == "--layout-cost-without-lines")
      now.layout.costWithoutLines = std::stod(next());
    else if (a == "--layout-cost")
      now.layout.cost = std::stod(next());
    else if (a == "--proportion-tolerance")
      now.proportions.tolerance = std::stod(next());
    else if (a == "--top")
      asked = std::stoi(next());
    else if (a == "--variants")
      variants = list(next());
    else {
      std::fprintf(stderr, "bench_retrieval_drawings: unknown argument %s (see the file's header)\n", a.c_str());
      return 2;
    }
  }
  if (!std::filesystem::is_directory(data)) {
    std::fprintf(stderr, "bench_retrieval_drawings: no data at %s\n", data.c_str());
    return 2;
  }
  auto lib = Library::open(":memory:");
  (*lib)->import({data});
  std::vector<Clip> clips = (*lib)->loadAllClips();
  const JointRoles roles = *mapJointRoles(*clips[0].skeleton);
  if (const char* only = std::getenv("MS_TRAITS_OF")) {  // analysis: a clip's traits per 1 s window
    for (const Clip& c : clips)
      if (c.name.find(only) != std::string::npos)
        for (int f = 0; f + 30 <= c.frameCount; f += 30)
          std::printf("%s %d %s\n", c.name.c_str(), f, motionTraits(subClip(c, f, f + 30), roles).dump().c_str());
    return 0;
  }
  const SketchRetriever all = SketchRetriever::build(clips);
  std::map<std::string, int> perAction;
  for (const Clip& c : clips) perAction[bench::actionClass(c.name)]++;
  std::vector<int> eligible;
  for (int i = 0; i < int(clips.size()); ++i)
    if (perAction[bench::actionClass(clips[i].name)] >= 2) eligible.push_back(i);

  auto optionsOf = [&](const std::string& v) {
    RetrievalOptions o = now;
    if (v == "paper") o.method = RetrievalMethod::paper;
    if (v == "previous" || v == "previous_unmirrored") {
      // The default before the drawing was read in the library's proportions
      // and the travel costs (branch retr).
      o = RetrievalOptions{};
      o.proportions.library = false, o.prior.unlinedTravelWeight = 0, o.prior.lineOverrunWeight = 0;
      o.includeMirrored = v == "previous";
    }
    o.top = std::max(5, asked);
    return o;
  };
  const char* kinds[] = {"artist", "exact", "mirrored"};
  std::map<std::string, std::map<std::string, Tally>> tally;     // [kind][variant]
  std::map<std::string, std::map<std::string, Tally>> byAction;  // [variant][the drawn action]
  std::map<std::string, std::map<std::string, Tally>> byVisibleAction;  // the same, drawable waves only
  for (unsigned seed : seeds) {
    std::mt19937 rng(seed);
    std::mt19937 guessRng(seed * 2654435761u + 41);  // the duration guesses' own (the drawings stay as without)
    for (int k = 0; k < clipsPerSeed; ++k) {
      const int ci = eligible[std::uniform_int_distribution<size_t>(0, eligible.size() - 1)(rng)];
      const Clip& b = clips[ci];
      int si = -1;
      for (int c = 0; c < int(all.store().clips.size()); ++c)
        if (all.store().clips[c].name == b.name) si = c;
      if (si < 0) continue;
      PostureStore kept = holdOut == "none" ? all.store() : storeWithout(all.store(), si);
      if (holdOut == "style") {
        const std::string style = bench::styleOf(b.name);
        for (int c = int(kept.clips.size()) - 1; c >= 0; --c)
          if (bench::styleOf(kept.clips[c].name) == style) kept = storeWithout(kept, c);
      }
      const SketchRetriever others = SketchRetriever::fromStore(std::move(kept));
      for (int kind = 0; kind < 3; ++kind) {
        bench::DrawingOptions dopt;
        dopt.artistShare = kind == 0 ? 1 : kind == 1 ? 0 : 0.75;
        dopt.mirrorShare = kind == 2 ? 1 : 0;
        dopt.besideInPlace = beside;
        dopt.lines = lines;
        dopt.habits = habits.habits, dopt.habitOnly = habits.habitOnly;
        dopt.besideLinesFollow = besideLinesFollow;
        bench::Drawing d = bench::drawPerformance(b, roles, rng, dopt);
        if (durationGuess > 0) {
          const double lnF = std::log(durationGuess);
          const double factor = std::exp(std::uniform_real_distribution<double>(-lnF, lnF)(guessRng));
          d.doc.durationSeconds = (d.endFrame - d.startFrame) * b.frameTime * factor;
        }
        const std::string truth = seenAction(d.clip, d.mirrored);
        // A wave whose wrists do not go to and fro (the hand waves beyond the wrist, the figure's last joint)
        // cannot be drawn as one: not counted in by_visible_action.
        bool visible = true;
        if (issueAction(truth) == "wave") {
          const nlohmann::json traits = motionTraits(d.truth, roles);
          int most = 0;
          for (const auto& w : traits["wrist_reversals"]) most = std::max({most, int(w[0]), int(w[1])});
          visible = most >= 2;
        }
        for (const std::string& v : variants) {
          RetrievalStats st;
          auto res = others.retrieve(d.doc, optionsOf(v), &st);
          if (!res) {
            std::fprintf(stderr, "query failed: %s\n", res.error().str().c_str());
            continue;
          }
          if (dump) {
            nlohmann::json row = {{"kind", kinds[kind]}, {"variant", v},          {"truth", issueAction(truth)},
                                  {"clip", d.clip},      {"yaw", d.yawDegrees},   {"elevation", d.elevationDegrees},
                                  {"seed", seed},        {"start", d.startFrame}, {"end", d.endFrame}};
            if (d.habits) row["habits"] = bench::habitsJson(*d.habits);
            if (d.doc.durationSeconds) row["duration"] = *d.doc.durationSeconds;
            double act = 0;
            for (int f = 0; f < d.truth.frameCount; f += 3)
              act = std::max(act, bench::poseAngleDegrees(d.truth, 0, d.truth, f, roles));
            row["activity"] = act;
            for (SketchJoint j : d.lines) row["lines"].push_back(sketchJointName(j));
            row["end_delta"] = bench::poseAngleDegrees(d.truth, 0, d.truth, d.truth.frameCount - 1, roles);
            row["traits"] = motionTraits(d.truth, roles);
            row["drawn_travel_px"] = length(d.doc.closing.at(SketchJoint::root) - d.doc.initial.at(SketchJoint::root));
            for (const Figure* f : {&d.doc.tpose, &d.doc.initial, &d.doc.closing}) {  // the drawing itself
              nlohmann::json fig = nlohmann::json::object();
              for (int j = 0; j < kSketchJointCount; ++j)
                if (const auto& q = f->joints[size_t(j)]) fig[sketchJointName(SketchJoint(j))] = {q->x, q->y};
              row["sketch"]["figures"].push_back(fig);
            }
            for (const Trajectory& tr : d.doc.trajectories) {
              nlohmann::json pts = nlohmann::json::array();
              for (const InkPoint& q : tr.points) pts.push_back({q.x, q.y});
              row["sketch"]["lines"].push_back({{"joint", sketchJointName(tr.joint)}, {"points", pts}});
            }
            for (const RetrievalResult& r : *res) {
              row["results"].push_back({{"clip", r.clip}, {"action", issueAction(seenAction(r.clip, r.mirrored))},
                                        {"score", r.score}, {"start", r.startFrame}, {"end", r.endFrame},
                                        {"mirrored", r.mirrored}});
              for (const Clip& c : clips)
                if (c.name == r.clip) {  // the segment's root travel on the canvas under the result's camera
                  Vec3 a = framePositions(c, r.startFrame)[size_t(roles[SketchJoint::root])];
                  Vec3 e = framePositions(c, r.endFrame)[size_t(roles[SketchJoint::root])];
                  if (r.mirrored) a.x = -a.x, e.x = -e.x;
                  row["results"].back()["travel_px"] = length(r.camera.project(e) - r.camera.project(a));
                  row["results"].back()["seconds"] = (r.endFrame - r.startFrame) * c.frameTime;
                }
              if (row["results"].size() > 10) continue;
              for (const Clip& c : clips)
                if (c.name == r.clip)
                  row["results"].back()["traits"] = motionTraits(subClip(c, r.startFrame, r.endFrame), roles);
            }
            std::fprintf(dump, "%s\n", row.dump().c_str());
          }
          std::vector<Tally*> tallies = {&tally[kinds[kind]][v], &tally["all"][v], &byAction[v][issueAction(truth)]};
          if (visible) tallies.push_back(&byVisibleAction[v][issueAction(truth)]);
          for (Tally* t : tallies) {
            t->n++, t->ms += st.totalMs;
            bool found = false, foundLabel = false, foundWalk = false;
            for (size_t r = 0; r < res->size() && r < 5; ++r) {
              const std::string seen = seenAction((*res)[r].clip, (*res)[r].mirrored);
              const bool same = issueAction(seen) == issueAction(truth), label = seen == truth,
                         walk = walkFamily(seen) == walkFamily(truth);
              if (r == 0) {
                t->first += same, t->firstLabel += label, t->firstWalk += walk;
                t->firstMirrored += (*res)[r].mirrored;
              }
              found |= same, foundLabel |= label, foundWalk |= walk;
            }
            t->top5 += found, t->top5Label += foundLabel, t->top5Walk += foundWalk;
          }
          if (verbose && (res->empty() || issueAction(seenAction(res->front().clip, res->front().mirrored)) !=
                                               issueAction(truth))) {
            std::fprintf(stderr, "\nmiss [%s %s] %s %d-%d%s%s yaw %.0f:", kinds[kind], v.c_str(), d.clip.c_str(),
                         d.startFrame, d.endFrame, d.mirrored ? " mirrored" : "", d.artist ? " artist" : "",
                         d.yawDegrees);
            for (SketchJoint j : d.lines) std::fprintf(stderr, " [%s]", sketchJointName(j));
            int rank = -1;
            for (size_t r = 0; r < res->size() && rank < 0; ++r)
              if (issueAction(seenAction((*res)[r].clip, (*res)[r].mirrored)) == issueAction(truth)) rank = int(r);
            std::fprintf(stderr, " rank %d:", rank);
            // The end poses' mean bone angle to the drawn performance's (degrees).
            auto poseErr = [&](const RetrievalResult& r) {
              const Clip* src = nullptr;
              for (const Clip& c : clips)
                if (c.name == r.clip) src = &c;
              if (!src) return -1.0;
              Clip seg = subClip(*src, r.startFrame, r.endFrame);
              if (r.mirrored) seg = mirrorClip(seg);
              return 0.5 * (bench::poseAngleDegrees(d.truth, 0, seg, 0, roles) +
                            bench::poseAngleDegrees(d.truth, d.truth.frameCount - 1, seg, seg.frameCount - 1, roles));
            };
            if (!res->empty()) std::fprintf(stderr, " pose error first %.1f", poseErr(res->front()));
            if (rank >= 0) std::fprintf(stderr, " same action %.1f", poseErr((*res)[size_t(rank)]));
            for (size_t r = 0; r < res->size() && r < 5; ++r)
              std::fprintf(stderr, " | %s%s %d-%d %.1f (%.0f+%.0f sim %.2f)", (*res)[r].clip.c_str() + 10,
                           (*res)[r].mirrored ? " (m)" : "", (*res)[r].startFrame, (*res)[r].endFrame,
                           (*res)[r].score, (*res)[r].initialDistance, (*res)[r].closingDistance,
                           (*res)[r].trajectorySimilarity);
          }
        }
      }
      std::fprintf(stderr, "\rseed %u: %d/%d", seed, k + 1, clipsPerSeed);
    }
    std::fprintf(stderr, "\n");
  }
  nlohmann::json out;
  out["benchmark"] = "retrieval_drawings";
  out["data"] = {{"clips", clips.size()}, {"frames", all.store().frames}, {"eligible_clips", eligible.size()}};
  out["seeds"] = seeds;
  out["clips_per_seed"] = clipsPerSeed;
  out["habits"] = habits.habits ? (habits.habitOnly.empty() ? "all" : habits.habitOnly) : "none";
  if (durationGuess > 0)
    out["duration_guess"] = {{"factor", durationGuess},
                             {"weight", now.prior.targetWeight},
                             {"tolerance", now.prior.targetTolerance},
                             {"window", now.prior.targetWindow}};
  out["default_knobs"] = {{"library_proportions", now.proportions.library},
                          {"leg_splay", now.proportions.legSplay},
                          {"limb_lengthening", now.proportions.limbLengthening},
                          {"posture_hips", now.proportions.postureHips},
                          {"unlined_travel_weight", now.prior.unlinedTravelWeight},
                          {"line_overrun_weight", now.prior.lineOverrunWeight},
                          {"travel_margin", now.prior.travelMargin},
                          {"centroid_weight", now.terms.centroid},
                          {"bone_vector_weight", now.terms.boneVector},
                          {"feet_weight", now.terms.feet},
                          {"feet_cap", now.terms.feetCap},
                          {"paper_distance_weight", now.terms.paperDistance},
                          {"fit_weight", now.fit.weight}};
  for (auto& [kind, byVariant] : tally)
    for (auto& [v, t] : byVariant) out["results"][kind][v] = t.json();
  for (auto& [v, byTruth] : byAction)
    for (auto& [action, t] : byTruth) out["by_action"][v][action] = t.json();
  for (auto& [v, byTruth] : byVisibleAction)
    for (auto& [action, t] : byTruth) out["by_visible_action"][v][action] = t.json();
  std::cout << out.dump(2) << "\n";
  return 0;
}
