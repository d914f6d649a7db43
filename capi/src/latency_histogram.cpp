#include "latency_histogram.hpp"

#include <cmath>
#include <cstddef>

namespace sextant::capi {
namespace {

constexpr double kFirstEdgeMs = 1e-3;  // bin 0 holds everything up to 1 µs
constexpr double kGrowth = 1.01;       // each bin's upper edge is 1 % above the previous one's
constexpr std::size_t kBins = 1853;    // 1e-3 · 1.01^1852 ≈ 1e5 ms

double UpperEdge(std::size_t bin) { return kFirstEdgeMs * std::pow(kGrowth, static_cast<double>(bin)); }

std::size_t BinOf(double ms) {
  if (!(ms > kFirstEdgeMs)) return 0;  // also NaN
  const double bin = std::ceil(std::log(ms / kFirstEdgeMs) / std::log(kGrowth));
  if (bin >= static_cast<double>(kBins - 1)) return kBins - 1;
  std::size_t b = static_cast<std::size_t>(bin);
  while (b > 0 && UpperEdge(b - 1) >= ms) --b;  // rounding of log(): the first edge >= ms
  while (UpperEdge(b) < ms && b + 1 < kBins) ++b;
  return b;
}

}  // namespace

LatencyHistogram::LatencyHistogram() : bins_(kBins, 0) {}

void LatencyHistogram::Add(double ms) {
  ++bins_[BinOf(ms)];
  ++count_;
}

double LatencyHistogram::Quantile(double q) const {
  if (count_ == 0) return 0.0;
  // The same rank rule as the CLI's exact quantile: element round(q·(n−1)) of the sorted values.
  const double rank = q * static_cast<double>(count_ - 1) + 0.5;
  const std::uint64_t k = static_cast<std::uint64_t>(rank);
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen > k) return UpperEdge(b);
  }
  return UpperEdge(kBins - 1);
}

}  // namespace sextant::capi
