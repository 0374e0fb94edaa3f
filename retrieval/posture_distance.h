// Projected-posture distance (paper 001, section 4.1):
//
//   Dist(P, S) = sum_i w1 |l2i - l1i| + sum_i w2 |b2i - b1i| + sum_i w3 |(j2i - R1) - (j1i - R0)|
//
// P is a database pose projected into the view, S the sketched figure.
//   l  angle between a bone's direction and +Y (radians; the difference is
//      taken on the circle, so it lies in [0, pi]);
//   b  bone length ratio: projected length / 3D length for P, sketched
//      length / T-pose sketched length for S (unitless, about 0..1);
//   j  joint position relative to the root, inside the figure's own
//      bounding box: ((x - Rx) / width, (y - Ry) / height) (unitless);
//      |.| is the Euclidean norm.
// Bones: the 15 stick-figure bones (sketchBones() without toes); joints: the
// 15 required joints other than the root.
#pragma once

#include <array>
#include <span>

#include "motion/math.h"

namespace ms {

constexpr int kPostureJoints = 16;  // root .. r_ankle (SketchJoint order)

struct PostureWeights {
  double boneAngle = 1;    // w1, per radian
  double lengthRatio = 1;  // w2
  double position = 1;     // w3, per bounding box
};

struct PostureFeatures {
  std::array<double, 15> angle{};  // l, radians in (-pi, pi]
  std::array<double, 15> ratio{};  // b
  std::array<Vec2, 15> relative{};  // j - R, joints 1..15, bounding-box units
};

// `joints`: the 16 posture joints in view coordinates (x right, y up), any
// unit; `referenceLengths`: 15 bone lengths in the same unit the ratios are
// taken against (3D lengths for a projection, T-pose lengths for a sketch).
PostureFeatures postureFeatures(std::span<const Vec2, kPostureJoints> joints,
                                std::span<const double, 15> referenceLengths);

// Dist(P, S) above.
double postureDistance(const PostureFeatures& p, const PostureFeatures& s, const PostureWeights& w);

// Dist(postureFeatures(joints, referenceLengths), s, w) in one pass with a
// float atan2 (|error| < 2e-5 rad per bone angle): the default retrieval
// method's per-candidate scoring, where std::atan2 dominated.
double postureDistanceFast(std::span<const Vec2, kPostureJoints> joints, std::span<const double, 15> referenceLengths,
                           const PostureFeatures& s, const PostureWeights& w);

// The default method's feet term for one foot (sketch_retrieval.h
// ScoreTerms::feet): the drawn ankle -> toe vector against the projected
// one, both canvas pixels, as the negative log-likelihood of the difference
// under the drawing's jitter (ankle and toe each sigmaPx per axis, so the
// difference 2 sigma^2 per axis), at most `cap`:
//   min(cap, |projected - drawn|^2 / (4 sigmaPx^2)).
// Being a difference of vectors, a foot foreshortened in both (pointing
// along the line of sight) costs little whatever its 2D direction.
double footCost(Vec2 projected, Vec2 drawn, double sigmaPx, double cap);

// |a - b| on the circle, radians in [0, pi].
double angleDifference(double a, double b);

}  // namespace ms
