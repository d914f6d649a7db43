// The decoding half of the live pipeline: merged packets → scans and IMU samples, with the same
// routing (Demux), LiDAR selection, decoders, scan assemblers and IMU record decoding as
// CaptureSource (which adds only what a file has and live traffic lacks: the metadata read-ahead).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture_setup.hpp"
#include "imu_record_stream.hpp"
#include "lidar_selection.hpp"
#include "lidar_stream.hpp"
#include "named_counter.hpp"
#include "sextant/drivers/capture_source.hpp"
#include "sextant/drivers/demux.hpp"
#include "sextant/drivers/packet.hpp"

namespace sextant::drivers::pipeline {

/// An event with the receive time of the packet that completed it. Thread-safety: a plain value.
struct TimedEvent {
  CaptureEvent event;      ///< the scan or sample
  TimeNs received_ns = 0;  ///< Packet::time of the completing packet
};

/// Decodes one merged packet stream. Thread-safety: not thread-safe; one thread.
class LiveDecoder {
 public:
  /// kInvalidArgument for an unknown model name.
  static Result<std::unique_ptr<LiveDecoder>> Create(const CaptureSourceOptions& options);

  /// Decodes `packet` (its index is the merged packet number); completed events go to `out`.
  void Add(const Packet& packet, std::vector<TimedEvent>* out);
  /// End of input: the scan in progress is emitted (time: `now`).
  void Flush(TimeNs now, std::vector<TimedEvent>* out);
  /// True when `packet` is part of the chosen LiDAR stream (after Add saw it).
  bool last_was_lidar() const { return last_was_lidar_; }
  /// Notes so far (bounded), counters, info.
  const CaptureInfo& info() const { return info_; }
  std::vector<CaptureCounter> Counters(bool discards_only) const;

 private:
  LiveDecoder(CaptureSourceOptions options, ModelChoice choice);
  bool SelectsLidar(const Packet& p, StreamKind kind);
  void HandleLidar(const Packet& p, StreamKind kind, std::vector<TimedEvent>* out);
  void HandleImuRecord(const Packet& p, std::vector<TimedEvent>* out);
  void PushImu(const ImuSample& s, const Packet& p, CaptureImuSource from, std::vector<TimedEvent>* out);
  void PushScan(Scan&& scan, std::uint64_t index, TimeNs received, std::vector<TimedEvent>* out);
  void Note(std::string note);

  CaptureSourceOptions options_;
  ModelChoice choice_;
  Demux demux_;
  CaptureInfo info_;
  ImuRecordStream imu_records_;
  std::unique_ptr<LidarStream> lidar_;
  Status lidar_error_;                 // the LiDAR decoder could not be set up (reported once)
  LidarSelection lidar_selection_;
  bool last_was_lidar_ = false;
  std::uint64_t packets_ = 0, metadata_ = 0, unclaimed_ = 0, other_lidar_ = 0, position_ = 0;
  std::uint64_t imu_ignored_ = 0, lidar_rejected_ = 0, scans_ = 0, imu_samples_ = 0;
  std::vector<Scan> scans_buffer_;
  std::vector<ImuSample> imu_buffer_;
};

}  // namespace sextant::drivers::pipeline
