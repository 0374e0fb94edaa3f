// The autosave's file writes, on a worker thread (issue 21): the UI thread
// hands over a snapshot (a closure that renders the file's text) and goes on
// drawing; the worker renders it, writes the file atomically
// (motion/file_io.h writeFileAtomic: a crash leaves the old file or the new
// one, never a torn one), then writes `path + ".origin"`.
//
// At most one write is in flight; a write handed over while one runs waits
// in a one-slot queue, and a newer one replaces it there (only the newest
// snapshot matters). cancelAndWait() drops the queued write and waits for
// the running one, so the caller may then remove the files without a late
// write bringing them back. The destructor writes what is queued, then
// joins (quitting keeps the last autosave).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "motion/error.h"

namespace ms::ui {

class RecoveryWriter {
 public:
  struct Stats {
    int written = 0;     // files written (a failed write is not counted)
    int superseded = 0;  // queued writes replaced by a newer one before they started
    double lastMs = 0;   // wall time of the last write on the worker: render + write + fsync
  };

  RecoveryWriter() = default;  // the worker starts with the first write
  ~RecoveryWriter();
  RecoveryWriter(const RecoveryWriter&) = delete;
  RecoveryWriter& operator=(const RecoveryWriter&) = delete;

  // Queues a write of `path` with render()'s text, then of path + ".origin"
  // with `origin`. render runs on the worker: it must own what it reads.
  void write(std::string path, std::function<std::string()> render, std::string origin);
  void cancelAndWait();  // drops the queued write, waits for the running one
  void wait();           // until nothing is queued or running
  bool idle() const;
  // The error of the last failed write since the previous call, once.
  std::optional<Error> takeError();
  Stats stats() const;

 private:
  struct Job {
    std::string path, origin;
    std::function<std::string()> render;
  };
  void run();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Job> queued_;
  bool running_ = false, stop_ = false;
  std::optional<Error> error_;
  Stats stats_;
  std::thread worker_;
};

}  // namespace ms::ui
