// DropCoveredPoints (issue #9, map stage): the points it removes before InsertDownsampled are
// exactly those the map would have dropped, so the map ends up the same point for point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "estimator/map_insert.hpp"
#include "estimator/scan_matcher.hpp"
#include "map/map_config.hpp"
#include "map/map_geometry.hpp"

namespace sextant::estimator {
namespace {

constexpr float kRes = 0.5F;

std::unique_ptr<map::PointMap> MakeMap(map::MapType type) {
  map::MapConfig config;
  config.type = type;
  auto made = map::MakePointMap(config);
  EXPECT_TRUE(made) << made.status().ToString();
  return made ? std::move(*made) : nullptr;
}

NearbyMapPoints Nearby(std::initializer_list<map::MapPoint> points) {
  NearbyMapPoints n;
  for (const map::MapPoint& p : points) n.points[n.count++] = p;
  return n;
}

TEST(MapSkip, DropsOnlyPointsWhoseCubeHoldsABetterUndeletedPoint) {
  // Cube (0,0,0) has its centre at (0.25, 0.25, 0.25).
  const map::MapPoint stored{0.26F, 0.25F, 0.25F};
  std::vector<map::MapPoint> world = {
      {0.40F, 0.25F, 0.25F},  // same cube, farther from the centre: dropped
      {0.26F, 0.25F, 0.25F},  // same cube, equally far (the stored, older point wins): dropped
      {0.25F, 0.25F, 0.25F},  // same cube, nearer the centre: kept
      {0.55F, 0.25F, 0.25F},  // the neighbour is in another cube: kept
      {0.45F, 0.25F, 0.25F},  // no neighbours found: kept
  };
  const std::vector<NearbyMapPoints> nearby = {Nearby({stored}), Nearby({stored}), Nearby({stored}),
                                               Nearby({stored}), Nearby({})};
  std::vector<map::MapPoint> out = world;
  EXPECT_EQ(DropCoveredPoints(&out, nearby, kRes, {}), 2U);
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(out[0].x, 0.25F);  // order kept
  EXPECT_EQ(out[1].x, 0.55F);
  EXPECT_EQ(out[2].x, 0.45F);
  // A box delete that removes the stored point: nothing is covered any more.
  out = world;
  const map::Box box{{0.2F, 0.2F, 0.2F}, {0.3F, 0.3F, 0.3F}};
  EXPECT_EQ(DropCoveredPoints(&out, nearby, kRes, {box}), 0U);
  // Mismatched sizes (no update ran): nothing dropped.
  out = world;
  EXPECT_EQ(DropCoveredPoints(&out, {}, kRes, {}), 0U);
  EXPECT_EQ(out.size(), world.size());
}

// Random clustered points, so that cubes receive several points per scan and across scans.
std::vector<map::MapPoint> RandomScan(std::mt19937_64& rng, std::size_t n) {
  std::vector<map::MapPoint> out(n);
  auto unit = [&rng] { return static_cast<float>(static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  for (map::MapPoint& p : out) p = {4.0F * unit(), 4.0F * unit(), 1.5F * unit()};
  return out;
}

// Feeds two maps the same scans, one with and one without the skip, and compares them.
void CheckSameMap(map::MapType type) {
  auto plain = MakeMap(type);
  auto skipped = MakeMap(type);
  ASSERT_NE(plain, nullptr);
  ASSERT_NE(skipped, nullptr);
  ASSERT_TRUE(plain->KeepsNearestToCubeCentre());  // the engine takes the skip only then
  std::mt19937_64 rng(12345);
  std::size_t dropped = 0;
  std::vector<map::Neighbor> found;
  for (int scan = 0; scan < 12; ++scan) {
    std::vector<map::MapPoint> world = RandomScan(rng, 800);
    std::vector<NearbyMapPoints> nearby(world.size());
    for (std::size_t i = 0; i < world.size(); ++i) {
      skipped->Knn(world[i], NearbyMapPoints::kCapacity, 2.0F, found);
      for (const map::Neighbor& n : found) nearby[i].points[nearby[i].count++] = n.p;
    }
    // A slab deleted before the insert, as the local map cube does.
    const float x0 = 0.3F * static_cast<float>(scan % 5);
    const std::vector<map::Box> deleted = {{{x0, -1.0F, -1.0F}, {x0 + 0.7F, 5.0F, 5.0F}}};
    for (const map::Box& b : deleted) {
      plain->DeleteBox(b);
      skipped->DeleteBox(b);
    }
    plain->InsertDownsampled(world.data(), world.size(), kRes);
    dropped += DropCoveredPoints(&world, nearby, kRes, deleted);
    skipped->InsertDownsampled(world.data(), world.size(), kRes);
    std::vector<map::MapEntry> a;
    std::vector<map::MapEntry> b;
    plain->Flatten(a);
    skipped->Flatten(b);
    ASSERT_EQ(a.size(), b.size()) << "scan " << scan;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].p.x, b[i].p.x) << "scan " << scan << " point " << i;
      ASSERT_EQ(a[i].p.y, b[i].p.y) << "scan " << scan << " point " << i;
      ASSERT_EQ(a[i].p.z, b[i].p.z) << "scan " << scan << " point " << i;
    }
  }
  EXPECT_GT(dropped, 1000U);  // the skip did remove points (the map saturates: 4 x 4 x 1.5 m)
}

TEST(MapSkip, IkdTreeEndsUpTheSame) { CheckSameMap(map::MapType::kIkdTree); }
TEST(MapSkip, BruteForceMapEndsUpTheSame) { CheckSameMap(map::MapType::kBruteForce); }

TEST(MapSkip, TheIVoxDoesNotTakeTheSkip) {
  // Its voxels are ranked by last use: a dropped insert would change which voxel is evicted.
  auto ivox = MakeMap(map::MapType::kIVox);
  ASSERT_NE(ivox, nullptr);
  EXPECT_FALSE(ivox->KeepsNearestToCubeCentre());
}

// The matcher copies the nearby map points only when asked (the iVox's matcher does not).
TEST(MapSkip, MatcherKeepsNearbyPointsOnlyWhenAsked) {
  auto map = MakeMap(map::MapType::kIkdTree);
  ASSERT_NE(map, nullptr);
  std::mt19937_64 rng(7);
  const std::vector<map::MapPoint> stored = RandomScan(rng, 2000);
  map->Insert(stored.data(), stored.size());
  std::vector<Eigen::Vector3d> points;
  for (const map::MapPoint& p : RandomScan(rng, 50)) points.emplace_back(p.x, p.y, p.z);
  for (const bool keep : {false, true}) {
    ScanMatcherOptions options;
    options.keep_nearby = keep;
    ScanMatcher matcher(points, *map, options);
    matcher.Match(NavState());
    const std::vector<NearbyMapPoints> nearby = matcher.TakeNearby();
    if (!keep) {
      EXPECT_TRUE(nearby.empty());
      continue;
    }
    ASSERT_EQ(nearby.size(), points.size());
    std::vector<map::Neighbor> found;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const map::MapPoint q{static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                            static_cast<float>(points[i].z())};
      map->Knn(q, NearbyMapPoints::kCapacity, options.max_neighbor_distance, found);
      ASSERT_EQ(nearby[i].count, found.size()) << i;
      for (std::size_t k = 0; k < found.size(); ++k) EXPECT_EQ(nearby[i].points[k].x, found[k].p.x) << i;
    }
  }
}


// The matcher's hints (issue #9, map stage): wherever a hint says it covers a cube, every map point
// of that cube is in its list. Default search, a short max distance (the bound is max_dist²) and a
// stability window wider than the list (the bound is the last listed distance).
TEST(MapSkip, MatcherHintsListEveryMapPointOfTheCubesTheyCover) {
  auto map = MakeMap(map::MapType::kIkdTree);
  ASSERT_NE(map, nullptr);
  std::mt19937_64 rng(11);
  const std::vector<map::MapPoint> stored = RandomScan(rng, 3000);
  map->InsertDownsampled(stored.data(), stored.size(), kRes);  // one point per cube, as the engine's map
  std::vector<Eigen::Vector3d> points;
  for (const map::MapPoint& p : RandomScan(rng, 200)) points.emplace_back(p.x, p.y, p.z);
  for (int variant = 0; variant < 3; ++variant) {
    ScanMatcherOptions options;
    options.keep_nearby = true;
    if (variant == 1) options.max_neighbor_distance = 0.6F;
    if (variant == 2) {
      options.stability.enabled = true;
      options.stability.window_min = 12;  // wider than the list: cut at its 5th entry
    }
    ScanMatcher matcher(points, *map, options);
    matcher.Match(NavState());
    const std::vector<NearbyMapPoints> nearby = matcher.TakeNearby();
    ASSERT_EQ(nearby.size(), points.size());
    std::size_t covered = 0;
    std::vector<map::MapEntry> in_box;
    for (const NearbyMapPoints& h : nearby) {
      const map::CubeKey c = map::CubeOf(h.query, kRes);
      for (std::int64_t dx = -2; dx <= 2; ++dx) {
        for (std::int64_t dy = -2; dy <= 2; ++dy) {
          for (std::int64_t dz = -2; dz <= 2; ++dz) {
            const map::CubeKey cube{c.x + dx, c.y + dy, c.z + dz};
            if (!map::HintCoversCube(h, cube, kRes)) continue;
            ++covered;
            map->BoxSearch(map::CubeSearchBox(cube, kRes), in_box);
            for (const map::MapEntry& e : in_box) {
              if (!(map::CubeOf(e.p, kRes) == cube)) continue;
              const bool listed = std::find(h.ids.begin(), h.ids.begin() + static_cast<std::ptrdiff_t>(h.count), e.id) !=
                                  h.ids.begin() + static_cast<std::ptrdiff_t>(h.count);
              ASSERT_TRUE(listed) << "variant " << variant << " id " << e.id;
            }
          }
        }
      }
    }
    EXPECT_GT(covered, points.size() / 20) << "variant " << variant;
  }
}

}  // namespace
}  // namespace sextant::estimator
