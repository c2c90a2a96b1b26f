# The two commands of the README. Both install what is missing, then build; both idempotent.
BUILD ?= build
JOBS ?= 2
BUILD_TYPE ?= RelWithDebInfo
PHONGLAB := $(BUILD)/phonglab
DEFAULT_PRESET := presets/library/default.json
DEFAULT_PNG := $(BUILD)/phonglab-default.png

.PHONY: run test build deps configure clean

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPHONGLAB_WERROR=ON

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The editor window is issue 3; until it exists, and whenever there is no display, `make run`
# renders the default preset headless and prints the PNG's path.
run: build
	@if [ -z "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  echo "make run: no display (DISPLAY and WAYLAND_DISPLAY unset): rendering the default preset headless"; \
	else \
	  echo "make run: the editor window is not built yet: rendering the default preset headless"; \
	fi
	@$(PHONGLAB) render $(DEFAULT_PRESET) -o $(DEFAULT_PNG)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 300

clean:
	rm -rf $(BUILD)
