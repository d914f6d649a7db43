// `sextant sim`: simulate a ground-truth sequence (scene × sensor × motion × IMU × seed) as a
// recording in real packet formats plus a TUM ground truth (docs/simulator.md). The work is
// sim/simulation.hpp's RunSimulation; this file parses options and reports.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "sextant/command.hpp"
#include "sim/imu_model.hpp"
#include "sim/lidar_model.hpp"
#include "sim/scenes.hpp"
#include "sim/simulation.hpp"
#include "sim/trajectory.hpp"

namespace sextant::tools {
namespace {

struct SimArgs {
  sim::SimulationConfig config;
  std::string output;          ///< -o: recording path
  std::string ground_truth;    ///< --ground-truth: TUM path
  std::string extrinsic;       ///< --extrinsic "x,y,z[,roll,pitch,yaw]" (m, degrees)
  bool no_noise = false;       ///< --no-noise
  bool no_saturation = false;  ///< --no-saturation
  double dropout = 0.0;        ///< --dropout: LiDAR return loss probability
  double dust = 0.0;           ///< --dust: airborne dust density, 1/m
  std::int64_t start_s = 1'700'000'000;  ///< --start-time: s since the Unix epoch
  bool quiet = false;          ///< --quiet: no progress bar
};

// "x,y,z" or "x,y,z,roll,pitch,yaw" (metres, degrees; R = Rz(yaw)·Ry(pitch)·Rx(roll)).
Result<sim::LidarImuExtrinsic> ParseExtrinsic(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x)) {
      return Status(StatusCode::kInvalidArgument, "--extrinsic '" + text + "': '" + item + "' is not a number");
    }
    v.push_back(x);
  }
  if (v.size() != 3 && v.size() != 6) {
    return Status(StatusCode::kInvalidArgument, "--extrinsic '" + text + "': expected x,y,z[,roll,pitch,yaw]");
  }
  sim::LidarImuExtrinsic e;
  e.translation = {v[0], v[1], v[2]};
  if (v.size() == 6) {
    const double d = 3.14159265358979323846 / 180.0;
    e.rotation = Eigen::AngleAxisd(v[5] * d, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(v[4] * d, Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(v[3] * d, Eigen::Vector3d::UnitX());
  }
  return e;
}

void PrintSummary(const SimArgs& a, const sim::SimulationSummary& s, double wall_s) {
  const sim::SimulationConfig& c = a.config;
  std::printf("sim: %s / %s / %s, %.3f s, seed %llu: %llu LiDAR packets (%s), %llu IMU samples (%s at %g Hz, "
              "%llu saturated), %llu ground-truth poses\n",
              c.scene.c_str(), c.sensor.c_str(), c.motion.c_str(), c.duration_s,
              static_cast<unsigned long long>(c.seed), static_cast<unsigned long long>(s.lidar_packets),
              s.lidar_model.c_str(), static_cast<unsigned long long>(s.imu_samples), s.imu_model.c_str(),
              s.imu_rate_hz, static_cast<unsigned long long>(s.saturated_samples),
              static_cast<unsigned long long>(s.ground_truth_poses));
  std::printf("sim: wrote %s (%.1f MB) and %s in %.2f s (%.1fx real time)\n", a.output.c_str(),
              static_cast<double>(s.file_bytes) / 1e6, a.ground_truth.c_str(), wall_s,
              wall_s > 0 ? c.duration_s / wall_s : 0.0);
}

int Run(SimArgs a) {
  sim::SimulationConfig& c = a.config;
  c.noise = !a.no_noise;
  c.saturation = !a.no_saturation;
  c.start_time = a.start_s * 1'000'000'000;
  if (!a.extrinsic.empty()) {
    auto e = ParseExtrinsic(a.extrinsic);
    if (!e) {
      std::fprintf(stderr, "sextant sim: %s\n", e.status().ToString().c_str());
      return kExitUsage;
    }
    c.extrinsic = *e;
  }
  sim::LidarSimOptions lo = sim::LidarOptionsFor(c);
  lo.dropout_probability = a.dropout;
  lo.dust_density = a.dust;
  auto lidar = sim::MakeLidarModel(c.sensor, lo);
  if (!lidar) {
    std::fprintf(stderr, "sextant sim: %s\n", lidar.status().ToString().c_str());
    return kExitUsage;
  }
  ProgressReporter::Options po;
  po.label = "sim";
  po.unit = "ms simulated";
  po.total = static_cast<std::uint64_t>(std::llround(c.duration_s * 1000.0));
  po.is_tty = IsTerminal(stderr);
  ProgressReporter progress(po, stderr);
  const auto started = std::chrono::steady_clock::now();
  auto summary = sim::RunSimulation(c, lidar->get(), a.output, a.ground_truth, [&](double done_s) {
    if (!a.quiet) progress.Update(static_cast<std::uint64_t>(std::llround(done_s * 1000.0)));
  });
  if (!a.quiet) progress.Finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!summary) {
    std::fprintf(stderr, "sextant sim: %s\n", summary.status().ToString().c_str());
    return summary.status().code() == StatusCode::kInvalidArgument ? kExitUsage : kExitFailure;
  }
  PrintSummary(a, *summary, wall_s);
  return kExitOk;
}

void AddOptions(CLI::App& app, SimArgs* a) {
  sim::SimulationConfig& c = a->config;
  app.add_option("--scene", c.scene, "World to move through")
      ->check(CLI::IsMember(sim::SceneNames()))->capture_default_str();
  app.add_option("--sensor", c.sensor, "Simulated LiDAR")
      ->check(CLI::IsMember(sim::LidarModelNames()))->capture_default_str();
  app.add_option("--motion", c.motion, "How the sensor moves")
      ->check(CLI::IsMember(sim::MotionNames()))->capture_default_str();
  app.add_option("--duration", c.duration_s, "Seconds to simulate")->check(CLI::Range(0.001, 86400.0))
      ->capture_default_str();
  app.add_option("--seed", c.seed, "Seed of every random choice (same seed, same bytes)")->capture_default_str();
  app.add_option("--imu", c.imu, "IMU noise preset")
      ->check(CLI::IsMember(sim::ImuPresetNames()))->capture_default_str();
  app.add_option("--rate", c.imu_rate_hz, "IMU rate in Hz (200-1000; default: the preset's, 200)")
      ->check(CLI::Range(200.0, 1000.0));
  app.add_option("-o,--output", a->output, "Recording to write (.pcap or .pcap.zst)")->required();
  app.add_option("--ground-truth", a->ground_truth, "Ground truth to write (TUM, IMU pose at IMU rate)")
      ->required();
  app.add_flag("--no-noise", a->no_noise, "Exact data: no IMU noise or bias, no LiDAR range noise");
  app.add_flag("--no-saturation", a->no_saturation, "Do not clamp the IMU to its full scale");
  app.add_option("--time-offset", c.time_offset_s, "IMU stamps late by this vs. the LiDAR's, s (|x| <= 1)")
      ->capture_default_str();
  app.add_option("--clock-drift", c.clock_drift_ppm, "IMU clock fast by this vs. the LiDAR's, ppm")
      ->capture_default_str();
  app.add_option("--extrinsic", a->extrinsic,
                 "LiDAR in the IMU frame: x,y,z[,roll,pitch,yaw] in m and degrees (default per sensor)");
  app.add_flag("--dual-return", c.dual_return, "Velodyne dual-return packets");
  app.add_option("--dropout", a->dropout, "Probability that a LiDAR return is lost")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--dust", a->dust,
                 "Airborne dust, particles per metre of beam: spurious returns within 8 m (0.05 = a dusty tunnel)")
      ->check(CLI::Range(0.0, 10.0))->capture_default_str();
  app.add_option("--start-time", a->start_s, "Time of the first sample, integer s since the Unix epoch")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{9'000'000'000}))->capture_default_str();
  app.add_flag("--quiet,-q", a->quiet, "No progress bar");
}

}  // namespace

Command SimCommand() {
  return {"sim", "Simulate a ground-truth sequence as a recording in real packet formats",
          [](CLI::App& app) {
            auto args = std::make_shared<SimArgs>();
            AddOptions(app, args.get());
            return [args](const GlobalOptions&) { return Run(*args); };
          }};
}

}  // namespace sextant::tools
