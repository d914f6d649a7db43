// The overlapped map insert (estimator::EngineOptions::async_map_insert): the map insert of scan k
// runs in the background while scan k+1 is propagated and preprocessed. It must not change a bit
// of the poses, covariances or the map, for any thread count; only the documented map_points
// meaning (the map before the scan's own insert) differs.
#include <gtest/gtest.h>

#include <vector>

#include "engine_runner.hpp"
#include "estimator/engine_options.hpp"
#include "sextant/trajectory.hpp"

namespace sextant {
namespace {

using testing::RunOutput;

struct EngineRun {
  RunOutput out;
  std::vector<float> map;  // MapPoints after the last scan
};

EngineRun RunWith(const OdometryConfig& config, bool async) {
  estimator::EngineOptions options;
  options.async_map_insert = async;
  auto odometry = estimator::CreateOdometry(config, options, Logger::Silent());
  EXPECT_TRUE(odometry) << odometry.status().ToString();
  EngineRun run;
  if (!odometry) return run;
  run.out = testing::RunEngineOn(**odometry, testing::Room().imu, testing::Room().scans);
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
    // The async map_points is the map the scan was matched against: the sync value one scan back.
    EXPECT_EQ(b.map_points, i == 0 ? 0U : sync.out.results[i - 1].map_points) << what << " scan " << i;
  }
  EXPECT_EQ(sync.map, async.map) << what;  // the final map, point for point in insertion order
  EXPECT_EQ(sync.out.counters.points_map_skipped, async.out.counters.points_map_skipped) << what;
  EXPECT_EQ(sync.out.counters.scans, async.out.counters.scans) << what;
}

TEST(AsyncMapInsert, SameBitsAsTheSynchronousInsertForAnyThreadCount) {
  const EngineRun sync = RunWith(OdometryConfig{}, false);
  ASSERT_GT(sync.out.results.size(), 50U);
  ASSERT_GT(sync.map.size(), 300U);
  ASSERT_GT(sync.out.counters.points_map_skipped, 0U);  // the skip's nearby points went along too
  for (int threads : {1, 2, 4}) {
    OdometryConfig config;
    config.threads = threads;
    const EngineRun async = RunWith(config, true);
    ExpectSameAsSync(sync, async, threads == 1 ? "1 thread" : threads == 2 ? "2 threads" : "4 threads");
  }
}

TEST(AsyncMapInsert, SameBitsWithTheIVox) {
  OdometryConfig config;
  config.map_type = "ivox";
  config.threads = 2;
  const EngineRun sync = RunWith(config, false);
  ASSERT_GT(sync.out.results.size(), 50U);
  ExpectSameAsSync(sync, RunWith(config, true), "ivox");
}

}  // namespace
}  // namespace sextant
