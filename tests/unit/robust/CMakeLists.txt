# Issue #11's robustness methods: degeneracy detection and remapping, stability weights, the
# range-image noise filter the engine uses, and the simulator's airborne dust.
sextant_add_gtest(sextant_robust_unit_test
  degeneracy_test.cpp stability_weights_test.cpp cluster_noise_filter_test.cpp
  LIBS sextant::sdk Eigen3::Eigen)
target_include_directories(sextant_robust_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
if(SEXTANT_BUILD_TOOLS)
  sextant_add_gtest(sextant_robust_dust_test dust_echo_test.cpp LIBS sextant_sim Eigen3::Eigen)
endif()
