// sextant_imu_source_*: a live serial or HID IMU (drivers/imu_source.hpp) behind one handle, read
// either by the caller (poll) or by a thread of the handle's own that calls back per sample.
// Why not drivers/pipeline's LiveImuReader: it starts reading when it opens, turns samples into
// IMU-record packets for the pipeline's merge and hands them over in batches (Drain), so poll
// (reading on the caller's thread, no thread at all) and a callback on the reading thread itself,
// per sample, as this ABI documents, would need a second thread and a re-decode in between.
#include <time.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "checks.hpp"
#include "handles.hpp"
#include "imu_source_counters.hpp"
#include "last_error.hpp"
#include "sextant/drivers/imu_source.hpp"

namespace drv = sextant::drivers;
using sextant::Status;
using sextant::StatusCode;
using sextant::TimeNs;
using sextant::capi::Guarded;
using sextant::capi::NotNull;

struct sextant_imu_source {
  std::unique_ptr<drv::ImuSource> source;  ///< touched by one thread at a time (poll or reader)
  std::string description;
  TimeNs clock_offset = 0;                 ///< added to the source's CLOCK_MONOTONIC times
  std::mutex mutex;                        ///< guards stats, error, delivered
  drv::ImuSourceStats stats;               ///< snapshot after the latest read
  Status error;                            ///< why reading ended, if it could not go on
  std::uint64_t delivered = 0;             ///< samples handed to callbacks
  std::atomic<bool> stop{false};
  std::atomic<bool> running{false};        ///< the reader thread is active
  std::thread reader;
  std::vector<sextant::ImuSample> batch;   ///< reused between reads
};

namespace {

TimeNs ClockNs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * sextant::kNanosecondsPerSecond + static_cast<TimeNs>(ts.tv_nsec);
}

// Reads once (up to timeout) and hands every completed sample to the callback, in order.
Status ReadOnce(sextant_imu_source* s, TimeNs timeout, sextant_imu_sample_callback callback, void* user_data,
                std::size_t* delivered) {
  s->batch.clear();
  const Status polled = s->source->Poll(timeout, s->batch);
  for (const sextant::ImuSample& sample : s->batch) {
    sextant_imu_sample c = sextant::capi::ToC(sample);
    c.t_ns += s->clock_offset;
    callback(user_data, &c);
  }
  {
    std::lock_guard<std::mutex> lock(s->mutex);
    s->stats = s->source->stats();
    s->delivered += s->batch.size();
    if (!polled.ok()) s->error = polled;
  }
  if (delivered != nullptr) *delivered = s->batch.size();
  return polled;
}

// The source whose reader thread this is (null on every other thread): lets stop/destroy called
// from a callback refuse instead of joining their own thread. Per-thread, so reading it never
// races with the thread that starts the reader.
thread_local const sextant_imu_source* t_reading = nullptr;

void ReaderLoop(sextant_imu_source* s, sextant_imu_sample_callback callback, void* user_data) {
  constexpr TimeNs kSlice = 50 * sextant::kNanosecondsPerMillisecond;  // how soon a stop is seen
  t_reading = s;
  try {
    while (!s->stop.load()) {
      if (!ReadOnce(s, kSlice, callback, user_data, nullptr).ok()) break;
    }
  } catch (...) {  // nothing may unwind out of a thread: keep it as the source's error
    std::lock_guard<std::mutex> lock(s->mutex);
    s->error = Status(StatusCode::kInternal, "sextant_imu_source: the reader thread failed on an exception");
  }
  s->running.store(false);
}

// Joins the reader thread (if any). Refused from the reader's own callback: it would wait for itself.
Status JoinReader(sextant_imu_source* s, const char* function) {
  if (t_reading == s) {
    return Status(StatusCode::kBusy, std::string(function) + ": called from this source's own callback");
  }
  s->stop.store(true);
  if (s->reader.joinable()) s->reader.join();
  s->running.store(false);
  return Status::Ok();
}

}  // namespace

extern "C" {

SEXTANT_API sextant_status sextant_imu_source_open(const char* spec, const sextant_config* config,
                                                   sextant_imu_source** source) {
  if (source != nullptr) *source = nullptr;
  return Guarded([&] {
    if (Status s = NotNull(source, "sextant_imu_source_open", "source"); !s.ok()) return s;
    if (Status s = NotNull(spec, "sextant_imu_source_open", "spec"); !s.ok()) return s;
    drv::ImuSourceOptions options;
    if (config != nullptr) options.logger = sextant::capi::MakeLogger(config->log);
    sextant::Result<std::unique_ptr<drv::ImuSource>> opened = drv::OpenImuSource(spec, options);
    if (!opened) return opened.status();
    auto created = std::make_unique<sextant_imu_source>();
    created->source = std::move(*opened);
    created->description = created->source->description();
    created->clock_offset = ClockNs(CLOCK_REALTIME) - ClockNs(CLOCK_MONOTONIC);
    created->stats = created->source->stats();
    *source = created.release();
    return Status::Ok();
  });
}

SEXTANT_API void sextant_imu_source_destroy(sextant_imu_source* source) {
  if (source == nullptr) return;
  if (!JoinReader(source, "sextant_imu_source_destroy").ok()) {
    // From its own callback: the thread cannot be joined here; let it finish and free nothing
    // it still uses. Documented as forbidden; this keeps it from crashing.
    source->stop.store(true);
    source->reader.detach();
    return;
  }
  delete source;
}

SEXTANT_API sextant_status sextant_imu_source_start(sextant_imu_source* source, sextant_imu_sample_callback callback,
                                                    void* user_data) {
  return Guarded([&] {
    if (Status s = NotNull(source, "sextant_imu_source_start", "source"); !s.ok()) return s;
    if (callback == nullptr) return Status(StatusCode::kInvalidArgument, "sextant_imu_source_start: callback is NULL");
    if (source->reader.joinable()) {
      return Status(StatusCode::kBusy, "sextant_imu_source_start: already started (call sextant_imu_source_stop)");
    }
    {
      std::lock_guard<std::mutex> lock(source->mutex);
      if (!source->error.ok()) return source->error;
    }
    source->stop.store(false);
    source->running.store(true);
    source->reader = std::thread(ReaderLoop, source, callback, user_data);
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_imu_source_stop(sextant_imu_source* source) {
  return Guarded([&] {
    if (Status s = NotNull(source, "sextant_imu_source_stop", "source"); !s.ok()) return s;
    if (Status s = JoinReader(source, "sextant_imu_source_stop"); !s.ok()) return s;
    std::lock_guard<std::mutex> lock(source->mutex);
    return source->error;
  });
}

SEXTANT_API sextant_status sextant_imu_source_poll(sextant_imu_source* source, int timeout_ms,
                                                   sextant_imu_sample_callback callback, void* user_data,
                                                   size_t* delivered) {
  if (delivered != nullptr) *delivered = 0;
  return Guarded([&] {
    if (Status s = NotNull(source, "sextant_imu_source_poll", "source"); !s.ok()) return s;
    if (callback == nullptr) return Status(StatusCode::kInvalidArgument, "sextant_imu_source_poll: callback is NULL");
    if (source->reader.joinable()) {
      return Status(StatusCode::kBusy, "sextant_imu_source_poll: the source is started (stop it first)");
    }
    {
      std::lock_guard<std::mutex> lock(source->mutex);
      if (!source->error.ok()) return source->error;
    }
    const TimeNs timeout = timeout_ms < 0 ? 3600 * sextant::kNanosecondsPerSecond
                                          : static_cast<TimeNs>(timeout_ms) * sextant::kNanosecondsPerMillisecond;
    std::size_t n = 0;
    if (Status s = ReadOnce(source, timeout, callback, user_data, &n); !s.ok()) return s;
    if (delivered != nullptr) *delivered = n;
    if (n == 0) return Status(StatusCode::kTimeout, "sextant_imu_source_poll: no sample from " + source->description);
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_imu_source_description(const sextant_imu_source* source, const char** description) {
  return Guarded([&] {
    if (Status s = NotNull(source, "sextant_imu_source_description", "source"); !s.ok()) return s;
    if (Status s = NotNull(description, "sextant_imu_source_description", "description"); !s.ok()) return s;
    *description = source->description.c_str();
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_imu_source_counters(sextant_imu_source* source, sextant_counter* counters,
                                                       size_t capacity, size_t* count) {
  return Guarded([&] {
    if (Status s = NotNull(source, "sextant_imu_source_counters", "source"); !s.ok()) return s;
    if (Status s = NotNull(count, "sextant_imu_source_counters", "count"); !s.ok()) return s;
    std::vector<sextant_counter> all;
    {
      std::lock_guard<std::mutex> lock(source->mutex);
      all = sextant::capi::ImuSourceCounters(source->stats, source->delivered, source->running.load());
    }
    *count = all.size();
    if (capacity == 0 && counters == nullptr) return Status::Ok();
    if (Status s = NotNull(counters, "sextant_imu_source_counters", "counters"); !s.ok()) return s;
    if (capacity < all.size()) {
      return Status(StatusCode::kInvalidArgument, "sextant_imu_source_counters: capacity " + std::to_string(capacity) +
                                                      " is below the " + std::to_string(all.size()) + " counters");
    }
    for (std::size_t i = 0; i < all.size(); ++i) counters[i] = all[i];
    return Status::Ok();
  });
}

}  // extern "C"
