# magpend: the user's entry point.
#   make report     install missing Debian packages, build, (re)run every spec in experiments/
#                   whose spec, inputs or binary changed (build/out/<id>/), then write the report:
#                   build/report/{index.html,report.pdf,manifest.json}, and print which files
#                   changed against the previous report (manifest.previous.json). make -j is safe.
#   make report QUICK=1   the same at reduced resolution (a few minutes), in build/out-quick/ and
#                   build/report-quick/; every figure says "quick profile"
#   make report MPI=N   the same with the tiled specs (period maps, basins) under
#                   `$(MPIEXEC) -n N` (MPIEXEC: mpirun); the outputs are the same bytes
#   make test       install missing packages, build, run the test suite (ctest)
#   make fig-ID     run one spec and what it reads (a composite's panels…), e.g. make fig-fig04
#   make bench      run the benchmarks under bench/
#   make asan-test  the test suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/)
#   make fuzz       libFuzzer on the expression parser, the spec reader and the CSV, LVM and
#                   table log readers, FUZZ_SECONDS (300) each (build-fuzz/, clang; scripts/fuzz)
#   make format     clang-format every source file
#   make install    build, then install under PREFIX (default /usr/local; DESTDIR honoured)
#   make clean      remove the build's binaries (the results in build/out*, build/report* stay)
#   make clean-results   remove the results: build/out*, build/report*
# NO_DEPS=1 (or a system without dpkg-query) skips scripts/install-deps.
BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
NPROC      := $(shell nproc 2>/dev/null || echo 2)
# Jobs and threads of the runs under `make report` and `make fig-ID`: make's -jN gives N jobs (-j
# without N: unlimited); without -j the runs still go one job per core (many kinds integrate on one
# thread, so one job of every core would leave cores idle), or one job under MPI=N (its ranks
# share the cores). Each job's threads are the cores divided among the jobs, so `make report` and
# `make -j2 report` on 2 cores both run 2 jobs of 1 thread, not 2 of 2. Read in the recipe, where
# MAKEFLAGS holds -jN. A MAGPEND_THREADS set by the caller wins.
JOBS_FLAG   = $(lastword $(filter -j%,$(MAKEFLAGS)))
MAKE_JOBS   = $(if $(JOBS_FLAG),$(or $(patsubst -j%,%,$(JOBS_FLAG)),$(NPROC)),$(if $(MPI),1,$(NPROC)))
# The sub-make's -j when the caller gave none (with one, the sub-make shares its job server).
RUN_JFLAG   = $(if $(JOBS_FLAG),,-j$(MAKE_JOBS))
# With MPI=N each job's N ranks share its cores too.
RUN_THREADS = $(shell t=$$(( $(NPROC) / $(MAKE_JOBS) / $(or $(MPI),1) )); [ $$t -ge 1 ] || t=1; echo $$t)
# Several jobs at once print one line each when they finish ("id: ok -> …") and no progress bars
# that would draw over each other (MAGPEND_PROGRESS, core/io/progress.hpp); a MAGPEND_PROGRESS set
# by the caller wins (`lines`: also one line per finished sweep). Read in the recipe, as MAKE_JOBS.
PROGRESS    = $(if $(filter 1,$(MAKE_JOBS)),,MAGPEND_PROGRESS=$${MAGPEND_PROGRESS:-off})
PROFILE    := $(if $(QUICK),quick,full)
OUT        ?= $(BUILD_DIR)/$(if $(QUICK),out-quick,out)
REPORT_DIR ?= $(BUILD_DIR)/$(if $(QUICK),report-quick,report)
PREFIX     ?= /usr/local
MAGPEND    := $(BUILD_DIR)/magpend
MPIEXEC    ?= mpirun
MPIRUN     := $(if $(MPI),$(MPIEXEC) -n $(MPI))
SPECS      := $(sort $(wildcard experiments/*.yaml))
SOURCES     = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)

.PHONY: all deps build report test fig-% bench bench-coverage asan-test fuzz format clean clean-results install

all: build

deps:
	@if [ -n "$(NO_DEPS)" ] && [ "$(NO_DEPS)" != 0 ]; then \
	  echo "NO_DEPS=$(NO_DEPS): not checking Debian packages"; \
	elif ! command -v dpkg-query >/dev/null 2>&1; then \
	  echo "no dpkg-query (not Debian): not checking packages; see README.md, section Dependencies"; \
	else scripts/install-deps; fi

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
	@echo "runs: $(MAKE_JOBS) job(s) at once, $${MAGPEND_THREADS:-$(RUN_THREADS)} thread(s) each (MAGPEND_THREADS)"
	@status=0; MAGPEND_THREADS=$${MAGPEND_THREADS:-$(RUN_THREADS)} $(PROGRESS) \
	  $(MAKE) $(RUN_JFLAG) --no-print-directory -k -f $(OUT)/rules.mk MPIRUN="$(MPIRUN)" all \
	  || status=1; \
	  $(MAGPEND) index $(OUT) >/dev/null || true; \
	  $(MAGPEND) report --results $(OUT) --report $(REPORT_DIR) || status=1; \
	  if [ -f $(REPORT_DIR)/manifest.previous.json ]; then \
	    echo "against the previous report:"; \
	    $(MAGPEND) compare $(REPORT_DIR)/manifest.previous.json $(REPORT_DIR)/manifest.json; \
	    [ $$? -le 1 ] || status=1; \
	  fi; exit $$status

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# One spec through the same rules as the report: the results it reads (a composite's panels, a
# fit's rig runs, from_fit sources) are (re)made first when missing or out of date.
fig-%: build
	@test -f experiments/$*.yaml || { echo "no spec experiments/$*.yaml"; exit 2; }
	@mkdir -p $(OUT)
	@$(MAGPEND) deps --out $(OUT) --profile $(PROFILE) --magpend $(MAGPEND) \
	  --makefile $(OUT)/rules.mk $(SPECS)
	@MAGPEND_THREADS=$${MAGPEND_THREADS:-$(RUN_THREADS)} $(PROGRESS) \
	  $(MAKE) $(RUN_JFLAG) --no-print-directory -f $(OUT)/rules.mk MPIRUN="$(MPIRUN)" \
	  $(OUT)/$*/result.json

bench: build
	$(BUILD_DIR)/bench/bench_equilibria
	$(BUILD_DIR)/bench/bench_integrators
	$(BUILD_DIR)/bench/bench_plot
	$(BUILD_DIR)/bench/bench_fits
	$(BUILD_DIR)/bench/bench_sweeps

# The coverage of the fits' 95 % intervals over 60 synthetic logs (docs/benchmarks.md; ~15 min).
bench-coverage: build
	$(BUILD_DIR)/bench/bench_coverage --logs 60

asan-test: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Asan -DMAGPEND_BENCH=OFF
	cmake --build build-asan -j $(JOBS)
	ctest --test-dir build-asan --output-on-failure -j $(JOBS)

FUZZ_SECONDS ?= 300
fuzz: deps
	scripts/fuzz --install $(FUZZ_SECONDS)

format:
	clang-format -i $(SOURCES)

install: build
	cmake -S . -B $(BUILD_DIR) -DCMAKE_INSTALL_PREFIX=$(PREFIX)
	cmake --build $(BUILD_DIR) -j $(JOBS) --target magpend
	DESTDIR="$(DESTDIR)" cmake --install $(BUILD_DIR)

# Binaries and objects only: the runs' results and the reports are kept.
clean:
	@if [ -f $(BUILD_DIR)/CMakeCache.txt ]; then cmake --build $(BUILD_DIR) --target clean; fi
	rm -rf build-asan build-fuzz

clean-results:
	rm -rf $(BUILD_DIR)/out $(BUILD_DIR)/out-quick $(BUILD_DIR)/report $(BUILD_DIR)/report-quick
