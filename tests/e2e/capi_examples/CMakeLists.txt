# The C examples (tools/examples) built as a user would build them, and run: decoding a real
# capture from ../shared, and odometry over a synthetic recording checked against its truth.
# (imu_print runs in tests/e2e/capi_imu, against a simulated serial IMU.)
foreach(example IN ITEMS decode_pcap odometry_poses imu_print)
  add_executable(sextant_example_${example} ${PROJECT_SOURCE_DIR}/tools/examples/${example}.c)
  set_target_properties(sextant_example_${example} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_link_libraries(sextant_example_${example} PRIVATE sextant::sextant sextant_warnings)
endforeach()

add_executable(sextant_synthetic_recording synthetic_recording.cpp)
target_include_directories(sextant_synthetic_recording PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(sextant_synthetic_recording PRIVATE sextant::drivers sextant::sdk Eigen3::Eigen
                                                          sextant_test_warnings)

add_test(NAME e2e.capi_example_decode_pcap
  COMMAND ${CMAKE_COMMAND} -DMODE=decode -DEXAMPLE=$<TARGET_FILE:sextant_example_decode_pcap>
    -DINPUT=${SEXTANT_SHARED_DIR}/data/velodyne/vlp16_strongest_fw0x21_veloview_vlp-16-test-90deg-1-50-frames.pcap
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
add_test(NAME e2e.capi_example_odometry_poses
  COMMAND ${CMAKE_COMMAND} -DMODE=odometry -DEXAMPLE=$<TARGET_FILE:sextant_example_odometry_poses>
    -DHELPER=$<TARGET_FILE:sextant_synthetic_recording> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/odometry_example
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
set_tests_properties(e2e.capi_example_decode_pcap e2e.capi_example_odometry_poses PROPERTIES LABELS e2e)
set_tests_properties(e2e.capi_example_decode_pcap PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
