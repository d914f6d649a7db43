# Scan preprocessing: voxel filter, adaptive voxel filter, range-image segmentation.
sextant_add_gtest(sextant_preprocess_test
  voxel_filter_test.cpp adaptive_voxel_filter_test.cpp range_image_segmentation_test.cpp ring_decimator_test.cpp
  scan_preprocessor_test.cpp
  LIBS sextant::sdk Eigen3::Eigen)
target_include_directories(sextant_preprocess_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
