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

#include <algorithm>

#include "engine_pass.hpp"
#include "estimator/engine_options.hpp"

namespace sextant {
namespace {

void SetCounters(benchmark::State& state, const bench::PassFigures& f) {
  bench::SetEngineCounters(state, f);
  double points = 0.0;
  double matches = 0.0;
  for (const ScanResult& r : f.results) {
    points += r.points_used;
    matches += r.matches;
  }
  const double n = std::max<double>(1.0, static_cast<double>(f.results.size()));
  state.counters["points_used"] = points / n;
  state.counters["matches"] = matches / n;
}

// overlap: OdometryConfig::overlap_map_insert, on by default (scan k's insert overlaps the return
// of its pose and scan k+1's propagate and preprocess; same poses). The wall per scan is from scan
// in to pose out (ScanResult::stage_times.total_ns): the insert is out of that path, and any wait
// for it is in the next scan's update. CPU per scan still holds all of the insert's CPU time. The
// *_sync_insert cases turn it off: their map stage holds the insert (the per-stage breakdown).
void BM_Odometry(benchmark::State& state, bench::SimSequenceSpec spec, bool overlap = true, bool serial_preprocess = false) {
  const bench::SimSequence& seq = bench::LoadSimSequence("sextant_odometry_bench", spec);
  if (!seq.error.empty()) {
    state.SkipWithError(seq.error.c_str());
    return;
  }
  OdometryConfig config = seq.config;
  config.threads = 2;  // as the gate asks
  config.overlap_map_insert = overlap;
  bench::EngineFactory create;
  if (serial_preprocess) {
    create = [](const OdometryConfig& c) {
      estimator::EngineOptions options;
      options.serial_preprocess = true;
      return estimator::CreateOdometry(c, options);
    };
  }
  const bench::PassFigures last = bench::TimeEnginePasses(state, seq.events, config, create);
  if (last.results.empty()) return;  // skipped with the reason
  SetCounters(state, last);
}

BENCHMARK_CAPTURE(BM_Odometry, vlp16_office_handheld, bench::SimSequenceSpec{"vlp16_office_handheld", "office", "vlp16", "handheld", 15.0, 0.0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, hdl32e_street_vehicle, bench::SimSequenceSpec{"hdl32e_street_vehicle", "street", "hdl32e", "vehicle", 15.0, 0.0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, avia_office_handheld, bench::SimSequenceSpec{"avia_office_handheld", "office", "avia", "handheld", 15.0, 0.0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
// The same sequences with the map insert inline (overlap_map_insert off): the stage breakdown.
BENCHMARK_CAPTURE(BM_Odometry, vlp16_office_handheld_sync_insert, bench::SimSequenceSpec{"vlp16_office_handheld", "office", "vlp16", "handheld", 15.0, 0.0}, false)
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, hdl32e_street_vehicle_sync_insert, bench::SimSequenceSpec{"hdl32e_street_vehicle", "street", "hdl32e", "vehicle", 15.0, 0.0}, false)
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, avia_office_handheld_sync_insert, bench::SimSequenceSpec{"avia_office_handheld", "office", "avia", "handheld", 15.0, 0.0}, false)
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
// The same sequences with the preprocess stage on the engine's thread only (EngineOptions::
// serial_preprocess; same poses): the A/B of the preprocess on the pool within one binary.
BENCHMARK_CAPTURE(BM_Odometry, hdl32e_street_vehicle_serial_preprocess, bench::SimSequenceSpec{"hdl32e_street_vehicle", "street", "hdl32e", "vehicle", 15.0, 0.0}, true, true)
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Odometry, avia_office_handheld_serial_preprocess, bench::SimSequenceSpec{"avia_office_handheld", "office", "avia", "handheld", 15.0, 0.0}, true, true)
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);

}  // namespace
}  // namespace sextant
BENCHMARK_MAIN();
