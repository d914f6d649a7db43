# pkg-config file for the C ABI (sextant.pc): `pkg-config --cflags --libs sextant` for the shared
# library, `pkg-config --static --cflags --libs sextant` for libsextant.a (the engine and driver
# archives, the C++ runtime and the system libraries they need).
# The system libraries with a .pc of their own (libpcap, libzstd, hidapi-hidraw, libusb-1.0) are
# Requires.private, so `--static` gets their exact flags (and their own private dependencies,
# e.g. libpcap's dbus) from their .pc files; the Sextant archives and the C++ runtime, which have
# none, are Libs.private. (pkg-config also adds a Requires.private module's Cflags to a shared
# build: hidapi's and libusb's include directories, harmless for a consumer of sextant.h.)
set(SEXTANT_PC_REQUIRES_PRIVATE "libpcap, libzstd")
if(SEXTANT_HAVE_HID)
  string(APPEND SEXTANT_PC_REQUIRES_PRIVATE ", hidapi-hidraw")
endif()
if(SEXTANT_HAVE_USB)
  string(APPEND SEXTANT_PC_REQUIRES_PRIVATE ", libusb-1.0")
endif()
# Relocatable: the prefix is found from the .pc file's own place, so an installed tree can move
# (and tests install into a temporary prefix).
file(RELATIVE_PATH SEXTANT_PC_PREFIX_FROM_PCFILEDIR "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
configure_file(sextant.pc.in "${PROJECT_BINARY_DIR}/pkgconfig/sextant.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/pkgconfig/sextant.pc"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT sdk)
