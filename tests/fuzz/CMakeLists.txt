# Coverage-guided fuzzing of the preset loader and the MTL importer with libFuzzer, in the
# sanitizer tree when clang compiles it (as `make test` configures it): the libraries the fuzzers
# call (phonglab_core, phonglab_presets) get libFuzzer's coverage instrumentation on top of ASan
# and UBSan, and each fuzzer is its one source linked with them, so nothing is compiled twice for
# the fuzzers. Each runs for a bounded time as part of ctest. Inputs that once crashed live in
# tests/fuzz/regressions/ and are replayed by every run.
if(NOT PHONGLAB_SANITIZE)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # A sanitizer tree configured with g++ (by hand, or before make test used clang) has no fuzzers:
  # say so rather than drop two tests without a word.
  message(WARNING "the fuzz tests need clang (libFuzzer): this sanitizer tree is built by "
                  "${CMAKE_CXX_COMPILER_ID}; configure it with -DCMAKE_CXX_COMPILER=clang++-14 "
                  "(make test does) to build and run them")
  return()
endif()

set(PHONGLAB_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzzer runs in ctest")
# Coverage for what is fuzzed; the other libraries and the tests stay as they are.
target_compile_options(phonglab_core PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(phonglab_presets PRIVATE -fsanitize=fuzzer-no-link)
foreach(_target fuzz_preset fuzz_mtl)
  add_executable(${_target} ${_target}.cpp)
  target_compile_options(${_target} PRIVATE ${PHONGLAB_WARNINGS} -fsanitize=fuzzer-no-link)
  target_link_libraries(${_target} PRIVATE phonglab_presets)
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Each run: fresh working corpus seeded from the shipped files, fixed seed, bounded time,
# 5 s per input at most (a hang is a failure), then every regression input replayed.
set(_run ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh)
add_test(NAME fuzz.preset_loader
  COMMAND ${_run} $<TARGET_FILE:fuzz_preset> ${PHONGLAB_FUZZ_SECONDS}
          ${CMAKE_CURRENT_BINARY_DIR}/corpus-preset
          ${CMAKE_CURRENT_SOURCE_DIR}/regressions/preset
          ${PROJECT_SOURCE_DIR}/presets/library ${PROJECT_SOURCE_DIR}/tests/presets/fixtures)
add_test(NAME fuzz.mtl_importer
  COMMAND ${_run} $<TARGET_FILE:fuzz_mtl> ${PHONGLAB_FUZZ_SECONDS}
          ${CMAKE_CURRENT_BINARY_DIR}/corpus-mtl
          ${CMAKE_CURRENT_SOURCE_DIR}/regressions/mtl
          ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mtl ${PROJECT_SOURCE_DIR}/tests/presets/mtl_corpus)
set_tests_properties(fuzz.preset_loader fuzz.mtl_importer PROPERTIES LABELS fuzz TIMEOUT 120)
