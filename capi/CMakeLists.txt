# sextant::sextant: the shared library with the stable C ABI (include/sextant.h), and
# sextant_static (libsextant.a, the same objects) for consumers that link statically.
# Only sextant_* symbols are exported from the shared library (hidden visibility plus a linker
# version script); capi/sextant.symbols lists them and a test compares.

# One file per concept: the handle behind each group of sextant_* functions. Compiled once,
# position-independent and with hidden visibility, for both libraries.
add_library(sextant_capi_objects OBJECT
  src/capture.cpp
  src/config.cpp
  src/config_format.cpp
  src/imu_source.cpp
  src/imu_source_counters.cpp
  src/last_error.cpp
  src/latency_histogram.cpp
  src/live.cpp
  src/live_options.cpp
  src/livox_decoder.cpp
  src/log_bridge.cpp
  src/odometry.cpp
  src/odometry_result.cpp
  src/pcap_reader.cpp
  src/recorder.cpp
  src/recording_records.cpp
  src/run_capture.cpp
  src/scan.cpp
  src/udp_receiver.cpp
  src/velodyne_decoder.cpp
  src/version.cpp)
set_target_properties(sextant_capi_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(sextant_capi_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                        ${SEXTANT_GENERATED_INCLUDE_DIR})
target_link_libraries(sextant_capi_objects PRIVATE sextant::drivers sextant::sdk sextant_warnings)

foreach(lib IN ITEMS sextant sextant_static)
  if(lib STREQUAL "sextant")
    add_library(${lib} SHARED $<TARGET_OBJECTS:sextant_capi_objects>)
  else()
    add_library(${lib} STATIC $<TARGET_OBJECTS:sextant_capi_objects>)
  endif()
  target_include_directories(${lib}
    PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<BUILD_INTERFACE:${SEXTANT_GENERATED_INCLUDE_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
add_library(sextant::sextant ALIAS sextant)
add_library(sextant::sextant_static ALIAS sextant_static)

set_target_properties(sextant PROPERTIES
  EXPORT_NAME sextant
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sextant.map)
target_link_libraries(sextant PRIVATE sextant::drivers sextant::sdk)
target_link_options(sextant PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/sextant.map"
  "LINKER:--no-undefined")

# The static archive holds only the C ABI objects; the engine and drivers archives (installed
# beside it) and their system libraries come through its link interface (and sextant.pc's
# Libs.private / Requires.private).
set_target_properties(sextant_static PROPERTIES OUTPUT_NAME sextant EXPORT_NAME sextant_static)
target_link_libraries(sextant_static PUBLIC sextant::drivers sextant::sdk)
