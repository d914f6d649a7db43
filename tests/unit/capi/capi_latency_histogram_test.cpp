// The live handle's latency histogram: quantiles within its 1 % bins of the exact ones (the CLI's
// rank rule), constant memory, and the edge cases (empty, negative, beyond the last bin).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "latency_histogram.hpp"

namespace sextant::testing {
namespace {

double ExactQuantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

TEST(CApiLatencyHistogram, QuantilesAreWithinOnePercentOfTheExactOnes) {
  std::mt19937_64 rng(7);
  std::vector<double> values;
  capi::LatencyHistogram h;
  for (int i = 0; i < 5000; ++i) {
    // Spread over four decades: 0.01 ms .. 100 ms, from the engine's raw output (portable).
    const double u = static_cast<double>(rng() >> 11) / 9007199254740992.0;
    const double ms = 0.01 * std::pow(10.0, 4.0 * u);
    values.push_back(ms);
    h.Add(ms);
  }
  EXPECT_EQ(h.count(), values.size());
  for (const double q : {0.0, 0.5, 0.9, 0.99, 1.0}) {
    const double exact = ExactQuantile(values, q);
    const double got = h.Quantile(q);
    EXPECT_GE(got, exact) << q;  // the upper edge of the bin holding it
    EXPECT_LE(got, exact * 1.0101) << q;
  }
}

TEST(CApiLatencyHistogram, EdgeCases) {
  capi::LatencyHistogram h;
  EXPECT_EQ(h.Quantile(0.5), 0.0);
  h.Add(-3.0);  // a clock step: counted as (almost) zero
  EXPECT_LE(h.Quantile(0.5), 1e-3);
  h.Add(1e9);   // beyond the last bin: lands in it
  EXPECT_GT(h.Quantile(1.0), 9e4);
  EXPECT_EQ(h.count(), 2u);
}

}  // namespace
}  // namespace sextant::testing
