# A consumer project: find_package(Sextant) from an installed tree. KIND=shared links the shared
# C ABI library and needs nothing but a C compiler (no dependency of Sextant's is looked for);
# KIND=static asks for the `static` component and links libsextant.a (Sextant::sextant_static,
# whose C++ archives need the C++ linker: hence CXX).
cmake_minimum_required(VERSION 3.16)
set(KIND "shared" CACHE STRING "shared or static")
if(KIND STREQUAL "static")
  project(sextant_consumer_static LANGUAGES C CXX)
  find_package(Sextant 0 REQUIRED CONFIG COMPONENTS static)
  add_executable(consumer_static consumer.c)
  target_link_libraries(consumer_static PRIVATE Sextant::sextant_static)
else()
  project(sextant_consumer LANGUAGES C)
  find_package(Sextant 0 REQUIRED CONFIG)
  if(TARGET Sextant::sextant_static OR TARGET Sextant::sdk)
    message(FATAL_ERROR "the shared-only package imported the static targets")
  endif()
  add_executable(consumer consumer.c)
  target_link_libraries(consumer PRIVATE Sextant::sextant)
endif()
