// The local map cube keeps the map bounded while the sensor travels (issue #9, memory flatness):
// a sensor driving 4 km in a straight line, inserting a ring of ground and wall points within
// det_range at every step, with the cube's box deletes applied as the engine applies them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "estimator/local_map.hpp"
#include "map/map_config.hpp"
#include "map/point_map.hpp"

namespace sextant::estimator {
namespace {

// A deterministic "scan" at `x`: points on the ground and on two walls, up to `range` away.
std::vector<map::MapPoint> ScanAround(double x, double range) {
  std::vector<map::MapPoint> points;
  for (int i = 0; i < 200; ++i) {
    const double along = -range + 2.0 * range * (i + 0.5) / 200.0;  // 0.4 m apart: one per 0.5 m cube
    for (int j = 0; j < 5; ++j) {
      const auto px = static_cast<float>(x + along);
      points.push_back({px, static_cast<float>(-8.0 + 4.0 * j), -1.5F});  // ground
      points.push_back({px, 10.0F, static_cast<float>(-1.0 + 1.0 * j)});   // walls
      points.push_back({px, -10.0F, static_cast<float>(-1.0 + 1.0 * j)});
    }
  }
  return points;
}

bool Inside(const map::MapPoint& p, const LocalMapCube& cube) {
  return p.x >= cube.min().x() && p.x <= cube.max().x() && p.y >= cube.min().y() && p.y <= cube.max().y() &&
         p.z >= cube.min().z() && p.z <= cube.max().z();
}

TEST(LocalMapCube, KeepsTheMapInsideTheCubeAndItsSizeFlatOverALongDrive) {
  const double side = 200.0;
  const double det_range = 40.0;  // every scan point is within this of the sensor
  map::MapConfig config;
  config.cube_side_length = static_cast<float>(side);
  auto made = map::MakePointMap(config);
  ASSERT_TRUE(made) << made.status().ToString();
  map::PointMap& map = **made;
  LocalMapCube cube(side, det_range);
  std::vector<std::size_t> sizes;
  int moves = 0;
  for (int step = 0; step < 200; ++step) {  // 20 m per step: 4 km
    const double x = 20.0 * step;
    const std::vector<map::Box> deletes = cube.Update(Eigen::Vector3d(x, 0.0, 0.0));
    moves += static_cast<int>(deletes.size());
    for (const map::Box& box : deletes) map.DeleteBox(box);
    const std::vector<map::MapPoint> scan = ScanAround(x, det_range);
    map.InsertDownsampled(scan.data(), scan.size(), 0.5F);
    sizes.push_back(map.ValidSize());
  }
  EXPECT_GE(moves, 20);  // the cube followed the sensor
  std::vector<map::MapEntry> all;
  map.Flatten(all);
  ASSERT_EQ(all.size(), map.ValidSize());
  for (const map::MapEntry& e : all) ASSERT_TRUE(Inside(e.p, cube)) << e.p.x << " " << e.p.y << " " << e.p.z;
  // Flat: the size is a sawtooth (it grows until the cube moves, then drops by the slab left
  // behind); its peaks and troughs in the last quarter of the drive match those of the second
  // quarter within ±10 %, and it never exceeds what one cube of this corridor holds.
  const auto range = [&sizes](std::size_t from, std::size_t to) {
    std::size_t lo = sizes[from];
    std::size_t hi = sizes[from];
    for (std::size_t i = from; i < to; ++i) {
      lo = std::min(lo, sizes[i]);
      hi = std::max(hi, sizes[i]);
    }
    return std::pair<double, double>(static_cast<double>(lo), static_cast<double>(hi));
  };
  const auto early = range(50, 100);
  const auto late = range(150, 200);
  EXPECT_NEAR(late.first, early.first, 0.1 * early.first);
  EXPECT_NEAR(late.second, early.second, 0.1 * early.second);
  const double per_metre = 15.0 / 0.5;  // 15 lines of points, one per 0.5 m cube along x
  EXPECT_LE(static_cast<double>(sizes.back()), per_metre * side);
  EXPECT_GT(static_cast<double>(sizes.back()), per_metre * 2.0 * det_range);  // more than one scan's worth
}

}  // namespace
}  // namespace sextant::estimator
