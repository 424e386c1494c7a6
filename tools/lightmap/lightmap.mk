# fixel-lightmap, the light-map builder (docs/lightmap.md).  Included at the end of the
# top-level Makefile, which defines OUT, HOST_CXXFLAGS, OIIO_LIBS and SAN.
#
#   make out/fixel-lightmap   the tool
#   make lightmap-test        its tests (unit tests, a sanitizer fuzz run, the command line)
#   make lightmap-demo        bakes tests/lightmap/room.obj into out/lightmap/room/room.pass,
#                             the Cornell box (two bounces) into out/lightmap/cornell/cornell.pass
#                             and the generated teapot into out/lightmap/teapot/teapot.pass
#   make lightmap-e2e         those pass files through fixel-sim and fixel-ref, compared

LM_DIR      := tools/lightmap
LM_OUT      := $(OUT)/lightmap
LM_LIB_SRC  := $(filter-out $(LM_DIR)/main.cpp,$(wildcard $(LM_DIR)/*.cpp))
LM_HDR      := $(wildcard $(LM_DIR)/*.h) tools/harness/image_io.h tools/harness/output_file.h
# No fused multiply-adds: the same bake on every architecture the compiler targets.
LM_CXXFLAGS  = $(HOST_CXXFLAGS) -I$(LM_DIR) -ffp-contract=off -pthread
# The builder writes its PNGs through libpng (tools/lightmap/lm_image.h: OpenImageIO's start-up
# alone took 0.6 s and 130 MB); the tests read them back through OpenImageIO.
LM_LIBS     := -lpng -ljpeg
LM_OBJ      := $(patsubst $(LM_DIR)/%.cpp,$(LM_OUT)/obj/%.o,$(LM_LIB_SRC)) $(LM_OUT)/obj/output_file.o
LM_TEST_SRC := tests/lightmap/test_lightmap.cpp
LM_TEST_HDR := tests/lightmap/meshes.h

$(LM_OUT)/obj/%.o: $(LM_DIR)/%.cpp $(LM_HDR)
	@mkdir -p $(dir $@)
	$(CXX) $(LM_CXXFLAGS) -c $< -o $@

$(LM_OUT)/obj/image_io.o: tools/harness/image_io.cpp tools/harness/image_io.h
	@mkdir -p $(dir $@)
	$(CXX) $(LM_CXXFLAGS) -c $< -o $@

$(LM_OUT)/obj/output_file.o: tools/harness/output_file.cpp tools/harness/output_file.h
	@mkdir -p $(dir $@)
	$(CXX) $(LM_CXXFLAGS) -c $< -o $@

$(OUT)/fixel-lightmap: $(LM_OUT)/obj/main.o $(LM_OBJ)
	$(CXX) $(LM_CXXFLAGS) $^ $(LM_LIBS) -o $@

$(LM_OUT)/lightmap-test: $(LM_TEST_SRC) $(LM_TEST_HDR) $(LM_OBJ) $(LM_OUT)/obj/image_io.o $(LM_HDR)
	$(CXX) $(LM_CXXFLAGS) $(LM_TEST_SRC) $(LM_OBJ) $(LM_OUT)/obj/image_io.o $(LM_LIBS) $(OIIO_LIBS) -o $@

# The same tests and the builder under ASan + UBSan, for the fuzz run (OpenImageIO itself
# stays uninstrumented).
LM_SAN_OBJ  := $(patsubst $(LM_DIR)/%.cpp,$(LM_OUT)/san/%.o,$(LM_LIB_SRC))

$(LM_OUT)/san/%.o: $(LM_DIR)/%.cpp $(LM_HDR)
	@mkdir -p $(dir $@)
	$(CXX) $(LM_CXXFLAGS) -O1 $(SAN) -c $< -o $@

$(LM_OUT)/san/test_lightmap.o: $(LM_TEST_SRC) $(LM_TEST_HDR) $(LM_HDR)
	@mkdir -p $(dir $@)
	$(CXX) $(LM_CXXFLAGS) -O1 $(SAN) -c $< -o $@

$(LM_OUT)/lightmap-test-san: $(LM_OUT)/san/test_lightmap.o $(LM_SAN_OBJ) $(LM_OUT)/obj/image_io.o $(LM_OUT)/obj/output_file.o
	$(CXX) $(LM_CXXFLAGS) $(SAN) $^ $(LM_LIBS) $(OIIO_LIBS) -o $@

.PHONY: lightmap-test lightmap-demo lightmap-e2e
lightmap-test: $(OUT)/fixel-lightmap $(LM_OUT)/lightmap-test $(LM_OUT)/lightmap-test-san
	$(LM_OUT)/lightmap-test --data tests/lightmap --out $(LM_OUT)/test --tool $(OUT)/fixel-lightmap
	$(LM_OUT)/lightmap-test-san --data tests/lightmap --out $(LM_OUT)/test-san --fuzz 2000

# The test room baked into a pass file (light map, texture map, fog map, final) with its
# PNG pages beside it: $(LM_OUT)/room/room.pass.
LM_ROOM := $(LM_OUT)/room/room.pass
$(LM_ROOM): $(OUT)/fixel-lightmap tests/lightmap/room.obj tests/lightmap/room.mtl tests/lightmap/room.lights
	$(OUT)/fixel-lightmap tests/lightmap/room.obj -l tests/lightmap/room.lights -o $(LM_OUT)/room \
	    -t 8 --atlas 256 --overbright 2 --checker

# The Cornell box (tests/lightmap/cornell.obj, written from its published measurements)
# lit by its emissive ceiling light with two bounces of interreflection, seen from the
# published camera: the red and green walls bleed onto the white ones.  About 5 s on 2
# cores.
LM_CORNELL := $(LM_OUT)/cornell/cornell.pass
$(LM_CORNELL): $(OUT)/fixel-lightmap tests/lightmap/cornell.obj tests/lightmap/cornell.mtl tests/lightmap/cornell.lights
	$(OUT)/fixel-lightmap tests/lightmap/cornell.obj -l tests/lightmap/cornell.lights -o $(LM_OUT)/cornell \
	    -t 0.15 --atlas 256 --overbright 2 --bounces 2 --camera 278,273,-800,278,273,0,39.3 --pass-size 160x160

# The generated teapot (tests/lightmap/meshes.h, written by lightmap-test --write-meshes)
# with curved charts (75 degrees, flattened): 29 charts where the seed's sets make 3,498,
# utilisation 62.6%, no facet seams.
LM_TEAPOT_OBJ := $(LM_OUT)/meshes/teapot.obj
$(LM_TEAPOT_OBJ): $(LM_OUT)/lightmap-test
	$(LM_OUT)/lightmap-test --write-meshes $(LM_OUT)/meshes
LM_TEAPOT := $(LM_OUT)/teapot/teapot.pass
$(LM_TEAPOT): $(OUT)/fixel-lightmap $(LM_TEAPOT_OBJ) tests/lightmap/teapot.lights
	$(OUT)/fixel-lightmap $(LM_TEAPOT_OBJ) -l tests/lightmap/teapot.lights -o $(LM_OUT)/teapot -t 16 --atlas 512 \
	    -p 1 --chart-angle 75 --overbright 2 --camera 5,4,6,0,1.4,0,40

lightmap-demo: $(LM_ROOM) $(LM_CORNELL) $(LM_TEAPOT)

# The gallery (make demo, tools/tools.mk) shows the baked scenes, fixel beside OSMesa.
DEMO_PASSES += $(LM_CORNELL) $(LM_TEAPOT)

# End to end: the baked room, Cornell box and teapot drawn by fixel with both texture
# units and by OSMesa (softpipe, llvmpipe), compared under the pass files' tolerance
# (about 30 s on 2 cores once the tools are built).
lightmap-e2e: $(LM_ROOM) $(LM_CORNELL) $(LM_TEAPOT) $(TOOLS_BIN)
	$(PYTHON) tools/harness/run-conformance --bin $(OUT) --out $(LM_OUT)/conformance $(LM_ROOM) $(LM_CORNELL) \
	    $(LM_TEAPOT)
