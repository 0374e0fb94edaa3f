#include "sketch/reading_score.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ms {

InkEvidence inkEvidence(const cv::Mat& skeleton, const cv::Mat& ink, double tol) {
  InkEvidence e;
  e.tol = tol;
  cv::findNonZero(skeleton, e.skeleton);
  cv::Mat background;
  cv::compare(ink, 0, background, cv::CMP_EQ);  // 255 off the ink
  cv::distanceTransform(background, e.inkDistance, cv::DIST_L2, 3);
  return e;
}

ReadingScore scoreReading(const InkEvidence& ink, const std::vector<Bone>& bones) {
  ReadingScore s;
  const cv::Mat& d = ink.inkDistance;
  if (d.empty()) return s;
  cv::Mat off(d.size(), CV_8U, cv::Scalar(255));  // 0 on the bones
  auto clampPx = [&](cv::Point2d p) {
    return cv::Point(std::clamp(int(std::lround(p.x)), 0, d.cols - 1), std::clamp(int(std::lround(p.y)), 0, d.rows - 1));
  };
  for (const auto& [a, b] : bones) {
    cv::line(off, clampPx(a), clampPx(b), 0, 1, cv::LINE_8);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, int(std::ceil(len)));
    for (int i = 0; i <= n; ++i) {
      const cv::Point q = clampPx(a + (b - a) * (double(i) / n));
      s.offInk += std::min(1.0, d.at<float>(q) / ink.tol) * (len / (n + 1));
    }
  }
  cv::Mat toBones;
  cv::distanceTransform(off, toBones, cv::DIST_L2, 3);
  for (const cv::Point& p : ink.skeleton) s.uncovered += std::min(1.0, toBones.at<float>(p) / ink.tol);
  return s;
}

}  // namespace ms
