// point_filter_num: keep every N-th point of each ring (laser or Livox line), counted in firing
// order. A stride over the scan's point order would not thin a spinning LiDAR evenly: its lasers
// fire in turn, so every 4th point of a VLP-16 scan is (nearly) every 4th laser, which drops whole
// rings and keeps the others dense. Per ring, the kept points stay spread over every laser.
#pragma once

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
