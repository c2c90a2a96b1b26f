# Run by phonglab_discover_suites (GTestSuites.cmake) after a test binary is built: lists its
# suites and writes one add_test per suite for ctest to include.
include(${SETTINGS})
execute_process(COMMAND ${EMULATOR} ${EXECUTABLE} --gtest_list_tests
  OUTPUT_VARIABLE _listing ERROR_VARIABLE _errors RESULT_VARIABLE _result TIMEOUT 60)
if(NOT _result EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE} --gtest_list_tests failed (${_result}):\n${_listing}${_errors}")
endif()
string(REPLACE "\n" ";" _lines "${_listing}")
set(_suites "")
foreach(_line IN LISTS _lines)
  # A suite's line is its name and a dot at the start ("Suite." or "Prefix/Suite/0.  # TypeParam
  # = ..."); its cases follow, indented. (gtest_main's "Running main() from ..." has no such dot.)
  if(_line MATCHES "^([^ ]+)\\.( |$)")
    list(APPEND _suites "${CMAKE_MATCH_1}")
  endif()
endforeach()
if(NOT _suites)
  message(FATAL_ERROR "${EXECUTABLE} lists no test suites:\n${_listing}")
endif()
set(_emulator "")
foreach(_part IN LISTS EMULATOR)
  string(APPEND _emulator " [==[${_part}]==]")
endforeach()
set(_content "")
foreach(_suite IN LISTS _suites)
  string(APPEND _content
    "add_test([==[${PREFIX}${_suite}]==]${_emulator} [==[${EXECUTABLE}]==] [==[--gtest_filter=${_suite}.*]==]"
    " --gtest_also_run_disabled_tests)\n"
    "set_tests_properties([==[${PREFIX}${_suite}]==] PROPERTIES WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==]"
    " LABELS [==[${LABELS}]==])\n")
endforeach()
file(WRITE ${OUTPUT} "${_content}")
