// Recording a take: poses at a fixed frame rate become a clip on the body
// model's skeleton (BVH-ready, so the library, retrieval and search treat it
// like any clip). A journal of the devices' state (`*.glove.jsonl` lines)
// is appended and flushed once a second while recording, so a crash loses
// at most the last second; replaying the journal gives the take back.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "puppet/body_model.h"
#include "puppet/input.h"

namespace ms::puppet {

class TakeRecorder {
 public:
  TakeRecorder(const BodyModel& model, double frameTime) : model_(&model), frameTime_(frameTime) {}
  ~TakeRecorder();
  // Starts writing the journal to `path` (truncated); empty = no journal.
  std::optional<Error> startJournal(const std::string& path);
  void add(const Pose& pose, double t, const PuppetInput& in);
  void clear();
  int frames() const { return frames_; }
  double frameTime() const { return frameTime_; }
  long long samples() const { return samples_; }
  // Frames [first, last] (inclusive, clamped) as a clip named `name`.
  Clip clip(const std::string& name, int first = 0, int last = -1) const;
  void flushJournal();

 private:
  const BodyModel* model_;
  double frameTime_;
  int frames_ = 0;
  long long samples_ = 0;
  std::vector<Vec3> translations_;
  std::vector<Quat> rotations_;
  std::FILE* journal_ = nullptr;
  std::string pending_;
  double lastFlush_ = -1e9;
};

}  // namespace ms::puppet
