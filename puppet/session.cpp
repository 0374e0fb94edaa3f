#include "puppet/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "puppet/take.h"

namespace ms::puppet {

ReplayRunResult runReplay(const std::vector<ReplayEvent>& events, const BodyModel& model, const MappingSet& mapping,
                          const ReplayRunOptions& o) {
  ReplayRunResult r;
  r.clip.skeleton = model.skeleton;
  r.clip.name = o.takeName;
  if (events.empty() || !(o.fps > 0)) return r;
  PuppetEngine engine(model, mapping, o.engine);
  InputDecoder decoder(o.glove, o.tracker);
  TakeRecorder take(model, 1.0 / o.fps);
  PuppetInput in;
  const double t0 = events.front().t, dt = 1.0 / o.fps;
  const long long frames = (long long)std::floor((events.back().t - t0) * o.fps + 1e-9) + 1;
  const long long maxFrames = 10'000'000;
  std::vector<double> ms;
  ms.reserve(size_t(std::min(frames, maxFrames)));
  size_t next = 0;
  for (long long f = 0; f < frames && f < maxFrames; ++f) {
    double t = t0 + double(f) * dt;
    auto start = std::chrono::steady_clock::now();
    while (next < events.size() && events[next].t <= t + 1e-9) decoder.apply(events[next++], in);
    engine.update(in, dt);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    r.framesFeetOnFloor += engine.stats().feetOnFloor == 2;
    r.framesHandsOnFloor += engine.stats().handsOnFloor > 0;
    take.add(engine.pose(), t, in);
  }
  while (next < events.size()) decoder.apply(events[next++], in);  // counted, though after the last frame
  r.decode = decoder.stats();
  r.steps = engine.stats().steps;
  r.clip = take.clip(o.takeName);
  r.frames = r.clip.frameCount;
  if (!ms.empty()) {
    r.perFrameMsMax = *std::max_element(ms.begin(), ms.end());
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    r.perFrameMsMedian = ms[ms.size() / 2];
  }
  return r;
}

}  // namespace ms::puppet
