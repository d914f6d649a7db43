# Issue #11 end to end on short simulated VLP-16 sequences: the corridor is flagged degenerate
# along its axis (the office is not), and the tunnel in airborne dust does not diverge.
if(NOT SEXTANT_BUILD_TOOLS)
  return()
endif()
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/robust_e2e.sh)
function(sextant_robust_e2e name)
  add_test(NAME e2e.robust.${name}
           COMMAND bash ${_script} $<TARGET_FILE:sextant_cli> ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(e2e.robust.${name} PROPERTIES LABELS "e2e;robust" TIMEOUT 600)
endfunction()
sextant_robust_e2e(long_corridor_degenerate degenerate long_corridor 4 0.8 1.0 0.1)
sextant_robust_e2e(office_not_degenerate degenerate office 4 0.0 0.1 0.1)
sextant_robust_e2e(dusty_tunnel dust 4 0.05 0.5)
