// The local map cube keeps the map bounded while the sensor travels (issue #9, memory flatness):
// a sensor driving 4 km in a straight line, inserting a ring of ground and wall points within
// det_range at every step, with the cube's box deletes applied as the engine applies them. The
// map's own storage (MemoryUsage) must stay flat over that drive too: the points deleted behind
// the cube have to give their storage back (the ikd-Tree's pool compaction, iVox's blocks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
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

bool Inside(const map::MapPoint& p, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  return p.x >= min.x() && p.x <= max.x() && p.y >= min.y() && p.y <= max.y() && p.z >= min.z() && p.z <= max.z();
}

// Largest value of `v` over [from, to).
double PeakOf(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return *std::max_element(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to));
}

struct DriveTrace {
  std::vector<double> valid;   // map points after each step
  std::vector<double> bytes;   // MemoryUsage after each step
  double inserted = 0.0;       // points the scans offered in total
  int cube_moves = 0;          // box deletes the cube issued
  Eigen::Vector3d cube_min = Eigen::Vector3d::Zero();  // the cube at the end of the drive
  Eigen::Vector3d cube_max = Eigen::Vector3d::Zero();
  std::vector<map::MapEntry> final_points;  // the map at the end of the drive
};

// A 4 km straight drive on `config`'s map: 200 steps of 20 m, each applying the cube's box
// deletes and then inserting the scan around the sensor, as the engine does.
DriveTrace Drive(const map::MapConfig& config, double det_range) {
  auto made = map::MakePointMap(config);
  EXPECT_TRUE(made) << made.status().ToString();
  DriveTrace trace;
  if (!made) return trace;
  map::PointMap& map = **made;
  LocalMapCube cube(static_cast<double>(config.cube_side_length), det_range);
  for (int step = 0; step < 200; ++step) {
    const double x = 20.0 * step;
    const std::vector<map::Box> deletes = cube.Update(Eigen::Vector3d(x, 0.0, 0.0));
    trace.cube_moves += static_cast<int>(deletes.size());
    for (const map::Box& box : deletes) map.DeleteBox(box);
    const std::vector<map::MapPoint> scan = ScanAround(x, det_range);
    map.InsertDownsampled(scan.data(), scan.size(), config.filter_size_map);
    map.Sync();  // a parallel rebuild lands before the sample: the trace does not depend on timing
    trace.inserted += static_cast<double>(scan.size());
    trace.valid.push_back(static_cast<double>(map.ValidSize()));
    trace.bytes.push_back(static_cast<double>(map.MemoryUsage()));
  }
  trace.cube_min = cube.min();
  trace.cube_max = cube.max();
  map.Flatten(trace.final_points);
  return trace;
}

struct StorageCase {
  const char* name;
  map::MapType type;
  map::RebuildMode rebuild;
};

void PrintTo(const StorageCase& c, std::ostream* os) { *os << c.name; }

class LocalMapStorage : public ::testing::TestWithParam<StorageCase> {};

// Flat ±10 % (the gate, on the map's own bytes): the peak of the last quarter of the drive
// against the peak of the second quarter (both well after the cube first moved). Storage that
// deletes never returned would grow with the distance driven: by the last quarter the scans have
// offered several cubes' worth of points (an ikd-Tree that never rebuilds, so never frees the
// nodes the cube deleted, goes from 4.0 to 7.6 MB here and fails).
TEST_P(LocalMapStorage, MapBytesStayFlatWhileTheCubeMoves) {
  map::MapConfig config;
  config.type = GetParam().type;
  config.ikd.rebuild_mode = GetParam().rebuild;
  config.cube_side_length = 200.0F;
  const DriveTrace trace = Drive(config, 40.0);
  ASSERT_EQ(trace.bytes.size(), 200U);
  const double early = PeakOf(trace.bytes, 50, 100);
  const double late = PeakOf(trace.bytes, 150, 200);
  EXPECT_LE(late, 1.1 * early) << "map bytes peak " << early << " -> " << late;
  EXPECT_GE(late, 0.9 * early) << "map bytes peak " << early << " -> " << late;
  EXPECT_GT(trace.inserted, 4.0 * PeakOf(trace.valid, 150, 200));  // the drive offered far more than one cube
}

INSTANTIATE_TEST_SUITE_P(
    Maps, LocalMapStorage,
    ::testing::Values(StorageCase{"IkdParallel", map::MapType::kIkdTree, map::RebuildMode::kParallel},
                      StorageCase{"IVox", map::MapType::kIVox, map::RebuildMode::kParallel}),
    [](const ::testing::TestParamInfo<StorageCase>& p) { return std::string(p.param.name); });

TEST(LocalMapCube, KeepsTheMapInsideTheCubeAndItsSizeFlatOverALongDrive) {
  const double side = 200.0;
  const double det_range = 40.0;  // every scan point is within this of the sensor
  map::MapConfig config;
  config.cube_side_length = static_cast<float>(side);
  const DriveTrace trace = Drive(config, det_range);
  ASSERT_EQ(trace.valid.size(), 200U);
  EXPECT_GE(trace.cube_moves, 20);  // the cube followed the sensor
  ASSERT_EQ(static_cast<double>(trace.final_points.size()), trace.valid.back());
  for (const map::MapEntry& e : trace.final_points) {
    ASSERT_TRUE(Inside(e.p, trace.cube_min, trace.cube_max)) << e.p.x << " " << e.p.y << " " << e.p.z;
  }
  // Flat: the size is a sawtooth (it grows until the cube moves, then drops by the slab left
  // behind); its peaks and troughs in the last quarter of the drive match those of the second
  // quarter within ±10 %, and it never exceeds what one cube of this corridor holds.
  const auto range = [&trace](std::size_t from, std::size_t to) {
    const auto first = trace.valid.begin() + static_cast<std::ptrdiff_t>(from);
    const auto last = trace.valid.begin() + static_cast<std::ptrdiff_t>(to);
    return std::pair<double, double>(*std::min_element(first, last), *std::max_element(first, last));
  };
  const auto early = range(50, 100);
  const auto late = range(150, 200);
  EXPECT_NEAR(late.first, early.first, 0.1 * early.first);
  EXPECT_NEAR(late.second, early.second, 0.1 * early.second);
  const double per_metre = 15.0 / 0.5;  // 15 lines of points, one per 0.5 m cube along x
  EXPECT_LE(trace.valid.back(), per_metre * side);
  EXPECT_GT(trace.valid.back(), per_metre * 2.0 * det_range);  // more than one scan's worth
}

}  // namespace
}  // namespace sextant::estimator
