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
  ${PROJECT_SOURCE_DIR}/presets/mtl_reader.cpp
  ${PROJECT_SOURCE_DIR}/presets/preset_export.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/params.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/camera.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/core/support/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/core/support/file_read.cpp
  ${PROJECT_SOURCE_DIR}/core/support/utf8.cpp
  ${PROJECT_SOURCE_DIR}/core/support/number_text.cpp
)
# Each source is compiled once, to an object of its own (in parallel, with a depfile so that a
# header change rebuilds what includes it), and both fuzzers link the shared objects. Line
# tables only (-gline-tables-only): enough for the sanitizers' stack traces.
set(_fuzz_flags -std=c++20 -O1 -gline-tables-only -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}
    -DGLM_FORCE_XYZW_ONLY -DGLM_ENABLE_EXPERIMENTAL
    -DPHONGLAB_PRESET_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/presets/library")
function(phonglab_fuzz_object source out_var)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR} ${source})
  string(MAKE_C_IDENTIFIER ${_rel} _id)
  set(_obj ${CMAKE_CURRENT_BINARY_DIR}/objects/${_id}.o)
  add_custom_command(
    OUTPUT ${_obj}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/objects
    COMMAND ${PHONGLAB_CLANGXX} ${_fuzz_flags} -MD -MF ${_obj}.d -c ${source} -o ${_obj}
    DEPENDS ${source}
    DEPFILE ${_obj}.d
    COMMENT "Compiling ${_rel} for the fuzzers (clang, libFuzzer, ASan, UBSan)"
    VERBATIM)
  set(${out_var} ${_obj} PARENT_SCOPE)
endfunction()
set(_shared_objects "")
foreach(_source ${_fuzz_sources})
  phonglab_fuzz_object(${_source} _obj)
  list(APPEND _shared_objects ${_obj})
endforeach()
# One target holds every rule (an output listed by two targets could be built twice at once).
set(_fuzzers "")
foreach(_target fuzz_preset fuzz_mtl)
  phonglab_fuzz_object(${CMAKE_CURRENT_SOURCE_DIR}/${_target}.cpp _main)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${_target})
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${PHONGLAB_CLANGXX} -fsanitize=fuzzer,address,undefined ${_main} ${_shared_objects} -o ${_out}
    DEPENDS ${_main} ${_shared_objects}
    COMMENT "Linking ${_target}"
    VERBATIM)
  list(APPEND _fuzzers ${_out})
endforeach()
add_custom_target(phonglab_fuzzers ALL DEPENDS ${_fuzzers})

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
