# The C ABI's live odometry (sextant_live_*) from plain C99 on loopback: a simulated capture
# re-emitted by `sextant replay` into the handle, compared with offline sextant_run_capture runs
# (equal), and a LiDAR pause reported as loss and return (silence).
if(NOT SEXTANT_BUILD_TOOLS)
  return()
endif()
add_executable(sextant_capi_live_c live_c.c)
set_target_properties(sextant_capi_live_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(sextant_capi_live_c PRIVATE sextant::sextant sextant_test_warnings m)

foreach(case IN ITEMS equal silence)
  add_test(NAME e2e.capi_live.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/capi_live_e2e.sh ${case} $<TARGET_FILE:sextant_cli>
                   $<TARGET_FILE:sextant_capi_live_c> ${CMAKE_CURRENT_BINARY_DIR}/work_${case})
  set_tests_properties(e2e.capi_live.${case} PROPERTIES LABELS "e2e;capi" TIMEOUT 180 RUN_SERIAL TRUE)
endforeach()
