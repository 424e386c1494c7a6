/* Internal interfaces between the pipeline stages.  Not installed. */
#ifndef FX_INTERNAL_H
#define FX_INTERNAL_H

#include "fixel.h"

/* fx_state.enables bits */
#define FX_EN_DEPTH_TEST 0x0001u
#define FX_EN_SCISSOR 0x0002u
#define FX_EN_CULL 0x0004u
#define FX_EN_OFFSET_FILL 0x0008u
#define FX_EN_ALPHA_TEST 0x0010u
#define FX_EN_STENCIL_TEST 0x0020u
#define FX_EN_BLEND 0x0040u
#define FX_EN_LOGIC_OP 0x0080u
#define FX_EN_FOG 0x0100u
#define FX_EN_LINE_STIPPLE 0x0200u
#define FX_EN_PEEL_TEST 0x0400u

/* Depth is carried through the pipeline in units of the 24-bit depth LSB with
 * FX_Z_FRAC fraction bits: window z 1.0 is (2^24 - 1) << FX_Z_FRAC, below 2^30, so a
 * polygon-offset plane reaching half the range beyond [0, 1] still fits in int32. */
#define FX_Z_FRAC 6
#define FX_Z_MAX ((int32_t)((((int32_t)1 << 24) - 1) << FX_Z_FRAC))

/* The largest value of a 16- and of a 24-bit depth buffer, depth texel or comparison
 * reference (the 24-bit mask of an FX_DEPTH24 word). */
#define FX_DEPTH16_MAX 0xFFFFu
#define FX_DEPTH24_MAX 0xFFFFFFu

/* Colour attributes carry 16 fraction bits: 1.0 is 255 << 16. */
#define FX_C_FRAC 16
#define FX_C_MAX ((int32_t)255 << FX_C_FRAC)


/* Records err if no error is pending (GL keeps the first). */
void fx_set_error(fx_context *ctx, fx_error err);

/* A call of a feature this build leaves out (FX_CFG_*): FX_INVALID_OPERATION. */
void fx_not_built(fx_context *ctx);

/* The component type of an attribute array (fx_array.type; vertex.c, texcoord.c,
 * light.c), none while the array is off. */
#define FX_ARRAY_NONE 0
#define FX_ARRAY_FIXED 1
#define FX_ARRAY_SHORT 2
#define FX_ARRAY_UBYTE 3
#define FX_ARRAY_BYTE 4

/* 1 if a colour buffer to draw into is attached, else sets FX_INVALID_OPERATION. */
int fx_have_target(fx_context *ctx);

/* Band geometry (band.c): rows of the whole frame, and the window rows [y0, y1) the
 * attached buffers hold now (all of them outside band mode). */
int32_t fx_frame_rows(const fx_context *ctx, const fx_buffer *b);
void fx_band_window_rows(const fx_context *ctx, const fx_buffer *b, int32_t *y0, int32_t *y1);

/* The part of buffer b a clear or accumulation operation covers: the buffer's window
 * rows cut by the scissor, as memory rows/columns of b; 0 if empty. */
int fx_window_box(const fx_context *ctx, const fx_buffer *b, fx_rect *box);

/* Band mode (band.c): recording calls.  fx_record_op returns 1 when the call was
 * recorded (the caller then does nothing else). */
#define FX_REC_OFF 0
#define FX_REC_RECORDING 1
#define FX_REC_REPLAYING 2
int fx_record_op(fx_context *ctx, uint8_t type, uint32_t arg, fx_fixed value);
/* The record types, one list (points and lines and the peel copy once took the same
 * number, and a band replayed a peel copy as a point): */
#define FX_REC_STATE 1
#define FX_REC_CLEAR 2
#define FX_REC_ACCUM 3
#define FX_REC_TRI 4
#define FX_REC_PRIM 5
#define FX_REC_PEEL_COPY 6

/* Grows a dirty box by memory columns [x0, x1) and rows [row0, row1). */
void fx_dirty_add(fx_rect *dirty, int32_t x0, int32_t row0, int32_t x1, int32_t row1);

/* The colour buffer drawing goes to, or NULL. */
const fx_buffer *fx_draw_target(const fx_context *ctx);

/* ---- buffers (buffer.c) ---- */
uint32_t fx_stencil_planes(fx_format format);   /* 0 if not a stencil format */
int fx_buffer_valid(const fx_buffer *b);
int fx_is_color_format(fx_format f);
uint8_t fx_unit_to_u8(fx_fixed v);               /* round(clamp(v) * 255) */
int32_t fx_func_index(fx_enum func);             /* FX_NEVER..FX_ALWAYS -> 0..7, else -1 */

/* ---- rasterizer (raster.c, span.c) ---- */


/* ---- fragment stages (alpha.c, stencil.c, blend.c) ---- */


void fx_stencil_prepare(const fx_context *ctx, fx_stencil_draw *out);
void fx_stencil_clear(const fx_context *ctx, const fx_rect *box);
void fx_accum_clear(const fx_context *ctx, const fx_rect *box);
void fx_blend(const fx_state *st, const uint8_t s[4], const uint8_t d[4], uint8_t out[4]);

/* ---- texturing (texture.c, texenv.c, fog.c) ---- */
/* Texture base formats (GL 1.5 table 3.22's columns). */
#define FX_BASE_ALPHA 0
#define FX_BASE_LUMINANCE 1
#define FX_BASE_LUMINANCE_ALPHA 2
#define FX_BASE_RGB 3
#define FX_BASE_RGBA 4
#define FX_BASE_INTENSITY 5

/* Colours inside the texture environment are 8.8: 1.0 is 255 << 8. */
#define FX_C88_ONE ((uint32_t)255 << 8)

int fx_texture_complete(const fx_texture *t);
/* 0 if texels are not aligned as the format's texel fetch reads them (depth formats:
 * their 16- or 32-bit word; without FX_CFG_DEPTH_TEXTURE every format is bytes). */
#if FX_CFG_DEPTH_TEXTURE
int fx_texel_aligned(fx_format f, const void *texels);
#else
#define fx_texel_aligned(f, texels) 1
#endif
uint8_t fx_texture_base(const fx_texture *t);
/* Samples t at u, v (texels of level 0, FX_UV_FRAC bits) with level of detail lod
 * (FX_LOD_FRAC bits) by its filters and wraps; out in 8.8.  ref: a compared depth
 * texture's reference (fx_depth_ref), read by no other. */
void fx_texture_sample(const fx_texture *t, int32_t u, int32_t v, int32_t lod, uint32_t ref,
                       uint32_t out[4]);
/* fx_texture.depth_mode */
#define FX_DEPTH_MODE_LUMINANCE 0
#define FX_DEPTH_MODE_ALPHA 2
/* A compared depth texture's reference for unit `unit` at pixel (x, y) of triangle t:
 * r / q at the pixel's centre, corrected for perspective, clamped to [0, 1] and scaled
 * to [0, max], rounded. */
uint32_t fx_depth_ref(const fx_tri *t, uint32_t unit, int32_t x, int32_t y, uint32_t max);

/* What a texture environment reads: the texel of each unit, the primary colour and the
 * result of the previous unit (which the environment replaces), all 8.8. */
typedef struct fx_env_inputs {
    uint32_t texel[FX_TEXTURE_UNITS][4];
    uint32_t primary[4];
    uint32_t previous[4];
} fx_env_inputs;

void fx_texenv_apply(const struct fx_texunit *u, uint32_t unit, uint8_t base, fx_env_inputs *in);
/* Fog factor f (0.16) for eye distance c (S15.16); fx_fog_apply below. */
int32_t fx_fog_factor(const fx_state *st, int32_t c);
void fx_logic(uint8_t op, const uint8_t s[4], const uint8_t d[4], uint8_t out[4]);

/* Private encodings of enums in fx_state, fx_texture and fx_context (the values the
 * setters store): blend factors as FX_ZERO 0, FX_FACTOR_ONE 1 .. FX_SRC_ALPHA_SATURATE
 * 14 (blend.c); blend equations from FX_FUNC_ADD; environment modes and combine
 * functions (texenv.c); wraps and filters (texture.c); stencil operations (stencil.c);
 * matrix modes (matrix.c). */
#define FX_BLEND_FACTOR(f) ((uint8_t)((f) - FX_FACTOR_ONE + 1))
#define FX_BLEND_EQ_ADD 0
enum { FX_ENV_REPLACE, FX_ENV_MODULATE, FX_ENV_DECAL, FX_ENV_BLEND, FX_ENV_ADD, FX_ENV_COMBINE };
#define FX_WRAP_REPEAT 0
#define FX_WRAP_CLAMP_TO_EDGE 1
#define FX_WRAP_MIRRORED_REPEAT 2
/* filters in FX_NEAREST .. FX_LINEAR_MIPMAP_LINEAR order */
enum { FX_FILTER_NEAREST, FX_FILTER_LINEAR, FX_FILTER_NEAREST_MIPMAP_NEAREST,
       FX_FILTER_LINEAR_MIPMAP_NEAREST, FX_FILTER_NEAREST_MIPMAP_LINEAR,
       FX_FILTER_LINEAR_MIPMAP_LINEAR };
enum {
    FX_COMB_REPLACE, FX_COMB_MODULATE, FX_COMB_ADD, FX_COMB_ADD_SIGNED, FX_COMB_INTERPOLATE,
    FX_COMB_SUBTRACT, FX_COMB_DOT3_RGB, FX_COMB_DOT3_RGBA
};
enum {
    FX_SOP_KEEP, FX_SOP_ZERO, FX_SOP_REPLACE, FX_SOP_INCR, FX_SOP_DECR, FX_SOP_INVERT,
    FX_SOP_INCR_WRAP, FX_SOP_DECR_WRAP
};
/* combiner sources: the unit's own texture, then TEXTURE0 .. PREVIOUS in GL's order */
enum { FX_CSRC_TEXTURE, FX_CSRC_TEXTURE0, FX_CSRC_TEXTURE1, FX_CSRC_CONSTANT, FX_CSRC_PRIMARY,
       FX_CSRC_PREVIOUS };
enum { FX_COPND_COLOR, FX_COPND_ONE_MINUS_COLOR, FX_COPND_ALPHA, FX_COPND_ONE_MINUS_ALPHA };
enum { FX_MMODE_MODELVIEW, FX_MMODE_PROJECTION, FX_MMODE_TEXTURE };
/* Comparison functions (fx_func_index, fx_compare); FX_CMP_RUNTIME: not a constant. */
#define FX_CMP_LESS 1u
#define FX_CMP_LEQUAL 3u
#define FX_CMP_RUNTIME 8u

/* Writes one run with the span the draw chose.  Every span's contract: every pixel of
 * the run lies inside the raster's clip rectangle, which lies inside every attached
 * buffer; it steps each value by its d after each pixel; it honours every piece of
 * fragment state the raster's key says it handles.  The general span handles all. */
void fx_span(const fx_raster *r, const fx_frag_run *run);


/* Prepares r for the context's current state.  with_viewport: intersect the clip
 * rectangle with the viewport (transformed geometry); window-coordinate draws are not.
 * Returns 0 (with an error set) when there is no colour buffer to draw into. */
int fx_raster_begin(fx_context *ctx, fx_raster *r, int with_viewport);

/* Band mode: appends a state record unless the last one holds the current state;
 * 0 when the arena is full (FX_OUT_OF_MEMORY set). */
int fx_record_state(fx_context *ctx);
/* Appends a triangle for replay. */
void fx_record_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2);

/* Band mode: appends a point (b NULL) or the line a -> b with its stipple counter at a. */
void fx_record_prim(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple);

/* Points and lines (prim.c, FX_CFG_LINES; the rules: fixel.h, fx_draw_arrays).  The line
 * a -> b (flat colour from b) from stipple counter `stipple`: returns the counter after
 * its width-1 fragments, counted whether or not the clip rectangle keeps them, so a
 * strip's counter is the same in every band.  fx_line_columns: that count alone (the
 * line set up, nothing drawn), FX_NO_LINE when a and b snap to one point. */
#define FX_NO_LINE (-1)
uint32_t fx_raster_line(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple);
int32_t fx_line_columns(const fx_raster *r, const fx_vtx *a, const fx_vtx *b);
void fx_raster_point(const fx_raster *r, const fx_vtx *v);

/* raster.c's texel helpers, shared with prim.c: texel coordinate of unit u at a vertex
 * (s / q times the size, FX_UV_FRAC bits); a run's starting texel coordinate reduced by
 * the wrap; the level of detail from the texel coordinates at a point and one pixel
 * right and up of it. */
int64_t fx_vertex_texel(const fx_vtx *v, uint32_t u, uint32_t axis, uint16_t size);
int32_t fx_run_texcoord(int64_t u, uint8_t wrap, uint16_t size);
int32_t fx_lod(int64_t u, int64_t v, int64_t ux, int64_t vx, int64_t uy, int64_t vy);

/* Culls, offsets, sets up and fills one triangle.  The vertices are in submission
 * order (the last one provokes flat colour). */
void fx_raster_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2);

/* draw.c: where a draw's triangles, lines and points leave the geometry stages (clip.c,
 * and vertex.c for window-coordinate draws): recorded while a frame is being recorded,
 * else rasterised.  The one place band mode takes geometry; band.c's replay rasterises
 * it.  fx_submit_line returns the stipple counter after the line, as fx_raster_line. */
void fx_submit_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2);
uint32_t fx_submit_line(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple);
void fx_submit_point(const fx_raster *r, const fx_vtx *v);

/* The value a clear to z24 (24-bit scale) stores in a `bits`-bit depth buffer: the same
 * rounding a fragment at that depth gets, so EQUAL after a clear works. */
uint32_t fx_depth_clear_value(uint8_t bits, uint32_t z24);

/* The peel test of a draw onto r (peel_test, peel, peel_func): on while FX_DEPTH_PEEL_TEST
 * and the depth test are and a peel buffer is attached; 0 (the draw is refused) when
 * its format is not the depth buffer's. */
#if FX_CFG_DEPTH_TEXTURE
int fx_peel_prepare(const fx_context *ctx, fx_raster *r);
#else
#define fx_peel_prepare(ctx, r) 1
#endif

/* Converts FX_Z units (24-bit scale) to the units of a depth buffer of `bits` bits,
 * still with FX_Z_FRAC fraction bits: z * (2^bits - 1) / (2^24 - 1). */
int32_t fx_depth_units(uint8_t bits, int32_t z);

/* GL comparison 0..7 = NEVER LESS EQUAL LEQUAL GREATER NOTEQUAL GEQUAL ALWAYS of a to b.
 * GL's encoding is a set of outcomes: bit 0 passes a < b, bit 1 a == b, bit 2 a > b, so
 * the test is one shift of the function by the outcome, with no branch on the function. */
static inline int fx_compare(uint8_t func, uint32_t a, uint32_t b)
{
    uint32_t outcome;
#if defined(__GNUC__)
    /* a function known at compile time (an instance of a span template): one comparison */
    if (__builtin_constant_p(func))
        return ((func & 1u) && a < b) || ((func & 2u) && a == b) || ((func & 4u) && a > b);
#endif
    outcome = (uint32_t)(a >= b) + (uint32_t)(a > b);
    return (int)(((uint32_t)func >> outcome) & 1u);
}

/* Span templates are specialised by inlining them with constant arguments; GCC and
 * Clang inline on request only.  Elsewhere it is a plain inline (slower, same bytes). */
#if defined(__GNUC__)
#define FX_ALWAYS_INLINE inline __attribute__((always_inline))
#define FX_NOINLINE __attribute__((noinline))
#else
#define FX_ALWAYS_INLINE inline
#define FX_NOINLINE
#endif
/* A call made per state change, not per vertex or pixel (the matrix set-ups): GCC
 * optimises it for size whatever the build, which keeps the speed profile's flash for
 * the spans (docs/embedded.md). */
#if defined(__GNUC__)
#define FX_COLD __attribute__((cold))
#else
#define FX_COLD
#endif
/* Forced inline where the build optimises for speed, the compiler's choice at -Os (one
 * copy: the size profile's flash). */
#if defined(__OPTIMIZE_SIZE__)
#define FX_SPEED_INLINE inline
#else
#define FX_SPEED_INLINE FX_ALWAYS_INLINE
#endif

/* The host's speed paths: in the builds with every fast span (FX_CFG_FAST_SPANS 2),
 * except at -Os, so in neither Cortex-M4 profile.  There the fragment stages' helpers
 * are forced inline (FX_HOST_ALWAYS_INLINE) and their loops instantiated per colour
 * format; elsewhere they are left to the compiler, as the flash profiles had them. */
#if FX_CFG_FAST_SPANS >= 2 && !defined(__OPTIMIZE_SIZE__)
#define FX_HOST_SPEED 1
#define FX_HOST_ALWAYS_INLINE FX_ALWAYS_INLINE
#else
#define FX_HOST_SPEED 0
#define FX_HOST_ALWAYS_INLINE   /* the compiler's choice, as without the macro */
#endif
/* Before a loop over the 4 channels: unrolled in the host's speed builds, where the
 * channel arrays then live in registers (GCC keeps them on the stack otherwise). */
#if FX_HOST_SPEED && defined(__GNUC__)
#define FX_UNROLL4 _Pragma("GCC unroll 4")
#else
#define FX_UNROLL4
#endif

/* Floor shift of signed values (floor division by 2^n).  C99 leaves >> of a negative
 * value implementation-defined; GCC and Clang define it as the arithmetic shift, which
 * is the floor, so there it is one instruction; elsewhere the portable form. */
#if defined(__GNUC__)
static inline int64_t fx_shr64(int64_t v, unsigned n) { return v >> n; }
static inline int32_t fx_shr32(int32_t v, unsigned n) { return v >> n; }
#else
static inline int64_t fx_shr64(int64_t v, unsigned n)
{
    return v >= 0 ? (v >> n) : -(int64_t)(((uint64_t)(-(v + 1)) >> n) + 1u);
}

static inline int32_t fx_shr32(int32_t v, unsigned n)
{
    return v >= 0 ? (v >> n) : -(int32_t)(((uint32_t)(-(v + 1)) >> n) + 1u);
}
#endif

static inline int32_t fx_clamp32(int32_t v, int32_t lo, int32_t hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static inline int32_t fx_clamp64(int64_t v, int32_t lo, int32_t hi)
{
    return v < lo ? lo : (v > hi ? hi : (int32_t)v);
}

/* S15.16 multiply, rounded to nearest, saturated to the int32 range. */
static inline fx_fixed fx_mul(fx_fixed a, fx_fixed b)
{
    int64_t p = fx_shr64((int64_t)a * b + 32768, 16);
    if (p > INT32_MAX) return INT32_MAX;
    if (p < INT32_MIN) return INT32_MIN;
    return (fx_fixed)p;
}

/* C = f C + (1 - f) Cfog on RGB 8.8 for the fog factor f (0.16).  f comes from a run's
 * linear steps, which may overshoot [0, 1] by a few 2^-16 at a run's end: held to it, so
 * 65536 - g never wraps.  fx_fog_apply is this, inline in the host's speed builds and
 * one out-of-line copy (fog.c) in the others. */
static FX_ALWAYS_INLINE void fx_fog_blend(const fx_state *st, int32_t f, uint32_t rgb[3])
{
    uint32_t k, g = (uint32_t)fx_clamp32(f, 0, (int32_t)1 << 16);
    FX_UNROLL4
    for (k = 0; k < 3; k++)
        rgb[k] = (rgb[k] * g + ((uint32_t)st->fog_color[k] << 8) * (65536u - g) + 32768u) >> 16;
}
#if FX_HOST_SPEED
#define fx_fog_apply fx_fog_blend
#else
void fx_fog_apply(const fx_state *st, int32_t f, uint32_t rgb[3]);
#endif

/* ---- lighting (light.c) ---------------------------------------------------------- */
/* Vectors of the lighting stage (unit vectors, eye normals) carry FX_LV_FRAC fraction
 * bits: 2^-24 resolution, and room for normals up to 128 long in int32. */
#define FX_LV_FRAC 24
/* fx_texgen.mode of a sphere-mapped coordinate */
#define FX_TEXGEN_SPHERE 2

#if FX_CFG_LIGHTING
void fx_light_init(fx_context *ctx);
/* Sets a lighting capability; 0 if cap is none. */
int fx_light_enable(fx_context *ctx, fx_enum cap, int on);
/* Prepares ctx->light_work for an array draw: whether it lights and needs normals, the
 * normal matrix, the lights' unit vectors. */
void fx_light_begin(fx_context *ctx);
/* Elements the normal array can supply (UINT32_MAX without one). */
uint32_t fx_light_array_count(const fx_context *ctx);
/* The eye normal of array element `element` (FX_LV_FRAC bits), after fx_light_begin. */
void fx_eye_normal(const fx_context *ctx, uint32_t element, int32_t out[3]);
/* Lights the triangle's corners from ctx->light_work.eye and .normal: their colours
 * (COLOR_MATERIAL's source) are replaced by the lit ones, of the back material when
 * two-sided lighting finds the triangle facing back. */
void fx_light_triangle(const fx_context *ctx, fx_clip_vertex tri[3]);
/* v (components below 2^62, any scale) as a unit vector with FX_LV_FRAC bits; zero
 * stays zero. */
void fx_unit_vector(const int64_t v[3], int32_t out[3]);
/* x^e, x >= 0 with FX_LV_FRAC bits, e in [0, 128] S15.16; result FX_LV_FRAC bits,
 * saturated to INT32_MAX. */
int32_t fx_light_pow(int32_t x, fx_fixed e);
#else
static inline void fx_light_init(fx_context *ctx) { (void)ctx; }
static inline int fx_light_enable(fx_context *ctx, fx_enum cap, int on)
{
    (void)ctx; (void)cap; (void)on;
    return 0;
}
static inline void fx_light_begin(fx_context *ctx)
{
    ctx->light_work.lighting = 0;
    ctx->light_work.normals = 0;
}
static inline uint32_t fx_light_array_count(const fx_context *ctx)
{
    (void)ctx;
    return UINT32_MAX;
}
/* never called: the draw needs no normals */
static inline void fx_eye_normal(const fx_context *ctx, uint32_t element, int32_t out[3])
{
    (void)ctx; (void)element; (void)out;
}
static inline void fx_light_triangle(const fx_context *ctx, fx_clip_vertex tri[3])
{
    (void)ctx; (void)tri;
}
#endif

/* ---- vertex stage: matrix.c, vertex.c, clip.c --------------------------------------- */

/* v saturated to the int32 range. */
static inline int32_t fx_sat32(int64_t v)
{
    if (v > INT32_MAX) return INT32_MAX;
    if (v < INT32_MIN) return INT32_MIN;
    return (int32_t)v;
}

/* num / den rounded to nearest, halves away from zero (symmetric, so mirrored geometry
 * rounds alike).  den != 0; |num| + |den| / 2 must fit in int64. */
static inline int64_t fx_div_round64(int64_t num, int64_t den)
{
    if (den < 0) {
        num = -num;
        den = -den;
    }
    if (num >= 0) return (num + den / 2) / den;
    return -((-num + den / 2) / den);
}

/* out = m * v: column-major S15.16 matrix times S15.16 column vector, each component an
 * exact int64 sum of four products, rounded once and saturated. */
void fx_mat_transform(const fx_fixed m[16], const fx_fixed v[4], fx_fixed out[4]);

/* a[0] b[0] + a[s] b[1] + a[2s] b[2] + a[3s] b[3] in S15.16, rounded once and saturated;
 * each product's high and low halves are summed apart, so no input overflows. */
fx_fixed fx_dot4(const fx_fixed *a, uint32_t stride, const fx_fixed b[4]);

/* The inverse of an affine matrix [A t; 0 1] with |A| entries up to 64; 0 if the matrix
 * is not affine, out of that range or singular. */
int fx_mat_affine_inverse(const fx_fixed m[16], fx_fixed inv[16]);

/* floor(sqrt(n)), bit by bit (matrix.c; also light.c). */
uint32_t fx_isqrt64(uint64_t n);

/* Sine and cosine of any S15.16 angle in degrees, S1.30 (within 1e-10). */
void fx_sin_cos(fx_fixed degrees, int32_t *s, int32_t *c);

/* Plane p (row vector) times m: how GL moves a plane given in object coordinates into
 * eye space (with m the inverse modelview). */
void fx_plane_transform(const fx_fixed p[4], const fx_fixed m[16], fx_fixed out[4]);

/* s, t, r, q of texture unit u for array element `element` with object and eye
 * positions and eye normal (read by sphere maps only) as given: array or current
 * coordinates, texgen, texture matrix. */
void fx_vertex_texcoord(const fx_context *ctx, uint32_t u, uint32_t element,
                        const fx_fixed object[4], const fx_fixed eye[4],
                        const int32_t normal[3], int32_t out[4]);


/* A window coordinate (FX_VTX_FRAC bits) snapped to the coverage grid (1/256 pixel),
 * rounded to nearest. */
static inline int32_t fx_vtx_snap(int32_t v)
{
    const unsigned shift = FX_VTX_FRAC - FX_SUBPIXEL_BITS;
    return fx_shr32(v + (1 << (shift - 1)), shift);
}

/* Window x, y the clipper can produce, in pixels: the guard band.  fx_draw_window stays
 * within FX_MAX_WINDOW_COORD, which is smaller. */
#define FX_VTX_XY_MAX_PIXELS FX_GUARD_PIXELS


/* The viewport and depth range of a draw, bounded to the documented limits. */
typedef struct fx_viewmap {
    int32_t x0, y0;             /* viewport origin in 1/256 pixel */
    int32_t w, h;               /* viewport size in pixels, 0..FX_MAX_VIEWPORT */
    fx_fixed depth_near, depth_far;     /* 0..FX_ONE */
    uint8_t user_planes;                /* bit k: user clip plane k is enabled */
} fx_viewmap;

void fx_viewmap_init(fx_viewmap *map, const fx_state *state);

/* Clips triangle tri against every plane (Sutherland-Hodgman, intersections always
 * interpolated from the inside vertex, so a shared edge gets bit-identical vertices).
 * Writes the polygon, in tri's winding, to poly and returns its vertex count (0 when
 * fewer than 3 remain); scratch is working memory. */
uint8_t fx_clip_polygon(const fx_clip_vertex tri[3], fx_bary poly[FX_CLIP_MAX_VERTS],
                        fx_bary scratch[FX_CLIP_MAX_VERTS], const fx_viewmap *map);

/* Maps polygon vertex b of tri to window coordinates; flat != 0 gives it tri[2]'s colour
 * (the provoking vertex of the original triangle). */
void fx_clip_to_window(const fx_viewmap *map, const fx_clip_vertex tri[3], const fx_bary *b,
                       int flat, fx_vtx *out);

/* Clips triangle tri, maps it to window coordinates and rasterizes it with r as a fan
 * (flat colour from tri[2] when r is not smooth). */
void fx_clip_triangle(const fx_raster *r, const fx_viewmap *map, const fx_clip_vertex tri[3]);

/* Perspective divided per pixel: a run's colours and texel coordinates a come as
 * a q >> FX_PERSP_SHIFT with q = w_min / w in (2^25, 2^30] (0.30, w ratios below 32;
 * the spans hold q to FX_PERSP_Q_MIN, which only centres off the triangle reach), so
 * a = (a q >> FX_PERSP_SHIFT) * r >> FX_PERSP_SHIFT with r = 2^56 / q < 2^31 (relative
 * error below 2^-24, r >= 2^25 being an integer: 1/4096 texel at 8192 texels; |a| <
 * 2^29 keeps the product in int64, and r in int32 makes it one signed multiply).
 * tests/unit/test_raster.c measures r over q. */
#define FX_PERSP_SHIFT 28
#define FX_PERSP_Q_MIN ((uint32_t)1 << 25)

/* The number of significant bits of v. */
static FX_ALWAYS_INLINE unsigned fx_bits32(uint32_t v)
{
#if defined(__GNUC__)
    /* unsigned long: at least 32 bits where int is 16 (avr) */
    return v == 0 ? 0u : (unsigned)(8u * sizeof(unsigned long)) - (unsigned)__builtin_clzl(v);
#else
    unsigned n = 0;
    while (v != 0) {
        v >>= 1;
        n++;
    }
    return n;
#endif
}

/* The target multiplies 32 by 32 bits into 64 in an instruction or two: every 32-bit
 * core fixel targets but ARMv6-M (Cortex-M0/M0+), whose 64-bit products are library
 * calls.  Where it does, a row's plane values by their formula (two products) cost less
 * than values carried from row to row (loads, adds and stores); where not, the reverse
 * (docs/raster.md). */
#if defined(__ARM_ARCH_6M__)
#define FX_LONG_MULTIPLY 0
#else
#define FX_LONG_MULTIPLY 1
#endif

/* GCC 12 proves some int32 factors >= 0 and then multiplies signed by unsigned (UMULL
 * and MLA: three instructions on ARMv7-M where SMULL is one); an empty asm hides the
 * range from it, the value unchanged. */
#if defined(__GNUC__) && defined(__arm__)
#define FX_HIDE_RANGE(v) __asm__("" : "+r"(v))
#else
#define FX_HIDE_RANGE(v) ((void)0)
#endif

/* r = 2^56 / q for q in [2^24, 2^31), held below 2^32, without a 64-bit division: q
 * normalised to qn in [2^31, 2^32), an estimate y0 of 2^63 / qn by one 32-bit division
 * (within 2^-15, below 2^32), one Newton step y0 + y0 (2^63 - qn y0) / 2^63 taken in
 * 32-bit words: d = 2^31 - the high word of qn y0 (|d| < 2^17, 2^-31 resolution) and
 * one signed product, within 2^-29; shifted back (to r's integer resolution, 2^-25 at
 * worst).  The step from below 2^63 / qn stays at or below it, so y1 < 2^32 but at
 * qn = 2^31 (y1 = 2^32 - 1 there).  Exact integers: every target gets the same r. */
static FX_ALWAYS_INLINE uint32_t fx_persp_recip(uint32_t q)
{
    unsigned sh = 32u - fx_bits32(q);                     /* 1..8 */
    uint32_t qn = q << sh;
    uint32_t y0 = (0xFFFFFFFFu / (qn >> 16)) << 15;       /* in (2^31, 2^32) */
    uint32_t hi = (uint32_t)(((uint64_t)qn * y0) >> 32);
    int32_t d = (int32_t)(0x80000000u - hi);
    int32_t yh = (int32_t)(y0 >> 1);
    uint32_t y1;
    FX_HIDE_RANGE(yh);
    y1 = y0 + (uint32_t)(int32_t)fx_shr64((int64_t)yh * d, 30);
    return sh <= 7u ? y1 >> (7u - sh) : 0xFFFFFFFFu;   /* q >= 2^24: sh <= 7 */
}

/* fx_persp_recip of a pixel's q held to FX_PERSP_Q_MIN (only centres off the triangle
 * go below it): every span that divides per pixel takes it so. */
static FX_ALWAYS_INLINE uint32_t fx_persp_recip_held(uint32_t q)
{
    return fx_persp_recip(q < FX_PERSP_Q_MIN ? FX_PERSP_Q_MIN : q);
}

/* r from fx_persp_recip of a q >= FX_PERSP_Q_MIN: below 2^31 (the shift of at least one
 * bit back from y1 < 2^32). */
static FX_ALWAYS_INLINE int32_t fx_persp_value(int32_t aq, uint32_t r)
{
    int32_t rs = (int32_t)r;
    FX_HIDE_RANGE(rs);
    return (int32_t)fx_shr64((int64_t)aq * rs, FX_PERSP_SHIFT);
}

#endif
