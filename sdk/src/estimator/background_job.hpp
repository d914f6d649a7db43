// One job at a time on one background thread, started on first use. The engine's overlapped map
// insert (OdometryConfig::overlap_map_insert) runs there while the caller returns the scan's pose
// and preprocesses the next scan; the caller waits before it touches the map again.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace sextant::estimator {

/// Runs one job at a time off the calling thread. The job sees everything the caller wrote before
/// Start, and the caller sees everything the job wrote once Wait returns (mutex hand-over), so a
/// caller that waits before touching the job's data needs no other synchronisation.
/// Thread-safety: Start and Wait from one thread at a time (the owner's); the destructor waits.
class BackgroundJob {
 public:
  BackgroundJob() = default;
  ~BackgroundJob();
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Starts `job` (waits for the previous one first, rethrowing what it threw).
  void Start(std::function<void()> job);
  /// Returns once no job is running; rethrows the exception the last job threw, once.
  void Wait();
  /// True while a started job has not been waited for.
  bool pending() const { return pending_; }

 private:
  void Loop();

  std::mutex mutex_;
  std::condition_variable wake_;  // a job (or shutdown)
  std::condition_variable done_;  // the job finished
  std::function<void()> job_;     // set while a job is queued or running
  bool running_ = false;
  bool stop_ = false;
  bool pending_ = false;          // owner side: started and not waited for
  std::exception_ptr error_;
  std::thread thread_;            // started by the first Start
};

}  // namespace sextant::estimator
