#include "sketch/joint_suggestion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

std::vector<Vec2> strokeFeaturePoints(const Figure& figure, double cornerDegrees) {
  std::vector<Vec2> out;
  const double cosLimit = std::cos(cornerDegrees * M_PI / 180.0);
  for (const auto& s : figure.strokes) {
    const auto& p = s.points;
    if (p.empty()) continue;
    out.push_back({p.front().x, p.front().y});
    if (p.size() > 1) out.push_back({p.back().x, p.back().y});
    const int k = 3;  // look this many points either side
    for (int i = k; i + k < int(p.size()); ++i) {
      Vec2 a{p[i].x - p[i - k].x, p[i].y - p[i - k].y}, b{p[i + k].x - p[i].x, p[i + k].y - p[i].y};
      double la = length(a), lb = length(b);
      if (la < 3 || lb < 3) continue;
      if (dot(a, b) / (la * lb) < cosLimit) {
        out.push_back({p[i].x, p[i].y});
        i += k;  // one corner per bend
      }
    }
  }
  return out;
}

JointSuggestion suggestJoints(const Figure& template_, const Figure& drawing, double snapRadius) {
  JointSuggestion out;
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  for (const auto& s : drawing.strokes)
    for (const auto& p : s.points)
      minX = std::min(minX, p.x), maxX = std::max(maxX, p.x), minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  double tMinX = 1e300, tMinY = 1e300, tMaxX = -1e300, tMaxY = -1e300;
  for (const auto& j : template_.joints)
    if (j)
      tMinX = std::min(tMinX, j->x), tMaxX = std::max(tMaxX, j->x), tMinY = std::min(tMinY, j->y),
      tMaxY = std::max(tMaxY, j->y);
  if (minX > maxX || tMinX > tMaxX) return out;
  double scale = (tMaxY - tMinY) > 0 ? (maxY - minY) / (tMaxY - tMinY) : 1.0;
  Vec2 tCentre{(tMinX + tMaxX) / 2, (tMinY + tMaxY) / 2}, dCentre{(minX + maxX) / 2, (minY + maxY) / 2};
  std::vector<Vec2> features = strokeFeaturePoints(drawing);
  std::vector<bool> used(features.size(), false);
  for (int j = 0; j < kSketchJointCount; ++j) {
    if (!template_.joints[j]) continue;
    Vec2 guess = dCentre + (*template_.joints[j] - tCentre) * scale;
    int best = -1;
    double bestD = snapRadius;
    for (int f = 0; f < int(features.size()); ++f) {
      double d = length(features[f] - guess);
      if (!used[f] && d <= bestD) bestD = d, best = f;
    }
    if (best >= 0) {
      guess = features[best];
      used[best] = true;
      out.snapped[j] = true;
    }
    out.joints[j] = guess;
  }
  return out;
}

}  // namespace ms
