/* Points and lines (GL 1.5 3.3, 3.4, not antialiased): window vertices to fragment runs
 * for the same spans triangles use (fx_span), one run per row of a point and per pixel
 * of a line.  The rules are include/fixel.h's (fx_draw_arrays); vertex.c assembles the
 * primitives, clip.c clips them, draw.c's fx_submit_line / fx_submit_point hand them here
 * (or to band.c's recorder while a frame is recorded).
 *
 * A line is walked in its own frame: the major axis (x, or y for a y-major line),
 * mirrored when it runs towards smaller coordinates so that a < b, and the minor axis.
 * Mirroring maps pixel centres (256 i + 128 in 1/256 pixel) onto centres, so column i'
 * of the mirrored frame is column -i' - 1 of the window. */
#include <string.h>

#include "fx_internal.h"

#if FX_CFG_LINES

/* One pixel and half a pixel in the 1/256 grid. */
#define FX_SUB_ONE (1 << FX_SUBPIXEL_BITS)
#define FX_SUB_HALF (FX_SUB_ONE / 2)

/* fx_line and its walk (include/fixel_work.h) live in the context's scratch, off the
 * stack of the draw's deepest chain (docs/embedded.md). */

static int32_t fx_abs32(int32_t v)
{
    return v < 0 ? -v : v;
}

/* ceil(v / 256) */
static int32_t fx_ceil_sub(int32_t v)
{
    return fx_shr32(v + FX_SUB_ONE - 1, FX_SUBPIXEL_BITS);
}

static int64_t fx_floor_div(int64_t n, int64_t d)  /* d > 0 */
{
    int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

static void fx_line_walk_init(fx_line_walk *w, int64_t n, int64_t den, int64_t step)
{
    w->value = -fx_floor_div(-n, den);
    w->rem = w->value * den - n;
    w->den = den;
    w->step_q = fx_floor_div(step, den);
    w->step_rem = step - w->step_q * den;
}

static void fx_line_walk_step(fx_line_walk *w)
{
    w->value += w->step_q;
    w->rem -= w->step_rem;
    if (w->rem < 0) {
        w->rem += w->den;
        w->value++;
    }
}

/* |dx| + |dy| of the point (major, minor) from the centre of the pixel of column
 * `column` whose row holds it: below 1/2 inside that pixel's diamond, 1/2 on its edge. */
static int32_t fx_diamond_distance(int32_t major, int32_t minor, int32_t column)
{
    int32_t row = fx_shr32(minor, FX_SUBPIXEL_BITS);
    return fx_abs32(major - (column * FX_SUB_ONE + FX_SUB_HALF)) +
           fx_abs32(minor - (row * FX_SUB_ONE + FX_SUB_HALF));
}

/* The columns of the line a -> b (snapped); 0 when a and b coincide. */
static FX_NOINLINE int fx_line_setup(fx_line *l, const fx_vtx *a, const fx_vtx *b)
{
    int32_t bx = fx_vtx_snap(b->x), by = fx_vtx_snap(b->y), major_b, end;
    l->ax = fx_vtx_snap(a->x);
    l->ay = fx_vtx_snap(a->y);
    l->dx = bx - l->ax;
    l->dy = by - l->ay;
    if (l->dx == 0 && l->dy == 0)
        return 0;
    l->ymajor = (uint8_t)(fx_abs32(l->dy) > fx_abs32(l->dx));
    l->ma = l->ymajor ? l->ax : l->ay;
    l->dm = l->ymajor ? l->dx : l->dy;
    l->major_a = l->ymajor ? l->ay : l->ax;
    major_b = l->ymajor ? by : bx;
    l->dir = (int8_t)(major_b > l->major_a ? 1 : -1);
    l->major_a *= l->dir;
    major_b *= l->dir;
    l->major_d = major_b - l->major_a;
    /* centres in [a, b) */
    l->first = fx_ceil_sub(l->major_a - FX_SUB_HALF);
    end = fx_ceil_sub(major_b - FX_SUB_HALF);
    /* a past its column's centre but inside that pixel's diamond: the line leaves the
     * diamond, so the pixel is drawn (the minor coordinate is not mirrored) */
    if (fx_diamond_distance(l->major_a, l->ma, l->first - 1) < FX_SUB_HALF)
        l->first--;
    /* b inside or on the diamond of the last column's pixel: the line, inside it at the
     * column's centre, never leaves it (the segment is open at b) */
    if (end > l->first && fx_diamond_distance(major_b, l->ma + l->dm, end - 1) <= FX_SUB_HALF)
        end--;
    l->count = end > l->first ? end - l->first : 0;
    return 1;
}

/* The line's texel coordinates change per pixel along it, as a level of detail (GL 1.5
 * 3.8.8 for lines: rho = |d(u, v)| / length). */
static FX_NOINLINE int32_t fx_line_lod(const fx_raster *r, const fx_line *l, const fx_vtx *a,
                                       const fx_vtx *b, uint32_t u)
{
    const fx_texture *tex = &r->st->unit[u].tex;
    int64_t len = (int64_t)fx_isqrt64((uint64_t)((int64_t)l->dx * l->dx + (int64_t)l->dy * l->dy));
    int64_t du = fx_vertex_texel(b, u, 0, tex->width) - fx_vertex_texel(a, u, 0, tex->width);
    int64_t dv = fx_vertex_texel(b, u, 1, tex->height) - fx_vertex_texel(a, u, 1, tex->height);
    const int64_t cap = (int64_t)1 << 52;   /* held so that times 256 fits */
    du = du > cap ? cap : (du < -cap ? -cap : du);
    dv = dv > cap ? cap : (dv < -cap ? -cap : dv);
    if (len == 0)
        return fx_lod(0, 0, 0, 0, 0, 0);
    return fx_lod(0, 0, du * FX_SUB_ONE / len, dv * FX_SUB_ONE / len, 0, 0);
}

/* a + (b - a) w / 2^30, w in [0, 2^30]: |b - a| < 2^32, so the product stays in int64. */
static int32_t fx_mix(int32_t a, int32_t b, int64_t w)
{
    return (int32_t)(a + fx_shr64(((int64_t)b - a) * w + ((int64_t)1 << 29), 30));
}

/* The fragment at weight t of b (0.30, along the line; depth linear in t) into run:
 * colours (b's when flat), depth, texel coordinates and fog, perspective-correct with
 * the weight t q_b / ((1 - t) q_a + t q_b), q_k = w_min / w_k (0.30). */
static void fx_prim_values(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, int64_t t,
                           const int32_t lod[FX_TEXTURE_UNITS], fx_frag_run *run)
{
    const int64_t one = (int64_t)1 << 30;
    int32_t wmin = a->w < b->w ? a->w : b->w;
    int64_t qa = ((int64_t)wmin << 30) / a->w, qb = ((int64_t)wmin << 30) / b->w;
    int64_t den = fx_shr64((one - t) * qa + t * qb, 30);
    int64_t w = den > 0 ? t * qb / den : t;
    uint32_t k;
    if (r->depth_test)
        run->z = fx_depth_units(r->depth_bits, fx_mix(a->z, b->z, t));
    for (k = 0; k < 4; k++)
        run->c[k] = r->smooth ? fx_clamp32(fx_mix(a->rgba[k], b->rgba[k], w), 0, FX_C_MAX)
                              : b->rgba[k];
    for (k = 0; k < FX_TEXTURE_UNITS; k++) {
        const fx_texture *tex = &r->st->unit[k].tex;
        fx_vtx m;
        if (!(r->texturing & (1u << k)))
            continue;
        m.tex[k][0] = fx_mix(a->tex[k][0], b->tex[k][0], w);
        m.tex[k][1] = fx_mix(a->tex[k][1], b->tex[k][1], w);
        m.tex[k][3] = fx_mix(a->tex[k][3], b->tex[k][3], w);
        run->u[k] = fx_run_texcoord(fx_vertex_texel(&m, k, 0, tex->width), tex->wrap_s,
                                    tex->width);
        run->v[k] = fx_run_texcoord(fx_vertex_texel(&m, k, 1, tex->height), tex->wrap_t,
                                    tex->height);
        run->lod[k] = lod[k];
    }
#if FX_CFG_FOG
    if (r->fog)
        run->fog = fx_fog_factor(r->st, fx_mix(a->fog, b->fog, w));
#endif
}

/* A run with nothing stepping, on window row y from x, n pixels. */
static fx_frag_run *fx_prim_run(const fx_raster *r, int32_t x, int32_t y, int32_t n)
{
    fx_frag_run *run = &r->work->run;
    memset(run, 0, sizeof *run);
    run->x = x;
    run->y = y;
    run->n = n;
    return run;
}

/* The pixel bounds drawn (x0, y0, x1, y1 in window pixels, end exclusive): grown per
 * fragment and added to the dirty box once, so a frame in bands gets the whole frame's
 * box. */
static void fx_box_add(int32_t b[4], int32_t x, int32_t y)
{
    if (b[0] >= b[2]) {
        b[0] = x;
        b[1] = y;
        b[2] = x + 1;
        b[3] = y + 1;
        return;
    }
    if (x < b[0]) b[0] = x;
    if (y < b[1]) b[1] = y;
    if (x >= b[2]) b[2] = x + 1;
    if (y >= b[3]) b[3] = y + 1;
}

static void fx_box_dirty(const fx_raster *r, const int32_t b[4])
{
    if (r->color_mask != 0 && b[0] < b[2])
        fx_dirty_add(r->dirty, b[0], r->height - b[3], b[2], r->height - b[1]);
}

/* Whether stipple counter s draws. */
static int fx_stipple_on(const fx_state *st, uint32_t s)
{
    if (!(st->enables & FX_EN_LINE_STIPPLE))
        return 1;
    return (st->stipple_pattern >> ((s / st->stipple_factor) & 15u)) & 1u;
}

/* The fragment at window pixel (x, y) of a line from a to b, at weight t of b, if the
 * clip keeps it. */
static void fx_line_fragment(const fx_raster *r, const fx_vtx *a, const fx_vtx *b,
                             const int32_t lod[FX_TEXTURE_UNITS], int64_t t, int32_t x,
                             int32_t y)
{
    fx_frag_run *run;
    if (x < r->clip_x0 || x >= r->clip_x1 || y < r->clip_y0 || y >= r->clip_y1)
        return;
    run = fx_prim_run(r, x, y, 1);
    fx_prim_values(r, a, b, t, lod, run);
    fx_span(r, run);
    fx_box_add(r->work->line.box, x, y);
}

int32_t fx_line_columns(const fx_raster *r, const fx_vtx *a, const fx_vtx *b)
{
    fx_line *l = &r->work->line;
    return fx_line_setup(l, a, b) ? l->count : FX_NO_LINE;
}

uint32_t fx_raster_line(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple)
{
    const fx_state *st = r->st;
    fx_line *l = &r->work->line;
    int32_t lod[FX_TEXTURE_UNITS], k, width = st->line_width;
    int32_t half = width * FX_SUB_HALF;
    int64_t t;
    uint32_t u;
    if (!fx_line_setup(l, a, b))
        return stipple;
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        lod[u] = (r->tex_lod & (1u << u)) ? fx_line_lod(r, l, a, b, u) : 0;
    memset(l->box, 0, sizeof l->box);
    /* the first row of column `first`: ceil((m - half - 128) / 256), the rows whose
     * centres lie in [m - half, m + half) about m, the minor coordinate at its centre
     * (ma + (c - major_a) dm / major_d); a centre exactly on the edge counts below (or
     * left).  (llvmpipe breaks that tie by the rounding of its shifted ends, either way:
     * the passes' budgets, docs/raster.md.) */
    {
        int64_t c = (int64_t)l->first * FX_SUB_ONE + FX_SUB_HALF - l->major_a;
        int64_t den = (int64_t)l->major_d * FX_SUB_ONE;
        fx_line_walk_init(&l->walk, ((int64_t)l->ma - half - FX_SUB_HALF) * l->major_d + c * l->dm,
                          den, (int64_t)l->dm * FX_SUB_ONE);
    }
    for (k = 0; k < l->count; k++, fx_line_walk_step(&l->walk)) {
        int32_t column = l->dir > 0 ? l->first + k : -(l->first + k) - 1, row, j;
        if (!fx_stipple_on(st, stipple + (uint32_t)k))
            continue;
        /* the column centre's place from a to b along the major axis, held to [0, 1]
         * (the first column's may lie before a): every pixel of the column takes it, as
         * llvmpipe interpolates lines (softpipe projects each centre onto the line) */
        t = ((int64_t)(l->first + k) * FX_SUB_ONE + FX_SUB_HALF - l->major_a) * FX_BARY_ONE /
            l->major_d;
        t = t < 0 ? 0 : (t > FX_BARY_ONE ? FX_BARY_ONE : t);
        row = (int32_t)l->walk.value;
        for (j = row; j < row + width; j++) {
            if (l->ymajor)
                fx_line_fragment(r, a, b, lod, t, j, column);
            else
                fx_line_fragment(r, a, b, lod, t, column, j);
        }
    }
    fx_box_dirty(r, l->box);
    return stipple + (uint32_t)l->count;
}

void fx_raster_point(const fx_raster *r, const fx_vtx *v)
{
    int32_t size = r->st->point_size, lod[FX_TEXTURE_UNITS], y;
    /* the first column and row: floor(p - (size - 1) / 2) */
    int32_t x0 = fx_shr32(fx_vtx_snap(v->x) - (size - 1) * FX_SUB_HALF, FX_SUBPIXEL_BITS);
    int32_t y0 = fx_shr32(fx_vtx_snap(v->y) - (size - 1) * FX_SUB_HALF, FX_SUBPIXEL_BITS);
    int32_t x1 = x0 + size, y1 = y0 + size, box[4];
    uint32_t u;
    if (x0 < r->clip_x0) x0 = r->clip_x0;
    if (y0 < r->clip_y0) y0 = r->clip_y0;
    if (x1 > r->clip_x1) x1 = r->clip_x1;
    if (y1 > r->clip_y1) y1 = r->clip_y1;
    if (x0 >= x1 || y0 >= y1)
        return;
    /* a point's texel coordinates are the same at every fragment: no derivative */
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        lod[u] = fx_lod(0, 0, 0, 0, 0, 0);
    for (y = y0; y < y1; y++) {
        fx_frag_run *run = fx_prim_run(r, x0, y, x1 - x0);
        fx_prim_values(r, v, v, 0, lod, run);
        fx_span(r, run);
    }
    box[0] = x0;
    box[1] = y0;
    box[2] = x1;
    box[3] = y1;
    fx_box_dirty(r, box);
}

/* GL rounds sizes to whole pixels; held to [1, limit] (v > 0; in 64 bits, as v + 1/2
 * overflows int32 near its top). */
static uint8_t fx_whole_pixels(fx_fixed v, int32_t limit)
{
    int64_t n = ((int64_t)v + FX_ONE / 2) >> 16;
    return (uint8_t)(n > limit ? limit : (n < 1 ? 1 : n));
}

void fx_point_size(fx_context *ctx, fx_fixed size)
{
    if (ctx == NULL)
        return;
    if (size <= 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    ctx->state.point_size = fx_whole_pixels(size, FX_MAX_POINT_SIZE);
}

void fx_line_width(fx_context *ctx, fx_fixed width)
{
    if (ctx == NULL)
        return;
    if (width <= 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    ctx->state.line_width = fx_whole_pixels(width, FX_MAX_LINE_WIDTH);
}

void fx_line_stipple(fx_context *ctx, int32_t factor, uint16_t pattern)
{
    if (ctx == NULL)
        return;
    ctx->state.stipple_factor = (uint16_t)fx_clamp32(factor, 1, 256);
    ctx->state.stipple_pattern = pattern;
}

#else /* FX_CFG_LINES == 0: the calls report that the feature is not built */

void fx_point_size(fx_context *ctx, fx_fixed size)
{
    (void)size;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_line_width(fx_context *ctx, fx_fixed width)
{
    (void)width;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_line_stipple(fx_context *ctx, int32_t factor, uint16_t pattern)
{
    (void)factor; (void)pattern;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

#endif
