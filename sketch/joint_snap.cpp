#include "sketch/joint_snap.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ms {

namespace {
// Proper intersection of segments ab and cd (not at shared end points).
bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2* at) {
  Vec2 r = b - a, s = d - c;
  double den = r.x * s.y - r.y * s.x;
  if (std::abs(den) < 1e-12) return false;  // parallel
  Vec2 q = c - a;
  double t = (q.x * s.y - q.y * s.x) / den, u = (q.x * r.y - q.y * r.x) / den;
  if (t < 0 || t > 1 || u < 0 || u > 1) return false;
  *at = a + r * t;
  return true;
}

struct Segment {
  Vec2 a, b;
  int stroke, index;
  double minX, maxX, minY, maxY;
};
}  // namespace

std::vector<Vec2> strokeCrossings(const Figure& figure, double mergeRadius) {
  std::vector<Segment> segs;
  for (int k = 0; k < int(figure.strokes.size()); ++k) {
    const auto& p = figure.strokes[k].points;
    for (int i = 0; i + 1 < int(p.size()); ++i) {
      Vec2 a{p[i].x, p[i].y}, b{p[i + 1].x, p[i + 1].y};
      segs.push_back({a, b, k, i, std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)});
    }
  }
  // Sweep along x: only segments whose x ranges overlap are tested.
  std::sort(segs.begin(), segs.end(), [](const Segment& l, const Segment& r) { return l.minX < r.minX; });
  std::vector<Vec2> out;
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size() && segs[j].minX <= segs[i].maxX; ++j) {
      const Segment &s = segs[i], &t = segs[j];
      if (s.maxY < t.minY || t.maxY < s.minY) continue;
      if (s.stroke == t.stroke && std::abs(s.index - t.index) <= 2) continue;  // a stroke's own bend is no crossing
      Vec2 at;
      if (!segmentsCross(s.a, s.b, t.a, t.b, &at)) continue;
      bool merged = false;
      for (Vec2& o : out)
        if (length(o - at) < mergeRadius) merged = true;
      if (!merged) out.push_back(at);
    }
  return out;
}

JointSuggestion suggestJointsSnapped(const Figure& template_, const Figure& drawing, double snapRadius) {
  JointSuggestion out = suggestJoints(template_, drawing, -1);  // fitted, not snapped
  std::vector<Vec2> features = strokeCrossings(drawing);
  for (Vec2 f : strokeFeaturePoints(drawing)) features.push_back(f);
  std::vector<std::tuple<double, int, int>> pairs;  // distance, joint, feature
  for (int j = 0; j < kSketchJointCount; ++j) {
    if (!out.joints[j]) continue;
    for (int f = 0; f < int(features.size()); ++f)
      if (double d = length(features[f] - *out.joints[j]); d <= snapRadius) pairs.push_back({d, j, f});
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> featureUsed(features.size(), false);
  for (auto [d, j, f] : pairs) {
    if (out.snapped[j] || featureUsed[f]) continue;
    out.joints[j] = features[f];
    out.snapped[j] = true;
    featureUsed[f] = true;
  }
  return out;
}

}  // namespace ms
