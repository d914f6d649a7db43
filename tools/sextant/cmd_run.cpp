// `sextant run <capture>`: lockstep replay of a capture through the decoders (CaptureSource) and
// the engine (sextant::Odometry); writes the trajectory, the IMU-rate trajectory, the map, a PNG
// and a health table, and prints a summary. docs/run.md is the user's description.
#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/health_csv.hpp"
#include "common/map_accumulator.hpp"
#include "common/odometry_config_file.hpp"
#include "common/run_outputs.hpp"
#include "common/progress.hpp"
#include "run_live.hpp"
#include "sextant/command.hpp"
#include "sextant/drivers/capture_source.hpp"
#include "sextant/odometry.hpp"
#include "sextant/trajectory.hpp"

namespace sextant::tools {
namespace {

using drivers::CaptureEvent;
using drivers::CaptureSource;

struct RunArgs {
  std::string capture;    // the capture to replay (offline)
  RunCommonArgs common;   // the options offline and live runs share (run_live.hpp)
  bool live = false;      // --live: sensors instead of a capture (run_live.cpp)
  LiveRunArgs live_args;  // the options only a live run has
};

int Fail(const std::string& message, int code = kExitFailure) {
  std::fprintf(stderr, "sextant run: %s\n", message.c_str());
  return code;
}

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Everything one run accumulates.
struct RunState {
  std::unique_ptr<Odometry> odometry;
  std::vector<Pose> trajectory;
  std::vector<Pose> imu_trajectory;  // only with --imu-trajectory: 64 B per IMU sample (46 MB/h at 200 Hz)
  bool keep_imu_poses = false;
  std::optional<MapAccumulator> map;
  std::optional<HealthCsvWriter> health;
  std::vector<double> scan_ms;      // engine time per processed scan
  double pending_ms = 0.0;          // engine time not yet attributed to a result
  std::uint64_t scans_in = 0;       // scans given to the engine
  TimeNs first_time = 0;            // capture span of the scans
  TimeNs last_time = 0;
  std::uint64_t first_scans = 0;    // results that only seeded the map
};

drivers::CaptureSourceOptions SourceOptions(const RunCommonArgs& a) {
  drivers::CaptureSourceOptions o;
  o.sensor_model = a.model;
  o.calibration_path = a.calibration;
  o.lidar_stream = a.lidar_stream;
  o.time_source = a.time_source == "capture"  ? drivers::CaptureTimeSource::kCapture
                  : a.time_source == "device" ? drivers::CaptureTimeSource::kDevice
                                              : drivers::CaptureTimeSource::kAuto;
  o.lidar_only = a.lidar_only;
  return o;
}

// Engine defaults < recording metadata < --config < --set (and --threads, --lidar-only).
Status BuildConfig(const RunCommonArgs& a, const drivers::CaptureInfo& info, OdometryConfig* config,
                   std::vector<std::string>* notes, int* code) {
  for (const auto& [key, value] : info.odometry_settings) {
    const Status st = SetOdometryOption(config, key, value);
    if (!st.ok()) notes->push_back("metadata setting " + key + " not applied: " + st.message());
  }
  return ApplyRunSettings(a, config, notes, code);
}

void TakeResults(RunState* s) {
  ScanResult r;
  std::vector<ScanResult> batch;
  while (s->odometry->PopResult(&r)) batch.push_back(std::move(r));
  if (batch.empty()) return;
  const double ms = s->pending_ms / static_cast<double>(batch.size());
  s->pending_ms = 0.0;
  for (const ScanResult& result : batch) {
    s->trajectory.push_back(result.state.pose);
    s->scan_ms.push_back(ms);
    if (result.first_scan) ++s->first_scans;
    if (s->map) s->map->Add(result);
    if (s->health) s->health->Write(result, ms);
  }
}

void Feed(CaptureEvent& e, RunState* s) {
  const Clock::time_point t0 = Clock::now();
  if (e.kind == CaptureEvent::Kind::kImu) {
    (void)s->odometry->AddImu(e.imu);  // rejections are counted by the engine and reported
  } else {
    if (s->scans_in++ == 0) s->first_time = e.scan.start_time;
    s->last_time = std::max(s->last_time, e.scan.end_time);
    (void)s->odometry->AddScan(e.scan);
  }
  s->pending_ms += MsSince(t0);
  TakeResults(s);
  if (s->keep_imu_poses && e.kind == CaptureEvent::Kind::kImu && s->odometry->initialized()) {
    s->imu_trajectory.push_back(s->odometry->imu_rate_pose());
  }
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void PrintInfo(const drivers::CaptureInfo& info, const OdometryConfig& c) {
  std::printf("sextant run: %s\n", info.path.c_str());
  std::printf("  lidar: %s stream %s, imu: %s, time source: %s, metadata: %s\n",
              info.lidar == drivers::CaptureLidarKind::kLivox     ? "Livox"
              : info.lidar == drivers::CaptureLidarKind::kVelodyne ? "Velodyne"
                                                                   : "no",
              info.lidar_stream.c_str(),
              drivers::CaptureImuSourceName(info.imu), drivers::CaptureTimeSourceName(info.time_source),
              info.has_metadata ? "yes" : "no");
  std::printf("  config: extrinsic_T %g,%g,%g, filter_size_surf %g, filter_size_map %g, acc_cov %g, "
              "gyr_cov %g, threads %d\n",
              c.extrinsic_T[0], c.extrinsic_T[1], c.extrinsic_T[2], c.filter_size_surf, c.filter_size_map,
              c.acc_cov, c.gyr_cov, c.threads);
  std::fflush(stdout);
}

void PrintSummary(const RunState& s, const CaptureSource& source, double wall_s) {
  const OdometryCounters c = s.odometry->counters();
  const double duration = NsToSeconds(s.last_time - s.first_time);
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("  lidar model: %s\n", source.info().lidar_model.empty() ? "none" : source.info().lidar_model.c_str());
  std::printf("  scans: %llu decoded, %llu processed (%llu before initialization), %zu poses\n",
              static_cast<unsigned long long>(s.scans_in), static_cast<unsigned long long>(c.scans),
              static_cast<unsigned long long>(c.scans_before_init), s.trajectory.size());
  std::printf("  duration: %.3f s of capture in %.3f s: real-time factor %.2f\n", duration, wall_s,
              wall_s > 0 ? duration / wall_s : 0.0);
  std::printf("  ms per scan: median %.3f, p99 %.3f\n", Quantile(s.scan_ms, 0.5), Quantile(s.scan_ms, 0.99));
  std::printf("  peak memory: %.1f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  std::string discards;
  for (const drivers::CaptureCounter& d : source.Discards()) {
    discards += std::string(" ") + d.name + "=" + std::to_string(d.count);
  }
  std::printf("  capture discards:%s\n", discards.empty() ? " none" : discards.c_str());
  std::printf("  engine: imu_samples=%llu imu_out_of_order=%llu scans_before_init=%llu "
              "scans_out_of_order=%llu scans_without_matches=%llu\n",
              static_cast<unsigned long long>(c.imu_samples), static_cast<unsigned long long>(c.imu_out_of_order),
              static_cast<unsigned long long>(c.scans_before_init),
              static_cast<unsigned long long>(c.scans_out_of_order),
              static_cast<unsigned long long>(c.scans_without_matches));
}

// Why nothing came out, or "" when the run produced a trajectory.
std::string WhyNoTrajectory(const RunState& s, const CaptureSource& source) {
  if (!s.trajectory.empty()) return {};
  const drivers::CaptureInfo& info = source.info();
  if (s.scans_in == 0) {
    return "no LiDAR scans decoded from " + info.path +
           (info.lidar == drivers::CaptureLidarKind::kNone ? " (no Velodyne or Livox stream found)" : "");
  }
  if (s.odometry->counters().imu_samples == 0) {
    return "no IMU samples in " + info.path + " (IMU source: " + drivers::CaptureImuSourceName(info.imu) +
           "); run with --lidar-only to go without one";
  }
  if (!s.odometry->initialized()) {
    const std::string why = s.odometry->initialization_status();
    return "the engine never initialized: " + (why.empty() ? std::string("no reason given") : why);
  }
  return "the engine produced no pose";
}

Status WriteOutputs(const RunCommonArgs& a, RunState* s) {
  return WriteRunOutputs({a.trajectory, a.imu_trajectory, a.map, a.png}, s->trajectory, s->imu_trajectory,
                         s->map ? &*s->map : nullptr, &s->health);
}

// Replays every event; the capture's error (if any) after all it delivered.
Status Replay(CaptureSource* source, RunState* s, bool quiet, std::uint64_t file_bytes) {
  ProgressReporter::Options po;
  po.label = "run";
  po.unit = "kB";
  po.total = file_bytes / 1024;
  po.is_tty = IsTerminal(stderr);
  ProgressReporter progress(po, stderr);
  CaptureEvent event;
  Status st;
  while ((st = source->Next(&event)).ok()) {
    Feed(event, s);
    if (!quiet) progress.Update(source->bytes_read() / 1024);
  }
  if (!quiet) progress.Finish();
  return st.code() == StatusCode::kEndOfStream ? Status::Ok() : st;
}

std::uint64_t PlainFileBytes(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const bool compressed = path.size() > 4 && path.compare(path.size() - 4, 4, ".zst") == 0;
  return ec || compressed ? 0 : static_cast<std::uint64_t>(size);  // .zst: no total known
}

int Run(const RunArgs& a, const GlobalOptions& g) {
  if (a.live && !a.capture.empty()) return Fail("give a capture or --live, not both", kExitUsage);
  if (a.live) return RunLive(a.common, a.live_args, g);
  if (a.capture.empty()) return Fail("a capture is required (or --live with sensor sources)", kExitUsage);
  const RunCommonArgs& c = a.common;
  const Clock::time_point start = Clock::now();
  Result<std::unique_ptr<CaptureSource>> source = CaptureSource::Open(a.capture, SourceOptions(c));
  if (!source) return Fail(source.status().ToString());
  OdometryConfig config;
  std::vector<std::string> notes;
  int code = kExitFailure;
  const Status config_status = BuildConfig(c, (*source)->info(), &config, &notes, &code);
  if (!config_status.ok()) return Fail(config_status.message(), code);
  RunState s;
  Result<std::unique_ptr<Odometry>> odometry = Odometry::Create(config, Logger({}, g.log_level));
  if (!odometry) return Fail(odometry.status().ToString());
  s.odometry = std::move(*odometry);
  s.keep_imu_poses = !c.imu_trajectory.empty();
  if (!c.map.empty() || !c.png.empty()) s.map.emplace(c.map_voxel);
  if (!c.health.empty()) {
    Result<HealthCsvWriter> health = HealthCsvWriter::Open(c.health);
    if (!health) return Fail(health.status().ToString());
    s.health.emplace(std::move(*health));
  }
  if (!c.quiet) PrintInfo((*source)->info(), config);
  const Status replay = Replay(source->get(), &s, c.quiet, PlainFileBytes(a.capture));
  for (const std::string& n : notes) std::fprintf(stderr, "sextant run: note: %s\n", n.c_str());
  for (const std::string& n : (*source)->info().notes) std::fprintf(stderr, "sextant run: note: %s\n", n.c_str());
  PrintSummary(s, **source, MsSince(start) / 1000.0);
  const Status written = WriteOutputs(c, &s);
  if (!written.ok()) return Fail(written.ToString());
  if (!replay.ok()) return Fail(replay.ToString());
  const std::string why = WhyNoTrajectory(s, **source);
  if (!why.empty()) return Fail(why);
  return kExitOk;
}

void AddOptions(CLI::App& app, RunArgs* a) {
  app.add_option("capture", a->capture, "pcap, pcapng or .zst capture (a Sextant recording or raw sensor traffic)");
  app.add_flag("--live", a->live, "Run on live sensors (--udp, --interface, --imu) instead of a capture");
  AddLiveRunOptions(app, &a->live_args);
  RunCommonArgs& c = a->common;
  app.add_option("--config", c.config, "Engine settings, YAML (FAST-LIO's key names; docs/run.md)");
  app.add_option("--set", c.sets, "KEY=VALUE engine setting; overrides --config (repeatable)");
  app.add_option("--trajectory", c.trajectory, "Write the pose at every scan end (TUM)");
  app.add_option("--imu-trajectory", c.imu_trajectory, "Write the IMU-rate pose (TUM)");
  app.add_option("--map", c.map, "Write the map (PLY): the deskewed scans in the world, voxel-downsampled");
  app.add_option("--png", c.png, "Write a top view of the map coloured by height with the trajectory");
  app.add_option("--health", c.health, "Write one CSV row per scan with every ScanResult field");
  app.add_option("--threads", c.threads, "Matching threads (results do not depend on it)")->check(CLI::Range(1, 256));
  app.add_flag("--lidar-only", c.lidar_only, "Ignore the IMU: a constant-velocity prior instead (the engine key lidar_only)");
  app.add_option("--model", c.model, "LiDAR model (default: the metadata's, else detected)");
  app.add_option("--calibration", c.calibration, "Velodyne calibration (VeloView XML or nebula YAML)");
  app.add_option("--lidar-stream", c.lidar_stream, "LiDAR stream ADDRESS:PORT (default: the first)");
  app.add_option("--time-source", c.time_source, "auto (metadata, else capture), capture or device")
      ->check(CLI::IsMember({"auto", "capture", "device"}))->capture_default_str();
  app.add_option("--map-voxel", c.map_voxel, "Voxel edge of --map and --png (m)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("-q,--quiet", c.quiet, "No progress bar and no header lines");
}

}  // namespace

Command RunCommand() {
  return {"run", "Run the LiDAR-inertial odometry on a capture and write trajectory and map",
          [](CLI::App& app) {
            auto args = std::make_shared<RunArgs>();
            AddOptions(app, args.get());
            return [args](const GlobalOptions& g) { return Run(*args, g); };
          }};
}

}  // namespace sextant::tools
