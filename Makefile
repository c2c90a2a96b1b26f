# The two commands of the README. Both install what is missing, then build; both idempotent.
BUILD ?= build
# Paths below the checkout count as relative for ccache (CMakeLists.txt uses it when installed).
export CCACHE_BASEDIR := $(CURDIR)
JOBS ?= 2
BUILD_TYPE ?= RelWithDebInfo
# Extra cmake arguments for both build trees (scripts/measure_make_test.sh passes a launcher).
CMAKE_ARGS ?=
PHONGLAB := $(BUILD)/phonglab
DEFAULT_PRESET := presets/library/default.json
DEFAULT_PNG := $(BUILD)/phonglab-default.png

.PHONY: run test test-normal test-sanitize build build-sanitize deps configure configure-sanitize \
        clean update-goldens

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPHONGLAB_WERROR=ON $(CMAKE_ARGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# With a display, `make run` opens the editor on the default preset; without one it says so and
# renders the default preset headless, printing the PNG's path.
run: build
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(PHONGLAB) edit $(DEFAULT_PRESET); \
	else \
	  echo "make run: no display (DISPLAY and WAYLAND_DISPLAY unset): rendering the default preset headless"; \
	  $(PHONGLAB) render $(DEFAULT_PRESET) -o $(DEFAULT_PNG); \
	fi

# `make test` runs the normal build's tests, then every test again in a second build, compiled
# by clang with AddressSanitizer, LeakSanitizer and UBSan (cmake/Sanitize.cmake), which also
# builds and runs the libFuzzer targets (tests/fuzz/). `make test-normal` and `make test-sanitize`
# run one half each.
#
# `make test` builds the sanitizer tree beside the normal build and suite, at the lowest
# priority (nice 19: it takes only the CPU time they leave: a link, a target waiting for the one
# it needs, a test waiting on Xvfb), its output in $(SANITIZE_BUILD)/build.log.
test: configure configure-sanitize
	@echo "make test: building $(SANITIZE_BUILD)/ at low priority beside the normal build and suite (log: $(SANITIZE_BUILD)/build.log)"
	@env $(SANITIZE_ENV) nice -n 19 cmake --build $(SANITIZE_BUILD) -j $(JOBS) > $(SANITIZE_BUILD)/build.log 2>&1 & \
	  build_pid=$$!; \
	  cmake --build $(BUILD) -j $(JOBS) && (cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 300); tests=$$?; \
	  wait $$build_pid; built=$$?; \
	  if [ $$built -ne 0 ]; then tail -n 60 $(SANITIZE_BUILD)/build.log; echo "make test: the sanitizer build failed (log: $(SANITIZE_BUILD)/build.log)"; fi; \
	  [ $$tests -eq 0 ] && [ $$built -eq 0 ]
	@$(MAKE) --no-print-directory test-sanitize

test-normal: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 300

# The sanitizer suite, alone: build-sanitize/ with -DPHONGLAB_SANITIZE=ON. The sanitizer options
# are also in every test's environment (so `cd build-sanitize && ctest` behaves the same); they
# are exported here as well for the test discovery (gtest_discover_tests) the build runs.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_ENV := \
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=23:check_initialization_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp:print_suppressions=0

# The sanitizer tree is compiled by clang (scripts/install-deps.sh installs it, with libFuzzer):
# with ASan and UBSan it builds in 274 s where g++ took 450 s (531 and 841 CPU-seconds, README
# "Tests"), and the normal tree stays g++'s, so both compilers' diagnostics are seen.
#
# It is also the build without OSMesa (PHONGLAB_OSMESA=OFF), as on Mesa 25.1 and later: every
# headless test there runs on EGL's surfaceless platform, while the normal tree runs the GL suite
# on OSMesa (label gl) and again on EGL (label gl-egl).
SANITIZE_CC ?= clang-14
SANITIZE_CXX ?= clang++-14
$(SANITIZE_BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPHONGLAB_SANITIZE=ON \
	  -DCMAKE_C_COMPILER=$(SANITIZE_CC) -DCMAKE_CXX_COMPILER=$(SANITIZE_CXX) \
	  -DPHONGLAB_OSMESA=OFF -DPHONGLAB_WERROR=OFF $(CMAKE_ARGS)

configure-sanitize: deps $(SANITIZE_BUILD)/CMakeCache.txt

build-sanitize: configure-sanitize
	env $(SANITIZE_ENV) cmake --build $(SANITIZE_BUILD) -j $(JOBS)

test-sanitize: build-sanitize
	cd $(SANITIZE_BUILD) && env $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) --timeout 600

# Rewrites the golden images of tests/golden/ from the built-in library with this machine's
# Mesa. Never run by the tests: a deliberate step, to be reviewed (git diff --stat, and look at
# the pictures) before committing.
GOLDEN_DIR := tests/golden
update-goldens: build
	rm -f $(GOLDEN_DIR)/*.png
	$(PHONGLAB) render presets/library -o $(GOLDEN_DIR) --size 64x64
	$(BUILD)/tests/test_gl --gtest_filter='GlContext.*' | sed -n 's/^\[gl\] //p' > $(GOLDEN_DIR)/MESA_VERSION
	@echo "update-goldens: review the changes (git status $(GOLDEN_DIR)) before committing"

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
