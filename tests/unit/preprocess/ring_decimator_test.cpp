// point_filter_num per ring: every ring keeps every N-th of its own points, whatever the lasers'
// interleaving in the scan.
#include "preprocess/ring_decimator.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sextant::preprocess {
namespace {

// A 16-laser spin: each firing emits one point per laser, in laser order.
std::vector<std::uint16_t> InterleavedRings(int firings, int lasers) {
  std::vector<std::uint16_t> rings;
  for (int f = 0; f < firings; ++f) {
    for (int l = 0; l < lasers; ++l) rings.push_back(static_cast<std::uint16_t>(l));
  }
  return rings;
}

TEST(RingDecimator, KeepsEveryNthPointOfEachRing) {
  RingDecimator decimator(4);
  decimator.StartScan();
  std::vector<int> kept(16, 0);
  std::vector<int> firing_of_kept;
  const std::vector<std::uint16_t> rings = InterleavedRings(100, 16);
  for (std::size_t i = 0; i < rings.size(); ++i) {
    if (decimator.Keep(rings[i])) {
      ++kept[rings[i]];
      if (rings[i] == 5) firing_of_kept.push_back(static_cast<int>(i / 16));
    }
  }
  for (int l = 0; l < 16; ++l) EXPECT_EQ(kept[static_cast<std::size_t>(l)], 25) << "ring " << l;  // a scan-order stride keeps 4 rings only
  ASSERT_EQ(firing_of_kept.size(), 25U);
  for (std::size_t k = 0; k < firing_of_kept.size(); ++k) EXPECT_EQ(firing_of_kept[k], static_cast<int>(4 * k));
}

TEST(RingDecimator, StartScanRestartsEveryRing) {
  RingDecimator decimator(3);
  decimator.StartScan();
  EXPECT_TRUE(decimator.Keep(7));
  EXPECT_FALSE(decimator.Keep(7));
  EXPECT_TRUE(decimator.Keep(2));
  decimator.StartScan();
  EXPECT_TRUE(decimator.Keep(7));
  EXPECT_TRUE(decimator.Keep(2));
  EXPECT_FALSE(decimator.Keep(2));
}

// The countdown keeps exactly the points the rule "the k-th point of a ring (from 0) is kept when
// k % every == 0" keeps, for rings in an irregular order and across scans.
TEST(RingDecimator, KeepsWhatTheModuloRuleKeeps) {
  for (std::uint32_t every : {2U, 3U, 4U, 7U}) {
    RingDecimator decimator(every);
    for (int scan = 0; scan < 3; ++scan) {
      decimator.StartScan();
      std::vector<std::uint32_t> seen(40, 0);
      std::uint32_t state = 12345U + static_cast<std::uint32_t>(scan);
      for (int i = 0; i < 2000; ++i) {
        state = state * 1664525U + 1013904223U;  // a fixed LCG: the ring order is irregular
        const auto ring = static_cast<std::uint16_t>((state >> 16) % (scan == 0 ? 8U : 40U));
        const bool expected = seen[ring]++ % every == 0;
        ASSERT_EQ(decimator.Keep(ring), expected) << "every " << every << " scan " << scan << " point " << i;
      }
    }
  }
}

// A scan cut into parts, each part's decimator started after the ring counts of the points
// before it, keeps what one decimator over the whole scan keeps (the engine's threads do this).
TEST(RingDecimator, PartsStartedAfterTheirPrefixKeepWhatTheWholeScanKeeps) {
  std::vector<std::uint16_t> rings;
  std::uint32_t state = 99U;
  for (int i = 0; i < 3000; ++i) {
    state = state * 1664525U + 1013904223U;
    rings.push_back(static_cast<std::uint16_t>((state >> 16) % 23U));
  }
  for (std::uint32_t every : {1U, 2U, 3U, 5U}) {
    RingDecimator whole(every);
    whole.StartScan();
    std::vector<bool> expected;
    for (std::uint16_t r : rings) expected.push_back(whole.Keep(r));
    for (std::size_t cut : {std::size_t{1}, std::size_t{17}, std::size_t{999}, std::size_t{2999}}) {
      RingDecimator part(every);
      part.Keep(22);  // state left from an earlier scan: StartScanAfter resets it
      std::vector<std::uint32_t> counted;
      for (std::size_t i = 0; i < cut; ++i) {
        if (rings[i] >= counted.size()) counted.resize(rings[i] + 1U, 0U);
        ++counted[rings[i]];
      }
      part.StartScanAfter(counted);
      for (std::size_t i = cut; i < rings.size(); ++i) {
        ASSERT_EQ(part.Keep(rings[i]), expected[i]) << "every " << every << " cut " << cut << " point " << i;
      }
    }
  }
}

TEST(RingDecimator, OneKeepsEverythingAndZeroActsAsOne) {
  for (std::uint32_t every : {0U, 1U}) {
    RingDecimator decimator(every);
    decimator.StartScan();
    for (std::uint16_t ring : {0, 0, 0, 65535, 65535}) EXPECT_TRUE(decimator.Keep(ring));
  }
}

}  // namespace
}  // namespace sextant::preprocess
