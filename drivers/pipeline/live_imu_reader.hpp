// An IMU device (ImuSource) read on its own thread, so a blocking serial or HID read never
// stalls the sockets. Samples become Sextant IMU record packets (port 47800) stamped on
// CLOCK_REALTIME, exactly what the recorder writes for the device, so the live decoders and an
// offline run of the recording treat them alike. The one IMU reading thread of the project:
// the live pipeline, `sextant record --imu` and the C ABI's IMU source use it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sextant/drivers/imu_source.hpp"
#include "sextant/drivers/packet.hpp"

namespace sextant::drivers::pipeline {

/// CLOCK_REALTIME − CLOCK_MONOTONIC now, ns: added once to monotonic sample times, so a run's
/// samples stay monotonic (a later NTP step does not tear them) and land on the epoch clock.
TimeNs MonotonicToRealtimeOffset();

/// Thread-safety: Drain, last_time, stats and Stop from one owner thread; description and
/// stream_id (fixed at Start) from any; the reading thread touches the inbox under its mutex.
class LiveImuReader {
 public:
  /// Opens `spec` (the first open must succeed) and starts reading.
  static Result<std::unique_ptr<LiveImuReader>> Start(const std::string& spec, std::uint32_t stream_id,
                                                      Logger logger);
  ~LiveImuReader();
  LiveImuReader(const LiveImuReader&) = delete;
  LiveImuReader& operator=(const LiveImuReader&) = delete;

  /// Moves the packets read so far into `out`, in order.
  void Drain(std::vector<Packet>* out);
  /// Time of the newest sample read (CLOCK_REALTIME ns; 0 before the first).
  TimeNs last_time();
  /// Stops the thread (idempotent); the source's error if it could not go on.
  Status Stop();
  /// The source's counters (a snapshot while running; final after Stop).
  ImuSourceStats stats();
  /// The source's description, e.g. "serial:/dev/ttyUSB0 (xsens, 921600 baud)".
  const std::string& description() const { return description_; }
  /// The stream id the records carry.
  std::uint32_t stream_id() const { return stream_id_; }

 private:
  LiveImuReader(std::unique_ptr<ImuSource> source, std::uint32_t stream_id);
  void Run();

  std::unique_ptr<ImuSource> source_;
  std::uint32_t stream_id_;
  std::string description_;
  TimeNs clock_offset_;   // CLOCK_REALTIME − CLOCK_MONOTONIC at start: sample times stay monotonic
  std::mutex mutex_;      // guards inbox_, counter_, last_time_, error_, stats_
  std::vector<Packet> inbox_;
  std::uint64_t counter_ = 0;
  TimeNs last_time_ = 0;
  Status error_;
  ImuSourceStats stats_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace sextant::drivers::pipeline
