# The whole engine on a synthetic ground-truth sequence (room, 16-ring LiDAR, exact IMU).
sextant_add_gtest(sextant_odometry_integration_test odometry_synthetic_test.cpp odometry_config_test.cpp
                  odometry_robustness_test.cpp odometry_lidar_only_test.cpp odometry_overlap_insert_test.cpp
                  LIBS sextant::sdk Eigen3::Eigen LABELS integration)
target_include_directories(sextant_odometry_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)  # estimator/engine_options.hpp
