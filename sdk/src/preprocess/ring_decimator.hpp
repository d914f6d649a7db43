// point_filter_num: keep every N-th point of each ring (laser or Livox line), counted in firing
// order. A stride over the scan's point order would not thin a spinning LiDAR evenly: its lasers
// fire in turn, so every 4th point of a VLP-16 scan is (nearly) every 4th laser, which drops whole
// rings and keeps the others dense. Per ring, the kept points stay spread over every laser.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sextant::preprocess {

/// Per-ring stride. Thread-safety: not thread-safe; one per engine, reused scan after scan.
class RingDecimator {
 public:
  /// `every` >= 1: keep the 1st, (every+1)-th, ... point of each ring (1 = keep all).
  explicit RingDecimator(std::uint32_t every) : every_(every == 0 ? 1 : every) {}
  /// Starts a new scan: every ring's next point is kept again (the buffer is kept).
  void StartScan() { to_skip_.assign(to_skip_.size(), 0U); }
  /// Starts a part of a scan that follows `counted[r]` points of each ring r (points of rings past
  /// the end of `counted`: none), so that a scan cut into parts, each with its own decimator,
  /// keeps the same points as one decimator over the whole scan.
  void StartScanAfter(const std::vector<std::uint32_t>& counted) {
    StartScan();
    if (every_ == 1) return;
    if (to_skip_.size() < counted.size()) to_skip_.resize(counted.size(), 0U);
    for (std::size_t r = 0; r < counted.size(); ++r) {
      const std::uint32_t into_stride = counted[r] % every_;  // position in the ring's stride
      to_skip_[r] = into_stride == 0 ? 0U : every_ - into_stride;
    }
  }
  /// Counts the next point of `ring` and says whether it is kept.
  bool Keep(std::uint16_t ring) {
    if (every_ == 1) return true;
    if (ring >= to_skip_.size()) to_skip_.resize(static_cast<std::size_t>(ring) + 1, 0U);
    // A countdown instead of `count++ % every == 0`: the same points, without a division each.
    std::uint32_t& left = to_skip_[ring];
    if (left == 0) {
      left = every_ - 1;
      return true;
    }
    --left;
    return false;
  }

 private:
  std::uint32_t every_;
  std::vector<std::uint32_t> to_skip_;  // per ring: points still to skip before the next kept one
};

}  // namespace sextant::preprocess
