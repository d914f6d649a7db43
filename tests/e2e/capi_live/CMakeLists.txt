# The C ABI's live odometry (sextant_live_*) from plain C99 on loopback: a simulated capture
# re-emitted by `sextant replay` into the handle, compared with offline sextant_run_capture runs.
if(NOT SEXTANT_BUILD_TOOLS)
  return()
endif()
add_executable(sextant_capi_live_c live_c.c)
set_target_properties(sextant_capi_live_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(sextant_capi_live_c PRIVATE sextant::sextant sextant_test_warnings m)

add_test(NAME e2e.capi_live.equal_to_offline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/capi_live_e2e.sh $<TARGET_FILE:sextant_cli>
                 $<TARGET_FILE:sextant_capi_live_c> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(e2e.capi_live.equal_to_offline PROPERTIES LABELS "e2e;capi" TIMEOUT 180 RUN_SERIAL TRUE)
