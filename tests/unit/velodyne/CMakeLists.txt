sextant_add_gtest(sextant_velodyne_test
  calibration_test.cpp
  decoder_test.cpp
  edge_cases_test.cpp
  hdl64_corrections_test.cpp
  models_test.cpp
  position_test.cpp
  scan_test.cpp
  LIBS sextant::drivers)
sextant_add_gtest(sextant_velodyne_real_test
  real_capture_test.cpp
  LIBS sextant::drivers)
