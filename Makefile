# igi -- top-level wrapper around the CMake presets (CMakePresets.json).
#
#   make                 configure + build host-double
#   make test            host-double, host-float, host-asan, then the target
#                        tests (arm-m4f, arm-m7) when the toolchain and qemu
#                        are present; says plainly when they are SKIPPED
#   make test-<preset>   one preset only, e.g. make test-host-float
#   make test TEST_PRESETS="host-float" CTEST_ARGS="-L selftest"
#   make test UNITY_ROOT=/path/to/Unity   every preset built against that Unity
#                        (default: the genuine Unity 2.7.0 of the vendor tree
#                        next to the clone, UNITY_ROOT below, when it is there;
#                        empty: the in-tree subset tests/unity); a change reconfigures
#   make target-test     the target tests alone
#   make bench           build and run every igi_add_bench benchmark (double
#                        and float), then the campaign benchmark
#                        (bench-campaign) and the covariance-analysis benchmark
#                        (bench-covariance); JSON in build/out/
#   make campaign        a Monte Carlo campaign: CAMPAIGN_SEEDS (200) seeds of
#                        the all-random scenario, designs A, B, C, D, on
#                        CAMPAIGN_WORKERS (all) cores -> build/out/campaign/;
#                        prints the summary's main table (docs/campaign.md)
#   make campaign-study  the campaigns of docs/campaigns.md (500 seeds, the
#                        Section V sweep, Myers-Butler) and that page
#   make covariance      the covariance analysis and error budget of the
#                        all-random scenario, A, B, C, D -> build/out/covariance/
#                        (docs/covariance.md)
#   make covariance-check  the analysis against a COVARIANCE_SEEDS (500) seed
#                        campaign -> build/out/covariance-check/covariance.md
#   make coverage        gcovr line + branch coverage of the flight library
#                        (firmware/src, firmware/include; host-coverage);
#                        fails below COVERAGE_MIN_LINES / COVERAGE_MIN_BRANCHES (%)
#   make setup           Python venv .venv from tools/requirements.txt (once)
#   make run             the F-4 mission (igi-sim) and its report
#   make lint            ruff on every Python file (rules: ruff.toml)
#   make misra           cppcheck's MISRA C:2012 addon on firmware/, both
#                        precisions; fails on a finding not in docs/misra.md
#   make analyze         static analysis: gcc -fanalyzer, clang --analyze,
#                        clang-tidy and cppcheck on the firmware and the host
#                        code, both precisions; fails on any finding
#                        (docs/verification.md)
#   make fuzz            build the libFuzzer harnesses (clang, ASan + UBSan;
#                        build/fuzz-double, build/fuzz-float) and run each for
#                        FUZZ_SECONDS (10) s from its seed corpus fuzz/corpus/;
#                        fails on any finding (docs/verification.md)
#   make eva             Frama-C Eva over the firmware (verification/eva/driver.c
#                        over the documented input envelope), double and float,
#                        designs A..D, EVA_JOBS (2) runs at a time; alarms per
#                        kind and precision -> build/out/eva/report.md; fails
#                        above verification/eva/baseline.txt (docs/verification.md);
#                        needs frama-c (apt-get install frama-c-base)
#   make clean           remove the preset build trees (fuzz ones too) and build/out
#   make distclean       clean, and remove .venv

SHELL := /bin/bash
JOBS ?= 2
TEST_PRESETS ?= host-double host-float host-asan
TARGET_PRESETS ?= arm-m4f arm-m7
CTEST_ARGS ?=
PYTHON ?= python3
OUT := build/out
VENV := .venv
VENV_STAMP := $(VENV)/.igi-setup-stamp

# The coverage gate (make coverage): the firmware figures reached, rounded
# down to 0.1 %; they only ratchet up (docs/build.md; goal 100 % / 98 %).
COVERAGE_MIN_LINES ?= 99.3
COVERAGE_MIN_BRANCHES ?= 96.8

ALL_PRESETS := host-double host-float host-asan host-coverage arm-m4f arm-m7

# The Unity every preset builds its tests with (cmake/IgiUnity.cmake).
UNITY_ROOT ?= $(wildcard $(abspath $(CURDIR)/../shared/vendor/Unity-2.7.0))

# Target toolchain detection (a reason string; empty means available).
ARM_GCC := $(shell command -v arm-none-eabi-gcc 2>/dev/null)
QEMU := $(shell command -v qemu-system-arm 2>/dev/null)
ifeq ($(ARM_GCC),)
TARGET_SKIP := arm-none-eabi-gcc not found (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)
else ifeq ($(QEMU),)
TARGET_SKIP := qemu-system-arm not found (apt-get install qemu-system-arm)
else
TARGET_SKIP :=
endif

.PHONY: all build test target-test bench bench-campaign coverage setup run lint misra analyze eva \
        clean distclean campaign campaign-study covariance covariance-check bench-covariance

all: build

build: build-host-double

# Per preset: build/<p>/CMakeCache.txt (configure once; later builds re-run
# CMake themselves when a CMakeLists.txt changes; build/<p>/unity-root.txt
# holds the UNITY_ROOT configured and changes, forcing a reconfigure, only
# when UNITY_ROOT does), build-<p>, test-<p> (which says its Unity first).
.PHONY: FORCE
define PRESET_RULES
build/$(1)/unity-root.txt: FORCE
	@mkdir -p build/$(1)
	@echo '$(UNITY_ROOT)' | cmp -s - $$@ || echo '$(UNITY_ROOT)' > $$@
build/$(1)/CMakeCache.txt: CMakePresets.json build/$(1)/unity-root.txt
	cmake --preset $(1) -DUNITY_ROOT:PATH=$(UNITY_ROOT)
.PHONY: build-$(1) test-$(1)
build-$(1): build/$(1)/CMakeCache.txt
	cmake --build build/$(1) -j$(JOBS)
test-$(1): build-$(1) setup
	@echo "==== preset $(1): tests built with Unity = $$$$(sed -n 's/^IGI_UNITY_SOURCE:INTERNAL=//p' build/$(1)/CMakeCache.txt) ===="
	ctest --preset $(1) $(CTEST_ARGS)
endef
$(foreach p,$(ALL_PRESETS),$(eval $(call PRESET_RULES,$(p))))

test: setup
	@set -e; for p in $(TEST_PRESETS); do \
	  echo "==== make test: preset $$p ===="; \
	  $(MAKE) --no-print-directory test-$$p; \
	done
	@$(MAKE) --no-print-directory target-test
	@echo "==== make test: all requested test runs passed ===="

# arm-m7 needs the double-precision multilib and qemu's mps2-an500 machine.
M7_SKIP = $(shell \
  arm-none-eabi-gcc -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard -print-multi-directory 2>/dev/null \
    | grep -q 'dp/hard' || echo "toolchain has no fpv5-d16 hard-float multilib;"; \
  qemu-system-arm -machine help 2>/dev/null | grep -q mps2-an500 || echo "qemu lacks mps2-an500")

target-test:
ifeq ($(TARGET_SKIP),)
	@set -e; for p in $(TARGET_PRESETS); do \
	  if [ "$$p" = arm-m7 ] && [ -n "$(M7_SKIP)" ]; then \
	    echo "==== target tests arm-m7 SKIPPED: $(M7_SKIP) ===="; continue; fi; \
	  echo "==== target tests: preset $$p (qemu-system-arm) ===="; \
	  $(MAKE) --no-print-directory test-$$p; \
	done
else
	@echo "==== target tests SKIPPED: $(TARGET_SKIP) ===="
endif

bench: build/host-double/CMakeCache.txt build/host-float/CMakeCache.txt
	@mkdir -p $(OUT)/target
	@test -f $(OUT)/target/f4_stream.txt || { cmake --build build/host-double -j$(JOBS) --target igi-sim && \
	  build/host-double/igi-sim --scenario tools/scenarios/f4_mission.yaml --design none --quiet \
	    --out $(OUT)/target/sim --dump-inputs $(OUT)/target/f4_stream.txt; }
	cmake --build build/host-double -j$(JOBS) --target bench
	cmake --build build/host-float -j$(JOBS) --target bench
	cmake -DOUT_DIR=$(CURDIR)/$(OUT) -P cmake/IgiBenchMerge.cmake
	@$(MAKE) --no-print-directory bench-campaign
	@$(MAKE) --no-print-directory bench-covariance

# The campaign benchmark (tools/bench_campaign.py): BENCH_CAMPAIGN_MISSIONS missions x
# A, B, C (legacy) through the orchestrator, median of 3, and the 1 -> 2 worker scaling
# on 200 missions; build/out/bench_campaign.json.  The 60-s goal is reported, not judged.
BENCH_CAMPAIGN_MISSIONS ?= 1000
bench-campaign: setup build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-campaign-block
	$(VENV)/bin/python tools/bench_campaign.py --exe build/host-double/igi-campaign-block \
	  --missions $(BENCH_CAMPAIGN_MISSIONS) --out $(OUT)/bench_campaign.json

# The covariance benchmark (tools/bench_covariance.py): igi-covariance on the 1500-s
# all-random mission, A, B, C, median of 3; build/out/bench_covariance.json.  The 30-s goal
# is reported, not judged.
bench-covariance: setup build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-covariance
	$(VENV)/bin/python tools/bench_covariance.py --exe build/host-double/igi-covariance \
	  --out $(OUT)/bench_covariance.json

coverage: build-host-coverage
	@command -v gcovr >/dev/null || { echo "gcovr not found (apt-get install gcovr)"; exit 1; }
	find build/host-coverage -name '*.gcda' -delete
	ctest --preset host-coverage $(CTEST_ARGS)
	@mkdir -p $(OUT)/coverage
	gcovr --root . --filter 'firmware/src/' --filter 'firmware/include/' \
	  --branches --print-summary \
	  --txt $(OUT)/coverage/coverage.txt \
	  --html-details $(OUT)/coverage/index.html \
	  --json-summary-pretty --json-summary $(OUT)/coverage/summary.json \
	  --fail-under-line $(COVERAGE_MIN_LINES) \
	  --fail-under-branch $(COVERAGE_MIN_BRANCHES) \
	  build/host-coverage/firmware \
	  || { echo "coverage below the gate (lines $(COVERAGE_MIN_LINES) %, branches $(COVERAGE_MIN_BRANCHES) %) or gcovr failed"; exit 1; }
	@echo "coverage report: $(OUT)/coverage/index.html"

setup: $(VENV_STAMP)

$(VENV_STAMP): tools/requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install --quiet -r tools/requirements.txt
	touch $@

run: setup build
	@mkdir -p $(OUT)
	build/host-double/igi-sim --scenario tools/scenarios/f4_mission.yaml --design all --out $(OUT)
	$(VENV)/bin/python tools/report.py --out $(OUT)

lint: setup
	$(VENV)/bin/ruff check .

# Standard library only (no venv needed); cppcheck runs its addon with python3.
misra:
	@command -v cppcheck >/dev/null || { echo "cppcheck not found (apt-get install cppcheck)"; exit 1; }
	$(PYTHON) tools/misra/misra_check.py --jobs $(JOBS)

# gcc, clang and clang-tidy take each file's command from the presets' compile
# databases, so both are configured first (not built).  Standard library only,
# like misra.
analyze: build/host-double/CMakeCache.txt build/host-float/CMakeCache.txt
	@command -v cppcheck >/dev/null || { echo "cppcheck not found (apt-get install cppcheck)"; exit 1; }
	@command -v clang >/dev/null && command -v clang-tidy >/dev/null \
	  || { echo "clang or clang-tidy not found (apt-get install clang clang-tidy)"; exit 1; }
	$(PYTHON) tools/analyze/analyze.py --jobs $(JOBS)

# --- Frama-C Eva (docs/verification.md, "Proof of absence of run-time errors").
# tools/eva/eva.py: one Eva run per precision and design of the driver
# verification/eva/driver.c with every firmware source, at the -eva-precision
# of the baseline (EVA_PRECISION overrides it, and then the gate says the
# baseline is for another precision); fails when a precision has more alarms of
# a kind than verification/eva/baseline.txt allows (a ratchet: only down).
# Standard library only, like misra.
EVA_JOBS ?= $(JOBS)
EVA_PRECISION ?=
eva:
	@command -v frama-c >/dev/null || { echo "eva: frama-c not found (Debian 12: apt-get install frama-c-base)"; exit 1; }
	$(PYTHON) tools/eva/eva.py --jobs $(EVA_JOBS) $(if $(EVA_PRECISION),--precision $(EVA_PRECISION))

# --- Fuzzing (fuzz/, docs/verification.md).  Two clang trees of the whole
# project, everything instrumented for libFuzzer with ASan and UBSan (a
# sanitizer report stops the run), -O1 with line tables (stack traces) and
# assertions on; only the harnesses of FUZZ_RUNS are built (all of them:
# target fuzz_all).  Each harness runs FUZZ_SECONDS from a working corpus in its tree,
# seeded by fuzz/corpus/<harness>/; a finding is saved under build/out/fuzz/
# and fails the target.  The filter API harness runs in both precisions, the
# others (precision-independent code) in double.
FUZZ_SECONDS ?= 10
FUZZ_CC ?= clang
FUZZ_RUNS ?= double:scenario double:scenario_set double:stream double:filter_api float:filter_api
.PHONY: fuzz
FUZZ_SAN := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
build/fuzz-%/CMakeCache.txt:
	cmake -S . -B build/fuzz-$* -DCMAKE_C_COMPILER=$(FUZZ_CC) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
	  -DIGI_FUZZ=ON -DIGI_FLOAT=$(if $(filter float,$*),ON,OFF) -DUNITY_ROOT:PATH=$(UNITY_ROOT) \
	  "-DCMAKE_C_FLAGS=$(FUZZ_SAN) -Wno-unknown-warning-option" \
	  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
fuzz:
	@command -v $(FUZZ_CC) >/dev/null || { echo "$(FUZZ_CC) not found (apt-get install clang libclang-rt-14-dev)"; exit 1; }
	@set -e; for p in $(sort $(foreach r,$(FUZZ_RUNS),$(firstword $(subst :, ,$(r))))); do \
	  $(MAKE) --no-print-directory build/fuzz-$$p/CMakeCache.txt; \
	  cmake --build build/fuzz-$$p -j$(JOBS) --target \
	    $$(for r in $(FUZZ_RUNS); do [ "$${r%%:*}" = $$p ] && echo fuzz_$${r##*:}; done); done
	@mkdir -p $(OUT)/fuzz
	@fail=0; for r in $(FUZZ_RUNS); do p=$${r%%:*}; h=$${r##*:}; \
	  mkdir -p build/fuzz-$$p/corpus/$$h; log=$(OUT)/fuzz/$$p-$$h.log; \
	  if build/fuzz-$$p/fuzz/fuzz_$$h build/fuzz-$$p/corpus/$$h fuzz/corpus/$$h \
	       -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
	       -artifact_prefix=$(OUT)/fuzz/$$p-$$h- > $$log 2>&1; then v=ok; else v=FINDING; fail=1; fi; \
	  echo "fuzz $$p $$h: $$v, $$(sed -n 's/^stat::number_of_executed_units: *//p' $$log) executions" \
	    "in $(FUZZ_SECONDS) s, corpus $$(ls build/fuzz-$$p/corpus/$$h | wc -l) new + $$(ls fuzz/corpus/$$h | wc -l) seeds," \
	    "$$(grep -o 'cov: [0-9]*' $$log | tail -n1) (log $$log)"; \
	  if [ $$v != ok ]; then grep -E 'ERROR|property broken|SUMMARY|artifact' $$log | head -n 8; fi; \
	done; exit $$fail

clean:
	rm -rf $(addprefix build/,$(ALL_PRESETS)) build/fuzz-double build/fuzz-float $(OUT)

distclean: clean
	rm -rf $(VENV)

# --- Flight target: replay the F-4 mission's filter input stream on
# the emulated target and on the host, compare, and report the footprint.
# The stream is that of --design all: design D takes its baro records, A, B
# and C ignore them.
TARGET_OUT := $(OUT)/target
TARGET_SCENARIO ?= tools/scenarios/f4_mission.yaml
TARGET_PAIRS ?= host-float:arm-m4f host-double:arm-m7
# cycles of each M4F filter traced for the cycle estimate (tools/target_trace.py)
TRACE_CYCLES ?= 5
.PHONY: target-run target-report
target-run: setup
ifeq ($(TARGET_SKIP),)
	@mkdir -p $(TARGET_OUT)
	@$(MAKE) --no-print-directory build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-sim igi_stream_pack
	build/host-double/igi-sim --scenario $(TARGET_SCENARIO) --design all --quiet \
	  --out $(TARGET_OUT)/sim --dump-inputs $(TARGET_OUT)/f4_stream.txt
	build/host-double/firmware/target/replay/igi-stream-pack \
	  $(TARGET_OUT)/f4_stream.txt $(TARGET_OUT)/f4_stream.bin
	@set -e; for pair in $(TARGET_PAIRS); do h=$${pair%%:*}; t=$${pair##*:}; \
	  if [ "$$t" = arm-m7 ] && [ -n "$(M7_SKIP)" ]; then \
	    echo "==== target-run $$t SKIPPED: $(M7_SKIP) ===="; continue; fi; \
	  echo "==== target-run: $$h (host) vs $$t (qemu) ===="; \
	  $(MAKE) --no-print-directory build/$$h/CMakeCache.txt build/$$t/CMakeCache.txt; \
	  cmake --build build/$$h -j$(JOBS) --target replay-run; \
	  cmake --build build/$$t -j$(JOBS) --target replay-run; \
	  $(VENV)/bin/python tools/target_run.py --host $(TARGET_OUT)/$$h \
	    --target $(TARGET_OUT)/$$t --label $$t --json $(TARGET_OUT)/compare_$$t.json; \
	done
else
	@echo "==== target-run SKIPPED: $(TARGET_SKIP) ===="
endif

target-report: target-run
ifeq ($(TARGET_SKIP),)
	@set -e; args=; for pair in $(TARGET_PAIRS); do t=$${pair##*:}; \
	  if [ "$$t" = arm-m7 ] && [ -n "$(M7_SKIP)" ]; then continue; fi; \
	  cmake --build build/$$t -j$(JOBS); args="$$args --preset $$t=build/$$t"; \
	  if [ "$$t" = arm-m4f ]; then $(VENV)/bin/python tools/target_trace.py --build build/$$t \
	    --pack $(TARGET_OUT)/f4_stream.bin --out $(TARGET_OUT)/$$t-trace --cycles $(TRACE_CYCLES); fi; \
	done; \
	$(VENV)/bin/python tools/target_report.py $$args --replay-root $(TARGET_OUT) \
	  --json $(OUT)/target_report.json
else
	@echo "==== target-report SKIPPED: $(TARGET_SKIP) ===="
endif

# --- Fixed-point dynamic range of the filter's U, D and states over the F-4
# mission; regenerates docs/dynamic_range.md and build/out/dynamic_range.json.
.PHONY: dynamic-range
dynamic-range: setup
	@$(MAKE) --no-print-directory build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-sim dump_raw
	@mkdir -p $(OUT)
	build/host-double/igi-sim --scenario tools/scenarios/f4_mission.yaml --design none --quiet \
	  --out $(OUT)/dynamic_range_sim --dump-inputs $(OUT)/dynamic_range_inputs.txt
	$(VENV)/bin/python tools/dynamic_range.py --stream $(OUT)/dynamic_range_inputs.txt \
	  --dump-raw build/host-double/bench/filter/dump_raw --linearization legacy

# --- The comparison with the report (docs/results.md): the report's case with
# both linearizations, a 10-seed study of the all-random scenario, and the
# satellite-geometry scan; pastes the generated tables into docs/results.md.
# Then design D's goals (tools/design_d_study.py, docs/design_d.md): DESIGN_D_SEEDS
# seeds of the all-random scenario (A, B, C, D), DESIGN_D_CASE_SEEDS of the report's
# case, DESIGN_D_CRUISE_SEEDS of the six-hour cruise (A, D), the tilt floor on the
# report's designs, on DESIGN_D_WORKERS local processes (empty: every core) ->
# build/out/design_d/s<seeds>-<case seeds>-<cruise seeds>/ (a campaign directory holds
# one campaign of one build: remove it to fly it again with another build);
# pastes the table into docs/design_d.md.  A quick run:
#   make results DESIGN_D_SEEDS=20 DESIGN_D_CASE_SEEDS=5 DESIGN_D_CRUISE_SEEDS=4
DESIGN_D_SEEDS ?= 500
DESIGN_D_CASE_SEEDS ?= 100
DESIGN_D_CRUISE_SEEDS ?= 100
DESIGN_D_WORKERS ?=
.PHONY: results
results: setup
	@$(MAKE) --no-print-directory build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-sim igi-campaign-block
	$(VENV)/bin/python tools/seed_study.py --seeds 10 --out $(OUT) \
	  --igi-sim build/host-double/igi-sim --paste docs/results.md
	$(VENV)/bin/python tools/design_d_study.py \
	  --out $(OUT)/design_d/s$(DESIGN_D_SEEDS)-$(DESIGN_D_CASE_SEEDS)-$(DESIGN_D_CRUISE_SEEDS) \
	  --exe build/host-double/igi-campaign-block --seeds $(DESIGN_D_SEEDS) \
	  --case-seeds $(DESIGN_D_CASE_SEEDS) --cruise-seeds $(DESIGN_D_CRUISE_SEEDS) \
	  $(if $(DESIGN_D_WORKERS),--workers $(DESIGN_D_WORKERS)) --paste docs/design_d.md

# --- Monte Carlo campaigns (docs/campaign.md).  `make campaign`: CAMPAIGN_SEEDS seeds
# of the all-random scenario, designs A, B, C, D, the scenario's linearization, on
# CAMPAIGN_WORKERS local processes (empty: every core); resumes an interrupted run of
# the same definition; prints the main table of build/out/campaign/summary.md.
CAMPAIGN_SEEDS ?= 200
CAMPAIGN_WORKERS ?=
CAMPAIGN_SCENARIO ?= tools/scenarios/f4_mission_random.yaml
CAMPAIGN_OUT := $(OUT)/campaign
campaign: setup build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-campaign-block igi-sim
	@lin=$$(build/host-double/igi-sim --scenario $(CAMPAIGN_SCENARIO) --dump-scenario-json - \
	  | $(VENV)/bin/python -c 'import json, sys; print(json.load(sys.stdin)["filter"]["linearization"])') \
	  && set -x && $(VENV)/bin/python tools/campaign.py run --scenario $(CAMPAIGN_SCENARIO) \
	  --designs A,B,C,D --linearizations $$lin --seeds 1:$(CAMPAIGN_SEEDS) --out $(CAMPAIGN_OUT) \
	  --exe build/host-double/igi-campaign-block \
	  $(if $(CAMPAIGN_WORKERS),--workers $(CAMPAIGN_WORKERS))
	@$(VENV)/bin/python -c 'import sys; sys.path.insert(0, "tools"); \
	  from igi.campaign.report import main_table; \
	  sys.stdout.write(main_table(open("$(CAMPAIGN_OUT)/summary.md", encoding="utf-8").read()))'
	@echo "summary: $(CAMPAIGN_OUT)/summary.md, figures: $(CAMPAIGN_OUT)/figures/"

# The campaigns docs/campaigns.md reports (tools/campaign_study.py): >= 500 seeds of the
# random scenario (A, B, C, both linearizations), the Section V sweep (jamming-onset
# altitude x initial e_po, B and C), Myers-Butler (design C's two scale-factor models);
# into build/out/campaigns/, then the page from their stats (and bench_campaign.json).
campaign-study: setup build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-campaign-block
	$(VENV)/bin/python tools/campaign_study.py --out $(OUT)/campaigns \
	  --exe build/host-double/igi-campaign-block \
	  $(if $(CAMPAIGN_WORKERS),--workers $(CAMPAIGN_WORKERS)) \
	  --bench $(OUT)/bench_campaign.json --fragment docs/campaigns.md

# --- Covariance analysis (docs/covariance.md).  `make covariance`: the error budget of
# COVARIANCE_SCENARIO (the all-random scenario), A, B, C, D, its linearization ->
# build/out/covariance/ (covariance.blk, budget.json, summary.md, figures/); prints the
# summary's first design.  `make covariance-check`: the same against a COVARIANCE_SEEDS
# campaign (build/out/covariance-check/campaign/, resumed when it is there) ->
# build/out/covariance-check/covariance.md.
COVARIANCE_SCENARIO ?= tools/scenarios/f4_mission_random.yaml
COVARIANCE_SEEDS ?= 500
COVARIANCE_OUT := $(OUT)/covariance
COVARIANCE_LIN = $$(build/host-double/igi-sim --scenario $(COVARIANCE_SCENARIO) \
  --dump-scenario-json - | $(VENV)/bin/python -c \
  'import json, sys; print(json.load(sys.stdin)["filter"]["linearization"])')
covariance: setup build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-covariance igi-sim
	@lin=$(COVARIANCE_LIN) && set -x && $(VENV)/bin/python tools/covariance.py run \
	  --scenario $(COVARIANCE_SCENARIO) --designs A,B,C,D --linearization $$lin \
	  --exe build/host-double/igi-covariance --out $(COVARIANCE_OUT)
	@sed -n '/^## Design A/,/^## Design B/p' $(COVARIANCE_OUT)/summary.md | sed '$$d'
	@echo "summary: $(COVARIANCE_OUT)/summary.md, budget: $(COVARIANCE_OUT)/budget.json, figures: $(COVARIANCE_OUT)/figures/"

covariance-check: setup build/host-double/CMakeCache.txt
	cmake --build build/host-double -j$(JOBS) --target igi-covariance igi-campaign-block igi-sim
	@lin=$(COVARIANCE_LIN) && set -x && $(VENV)/bin/python tools/covariance.py check \
	  --scenario $(COVARIANCE_SCENARIO) --designs A,B,C,D --linearization $$lin \
	  --seeds 1:$(COVARIANCE_SEEDS) --exe build/host-double/igi-covariance \
	  --campaign-exe build/host-double/igi-campaign-block \
	  --campaign $(OUT)/covariance-check/campaign --out $(OUT)/covariance-check \
	  $(if $(CAMPAIGN_WORKERS),--workers $(CAMPAIGN_WORKERS))
	@echo "report: $(OUT)/covariance-check/covariance.md"
