// How well one reading of a stick figure (its bones as segments) explains the
// figure's ink: the ink no bone passes near, and the bones' length
// away from the ink, each counted softly (a pixel `tol` or more away counts
// one, one within `near` nothing, linearly between). A reading that takes a shoulder's corner for a hand
// leaves the forearm uncovered; one that bends a crossed arm at the crossing
// puts its bones beside the ink. Raster pixels (of the labelling's raster).
#pragma once

#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace ms {

struct InkEvidence {
  std::vector<cv::Point> ink;  // the ink's pixels
  cv::Mat inkDistance;         // CV_32F: per pixel, the distance to the nearest ink pixel
  double near = 2;             // raster px: this near counts nothing
  double tol = 6;              // raster px: this far or farther counts fully
};

// ink: CV_8U, non-zero on the ink (lines about 3 px wide).
InkEvidence inkEvidence(const cv::Mat& ink, double near, double tol);

struct ReadingScore {
  double uncovered = 0;  // ink away from every bone, raster px along the line (soft)
  double offInk = 0;     // bone length away from the ink, raster px (soft)
  double total() const { return uncovered + offInk; }
};

using Bone = std::pair<cv::Point2d, cv::Point2d>;  // raster px (sub-pixel)
// window (optional): only the ink and the bones' stretches within `radius` of `centre` count.
struct Window {
  cv::Point2d centre;
  double radius = 0;
};
ReadingScore scoreReading(const InkEvidence& ink, const std::vector<Bone>& bones, const Window* window = nullptr);

}  // namespace ms
