# Thin wrapper over CMake presets. `make demo` and `make test` each work on a
# fresh Debian 12 machine as the only command: both install what is missing.
JOBS ?= $(shell nproc)
LX   := build/release/apps/lx/lx
OUT  ?= out

T    ?= all
S    ?= 300

.PHONY: all deps configure build demo test test-asan test-tsan test-blender test-web test-slurm install package readme-images test-install test-package bench bench-python bench-cycles fuzz fuzz-smoke clean

all: build

deps:
	@bash scripts/install-deps.sh
	@bash scripts/install-node-deps.sh

build/release/build.ninja: CMakeLists.txt CMakePresets.json | deps
	cmake --preset release

configure: build/release/build.ninja

build: deps configure
	cmake --build --preset release -j $(JOBS)

# Only lx: the demo runs nothing else, and the test binaries are most of a
# full build.
demo: deps configure
	cmake --build --preset release -j $(JOBS) --target lx
	@bash scripts/demo.sh $(LX) $(OUT)

test: build
	ctest --preset release -j $(JOBS)

# Blender as a real glTF client: imports the sample hall's lx export
# headless and checks it (tests/blender/check_import.py).
test-blender: build
	bash scripts/test-blender.sh

# The map viewer in Debian's chromium (playwright-core): lx map of the
# sample exterior served on 127.0.0.1, loaded, zoomed, hovered and clicked
# (scripts/test-web.sh; installs chromium when missing).
test-web: build
	bash scripts/test-web.sh

# lx map and lx batch sharded on a real single-node Slurm (slurm-wlm and
# munge, installed when missing, started as root on ports of their own and
# stopped after): the tiles equal a single-process run (scripts/test-slurm.sh).
test-slurm: build
	bash scripts/test-slurm.sh

# ASan and TSan builds at -O1 -g1 (CMakePresets.json): line tables are all a
# sanitizer report needs, and against -O2 -g they compile the heaviest files
# two to three times faster (cmd_render.cpp 69 s -> 34 s, cell_builder.cpp
# 38 s -> 13 s on this 2-core machine), which keeps CI within its time.
#
# ASAN_OPTIONS holds intercept_tls_get_addr=0 (CMakePresets.json, test
# preset asan): gcc 12's sanitizer runtime takes a dynamic TLS block whose
# address is 16 bytes past a page boundary for glibc 2.19's layout and reads
# the two words before it as a range, which crashes LeakSanitizer's tracer at
# exit ("Tracer caught signal 11") after the test passed
# (google/sanitizers#1322; later runtimes dropped that guess). Mesa's llvmpipe
# driver is dlopen'd with such TLS, so a test that draws hit it twice in a
# row in CI: a retry did not help, the heap layout repeats.
test-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

# The tests that read from many threads at once (VFS and archives, the model
# cache, texture decoding) under ThreadSanitizer. setarch -R: gcc 12's TSan
# cannot map its shadow memory under the wide address randomisation of
# recent kernels.
test-tsan: deps
	cmake --preset tsan
	cmake --build --preset tsan -j $(JOBS)
	setarch $$(uname -m) -R ctest --preset tsan -j $(JOBS)

# lx, the libraries, headers, CMake and pkg-config files, the man page, bash
# completion and the Python module under PREFIX (cmake/install.cmake).
PREFIX ?= /usr/local
install: build
	cmake --install build/release --prefix $(PREFIX)

# build/package/lxengine_VERSION_amd64.deb (cmake/package.cmake).
package: build
	cpack --config build/release/CPackConfig.cmake -B build/package

# The README's pictures (docs/images/), from the sample data.
readme-images: build
	bash scripts/readme-images.sh $(LX)

# examples/ built against an installed tree, not the build tree, and run
# (scripts/test-install.sh).
test-install: build
	bash scripts/test-install.sh build/release

# The .deb installed (dpkg -i on a CI machine, else unpacked with dpkg -x)
# and run: lx --version, lx sample, the man page, import lxengine.
test-package: package
	bash scripts/test-package.sh build/package

# Reading every record of a Morrowind-sized plugin from Python: lxengine
# against a plain Python reader of the record headers (python/bench_records.py).
bench-python: build
	PYTHONPATH=build/release/python /usr/bin/python3 python/bench_records.py

bench: build
	cmake --build --preset release -j $(JOBS) --target lx_bench
	build/release/bench/lx_bench --benchmark_counters_tabular=true $(BENCH_ARGS)

# The ray tracer against Blender's Cycles on the same cells: same picture,
# time to equal error (bench/cycles/README.md; ~6 min on 2 cores).
bench-cycles: build
	bash bench/cycles/run.sh

# libFuzzer targets (clang; docs/RELIABILITY.md). fuzz-smoke: every target for
# 30 s; fuzz: one target (T=nif) or all of them for S seconds each.
fuzz-smoke: deps
	@JOBS=$(JOBS) bash scripts/fuzz.sh smoke 30

fuzz: deps
	@JOBS=$(JOBS) bash scripts/fuzz.sh run $(T) $(S)

clean:
	rm -rf build $(OUT)
