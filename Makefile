# Thin wrapper over CMake. Every target first installs the missing Debian
# packages of the lists it needs, and only those (scripts/install-deps reads
# scripts/deps/<purpose>.txt), so on a fresh Debian 12 machine `make demo` and
# `make test` are the whole set-up, and `make demo` does not wait for
# OpenImageIO (images.txt) or the test, fuzzing, packaging and benchmark packages.
BUILD      ?= build
DEMO_BUILD ?= build-demo
DEMO_OUT   ?= out/demo
ASAN_BUILD ?= build-asan
EGL_BUILD  ?= build-egl-only
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600
JOBS       ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DVERSOR_WERROR=ON

.PHONY: all deps deps-run deps-test deps-fuzz build demo deb test test-egl-only sanitize fuzz-build fuzz fuzz-ci bench bench-peers update-goldens clean

all: build

# What building and running the versor command without its image plugin
# needs (scripts/deps/build.txt): the demo's PNG frames.
deps-run:
	@scripts/install-deps build

# The full build in $(BUILD) has the image plugin (OpenImageIO, images.txt),
# the tests and benchmarks, whose configure needs doctest and Google
# Benchmark; the tests need the rest.
deps:
	@scripts/install-deps build images tests packaging bench

# The tests alone, for the builds without benchmarks (sanitize, test-egl-only).
deps-test:
	@scripts/install-deps build images tests packaging

$(BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

# The demo has its own build folder with neither tests, benchmarks nor the
# image plugin (its frames are PNG, which versor writes itself), so it
# configures with build.txt alone, compiles only the command, and leaves
# $(BUILD) to `make test`. It is built once, from scratch, so it precompiles
# CLI11 (VERSOR_PRECOMPILE_HEADERS), which ccache'd builds do not.
$(DEMO_BUILD)/CMakeCache.txt: | deps-run
	@cmake -S . -B $(DEMO_BUILD) $(CMAKE_FLAGS) -DVERSOR_WITH_OIIO=OFF -DVERSOR_BUILD_TESTS=OFF -DVERSOR_BUILD_BENCH=OFF \
	  -DVERSOR_INSTALL=OFF -DVERSOR_PRECOMPILE_HEADERS=ON >/dev/null

demo: deps-run $(DEMO_BUILD)/CMakeCache.txt
	@cmake --build $(DEMO_BUILD) -j $(JOBS) --target versor
	@$(DEMO_BUILD)/bin/versor render --demo -o $(DEMO_OUT)
	@echo "versor: the demo's $$(ls $(DEMO_OUT) | grep -c '^frame_[0-9]*\.png$$') frames are in $(abspath $(DEMO_OUT))/"

# versor_<version>_amd64.deb in $(BUILD)/ (CPack; cmake/VersorPackage.cmake).
deb: build
	@cd $(BUILD) && cpack -G DEB | tail -1

# Every test: installs every list the tests use (deps), builds everything.
test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# A build with EGL alone, as on Mesa 25.1 and later, which ship no OSMesa:
# it must configure, build, and pass every test there is for it.
test-egl-only: deps-test
	@cmake -S . -B $(EGL_BUILD) $(CMAKE_FLAGS) -DVERSOR_WITH_OSMESA=OFF -DVERSOR_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(EGL_BUILD) -j $(JOBS)
	@ctest --test-dir $(EGL_BUILD) --output-on-failure -j $(JOBS)

# A Debug build, so assertions stay on. SANITIZE_FLAGS adds CMake
# options: CI passes -DVERSOR_WITH_OSMESA=OFF, so its one sanitizer build is
# also the EGL-only build (.ci/run says why).
SANITIZE_FLAGS ?=
sanitize: deps-test
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DVERSOR_WERROR=ON -DVERSOR_SANITIZE=ON \
	  -DVERSOR_BUILD_BENCH=OFF $(SANITIZE_FLAGS) >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan-suppressions.txt:print_suppressions=0 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# libFuzzer targets (docs/fuzzing.md), built by clang in their own folder:
# the libraries and the targets only (two link OpenImageIO), so build.txt,
# images.txt and fuzzing.txt.
deps-fuzz:
	@scripts/install-deps build images fuzzing

$(FUZZ_BUILD)/CMakeCache.txt: | deps-fuzz
	@CC=clang-15 CXX=clang++-15 cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVERSOR_WERROR=ON \
	  -DVERSOR_FUZZ=ON >/dev/null

fuzz-build: deps-fuzz $(FUZZ_BUILD)/CMakeCache.txt
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)

# Each target for FUZZ_SECONDS, collecting every finding (TARGETS="scene_loader"
# picks some).
fuzz: fuzz-build
	@scripts/fuzz --keep-going $(FUZZ_BUILD) $(FUZZ_SECONDS) $(TARGETS)

# CI: every regression input once, then each target for a fixed count of
# executions from a fixed seed (tests/fuzz/ci-runs.txt), about 30 s each.
fuzz-ci: fuzz-build
	@scripts/fuzz --regressions --fixed-runs $(FUZZ_BUILD) 60

# Rewrites the goldens of every scene in scenes/ that changed (or are new)
# and lists the files it wrote; review them with `git diff --stat tests/golden`.
update-goldens: build
	@for scene in scenes/*.toml; do \
	  name=$$(basename $$scene .toml); \
	  $(BUILD)/bin/versor check $$scene --golden tests/golden/$$name --update changed | grep -E '^wrote|FAIL' || true; \
	done
	@git status --short tests/golden 2>/dev/null || true

bench: build
	@$(BUILD)/bin/startup_bench --versor $(BUILD)/bin/versor --scenes scenes --workloads bench/workloads
	@$(BUILD)/bin/render_bench --versor $(BUILD)/bin/versor --workloads bench/workloads
	@$(BUILD)/bin/png_bench --versor $(BUILD)/bin/versor --workload bench/workloads/w1-icosphere-20k.toml --goldens tests/golden
	@$(BUILD)/bin/quat_bench
	@$(BUILD)/bin/key_file_bench
	@$(BUILD)/bin/gltf_bench

# versor beside VTK 9.1 on W1 and W2 (bench/peers/compare.py; docs/performance.md), in
# alternating whole-process runs. PEER_ROUNDS rounds a workload.
PEER_ROUNDS ?= 5
# Where VTK cannot be installed, compare.py says so and prints versor against its floor only.
PEER_WORKLOADS = bench/workloads/w1-icosphere-20k.toml bench/workloads/w1-icosphere-82k.toml bench/workloads/w2-cube.toml
bench-peers: build
	@scripts/install-deps bench/peers/deps.txt || echo "versor: VTK's packages could not be installed; comparing versor with its floor only"
	@if command -v xvfb-run >/dev/null; then \
	  xvfb-run -a -s "-screen 0 1920x1080x24" /usr/bin/python3 bench/peers/compare.py $(BUILD)/bin/versor $(PEER_ROUNDS) $(PEER_WORKLOADS); \
	else /usr/bin/python3 bench/peers/compare.py $(BUILD)/bin/versor $(PEER_ROUNDS) $(PEER_WORKLOADS); fi

clean:
	rm -rf $(BUILD) $(DEMO_BUILD) $(ASAN_BUILD) $(EGL_BUILD) $(FUZZ_BUILD)
