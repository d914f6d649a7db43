// estimator::WorkerPool with 1 or 2 threads (the argument), wall time per job (UseRealTime: the
// engine waits for the job; the CPU column is the calling thread's).
// - RoundTrip: a job of empty tasks, i.e. the wake-up and hand-back alone. With 2 threads the
//   old fixed task->thread rule waited for the worker to wake; the caller now runs what no
//   worker has started.
// - Blocks: 2 x 64 blocks of ~1 µs claimed through an atomic counter (the scan matcher's way),
//   about the size of a small scan's iterate, where a late worker's wake-up is a large part.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdint>

#include "estimator/worker_pool.hpp"

namespace sextant::estimator {
namespace {

void BM_RoundTrip(benchmark::State& state) {
  WorkerPool pool(static_cast<std::size_t>(state.range(0)));
  std::atomic<std::uint64_t> ran{0};
  for (auto _ : state) pool.Run(pool.size(), [&](std::size_t) { ran.fetch_add(1, std::memory_order_relaxed); });
  benchmark::DoNotOptimize(ran.load());
}
BENCHMARK(BM_RoundTrip)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

// About 1 µs of dependent floating-point work.
double Spin(double x) {
  for (int i = 0; i < 250; ++i) x = x * 0.999999 + 1e-9;
  return x;
}

void BM_Blocks(benchmark::State& state) {
  constexpr std::size_t kBlocks = 128;
  WorkerPool pool(static_cast<std::size_t>(state.range(0)));
  std::atomic<double> sink{0.0};
  for (auto _ : state) {
    std::atomic<std::size_t> next{0};
    pool.Run(pool.size(), [&](std::size_t) {
      double x = 1.0;
      for (std::size_t b = next.fetch_add(1); b < kBlocks; b = next.fetch_add(1)) x = Spin(x);
      sink.store(x, std::memory_order_relaxed);
    });
  }
  benchmark::DoNotOptimize(sink.load());
}
BENCHMARK(BM_Blocks)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace sextant::estimator

BENCHMARK_MAIN();
