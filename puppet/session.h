// Driving the puppet from a recorded device stream (the `puppet` command and
// the tests): events are applied in time order (sample and hold), the solver
// runs once per output frame, every frame is recorded.
#pragma once

#include <string>
#include <vector>

#include "motion/clip.h"
#include "puppet/mapping_table.h"
#include "puppet/puppet_engine.h"
#include "puppet/replay.h"

namespace ms::puppet {

struct ReplayRunOptions {
  EngineOptions engine;
  double fps = 30;  // output frames per second
  GloveProfile glove = fiveDtUltra14Profile();
  TrackerProfile tracker;
  std::string takeName = "puppet_take";
};

struct ReplayRunResult {
  Clip clip;
  DecodeStats decode;
  int frames = 0;
  double perFrameMsMedian = 0, perFrameMsMax = 0;  // solver time per output frame
  int framesFeetOnFloor = 0, framesHandsOnFloor = 0;
  int steps = 0;
};

ReplayRunResult runReplay(const std::vector<ReplayEvent>& events, const BodyModel& model, const MappingSet& mapping,
                          const ReplayRunOptions& options);

}  // namespace ms::puppet
