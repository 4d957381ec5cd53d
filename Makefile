# Glance: one-word entry points for a fresh Debian 12 machine (run as root).
#   make demo   install what is missing, build, open the viewer on the bundled demo
#   make test   install what is missing, build, run every test (Xvfb started if no display)
#   make bench  build and run glance-bench

BUILD ?= build
JOBS ?= $(shell nproc)
PACKAGES = build-essential cmake pkg-config libglm-dev libgtest-dev libgmock-dev libbenchmark-dev \
  libfltk1.3-dev fluid libosmesa6-dev libgl-dev libpng-dev python3-glad \
  xvfb xauth xdotool x11-utils
# What only the tests need: Blender (it must open our exports) and the Khronos glTF
# validator, from npm (Debian has none), installed into the build folder.
TEST_PACKAGES = blender python3-numpy
GLTF_VALIDATOR = gltf-validator@2.0.0-dev.3.10

.PHONY: deps test-deps build demo test bench clean

deps:
	@missing=""; for p in $(PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi

test-deps:
	@missing=""; for p in $(TEST_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi
	@command -v npm >/dev/null 2>&1 || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
	  apt-get install -y -qq --no-install-recommends nodejs npm; }
	@[ -f $(BUILD)/npm/node_modules/gltf-validator/package.json ] || \
	  npm install --silent --no-audit --no-fund --prefix $(BUILD)/npm $(GLTF_VALIDATOR)

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	./tests/with_display.sh --demo $(BUILD)/bin/glance

test: test-deps build
	./tests/with_display.sh ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

bench: build
	$(BUILD)/bin/glance-bench

clean:
	rm -rf $(BUILD)
