# Scan preprocessing: voxel downsampling, the adaptive voxel filter and range-image segmentation
# (issue #11's methods from the underground-LIO paper).
target_sources(sextant_sdk PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/voxel_filter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_voxel_filter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/range_image_segmentation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cluster_noise_filter.cpp)
