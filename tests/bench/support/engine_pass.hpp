// Shared by the engine benchmarks (tests/bench/odometry, tests/bench/ablation): a simulated
// sequence decoded into memory once per process, one pass of the engine over it with the CPU
// time of each call attributed to the scans it produced, and the per-scan counters.
// Thread-safety: setup helpers for a benchmark's main thread only (Load caches in a static map).
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sextant/drivers/capture_source.hpp"
#include "sextant/odometry.hpp"
#include "sextant/trajectory.hpp"

namespace sextant::bench {

/// One simulated sequence (`sextant sim` arguments, seed 1).
struct SimSequenceSpec {
  std::string name;     ///< unique per bench program: names the cached recording
  std::string scene;    ///< sextant sim --scene
  std::string sensor;   ///< sextant sim --sensor
  std::string motion;   ///< sextant sim --motion
  double duration_s = 10.0;  ///< sextant sim --duration
  double dust = 0.0;    ///< sextant sim --dust, particles per metre of beam
};

/// A sequence decoded into memory with its ground truth, ready to feed.
struct SimSequence {
  std::vector<drivers::CaptureEvent> events;
  std::vector<Pose> ground_truth;
  OdometryConfig config;  ///< defaults plus the recording's metadata settings, as `sextant run`
  std::string error;      ///< non-empty: setup failed
};

/// Simulates `spec` unless `<temp>/<prefix>_<name>_<duration>s.pcap` (and .tum) exist, then decodes
/// it; cached per process by name.
const SimSequence& LoadSimSequence(const std::string& prefix, const SimSequenceSpec& spec);

/// What one pass over a sequence measured.
struct PassFigures {
  std::vector<double> cpu_ms;  ///< per processed scan: process CPU time of the calls producing it
  std::vector<ScanResult> results;  ///< without their deskewed points
};

/// Makes the engine of a pass (Odometry::Create by default).
using EngineFactory = std::function<Result<std::unique_ptr<Odometry>>(const OdometryConfig&)>;

/// create(config) and every event fed; the CPU time of each call goes to the results it
/// produced (evenly when one call produced several), as `sextant run` does with wall time.
PassFigures RunEnginePass(const std::vector<drivers::CaptureEvent>& events, const OdometryConfig& config,
                          const EngineFactory& create = {});

/// Runs one engine pass per benchmark iteration and returns the last; when it produced no scan
/// result the benchmark is skipped with an error and the returned figures are empty.
PassFigures TimeEnginePasses(benchmark::State& state, const std::vector<drivers::CaptureEvent>& events,
                             const OdometryConfig& config, const EngineFactory& create = {});

/// The q-quantile (nearest rank) of `v`; 0 when empty.
double Quantile(std::vector<double> v, double q);

/// Counters scans, cpu_median_ms/p99_ms, wall_median_ms/p99_ms (ScanResult stage total) and the
/// mean stage times propagate_ms / preprocess_ms / update_ms / map_ms.
void SetEngineCounters(benchmark::State& state, const PassFigures& f);

}  // namespace sextant::bench
