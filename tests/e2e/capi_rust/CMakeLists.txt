# The Rust crates (capi/rust) against the freshly built libsextant: `cargo test --offline` (a real
# capture from ../shared and a synthetic recording), the Rust example checked against ground
# truth, and the committed bindgen output compared with a regeneration. Without cargo (or
# bindgen) the tests say they skip; under CI (CI set) that is a failure.
find_program(SEXTANT_CARGO cargo HINTS $ENV{HOME}/.cargo/bin /root/.cargo/bin)
find_program(SEXTANT_BINDGEN bindgen)

set(_preload "")
if("address" IN_LIST SEXTANT_SANITIZE)
  # The instrumented libsextant.so needs the ASan runtime first in an uninstrumented Rust program.
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _preload
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

add_test(NAME e2e.capi_rust_cargo_test
  COMMAND ${CMAKE_COMMAND}
    -DCARGO=${SEXTANT_CARGO}
    -DWORKSPACE=${PROJECT_SOURCE_DIR}/capi/rust
    -DLIB_DIR=$<TARGET_FILE_DIR:sextant>
    -DTARGET_DIR=${CMAKE_CURRENT_BINARY_DIR}/cargo-target
    -DHELPER=$<TARGET_FILE:sextant_synthetic_recording>
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
    -DSHARED_DIR=${SEXTANT_SHARED_DIR}
    -DPRELOAD=${_preload}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cargo_test.cmake)
# The same with Debian 12's own toolchain (cargo 1.65, rustc 1.63: the crates' rust-version),
# when it is installed beside a newer rustup one that the test above finds first.
set(SEXTANT_DEBIAN_CARGO /usr/bin/cargo)
if(NOT SEXTANT_CARGO STREQUAL SEXTANT_DEBIAN_CARGO)
  add_test(NAME e2e.capi_rust_cargo_test_debian_toolchain
    COMMAND ${CMAKE_COMMAND}
      -DCARGO=${SEXTANT_DEBIAN_CARGO} -DOPTIONAL=1
      -DWORKSPACE=${PROJECT_SOURCE_DIR}/capi/rust
      -DLIB_DIR=$<TARGET_FILE_DIR:sextant>
      -DTARGET_DIR=${CMAKE_CURRENT_BINARY_DIR}/cargo-target-debian
      -DHELPER=$<TARGET_FILE:sextant_synthetic_recording>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work-debian
      -DSHARED_DIR=${SEXTANT_SHARED_DIR}
      -DPRELOAD=${_preload}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cargo_test.cmake)
  set_tests_properties(e2e.capi_rust_cargo_test_debian_toolchain PROPERTIES
    LABELS e2e SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 900)
endif()
add_test(NAME e2e.capi_rust_bindings_up_to_date
  COMMAND ${CMAKE_COMMAND}
    -DBINDGEN=${SEXTANT_BINDGEN}
    -DSCRIPT=${PROJECT_SOURCE_DIR}/capi/rust/sextant-sys/generate-bindings.sh
    -DCOMMITTED=${PROJECT_SOURCE_DIR}/capi/rust/sextant-sys/src/bindings.rs
    -DGENERATED_INCLUDE=${SEXTANT_GENERATED_INCLUDE_DIR}
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bindings.rs
    -P ${CMAKE_CURRENT_SOURCE_DIR}/bindings_check.cmake)
set_tests_properties(e2e.capi_rust_cargo_test e2e.capi_rust_bindings_up_to_date PROPERTIES
  LABELS e2e SKIP_REGULAR_EXPRESSION "SKIPPED:")
set_tests_properties(e2e.capi_rust_cargo_test PROPERTIES TIMEOUT 900)
