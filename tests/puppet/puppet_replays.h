// Replays the tests generate (the hidden checks' situations) and forward
// kinematics of the BVH a run writes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motion/bvh.h"
#include "motion/clip.h"
#include "motion/forward_kinematics.h"
#include "puppet/input.h"
#include "puppet/replay.h"

namespace ms::puppet::testing {

// One line every 1/rate s over [0, seconds], the state from `at(t)`.
inline std::string makeReplay(double seconds, double rate, const std::function<PuppetInput(double)>& at) {
  std::string s;
  int n = int(seconds * rate + 0.5);
  for (int i = 0; i <= n; ++i) {
    double t = i / rate;
    s += replayLine(t, at(t)) + "\n";
  }
  return s;
}

inline double ramp(double t, double t0, double t1, double a, double b) {
  if (t <= t0) return a;
  if (t >= t1) return b;
  return a + (b - a) * (t - t0) / (t1 - t0);
}

// The take written as BVH text and read back, as a clip.
inline Clip roundTrip(const Clip& c) {
  auto d = parseBvh(writeBvh(c), "take.bvh");
  Clip out = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
  return out;
}

inline Vec3 jointAt(const Clip& c, int frame, const char* name) {
  return framePositions(c, frame)[c.skeleton->find(name)];
}

// Angle at the middle joint b of a-b-c, degrees (180 = straight).
inline double bendDeg(Vec3 a, Vec3 b, Vec3 c) {
  Vec3 u = normalized(a - b), v = normalized(c - b);
  return std::acos(std::max(-1.0, std::min(1.0, dot(u, v)))) * 180 / M_PI;
}

}  // namespace ms::puppet::testing
