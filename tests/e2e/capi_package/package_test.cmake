cmake_policy(VERSION 3.25)
# Installs the sdk component of BUILD_DIR into WORK/prefix, then builds the consumer against the
# installed tree only, four ways, and runs each: cc + pkg-config (shared, and static with
# --static), a CMake project with find_package(Sextant) for the shared library (with Sextant's own
# dependencies made unfindable: a shared consumer must not need them), and with COMPONENTS static.
# Inputs: BUILD_DIR WORK SOURCE (consumer dir) CC GENERATOR SAN_FLAGS (may be empty).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(prefix "${WORK}/prefix")

function(expect_not_linked_to_libsextant program)
  execute_process(COMMAND ldd "${program}" OUTPUT_VARIABLE deps)
  if(deps MATCHES "libsextant")
    message(FATAL_ERROR "${program} links libsextant.so dynamically:\n${deps}")
  endif()
endfunction()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --component sdk --prefix "${prefix}")
file(GLOB_RECURSE pc_files "${prefix}/*/sextant.pc")
list(LENGTH pc_files n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one installed sextant.pc, found: ${pc_files}")
endif()
get_filename_component(pc_dir "${pc_files}" DIRECTORY)
get_filename_component(libdir "${pc_dir}" DIRECTORY)
foreach(needed sextant.h sextant_version.h)
  if(NOT EXISTS "${prefix}/include/${needed}")
    message(FATAL_ERROR "${needed} not installed")
  endif()
endforeach()

# 1. cc $(pkg-config --cflags --libs sextant): Libs is -L<prefix>/lib -lsextant and nothing else.
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
run(pkg-config --libs sextant)
string(STRIP "${run_output}" pc_libs)
if(NOT pc_libs MATCHES "^-L${prefix}/[^ ]*lib -lsextant$")
  message(FATAL_ERROR "pkg-config --libs sextant is not just the installed -lsextant: ${pc_libs}")
endif()
run(pkg-config --cflags sextant)
string(STRIP "${run_output}" pc_cflags)
if(pc_cflags MATCHES "[Ee]igen" OR NOT pc_cflags MATCHES "^-I${prefix}/[^ ]*include( |$)")
  message(FATAL_ERROR "sextant.pc's Cflags: ${pc_cflags}")
endif()
separate_arguments(pc_list UNIX_COMMAND "${pc_cflags} ${pc_libs}")
separate_arguments(san_list UNIX_COMMAND "${SAN_FLAGS}")
run(${CC} -std=c99 -Wall -Wextra -Werror ${san_list} "${SOURCE}/consumer.c" ${pc_list}
    "-Wl,-rpath,${libdir}" -o "${WORK}/consumer_pkgconfig")
run("${WORK}/consumer_pkgconfig")
message(STATUS "pkg-config consumer: ${run_output}")

# The static case: the libraries with a .pc of their own are Requires.private (no bare -lpcap
# or -lzstd in Libs.private), the archives and the C++ runtime Libs.private; and those flags
# really link libsextant.a (named explicitly: -lsextant would pick the .so).
run(pkg-config --print-requires-private sextant)
foreach(module libpcap libzstd)
  if(NOT run_output MATCHES "${module}")
    message(FATAL_ERROR "sextant.pc's Requires.private lacks ${module}: ${run_output}")
  endif()
endforeach()
file(READ "${pc_files}" pc_text)
if(pc_text MATCHES "Libs.private:[^\n]*-l(pcap|zstd|hidapi|usb)")
  message(FATAL_ERROR "sextant.pc names a library with its own .pc in Libs.private:\n${pc_text}")
endif()
run(pkg-config --static --libs sextant)
string(STRIP "${run_output}" pc_static)
if(NOT pc_static MATCHES "-lsextant -lsextant_drivers -lsextant_sdk .*-lstdc\\+\\+" OR NOT pc_static MATCHES "-lpcap"
   OR NOT pc_static MATCHES "-lzstd")
  message(FATAL_ERROR "pkg-config --static lacks the private libraries: ${pc_static}")
endif()
# --static means a fully static link: it also expands the system libraries' own private
# dependencies (libpcap -> dbus -> systemd, libusb -> udev), whose development files a machine
# may lack; link only when every -l resolves, else say what is missing.
string(REGEX MATCHALL "-l[^ :]+" static_libs "${pc_static}")
set(unresolved "")
foreach(flag IN LISTS static_libs)
  string(SUBSTRING "${flag}" 2 -1 name)
  execute_process(COMMAND ${CC} -print-file-name=lib${name}.so OUTPUT_VARIABLE so OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CC} -print-file-name=lib${name}.a OUTPUT_VARIABLE ar OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${so}" AND NOT IS_ABSOLUTE "${ar}" AND NOT name MATCHES "^sextant")
    list(APPEND unresolved "${flag}")
  endif()
endforeach()
if(unresolved)
  message(STATUS "pkg-config --static link not tried: this machine lacks ${unresolved}")
else()
  string(REPLACE "-lsextant " "-l:libsextant.a " pc_static_archive "${pc_static}")
  separate_arguments(pc_static_list UNIX_COMMAND "${pc_cflags} ${pc_static_archive}")
  run(${CC} -std=c99 -Wall -Wextra -Werror ${san_list} "${SOURCE}/consumer.c" ${pc_static_list}
      -o "${WORK}/consumer_pkgconfig_static")
  run("${WORK}/consumer_pkgconfig_static")
  expect_not_linked_to_libsextant("${WORK}/consumer_pkgconfig_static")
endif()

# 2. find_package(Sextant) for the shared library needs none of the static libraries'
#    dependencies: configure with pkg-config, zstd and Threads made unfindable.
set(no_deps -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_zstd=ON
            -DCMAKE_DISABLE_FIND_PACKAGE_Threads=ON)
set(build "${WORK}/cmake_consumer_shared")
run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}" -DKIND=shared
    ${no_deps} "-DCMAKE_C_FLAGS=${SAN_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SAN_FLAGS}")
run(${CMAKE_COMMAND} --build "${build}")
run("${build}/consumer")
message(STATUS "find_package shared consumer: ${run_output}")

# 3. COMPONENTS static: finds the dependencies and links libsextant.a ...
set(build "${WORK}/cmake_consumer_static")
run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}" -DKIND=static
    "-DCMAKE_C_FLAGS=${SAN_FLAGS}" "-DCMAKE_CXX_FLAGS=${SAN_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SAN_FLAGS}")
run(${CMAKE_COMMAND} --build "${build}")
run("${build}/consumer_static")
message(STATUS "find_package static consumer: ${run_output}")
expect_not_linked_to_libsextant("${build}/consumer_static")
# ... and without them says what is missing (the check above is not vacuous).
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/cmake_consumer_static_nodeps" -G "${GENERATOR}"
                        "-DCMAKE_PREFIX_PATH=${prefix}" -DKIND=static ${no_deps}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "static Sextant libraries need: [^\n]*pkg-config")
  message(FATAL_ERROR "COMPONENTS static without its dependencies did not fail naming them (${rc}):\n${out}\n${err}")
endif()
file(REMOVE_RECURSE "${WORK}")
