# phonglab_discover_suites(TARGET [PREFIX p] LABELS label... EMULATOR command...): one ctest test per
# GoogleTest suite of TARGET (`TARGET --gtest_filter=Suite.*`), instead of gtest_discover_tests'
# one per test case. For binaries whose cases need no process of their own (the pure, GL and CLI
# tests): a case in a process of its own spent much of its time starting and leaving it (under the sanitizers, ~0.15 s each:
# the pure suite took 127 s as 609 processes and 36 s as four), while a suite in one process
# still runs every case and names the failing ones in its output.
#
# PREFIX names each test PREFIX.Suite, for a second registration of the same binary under another
# environment (the GL suite on EGL).
#
# Like gtest_discover_tests, the suites are listed after each build (`--gtest_list_tests`, run
# through EMULATOR, the test environment) into a file that ctest includes.
set(_PHONGLAB_SUITES_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/gtest_suites_list.cmake)

function(phonglab_discover_suites target)
  cmake_parse_arguments(ARG "" "PREFIX" "LABELS;EMULATOR" ${ARGN})
  set(_base ${CMAKE_CURRENT_BINARY_DIR}/${target}_${ARG_PREFIX}suites)
  # The settings the listing script needs, written at configure (generate) time; a list's
  # semicolons would not survive the custom command's argument splitting.
  set(_settings "set(EXECUTABLE [==[$<TARGET_FILE:${target}>]==])\n")
  string(APPEND _settings "set(EMULATOR [==[${ARG_EMULATOR}]==])\n")
  string(APPEND _settings "set(LABELS [==[${ARG_LABELS}]==])\n")
  string(APPEND _settings "set(PREFIX [==[${ARG_PREFIX}]==])\n")
  string(APPEND _settings "set(WORKING_DIRECTORY [==[${CMAKE_CURRENT_BINARY_DIR}]==])\n")
  string(APPEND _settings "set(OUTPUT [==[${_base}_tests.cmake]==])\n")
  file(GENERATE OUTPUT ${_base}_settings.cmake CONTENT "${_settings}")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D SETTINGS=${_base}_settings.cmake -P ${_PHONGLAB_SUITES_SCRIPT}
    BYPRODUCTS ${_base}_tests.cmake
    VERBATIM)
  file(WRITE ${_base}_include.cmake
    "if(EXISTS [==[${_base}_tests.cmake]==])\n"
    "  include([==[${_base}_tests.cmake]==])\n"
    "else()\n"
    "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_base}_include.cmake)
endfunction()
