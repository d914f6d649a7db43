// The overlapped map insert (OdometryConfig::overlap_map_insert, on by default, active with
// threads >= 2): the map insert of scan k runs in the background while scan k+1 is propagated and
// preprocessed. It must not change a bit of any result (poses, covariances, map_points, the map)
// for any thread count; only stage_times differ.
#include <gtest/gtest.h>

#include <vector>

#include "engine_runner.hpp"
#include "sextant/trajectory.hpp"

namespace sextant {
namespace {

using testing::RunOutput;

struct EngineRun {
  RunOutput out;
  std::vector<float> map;  // MapPoints after the last scan
};

EngineRun RunWith(OdometryConfig config, bool overlap, std::size_t scans = testing::Room().scans.size()) {
  config.overlap_map_insert = overlap;
  auto odometry = Odometry::Create(config, Logger::Silent());
  EXPECT_TRUE(odometry) << odometry.status().ToString();
  EngineRun run;
  if (!odometry) return run;
  const std::vector<Scan>& all = testing::Room().scans;
  run.out = testing::RunEngineOn(**odometry, testing::Room().imu, std::vector<Scan>(all.begin(), all.begin() + scans));
  (*odometry)->MapPoints(&run.map);
  return run;
}

std::string Tum(const RunOutput& out) {
  std::vector<Pose> poses;
  for (const ScanResult& r : out.results) poses.push_back(r.state.pose);
  return FormatTumTrajectory(poses);
}

void ExpectSameAsSync(const EngineRun& sync, const EngineRun& async, const char* what) {
  ASSERT_EQ(sync.out.results.size(), async.out.results.size()) << what;
  EXPECT_EQ(Tum(sync.out), Tum(async.out)) << what;  // the whole TUM file, byte for byte
  for (std::size_t i = 0; i < sync.out.results.size(); ++i) {
    const ScanResult& a = sync.out.results[i];
    const ScanResult& b = async.out.results[i];
    EXPECT_EQ(a.state.covariance, b.state.covariance) << what << " scan " << i;
    EXPECT_EQ(a.matches, b.matches) << what << " scan " << i;
    EXPECT_EQ(a.residual_rms, b.residual_rms) << what << " scan " << i;
    EXPECT_EQ(a.map_points, b.map_points) << what << " scan " << i;
    EXPECT_EQ(a.map_bytes, b.map_bytes) << what << " scan " << i;
  }
  EXPECT_EQ(sync.map, async.map) << what;  // the final map, point for point in insertion order
  EXPECT_EQ(sync.out.counters.points_map_skipped, async.out.counters.points_map_skipped) << what;
  EXPECT_EQ(sync.out.counters.scans, async.out.counters.scans) << what;
}

TEST(OverlapMapInsert, IsOnByDefault) { EXPECT_TRUE(OdometryConfig{}.overlap_map_insert); }

TEST(OverlapMapInsert, SameBitsAsTheInlineInsertForAnyThreadCount) {
  const EngineRun sync = RunWith(OdometryConfig{}, false);
  ASSERT_GT(sync.out.results.size(), 50U);
  ASSERT_GT(sync.map.size(), 300U);
  ASSERT_GT(sync.out.counters.points_map_skipped, 0U);  // the skip's nearby points went along too
  for (int threads : {1, 2, 4}) {  // (1 thread: the insert stays inline)
    OdometryConfig config;
    config.threads = threads;
    const EngineRun async = RunWith(config, true);
    ExpectSameAsSync(sync, async, threads == 1 ? "1 thread" : threads == 2 ? "2 threads" : "4 threads");
  }
}

TEST(OverlapMapInsert, SameBitsWithTheIVox) {
  OdometryConfig config;
  config.map_type = "ivox";
  config.threads = 2;
  const EngineRun sync = RunWith(config, false);
  ASSERT_GT(sync.out.results.size(), 50U);
  ExpectSameAsSync(sync, RunWith(config, true), "ivox");
}

// ScanResult::map_points is the map the scan was matched against: the map the engine holds after
// the scans before it, whether the insert overlaps or not.
TEST(OverlapMapInsert, MapPointsCountTheMapTheScanWasMatchedAgainst) {
  OdometryConfig config;
  config.threads = 2;
  const EngineRun full = RunWith(config, true);
  ASSERT_GT(full.out.results.size(), 50U);
  for (std::size_t scans : {std::size_t{30}, std::size_t{55}}) {
    for (bool overlap : {false, true}) {
      const EngineRun part = RunWith(config, overlap, scans);
      const std::size_t done = part.out.results.size();
      ASSERT_GT(done, 0U);
      ASSERT_LT(done, full.out.results.size());
      EXPECT_EQ(full.out.results[done].map_points, part.map.size() / 3) << scans << " scans, overlap " << overlap;
    }
  }
  EXPECT_EQ(full.out.results.front().map_points, 0U);  // the first scan met an empty map
}

}  // namespace
}  // namespace sextant
