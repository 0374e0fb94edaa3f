#include "sketch/reading_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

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

ReadingScore scoreReading(const InkEvidence& ink, const std::vector<Bone>& bones) {
  ReadingScore s;
  const cv::Mat& d = ink.inkDistance;
  if (d.empty()) return s;
  // Nothing within `near` (a hand's wobble about a straight bone), one from `tol` on.
  auto soft = [&](double x) { return std::clamp((x - ink.near) / std::max(1e-9, ink.tol - ink.near), 0.0, 1.0); };
  cv::Mat off(d.size(), CV_8U, cv::Scalar(255));  // 0 on the bones
  auto clampPx = [&](cv::Point2d p) {
    return cv::Point(std::clamp(int(std::lround(p.x)), 0, d.cols - 1), std::clamp(int(std::lround(p.y)), 0, d.rows - 1));
  };
  for (const auto& [a, b] : bones) {
    cv::line(off, clampPx(a), clampPx(b), 0, 1, cv::LINE_8);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const double before = s.offInk;
    const int n = std::max(1, int(std::ceil(len)));
    for (int i = 0; i <= n; ++i) {
      const cv::Point q = clampPx(a + (b - a) * (double(i) / n));
      s.offInk += soft(d.at<float>(q)) * (len / (n + 1));
    }
    if (std::getenv("MS_DEBUG2")) std::printf("    bone %.0f,%.0f-%.0f,%.0f off %.1f\n", a.x, a.y, b.x, b.y, s.offInk - before);
  }
  cv::Mat toBones;
  cv::distanceTransform(off, toBones, cv::DIST_L2, 3);
  for (const cv::Point& p : ink.ink) s.uncovered += soft(toBones.at<float>(p)) / 3;  // (lines 3 px wide)
  return s;
}

}  // namespace ms
