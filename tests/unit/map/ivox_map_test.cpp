// iVox specifics: LRU budget, voxel caps, memory, and the measured recall of its approximate Knn.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <vector>

#include "map/brute_force_map.hpp"
#include "map/ikd_tree.hpp"
#include "map/ivox_map.hpp"
#include "map_test_support.hpp"

namespace sextant::map {
namespace {

using testing::Rng;

TEST(IVoxMap, LruEvictsTheLeastRecentlyInsertedVoxel) {
  IVoxConfig c;
  c.resolution = 1.0F;
  c.capacity = 3;
  IVoxMap map(c);
  auto at = [](float x) { return MapPoint{x + 0.5F, 0.5F, 0.5F}; };
  for (float x : {0.0F, 1.0F, 2.0F}) {
    const MapPoint p = at(x);
    map.Insert(&p, 1);
  }
  const MapPoint again = at(0.0F);  // refreshes voxel 0: voxel 1 is now the oldest
  map.Insert(&again, 1);
  const MapPoint fresh = at(3.0F);
  map.Insert(&fresh, 1);
  EXPECT_EQ(map.VoxelCount(), 3U);
  EXPECT_EQ(map.Counters().evicted, 1U);
  std::vector<MapEntry> all;
  map.Flatten(all);
  ASSERT_EQ(all.size(), 4U);
  EXPECT_EQ(all[0].id, 0U);
  EXPECT_EQ(all[1].id, 2U);  // id 1 (voxel 1) was evicted
  EXPECT_EQ(all[2].id, 3U);
  EXPECT_EQ(all[3].id, 4U);
}

TEST(IVoxMap, FullVoxelsDropAndCount) {
  IVoxConfig c;
  c.max_points_per_voxel = 4;
  IVoxMap map(c);
  std::vector<MapPoint> pts(10, MapPoint{0.1F, 0.1F, 0.1F});
  map.Insert(pts.data(), pts.size());
  EXPECT_EQ(map.ValidSize(), 4U);
  EXPECT_EQ(map.Counters().voxel_full_dropped, 6U);
}

TEST(IVoxMap, MemoryIsReturnedWhenVoxelsEmpty) {
  IVoxMap map;
  EXPECT_LT(map.MemoryUsage(), 2048U);
  Rng rng(3);
  const auto pts = testing::UniformCloud(rng, 40000, 5.0F);
  map.InsertDownsampled(pts.data(), pts.size(), 0.25F);
  const std::size_t full = map.MemoryUsage();
  const std::size_t n = map.ValidSize();
  map.DeleteBox({{-6, -6, -6}, {4, 6, 6}});
  const std::size_t after = map.MemoryUsage();
  std::printf("[ info ] iVox: %zu points, %.1f B/point; after 90%% delete %zu -> %zu bytes\n", n,
              static_cast<double>(full) / static_cast<double>(n), full, after);
  EXPECT_LT(after, full / 2);  // voxel slots and hash buckets stay; point storage goes
}

// A voxel's points live in a pooled block of the smallest power-of-two size that holds them: a
// voxel grown to 100 points and shrunk point by point (moving between block classes both ways)
// must hold exactly the expected points after every step, and give its blocks back at the end.
TEST(IVoxMap, VoxelGrowsAndShrinksThroughBlockClasses) {
  IVoxConfig c;
  c.resolution = 1.0F;
  c.max_points_per_voxel = 1000;
  IVoxMap map(c);
  BruteForceMap ref;
  Rng rng(31);
  std::vector<MapPoint> pts;
  for (int i = 0; i < 100; ++i) {
    pts.push_back({testing::Uniform(rng, 0.01F, 0.99F), testing::Uniform(rng, 0.01F, 0.99F), 0.5F});
  }
  std::vector<MapEntry> got;
  std::vector<MapEntry> want;
  for (const MapPoint& p : pts) {
    map.Insert(&p, 1);
    ref.Insert(&p, 1);
    map.Flatten(got);
    ref.Flatten(want);
    ASSERT_TRUE(testing::SameEntries(got, want)) << got.size() << " points";
  }
  EXPECT_EQ(map.VoxelCount(), 1U);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const MapPoint& victim = pts[(i * 37) % pts.size()];  // 37 is coprime with 100: each once
    EXPECT_EQ(map.DeletePoints(&victim, 1), 1U);
    ref.DeletePoints(&victim, 1);
    map.Flatten(got);
    ref.Flatten(want);
    ASSERT_TRUE(testing::SameEntries(got, want)) << got.size() << " points";
    std::vector<Neighbor> nn;
    std::vector<Neighbor> nn_ref;
    map.Knn({0.5F, 0.5F, 0.5F}, 5, 1.0F, nn);
    ref.Knn({0.5F, 0.5F, 0.5F}, 5, 1.0F, nn_ref);
    ASSERT_TRUE(testing::SameNeighbors(nn, nn_ref));
  }
  EXPECT_EQ(map.VoxelCount(), 0U);
  EXPECT_EQ(map.ValidSize(), 0U);
}

// Once freed voxel slots outnumber the live ones the map is compacted into fresh storage (slots
// renumbered, hash buckets and LRU links remapped). The LRU order must survive it exactly.
TEST(IVoxMap, CompactionKeepsTheLruOrderAndGivesMemoryBack) {
  IVoxConfig c;
  c.resolution = 1.0F;
  c.capacity = 3000;
  IVoxMap map(c);
  auto at = [](int x, int y, float dx) {
    return MapPoint{static_cast<float>(x) + dx, static_cast<float>(y) + 0.5F, 0.5F};
  };
  for (int x = 0; x < 3000; ++x) {
    const MapPoint p = at(x, 0, 0.5F);
    map.Insert(&p, 1);
  }
  for (int x = 0; x < 1000; x += 2) {  // LRU, oldest first: odd x < 1000, 1000..2999, even x < 1000
    const MapPoint p = at(x, 0, 0.25F);
    map.Insert(&p, 1);
  }
  const std::size_t full = map.MemoryUsage();
  EXPECT_EQ(map.DeleteBox({{1200.0F, -1.0F, -1.0F}, {4000.0F, 1.0F, 1.0F}}), 1800U);
  const std::size_t after = map.MemoryUsage();
  EXPECT_LT(after, full) << "1800 freed slots outnumber 1200 live ones: compacted";
  for (int x = 0; x < 2500; ++x) {  // 3700 voxels: the 700 oldest go
    const MapPoint p = at(x, 10, 0.5F);
    map.Insert(&p, 1);
  }
  EXPECT_EQ(map.VoxelCount(), 3000U);
  EXPECT_EQ(map.Counters().evicted, 700U);  // odd x < 1000 (500 points) and 1000..1199 (200)
  std::vector<MapEntry> old_points;
  map.BoxSearch({{-1.0F, -1.0F, -1.0F}, {4000.0F, 1.0F, 1.0F}}, old_points);
  ASSERT_EQ(old_points.size(), 1000U);
  for (const MapEntry& e : old_points) {
    const int x = static_cast<int>(e.p.x);
    EXPECT_TRUE(x < 1000 && x % 2 == 0) << "voxel " << x << " should have been evicted";
  }
  std::printf("[ info ] iVox compaction: %zu -> %zu bytes\n", full, after);
}

// Beyond 2^61 voxel sides the cube index clamps, so one clamped voxel may span a huge range: box
// search and box delete (which scan voxel slots for big boxes) must still find every point.
TEST(IVoxMap, FarPointsInClampedVoxelsAreFoundAndDeleted) {
  IVoxMap map;
  BruteForceMap ref;
  const std::vector<MapPoint> pts{{1e20F, 0, 0}, {3e38F, 0, 0}, {1e30F, 1e30F, -1e30F}, {0, 0, 0},
                                  {2e20F, 0, 0}, {-3e38F, 5, 5}};
  map.Insert(pts.data(), pts.size());
  ref.Insert(pts.data(), pts.size());
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const Box right{{5e37F, -1, -1}, {kInf, 1, 1}};
  std::vector<MapEntry> got;
  std::vector<MapEntry> want;
  map.BoxSearch(right, got);
  ref.BoxSearch(right, want);
  EXPECT_TRUE(testing::SameEntries(got, want));
  EXPECT_EQ(got.size(), 1U);
  const Box big{{1.5e20F, -kInf, -kInf}, {kInf, kInf, kInf}};
  EXPECT_EQ(map.DeleteBox(big), ref.DeleteBox(big));
  map.Flatten(got);
  ref.Flatten(want);
  EXPECT_TRUE(testing::SameEntries(got, want));
  EXPECT_EQ(got.size(), 3U);
}

// The documented approximation: Knn only sees the neighbour shell. Measured against exact kNN on
// a structured cloud (planes, a line, a cluster) downsampled at the grid resolution, as the engine uses it.
TEST(IVoxMap, RecallAgainstExactKnnIsMeasured) {
  Rng rng(21);
  const auto cloud = testing::StructuredCloud(rng, 60000, 20.0F);
  IkdTree exact;  // exact kNN (the shared suite checks it against brute force)
  exact.InsertDownsampled(cloud.data(), cloud.size(), 0.5F);
  const auto queries = testing::StructuredCloud(rng, 300, 20.0F);
  double recall[4] = {0, 0, 0, 0};
  const IVoxNearby shells[] = {IVoxNearby::kCenter, IVoxNearby::kNearby6, IVoxNearby::kNearby18,
                               IVoxNearby::kNearby26};
  std::vector<Neighbor> want;
  std::vector<Neighbor> got;
  for (int s = 0; s < 4; ++s) {
    IVoxConfig c;
    c.nearby = shells[s];
    IVoxMap map(c);
    map.InsertDownsampled(cloud.data(), cloud.size(), 0.5F);
    ASSERT_EQ(map.ValidSize(), exact.ValidSize());
    std::size_t found = 0;
    std::size_t total = 0;
    for (const MapPoint& q : queries) {
      exact.Knn(q, 5, 1.0F, want);  // FAST-LIO's plane fit accepts neighbours up to ~1 m
      map.Knn(q, 5, 1.0F, got);
      for (const Neighbor& w : want) {
        for (const Neighbor& g : got) found += (g.id == w.id) ? 1U : 0U;
      }
      total += want.size();
      if (shells[s] == IVoxNearby::kNearby26) {
        exact.Knn(q, 5, 0.5F, want);  // within one voxel side the 26-shell is exact
        map.Knn(q, 5, 0.5F, got);
        ASSERT_TRUE(testing::SameNeighbors(got, want));
      }
    }
    recall[s] = static_cast<double>(found) / static_cast<double>(total);
    std::printf("[ info ] iVox recall of exact 5-NN (max 1 m, 0.5 m grid), shell %d: %.4f\n",
                static_cast<int>(shells[s]), recall[s]);
  }
  EXPECT_LE(recall[0], recall[1]);
  EXPECT_LE(recall[1], recall[2]);
  EXPECT_LE(recall[2], recall[3]);
  EXPECT_GT(recall[2], 0.8);
}

}  // namespace
}  // namespace sextant::map
