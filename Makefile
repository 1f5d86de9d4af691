# Thin wrapper over CMake. `make demo` and `make test` work on a fresh Debian machine.
SHELL := /bin/bash
BUILD ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build python demo test test-sanitize lint fuzz fuzz-smoke docs-plots docs-registry clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The Python module alone (build/spectrad: `cd build && python3 -c "import spectrad"`).
python: configure
	cmake --build $(BUILD) -j $(JOBS) --target spectrad_python

# The main job: render the built-in default scene both ways and print the RGB-vs-spectral
# report (writes spectrad-default.exr, the PNG previews and the JSON summary here).
demo: build
	$(BUILD)/apps/spectrad render --force

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (any report
# fails its test). The docs label (the docs' commands, covered by the cli test under the
# sanitizers too) is left to `make test`. Built with clang (the release build is GCC's, so both
# compilers build every test), with libFuzzer's coverage instrumentation on the fuzzed readers
# (lib/CMakeLists.txt): the same build is the fuzz targets' (`make fuzz`), so CI compiles the
# library twice, not three times (clang built it in 17 min of CPU against GCC's 33 with the
# sanitizers, measured on this machine's two cores).
SAN_BUILD ?= build-sanitize
# The instrumented builds reuse the release build's sigmoid tables when it has them (fitting
# them under the sanitizers takes minutes; the tables test refits chains in every build).
SIGMOID_TABLES = $(if $(wildcard $(BUILD)/lib/sigmoid/lin_p3d65.sigmoid),-DSPECTRAD_SIGMOID_TABLES_DIR=$(abspath $(BUILD))/lib/sigmoid)
# Instrumented builds with line tables only (-g1): a quarter less compile time than -g on CI's
# two cores (22.8 s against 29.5 s for scene_json.cpp), the sanitizers' reports keep their
# file:line stacks. -O1 would halve the compile time but made the sanitized cli test run
# 1119 s instead of 485 s, more than it saved.
SAN_OPT = -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
SAN_CONFIGURE = CC=clang CXX=clang++ cmake -S . -B $(SAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSPECTRAD_SANITIZE=ON -DSPECTRAD_FUZZ=ON $(SAN_OPT) $(SIGMOID_TABLES) $(CMAKE_FLAGS)
test-sanitize: deps
	$(SAN_CONFIGURE)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 SPECTRAD_TEST_SANITIZED=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS) -LE docs -E '$(SAN_SKIP)'
# Left to `make test`: four statistical tests that repeat the same estimators thousands of
# times (290, 146, 85 and 87 s of the instrumented suite's CPU, measured; their code paths run
# under the sanitizers in the other albedo, sigmoid, harness and adaptive/significance tests).
SAN_SKIP = albedo error estimates cover the true error|sigmoid tables: the round trip over a dense grid|harness: every physically based model passes every check|significance: no false alarms beyond the rate

# clang-format check, the layer order of docs/architecture.md and clang-tidy (.clang-tidy's
# checks) on lib/ and apps/; CI runs it. See scripts/lint.sh.
LINT_BUILD ?= build-lint
lint: deps
	LINT_BUILD=$(LINT_BUILD) JOBS=$(JOBS) scripts/lint.sh

# libFuzzer targets (clang): each runs FUZZ_SECONDS from its corpus in tests/fuzz/corpus;
# new interesting inputs go to $(FUZZ_BUILD)/corpus-<target> (copy the useful ones, and
# every crash, into the corpus). `make fuzz-smoke` is CI's short, reproducible run.
# The targets are built in the sanitizer build (SAN_BUILD: ASan + UBSan + coverage).
FUZZ_BUILD = $(SAN_BUILD)
FUZZ_SECONDS ?= 300
FUZZ_FLAGS ?=
FUZZ_TARGETS = csv cgats scene obj ply merl brdf_table shade_obj texture_names bispectral pbrt mitsuba
fuzz: deps
	$(SAN_CONFIGURE)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus-$$t $(FUZZ_BUILD)/artifacts; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD)/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -max_len=65536 $(FUZZ_FLAGS) \
	    -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t- \
	    $(FUZZ_BUILD)/corpus-$$t tests/fuzz/corpus/$$t 2>&1 | tail -12; \
	  test $${PIPESTATUS[0]} -eq 0; \
	done
# CI's run is reproducible: a fixed seed and a fixed number of executions per target (the
# time limit is only a guard), so a finding fails every run of the same commit, not one in N.
fuzz-smoke:
	$(MAKE) fuzz FUZZ_SECONDS=120 FUZZ_FLAGS="-seed=1 -runs=100000"

# Runs the docs' commands and copies the experiments' plots into docs/experiments/img.
docs-plots: build
	rm -rf $(BUILD)/docs-run
	python3 tests/docs/run_docs.py --bin $(BUILD)/apps/spectrad --docs docs --only experiments --keep $(BUILD)/docs-run
	cp $(BUILD)/docs-run/*/[0-9][0-9]-*.svg $(BUILD)/docs-run/*/[0-9][0-9]-*.png docs/experiments/img/

# Rewrites the docs' BRDF tables and the scene schema's material definitions from the
# registry (a test fails when they differ).
docs-registry: build
	python3 scripts/registry_docs.py $(BUILD)/apps/spectrad docs

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(FUZZ_BUILD) $(LINT_BUILD)
