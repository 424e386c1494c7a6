# libfixel-gl and libfixel-osmesa (docs/gl.md), the GL programs compared against OSMesa
# (make gl-test) and the ES 1.1 program on Cortex-M4.  Included by the top-level Makefile
# (OUT, LIB, CC, PREFIX, DESTDIR come from there and embedded/embedded.mk).

GL_OUT    := $(OUT)/gl
GL_WARN   := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
GL_CFLAGS := $(GL_WARN) -O2 -g -Iinclude -Igl
GL_HDR    := $(wildcard gl/*.h) $(wildcard include/GL/*.h) $(wildcard include/*.h)
GL_ES_SRC := $(wildcard gl/es_*.c)
GL_SRC    := $(GL_ES_SRC) gl/gl13.c
GL_OBJ    := $(patsubst gl/%.c,$(GL_OUT)/obj/%.o,$(GL_SRC))
GL_LIB    := $(GL_OUT)/libfixel-gl.a
OSMESA_LIB := $(GL_OUT)/libfixel-osmesa.a

.PHONY: gl gl-test gl-install gl-es-m4

gl: $(GL_LIB) $(OSMESA_LIB)

$(GL_OUT)/obj/%.o: gl/%.c $(GL_HDR)
	@mkdir -p $(dir $@)
	$(CC) $(GL_CFLAGS) -c $< -o $@

$(GL_LIB): $(GL_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(OSMESA_LIB): $(GL_OUT)/obj/osmesa.o
	rm -f $@
	$(AR) rcs $@ $^

# make install: the GL headers go under include/fixel-gl, so <GL/gl.h> of a program
# built with fixel-osmesa.pc is fixel's even where Mesa's are in /usr/include.
install: gl-install
gl-install: $(GL_LIB) $(OSMESA_LIB) gl/fixel-osmesa.pc.in
	install -d $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/include/fixel-gl/GL
	install -m 644 $(GL_LIB) $(OSMESA_LIB) $(DESTDIR)$(PREFIX)/lib/
	install -m 644 include/GL/gl.h include/GL/glext.h include/GL/osmesa.h include/GL/fxgl.h \
	    $(DESTDIR)$(PREFIX)/include/fixel-gl/GL/
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(EMB_PC_VERSION)|g' gl/fixel-osmesa.pc.in \
	    > $(DESTDIR)$(PREFIX)/lib/pkgconfig/fixel-osmesa.pc
	chmod 644 $(DESTDIR)$(PREFIX)/lib/pkgconfig/fixel-osmesa.pc

# ---- the programs: each built against Mesa's libOSMesa and against fixel's --------------
GL_PROGS    := $(sort $(basename $(notdir $(wildcard tests/gl/prog_*.c))))
GL_PREFIX   := $(abspath $(GL_OUT)/prefix)
GL_PC       := PKG_CONFIG_PATH=$(GL_PREFIX)/lib/pkgconfig pkg-config
GL_PROG_HDR := tests/gl/prog.h

$(GL_OUT)/prefix/lib/pkgconfig/fixel-osmesa.pc: $(GL_LIB) $(OSMESA_LIB) $(LIB) gl/fixel-osmesa.pc.in $(GL_HDR)
	$(MAKE) --no-print-directory install PREFIX=$(GL_PREFIX) DESTDIR= > /dev/null

$(GL_OUT)/mesa/%: tests/gl/%.c $(GL_PROG_HDR)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O2 -g -Wall -Wextra -Werror -Itests/gl $< $(OSMESA_LIBS) -lm -o $@

$(GL_OUT)/fixel/%: tests/gl/%.c $(GL_PROG_HDR) $(GL_OUT)/prefix/lib/pkgconfig/fixel-osmesa.pc
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O2 -g -Wall -Wextra -Werror -Itests/gl $< $$($(GL_PC) --cflags --libs fixel-osmesa) -lm -o $@

$(GL_OUT)/glcompare: tests/gl/glcompare.c
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O2 -g -Wall -Wextra -Werror $< -o $@

# gl-test: the enumerant values of fixel's headers against Mesa's, the headers a
# fixel-osmesa.pc build resolves, then each program rendered by softpipe, llvmpipe and
# fixel and compared within its budget (tests/gl/budgets.txt).  About 30 s on 2 cores.
gl-test: gl-es-m4 $(GL_OUT)/glcompare $(foreach p,$(GL_PROGS),$(GL_OUT)/mesa/$(p) $(GL_OUT)/fixel/$(p)) \
         $(GL_OUT)/test_gl_api
	python3 tests/gl/check-enums include/GL/gl.h include/GL/osmesa.h
	sh tests/gl/check-headers "$(CC)" $(GL_PREFIX)/lib/pkgconfig
	$(GL_OUT)/test_gl_api
	sh tests/gl/run-programs $(GL_OUT) tests/gl/budgets.txt $(GL_PROGS)

# The API's own checks (errors, glGet, texture objects, lists, OSMesa calls): no Mesa.
# The GL layer is compiled into it under ASan + UBSan (the core as the plain library).
$(GL_OUT)/test_gl_api: tests/gl/test_gl_api.c $(GL_SRC) gl/osmesa.c $(GL_HDR) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Werror -Iinclude -Igl $(SAN) $< $(GL_SRC) gl/osmesa.c $(LIB) -lm -o $@

# ---- the ES 1.1 program on Cortex-M4 (qemu mps2-an386) against the host ------------------
# libfixel-gl's integer part (es_*.c, FXGL_CFG_FLOAT 0) at -Os for Cortex-M4,
# -mgeneral-regs-only proving it integer-only, linked with the speed-profile core
# (m4f-speed: the size profile leaves lighting out, docs/embedded.md section 3); a
# smaller context (8 texture objects, 4 lists, 48-vertex batches) in static memory.  Both builds must print the
# same "es" line (colour buffer and glReadPixels hashes).  About 5 s.
GL_ES_CFG   := -DFXGL_CFG_FLOAT=0 -DFXGL_CFG_TEXTURES=8 -DFXGL_CFG_LISTS=4 -DFXGL_CFG_BATCH=48
GL_M4_OBJ   := $(patsubst gl/%.c,$(GL_OUT)/m4/%.o,$(GL_ES_SRC))

$(GL_OUT)/m4/%.o: gl/%.c $(GL_HDR)
	@mkdir -p $(dir $@)
	$(m4f_PREFIX)gcc $(GL_WARN) -Os $(m4f_ARCH) -mgeneral-regs-only -ffreestanding -fno-builtin \
	    -ffunction-sections -fdata-sections $(GL_ES_CFG) -Iinclude -Igl -c $< -o $@

$(GL_OUT)/es-m4/es.elf: tests/gl/es_m4.c $(GL_M4_OBJ) embedded/fw/semihost.c embedded/fw/startup_cm.c \
                        embedded/fw/mps2.ld $(EMB)/m4f-speed/libfixel.a $(EMB)/m4f-speed/mem.o
	@mkdir -p $(dir $@)
	$(m4f_PREFIX)gcc $(EMB_FW_CFLAGS) -Werror -Os -g $(m4f_ARCH) $(GL_ES_CFG) -Iinclude -Iembedded -Iembedded/fw \
	    -nostdlib -nostartfiles -Lembedded/fw -T embedded/fw/mps2.ld -Wl,--gc-sections \
	    tests/gl/es_m4.c embedded/fw/semihost.c embedded/fw/startup_cm.c $(GL_M4_OBJ) \
	    $(EMB)/m4f-speed/libfixel.a $(EMB)/m4f-speed/mem.o -lgcc -o $@

$(GL_OUT)/es-m4/run.txt: $(GL_OUT)/es-m4/es.elf
	timeout $(EMB_QEMU_TIMEOUT) $(an386_QEMU) -kernel $< > $@ 2>&1 || { cat $@; mv $@ $@.failed; exit 1; }

$(GL_OUT)/es-host/es: tests/gl/es_m4.c $(GL_ES_SRC) $(GL_HDR) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(GL_WARN) -O2 -g -DES_HOST $(GL_ES_CFG) -Iinclude -Iembedded -Igl tests/gl/es_m4.c $(GL_ES_SRC) $(LIB) -o $@

$(GL_OUT)/es-host/run.txt: $(GL_OUT)/es-host/es
	$< > $@

# The integer part references nothing beyond the core, memset/memcpy and the 64-bit
# division helpers: no float or double helper (__aeabi_f*, __aeabi_d*, conversions).
gl-es-m4: $(GL_OUT)/es-host/run.txt $(GL_OUT)/es-m4/run.txt
	@extra=$$($(m4f_PREFIX)nm -u $(GL_M4_OBJ) | awk 'NF == 2 {print $$2}' | sort -u | \
	    grep -v -E '^(fx_|fxgl_|gl[A-Z]|memset$$|memcpy$$|__aeabi_u?ldivmod$$)'); \
	if [ -n "$$extra" ]; then echo "gl-es-m4: libfixel-gl's integer part needs: $$extra"; exit 1; fi
	@if [ "$$(grep '^es ' $(GL_OUT)/es-m4/run.txt)" = "$$(grep '^es ' $(GL_OUT)/es-host/run.txt)" ]; \
	then echo "gl-es-m4: the ES 1.1 program on Cortex-M4 gives the host's bytes: $$(cat $(GL_OUT)/es-host/run.txt)"; \
	else echo "gl-es-m4: Cortex-M4 DIFFERS from the host"; cat $(GL_OUT)/es-m4/run.txt $(GL_OUT)/es-host/run.txt; exit 1; fi
