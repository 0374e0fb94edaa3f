// Sections: per-segment error; greedy insertion; pruning pass.
#include "motion/key_extract.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "motion/forward_kinematics.h"
#include "motion/key_fit.h"

namespace ms {

namespace {

using detail::KeyRef;

struct Extractor {
  const Clip& clip;
  const FootRig* rig;
  const std::vector<std::uint8_t>& planted;
  const KeyInterpolationOptions& interp;
  int J = 0;
  std::vector<Vec3> source;  // frames x joints, world positions
  // Scratch for one segment: local T / R and world positions.
  std::vector<Vec3> T, P;
  std::vector<Quat> R, W;
  std::vector<Vec3> rotT, traT, limbT, rotIn, traIn;  // the clip's own tangents (KeyTangents::captured)
  bool fitted = false;  // KeyTangents::fitted: each pair's tangents fitted (rotT.. are the fit's priors)
  std::vector<Vec3> fitRotOut, fitTraOut, fitRotIn, fitTraIn;  // #joints each: the pair being priced
  int logsFrom = -1;                                           // the fit's logs relative to this frame
  std::vector<Vec3> logs;

  KeyRef ref(int f) const {
    const bool tangents = !rotT.empty();
    return {f,
            &clip.translation(f, 0),
            &clip.rotation(f, 0),
            planted.empty() ? nullptr : &planted[size_t(f) * 2],
            tangents ? &rotT[size_t(f) * J] : nullptr,
            tangents ? &traT[size_t(f) * J] : nullptr,
            limbT.empty() ? nullptr : &limbT[size_t(f) * kLimbCount * 2],
            rotIn.empty() ? nullptr : &rotIn[size_t(f) * J],
            rotIn.empty() ? nullptr : &traIn[size_t(f) * J]};
  }

  // Errors of the frames of segment s of `keys` into err (indexed by frame).
  void segmentErrors(const std::vector<KeyRef>& keys, int s, std::vector<double>& err) {
    if (fitted) {  // the segment depends on its two keys only
      err[keys[s].frame] = err[keys[s + 1].frame] = 0;
      pairError(keys[s].frame, keys[s + 1].frame, std::numeric_limits<double>::infinity(), &err);
      return;
    }
    const int f0 = keys[s].frame, f1 = keys[s + 1].frame, frames = f1 - f0 + 1;
    if (T.size() < size_t(frames) * J) {
      T.resize(size_t(frames) * J);
      R.resize(size_t(frames) * J);
    }
    detail::interpolateSegment(*clip.skeleton, keys, s, rig, interp, T.data(), R.data());
    for (int i = 0; i < frames; ++i) {
      poseWorldPositions(*clip.skeleton, &T[size_t(i) * J], &R[size_t(i) * J], P.data(), W.data());
      const Vec3* src = &source[size_t(f0 + i) * J];
      double e = 0;
      for (int j = 0; j < J; ++j) {
        const Vec3 d = P[j] - src[j];
        e = std::max(e, dot(d, d));
      }
      err[f0 + i] = std::sqrt(e);
    }
  }

  // Largest error of the frames strictly between a and b with only those two
  // as keys (captured tangents: nothing else matters); stops above `stop`.
  double pairError(int a, int b, double stop, std::vector<double>* err = nullptr) {
    KeyRef pair[2] = {ref(a), ref(b)};
    if (fitted) {
      const size_t ja = size_t(a) * J, jb = size_t(b) * J;
      if (logsFrom != a) {
        logs.clear();
        logsFrom = a;
      }
      segmentLogs(clip, a, b, logs);
      fitSegmentTangentsFromLogs(clip, a, b, logs.data(), &rotT[ja], &traT[ja], &rotIn[jb], &traIn[jb],
                                 fitRotOut.data(), fitTraOut.data(), fitRotIn.data(), fitTraIn.data());
      pair[0].rotationTangents = fitRotOut.data();
      pair[0].translationTangents = fitTraOut.data();
      pair[1].rotationInTangents = fitRotIn.data();
      pair[1].translationInTangents = fitTraIn.data();
    }
    const int frames = b - a + 1;
    if (T.size() < size_t(frames) * J) {
      T.resize(size_t(frames) * J);
      R.resize(size_t(frames) * J);
    }
    detail::interpolateSegment(*clip.skeleton, pair, 0, rig, interp, T.data(), R.data());
    double worst = 0;
    for (int i = 1; i < frames - 1; ++i) {
      poseWorldPositions(*clip.skeleton, &T[size_t(i) * J], &R[size_t(i) * J], P.data(), W.data());
      const Vec3* src = &source[size_t(a + i) * J];
      double e = 0;
      for (int j = 0; j < J; ++j) {
        const Vec3 d = P[j] - src[j];
        e = std::max(e, dot(d, d));
      }
      e = std::sqrt(e);
      if (err) (*err)[a + i] = e;
      worst = std::max(worst, e);
      if (worst > stop) return worst;
    }
    return worst;
  }

  void segmentsErrors(const std::vector<KeyRef>& keys, int s0, int s1, std::vector<double>& err) {
    for (int s = std::max(0, s0); s <= std::min(s1, int(keys.size()) - 2); ++s) segmentErrors(keys, s, err);
  }
};

// Bottom-up merging (Keogh, Chu, Hart & Pazzani, "An online algorithm for
// segmenting time series", ICDM 2001: every frame a key, then the key whose
// removal costs least goes, while that cost is within tolerance). With
// captured tangents removing key k changes only the segment from its
// previous to its next key, so each step re-prices just the two neighbours.
std::vector<int> bottomUp(Extractor& x, int n, double tol) {
  std::vector<int> prev(n), next(n);
  for (int f = 0; f < n; ++f) {
    prev[f] = f - 1;
    next[f] = f + 1;
  }
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto price = [&](int k) {
    cost[k] = x.pairError(prev[k], next[k], tol);
    if (cost[k] <= tol) heap.push({cost[k], k});
  };
  for (int k = 1; k + 1 < n; ++k) price(k);
  std::vector<char> alive(n, 1);
  while (!heap.empty()) {
    auto [c, k] = heap.top();
    heap.pop();
    if (!alive[k] || c != cost[k]) continue;  // stale
    alive[k] = 0;
    const int p = prev[k], q = next[k];
    next[p] = q;
    prev[q] = p;
    if (p > 0) price(p);
    if (q < n - 1) price(q);
  }
  std::vector<int> keys;
  for (int f = 0; f < n; f = next[f]) keys.push_back(f);
  return keys;
}

// Shortest path (fewest keys): with tangents that depend on a segment's own
// two keys (captured, fitted), whether frames a..b can be one segment is a
// property of the pair, so the fewest keys are the shortest path from frame
// 0 to the last over the pairs within tolerance: a dynamic programme over
// frames (Perez & Vidal, "Optimum polygonal approximation of digitized
// curves", Pattern Recognition Letters 1994). Exact but for the search's
// reach: from each frame, later frames are tried until kMisses pairs in a
// row are out of tolerance (the error mostly grows with the gap). Ties go to
// the smaller largest error.
constexpr int kMisses = 3;
std::vector<int> shortestPath(Extractor& x, int n, double tol, int maxReach) {
  const int inf = std::numeric_limits<int>::max();
  std::vector<int> count(n, inf), from(n, -1);
  std::vector<double> worst(n, 0.0);
  count[0] = 0;
  for (int a = 0; a + 1 < n; ++a) {
    for (int b = a + 1, misses = 0; b < n && misses < kMisses && b - a <= maxReach; ++b) {
      const double e = b == a + 1 ? 0.0 : x.pairError(a, b, tol);
      if (e > tol) {
        ++misses;
        continue;
      }
      misses = 0;
      const int c = count[a] + 1;
      const double w = std::max(worst[a], e);
      if (c < count[b] || (c == count[b] && w < worst[b])) {
        count[b] = c;
        from[b] = a;
        worst[b] = w;
      }
    }
  }
  std::vector<int> keys;
  for (int f = n - 1; f >= 0; f = from[f]) keys.push_back(f);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

// Greedy insertion and pruning; then, where its cost stays within budget, the shortest path.
KeyExtraction automaticKeys(const Clip& clip, const FootRig* rig, const std::vector<std::uint8_t>& planted,
                            const KeyExtractionOptions& o) {
  KeyExtractionOptions chosen = o;
  chosen.method = KeyExtractionMethod::greedyPrune;
  KeyExtraction greedy = extractKeyPoses(clip, rig, planted, chosen);
  const int n = clip.frameCount;
  if (tangentReach(o.interpolation, true) != 0 || greedy.keys.size() < 2 || n < 3) return greedy;
  // The search from each frame tries about (mean gap + kMisses) pairs of about half that length.
  const double gap = double(n - 1) / double(greedy.keys.size() - 1) + kMisses;
  const int reach = int(std::sqrt(4.0 * kShortestPathBudget / n));  // n reach^2 / 2 <= 2 x budget
  if (gap > reach) return greedy;
  chosen.method = KeyExtractionMethod::shortestPath;
  chosen.maxReach = reach;
  KeyExtraction path = extractKeyPoses(clip, rig, planted, chosen);
  return path.keys.size() <= greedy.keys.size() ? path : greedy;
}

// The fewer keys of greedy-prune and bottom-up.
KeyExtraction fewestKeys(const Clip& clip, const FootRig* rig, const std::vector<std::uint8_t>& planted,
                         const KeyExtractionOptions& o) {
  KeyExtractionOptions each = o;
  each.method = KeyExtractionMethod::greedyPrune;
  KeyExtraction top = extractKeyPoses(clip, rig, planted, each);
  if (tangentReach(o.interpolation, true) != 0) return top;
  each.method = KeyExtractionMethod::bottomUp;
  KeyExtraction bottom = extractKeyPoses(clip, rig, planted, each);
  return bottom.keys.size() < top.keys.size() ? bottom : top;
}

// The tangents the interpolation asks for and the source's world positions.
void prepareExtractor(Extractor& x, const KeyExtractionOptions& o) {
  const Clip& clip = x.clip;
  const int n = clip.frameCount;
  if (o.interpolation.tangents == KeyTangents::capturedSides || o.interpolation.tangents == KeyTangents::fitted) {
    x.fitted = o.interpolation.tangents == KeyTangents::fitted;
    x.fitRotOut.resize(x.J);
    x.fitTraOut.resize(x.J);
    x.fitRotIn.resize(x.J);
    x.fitTraIn.resize(x.J);
    clipSideTangents(clip, x.rotT, x.traT, x.rotIn, x.traIn);
    if (x.rig && o.interpolation.limbPaths) x.limbT = clipLimbTangents(clip, *x.rig, o.tangentHalfWindow);
  } else if (o.interpolation.tangents == KeyTangents::captured) {
    clipTangents(clip, x.rotT, x.traT, o.tangentHalfWindow);
    if (x.rig && o.interpolation.limbPaths) x.limbT = clipLimbTangents(clip, *x.rig, o.tangentHalfWindow);
  }
  x.source.resize(size_t(n) * x.J);
  x.P.resize(x.J);
  x.W.resize(x.J);
  for (int f = 0; f < n; ++f)
    poseWorldPositions(*clip.skeleton, &clip.translation(f, 0), &clip.rotation(f, 0), &x.source[size_t(f) * x.J]);
}

// Greedy insertion at the worst frame, from the two end keys. A new key k
// changes the tangents of keys k-wide..k+wide, so segments k-1-wide..k+wide.
// err: per frame, the error under the keys returned.
std::vector<KeyRef> insertAtWorst(Extractor& x, int n, double maxError, int wide, std::vector<double>& err) {
  std::vector<KeyRef> keys = {x.ref(0), x.ref(n - 1)};
  err.assign(n, 0.0);
  x.segmentsErrors(keys, 0, 0, err);
  for (;;) {
    const int worst = int(std::max_element(err.begin(), err.end()) - err.begin());
    if (err[worst] <= maxError) break;
    auto it = std::lower_bound(keys.begin(), keys.end(), worst, [](const KeyRef& k, int f) { return k.frame < f; });
    if (it != keys.end() && it->frame == worst) break;  // a key already: cannot improve (not expected)
    const int k = int(it - keys.begin());
    keys.insert(keys.begin() + k, x.ref(worst));
    x.segmentsErrors(keys, k - 1 - wide, k + wide, err);
  }
  return keys;
}

// Pruning: drop a key where the merged neighbourhood stays within tolerance.
// Keys are tried from the one whose neighbourhood errs least. err follows keys.
void pruneKeys(Extractor& x, int n, double maxError, int wide, std::vector<KeyRef>& keys, std::vector<double>& err) {
  std::vector<double> trial = err;
  // With pairwise segments (wide 0) a key's trial depends on its two neighbours only: not
  // repeated while they stay.
  std::vector<std::pair<int, int>> triedWith(size_t(n), {-1, -1});
  bool removed = true;
  while (removed) {
    removed = false;
    for (int k = 1; k + 1 < int(keys.size()); ++k) {
      const std::pair<int, int> around{keys[k - 1].frame, keys[k + 1].frame};
      if (wide == 0 && triedWith[size_t(keys[k].frame)] == around) continue;
      triedWith[size_t(keys[k].frame)] = around;
      std::vector<KeyRef> without = keys;
      without.erase(without.begin() + k);
      // Removing key k changes segments k-1-wide..k-1+wide of the shorter list.
      const int s0 = std::max(0, k - 1 - wide), s1 = std::min(int(without.size()) - 2, k - 1 + wide);
      const int f0 = without[s0].frame, f1 = without[s1 + 1].frame;
      x.segmentsErrors(without, s0, s1, trial);
      const bool ok = *std::max_element(trial.begin() + f0, trial.begin() + f1 + 1) <= maxError;
      if (ok) {
        std::copy(trial.begin() + f0, trial.begin() + f1 + 1, err.begin() + f0);
        keys = std::move(without);
        removed = true;
        --k;
      } else {
        std::copy(err.begin() + f0, err.begin() + f1 + 1, trial.begin() + f0);
      }
    }
  }
}

}  // namespace

KeyExtraction extractKeyPoses(const Clip& clip, const FootRig* rig, const std::vector<std::uint8_t>& planted,
                              const KeyExtractionOptions& o) {
  if (o.method == KeyExtractionMethod::automatic) return automaticKeys(clip, rig, planted, o);
  if (o.method == KeyExtractionMethod::fewest) return fewestKeys(clip, rig, planted, o);
  KeyExtraction out;
  const int n = clip.frameCount;
  if (n == 0) return out;
  if (n == 1) {
    out.keys = {0};
    return out;
  }
  Extractor x{
      clip, rig, planted, o.interpolation, clip.jointCount(), {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, false, {}, {}, {},
      {},   -1,  {}};
  prepareExtractor(x, o);

  const bool pairwise = (o.method == KeyExtractionMethod::bottomUp || o.method == KeyExtractionMethod::shortestPath);
  std::vector<double> err(n, 0.0);
  if (pairwise && !x.rotT.empty()) {
    out.keys = o.method == KeyExtractionMethod::bottomUp
                   ? bottomUp(x, n, o.maxError)
                   : shortestPath(x, n, o.maxError, o.maxReach > 0 ? o.maxReach : n);
    for (size_t i = 0; i + 1 < out.keys.size(); ++i)
      x.pairError(out.keys[i], out.keys[i + 1], std::numeric_limits<double>::infinity(), &err);
  } else {
    const int wide = tangentReach(o.interpolation, !x.rotT.empty());
    std::vector<KeyRef> keys = insertAtWorst(x, n, o.maxError, wide, err);
    if (o.method == KeyExtractionMethod::greedyPrune && keys.size() > 2) pruneKeys(x, n, o.maxError, wide, keys, err);
    for (const KeyRef& k : keys) out.keys.push_back(k.frame);
  }
  out.worstFrame = int(std::max_element(err.begin(), err.end()) - err.begin());
  out.maxError = err[out.worstFrame];
  return out;
}

double maxJointDistance(const Clip& a, const Clip& b, int* worstFrame) {
  const int n = std::min(a.frameCount, b.frameCount), J = std::min(a.jointCount(), b.jointCount());
  std::vector<Vec3> pa(a.jointCount()), pb(b.jointCount());
  double worst = 0;
  int at = 0;
  for (int f = 0; f < n; ++f) {
    poseWorldPositions(*a.skeleton, &a.translation(f, 0), &a.rotation(f, 0), pa.data());
    poseWorldPositions(*b.skeleton, &b.translation(f, 0), &b.rotation(f, 0), pb.data());
    for (int j = 0; j < J; ++j) {
      const double d = length(pa[j] - pb[j]);
      if (d > worst) {
        worst = d;
        at = f;
      }
    }
  }
  if (worstFrame) *worstFrame = at;
  return worst;
}

}  // namespace ms
