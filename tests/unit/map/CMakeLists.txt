# Incremental map tests (issue #7). The maps are engine-internal: include sdk/src.
sextant_add_gtest(sextant_map_test
  map_property_test.cpp
  ikd_tree_test.cpp
  ikd_hinted_insert_test.cpp
  ikd_box_code_test.cpp
  ikd_node_pool_test.cpp
  ivox_map_test.cpp
  map_config_test.cpp
  map_geometry_test.cpp
  voxel_hash_test.cpp
  LIBS sextant::sdk)
target_include_directories(sextant_map_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)
