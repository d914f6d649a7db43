// Drives an Odometry over a synthetic sequence as a capture would (each scan after the IMU sample
// that follows its end), collecting every result, every refused input and whether any number the
// engine handed out was non-finite.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "sextant/evaluation.hpp"
#include "sextant/odometry.hpp"
#include "support/synthetic_lio.hpp"

namespace sextant::testing {

struct RunOutput {
  std::vector<ScanResult> results;
  OdometryCounters counters;
  int imu_refused = 0;    // AddImu returned an error
  int scans_refused = 0;  // AddScan returned an error
  bool all_finite = true; // every state, covariance and IMU-rate pose was finite
};

inline bool Finite(const Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.rotation.w) && std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) &&
         std::isfinite(p.rotation.z);
}

inline bool Finite(const ScanResult& r) {
  const State& s = r.state;
  bool ok = Finite(s.pose) && std::isfinite(s.velocity.x) && std::isfinite(s.velocity.y) && std::isfinite(s.velocity.z) &&
            std::isfinite(s.gyro_bias.x) && std::isfinite(s.accel_bias.x) && std::isfinite(s.gravity.z) &&
            std::isfinite(r.residual_rms) && std::isfinite(r.information_condition);
  for (double c : s.covariance) ok = ok && std::isfinite(c);
  for (const Point& p : r.deskewed) ok = ok && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  return ok;
}

/// Feeds `imu` and `scans` in time order to `engine`, popping results as they come.
inline RunOutput RunEngineOn(Odometry& engine, const std::vector<ImuSample>& imu, const std::vector<Scan>& scans) {
  RunOutput out;
  std::size_t s = 0;
  auto drain = [&] {
    ScanResult r;
    while (engine.PopResult(&r)) {
      out.all_finite = out.all_finite && Finite(r);
      out.results.push_back(std::move(r));
    }
  };
  auto add_scan = [&](const Scan& scan) {
    if (!engine.AddScan(scan).ok()) ++out.scans_refused;
  };
  for (const ImuSample& sample : imu) {
    if (!engine.AddImu(sample).ok()) ++out.imu_refused;
    while (s < scans.size() && scans[s].end_time < sample.t) add_scan(scans[s++]);
    drain();
    if (engine.initialized()) out.all_finite = out.all_finite && Finite(engine.imu_rate_pose());
  }
  while (s < scans.size()) add_scan(scans[s++]);  // lidar_only runs get no IMU at all
  drain();
  out.counters = engine.counters();
  return out;
}

inline RunOutput RunEngine(const OdometryConfig& config, const std::vector<ImuSample>& imu, const std::vector<Scan>& scans) {
  auto odometry = Odometry::Create(config, Logger::Silent());
  EXPECT_TRUE(odometry) << odometry.status().ToString();
  if (!odometry) return RunOutput();
  return RunEngineOn(**odometry, imu, scans);
}

/// The room sequence of these tests: 8 s, still for the first 1.5 s, 200 Hz IMU, 10 Hz scans.
struct RoomSequence {
  Trajectory trajectory;
  std::vector<ImuSample> imu;
  std::vector<Scan> scans;
};

inline const RoomSequence& Room() {
  static const RoomSequence* room = [] {
    auto* r = new RoomSequence();
    r->imu = SimulateImu(r->trajectory, 8.0, 200.0);
    r->scans = SimulateScans(r->trajectory, 8.0);
    return r;
  }();
  return *room;
}

/// The room sequence cut at `seconds` (the fault tests need only the first 6 s).
inline RoomSequence RoomUntil(double seconds) {
  RoomSequence cut;
  cut.trajectory = Room().trajectory;
  for (const ImuSample& s : Room().imu) {
    if (s.t <= SecondsToNs(seconds)) cut.imu.push_back(s);
  }
  for (const Scan& s : Room().scans) {
    if (s.end_time < SecondsToNs(seconds) - SecondsToNs(0.01)) cut.scans.push_back(s);
  }
  return cut;
}

/// Voxel sizes that suit the small room; otherwise the defaults.
inline OdometryConfig RoomConfig() {
  OdometryConfig config;
  config.filter_size_surf = 0.3;
  config.filter_size_map = 0.3;
  return config;
}

/// APE of the results against the truth (no alignment: the engine's world frame is the truth's),
/// over the results with `keep(result)` (all by default).
inline EvaluationResult Ape(const RunOutput& out, const Trajectory& truth,
                            const std::function<bool(const ScanResult&)>& keep = {}) {
  std::vector<Pose> estimate;
  std::vector<Pose> reference;
  for (const ScanResult& r : out.results) {
    if (keep && !keep(r)) continue;
    estimate.push_back(r.state.pose);
    reference.push_back(TruePose(truth, r.state.pose.t));
  }
  EvaluationOptions eval;
  eval.alignment = TrajectoryAlignment::kNone;
  auto ape = EvaluateTrajectories(reference, estimate, eval);
  EXPECT_TRUE(ape) << ape.status().ToString();
  return ape ? *ape : EvaluationResult{};
}

}  // namespace sextant::testing
