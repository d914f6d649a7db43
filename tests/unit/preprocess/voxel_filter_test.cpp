#include "preprocess/voxel_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <tuple>
#include <utility>

namespace sextant::preprocess {
namespace {

TEST(VoxelDownsample, KeepsThePointNearestEachCubeCentre) {
  // Cube [0,1)³ holds three points; (0.5,0.5,0.6) is nearest its centre. Cube [1,2)×[0,1)² holds one.
  const std::vector<Eigen::Vector3f> points = {
      {0.1F, 0.1F, 0.1F}, {0.5F, 0.5F, 0.6F}, {0.9F, 0.9F, 0.9F}, {1.5F, 0.2F, 0.2F}};
  EXPECT_EQ(VoxelDownsample(points, 1.0F), (std::vector<std::uint32_t>{1, 3}));
}

TEST(VoxelDownsample, TiesGoToTheLowerIndexAndNonFiniteIsDropped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {{nan, 0, 0}, {0.25F, 0.5F, 0.5F}, {0.75F, 0.5F, 0.5F}};
  EXPECT_EQ(VoxelDownsample(points, 1.0F), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(VoxelDownsample(points, 0.0F), (std::vector<std::uint32_t>{1, 2}));  // no leaf: all finite
}

TEST(VoxelDownsample, NegativeCoordinatesUseTheirOwnCubes) {
  const std::vector<Eigen::Vector3f> points = {{-0.1F, 0.5F, 0.5F}, {0.1F, 0.5F, 0.5F}};
  EXPECT_EQ(VoxelDownsample(points, 1.0F).size(), 2u);  // floor, not truncation toward zero
}

// Uniform in [lo, hi) from the engine's raw 64-bit output (std::uniform_real_distribution is
// implementation-defined).
float Uniform(std::mt19937_64& rng, float lo, float hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + static_cast<float>(u) * (hi - lo);
}

std::vector<Eigen::Vector3f> RandomCloud(std::mt19937_64& rng, std::size_t n, float extent) {
  std::vector<Eigen::Vector3f> points(n);
  for (Eigen::Vector3f& p : points) p = {Uniform(rng, -extent, extent), Uniform(rng, -extent, extent), Uniform(rng, -extent, extent)};
  return points;
}

// The definition by brute force: per cube (floor of p / leaf), the point nearest the centre,
// ties to the lower index; then ascending.
std::vector<std::uint32_t> Reference(const std::vector<Eigen::Vector3f>& points, float leaf) {
  std::map<std::tuple<long, long, long>, std::pair<float, std::uint32_t>> best;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f s = points[i] / leaf;
    const auto key = std::make_tuple(static_cast<long>(std::floor(s.x())), static_cast<long>(std::floor(s.y())),
                                     static_cast<long>(std::floor(s.z())));
    const Eigen::Vector3f centre(static_cast<float>(std::get<0>(key)), static_cast<float>(std::get<1>(key)),
                                 static_cast<float>(std::get<2>(key)));
    const float d2 = (points[i] - (centre.array() + 0.5F).matrix() * leaf).squaredNorm();
    auto [it, inserted] = best.try_emplace(key, d2, i);
    if (!inserted && d2 < it->second.first) it->second = {d2, i};
  }
  std::vector<std::uint32_t> kept;
  for (const auto& [key, v] : best) kept.push_back(v.second);
  std::sort(kept.begin(), kept.end());
  return kept;
}

TEST(VoxelFilter, ReusedAcrossScansOfChangingSizeMatchesTheDefinition) {
  // One filter for a large scan (its table grows several times), a small one (the big table is
  // only partly cleared), then a large one again: each result is the brute-force definition's.
  std::mt19937_64 rng(42);
  VoxelFilter filter;
  std::vector<std::uint32_t> kept;
  // (extent 2 m: 512 voxels for thousands of points, the sorted path; 20 m: mostly one point per
  // voxel, the flagged path.)
  for (const auto& [n, extent] : {std::pair<std::size_t, float>{20000U, 20.0F}, {300U, 20.0F}, {20000U, 2.0F},
                                  {0U, 20.0F}, {5000U, 2.0F}, {5000U, 20.0F}}) {
    const std::vector<Eigen::Vector3f> points = RandomCloud(rng, n, extent);
    filter.Downsample(points, 0.5F, &kept);
    const std::vector<std::uint32_t> expected = Reference(points, 0.5F);
    EXPECT_EQ(kept, expected) << n << " points";
    if (n > 1000 && extent < 5.0F) {
      EXPECT_LE(kept.size(), 512U);  // the voxels really merge points
    }
  }
}

// One filter per VoxelPart, each offered only its part's voxels among all the cells, marks the
// same winners as one filter over everything (the engine's threads split the filter this way).
TEST(VoxelFilter, PartsByVoxelMarkTheWholeFiltersWinners) {
  std::mt19937_64 rng(5);
  std::vector<Eigen::Vector3f> points = RandomCloud(rng, 30000, 6.0F);
  points[17] = Eigen::Vector3f(std::numeric_limits<float>::quiet_NaN(), 0.0F, 0.0F);
  points[18] = points[19];  // an exact tie: the lower index wins
  const std::vector<std::uint32_t> expected = VoxelDownsample(points, 0.4F);
  std::vector<VoxelCell> cells;
  for (const Eigen::Vector3f& p : points) cells.push_back(VoxelCellOf(p, 0.4F));
  EXPECT_EQ(cells[17].key, kNoVoxel);
  for (std::size_t parts : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}}) {
    std::vector<std::uint8_t> flags(points.size(), 0);
    std::vector<std::size_t> voxels_per_part;
    for (std::size_t part = 0; part < parts; ++part) {
      VoxelFilter filter;
      filter.Start();
      // Offered in two ranges, as the engine offers each thread's range of the scan in turn.
      filter.OfferCells(cells, 0, 12345, part, parts);
      filter.OfferCells(cells, 12345, cells.size(), part, parts);
      filter.MarkWinners(&flags);
      voxels_per_part.push_back(filter.voxels());
    }
    std::vector<std::uint32_t> kept;
    for (std::uint32_t i = 0; i < flags.size(); ++i) {
      if (flags[i] != 0) kept.push_back(i);
    }
    EXPECT_EQ(kept, expected) << parts << " parts";
    for (std::size_t v : voxels_per_part) {
      EXPECT_GT(v, expected.size() / parts / 2) << parts << " parts";  // roughly balanced
    }
  }
}

}  // namespace
}  // namespace sextant::preprocess
