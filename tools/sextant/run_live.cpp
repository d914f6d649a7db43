// `sextant run --live`. The main thread is the engine thread: it pops the pipeline's queue, feeds
// the engine in that order, streams poses, and measures latency (CLOCK_REALTIME now − the
// receive time of the packet that completed the scan or carried the sample).
#include "run_live.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <optional>
#include <utility>

#include "common/health_csv.hpp"
#include "common/map_accumulator.hpp"
#include "common/odometry_config_file.hpp"
#include "common/run_outputs.hpp"
#include "sextant/drivers/live_pipeline.hpp"
#include "sextant/odometry.hpp"
#include "sextant/trajectory.hpp"
#include "sextant/version.hpp"

namespace sextant::tools {
namespace {

using drivers::LiveEvent;
using drivers::LivePipeline;

std::atomic<bool> g_live_stop{false};  // set by SIGINT / SIGTERM (a handler can only reach a global)
extern "C" void OnLiveSignal(int) { g_live_stop.store(true); }

int Fail(const std::string& message, int code = kExitFailure) {
  std::fprintf(stderr, "sextant run --live: %s\n", message.c_str());
  return code;
}

/// Everything one live run accumulates (the engine thread's state).
struct LiveState {
  std::unique_ptr<Odometry> odometry;
  std::vector<Pose> trajectory;
  std::vector<Pose> imu_trajectory;  // only with --imu-trajectory: 64 B per IMU sample (46 MB/h at 200 Hz)
  bool keep_imu_poses = false;
  std::optional<MapAccumulator> map;
  std::optional<HealthCsvWriter> health;
  std::deque<std::pair<std::uint32_t, TimeNs>> waiting;  // scans fed: sequence, receive time
  std::vector<double> scan_latency_ms;
  std::vector<double> imu_latency_ms;
  std::uint64_t scans_in = 0;
  std::uint64_t imu_in = 0;
  std::uint64_t scans_dropped = 0;
  std::uint64_t sensor_events = 0;
  bool jsonl = false;
  bool imu_rate_poses = false;
};

Result<drivers::LiveUdpSource> ParseUdp(const std::string& text, const std::string& flag, int buffer_mb) {
  drivers::LiveUdpSource u;
  u.receive_buffer_bytes = buffer_mb << 20;
  const std::size_t colon = text.rfind(':');
  const std::string port_text = colon == std::string::npos ? text : text.substr(colon + 1);
  if (colon != std::string::npos) u.bind_address = text.substr(0, colon);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 1 || port > 65535) {
    return Status(StatusCode::kInvalidArgument, flag + " '" + text + "': expected [ADDR:]PORT");
  }
  u.port = static_cast<std::uint16_t>(port);
  return u;
}

drivers::CaptureTimeSource TimeSource(const std::string& name) {
  return name == "device" ? drivers::CaptureTimeSource::kDevice : drivers::CaptureTimeSource::kCapture;
}

// What a recording made live needs so that `sextant run` on it decodes it the same way.
drivers::MetadataRecord RecordingMetadata(const RunCommonArgs& c, const LiveRunArgs& l) {
  drivers::MetadataRecord m;
  m.software_version = std::string("sextant ") + kVersionString;
  m.units = "SI; angles rad; time ns since Unix epoch";
  for (const auto& u : l.udp) m.sensors.push_back({"udp:" + u, c.model});
  if (!l.interface.empty()) m.sensors.push_back({"interface:" + l.interface, c.model});
  m.key_values.emplace_back("lidar.time_source", c.time_source == "device" ? "device" : "capture");
  if (!l.imu.empty()) m.key_values.emplace_back("imu0.source", "record");
  m.key_values.emplace_back("live.recorded_by", "sextant run --live");
  return m;
}

Result<drivers::LivePipelineOptions> PipelineOptions(const RunCommonArgs& c, const LiveRunArgs& l,
                                                     const GlobalOptions& g) {
  drivers::LivePipelineOptions o;
  for (const std::string& u : l.udp) {
    Result<drivers::LiveUdpSource> src = ParseUdp(u, "--udp", l.buffer_mb);
    if (!src) return src.status();
    o.udp.push_back(*src);
  }
  for (const std::string& imu : l.imu) {
    if (imu.rfind("udp:", 0) != 0) {
      o.imu_sources.push_back(imu);
      continue;
    }
    Result<drivers::LiveUdpSource> src = ParseUdp(imu.substr(4), "--imu", l.buffer_mb);
    if (!src) return src.status();
    src->imu_records = true;
    o.udp.push_back(*src);
  }
  o.interface = l.interface;
  o.filter = l.filter;
  o.decode.sensor_model = c.model;
  o.decode.calibration_path = c.calibration;
  o.decode.lidar_stream = c.lidar_stream;
  o.decode.time_source = TimeSource(c.time_source);
  o.decode.lidar_only = c.lidar_only;
  o.record_path = l.record;
  o.record_metadata = RecordingMetadata(c, l);
  o.max_queued_scans = static_cast<std::size_t>(l.max_queued_scans);
  o.logger = Logger(StderrLogSink(), g.log_level);
  if (o.udp.empty() && o.interface.empty() && o.imu_sources.empty()) {
    return Status(StatusCode::kInvalidArgument, "--live needs --udp PORT, --interface IF and/or --imu SOURCE");
  }
  return o;
}

}  // namespace

Status ApplyRunSettings(const RunCommonArgs& a, OdometryConfig* config, std::vector<std::string>* notes, int* code) {
  *code = kExitFailure;
  if (!a.config.empty()) {
    const Status st = ApplyOdometryConfigFile(a.config, config, notes);
    if (!st.ok()) return st;
  }
  *code = kExitUsage;
  for (const std::string& set : a.sets) {
    const Status st = ApplyOdometrySetting(set, config);
    if (!st.ok()) return st;
  }
  if (a.threads > 0) config->threads = a.threads;
  if (a.lidar_only) {
    const Status st = SetOdometryOption(config, "lidar_only", "true");
    if (!st.ok()) return st;
  }
  *code = kExitFailure;
  return ValidateOdometryConfig(*config);
}

namespace {

void PrintPose(const char* kind, const Pose& p, bool jsonl) {
  std::string tum = FormatTumTrajectory({p});  // "t x y z qx qy qz qw\n", exact time digits
  if (!tum.empty() && tum.back() == '\n') tum.pop_back();
  if (!jsonl) {
    std::replace(tum.begin(), tum.end(), ' ', ',');
    std::printf("%s,%s\n", kind, tum.c_str());
  } else {
    static constexpr const char* kKeys[] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};
    std::string line = std::string("{\"kind\":\"") + kind + "\"";
    std::size_t start = 0;
    for (const char* key : kKeys) {
      const std::size_t space = tum.find(' ', start);
      line += std::string(",\"") + key + "\":" + tum.substr(start, space - start);
      start = space == std::string::npos ? tum.size() : space + 1;
    }
    std::printf("%s}\n", line.c_str());
  }
  std::fflush(stdout);
}

double MsBetween(TimeNs from, TimeNs to) { return static_cast<double>(to - from) * 1e-6; }

TimeNs ReceivedAt(LiveState* s, std::uint32_t sequence) {
  while (!s->waiting.empty() && s->waiting.front().first != sequence) s->waiting.pop_front();
  if (s->waiting.empty()) return 0;
  const TimeNs t = s->waiting.front().second;
  s->waiting.pop_front();
  return t;
}

void TakeResults(LiveState* s) {
  ScanResult r;
  while (s->odometry->PopResult(&r)) {
    const TimeNs now = drivers::LiveClockNow();
    const TimeNs received = ReceivedAt(s, r.sequence);
    if (received != 0) s->scan_latency_ms.push_back(MsBetween(received, now));
    s->trajectory.push_back(r.state.pose);
    PrintPose("scan", r.state.pose, s->jsonl);
    if (s->map) s->map->Add(r);
    if (s->health) s->health->Write(r, static_cast<double>(r.stage_times.total_ns) * 1e-6);
  }
}

void Feed(const LiveEvent& e, LiveState* s) {
  if (e.data.kind == drivers::CaptureEvent::Kind::kImu) {
    ++s->imu_in;
    (void)s->odometry->AddImu(e.data.imu);  // rejections are counted by the engine and reported
  } else {
    ++s->scans_in;
    s->scans_dropped += e.scans_dropped_before;
    s->waiting.emplace_back(e.data.scan.sequence, e.received_ns);
    (void)s->odometry->AddScan(e.data.scan);
  }
  TakeResults(s);
  if (e.data.kind == drivers::CaptureEvent::Kind::kImu && s->odometry->initialized()) {
    const Pose pose = s->odometry->imu_rate_pose();
    if (s->keep_imu_poses) s->imu_trajectory.push_back(pose);
    if (s->imu_rate_poses) {
      PrintPose("imu", pose, s->jsonl);
      s->imu_latency_ms.push_back(MsBetween(e.received_ns, drivers::LiveClockNow()));
    }
  }
}

void Report(const LiveEvent& e, LiveState* s) {
  ++s->sensor_events;
  const char* what = e.kind == LiveEvent::Kind::kLidarLost  ? "LiDAR lost"
                     : e.kind == LiveEvent::Kind::kLidarBack ? "LiDAR back"
                     : e.kind == LiveEvent::Kind::kImuLost   ? "IMU lost"
                                                             : "IMU back";
  std::fprintf(stderr, "sextant run --live: %s at %.3f s (engine %s)\n", what, NsToSeconds(e.received_ns),
               s->odometry->initialized() ? "initialized" : "not initialized");
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void PrintCounters(const char* label, const std::vector<drivers::CaptureCounter>& counters) {
  std::string text;
  for (const drivers::CaptureCounter& c : counters) text += std::string(" ") + c.name + "=" + std::to_string(c.count);
  std::fprintf(stderr, "  %s:%s\n", label, text.empty() ? " none" : text.c_str());
}

// The summary goes to stderr: stdout carries the pose stream.
void PrintSummary(const LiveState& s, const LivePipeline& p, double wall_s) {
  const drivers::CaptureInfo info = p.info();
  const drivers::LivePipelineStats ps = p.stats();
  const OdometryCounters c = s.odometry->counters();
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  std::fprintf(stderr, "sextant run --live: %.1f s\n", wall_s);
  std::fprintf(stderr, "  lidar: %s stream %s model %s, imu: %s, time source: %s\n",
               info.lidar == drivers::CaptureLidarKind::kLivox      ? "Livox"
               : info.lidar == drivers::CaptureLidarKind::kVelodyne ? "Velodyne"
                                                                    : "no",
               info.lidar_stream.empty() ? "-" : info.lidar_stream.c_str(),
               info.lidar_model.empty() ? "-" : info.lidar_model.c_str(), drivers::CaptureImuSourceName(info.imu),
               drivers::CaptureTimeSourceName(info.time_source));
  std::fprintf(stderr, "  scans: %llu assembled, %llu to the engine, %llu dropped (queue full), %llu processed "
               "(%llu before initialization), %zu poses\n",
               static_cast<unsigned long long>(ps.scans), static_cast<unsigned long long>(s.scans_in),
               static_cast<unsigned long long>(ps.scans_dropped), static_cast<unsigned long long>(c.scans),
               static_cast<unsigned long long>(c.scans_before_init), s.trajectory.size());
  std::fprintf(stderr, "  imu samples: %llu decoded, %llu to the engine (never dropped), %llu waits for queue room\n",
               static_cast<unsigned long long>(ps.imu_samples), static_cast<unsigned long long>(s.imu_in),
               static_cast<unsigned long long>(ps.imu_waits));
  std::fprintf(stderr, "  scan latency ms: median %.3f, p99 %.3f (%zu scans)\n", Quantile(s.scan_latency_ms, 0.5),
               Quantile(s.scan_latency_ms, 0.99), s.scan_latency_ms.size());
  if (s.imu_rate_poses) {
    std::fprintf(stderr, "  imu pose latency ms: median %.3f, p99 %.3f (%zu poses)\n",
                 Quantile(s.imu_latency_ms, 0.5), Quantile(s.imu_latency_ms, 0.99), s.imu_latency_ms.size());
  }
  std::fprintf(stderr, "  packets: %llu merged, %llu late, kernel drops %llu, truncated %llu, interface non-UDP %llu, "
               "recorded %llu\n",
               static_cast<unsigned long long>(ps.packets), static_cast<unsigned long long>(ps.late_packets),
               static_cast<unsigned long long>(ps.kernel_drops), static_cast<unsigned long long>(ps.truncated),
               static_cast<unsigned long long>(ps.interface_non_udp), static_cast<unsigned long long>(ps.recorded));
  std::fprintf(stderr, "  sensors: lidar lost %llu, imu lost %llu, imu disconnects %llu, reconnects %llu; "
               "max queued scans %llu\n",
               static_cast<unsigned long long>(ps.lidar_losses), static_cast<unsigned long long>(ps.imu_losses),
               static_cast<unsigned long long>(ps.imu_disconnects), static_cast<unsigned long long>(ps.imu_reconnects),
               static_cast<unsigned long long>(ps.max_queued_scans));
  std::fprintf(stderr, "  peak memory: %.1f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  PrintCounters("capture discards", p.Discards());
  std::fprintf(stderr, "  engine: imu_samples=%llu imu_out_of_order=%llu imu_gaps=%llu scans_before_init=%llu "
               "scans_out_of_order=%llu scans_clock_mismatch=%llu divergences=%llu reinitializations=%llu\n",
               static_cast<unsigned long long>(c.imu_samples), static_cast<unsigned long long>(c.imu_out_of_order),
               static_cast<unsigned long long>(c.imu_gaps), static_cast<unsigned long long>(c.scans_before_init),
               static_cast<unsigned long long>(c.scans_out_of_order),
               static_cast<unsigned long long>(c.scans_clock_mismatch),
               static_cast<unsigned long long>(c.divergences), static_cast<unsigned long long>(c.reinitializations));
  for (const std::string& n : info.notes) std::fprintf(stderr, "sextant run --live: note: %s\n", n.c_str());
}

Status WriteOutputs(const RunCommonArgs& a, LiveState* s) {
  return WriteRunOutputs({a.trajectory, a.imu_trajectory, a.map, a.png}, s->trajectory, s->imu_trajectory,
                         s->map ? &*s->map : nullptr, &s->health);
}

// Pops and feeds until the pipeline ends; stops it on a signal or after --duration.
Status EngineLoop(LivePipeline* pipeline, LiveState* s, double duration_s) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  bool stopping = false;
  Status error;
  LiveEvent e;
  while (true) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (!stopping && (g_live_stop.load() || (duration_s > 0 && elapsed >= duration_s))) {
      pipeline->Stop();
      stopping = true;
    }
    const Status st = pipeline->Next(&e, 50);
    if (st.code() == StatusCode::kTimeout) continue;
    if (st.code() == StatusCode::kEndOfStream) break;
    if (!st.ok()) {
      error = st;  // the end follows
      continue;
    }
    if (e.kind == LiveEvent::Kind::kData) {
      Feed(e, s);
    } else {
      Report(e, s);
    }
  }
  return error;
}

}  // namespace

int RunLive(const RunCommonArgs& a, const LiveRunArgs& l, const GlobalOptions& g) {
  Result<drivers::LivePipelineOptions> options = PipelineOptions(a, l, g);
  if (!options) return Fail(options.status().message(), kExitUsage);
  OdometryConfig config;
  std::vector<std::string> notes;
  int code = kExitFailure;
  // Live traffic carries no recording metadata: the engine defaults, then the run's settings.
  const Status config_status = ApplyRunSettings(a, &config, &notes, &code);
  if (!config_status.ok()) return Fail(config_status.message(), code);
  for (const std::string& n : notes) std::fprintf(stderr, "sextant run --live: note: %s\n", n.c_str());
  LiveState s;
  s.jsonl = l.pose_format == "jsonl";
  s.imu_rate_poses = l.imu_rate_poses;
  s.keep_imu_poses = !a.imu_trajectory.empty();
  Result<std::unique_ptr<Odometry>> odometry = Odometry::Create(config, Logger({}, g.log_level));
  if (!odometry) return Fail(odometry.status().ToString());
  s.odometry = std::move(*odometry);
  if (!a.map.empty() || !a.png.empty()) s.map.emplace(a.map_voxel);
  if (!a.health.empty()) {
    Result<HealthCsvWriter> health = HealthCsvWriter::Open(a.health);
    if (!health) return Fail(health.status().ToString());
    s.health.emplace(std::move(*health));
  }
  g_live_stop.store(false);
  std::signal(SIGINT, OnLiveSignal);
  std::signal(SIGTERM, OnLiveSignal);
  Result<std::unique_ptr<LivePipeline>> pipeline = LivePipeline::Start(std::move(*options));
  if (!pipeline) return Fail(pipeline.status().ToString());
  if (!a.quiet) {
    std::string ports;
    for (const std::uint16_t port : (*pipeline)->local_ports()) ports += " " + std::to_string(port);
    std::fprintf(stderr, "sextant run --live: receiving (UDP ports:%s); Ctrl-C to stop\n",
                 ports.empty() ? " none" : ports.c_str());
  }
  if (!s.jsonl) std::printf("kind,t,x,y,z,qx,qy,qz,qw\n");
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  const Status loop = EngineLoop(pipeline->get(), &s, l.duration_s);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintSummary(s, **pipeline, wall_s);
  const Status written = WriteOutputs(a, &s);
  if (!written.ok()) return Fail(written.ToString());
  if (!loop.ok()) return Fail(loop.ToString());
  if (s.trajectory.empty()) {
    const std::string why = s.scans_in == 0 ? "no LiDAR scans received"
                            : s.imu_in == 0 && !a.lidar_only ? "no IMU samples received"
                            : !s.odometry->initialized() ? "the engine never initialized: " +
                                                              s.odometry->initialization_status()
                                                         : "the engine produced no pose";
    return Fail(why);
  }
  return kExitOk;
}

void AddLiveRunOptions(CLI::App& app, LiveRunArgs* l) {
  app.add_option("--udp", l->udp, "--live: receive LiDAR UDP on [ADDR:]PORT (repeatable)");
  app.add_option("--interface", l->interface, "--live: capture on this interface with libpcap");
  app.add_option("--filter", l->filter, "--live: BPF filter for --interface, e.g. 'udp port 2368'");
  app.add_option("--imu", l->imu,
                 "--live: IMU source: serial:/dev/ttyUSB0?protocol=xsens, hid:VID:PID, or udp:[ADDR:]PORT "
                 "for Sextant IMU records (repeatable)");
  app.add_option("--record", l->record, "--live: record everything received (.pcap or .pcap.zst)");
  app.add_option("--pose-format", l->pose_format, "--live: pose stream on stdout, csv or jsonl")
      ->check(CLI::IsMember({"csv", "jsonl"}))->capture_default_str();
  app.add_flag("--imu-rate-poses", l->imu_rate_poses, "--live: also stream a pose after every IMU sample");
  app.add_option("--duration", l->duration_s, "--live: stop after this many seconds (0 = until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--buffer-mb", l->buffer_mb, "--live: socket receive buffer per UDP port, MB")
      ->check(CLI::Range(1, 2047))->capture_default_str();
  app.add_option("--max-queued-scans", l->max_queued_scans,
                 "--live: scans waiting for the engine before the oldest is dropped")
      ->check(CLI::Range(1, 1000))->capture_default_str();
}

}  // namespace sextant::tools
