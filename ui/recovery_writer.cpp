#include "ui/recovery_writer.h"

#include <chrono>
#include <filesystem>
#include <utility>

#include "motion/file_io.h"

namespace ms::ui {

RecoveryWriter::~RecoveryWriter() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !queued_ && !running_; });
    stop_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void RecoveryWriter::write(std::string path, std::function<std::string()> render, std::string origin) {
  {
    std::lock_guard lock(mutex_);
    if (queued_) ++stats_.superseded;
    queued_ = Job{std::move(path), std::move(origin), std::move(render)};
    if (!worker_.joinable()) worker_ = std::thread([this] { run(); });
  }
  changed_.notify_all();
}

void RecoveryWriter::cancelAndWait() {
  std::unique_lock lock(mutex_);
  queued_.reset();
  changed_.notify_all();
  changed_.wait(lock, [&] { return !running_; });
}

void RecoveryWriter::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !queued_ && !running_; });
}

bool RecoveryWriter::idle() const {
  std::lock_guard lock(mutex_);
  return !queued_ && !running_;
}

std::optional<Error> RecoveryWriter::takeError() {
  std::lock_guard lock(mutex_);
  return std::exchange(error_, std::nullopt);
}

RecoveryWriter::Stats RecoveryWriter::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void RecoveryWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || queued_; });
    if (!queued_) return;  // stop_, nothing left
    Job job = std::move(*queued_);
    queued_.reset();
    running_ = true;
    lock.unlock();
    const auto t0 = std::chrono::steady_clock::now();
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(job.path).parent_path(), ec);
    std::optional<Error> err = writeFileAtomic(job.path, job.render());
    if (!err) writeFileAtomic(job.path + ".origin", job.origin);  // (where it came from: best effort)
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    running_ = false;
    stats_.lastMs = ms;
    if (err)
      error_ = std::move(err);
    else
      ++stats_.written;
    changed_.notify_all();
  }
}

}  // namespace ms::ui
