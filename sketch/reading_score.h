// How well one reading of a stick figure (its bones as segments) explains the
// figure's ink: the thinned ink no bone passes near, and the bones' length
// away from the ink, each counted softly (a pixel `tol` or more away counts
// one, nearer ones less). A reading that takes a shoulder's corner for a hand
// leaves the forearm uncovered; one that bends a crossed arm at the crossing
// puts its bones beside the ink. Raster pixels (of the labelling's raster).
#pragma once

#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace ms {

struct InkEvidence {
  std::vector<cv::Point> skeleton;  // the thinned ink's pixels
  cv::Mat inkDistance;              // CV_32F: per pixel, the distance to the nearest ink pixel
  double tol = 6;                   // raster px: this far or farther counts fully
};

// skeleton: CV_8U, non-zero on the thinned ink; ink: CV_8U, non-zero on the ink.
InkEvidence inkEvidence(const cv::Mat& skeleton, const cv::Mat& ink, double tol);

struct ReadingScore {
  double uncovered = 0;  // thinned-ink pixels away from every bone (soft count)
  double offInk = 0;     // bone length away from the ink, raster px (soft)
  double total() const { return uncovered + offInk; }
};

using Bone = std::pair<cv::Point2d, cv::Point2d>;  // raster px (sub-pixel)
ReadingScore scoreReading(const InkEvidence& ink, const std::vector<Bone>& bones);

}  // namespace ms
