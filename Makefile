# Thin wrapper over CMake. Every target installs missing Debian packages first
# (scripts/install-deps reads scripts/deps.txt), so on a fresh Debian 12
# machine `make demo` and `make test` are the whole set-up.
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DVERSOR_WERROR=ON

.PHONY: all deps build demo test sanitize bench update-goldens clean

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@$(BUILD)/bin/versor render --demo -o out/demo

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

sanitize: deps
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DVERSOR_WERROR=ON -DVERSOR_SANITIZE=ON \
	  -DVERSOR_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan-suppressions.txt:print_suppressions=0 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# Rewrites the goldens of every scene in scenes/ that changed (or are new)
# and lists the files it wrote; review them with `git diff --stat tests/golden`.
update-goldens: build
	@for scene in scenes/*.toml; do \
	  name=$$(basename $$scene .toml); \
	  $(BUILD)/bin/versor check $$scene --golden tests/golden/$$name --update changed | grep -E '^wrote|FAIL' || true; \
	done
	@git status --short tests/golden 2>/dev/null || true

bench: build
	@$(BUILD)/bin/render_bench --versor $(BUILD)/bin/versor --workloads bench/workloads
	@$(BUILD)/bin/quat_bench
	@$(BUILD)/bin/key_file_bench

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
