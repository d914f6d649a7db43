// The engine's range-image noise filter: dust-like isolated returns leave, surfaces stay, and a
// scan without enough rings is skipped and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "preprocess/cluster_noise_filter.hpp"

namespace sextant::preprocess {
namespace {

constexpr double kPi = 3.14159265358979323846;

Point Beam(int ring, double azimuth_deg, double range) {
  const double elevation = (-15.0 + 2.0 * ring) * kPi / 180.0;
  const double azimuth = azimuth_deg * kPi / 180.0;
  Point p;
  p.x = static_cast<float>(range * std::cos(elevation) * std::cos(azimuth));
  p.y = static_cast<float>(range * std::cos(elevation) * std::sin(azimuth));
  p.z = static_cast<float>(range * std::sin(elevation));
  p.ring = static_cast<std::uint16_t>(ring);
  return p;
}

// A 16-ring sweep of a wall at x = 6 m over ±40° plus `dust` isolated short returns elsewhere.
std::vector<Point> WallWithDust(int dust, std::vector<bool>* is_dust) {
  std::vector<Point> points;
  for (int ring = 0; ring < 16; ++ring) {
    for (double a = -40.0; a <= 40.0; a += 0.2) {
      const double range = 6.0 / (std::cos(a * kPi / 180.0) * std::cos((-15.0 + 2.0 * ring) * kPi / 180.0));
      points.push_back(Beam(ring, a, range));
      is_dust->push_back(false);
    }
  }
  for (int i = 0; i < dust; ++i) {  // behind the sensor, spread over rings and azimuths
    points.push_back(Beam((i * 5) % 16, 120.0 + 4.7 * i, 1.0 + 0.37 * (i % 7)));
    is_dust->push_back(true);
  }
  return points;
}

TEST(ClusterNoiseFilter, DropsIsolatedReturnsKeepsTheWall) {
  std::vector<bool> is_dust;
  std::vector<Point> points = WallWithDust(25, &is_dust);
  std::vector<std::uint32_t> index(points.size());
  for (std::uint32_t i = 0; i < index.size(); ++i) index[i] = i;
  const std::size_t wall = points.size() - 25;
  const ClusterNoiseReport report = DropNoiseClusters(RangeImageConfig{}, &points, &index);
  EXPECT_FALSE(report.skipped);
  EXPECT_EQ(report.noise, 25U);
  ASSERT_EQ(points.size(), index.size());
  EXPECT_EQ(points.size(), wall);
  for (std::uint32_t i : index) EXPECT_FALSE(is_dust[i]) << "dust point " << i << " kept";
}

// ground_weight's use: label only (nothing dropped), with one ground flag per remaining point.
TEST(ClusterNoiseFilter, LabelsGroundWithoutDroppingWhenAsked) {
  std::vector<bool> is_dust;
  std::vector<Point> points = WallWithDust(25, &is_dust);
  const std::size_t wall = points.size() - 25;
  for (int ring = 0; ring < 4; ++ring) {  // flat ground 1 m below the sensor, to its side
    const double elevation = (-15.0 + 2.0 * ring) * kPi / 180.0;
    for (double a = 60.0; a <= 100.0; a += 0.2) points.push_back(Beam(ring, a, -1.0 / std::sin(elevation)));
  }
  const std::size_t ground_points = points.size() - wall - 25;
  std::vector<std::uint32_t> index(points.size());
  for (std::uint32_t i = 0; i < index.size(); ++i) index[i] = i;
  std::vector<std::uint8_t> ground;
  const std::size_t before = points.size();
  const ClusterNoiseReport report = DropNoiseClusters(RangeImageConfig{}, &points, &index, false, &ground);
  EXPECT_EQ(points.size(), before) << "labelling only drops nothing";
  EXPECT_EQ(report.noise, 0U);
  ASSERT_EQ(ground.size(), points.size());
  std::size_t flagged = 0, flagged_ground = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    flagged += ground[i];
    if (ground[i] != 0 && index[i] >= wall + 25) ++flagged_ground;
  }
  EXPECT_EQ(flagged, report.ground);
  EXPECT_GT(flagged_ground, ground_points / 2) << "the ground rows are labelled ground";
  EXPECT_EQ(flagged, flagged_ground) << "no wall or dust point is labelled ground";
  // Dropping as well: the flags stay parallel to the remaining points.
  std::vector<Point> again = WallWithDust(25, &is_dust);
  std::vector<std::uint32_t> again_index(again.size(), 0);
  const ClusterNoiseReport dropped = DropNoiseClusters(RangeImageConfig{}, &again, &again_index, true, &ground);
  EXPECT_EQ(dropped.noise, 25U);
  EXPECT_EQ(ground.size(), again.size());
}

TEST(ClusterNoiseFilter, SkipsScansWithFewRings) {
  std::vector<Point> points;
  for (int ring = 0; ring < 6; ++ring) {  // a Livox Avia numbers its 6 lines 0..5
    for (double a = -30.0; a <= 30.0; a += 1.0) points.push_back(Beam(ring, a, 5.0));
  }
  points.push_back(Beam(2, 150.0, 1.0));  // would be noise in a range image
  std::vector<std::uint32_t> index(points.size(), 0);
  const std::size_t before = points.size();
  const ClusterNoiseReport report = DropNoiseClusters(RangeImageConfig{}, &points, &index);
  EXPECT_TRUE(report.skipped);
  EXPECT_EQ(report.noise, 0U);
  EXPECT_EQ(points.size(), before);
}

}  // namespace
}  // namespace sextant::preprocess
