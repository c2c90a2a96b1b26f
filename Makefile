# The two commands of the README. Both install what is missing, then build; both idempotent.
BUILD ?= build
JOBS ?= 2
BUILD_TYPE ?= RelWithDebInfo
PHONGLAB := $(BUILD)/phonglab
DEFAULT_PRESET := presets/library/default.json
DEFAULT_PNG := $(BUILD)/phonglab-default.png

.PHONY: run test build deps configure clean update-goldens

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPHONGLAB_WERROR=ON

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

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 300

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
	rm -rf $(BUILD)
