# `sextant run --live` end to end on loopback: a short simulated capture re-emitted with
# `sextant replay --to` into a live run, compared with offline runs; LiDAR silence and return;
# Livox Avia and Mid-360; libpcap capture on lo (--interface).
if(NOT SEXTANT_BUILD_TOOLS)
  return()
endif()
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/run_live_e2e.sh)
foreach(case IN ITEMS equal silence drops livox_avia livox_mid360 interface)
  add_test(NAME e2e.run_live.${case}
           COMMAND bash ${_script} ${case} $<TARGET_FILE:sextant_cli> ${CMAKE_CURRENT_BINARY_DIR}/work_${case})
  set_tests_properties(e2e.run_live.${case} PROPERTIES LABELS "e2e;cli" TIMEOUT 180 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)
endforeach()

# A serial IMU (a pty playing a still Xsens behind a symlink) unplugged and plugged back during
# a live run fed by `sextant replay --to`.
sextant_add_gtest(sextant_run_live_imu_replug_test run_live_imu_replug_test.cpp LABELS "e2e;cli")
target_link_libraries(sextant_run_live_imu_replug_test PRIVATE util)  # openpty
target_compile_definitions(sextant_run_live_imu_replug_test PRIVATE
  SEXTANT_CLI="$<TARGET_FILE:sextant_cli>" SEXTANT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(sextant_run_live_imu_replug_test sextant_cli)
