# The C ABI from C++ (gtest) and from plain C99 (a program that exits non-zero on failure). The
# C++ tests compare with the C++ classes the ABI wraps, so they link the static libraries too
# (their symbols are hidden inside libsextant.so: no clash).
sextant_add_gtest(sextant_capi_test
  capi_test.cpp
  capi_capture_test.cpp
  capi_config_test.cpp
  capi_latency_histogram_test.cpp
  ${PROJECT_SOURCE_DIR}/capi/src/latency_histogram.cpp
  capi_live_test.cpp
  capi_livox_test.cpp
  capi_odometry_test.cpp
  capi_recorder_test.cpp
  capi_scan_test.cpp
  capi_udp_test.cpp
  capi_velodyne_test.cpp
  LIBS sextant::sextant sextant::drivers sextant::sdk Eigen3::Eigen)
target_include_directories(sextant_capi_test PRIVATE ${PROJECT_SOURCE_DIR}/capi/src)  # internal pieces

# Replaces the global operator new, so it is a program of its own.
sextant_add_gtest(sextant_capi_alloc_failure_test capi_alloc_failure_test.cpp LIBS sextant::sextant)

add_executable(sextant_capi_c_test capi_c_test.c)
set_target_properties(sextant_capi_c_test PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(sextant_capi_c_test PRIVATE sextant::sextant sextant_test_warnings)
add_test(NAME capi.c99_program COMMAND sextant_capi_c_test)
set_tests_properties(capi.c99_program PROPERTIES LABELS unit)

# Only sextant_* symbols leave the shared library.
add_test(NAME capi.exports_only_sextant_symbols
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:sextant> -DNM=${CMAKE_NM}
                 -P ${PROJECT_SOURCE_DIR}/tests/cmake/check_exports.cmake)
set_tests_properties(capi.exports_only_sextant_symbols PROPERTIES LABELS unit)

# The exported symbols are exactly the committed list (an ABI change must be deliberate).
add_test(NAME capi.exported_symbols_match_list
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:sextant> -DNM=${CMAKE_NM}
                 -DEXPECTED=${PROJECT_SOURCE_DIR}/capi/sextant.symbols
                 -P ${PROJECT_SOURCE_DIR}/tests/cmake/check_symbol_list.cmake)
set_tests_properties(capi.exported_symbols_match_list PROPERTIES LABELS unit)
