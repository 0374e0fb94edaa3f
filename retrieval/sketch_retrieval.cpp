// Sketch retrieval, both methods. Sections:
//   1. sketch checks and sketch-side quantities (scale, normals, features)
//   2. shared helpers (threads, clustering, trajectories)
//   3. the paper's method
//   4. the improved (default) method
//   5. SketchRetriever
#include "retrieval/sketch_retrieval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <thread>

#include "recon/sketch_view.h"
#include "retrieval/drawn_proportions.h"
#include "retrieval/mirror_sketch.h"
#include "retrieval/posture_kernel.h"
#include "retrieval/segment_fit.h"
#include "retrieval/segment_prior.h"
#include "retrieval/trajectory_distance.h"
#include "sketch/figure_reading.h"

namespace ms {

const char* retrievalMethodName(RetrievalMethod m) { return m == RetrievalMethod::paper ? "paper" : "default"; }

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// ---------------------------------------------------------------- 1. sketch

struct SketchSide {
  double scale = 1;           // canvas pixels per file unit
  double canvasWidth = 1600;  // pixels
  double figureHeight = 1;    // T-pose bounding-box height, pixels
  PostureWeights weights;
  double trajectoryThreshold = 0.7;
  std::array<PelvisRecovery, 2> recovery;  // initial, closing
  std::array<PostureFeatures, 2> features;
  std::array<Vec2, 2> rootCanvas;
  std::array<std::array<Vec2, kPostureJoints>, 2> canvasJoints;  // the 16 posture joints, canvas pixels
  // The 16 joints relative to their centroid, view coordinates divided by the scale (file units).
  std::array<std::array<float, kPostureJoints>, 2> relX, relY;
  std::array<Vec2, 2> centroidCanvas;
  Vec2 resultAnchor;  // canvas: the initial figure's joint centroid as drawn (results' cameras put the start frame's
                      // there)
  // The 15 posture bones (child - parent), view coordinates divided by the scale (file units).
  std::array<std::array<Vec2, kPostureBones>, 2> bone;
  // Both toes drawn in both postures: the feet term (ScoreTerms::feet) is on.
  bool hasFeet = false;
  // Per posture, the drawn ankle -> toe vectors (left, right), view coordinates, pixels.
  std::array<std::array<Vec2, 2>, 2> foot{};
  // The drawn legs' length over the legs as read (drawn_proportions.h moves legs, not feet): a projected foot
  // times the clip's scale times this is drawn as the artist draws feet.
  double footFactor = 1;
  // Whether the drawn feet can tell which way they point (ScoreTerms::feetFloor).
  bool feetReadable = true;
  // The coarse joints (posture_kernel.h) about their own centroid, file units.
  std::array<std::array<float, kCoarseJointCount>, 2> coarseX, coarseY;
  struct Line {
    int joint = 0;             // posture joint 0..15 (toes follow their ankle)
    std::vector<Vec2> points;  // canvas pixels, median-filtered
    bool backward = false;     // drawn from the closing figure back to the initial one (sketch/layout_reading.h)
  };
  std::vector<Line> lines;
  // No root line: the closing figure may be laid out beside the first (LayoutReading); the T-pose figure's
  // height that reading measures by (sketch/layout_reading.h tposeFigureHeight).
  bool layoutPossible = false;
  double layoutHeight = 0;
};

const Figure& figureOf(const SketchDocument& d, int k) { return k == 0 ? d.initial : d.closing; }
const char* figureName(int k) { return k == 0 ? "initial" : "closing"; }

std::optional<Error> checkCanvas(const SketchDocument& d, const std::string& file) {
  // A figure may leave the canvas (held-out sketches of the library's dashes
  // reach 4,000 px beyond its edge); farOutsideCanvas (sketch/document.h)
  // is what a broken file looks like.
  auto where = [&](double x, double y) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "at (%.0f, %.0f), far outside the %.0fx%.0f canvas", x, y, d.canvasWidth,
                  d.canvasHeight);
    return std::string(buf);
  };
  const std::pair<const char*, const Figure*> figs[] = {
      {"tpose", &d.tpose}, {"initial", &d.initial}, {"closing", &d.closing}};
  for (auto [name, fig] : figs)
    for (int j = 0; j < kSketchJointCount; ++j)
      if (fig->joints[j] && farOutsideCanvas(d, fig->joints[j]->x, fig->joints[j]->y))
        return Error{file, 0, std::string(name) + ".joints." + sketchJointName(j),
                     where(fig->joints[j]->x, fig->joints[j]->y)};
  for (size_t i = 0; i < d.trajectories.size(); ++i)
    for (size_t k = 0; k < d.trajectories[i].points.size(); ++k) {
      const InkPoint& p = d.trajectories[i].points[k];
      if (farOutsideCanvas(d, p.x, p.y))
        return Error{file, 0,
                     "trajectories[" + std::to_string(i) + "].points[" + std::to_string(k) + "] (" +
                         sketchJointName(d.trajectories[i].joint) + ")",
                     where(p.x, p.y)};
    }
  return std::nullopt;
}

std::array<Vec2, kPostureJoints> figureView(const Figure& f) {
  std::array<Vec2, kPostureJoints> v;
  for (int j = 0; j < kPostureJoints; ++j) v[j] = canvasToView(f.at(SketchJoint(j)));
  return v;
}

Expected<SketchSide> prepareSketch(const SketchDocument& d, const std::array<double, 15>& bones3D,
                                   const RetrievalOptions& o, PelvisPivot pivot, const std::string& file,
                                   std::vector<std::string>& notes) {
  if (auto e = checkSketchForRetrieval(d, file)) return *e;
  SketchSide s;
  auto scale = tposeScale(d.tpose, bones3D, file);
  if (!scale) return scale.error();
  s.scale = *scale;
  s.canvasWidth = d.canvasWidth;
  double minY = 1e300, maxY = -1e300;
  for (int j = 0; j < kPostureJoints; ++j)
    minY = std::min(minY, d.tpose.at(SketchJoint(j)).y), maxY = std::max(maxY, d.tpose.at(SketchJoint(j)).y);
  s.figureHeight = std::max(1.0, maxY - minY);
  const auto& sw = d.settings.postureWeights;
  s.weights = o.weights ? *o.weights : PostureWeights{sw[0], sw[1], sw[2]};
  s.trajectoryThreshold = o.trajectoryThreshold ? *o.trajectoryThreshold : d.settings.trajectoryThreshold;
  PelvisTemplate tpl = pelvisTemplate(d.tpose, pivot);
  auto tposeView = figureView(d.tpose);
  std::array<double, 15> tposeLengths;
  const auto& bones = sketchBones();
  for (int b = 0; b < 15; ++b)
    tposeLengths[b] = length(tposeView[int(bones[b].second)] - tposeView[int(bones[b].first)]);
  for (int k = 0; k < 2; ++k) {
    const Figure& f = figureOf(d, k);
    auto rec = recoverFigureNormals(f, tpl, pivot);
    if (!rec) {
      Error e = rec.error();
      e.file = file,
      e.field = std::string(figureName(k)) + ".joints." + (pivot == PelvisPivot::root ? "root" : "spine");
      return e;
    }
    if (rec->clamped)
      notes.push_back(std::string(figureName(k)) + ": pelvis foreshortened past the T-pose; depth clamped to 0");
    if (rec->edgeOn)
      notes.push_back(std::string(figureName(k)) + ": pelvis plane seen edge-on; the two normals nearly agree");
    s.recovery[k] = *rec;
    auto view = figureView(f);
    s.features[k] = postureFeatures(view, tposeLengths);
    Vec2 mean{0, 0};
    for (const Vec2& v : view) mean = mean + v * (1.0 / kPostureJoints);
    s.centroidCanvas[k] = {mean.x, -mean.y};
    for (int j = 0; j < kPostureJoints; ++j)
      s.relX[k][j] = float((view[j].x - mean.x) / s.scale), s.relY[k][j] = float((view[j].y - mean.y) / s.scale);
    Vec2 coarseMean{0, 0};
    for (int j : kCoarseJoints) coarseMean = coarseMean + view[j] * (1.0 / kCoarseJointCount);
    for (int i = 0; i < kCoarseJointCount; ++i) {
      s.coarseX[k][i] = float((view[kCoarseJoints[i]].x - coarseMean.x) / s.scale);
      s.coarseY[k][i] = float((view[kCoarseJoints[i]].y - coarseMean.y) / s.scale);
    }
    for (int b = 0; b < kPostureBones; ++b)
      s.bone[k][b] = (view[int(bones[b].second)] - view[int(bones[b].first)]) * (1.0 / s.scale);
    if (k == 0) s.resultAnchor = s.centroidCanvas[0];
    for (int side = 0; side < 2; ++side) {
      const SketchJoint ankle = side == 0 ? SketchJoint::l_ankle : SketchJoint::r_ankle;
      const SketchJoint toe = side == 0 ? SketchJoint::l_toe : SketchJoint::r_toe;
      if (f.has(toe)) s.foot[k][side] = canvasToView(f.at(toe)) - canvasToView(f.at(ankle));
    }
    s.rootCanvas[k] = f.at(SketchJoint::root);
    for (int j = 0; j < kPostureJoints; ++j) s.canvasJoints[k][j] = f.at(SketchJoint(j));
  }
  s.hasFeet = true;
  for (int k = 0; k < 2; ++k)
    s.hasFeet = s.hasFeet && figureOf(d, k).has(SketchJoint::l_toe) && figureOf(d, k).has(SketchJoint::r_toe);
  for (const Trajectory& t : d.trajectories) {
    SketchSide::Line line;
    int j = int(t.joint);
    line.joint = j == int(SketchJoint::l_toe)   ? int(SketchJoint::l_ankle)
                 : j == int(SketchJoint::r_toe) ? int(SketchJoint::r_ankle)
                                                : j;
    std::vector<Vec2> raw;
    for (const InkPoint& p : t.points) raw.push_back({p.x, p.y});
    line.points = medianFilter(raw, o.medianWindow);
    const std::vector<double> toward = towardClosing(d, line.points, SketchJoint(line.joint));
    line.backward = toward.size() > 1 && toward.front() > 0.5;
    s.lines.push_back(std::move(line));
  }
  s.layoutPossible = placementMayBeLayout(d, o.layout.shares);
  s.layoutHeight = tposeFigureHeight(d.tpose);
  return s;
}

// ---------------------------------------------------------------- 2. helpers

template <class F>
void parallelClips(int clips, int threads, F&& f) {
  threads = std::max(1, std::min(threads, clips));
  if (threads == 1) {
    for (int c = 0; c < clips; ++c) f(c);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int c = t; c < clips; c += threads) f(c);
    });
  for (auto& th : pool) th.join();
}

// Runs of hit frames (dist < threshold) no more than `gap` frames apart;
// the representative of each run is its lowest-distance frame.
std::vector<int> clusterRepresentatives(const std::vector<float>& dist, int begin, int end, double threshold, int gap) {
  std::vector<int> reps;
  int best = -1, last = -1000000;
  for (int g = begin; g < end; ++g) {
    if (!(dist[g] < threshold)) continue;
    if (g - last > gap && best >= 0) reps.push_back(best), best = -1;
    if (best < 0 || dist[g] < dist[best]) best = g;
    last = g;
  }
  if (best >= 0) reps.push_back(best);
  return reps;
}

// Frames in [begin, end) that are the minimum of dist within +-radius.
std::vector<int> localMinima(const std::vector<float>& dist, int begin, int end, int radius) {
  std::vector<int> out;
  for (int g = begin; g < end; ++g) {
    bool isMin = true;
    for (int k = std::max(begin, g - radius); k < std::min(end, g + radius + 1) && isMin; ++k)
      if (dist[k] < dist[g] || (dist[k] == dist[g] && k < g)) isMin = false;
    if (isMin) out.push_back(g);
  }
  return out;
}

Vec3 normalOf(const PostureStore& s, int g) { return s.pelvisNormal(g); }

double clipScale(const SketchSide& s, const StoredClip& c, const std::array<double, 15>& mean) {
  double sm = 0, sc = 0;
  for (int b = 0; b < 15; ++b) sm += mean[b], sc += c.boneLengths[b];
  return sc > 0 ? s.scale * sm / sc : s.scale;
}

// Canvas path of a posture joint over store frames [g0, g1] under a camera,
// every `step` frames (and the last one).
std::vector<Vec2> projectedPath(const PostureStore& st, int joint, int g0, int g1, const SketchCamera& cam,
                                int step = 1) {
  std::vector<Vec2> out;
  out.reserve((g1 - g0) / step + 2);
  for (int g = g0; g <= g1; g += step) out.push_back(cam.project(st.worldJoint(g, joint)));
  if ((g1 - g0) % step) out.push_back(cam.project(st.worldJoint(g1, joint)));
  return out;
}

template <size_t N>
double mean(const std::array<double, N>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / double(N);
}

// Mean distance (pixels) between the sketched joints and the projected ones,
// both about their centroids, as a percentage of the T-pose figure's height.
double centroidOffset(const std::array<Vec2, kPostureJoints>& p, double scale, const SketchSide& s, int fig) {
  Vec2 c{0, 0};
  for (const Vec2& q : p) c = c + q * (1.0 / kPostureJoints);
  std::array<double, kPostureJoints> d;
  for (int j = 0; j < kPostureJoints; ++j)
    d[j] = length(Vec2{(p[j].x - c.x) - s.relX[fig][j], (p[j].y - c.y) - s.relY[fig][j]});
  return 100.0 * scale * mean(d) / s.figureHeight;
}

// The bone term (RetrievalOptions::boneVectorWeight): the mean bone vector
// difference, percent of the T-pose figure's height.
double boneTerm(const std::array<Vec2, kPostureJoints>& p, double scale, const SketchSide& s, int fig,
                const RetrievalOptions& o) {
  if (o.terms.boneVector == 0) return 0;
  const auto& bones = sketchBones();
  std::array<double, kPostureBones> vec{};
  for (int b = 0; b < kPostureBones; ++b)
    vec[b] = length(p[int(bones[b].second)] - p[int(bones[b].first)] - s.bone[fig][b]);
  return o.terms.boneVector * (100.0 * scale / s.figureHeight) * mean(vec);
}

// The projected ankle -> toe vectors (left, right) of a store frame under a canonical -> view rotation, view
// units (file units).
using FeetView = std::array<Vec2, 2>;
FeetView projectFeet(const PostureStore& st, int g, const Mat3& m) {
  FeetView out;
  for (int side = 0; side < 2; ++side) {
    const Vec3 c = st.canonicalJoint(g, side == 0 ? int(SketchJoint::l_toe) : int(SketchJoint::r_toe)) -
                   st.canonicalJoint(g, side == 0 ? int(SketchJoint::l_ankle) : int(SketchJoint::r_ankle));
    out[side] = {m.m[0][0] * c.x + m.m[0][1] * c.y + m.m[0][2] * c.z,
                 m.m[1][0] * c.x + m.m[1][1] * c.y + m.m[1][2] * c.z};
  }
  return out;
}

// The drawn legs' mean length (hip -> knee -> ankle) in `tpose`, pixels; 0 without them.
double drawnLegPx(const Figure& tpose) {
  using J = SketchJoint;
  double sum = 0;
  int n = 0;
  for (const auto& leg : {std::array{J::l_hip, J::l_knee, J::l_ankle}, std::array{J::r_hip, J::r_knee, J::r_ankle}})
    if (tpose.has(leg[0]) && tpose.has(leg[1]) && tpose.has(leg[2]))
      sum += length(tpose.at(leg[1]) - tpose.at(leg[0])) + length(tpose.at(leg[2]) - tpose.at(leg[1])), ++n;
  return n > 0 ? sum / n : 0;
}

// Whether the drawing's feet can tell which way they point (ScoreTerms::feetFloor): its drawn legs at least
// feetFloor times the jitter its T-pose shows (sketch/figure_reading.h estimateImprecision).
bool feetReadable(const Figure& tpose, const ScoreTerms& t) {
  return drawnLegPx(tpose) >= t.feetFloor * estimateImprecision(tpose).jitterPx;
}

// The feet term (ScoreTerms::feet) of a figure for a clip at `scale` (canvas pixels per file unit), 0 without
// drawn toes or stored ones.
double feetTerm(const PostureStore& st, int g, const StoredClip& clip, const Mat3& canonicalToView, double scale,
                const SketchSide& s, int fig, const RetrievalOptions& o) {
  if (o.terms.feet == 0 || !s.feetReadable || !s.hasFeet || !clip.hasToes) return 0;
  const FeetView feet = projectFeet(st, g, canonicalToView);
  double d = 0;
  for (int side = 0; side < 2; ++side)
    d += footCost(feet[side] * (scale * s.footFactor), s.foot[fig][side], o.fit.jointSigmaPx, o.terms.feetCap);
  return o.terms.feet * d;
}

// The position part of the default method's figure distance (without the paper's Dist).
double shapeDistance(const std::array<Vec2, kPostureJoints>& p, double scale, const SketchSide& s, int fig,
                     const RetrievalOptions& o) {
  double d = boneTerm(p, scale, s, fig, o);
  if (o.terms.centroid != 0) d += o.terms.centroid * centroidOffset(p, scale, s, fig);
  return d;
}

// The camera putting the start frame's joint centroid on the sketched one
// (as read, or with `asDrawn` as drawn: SketchSide::resultAnchor).
SketchCamera centroidCamera(const PostureStore& st, int g, Quat worldToView, double scale, const SketchSide& s,
                            bool asDrawn = false) {
  Vec3 c{0, 0, 0};
  for (int j = 0; j < kPostureJoints; ++j) c = c + st.worldJoint(g, j) * (1.0 / kPostureJoints);
  return anchoredCamera(worldToView, scale, c, asDrawn ? s.resultAnchor : s.centroidCanvas[0]);
}

}  // namespace

std::optional<Error> checkSketchForRetrieval(const SketchDocument& d, const std::string& file) {
  auto problems = validateSketch(d, file);
  if (!problems.empty()) {
    Error e = problems.front();
    if (problems.size() > 1) e.message += " (and " + std::to_string(problems.size() - 1) + " more problems)";
    return e;
  }
  if (auto e = checkCanvas(d, file)) return e;
  const auto& bones = sketchBones();
  for (int b = 0; b < kPostureBones; ++b) {
    auto [p, c] = bones[b];
    if (length(d.tpose.at(c) - d.tpose.at(p)) < 0.5)
      return Error{file, 0, std::string("tpose.joints.") + sketchJointName(c),
                   std::string("T-pose bone ") + sketchJointName(p) + "-" + sketchJointName(c) +
                       " has zero length on the canvas"};
  }
  return std::nullopt;
}

std::array<Vec2, kPostureJoints> projectStoreFrame(const PostureStore& st, int g, Quat worldToView) {
  std::array<Vec2, kPostureJoints> out;
  const Mat3 m = toMatrix(worldToView * st.fromCanonical(g));  // canonical -> view
  out[0] = {0, 0};
  for (int j = 1; j < kPostureJoints; ++j) {
    Vec3 c = st.canonicalJoint(g, j);
    out[j] = {m.m[0][0] * c.x + m.m[0][1] * c.y + m.m[0][2] * c.z, m.m[1][0] * c.x + m.m[1][1] * c.y + m.m[1][2] * c.z};
  }
  return out;
}

namespace {

// projectStoreFrame with the frame's canonical -> view rotation given.
std::array<Vec2, kPostureJoints> projectCanonicalFrame(const PostureStore& st, int g, Quat canonicalToView) {
  std::array<Vec2, kPostureJoints> out;
  const Mat3 m = toMatrix(canonicalToView);
  out[0] = {0, 0};
  for (int j = 1; j < kPostureJoints; ++j) {
    Vec3 c = st.canonicalJoint(g, j);
    out[j] = {m.m[0][0] * c.x + m.m[0][1] * c.y + m.m[0][2] * c.z, m.m[1][0] * c.x + m.m[1][1] * c.y + m.m[1][2] * c.z};
  }
  return out;
}

// ---------------------------------------------------------------- 3. paper

std::vector<RetrievalResult> retrievePaper(const PostureStore& st, const std::array<double, 15>& meanBones,
                                           const SketchSide& s, const RetrievalOptions& o, RetrievalStats& stats) {
  auto t0 = Clock::now();
  const int N = st.frames;
  std::array<std::vector<float>, 2> dist;
  std::array<std::vector<std::uint8_t>, 2> which;
  for (int fig = 0; fig < 2; ++fig) dist[fig].assign(N, 0.f), which[fig].assign(N, 0);
  if (o.progressTotal) o.progressTotal->fetch_add(N, std::memory_order_relaxed);
  parallelClips(int(st.clips.size()), o.threads, [&](int c) {
    const StoredClip& clip = st.clips[c];
    struct Counted {  // the clip's frames, once compared
      std::atomic<long long>* done;
      long long frames;
      ~Counted() {
        if (done) done->fetch_add(frames, std::memory_order_relaxed);
      }
    } counted{o.progressDone, clip.frameCount};
    std::array<double, 15> len;
    for (int b = 0; b < 15; ++b) len[b] = clip.boneLengths[b];
    for (int g = clip.firstFrame; g < clip.firstFrame + clip.frameCount; ++g) {
      // Every frame re-projected on the fly: world pose, its pelvis normal,
      // the alignment matrix per recovered normal, projection, Dist.
      Vec3 nd = normalOf(st, g);
      Vec3 root = st.rootPosition(g);
      std::array<Vec3, kPostureJoints> rel;
      for (int j = 0; j < kPostureJoints; ++j) rel[j] = st.worldJoint(g, j) - root;
      for (int fig = 0; fig < 2; ++fig) {
        double best = std::numeric_limits<double>::infinity();
        int bestK = 0;
        for (int k = 0; k < 2; ++k) {
          Quat worldToView = conjugate(alignmentRotation(s.recovery[fig].normals[k], nd));
          std::array<Vec2, kPostureJoints> p;
          for (int j = 0; j < kPostureJoints; ++j) {
            Vec3 v = rotate(worldToView, rel[j]);
            p[j] = {v.x, v.y};
          }
          double d = postureDistance(postureFeatures(p, len), s.features[fig], s.weights);
          if (d < best) best = d, bestK = k;
        }
        dist[fig][g] = float(best), which[fig][g] = std::uint8_t(bestK);
      }
    }
  });
  stats.framesCompared = 4LL * N;
  stats.postureMs = msSince(t0);

  auto t1 = Clock::now();
  struct Candidate {
    int clip, gi, gc;
  };
  std::vector<Candidate> cands;
  for (int c = 0; c < int(st.clips.size()); ++c) {
    const StoredClip& clip = st.clips[c];
    const int b = clip.firstFrame, e = b + clip.frameCount;
    auto ri = clusterRepresentatives(dist[0], b, e, o.postureThreshold, o.clusterGapFrames);
    auto rc = clusterRepresentatives(dist[1], b, e, o.postureThreshold, o.clusterGapFrames);
    stats.initialHits += int(ri.size()), stats.closingHits += int(rc.size());
    const int maxFrames = int(std::lround(o.maxDurationSeconds / clip.frameTime));
    for (int gi : ri)
      for (int gc : rc)
        if (gc > gi && gc - gi <= maxFrames) cands.push_back({c, gi, gc});
  }
  stats.candidateSegments = int(cands.size());
  stats.segmentMs = msSince(t1);

  auto t2 = Clock::now();
  std::vector<std::vector<TurningAngle>> drawn;
  for (const auto& line : s.lines) drawn.push_back(turningAngles(line.points));
  std::vector<RetrievalResult> out;
  for (const Candidate& cd : cands) {
    const StoredClip& clip = st.clips[cd.clip];
    const int k = which[0][cd.gi];
    Vec3 n = s.recovery[0].normals[k];
    Quat worldToView = conjugate(alignmentRotation(n, normalOf(st, cd.gi)));
    SketchCamera cam =
        anchoredCamera(worldToView, clipScale(s, clip, meanBones), st.rootPosition(cd.gi), s.rootCanvas[0]);
    double sim = 1;
    bool ok = true;
    for (size_t l = 0; l < s.lines.size() && ok; ++l) {
      auto path = projectedPath(st, s.lines[l].joint, cd.gi, cd.gc, cam);
      double v = turningAngleSimilarity(turningAngles(path), drawn[l], o.turningEpsilon);
      sim = std::min(sim, v);
      ok = v >= s.trajectoryThreshold;
    }
    if (!ok) continue;
    RetrievalResult r;
    r.clip = clip.name, r.startFrame = cd.gi - clip.firstFrame, r.endFrame = cd.gc - clip.firstFrame;
    r.initialDistance = dist[0][cd.gi], r.closingDistance = dist[1][cd.gc];
    r.score = r.initialDistance + r.closingDistance;
    r.trajectorySimilarity = sim, r.pelvisNormal = n, r.camera = cam;
    out.push_back(std::move(r));
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
  if (int(out.size()) > o.top) out.resize(o.top);
  stats.trajectoryMs = msSince(t2);
  return out;
}

// ---------------------------------------------------------------- 4. improved

struct Scored {
  int clip = 0, gi = 0, gc = 0;
  int side = 0;  // 0: the drawing, 1: its mirror image (a mirrored clip)
  double di = 0, dc = 0, sim = 1, offset = 0, score = 0, fitCost = 0;
  double prior = 0;  // the over-short segment costs (segment_prior.h)
  bool laidOut = false;  // scored with the closing figure laid out beside the first (LayoutReading)
  Vec2 layout{0, 0};     // its offset under the candidate's camera, canvas pixels
  std::vector<double> lineShares;  // laid out: per line, the share of the offset its end carries
  Vec3 normal;
  Quat worldToView;
};

// One query of the default method over the store, in its passes. Side m = 0:
// the drawing; m = 1 (when given): its mirror image (mirror_sketch.h), whose
// matches are the mirrored clips' matches. Both sides' candidates compete
// for the same budgets, so after the coarse pass a mirrored search costs
// little more than one side.
class ImprovedSearch {
 public:
  ImprovedSearch(const PostureStore& st, const std::array<double, 15>& meanBones,
                 const std::vector<const SketchSide*>& sides, const RetrievalOptions& o, RetrievalStats& stats)
      : st_(st),
        meanBones_(meanBones),
        sides_(sides),
        o_(o),
        stats_(stats),
        N_(st.frames),
        M_(int(sides.size())),
        stride_(o.budget.coarseStride > 0 ? o.budget.coarseStride : (st.frames <= 200000 ? 1 : 2)),
        radius_(std::max(stride_, o.clusterGapFrames)) {}

  std::vector<RetrievalResult> run() {
    auto t0 = Clock::now();
    coarseInitialPass();
    auto t1 = Clock::now();
    chooseInitialCandidates();
    prepareLines();
    refineInitialViews();
    pairClosingCandidates();
    stats_.postureMs = msSince(t0);
    scoreClosing();
    scoreTrajectories();
    std::sort(pairs_.begin(), pairs_.end(), [](const Scored& a, const Scored& b) { return a.score < b.score; });
    const auto tFit = Clock::now();
    fitCameras();
    stats_.rerankMs = msSince(tFit);
    stats_.segmentMs = msSince(t1);
    auto t2 = Clock::now();
    std::vector<RetrievalResult> out = results();
    stats_.trajectoryMs = msSince(t2);
    return out;
  }

 private:
  struct Initial {
    float d;
    int g, m;  // store frame, side
  };

  // Pass A: the initial figure against every frame under a set of view yaws
  // relative to the body (every 30 degrees, plus the yaws of the two
  // recovered pelvis normals), one canonical -> view matrix per yaw for the
  // whole library; per frame the minimum over the yaws and its yaw.
  void coarseInitialPass() {
    const int yaws = o_.budget.coarseYaws > 0 ? o_.budget.coarseYaws : (N_ <= 200000 ? 12 : 8);
    const double elevation0 = o_.views.coarseElevationDegrees * std::numbers::pi / 180;
    for (int m = 0; m < M_; ++m) {
      for (int k = 0; k < yaws; ++k) yawSet_[m].push_back(k * 2 * std::numbers::pi / yaws);
      for (int k = 0; k < 2; ++k) yawSet_[m].push_back(-normalAngles(sides_[m]->recovery[0].normals[k]).beta);
      for (double y : yawSet_[m]) views_[m].push_back(viewRows(rotationX(elevation0) * rotationY(y)));
      bestYaw_[m].assign(N_, 0);
      for (int fig = 0; fig < 2; ++fig) dist_[m][fig].assign(N_, std::numeric_limits<float>::infinity());
    }
    if (o_.progressTotal) o_.progressTotal->fetch_add((long long)M_ * N_, std::memory_order_relaxed);
    parallelClips(int(st_.clips.size()) * M_, o_.threads, [&](int cm) {
      const StoredClip& clip = st_.clips[cm / M_];
      coarse(cm % M_, 0, clip.firstFrame, clip.firstFrame + clip.frameCount);
      if (o_.progressDone) o_.progressDone->fetch_add(clip.frameCount, std::memory_order_relaxed);
    });
    compared_ = (long long)M_ * (N_ / stride_);
  }
  // Coarse distances of one figure over store frames [b, e) of one clip,
  // every stride-th frame (the others stay +inf, so local minima fall on
  // sampled frames).
  void coarse(int m, int fig, int b, int e) {
    const int n = (e - b + stride_ - 1) / stride_;
    std::vector<float> best(n);
    std::vector<std::uint8_t> which(n);
    coarseDistanceRun(st_, b, e, stride_, views_[m], sides_[m]->coarseX[fig], sides_[m]->coarseY[fig], best.data(),
                      which.data());
    for (int k = 0; k < n; ++k) {
      dist_[m][fig][b + k * stride_] = best[k];
      if (fig == 0) bestYaw_[m][b + k * stride_] = which[k];
    }
  }

  // Pass B: per-clip local minima of the initial distance, the best
  // budget.initialCandidates kept (their refinement and the closing figure's coarse
  // pass follow).
  void chooseInitialCandidates() {
    for (int m = 0; m < M_; ++m)
      for (const StoredClip& clip : st_.clips)
        for (int g : localMinima(dist_[m][0], clip.firstFrame, clip.firstFrame + clip.frameCount, radius_))
          initial_.push_back({dist_[m][0][g], g, m});
    stats_.initialHits = int(initial_.size());
    if (int(initial_.size()) > o_.budget.initialCandidates) {
      std::nth_element(initial_.begin(), initial_.begin() + o_.budget.initialCandidates, initial_.end(),
                       [](const Initial& a, const Initial& b) { return a.d < b.d; });
      initial_.resize(o_.budget.initialCandidates);
    }
    std::sort(initial_.begin(), initial_.end(),
              [](const Initial& a, const Initial& b) { return a.m != b.m ? a.m < b.m : a.g < b.g; });
  }

  void prepareLines() {
    for (int m = 0; m < M_; ++m)
      for (const auto& line : sides_[m]->lines) {
        drawn_[m].push_back(resampleByArcLength(line.points, o_.trajectorySamples));
        drawnAngles_[m].push_back(turningAngles(drawn_[m].back()));
      }
  }

  // Pass C, first half: one camera per segment. Yaw (around the best yaw of
  // pass A) and elevation are refined; per initial candidate, Dist of the
  // initial figure under every refined view, the best few kept
  // (budget.viewsPerCandidate).
  void refineInitialViews() {
    std::vector<Quat> refineRotations;  // (elevation, yaw offset), once per query
    const double deg = std::numbers::pi / 180;
    for (double dy = -o_.views.yawRefineDegrees; dy <= o_.views.yawRefineDegrees + 1e-9; dy += 10)
      for (double e : o_.views.elevationRefineDegrees)
        refineRotations.push_back(rotationX(e * deg) * rotationY(dy * deg));
    std::array<std::vector<Quat>, 2> yawRotations;
    for (int m = 0; m < M_; ++m)
      for (double y : yawSet_[m]) yawRotations[m].push_back(rotationY(y));
    views0_.assign(initial_.size(), {});
    initialDistance_.assign(initial_.size(), std::numeric_limits<double>::infinity());
    parallelClips(int(initial_.size()), o_.threads, [&](int ii) {
      const int gi = initial_[ii].g, m = initial_[ii].m;
      const SketchSide& s = *sides_[m];
      const StoredClip& clip = st_.clips[st_.clipOfFrame(gi)];
      std::array<double, 15> len;
      for (int b = 0; b < 15; ++b) len[b] = clip.boneLengths[b];
      const Quat yaw0 = yawRotations[m][bestYaw_[m][gi]];
      auto& v = views0_[ii];
      const double scale = clipScale(s, clip, meanBones_);
      // The shape terms for every refined view first (cheap); the paper's
      // Dist (atan2 per bone) only for the best viewsWithDistance of them.
      struct View {
        double d;
        Quat canonicalToView;
        std::array<Vec2, kPostureJoints> proj;
      };
      std::vector<View> byShape;
      byShape.reserve(refineRotations.size());
      for (const Quat& r : refineRotations) {
        const Quat canonicalToView = r * yaw0;
        auto proj = projectCanonicalFrame(st_, gi, canonicalToView);
        const double feet = feetTerm(st_, gi, clip, toMatrix(canonicalToView), scale, s, 0, o_);
        byShape.push_back({shapeDistance(proj, scale, s, 0, o_) + feet, canonicalToView, proj});
      }
      std::sort(byShape.begin(), byShape.end(), [](const View& a, const View& b) { return a.d < b.d; });
      byShape.resize(std::min(byShape.size(), size_t(o_.budget.viewsWithDistance)));
      for (const View& w : byShape) {
        double d = w.d;
        if (o_.terms.paperDistance != 0)
          d += o_.terms.paperDistance * postureDistanceFast(w.proj, len, s.features[0], s.weights);
        v.push_back({d, w.canonicalToView});
      }
      std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      if (v.size() > size_t(o_.budget.viewsPerCandidate)) v.resize(size_t(o_.budget.viewsPerCandidate));
      if (!v.empty()) initialDistance_[ii] = v.front().first;
    });
  }

  // The closing frames a segment from gi may end on: minDurationSeconds to maxDurationSeconds after it, with a
  // duration asked for only within its window (prior.targetWindow), so the right length is searched, not only
  // re-ranked.
  double shortestSeconds() const {
    if (!o_.durationSeconds) return o_.minDurationSeconds;
    return std::max(o_.minDurationSeconds, *o_.durationSeconds / o_.prior.targetWindow);
  }
  double longestSeconds() const {
    if (!o_.durationSeconds) return o_.maxDurationSeconds;
    return std::min(o_.maxDurationSeconds, *o_.durationSeconds * o_.prior.targetWindow);
  }
  int windowBegin(int gi) const {
    const StoredClip& clip = st_.clips[st_.clipOfFrame(gi)];
    return gi + std::max(1, int(std::lround(shortestSeconds() / clip.frameTime)));
  }
  int windowEnd(int gi) const {
    const StoredClip& clip = st_.clips[st_.clipOfFrame(gi)];
    return std::min(clip.firstFrame + clip.frameCount, gi + 1 + int(std::lround(longestSeconds() / clip.frameTime)));
  }

  // Only the best budget.pairedCandidates initial candidates by their refined
  // distance have their closing frames scored (the closing half of a segment
  // cannot make up for a far worse start). The closing figure's coarse pass
  // runs only over the frames that can close their segments (the union of
  // their windows); for each candidate the best local minima of the closing
  // distance after it become segments.
  void pairClosingCandidates() {
    double cut = std::numeric_limits<double>::infinity();
    if (o_.budget.pairedCandidates > 0 && int(initial_.size()) > o_.budget.pairedCandidates) {
      std::vector<double> sorted = initialDistance_;
      std::nth_element(sorted.begin(), sorted.begin() + (o_.budget.pairedCandidates - 1), sorted.end());
      cut = sorted[o_.budget.pairedCandidates - 1];
    }
    for (int ii = 0; ii < int(initial_.size()); ++ii)
      if (initialDistance_[ii] <= cut && int(paired_.size()) < std::max(o_.budget.pairedCandidates, 1) * 2)
        paired_.push_back(ii);
    struct Window {
      int b, e, m;  // merged [b, e), inside one clip, of side m
    };
    std::vector<Window> windows;
    for (int ii : paired_) {
      const int gi = initial_[ii].g, m = initial_[ii].m;
      int b = windowBegin(gi), e = windowEnd(gi);
      if (b >= e) continue;
      if (!windows.empty() && windows.back().m == m && b <= windows.back().e &&
          st_.clipOfFrame(b) == st_.clipOfFrame(windows.back().b))
        windows.back().e = std::max(windows.back().e, e);
      else
        windows.push_back({b, e, m});
    }
    parallelClips(int(windows.size()), o_.threads, [&](int w) { coarse(windows[w].m, 1, windows[w].b, windows[w].e); });
    for (const Window& w : windows) compared_ += (w.e - w.b) / stride_;
    stats_.framesCompared = compared_ * (long long)views_[0].size();
    firstPair_.assign(initial_.size() + 1, 0);
    for (int ii = 0, k = 0; ii < int(initial_.size()); ++ii) {
      firstPair_[ii] = int(pairs_.size());
      while (k < int(paired_.size()) && paired_[k] < ii) ++k;
      if (k >= int(paired_.size()) || paired_[k] != ii) continue;
      const int gi = initial_[ii].g, m = initial_[ii].m;
      const std::vector<float>& closing = dist_[m][1];
      auto mins = localMinima(closing, windowBegin(gi), windowEnd(gi), radius_);
      std::sort(mins.begin(), mins.end(), [&](int a, int b) { return closing[a] < closing[b]; });
      if (int(mins.size()) > o_.budget.closingCandidates) mins.resize(o_.budget.closingCandidates);
      stats_.closingHits += int(mins.size());
      for (int gc : mins) {
        Scored p;
        p.clip = st_.clipOfFrame(gi), p.gi = gi, p.gc = gc, p.side = m;
        pairs_.push_back(p);
      }
    }
    firstPair_[initial_.size()] = int(pairs_.size());
    stats_.candidateSegments = int(pairs_.size());
  }

  // Pass C, second half: each segment scores its closing figure under its
  // initial candidate's kept views and keeps the view with the lowest sum.
  void scoreClosing() {
    for (Scored& p : pairs_) p.di = p.dc = std::numeric_limits<double>::infinity();
    parallelClips(int(paired_.size()), o_.threads, [&](int k) {
      const int ii = paired_[k];
      const SketchSide& s = *sides_[initial_[ii].m];
      const StoredClip& clip = st_.clips[st_.clipOfFrame(initial_[ii].g)];
      std::array<double, 15> len;
      for (int b = 0; b < 15; ++b) len[b] = clip.boneLengths[b];
      const double scale = clipScale(s, clip, meanBones_);
      const Quat toCanonical = conjugate(st_.fromCanonical(initial_[ii].g));
      for (int pi = firstPair_[ii]; pi < firstPair_[ii + 1]; ++pi) {
        Scored& p = pairs_[pi];
        // The closing frame in the initial frame's canonical coordinates.
        const Quat closingToInitial = toCanonical * st_.fromCanonical(p.gc);
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [di, canonicalToView] : views0_[ii]) {
          const Quat closingView = canonicalToView * closingToInitial;
          auto proj = projectCanonicalFrame(st_, p.gc, closingView);
          double dc =
              shapeDistance(proj, scale, s, 1, o_) + feetTerm(st_, p.gc, clip, toMatrix(closingView), scale, s, 1, o_);
          if (o_.terms.paperDistance != 0)
            dc += o_.terms.paperDistance * postureDistanceFast(proj, len, s.features[1], s.weights);
          if (di + dc < best) best = di + dc, p.di = di, p.dc = dc, p.worldToView = canonicalToView * toCanonical;
        }
      }
    });
  }

  // Trajectories only for the best segments by posture (the rest cannot
  // overtake them: the trajectory terms are small beside a posture gap).
  void scoreTrajectories() {
    std::sort(pairs_.begin(), pairs_.end(), [](const Scored& a, const Scored& b) { return a.di + a.dc < b.di + b.dc; });
    const int withTrajectories = std::min(int(pairs_.size()), std::max(o_.top, o_.budget.trajectoryCandidates));
    for (int pi = withTrajectories; pi < int(pairs_.size()); ++pi)
      pairs_[pi].sim = 0, pairs_[pi].offset = 1, pairs_[pi].score = std::numeric_limits<double>::infinity();
    parallelClips(withTrajectories, o_.threads, [&](int pi) { scoreTrajectory(pairs_[pi]); });
  }
  // A side's resampled lines moved back by a layout offset, by their share of arc toward the closing figure
  // times the share of the offset their end there carries (sketch/layout_reading.h lineShiftShare, into `shares`).
  std::vector<std::vector<Vec2>> laidOutLines(int side, Vec2 offset, std::vector<double>& shares) const {
    const SketchSide& s = *sides_[side];
    std::vector<std::vector<Vec2>> lines = drawn_[side];
    shares.assign(lines.size(), 1.0);
    for (size_t l = 0; l < lines.size(); ++l) {
      if (lines[l].empty()) continue;
      const bool back = s.lines[l].backward;
      shares[l] =
          lineShiftShare(back ? lines[l].front() : lines[l].back(), s.canvasJoints[1][s.lines[l].joint], offset);
      for (size_t q = 0, n = lines[l].size(); q < n; ++q) {
        const double u = n > 1 ? double(q) / double(n - 1) : 0.0;
        lines[l][q] = lines[l][q] - offset * ((back ? 1 - u : u) * shares[l]);
      }
    }
    return lines;
  }
  void scoreTrajectory(Scored& p) const {
    const SketchSide& s = *sides_[p.side];
    const StoredClip& clip = st_.clips[p.clip];
    p.normal = rotate(p.worldToView, st_.pelvisNormal(p.gi));
    SketchCamera cam = centroidCamera(st_, p.gi, p.worldToView, clipScale(s, clip, meanBones_), s);
    // A candidate in place with the closing figure away from where it ends: read as laid out (LayoutReading).
    std::optional<Vec2> layout;
    if (o_.layout.enabled && s.layoutPossible)
      layout = layoutOffset(s.rootCanvas[1] - s.rootCanvas[0],
                            cam.project(st_.worldJoint(p.gc, 0)) - cam.project(st_.worldJoint(p.gi, 0)), s.layoutHeight,
                            o_.layout.shares);
    p.laidOut = layout.has_value(), p.layout = layout.value_or(Vec2{0, 0});
    std::vector<std::vector<Vec2>> moved;
    std::vector<std::vector<TurningAngle>> movedAngles;
    if (layout) {
      moved = laidOutLines(p.side, *layout, p.lineShares);
      for (const auto& line : moved) movedAngles.push_back(turningAngles(line));
    }
    const auto& drawnLines = layout ? moved : drawn_[p.side];
    const auto& drawnAngles = layout ? movedAngles : drawnAngles_[p.side];
    p.sim = 1, p.offset = 0;
    for (size_t l = 0; l < s.lines.size(); ++l) {
      // Every second frame is plenty before resampling to trajectorySamples points.
      auto path = resampleByArcLength(projectedPath(st_, s.lines[l].joint, p.gi, p.gc, cam, 2), o_.trajectorySamples);
      p.sim = std::min(p.sim, turningAngleSimilarity(turningAngles(path), drawnAngles[l], o_.turningEpsilon));
      double off = 0;
      for (size_t q = 0; q < path.size(); ++q) off += length(path[q] - drawnLines[l][q]);
      p.offset += off / double(path.size()) / s.figureHeight / double(s.lines.size());
      p.prior += lineSpeedCost(pathLength(drawnLines[l]), pathLength(path), o_.prior.speedFloor * s.figureHeight,
                               o_.prior.speedWeight);
      p.prior += travelOverrunCost(pathLength(drawnLines[l]), pathLength(path), o_.prior.speedFloor * s.figureHeight,
                                   o_.prior.travelMargin, o_.prior.lineOverrunWeight);
    }
    if (o_.prior.unlinedTravelWeight != 0 && !s.lines.empty()) {
      double longest = 0;
      for (const auto& line : drawnLines) longest = std::max(longest, pathLength(line));
      for (SketchJoint j : {SketchJoint::root, SketchJoint::l_wrist, SketchJoint::r_wrist, SketchJoint::l_ankle,
                            SketchJoint::r_ankle}) {
        bool lined = false;
        for (const auto& line : s.lines) lined |= line.joint == int(j);
        if (lined) continue;
        const double travel = pathLength(projectedPath(st_, int(j), p.gi, p.gc, cam, 2));
        p.prior += travelOverrunCost(longest, travel, o_.prior.speedFloor * s.figureHeight, o_.prior.travelMargin,
                                     o_.prior.unlinedTravelWeight);
      }
    }
    const double seconds = (p.gc - p.gi) * clip.frameTime;
    if (o_.durationSeconds)
      p.prior += targetDurationCost(seconds, *o_.durationSeconds, o_.prior.targetTolerance, o_.prior.targetWeight);
    else
      p.prior += durationPriorCost(seconds, o_.prior.durationWeight, o_.prior.durationSeconds);
    if (p.side == 1) p.prior += o_.mirror.cost;
    if (p.laidOut) p.prior += s.lines.empty() ? o_.layout.costWithoutLines : o_.layout.cost;
    p.score = p.di + p.dc + o_.terms.trajectory * (1 - p.sim) + o_.terms.position * p.offset + p.prior;
  }

  // Each side's figure and lines as the camera fit reads them: each line as
  // fit.linePoints points (evenly by index, ends kept), weighted as that many,
  // so the pen's sampling rate does not weigh a line.
  SegmentSketch fitSketch(int m, bool laidOut) const {
    SegmentSketch sk;
    sk.figure = sides_[m]->canvasJoints;
    sk.closingLaidOut = laidOut;
    for (const auto& line : sides_[m]->lines) {
      const int n = int(line.points.size()), k = std::max(2, o_.fit.linePoints);
      std::vector<Vec2> pts;
      if (n <= k)
        pts = line.points;
      else
        for (int i = 0; i < k; ++i) pts.push_back(line.points[size_t(std::lround(double(i) * (n - 1) / (k - 1)))]);
      sk.lineWeights.push_back(pts.empty() ? 1.0 : double(k) / double(pts.size()));
      std::vector<double> toward(pts.size(), 0.0);
      double run = 0;
      for (size_t i = 1; i < pts.size(); ++i) toward[i] = run += length(pts[i] - pts[i - 1]);
      for (double& u : toward) u = run > 0 ? (line.backward ? 1 - u / run : u / run) : 0.0;
      sk.towardClosing.push_back(std::move(toward));
      sk.lines.push_back(std::move(pts));
    }
    return sk;
  }

  // Re-ranking: the best fit.candidates segments get one camera fitted to
  // both figures and the lines (segment_fit.h); their score gains
  // fit.weight * the fit's cost, and they rank before the others.
  void fitCameras() {
    if (o_.fit.candidates <= 0 || o_.fit.weight == 0) return;
    int fitted = std::min(int(pairs_.size()), o_.fit.candidates);
    // A drawing without lines has no term for the root's travel before the fit, so the two readings cannot
    // be ranked there: the best layout.candidates read as laid out are fitted too.
    if (o_.layout.enabled && sides_[0]->lines.empty()) {
      std::vector<Scored> extra, rest;
      for (int pi = fitted; pi < int(pairs_.size()); ++pi)
        (pairs_[pi].laidOut && int(extra.size()) < o_.layout.candidates ? extra : rest).push_back(pairs_[pi]);
      pairs_.resize(size_t(fitted));
      pairs_.insert(pairs_.end(), extra.begin(), extra.end());
      pairs_.insert(pairs_.end(), rest.begin(), rest.end());
      fitted += int(extra.size());
    }
    std::array<std::array<SegmentSketch, 2>, 2> sketches;  // [side][laid out]
    for (int m = 0; m < M_; ++m) sketches[m] = {fitSketch(m, false), fitSketch(m, true)};
    SegmentFitOptions fo;
    fo.jointSigmaPx = o_.fit.jointSigmaPx, fo.lineSigmaPx = o_.fit.lineSigmaPx, fo.lineWeight = o_.fit.lineWeight;
    fo.scaleSigma = o_.fit.scaleSigma, fo.iterations = o_.fit.iterations;
    parallelClips(fitted, o_.threads, [&](int pi) {
      Scored& p = pairs_[pi];
      if (!std::isfinite(p.score)) return;
      const SketchSide& s = *sides_[p.side];
      SegmentPoses poses;
      for (int j = 0; j < kPostureJoints; ++j)
        poses.figure[0][j] = st_.worldJoint(p.gi, j), poses.figure[1][j] = st_.worldJoint(p.gc, j);
      const int step = std::max(1, (p.gc - p.gi + o_.fit.pathPoints - 2) / std::max(1, o_.fit.pathPoints - 1));
      for (const auto& line : s.lines) {
        std::vector<Vec3> path;
        for (int g = p.gi; g <= p.gc; g += step) path.push_back(st_.worldJoint(g, line.joint));
        if ((p.gc - p.gi) % step) path.push_back(st_.worldJoint(p.gc, line.joint));
        poses.paths.push_back(std::move(path));
      }
      const StoredClip& clip = st_.clips[p.clip];
      SketchCamera start = centroidCamera(st_, p.gi, p.worldToView, clipScale(s, clip, meanBones_), s);
      SegmentSketch laidOut;
      if (p.laidOut) {  // each line's layout shift scaled by the share its end carries
        laidOut = sketches[p.side][1];
        for (size_t l = 0; l < laidOut.towardClosing.size() && l < p.lineShares.size(); ++l)
          for (double& u : laidOut.towardClosing[l]) u *= p.lineShares[l];
      }
      SegmentFit fit = fitSegmentCamera(p.laidOut ? laidOut : sketches[p.side][0], poses, start, fo);
      p.fitCost = fit.cost;
      p.score += o_.fit.weight * fit.cost;
    });
    std::stable_sort(pairs_.begin(), pairs_.begin() + fitted,
                     [](const Scored& a, const Scored& b) { return a.score < b.score; });
    // The segments left unfitted keep their order after the fitted ones and
    // scores that stay in order: theirs plus the largest fitted cost.
    double worst = 0;
    for (int pi = 0; pi < fitted; ++pi) worst = std::max(worst, o_.fit.weight * pairs_[pi].fitCost);
    for (int pi = fitted; pi < int(pairs_.size()); ++pi) pairs_[pi].score += worst;
  }

  // The best top segments, without duplicates: a segment overlapping a
  // better one of the same clip by half the shorter is one; a clip's mirror
  // image showing the same segment is one too, unless it fits about as well
  // (within mirror.duplicateMargin).
  std::vector<RetrievalResult> results() const {
    std::vector<RetrievalResult> out;
    std::vector<const Scored*> kept;
    for (const Scored& p : pairs_) {
      if (int(out.size()) >= o_.top || !std::isfinite(p.score)) break;
      bool dup = false;
      for (const Scored* q : kept)
        if (q->clip == p.clip) {
          int ov = std::min(q->gc, p.gc) - std::max(q->gi, p.gi) + 1;
          if (2 * ov < std::min(q->gc - q->gi, p.gc - p.gi) + 1) continue;
          if (q->side == p.side || p.score > q->score + o_.mirror.duplicateMargin) dup = true;
        }
      if (dup) continue;
      kept.push_back(&p);
      out.push_back(resultOf(p));
    }
    return out;
  }
  RetrievalResult resultOf(const Scored& p) const {
    const SketchSide& s = *sides_[p.side];
    const StoredClip& clip = st_.clips[p.clip];
    RetrievalResult r;
    r.clip = clip.name, r.startFrame = p.gi - clip.firstFrame, r.endFrame = p.gc - clip.firstFrame;
    r.score = p.score, r.initialDistance = p.di, r.closingDistance = p.dc, r.trajectorySimilarity = p.sim;
    r.pelvisNormal = p.normal;
    r.camera = centroidCamera(st_, p.gi, p.worldToView, clipScale(s, clip, meanBones_), s, true);
    if (p.laidOut) r.laidOutBy = s.rootCanvas[1] - r.camera.project(st_.worldJoint(p.gc, 0));
    if (p.laidOut && p.side == 1) r.laidOutBy->x = -r.laidOutBy->x;
    if (p.side == 1) {
      // Found for the drawing's mirror image on the clip: the drawing's
      // camera for the mirrored clip (mirror_sketch.h).
      r.mirrored = true;
      r.camera = mirrorCamera(r.camera, s.canvasWidth);
      r.pelvisNormal.x = -r.pelvisNormal.x;
    }
    return r;
  }

  const PostureStore& st_;
  const std::array<double, 15>& meanBones_;
  const std::vector<const SketchSide*>& sides_;
  const RetrievalOptions& o_;
  RetrievalStats& stats_;
  const int N_, M_, stride_, radius_;
  std::array<std::vector<double>, 2> yawSet_;
  std::array<std::vector<ViewRows>, 2> views_;
  std::array<std::array<std::vector<float>, 2>, 2> dist_;  // [side][figure][frame]
  std::array<std::vector<std::uint8_t>, 2> bestYaw_;
  long long compared_ = 0;
  std::vector<Initial> initial_;
  std::array<std::vector<std::vector<Vec2>>, 2> drawn_;
  std::array<std::vector<std::vector<TurningAngle>>, 2> drawnAngles_;
  std::vector<std::vector<std::pair<double, Quat>>> views0_;
  std::vector<double> initialDistance_;
  std::vector<int> paired_, firstPair_;
  std::vector<Scored> pairs_;
};

std::vector<RetrievalResult> retrieveImproved(const PostureStore& st, const std::array<double, 15>& meanBones,
                                              const std::vector<const SketchSide*>& sides, const RetrievalOptions& o,
                                              RetrievalStats& stats) {
  return ImprovedSearch(st, meanBones, sides, o, stats).run();
}

// The T-pose's legs (thighs, shins) as drawn over their length as read in the library's proportions.
double drawnLegsOverRead(const Figure& drawn, const Figure& read) {
  const double b = drawnLegPx(read);
  return b > 1e-9 ? drawnLegPx(drawn) / b : 1.0;
}

// Mean of a figure's 16 posture joints, canvas pixels.
Vec2 drawnCentroid(const Figure& f) {
  Vec2 c{0, 0};
  for (int j = 0; j < kPostureJoints; ++j) c = c + f.at(SketchJoint(j)) * (1.0 / kPostureJoints);
  return c;
}

}  // namespace

// ---------------------------------------------------------------- 5. retriever

SketchRetriever SketchRetriever::build(std::span<const Clip> clips, const RetrieverBuildOptions& options) {
  return fromStore(
      buildPostureStore(clips, {options.pivot, options.threads, options.progressDone, options.progressTotal}));
}

SketchRetriever SketchRetriever::fromStore(PostureStore store) {
  SketchRetriever r;
  r.store_ = std::move(store);
  double frames = 0;
  for (const StoredClip& c : r.store_.clips) {
    for (int b = 0; b < 15; ++b) r.meanBoneLengths_[b] += double(c.boneLengths[b]) * c.frameCount;
    frames += c.frameCount;
  }
  if (frames > 0)
    for (double& l : r.meanBoneLengths_) l /= frames;
  return r;
}

std::optional<Error> validateRetrievalOptions(const RetrievalOptions& o) {
  auto bad = [](const std::string& field, const std::string& what) {
    return std::optional<Error>(Error{"", 0, "options." + field, what});
  };
  auto nonNegative = [&](double v, const char* field) -> std::optional<Error> {
    if (!std::isfinite(v) || v < 0) return bad(field, "must be a finite number >= 0, got " + std::to_string(v));
    return std::nullopt;
  };
  if (o.top < 1) return bad("top", "must be >= 1, got " + std::to_string(o.top));
  if (o.threads < 1) return bad("threads", "must be >= 1, got " + std::to_string(o.threads));
  if (!(o.maxDurationSeconds > 0) || !std::isfinite(o.maxDurationSeconds))
    return bad("maxDurationSeconds", "must be > 0");
  if (!(o.minDurationSeconds >= 0) || o.minDurationSeconds >= o.maxDurationSeconds)
    return bad("minDurationSeconds", "must be >= 0 and below maxDurationSeconds");
  if (o.medianWindow < 1) return bad("medianWindow", "must be >= 1");
  if (o.trajectorySamples < 3) return bad("trajectorySamples", "must be >= 3");
  if (o.budget.initialCandidates < 1) return bad("budget.initialCandidates", "must be >= 1");
  if (o.budget.closingCandidates < 1) return bad("budget.closingCandidates", "must be >= 1");
  if (o.budget.pairedCandidates < 0) return bad("budget.pairedCandidates", "must be >= 0 (0: all)");
  if (o.budget.viewsPerCandidate < 1) return bad("budget.viewsPerCandidate", "must be >= 1");
  if (o.budget.viewsWithDistance < 1) return bad("budget.viewsWithDistance", "must be >= 1");
  if (o.budget.coarseYaws < 0 || o.budget.coarseYaws > 253)
    return bad("budget.coarseYaws", "must be 0 (automatic) .. 253");
  if (o.budget.coarseStride < 0) return bad("budget.coarseStride", "must be >= 0 (0: automatic)");
  if (o.views.elevationRefineDegrees.empty())
    return bad("views.elevationRefineDegrees", "needs at least one elevation");
  if (o.fit.candidates < 0) return bad("fit.candidates", "must be >= 0 (0: no re-ranking)");
  if (o.layout.candidates < 0) return bad("layout.candidates", "must be >= 0");
  if (o.fit.iterations < 0) return bad("fit.iterations", "must be >= 0");
  if (o.fit.linePoints < 2) return bad("fit.linePoints", "must be >= 2");
  if (o.fit.pathPoints < 2) return bad("fit.pathPoints", "must be >= 2");
  for (auto [v, field] :
       {std::pair{o.fit.jointSigmaPx, "fit.jointSigmaPx"}, std::pair{o.fit.lineSigmaPx, "fit.lineSigmaPx"},
        std::pair{o.fit.scaleSigma, "fit.scaleSigma"}})
    if (!(v > 0)) return bad(field, "must be > 0");
  const std::pair<double, const char*> weights[] = {{o.postureThreshold, "postureThreshold"},
                                                    {o.turningEpsilon, "turningEpsilon"},
                                                    {o.mirror.duplicateMargin, "mirror.duplicateMargin"},
                                                    {o.mirror.cost, "mirror.cost"},
                                                    {o.proportions.tolerance, "proportions.tolerance"},
                                                    {o.prior.durationWeight, "prior.durationWeight"},
                                                    {o.prior.durationSeconds, "prior.durationSeconds"},
                                                    {o.prior.targetWeight, "prior.targetWeight"},
                                                    {o.prior.speedWeight, "prior.speedWeight"},
                                                    {o.prior.speedFloor, "prior.speedFloor"},
                                                    {o.prior.unlinedTravelWeight, "prior.unlinedTravelWeight"},
                                                    {o.prior.lineOverrunWeight, "prior.lineOverrunWeight"},
                                                    {o.prior.travelMargin, "prior.travelMargin"},
                                                    {o.terms.paperDistance, "terms.paperDistance"},
                                                    {o.terms.centroid, "terms.centroid"},
                                                    {o.terms.trajectory, "terms.trajectory"},
                                                    {o.terms.position, "terms.position"},
                                                    {o.terms.boneVector, "terms.boneVector"},
                                                    {o.terms.feet, "terms.feet"},
                                                    {o.terms.feetCap, "terms.feetCap"},
                                                    {o.terms.feetFloor, "terms.feetFloor"},
                                                    {o.fit.weight, "fit.weight"},
                                                    {o.fit.lineWeight, "fit.lineWeight"},
                                                    {o.views.yawRefineDegrees, "views.yawRefineDegrees"},
                                                    {o.layout.cost, "layout.cost"},
                                                    {o.layout.costWithoutLines, "layout.costWithoutLines"},
                                                    {o.layout.shares.inPlaceShare, "layout.shares.inPlaceShare"},
                                                    {o.layout.shares.besideShare, "layout.shares.besideShare"}};
  for (auto [v, field] : weights)
    if (auto e = nonNegative(v, field)) return e;
  if (!(o.prior.targetTolerance >= 1) || !std::isfinite(o.prior.targetTolerance))
    return bad("prior.targetTolerance", "must be a ratio >= 1");
  if (!(o.prior.targetWindow > 1) || !std::isfinite(o.prior.targetWindow))
    return bad("prior.targetWindow", "must be a ratio > 1");
  if (o.durationSeconds && !(*o.durationSeconds > 0 && std::isfinite(*o.durationSeconds)))
    return bad("durationSeconds", "must be > 0 seconds");
  if (o.trajectoryThreshold && !(*o.trajectoryThreshold >= 0 && *o.trajectoryThreshold <= 1))
    return bad("trajectoryThreshold", "must be in [0, 1]");
  return std::nullopt;
}

Expected<std::vector<RetrievalResult>> SketchRetriever::retrieve(const SketchDocument& sketch,
                                                                 const RetrievalOptions& o, RetrievalStats* statsOut,
                                                                 const std::string& file) const {
  auto t0 = Clock::now();
  RetrievalStats stats;
  if (auto e = validateRetrievalOptions(o)) return *e;
  if (auto e = checkSketchForRetrieval(sketch, file)) return *e;
  // Default method: the drawing read in the library's proportions
  // (drawn_proportions.h); results' cameras still anchor on the figure as drawn.
  const bool read = o.method == RetrievalMethod::improved && o.proportions.library;
  const SketchDocument readSketch =
      read ? inLibraryProportions(
                 sketch, meanBoneLengths_, o.proportions.tolerance, o.fit.jointSigmaPx,
                 HandsHabits{o.proportions.postureHips, o.proportions.limbLengthening, o.proportions.legSplay})
           : SketchDocument{};
  const SketchDocument& used = read ? readSketch : sketch;
  auto side = prepareSketch(used, meanBoneLengths_, o, store_.pivot, file, stats.notes);
  if (!side) return side.error();
  side->resultAnchor = drawnCentroid(sketch.initial);
  side->footFactor = read ? drawnLegsOverRead(sketch.tpose, readSketch.tpose) : 1.0;
  side->feetReadable = feetReadable(sketch.tpose, o.terms);
  if (store_.frames == 0) return Error{file, 0, "", "the library holds no clips with the canonical joints"};
  for (int k = 0; k < 2; ++k)
    stats.initialNormals[k] = side->recovery[0].normals[k], stats.closingNormals[k] = side->recovery[1].normals[k];
  RetrievalOptions opt = o;
  opt.top = std::max(1, o.top);
  if (!opt.durationSeconds) opt.durationSeconds = sketch.durationSeconds;
  // The window around a duration may lie beyond the longest segment searched: then no segment has it.
  if (opt.durationSeconds && o.method == RetrievalMethod::improved &&
      *opt.durationSeconds / opt.prior.targetWindow >= opt.maxDurationSeconds) {
    char what[160];
    std::snprintf(what, sizeof what, "%g s is longer than any segment searched (up to %g s)", *opt.durationSeconds,
                  opt.maxDurationSeconds);
    return Error{file, 0, "duration", what};
  }
  // The mirrored clips: the drawing's mirror image searched on the clips
  // (mirror_sketch.h). Its notes are the drawing's own, mirrored; not repeated.
  std::optional<SketchSide> mirrored;
  if (o.includeMirrored) {
    std::vector<std::string> mirroredNotes;
    auto m = prepareSketch(mirrorSketch(used), meanBoneLengths_, o, store_.pivot, file, mirroredNotes);
    if (!m) return m.error();
    m->resultAnchor = drawnCentroid(mirrorSketch(sketch).initial);
    m->footFactor = side->footFactor;
    m->feetReadable = side->feetReadable;
    mirrored = std::move(*m);
  }
  std::vector<RetrievalResult> out;
  if (o.method == RetrievalMethod::paper) {
    out = retrievePaper(store_, meanBoneLengths_, *side, opt, stats);
    if (mirrored) {
      RetrievalStats ms;
      auto more = retrievePaper(store_, meanBoneLengths_, *mirrored, opt, ms);
      for (RetrievalResult& r : more) {
        r.mirrored = true, r.camera = mirrorCamera(r.camera, sketch.canvasWidth);
        r.pelvisNormal = {-r.pelvisNormal.x, r.pelvisNormal.y, r.pelvisNormal.z};
        out.push_back(std::move(r));
      }
      std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
      if (int(out.size()) > opt.top) out.resize(opt.top);
      stats.framesCompared += ms.framesCompared, stats.postureMs += ms.postureMs, stats.segmentMs += ms.segmentMs;
      stats.trajectoryMs += ms.trajectoryMs, stats.initialHits += ms.initialHits, stats.closingHits += ms.closingHits;
      stats.candidateSegments += ms.candidateSegments;
    }
  } else {
    std::vector<const SketchSide*> sides = {&*side};
    if (mirrored) sides.push_back(&*mirrored);
    out = retrieveImproved(store_, meanBoneLengths_, sides, opt, stats);
  }
  stats.totalMs = msSince(t0);
  if (statsOut) *statsOut = stats;
  return out;
}

}  // namespace ms
