# The port layer (docs/port.md): included at the end of the top-level Makefile, which
# defines OUT, LIB, CC, CXX, AR, HOST_CFLAGS, HOST_CXXFLAGS, OIIO_LIBS and SAN.
#
# Targets
#   port          libfixel_port.a, the Linux transport (system libgpiod) and fixel-panel
#   port-test     emulator tests (every profile x rotation, full/partial, timing, bus),
#                 the Linux transport built and tested against libgpiod v1 AND v2
#                 (v2 from bookworm-backports, fetched once into $(OUT)/gpiod-v2), the
#                 same tests under ASan+UBSan; glass images in $(OUT)/port/png
#   port-bench    bus bytes / transfers per frame and the fps each clock gives
#   port-bare     the port on Cortex-M3 under qemu (port/bare.c, bands by DMA) against
#                 the emulator compiled in: panel memory equal to the host build's
#   test-vm       the Linux transport on a real kernel under qemu (gpio-sim, spi-gpio,
#                 spidev); prints why when it has to skip
#   port-clean

PORT_OUT      := $(OUT)/port
PORT_LIB      := $(OUT)/libfixel_port.a
PORT_CFLAGS    = -std=c99 -O2 -g -Wall -Wextra -Wpedantic -Wshadow -Werror -Iinclude
PORT_SRC      := port/profiles.c port/display.c port/profile_file.c port/async.c port/emu.c \
                 port/png.c port/bare.c
PORT_OBJ      := $(patsubst port/%.c,$(PORT_OUT)/%.o,$(PORT_SRC))
PORT_HDR      := include/fixel_port.h include/fixel.h
PORT_MULTIARCH := $(shell $(CC) -print-multiarch 2>/dev/null)

# libgpiod: the system's (Debian 12: 1.6, the v1 API) and v2 from bookworm-backports,
# extracted (never installed) under $(OUT)/gpiod-v2 and found through PKG_CONFIG_LIBDIR.
# The API is chosen by pkg-config in both cases: --atleast-version=2.0 -> FXP_GPIOD_V2.
GPIOD_V2_ROOT := $(OUT)/gpiod-v2
GPIOD_V2_PC   := $(GPIOD_V2_ROOT)/usr/lib/$(PORT_MULTIARCH)/pkgconfig
gpiod_flags    = $$(pkg-config --atleast-version=2.0 libgpiod && echo -DFXP_GPIOD_V2=1) $$(pkg-config --cflags libgpiod)
GPIOD_V1_ENV  :=
GPIOD_V2_ENV   = export PKG_CONFIG_LIBDIR=$(abspath $(GPIOD_V2_PC)) PKG_CONFIG_SYSROOT_DIR=$(abspath $(GPIOD_V2_ROOT));

.PHONY: port port-test port-bench port-clean test-vm

port: $(PORT_LIB) $(OUT)/fixel-panel

$(PORT_OUT)/%.o: port/%.c $(PORT_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(PORT_CFLAGS) -c $< -o $@

$(PORT_LIB): $(PORT_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(PORT_OUT)/png_read.o: tests/port/png_read.cpp tools/harness/image_io.h
	@mkdir -p $(dir $@)
	$(CXX) $(HOST_CXXFLAGS) -c $< -o $@

$(PORT_OUT)/image_io.o: tools/harness/image_io.cpp tools/harness/image_io.h
	@mkdir -p $(dir $@)
	$(CXX) $(HOST_CXXFLAGS) -c $< -o $@

$(PORT_OUT)/output_file.o: tools/harness/output_file.cpp tools/harness/output_file.h
	@mkdir -p $(dir $@)
	$(CXX) $(HOST_CXXFLAGS) -c $< -o $@

# ---- the Linux transport against one libgpiod, selected by pkg-config -----------------
$(PORT_OUT)/linux-sys.o: port/linux.c $(PORT_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(PORT_CFLAGS) $(gpiod_flags) -c $< -o $@

$(PORT_OUT)/linux-v1.o: port/linux.c $(PORT_HDR)
	@mkdir -p $(dir $@)
	@$(GPIOD_V1_ENV) pkg-config --exists libgpiod || { echo "port: libgpiod-dev (1.6) is missing: sh tools/setup-deps.sh"; exit 1; }
	$(GPIOD_V1_ENV) $(CC) $(PORT_CFLAGS) $(gpiod_flags) -c $< -o $@
	@nm $@ | grep -q gpiod_line_request_output || { echo "port: v1 build did not use the v1 API"; exit 1; }

$(GPIOD_V2_PC)/libgpiod.pc: port/fetch-gpiod-v2.sh
	sh port/fetch-gpiod-v2.sh $(GPIOD_V2_ROOT)

$(PORT_OUT)/linux-v2.o: port/linux.c $(PORT_HDR) $(GPIOD_V2_PC)/libgpiod.pc
	@mkdir -p $(dir $@)
	$(GPIOD_V2_ENV) $(CC) $(PORT_CFLAGS) $(gpiod_flags) -c $< -o $@
	@nm $@ | grep -q gpiod_chip_request_lines || { echo "port: v2 build did not use the v2 API"; exit 1; }

PORT_TEST_LINUX_DEPS := tests/port/test_linux.c tests/check.h $(PORT_LIB) $(LIB)

$(PORT_OUT)/test_linux-v1: $(PORT_OUT)/linux-v1.o $(PORT_TEST_LINUX_DEPS)
	$(CC) $(PORT_CFLAGS) -Itests/port tests/port/test_linux.c $(PORT_OUT)/linux-v1.o $(PORT_LIB) $(LIB) \
	  $$(pkg-config --libs libgpiod) -lpthread -o $@

$(PORT_OUT)/test_linux-v2: $(PORT_OUT)/linux-v2.o $(PORT_TEST_LINUX_DEPS)
	$(GPIOD_V2_ENV) $(CC) $(PORT_CFLAGS) -Itests/port tests/port/test_linux.c $(PORT_OUT)/linux-v2.o $(PORT_LIB) $(LIB) \
	  $$(pkg-config --libs libgpiod) -Wl,-rpath,$(abspath $(GPIOD_V2_ROOT))/usr/lib/$(PORT_MULTIARCH) -lpthread -o $@

# ---- emulator tests ----------------------------------------------------------------------
$(PORT_OUT)/test_port: tests/port/test_port.c tests/check.h $(PORT_LIB) $(LIB) \
                       $(PORT_OUT)/png_read.o $(PORT_OUT)/image_io.o $(PORT_OUT)/output_file.o
	$(CC) $(PORT_CFLAGS) -Itests/port -c tests/port/test_port.c -o $(PORT_OUT)/test_port.o
	$(CXX) $(PORT_OUT)/test_port.o $(PORT_OUT)/png_read.o $(PORT_OUT)/image_io.o $(PORT_OUT)/output_file.o $(PORT_LIB) $(LIB) \
	  $(OIIO_LIBS) -lpthread -o $@

# The same tests with the port and the core under ASan + UBSan (no PNG read-back).
$(PORT_OUT)/test_port-san: tests/port/test_port.c tests/check.h $(PORT_SRC) $(PORT_HDR) \
                           $(wildcard src/*.c src/*.h)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Iinclude -Isrc -Itests/port $(SAN) -DTEST_NO_PNG_READ \
	  tests/port/test_port.c $(PORT_SRC) $(wildcard src/*.c) -lpthread -o $@

# The example program, against the system's libgpiod (whichever API pkg-config reports):
# C only, libgpiod and libc (its --png is port/png.c), so a board needs libgpiod-dev and a
# compiler, nothing of the host tools (docs/port.md, "Packages").
# --pass FILE renders pass files with the tools' renderer (C++, no OpenImageIO).
PORT_PASS_OBJ := $(call tool_obj,panel_pass render_fixel) $(TOOLS_COMMON)
$(OUT)/fixel-panel: tools/util/fixel-panel.c $(PORT_OUT)/linux-sys.o $(PORT_LIB) $(LIB) $(PORT_HDR) $(PORT_PASS_OBJ)
	$(CC) $(PORT_CFLAGS) -c tools/util/fixel-panel.c -o $(PORT_OUT)/fixel-panel.o
	$(CXX) $(PORT_OUT)/fixel-panel.o $(PORT_OUT)/linux-sys.o $(PORT_PASS_OBJ) \
	  $(PORT_LIB) $(LIB) $$(pkg-config --libs libgpiod) -lpthread -o $@

port-test: $(PORT_OUT)/test_port $(PORT_OUT)/test_port-san $(PORT_OUT)/test_linux-v1 \
           $(PORT_OUT)/test_linux-v2 $(OUT)/fixel-panel
	@mkdir -p $(PORT_OUT)/png $(PORT_OUT)/tmp
	$(PORT_OUT)/test_port $(PORT_OUT)/png $(PORT_OUT)/tmp
	$(PORT_OUT)/test_port-san "" $(PORT_OUT)/tmp
	rm -rf $(PORT_OUT)/tmp/v1 $(PORT_OUT)/tmp/v2 && mkdir -p $(PORT_OUT)/tmp/v1 $(PORT_OUT)/tmp/v2
	$(PORT_OUT)/test_linux-v1 $(PORT_OUT)/tmp/v1
	$(PORT_OUT)/test_linux-v2 $(PORT_OUT)/tmp/v2
	$(OUT)/fixel-panel --emulate --frames 20 --panel ili9341 --rotation 1 --clock 62.5 >/dev/null
	sh tests/port/cli_test.sh $(OUT)/fixel-panel $(PORT_OUT)/tmp/cli
	@$(MAKE) --no-print-directory port-bare

port-bench: $(OUT)/fixel-panel
	@for p in ili9341 st7789-240x240 st7789-135x240 ili9488; do \
	  for c in 32 62.5 80; do $(OUT)/fixel-panel --emulate --frames 60 --panel $$p --rotation 1 --clock $$c --quiet-frames || exit 1; done; done
	@for c in 32 62.5 80; do $(OUT)/fixel-panel --emulate --frames 120 --panel ili9341 --rotation 1 --clock $$c --scene bounce --quiet-frames || exit 1; done
	@for r in 8 16; do $(OUT)/fixel-panel --emulate --frames 60 --panel ili9341 --rotation 1 --clock 62.5 --bands $$r --quiet-frames || exit 1; done
	@for o in 0 1000; do $(OUT)/fixel-panel --emulate --frames 60 --panel st7789-240x240 --clock 62.5 --te emu --te-offset-us $$o --quiet-frames || exit 1; done

# Real kernel under qemu: gpio-sim + spi-gpio + spidev (port/vm/README in docs/port.md).
test-vm: $(PORT_OUT)/vm-test-v1 $(PORT_OUT)/vm-test-v2
	sh port/vm/run-vm.sh $(abspath $(OUT)/vm) $(abspath $(PORT_OUT)/vm-test-v1) $(abspath $(PORT_OUT)/vm-test-v2)

$(PORT_OUT)/vm-test-v1: tests/port/vm_test.c $(PORT_OUT)/linux-v1.o $(PORT_LIB) $(LIB)
	$(CC) $(PORT_CFLAGS) -static tests/port/vm_test.c $(PORT_OUT)/linux-v1.o $(PORT_LIB) $(LIB) \
	  $$(pkg-config --libs --static libgpiod) -lpthread -o $@

$(PORT_OUT)/vm-test-v2: tests/port/vm_test.c $(PORT_OUT)/linux-v2.o $(PORT_LIB) $(LIB)
	$(CC) $(PORT_CFLAGS) -static tests/port/vm_test.c $(PORT_OUT)/linux-v2.o $(PORT_LIB) $(LIB) \
	  $(abspath $(GPIOD_V2_ROOT))/usr/lib/$(PORT_MULTIARCH)/libgpiod.a -lpthread -o $@

port-clean:
	rm -rf $(PORT_OUT) $(PORT_LIB) $(OUT)/fixel-panel

# ---- bare metal: the port on Cortex-M3 (qemu mps2-an385) against the emulator compiled in --
# port/baremetal/bare_main.c streams 320x240 bands through port/bare.c by "DMA"; the host
# build and the firmware must print the same panel-memory hashes (make port-bare, in
# port-test when the cross compiler and qemu-system-arm are there).
PORT_BARE_SRC := port/baremetal/bare_main.c port/bare.c port/display.c port/profiles.c port/emu.c \
                 embedded/fxp_fmt.c
PORT_BARE_DEP := $(PORT_BARE_SRC) $(PORT_HDR) embedded/fxp_fmt.h embedded/fxp_hash.h
.PHONY: port-bare
$(PORT_OUT)/bare-host/bare: $(PORT_BARE_DEP) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O2 -g -Wall -Wextra -Wpedantic -Werror -DBARE_HOST -DFXP_FREESTANDING=1 -Iinclude -Iembedded \
	  $(PORT_BARE_SRC) $(LIB) -o $@
$(PORT_OUT)/bare-host/run.txt: $(PORT_OUT)/bare-host/bare
	$< > $@ || { cat $@; echo "port-bare: host run failed"; exit 1; }
$(PORT_OUT)/bare-m3/bare.elf: $(PORT_BARE_DEP) embedded/fw/semihost.c embedded/fw/startup_cm.c embedded/fw/mps2.ld \
                              $(EMB)/m3/libfixel.a $(EMB)/m3/mem.o
	@mkdir -p $(dir $@)
	arm-none-eabi-gcc $(EMB_FW_CFLAGS) -Werror -Os -g $(m3_ARCH) -DFXP_FREESTANDING=1 -Iembedded/fw \
	  -nostdlib -nostartfiles -Lembedded/fw -T embedded/fw/mps2.ld -Wl,--gc-sections \
	  $(PORT_BARE_SRC) embedded/fw/semihost.c embedded/fw/startup_cm.c $(EMB)/m3/libfixel.a $(EMB)/m3/mem.o -lgcc -o $@
$(PORT_OUT)/bare-m3/run.txt: $(PORT_OUT)/bare-m3/bare.elf
	timeout 120 $(an385_QEMU) -kernel $< > $@ 2>&1 || { tail -5 $@; echo "port-bare: Cortex-M3 run failed"; exit 1; }
port-bare: $(PORT_OUT)/bare-host/run.txt $(PORT_OUT)/bare-m3/run.txt
	@if [ "$$(grep '^port-bare' $(PORT_OUT)/bare-m3/run.txt)" = "$$(grep '^port-bare' $(PORT_OUT)/bare-host/run.txt)" ] && \
	    [ "$$(grep -c '^port-bare' $(PORT_OUT)/bare-host/run.txt)" -eq 3 ]; then \
	  echo "port-bare: Cortex-M3 (mps2-an385) panel memory equal to the host's in 3 frames"; \
	  grep '^#' $(PORT_OUT)/bare-m3/run.txt | sed 's/^# /port-bare: M3: /'; \
	else echo "port-bare: the Cortex-M3 panel memory DIFFERS from the host's:"; \
	  cat $(PORT_OUT)/bare-host/run.txt $(PORT_OUT)/bare-m3/run.txt; exit 1; fi
