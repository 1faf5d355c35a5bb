# Two entry points, both self-sufficient on a fresh Debian machine:
#   make run   install what is missing, build the command (Release), run the default scenario into out/paper-case1/
#   make test  the same set-up, then the whole test suite through CTest
#   make fuzz  the scenario fuzzer (clang's libFuzzer) for FUZZ_SECONDS over fuzz/corpus and examples/
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
DEBIAN_PACKAGES := cmake make g++ pkg-config libeigen3-dev libsundials-dev libyaml-cpp-dev \
                   libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev \
                   nlohmann-json3-dev libmuparser-dev libslicot-dev libtbb-dev python3-pil \
                   pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed \
                   libopenmpi-dev openmpi-bin libboost-dev
CMAKE_FLAGS ?=
EXTRA_PACKAGES ?=
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 120
FUZZ_PACKAGES := clang libclang-rt-dev

.PHONY: run test fuzz deps configure build bench format clean

# `make run` builds the command alone (about a third of the whole build); `make test` builds all
run: configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target sepdyn_cli
	$(BUILD_DIR)/apps/sepdyn/sepdyn run --force

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# an existing FUZZ_DIR is reused as configured (CI fuzzes its clang sanitizer build)
fuzz:
	$(MAKE) deps EXTRA_PACKAGES="$(FUZZ_PACKAGES)"
	test -f $(FUZZ_DIR)/CMakeCache.txt || cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DSEPDYN_FUZZ=ON -DSEPDYN_BUILD_TESTS=OFF -DSEPDYN_BUILD_BENCHMARKS=OFF
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target scenario_fuzzer
	fuzz/run.sh $(FUZZ_DIR)/fuzz/scenario_fuzzer $(FUZZ_SECONDS) $(FUZZ_DIR)/fuzz-work

bench: build
	$(BUILD_DIR)/bench/sepdyn_bench

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES) $(EXTRA_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	command -v npm > /dev/null || missing="$$missing npm"; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	  else \
	    echo "missing Debian packages; run:"; echo "  sudo apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD_DIR) out
