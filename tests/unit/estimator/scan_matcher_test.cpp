// ScanMatcher (issue #9, the update's matching): its batch is a function of the points, the map
// and the iterate only: not of the thread count, and not of what earlier iterates left behind in
// the matcher's reused per-point buffers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <memory>
#include <random>
#include <vector>

#include "estimator/scan_matcher.hpp"
#include "map/map_config.hpp"

namespace sextant::estimator {
namespace {

// Floor and four walls of a 10 m x 8 m room, sampled every 0.2 m with 1 cm of noise.
std::vector<map::MapPoint> Room(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> noise(-0.01F, 0.01F);  // test data only: any draw will do
  std::vector<map::MapPoint> points;
  for (float a = -5.0F; a <= 5.0F; a += 0.2F) {
    for (float b = -4.0F; b <= 4.0F; b += 0.2F) points.push_back({a, b, -1.5F + noise(rng)});
    for (float h = -1.5F; h <= 1.5F; h += 0.2F) {
      points.push_back({a, -4.0F + noise(rng), h});
      points.push_back({a, 4.0F + noise(rng), h});
    }
  }
  for (float b = -4.0F; b <= 4.0F; b += 0.2F) {
    for (float h = -1.5F; h <= 1.5F; h += 0.2F) {
      points.push_back({-5.0F + noise(rng), b, h});
      points.push_back({5.0F + noise(rng), b, h});
    }
  }
  return points;
}

struct Fixture {
  std::unique_ptr<map::PointMap> map;
  std::vector<Eigen::Vector3d> scan;
};

Fixture MakeFixture() {
  std::mt19937_64 rng(11);
  Fixture f;
  map::MapConfig config;
  auto made = map::MakePointMap(config);
  EXPECT_TRUE(made) << made.status().ToString();
  f.map = std::move(*made);
  const std::vector<map::MapPoint> room = Room(rng);
  f.map->Insert(room.data(), room.size());
  for (const map::MapPoint& p : Room(rng)) f.scan.emplace_back(p.x + 0.03, p.y - 0.02, p.z + 0.01);
  return f;
}

NavState Moved(double dx, double yaw) {
  NavState x;
  x.position = Eigen::Vector3d(dx, 0.0, 0.0);
  x.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return x;
}

void ExpectSameBatch(const MeasurementBatch& a, const MeasurementBatch& b, const char* what) {
  ASSERT_EQ(a.z.size(), b.z.size()) << what;
  ASSERT_EQ(a.h.rows(), b.h.rows()) << what;
  ASSERT_EQ(a.variance.size(), b.variance.size()) << what;
  EXPECT_TRUE((a.z.array() == b.z.array()).all()) << what;
  EXPECT_TRUE((a.h.array() == b.h.array()).all()) << what;
  EXPECT_TRUE((a.variance.array() == b.variance.array()).all()) << what;
  EXPECT_EQ(a.stable, b.stable) << what;
}

// A matcher that matched at another iterate first gives, at the second iterate, the batch of a
// fresh matcher (every point searched again: reassociate_distance 0). The first iterate is far
// enough off that its batch has other rows, so a stale per-point result would show.
TEST(ScanMatcher, ReusedMatcherGivesTheBatchOfAFreshOne) {
  const Fixture f = MakeFixture();
  ScanMatcherOptions options;
  const NavState first = Moved(0.6, 0.08);
  const NavState second = Moved(0.02, 0.005);
  ScanMatcher reused(f.scan, *f.map, options);
  const MeasurementBatch at_first = reused.Match(first);
  const MeasurementBatch again = reused.Match(second);
  const MeasurementBatch fresh = ScanMatcher(f.scan, *f.map, options).Match(second);
  ASSERT_GT(fresh.z.size(), 1000);
  EXPECT_NE(at_first.z.size(), fresh.z.size());
  ExpectSameBatch(again, fresh, "second iterate");
  EXPECT_EQ(reused.searches(), 2 * f.scan.size());
}

// 1, 2 and 3 threads: the same batch bit for bit (chunks of the point order, rows in point order).
TEST(ScanMatcher, ThreadCountDoesNotChangeTheBatch) {
  const Fixture f = MakeFixture();
  const NavState x = Moved(0.05, 0.01);
  ScanMatcherOptions options;
  options.threads = 1;
  const MeasurementBatch one = ScanMatcher(f.scan, *f.map, options).Match(x);
  ASSERT_GT(one.z.size(), 1000);
  for (const int threads : {2, 3}) {
    options.threads = threads;
    ScanMatcher matcher(f.scan, *f.map, options);
    const MeasurementBatch first = matcher.Match(x);
    ExpectSameBatch(first, one, "threads");
    ExpectSameBatch(matcher.Match(x), one, "threads, second call");
  }
}

}  // namespace
}  // namespace sextant::estimator
