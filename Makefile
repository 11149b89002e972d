# magpend: the user's entry point.
#   make report     install missing Debian packages, build, (re)run every spec in experiments/
#                   whose spec, inputs or binary changed (build/out/<id>/), then write the report:
#                   build/report/{index.html,report.pdf,manifest.json}. make -j is safe.
#   make report QUICK=1   the same at reduced resolution (a few minutes), in build/out-quick/ and
#                   build/report-quick/; every figure says "quick profile"
#   make test       install missing packages, build, run the test suite (ctest)
#   make fig-ID     run one spec, e.g. make fig-fig04d
#   make bench      run the benchmarks under bench/
#   make asan-test  the test suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/)
#   make format     clang-format every source file
BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
PROFILE    := $(if $(QUICK),quick,full)
OUT        ?= $(BUILD_DIR)/$(if $(QUICK),out-quick,out)
REPORT_DIR ?= $(BUILD_DIR)/$(if $(QUICK),report-quick,report)
MAGPEND    := $(BUILD_DIR)/magpend
SPECS      := $(sort $(wildcard experiments/*.yaml))
SOURCES     = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)

.PHONY: all deps build report test fig-% bench bench-coverage asan-test format clean

all: build

deps:
	@scripts/install-deps

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The runs are rules of a generated makefile ($(OUT)/rules.mk, from `magpend deps`): each result
# depends on its spec, the binary, its log files and the results it reads. A failed run does not
# stop the others (-k); the report then shows it as a failure box, and `make report` fails.
report: build
	@mkdir -p $(OUT)
	$(MAGPEND) deps --out $(OUT) --profile $(PROFILE) --magpend $(MAGPEND) \
	  --makefile $(OUT)/rules.mk $(SPECS)
	@status=0; $(MAKE) --no-print-directory -k -f $(OUT)/rules.mk all || status=1; \
	  $(MAGPEND) index $(OUT) >/dev/null || true; \
	  $(MAGPEND) report --out $(OUT) --report $(REPORT_DIR) || status=1; exit $$status

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

fig-%: build
	$(MAGPEND) run --out $(OUT) --profile $(PROFILE) experiments/$*.yaml

bench: build
	$(BUILD_DIR)/bench/bench_equilibria
	$(BUILD_DIR)/bench/bench_integrators
	$(BUILD_DIR)/bench/bench_plot
	$(BUILD_DIR)/bench/bench_sweeps

# The coverage of the fits' 95 % intervals over 60 synthetic logs (README *Benchmarks*; ~15 min).
bench-coverage: build
	$(BUILD_DIR)/bench/bench_coverage --logs 60

asan-test: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Asan -DMAGPEND_BENCH=OFF
	cmake --build build-asan -j $(JOBS)
	ctest --test-dir build-asan --output-on-failure -j $(JOBS)

format:
	clang-format -i $(SOURCES)

clean:
	rm -rf $(BUILD_DIR) build-asan
