/* Issue 17: a property test of random valid state and geometry (the class of C1, C4 and
 * C5: uninitialised reads, band-mode deviations, writes outside the caller's memory).
 *
 * Each case draws a random frame (sizes, formats, stencil planes, padded rows) with a
 * random sequence of valid calls: state of every fragment stage, both texture units
 * with COMBINE, fog, clears, accumulation, window-coordinate and transformed triangles,
 * partly off-screen.  Every buffer lies between guard zones and has padded rows; its
 * bytes start random.  Then:
 *   - no guard byte, row padding byte or spare stencil bit changes;
 *   - no pixel outside what the calls may touch changes (the scissor box when enabled,
 *     the viewport for transformed geometry, the buffer);
 *   - every changed colour pixel lies in fx_dirty_rect's box;
 *   - no call sets an error (every call is valid);
 *   - two runs on identical memory give identical bytes, and so does a run with
 *     fx_force_general_spans;
 *   - band mode, bands of 1, 3, 7 and 16 rows and the whole height, gives the whole
 *     frame's colour, depth, stencil and accumulation bytes and its dirty box.
 * Under make unit-san (ASan + UBSan) and make unit-msan (MemorySanitizer, the core
 * instrumented too) any out-of-bounds access, undefined behaviour or read of
 * uninitialised memory fails the run.
 *
 * PROPERTY_CASES (default 1000: 2 s plain, about 30 s under a sanitizer) and PROPERTY_SEED (default 1) override the round; a
 * failure prints the case's seed: PROPERTY_SEED=s PROPERTY_CASES=1 reproduces it. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixel.h"
#include "../check.h"

#define MAXW 48
#define MAXH 40
#define GUARD 64
#define GPAT 0xA5
#define MAXOPS 14

/* ---- random numbers --------------------------------------------------------------- */
static uint64_t rng;
static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 16);
}
static int32_t range(int32_t lo, int32_t hi) /* lo..hi inclusive */
{
    return lo + (int32_t)(rnd() % (uint32_t)(hi - lo + 1));
}
static fx_fixed unit_fixed(void) /* [0, 1] */
{
    return (fx_fixed)(rnd() % (FX_ONE + 1));
}

/* ---- one frame's buffers between guards ---------------------------------------------- */
enum { B_COLOR, B_DEPTH, B_STENCIL, B_ACCUM, NB };

typedef struct frame_cfg {
    uint16_t w, h;
    fx_format color, depth, stencil; /* depth, stencil: FX_FORMAT_NONE (0) when absent */
    int accum;
    uint32_t pad[NB];                /* extra bytes per row */
    uint64_t content_seed;
} frame_cfg;

typedef struct frame {
    uint8_t *mem[NB];     /* guard | body | guard */
    size_t body[NB];
    uint32_t row_bytes[NB], rows[NB]; /* rows: every plane's rows for stencil */
    fx_buffer b[NB];
} frame;

static uint32_t row_bytes_of(fx_format f, uint16_t w)
{
    switch (f) {
    case FX_RGB565: case FX_RGB565_BE: case FX_DEPTH16: return 2u * w;
    case FX_RGBA8888: case FX_XRGB8888: case FX_DEPTH24: return 4u * w;
    case FX_ACCUM16: return 8u * w;
    default: return (w + 7u) / 8u;
    }
}

static uint32_t planes_of(fx_format f)
{
    return (f >= FX_STENCIL1 && f <= FX_STENCIL8) ? (uint32_t)f - FX_STENCIL1 + 1u : 1u;
}

/* Buffers of the frame's width and `rows` rows; content from the seed (the same seed
 * gives the same bytes).  band: tight rows (fx_buffer_init), else padded by hand. */
static void frame_make(frame *fr, const frame_cfg *c, uint16_t rows, int band)
{
    fx_format fmt[NB];
    int k;
    uint64_t saved = rng;
    fmt[B_COLOR] = c->color;
    fmt[B_DEPTH] = c->depth;
    fmt[B_STENCIL] = c->stencil;
    fmt[B_ACCUM] = c->accum ? FX_ACCUM16 : (fx_format)0;
    rng = c->content_seed | 1u;
    memset(fr, 0, sizeof *fr);
    for (k = 0; k < NB; k++) {
        uint32_t row, stride, nrows;
        size_t i;
        if (fmt[k] == 0) continue;
        row = row_bytes_of(fmt[k], c->w);
        stride = band ? row : row + c->pad[k];
        nrows = (uint32_t)rows * planes_of(fmt[k]);
        fr->row_bytes[k] = row;
        fr->rows[k] = nrows;
        fr->body[k] = (size_t)stride * nrows;
        fr->mem[k] = (uint8_t *)malloc(fr->body[k] + 2 * GUARD);
        memset(fr->mem[k], GPAT, fr->body[k] + 2 * GUARD);
        for (i = 0; i < fr->body[k]; i++) fr->mem[k][GUARD + i] = (uint8_t)rnd();
        fr->b[k].data = fr->mem[k] + GUARD;
        fr->b[k].width = c->w;
        fr->b[k].height = rows;
        fr->b[k].stride = stride;
        fr->b[k].format = fmt[k];
    }
    rng = saved;
}

static void frame_free(frame *fr)
{
    int k;
    for (k = 0; k < NB; k++) free(fr->mem[k]);
}

static void frame_attach(fx_context *ctx, frame *fr)
{
    static const fx_enum slot[NB] = {FX_COLOR_BACK, FX_DEPTH, FX_STENCIL, FX_ACCUM};
    int k;
    for (k = 0; k < NB; k++)
        if (fr->mem[k]) fx_attach(ctx, slot[k], &fr->b[k]);
}

/* ---- the random calls ------------------------------------------------------------------- */
typedef struct op {
    int kind;
    uint64_t seed;       /* the op's own random numbers */
} op;

typedef struct script {
    frame_cfg cfg;
    int nops;
    op ops[MAXOPS];
} script;

/* What the calls may touch, per memory pixel of the frame (a union of boxes). */
static uint8_t may_touch[MAXH][MAXW];
static int tracking;

static uint8_t texels[2][16 * 16 * 4];

typedef struct live {   /* state the mask tracking needs */
    int scissor_on;
    int32_t sx, sy, sw, sh;
    int32_t vx, vy, vw, vh;
} live;

static void mark(const frame_cfg *c, int32_t x0, int32_t y0, int32_t x1, int32_t y1)
{
    int32_t x, y;
    if (!tracking) return;
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 > c->w) x1 = c->w;
    if (y1 > c->h) y1 = c->h;
    for (y = y0; y < y1; y++)          /* window rows */
        for (x = x0; x < x1; x++) may_touch[c->h - 1 - y][x] = 1;
}

static void mark_op(const frame_cfg *c, const live *L, int with_viewport)
{
    int32_t x0 = 0, y0 = 0, x1 = c->w, y1 = c->h;
    if (L->scissor_on) {
        if (L->sx > x0) x0 = L->sx;
        if (L->sy > y0) y0 = L->sy;
        if (L->sx + L->sw < x1) x1 = L->sx + L->sw;
        if (L->sy + L->sh < y1) y1 = L->sy + L->sh;
    }
    if (with_viewport) {
        if (L->vx > x0) x0 = L->vx;
        if (L->vy > y0) y0 = L->vy;
        if (L->vx + L->vw < x1) x1 = L->vx + L->vw;
        if (L->vy + L->vh < y1) y1 = L->vy + L->vh;
    }
    mark(c, x0, y0, x1, y1);
}

static fx_enum pick(const fx_enum *set, size_t n)
{
    return set[rnd() % n];
}

static const fx_enum funcs[] = {FX_NEVER, FX_LESS, FX_EQUAL, FX_LEQUAL, FX_GREATER,
                                FX_NOTEQUAL, FX_GEQUAL, FX_ALWAYS};
static const fx_enum factors[] = {FX_ZERO, FX_FACTOR_ONE, FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR,
                                  FX_DST_COLOR, FX_ONE_MINUS_DST_COLOR, FX_SRC_ALPHA,
                                  FX_ONE_MINUS_SRC_ALPHA, FX_DST_ALPHA, FX_ONE_MINUS_DST_ALPHA,
                                  FX_CONSTANT_COLOR, FX_ONE_MINUS_CONSTANT_COLOR,
                                  FX_CONSTANT_ALPHA, FX_ONE_MINUS_CONSTANT_ALPHA,
                                  FX_SRC_ALPHA_SATURATE};
static const fx_enum equations[] = {FX_FUNC_ADD, FX_FUNC_SUBTRACT, FX_FUNC_REVERSE_SUBTRACT,
                                    FX_MIN, FX_MAX};
static const fx_enum sops[] = {FX_KEEP, FX_ZERO, FX_REPLACE, FX_INCR, FX_DECR, FX_INCR_WRAP,
                               FX_DECR_WRAP, FX_INVERT};
static const fx_enum faces[] = {FX_FRONT, FX_BACK, FX_FRONT_AND_BACK};
static const fx_enum caps[] = {FX_DEPTH_TEST, FX_SCISSOR_TEST, FX_CULL_FACE,
                               FX_POLYGON_OFFSET_FILL, FX_ALPHA_TEST, FX_STENCIL_TEST, FX_BLEND,
                               FX_COLOR_LOGIC_OP, FX_TEXTURE_2D, FX_FOG};
static const fx_enum env_modes[] = {FX_REPLACE, FX_MODULATE, FX_DECAL, FX_BLEND, FX_ADD,
                                    FX_COMBINE};
static const fx_enum combine_fns[] = {FX_REPLACE, FX_MODULATE, FX_ADD, FX_ADD_SIGNED,
                                      FX_INTERPOLATE, FX_SUBTRACT, FX_DOT3_RGB, FX_DOT3_RGBA};
/* Issue 17 C1: a COMBINE source FX_TEXTURE0 / FX_TEXTURE1 naming a unit that does not
 * sample read an uninitialised texel (seeds 300, 498, 592 and 947 of 1000 differed
 * between band mode and the whole frame; valgrind reported the read in
 * fx_texenv_apply).  Such a texel now reads (0, 0, 0, 0) (src/span.c, fx_shade), and
 * both sources are in every round. */
static const fx_enum sources[] = {FX_TEXTURE, FX_CONSTANT, FX_PRIMARY_COLOR, FX_PREVIOUS,
                                  FX_TEXTURE0, FX_TEXTURE1};
static const fx_enum operands[] = {FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR, FX_SRC_ALPHA,
                                   FX_ONE_MINUS_SRC_ALPHA};
static const fx_enum min_filters[] = {FX_NEAREST, FX_LINEAR};
static const fx_enum wraps[] = {FX_REPEAT, FX_CLAMP_TO_EDGE, FX_MIRRORED_REPEAT};
#define NOF(a) (sizeof(a) / sizeof((a)[0]))

static fx_window_vertex wverts[18];
static fx_fixed positions[18 * 4], tcs[2][18 * 4];
static uint8_t colors[18 * 4];

static void random_vertex_attrs(fx_window_vertex *v)
{
    int k, u;
    for (k = 0; k < 4; k++) v->rgba[k] = (uint8_t)rnd();
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        v->tex[u][0] = range(-2 * FX_ONE, 3 * FX_ONE);
        v->tex[u][1] = range(-2 * FX_ONE, 3 * FX_ONE);
        v->tex[u][2] = 0;
        v->tex[u][3] = FX_ONE;
    }
    v->fog = range(0, 40 * FX_ONE);
}

/* Runs op `o` on ctx (and updates L, the masks). */
static void run_op(fx_context *ctx, const frame_cfg *c, const op *o, live *L)
{
    int k, n;
    rng = o->seed | 1u;
    switch (o->kind) {
    case 0: { /* enable / disable */
        fx_enum cap = pick(caps, NOF(caps));
        int on = (int)(rnd() & 1u);
        if (on) fx_enable(ctx, cap); else fx_disable(ctx, cap);
        if (cap == FX_SCISSOR_TEST) L->scissor_on = on;
        break;
    }
    case 1:
        L->sx = range(-8, c->w + 8);
        L->sy = range(-8, c->h + 8);
        L->sw = range(0, c->w + 8);
        L->sh = range(0, c->h + 8);
        fx_scissor(ctx, L->sx, L->sy, L->sw, L->sh);
        if (rnd() & 1u) { fx_enable(ctx, FX_SCISSOR_TEST); L->scissor_on = 1; }
        break;
    case 2:
        L->vx = range(-c->w / 2, c->w);
        L->vy = range(-c->h / 2, c->h);
        L->vw = range(1, 2 * c->w);
        L->vh = range(1, 2 * c->h);
        fx_viewport(ctx, L->vx, L->vy, L->vw, L->vh);
        fx_depth_range(ctx, unit_fixed(), unit_fixed());
        break;
    case 3:
        fx_depth_func(ctx, pick(funcs, NOF(funcs)));
        fx_depth_mask(ctx, (int)(rnd() & 1u));
        fx_color_mask(ctx, (int)(rnd() & 1u), (int)(rnd() & 1u), (int)(rnd() & 1u),
                      (int)(rnd() % 4u != 0));
        fx_shade_model(ctx, (rnd() & 1u) ? FX_SMOOTH : FX_FLAT);
        fx_cull_face(ctx, pick(faces, NOF(faces)));
        fx_front_face(ctx, (rnd() & 1u) ? FX_CW : FX_CCW);
        break;
    case 4: {
        fx_enum s = pick(factors, NOF(factors)), d = pick(factors, NOF(factors) - 1);
        fx_enum sa = pick(factors, NOF(factors)), da = pick(factors, NOF(factors) - 1);
        if (rnd() & 1u) fx_blend_func(ctx, s, d); else fx_blend_func_separate(ctx, s, d, sa, da);
        fx_blend_equation_separate(ctx, pick(equations, NOF(equations)),
                                   pick(equations, NOF(equations)));
        fx_blend_color(ctx, unit_fixed(), unit_fixed(), unit_fixed(), unit_fixed());
        fx_enable(ctx, FX_BLEND);
        break;
    }
    case 5:
        fx_stencil_func_separate(ctx, pick(faces, NOF(faces)), pick(funcs, NOF(funcs)),
                                 range(-4, 300), rnd());
        fx_stencil_op_separate(ctx, pick(faces, NOF(faces)), pick(sops, NOF(sops)),
                               pick(sops, NOF(sops)), pick(sops, NOF(sops)));
        fx_stencil_mask_separate(ctx, pick(faces, NOF(faces)), rnd());
        fx_clear_stencil(ctx, range(-2, 400));
        if (rnd() & 1u) fx_enable(ctx, FX_STENCIL_TEST);
        break;
    case 6:
        fx_alpha_func(ctx, pick(funcs, NOF(funcs)), unit_fixed());
        fx_logic_op(ctx, (fx_enum)((int32_t)FX_CLEAR + range(0, 15)));
        fx_polygon_offset(ctx, range(-4 * FX_ONE, 4 * FX_ONE), range(-8 * FX_ONE, 8 * FX_ONE));
        break;
    case 7: { /* a texture unit: binding, environment, COMBINE */
        uint8_t unit = (uint8_t)(rnd() & 1u);
        fx_texture t;
        fx_active_texture(ctx, unit);
        if (rnd() % 4u == 0) {
            fx_bind_texture(ctx, NULL);
        } else {
            int which = (int)(rnd() & 1u);
            uint16_t tw = (uint16_t)range(1, 16), th = (uint16_t)range(1, 16);
            if (fx_texture_init(&t, FX_RGBA8888, tw, th, texels[which], sizeof texels[which]) ==
                FX_NO_ERROR) {
                fx_texture_filter(&t, pick(min_filters, NOF(min_filters)),
                                  pick(min_filters, NOF(min_filters)));
                fx_texture_wrap(&t, pick(wraps, NOF(wraps)), pick(wraps, NOF(wraps)));
                fx_bind_texture(ctx, &t);
            }
        }
        fx_tex_env(ctx, FX_TEXTURE_ENV_MODE, (int32_t)pick(env_modes, NOF(env_modes)));
        fx_tex_env(ctx, FX_COMBINE_RGB, (int32_t)pick(combine_fns, NOF(combine_fns)));
        fx_tex_env(ctx, FX_COMBINE_ALPHA, (int32_t)pick(combine_fns, NOF(combine_fns) - 2));
        for (k = 0; k < 3; k++) {
            fx_tex_env(ctx, (fx_enum)((int32_t)FX_SRC0_RGB + k), (int32_t)pick(sources, NOF(sources)));
            fx_tex_env(ctx, (fx_enum)((int32_t)FX_SRC0_ALPHA + k), (int32_t)pick(sources, NOF(sources)));
            fx_tex_env(ctx, (fx_enum)((int32_t)FX_OPERAND0_RGB + k), (int32_t)pick(operands, NOF(operands)));
            fx_tex_env(ctx, (fx_enum)((int32_t)FX_OPERAND0_ALPHA + k),
                       (int32_t)pick(operands + 2, 2));
        }
        fx_tex_env(ctx, FX_RGB_SCALE, 1 << range(0, 2));
        fx_tex_env(ctx, FX_ALPHA_SCALE, 1 << range(0, 2));
        fx_tex_env_color(ctx, unit_fixed(), unit_fixed(), unit_fixed(), unit_fixed());
        if (rnd() & 1u) fx_enable(ctx, FX_TEXTURE_2D);
        break;
    }
    case 8:
        fx_fog_mode(ctx, (rnd() % 3u == 0) ? FX_LINEAR : ((rnd() & 1u) ? FX_EXP : FX_EXP2));
        fx_fog_params(ctx, range(0, FX_ONE / 4), range(0, 10 * FX_ONE), range(0, 40 * FX_ONE));
        fx_fog_color(ctx, unit_fixed(), unit_fixed(), unit_fixed(), unit_fixed());
        if (rnd() & 1u) fx_enable(ctx, FX_FOG);
        break;
    case 9: { /* clear */
        uint32_t mask = rnd() & (FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                                 FX_ACCUM_BUFFER_BIT);
        fx_clear_color(ctx, unit_fixed(), unit_fixed(), unit_fixed(), unit_fixed());
        fx_clear_depth(ctx, unit_fixed());
        fx_clear_accum(ctx, range(-FX_ONE, FX_ONE), range(-FX_ONE, FX_ONE), range(-FX_ONE, FX_ONE),
                       range(-FX_ONE, FX_ONE));
        fx_clear(ctx, mask);
        mark_op(c, L, 0);
        break;
    }
    case 10: { /* window-coordinate triangles */
        n = 3 * range(1, 6);
        memset(wverts, 0, sizeof wverts);
        for (k = 0; k < n; k++) {
            wverts[k].x = range(-c->w / 2, 3 * c->w / 2) * FX_ONE + (fx_fixed)(rnd() % FX_ONE);
            wverts[k].y = range(-c->h / 2, 3 * c->h / 2) * FX_ONE + (fx_fixed)(rnd() % FX_ONE);
            wverts[k].z = unit_fixed();
            wverts[k].w = (rnd() & 1u) ? FX_ONE : range(FX_ONE / 2, 3 * FX_ONE);
            random_vertex_attrs(&wverts[k]);
        }
        fx_draw_window(ctx, (rnd() % 3u == 0) ? FX_TRIANGLE_STRIP : FX_TRIANGLES, wverts, (uint32_t)n);
        mark_op(c, L, 0);
        break;
    }
    case 11: { /* transformed triangles, partly clipped */
        int persp = (int)(rnd() & 1u);
        n = 3 * range(1, 6);
        fx_matrix_mode(ctx, FX_PROJECTION);
        fx_load_identity(ctx);
        if (persp)
            fx_frustum(ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, 10 * FX_ONE);
        else
            fx_ortho(ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE);
        fx_matrix_mode(ctx, FX_MODELVIEW);
        fx_load_identity(ctx);
        for (k = 0; k < n; k++) {
            positions[4 * k] = range(-3 * FX_ONE / 2, 3 * FX_ONE / 2);
            positions[4 * k + 1] = range(-3 * FX_ONE / 2, 3 * FX_ONE / 2);
            positions[4 * k + 2] = persp ? range(-12 * FX_ONE, -FX_ONE / 2)
                                         : range(-3 * FX_ONE / 2, 3 * FX_ONE / 2);
            positions[4 * k + 3] = FX_ONE;
            if (persp) { positions[4 * k] *= 3; positions[4 * k + 1] *= 3; }
            colors[4 * k] = (uint8_t)rnd(); colors[4 * k + 1] = (uint8_t)rnd();
            colors[4 * k + 2] = (uint8_t)rnd(); colors[4 * k + 3] = (uint8_t)rnd();
            tcs[0][4 * k] = range(-FX_ONE, 2 * FX_ONE); tcs[0][4 * k + 1] = range(-FX_ONE, 2 * FX_ONE);
            tcs[0][4 * k + 2] = 0; tcs[0][4 * k + 3] = FX_ONE;
            tcs[1][4 * k] = range(-FX_ONE, 2 * FX_ONE); tcs[1][4 * k + 1] = range(-FX_ONE, 2 * FX_ONE);
            tcs[1][4 * k + 2] = 0; tcs[1][4 * k + 3] = FX_ONE;
        }
        fx_vertex_array(ctx, 4, FX_FIXED_TYPE, 0, (uint32_t)n, FX_ONE, positions);
        fx_color_array(ctx, 4, FX_UNSIGNED_BYTE, 0, (uint32_t)n, colors);
        fx_texcoord_array(ctx, 0, 4, FX_FIXED_TYPE, 0, (uint32_t)n, FX_ONE, tcs[0]);
        fx_texcoord_array(ctx, 1, 4, FX_FIXED_TYPE, 0, (uint32_t)n, FX_ONE, (rnd() & 1u) ? tcs[1] : NULL);
        fx_draw_arrays(ctx, (rnd() % 3u == 0) ? FX_TRIANGLE_FAN : FX_TRIANGLES, 0, (uint32_t)n);
        mark_op(c, L, 1);
        break;
    }
    default: { /* accumulation */
        static const fx_enum accum_ops[] = {FX_ACCUM_OP, FX_LOAD, FX_ADD, FX_MULT, FX_RETURN};
        if (!c->accum) break;
        fx_accum_saturate(ctx, (int)(rnd() & 1u));
        fx_accum(ctx, pick(accum_ops, NOF(accum_ops)), range(-FX_ONE, 2 * FX_ONE));
        mark_op(c, L, 0);
        break;
    }
    }
}

/* The whole script: an opening full clear of every buffer, then the ops. */
static void run_script(fx_context *ctx, const script *s)
{
    live L;
    int k;
    memset(&L, 0, sizeof L);
    L.vw = s->cfg.w;
    L.vh = s->cfg.h;
    fx_viewport(ctx, 0, 0, s->cfg.w, s->cfg.h);
    fx_clear_stencil(ctx, 0);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                      FX_ACCUM_BUFFER_BIT);
    mark(&s->cfg, 0, 0, s->cfg.w, s->cfg.h);
    for (k = 0; k < s->nops; k++) run_op(ctx, &s->cfg, &s->ops[k], &L);
}

/* ---- checks ---------------------------------------------------------------------------- */
static int fails_this_case;
static uint64_t case_seed;

#define PROP(cond, ...)                                                                    \
    do {                                                                                   \
        CHECK(cond);                                                                       \
        if (!(cond) && fails_this_case++ < 4) {                                            \
            printf("  case seed %llu: ", (unsigned long long)case_seed);                   \
            printf(__VA_ARGS__);                                                           \
            printf("\n");                                                                  \
        }                                                                                  \
    } while (0)

static const char *const bname[NB] = {"colour", "depth", "stencil", "accum"};

/* Layout: guards, padding and spare stencil bits against the frame's initial bytes. */
static void check_layout(const frame *fr, const frame *init)
{
    int k;
    for (k = 0; k < NB; k++) {
        uint32_t r, i, stride;
        if (!fr->mem[k]) continue;
        for (i = 0; i < GUARD; i++) {
            PROP(fr->mem[k][i] == GPAT && fr->mem[k][GUARD + fr->body[k] + i] == GPAT,
                 "%s: guard byte %u changed", bname[k], i);
            if (fr->mem[k][i] != GPAT || fr->mem[k][GUARD + fr->body[k] + i] != GPAT) break;
        }
        stride = fr->b[k].stride;
        for (r = 0; r < fr->rows[k]; r++) {
            const uint8_t *a = fr->mem[k] + GUARD + (size_t)r * stride;
            const uint8_t *b = init->mem[k] + GUARD + (size_t)r * stride;
            int bad = memcmp(a + fr->row_bytes[k], b + fr->row_bytes[k], stride - fr->row_bytes[k]) != 0;
            if (k == B_STENCIL && (fr->b[k].width & 7u)) {
                uint8_t spare = (uint8_t)(0xFFu << (fr->b[k].width & 7u));
                bad |= ((a[fr->row_bytes[k] - 1] ^ b[fr->row_bytes[k] - 1]) & spare) != 0;
            }
            PROP(!bad, "%s: row %u: padding or spare bits changed", bname[k], r);
            if (bad) break;
        }
    }
}

static int pixel_bytes(int k, const frame_cfg *c)
{
    fx_format f = k == B_COLOR ? c->color : k == B_DEPTH ? c->depth : FX_ACCUM16;
    return (int)row_bytes_of(f, 1);
}

/* Pixels changed since the initial bytes lie where the calls may touch; colour ones in
 * the dirty box too. */
static void check_touched(const frame *fr, const frame *init, const frame_cfg *c, const fx_rect *dirty)
{
    int k, x, y;
    uint32_t p;
    for (k = 0; k < NB; k++) {
        if (!fr->mem[k]) continue;
        for (y = 0; y < c->h; y++)
            for (x = 0; x < c->w; x++) {
                int changed = 0;
                if (k == B_STENCIL) {
                    for (p = 0; p < planes_of(c->stencil); p++) {
                        size_t off = ((size_t)p * c->h + (size_t)y) * fr->b[k].stride + (size_t)x / 8;
                        changed |= ((fr->b[k].data == NULL) ? 0 :
                                    ((((const uint8_t *)fr->b[k].data)[off] ^
                                      ((const uint8_t *)init->b[k].data)[off]) >> (x & 7)) & 1);
                    }
                } else {
                    int pb = pixel_bytes(k, c);
                    size_t off = (size_t)y * fr->b[k].stride + (size_t)x * (size_t)pb;
                    changed = memcmp((const uint8_t *)fr->b[k].data + off,
                                     (const uint8_t *)init->b[k].data + off, (size_t)pb) != 0;
                }
                if (!changed) continue;
                PROP(may_touch[y][x], "%s: pixel (%d, %d) (memory) written outside the scissor "
                     "box / viewport / buffer", bname[k], x, y);
                if (k == B_COLOR)
                    PROP(x >= dirty->x && x < dirty->x + dirty->w && y >= dirty->y &&
                             y < dirty->y + dirty->h,
                         "colour pixel (%d, %d) written outside fx_dirty_rect (%d %d %d %d)", x, y,
                         (int)dirty->x, (int)dirty->y, (int)dirty->w, (int)dirty->h);
                if (!may_touch[y][x]) return;
            }
    }
}

static int same_frames(const frame *a, const frame *b)
{
    int k;
    for (k = 0; k < NB; k++)
        if (a->mem[k] && memcmp(a->mem[k], b->mem[k], a->body[k] + 2 * GUARD) != 0) return 0;
    return 1;
}

/* ---- band mode ------------------------------------------------------------------------- */
typedef struct band_out {
    frame *band;       /* the band buffers */
    frame *whole;      /* the immediate run, for comparison */
    const frame_cfg *c;
    uint16_t band_rows;
    int mismatch;
} band_out;

static int band_cb(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    band_out *o = (band_out *)user;
    int k;
    uint32_t r, p;
    (void)ctx;
    for (k = 0; k < NB; k++) {
        uint32_t planes, rb;
        if (!o->band->mem[k]) continue;
        planes = k == B_STENCIL ? planes_of(o->c->stencil) : 1u;
        rb = o->band->row_bytes[k];
        for (p = 0; p < planes; p++)
            for (r = 0; r < rows; r++) {
                const uint8_t *a = (const uint8_t *)o->band->b[k].data +
                                   ((size_t)p * o->band_rows + r) * o->band->b[k].stride;
                const uint8_t *b = (const uint8_t *)o->whole->b[k].data +
                                   ((size_t)p * o->c->h + first_row + r) * o->whole->b[k].stride;
                /* bytes fixel leaves as they were stay out: the X byte of XRGB8888 and
                 * the top byte of DEPTH24 words (the band buffers start with other
                 * bytes than the frame's) */
                int skip_top = (k == B_COLOR && o->c->color == FX_XRGB8888) ||
                               (k == B_DEPTH && o->c->depth == FX_DEPTH24);
                int bad = 0;
                if (skip_top) {
                    uint32_t i;
                    for (i = 0; i < rb; i++)
                        if ((i & 3u) != 3u && a[i] != b[i]) bad = 1;
                } else {
                    bad = memcmp(a, b, rb - (k == B_STENCIL ? 1u : 0u)) != 0;
                }
                if (k == B_STENCIL) {
                    uint8_t used = (o->c->w & 7u) ? (uint8_t)~(0xFFu << (o->c->w & 7u)) : 0xFFu;
                    bad |= ((a[rb - 1] ^ b[rb - 1]) & used) != 0;
                }
                if (bad && o->mismatch++ < 2)
                    printf("  case seed %llu: band rows %u: %s differs at frame row %u (plane %u)\n",
                           (unsigned long long)case_seed, o->band_rows, bname[k],
                           (unsigned)(first_row + r), (unsigned)p);
            }
    }
    return 0;
}

static uint64_t arena[(1u << 20) / 8];

/* ---- the round ---------------------------------------------------------------------------- */
static void make_script(script *s, uint64_t seed)
{
    static const fx_format colors_f[] = {FX_RGB565, FX_RGB565_BE, FX_RGBA8888, FX_XRGB8888};
    int k;
    rng = seed * 0x9E3779B97F4A7C15ull + 1u;
    memset(s, 0, sizeof *s);
    s->cfg.w = (uint16_t)range(1, MAXW);
    s->cfg.h = (uint16_t)range(1, MAXH);
    s->cfg.color = colors_f[rnd() % 4u];
    k = (int)(rnd() % 3u);
    s->cfg.depth = k == 0 ? (fx_format)0 : (k == 1 ? FX_DEPTH16 : FX_DEPTH24);
    k = range(0, 8);
    s->cfg.stencil = k ? (fx_format)(FX_STENCIL1 + k - 1) : (fx_format)0;
    s->cfg.accum = (int)(rnd() % 3u == 0);
    s->cfg.pad[B_COLOR] = 4u * (uint32_t)range(0, 3);
    s->cfg.pad[B_DEPTH] = 4u * (uint32_t)range(0, 3);
    s->cfg.pad[B_STENCIL] = (uint32_t)range(0, 5);
    s->cfg.pad[B_ACCUM] = 2u * (uint32_t)range(0, 3);
    s->cfg.content_seed = ((uint64_t)rnd() << 32) | rnd();
    s->nops = range(1, MAXOPS);
    for (k = 0; k < s->nops; k++) {
        /* draws and clears most often */
        static const int kinds[] = {0, 1, 2, 3, 4, 5, 6, 7, 7, 8, 9, 10, 10, 10, 11, 11, 11, 12};
        s->ops[k].kind = kinds[rnd() % NOF(kinds)];
        s->ops[k].seed = ((uint64_t)rnd() << 32) | rnd();
    }
}

static void run_case(uint64_t seed)
{
    static const uint16_t bands[] = {1, 3, 7, 16, MAXH};
    script s;
    fx_context *ctx = (fx_context *)malloc(sizeof *ctx);
    frame a, a0, b;
    fx_rect dirty_a, d;
    size_t i;
    case_seed = seed;
    fails_this_case = 0;
    make_script(&s, seed);
    /* the texels: random, part of the case */
    for (i = 0; i < sizeof texels; i++) ((uint8_t *)texels)[i] = (uint8_t)rnd();

    /* run A, with the touch masks */
    frame_make(&a, &s.cfg, s.cfg.h, 0);
    frame_make(&a0, &s.cfg, s.cfg.h, 0);
    fx_init(ctx);
    frame_attach(ctx, &a);
    memset(may_touch, 0, sizeof may_touch);
    tracking = 1;
    run_script(ctx, &s);
    tracking = 0;
    PROP(fx_get_error(ctx) == FX_NO_ERROR, "a valid script set an error");
    fx_dirty_rect(ctx, &dirty_a);
    check_layout(&a, &a0);
    check_touched(&a, &a0, &s.cfg, &dirty_a);

    /* run B on the same initial bytes: identical; then with the general spans */
    for (i = 0; i < 2; i++) {
        frame_make(&b, &s.cfg, s.cfg.h, 0);
        fx_init(ctx);
        frame_attach(ctx, &b);
        fx_force_general_spans(ctx, (int)i);
        run_script(ctx, &s);
        PROP(same_frames(&a, &b), "%s run differs from the first", i ? "a general-span" : "a second");
        frame_free(&b);
    }

    /* band mode */
    for (i = 0; i < NOF(bands); i++) {
        band_out o;
        fx_error e;
        uint16_t rows = bands[i] < s.cfg.h ? bands[i] : s.cfg.h;
        if (i > 0 && bands[i - 1] >= s.cfg.h) break;
        frame_make(&b, &s.cfg, rows, 1);
        fx_init(ctx);
        frame_attach(ctx, &b);
        o.band = &b;
        o.whole = &a;
        o.c = &s.cfg;
        o.band_rows = rows;
        o.mismatch = 0;
        e = fx_frame_begin(ctx, arena, sizeof arena, s.cfg.h, rows);
        PROP(e == FX_NO_ERROR, "fx_frame_begin: %d", (int)e);
        run_script(ctx, &s);
        e = fx_frame_end(ctx, band_cb, &o);
        PROP(e == FX_NO_ERROR, "band rows %u: fx_frame_end %d", rows, (int)e);
        PROP(o.mismatch == 0, "band rows %u: %d band rows differ from the whole frame", rows, o.mismatch);
        fx_dirty_rect(ctx, &d);
        PROP(d.x == dirty_a.x && d.y == dirty_a.y && d.w == dirty_a.w && d.h == dirty_a.h,
             "band rows %u: dirty box %d %d %d %d, whole frame %d %d %d %d", rows, (int)d.x,
             (int)d.y, (int)d.w, (int)d.h, (int)dirty_a.x, (int)dirty_a.y, (int)dirty_a.w,
             (int)dirty_a.h);
        frame_free(&b);
    }
    frame_free(&a);
    frame_free(&a0);
    free(ctx);
}

int main(void)
{
    const char *env_cases = getenv("PROPERTY_CASES"), *env_seed = getenv("PROPERTY_SEED");
    uint64_t cases = env_cases ? strtoull(env_cases, NULL, 10) : 1000u;
    uint64_t seed0 = env_seed ? strtoull(env_seed, NULL, 10) : 1u, k;
    int failed_cases = 0;
    for (k = 0; k < cases; k++) {
        int before = check_failed;
        run_case(seed0 + k);
        failed_cases += check_failed != before;
    }
    printf("test_property: %llu cases from seed %llu, %d failed\n", (unsigned long long)cases,
           (unsigned long long)seed0, failed_cases);
    return CHECK_END(__FILE__);
}
