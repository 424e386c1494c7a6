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
gl-test: $(GL_OUT)/glcompare $(foreach p,$(GL_PROGS),$(GL_OUT)/mesa/$(p) $(GL_OUT)/fixel/$(p)) \
         $(GL_OUT)/test_gl_api
	python3 tests/gl/check-enums include/GL/gl.h include/GL/osmesa.h
	sh tests/gl/check-headers "$(CC)" "$(GL_PC)"
	$(GL_OUT)/test_gl_api
	sh tests/gl/run-programs $(GL_OUT) tests/gl/budgets.txt $(GL_PROGS)

# The API's own checks (errors, glGet, texture objects, lists, OSMesa calls): no Mesa.
# The GL layer is compiled into it under ASan + UBSan (the core as the plain library).
$(GL_OUT)/test_gl_api: tests/gl/test_gl_api.c $(GL_SRC) gl/osmesa.c $(GL_HDR) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Werror -Iinclude -Igl $(SAN) $< $(GL_SRC) gl/osmesa.c $(LIB) -lm -o $@
