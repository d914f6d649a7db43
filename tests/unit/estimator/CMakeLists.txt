sextant_add_gtest(sextant_estimator_test nav_state_test.cpp imu_propagation_test.cpp
                  point_to_plane_test.cpp iterated_update_test.cpp static_initializer_test.cpp
                  deskew_test.cpp local_map_test.cpp worker_pool_test.cpp map_insert_test.cpp
                  map_skip_test.cpp background_job_test.cpp scan_matcher_test.cpp
                  LIBS sextant::sdk Eigen3::Eigen)
target_include_directories(sextant_estimator_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
