# Issue #11's ablation as a Google Benchmark: the engine per scan on each ablation scene with the
# baseline and each robustness method on (tests/e2e/robust/ablation.sh keeps the scripted run).
sextant_add_benchmark(sextant_ablation_bench ablation_bench.cpp
  LIBS sextant_bench_engine)
