// A simulated LiDAR: fires its beams in the model's exact pattern and timing, casts each firing
// from the sensor pose at that firing's own time (rolling shutter), adds range noise, dropouts
// and intensity, and emits the UDP payloads the real sensor would send (byte-exact to
// ../shared/docs/sensor-formats.md, decodable by drivers/velodyne and drivers/livox).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/status.hpp"
#include "sim/sim_types.hpp"

namespace sextant::sim {

/// Settings shared by every simulated LiDAR. Thread-safety: a plain value.
struct LidarSimOptions {
  double range_noise_sigma = 0.015;  ///< m: Gaussian range noise, 1σ
  double dropout_probability = 0.0;  ///< chance that a return is lost (no echo), 0..1
  double max_range = 0.0;            ///< m: 0 = the model's own maximum range
  bool dual_return = false;          ///< Velodyne: emit dual-return packets (strongest + last)
  std::uint64_t seed = 1;            ///< noise and dropout RNG seed
  double rotation_rpm = 600.0;       ///< Velodyne: spin rate, 300..1200 rpm (600 = 10 Hz)
  TimeNs capture_latency_ns = 50'000;  ///< capture time = the packet's last firing + this (≥ 0)
  /// 1/m: airborne dust (a dusty tunnel or mine): each beam meets a particle after an
  /// exponentially distributed distance with this rate (Beer-Lambert) and returns from it when
  /// that is nearer than the surface and dust_max_range; 0 = clear air (no extra draws).
  double dust_density = 0.0;
  double dust_max_range = 8.0;       ///< m: particles farther than this return too weakly to count
};

/// One simulated sensor. Emission is stateful (packet counters, frame counters, the scan phase
/// carry over between calls) and deterministic for a given seed. Thread-safety: not
/// thread-safe; one thread drives an instance.
class LidarModel {
 public:
  virtual ~LidarModel() = default;
  /// The model as written to the recording's metadata (e.g. "VLP-16", "Livox Avia").
  virtual std::string sensor_model() const = 0;
  /// Source address and destination port the sensor's data packets use, e.g. "192.168.1.201", 2368.
  virtual std::string source_address() const = 0;
  virtual std::uint16_t data_port() const = 0;
  /// Source port of the data packets (2368 Velodyne, 56300 Mid-360, ...).
  virtual std::uint16_t source_port() const = 0;
  /// Destination port the sensor's own IMU packets go to (Livox), 0 when it has none.
  virtual std::uint16_t imu_port() const { return 0; }
  /// Every model's device clock reads the simulation clock (Velodyne: µs past the hour; Livox:
  /// PTP-synced ns), so decoders should use device time ("lidar.time_source" = "device").
  virtual std::string time_source() const { return "device"; }
  /// Emits, in time order, every data packet whose firings all lie in [begin, end): packets
  /// straddling `end` are emitted by the next call. `pose` gives the LiDAR frame in the world.
  virtual Status Emit(TimeNs begin, TimeNs end, const PoseFunction& pose, const CastFunction& cast,
                      const DatagramSink& sink) = 0;
};

/// The simulated sensors by CLI name: "vlp16", "vlp32c", "hdl32e", "vls128", "avia", "mid360".
Result<std::unique_ptr<LidarModel>> MakeLidarModel(std::string_view name, const LidarSimOptions& options);

/// Every name MakeLidarModel accepts, in the order above.
std::vector<std::string> LidarModelNames();

}  // namespace sextant::sim
