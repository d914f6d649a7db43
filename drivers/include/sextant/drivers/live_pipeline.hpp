// Live sensors as the engine's two inputs: UDP sockets, a libpcap interface and IMU devices read
// on receiving threads, merged into one capture-time order, decoded by the same decoders and scan
// assemblers as CaptureSource, and handed to the consumer (the engine thread) through a bounded
// queue that drops whole scans, never IMU samples, when the consumer falls behind.
// docs/run.md ("Live") describes threads, queues, drop policy, latency and what equality holds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sextant/drivers/capture_source.hpp"
#include "sextant/drivers/recording_format.hpp"
#include "sextant/log.hpp"
#include "sextant/status.hpp"
#include "sextant/time.hpp"

namespace sextant::drivers {

/// One UDP port to receive on. Thread-safety: a plain value.
struct LiveUdpSource {
  /// Local IPv4 address to bind ("0.0.0.0" = every interface).
  std::string bind_address = "0.0.0.0";
  /// Local UDP port.
  std::uint16_t port = 2368;
  /// The port carries Sextant IMU records (what `sextant replay` re-emits from a recording's port
  /// 47800): its datagrams are handled as if sent to port 47800, whatever port they arrived on.
  bool imu_records = false;
  /// Requested socket receive buffer, bytes.
  int receive_buffer_bytes = 64 << 20;
};

/// Settings of a live pipeline; every field has its default. Thread-safety: a plain value.
struct LivePipelineOptions {
  /// UDP ports to receive on (LiDAR data, IMU records).
  std::vector<LiveUdpSource> udp;
  /// libpcap interface to capture UDP from ("" = none); Ethernet only.
  std::string interface;
  /// BPF filter for `interface` ("" = everything).
  std::string filter;
  /// IMU devices by source string (OpenImuSource: "serial:/dev/ttyUSB0?protocol=xsens", "hid:...").
  std::vector<std::string> imu_sources;
  /// Decoding: model, calibration, LiDAR stream, clock (kAuto means capture), scan cut,
  /// lidar_only, IMU stream id. lookahead_packets is not used live.
  CaptureSourceOptions decode;
  /// Record everything received into this file (.pcap or .pcap.zst; "" = no recording), in the
  /// merged order the decoders see, so `sextant run` on it reproduces the live events.
  std::string record_path;
  /// Metadata record written at the start of the recording (software version filled in if empty).
  MetadataRecord record_metadata;
  /// Scans the queue to the consumer holds at most; a scan beyond that drops the oldest queued one.
  std::size_t max_queued_scans = 4;
  /// IMU samples the queue holds at most; beyond that the receiving side waits (never drops).
  std::size_t max_queued_imu = 1 << 16;
  /// Slack of the merge: a socket packet is released once the clock is this far past its time.
  TimeNs merge_slack_ns = 2 * kNanosecondsPerMillisecond;
  /// An IMU device silent this long no longer holds back the merge.
  TimeNs imu_hold_ns = 50 * kNanosecondsPerMillisecond;
  /// A LiDAR silent this long is reported lost (and back when data returns).
  TimeNs lidar_timeout_ns = 500 * kNanosecondsPerMillisecond;
  /// An IMU silent this long is reported lost (and back when data returns).
  TimeNs imu_timeout_ns = 200 * kNanosecondsPerMillisecond;
  /// Warnings (sensor lost/back, decoder notes) go here.
  Logger logger;
};

/// One item for the consumer. Thread-safety: a plain value.
struct LiveEvent {
  /// What the item is.
  enum class Kind : std::uint8_t {
    kData = 0,       ///< `data` holds a scan or an IMU sample
    kLidarLost = 1,  ///< no LiDAR packet for lidar_timeout_ns
    kLidarBack = 2,  ///< LiDAR packets again after a loss
    kImuLost = 3,    ///< no IMU sample for imu_timeout_ns
    kImuBack = 4,    ///< IMU samples again after a loss
  };
  Kind kind = Kind::kData;   ///< which
  CaptureEvent data;         ///< kData: the scan or sample (packet_index: merged packet number)
  /// Receive time (CLOCK_REALTIME ns: kernel timestamp, or the IMU reader's stamp) of the packet
  /// that completed the event; for a loss/return: the time it was noticed.
  TimeNs received_ns = 0;
  /// Scans dropped before this one since the previous delivered scan (drop policy).
  std::uint64_t scans_dropped_before = 0;
};

/// Counters of a live pipeline. Thread-safety: a plain value.
struct LivePipelineStats {
  std::uint64_t packets = 0;             ///< datagrams released by the merge to the decoders
  std::uint64_t late_packets = 0;        ///< arrived older than one already released (kept, in arrival order)
  std::uint64_t kernel_drops = 0;        ///< lost in socket / capture buffers (kernel counts)
  std::uint64_t truncated = 0;           ///< datagrams longer than the receive buffer (dropped)
  std::uint64_t interface_non_udp = 0;   ///< interface frames that are not whole UDP datagrams
  std::uint64_t scans = 0;               ///< scans assembled
  std::uint64_t scans_dropped = 0;       ///< scans dropped because the consumer fell behind
  std::uint64_t imu_samples = 0;         ///< IMU samples queued (none is ever dropped)
  std::uint64_t imu_waits = 0;           ///< times the IMU bound made the receiving side wait
  std::uint64_t max_queued_scans = 0;    ///< largest number of scans waiting at once
  std::uint64_t lidar_losses = 0;        ///< LiDAR lost reports
  std::uint64_t imu_losses = 0;          ///< IMU lost reports
  std::uint64_t imu_disconnects = 0;     ///< IMU devices unplugged (device readers' counts)
  std::uint64_t imu_reconnects = 0;      ///< IMU devices reopened
  std::uint64_t recorded = 0;            ///< records written to the recording
};

/// Runs the receiving side on its own threads (one for sockets and interface, merge, decoders and
/// recorder; one per IMU device) from Start() to Stop().
/// Thread-safety: Next() is called from one consumer thread; Stop(), stats(), info(), Counters()
/// may be called from any thread.
class LivePipeline {
 public:
  /// Opens every source (a port in use, a missing device or a bad filter fails here) and starts
  /// the threads.
  static Result<std::unique_ptr<LivePipeline>> Start(LivePipelineOptions options);
  virtual ~LivePipeline() = default;

  /// Waits up to `timeout_ms` for the next item. kTimeout when none came; kEndOfStream once
  /// stopped and drained; a receiving error (socket, recorder) once, after what came before it.
  virtual Status Next(LiveEvent* event, int timeout_ms) = 0;
  /// Stops receiving (idempotent): what was received is merged and decoded, the scan in progress
  /// is emitted, the recording is closed; Next() then drains the queue and ends.
  virtual void Stop() = 0;
  /// Counters so far.
  virtual LivePipelineStats stats() const = 0;
  /// The decoding side's view (LiDAR stream and model once seen, IMU source, clock, notes).
  virtual CaptureInfo info() const = 0;
  /// The decoders' counters (CaptureSource's names), fixed order.
  virtual std::vector<CaptureCounter> Counters() const = 0;
  /// The non-zero discard counters only.
  virtual std::vector<CaptureCounter> Discards() const = 0;
  /// Local ports bound, in the order of LivePipelineOptions::udp (port 0 resolved).
  virtual std::vector<std::uint16_t> local_ports() const = 0;
};

/// CLOCK_REALTIME now, ns since the epoch (the clock kernel receive timestamps use).
TimeNs LiveClockNow();

}  // namespace sextant::drivers
