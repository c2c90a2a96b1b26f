# Memcheck over one headless render: `phonglab render` of the default preset, 32x32, under
# valgrind. Any invalid read or write, use of an uninitialised value, bad free, or definitely
# or possibly lost block fails the test (--error-exitcode=1), but for the blocks of Mesa's own
# that tests/valgrind/mesa.supp lists, each with why it is not ours.
#
# Leak kinds: definite and possible are errors; indirect blocks hang off a definite one (already
# an error) and reachable ones are Mesa's and LLVM's globals at exit. "possible" is kept although
# LLVM's JIT often reports interior-pointer noise there: this run has none (0 bytes, with every
# render option tried), and a context we forget to destroy shows only as "possibly lost" blocks.
# --smc-check=all-non-file (valgrind's amd64 default, spelt out): llvmpipe writes its JIT code
# into anonymous memory and may reuse the addresses, so valgrind must re-check it.
# A 32x32 image keeps the llvmpipe work small: about 20-40 s on 2 shared cores.

# ASan binaries cannot run under valgrind: the sanitizer build has its own leak checking.
if(PHONGLAB_SANITIZE)
  return()
endif()

set(_name valgrind.render_default_preset)
find_program(PHONGLAB_VALGRIND valgrind)
if(NOT PHONGLAB_VALGRIND)
  # Not skipped: a missing tool must not turn the check off without anyone noticing.
  add_test(NAME ${_name}
    COMMAND sh -c "echo 'valgrind not found: install it (scripts/install-deps.sh installs valgrind), then re-run cmake' >&2; exit 1")
else()
  add_test(NAME ${_name}
    COMMAND ${PHONGLAB_VALGRIND}
            --tool=memcheck --error-exitcode=1 --smc-check=all-non-file
            --leak-check=full --errors-for-leak-kinds=definite,possible
            --track-origins=yes --num-callers=40 --show-error-list=yes
            --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/mesa.supp
            $<TARGET_FILE:phonglab> render ${PROJECT_SOURCE_DIR}/presets/library/default.json
            -o ${CMAKE_CURRENT_BINARY_DIR}/render_default_preset.png --size 32x32)
endif()
set_tests_properties(${_name} PROPERTIES
  ENVIRONMENT "${PHONGLAB_TEST_ENV}" LABELS valgrind TIMEOUT 240)
