// Benchmark support: a drawing's habit amounts (artist_sketch.h DrawingHabits) as the benches' JSON.
// Apart from artist_sketch.h, which the tests include without the JSON library.
#pragma once

#include <nlohmann/json.hpp>

#include "bench/artist_sketch.h"

namespace ms::bench {

inline nlohmann::json habitsJson(const DrawingHabits& h) {
  return {{"leg_splay_deg", h.legSplayDegrees},
          {"hanging_arm_lengthening", h.hangingArmLengthening},
          {"posture_hip_spread", h.postureHipSpread},
          {"shoulder_slope_deg", h.shoulderSlopeDegrees}};
}

}  // namespace ms::bench
