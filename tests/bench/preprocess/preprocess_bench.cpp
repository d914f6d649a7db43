// The preprocess stage alone (estimator::ScanPreprocessor, the engine's default path: blind cut,
// point_filter_num 3 per ring, deskew, 0.5 m voxel filter) over 40 scans of the bench sequences
// (the odometry bench's cached recordings), with a pool of 1 or 2 threads (the argument). The
// knots are a synthetic drive (10 m/s, turning at 0.3 rad/s, IMU at 200 Hz): the deskew's cost
// does not depend on the motion. Time: wall per scan (UseRealTime; the stage's latency is what
// the second thread shortens); the CPU column is the calling thread's. Counters: points_in and
// points_out per scan.
#include <benchmark/benchmark.h>

#include <vector>

#include "engine_pass.hpp"
#include "estimator/scan_preprocessor.hpp"
#include "math/so3.hpp"

namespace sextant {
namespace {

constexpr std::size_t kScans = 40;

std::vector<Scan> SomeScans(const bench::SimSequence& seq) {
  std::vector<Scan> scans;
  for (const drivers::CaptureEvent& e : seq.events) {
    if (e.kind != drivers::CaptureEvent::Kind::kScan) continue;
    if (scans.size() == kScans) break;
    scans.push_back(e.scan);
  }
  return scans;
}

std::vector<estimator::ImuKnot> DriveKnots(const Scan& scan) {
  std::vector<estimator::ImuKnot> knots;
  for (TimeNs t = scan.start_time - 2'000'000; t <= scan.end_time; t += 5'000'000) {
    const double s = NsToSeconds(t - scan.start_time);
    estimator::ImuKnot k;
    k.t = t;
    k.rotation = math::Exp(Eigen::Vector3d(0.0, 0.0, 0.3 * s));
    k.position = Eigen::Vector3d(10.0 * s, 0.0, 0.0);
    k.velocity = Eigen::Vector3d(10.0, 0.0, 0.0);
    k.omega = Eigen::Vector3d(0.01, -0.02, 0.3);
    k.accel_world = Eigen::Vector3d(0.1, 0.0, 0.0);
    knots.push_back(k);
  }
  return knots;
}

void BM_Preprocess(benchmark::State& state, bench::SimSequenceSpec spec) {
  const bench::SimSequence& seq = bench::LoadSimSequence("sextant_odometry_bench", spec);
  if (!seq.error.empty()) {
    state.SkipWithError(seq.error.c_str());
    return;
  }
  const std::vector<Scan> scans = SomeScans(seq);
  std::vector<std::vector<estimator::ImuKnot>> knots;
  for (const Scan& s : scans) knots.push_back(DriveKnots(s));
  estimator::ScanPreprocessOptions options;
  options.blind = seq.config.blind;
  options.point_filter_num = static_cast<std::uint32_t>(seq.config.point_filter_num);
  options.voxel_leaf = static_cast<float>(seq.config.filter_size_surf);
  estimator::WorkerPool pool(static_cast<std::size_t>(state.range(0)));
  estimator::ScanPreprocessor preprocessor(options, &pool);
  const estimator::NavState nav;
  estimator::PreprocessedScan out;
  double points_in = 0.0;
  double points_out = 0.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < scans.size(); ++i) {
      preprocessor.Run(scans[i], scans[i].start_time, scans[i].end_time, knots[i], nav, &out);
      points_in += static_cast<double>(scans[i].points.size());
      points_out += static_cast<double>(out.points.size());
    }
  }
  const double n = static_cast<double>(state.iterations() * scans.size());
  state.counters["points_in"] = points_in / n;
  state.counters["points_out"] = points_out / n;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * scans.size()));
}

BENCHMARK_CAPTURE(BM_Preprocess, hdl32e_street_vehicle, bench::SimSequenceSpec{"hdl32e_street_vehicle", "street", "hdl32e", "vehicle", 15.0, 0.0})
    ->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Preprocess, avia_office_handheld, bench::SimSequenceSpec{"avia_office_handheld", "office", "avia", "handheld", 15.0, 0.0})
    ->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sextant
BENCHMARK_MAIN();
