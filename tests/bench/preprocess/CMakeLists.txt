# The engine's preprocess stage alone (estimator::ScanPreprocessor: blind cut, ring decimation,
# deskew, voxel filter) on the scans of a simulated sequence, on 1 and 2 threads.
sextant_add_benchmark(sextant_preprocess_bench preprocess_bench.cpp LIBS sextant_bench_engine Eigen3::Eigen)
target_include_directories(sextant_preprocess_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
