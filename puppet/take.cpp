#include "puppet/take.h"

#include <algorithm>

#include "puppet/replay.h"

namespace ms::puppet {

TakeRecorder::~TakeRecorder() {
  if (journal_) {
    flushJournal();
    std::fclose(journal_);
  }
}

std::optional<Error> TakeRecorder::startJournal(const std::string& path) {
  if (journal_) std::fclose(journal_), journal_ = nullptr;
  if (path.empty()) return std::nullopt;
  journal_ = std::fopen(path.c_str(), "w");
  if (!journal_) return Error{path, 0, "", "cannot write the take's journal"};
  return std::nullopt;
}

void TakeRecorder::add(const Pose& pose, double t, const PuppetInput& in) {
  const int n = model_->skeleton->jointCount();
  translations_.resize(size_t(frames_ + 1) * n);
  rotations_.resize(size_t(frames_ + 1) * n);
  poseToFrame(*model_, pose, &translations_[size_t(frames_) * n], &rotations_[size_t(frames_) * n]);
  ++frames_;
  ++samples_;
  if (journal_) {
    pending_ += replayLine(t, in) + "\n";
    if (t - lastFlush_ >= 1.0) flushJournal(), lastFlush_ = t;
  }
}

void TakeRecorder::flushJournal() {
  if (!journal_ || pending_.empty()) return;
  std::fwrite(pending_.data(), 1, pending_.size(), journal_);
  std::fflush(journal_);
  pending_.clear();
}

void TakeRecorder::clear() {
  frames_ = 0;
  samples_ = 0;
  translations_.clear();
  rotations_.clear();
}

Clip TakeRecorder::clip(const std::string& name, int first, int last) const {
  Clip c;
  c.name = name;
  c.labels = {"puppet take"};
  c.skeleton = model_->skeleton;
  c.frameTime = frameTime_;
  if (frames_ == 0) return c;
  if (last < 0 || last >= frames_) last = frames_ - 1;
  first = std::clamp(first, 0, last);
  const size_t n = size_t(model_->skeleton->jointCount());
  c.frameCount = last - first + 1;
  c.translations.assign(translations_.begin() + first * n, translations_.begin() + (last + 1) * n);
  c.rotations.assign(rotations_.begin() + first * n, rotations_.begin() + (last + 1) * n);
  return c;
}

}  // namespace ms::puppet
