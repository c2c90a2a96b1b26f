find_package(GTest REQUIRED)
include(GoogleTest)
include(GTestSuites)

# Deterministic, single-threaded llvmpipe with no on-disk shader cache, for every test, on a
# pinned headless backend: OSMesa where the build has it, else EGL's surfaceless platform (auto
# would take a GPU where there is one). LIBGL_ALWAYS_SOFTWARE keeps Mesa's EGL off a GPU's
# render node too. The GL suite runs again on EGL below (label gl-egl) when both are built.
if(PHONGLAB_HAVE_OSMESA)
  set(PHONGLAB_TEST_BACKEND osmesa)
else()
  set(PHONGLAB_TEST_BACKEND surfaceless)
endif()
set(PHONGLAB_TEST_ENV
  LP_NUM_THREADS=1
  MESA_SHADER_CACHE_DISABLE=true
  GALLIUM_DRIVER=llvmpipe
  LIBGL_ALWAYS_SOFTWARE=1
  PHONGLAB_BACKEND=${PHONGLAB_TEST_BACKEND}
  PHONGLAB_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output
)
# The sanitizer build (PHONGLAB_SANITIZE, cmake/Sanitize.cmake): every test, and every phonglab
# process a test starts, runs with the options that make a report fail it.
if(PHONGLAB_SANITIZE)
  list(APPEND PHONGLAB_TEST_ENV
    ASAN_OPTIONS=${PHONGLAB_ASAN_OPTIONS}
    UBSAN_OPTIONS=${PHONGLAB_UBSAN_OPTIONS}
    LSAN_OPTIONS=${PHONGLAB_LSAN_OPTIONS})
  # Mesa's DRI driver, for the editor (GLFW + GLX, through libGLX_mesa) and for EGL (through
  # libEGL_mesa: swrast_dri.so for the surfaceless platform and the software device alike), is
  # dlclose()d when the display closes or eglTerminate ends it, before LeakSanitizer runs at
  # exit: whatever the driver's globals still point to then looks leaked, from an "<unknown
  # module>" that no suppression can name. Loading the driver up front, for every test, keeps
  # it mapped (its memory stays reachable, nothing to suppress); verify_asan_link_order=0 lets
  # g++'s shared libasan start with the driver before it in the list (clang, which make test
  # uses, links its runtime into the executable: nothing to verify).
  find_file(PHONGLAB_DRI_SWRAST swrast_dri.so
    PATHS /usr/lib/x86_64-linux-gnu/dri /usr/lib/dri /usr/lib64/dri NO_DEFAULT_PATH)
  if(PHONGLAB_DRI_SWRAST)
    list(APPEND PHONGLAB_TEST_ENV
      LD_PRELOAD=${PHONGLAB_DRI_SWRAST}
      ASAN_OPTIONS=${PHONGLAB_ASAN_OPTIONS}:verify_asan_link_order=0)
  endif()
endif()

find_program(PHONGLAB_ENV_PROGRAM env REQUIRED)

# phonglab_add_test(NAME [PER_SUITE] SOURCES... [LIBS ...] [LABELS ...] [ENV VAR=VALUE...])
# ENV adds to (or, for the same variable, overrides) PHONGLAB_TEST_ENV for this binary's tests.
# Each test case is a ctest test of its own (gtest_discover_tests), or with PER_SUITE each suite
# (cmake/GTestSuites.cmake): for binaries of many small cases that need no process of their own.
function(phonglab_add_test name)
  cmake_parse_arguments(ARG "PER_SUITE" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  set(_env ${PHONGLAB_TEST_ENV} ${ARG_ENV})
  add_executable(${name} ${ARG_SOURCES})
  # Test code itself is compiled without optimisation: what it tests (the libraries) is built as
  # the program is, and -O0 compiles a test file about three times faster than -O2.
  target_compile_options(${name} PRIVATE ${PHONGLAB_WARNINGS} -O0)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PHONGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PHONGLAB_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # The environment goes in front of the command as `env VAR=VALUE... test ...` (through the
  # target's CROSSCOMPILING_EMULATOR, which gtest_discover_tests puts before every discovered
  # test and the discovery run alike), not as the ENVIRONMENT property: gtest_discover_tests
  # flattens PROPERTIES into one list, so a multi-valued ENVIRONMENT kept only its first
  # variable and swallowed the LABELS after it.
  set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${PHONGLAB_ENV_PROGRAM};${_env}")
  if(ARG_PER_SUITE)
    phonglab_discover_suites(${name} LABELS ${ARG_LABELS} EMULATOR ${PHONGLAB_ENV_PROGRAM} ${_env})
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 30)
  endif()
endfunction()

# ctest starts tests in the order they are declared (a fresh clone has no timings to go by), so
# the slow ones come first: the editor soak, the fuzzers, valgrind, the command-line property
# test. Started last, one of them would run alone at the end on an otherwise idle machine.
phonglab_add_test(test_cli PER_SUITE
  SOURCES
    app/cli/test_render_cli.cpp
    app/cli/test_diff_cli.cpp
    app/cli/test_file_safety_cli.cpp
    app/cli/test_import_cli.cpp
    app/cli/test_backend_cli.cpp
  LIBS phonglab_core nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(test_cli PRIVATE PHONGLAB_EXE="$<TARGET_FILE:phonglab>"
  PHONGLAB_HAVE_OSMESA=$<BOOL:${PHONGLAB_HAVE_OSMESA}> PHONGLAB_HAVE_EGL=$<BOOL:${PHONGLAB_HAVE_EGL}>)
add_dependencies(test_cli phonglab)

phonglab_add_test(test_editor_x11
  SOURCES app/editor/test_editor_soak_x11.cpp app/editor/test_editor_x11.cpp
  LIBS phonglab_core nlohmann_json::nlohmann_json
  LABELS gui)
target_compile_definitions(test_editor_x11 PRIVATE PHONGLAB_EXE="$<TARGET_FILE:phonglab>")
add_dependencies(test_editor_x11 phonglab)

# The libFuzzer targets: in the sanitizer tree, when clang compiles it (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
add_subdirectory(valgrind)

# One test executable per layer (fewer, larger executables link faster); tests/ mirrors the tree,
# and tests/support/ holds what several test files share.
phonglab_add_test(test_core PER_SUITE
  SOURCES
    core/scene/test_params.cpp
    core/scene/test_camera.cpp
    core/scene/test_quality_budget.cpp
    core/scene/test_light_gizmo.cpp
    core/scene/test_light_placement.cpp
    core/geometry/test_mesh.cpp
    core/geometry/test_mesh_teapot.cpp
    core/geometry/test_mesh_obj.cpp
    core/geometry/test_mesh_pick.cpp
    core/imaging/test_png_io.cpp
    core/imaging/test_image_file.cpp
    core/imaging/test_image_diff.cpp
    core/imaging/test_image_metrics.cpp
    core/imaging/test_colour_hex.cpp
    core/imaging/test_perceptual.cpp
    core/support/test_file_safety.cpp
    core/support/test_result.cpp
    core/support/test_text.cpp
    renderer/reference/test_phong_reference.cpp
    renderer/reference/test_stability.cpp
    renderer/reference/test_reference_renderer.cpp
    renderer/reference/test_rect_light.cpp
    bench/test_bench_report.cpp
  LIBS phonglab_reference phonglab_bench nlohmann_json::nlohmann_json PkgConfig::STB
  LABELS pure)

phonglab_add_test(test_gl PER_SUITE
  SOURCES
    support/gl_test_support.cpp
    renderer/gl/test_gl_objects.cpp
    renderer/gl/test_phong_vs_reference.cpp
    renderer/gl/test_library_renders.cpp
    renderer/gl/test_goldens.cpp
    renderer/gl/test_stability_gpu.cpp
    renderer/gl/test_lights.cpp
    renderer/gl/test_texture.cpp
    renderer/gl/test_soak.cpp
    renderer/gl/test_faults.cpp
    renderer/gl/test_speed_check.cpp
    renderer/gl/test_quality_budget_gpu.cpp
    renderer/gl/test_heap_retention.cpp
  LIBS phonglab_gl phonglab_presets phonglab_bench
  LABELS gl)
# The same GL suite on EGL's surfaceless platform, each suite named egl.SUITE: every picture,
# golden and reference comparison holds on both backends (on llvmpipe, the same bytes).
if(PHONGLAB_HAVE_OSMESA AND PHONGLAB_HAVE_EGL)
  set(_egl_env ${PHONGLAB_TEST_ENV} PHONGLAB_BACKEND=surfaceless)
  phonglab_discover_suites(test_gl PREFIX egl. LABELS gl-egl EMULATOR ${PHONGLAB_ENV_PROGRAM} ${_egl_env})
endif()

phonglab_add_test(test_presets PER_SUITE
  SOURCES
    presets/test_preset_io.cpp
    presets/test_preset_errors.cpp
    presets/test_preset_save.cpp
    presets/test_preset_migration.cpp
    presets/test_preset_library.cpp
    presets/test_preset_export.cpp
    presets/test_mtl_reader.cpp
    presets/test_mtl_corpus.cpp
    presets/test_obj_materials.cpp
    presets/test_mtl_rewrite.cpp
    presets/test_shot_metadata.cpp
  LIBS phonglab_presets
  LABELS pure)

phonglab_add_test(test_ui PER_SUITE
  SOURCES
    ui/test_history.cpp
    ui/test_layout.cpp
    ui/test_panels.cpp
    ui/test_editor.cpp
  LIBS phonglab_ui
  LABELS pure)

# The editor's logic that needs no window: the script parser and the recovery file.
phonglab_add_test(test_app PER_SUITE
  SOURCES app/editor/test_editor_script.cpp app/editor/test_recovery.cpp app/cli/test_preset_names.cpp
    app/editor/test_recent_files.cpp app/editor/test_window_input.cpp app/editor/test_thumbnails.cpp
  LIBS phonglab_app
  LABELS pure)
# (It includes glad's gl.h, which must come before GLFW's: not in one unity file with the others.)
set_source_files_properties(app/editor/test_thumbnails.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# A smoke run of the hand-written OSMesa benchmark fixture (bench/), so a shader change that
# breaks it fails here instead of when someone next runs it by hand.
if(PHONGLAB_HAVE_OSMESA)
  add_test(NAME bench.minimal_osmesa_runs COMMAND phonglab_minimal_osmesa 64x64 2)
  set_tests_properties(bench.minimal_osmesa_runs PROPERTIES ENVIRONMENT "${PHONGLAB_TEST_ENV}" LABELS gl)
endif()
