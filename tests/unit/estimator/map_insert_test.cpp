// The map-insert rule (issue #9, memory flat): a point enters the map only where it adds
// information. Checked on hand-placed points and on noisy tilted surfaces scanned again and again
// (the map saturates: one point per cube).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "estimator/map_insert.hpp"
#include "map/map_config.hpp"
#include "map/map_geometry.hpp"

namespace sextant::estimator {
namespace {

std::unique_ptr<map::PointMap> EmptyMap() {
  auto made = map::MakePointMap(map::MapConfig{});
  EXPECT_TRUE(made) << made.status().ToString();
  return made ? std::move(*made) : nullptr;
}

TEST(MapInsert, OnePointPerCubeAndNoneNearAMapPoint) {
  auto map = EmptyMap();
  ASSERT_NE(map, nullptr);
  const map::MapPoint stored{0.24F, 0.24F, 0.24F};
  map->Insert(&stored, 1);
  const std::vector<map::MapPoint> scan = {
      {0.26F, 0.26F, 0.26F},  // 3.5 cm from the stored point: redundant
      {0.51F, 0.25F, 0.25F},  // cube (1,0,0), farther from its centre than the next one
      {0.60F, 0.25F, 0.25F},  // cube (1,0,0), 0.36 m from the stored point: selected
      {2.00F, 2.00F, 2.00F},  // nowhere near: selected
  };
  MapInsertCounts counts;
  const std::vector<map::MapPoint> out = SelectInsertPoints(scan, *map, MapInsertOptions{}, &counts);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0].x, 0.60F);  // input order kept
  EXPECT_EQ(out[1].x, 2.00F);
  EXPECT_EQ(counts.candidates, 4U);
  EXPECT_EQ(counts.same_cube, 1U);
  EXPECT_EQ(counts.redundant, 1U);
  EXPECT_EQ(counts.selected, 2U);
  MapInsertOptions off;
  off.min_spacing = 0.0F;  // FAST-LIO's rule: every cube a point lands in
  EXPECT_EQ(SelectInsertPoints(scan, *map, off, nullptr).size(), 3U);
}

// Gaussian by Box-Muller on the engine's raw output (std::normal_distribution is not portable).
double Gaussian(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// A scan of a 20 × 20 m ground tilted by 3 % and a wall tilted by 4 % (both cross cube faces),
// 6000 points at random spots, 2 cm range noise along each surface's normal.
std::vector<map::MapPoint> NoisyScan(std::mt19937_64& rng) {
  std::vector<map::MapPoint> points;
  for (int i = 0; i < 3000; ++i) {
    const double x = Uniform(rng, 0.0, 20.0);
    const double y = Uniform(rng, 0.0, 20.0);
    points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(-1.6 + 0.03 * x + 0.02 * Gaussian(rng))});
    const double z = Uniform(rng, -1.5, 8.5);
    points.push_back({static_cast<float>(x), static_cast<float>(10.3 + 0.04 * x + 0.02 * Gaussian(rng)), static_cast<float>(z)});
  }
  return points;
}

// Map sizes after each of `scans` scans.
std::vector<std::size_t> ScanRepeatedly(const MapInsertOptions& options, int scans) {
  auto map = EmptyMap();
  std::mt19937_64 rng(7);
  std::vector<std::size_t> sizes;
  for (int s = 0; s < scans; ++s) {
    const std::vector<map::MapPoint> selected = SelectInsertPoints(NoisyScan(rng), *map, options, nullptr);
    map->InsertDownsampled(selected.data(), selected.size(), options.resolution);
    sizes.push_back(map->ValidSize());
  }
  std::vector<map::MapEntry> all;
  map->Flatten(all);
  std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t>> cubes;
  for (const map::MapEntry& e : all) {
    const map::CubeKey k = map::CubeOf(e.p, options.resolution);
    EXPECT_TRUE(cubes.insert({k.x, k.y, k.z}).second) << "two map points in one cube";
  }
  return sizes;
}

TEST(MapInsert, ANoisySurfaceSaturatesOnRevisits) {
  // 40 scans of 6000 points each over the same two surfaces: the map holds one point per touched
  // cube (checked in ScanRepeatedly), so revisits (scans 10-40) add at most 10 %, with or without
  // the spacing rule; the rule keeps fewer points (none within min_spacing of another).
  // Measured here and on the 20-minute street loop: the rule lowers the level by a few percent,
  // it does not change the growth, which comes from cubes no point had hit yet.
  const std::vector<std::size_t> with_rule = ScanRepeatedly(MapInsertOptions{}, 40);
  MapInsertOptions off;
  off.min_spacing = 0.0F;
  const std::vector<std::size_t> without = ScanRepeatedly(off, 40);
  const auto growth = [](const std::vector<std::size_t>& s) {
    return static_cast<double>(s.back()) / static_cast<double>(s[9]) - 1.0;
  };
  EXPECT_LE(growth(with_rule), 0.10) << with_rule[9] << " -> " << with_rule.back();
  EXPECT_LE(growth(without), 0.10) << without[9] << " -> " << without.back();
  EXPECT_LT(with_rule.back(), without.back());
  std::printf("map points after 10 / 40 scans: rule %zu / %zu, every cube %zu / %zu\n", with_rule[9],
              with_rule.back(), without[9], without.back());
}

}  // namespace
}  // namespace sextant::estimator
