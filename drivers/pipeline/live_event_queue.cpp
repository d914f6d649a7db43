#include "live_event_queue.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

namespace sextant::drivers::pipeline {
namespace {

bool IsScan(const LiveEvent& e) {
  return e.kind == LiveEvent::Kind::kData && e.data.kind == CaptureEvent::Kind::kScan;
}
bool IsImu(const LiveEvent& e) {
  return e.kind == LiveEvent::Kind::kData && e.data.kind == CaptureEvent::Kind::kImu;
}

}  // namespace

void LiveEventQueue::DropOldestScan() {
  const auto oldest = std::find_if(items_.begin(), items_.end(), IsScan);
  if (oldest == items_.end()) return;
  ++dropped_pending_;
  items_.erase(oldest);
  --scans_;
  ++dropped_;
}

void LiveEventQueue::Push(LiveEvent event) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (closed_) return;
  if (IsScan(event)) {
    while (scans_ >= max_scans_ && scans_ > 0) DropOldestScan();
    if (max_scans_ == 0) {  // no room at all: the scan itself is the one dropped
      ++dropped_;
      ++dropped_pending_;
      return;
    }
    ++scans_;
    max_scans_seen_ = std::max<std::uint64_t>(max_scans_seen_, scans_);
  } else if (IsImu(event)) {
    if (imu_ >= max_imu_) ++imu_waits_;
    changed_.wait(lock, [&] { return imu_ < max_imu_ || closed_; });
    if (closed_) return;
    ++imu_;
  }
  items_.push_back(std::move(event));
  changed_.notify_all();
}

void LiveEventQueue::Close(Status error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closed_) return;
  closed_ = true;
  close_error_ = std::move(error);
  changed_.notify_all();
}

Status LiveEventQueue::Pop(LiveEvent* event, int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto ready = [&] { return !items_.empty() || closed_; };
  if (timeout_ms < 0) {
    changed_.wait(lock, ready);
  } else if (!changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), ready)) {
    return Status(StatusCode::kTimeout, "no live event yet");
  }
  if (items_.empty()) {
    if (!close_error_.ok()) return std::exchange(close_error_, Status());
    return Status(StatusCode::kEndOfStream, "live pipeline stopped");
  }
  *event = std::move(items_.front());
  items_.pop_front();
  if (IsScan(*event)) {
    --scans_;
    event->scans_dropped_before = dropped_pending_;
    dropped_pending_ = 0;
  } else if (IsImu(*event)) {
    --imu_;
  }
  changed_.notify_all();
  return Status::Ok();
}

std::uint64_t LiveEventQueue::scans_dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}
std::uint64_t LiveEventQueue::imu_waits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return imu_waits_;
}
std::uint64_t LiveEventQueue::max_scans_seen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return max_scans_seen_;
}

}  // namespace sextant::drivers::pipeline
