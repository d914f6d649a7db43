// Velodyne data packets (UDP 2368, 1206 bytes) to points: every model, single and dual return,
// per-point firing time, calibration, model detection. Scan assembly: velodyne_scan.hpp.
// Position packets (UDP 8308): velodyne_position.hpp. Layouts: docs/velodyne.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sextant/drivers/velodyne_calibration.hpp"
#include "sextant/drivers/velodyne_hdl64.hpp"
#include "sextant/status.hpp"
#include "sextant/time.hpp"

namespace sextant::drivers {

/// Size of a Velodyne data packet payload.
inline constexpr std::size_t kVelodyneDataPacketSize = 1206;
/// Default UDP port of data packets.
inline constexpr std::uint16_t kVelodyneDataPort = 2368;

/// Return mode of a data packet (byte 1204). Thread-safety: a plain value.
enum class VelodyneReturnMode : std::uint8_t {
  kStrongest = 0x37,  ///< single return, strongest
  kLast = 0x38,       ///< single return, last
  kDual = 0x39,       ///< both
};

/// One decoded return with everything the packet said about it. Thread-safety: a plain value.
struct VelodynePoint {
  float x = 0.0F;               ///< metres (ROS frame, or VeloView's frame in that mode)
  float y = 0.0F;               ///< metres
  float z = 0.0F;               ///< metres
  float distance_m = 0.0F;      ///< corrected range
  float azimuth_deg = 0.0F;     ///< firing azimuth (interpolated, before δ), [0, 360)
  TimeNs time = 0;              ///< absolute firing time
  std::uint16_t laser = 0;      ///< laser id (firing channel) as the calibration numbers it
  std::uint16_t ring = 0;       ///< 0 = lowest elevation, counting up
  std::uint16_t block_azimuth = 0;  ///< the block's raw azimuth (0.01°); scans cut on it
  std::uint8_t intensity = 0;   ///< reflectivity as reported
  std::uint8_t return_index = 0;  ///< 0 = first or only return, 1 = second
  std::uint8_t flags = 0;       ///< sextant::PointFlags (kPointStrongest, kPointLast)
};

/// Where absolute point times come from. Thread-safety: a plain value.
enum class VelodyneTimeSource : std::uint8_t {
  /// The packet's µs-past-the-hour, its hour taken from the capture time: of the candidate
  /// hours, the one that puts the device time nearest the capture time (within ±30 min).
  kDevice,
  /// The capture time is the time of the packet's first firing (for unsynchronised clocks).
  kCapture,
};

/// HDL-64E intensity correction from the calibration's focal distance/slope and min/max
/// intensity (both variants add slope·|256(1 − F/131 m)² − 256(1 − raw/65535)²|, raw = the
/// distance count). Thread-safety: a plain value.
enum class VelodyneIntensityCorrection : std::uint8_t {
  kNone,      ///< the reflectivity byte as sent
  kVeloView,  ///< VeloView / S3 manual appendix F: rescale [min, max] to [0, 255], add, clamp [1, 255]
  kClamp,     ///< ROS velodyne_pointcloud / foxglove: add to the raw byte, clamp to [min, max]
};

/// Decoder settings; every field has its default.
struct VelodyneDecoderOptions {
  /// Sensor model; kUnknown = detect from product id, packet period and block structure.
  VelodyneModel model = VelodyneModel::kUnknown;
  /// Calibration; empty `lasers` = the model's built-in default (needed for 64E/VLS-128).
  VelodyneCalibration calibration;
  /// Metres; returns closer than this are dropped (0 keeps every non-zero return).
  double min_range_m = 0.0;
  /// Metres; returns farther than this are dropped (0 = no limit).
  double max_range_m = 0.0;
  /// Keep every N-th kept point (1 = all), counted across packets (FAST-LIO point_filter_num).
  std::uint32_t decimation = 1;
  /// Where absolute times come from.
  VelodyneTimeSource time_source = VelodyneTimeSource::kDevice;
  /// VeloView 2014 compatibility (tests only): Y-forward frame, block azimuth without per-firing
  /// interpolation (VLP-16's second firing at half the step), dual pairs not merged.
  bool veloview_compatible = false;
  /// Interpolate the azimuth of each firing from the rotation rate (off: the block azimuth).
  bool interpolate_azimuth = true;
  /// HDL-64E: apply the two-point near-range distance correction (dist_correction_x/y) of lasers
  /// whose calibration has one (off: the far correction dist_correction alone, as VeloView does).
  bool hdl64_near_range_correction = true;
  /// HDL-64E: intensity correction (only lasers whose calibration carries focal/intensity data).
  VelodyneIntensityCorrection hdl64_intensity = VelodyneIntensityCorrection::kVeloView;
};

/// Everything the decoder saw and did not turn into points, by reason. Thread-safety: plain value.
struct VelodyneDecodeStats {
  std::uint64_t packets = 0;             ///< payloads offered to Decode()
  std::uint64_t packets_decoded = 0;     ///< payloads that produced (possibly zero) points
  std::uint64_t points = 0;              ///< points emitted
  std::uint64_t short_packets = 0;       ///< payloads shorter than 1206 bytes (dropped)
  std::uint64_t long_packets = 0;        ///< payloads longer than 1206 bytes (decoded, rest ignored)
  std::uint64_t unknown_model = 0;       ///< packets dropped: model unknown and not detectable
  std::uint64_t bad_flag_blocks = 0;     ///< blocks whose flag is not a bank flag (dropped)
  std::uint64_t bad_azimuth_blocks = 0;  ///< blocks with azimuth > 36000 (dropped; 36000 = 0°)
  std::uint64_t bad_block_returns = 0;   ///< non-zero returns inside bad-flag/azimuth blocks
  std::uint64_t zero_distance = 0;       ///< returns with distance 0 (no return)
  std::uint64_t below_min_range = 0;     ///< returns closer than min_range_m
  std::uint64_t above_max_range = 0;     ///< returns farther than max_range_m
  std::uint64_t decimated = 0;           ///< returns dropped by decimation
  std::uint64_t dual_identical = 0;      ///< dual pairs with one return, emitted once
  std::uint64_t empty_dual_blocks = 0;   ///< VLS-128 dual blocks 8-11 (unused by design)
  std::uint64_t bad_timestamp = 0;       ///< device times ≥ 1 h (capture time used instead)
  std::uint64_t uncalibrated_lasers = 0; ///< returns of lasers missing from the calibration
  std::uint64_t waiting_for_calibration = 0;  ///< HDL-64E packets before the status stream
                                              ///< delivered a calibration (no file given)

  /// Sum of all returns dropped for any reason (zero distance, range, decimation, returns in
  /// bad blocks, uncalibrated lasers); points + this = the returns of the decoded blocks.
  std::uint64_t DiscardedReturns() const;
};

/// What a data packet's trailer says. Thread-safety: a plain value.
struct VelodynePacketInfo {
  std::uint32_t device_time_us = 0;   ///< bytes 1200-1203: µs past the hour
  std::uint8_t return_mode = 0;       ///< byte 1204 (HDL-64E: status type)
  std::uint8_t product_id = 0;        ///< byte 1205 (HDL-64E: status value)
  std::array<std::uint16_t, 12> flags{};     ///< block flags
  std::array<std::uint16_t, 12> azimuths{};  ///< block azimuths (0.01°)
};

/// Reads the trailer and block headers; kCorruptData if the payload is shorter than 1206 bytes.
Result<VelodynePacketInfo> ParseVelodynePacketInfo(const std::uint8_t* data, std::size_t size);

/// The model a product id names (0x21 is HDL-32E, but see VelodyneModelDetector); kUnknown if
/// none.
VelodyneModel ModelFromProductId(std::uint8_t product_id) noexcept;

/// Nominal time between two data packets of a model in a return mode, in nanoseconds.
TimeNs NominalPacketPeriodNs(VelodyneModel model, bool dual) noexcept;

/// The full time of a µs-past-the-hour stamp: the hour that puts it nearest `reference`
/// (so within ±30 min of it). `device_us` must be < 3.6e9.
TimeNs ResolveTopOfHour(std::uint32_t device_us, TimeNs reference) noexcept;

/// Decides the model from packets: the product id, then, for ids that early firmware misreports
/// (0x21) and for packets without one (HDL-64E), the block structure and the device-clock period
/// between two consecutive packets. Thread-safety: not thread-safe.
class VelodyneModelDetector {
 public:
  /// Offers one packet's trailer. Returns the model once decided (then it stays decided).
  std::optional<VelodyneModel> Offer(const VelodynePacketInfo& info);
  /// The best guess without more packets (product id, block structure), kUnknown if none.
  VelodyneModel Guess() const noexcept { return guess_; }

 private:
  std::optional<VelodynePacketInfo> previous_;
  std::optional<VelodyneModel> decided_;
  VelodyneModel guess_ = VelodyneModel::kUnknown;
};

/// Decodes data packets into VelodynePoints. Thread-safety: not thread-safe (it keeps detection
/// state, the decimation counter and stats); use one decoder per sensor stream.
class VelodyneDecoder {
 public:
  /// Checks the options (ranges, decimation, calibration size); kInvalidArgument if wrong.
  static Result<VelodyneDecoder> Create(VelodyneDecoderOptions options);

  /// Decodes one UDP payload captured at `capture_time`, appending its points to `out` in firing
  /// order. Malformed input is counted in stats() and never crashes. With auto-detection the
  /// first packet of an ambiguous stream is held until the next one settles the model.
  void Decode(const std::uint8_t* data, std::size_t size, TimeNs capture_time,
              std::vector<VelodynePoint>* out);

  /// Decodes a packet held for detection (end of stream with a single packet).
  void Flush(std::vector<VelodynePoint>* out);

  /// The model in use (kUnknown until detected).
  VelodyneModel model() const noexcept { return model_; }
  const VelodyneDecodeStats& stats() const noexcept { return stats_; }
  const VelodyneDecoderOptions& options() const noexcept { return options_; }

 private:
  /// Per-laser constants precomputed from the calibration.
  struct LaserTable {
    float cos_vert = 1.0F;      ///< cos ω
    float sin_vert = 0.0F;      ///< sin ω
    float rot_units = 0.0F;     ///< δ in 0.01°
    float dist_corr = 0.0F;     ///< metres
    float vert_offset = 0.0F;   ///< metres
    float horiz_offset = 0.0F;  ///< metres
    std::uint16_t ring = 0;     ///< rank by elevation
    bool calibrated = false;    ///< present in the calibration
    bool near_range = false;    ///< HDL-64E two-point near-range correction applies
    bool intensity = false;     ///< HDL-64E intensity correction applies
  };
  /// HDL-64E per-laser extras, apart from LaserTable so that the hot table stays 32 bytes.
  struct Hdl64Extras {
    float dist_corr_x = 0.0F;   ///< metres, near-range correction at 2.4 m (lateral)
    float dist_corr_y = 0.0F;   ///< metres, near-range correction at 1.93 m (forward)
    float focal_offset = 0.0F;  ///< 256·(1 − focal distance / 131 m)²
    float focal_slope = 0.0F;   ///< intensity gain per unit of focal term
    float min_intensity = 0.0F;    ///< calibration's intensity range low end
    float max_intensity = 255.0F;  ///< calibration's intensity range high end
  };
  /// Per-packet azimuth state: group azimuths and steps.
  struct PacketAzimuths;

  explicit VelodyneDecoder(VelodyneDecoderOptions options);
  Status SetModel(VelodyneModel model);
  Status SetCalibration(const VelodyneCalibration& calibration);
  void DecodeKnown(const std::uint8_t* data, TimeNs capture_time, std::vector<VelodynePoint>* out);
  TimeNs PacketBaseTime(const std::uint8_t* data, TimeNs capture_time);
  void ComputeAzimuths(const std::uint8_t* data, bool dual, TimeNs base, PacketAzimuths* az);
  void DecodeBlock(const std::uint8_t* data, int block, bool dual, TimeNs base,
                   const PacketAzimuths& az, std::vector<VelodynePoint>* out);
  bool Keep(float distance);
  void Place(const LaserTable& laser, std::size_t id, float distance, float cos_az, float sin_az,
             VelodynePoint* p) const;
  void PlaceNearRange(const LaserTable& laser, const Hdl64Extras& extras, float distance,
                      float cos_az, float sin_az, VelodynePoint* p) const;
  std::uint8_t CorrectedIntensity(const Hdl64Extras& extras, std::uint16_t raw,
                                  std::uint8_t reflectivity) const;

  VelodyneDecoderOptions options_;
  VelodyneModel model_ = VelodyneModel::kUnknown;
  VelodyneModelDetector detector_;
  Hdl64StatusCalibrationReader hdl64_status_;
  std::vector<std::uint8_t> held_;  ///< packet held while the model is undecided
  TimeNs held_time_ = 0;
  std::vector<LaserTable> lasers_;
  std::vector<Hdl64Extras> hdl64_;  ///< per laser for HDL-64E, empty otherwise
  struct Layouts;  ///< single and dual packet layouts of the model (internal)
  std::shared_ptr<const Layouts> layouts_;
  float distance_unit_m_ = 0.002F;
  std::uint32_t decimation_counter_ = 0;
  std::uint16_t previous_block_azimuth_ = 0;  ///< for VeloView's VLP-16 half step
  bool has_previous_block_ = false;
  float last_step_units_ = 0.0F;  ///< azimuth step per firing group, last packet (0.01°)
  std::uint16_t previous_group0_azimuth_ = 0;
  TimeNs previous_base_ = 0;
  bool has_previous_packet_ = false;
  VelodyneDecodeStats stats_;
};

}  // namespace sextant::drivers
