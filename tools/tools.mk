# Host tools: included by the top-level Makefile, which defines OUT, LIB, HOST_CXXFLAGS
# and OIIO_LIBS.  Targets: tools, conformance, demo, bench (see docs/passes.md).

OSMESA_CFLAGS := $(shell pkg-config --cflags osmesa 2>/dev/null)
OSMESA_LIBS   := $(shell pkg-config --libs osmesa 2>/dev/null || echo -lOSMesa)
PYTHON        ?= python3

TOOLS_OBJ_DIR := $(OUT)/tools
# include/*.h: fixel_work.h sets sizeof(fx_context), which every tool object embeds
TOOLS_HDR     := $(wildcard tools/harness/*.h) $(wildcard include/*.h)
tool_obj       = $(patsubst %,$(TOOLS_OBJ_DIR)/%.o,$(1))

TOOLS_COMMON  := $(call tool_obj,passfile pixels)
TOOLS_IMAGE   := $(call tool_obj,image_io output_file)

# include/ holds fixel's own <GL/gl.h> (libfixel-gl): the tools include fixel's headers
# with quotes only, so include/ is a quote path here and <GL/gl.h> stays the system's
# (Mesa's, which fixel-ref and fixel-bench render with).
TOOLS_CXXFLAGS = $(subst -Iinclude,-iquote include,$(HOST_CXXFLAGS))

# tools/harness: the pass-file harness; tools/util: the utilities (docs/passes.md, "Tools").
$(TOOLS_OBJ_DIR)/%.o: tools/harness/%.cpp $(TOOLS_HDR)
	@mkdir -p $(dir $@)
	$(CXX) $(TOOLS_CXXFLAGS) $(OSMESA_CFLAGS) -c $< -o $@

$(TOOLS_OBJ_DIR)/%.o: tools/util/%.cpp $(TOOLS_HDR)
	@mkdir -p $(dir $@)
	$(CXX) $(TOOLS_CXXFLAGS) -c $< -o $@

$(OUT)/fixel-sim: $(call tool_obj,fixel-sim render_fixel) $(TOOLS_COMMON) $(TOOLS_IMAGE) $(LIB)
	$(CXX) $(HOST_CXXFLAGS) $^ $(OIIO_LIBS) -o $@

$(OUT)/fixel-ref: $(call tool_obj,fixel-ref render_gl) $(TOOLS_COMMON) $(TOOLS_IMAGE)
	$(CXX) $(HOST_CXXFLAGS) $^ $(OSMESA_LIBS) $(OIIO_LIBS) -o $@

$(OUT)/fixel-compare: $(call tool_obj,fixel-compare) $(TOOLS_COMMON) $(TOOLS_IMAGE)
	$(CXX) $(HOST_CXXFLAGS) $^ $(OIIO_LIBS) -o $@

$(OUT)/fixel-bench: $(call tool_obj,fixel-bench render_fixel render_gl) $(TOOLS_COMMON) $(LIB)
	$(CXX) $(HOST_CXXFLAGS) $^ $(OSMESA_LIBS) -o $@

$(OUT)/fixel-bandcheck: $(call tool_obj,fixel-bandcheck render_fixel) $(TOOLS_COMMON) $(LIB)
	$(CXX) $(HOST_CXXFLAGS) $^ -o $@

$(OUT)/fixel-mipmap: $(call tool_obj,fixel-mipmap) $(TOOLS_COMMON) $(TOOLS_IMAGE)
	$(CXX) $(HOST_CXXFLAGS) $^ $(OIIO_LIBS) -o $@

# fixel-mipmap's chains checked from the outside (tests/mipmap/test_mipmap.c), and its
# refusals: an unknown format, a bad name, an image over 2048 pixels.
MIPMAP_T := $(OUT)/mipmap-test
mipmap-test: $(OUT)/fixel-mipmap $(LIB) tests/mipmap/test_mipmap.c
	@mkdir -p $(MIPMAP_T)
	oiiotool --pattern fill:top=1,0,0:bottom=0,0,1 64x32 3 -o $(MIPMAP_T)/grad.png
	oiiotool --pattern noise:type=uniform:min=0:max=1 33x20 4 -o $(MIPMAP_T)/noise.png
	oiiotool --pattern constant:color=1,1,1 2049x4 3 -o $(MIPMAP_T)/wide.png
	$(OUT)/fixel-mipmap $(MIPMAP_T)/grad.png -f rgb565 -n tex_a -o $(MIPMAP_T)/tex_a.h
	$(OUT)/fixel-mipmap $(MIPMAP_T)/noise.png -f rgba8888 -n tex_b -o $(MIPMAP_T)/tex_b.h
	! $(OUT)/fixel-mipmap $(MIPMAP_T)/grad.png -f rgb555 2>/dev/null
	! $(OUT)/fixel-mipmap $(MIPMAP_T)/grad.png -f l8 -n 9lives 2>/dev/null
	! $(OUT)/fixel-mipmap $(MIPMAP_T)/wide.png -f l8 2>/dev/null
	$(CC) $(HOST_CFLAGS) -I$(MIPMAP_T) tests/mipmap/test_mipmap.c $(LIB) -o $(MIPMAP_T)/test_mipmap
	$(MIPMAP_T)/test_mipmap

# Issue 17 (T1-T4, L1): the tools under enormous inputs, endless work and failing or
# full disks (tests/tools/test-tool-limits; about a minute): each case must fail fast,
# non-zero, with file:line or path: reason, within 3 GiB, keeping earlier outputs.
tool-limits: $(OUT)/fixel-sim $(OUT)/fixel-lightmap $(OUT)/fixel-panel
	$(PYTHON) tests/tools/test-tool-limits --bin $(OUT) --out $(OUT)/tool-limits

# fixel-sim last: the OSMesa side still builds while the core does not.
TOOLS_BIN := $(OUT)/fixel-ref $(OUT)/fixel-compare $(OUT)/fixel-sim

tools: $(TOOLS_BIN)

# Every pass file of the corpus against softpipe and llvmpipe; images and figures land
# in $(OUT)/conformance/.  Fails when any (pass, driver) fails.
conformance: $(TOOLS_BIN)
	$(PYTHON) tools/harness/run-conformance --bin $(OUT) --out $(OUT)/conformance tests/passes tests/regress

# Band mode against full-frame mode (docs/bands.md): every pass file of the corpus in
# bands of 1, 7, 16 and 240 rows, a frame per pass and the whole file as one frame; every
# buffer's bytes must be identical.
BAND_HEIGHTS ?= 1,7,16,240
band-check: $(OUT)/fixel-bandcheck
	$(OUT)/fixel-bandcheck --bands $(BAND_HEIGHTS) $(sort $(wildcard tests/passes/*.pass tests/regress/*.pass embedded/passes/*.pass))

# The spans the state key picks against the general span (fx_force_general_spans) on
# every pass file of the corpus and the bench passes: identical bytes (src/span.c).
span-check: $(OUT)/fixel-bandcheck
	$(OUT)/fixel-bandcheck --general $(sort $(wildcard tests/passes/*.pass tests/regress/*.pass embedded/passes/*.pass tests/bench/*.pass))

# The corpus plus any example pass files, rendered and shown side by side in
# $(OUT)/index.html.  Failing passes are shown, not fatal.
# The light-mapped room (tools/lightmap) is baked first: the seed's sequence light map,
# texture map, fog map, final.
DEMO_PASSES := tests/passes $(wildcard examples/*.pass docs/*.pass) $(OUT)/lightmap/room/room.pass
demo: deps $(TOOLS_BIN) lightmap-demo
	-$(PYTHON) tools/harness/run-conformance --bin $(OUT) --out $(OUT)/conformance $(DEMO_PASSES)
	$(PYTHON) tools/harness/make-gallery --results $(OUT)/conformance/results.json --out $(OUT)/index.html

# Fill-rate table, fixel vs OSMesa (never fails on speed).
BENCH_FRAMES ?= 20
BENCH_SIZES  ?= 320x240:rgb565,640x480:rgba8888
# Then the gallery scenes at their own sizes, fixel alone: full frame against band mode
# in 16-row bands (docs/bands.md).  Tables also land as CSV in $(OUT)/bench*.csv, the
# first one plotted in $(OUT)/bench.png (fixel / llvmpipe-1 per pass and size).
bench: $(OUT)/fixel-bench
	$(OUT)/fixel-bench -n $(BENCH_FRAMES) --sizes $(BENCH_SIZES) --bands 16 --csv $(OUT)/bench.csv \
	    $(sort $(wildcard tests/bench/*.pass))
	$(PYTHON) tools/harness/bench-plot $(OUT)/bench.csv $(OUT)/bench.png
	$(OUT)/fixel-bench -n $(BENCH_FRAMES) --budget 0.5 --fixel-only --bands 16 --csv $(OUT)/bench-bands.csv \
	    $(sort $(wildcard tests/passes/*.pass))

