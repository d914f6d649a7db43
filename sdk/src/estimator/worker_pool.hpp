// A few persistent threads for the engine's parallel loops. Starting a std::thread per iterate
// (4 iterates a scan, 10-20 scans a second) cost more than the matching of a small Livox scan;
// these threads start once per engine and sleep between jobs.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sextant::estimator {

/// Runs tasks 0..n-1 of a job, each exactly once, on the calling thread and the workers: whichever
/// thread is free first claims the next task not yet started, and the caller claims tasks too, so
/// a worker that wakes late never holds the caller up (it finds nothing left and sleeps again).
/// Which thread runs a task therefore varies from job to job: a task's output must depend only on
/// its index (per-task results reduced in task order are deterministic), never on the thread.
/// Thread-safety: Run may be called from one thread at a time (the engine's); the destructor
/// joins the workers.
class WorkerPool {
 public:
  /// `threads` >= 1 in total, the caller included (1: no worker thread, Run is a plain loop).
  explicit WorkerPool(std::size_t threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads a job may use, the caller included.
  std::size_t size() const { return workers_.size() + 1; }
  /// Runs task(t) for t in [0, tasks) (tasks <= size()) and returns when all are done. An
  /// exception thrown by a task is rethrown here (the first, by task order).
  void Run(std::size_t tasks, const std::function<void(std::size_t)>& task);

 private:
  void WorkerLoop();
  // Claims and runs tasks of the current job until none is left; `lock` holds mutex_ on entry
  // and on return.
  void RunClaimed(std::unique_lock<std::mutex>& lock);

  std::mutex mutex_;
  std::condition_variable wake_;       // a new job (or shutdown)
  std::condition_variable done_;       // the last running task of a job finished
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t tasks_ = 0;
  std::size_t next_ = 0;               // the next task to claim; tasks_ when all are claimed
  std::size_t running_ = 0;            // claimed tasks not finished yet
  std::size_t generation_ = 0;         // counts jobs, so a worker looks at each job once
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;  // per task of the current job
  std::vector<std::thread> workers_;
};

}  // namespace sextant::estimator
