# Thin wrapper over CMake presets. `make demo` and `make test` each work on a
# fresh Debian 12 machine as the only command: both install what is missing.
JOBS ?= $(shell nproc)
LX   := build/release/apps/lx/lx
OUT  ?= out

.PHONY: all deps configure build demo test test-asan bench clean

all: build

deps:
	@bash scripts/install-deps.sh

build/release/build.ninja: CMakeLists.txt CMakePresets.json | deps
	cmake --preset release

configure: build/release/build.ninja

build: deps configure
	cmake --build --preset release -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(LX) $(OUT)

test: build
	ctest --preset release -j $(JOBS)

test-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

bench: build
	cmake --build --preset release -j $(JOBS) --target lx_bench
	build/release/bench/lx_bench --benchmark_counters_tabular=true $(BENCH_ARGS)

clean:
	rm -rf build $(OUT)
