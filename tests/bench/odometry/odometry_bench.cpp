// The engine's speed over whole simulated sequences (issue #9): VLP-16 handheld in the office,
// HDL-32E vehicle in the street, Livox Avia handheld in the office. Setup simulates each sequence
// once (cached as a recording in the temp directory), decodes and assembles every scan and IMU
// sample into memory; the timed part is the engine alone (Odometry::Create + AddImu/AddScan +
// PopResult), with `threads` = 2 as the gate asks.
//
// The benchmark's time is process CPU time (MeasureProcessCPUTime: the matching threads count).
// Counters, per processed scan:
//   scans                 processed scans of one pass
//   cpu_median_ms/p99_ms  process CPU time spent inside the engine calls that produced the scan
//   wall_median_ms/p99_ms ScanResult::stage_times.total_ns (steady clock, noisy under load)
//   <stage>_ms            mean wall time of each stage (propagate, preprocess, update, map)
//   points_used, matches  means, to relate the time to the work
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sextant/drivers/capture_source.hpp"
#include "sextant/odometry.hpp"
#include "sim/lidar_model.hpp"
#include "sim/simulation.hpp"

namespace sextant {
namespace {

/// One simulated sequence of the gates (tests/e2e/gates), shorter.
struct SequenceSpec {
  const char* name;
  const char* scene;
  const char* sensor;
  const char* motion;
  double duration_s;
};

/// A sequence decoded into memory, ready to feed.
struct Sequence {
  std::vector<drivers::CaptureEvent> events;
  OdometryConfig config;
  std::string error;  // non-empty: setup failed
};

std::string RecordingPath(const SequenceSpec& spec) {
  const auto dir = std::filesystem::temp_directory_path();
  return (dir / ("sextant_odometry_bench_" + std::string(spec.name) + "_" +
                 std::to_string(static_cast<int>(spec.duration_s)) + "s.pcap"))
      .string();
}

// Simulates the sequence unless a previous run left its recording (same config, same bytes).
Status EnsureRecording(const SequenceSpec& spec, const std::string& path) {
  if (std::filesystem::exists(path)) return Status::Ok();
  sim::SimulationConfig c;
  c.scene = spec.scene;
  c.sensor = spec.sensor;
  c.motion = spec.motion;
  c.duration_s = spec.duration_s;
  auto lidar = sim::MakeLidarModel(c.sensor, sim::LidarOptionsFor(c));
  if (!lidar) return lidar.status();
  const std::string partial = path + ".partial";
  auto summary = sim::RunSimulation(c, lidar->get(), partial, partial + ".tum");
  if (!summary) return summary.status();
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  std::filesystem::remove(partial + ".tum", ec);
  return Status::Ok();
}

Sequence Decode(const SequenceSpec& spec) {
  Sequence seq;
  const std::string path = RecordingPath(spec);
  if (Status st = EnsureRecording(spec, path); !st.ok()) {
    seq.error = "simulating " + std::string(spec.name) + ": " + st.ToString();
    return seq;
  }
  auto source = drivers::CaptureSource::Open(path);
  if (!source) {
    seq.error = source.status().ToString();
    return seq;
  }
  for (const auto& [key, value] : (*source)->info().odometry_settings) {
    (void)SetOdometryOption(&seq.config, key, value);  // as `sextant run` does
  }
  seq.config.threads = 2;
  drivers::CaptureEvent event;
  Status st;
  while ((st = (*source)->Next(&event)).ok()) seq.events.push_back(event);
  if (st.code() != StatusCode::kEndOfStream) seq.error = st.ToString();
  return seq;
}

const Sequence& Load(const SequenceSpec& spec) {
  static std::map<std::string, Sequence> cache;  // setup only: decoded once per process
  auto it = cache.find(spec.name);
  if (it == cache.end()) it = cache.emplace(spec.name, Decode(spec)).first;
  return it->second;
}

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

/// What one pass over a sequence measured.
struct PassFigures {
  std::vector<double> cpu_ms;   // per processed scan
  std::vector<ScanResult> results;
};

// Feeds every event; CPU time of each call is attributed to the results it produced (evenly
// when one call produced several), like `sextant run` does with wall time.
PassFigures RunPass(const Sequence& seq) {
  PassFigures f;
  auto odometry = Odometry::Create(seq.config);
  if (!odometry) return f;
  double pending = 0.0;
  ScanResult r;
  for (const drivers::CaptureEvent& e : seq.events) {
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
    if (produced == 0) continue;
    for (std::size_t k = 0; k < produced; ++k) f.cpu_ms.push_back(pending / static_cast<double>(produced));
    pending = 0.0;
  }
  return f;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void SetCounters(benchmark::State& state, const PassFigures& f) {
  std::vector<double> wall;
  double stage[4] = {0, 0, 0, 0};
  double points = 0.0;
  double matches = 0.0;
  for (const ScanResult& r : f.results) {
    wall.push_back(static_cast<double>(r.stage_times.total_ns) * 1e-6);
    stage[0] += static_cast<double>(r.stage_times.propagate_ns) * 1e-6;
    stage[1] += static_cast<double>(r.stage_times.preprocess_ns) * 1e-6;
    stage[2] += static_cast<double>(r.stage_times.update_ns) * 1e-6;
    stage[3] += static_cast<double>(r.stage_times.map_ns) * 1e-6;
    points += r.points_used;
    matches += r.matches;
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
  state.counters["points_used"] = points / n;
  state.counters["matches"] = matches / n;
}

void BM_Odometry(benchmark::State& state, SequenceSpec spec) {
  const Sequence& seq = Load(spec);
  if (!seq.error.empty()) {
    state.SkipWithError(seq.error.c_str());
    return;
  }
  PassFigures last;
  for (auto _ : state) {
    last = RunPass(seq);
    benchmark::DoNotOptimize(last.results.data());
  }
  if (last.results.empty()) {
    state.SkipWithError("the engine produced no scan result");
    return;
  }
  SetCounters(state, last);
}

BENCHMARK_CAPTURE(BM_Odometry, vlp16_office_handheld, SequenceSpec{"vlp16_office_handheld", "office", "vlp16", "handheld", 15.0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, hdl32e_street_vehicle, SequenceSpec{"hdl32e_street_vehicle", "street", "hdl32e", "vehicle", 15.0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, avia_office_handheld, SequenceSpec{"avia_office_handheld", "office", "avia", "handheld", 15.0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);

}  // namespace
}  // namespace sextant
BENCHMARK_MAIN();
