# The engine's worker pool alone (estimator::WorkerPool): the round trip of a job, and a job of
# small blocks claimed by whichever thread is free (the scan matcher's pattern).
sextant_add_benchmark(sextant_worker_pool_bench worker_pool_bench.cpp LIBS sextant::sdk)
target_include_directories(sextant_worker_pool_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
