// Issue #11's ablation (docs/robustness.md) timed by Google Benchmark: each ablation scene
// (VLP-16, handheld, 10 s, seed 1: office, long corridor, dusty tunnel, field, forest; the
// street HDL-32E and field on a vehicle for the ground option) with every robustness method off
// (baseline) and with one method on (benchmark names end in the method's KEY=VALUE). Setup simulates a sequence once (cached as a recording and
// its ground truth in the temp directory) and decodes it into memory; the timed part is the
// engine alone (Odometry::Create + AddImu/AddScan + PopResult) with `threads` = 1, as the
// ablation script runs it.
//
// The benchmark's time is process CPU time. Counters, per processed scan:
//   scans                  processed scans of one pass
//   cpu_median_ms/p99_ms   process CPU time inside the engine calls that produced the scan
//   wall_median_ms/p99_ms  ScanResult::stage_times.total_ns (steady clock, noisy under load)
//   <stage>_ms             mean wall time of each stage (propagate, preprocess, update, map)
//   ape_rmse_m             APE RMSE of the scan-end poses against the simulator's ground truth
//                          after SE(3) alignment (`sextant eval --align se3`)
//   divergences, degenerate_share, rejected  as in the ablation table
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sextant/drivers/capture_source.hpp"
#include "sextant/evaluation.hpp"
#include "sextant/odometry.hpp"
#include "sextant/trajectory.hpp"
#include "sim/lidar_model.hpp"
#include "sim/simulation.hpp"

namespace sextant {
namespace {

/// One simulated ablation sequence.
struct SceneSpec {
  std::string name;
  std::string scene;
  std::string sensor;
  std::string motion;
  double dust = 0.0;  // 1/m (sextant sim --dust)
};

/// A sequence decoded into memory with its ground truth.
struct Sequence {
  std::vector<drivers::CaptureEvent> events;
  std::vector<Pose> ground_truth;
  OdometryConfig config;
  std::string error;  // non-empty: setup failed
};

constexpr double kDurationS = 10.0;

std::string CachePath(const SceneSpec& spec) {
  return (std::filesystem::temp_directory_path() / ("sextant_ablation_bench_" + spec.name + "_10s.pcap")).string();
}

// Simulates the sequence unless a previous run left it (same config, same bytes).
Status EnsureRecording(const SceneSpec& spec, const std::string& path) {
  if (std::filesystem::exists(path) && std::filesystem::exists(path + ".tum")) return Status::Ok();
  sim::SimulationConfig c;
  c.scene = spec.scene;
  c.sensor = spec.sensor;
  c.motion = spec.motion;
  c.duration_s = kDurationS;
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

Sequence Decode(const SceneSpec& spec) {
  Sequence seq;
  const std::string path = CachePath(spec);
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
  seq.config.threads = 1;
  drivers::CaptureEvent event;
  Status st;
  while ((st = (*source)->Next(&event)).ok()) seq.events.push_back(event);
  if (st.code() != StatusCode::kEndOfStream) seq.error = st.ToString();
  return seq;
}

const Sequence& Load(const SceneSpec& spec) {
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
  std::vector<double> cpu_ms;  // per processed scan
  std::vector<ScanResult> results;
};

// Feeds every event; the CPU time of each call goes to the results it produced (evenly when one
// call produced several), as `sextant run` does with wall time.
PassFigures RunPass(const Sequence& seq, const OdometryConfig& config) {
  PassFigures f;
  auto odometry = Odometry::Create(config);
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
    for (std::size_t k = 0; k < produced; ++k) f.cpu_ms.push_back(pending / static_cast<double>(produced));
    if (produced > 0) pending = 0.0;
  }
  return f;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// APE RMSE after SE(3) alignment of the scan-end poses; -1 when the evaluation fails.
double ApeRmse(const Sequence& seq, const PassFigures& f) {
  std::vector<Pose> estimate;
  for (const ScanResult& r : f.results) estimate.push_back(r.state.pose);
  const auto eval = EvaluateTrajectories(seq.ground_truth, estimate, EvaluationOptions{});
  return eval ? eval->ape_trans.rmse : -1.0;
}

void SetCounters(benchmark::State& state, const Sequence& seq, const PassFigures& f) {
  std::vector<double> wall;
  double stage[4] = {0, 0, 0, 0};
  double divergences = 0, degenerate = 0, rejected = 0, updated = 0;
  for (const ScanResult& r : f.results) {
    wall.push_back(static_cast<double>(r.stage_times.total_ns) * 1e-6);
    stage[0] += static_cast<double>(r.stage_times.propagate_ns) * 1e-6;
    stage[1] += static_cast<double>(r.stage_times.preprocess_ns) * 1e-6;
    stage[2] += static_cast<double>(r.stage_times.update_ns) * 1e-6;
    stage[3] += static_cast<double>(r.stage_times.map_ns) * 1e-6;
    divergences += r.diverged ? 1 : 0;
    rejected += r.rejected ? 1 : 0;
    if (r.first_scan || r.matches == 0) continue;
    ++updated;
    degenerate += (r.degenerate_position + r.degenerate_rotation > 0) ? 1 : 0;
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
  state.counters["ape_rmse_m"] = ApeRmse(seq, f);
  state.counters["divergences"] = divergences;
  state.counters["rejected"] = rejected;
  state.counters["degenerate_share"] = degenerate / std::max(1.0, updated);
}

// Every method off, then `method` ("baseline" or KEY=VALUE) on top.
Status MethodConfig(const std::string& method, OdometryConfig* c) {
  for (const char* key : {"adaptive_voxel", "range_image_filter", "stability_weighting", "degeneracy_remap"}) {
    if (Status s = SetOdometryOption(c, key, "false"); !s.ok()) return s;
  }
  if (method == "baseline") return Status::Ok();
  const std::size_t eq = method.find('=');
  return SetOdometryOption(c, method.substr(0, eq), method.substr(eq + 1));
}

void BM_Ablation(benchmark::State& state, const SceneSpec& spec, const std::string& method) {
  const Sequence& seq = Load(spec);
  if (!seq.error.empty()) {
    state.SkipWithError(seq.error.c_str());
    return;
  }
  OdometryConfig config = seq.config;
  if (const Status st = MethodConfig(method, &config); !st.ok()) {
    state.SkipWithError(st.ToString().c_str());
    return;
  }
  PassFigures last;
  for (auto _ : state) {
    last = RunPass(seq, config);
    benchmark::DoNotOptimize(last.results.data());
  }
  if (last.results.empty()) {
    state.SkipWithError("the engine produced no scan result");
    return;
  }
  SetCounters(state, seq, last);
}

void RegisterAll() {
  const std::vector<SceneSpec> handheld = {
      {"office", "office", "vlp16", "handheld", 0.0},
      {"long_corridor", "long_corridor", "vlp16", "handheld", 0.0},
      {"tunnel_dust", "tunnel", "vlp16", "handheld", 0.05},
      {"field", "field", "vlp16", "handheld", 0.0},
      {"forest", "forest", "vlp16", "handheld", 0.0},
  };
  const std::vector<std::string> methods = {"baseline", "adaptive_voxel=true", "range_image_filter=true",
                                            "stability_weighting=true", "degeneracy_remap=true"};
  // The ground option is for ground vehicles: the street gate's HDL-32E and the field.
  const std::vector<SceneSpec> vehicle = {
      {"street_hdl32e_vehicle", "street", "hdl32e", "vehicle", 0.0},
      {"field_vehicle", "field", "vlp16", "vehicle", 0.0},
  };
  const std::vector<std::string> ground = {"baseline", "ground_weight=0.5", "ground_weight=2", "ground_weight=5"};
  auto add = [](const SceneSpec& spec, const std::string& method) {
    const std::string name = "BM_Ablation/" + spec.name + "/" + method;
    benchmark::RegisterBenchmark(name.c_str(), BM_Ablation, spec, method)
        ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
  };
  for (const SceneSpec& spec : handheld) {
    for (const std::string& method : methods) add(spec, method);
  }
  for (const SceneSpec& spec : vehicle) {
    for (const std::string& method : ground) add(spec, method);
  }
}

}  // namespace
}  // namespace sextant

int main(int argc, char** argv) {
  sextant::RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
