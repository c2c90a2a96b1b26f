# PHONGLAB_SANITIZE=ON builds every target of the project (libraries, the phonglab binary, the
# bench fixture, the glad loader and every test) with AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer. `make test-sanitize` configures build-sanitize/ with it and runs
# ctest there (README, "Tests"). UB is not recoverable (-fno-sanitize-recover), so the first
# report aborts the process and fails its test. `make test` configures it with clang (the
# Makefile's SANITIZE_CXX); g++ works too (-DCMAKE_CXX_COMPILER=g++), about 1.6x slower to build.
#
# The glad loader (generated C) is instrumented too: it is a table of function pointers filled
# by GetProcAddress and gives no trouble; leaving it out would only hide our own calls through it.
# Third-party libraries (Mesa, LLVM, GLFW, X11, libpng, gtest from Debian) are not rebuilt: ASan
# still intercepts their malloc/free, so their leaks show up; tests/sanitizer/lsan.supp names the
# few that are theirs.
option(PHONGLAB_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(PHONGLAB_SANITIZE)
  # -O1, as ASan's documentation advises: UBSan's checks make optimisation slow (a test file
  # took 54 s at -O1 and 17 s at -O0, the level tests/CMakeLists.txt gives test code).
  set(PHONGLAB_SANITIZE_FLAGS -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${PHONGLAB_SANITIZE_FLAGS})
  # What code tells the sanitizer build by (g++ defines __SANITIZE_ADDRESS__, clang does not).
  add_compile_definitions(PHONGLAB_SANITIZE=1)
  add_link_options(-fsanitize=address,undefined)
  # The run-time options every test gets (tests/CMakeLists.txt adds them to PHONGLAB_TEST_ENV),
  # so that `ctest` in the sanitizer build directory behaves like `make test-sanitize`:
  # any report fails the test (exit code 23, no abort()/core dump), leaks are checked at exit,
  # and only the third-party leaks of tests/sanitizer/lsan.supp are ignored.
  set(PHONGLAB_ASAN_OPTIONS
    "detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=23:check_initialization_order=1")
  set(PHONGLAB_UBSAN_OPTIONS "print_stacktrace=1:halt_on_error=1")
  set(PHONGLAB_LSAN_OPTIONS
    "suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp:print_suppressions=0")
endif()

# Targets whose code the sanitizer build compiles at -O0 instead: what is slow to compile and
# does little work at run time (JSON and command lines, ImGui panels). Measured (README, "Tests").
function(phonglab_sanitize_at_o0)
  if(PHONGLAB_SANITIZE)
    foreach(target ${ARGN})
      target_compile_options(${target} PRIVATE -O0)
    endforeach()
  endif()
endfunction()
