#include "engine_pass.hpp"

#include <time.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "sim/lidar_model.hpp"
#include "sim/simulation.hpp"

namespace sextant::bench {
namespace {

std::string CachePath(const std::string& prefix, const SimSequenceSpec& spec) {
  const std::string file = prefix + "_" + spec.name + "_" + std::to_string(static_cast<int>(spec.duration_s)) + "s.pcap";
  return (std::filesystem::temp_directory_path() / file).string();
}

// Simulates the sequence unless a previous run left it (same config, same bytes).
Status EnsureRecording(const SimSequenceSpec& spec, const std::string& path) {
  if (std::filesystem::exists(path) && std::filesystem::exists(path + ".tum")) return Status::Ok();
  sim::SimulationConfig c;
  c.scene = spec.scene;
  c.sensor = spec.sensor;
  c.motion = spec.motion;
  c.duration_s = spec.duration_s;
  sim::LidarSimOptions lidar_options = sim::LidarOptionsFor(c);
  lidar_options.dust_density = spec.dust;
  auto lidar = sim::MakeLidarModel(c.sensor, lidar_options);
  if (!lidar) return lidar.status();
  const std::string partial = path + ".partial";
  auto summary = sim::RunSimulation(c, lidar->get(), partial, partial + ".tum");
  if (!summary) return summary.status();
  std::error_code ec;
  std::filesystem::rename(partial + ".tum", path + ".tum", ec);
  if (!ec) std::filesystem::rename(partial, path, ec);
  if (ec) return Status(StatusCode::kIoError, "renaming " + partial + ": " + ec.message());
  return Status::Ok();
}

SimSequence Decode(const std::string& prefix, const SimSequenceSpec& spec) {
  SimSequence seq;
  const std::string path = CachePath(prefix, spec);
  if (Status st = EnsureRecording(spec, path); !st.ok()) {
    seq.error = "simulating " + spec.name + ": " + st.ToString();
    return seq;
  }
  auto truth = ReadTumTrajectory(path + ".tum");
  auto source = drivers::CaptureSource::Open(path);
  if (!truth || !source) {
    seq.error = !truth ? truth.status().ToString() : source.status().ToString();
    return seq;
  }
  seq.ground_truth = std::move(*truth);
  for (const auto& [key, value] : (*source)->info().odometry_settings) {
    (void)SetOdometryOption(&seq.config, key, value);  // as `sextant run` does
  }
  drivers::CaptureEvent event;
  Status st;
  while ((st = (*source)->Next(&event)).ok()) seq.events.push_back(event);
  if (st.code() != StatusCode::kEndOfStream) seq.error = st.ToString();
  return seq;
}

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace

const SimSequence& LoadSimSequence(const std::string& prefix, const SimSequenceSpec& spec) {
  static std::map<std::string, SimSequence> cache;  // setup only: decoded once per process
  auto it = cache.find(spec.name);
  if (it == cache.end()) it = cache.emplace(spec.name, Decode(prefix, spec)).first;
  return it->second;
}

PassFigures RunEnginePass(const std::vector<drivers::CaptureEvent>& events, const OdometryConfig& config,
                          const EngineFactory& create) {
  PassFigures f;
  auto odometry = create ? create(config) : Odometry::Create(config);
  if (!odometry) return f;
  double pending = 0.0;
  ScanResult r;
  for (const drivers::CaptureEvent& e : events) {
    const double t0 = ProcessCpuMs();
    if (e.kind == drivers::CaptureEvent::Kind::kImu) {
      (void)(*odometry)->AddImu(e.imu);
    } else {
      (void)(*odometry)->AddScan(e.scan);
    }
    pending += ProcessCpuMs() - t0;
    const std::size_t before = f.results.size();
    while ((*odometry)->PopResult(&r)) {
      r.deskewed = {};  // not needed here; keeps the pass's memory small
      f.results.push_back(std::move(r));
    }
    const std::size_t produced = f.results.size() - before;
    for (std::size_t k = 0; k < produced; ++k) f.cpu_ms.push_back(pending / static_cast<double>(produced));
    if (produced > 0) pending = 0.0;
  }
  return f;
}

PassFigures TimeEnginePasses(benchmark::State& state, const std::vector<drivers::CaptureEvent>& events,
                             const OdometryConfig& config, const EngineFactory& create) {
  PassFigures last;
  for (auto _ : state) {
    last = RunEnginePass(events, config, create);
    benchmark::DoNotOptimize(last.results.data());
  }
  if (last.results.empty()) state.SkipWithError("the engine produced no scan result");
  return last;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void SetEngineCounters(benchmark::State& state, const PassFigures& f) {
  std::vector<double> wall;
  double stage[4] = {0, 0, 0, 0};
  for (const ScanResult& r : f.results) {
    wall.push_back(static_cast<double>(r.stage_times.total_ns) * 1e-6);
    stage[0] += static_cast<double>(r.stage_times.propagate_ns) * 1e-6;
    stage[1] += static_cast<double>(r.stage_times.preprocess_ns) * 1e-6;
    stage[2] += static_cast<double>(r.stage_times.update_ns) * 1e-6;
    stage[3] += static_cast<double>(r.stage_times.map_ns) * 1e-6;
  }
  const double n = std::max<double>(1.0, static_cast<double>(f.results.size()));
  state.counters["scans"] = static_cast<double>(f.results.size());
  state.counters["cpu_median_ms"] = Quantile(f.cpu_ms, 0.5);
  state.counters["cpu_p99_ms"] = Quantile(f.cpu_ms, 0.99);
  state.counters["wall_median_ms"] = Quantile(wall, 0.5);
  state.counters["wall_p99_ms"] = Quantile(wall, 0.99);
  state.counters["propagate_ms"] = stage[0] / n;
  state.counters["preprocess_ms"] = stage[1] / n;
  state.counters["update_ms"] = stage[2] / n;
  state.counters["map_ms"] = stage[3] / n;
}

}  // namespace sextant::bench
