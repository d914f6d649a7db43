# The incremental maps (issue #7): ikd-Tree, iVox, brute force, behind map/point_map.hpp.
set(_map_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/brute_force_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ikd_node_pool.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ikd_rebuild_worker.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ikd_tree.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ikd_tree_compact.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ivox_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/map_config.cpp)
target_sources(sextant_sdk PRIVATE ${_map_sources})
# All maps and the brute-force oracle must round distances identically: no fused multiply-add.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${_map_sources} TARGET_DIRECTORY sextant_sdk
                              PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
