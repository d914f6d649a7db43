# The `sextant` command line. tool_support holds the pieces tests link too.
# Sources are globbed so that each subcommand (sextant/cmd_*.cpp) and helper (common/*.cpp) is
# one new file and no shared list to edit.
file(GLOB _tool_support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sextant/*.cpp)
add_library(sextant_tool_support STATIC ${_tool_support_sources})
target_include_directories(sextant_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sextant_tool_support PUBLIC sextant::drivers sextant::sdk PRIVATE sextant_warnings)

# The simulator (`sextant sim`, tools/sim): scenes, motions, IMU and LiDAR models, packet output.
# Tests link it too. Globbed like the rest: one file per concept.
file(GLOB _sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(sextant_sim STATIC ${_sim_sources})
target_include_directories(sextant_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sextant_sim PUBLIC sextant::drivers sextant::sdk Eigen3::Eigen PRIVATE sextant_warnings)

add_executable(sextant_cli ${_cli_sources})
set_target_properties(sextant_cli PROPERTIES OUTPUT_NAME sextant)
# ${PROJECT_SOURCE_DIR}/drivers: the library's internal pipeline/live_imu_reader.hpp, the one IMU
# reading thread (`record --imu` and `imu` use it as the live pipeline does).
target_include_directories(sextant_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/drivers)
target_link_libraries(sextant_cli PRIVATE sextant_tool_support sextant_sim sextant::drivers sextant::sdk
                                          CLI11::CLI11 sextant_warnings)
install(TARGETS sextant_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
