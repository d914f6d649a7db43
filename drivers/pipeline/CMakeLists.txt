# Capture source (capture_source.hpp): a capture opened as scans + IMU samples in lockstep.
target_sources(sextant_drivers PRIVATE
  capture_metadata.cpp
  capture_setup.cpp
  capture_source.cpp
  imu_record_stream.cpp
  lidar_selection.cpp
  lidar_stream.cpp
  lidar_stream_livox.cpp
  lidar_stream_velodyne.cpp)

# Live pipeline (live_pipeline.hpp): receiving threads → merge → the decoders above → bounded queue.
target_sources(sextant_drivers PRIVATE
  live_decoder.cpp
  live_event_queue.cpp
  live_frame.cpp
  live_imu_reader.cpp
  live_merge.cpp
  live_pipeline.cpp)
