// Latency quantiles over a run of any length in constant memory: log-spaced bins 1 % wide from
// 1 µs to ~100 s (a later value lands in the last bin), so a median or p99 is within 1 %.
#pragma once

#include <cstdint>
#include <vector>

namespace sextant::capi {

/// Thread-safety: not thread-safe (the live handle guards it with its mutex).
class LatencyHistogram {
 public:
  LatencyHistogram();
  /// Adds one latency in milliseconds (negative values, from clock steps, count as 0).
  void Add(double ms);
  /// The q-quantile (0..1) in milliseconds: the upper edge of the bin holding it; 0 when empty.
  double Quantile(double q) const;
  /// Values added.
  std::uint64_t count() const { return count_; }

 private:
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
};

}  // namespace sextant::capi
