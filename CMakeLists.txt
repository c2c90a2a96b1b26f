cmake_minimum_required(VERSION 3.25)
project(phonglab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# ccache, where it is installed, for faster rebuilds (the Makefile sets CCACHE_BASEDIR so that a
# fresh clone elsewhere hits the same cache). Optional: nothing needs it.
find_program(PHONGLAB_CCACHE ccache)
if(PHONGLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${PHONGLAB_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PHONGLAB_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Build speed, measured by scripts/measure_make_test.sh (README "Tests"): line tables (-g1)
# instead of full debug information, which cost a third of the compile time for the same
# backtraces and line numbers. PHONGLAB_DEBUG_INFO=-g (or BUILD_TYPE=Debug) for a debugger.
set(PHONGLAB_DEBUG_INFO -g1 CACHE STRING "Debug information flag of RelWithDebInfo builds")
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 ${PHONGLAB_DEBUG_INFO} -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 ${PHONGLAB_DEBUG_INFO} -DNDEBUG")

# Unity builds: each target's sources compiled a few at a time as one file, so the heavy headers
# (the standard library, gtest, nlohmann/json, glm) are parsed once per batch instead of once per
# file. File-local names must therefore be unique within a target. OFF for one file per
# compile (clearer errors, or to check that every file includes what it uses).
option(PHONGLAB_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(PHONGLAB_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity batch")
set(CMAKE_UNITY_BUILD ${PHONGLAB_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE ${PHONGLAB_UNITY_BATCH_SIZE})

option(PHONGLAB_WERROR "Treat warnings as errors" OFF)
set(PHONGLAB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(PHONGLAB_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # In a unity batch every source is #included, so g++ takes a gtest fixture in a file's
  # anonymous namespace for one in a header and warns that the TEST_F classes derived from it
  # have external linkage; compiled alone, the same file draws no warning.
  list(APPEND PHONGLAB_WARNINGS -Wno-subobject-linkage)
endif()
if(PHONGLAB_WERROR)
  list(APPEND PHONGLAB_WARNINGS -Werror)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Every dependency comes from a Debian package (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(tinyobjloader REQUIRED)
# The headless backends (renderer/headless/): OSMesa and EGL, each AUTO (used when pkg-config
# finds it), ON (required) or OFF; at least one. Mesa 25.1 and later have no OSMesa: EGL alone.
set(PHONGLAB_OSMESA AUTO CACHE STRING "Headless rendering through OSMesa: AUTO, ON or OFF")
set(PHONGLAB_EGL AUTO CACHE STRING "Headless rendering through EGL (device and surfaceless): AUTO, ON or OFF")
set_property(CACHE PHONGLAB_OSMESA PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE PHONGLAB_EGL PROPERTY STRINGS AUTO ON OFF)
foreach(_backend OSMESA EGL)
  string(TOLOWER ${_backend} _module)
  set(PHONGLAB_HAVE_${_backend} OFF)
  if(PHONGLAB_${_backend} STREQUAL "ON")
    pkg_check_modules(${_backend} REQUIRED IMPORTED_TARGET ${_module})
    set(PHONGLAB_HAVE_${_backend} ON)
  elseif(PHONGLAB_${_backend} STREQUAL "AUTO")
    pkg_check_modules(${_backend} IMPORTED_TARGET ${_module})
    if(${_backend}_FOUND)
      set(PHONGLAB_HAVE_${_backend} ON)
    endif()
  elseif(NOT PHONGLAB_${_backend} STREQUAL "OFF")
    message(FATAL_ERROR "PHONGLAB_${_backend} must be AUTO, ON or OFF, not \"${PHONGLAB_${_backend}}\"")
  endif()
endforeach()
if(NOT PHONGLAB_HAVE_OSMESA AND NOT PHONGLAB_HAVE_EGL)
  message(FATAL_ERROR "phonglab needs OSMesa or EGL for headless rendering: install libosmesa6-dev or "
                      "libegl-dev (scripts/install-deps.sh installs both), or set PHONGLAB_OSMESA/PHONGLAB_EGL")
endif()
message(STATUS "phonglab headless backends: OSMesa ${PHONGLAB_HAVE_OSMESA}, EGL ${PHONGLAB_HAVE_EGL}")

include(Sanitize)
include(Glad)
include(EmbedFiles)

add_subdirectory(core)
add_subdirectory(renderer)
add_subdirectory(presets)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(bench)
phonglab_sanitize_at_o0(phonglab_presets phonglab_ui phonglab_app phonglab_bench)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
