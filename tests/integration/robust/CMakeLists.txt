# Issue #11's robustness methods inside the engine, on the synthetic room.
sextant_add_gtest(sextant_robust_integration_test robust_engine_test.cpp
                  LIBS sextant::sdk Eigen3::Eigen LABELS integration)
