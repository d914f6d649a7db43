// The engine end to end on ground truth: static start, handheld-like motion in a room with
// pillars. Gates: it initializes, tracks every scan, stays within centimetres of the truth, and
// gives bit-identical results with 1, 2 and 4 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sextant/evaluation.hpp"
#include "sextant/odometry.hpp"
#include "engine_runner.hpp"
#include "sextant/trajectory.hpp"

namespace sextant {
namespace {

using testing::RunEngine;
using testing::RunOutput;

class SyntheticRoom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    imu_ = &testing::Room().imu;
    scans_ = &testing::Room().scans;
  }
  static inline testing::Trajectory trajectory_;
  static inline const std::vector<ImuSample>* imu_ = nullptr;
  static inline const std::vector<Scan>* scans_ = nullptr;
};

TEST_F(SyntheticRoom, TracksTheTruthWithinCentimetres) {
  OdometryConfig config;  // defaults but for the voxel sizes, which suit a small room
  config.filter_size_surf = 0.3;
  config.filter_size_map = 0.3;
  const RunOutput out = RunEngine(config, *imu_, *scans_);
  // Initialization takes the first second; every later scan is processed.
  EXPECT_GE(out.counters.scans_before_init, 9U);
  EXPECT_LE(out.counters.scans_before_init, 12U);
  EXPECT_EQ(out.counters.scans + out.counters.scans_before_init, scans_->size());
  EXPECT_EQ(out.counters.scans_without_matches, 0U);
  std::vector<Pose> estimate;
  std::vector<Pose> truth;
  for (const ScanResult& r : out.results) {
    estimate.push_back(r.state.pose);
    truth.push_back(testing::TruePose(trajectory_, r.state.pose.t));
    if (!r.first_scan) {
      EXPECT_GT(r.matches, 200U) << r.sequence;
      // Health: the update ran, its residuals are centimetric, the pose information is well
      // conditioned in a room, and the stage times add up to at most the total.
      EXPECT_GE(r.iterations, 1) << r.sequence;
      EXPECT_GT(r.residual_rms, 0.0) << r.sequence;
      EXPECT_LT(r.residual_rms, 0.05) << r.sequence;
      EXPECT_GE(r.information_condition, 1.0) << r.sequence;
      EXPECT_LT(r.information_condition, 1e4) << r.sequence;
    }
    EXPECT_FALSE(r.diverged) << r.sequence << " " << r.divergence_reason;
    EXPECT_FALSE(r.rejected) << r.sequence;
    EXPECT_EQ(r.map_points > 0U, !r.first_scan) << r.sequence;  // the map the scan was matched against
    const ScanStageTimes& st = r.stage_times;
    EXPECT_GT(st.total_ns, 0);
    EXPECT_LE(st.propagate_ns + st.preprocess_ns + st.update_ns + st.map_ns, st.total_ns);
  }
  EXPECT_TRUE(out.all_finite);
  EXPECT_EQ(out.counters.divergences, 0U);
  EXPECT_EQ(out.counters.scans_rejected, 0U);
  EXPECT_EQ(out.imu_refused + out.scans_refused, 0);
  EvaluationOptions eval;
  eval.alignment = TrajectoryAlignment::kNone;  // the engine's world frame is the truth's here
  const auto ape = EvaluateTrajectories(truth, estimate, eval);
  ASSERT_TRUE(ape) << ape.status().ToString();
  // Measured 2026-12-13: rmse 0.042 m, max 0.051 m, RPE rotation max 0.07°. On this noise-free
  // scene the error comes from plane fits whose neighbours straddle an edge (plane_threshold 0.05
  // instead of 0.1 gives rmse 0.029 m); the stability weighting of issue #11 targets exactly that.
  std::printf("IMU mode APE rmse %.4f m max %.4f m\n", ape->ape_trans.rmse, ape->ape_trans.max);
  EXPECT_LT(ape->ape_trans.rmse, 0.06) << "max " << ape->ape_trans.max;
  EXPECT_LT(ape->ape_trans.max, 0.08);
  EXPECT_LT(ape->rpe_rot_deg.max, 0.5);
  // The path is long enough for the test to mean something.
  double travelled = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const double dx = truth[i].position.x - truth[i - 1].position.x;
    const double dy = truth[i].position.y - truth[i - 1].position.y;
    travelled += std::sqrt(dx * dx + dy * dy);
  }
  EXPECT_GT(travelled, 2.0);
}

std::string TrajectoryText(const RunOutput& out) {
  std::vector<Pose> poses;
  for (const ScanResult& r : out.results) poses.push_back(r.state.pose);
  return FormatTumTrajectory(poses);
}

TEST_F(SyntheticRoom, ResultsAreBitIdenticalForAnyThreadCount) {
  const RunOutput one = RunEngine(OdometryConfig{}, *imu_, *scans_);
  ASSERT_GT(one.results.size(), 50U);
  const std::string text = TrajectoryText(one);
  ASSERT_NE(text.find(' '), std::string::npos);
  for (int threads : {2, 4}) {
    OdometryConfig config;
    config.threads = threads;
    const RunOutput other = RunEngine(config, *imu_, *scans_);
    EXPECT_EQ(TrajectoryText(other), text) << threads << " threads";  // the whole TUM file, byte for byte
    ASSERT_EQ(one.results.size(), other.results.size());
    for (std::size_t i = 0; i < one.results.size(); ++i) {
      const ScanResult& a = one.results[i];
      const ScanResult& b = other.results[i];
      EXPECT_EQ(a.state.pose.position.x, b.state.pose.position.x) << i;
      EXPECT_EQ(a.state.velocity.y, b.state.velocity.y) << i;
      EXPECT_EQ(a.state.covariance, b.state.covariance) << i;
      EXPECT_EQ(a.matches, b.matches) << i;
      EXPECT_EQ(a.iterations, b.iterations) << i;
      EXPECT_EQ(a.residual_rms, b.residual_rms) << i;
      EXPECT_EQ(a.information_eigenvalues, b.information_eigenvalues) << i;
      EXPECT_EQ(a.map_points, b.map_points) << i;
    }
  }
}

TEST_F(SyntheticRoom, GUnitAccelerometerIsDetectedAndGivesTheSameTrack) {
  std::vector<ImuSample> in_g = *imu_;
  for (ImuSample& s : in_g) {
    for (double& a : s.accel) a /= 9.80665;
  }
  const RunOutput g = RunEngine(OdometryConfig{}, in_g, *scans_);
  const RunOutput si = RunEngine(OdometryConfig{}, *imu_, *scans_);
  ASSERT_EQ(g.results.size(), si.results.size());
  const Pose& pg = g.results.back().state.pose;
  const Pose& ps = si.results.back().state.pose;
  EXPECT_NEAR(pg.position.x, ps.position.x, 1e-3);
  EXPECT_NEAR(pg.position.y, ps.position.y, 1e-3);
}

}  // namespace
}  // namespace sextant
