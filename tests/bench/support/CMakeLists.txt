# What the engine benchmarks share: simulated sequences decoded into memory, one timed pass of the
# engine over them, and the per-scan counters (odometry and ablation benches).
add_library(sextant_bench_engine STATIC engine_pass.cpp)
target_include_directories(sextant_bench_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sextant_bench_engine PUBLIC benchmark::benchmark sextant_sim sextant::sdk sextant::drivers
  PRIVATE sextant_test_warnings)
