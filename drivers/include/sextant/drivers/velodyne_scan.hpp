// Velodyne scan assembly: decoded points grouped into sweeps, cut where the block azimuth crosses a
// configurable angle (default: where it wraps) or at fixed time boundaries. Every point lands in
// exactly one scan: nothing is lost or duplicated at a cut.
#pragma once

#include <cstdint>
#include <vector>

#include "sextant/drivers/velodyne.hpp"
#include "sextant/point.hpp"
#include "sextant/time.hpp"

namespace sextant::drivers {

/// How scans are cut. Thread-safety: a plain value.
enum class VelodyneScanCut : std::uint8_t {
  kAzimuth,  ///< a new scan starts at the first block whose azimuth has crossed cut_azimuth_deg
  kTime,     ///< a new scan starts at each multiple of scan_period_ns (absolute, from epoch 0)
};

/// Scan assembler settings; every field has its default.
struct VelodyneScanOptions {
  /// Cut rule.
  VelodyneScanCut cut = VelodyneScanCut::kAzimuth;
  /// Degrees [0, 360); with kAzimuth a scan starts where the block azimuth passes this angle
  /// (0 = where the azimuth wraps from 359.99° to 0°, VeloView's rule).
  double cut_azimuth_deg = 0.0;
  /// Nanoseconds; the scan length with kTime (100 ms = 10 Hz).
  TimeNs scan_period_ns = 100'000'000;
};

/// A scan with the decoder's full per-point data. Thread-safety: a plain value.
struct VelodyneScan {
  TimeNs start_time = 0;        ///< earliest firing time in the scan
  TimeNs end_time = 0;          ///< latest firing time (>= start_time)
  std::uint32_t sequence = 0;   ///< counts up from 0 per assembler
  std::vector<VelodynePoint> points;  ///< in firing order
};

/// The engine's view of a scan: positions, intensity, offsets from start_time, ring, return.
Scan ToScan(const VelodyneScan& scan);
/// The same into `out`, reusing its point buffer (no allocation once it is large enough).
void ToScan(const VelodyneScan& scan, Scan* out);

/// Groups decoded points into scans. Thread-safety: not thread-safe; one per stream.
///
/// Memory: a new scan reserves its predecessor's size (+1/8), so filling it never reallocates.
/// Hand finished scans back with Recycle() and their buffers are reused: then steady-state
/// assembly allocates nothing.
class VelodyneScanAssembler {
 public:
  explicit VelodyneScanAssembler(VelodyneScanOptions options = {});

  /// Adds points (in firing order, as the decoder produced them); completed scans are appended to
  /// `done`. Points are copied into the scans.
  void Add(const std::vector<VelodynePoint>& points, std::vector<VelodyneScan>* done);
  /// Emits the partial scan in progress, if it has points.
  void Flush(std::vector<VelodyneScan>* done);
  /// Takes back a scan the caller is done with; its point buffer serves a later scan (at most a
  /// few are kept, the rest freed).
  void Recycle(VelodyneScan&& scan);
  /// Scans emitted so far.
  std::uint32_t scans_emitted() const noexcept { return next_sequence_; }

 private:
  /// Index of the first of `points[from, n)` that starts a new scan, or n.
  std::size_t NextCut(const std::vector<VelodynePoint>& points, std::size_t from) const;
  bool StartsNewScan(const VelodynePoint& p, std::uint32_t last_rel) const;
  std::uint32_t RelativeAzimuth(const VelodynePoint& p) const noexcept {
    return (p.block_azimuth + 36000U - cut_raw_) % 36000U;
  }
  void Emit(std::vector<VelodyneScan>* done);

  VelodyneScanOptions options_;
  std::uint32_t cut_raw_ = 0;        ///< cut angle in 0.01°
  VelodyneScan current_;
  bool has_last_ = false;
  std::uint32_t last_rel_azimuth_ = 0;  ///< (block azimuth − cut) mod 36000 of the last point
  TimeNs current_boundary_ = 0;         ///< kTime: start of the current period
  std::uint32_t next_sequence_ = 0;
  TimeNs earliest_ = 0;                 ///< earliest firing in the current scan
  TimeNs latest_ = 0;                   ///< latest firing in the current scan
  std::vector<std::vector<VelodynePoint>> spare_;  ///< recycled point buffers (empty, reserved)
};

}  // namespace sextant::drivers
