// Test support: a synthetic single-chain skeleton at random poses, for the
// cost functor and Jacobian checks (no shared data needed).
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "motion/clip.h"

namespace ms::test {

// Joint j has parent j - 1 and offset offsets[j] (cm); `frames` frames at
// 30 fps, every joint's rotation at every frame (frame by frame, joint by
// joint) normalized(1, n, n, n) with n ~ N(0, sigma) drawn from `rng`.
inline Clip randomChainClip(std::mt19937& rng, const std::vector<Vec3>& offsets, int frames, double sigma) {
  auto s = std::make_shared<Skeleton>();
  for (size_t j = 0; j < offsets.size(); ++j) {
    Joint jt;
    jt.name = "j" + std::to_string(j);
    jt.parent = int(j) - 1;
    jt.offset = offsets[j];
    s->joints.push_back(jt);
  }
  Clip c = restClip(s, frames, 1.0 / 30);
  std::normal_distribution<double> n(0, sigma);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < int(offsets.size()); ++j) c.rotation(f, j) = normalized(Quat{1, n(rng), n(rng), n(rng)});
  return c;
}

}  // namespace ms::test
