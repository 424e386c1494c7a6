# fixel build.  `make test` and `make demo` are the two commands of the README.
# Everything builds into out/.

OUT       ?= out
CC        ?= cc
CXX       ?= c++
AR        ?= ar
# Boards: make CROSS_COMPILE=arm-linux-gnueabihf- (or aarch64-linux-gnu-) builds the
# library for them; the host tools (OSMesa, OpenImageIO) are left out (docs/embedded.md).
ifneq ($(CROSS_COMPILE),)
CC        := $(CROSS_COMPILE)gcc
CXX       := $(CROSS_COMPILE)g++
AR        := $(CROSS_COMPILE)ar
endif

# The core's hard rules (docs/architecture.md 1): C99, warning-free, no FPU registers on x86-64.
CORE_WARN  = -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
CORE_ARCH := $(shell $(CC) -dumpmachine | grep -qE 'x86_64|aarch64|arm' && echo -mgeneral-regs-only)
CORE_CFLAGS = $(CORE_WARN) $(CORE_ARCH) -O2 -ffreestanding -fno-builtin -Iinclude

CORE_SRC  := $(wildcard src/*.c)
CORE_OBJ  := $(patsubst src/%.c,$(OUT)/core/%.o,$(CORE_SRC))
LIB       := $(OUT)/libfixel.a

# Host programs may use libc, C++ and Debian's libraries.
HOST_CFLAGS   = -std=c99 -O2 -g -Wall -Wextra -Iinclude -Itools/harness
HOST_CXXFLAGS = -std=c++17 -O2 -g -Wall -Wextra -Iinclude -Itools/harness
OIIO_LIBS     = -lOpenImageIO -lOpenImageIO_Util
SAN           = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# Header dependencies: every compile of the core, the tools and the unit tests writes the
# .d of its output (-MMD -MP), and make reads them (DEP_FILES below, TOOLS_DEP in
# tools/tools.mk).  Each output also depends on its .d, whose rule is empty: an output
# built before its .d existed is built again once, and never links against stale headers.
DEPFLAGS      = -MMD -MP

.PHONY: all lib packaging-test check check-corpus check-qemu check-core unit unit-san unit-msan unit-cfg tools conformance band-check span-check mipmap-test test demo bench deps clean

all: lib $(if $(CROSS_COMPILE),,tools)

lib: $(LIB)

$(OUT)/core/%.o: src/%.c $(OUT)/core/%.d
	@mkdir -p $(dir $@)
	$(CC) $(CORE_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(LIB): $(CORE_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	$(AR) rcs $@ $^

# The core may reference memset/memcpy only and may not own writable static data.
check-core: $(LIB)
	sh tools/check-core.sh $(LIB)

# ---- unit tests: plain and under ASan + UBSan (the core rebuilt with sanitizers) ----
UNIT_SRC := $(wildcard tests/unit/*.c)
UNIT_BIN := $(patsubst tests/unit/%.c,$(OUT)/unit/%,$(UNIT_SRC))
UNIT_SAN := $(patsubst tests/unit/%.c,$(OUT)/unit-san/%,$(UNIT_SRC))

$(OUT)/unit/%: tests/unit/%.c $(OUT)/unit/%.d $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(HOST_CFLAGS) $(DEPFLAGS) -Isrc $< $(LIB) -lm -o $@

# The sanitized cores are built once and linked into every test.
SAN_OBJ  := $(patsubst src/%.c,$(OUT)/core-san/%.o,$(CORE_SRC))

$(OUT)/core-san/%.o: src/%.c $(OUT)/core-san/%.d
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Iinclude -Isrc $(SAN) $(DEPFLAGS) -c $< -o $@

$(OUT)/unit-san/%: tests/unit/%.c $(OUT)/unit-san/%.d $(SAN_OBJ)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Iinclude -Isrc $(SAN) $(DEPFLAGS) $< $(SAN_OBJ) -lm -o $@

unit: $(UNIT_BIN)
	@set -e; for t in $(UNIT_BIN); do echo "== $$t"; $$t; done

unit-san: $(UNIT_SAN)
	@set -e; for t in $(UNIT_SAN); do echo "== $$t"; $$t; done

# The same under MemorySanitizer (clang; the core instrumented with each test): a read
# of uninitialised memory fails (issue 17: the class of C1).
MSAN      = -fsanitize=memory -fsanitize-memory-track-origins -fno-omit-frame-pointer
UNIT_MSAN := $(patsubst tests/unit/%.c,$(OUT)/unit-msan/%,$(UNIT_SRC))

MSAN_OBJ := $(patsubst src/%.c,$(OUT)/core-msan/%.o,$(CORE_SRC))
# kept between runs (pattern-rule prerequisites would be deleted as intermediate)
.SECONDARY: $(SAN_OBJ) $(MSAN_OBJ)

$(OUT)/core-msan/%.o: src/%.c $(OUT)/core-msan/%.d
	@mkdir -p $(dir $@)
	clang -std=c99 -O1 -g -Wall -Wextra -Iinclude -Isrc $(MSAN) $(DEPFLAGS) -c $< -o $@

$(OUT)/unit-msan/%: tests/unit/%.c $(OUT)/unit-msan/%.d $(MSAN_OBJ)
	@mkdir -p $(dir $@)
	clang -std=c99 -O1 -g -Wall -Wextra -Iinclude -Isrc $(MSAN) $(DEPFLAGS) $< $(MSAN_OBJ) -lm -o $@

unit-msan: $(UNIT_MSAN)
	@set -e; for t in $(UNIT_MSAN); do echo "== $$t"; MSAN_OPTIONS=halt_on_error=1 $$t; done

DEP_FILES := $(CORE_OBJ:.o=.d) $(SAN_OBJ:.o=.d) $(MSAN_OBJ:.o=.d) \
             $(addsuffix .d,$(UNIT_BIN) $(UNIT_SAN) $(UNIT_MSAN))
$(DEP_FILES):
-include $(wildcard $(DEP_FILES))

# The core with the optional features left out (FX_CFG_* = 0, include/fixel.h).
CFG_OFF = -DFX_CFG_STENCIL=0 -DFX_CFG_FOG=0 -DFX_CFG_ACCUM=0 -DFX_CFG_BAND=0 \
          -DFX_CFG_TEXTURE=0 -DFX_CFG_BLEND=0 -DFX_CFG_LIGHTING=0 -DFX_CFG_LINES=0 \
          -DFX_CFG_ATTRIB=0 -DFX_CFG_DEPTH_TEXTURE=0
$(OUT)/unit-cfg/test_features_off: tests/cfg/test_features_off.c $(CORE_SRC) $(wildcard src/*.h) $(wildcard include/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CORE_WARN) $(CFG_OFF) -O1 -g -Iinclude -Isrc $(SAN) tests/cfg/test_features_off.c $(CORE_SRC) -o $@

unit-cfg: $(OUT)/unit-cfg/test_features_off
	$(OUT)/unit-cfg/test_features_off

# ---- host tools --------------------------------------------------------------------
TOOLS_MK := tools/tools.mk
-include $(TOOLS_MK)

deps:
	@sh tools/setup-deps.sh

# The edit loop (under 3 minutes on 2 cores once built): check-core, the unit tests, a
# slice of the corpus against both drivers, and the band firmware on Cortex-M4 under
# qemu against the host.  `make test` stays the full proof.
CHECK_PASSES := tests/passes/basic.pass tests/passes/depth.pass tests/passes/fill_rule.pass \
                tests/passes/tex_perspective.pass tests/passes/spans_rgb565be_d16.pass \
                tests/passes/panel_320x240.pass tests/passes/mp_mirror.pass \
                tests/passes/prim_lines.pass
check: check-core unit check-corpus check-qemu

check-corpus: $(TOOLS_BIN)
	$(PYTHON) tools/harness/run-conformance --bin $(OUT) --out $(OUT)/check $(CHECK_PASSES)

check-qemu: $(OUT)/embedded/band-host/run.txt $(OUT)/embedded/band-an386/run.txt
	@if [ "$$(grep '^band ' $(OUT)/embedded/band-an386/run.txt)" = "$$(grep '^band ' $(OUT)/embedded/band-host/run.txt)" ]; \
	then echo "check-qemu: Cortex-M4 band frames equal the host's"; \
	else echo "check-qemu: Cortex-M4 band frames DIFFER from the host's"; exit 1; fi

test: deps check-core corpus-check unit unit-san unit-msan unit-cfg examples conformance fuzz-short differential band-check span-check mipmap-test embedded port-test test-vm lightmap-test lightmap-e2e tool-limits gl-test packaging-test

clean:
	rm -rf $(OUT)

# Packaging (issue 22, docs/packaging.md): CMake (add_subdirectory, FetchContent,
# find_package), the Cortex-M4 toolchain file on picolibc under qemu, meson (subproject,
# install) and the Debian packages (native, and armhf cross-built), each through a consumer
# built from scratch in $(OUT)/packaging; the CMake, meson and Debian objects must be the
# Makefile's (tests/packaging/run.sh).  About 8 minutes on 2 loaded cores, 5 of them
# dpkg-buildpackage building the tools.
packaging-test: $(LIB) $(OUT)/embedded/m4f/libfixel.a
	sh tests/packaging/run.sh $(OUT)/packaging $(LIB) $(OUT)/core $(OUT)/embedded/m4f/core "$(CORE_SRC)" \
	    "$(CORE_CFLAGS)" "$(EMB_PROFILE_size)"

# Embedded cross builds, checks, qemu runs (docs/embedded.md).
-include embedded/embedded.mk
-include tools/lightmap/lightmap.mk
-include docs/examples/examples.mk
-include port/port.mk
-include gl/gl.mk

# make bench also prints the panel bus figures and the Cortex-M4 instruction counts.
bench: port-bench embedded-bench
-include tests/fuzz/fuzz.mk
