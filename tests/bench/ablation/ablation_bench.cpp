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

#include <algorithm>
#include <string>
#include <vector>

#include "engine_pass.hpp"
#include "sextant/evaluation.hpp"

namespace sextant {
namespace {

constexpr double kDurationS = 10.0;

// APE RMSE after SE(3) alignment of the scan-end poses; -1 when the evaluation fails.
double ApeRmse(const bench::SimSequence& seq, const bench::PassFigures& f) {
  std::vector<Pose> estimate;
  for (const ScanResult& r : f.results) estimate.push_back(r.state.pose);
  const auto eval = EvaluateTrajectories(seq.ground_truth, estimate, EvaluationOptions{});
  return eval ? eval->ape_trans.rmse : -1.0;
}

void SetCounters(benchmark::State& state, const bench::SimSequence& seq, const bench::PassFigures& f) {
  bench::SetEngineCounters(state, f);
  double divergences = 0, degenerate = 0, rejected = 0, updated = 0;
  for (const ScanResult& r : f.results) {
    divergences += r.diverged ? 1 : 0;
    rejected += r.rejected ? 1 : 0;
    if (r.first_scan || r.matches == 0) continue;
    ++updated;
    degenerate += (r.degenerate_position + r.degenerate_rotation > 0) ? 1 : 0;
  }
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

void BM_Ablation(benchmark::State& state, const bench::SimSequenceSpec& spec, const std::string& method) {
  const bench::SimSequence& seq = bench::LoadSimSequence("sextant_ablation_bench", spec);
  if (!seq.error.empty()) {
    state.SkipWithError(seq.error.c_str());
    return;
  }
  OdometryConfig config = seq.config;
  config.threads = 1;  // as the ablation script runs it
  if (const Status st = MethodConfig(method, &config); !st.ok()) {
    state.SkipWithError(st.ToString().c_str());
    return;
  }
  const bench::PassFigures last = bench::TimeEnginePasses(state, seq.events, config);
  if (last.results.empty()) return;  // skipped with the reason
  SetCounters(state, seq, last);
}

void RegisterAll() {
  const std::vector<bench::SimSequenceSpec> handheld = {
      {"office", "office", "vlp16", "handheld", kDurationS, 0.0},
      {"long_corridor", "long_corridor", "vlp16", "handheld", kDurationS, 0.0},
      {"tunnel_dust", "tunnel", "vlp16", "handheld", kDurationS, 0.05},
      {"field", "field", "vlp16", "handheld", kDurationS, 0.0},
      {"forest", "forest", "vlp16", "handheld", kDurationS, 0.0},
  };
  const std::vector<std::string> methods = {"baseline", "adaptive_voxel=true", "range_image_filter=true",
                                            "stability_weighting=true", "degeneracy_remap=true"};
  // The ground option is for ground vehicles: the street gate's HDL-32E and the field.
  const std::vector<bench::SimSequenceSpec> vehicle = {
      {"street_hdl32e_vehicle", "street", "hdl32e", "vehicle", kDurationS, 0.0},
      {"field_vehicle", "field", "vlp16", "vehicle", kDurationS, 0.0},
  };
  const std::vector<std::string> ground = {"baseline", "ground_weight=0.5", "ground_weight=2", "ground_weight=5"};
  auto add = [](const bench::SimSequenceSpec& spec, const std::string& method) {
    const std::string name = "BM_Ablation/" + spec.name + "/" + method;
    benchmark::RegisterBenchmark(name.c_str(), BM_Ablation, spec, method)
        ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
  };
  for (const bench::SimSequenceSpec& spec : handheld) {
    for (const std::string& method : methods) add(spec, method);
  }
  for (const bench::SimSequenceSpec& spec : vehicle) {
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
