# Coverage-guided fuzzing of the preset loader and the MTL importer with libFuzzer (clang from
# Debian). The fuzzers are built with clang at build time, beside the g++ build, and each runs
# for a bounded time as part of ctest. Inputs that once crashed live in tests/fuzz/regressions/
# and are replayed by every run.
find_program(PHONGLAB_CLANGXX NAMES clang++-14 clang++)
if(NOT PHONGLAB_CLANGXX)
  message(WARNING "clang++ not found: the fuzz tests are not built (scripts/install-deps.sh installs clang)")
  return()
endif()

set(PHONGLAB_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzzer runs in ctest")
set(_fuzz_sources
  ${PROJECT_SOURCE_DIR}/presets/preset_io.cpp
  ${PROJECT_SOURCE_DIR}/presets/preset_save.cpp
  ${PROJECT_SOURCE_DIR}/presets/preset_library.cpp
  ${PROJECT_SOURCE_DIR}/presets/preset_migration.cpp
  ${PROJECT_SOURCE_DIR}/presets/json_position_index.cpp
  ${PROJECT_SOURCE_DIR}/presets/preset_export.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/params.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/camera.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/core/support/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/core/support/file_read.cpp
  ${PROJECT_SOURCE_DIR}/core/support/utf8.cpp
)
foreach(_target fuzz_preset fuzz_mtl)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${_target})
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${PHONGLAB_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}
            -DGLM_FORCE_XYZW_ONLY -DGLM_ENABLE_EXPERIMENTAL
            -DPHONGLAB_PRESET_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/presets/library"
            ${CMAKE_CURRENT_SOURCE_DIR}/${_target}.cpp ${_fuzz_sources} -o ${_out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_target}.cpp ${_fuzz_sources}
    COMMENT "Building ${_target} with clang (libFuzzer, ASan, UBSan)"
    VERBATIM)
  add_custom_target(${_target}_build ALL DEPENDS ${_out})
endforeach()

# Each run: fresh working corpus seeded from the shipped files, fixed seed, bounded time,
# 5 s per input at most (a hang is a failure), then every regression input replayed.
set(_run ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh)
add_test(NAME fuzz.preset_loader
  COMMAND ${_run} ${CMAKE_CURRENT_BINARY_DIR}/fuzz_preset ${PHONGLAB_FUZZ_SECONDS}
          ${CMAKE_CURRENT_BINARY_DIR}/corpus-preset
          ${CMAKE_CURRENT_SOURCE_DIR}/regressions/preset
          ${PROJECT_SOURCE_DIR}/presets/library ${PROJECT_SOURCE_DIR}/tests/presets/fixtures)
add_test(NAME fuzz.mtl_importer
  COMMAND ${_run} ${CMAKE_CURRENT_BINARY_DIR}/fuzz_mtl ${PHONGLAB_FUZZ_SECONDS}
          ${CMAKE_CURRENT_BINARY_DIR}/corpus-mtl
          ${CMAKE_CURRENT_SOURCE_DIR}/regressions/mtl
          ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mtl)
set_tests_properties(fuzz.preset_loader fuzz.mtl_importer PROPERTIES LABELS fuzz TIMEOUT 120)
