#include "sketch/reading_score.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ms {

InkEvidence inkEvidence(const cv::Mat& ink, double near, double tol) {
  InkEvidence e;
  e.near = near, e.tol = tol;
  cv::findNonZero(ink, e.ink);
  cv::Mat background;
  cv::compare(ink, 0, background, cv::CMP_EQ);  // 255 off the ink
  cv::distanceTransform(background, e.inkDistance, cv::DIST_L2, 3);
  return e;
}

ReadingScore scoreReading(const InkEvidence& ink, const std::vector<Bone>& bones, const Window* window) {
  auto inside = [&](cv::Point2d p) {
    return !window || std::hypot(p.x - window->centre.x, p.y - window->centre.y) <= window->radius;
  };
  ReadingScore s;
  const cv::Mat& d = ink.inkDistance;
  if (d.empty()) return s;
  // Nothing within `near` (a hand's wobble about a straight bone), one from `tol` on.
  auto soft = [&](double x) { return std::clamp((x - ink.near) / std::max(1e-9, ink.tol - ink.near), 0.0, 1.0); };
  std::vector<cv::Point2d> from, along;  // per bone: its start and its direction times its length
  for (const auto& [a, b] : bones) {
    from.push_back(a), along.push_back(b - a);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, int(std::ceil(len)));
    for (int i = 0; i <= n; ++i) {
      const cv::Point2d p = a + (b - a) * (double(i) / n);
      if (!inside(p)) continue;
      const cv::Point q(std::clamp(int(std::lround(p.x)), 0, d.cols - 1),
                        std::clamp(int(std::lround(p.y)), 0, d.rows - 1));
      s.offInk += soft(d.at<float>(q)) * (len / (n + 1));
    }
  }
  for (const cv::Point& p : ink.ink) {
    if (!inside(p)) continue;
    double nearest = 1e300;
    for (size_t i = 0; i < from.size() && nearest > ink.near * ink.near; ++i) {
      const cv::Point2d v = cv::Point2d(p) - from[i], ab = along[i];
      const double l2 = ab.dot(ab), t = l2 > 0 ? std::clamp(v.dot(ab) / l2, 0.0, 1.0) : 0.0;
      const cv::Point2d e = v - ab * t;
      nearest = std::min(nearest, e.dot(e));
    }
    s.uncovered += soft(std::sqrt(nearest)) / 3;  // (lines 3 px wide)
  }
  return s;
}

}  // namespace ms
