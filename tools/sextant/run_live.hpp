// `sextant run --live`: odometry on live sensors (drivers::LivePipeline) with the outputs of an
// offline run plus a pose stream on stdout, latency and drop figures, and Ctrl-C finalising every
// output file. docs/run.md ("Live") is the user's description.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "sextant/command.hpp"
#include "sextant/odometry.hpp"

namespace sextant::tools {

/// The options `run` shares between offline and live runs (same names, same meaning).
struct RunCommonArgs {
  std::string config;                ///< --config FILE
  std::vector<std::string> sets;     ///< --set KEY=VALUE
  std::string trajectory;            ///< --trajectory (TUM, scan rate)
  std::string imu_trajectory;        ///< --imu-trajectory (TUM, IMU rate)
  std::string map;                   ///< --map (PLY)
  std::string png;                   ///< --png
  std::string health;                ///< --health (CSV)
  int threads = 0;                   ///< --threads (0: the config's)
  bool lidar_only = false;           ///< --lidar-only
  std::string model;                 ///< --model
  std::string calibration;           ///< --calibration
  std::string lidar_stream;          ///< --lidar-stream ADDRESS:PORT
  std::string time_source = "auto";  ///< --time-source (auto = capture live)
  double map_voxel = 0.1;            ///< --map-voxel
  bool quiet = false;                ///< -q
};

/// The options only a live run has.
struct LiveRunArgs {
  std::vector<std::string> udp;        ///< --udp [ADDR:]PORT (LiDAR data), as `sextant record`
  std::string interface;               ///< --interface IF (libpcap)
  std::string filter;                  ///< --filter BPF
  std::vector<std::string> imu;        ///< --imu SOURCE: serial:..., hid:..., or udp:[ADDR:]PORT
  std::string record;                  ///< --record FILE: everything received
  std::string pose_format = "csv";     ///< --pose-format csv|jsonl
  bool imu_rate_poses = false;         ///< --imu-rate-poses
  double duration_s = 0.0;             ///< --duration (0 = until Ctrl-C)
  int buffer_mb = 64;                  ///< --buffer-mb per UDP port
  int max_queued_scans = 4;            ///< --max-queued-scans before the oldest is dropped
};

/// Declares the live-only options on `run`'s app.
void AddLiveRunOptions(CLI::App& app, LiveRunArgs* live);

/// Applies --config, then every --set, then --threads and --lidar-only onto `config` and validates
/// it (offline runs apply the recording's metadata first). On failure `*code` is the exit code:
/// usage for a bad --set, failure otherwise; unknown config-file keys are added to `notes`.
Status ApplyRunSettings(const RunCommonArgs& a, OdometryConfig* config, std::vector<std::string>* notes, int* code);

/// Runs live until Ctrl-C / SIGTERM / --duration; exit codes as `run`.
int RunLive(const RunCommonArgs& common, const LiveRunArgs& live, const GlobalOptions& g);

}  // namespace sextant::tools
