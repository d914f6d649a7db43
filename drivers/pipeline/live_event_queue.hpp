// The bounded queue between the receiving side and the engine thread, with the drop policy:
// when `max_scans` scans already wait, the oldest waiting scan is dropped (whole; the samples
// around it stay), so the engine always gets the freshest data and every IMU sample. IMU samples
// are never dropped: past `max_imu` the producer waits for the consumer.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>

#include "sextant/drivers/live_pipeline.hpp"
#include "sextant/status.hpp"

namespace sextant::drivers::pipeline {

/// Thread-safety: one producer and one consumer thread; every method takes the lock.
class LiveEventQueue {
 public:
  LiveEventQueue(std::size_t max_scans, std::size_t max_imu) : max_scans_(max_scans), max_imu_(max_imu) {}

  /// Adds an item. A scan past the bound drops the oldest queued scan (counted); an IMU sample
  /// past its bound waits until there is room or the queue is closed (counted as a wait).
  void Push(LiveEvent event);
  /// Ends the stream after what is queued; `error` (if not ok) is delivered before the end.
  void Close(Status error);
  /// Waits up to timeout_ms: ok with an item, kTimeout, the close error once, then kEndOfStream.
  Status Pop(LiveEvent* event, int timeout_ms);

  std::uint64_t scans_dropped() const;
  std::uint64_t imu_waits() const;
  std::uint64_t max_scans_seen() const;

 private:
  void DropOldestScan();

  const std::size_t max_scans_;
  const std::size_t max_imu_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<LiveEvent> items_;
  std::size_t scans_ = 0;
  std::size_t imu_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t dropped_pending_ = 0;   // dropped since the last scan handed out
  std::uint64_t imu_waits_ = 0;
  std::uint64_t max_scans_seen_ = 0;
  bool closed_ = false;
  Status close_error_;
};

}  // namespace sextant::drivers::pipeline
