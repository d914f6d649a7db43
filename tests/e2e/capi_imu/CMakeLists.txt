# The C ABI's live IMU source from plain C99 (imu_source_c), driven by a gtest that plays an
# Xsens device on a pseudo-terminal.
add_executable(sextant_capi_imu_source_c imu_source_c.c)
set_target_properties(sextant_capi_imu_source_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(sextant_capi_imu_source_c PRIVATE sextant::sextant sextant_test_warnings)

sextant_add_gtest(sextant_capi_imu_source_test imu_source_test.cpp LIBS sextant::sextant LABELS e2e)
target_link_libraries(sextant_capi_imu_source_test PRIVATE util)  # openpty
target_compile_definitions(sextant_capi_imu_source_test PRIVATE
  SEXTANT_IMU_SOURCE_C="$<TARGET_FILE:sextant_capi_imu_source_c>"
  SEXTANT_EXAMPLE_IMU_PRINT="$<TARGET_FILE:sextant_example_imu_print>")
add_dependencies(sextant_capi_imu_source_test sextant_capi_imu_source_c sextant_example_imu_print)
