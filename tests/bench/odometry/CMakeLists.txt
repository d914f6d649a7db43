# The LIO engine over whole simulated sequences (issue #9 speed gates): per-scan median / p99 and
# the per-stage breakdown as counters.
sextant_add_benchmark(sextant_odometry_bench odometry_bench.cpp LIBS sextant_bench_engine)
target_include_directories(sextant_odometry_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)  # estimator/engine_options.hpp
