// The projected-posture distance of posture_distance.h evaluated for a run
// of store frames at once, in float, over the structure-of-arrays store
// (the default method's inner loop; compiled for AVX2 where the CPU has it).
#pragma once

#include <array>

#include "motion/math.h"
#include "retrieval/posture_distance.h"
#include "retrieval/posture_store.h"

namespace ms {

// The sketched figure's features, flattened for the kernel.
struct PostureTarget {
  std::array<float, 15> angle{}, ratio{}, relX{}, relY{};
  float w1 = 1, w2 = 1, w3 = 1;
};
PostureTarget postureTarget(const PostureFeatures& sketch, const PostureWeights& w);

// First two rows of a canonical -> view rotation (the view's x and y).
struct ViewRows {
  std::array<float, 3> x{}, y{};
};
ViewRows viewRows(Quat canonicalToView);

// out[k] = Dist(projection of frame begin + k, sketch) for k < end - begin,
// frames of one clip (its inverse bone lengths).
void postureDistanceRun(const PostureStore& store, int begin, int end, const std::array<float, 15>& inverseBoneLengths,
                        const ViewRows& view, const PostureTarget& target, float* out);

// The coarse prefilter of the default method: out[k] = sum over the 16
// posture joints of |projected (x, y) - target| (file units), both relative
// to their figure's centroid (the mean of the 16 joints: steadier than the
// root alone under jitter); `targetX/Y` are the sketched joints minus their
// centroid, divided by the sketch scale (view coordinates, y up).
void positionDistanceRun(const PostureStore& store, int begin, int end, const ViewRows& view,
                         const std::array<float, kPostureJoints>& targetX, const std::array<float, kPostureJoints>& targetY,
                         float* out);

// atan2(y, x) in float, branch-free, |error| < 2e-5 rad.
float fastAtan2(float y, float x);

}  // namespace ms
