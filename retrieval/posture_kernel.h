// The default method's coarse prefilter over a run of store frames at once,
// in float, over the structure-of-arrays store (compiled for AVX2 where the
// CPU has it), and the float atan2 that posture_distance.h uses.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "motion/math.h"
#include "retrieval/posture_store.h"

namespace ms {

// First two rows of a canonical -> view rotation (the view's x and y).
struct ViewRows {
  std::array<float, 3> x{}, y{};
};
ViewRows viewRows(Quat canonicalToView);

// The joints of the coarse prefilter: root, head, elbows, wrists, knees,
// ankles (the ones that tell postures apart; the torso joints add little).
constexpr int kCoarseJointCount = 10;
constexpr std::array<int, kCoarseJointCount> kCoarseJoints = {0, 3, 5, 6, 8, 9, 11, 12, 14, 15};

// The coarse prefilter of the default method: for the store frames begin,
// begin + stride, ... < end (one clip), outMin[k] = the minimum over `views`
// (at most 255) of the sum over the coarse joints of |projected (x, y) -
// target| (file units), both relative to their figure's centroid (the mean
// of the coarse joints: steadier than the root alone under jitter), and
// outView[k] the view giving it. `targetX/Y` are the sketched coarse joints
// minus their centroid, divided by the sketch scale (view, y up).
void coarseDistanceRun(const PostureStore& store, int begin, int end, int stride, std::span<const ViewRows> views,
                       const std::array<float, kCoarseJointCount>& targetX,
                       const std::array<float, kCoarseJointCount>& targetY, float* outMin, std::uint8_t* outView);

// atan2(y, x) in float, branch-free, |error| < 2e-5 rad.
float fastAtan2(float y, float x);

}  // namespace ms
