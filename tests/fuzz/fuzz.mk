# Fuzzing and differential testing (tests/fuzz/README.md, docs/errors.md).  Included at
# the end of the top-level Makefile, which defines OUT, CORE_SRC, TOOLS_BIN, PYTHON.
#
#   make fuzz               every libFuzzer target for FUZZ_SECONDS each (default 60);
#                           fails on any finding.  FUZZ_LONG=1: FUZZ_LONG_SECONDS each
#                           (default 3600), the nightly mode.  New corpus entries stay in
#                           $(OUT)/fuzz/corpus; `make fuzz-merge` folds them into
#                           tests/fuzz/corpus (minimised).
#   make fuzz-short         the fixed-seed round `make test` runs: a fixed number of runs
#                           per target from the committed corpus, about a minute on two
#                           cores.
#   make fuzz-long          the deep round (issue 17): FUZZ_LONG_RUNS (default 10^7)
#                           executions of every target, two at a time, from the committed
#                           corpora, new inputs kept for `make fuzz-merge`; must end with
#                           0 findings.  Hours: docs/errors.md section 5 has the budget.
#   make differential       a fixed-seed batch of DIFF_PASSES (default 240) random passes
#                           rendered by fixel, softpipe and llvmpipe and compared under
#                           per-feature tolerances; a mismatch is shrunk to a minimal pass
#                           file under tests/regress/.  The pass files of tests/regress/
#                           run too.  DIFF_LONG=1: DIFF_LONG_PASSES (default 4000) passes
#                           from a seed of the day.
#   FUZZ_KNOWN=1            (any of the above) silences the findings listed in
#                           tests/fuzz/known.supp: reported, not fixed yet.
#   make integer-audit      unit tests and a fuzz round under clang's -fsanitize=integer
#                           (reporting, not failing): out/fuzz/integer-audit.txt.

FUZZ_CC        ?= clang
FUZZ_CXX       ?= clang++
FUZZ_OUT       := $(OUT)/fuzz
FUZZ_SECONDS   ?= 60
FUZZ_LONG_SECONDS ?= 3600
FUZZ_LONG_RUNS ?= 10000000
FUZZ_JOBS      ?= 2
# UBSan reports halt the run (halt_on_error=1, set in the targets); known findings can be
# silenced while hunting for more with UBSAN_OPTIONS=suppressions=tests/fuzz/known.supp.
FUZZ_SAN       := -fsanitize=address,undefined -fno-omit-frame-pointer
FUZZ_CFLAGS    := -std=c99 -O1 -g -Wall -Wextra -Iinclude -Isrc $(FUZZ_SAN)
FUZZ_CXXFLAGS  := -std=c++17 -O1 -g -Wall -Wextra -Iinclude -Itools/harness $(FUZZ_SAN)
FUZZ_TARGETS   := fuzz_passfile fuzz_render fuzz_api fuzz_equiv
FUZZ_BINS      := $(addprefix $(FUZZ_OUT)/,$(FUZZ_TARGETS))
DIFF_PASSES    ?= 240
DIFF_LONG_PASSES ?= 4000
DIFF_SEED      ?= 1

# The core with coverage instrumentation and sanitizers (objects of their own).
FUZZ_CORE_OBJ  := $(patsubst src/%.c,$(FUZZ_OUT)/core/%.o,$(CORE_SRC))
# Header dependencies as for the core and the tools (DEPFLAGS, Makefile).
FUZZ_TOOL_OBJ  := $(addprefix $(FUZZ_OUT)/tools/,passfile.o render_fixel.o pixels.o)
FUZZ_DEP       := $(FUZZ_CORE_OBJ:.o=.d) $(FUZZ_TOOL_OBJ:.o=.d)
$(FUZZ_DEP):
-include $(wildcard $(FUZZ_DEP))

$(FUZZ_OUT)/core/%.o: src/%.c $(FUZZ_OUT)/core/%.d
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) $(DEPFLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_OUT)/tools/%.o: tools/harness/%.cpp $(FUZZ_OUT)/tools/%.d
	@mkdir -p $(dir $@)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) $(DEPFLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_OUT)/fuzz_passfile: tests/fuzz/fuzz_passfile.cpp $(FUZZ_OUT)/tools/passfile.o
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) -fsanitize=fuzzer $^ -o $@

$(FUZZ_OUT)/fuzz_render: tests/fuzz/fuzz_passfile.cpp $(FUZZ_OUT)/tools/passfile.o \
                         $(FUZZ_OUT)/tools/render_fixel.o $(FUZZ_OUT)/tools/pixels.o $(FUZZ_CORE_OBJ)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) -DFUZZ_RENDER -fsanitize=fuzzer $^ -o $@

# fuzz_api.c includes its operation table and the pass-file command table.
FUZZ_API_TABLES := tests/fuzz/fuzz_ops.def tools/harness/commands.def

$(FUZZ_OUT)/fuzz_api: tests/fuzz/fuzz_api.c $(FUZZ_CORE_OBJ) $(FUZZ_API_TABLES)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer $(filter-out %.def,$^) -o $@

$(FUZZ_OUT)/fuzz_equiv: tests/fuzz/fuzz_api.c $(FUZZ_CORE_OBJ) $(FUZZ_API_TABLES)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -DFUZZ_EQUIV -fsanitize=fuzzer $(filter-out %.def,$^) -o $@

.PHONY: fuzz-build fuzz fuzz-short fuzz-long fuzz-merge differential integer-audit

fuzz-build: $(FUZZ_BINS)

FUZZ_RUN := $(PYTHON) tests/fuzz/run-fuzz --bin $(FUZZ_OUT) -j $(FUZZ_JOBS) $(if $(FUZZ_KNOWN),--known)

fuzz: $(FUZZ_BINS)
	$(FUZZ_RUN) --seconds $(if $(FUZZ_LONG),$(FUZZ_LONG_SECONDS),$(FUZZ_SECONDS)) --keep-corpus

fuzz-short: $(FUZZ_BINS)
	$(FUZZ_RUN) --short

fuzz-long: $(FUZZ_BINS)
	$(FUZZ_RUN) --runs $(FUZZ_LONG_RUNS) --keep-corpus

fuzz-merge: $(FUZZ_BINS)
	$(FUZZ_RUN) --merge

differential: $(TOOLS_BIN)
	$(PYTHON) tests/fuzz/run-differential --bin $(OUT) --out $(OUT)/differential \
	    $(if $(DIFF_LONG),--passes $(DIFF_LONG_PASSES) --seed daily,--passes $(DIFF_PASSES) --seed $(DIFF_SEED)) \
	    --regress tests/regress

integer-audit:
	sh tests/fuzz/integer-audit.sh $(FUZZ_OUT)/integer
