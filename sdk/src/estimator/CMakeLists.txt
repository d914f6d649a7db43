# The filter: state on the manifold, IMU propagation (more of the engine arrives with issue #9).
target_sources(sextant_sdk PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/nav_state.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/imu_propagation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/point_to_plane.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/iterated_update.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/degeneracy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stability_weights.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/static_initializer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/deskew.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scan_preprocessor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scan_matcher.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/worker_pool.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/background_job.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/local_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/map_insert.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/registration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/odometry_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/odometry.cpp)
