/* libFuzzer targets for the core API (tests/fuzz/fuzz.mk builds this file twice).
 *
 * fuzz_api (default): one context driven by the byte stream through every entry point
 *   of fixel.h with valid and invalid arguments: random state and enums, random valid
 *   and invalid buffers (NULL, undersized, wrong formats, odd and short strides,
 *   misaligned), random textures (formats, palettes, mipmap chains, corrupted copies),
 *   random geometry (huge, degenerate, clipped, INT32_MIN/MAX), matrices, band mode
 *   with small arenas and aborting callbacks, accumulation.  Oracles, after every call:
 *     - every block of memory the harness hands fixel (context, buffers, textures,
 *       arrays, arenas, out parameters) sits between guard bytes that must stay intact;
 *       rows are padded (stride > row) and stencil rows have spare bits: fixel may not
 *       touch either; memory fixel only reads (texels, arrays, indices) must not change;
 *     - the sticky error: a pending error is never replaced;
 *     - a call that sets an error changes nothing (the context byte for byte, and the
 *       buffers for drawing calls), except FX_OUT_OF_MEMORY / FX_BAND_ABORTED;
 *     - where the contract is simple the exact code is checked (docs/errors.md):
 *       setters with an enum outside their set give FX_INVALID_ENUM, fx_attach,
 *       fx_buffer_init, the texture calls and the draw validations give what the
 *       contract says, and the functions returning an fx_error leave *out untouched
 *       on error.
 *   ASan and UBSan (with -fno-sanitize-recover) turn any out-of-bounds access or
 *   undefined behaviour into a crash.
 *
 * fuzz_equiv (-DFUZZ_EQUIV): the same op stream, restricted to what a band-mode frame
 *   may contain, runs three times on identical buffers: immediate mode, immediate mode
 *   with fx_force_general_spans(1), and as one band-mode frame whose bands the callback
 *   copies out.  Colour, depth, stencil and accumulation buffers must be byte-identical
 *   (fixel.h: "bit-identical to drawing the whole frame", "must give identical bytes").
 *
 * Reproduce a finding: out/fuzz/fuzz_api CRASH_FILE (prints the failing check).  Set
 * FUZZ_TRACE=1 in the environment to print every op as it runs.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixel.h"

/* do_op's switch over the operation table must name every operation (fuzz_ops.def). */
#pragma GCC diagnostic error "-Wswitch"

#define N(a) (sizeof(a) / sizeof((a)[0]))

/* Every UBSan report is a finding: stop at the first one (UBSAN_OPTIONS may add a
 * suppressions file for findings already reported, see tests/fuzz/README.md). */
const char *__ubsan_default_options(void);
const char *__ubsan_default_options(void)
{
    return "halt_on_error=1:print_stacktrace=1";
}

static int trace;

/* ---- the byte stream -------------------------------------------------------------- */
typedef struct rd {
    const uint8_t *p;
    size_t n;
} rd;

static uint8_t r8(rd *r)
{
    if (r->n == 0) return 0;
    r->n--;
    return *r->p++;
}
static uint16_t r16(rd *r)
{
    uint16_t a = r8(r);
    return (uint16_t)(a | (uint16_t)(r8(r) << 8));
}
static uint32_t r32(rd *r)
{
    uint32_t a = r16(r);
    return a | (uint32_t)r16(r) << 16;
}

static const int32_t fixed_extremes[] = {
    0, 1, -1, FX_ONE, -FX_ONE, FX_ONE / 2, FX_ONE / 16, 2 * FX_ONE, FX_ONE - 1, FX_ONE + 1,
    INT32_MAX, INT32_MIN, INT32_MIN + 1, INT32_MAX - 1, 0x7FFF0000, -0x7FFF0000,
    FX_FIXED(8192), -FX_FIXED(8192), FX_FIXED(8192) + 1, -FX_FIXED(8192) - 1, FX_FIXED(4096),
    FX_FIXED(-4096), FX_FIXED(64), FX_FIXED(-64), 1 << 30, -(1 << 30), FX_FIXED(360),
    FX_FIXED(90), FX_FIXED(-90), FX_FIXED(32767), FX_FIXED(-32768), 3 * FX_ONE / 2,
    FX_ONE / 255, 254 * (FX_ONE / 255), 1 << 24, 1 << 20,
};

/* An S15.16 value: extremes, small multiples of 1/16, pixel-range values or anything. */
static int32_t rfix(rd *r)
{
    uint8_t s = r8(r);
    if (s < 70) return fixed_extremes[s % N(fixed_extremes)];
    if (s < 140) return (int32_t)(int8_t)r8(r) * (FX_ONE / 16);
    if (s < 210) return (int32_t)(r16(r) % (96u * 16u)) * (FX_ONE / 16) - 16 * FX_ONE;
    return (int32_t)r32(r);
}

/* A value normally in [0, 1] (colours, depths, references). */
static int32_t runit(rd *r)
{
    uint8_t s = r8(r);
    if (s < 160) return (int32_t)((uint32_t)r8(r) * (uint32_t)FX_ONE / 255u);
    return rfix(r);
}

static const int32_t int_extremes[] = {
    0, 1, -1, 2, 3, 4, 7, 8, 15, 16, 31, 32, 33, 48, 63, 64, 65, 127, 128, 255, 256, 1023,
    2047, 2048, 2049, 4095, 4096, 4097, 8191, 8192, 8193, -4096, -4097, -8192, 32767, 65535,
    65536, INT32_MAX, INT32_MIN, INT32_MIN + 1, -2, -100000,
};

static int32_t rint32(rd *r)
{
    uint8_t s = r8(r);
    if (s < 90) return int_extremes[s % N(int_extremes)];
    if (s < 220) return (int32_t)(r8(r) % 100u) - 20;
    return (int32_t)r32(r);
}

/* ---- enums -------------------------------------------------------------------------- */
static const fx_enum all_enums[] = {
    FX_COLOR_BACK, FX_COLOR_FRONT, FX_DEPTH, FX_STENCIL, FX_ACCUM, FX_FRONT, FX_BACK,
    FX_FRONT_AND_BACK, FX_CW, FX_CCW, FX_DEPTH_TEST, FX_SCISSOR_TEST, FX_CULL_FACE,
    FX_POLYGON_OFFSET_FILL, FX_ALPHA_TEST, FX_STENCIL_TEST, FX_BLEND, FX_COLOR_LOGIC_OP,
    FX_CLIP_PLANE0, FX_CLIP_PLANE1, FX_NEVER, FX_LESS, FX_EQUAL, FX_LEQUAL, FX_GREATER,
    FX_NOTEQUAL, FX_GEQUAL, FX_ALWAYS, FX_FLAT, FX_SMOOTH, FX_MODELVIEW, FX_PROJECTION,
    FX_TEXTURE, FX_TRIANGLES, FX_TRIANGLE_STRIP, FX_TRIANGLE_FAN, FX_POINTS, FX_LINES,
    FX_LINE_STRIP, FX_LINE_LOOP, FX_LINE_STIPPLE, FX_FIXED_TYPE, FX_SHORT,
    FX_UNSIGNED_BYTE, FX_UNSIGNED_SHORT, FX_KEEP, FX_ZERO, FX_REPLACE, FX_INCR, FX_DECR,
    FX_INCR_WRAP, FX_DECR_WRAP, FX_FACTOR_ONE, FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR,
    FX_DST_COLOR, FX_ONE_MINUS_DST_COLOR, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA, FX_DST_ALPHA,
    FX_ONE_MINUS_DST_ALPHA, FX_CONSTANT_COLOR, FX_ONE_MINUS_CONSTANT_COLOR, FX_CONSTANT_ALPHA,
    FX_ONE_MINUS_CONSTANT_ALPHA, FX_SRC_ALPHA_SATURATE, FX_FUNC_ADD, FX_FUNC_SUBTRACT,
    FX_FUNC_REVERSE_SUBTRACT, FX_MIN, FX_MAX, FX_CLEAR, FX_AND, FX_AND_REVERSE, FX_COPY,
    FX_AND_INVERTED, FX_NOOP, FX_XOR, FX_OR, FX_NOR, FX_EQUIV, FX_INVERT, FX_OR_REVERSE,
    FX_COPY_INVERTED, FX_OR_INVERTED, FX_NAND, FX_SET, FX_TEXTURE_2D, FX_FOG,
    FX_TEXTURE_GEN_S, FX_TEXTURE_GEN_T, FX_TEXTURE_GEN_R, FX_TEXTURE_GEN_Q, FX_REPEAT,
    FX_CLAMP_TO_EDGE, FX_MIRRORED_REPEAT, FX_NEAREST, FX_LINEAR, FX_NEAREST_MIPMAP_NEAREST,
    FX_LINEAR_MIPMAP_NEAREST, FX_NEAREST_MIPMAP_LINEAR, FX_LINEAR_MIPMAP_LINEAR,
    FX_TEXTURE_ENV_MODE, FX_COMBINE_RGB, FX_COMBINE_ALPHA, FX_SRC0_RGB, FX_SRC1_RGB,
    FX_SRC2_RGB, FX_SRC0_ALPHA, FX_SRC1_ALPHA, FX_SRC2_ALPHA, FX_OPERAND0_RGB,
    FX_OPERAND1_RGB, FX_OPERAND2_RGB, FX_OPERAND0_ALPHA, FX_OPERAND1_ALPHA,
    FX_OPERAND2_ALPHA, FX_RGB_SCALE, FX_ALPHA_SCALE, FX_MODULATE, FX_DECAL, FX_ADD,
    FX_COMBINE, FX_ADD_SIGNED, FX_INTERPOLATE, FX_SUBTRACT, FX_DOT3_RGB, FX_DOT3_RGBA,
    FX_TEXTURE0, FX_TEXTURE1, FX_CONSTANT, FX_PRIMARY_COLOR, FX_PREVIOUS, FX_OBJECT_LINEAR,
    FX_EYE_LINEAR, FX_SPHERE_MAP, FX_EXP, FX_EXP2, FX_ACCUM_OP, FX_LOAD, FX_MULT, FX_RETURN,
    FX_BYTE, FX_LIGHTING, FX_COLOR_MATERIAL, FX_NORMALIZE, FX_RESCALE_NORMAL, FX_LIGHT0,
    FX_LIGHT7, FX_AMBIENT, FX_DIFFUSE, FX_SPECULAR, FX_POSITION, FX_SPOT_DIRECTION,
    FX_SPOT_EXPONENT, FX_SPOT_CUTOFF, FX_CONSTANT_ATTENUATION, FX_LINEAR_ATTENUATION,
    FX_QUADRATIC_ATTENUATION, FX_EMISSION, FX_SHININESS, FX_AMBIENT_AND_DIFFUSE,
    FX_LIGHT_MODEL_AMBIENT, FX_LIGHT_MODEL_TWO_SIDE, FX_LIGHT_MODEL_LOCAL_VIEWER,
    (fx_enum)0, (fx_enum)1, (fx_enum)0x2FF, (fx_enum)0x7FFFFFFF,
};

static const fx_enum set_caps[] = {
    FX_DEPTH_TEST, FX_SCISSOR_TEST, FX_CULL_FACE, FX_POLYGON_OFFSET_FILL, FX_ALPHA_TEST,
    FX_STENCIL_TEST, FX_BLEND, FX_COLOR_LOGIC_OP, FX_TEXTURE_2D, FX_FOG, FX_TEXTURE_GEN_S,
    FX_TEXTURE_GEN_T, FX_TEXTURE_GEN_R, FX_TEXTURE_GEN_Q, FX_CLIP_PLANE0, FX_CLIP_PLANE1,
    FX_LIGHTING, FX_LIGHT0, FX_LIGHT1, FX_LIGHT7, FX_COLOR_MATERIAL, FX_NORMALIZE,
    FX_RESCALE_NORMAL, FX_LINE_STIPPLE, FX_DEPTH_PEEL_TEST,
};
static const fx_enum set_func[] = {FX_NEVER, FX_LESS, FX_EQUAL, FX_LEQUAL, FX_GREATER,
                                   FX_NOTEQUAL, FX_GEQUAL, FX_ALWAYS};
static const fx_enum set_shade[] = {FX_FLAT, FX_SMOOTH};
static const fx_enum set_face[] = {FX_FRONT, FX_BACK, FX_FRONT_AND_BACK};
static const fx_enum set_draw_buffer[] = {FX_FRONT, FX_BACK};
static const fx_enum set_winding[] = {FX_CW, FX_CCW};
static const fx_enum set_attach[] = {FX_COLOR_BACK, FX_COLOR_FRONT, FX_DEPTH, FX_STENCIL,
                                     FX_ACCUM};
static const fx_enum set_sop[] = {FX_KEEP, FX_ZERO, FX_REPLACE, FX_INCR, FX_DECR, FX_INVERT,
                                  FX_INCR_WRAP, FX_DECR_WRAP};
static const fx_enum set_dfactor[] = {
    FX_ZERO, FX_FACTOR_ONE, FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR, FX_DST_COLOR,
    FX_ONE_MINUS_DST_COLOR, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA, FX_DST_ALPHA,
    FX_ONE_MINUS_DST_ALPHA, FX_CONSTANT_COLOR, FX_ONE_MINUS_CONSTANT_COLOR,
    FX_CONSTANT_ALPHA, FX_ONE_MINUS_CONSTANT_ALPHA};
static const fx_enum set_sfactor[] = {
    FX_ZERO, FX_FACTOR_ONE, FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR, FX_DST_COLOR,
    FX_ONE_MINUS_DST_COLOR, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA, FX_DST_ALPHA,
    FX_ONE_MINUS_DST_ALPHA, FX_CONSTANT_COLOR, FX_ONE_MINUS_CONSTANT_COLOR,
    FX_CONSTANT_ALPHA, FX_ONE_MINUS_CONSTANT_ALPHA, FX_SRC_ALPHA_SATURATE};
static const fx_enum set_equation[] = {FX_FUNC_ADD, FX_FUNC_SUBTRACT, FX_FUNC_REVERSE_SUBTRACT,
                                       FX_MIN, FX_MAX};
static const fx_enum set_logic[] = {
    FX_CLEAR, FX_AND, FX_AND_REVERSE, FX_COPY, FX_AND_INVERTED, FX_NOOP, FX_XOR, FX_OR,
    FX_NOR, FX_EQUIV, FX_INVERT, FX_OR_REVERSE, FX_COPY_INVERTED, FX_OR_INVERTED, FX_NAND,
    FX_SET};
static const fx_enum set_matrix_mode[] = {FX_MODELVIEW, FX_PROJECTION, FX_TEXTURE};
static const fx_enum set_mode[] = {FX_TRIANGLES, FX_TRIANGLE_STRIP, FX_TRIANGLE_FAN,
                                   FX_POINTS, FX_LINES, FX_LINE_STRIP, FX_LINE_LOOP};
static const fx_enum set_pos_type[] = {FX_FIXED_TYPE, FX_SHORT};
static const fx_enum set_color_type[] = {FX_UNSIGNED_BYTE, FX_FIXED_TYPE};
static const fx_enum set_index_type[] = {FX_UNSIGNED_BYTE, FX_UNSIGNED_SHORT};
static const fx_enum set_min_filter[] = {FX_NEAREST, FX_LINEAR, FX_NEAREST_MIPMAP_NEAREST,
                                         FX_LINEAR_MIPMAP_NEAREST, FX_NEAREST_MIPMAP_LINEAR,
                                         FX_LINEAR_MIPMAP_LINEAR};
static const fx_enum set_mag_filter[] = {FX_NEAREST, FX_LINEAR};
static const fx_enum set_wrap[] = {FX_REPEAT, FX_CLAMP_TO_EDGE, FX_MIRRORED_REPEAT};
static const fx_enum set_env_pname[] = {
    FX_TEXTURE_ENV_MODE, FX_COMBINE_RGB, FX_COMBINE_ALPHA, FX_SRC0_RGB, FX_SRC1_RGB,
    FX_SRC2_RGB, FX_SRC0_ALPHA, FX_SRC1_ALPHA, FX_SRC2_ALPHA, FX_OPERAND0_RGB,
    FX_OPERAND1_RGB, FX_OPERAND2_RGB, FX_OPERAND0_ALPHA, FX_OPERAND1_ALPHA,
    FX_OPERAND2_ALPHA, FX_RGB_SCALE, FX_ALPHA_SCALE};
static const fx_enum set_env_value[] = {
    FX_REPLACE, FX_MODULATE, FX_DECAL, FX_BLEND, FX_ADD, FX_COMBINE, FX_ADD_SIGNED,
    FX_INTERPOLATE, FX_SUBTRACT, FX_DOT3_RGB, FX_DOT3_RGBA, FX_TEXTURE, FX_TEXTURE0,
    FX_TEXTURE1, FX_CONSTANT, FX_PRIMARY_COLOR, FX_PREVIOUS, FX_SRC_COLOR,
    FX_ONE_MINUS_SRC_COLOR, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA};
static const fx_enum set_texgen_coord[] = {FX_TEXTURE_GEN_S, FX_TEXTURE_GEN_T, FX_TEXTURE_GEN_R,
                                           FX_TEXTURE_GEN_Q};
static const fx_enum set_texgen_mode[] = {FX_OBJECT_LINEAR, FX_EYE_LINEAR, FX_SPHERE_MAP};
static const fx_enum set_fog_mode[] = {FX_LINEAR, FX_EXP, FX_EXP2};
static const fx_enum set_accum_op[] = {FX_ACCUM_OP, FX_LOAD, FX_ADD, FX_MULT, FX_RETURN};
static const fx_enum set_clip_plane[] = {FX_CLIP_PLANE0, FX_CLIP_PLANE1};
static const fx_enum set_light[] = {FX_LIGHT0, FX_LIGHT1, FX_LIGHT2, FX_LIGHT3, FX_LIGHT4,
                                    FX_LIGHT5, FX_LIGHT6, FX_LIGHT7};
static const fx_enum set_light_pname[] = {
    FX_AMBIENT, FX_DIFFUSE, FX_SPECULAR, FX_POSITION, FX_SPOT_DIRECTION, FX_SPOT_EXPONENT,
    FX_SPOT_CUTOFF, FX_CONSTANT_ATTENUATION, FX_LINEAR_ATTENUATION, FX_QUADRATIC_ATTENUATION};
/* material parameters; the first five are COLOR_MATERIAL's modes */
static const fx_enum set_material_pname[] = {FX_AMBIENT, FX_DIFFUSE, FX_SPECULAR, FX_EMISSION,
                                             FX_AMBIENT_AND_DIFFUSE, FX_SHININESS};
static const fx_enum set_light_model[] = {FX_LIGHT_MODEL_AMBIENT, FX_LIGHT_MODEL_TWO_SIDE,
                                          FX_LIGHT_MODEL_LOCAL_VIEWER};
static const fx_enum set_normal_type[] = {FX_FIXED_TYPE, FX_SHORT, FX_BYTE};

static int member(fx_enum e, const fx_enum *set, size_t n)
{
    size_t k;
    for (k = 0; k < n; k++)
        if (set[k] == e) return 1;
    return 0;
}

/* Mostly a member of the set, sometimes any enumerator, sometimes any 32-bit value. */
static fx_enum renum_(rd *r, const fx_enum *set, size_t n)
{
    uint8_t s = r8(r);
    if (s < 216) return set[s % n];
    if (s < 244) return all_enums[r8(r) % N(all_enums)];
    return (fx_enum)r32(r);
}
#define renum(r, set) renum_((r), (set), N(set))
#define is_in(e, set) member((e), (set), N(set))

static const fx_format color_formats[] = {FX_RGB565, FX_RGB565_BE, FX_RGBA8888, FX_XRGB8888};
static const fx_format all_formats[] = {
    FX_FORMAT_NONE, FX_RGB565, FX_RGB565_BE, FX_RGBA8888, FX_XRGB8888, FX_DEPTH16, FX_DEPTH24,
    FX_STENCIL1, (fx_format)(FX_STENCIL1 + 1), (fx_format)(FX_STENCIL1 + 2),
    (fx_format)(FX_STENCIL1 + 3), (fx_format)(FX_STENCIL1 + 4), (fx_format)(FX_STENCIL1 + 5),
    (fx_format)(FX_STENCIL1 + 6), FX_STENCIL8, FX_ACCUM16, FX_RGBA4444, FX_RGBA5551, FX_L8,
    FX_A8, FX_LA88, FX_P4, FX_P8, FX_I8, (fx_format)31, (fx_format)40, (fx_format)47, (fx_format)49,
    (fx_format)72, (fx_format)0x7FFFFFFF};
static const fx_format tex_formats[] = {FX_RGBA8888, FX_RGB565, FX_RGBA4444, FX_RGBA5551,
                                        FX_L8, FX_A8, FX_LA88, FX_P4, FX_P8, FX_I8, FX_DEPTH16,
                                        FX_DEPTH24};

static fx_format rformat(rd *r, const fx_format *set, size_t n)
{
    uint8_t s = r8(r);
    if (s < 224) return set[s % n];
    if (s < 248) return all_formats[r8(r) % N(all_formats)];
    return (fx_format)r32(r);
}

/* ---- findings ------------------------------------------------------------------------ */
static void finding(const char *fmt, const char *a, long b, long c)
{
    fprintf(stderr, "fuzz_api: FINDING: ");
    fprintf(stderr, fmt, a, b, c);
    fprintf(stderr, "\n");
    abort();
}

/* ---- memory handed to fixel ------------------------------------------------------------ */
#define GUARD 32
#define GPAT 0xA5
#define MAX_REGIONS 256

typedef struct region {
    uint8_t *block;         /* malloc'd: guard, payload, guard */
    uint8_t *data;          /* payload */
    size_t len;
    const char *what;
    uint8_t *shadow;        /* memory fixel only reads: a copy to compare */
    uint8_t *before;        /* writable memory: copy taken before a drawing call */
    /* buffer layout for the padding checks: `rows` rows of `stride` bytes, of which
     * `row_bytes` hold pixels; tail_mask: bits of a row's last byte that hold none */
    uint32_t stride, row_bytes, rows;
    uint8_t tail_mask;
} region;

static region regions[MAX_REGIONS];
static int nregions;
static uint32_t prng;

static uint32_t next_rand(void)
{
    prng = prng * 1103515245u + 12345u;
    return prng >> 8;
}

/* A payload of len bytes, `misalign` bytes past a 16-byte boundary, filled with fill
 * (or pseudo-random bytes when fill < 0).  NULL when the table is full. */
static region *new_region(size_t len, unsigned misalign, int fill, const char *what)
{
    region *g;
    size_t k;
    if (nregions >= MAX_REGIONS) return NULL;
    g = &regions[nregions];
    memset(g, 0, sizeof *g);
    g->block = (uint8_t *)malloc(2 * GUARD + 16 + len);
    if (g->block == NULL) return NULL;
    memset(g->block, GPAT, 2 * GUARD + 16 + len);
    g->data = g->block + GUARD + (misalign & 15u);
    g->len = len;
    g->what = what;
    for (k = 0; k < len; k++) g->data[k] = (uint8_t)(fill < 0 ? next_rand() : (uint32_t)fill);
    nregions++;
    return g;
}

static void make_readonly(region *g)
{
    g->shadow = (uint8_t *)malloc(g->len + 1);
    memcpy(g->shadow, g->data, g->len);
}

/* Marks the padding of a buffer layout and the spare bits of its rows. */
static void set_layout(region *g, uint32_t stride, uint32_t row_bytes, uint32_t rows,
                       uint8_t tail_mask)
{
    uint32_t y, x;
    if ((size_t)stride * rows > g->len || row_bytes > stride) return;
    g->stride = stride;
    g->row_bytes = row_bytes;
    g->rows = rows;
    g->tail_mask = tail_mask;
    for (y = 0; y < rows; y++) {
        uint8_t *row = g->data + (size_t)y * stride;
        for (x = row_bytes; x < stride; x++) row[x] = GPAT;
        if (tail_mask && row_bytes) row[row_bytes - 1] |= tail_mask;
    }
}

static void check_regions(const char *when)
{
    int i;
    size_t k;
    for (i = 0; i < nregions; i++) {
        region *g = &regions[i];
        const uint8_t *lo = g->block, *hi = g->data + g->len;
        size_t front = (size_t)(g->data - g->block);
        for (k = 0; k < front; k++)
            if (lo[k] != GPAT) finding("guard before %s broken (byte %ld)", g->what, (long)k, 0);
        (void)when;
        for (k = 0; k < GUARD; k++)
            if (hi[k] != GPAT) finding("guard after %s broken (byte %ld)", g->what, (long)k, 0);
        if (g->shadow && memcmp(g->shadow, g->data, g->len) != 0)
            finding("read-only %s was written", g->what, 0, 0);
        if (g->rows) {
            uint32_t y, x;
            for (y = 0; y < g->rows; y++) {
                const uint8_t *row = g->data + (size_t)y * g->stride;
                for (x = g->row_bytes; x < g->stride; x++)
                    if (row[x] != GPAT) finding("row padding of %s written (row %ld, byte %ld)", g->what, (long)y, (long)x);
                if (g->tail_mask && g->row_bytes &&
                    (row[g->row_bytes - 1] & g->tail_mask) != g->tail_mask)
                    finding("spare bits of %s written (row %ld)", g->what, (long)y, 0);
            }
        }
    }
}

static void free_regions(void)
{
    int i;
    for (i = 0; i < nregions; i++) {
        free(regions[i].block);
        free(regions[i].shadow);
        free(regions[i].before);
    }
    nregions = 0;
}

/* ---- the harness's model of buffers (docs/errors.md, fx_attach) ------------------------ */
static uint32_t model_row(fx_format f, uint32_t w)
{
    switch (f) {
    case FX_RGB565: case FX_RGB565_BE: case FX_DEPTH16: return 2 * w;
    case FX_RGBA8888: case FX_XRGB8888: case FX_DEPTH24: return 4 * w;
    case FX_ACCUM16: return 8 * w;
    default:
        if (f >= FX_STENCIL1 && f <= FX_STENCIL8) return (w + 7) / 8;
        return 0;
    }
}
static uint32_t model_align(fx_format f)
{
    uint32_t a = model_row(f, 1);
    return a == 8 ? 2 : (a == 0 ? 1 : a);
}
static uint32_t model_planes(fx_format f)
{
    return (f >= FX_STENCIL1 && f <= FX_STENCIL8) ? (uint32_t)f - FX_STENCIL1 + 1 : 1;
}
/* Valid as a buffer description, whatever the attachment. */
static int model_buffer_ok(const fx_buffer *b)
{
    uint32_t row = model_row(b->format, b->width), a = model_align(b->format);
    return b->data != NULL && row != 0 && b->width >= 1 && b->width <= FX_MAX_SIZE &&
           b->height >= 1 && b->height <= FX_MAX_SIZE && b->stride >= row &&
           b->stride <= 8u * FX_MAX_SIZE && (uintptr_t)b->data % a == 0 && b->stride % a == 0;
}
static int model_fits(fx_enum slot, fx_format f)
{
    switch (slot) {
    case FX_COLOR_BACK: case FX_COLOR_FRONT:
        return f == FX_RGB565 || f == FX_RGB565_BE || f == FX_RGBA8888 || f == FX_XRGB8888;
    case FX_DEPTH: return f == FX_DEPTH16 || f == FX_DEPTH24;
    case FX_STENCIL: return f >= FX_STENCIL1 && f <= FX_STENCIL8;
    case FX_ACCUM: return f == FX_ACCUM16;
    default: return 0;
    }
}

#define MAX_BUFS 12
#define MAX_TEX 4
typedef struct world {
    fx_context *ctx;
    region *ctx_region;
    fx_buffer bufs[MAX_BUFS];
    int nbufs;
    fx_texture tex[MAX_TEX];
    int band_abort_at;      /* callback returns nonzero at this band (-1 never) */
    int bands_seen;
    uint16_t frame_height, band_rows;
    /* fuzz_equiv: copy the bands out */
    int copy_bands;
} world;

static world W;

/* A buffer: honest memory for every description fixel could accept (so a finding is
 * fixel's), none worth mentioning for the rest. */
static int make_buffer(rd *r, fx_buffer *out, fx_format f)
{
    static const uint16_t dims[] = {0, 2049, 4096, 65535, 1, 2, 7, 8, 9, 16, 17, 31, 33};
    fx_buffer b;
    uint8_t s = r8(r), m = r8(r);
    uint32_t row, align, planes;
    size_t need;
    unsigned misalign = 0;
    region *g;
    memset(&b, 0, sizeof b);
    b.format = f;
    b.width = s < 200 ? (uint16_t)(1 + r8(r) % 40) : dims[r8(r) % N(dims)];
    b.height = m < 200 ? (uint16_t)(1 + r8(r) % 40) : dims[r8(r) % N(dims)];
    row = model_row(f, b.width);
    align = model_align(f);
    planes = model_planes(f);
    switch (r8(r) % 10) {
    case 0: b.stride = row + align * (1 + r8(r) % 8u); break;   /* padded */
    case 1: b.stride = row ? row - 1 : 0; break;                  /* short */
    case 2: b.stride = row + 1; break;                            /* odd */
    case 3: b.stride = r8(r) < 48 ? 8u * FX_MAX_SIZE + (r8(r) & 1u) : row; break;  /* at/over the limit */
    case 4: b.stride = r32(r); break;
    case 5: b.stride = 0; break;
    default: b.stride = row; break;
    }
    if (r8(r) < 24) misalign = 1 + r8(r) % 3u;
    if (r8(r) < 12) {
        b.data = NULL;
        *out = b;
        return 1;
    }
    need = (size_t)b.stride * b.height * planes;
    b.data = NULL;
    /* Honest memory for every description fixel accepts, misaligned ones included where
     * the format allows them (stencil: any address, B4).  Issue 17, C5: the harness gave
     * a misaligned stencil buffer, which fixel rightly accepts, a 64-byte token payload,
     * and the clear of its 4 planes x 23 rows ran past it. */
    if (model_buffer_ok(&(fx_buffer){(void *)(uintptr_t)(16u + misalign), b.width, b.height,
                                     b.stride, f})) {
        if (need > (size_t)8 << 20) return 0;
        g = new_region(need, misalign, -1, "buffer");
        if (!g) return 0;
        if (f >= FX_STENCIL1 && f <= FX_STENCIL8) {
            uint8_t tail = (b.width & 7u) ? (uint8_t)(0xFFu << (b.width & 7u)) : 0;
            set_layout(g, b.stride, row, b.height * planes, tail);
        } else {
            set_layout(g, b.stride, row, b.height, 0);
        }
    } else {
        /* fixel must refuse it: a token payload */
        g = new_region(64, misalign, -1, "refused buffer");
        if (!g) return 0;
    }
    b.data = g->data;
    *out = b;
    return 1;
}

/* The buffer attached in slot s, or NULL. */
static const fx_buffer *attached(const fx_context *ctx, fx_enum s)
{
    const fx_buffer *b;
    switch (s) {
    case FX_COLOR_BACK: b = &ctx->color[0]; break;
    case FX_COLOR_FRONT: b = &ctx->color[1]; break;
    case FX_DEPTH: b = &ctx->depth; break;
    case FX_STENCIL: b = &ctx->stencil; break;
    case FX_ACCUM: b = &ctx->accum; break;
    default: return NULL;
    }
    return b->data ? b : NULL;
}

/* The code fx_attach must give (docs/errors.md). */
static fx_error model_attach(const fx_context *ctx, fx_enum slot, const fx_buffer *b)
{
    size_t k;
    if (ctx->rec.mode != 0) return FX_INVALID_OPERATION;
    if (!is_in(slot, set_attach)) return FX_INVALID_ENUM;
    if (b == NULL) return FX_NO_ERROR;
    if (!model_buffer_ok(b)) return FX_INVALID_VALUE;
    if (!model_fits(slot, b->format)) return FX_INVALID_ENUM;
    for (k = 0; k < N(set_attach); k++) {
        const fx_buffer *o = set_attach[k] == slot ? NULL : attached(ctx, set_attach[k]);
        if (o && (o->width != b->width || o->height != b->height)) return FX_INVALID_VALUE;
    }
    return FX_NO_ERROR;
}

/* ---- geometry ----------------------------------------------------------------------- */
/* A coordinate: mostly pixels around the buffers, sometimes an extreme. */
static int32_t rcoord(rd *r, int style)
{
    if (style == 0 || (style == 2 && r8(r) < 200))
        return (int32_t)(r16(r) % (80u * 16u)) * (FX_ONE / 16) - 8 * FX_ONE;
    return rfix(r);
}

static void fill_fixed(rd *r, region *g, uint32_t count, uint32_t stride, uint32_t size,
                       int style, int colour)
{
    uint32_t i, k;
    for (i = 0; i < count; i++)
        for (k = 0; k < size; k++) {
            int32_t v = colour ? runit(r) : (k == 3 ? (r8(r) < 200 ? FX_ONE : rfix(r))
                                             : (k == 2 ? (int32_t)(uint32_t)((int64_t)runit(r) * 2 - FX_ONE) : rcoord(r, style)));
            memcpy(g->data + (size_t)i * stride + 4u * k, &v, 4);
        }
}

/* ---- texture helpers ----------------------------------------------------------------- */
static uint32_t model_texel_bits(fx_format f)
{
    switch (f) {
    case FX_RGBA8888: return 32;
    case FX_RGB565: case FX_RGBA4444: case FX_RGBA5551: case FX_LA88: return 16;
    case FX_L8: case FX_A8: case FX_P8: case FX_I8: return 8;
    case FX_P4: return 4;
    case FX_DEPTH16: return FX_CFG_DEPTH_TEXTURE ? 16 : 0;
    case FX_DEPTH24: return FX_CFG_DEPTH_TEXTURE ? 32 : 0;
    default: return 0;
    }
}
/* Depth levels are read as words: their texels must be aligned to them (X20). */
static int model_tex_aligned(fx_format f, const void *p)
{
    uint32_t word = model_texel_bits(f) / 8u;
    if ((f != FX_DEPTH16 && f != FX_DEPTH24) || word == 0)
        return 1;
    return (uintptr_t)p % word == 0;
}
static uint32_t model_tex_bytes(fx_format f, uint32_t w, uint32_t h, uint32_t level)
{
    uint32_t lw, lh;
    if (!model_texel_bits(f) || w == 0 || h == 0 || w > FX_MAX_SIZE || h > FX_MAX_SIZE ||
        level >= FX_MAX_LEVELS)
        return 0;
    lw = w >> level ? w >> level : 1;
    lh = h >> level ? h >> level : 1;
    return (lw * model_texel_bits(f) + 7) / 8 * lh;
}

/* ---- the band callback ------------------------------------------------------------------ */
#ifdef FUZZ_EQUIV
static int band_copy(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows);
#endif

static int band_cb(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    world *w = (world *)user;
    if (ctx != w->ctx) finding("band callback got another context %s", "", 0, 0);
    if (rows == 0 || rows > w->band_rows || (uint32_t)first_row + rows > w->frame_height ||
        first_row % w->band_rows != 0)
        finding("band callback rows %s %ld + %ld", "", first_row, rows);
    check_regions("a band");
#ifdef FUZZ_EQUIV
    if (w->copy_bands) band_copy(user, ctx, first_row, rows);
#endif
    return w->bands_seen++ == w->band_abort_at;
}

/* ---- ops: the table tests/fuzz/fuzz_ops.def --------------------------------------------- */
#define FZ_FRAME 1u   /* a band-mode frame may hold it (fuzz_equiv) */
#define FZ_DRAWS 2u   /* it can write buffers (the error oracle compares them too) */

enum fz_op {
#define FZ_CMD(op, name, flags, command) OP_##op,
#define FZ_API(op, name, flags) OP_##op,
#include "fuzz_ops.def"
};

static const struct fz_op_info {
    const char *name;
    unsigned flags;
} op_info[] = {
#define FZ_CMD(op, name, flags, command) {name, flags},
#define FZ_API(op, name, flags) {name, flags},
#include "fuzz_ops.def"
};

#define OP_COUNT ((int)N(op_info))

/* Every pass-file command is driven by one operation or listed as not driven: a PF_OP
 * row of commands.def without its FZ_DRIVES_ constant, an FZ_CMD / FZ_ALSO /
 * FZ_UNREACHED row naming no command (no PF_COMMAND_ constant) and a command named twice
 * (a repeated enumerator) are compile errors.  The values are used nowhere else. */
enum {
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) PF_COMMAND_##op,
#include "../../tools/harness/commands.def"
};
enum {
#define FZ_CMD(op, name, flags, command) FZ_DRIVES_##command = PF_COMMAND_##command,
#define FZ_ALSO(command, op) FZ_DRIVES_##command = PF_COMMAND_##command + 0 * OP_##op,
#define FZ_UNREACHED(command) FZ_DRIVES_##command = PF_COMMAND_##command,
#include "fuzz_ops.def"
};
enum {
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) FZ_CHECK_##op = FZ_DRIVES_##op,
#include "../../tools/harness/commands.def"
};

/* Ops a band-mode frame may hold (fuzz_equiv): no attachments, buffer swaps, frames,
 * re-initialisation, draw buffer changes or span forcing. */
static int frame_op(int op)
{
    return (op_info[op].flags & FZ_FRAME) != 0;
}

/* Whether an op can write buffers (then the error oracle compares them too). */
static int drawing_op(int op)
{
    return (op_info[op].flags & FZ_DRAWS) != 0;
}

static void expect(fx_error want, int was_clear, const char *what)
{
    fx_error got = W.ctx->error;
    if (!was_clear) {
        return;
    }
    if (got != want)
        finding("%s: error %ld, contract says %ld", what, (long)got, (long)want);
}

static uint8_t *band_arena;

/* The range fx_light and fx_material accept for a one-value parameter (errors.md L2, L5). */
static int light_value_ok(fx_enum pname, fx_fixed v)
{
    if (pname == FX_SPOT_EXPONENT || pname == FX_SHININESS) return v >= 0 && v <= FX_FIXED(128);
    if (pname == FX_SPOT_CUTOFF) return (v >= 0 && v <= FX_FIXED(90)) || v == FX_FIXED(180);
    if (pname >= FX_CONSTANT_ATTENUATION && pname <= FX_QUADRATIC_ATTENUATION) return v >= 0;
    return 1;
}

/* One lighting call with random arguments against errors.md L1 .. L9 (values near the
 * ranges' ends half the time, so spot, shininess and attenuation extremes get drawn). */
static void do_lighting(rd *r, int clear)
{
    fx_context *ctx = W.ctx;
    static const fx_fixed edges[] = {0, 1, FX_FIXED(90), FX_FIXED(128), FX_FIXED(180), -1,
                                     FX_FIXED(129), FX_ONE / 2, FX_FIXED(1000)};
    fx_fixed v[4];
    const fx_fixed *p = v;
    fx_enum e, e2;
    fx_error want;
    int k;
    for (k = 0; k < 4; k++) v[k] = r8(r) < 128 ? edges[r8(r) % N(edges)] : rfix(r);
    if (r8(r) < 12) p = NULL;
    switch (r8(r) % 7) {
    case 0:
        e = renum(r, set_light);
        e2 = renum(r, set_light_pname);
        fx_light(ctx, e, e2, p);
        want = !is_in(e, set_light) || !is_in(e2, set_light_pname) ? FX_INVALID_ENUM
               : p == NULL || !light_value_ok(e2, v[0]) ? FX_INVALID_VALUE : FX_NO_ERROR;
        expect(want, clear, "fx_light");
        break;
    case 1:
        e = renum(r, set_face);
        e2 = renum(r, set_material_pname);
        fx_material(ctx, e, e2, p);
        want = !is_in(e, set_face) || !is_in(e2, set_material_pname) ? FX_INVALID_ENUM
               : p == NULL || !light_value_ok(e2, v[0]) ? FX_INVALID_VALUE : FX_NO_ERROR;
        expect(want, clear, "fx_material");
        break;
    case 2:
        e = renum(r, set_light_model);
        fx_light_model(ctx, e, p);
        want = !is_in(e, set_light_model) ? FX_INVALID_ENUM
               : p == NULL ? FX_INVALID_VALUE : FX_NO_ERROR;
        expect(want, clear, "fx_light_model");
        break;
    case 3:
        e = renum(r, set_face);
        e2 = renum(r, set_material_pname);
        fx_color_material(ctx, e, e2);
        want = is_in(e, set_face) && is_in(e2, set_material_pname) && e2 != FX_SHININESS
                   ? FX_NO_ERROR : FX_INVALID_ENUM;
        expect(want, clear, "fx_color_material");
        break;
    case 4:
        fx_normal(ctx, v[0], v[1], v[2]);
        expect(FX_NO_ERROR, clear, "fx_normal");
        break;
    case 5: {
        /* gets write their out parameter only on success */
        fx_fixed out[4];
        e = renum(r, set_light);
        e2 = renum(r, set_light_pname);
        fx_get_light(ctx, e, e2, p == NULL ? NULL : out);
        want = !is_in(e, set_light) || !is_in(e2, set_light_pname) ? FX_INVALID_ENUM
               : p == NULL ? FX_INVALID_VALUE : FX_NO_ERROR;
        expect(want, clear, "fx_get_light");
        break;
    }
    default: {
        fx_enum type = renum(r, set_normal_type);
        uint32_t count = r8(r) % 48, esize = type == FX_FIXED_TYPE ? 4u : type == FX_SHORT ? 2u : 1u;
        int32_t stride = r8(r) < 200 ? 0 : (int32_t)(r8(r) % 24) - 4;
        uint32_t step = stride > 0 ? (uint32_t)stride : 3u * esize;
        region *g = NULL;
        if (p != NULL) {
            g = new_region((size_t)count * step + 4u * esize, 0, -1, "normal array");
            if (!g) break;
            make_readonly(g);
        }
        fx_normal_array(ctx, type, stride, count, r8(r) < 200 ? FX_ONE / 64 : rfix(r),
                        g ? g->data : NULL);
        want = !is_in(type, set_normal_type) ? FX_INVALID_ENUM
               : stride < 0 ? FX_INVALID_VALUE : FX_NO_ERROR;
        expect(want, clear, "fx_normal_array");
        break;
    }
    }
}

/* Executes one op; returns its code (for the oracles).  The switch has a case for
 * every row of fuzz_ops.def and no default: a row without one does not compile. */
static int do_op(rd *r, int op)
{
    fx_context *ctx = W.ctx;
    int clear = ctx->error == FX_NO_ERROR;
    fx_enum e, e2, e3, e4;
    int32_t a, b, c, d;
    switch ((enum fz_op)op) {
    case OP_INIT:
        fx_init(ctx);
        break;
    case OP_GET_ERROR: {
        fx_error want = ctx->error, got = fx_get_error(ctx);
        if (got != want || ctx->error != FX_NO_ERROR)
            finding("fx_get_error gave %s%ld, pending %ld", "", (long)got, (long)want);
        break;
    }
    case OP_MAKE_BUFFER: {
        fx_buffer nb;
        fx_format f = rformat(r, all_formats, N(all_formats));
        if (W.nbufs < MAX_BUFS && make_buffer(r, &nb, f)) W.bufs[W.nbufs++] = nb;
        break;
    }
    case OP_ATTACH: {
        const fx_buffer *b0 = NULL;
        fx_buffer copy;
        fx_error want;
        e = renum(r, set_attach);
        if (W.nbufs && r8(r) >= 24) {
            copy = W.bufs[r8(r) % W.nbufs];
            b0 = &copy;
        }
        want = model_attach(ctx, e, b0);
        fx_attach(ctx, e, b0);
        expect(want, clear, "fx_attach");
        if (clear && want == FX_NO_ERROR && b0) {
            const fx_buffer *now = attached(ctx, e);
            if (!now || now->data != b0->data || now->width != b0->width ||
                now->height != b0->height || now->stride != b0->stride || now->format != b0->format)
                finding("fx_attach did not store the buffer%s", "", 0, 0);
        }
        break;
    }
    case OP_BUFFER_INIT: {
        fx_buffer nb, before;
        fx_format f = rformat(r, all_formats, N(all_formats));
        uint16_t w = (uint16_t)(r8(r) < 230 ? r8(r) % 48 : r16(r));
        uint16_t h = (uint16_t)(r8(r) < 230 ? r8(r) % 48 : r16(r));
        uint32_t need = model_row(f, w) * (uint32_t)h * model_planes(f), bytes;
        unsigned mis = r8(r) < 20 ? 1u + r8(r) % 3u : 0u;
        int null_mem = r8(r) < 10, null_buf = r8(r) < 6;
        fx_error want, got;
        region *g;
        if (w > FX_MAX_SIZE || h > FX_MAX_SIZE) need = 0;
        switch (r8(r) % 4) {
        case 0: bytes = need ? need - 1 : 0; break;
        case 1: bytes = need + r8(r); break;
        default: bytes = need; break;
        }
        if (bytes > (8u << 20)) break;
        g = new_region(bytes, mis, 0, "fx_buffer_init memory");
        if (!g) break;
        memset(&nb, 0x5A, sizeof nb);
        before = nb;
        if (null_buf || null_mem) want = FX_INVALID_VALUE;
        else if (model_row(f, 1) == 0) want = FX_INVALID_ENUM;
        else if ((uintptr_t)g->data % model_align(f) != 0) want = FX_INVALID_VALUE;
        else if (need == 0 || w == 0 || h == 0 || bytes < need) want = FX_INVALID_VALUE;
        else want = FX_NO_ERROR;
        /* the alignment test comes before the format test in fixel; only a valid format
         * has an alignment, so the two orders agree */
        got = fx_buffer_init(null_buf ? NULL : &nb, f, w, h, null_mem ? NULL : g->data, bytes);
        if (got != want)
            finding("fx_buffer_init gave %s%ld, contract says %ld", "", (long)got, (long)want);
        if (got != FX_NO_ERROR && memcmp(&nb, &before, sizeof nb) != 0)
            finding("fx_buffer_init changed *buffer on error%s", "", 0, 0);
        if (got == FX_NO_ERROR) {
            if (nb.data != g->data || nb.width != w || nb.height != h || nb.format != f ||
                nb.stride != model_row(f, w))
                finding("fx_buffer_init described the memory wrongly%s", "", 0, 0);
            if (fx_buffer_bytes(f, w, h) != need)
                finding("fx_buffer_bytes %s%ld, expected %ld", "", (long)fx_buffer_bytes(f, w, h), (long)need);
            if (model_row(f, 1) && !(f >= FX_STENCIL1 && f <= FX_STENCIL8))
                set_layout(g, nb.stride, nb.stride, h, 0);
            if (W.nbufs < MAX_BUFS) W.bufs[W.nbufs++] = nb;
        }
        break;
    }
    case OP_DRAW_BUFFER:
        e = renum(r, set_draw_buffer);
        fx_draw_buffer(ctx, e);
        expect(is_in(e, set_draw_buffer) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_draw_buffer");
        break;
    case OP_SWAP:
        fx_swap_buffers(ctx);
        expect(ctx->rec.mode ? FX_INVALID_OPERATION : FX_NO_ERROR, clear, "fx_swap_buffers");
        break;
    case OP_ENABLE:
    case OP_DISABLE:
        e = renum(r, set_caps);
        if (op == OP_ENABLE) fx_enable(ctx, e);
        else fx_disable(ctx, e);
        expect(is_in(e, set_caps) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_enable");
        break;
    case OP_VIEWPORT:
        a = rint32(r); b = rint32(r); c = rint32(r); d = rint32(r);
        if (r8(r) < 128) { a = 0; b = 0; c = 40; d = 40; }
        fx_viewport(ctx, a, b, c, d);
        expect(c >= 0 && d >= 0 && c <= FX_MAX_VIEWPORT && d <= FX_MAX_VIEWPORT &&
                       a >= -FX_MAX_VIEWPORT && a <= FX_MAX_VIEWPORT && b >= -FX_MAX_VIEWPORT &&
                       b <= FX_MAX_VIEWPORT ? FX_NO_ERROR : FX_INVALID_VALUE,
               clear, "fx_viewport");
        break;
    case OP_DEPTH_RANGE:
        fx_depth_range(ctx, runit(r), runit(r));
        expect(FX_NO_ERROR, clear, "fx_depth_range");
        break;
    case OP_SCISSOR:
        a = rint32(r); b = rint32(r); c = rint32(r); d = rint32(r);
        fx_scissor(ctx, a, b, c, d);
        expect(c >= 0 && d >= 0 ? FX_NO_ERROR : FX_INVALID_VALUE, clear, "fx_scissor");
        break;
    case OP_CLEAR_COLOR:
        fx_clear_color(ctx, runit(r), runit(r), runit(r), runit(r));
        break;
    case OP_CLEAR_DEPTH:
        fx_clear_depth(ctx, runit(r));
        break;
    case OP_CLEAR: {
        static const uint32_t bits[] = {FX_COLOR_BUFFER_BIT, FX_DEPTH_BUFFER_BIT,
                                        FX_STENCIL_BUFFER_BIT, FX_ACCUM_BUFFER_BIT};
        uint32_t mask = 0, k;
        uint8_t s = r8(r);
        for (k = 0; k < 4; k++)
            if (s & (1u << k)) mask |= bits[k];
        if (s >= 240) mask = r32(r);
        fx_clear(ctx, mask);
        expect(mask & ~(FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                        FX_ACCUM_BUFFER_BIT) ? FX_INVALID_VALUE
               : ctx->rec.overflow ? ctx->error : FX_NO_ERROR,
               clear, "fx_clear");
        break;
    }
    case OP_DEPTH_FUNC:
        e = renum(r, set_func);
        fx_depth_func(ctx, e);
        expect(is_in(e, set_func) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_depth_func");
        break;
    case OP_PEEL_FUNC:
        e = renum(r, set_func);
        fx_peel_func(ctx, e);
        expect(is_in(e, set_func) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_peel_func");
        break;
    case OP_DEPTH_MASK:
        fx_depth_mask(ctx, (int)(int8_t)r8(r));
        break;
    case OP_COLOR_MASK: {
        uint8_t m = r8(r);
        fx_color_mask(ctx, m & 1, m & 2, m & 4, (m & 8) ? -7 : 0);
        break;
    }
    case OP_SHADE_MODEL:
        e = renum(r, set_shade);
        fx_shade_model(ctx, e);
        expect(is_in(e, set_shade) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_shade_model");
        break;
    case OP_CULL_FACE:
        e = renum(r, set_face);
        fx_cull_face(ctx, e);
        expect(is_in(e, set_face) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_cull_face");
        break;
    case OP_FRONT_FACE:
        e = renum(r, set_winding);
        fx_front_face(ctx, e);
        expect(is_in(e, set_winding) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_front_face");
        break;
    case OP_POLYGON_OFFSET:
        fx_polygon_offset(ctx, rfix(r), rfix(r));
        break;
    case OP_PRIM_STATE: {   /* sizes up to 8 pixels mostly, any value sometimes */
        fx_fixed v = (r8(r) & 1) ? rfix(r) : (fx_fixed)(r16(r) & 0x7FFFF);
        uint8_t which = r8(r) % 3;
        if (which == 0) fx_point_size(ctx, v);
        else if (which == 1) fx_line_width(ctx, v);
        else fx_line_stipple(ctx, (int32_t)r32(r), r16(r));
        expect(which < 2 && v <= 0 ? FX_INVALID_VALUE : FX_NO_ERROR, clear, "fx_point_size/line_width");
        break;
    }
    case OP_DIRTY: {
        uint8_t s = r8(r);
        if (s & 1) fx_dirty_reset(ctx);
        if (s & 2) {
            region *g = new_region(sizeof(fx_rect), 0, 0, "dirty rect out");
            if (g) fx_dirty_rect(ctx, (fx_rect *)(void *)g->data);
        }
        if (s & 4) fx_dirty_rect(ctx, NULL);
        break;
    }
    case OP_FORCE_GENERAL:
        fx_force_general_spans(ctx, (int)(int8_t)r8(r));
        break;
    case OP_ALPHA_FUNC:
        e = renum(r, set_func);
        fx_alpha_func(ctx, e, runit(r));
        expect(is_in(e, set_func) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_alpha_func");
        break;
    case OP_STENCIL_FUNC: {
        uint8_t s = r8(r);
        int32_t ref = rint32(r);
        uint32_t mask = r8(r) < 128 ? 0xFFu : r32(r);
        e = renum(r, set_func);
        if (s & 1) {
            e2 = renum(r, set_face);
            fx_stencil_func_separate(ctx, e2, e, ref, mask);
            expect(is_in(e, set_func) && is_in(e2, set_face) ? FX_NO_ERROR : FX_INVALID_ENUM,
                   clear, "fx_stencil_func_separate");
        } else {
            fx_stencil_func(ctx, e, ref, mask);
            expect(is_in(e, set_func) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_stencil_func");
        }
        break;
    }
    case OP_STENCIL_OP: {
        uint8_t s = r8(r);
        e = renum(r, set_sop); e2 = renum(r, set_sop); e3 = renum(r, set_sop);
        if (s & 1) {
            e4 = renum(r, set_face);
            fx_stencil_op_separate(ctx, e4, e, e2, e3);
            expect(is_in(e, set_sop) && is_in(e2, set_sop) && is_in(e3, set_sop) &&
                   is_in(e4, set_face) ? FX_NO_ERROR : FX_INVALID_ENUM, clear,
                   "fx_stencil_op_separate");
        } else {
            fx_stencil_op(ctx, e, e2, e3);
            expect(is_in(e, set_sop) && is_in(e2, set_sop) && is_in(e3, set_sop)
                       ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_stencil_op");
        }
        break;
    }
    case OP_STENCIL_MASK: {
        uint8_t s = r8(r);
        uint32_t mask = s < 128 ? r8(r) : r32(r);
        if (s & 1) {
            e = renum(r, set_face);
            fx_stencil_mask_separate(ctx, e, mask);
            expect(is_in(e, set_face) ? FX_NO_ERROR : FX_INVALID_ENUM, clear,
                   "fx_stencil_mask_separate");
        } else {
            fx_stencil_mask(ctx, mask);
        }
        break;
    }
    case OP_CLEAR_STENCIL:
        fx_clear_stencil(ctx, rint32(r));
        break;
    case OP_BLEND_FUNC: {
        uint8_t s = r8(r);
        e = renum(r, set_sfactor); e2 = renum(r, set_dfactor);
        if (s & 1) {
            e3 = renum(r, set_sfactor); e4 = renum(r, set_dfactor);
            fx_blend_func_separate(ctx, e, e2, e3, e4);
            expect(is_in(e, set_sfactor) && is_in(e2, set_dfactor) && is_in(e3, set_sfactor) &&
                   is_in(e4, set_dfactor) ? FX_NO_ERROR : FX_INVALID_ENUM, clear,
                   "fx_blend_func_separate");
        } else {
            fx_blend_func(ctx, e, e2);
            expect(is_in(e, set_sfactor) && is_in(e2, set_dfactor) ? FX_NO_ERROR
                                                                  : FX_INVALID_ENUM,
                   clear, "fx_blend_func");
        }
        break;
    }
    case OP_BLEND_EQUATION: {
        uint8_t s = r8(r);
        e = renum(r, set_equation);
        if (s & 1) {
            e2 = renum(r, set_equation);
            fx_blend_equation_separate(ctx, e, e2);
            expect(is_in(e, set_equation) && is_in(e2, set_equation) ? FX_NO_ERROR
                                                                    : FX_INVALID_ENUM,
                   clear, "fx_blend_equation_separate");
        } else {
            fx_blend_equation(ctx, e);
            expect(is_in(e, set_equation) ? FX_NO_ERROR : FX_INVALID_ENUM, clear,
                   "fx_blend_equation");
        }
        break;
    }
    case OP_BLEND_COLOR:
        fx_blend_color(ctx, runit(r), runit(r), runit(r), runit(r));
        break;
    case OP_LOGIC_OP:
        e = renum(r, set_logic);
        fx_logic_op(ctx, e);
        expect(is_in(e, set_logic) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_logic_op");
        break;
    case OP_MAKE_TEXTURE: {
        int k = r8(r) % MAX_TEX;
        fx_texture before;
        fx_format f = rformat(r, tex_formats, N(tex_formats));
        uint16_t w = (uint16_t)(r8(r) < 235 ? 1 + r8(r) % 33 : r16(r));
        uint16_t h = (uint16_t)(r8(r) < 235 ? 1 + r8(r) % 33 : r16(r));
        uint32_t need = model_tex_bytes(f, w, h, 0), bytes = need;
        int null_tex = r8(r) < 6, null_mem = r8(r) < 6;
        fx_error want, got;
        region *g;
        if (r8(r) < 40) bytes = need ? need - 1 : r8(r);
        if (bytes > (4u << 20)) break;
        g = new_region(bytes, r8(r) % 4u, -1, "texels");
        if (!g) break;
        make_readonly(g);
        memcpy(&before, &W.tex[k], sizeof before);
        if (null_tex || null_mem || !model_tex_aligned(f, g->data)) want = FX_INVALID_VALUE;
        else if (!model_texel_bits(f)) want = FX_INVALID_ENUM;
        else if (need == 0 || bytes < need) want = FX_INVALID_VALUE;
        else want = FX_NO_ERROR;
        got = fx_texture_init(null_tex ? NULL : &W.tex[k], f, w, h, null_mem ? NULL : g->data,
                              bytes);
        if (got != want)
            finding("fx_texture_init gave %s%ld, contract says %ld", "", (long)got, (long)want);
        if (got != FX_NO_ERROR && memcmp(&before, &W.tex[k], sizeof before) != 0)
            finding("fx_texture_init changed *tex on error%s", "", 0, 0);
        break;
    }
    case OP_TEX_LEVEL:
    case OP_TEX_CHAIN: {
        fx_texture *t = &W.tex[r8(r) % MAX_TEX];
        int chain = op == OP_TEX_CHAIN;
        do {
            fx_texture before;
            memcpy(&before, t, sizeof before);
            uint8_t level = chain ? t->levels : (uint8_t)(r8(r) < 200 ? t->levels : r8(r));
            uint32_t need = model_tex_bytes((fx_format)t->format, t->width, t->height, level);
            uint32_t bytes = (!chain && r8(r) < 30 && need) ? need - 1 : need;
            fx_error want, got;
            int done_chain = t->levels == 0 || level >= FX_MAX_LEVELS ||
                             ((t->width >> (level ? level - 1 : 0)) <= 1 &&
                              (t->height >> (level ? level - 1 : 0)) <= 1);
            region *g;
            if (chain && done_chain) break;
            g = new_region(bytes, 0, -1, "mipmap level");
            if (!g) break;
            make_readonly(g);
            if (t->levels == 0 || level == 0 || level != t->levels || level >= FX_MAX_LEVELS ||
                done_chain || bytes < need || !model_tex_aligned((fx_format)t->format, g->data))
                want = FX_INVALID_VALUE;
            else
                want = FX_NO_ERROR;
            got = fx_texture_level(t, level, g->data, bytes);
            if (got != want)
                finding("fx_texture_level gave %s%ld, contract says %ld", "", (long)got, (long)want);
            if (got != FX_NO_ERROR && memcmp(&before, t, sizeof before) != 0)
                finding("fx_texture_level changed *tex on error%s", "", 0, 0);
            if (got != FX_NO_ERROR) break;
        } while (chain);
        break;
    }
    case OP_TEX_PALETTE: {
        fx_texture *t = &W.tex[r8(r) % MAX_TEX], before;
        fx_format f = rformat(r, color_formats, 3) == FX_RGB565 ? FX_RGB565 : FX_RGBA8888;
        uint16_t count;
        fx_error want, got;
        region *g;
        uint8_t s = r8(r);
        memcpy(&before, t, sizeof before);
        if (s < 16) f = rformat(r, all_formats, N(all_formats));
        count = (uint16_t)(s & 1 ? 256 : 16);
        if (r8(r) < 40) count = (uint16_t)(r8(r) < 128 ? count - 1 : r16(r));
        g = new_region((size_t)count * (f == FX_RGB565 ? 2u : 4u), 0, -1, "palette");
        if (!g) break;
        make_readonly(g);
        if (f != FX_RGB565 && f != FX_RGBA8888) want = FX_INVALID_ENUM;
        else if (t->format != FX_P4 && t->format != FX_P8) want = FX_INVALID_OPERATION;
        else if (count < (t->format == FX_P4 ? 16 : 256)) want = FX_INVALID_VALUE;
        else want = FX_NO_ERROR;
        got = fx_texture_palette(t, f, count, g->data);
        if (got != want)
            finding("fx_texture_palette gave %s%ld, contract says %ld", "", (long)got, (long)want);
        if (got != FX_NO_ERROR && memcmp(&before, t, sizeof before) != 0)
            finding("fx_texture_palette changed *tex on error%s", "", 0, 0);
        break;
    }
    case OP_TEX_FILTER: {
        fx_texture *t = &W.tex[r8(r) % MAX_TEX], before;
        fx_error got;
        memcpy(&before, t, sizeof before);
        e = renum(r, set_min_filter);
        e2 = renum(r, set_mag_filter);
        got = fx_texture_filter(t, e, e2);
        if (got != (is_in(e, set_min_filter) && is_in(e2, set_mag_filter) ? FX_NO_ERROR
                                                                          : FX_INVALID_ENUM))
            finding("fx_texture_filter gave %s%ld%ld", "", (long)got, 0);
        if (got != FX_NO_ERROR && memcmp(&before, t, sizeof before) != 0)
            finding("fx_texture_filter changed *tex on error%s", "", 0, 0);
        if (fx_texture_filter(NULL, e, e2) != FX_INVALID_VALUE)
            finding("fx_texture_filter(NULL) %s", "", 0, 0);
        break;
    }
    case OP_TEX_WRAP: {
        fx_texture *t = &W.tex[r8(r) % MAX_TEX], before;
        fx_error got;
        memcpy(&before, t, sizeof before);
        e = renum(r, set_wrap);
        e2 = renum(r, set_wrap);
        got = fx_texture_wrap(t, e, e2);
        if (got != (is_in(e, set_wrap) && is_in(e2, set_wrap) ? FX_NO_ERROR : FX_INVALID_ENUM))
            finding("fx_texture_wrap gave %s%ld%ld", "", (long)got, 0);
        if (got != FX_NO_ERROR && memcmp(&before, t, sizeof before) != 0)
            finding("fx_texture_wrap changed *tex on error%s", "", 0, 0);
        if (fx_texture_wrap(NULL, e, e2) != FX_INVALID_VALUE)
            finding("fx_texture_wrap(NULL) %s", "", 0, 0);
        break;
    }
    case OP_BIND_TEXTURE: {
        uint8_t s = r8(r);
        fx_texture copy = W.tex[s % MAX_TEX];
        int bad = 0;
        if (s >= 240) {
            fx_bind_texture(ctx, NULL);
            expect(FX_NO_ERROR, clear, "fx_bind_texture(NULL)");
            break;
        }
        /* corrupt one of the fields fx_bind_texture validates */
        switch (r8(r) % 24) {
        case 0: copy.levels = 0; bad = 1; break;
        case 1: copy.levels = FX_MAX_LEVELS + 1; bad = 1; break;
        case 2: copy.level[0] = NULL; bad = 1; break;
        case 3: copy.width = 0; bad = 1; break;
        case 4: copy.height = FX_MAX_SIZE + 1; bad = 1; break;
        case 5: copy.wrap_s = 3; bad = 1; break;
        case 6: copy.wrap_t = 255; bad = 1; break;
        case 7: copy.min_filter = 6; bad = 1; break;
        case 8: copy.mag_filter = 2; bad = 1; break;
        /* issue 17 C3: formats that are no texture format, a missing level pointer, a
         * bad palette format or a short palette (never another valid format or palette
         * format: those describe different memory, which fixel cannot check) */
        case 9: {
            static const uint8_t not_tex[] = {0, FX_XRGB8888,
                                              FX_STENCIL1, FX_STENCIL8, FX_ACCUM16, 255};
            copy.format = not_tex[r8(r) % N(not_tex)];
            bad = 1;
            break;
        }
        case 10:
            if (copy.levels >= 1 && copy.levels < FX_MAX_LEVELS) {
                copy.level[copy.levels] = NULL;
                copy.levels++;
                bad = 1;
            }
            break;
        case 11:
            if (copy.palette != NULL && (copy.format == FX_P4 || copy.format == FX_P8)) {
                static const uint8_t not_pal[] = {0, FX_RGB565_BE, FX_XRGB8888, FX_L8, FX_P8, 255};
                copy.palette_format = not_pal[r8(r) % N(not_pal)];
                bad = 1;
            }
            break;
        case 12:
            if (copy.palette != NULL && (copy.format == FX_P4 || copy.format == FX_P8)) {
                copy.palette_size = (uint16_t)(r8(r) % (copy.format == FX_P4 ? 16u : 256u));
                bad = 1;
            }
            break;
        default: break;
        }
        bad = bad || copy.levels == 0;
        fx_bind_texture(ctx, &copy);
        expect(bad ? FX_INVALID_VALUE : FX_NO_ERROR, clear, "fx_bind_texture");
        break;
    }
    case OP_ACTIVE_TEXTURE: {
        uint8_t u = r8(r);
        u = u < 200 ? (uint8_t)(u & 1) : u;
        fx_active_texture(ctx, u);
        expect(u < FX_TEXTURE_UNITS ? FX_NO_ERROR : FX_INVALID_VALUE, clear, "fx_active_texture");
        break;
    }
    case OP_TEX_ENV: {
        int32_t v;
        e = renum(r, set_env_pname);
        if (e == FX_RGB_SCALE || e == FX_ALPHA_SCALE) {
            static const int32_t scales[] = {1, 2, 4, 0, 3, -1, 8};
            v = r8(r) < 200 ? scales[r8(r) % 3] : scales[r8(r) % N(scales)];
        } else {
            v = (int32_t)renum(r, set_env_value);
        }
        fx_tex_env(ctx, e, v);
        if (!is_in(e, set_env_pname)) expect(FX_INVALID_ENUM, clear, "fx_tex_env pname");
        else if (e == FX_RGB_SCALE || e == FX_ALPHA_SCALE)
            expect(v == 1 || v == 2 || v == 4 ? FX_NO_ERROR : FX_INVALID_VALUE, clear,
                   "fx_tex_env scale");
        break;
    }
    case OP_TEX_ENV_COLOR:
        fx_tex_env_color(ctx, runit(r), runit(r), runit(r), runit(r));
        break;
    case OP_TEXCOORD_ARRAY: {
        uint8_t unit = (uint8_t)(r8(r) < 230 ? r8(r) & 1 : r8(r));
        uint8_t size = (uint8_t)(r8(r) < 220 ? 2 + r8(r) % 3 : r8(r));
        fx_enum type = renum(r, set_pos_type);
        uint32_t count = r8(r) % 48, esize = type == FX_SHORT ? 2u : 4u, stride;
        int32_t sstride = r8(r) < 200 ? 0 : (r8(r) < 128 ? (int32_t)(size * esize + r8(r) % 16) : rint32(r));
        region *g = NULL;
        int null_ptr = r8(r) < 20;
        fx_error want;
        stride = sstride > 0 ? (uint32_t)sstride : size * esize;
        if (sstride < 0 || size < 1 || size > 4) stride = 4u * esize;
        if (!null_ptr && count && stride <= 4096) {
            g = new_region((size_t)(count - 1) * stride + 4u * esize, 0, -1, "texcoord array");
            if (!g) break;
            if (type == FX_FIXED_TYPE) {
                uint32_t i, k;
                for (i = 0; i < count; i++)
                    for (k = 0; k < 4; k++) {
                        int32_t v = (k == 3 && r8(r) < 200) ? FX_ONE : rfix(r);
                        if (k < size || k < 4) memcpy(g->data + (size_t)i * stride + 4u * k, &v, 4);
                    }
            }
            make_readonly(g);
        } else if (!null_ptr) {
            count = 0;
            g = new_region(16, 0, -1, "texcoord array");
            if (!g) break;
            make_readonly(g);
        }
        if (type != FX_FIXED_TYPE && type != FX_SHORT) want = FX_INVALID_ENUM;
        else if (unit >= FX_TEXTURE_UNITS || size < 1 || size > 4 || sstride < 0)
            want = FX_INVALID_VALUE;
        else want = FX_NO_ERROR;
        fx_texcoord_array(ctx, unit, size, type, sstride, count, rfix(r), g ? g->data : NULL);
        expect(want, clear, "fx_texcoord_array");
        break;
    }
    case OP_TEXCOORD: {
        uint8_t unit = (uint8_t)(r8(r) < 230 ? r8(r) & 1 : r8(r));
        fx_texcoord(ctx, unit, rfix(r), rfix(r), rfix(r), r8(r) < 200 ? FX_ONE : rfix(r));
        expect(unit < FX_TEXTURE_UNITS ? FX_NO_ERROR : FX_INVALID_VALUE, clear, "fx_texcoord");
        break;
    }
    case OP_TEXGEN_MODE:
        e = renum(r, set_texgen_coord);
        e2 = renum(r, set_texgen_mode);
        fx_texgen_mode(ctx, e, e2);
        /* FX_SPHERE_MAP for s and t only (fixel.h, X8) */
        if (!is_in(e, set_texgen_coord) ||
            (e2 == FX_SPHERE_MAP ? e != FX_TEXTURE_GEN_S && e != FX_TEXTURE_GEN_T
                                 : e2 != FX_OBJECT_LINEAR && e2 != FX_EYE_LINEAR))
            expect(FX_INVALID_ENUM, clear, "fx_texgen_mode");
        break;
    case OP_TEXGEN_PLANE: {
        region *g = new_region(16, 0, -1, "texgen plane");
        int32_t p[4];
        int k;
        if (!g) break;
        for (k = 0; k < 4; k++) p[k] = rfix(r);
        memcpy(g->data, p, sizeof p);
        make_readonly(g);
        e = renum(r, set_texgen_coord);
        e2 = renum(r, set_texgen_mode);
        fx_texgen_plane(ctx, e, e2, r8(r) < 10 ? NULL : (const fx_fixed *)(const void *)g->data);
        if (!is_in(e, set_texgen_coord) || (e2 != FX_OBJECT_LINEAR && e2 != FX_EYE_LINEAR))
            expect(FX_INVALID_ENUM, clear, "fx_texgen_plane");
        break;
    }
    case OP_FOG_MODE:
        e = renum(r, set_fog_mode);
        fx_fog_mode(ctx, e);
        expect(is_in(e, set_fog_mode) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_fog_mode");
        break;
    case OP_FOG_PARAMS:
        a = rfix(r);
        fx_fog_params(ctx, a, rfix(r), rfix(r));
        expect(a < 0 ? FX_INVALID_VALUE : FX_NO_ERROR, clear, "fx_fog_params");
        break;
    case OP_FOG_COLOR:
        fx_fog_color(ctx, runit(r), runit(r), runit(r), runit(r));
        break;
    case OP_ACCUM:
        e = renum(r, set_accum_op);
        {
            /* Y1, Y2 (and W11 in a recording frame): the attachments as they are now */
            int no_target = ctx->accum.data == NULL ||
                            ctx->color[ctx->state.draw_back ? 0 : 1].data == NULL;
            fx_accum(ctx, e, rfix(r));
            if (!is_in(e, set_accum_op)) expect(FX_INVALID_ENUM, clear, "fx_accum");
            else if (no_target) expect(FX_INVALID_OPERATION, clear, "fx_accum");
        }
        break;
    case OP_CLEAR_ACCUM:
        fx_clear_accum(ctx, rfix(r), rfix(r), rfix(r), rfix(r));
        break;
    case OP_ACCUM_SAT:
        fx_accum_saturate(ctx, (int)(int8_t)r8(r));
        break;
    case OP_FRAME_BEGIN: {
        static const uint32_t sizes[] = {0, 8, 63, 64, 71, 72, 100, 200, 512, 1024, 4096, 65536};
        uint32_t bytes = sizes[r8(r) % N(sizes)];
        unsigned mis = r8(r) % 8u;
        uint16_t fh = (uint16_t)(r8(r) < 230 ? r8(r) % 70 : r16(r));
        uint16_t br = (uint16_t)(r8(r) < 230 ? r8(r) % 20 : r16(r));
        region *g = new_region(bytes, mis, 0, "band arena");
        fx_error got;
        if (!g) break;
        got = fx_frame_begin(ctx, r8(r) < 8 ? NULL : g->data, bytes, fh, br);
        if (got == FX_NO_ERROR) {
            W.frame_height = fh;
            W.band_rows = br;
        }
        if (clear && got != ctx->error)
            finding("fx_frame_begin returned %s%ld but set %ld", "", (long)got, (long)ctx->error);
        break;
    }
    case OP_FRAME_END: {
        fx_error got;
        int in_frame = ctx->rec.mode == 1;
        W.band_abort_at = r8(r) < 200 ? -1 : r8(r) % 8;
        W.bands_seen = 0;
        got = fx_frame_end(ctx, r8(r) < 20 ? NULL : band_cb, &W);
        if (!in_frame && got != FX_INVALID_OPERATION)
            finding("fx_frame_end outside a frame gave %s%ld", "", (long)got, 0);
        if (ctx->rec.mode != 0) finding("still recording after fx_frame_end%s", "", 0, 0);
        break;
    }
    case OP_BAND_MEMORY: {
        region *g = new_region(sizeof(fx_memory_plan), 0, 0x33, "memory plan");
        fx_memory_plan before;
        fx_error got;
        if (!g) break;
        memcpy(&before, g->data, sizeof before);
        got = fx_band_memory(r8(r) < 10 ? NULL : (fx_memory_plan *)(void *)g->data,
                             rformat(r, color_formats, N(color_formats)),
                             (uint16_t)(r8(r) < 200 ? r8(r) : r16(r)),
                             (uint16_t)(r8(r) < 200 ? r8(r) : r16(r)), r8(r) < 200 ? 24 : r8(r),
                             (uint8_t)(r8(r) % 10), (uint8_t)(r8(r) % 3), r32(r), r32(r), r32(r),
                             r32(r), r32(r));
        if (got != FX_NO_ERROR && memcmp(&before, g->data, sizeof before) != 0)
            finding("fx_band_memory changed *plan on error%s", "", 0, 0);
        break;
    }
    case OP_MATRIX_MODE:
        e = renum(r, set_matrix_mode);
        fx_matrix_mode(ctx, e);
        expect(is_in(e, set_matrix_mode) ? FX_NO_ERROR : FX_INVALID_ENUM, clear, "fx_matrix_mode");
        break;
    case OP_LOAD_IDENTITY:
        fx_load_identity(ctx);
        break;
    case OP_LOAD_MATRIX:
    case OP_MULT_MATRIX: {
        region *g = new_region(64, 0, 0, "matrix");
        int32_t m[16];
        int k, null_m = r8(r) < 10;
        if (!g) break;
        for (k = 0; k < 16; k++) m[k] = r8(r) < 128 ? (k % 5 == 0 ? FX_ONE : 0) : rfix(r);
        memcpy(g->data, m, sizeof m);
        make_readonly(g);
        if (op == OP_LOAD_MATRIX) fx_load_matrix(ctx, null_m ? NULL : (const fx_fixed *)(const void *)g->data);
        else fx_mult_matrix(ctx, null_m ? NULL : (const fx_fixed *)(const void *)g->data);
        expect(null_m ? FX_INVALID_VALUE : FX_NO_ERROR, clear, "fx_load/mult_matrix");
        break;
    }
    case OP_PUSH:
        fx_push_matrix(ctx);
        break;
    case OP_POP:
        fx_pop_matrix(ctx);
        break;
    case OP_TRANSLATE:
        fx_translate(ctx, rfix(r), rfix(r), rfix(r));
        break;
    case OP_SCALE:
        fx_scale(ctx, rfix(r), rfix(r), rfix(r));
        break;
    case OP_ROTATE:
        fx_rotate(ctx, rfix(r), rfix(r), rfix(r), rfix(r));
        break;
    case OP_FRUSTUM:
    case OP_ORTHO: {
        int32_t v[6];
        int k;
        for (k = 0; k < 6; k++) v[k] = rfix(r);
        if (op == OP_FRUSTUM) fx_frustum(ctx, v[0], v[1], v[2], v[3], v[4], v[5]);
        else fx_ortho(ctx, v[0], v[1], v[2], v[3], v[4], v[5]);
        break;
    }
    case OP_GET_MATRIX: {
        region *g = new_region(64, 0, 0, "get_matrix out");
        e = renum(r, set_matrix_mode);
        if (!g) break;
        fx_get_matrix(ctx, e, r8(r) < 10 ? NULL : (fx_fixed *)(void *)g->data);
        break;
    }
    case OP_PIXEL_ORTHO: {
        /* object units = pixels of a 40 x 40 window: geometry that lands on the buffers */
        int32_t wsz = FX_FIXED(1 + r8(r) % 64);
        fx_matrix_mode(ctx, FX_PROJECTION);
        fx_load_identity(ctx);
        if (r8(r) < 200) fx_ortho(ctx, 0, wsz, 0, wsz, -FX_ONE, FX_ONE);
        else fx_frustum(ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, FX_FIXED(100));
        fx_matrix_mode(ctx, FX_MODELVIEW);
        fx_load_identity(ctx);
        break;
    }
    case OP_CLIP_PLANE: {
        region *g = new_region(16, 0, 0, "clip plane");
        int32_t p[4];
        int k;
        if (!g) break;
        for (k = 0; k < 4; k++) p[k] = rfix(r);
        memcpy(g->data, p, sizeof p);
        make_readonly(g);
        if (trace) fprintf(stderr, "  plane: %ld %ld %ld %ld\n", (long)p[0], (long)p[1], (long)p[2], (long)p[3]);
        e = renum(r, set_clip_plane);
        fx_clip_plane(ctx, e, r8(r) < 10 ? NULL : (const fx_fixed *)(const void *)g->data);
        if (!is_in(e, set_clip_plane)) expect(FX_INVALID_ENUM, clear, "fx_clip_plane");
        break;
    }
    case OP_VERTEX_ARRAY:
    case OP_COLOR_ARRAY: {
        int vertex = op == OP_VERTEX_ARRAY;
        uint8_t size = vertex ? (uint8_t)(r8(r) < 220 ? 2 + r8(r) % 3 : r8(r))
                              : (uint8_t)(r8(r) < 240 ? 4 : r8(r));
        fx_enum type = vertex ? renum(r, set_pos_type) : renum(r, set_color_type);
        uint32_t count = r8(r) % 48;
        uint32_t esize = type == FX_SHORT ? 2u : type == FX_UNSIGNED_BYTE ? 1u : 4u;
        int32_t sstride = r8(r) < 200 ? 0 : (r8(r) < 128 ? (int32_t)(size * esize + r8(r) % 16) : rint32(r));
        uint32_t stride = sstride > 0 ? (uint32_t)sstride : 4u * esize;
        int null_ptr = r8(r) < 16, style = r8(r) % 3;
        fx_fixed scale = r8(r) < 200 ? FX_ONE / 16 : rfix(r);
        region *g = NULL;
        fx_error want;
        if (sstride == 0 && size >= 1 && size <= 4) stride = size * esize;
        if (!null_ptr && count && stride <= 4096) {
            g = new_region((size_t)(count - 1) * stride + (size > 4 ? 4u : size) * esize + 16u * esize, 0, -1,
                           vertex ? "vertex array" : "colour array");
            if (!g) break;
            if (type == FX_FIXED_TYPE && size <= 4)
                fill_fixed(r, g, count, stride, size, style, !vertex);
            else if (type == FX_SHORT) {
                uint32_t i, k;
                for (i = 0; i < count; i++)
                    for (k = 0; k < size && k < 4; k++) {
                        int16_t v = (int16_t)(style == 1 ? (int16_t)r16(r)
                                                         : (int16_t)((int32_t)(r16(r) % 1280u) - 128));
                        memcpy(g->data + (size_t)i * stride + 2u * k, &v, 2);
                    }
            }
            make_readonly(g);
        } else if (!null_ptr) {
            count = 0;
            g = new_region(16, 0, -1, "array");
            if (!g) break;
            make_readonly(g);
        }
        if (vertex) {
            if (type != FX_FIXED_TYPE && type != FX_SHORT) want = FX_INVALID_ENUM;
            else if (size < 2 || size > 4 || sstride < 0) want = FX_INVALID_VALUE;
            else want = FX_NO_ERROR;
            fx_vertex_array(ctx, size, type, sstride, count, scale, g ? g->data : NULL);
            expect(want, clear, "fx_vertex_array");
        } else {
            if (type != FX_UNSIGNED_BYTE && type != FX_FIXED_TYPE) want = FX_INVALID_ENUM;
            else if (size != 4 || sstride < 0) want = FX_INVALID_VALUE;
            else want = FX_NO_ERROR;
            fx_color_array(ctx, size, type, sstride, count, g ? g->data : NULL);
            expect(want, clear, "fx_color_array");
        }
        break;
    }
    case OP_COLOR:
        fx_color(ctx, runit(r), runit(r), runit(r), runit(r));
        break;
    case OP_LIGHTING:
        do_lighting(r, clear);
        break;
    case OP_DRAW_ARRAYS: {
        uint32_t first = r8(r) < 220 ? r8(r) % 16u : r32(r);
        uint32_t count = r8(r) < 220 ? r8(r) % 48u : r32(r);
        e = renum(r, set_mode);
        fx_draw_arrays(ctx, e, first, count);
        if (!is_in(e, set_mode)) expect(FX_INVALID_ENUM, clear, "fx_draw_arrays mode");
        else if (ctx->vertex_array.pointer == NULL) expect(FX_INVALID_VALUE, clear, "fx_draw_arrays without array");
        break;
    }
    case OP_DRAW_ELEMENTS: {
        fx_enum type = renum(r, set_index_type);
        uint32_t count = r8(r) % 64u, i;
        uint32_t isz = type == FX_UNSIGNED_SHORT ? 2u : 1u;
        region *g = new_region((size_t)count * isz, 0, 0, "indices");
        int null_idx = r8(r) < 8;
        if (!g) break;
        for (i = 0; i < count; i++) {
            uint16_t v = (uint16_t)(r8(r) < 240 ? r8(r) % 48u : r16(r));
            if (isz == 1) g->data[i] = (uint8_t)v;
            else memcpy(g->data + 2 * i, &v, 2);
        }
        make_readonly(g);
        e = renum(r, set_mode);
        fx_draw_elements(ctx, e, count, type, null_idx ? NULL : g->data);
        if (!is_in(e, set_mode) || !is_in(type, set_index_type))
            expect(FX_INVALID_ENUM, clear, "fx_draw_elements enums");
        else if (null_idx) expect(FX_INVALID_VALUE, clear, "fx_draw_elements(NULL)");
        break;
    }
    case OP_DRAW_WINDOW:
    case OP_DRAW_WINDOW2: {
        uint32_t count = r8(r) % 25u, i, k;
        int style = op == OP_DRAW_WINDOW2 ? 1 : (r8(r) < 220 ? 0 : 2);
        region *g = new_region((size_t)count * sizeof(fx_window_vertex), 0, 0, "window vertices");
        fx_window_vertex *v;
        int bad = 0;
        if (!g) break;
        v = (fx_window_vertex *)(void *)g->data;
        for (i = 0; i < count; i++) {
            v[i].x = rcoord(r, style);
            v[i].y = rcoord(r, style);
            v[i].z = style == 1 ? rfix(r) : (int32_t)((uint32_t)r8(r) * (uint32_t)FX_ONE / 255u);
            v[i].w = r8(r) < 200 ? FX_ONE : rfix(r);
            for (k = 0; k < 4; k++) v[i].rgba[k] = r8(r);
            for (k = 0; k < 4; k++) {
                v[i].tex[0][k] = k == 3 ? FX_ONE : rcoord(r, style) / 16;
                v[i].tex[1][k] = k == 3 ? (r8(r) < 200 ? FX_ONE : rfix(r)) : rfix(r);
            }
            v[i].fog = rfix(r);
            if (v[i].x < -FX_FIXED(FX_MAX_WINDOW_COORD) || v[i].x > FX_FIXED(FX_MAX_WINDOW_COORD) ||
                v[i].y < -FX_FIXED(FX_MAX_WINDOW_COORD) || v[i].y > FX_FIXED(FX_MAX_WINDOW_COORD) ||
                v[i].z < 0 || v[i].z > FX_ONE || v[i].w <= 0)
                bad = 1;
        }
        make_readonly(g);
        e = renum(r, set_mode);
        {
            int null_v = r8(r) < 6;
            fx_draw_window(ctx, e, null_v ? NULL : v, count);
            if (!is_in(e, set_mode)) expect(FX_INVALID_ENUM, clear, "fx_draw_window mode");
            else if (null_v || bad) expect(FX_INVALID_VALUE, clear, "fx_draw_window vertices");
        }
        break;
    }
    case OP_DEPTH_SORT: {
        /* in place: the triangles come out permuted, or (on error) untouched */
        uint32_t tris = r8(r) < 240 ? r8(r) % 24u : r32(r), i, j;
        size_t n = tris < 64 ? (size_t)tris * 3u : 0;
        region *gi = new_region(n * 2u, 0, 0, "depth sort indices");
        region *gk = new_region((tris < 64 ? tris : 0) * 4u, 0, 0, "depth sort keys");
        uint16_t *idx, *copy;
        int null_i = r8(r) < 6, null_k = r8(r) < 6;
        if (!gi || !gk) break;
        if (tris >= 64) {
            /* only the count check may look at this: honest memory is not possible */
            if (tris <= UINT32_MAX / 3u) break;
        }
        idx = (uint16_t *)(void *)gi->data;
        for (i = 0; i < n; i++) idx[i] = (uint16_t)(r8(r) < 240 ? r8(r) % 48u : r16(r));
        copy = (uint16_t *)malloc(n * 2u + 2u);
        memcpy(copy, idx, n * 2u);
        fx_depth_sort(ctx, null_i ? NULL : idx, tris, null_k ? NULL : (int32_t *)(void *)gk->data);
        if (ctx->error != FX_NO_ERROR && clear) {
            if (memcmp(copy, idx, n * 2u) != 0) finding("fx_depth_sort moved indices on error%s", "", 0, 0);
        } else if (clear) {
            /* a permutation of whole triangles */
            for (i = 0; i < n / 3u; i++) {
                for (j = 0; j < n / 3u; j++)
                    if (copy[3 * j] == idx[3 * i] && copy[3 * j + 1] == idx[3 * i + 1] &&
                        copy[3 * j + 2] == idx[3 * i + 2]) {
                        copy[3 * j] = copy[3 * j + 1] = copy[3 * j + 2] = 0xFFFFu;
                        break;
                    }
                if (j == n / 3u)
                    finding("fx_depth_sort lost triangle %s%ld of %ld", "", (long)i, (long)(n / 3u));
            }
        }
        if (null_i || null_k) expect(FX_INVALID_VALUE, clear, "fx_depth_sort(NULL)");
        else if (tris > UINT32_MAX / 3u) expect(FX_INVALID_VALUE, clear, "fx_depth_sort count");
        else if (ctx->vertex_array.pointer == NULL) expect(FX_INVALID_VALUE, clear, "fx_depth_sort without array");
        free(copy);
        break;
    }
    case OP_NULL_CTX: {
        /* every entry point survives a NULL context */
        static const fx_fixed m[16] = {FX_ONE, 0, 0, 0, 0, FX_ONE, 0, 0, 0, 0, FX_ONE, 0, 0, 0, 0, FX_ONE};
        fx_fixed out[16];
        fx_rect rect;
        fx_init(NULL);
        if (fx_get_error(NULL) != FX_INVALID_VALUE) finding("fx_get_error(NULL)%s", "", 0, 0);
        fx_attach(NULL, FX_COLOR_BACK, NULL); fx_draw_buffer(NULL, FX_BACK); fx_swap_buffers(NULL);
        fx_enable(NULL, FX_BLEND); fx_disable(NULL, FX_BLEND); fx_viewport(NULL, 0, 0, 1, 1);
        fx_depth_range(NULL, 0, FX_ONE); fx_scissor(NULL, 0, 0, 1, 1);
        fx_clear_color(NULL, 0, 0, 0, 0); fx_clear_depth(NULL, 0); fx_clear(NULL, FX_COLOR_BUFFER_BIT);
        fx_peel_func(NULL, FX_LESS); fx_peel_copy(NULL);
        fx_copy_depth(NULL, 0, 0, 1, 1, FX_DEPTH16, NULL);
        fx_depth_func(NULL, FX_LESS); fx_depth_mask(NULL, 1); fx_color_mask(NULL, 1, 1, 1, 1);
        fx_shade_model(NULL, FX_FLAT); fx_cull_face(NULL, FX_BACK); fx_front_face(NULL, FX_CW);
        fx_polygon_offset(NULL, 0, 0); fx_dirty_rect(NULL, &rect); fx_dirty_reset(NULL);
        fx_point_size(NULL, 0); fx_line_width(NULL, 0); fx_line_stipple(NULL, 0, 0);
        fx_force_general_spans(NULL, 1); fx_alpha_func(NULL, FX_LESS, 0);
        fx_stencil_func(NULL, FX_LESS, 0, 0); fx_stencil_func_separate(NULL, FX_BACK, FX_LESS, 0, 0);
        fx_stencil_op(NULL, FX_KEEP, FX_KEEP, FX_KEEP);
        fx_stencil_op_separate(NULL, FX_BACK, FX_KEEP, FX_KEEP, FX_KEEP);
        fx_stencil_mask(NULL, 1); fx_stencil_mask_separate(NULL, FX_BACK, 1); fx_clear_stencil(NULL, 0);
        fx_blend_func(NULL, FX_ZERO, FX_ZERO); fx_blend_func_separate(NULL, FX_ZERO, FX_ZERO, FX_ZERO, FX_ZERO);
        fx_blend_equation(NULL, FX_MIN); fx_blend_equation_separate(NULL, FX_MIN, FX_MAX);
        fx_blend_color(NULL, 0, 0, 0, 0); fx_logic_op(NULL, FX_XOR); fx_bind_texture(NULL, NULL);
        fx_tex_env(NULL, FX_TEXTURE_ENV_MODE, FX_MODULATE); fx_tex_env_color(NULL, 0, 0, 0, 0);
        fx_texcoord_array(NULL, 0, 2, FX_FIXED_TYPE, 0, 0, 0, NULL); fx_texcoord(NULL, 0, 0, 0, 0, 0);
        fx_texgen_mode(NULL, FX_TEXTURE_GEN_S, FX_OBJECT_LINEAR);
        fx_texgen_plane(NULL, FX_TEXTURE_GEN_S, FX_OBJECT_LINEAR, m);
        fx_fog_mode(NULL, FX_EXP); fx_fog_params(NULL, 0, 0, 0); fx_fog_color(NULL, 0, 0, 0, 0);
        fx_accum(NULL, FX_LOAD, 0); fx_clear_accum(NULL, 0, 0, 0, 0); fx_accum_saturate(NULL, 1);
        if (fx_frame_begin(NULL, band_arena, 1024, 1, 1) != FX_INVALID_VALUE)
            finding("fx_frame_begin(NULL)%s", "", 0, 0);
        if (fx_frame_end(NULL, NULL, NULL) != FX_INVALID_VALUE) finding("fx_frame_end(NULL)%s", "", 0, 0);
        fx_matrix_mode(NULL, FX_PROJECTION); fx_active_texture(NULL, 1); fx_load_identity(NULL);
        fx_load_matrix(NULL, m); fx_mult_matrix(NULL, m); fx_push_matrix(NULL); fx_pop_matrix(NULL);
        fx_translate(NULL, 0, 0, 0); fx_scale(NULL, 0, 0, 0); fx_rotate(NULL, 0, 0, 0, FX_ONE);
        fx_frustum(NULL, -1, 1, -1, 1, 1, 2); fx_ortho(NULL, -1, 1, -1, 1, 1, 2);
        fx_get_matrix(NULL, FX_MODELVIEW, out); fx_clip_plane(NULL, FX_CLIP_PLANE0, m);
        fx_vertex_array(NULL, 2, FX_FIXED_TYPE, 0, 0, 0, NULL); fx_color_array(NULL, 4, FX_UNSIGNED_BYTE, 0, 0, NULL);
        fx_color(NULL, 0, 0, 0, 0); fx_draw_arrays(NULL, FX_TRIANGLES, 0, 3);
        fx_draw_elements(NULL, FX_TRIANGLES, 0, FX_UNSIGNED_BYTE, m);
        fx_draw_window(NULL, FX_TRIANGLES, NULL, 0);
        fx_depth_sort(NULL, NULL, 0, NULL);
        break;
    }
    case OP_SIZE_HELPERS: {
        fx_format f = rformat(r, all_formats, N(all_formats));
        uint16_t w = r16(r), h = r16(r);
        uint8_t l = r8(r);
        uint32_t bb = fx_buffer_bytes(f, w, h), tb = fx_texture_bytes(f, w, h, l);
        uint32_t want_b = (w >= 1 && h >= 1 && w <= FX_MAX_SIZE && h <= FX_MAX_SIZE)
                              ? model_row(f, w) * h * model_planes(f) : 0;
        if (bb != want_b) finding("fx_buffer_bytes %s%ld, expected %ld", "", (long)bb, (long)want_b);
        if (tb != model_tex_bytes(f, w, h, l))
            finding("fx_texture_bytes %s%ld, expected %ld", "", (long)tb, (long)model_tex_bytes(f, w, h, l));
        break;
    }
    }
    return op;
}

/* ---- the error oracle ------------------------------------------------------------------ */
static fx_context ctx_before;

static void snapshot_buffers(void)
{
    int i;
    for (i = 0; i < nregions; i++) {
        region *g = &regions[i];
        if (g->shadow || g == W.ctx_region) continue;
        if (!g->before) g->before = (uint8_t *)malloc(g->len + 1);
        memcpy(g->before, g->data, g->len);
    }
}

static void compare_buffers(const char *what)
{
    int i;
    for (i = 0; i < nregions; i++) {
        region *g = &regions[i];
        if (g->shadow || g == W.ctx_region || !g->before) continue;
        if (memcmp(g->before, g->data, g->len) != 0)
            finding("%s set an error but wrote a buffer (region %ld)", what, (long)i, 0);
    }
}

static const char *op_name(int op)
{
    return op >= 0 && op < OP_COUNT ? op_info[op].name : "?";
}

/* Runs the stream; returns the number of ops. */
static int run_ops(rd *r, int equiv)
{
    int ops = 0;
    int n0 = nregions;
    (void)n0;
    while (r->n > 0 && ops < 4000) {
        int op = r8(r) % OP_COUNT;
        fx_error pending = W.ctx->error;
        int draws;
        if (equiv && !frame_op(op)) continue;
        draws = !equiv && drawing_op(op) && pending == FX_NO_ERROR;
        if (!equiv) {
            memcpy(&ctx_before, W.ctx, sizeof ctx_before);
            if (draws) snapshot_buffers();
        }
        if (trace) {
            fprintf(stderr, "%s (error %d, rec %d)\n", op_name(op), (int)pending, W.ctx->rec.mode);
            if (op == OP_CLIP_PLANE || op == OP_TEXGEN_PLANE) {
                const fx_fixed *m = W.ctx->modelview.m[W.ctx->modelview.top];
                int k;
                fprintf(stderr, "  modelview:");
                for (k = 0; k < 16; k++) fprintf(stderr, " %ld", (long)m[k]);
                fprintf(stderr, "\n");
            }
        }
        do_op(r, op);
        ops++;
        if (equiv) {
            W.ctx->error = FX_NO_ERROR;
            continue;
        }
        check_regions(op_name(op));
        if (pending != FX_NO_ERROR && W.ctx->error != pending && op != OP_INIT &&
            op != OP_GET_ERROR)
            finding("the pending error %s%ld was replaced by %ld", "", (long)pending, (long)W.ctx->error);
        if (pending == FX_NO_ERROR && W.ctx->error != FX_NO_ERROR &&
            W.ctx->error != FX_OUT_OF_MEMORY && W.ctx->error != FX_BAND_ABORTED &&
            op != OP_INIT && op != OP_GET_ERROR) {
            /* everything but fx_work, the draw path's scratch */
            const size_t len = offsetof(fx_context, work);
            fx_context now;
            memcpy(&now, W.ctx, sizeof now);
            now.error = FX_NO_ERROR;
            if (memcmp(&now, &ctx_before, len) != 0) {
                size_t k;
                const uint8_t *a = (const uint8_t *)&now, *b = (const uint8_t *)&ctx_before;
                for (k = 0; k < len && a[k] == b[k]; k++)
                    ;
                finding("%s set error %ld and changed the context at byte %ld", op_name(op),
                        (long)W.ctx->error, (long)k);
            }
            if (draws) compare_buffers(op_name(op));
        }
        /* drain the error most of the time so the exact-code checks see a clear flag */
        if (r8(r) < 200) (void)fx_get_error(W.ctx);
    }
    return ops;
}

static void world_init(void)
{
    memset(&W, 0, sizeof W);
    W.ctx_region = new_region(sizeof(fx_context), 0, 0x77, "context");
    W.ctx = (fx_context *)(void *)W.ctx_region->data;
    fx_init(W.ctx);
    W.band_abort_at = -1;
}

/* A world with a full-size colour buffer (and sometimes more) attached, so most draws
 * reach the rasterizer. */
#ifndef FUZZ_EQUIV
static void world_default_buffers(rd *r)
{
    uint8_t s = r8(r);
    fx_format cf = color_formats[s & 3];
    uint16_t w = (uint16_t)(1 + r8(r) % 40), h = (uint16_t)(1 + r8(r) % 40);
    static const fx_format extra[] = {FX_DEPTH16, FX_DEPTH24, FX_STENCIL1, FX_STENCIL8,
                                      (fx_format)(FX_STENCIL1 + 2), FX_ACCUM16};
    static const fx_enum slot[] = {FX_DEPTH, FX_DEPTH, FX_STENCIL, FX_STENCIL, FX_STENCIL, FX_ACCUM};
    size_t k;
    if (s >= 224) return;   /* start with nothing attached */
    for (k = 0; k < 2 + N(extra); k++) {
        fx_format f = k < 2 ? cf : extra[k - 2];
        uint32_t row = model_row(f, w), planes = model_planes(f);
        uint32_t pad = (r8(r) & 1) ? model_align(f) * (1u + r8(r) % 3u) : 0;
        fx_buffer b;
        region *g;
        if (k >= 2 && !(r8(r) & 1)) continue;
        g = new_region((size_t)(row + pad) * h * planes, 0, -1, "colour/depth buffer");
        if (!g) return;
        b.data = g->data;
        b.width = w;
        b.height = h;
        b.stride = row + pad;
        b.format = f;
        set_layout(g, b.stride, row, h * planes,
                   (f >= FX_STENCIL1 && f <= FX_STENCIL8 && (w & 7u)) ? (uint8_t)(0xFFu << (w & 7u)) : 0);
        fx_attach(W.ctx, k == 0 ? FX_COLOR_BACK : k == 1 ? FX_COLOR_FRONT : slot[k - 2], &b);
        if (W.ctx->error != FX_NO_ERROR) finding("default attach failed %s%ld", "", (long)W.ctx->error, 0);
        if (W.nbufs < MAX_BUFS) W.bufs[W.nbufs++] = b;
    }
    fx_viewport(W.ctx, 0, 0, w, h);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rd r;
    r.p = data;
    r.n = size;
    trace = getenv("FUZZ_TRACE") != NULL;
    if (!band_arena) band_arena = (uint8_t *)malloc(1u << 16);
    prng = (uint32_t)size * 2654435761u;
    world_init();
    world_default_buffers(&r);
    run_ops(&r, 0);
    /* a frame left open is finished, as a caller must before reusing the memory */
    if (W.ctx->rec.mode == 1) {
        W.band_abort_at = -1;
        fx_frame_end(W.ctx, band_cb, &W);
    }
    check_regions("the end");
    free_regions();
    return 0;
}
#else
/* ---- fuzz_equiv ---------------------------------------------------------------------------- */
typedef struct frame_set {
    fx_format cf;
    uint16_t w, h;
    int depth_bits, stencil_planes, accum;
    uint16_t band_rows, band_extra;
} frame_set;

/* Frame images of the band run, filled by band_copy. */
static uint8_t *frame_img[4];
static size_t frame_len[4];
static frame_set FS;
static fx_buffer band_buf[4];   /* colour, depth, stencil, accum */

static int band_copy(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    int k;
    (void)user;
    (void)ctx;
    for (k = 0; k < 4; k++) {
        const fx_buffer *b = &band_buf[k];
        uint32_t planes, p, y, row;
        if (!b->data) continue;
        planes = model_planes(b->format);
        row = model_row(b->format, b->width);
        for (p = 0; p < planes; p++)
            for (y = 0; y < rows; y++)
                memcpy(frame_img[k] + ((size_t)p * FS.h + first_row + y) * row,
                       (const uint8_t *)b->data + ((size_t)p * b->height + y) * b->stride, row);
    }
    return 0;
}

static void attach_set(rd *r, int band, fx_buffer out[4])
{
    uint16_t h = band ? (uint16_t)(FS.band_rows + FS.band_extra) : FS.h;
    fx_format f[4];
    static const fx_enum slots[4] = {FX_COLOR_BACK, FX_DEPTH, FX_STENCIL, FX_ACCUM};
    int k;
    (void)r;
    f[0] = FS.cf;
    f[1] = FS.depth_bits == 16 ? FX_DEPTH16 : FS.depth_bits == 24 ? FX_DEPTH24 : FX_FORMAT_NONE;
    f[2] = FS.stencil_planes ? (fx_format)(FX_STENCIL1 + FS.stencil_planes - 1) : FX_FORMAT_NONE;
    f[3] = FS.accum ? FX_ACCUM16 : FX_FORMAT_NONE;
    for (k = 0; k < 4; k++) {
        uint32_t row, planes;
        region *g;
        memset(&out[k], 0, sizeof out[k]);
        if (f[k] == FX_FORMAT_NONE) continue;
        row = model_row(f[k], FS.w);
        planes = model_planes(f[k]);
        g = new_region((size_t)row * h * planes, 0, 0, "equiv buffer");
        if (!g) return;
        out[k].data = g->data;
        out[k].width = FS.w;
        out[k].height = h;
        out[k].stride = row;
        out[k].format = f[k];
        fx_attach(W.ctx, slots[k], &out[k]);
    }
    fx_viewport(W.ctx, 0, 0, FS.w, FS.h);
    fx_scissor(W.ctx, 0, 0, FS.w, FS.h);
    if (W.ctx->error != FX_NO_ERROR) finding("equiv setup failed %s%ld", "", (long)W.ctx->error, 0);
}

/* Frame-sized copies of the buffers of an immediate-mode run. */
static void grab(const fx_buffer bufs[4], uint8_t *img[4])
{
    int k;
    for (k = 0; k < 4; k++) {
        size_t len;
        if (!bufs[k].data) {
            img[k] = NULL;
            continue;
        }
        len = (size_t)bufs[k].stride * bufs[k].height * model_planes(bufs[k].format);
        img[k] = (uint8_t *)malloc(len);
        memcpy(img[k], bufs[k].data, len);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rd r0, r;
    uint8_t *imm[4], *gen[4];
    fx_buffer bufs[4];
    static const char *names[4] = {"colour", "depth", "stencil", "accum"};
    int k, oom;
    if (size < 8) return 0;
    trace = getenv("FUZZ_TRACE") != NULL;
    r0.p = data;
    r0.n = size;
    FS.cf = color_formats[r8(&r0) & 3];
    FS.w = (uint16_t)(1 + r8(&r0) % 40);
    FS.h = (uint16_t)(1 + r8(&r0) % 40);
    FS.depth_bits = (int[]){0, 16, 24}[r8(&r0) % 3];
    FS.stencil_planes = r8(&r0) % 9;
    FS.accum = r8(&r0) & 1;
    FS.band_rows = (uint16_t)(1 + r8(&r0) % FS.h);
    FS.band_extra = (uint16_t)(r8(&r0) % 3);
    if (!band_arena) band_arena = (uint8_t *)malloc((size_t)16 << 20);

    /* A: immediate mode.  B: immediate mode, general spans only. */
    for (k = 0; k < 2; k++) {
        prng = 12345;
        world_init();
        attach_set(&r0, 0, bufs);
        if (k == 1) fx_force_general_spans(W.ctx, 1);
        fx_clear(W.ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                            FX_ACCUM_BUFFER_BIT);
        r = r0;
        run_ops(&r, 1);
        grab(bufs, k == 0 ? imm : gen);
        free_regions();
    }
    /* C: one band-mode frame */
    prng = 12345;
    world_init();
    attach_set(&r0, 1, band_buf);
    for (k = 0; k < 4; k++) {
        frame_len[k] = band_buf[k].data ? (size_t)model_row(band_buf[k].format, FS.w) * FS.h *
                                              model_planes(band_buf[k].format) : 0;
        frame_img[k] = frame_len[k] ? (uint8_t *)calloc(frame_len[k], 1) : NULL;
    }
    if (fx_frame_begin(W.ctx, band_arena, (uint32_t)16 << 20, FS.h, FS.band_rows) != FX_NO_ERROR)
        finding("fx_frame_begin failed %s", "", 0, 0);
    fx_clear(W.ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                        FX_ACCUM_BUFFER_BIT);
    r = r0;
    run_ops(&r, 1);
    W.copy_bands = 1;
    W.frame_height = FS.h;
    W.band_rows = FS.band_rows;
    W.band_abort_at = -1;
    oom = fx_frame_end(W.ctx, band_cb, &W) == FX_OUT_OF_MEMORY;
    for (k = 0; k < 4; k++) {
        size_t len = frame_len[k];
        if (!imm[k]) continue;
        if (memcmp(imm[k], gen[k], len) != 0) {
            size_t at = 0;
            while (imm[k][at] == gen[k][at]) at++;
            finding("general spans differ from the specialised ones in the %s buffer at byte %ld (%ld)",
                    names[k], (long)at, (long)len);
        }
        if (!oom && memcmp(imm[k], frame_img[k], len) != 0) {
            size_t at = 0;
            while (imm[k][at] == frame_img[k][at]) at++;
            finding("band mode differs from a whole frame in the %s buffer at byte %ld (%ld)",
                    names[k], (long)at, (long)len);
        }
    }
    for (k = 0; k < 4; k++) {
        free(imm[k]);
        free(gen[k]);
        free(frame_img[k]);
        frame_img[k] = NULL;
    }
    check_regions("the end");
    free_regions();
    return 0;
}
#endif
