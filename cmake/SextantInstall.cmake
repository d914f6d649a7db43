# Install rules (component "sdk": libraries, headers, sextant.pc, the CMake package) and the CMake
# package: find_package(Sextant) gives Sextant::sextant (the C ABI, shared; no dependencies to
# find), and with COMPONENTS static also Sextant::sextant_static and the C++ libraries
# Sextant::sdk and Sextant::drivers (whose link interfaces need libpcap, zstd, hidapi, libusb).
# Two export sets keep the two apart. `cmake --install BUILD --component sdk` installs this part.
include(CMakePackageConfigHelpers)

install(TARGETS sextant
  EXPORT SextantTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk NAMELINK_COMPONENT sdk
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT sdk
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sextant_static sextant_sdk sextant_drivers sextant_dep_zstd
  EXPORT SextantStaticTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY sdk/include/ drivers/include/ capi/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT sdk)
install(FILES "${SEXTANT_GENERATED_INCLUDE_DIR}/sextant_version.h" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT sdk)
install(FILES "${SEXTANT_GENERATED_INCLUDE_DIR}/sextant/version.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sextant COMPONENT sdk)

set(SEXTANT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Sextant)
install(EXPORT SextantTargets NAMESPACE sextant:: DESTINATION ${SEXTANT_CMAKE_DIR} COMPONENT sdk)
install(EXPORT SextantStaticTargets NAMESPACE sextant:: DESTINATION ${SEXTANT_CMAKE_DIR} COMPONENT sdk)
configure_package_config_file(cmake/SextantConfig.cmake.in
  "${PROJECT_BINARY_DIR}/SextantConfig.cmake" INSTALL_DESTINATION ${SEXTANT_CMAKE_DIR})
configure_file(cmake/SextantStaticDependencies.cmake.in "${PROJECT_BINARY_DIR}/SextantStaticDependencies.cmake"
               @ONLY)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/SextantConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/SextantConfig.cmake" "${PROJECT_BINARY_DIR}/SextantConfigVersion.cmake"
              "${PROJECT_BINARY_DIR}/SextantStaticDependencies.cmake"
        DESTINATION ${SEXTANT_CMAKE_DIR} COMPONENT sdk)
