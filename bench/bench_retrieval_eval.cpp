// Evaluation of sketch retrieval on synthetic artist-like sketches made from
// random library segments (random view yaw all around, some elevation, joint
// jitter, bone lengths off, the figure anywhere on the canvas, unevenly
// sampled jittered motion lines): hit@1 / hit@5 by noise level for the
// paper's method and the default one, the orientation recovery error, and
// the paper's tolerance analysis (section 6: posture distance against a
// root-orientation error of 0, 45, 90, 135 degrees over 2000 random frames).
// A hit: the right clip, the segment overlapping the true one by at least
// half of the true one. Prints one JSON object.
// Usage: bench_retrieval_eval [--data DIR] [--queries N] [--seed S] [--pivot spine|root] [--levels 0,1,2,3]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "motion/library.h"
#include "recon/sketch_view.h"
#include "retrieval/sketch_retrieval.h"
#include "testsupport/synthetic_sketch.h"

using namespace ms;
using Clock = std::chrono::steady_clock;

namespace {

struct Level {
  const char* name;
  double jitter, bones, trajJitter, maxElevation;
};
const Level kLevels[] = {
    {"none", 0, 0, 0, 0},
    {"low", 3, 0.05, 3, 15},
    {"medium", 6, 0.10, 6, 20},
    {"high", 10, 0.15, 10, 25},
};

bool hit(const RetrievalResult& r, const std::string& clip, int s, int e) {
  if (r.clip != clip || r.mirrored) return false;  // the sketch is of the clip itself, not its mirror image
  int ov = std::min(r.endFrame, e) - std::max(r.startFrame, s) + 1;
  return 2 * ov >= e - s + 1;
}

double angleDeg(Vec3 a, Vec3 b) {
  return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data";
  int queries = 100;
  unsigned seed = 1;
  PelvisPivot pivot = PelvisPivot::spine;
  std::vector<int> levels = {0, 1, 2, 3};
  RetrievalOptions base;  // tuning knobs of the default method, from the command line
  bool defaultOnly = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--queries" && i + 1 < argc) queries = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = unsigned(std::atoi(argv[++i]));
    else if (a == "--pivot" && i + 1 < argc)
      pivot = std::string(argv[++i]) == "root" ? PelvisPivot::root : PelvisPivot::spine;
    else if (a == "--weights" && i + 1 < argc) {
      PostureWeights w;
      std::sscanf(argv[++i], "%lf,%lf,%lf", &w.boneAngle, &w.lengthRatio, &w.position);
      base.weights = w;
    } else if (a == "--trajectory-weight" && i + 1 < argc) base.terms.trajectory = std::atof(argv[++i]);
    else if (a == "--position-weight" && i + 1 < argc) base.terms.position = std::atof(argv[++i]);
    else if (a == "--initial-candidates" && i + 1 < argc) base.budget.initialCandidates = std::atoi(argv[++i]);
    else if (a == "--closing-candidates" && i + 1 < argc) base.budget.closingCandidates = std::atoi(argv[++i]);
    else if (a == "--default-only") defaultOnly = true;
    else if (a == "--bone-vector-weight" && i + 1 < argc) base.terms.boneVector = std::atof(argv[++i]);
    else if (a == "--feet-weight" && i + 1 < argc) base.terms.feet = std::atof(argv[++i]);
    else if (a == "--feet-floor" && i + 1 < argc) base.terms.feetFloor = std::atof(argv[++i]);
    else if (a == "--mirrored-cost" && i + 1 < argc) base.mirror.cost = std::atof(argv[++i]);
    else if (a == "--library-proportions" && i + 1 < argc) base.proportions.library = std::atoi(argv[++i]) != 0;
    else if (a == "--limb-lengthening" && i + 1 < argc) base.proportions.limbLengthening = std::atoi(argv[++i]) != 0;
    else if (a == "--unlined-travel-weight" && i + 1 < argc) base.prior.unlinedTravelWeight = std::atof(argv[++i]);
    else if (a == "--line-overrun-weight" && i + 1 < argc) base.prior.lineOverrunWeight = std::atof(argv[++i]);
    else if (a == "--travel-margin" && i + 1 < argc) base.prior.travelMargin = std::atof(argv[++i]);
    else if (a == "--proportion-tolerance" && i + 1 < argc) base.proportions.tolerance = std::atof(argv[++i]);
    else if (a == "--mirrored" && i + 1 < argc) base.includeMirrored = std::atoi(argv[++i]) != 0;
    else if (a == "--trajectory-samples" && i + 1 < argc) base.trajectorySamples = std::atoi(argv[++i]);
    else if (a == "--refine-elevations" && i + 1 < argc) {
      base.views.elevationRefineDegrees.clear();
      std::string list = argv[++i];
      for (size_t p = 0; p < list.size();) {
        size_t q = list.find(',', p);
        base.views.elevationRefineDegrees.push_back(std::atof(list.substr(p, q - p).c_str()));
        p = q == std::string::npos ? list.size() : q + 1;
      }
    } else if (a == "--coarse-elevation" && i + 1 < argc) base.views.coarseElevationDegrees = std::atof(argv[++i]);
    else if (a == "--paired-candidates" && i + 1 < argc) base.budget.pairedCandidates = std::atoi(argv[++i]);
    else if (a == "--views-per-candidate" && i + 1 < argc) base.budget.viewsPerCandidate = std::atoi(argv[++i]);
    else if (a == "--views-with-distance" && i + 1 < argc) base.budget.viewsWithDistance = std::atoi(argv[++i]);
    else if (a == "--trajectory-candidates" && i + 1 < argc) base.budget.trajectoryCandidates = std::atoi(argv[++i]);
    else if (a == "--coarse-yaws" && i + 1 < argc) base.budget.coarseYaws = std::atoi(argv[++i]);
    else if (a == "--paper-distance-weight" && i + 1 < argc) base.terms.paperDistance = std::atof(argv[++i]);
    else if (a == "--centroid-weight" && i + 1 < argc) base.terms.centroid = std::atof(argv[++i]);
    else if (a == "--fit-candidates" && i + 1 < argc) base.fit.candidates = std::atoi(argv[++i]);
    else if (a == "--fit-weight" && i + 1 < argc) base.fit.weight = std::atof(argv[++i]);
    else if (a == "--fit-joint-sigma" && i + 1 < argc) base.fit.jointSigmaPx = std::atof(argv[++i]);
    else if (a == "--fit-line-sigma" && i + 1 < argc) base.fit.lineSigmaPx = std::atof(argv[++i]);
    else if (a == "--fit-line-weight" && i + 1 < argc) base.fit.lineWeight = std::atof(argv[++i]);
    else if (a == "--fit-scale-sigma" && i + 1 < argc) base.fit.scaleSigma = std::atof(argv[++i]);
    else if (a == "--fit-iterations" && i + 1 < argc) base.fit.iterations = std::atoi(argv[++i]);
    else if (a == "--fit-path-points" && i + 1 < argc) base.fit.pathPoints = std::atoi(argv[++i]);
    else if (a == "--duration-prior" && i + 1 < argc) base.prior.durationWeight = std::atof(argv[++i]);
    else if (a == "--duration-prior-seconds" && i + 1 < argc) base.prior.durationSeconds = std::atof(argv[++i]);
    else if (a == "--speed-weight" && i + 1 < argc) base.prior.speedWeight = std::atof(argv[++i]);
    else if (a == "--speed-floor" && i + 1 < argc) base.prior.speedFloor = std::atof(argv[++i]);
    else if (a == "--levels" && i + 1 < argc) {
      levels.clear();
      for (char c : std::string(argv[++i])) if (c >= '0' && c <= '3') levels.push_back(c - '0');
    } else {
      std::fprintf(
          stderr,
          "usage: bench_retrieval_eval [--data DIR] [--queries N] [--seed S] [--pivot spine|root] [--levels 0123]\n");
      return 2;
    }
  }
  if (!std::filesystem::is_directory(data)) {
    std::fprintf(stderr, "bench_retrieval_eval: no data at %s\n", data.c_str());
    return 2;
  }
  auto lib = Library::open(":memory:");
  (*lib)->import({data});
  std::vector<Clip> clips = (*lib)->loadAllClips();
  SketchRetriever retriever = SketchRetriever::build(clips, {pivot, 2});
  auto roles = *mapJointRoles(*clips[0].skeleton);

  nlohmann::json out;
  out["machine"] = {{"threads", 2}, {"cpu", "2-core shared VM"}};
  out["data"] = {{"clips", clips.size()}, {"frames", retriever.store().frames}, {"dir", data}};
  out["pelvis_pivot"] = pelvisPivotName(pivot);
  out["queries_per_level"] = queries;
  out["over_short"] = {{"duration_prior", base.prior.durationWeight},
                       {"duration_prior_seconds", base.prior.durationSeconds},
                       {"speed_weight", base.prior.speedWeight},
                       {"speed_floor", base.prior.speedFloor}};
  std::mt19937 rng(seed);
  for (int li : levels) {
    const Level& L = kLevels[li];
    struct Tally { int h1 = 0, h5 = 0, n = 0, empty = 0; double ms = 0, pms = 0, sms = 0, tms = 0, rms = 0; } tally[2];
    double normalErr = 0;
    int normalN = 0;
    for (int q = 0; q < queries; ++q) {
      const Clip& clip = clips[std::uniform_int_distribution<size_t>(0, clips.size() - 1)(rng)];
      int len = std::uniform_int_distribution<int>(20, 90)(rng);
      len = std::min(len, clip.frameCount - 1);
      int start = std::uniform_int_distribution<int>(0, clip.frameCount - 1 - len)(rng);
      int end = start + len;
      double yaw = std::uniform_real_distribution<double>(0, 360)(rng);
      double elev = std::uniform_real_distribution<double>(-0.3 * L.maxElevation, L.maxElevation)(rng);
      SketchNoise noise;
      noise.jointJitterPx = L.jitter, noise.boneLengthError = L.bones, noise.trajectoryJitterPx = L.trajJitter;
      noise.scalePxPerUnit = std::uniform_real_distribution<double>(1.8, 3.0)(rng);
      auto sk = syntheticSketchWithCamera(clip, roles, start, end, yaw, elev, noise, rng());
      if (!sk) continue;
      for (int m = defaultOnly ? 1 : 0; m < 2; ++m) {
        RetrievalOptions o = base;
        o.method = m == 0 ? RetrievalMethod::paper : RetrievalMethod::improved;
        o.top = 5;
        RetrievalStats st;
        auto res = retriever.retrieve(sk->doc, o, &st);
        if (!res) {
          std::fprintf(stderr, "query failed: %s\n", res.error().str().c_str());
          continue;
        }
        Tally& t = tally[m];
        t.n++, t.ms += st.totalMs, t.pms += st.postureMs, t.sms += st.segmentMs, t.tms += st.trajectoryMs,
            t.rms += st.rerankMs;
        if (res->empty()) t.empty++;
        for (size_t k = 0; k < res->size(); ++k)
          if (hit((*res)[k], clip.name, start, end)) {
            if (k == 0) t.h1++;
            t.h5++;
            break;
          }
        if (std::getenv("MS_EVAL_VERBOSE") && m == 1 && (res->empty() || !hit(res->front(), clip.name, start, end))) {
          std::fprintf(stderr, "\nmiss: %s %d-%d yaw %.0f elev %.0f\n", clip.name.c_str(), start, end, yaw, elev);
          for (size_t k = 0; k < res->size() && k < 5; ++k) {
            const auto& r = (*res)[k];
            std::fprintf(stderr, "  %zu %s %d-%d score %.2f di %.2f dc %.2f sim %.2f%s\n", k, r.clip.c_str(),
                         r.startFrame, r.endFrame, r.score, r.initialDistance, r.closingDistance,
                         r.trajectorySimilarity, hit(r, clip.name, start, end) ? "  <== true" : "");
          }
        }
        if (m == 1) {
          // True pelvis normal in the view against the nearer recovered one.
          const StoredClip* sc = nullptr;
          for (const auto& c : retriever.store().clips) if (c.name == clip.name) sc = &c;
          int g = sc->firstFrame + start;
          Vec3 trueN = rotate(sk->camera.rotation, retriever.store().pelvisNormal(g));
          normalErr += std::min(angleDeg(trueN, st.initialNormals[0]), angleDeg(trueN, st.initialNormals[1]));
          normalN++;
        }
      }
      std::fprintf(stderr, "\r%s %d/%d", L.name, q + 1, queries);
    }
    std::fprintf(stderr, "\n");
    nlohmann::json lj;
    lj["joint_jitter_px"] = L.jitter, lj["bone_length_error"] = L.bones, lj["trajectory_jitter_px"] = L.trajJitter;
    lj["max_elevation_deg"] = L.maxElevation;
    lj["mean_normal_error_deg"] = normalN ? normalErr / normalN : 0;
    for (int m = 0; m < 2; ++m) {
      const Tally& t = tally[m];
      lj[m == 0 ? "paper" : "default"] = {{"hit_at_1", t.n ? double(t.h1) / t.n : 0},
                                          {"hit_at_5", t.n ? double(t.h5) / t.n : 0},
                                          {"no_result", t.empty},
                                          {"queries", t.n},
                                          {"mean_ms", t.n ? t.ms / t.n : 0},
                                          {"mean_posture_ms", t.n ? t.pms / t.n : 0},
                                          {"mean_segment_ms", t.n ? t.sms / t.n : 0},
                                          {"mean_trajectory_ms", t.n ? t.tms / t.n : 0},
                                          {"mean_rerank_ms", t.n ? t.rms / t.n : 0}};
    }
    out["levels"][L.name] = lj;
  }

  // Tolerance analysis (paper, section 6): a frame projected under a view,
  // compared with itself projected after turning the root orientation.
  {
    const PostureStore& st = retriever.store();
    std::uniform_int_distribution<int> frame(0, st.frames - 1);
    const double errs[] = {0, 45, 90, 135};
    double sum[4] = {0, 0, 0, 0};
    const int samples = 2000;
    std::array<double, 15> tposeLen = retriever.meanBoneLengths();
    for (int i = 0; i < samples; ++i) {
      int g = frame(rng);
      const StoredClip& clip = st.clips[st.clipOfFrame(g)];
      std::array<double, 15> len;
      for (int b = 0; b < 15; ++b) len[b] = clip.boneLengths[b];
      double yaw = std::uniform_real_distribution<double>(0, 2 * std::numbers::pi)(rng);
      Quat view = rotationY(yaw);
      PostureFeatures sketch = postureFeatures(projectStoreFrame(st, g, view), len);
      for (int e = 0; e < 4; ++e) {
        Quat turned = view * rotationY(errs[e] * std::numbers::pi / 180);
        sum[e] += postureDistance(postureFeatures(projectStoreFrame(st, g, turned), len), sketch, {});
      }
    }
    (void)tposeLen;
    nlohmann::json tj;
    for (int e = 0; e < 4; ++e) tj[std::to_string(int(errs[e]))] = sum[e] / samples;
    out["tolerance_analysis"] = {{"frames", samples}, {"mean_distance_by_root_error_deg", tj},
                                 {"paper_threshold", 10}};
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
