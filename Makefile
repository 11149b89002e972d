# magpend: the user's entry point.
#   make report     install missing Debian packages, build, run every spec in experiments/,
#                   write build/out/<id>/ and build/out/index.{json,html}
#   make test       install missing packages, build, run the test suite (ctest)
#   make fig-ID     run one spec, e.g. make fig-fig04d
#   make bench      run the benchmarks under bench/
#   make asan-test  the test suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/)
#   make format     clang-format every source file
BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
OUT        ?= $(BUILD_DIR)/out
MAGPEND    := $(BUILD_DIR)/magpend
SPECS      := $(sort $(wildcard experiments/*.yaml))
SOURCES     = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)

.PHONY: all deps build report test fig-% bench asan-test format clean

all: build

deps:
	@scripts/install-deps

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

report: build
	$(MAGPEND) run --out $(OUT) $(SPECS)
	$(MAGPEND) index $(OUT)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

fig-%: build
	$(MAGPEND) run --out $(OUT) experiments/$*.yaml

bench: build
	$(BUILD_DIR)/bench/bench_equilibria
	$(BUILD_DIR)/bench/bench_integrators
	$(BUILD_DIR)/bench/bench_plot
	$(BUILD_DIR)/bench/bench_sweeps

asan-test: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Asan -DMAGPEND_BENCH=OFF
	cmake --build build-asan -j $(JOBS)
	ctest --test-dir build-asan --output-on-failure -j $(JOBS)

format:
	clang-format -i $(SOURCES)

clean:
	rm -rf $(BUILD_DIR) build-asan
