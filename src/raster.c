/* Triangle setup and scan conversion.
 *
 * Coverage: each edge i->j of the counter-clockwise (GL y-up) triangle has the edge
 * function E(X, Y) = dx * (Y - Yi) - dy * (X - Xi), positive inside, with X, Y in 1/256
 * pixel.  On a row of pixel centres E is linear in X, so every edge with dy != 0 bounds
 * the row's span from one side: the first (or one past the last) covered pixel is
 * ceil(N / D) for integers N and D that change by a constant per row.  An exact
 * quotient/remainder walk keeps it, with no division per row.  Left edges (dy < 0) and
 * bottom edges (dy == 0, dx > 0) include pixel centres on them; right and top edges do
 * not.  That is GL's rule, and makes shared edges watertight.  The triangle is walked
 * in two halves, below and above its middle vertex: in each, one edge bounds the spans
 * on each side (the third's half-plane holds the whole half).
 *
 * Attributes: planes through the vertex values at full-precision positions (below),
 * stepped per row and evaluated per span; where some value is not linear in window
 * space (perspective, fog, projective texture coordinates) spans are cut into runs
 * between exact "knots".  Every value depends only on the triangle, so a triangle drawn
 * twice with other fragment state gets identical coverage and depth.
 */
#include "fx_span.h"
#include "fx_pixel.h"
#include "fx_rows.h"

static int64_t fx_floor_div64(int64_t n, int64_t d) /* d > 0 */
{
    int64_t q = n / d;
    if ((n % d) != 0 && n < 0)
        q--;
    return q;
}

static int64_t fx_ceil_div64(int64_t n, int64_t d) /* d > 0 */
{
    return -fx_floor_div64(-n, d);
}

static int32_t fx_floor_div32(int32_t n, int32_t d) /* d > 0 */
{
    int32_t q = n / d;
    if ((n % d) != 0 && n < 0)
        q--;
    return q;
}

/* Walks the edge from (xl, yl) up to (xu, yu) (1/256 pixel, yu > yl) from row `row` on:
 * value = ceil((x* - 128) / 256) where x* is where the edge crosses the row's centre
 * line, which is the first covered pixel behind a left edge (centres on it included)
 * and the first uncovered one before a right edge (excluded), so both sides share it.
 * N = dx (yc - yl) - dy (X0 + 128 - xl) relative to the pixel X0 of the lower end: below
 * 2^30 in 32 bits for a first row within 256 of yl and sides below 2^21, else in 64. */
void fx_walk_init(fx_walk *w, int32_t xl, int32_t yl, int32_t xu, int32_t yu, int32_t row)
{
    int32_t dx = xu - xl, dy = yu - yl, yc = 256 * row + 128;
    int32_t px0 = fx_shr32(xl, 8), den = 256 * dy, q;
    int32_t ox = 256 * px0 + 128 - xl, step = 256 * dx;
    const int32_t small = (int32_t)1 << 21;
    if (dx < small && dx > -small && dy < small && yc - yl < 256) {
        int32_t n = dx * (yc - yl) - dy * ox;   /* below 2^30 */
        q = -fx_floor_div32(-n, den);
        w->rem = (int32_t)((int64_t)q * den - n);
    } else {
        int64_t n = (int64_t)dx * (yc - yl) - (int64_t)dy * ox;
        int64_t q64 = fx_ceil_div64(n, den);
        q = (int32_t)q64;
        w->rem = (int32_t)(q64 * den - n);
    }
    w->den = den;
    w->value = px0 + q;
    w->step_q = fx_floor_div32(step, den);
    /* in [0, den): the product alone may pass 2^31 (|step|, den up to 2^30.3) */
    w->step_rem = (int32_t)((int64_t)step - (int64_t)w->step_q * den);
}

/* The number of significant bits of v >= 0. */
static int32_t fx_bit_length64(int64_t v)
{
#if defined(__GNUC__)
    return v == 0 ? 0 : 64 - __builtin_clzll((unsigned long long)v);
#else
    int32_t n = 0;
    while (v > 0) {
        v >>= 1;
        n++;
    }
    return n;
#endif
}

/* Polygon offset may push the plane out of [0, 1]: fragments clamp, as GL says.
 * Offsets beyond half the depth range saturate, so z stays within int32. */
static int64_t fx_offset_z(int32_t z, int64_t off)
{
    int64_t v = z + off;
    if (v > FX_Z_MAX + (int64_t)FX_Z_MAX / 2) v = FX_Z_MAX + (int64_t)FX_Z_MAX / 2;
    if (v < -(int64_t)FX_Z_MAX / 2) v = -(int64_t)FX_Z_MAX / 2;
    return v;
}

/* Some value is not linear in window space: perspective, fog in any mode (EXP and EXP2
 * are curves; LINEAR bends where the coordinate crosses start or end, the clamp to
 * [0, 1], or 0, the magnitude, and a span stepped linearly would cut across the bend:
 * finding D16), or a projective texture coordinate (q differs between the vertices).
 * Depth is linear in window space, so a flat untextured triangle is linear under any
 * perspective. */
static int fx_tri_nonlinear(const fx_tri *t)
{
    const fx_raster *r = t->r;
    uint32_t u;
    if (!r->smooth && !r->texturing && !r->fog)
        return 0;
    if (!t->affine || r->fog)
        return 1;
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        if ((r->texturing & (1u << u)) &&
            (t->v[0]->tex[u][3] != t->v[1]->tex[u][3] || t->v[0]->tex[u][3] != t->v[2]->tex[u][3]))
            return 1;
    return 0;
}

/* ---- attribute planes ---------------------------------------------------------------
 * Every attribute is set up as a plane through its three vertex values at the vertices'
 * full-precision positions (FX_VTX_FRAC bits; coverage uses the 1/256 grid).  The
 * gradients are N / area with N and area exact 64-bit products of position deltas
 * (normalised below 2^23) and one 32-bit reciprocal of the area per triangle: relative
 * error below 2^-30, so a value inside the triangle is off by less than 2^-30 of the
 * attribute's range times the triangle's aspect ratio, plus 2^-16 of its unit. */

/* Gradients are held to 2^46 (2^30 units per pixel): only slivers thinner than 2^-14
 * pixel reach it, and their values stay in int64 however far the row reaches. */
#define FX_GRAD_MAX ((int64_t)1 << 46)
/* Position deltas are normalised below 2^23 for the value planes (attribute differences
 * below 2^32 times them stay below 2^56) and kept whole for the knots' weight planes
 * (below 2^31 in the guard band; a weight plane's numerator is 2^30 times one delta). */
#define FX_DELTA_BITS 23
#define FX_WEIGHT_DELTA_BITS 31
#define FX_VTX_ONE ((int32_t)1 << FX_VTX_FRAC)   /* a pixel in window coordinates */
#define FX_SUBPIXEL_ONE ((int32_t)1 << FX_SUBPIXEL_BITS)   /* a pixel on the coverage grid */


/* |n| r / 2^sh with n's sign, held to FX_GRAD_MAX (|n| < 2^62, r < 2^32). */
static FX_SPEED_INLINE int64_t fx_grad(int64_t n, uint32_t r, int32_t sh)
{
    uint64_t m = n < 0 ? (uint64_t)-n : (uint64_t)n, q;
    uint64_t hi = (m >> 32) * r, lo = (m & 0xFFFFFFFFu) * r;   /* m r = hi 2^32 + lo */
    if (sh >= 32) {
        uint64_t top = hi + (lo >> 32);
        uint32_t th = (uint32_t)(top >> 32), tl = (uint32_t)top, s = (uint32_t)(sh - 32);
        if (s == 0)
            q = top;
        else if (s < 32)   /* in 32-bit halves: GCC shifts 64 bits by any s generically */
            q = (uint64_t)(th >> s) << 32 | (tl >> s | th << (32 - s));
        else
            q = s >= 63 ? 0u : top >> s;
    } else if ((hi >> (14 + sh)) != 0) {
        q = (uint64_t)FX_GRAD_MAX;
    } else {
        uint64_t low = lo >> sh;
        q = (hi << (32 - sh)) + (low > (uint64_t)FX_GRAD_MAX ? (uint64_t)FX_GRAD_MAX + 1u : low);
    }
    if (q > (uint64_t)FX_GRAD_MAX) q = (uint64_t)FX_GRAD_MAX;
    return n < 0 ? -(int64_t)q : (int64_t)q;
}

static int64_t fx_abs64(int64_t v)
{
    return v < 0 ? -v : v;
}

/* The plane geometry of a counter-clockwise triangle from positions px, py (FX_VTX_FRAC
 * bits, within the guard band: differences below 2^31), the deltas shifted below
 * 2^bits_max (at most 31: the area's products stay below 2^62); 0 when its area there
 * is not positive (the snapped triangle's is). */
static int fx_geom_init(fx_plane_geom *g, const int32_t px[3], const int32_t py[3],
                        int32_t bits_max)
{
    int32_t d[4], s, e, k, bits;
    uint32_t m = 0;
    int64_t area;
    uint64_t mant;
    d[0] = px[1] - px[0];
    d[1] = py[1] - py[0];
    d[2] = px[2] - px[0];
    d[3] = py[2] - py[0];
    for (k = 0; k < 4; k++)
        m |= d[k] < 0 ? (uint32_t)-d[k] : (uint32_t)d[k];
    bits = fx_bit_length64((int64_t)m);
    s = bits > bits_max ? bits - bits_max : 0;
    g->dx1 = fx_shr32(d[0], (unsigned)s);
    g->dy1 = fx_shr32(d[1], (unsigned)s);
    g->dx2 = fx_shr32(d[2], (unsigned)s);
    g->dy2 = fx_shr32(d[3], (unsigned)s);
    area = (int64_t)g->dx1 * g->dy2 - (int64_t)g->dx2 * g->dy1;
    if (area <= 0)
        return 0;
    e = fx_bit_length64(area) - 32;
    mant = e >= 0 ? (uint64_t)area >> e : (uint64_t)area << -e;
    g->recip = (uint32_t)((((uint64_t)1 << 63) - 1u) / mant);
    g->sh = 47 + e + s - FX_PLANE_FRAC;
    g->rj = fx_shr32(py[0], FX_VTX_FRAC);
    /* the pixel's origin by multiplication: window coordinates may be negative */
    g->ox = fx_shr32(px[0], FX_VTX_FRAC) * FX_VTX_ONE + FX_VTX_ONE / 2 - px[0];
    g->oy = g->rj * FX_VTX_ONE + FX_VTX_ONE / 2 - py[0];
    return 1;
}

/* Plane k through a0 and the numerators nx, ny of its gradients (times the area):
 * |n| < 2^62, |a0| < 2^46. */
static FX_NOINLINE void fx_plane_set(fx_tri *t, const fx_plane_geom *g, uint32_t k, int64_t a0,
                                     int64_t nx, int64_t ny)
{
    fx_plane *p = &t->plane[k];
    int64_t at_ref;
    p->gx = fx_grad(nx, g->recip, g->sh);
    p->gy = fx_grad(ny, g->recip, g->sh);
    /* |g o| < 2^61 each */
    at_ref = a0 * ((int64_t)1 << FX_PLANE_FRAC) + fx_shr64(p->gx * g->ox + p->gy * g->oy, FX_VTX_FRAC);
    p->base = at_ref;
    /* |gx| <= 2^46 rounds to within +-2^30: every step fits int32 */
    p->step = fx_clamp64(fx_plane_round(p->gx), -((int32_t)1 << 30), (int32_t)1 << 30);
    t->planes |= 1u << k;
}

/* Plane k through a0, a1, a2 (|a1 - a0|, |a2 - a0| < 2^32, |a| < 2^46). */
static void fx_plane_init(fx_tri *t, const fx_plane_geom *g, uint32_t k, int64_t a0, int64_t a1,
                          int64_t a2)
{
    int64_t da1 = a1 - a0, da2 = a2 - a0;
    fx_plane_set(t, g, k, a0, da1 * g->dy2 - da2 * g->dy1, da2 * g->dx1 - da1 * g->dx2);
}

/* The same for 32-bit values on the value planes' geometry (deltas below 2^23:
 * FX_DELTA_BITS): (a1 - a0) dy2 - (a2 - a0) dy1 regrouped as a1 dy2 - a2 dy1 -
 * a0 (dy2 - dy1), so every product is 32 by 32 bits (each below 2^55, the sums below
 * 2^57): the same numerators without 64-bit multiplications. */
static void fx_plane_init32(fx_tri *t, const fx_plane_geom *g, uint32_t k, int32_t a0, int32_t a1,
                            int32_t a2)
{
#if !FX_LONG_MULTIPLY   /* four library products of the deltas cost less than six */
    fx_plane_init(t, g, k, a0, a1, a2);
#else
    int64_t nx = (int64_t)a1 * g->dy2 - (int64_t)a2 * g->dy1 - (int64_t)a0 * (g->dy2 - g->dy1);
    int64_t ny = (int64_t)a2 * g->dx1 - (int64_t)a1 * g->dx2 - (int64_t)a0 * (g->dx1 - g->dx2);
    fx_plane_set(t, g, k, a0, nx, ny);
#endif
}

/* Texel coordinates of unit u at a vertex, FX_UV_FRAC bits: s / q times the size. */
int64_t fx_vertex_texel(const fx_vtx *v, uint32_t u, uint32_t axis, uint16_t size)
{
    int64_t s = (int64_t)v->tex[u][axis] * size;
    int32_t q = v->tex[u][3];
    if (q == FX_ONE) return s;
    return q == 0 ? 0 : s * ((int64_t)1 << FX_UV_FRAC) / q;
}

/* A linear triangle's level of detail is one value: its texel gradients. */
static void fx_linear_lod(fx_tri *t)
{
    uint32_t u;
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        const fx_plane *pu = &t->plane[FX_PL_U + 2 * u], *pv = pu + 1;
        t->lod[u] = 0;
        if (t->r->tex_lod & (1u << u))
            t->lod[u] = fx_lod(0, 0, fx_plane_round(pu->gx), fx_plane_round(pv->gx),
                               fx_plane_round(pu->gy), fx_plane_round(pv->gy));
    }
}

/* Perspective divided per pixel applies to triangles with no fog, no projective
 * coordinates and no level of detail (those keep their knots) and w ratios below 2^5. */
static int fx_persp_applies(const fx_tri *t)
{
    const fx_raster *r = t->r;
    uint32_t k;
    if (t->affine || r->fog || r->tex_lod || (r->texturing & ~t->q_one) != 0)
        return 0;
    for (k = 0; k < 3; k++)
        if ((uint32_t)t->q[k] <= FX_PERSP_Q_MIN)
            return 0;
    return 1;
}

/* Plane k through the vertex values a, times q_k >> FX_PERSP_SHIFT under perspective. */
static void fx_plane_of(fx_tri *t, const fx_plane_geom *g, uint32_t k, const int64_t a[3])
{
    int64_t b[3];
    uint32_t i;
    if (!t->persp) {
        fx_plane_init(t, g, k, a[0], a[1], a[2]);
        return;
    }
    for (i = 0; i < 3; i++)
        b[i] = fx_shr64(a[i] * t->q[i], FX_PERSP_SHIFT);
    fx_plane_init(t, g, k, b[0], b[1], b[2]);
}

/* The texel coordinates of the sampling units' vertices (t->texel); 0 where they exceed
 * what planes hold (differences of 2^31, or 2^13 texels under perspective:
 * FX_PERSP_SHIFT), which the knots take in 64 bits. */
static int fx_vertex_texels(fx_tri *t)
{
    const fx_raster *r = t->r;
    int64_t (*val)[3] = t->texel;
    const int64_t lim = (int64_t)1 << (t->persp ? 29 : 45), dlim = (int64_t)1 << 31;
    uint32_t u, k;
    for (u = 0; u < 2 * FX_TEXTURE_UNITS; u++) {
        const fx_texture *tex = &r->st->unit[u / 2].tex;
        if (!(r->texturing & (1u << (u / 2))))
            continue;
        for (k = 0; k < 3; k++) {
            val[u][k] = fx_vertex_texel(t->v[k], u / 2, u & 1u, (u & 1u) ? tex->height : tex->width);
            if (fx_abs64(val[u][k]) >= lim || fx_abs64(val[u][k] - val[u][0]) >= dlim)
                return 0;
        }
    }
    return 1;
}

/* The colour (smooth), texel coordinate and, under perspective, q planes; 0 with none
 * set where texel coordinates exceed what planes hold (fx_vertex_texels). */
static int fx_value_planes(fx_tri *t, const fx_plane_geom *g)
{
    const fx_raster *r = t->r;
    int64_t a[3];
    uint32_t u, c;
    if (r->texturing && !fx_vertex_texels(t))
        return 0;
    if (t->persp)
        fx_plane_init32(t, g, FX_PL_Q, t->q[0], t->q[1], t->q[2]);
    for (c = 0; c < t->colours; c++) {
        if (!t->persp) {   /* the common case without the copies */
            fx_plane_init32(t, g, FX_PL_C + c, t->rgba[0][c], t->rgba[1][c], t->rgba[2][c]);
            continue;
        }
        a[0] = t->rgba[0][c];
        a[1] = t->rgba[1][c];
        a[2] = t->rgba[2][c];
        fx_plane_of(t, g, FX_PL_C + c, a);
    }
    for (u = 0; u < 2 * FX_TEXTURE_UNITS && r->texturing; u++)
        if (r->texturing & (1u << (u / 2)))
            fx_plane_of(t, g, FX_PL_U + u, t->texel[u]);
    return 1;
}

/* provoking: the vertex whose colour a flat triangle takes, or NULL when smooth.  X, Y:
 * the snapped positions (1/256 pixel), the fallback when the full-precision triangle
 * degenerates.  Out of line: its temporaries are off the stack while spans are drawn. */
static FX_NOINLINE void fx_tri_setup(fx_tri *t, const fx_vtx *v[3], const int32_t X[3],
                                     const int32_t Y[3], int64_t zoff, const fx_vtx *provoking)
{
    const fx_raster *r = t->r;
    fx_plane_geom *g = &t->geom;
    int32_t px[3], py[3];
    int32_t wmin = v[0]->w;
    uint32_t k;
    for (k = 0; k < 3; k++) {
        t->v[k] = v[k];
        t->rgba[k] = provoking ? provoking->rgba : v[k]->rgba;
        px[k] = v[k]->x;
        py[k] = v[k]->y;
        if (v[k]->w < wmin) wmin = v[k]->w;
    }
    if (!fx_geom_init(g, px, py, FX_DELTA_BITS)) {
        for (k = 0; k < 3; k++) {
            px[k] = X[k] * (1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS));
            py[k] = Y[k] * (1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS));
        }
        (void)fx_geom_init(g, px, py, FX_DELTA_BITS);   /* the snapped area is positive */
    }
    t->ri = fx_shr32(px[0], FX_VTX_FRAC);
    t->rj = g->rj;
    t->planes = 0;
    t->affine = v[0]->w == v[1]->w && v[0]->w == v[2]->w;
    t->q_one = 0;
    for (k = 0; k < FX_TEXTURE_UNITS; k++)   /* units that sample: the others' may be unset */
        if ((r->texturing & (1u << k)) && v[0]->tex[k][3] == FX_ONE &&
            v[1]->tex[k][3] == FX_ONE && v[2]->tex[k][3] == FX_ONE)
            t->q_one = (uint8_t)(t->q_one | (1u << k));
    for (k = 0; k < 3; k++)
        t->q[k] = t->affine ? (int32_t)1 << 30 : (int32_t)(((int64_t)wmin << 30) / v[k]->w);
    if (r->depth_test) {
        int32_t z[3];
        for (k = 0; k < 3; k++)
            z[k] = fx_depth_units(r->depth_bits,
                                  zoff != 0 ? (int32_t)fx_offset_z(v[k]->z, zoff) : v[k]->z);
        fx_plane_init32(t, g, FX_PL_Z, z[0], z[1], z[2]);
    }
    if (r->span_kind == FX_SPAN_FILL) {   /* a constant colour: no plane is needed */
        uint8_t rgba[4];
        for (k = 0; k < 4; k++)
            rgba[k] = (uint8_t)((uint32_t)(t->rgba[0][k] + 0x8000) >> 16);
        fx_pixel_store_masked(r->color_format, t->fill, 0, rgba, 0xF);
    }
    t->colours = (uint8_t)(r->smooth ? (r->alpha_used ? 4u : 3u) : 0u);
    t->nonlinear = (uint8_t)fx_tri_nonlinear(t);
    t->persp = (uint8_t)(t->nonlinear && fx_persp_applies(t));
    if (!t->nonlinear || t->persp) {
        if (fx_value_planes(t, g)) {
            if (!t->persp && r->texturing)
                fx_linear_lod(t);
            return;
        }
        t->persp = 0;
        t->nonlinear = 1;
    }
    /* The knots' weights from the whole deltas: 23 bits of a triangle 10000 pixels wide
     * place its vertices to 1/256 pixel, and just below a far edge, where the perspective
     * weights change fastest, that moved texel coordinates by half a texel
     * (test_grazing_texcoords in tests/unit/test_raster.c).  A sliver whose area the whole
     * deltas take away keeps the geometry it had. */
    if (!fx_geom_init(g, px, py, FX_WEIGHT_DELTA_BITS))
        (void)fx_geom_init(g, px, py, FX_DELTA_BITS);
    fx_plane_init(t, g, FX_PL_L1, 0, (int64_t)1 << 30, 0);
    fx_plane_init(t, g, FX_PL_L2, 0, 0, (int64_t)1 << 30);
}

/* ---- knots: exact values where some attribute is not linear ------------------------ */

/* Interpolation weights of vertices 1 and 2 at a point (vertex 0 has the rest),
 * corrected for perspective. */
typedef struct fx_weights {
    int64_t m1, m2;
} fx_weights;

/* Perspective weights off the triangle may grow without bound: held within +-(2^30 - 1)
 * so that d1 w1 + d2 w2 < 2^63 for |d| < 2^32 (inside, w1 + w2 <= 2^30 anyway). */
static int64_t fx_weight_clamp(int64_t w)
{
    const int64_t lim = ((int64_t)1 << 30) - 1;
    return w > lim ? lim : (w < -lim ? -lim : w);
}

/* Knot values are rounded to nearest, not floored: a value exact in exact arithmetic (a
 * pixel centre on a texel boundary) is then not biased a unit below it, which sent
 * NEAREST samples at such ties to the texel below (tex_perspective.pass). */
#define FX_HALF_30 ((int64_t)1 << 29)

/* b / sum as 0.30 through r = 2^60 / sum, rounded, clamped.  |b| < 2^32 (l < 2^31,
 * q <= 2^30); b * r overflows only where |b| >= 2 sum, and there the quotient is beyond
 * 2^31 - 12, so the clamp's value is known without it.  Out of line: one copy for both
 * weights. */
static FX_NOINLINE int64_t fx_persp_weight(int64_t b, int64_t sum, int64_t r)
{
    const int64_t lim = ((int64_t)1 << 30) - 1;
    if (b >= 2 * sum) return lim;
    if (b <= -2 * sum) return -lim;
    return fx_weight_clamp(fx_shr64(b * r + FX_HALF_30, 30));
}

/* Weights from the linear barycentric weights l1, l2 (0.30) of a point.  Points off the
 * triangle (the neighbours a level of detail looks at) are held to [-2^29, 1.5 2^30]. */
static void fx_weights_at(const fx_tri *t, int64_t l1, int64_t l2, fx_weights *w)
{
    const int64_t lo = -((int64_t)1 << 29), hi = (int64_t)3 << 29;
    int64_t l0;
    l1 = l1 < lo ? lo : (l1 > hi ? hi : l1);
    l2 = l2 < lo ? lo : (l2 > hi ? hi : l2);
    l0 = ((int64_t)1 << 30) - l1 - l2;
    w->m1 = l1;
    w->m2 = l2;
    if (!t->affine) {
        /* perspective: weights l_k q_k renormalised to sum to 1 */
        int64_t b0 = fx_shr64(l0 * t->q[0], 30);
        int64_t b1 = fx_shr64(l1 * t->q[1], 30);
        int64_t b2 = fx_shr64(l2 * t->q[2], 30);
        int64_t sum = b0 + b1 + b2;
        if (sum > 0) {  /* <= 0 only for w ratios beyond 2^30 or far off the triangle */
            int64_t r = ((int64_t)1 << 60) / sum;
            w->m1 = fx_persp_weight(b1, sum, r);
            w->m2 = fx_persp_weight(b2, sum, r);
        }
    }
}

/* base + (d1 w1 + d2 w2) / 2^30, rounded (halves up), for |d| < 2^32 and weights from
 * fx_weights_at (within [-2^29, 1.5 * 2^30]): each product is below 1.5 * 2^62 but
 * their sum may not be, so the two are shifted apart and their low 30 bits added
 * separately with the half (exactly the whole sum rounded). */
static int64_t fx_lerp2(int64_t base, int64_t d1, int64_t d2, int64_t w1, int64_t w2)
{
    const int64_t low = ((int64_t)1 << 30) - 1;
    int64_t p1 = d1 * w1, p2 = d2 * w2;
    return base + fx_shr64(p1, 30) + fx_shr64(p2, 30) +
           (((p1 & low) + (p2 & low) + FX_HALF_30) >> 30);
}

static int64_t fx_attr(const fx_weights *w, int32_t a0, int32_t a1, int32_t a2)
{
    return fx_lerp2(a0, (int64_t)a1 - a0, (int64_t)a2 - a0, w->m1, w->m2);
}

/* Texel coordinates s / q * size of unit u at weights w, FX_UV_FRAC bits, held to
 * +-2^40 texels' worth so later differences stay in 64 bits. */
static void fx_texcoord_at(const fx_tri *t, const fx_weights *w, uint32_t u, int64_t *pu,
                           int64_t *pv)
{
    const fx_texture *tex = &t->r->st->unit[u].tex;
    int64_t s = fx_attr(w, t->v[0]->tex[u][0], t->v[1]->tex[u][0], t->v[2]->tex[u][0]);
    int64_t tt = fx_attr(w, t->v[0]->tex[u][1], t->v[1]->tex[u][1], t->v[2]->tex[u][1]);
    int64_t q;
    const int64_t lim = (int64_t)1 << 56;
    if (t->q_one & (1u << u)) {
        /* q = 1 at every vertex: s and t are the coordinates (|s| < 2^34, size <= 2^11) */
        *pu = s * tex->width;
        *pv = tt * tex->height;
        return;
    }
    q = fx_attr(w, t->v[0]->tex[u][3], t->v[1]->tex[u][3], t->v[2]->tex[u][3]);
    if (q == 0) {
        *pu = *pv = 0;
        return;
    }
    /* |s| < 2^34 (weights of fx_weights_at) and size <= 2^11: s * size * 2^16 < 2^61 */
    *pu = s * tex->width * ((int64_t)1 << FX_UV_FRAC) / q;
    *pv = tt * tex->height * ((int64_t)1 << FX_UV_FRAC) / q;
    if (*pu > lim) *pu = lim;
    if (*pu < -lim) *pu = -lim;
    if (*pv > lim) *pv = lim;
    if (*pv < -lim) *pv = -lim;
}

/* log2 of v >= 1 in FX_LOD_FRAC bits: the top bit's position, then a 33-entry table of
 * round(log2(1 + k/32) * 256) (printed by tools/gen_tables.c), linearly interpolated. */
static const uint16_t fx_log2_table[33] = {
    0, 11, 22, 33, 44, 54, 63, 73, 82, 92, 100, 109, 118, 126, 134, 142,
    150, 157, 165, 172, 179, 186, 193, 200, 207, 213, 220, 226, 232, 238, 244, 250, 256,
};

static int32_t fx_log2_u64(uint64_t v)
{
    int32_t p = fx_bit_length64((int64_t)(v >> 1)), m32;
    uint32_t m, k, f;
    /* 10 mantissa bits below the top one */
    m = p >= 10 ? (uint32_t)(v >> (p - 10)) & 1023u : (uint32_t)(v << (10 - p)) & 1023u;
    k = m >> 5;
    f = m & 31u;
    m32 = (int32_t)((fx_log2_table[k] * (32u - f) + fx_log2_table[k + 1u] * f + 16u) >> 5);
    return p * (1 << FX_LOD_FRAC) + m32;
}

/* GL 3.8.8: lambda = log2(rho), rho = max(|d(u,v)/dx|, |d(u,v)/dy|), from the texel
 * coordinates one pixel right of and one pixel above the point. */
int32_t fx_lod(int64_t u, int64_t v, int64_t ux, int64_t vx, int64_t uy, int64_t vy)
{
    const int64_t cap = (int64_t)1 << 30;   /* 2^14 texels per pixel is the top level */
    int64_t dux = ux - u, dvx = vx - v, duy = uy - u, dvy = vy - v;
    uint64_t rx, ry, rho2;
    if (dux > cap || dux < -cap) dux = cap;
    if (dvx > cap || dvx < -cap) dvx = cap;
    if (duy > cap || duy < -cap) duy = cap;
    if (dvy > cap || dvy < -cap) dvy = cap;
    rx = (uint64_t)(dux * dux) + (uint64_t)(dvx * dvx);
    ry = (uint64_t)(duy * duy) + (uint64_t)(dvy * dvy);
    rho2 = rx > ry ? rx : ry;
    if (rho2 == 0)
        return -(32 << FX_LOD_FRAC);
    /* rho^2 has 2 * FX_UV_FRAC fraction bits; lambda = log2(rho^2) / 2 */
    return (fx_log2_u64(rho2) - (2 * FX_UV_FRAC << FX_LOD_FRAC)) / 2;
}

/* Weights one pixel away along a gradient (g1, g2 of the linear weights), for the level
 * of detail: forward, or backward where forward leaves the triangle.  Beyond an edge
 * that runs towards the vanishing line the perspective weights grow without bound, and
 * a difference taken there is meaningless; the drivers' 2x2 quads also take the pixel
 * on the inner side. */
static void fx_neighbour_weights(const fx_tri *t, int64_t l1, int64_t l2, int64_t g1, int64_t g2,
                                 fx_weights *w)
{
    int64_t n1 = l1 + g1, n2 = l2 + g2;
    if (n1 < 0 || n2 < 0 || n1 + n2 > ((int64_t)1 << 30)) {
        n1 = l1 - g1;
        n2 = l2 - g2;
    }
    fx_weights_at(t, n1, n2, w);
}

/* The knot at pixel i of the current row: colours, texel coordinates, levels of detail
 * and the fog factor through the perspective-corrected weights. */
static void fx_knot_eval(const fx_tri *t, int32_t i, fx_knot *k)
{
    const fx_raster *r = t->r;
    int64_t l1 = fx_plane_at(t, FX_PL_L1, i), l2 = fx_plane_at(t, FX_PL_L2, i);
    fx_weights w;
    uint32_t c;
    fx_weights_at(t, l1, l2, &w);
    for (c = 0; c < 4; c++)
        k->c[c] = r->smooth ? fx_clamp64(fx_attr(&w, t->rgba[0][c], t->rgba[1][c], t->rgba[2][c]),
                                         0, FX_C_MAX)
                            : t->rgba[0][c];
    for (c = 0; c < FX_TEXTURE_UNITS; c++) {
        if (!(r->texturing & (1u << c)))
            continue;
        fx_texcoord_at(t, &w, c, &k->u[c], &k->v[c]);
        k->lod[c] = 0;
        if (r->tex_lod & (1u << c)) {
            const fx_plane *p1 = &t->plane[FX_PL_L1], *p2 = &t->plane[FX_PL_L2];
            fx_weights wx, wy;
            int64_t ux, vx, uy, vy;
            fx_neighbour_weights(t, l1, l2, fx_plane_round(p1->gx), fx_plane_round(p2->gx), &wx);
            fx_neighbour_weights(t, l1, l2, fx_plane_round(p1->gy), fx_plane_round(p2->gy), &wy);
            fx_texcoord_at(t, &wx, c, &ux, &vx);
            fx_texcoord_at(t, &wy, c, &uy, &vy);
            k->lod[c] = fx_lod(k->u[c], k->v[c], ux, vx, uy, vy);
        }
    }
#if FX_CFG_FOG
    if (r->fog)
        k->fog = fx_fog_factor(r->st, (int32_t)fx_attr(&w, t->v[0]->fog, t->v[1]->fog,
                                                         t->v[2]->fog));
#endif
}

/* A run may step linearly when the exact values at its midpoint m (k of n pixels from
 * a) lie near the chord from a to b: colours and the fog factor within FX_CHORD_ERROR
 * (1/64 of an 8-bit step; the 0.16 fog factor within 4), texel coordinates within 1/1024
 * texel (a magnified high-contrast texture turns 1/64 texel into several LSB, and
 * NEAREST flips texels within that distance of an edge).  The chord error of a
 * perspective-correct value peaks near the midpoint. */
#define FX_CHORD_ERROR ((int64_t)1 << (FX_C_FRAC - 6))

/* |m - (a + (b - a) k / n)| <= tol, multiplied through by n (no division): |a|, |b|,
 * |m| < 2^57 and n <= FX_RUN keep every product below 2^62. */
static int fx_near_chord(int64_t a, int64_t b, int64_t m, int32_t k, int32_t n, int64_t tol)
{
    int64_t d = (m - a) * n - (b - a) * k;
    return d <= tol * n && d >= -tol * n;
}

static int fx_chord_fits(const fx_raster *r, const fx_knot *a, const fx_knot *b,
                         const fx_knot *m, int32_t k, int32_t n)
{
    uint32_t i;
    for (i = 0; i < 4 && r->smooth; i++)
        if (!fx_near_chord(a->c[i], b->c[i], m->c[i], k, n, FX_CHORD_ERROR))
            return 0;
    for (i = 0; i < FX_TEXTURE_UNITS; i++)
        if ((r->texturing & (1u << i)) &&
            (!fx_near_chord(a->u[i], b->u[i], m->u[i], k, n, (int64_t)1 << (FX_UV_FRAC - 10)) ||
             !fx_near_chord(a->v[i], b->v[i], m->v[i], k, n, (int64_t)1 << (FX_UV_FRAC - 10))))
            return 0;
    return !r->fog || fx_near_chord(a->fog, b->fog, m->fog, k, n, 4);  /* 1/64 LSB of colour */
}

/* round(2^16 / n), n = 1..FX_RUN: steps need no division */
static const uint32_t fx_recip16[FX_RUN + 1] = {
    0, 65536, 32768, 21845, 16384, 13107, 10923, 9362, 8192,
    7282, 6554, 5958, 5461, 5041, 4681, 4369, 4096,
};

/* (to - from) / n for a run of n <= FX_RUN steps; the ends meet their knots within a
 * step's rounding, and the next run starts from its knot again.  Held to +-2^26. */
static int32_t fx_step_of(int64_t from, int64_t to, int32_t n)
{
    int64_t d = to - from;
    if (d > ((int64_t)1 << 30)) d = (int64_t)1 << 30;
    if (d < -((int64_t)1 << 30)) d = -((int64_t)1 << 30);
    d = fx_shr64(d * fx_recip16[n], 16);
    return fx_clamp64(d, -((int32_t)1 << 26), (int32_t)1 << 26);
}

/* Texel coordinate at a run's start, brought near 0 by whole periods of the wrap (the
 * texture size for REPEAT, twice it for MIRRORED_REPEAT) or held to +-2^29 for
 * CLAMP_TO_EDGE, so the run's steps stay in 32 bits. */
int32_t fx_run_texcoord(int64_t u, uint8_t wrap, uint16_t size)
{
    int64_t period = ((int64_t)size << FX_UV_FRAC) * (wrap == FX_WRAP_MIRRORED_REPEAT ? 2 : 1);
    if (wrap == FX_WRAP_CLAMP_TO_EDGE)
        return fx_clamp64(u, -((int32_t)1 << 29), (int32_t)1 << 29);
    if ((size & (size - 1u)) == 0)   /* a power of two: the remainder is a mask */
        return (int32_t)(u & (period - 1));
    u %= period;
    return (int32_t)(u < 0 ? u + period : u);
}

/* The span's depth: from its first pixel x0, stepped by the plane's dz/dx, so a pixel's
 * depth depends on the coverage only, never on how the span is cut into runs (fragment
 * state changes the cuts), which keeps multi-pass depth invariant. */
static void fx_run_depth(fx_frag_run *run, int32_t x0, int32_t z0, int32_t dz)
{
    run->z = (int32_t)((uint32_t)z0 + (uint32_t)(run->x - x0) * (uint32_t)dz);
    run->dz = dz;
}

/* The run moved one pixel on (its values stepped once, texel coordinates modulo 2^32 as
 * the spans step them). */
static void fx_run_advance(fx_frag_run *run)
{
    uint32_t i;
    run->x++;
    run->n--;
    /* modulo 2^32, as the spans step: the step after the last pixel may leave the range */
    run->z = (int32_t)((uint32_t)run->z + (uint32_t)run->dz);
    run->q += run->dq;
    for (i = 0; i < 4; i++)
        run->c[i] = (int32_t)((uint32_t)run->c[i] + (uint32_t)run->dc[i]);
    for (i = 0; i < FX_TEXTURE_UNITS; i++) {
        run->u[i] = (int32_t)((uint32_t)run->u[i] + (uint32_t)run->du[i]);
        run->v[i] = (int32_t)((uint32_t)run->v[i] + (uint32_t)run->dv[i]);
        run->lod[i] = (int32_t)((uint32_t)run->lod[i] + (uint32_t)run->dlod[i]);
    }
    run->fog = (int32_t)((uint32_t)run->fog + (uint32_t)run->dfog);
}

/* Hands a run to the span function with its depth within the buffer's range.  A run
 * whose depth leaves it (rare: polygon offset) goes pixel by pixel with the depth
 * clamped (GL 3.5.5), so no span function needs the clamp. */
static FX_ALWAYS_INLINE void fx_span_run(const fx_raster *r, fx_frag_run *run)
{
    const int64_t top = (int64_t)((((uint32_t)1 << r->depth_bits) - 1u) << FX_Z_FRAC);
    int64_t z = run->z, last = z + (int64_t)run->dz * (run->n - 1);
    if (!r->depth_test || (z >= 0 && z <= top && last >= 0 && last <= top)) {
        fx_span(r, run);
        return;
    }
    while (run->n > 0) {
        int32_t n = run->n, zc = run->z;
        run->n = 1;
        run->z = fx_clamp32(zc, 0, (int32_t)top);
        fx_span(r, run);
        run->n = n;
        run->z = zc;
        fx_run_advance(run);
    }
}

/* The run [x, x + n) from knot a to knot b, `steps` pixels apart. */
static void fx_knot_run(const fx_raster *r, fx_frag_run *run, const fx_knot *a, const fx_knot *b,
                        int32_t x, int32_t n, int32_t steps)
{
    uint32_t i;
    run->x = x;
    run->n = n;
    for (i = 0; i < 4; i++) {
        run->c[i] = a->c[i];
        run->dc[i] = fx_step_of(a->c[i], b->c[i], steps);
    }
    for (i = 0; i < FX_TEXTURE_UNITS; i++) {
        const fx_texture *tex = &r->st->unit[i].tex;
        if (!(r->texturing & (1u << i)))
            continue;
        run->u[i] = fx_run_texcoord(a->u[i], tex->wrap_s, tex->width);
        run->v[i] = fx_run_texcoord(a->v[i], tex->wrap_t, tex->height);
        run->du[i] = fx_step_of(a->u[i], b->u[i], steps);
        run->dv[i] = fx_step_of(a->v[i], b->v[i], steps);
        run->lod[i] = a->lod[i];
        run->dlod[i] = fx_step_of(a->lod[i], b->lod[i], steps);
    }
    run->fog = r->fog ? a->fog : 0;
    run->dfog = r->fog ? fx_step_of(a->fog, b->fog, steps) : 0;
}

/* A nonlinear span: runs of at most FX_RUN pixels with exact knots at both ends, short
 * enough that linear steps stay near the perspective-correct values (fx_chord_fits). */
static void fx_emit_knots(const fx_raster *r, const fx_tri *t, fx_frag_run *run, int32_t x0,
                          int32_t x1, int32_t z0, int32_t dz)
{
    /* the knots live in the context's scratch: a and b are the run's ends, m its
     * midpoint; the three swap roles instead of being copied */
    fx_knot *a = &r->work->knot[0], *b = &r->work->knot[1], *m = &r->work->knot[2], *k;
    int32_t x = x0;
    fx_knot_eval(t, x0, a);
    while (x < x1) {
        /* the run is [x, e) with its end knot at e, or [x, x1) ending on the last pixel */
        int32_t e = x + FX_RUN < x1 ? x + FX_RUN : x1 - 1;
        int final = x + FX_RUN >= x1;
        int32_t n;
        if (e != x)
            fx_knot_eval(t, e, b);
        else
            *b = *a;
        /* halve the run until its midpoint sits on the chord */
        while (e - x >= 2) {
            int32_t mid = x + (e - x) / 2;
            fx_knot_eval(t, mid, m);
            if (fx_chord_fits(r, a, b, m, mid - x, e - x))
                break;
            e = mid;
            k = b;
            b = m;
            m = k;
            final = 0;
        }
        n = final ? e - x + 1 : e - x;
        fx_knot_run(r, run, a, b, x, n, e - x);
        fx_run_depth(run, x0, z0, dz);
        fx_span_run(r, run);
        x += n;
        k = a;
        a = b;
        b = k;
    }
}

/* Colour c of a span [x0, x0 + n) whose start s or end value lies outside [lo, hi]:
 * the chord between the clamped ends. */
static FX_NOINLINE void fx_span_colour_clamped(const fx_tri *t, fx_frag_run *run, uint32_t c,
                                               int64_t s, int32_t x0, int32_t n, int32_t lo,
                                               int32_t hi)
{
    int32_t cs = fx_clamp64(s, lo, hi);
    int32_t ce = fx_clamp64(fx_plane_at(t, FX_PL_C + c, x0 + n - 1), lo, hi);
    run->c[c] = cs;
    run->dc[c] = n > 1 ? (ce - cs) / (n - 1) : 0;
}

/* Colour c of a span [x0, x0 + n): the plane's value and step, unless a value the span
 * would step to lies outside [lo, hi]: then the chord between the clamped ends.  For
 * colours [0, 1]: centres the snapped edges admit beyond the exact ones.  For colours
 * times q (perspective) only the int32 range matters (the divided colours are held to
 * [0, 1] per pixel): values beyond 2^30 come from slivers' clamped gradients. */
static FX_ALWAYS_INLINE void fx_span_colour(const fx_tri *t, fx_frag_run *run, uint32_t c,
                                            int32_t x0, int32_t n, int32_t lo, int32_t hi)
{
    int64_t s = fx_plane_at(t, FX_PL_C + c, x0);
    int32_t dc = t->plane[FX_PL_C + c].step;
    int64_t e = s + (int64_t)dc * (n - 1);
    if (s >= lo && s <= hi && e >= lo && e <= hi) {
        run->c[c] = (int32_t)s;
        run->dc[c] = dc;
    } else {
        fx_span_colour_clamped(t, run, c, s, x0, n, lo, hi);
    }
}

/* The span's colours from the planes (smooth; alpha only where something reads it);
 * fx_run_start gave the others. */
static FX_ALWAYS_INLINE void fx_span_colours(const fx_tri *t, fx_frag_run *run, int32_t x0,
                                             int32_t n, int32_t lo, int32_t hi)
{
    uint32_t i;
    for (i = 0; i < t->colours; i++)
        fx_span_colour(t, run, i, x0, n, lo, hi);
}

/* A linear span: one run straight from the planes, with no range check where
 * fx_tri_in_range proved every span in range. */
static void fx_emit_linear(const fx_raster *r, const fx_tri *t, fx_frag_run *run, int32_t x0,
                           int32_t x1)
{
    uint32_t i;
    int32_t n = x1 - x0;
    run->x = x0;
    run->n = n;
    if (t->in_range) {
        for (i = 0; i < t->colours; i++) {
            run->c[i] = (int32_t)fx_plane_at(t, FX_PL_C + i, x0);
            run->dc[i] = t->plane[FX_PL_C + i].step;
        }
    } else {
        fx_span_colours(t, run, x0, n, 0, FX_C_MAX);
    }
    for (i = 0; i < FX_TEXTURE_UNITS && r->texturing; i++) {
        const fx_texture *tex = &r->st->unit[i].tex;
        if (!(r->texturing & (1u << i)))
            continue;
        run->u[i] = fx_run_texcoord(fx_plane_at(t, FX_PL_U + 2 * i, x0), tex->wrap_s, tex->width);
        run->v[i] = fx_run_texcoord(fx_plane_at(t, FX_PL_U + 2 * i + 1, x0), tex->wrap_t,
                                    tex->height);
        run->du[i] = t->plane[FX_PL_U + 2 * i].step;
        run->dv[i] = t->plane[FX_PL_U + 2 * i + 1].step;
        run->lod[i] = t->lod[i];
        run->dlod[i] = 0;
    }
    if (t->in_range)
        fx_span(r, run);
    else
        fx_span_run(r, run);
}

/* A span of a triangle divided per pixel: one run of the planes' values times q. */
static void fx_emit_persp(const fx_raster *r, const fx_tri *t, fx_frag_run *run, int32_t x0,
                          int32_t x1)
{
    uint32_t i;
    run->x = x0;
    run->n = x1 - x0;
    run->q = (uint32_t)fx_plane_at(t, FX_PL_Q, x0);
    run->dq = (uint32_t)t->plane[FX_PL_Q].step;
    fx_span_colours(t, run, x0, x1 - x0, -((int32_t)1 << 30), (int32_t)1 << 30);
    for (i = 0; i < FX_TEXTURE_UNITS; i++) {
        if (!(r->texturing & (1u << i)))
            continue;
        run->u[i] = (int32_t)fx_plane_at(t, FX_PL_U + 2 * i, x0);
        run->v[i] = (int32_t)fx_plane_at(t, FX_PL_U + 2 * i + 1, x0);
        run->du[i] = t->plane[FX_PL_U + 2 * i].step;
        run->dv[i] = t->plane[FX_PL_U + 2 * i + 1].step;
        run->lod[i] = run->dlod[i] = 0;
    }
    fx_span_run(r, run);
}

/* How a triangle's rows are emitted, fixed per triangle so fx_scan_rows is expanded
 * once for each with its tests folded: a fill (no planes, one fill per row), or any.
 * (A third mode for linear untextured triangles gained nothing measurable on Cortex-M4
 * for its flash.) */
#define FX_ROWS_FILL 0u
#define FX_ROWS_ANY 1u

/* Hands the span [x0, x1) of window row y to the span function. */
static FX_ALWAYS_INLINE void fx_emit_span(const fx_raster *r, const fx_tri *t, int32_t y,
                                          int32_t x0, int32_t x1, uint32_t mode)
{
    fx_frag_run *run = &r->work->run;
    int32_t z0 = 0, dz = 0;
    if (mode == FX_ROWS_FILL) {
        fx_pixel_fill_bytes(r->color_format, r->color + (uint32_t)(r->height - 1 - y) * r->color_stride,
                            x0, x1 - x0, t->fill);
        return;
    }
    run->y = y;
    if (t->planes & (1u << FX_PL_Z)) {
        z0 = (int32_t)fx_plane_at(t, FX_PL_Z, x0);
        dz = t->plane[FX_PL_Z].step;
    }
    run->z = z0;
    run->dz = dz;
    if (t->persp) {
        fx_emit_persp(r, t, run, x0, x1);
    } else if (t->nonlinear) {
        fx_emit_knots(r, t, run, x0, x1, z0, dz);
    } else {
        fx_emit_linear(r, t, run, x0, x1);
    }
}

/* Rows [row0, row1) between the walks: each row's span, then both walks one row on; at
 * row rowm the short walk becomes the upper short edge's (set up from (xm, ym) to (xh,
 * yh)), unless that edge is horizontal (no rows above: GL's top edge rule). */
static FX_ALWAYS_INLINE void fx_scan_rows(const fx_raster *r, fx_tri *t, fx_walk *shortw,
                                          int32_t row0, int32_t rowm, int32_t row1,
                                          uint32_t mode)
{
    int32_t y, x0, x1;
    for (y = row0; y < row1; y++) {
        if (!fx_row_enter(r, t, shortw, y, row0, rowm, mode != FX_ROWS_FILL, &x0, &x1))
            return;
        if (x0 < x1)
            fx_emit_span(r, t, y, x0, x1, mode);
        fx_row_leave(t);
    }
}

static void fx_scan(const fx_raster *r, fx_tri *t, fx_walk *shortw, int32_t row0, int32_t rowm,
                    int32_t row1)
{
    if (r->span_kind == FX_SPAN_FILL) {
        fx_scan_rows(r, t, shortw, row0, rowm, row1, FX_ROWS_FILL);
        return;
    }
#if FX_ROW_SPANS
    if (fx_span_rows_take(r, t)) {
        fx_span_rows(r, t, shortw, row0, rowm, row1);
        return;
    }
#endif
    fx_scan_rows(r, t, shortw, row0, rowm, row1, FX_ROWS_ANY);
}

static int32_t fx_min3(int32_t a, int32_t b, int32_t c)
{
    int32_t m = a < b ? a : b;
    return m < c ? m : c;
}

static int32_t fx_max3(int32_t a, int32_t b, int32_t c)
{
    int32_t m = a > b ? a : b;
    return m > c ? m : c;
}

/* Polygon offset (GL 1.5 3.5.5): factor * max|dz/dx|,|dz/dy| + units * r, in FX_Z units,
 * where r is one LSB of the attached depth buffer, from the snapped positions X, Y.  The
 * slope of a sliver reaches 2^61; held to 2^47 it still saturates the depth
 * (fx_offset_z) for any factor but 0: a factor of one LSB gives 2^31, units add at most
 * 2^29 (2^14 * 2^31 >> 16).  The product is taken in two parts: (slope >> 16) * factor
 * < 2^62, the low part and units < 2^48. */
static FX_NOINLINE int64_t fx_offset(const fx_raster *r, const fx_vtx *v[3], const int32_t X[3],
                                     const int32_t Y[3], int64_t area2)
{
    int64_t dz1 = (int64_t)v[1]->z - v[0]->z, dz2 = (int64_t)v[2]->z - v[0]->z;
    int64_t dx1 = (int64_t)X[1] - X[0], dx2 = (int64_t)X[2] - X[0];
    int64_t dy1 = (int64_t)Y[1] - Y[0], dy2 = (int64_t)Y[2] - Y[0];
    int64_t nx = dz1 * dy2 - dz2 * dy1;  /* dz/dx = nx * 256 / area2 per pixel */
    int64_t ny = dx1 * dz2 - dx2 * dz1;
    int64_t m, slope, lsb;
    if (nx < 0) nx = -nx;
    if (ny < 0) ny = -ny;
    m = nx > ny ? nx : ny;
    slope = (m / area2) * 256 + ((m % area2) * 256) / area2;
    if (slope > ((int64_t)1 << 47)) slope = (int64_t)1 << 47;
    lsb = (int64_t)1 << (r->depth_bits == 16 ? FX_Z_FRAC + 8 : FX_Z_FRAC);
    return (slope >> 16) * r->offset_factor +
           fx_shr64((slope & 0xFFFF) * r->offset_factor + lsb * r->offset_units, 16);
}

/* The triangle's pixel bounds inside the clip rectangle, in memory coordinates. */
static void fx_dirty_triangle(const fx_raster *r, const int32_t X[3], int32_t row0, int32_t row1)
{
    int32_t x0 = fx_shr32(fx_min3(X[0], X[1], X[2]), FX_SUBPIXEL_BITS);
    int32_t x1 = fx_shr32(fx_max3(X[0], X[1], X[2]), FX_SUBPIXEL_BITS) + 1;
    if (x0 < r->clip_x0) x0 = r->clip_x0;
    if (x1 > r->clip_x1) x1 = r->clip_x1;
    if (r->color_mask != 0)
        fx_dirty_add(r->dirty, x0, r->height - row1, x1, r->height - row0);
}

/* What a triangle's runs share: the facing, the division per pixel, and the colours no
 * plane gives (flat, or alpha where nothing reads it). */
static void fx_run_start(fx_frag_run *run, const fx_tri *t)
{
    uint32_t i;
    run->back = t->back;
    run->persp = t->persp;
    for (i = t->colours; i < 4; i++) {
        run->c[i] = t->rgba[0][i];
        run->dc[i] = 0;
    }
}

/* Whether plane k stays within [lo, hi] on every span, stepped as the spans step it.
 * Its values over the snapped triangle (which holds every covered centre) lie between
 * its values at the snapped vertices, dx, dy (1/256 pixel) from the reference pixel's
 * centre; a span's start is one of them rounded, and its stepped end is within n / 2
 * units of its exact value (each step rounded by at most 1/2), n at most the
 * triangle's width plus 2 pixels: margin covers that and the gradients' bits below the
 * 2^8 kept (|dx| + |dy| of the plane's units).  32-bit products: not proven for
 * gradients of 2^38 or more. */
static int fx_plane_within(const fx_tri *t, uint32_t k, const int32_t dx[3], const int32_t dy[3],
                           int64_t margin, int32_t lo, int32_t hi)
{
    const fx_plane *p = &t->plane[k];
    const int64_t lim = (int64_t)1 << 38;
    int64_t v0, v1, v2, above, below;
    int32_t gx, gy;
    if ((uint64_t)(p->gx + lim) >= (uint64_t)(2 * lim) ||
        (uint64_t)(p->gy + lim) >= (uint64_t)(2 * lim))   /* g outside [-2^38, 2^38) */
        return 0;
    gx = (int32_t)fx_shr64(p->gx, FX_SUBPIXEL_BITS);   /* floor: gx - 2^8 gx' in [0, 2^8) */
    gy = (int32_t)fx_shr64(p->gy, FX_SUBPIXEL_BITS);
    FX_HIDE_RANGE(gx);   /* else GCC keeps them in 64 bits and multiplies 64 by 64 */
    FX_HIDE_RANGE(gy);
    v0 = (int64_t)gx * dx[0] + (int64_t)gy * dy[0];
    v1 = (int64_t)gx * dx[1] + (int64_t)gy * dy[1];
    v2 = (int64_t)gx * dx[2] + (int64_t)gy * dy[2];
    /* the room above lo and below hi at the reference, less the margin (|v| < 2^58) */
    above = p->base - margin - ((int64_t)lo << FX_PLANE_FRAC);
    below = ((int64_t)hi << FX_PLANE_FRAC) - p->base - margin;
    /* every vertex's two rooms non-negative: the OR of all six has its sign bit clear */
    return ((above + v0) | (below - v0) | (above + v1) | (below - v1) | (above + v2) |
            (below - v2)) >= 0;
}

/* A linear triangle (snapped vertices X, Y) whose colour planes stay in [0, 1] and
 * depth plane in the buffer's range on every span (fx_plane_within): its spans skip
 * fx_span_colour's and fx_span_run's checks, which would find nothing.  Triangles of
 * 2^11 pixels or more across are not proven (|dx| < 2^20: products below 2^58). */
static int fx_tri_in_range(const fx_raster *r, const fx_tri *t, const int32_t X[3],
                           const int32_t Y[3])
{
    const int32_t wide = (int32_t)1 << (11 + FX_SUBPIXEL_BITS);
    int32_t w = fx_max3(X[0], X[1], X[2]) - fx_min3(X[0], X[1], X[2]);
    int32_t h = fx_max3(Y[0], Y[1], Y[2]) - fx_min3(Y[0], Y[1], Y[2]);
    int32_t dx[3], dy[3];
    int64_t margin;
    uint32_t i;
    if (t->nonlinear || w >= wide || h >= wide)
        return 0;
    for (i = 0; i < 3; i++) {
        dx[i] = X[i] - FX_SUBPIXEL_ONE / 2 - FX_SUBPIXEL_ONE * t->ri;
        dy[i] = Y[i] - FX_SUBPIXEL_ONE / 2 - FX_SUBPIXEL_ONE * t->rj;
    }
    /* n / 2 units for n = width + 2 pixels, and |dx| + |dy| <= w + h + 2 * 2^8 (vertex 0
     * lies within half a pixel of the reference centre) */
    margin = ((int64_t)((w >> FX_SUBPIXEL_BITS) + 2) << (FX_PLANE_FRAC - 1)) + w + h +
             2 * FX_SUBPIXEL_ONE;
    if ((t->planes & (1u << FX_PL_Z)) &&
        !fx_plane_within(t, FX_PL_Z, dx, dy, margin, 0,
                         (int32_t)((((uint32_t)1 << r->depth_bits) - 1u) << FX_Z_FRAC)))
        return 0;
    for (i = 0; i < t->colours; i++)
        if (!fx_plane_within(t, FX_PL_C + i, dx, dy, margin, 0, FX_C_MAX))
            return 0;
    return 1;
}

/* The two halves of a counter-clockwise triangle with snapped vertices X, Y, rows
 * [row0, row1): below the middle vertex the long edge and the lower short one bound the
 * spans, above it the long edge and the upper one.  A horizontal short edge leaves its
 * half empty: a bottom edge's row of centres belongs to the upper half, and a top edge
 * excludes its row (GL's rule). */
static void fx_scan_halves(const fx_raster *r, fx_tri *t, const int32_t X[3], const int32_t Y[3],
                           int32_t row0, int32_t row1)
{
    int32_t lo = 0, mid = 1, hi = 2, rowm, s, swaps = 0, *upper = t->upper;
    fx_walk *longw, *shortw;
    if (Y[lo] > Y[mid]) { s = lo; lo = mid; mid = s; swaps++; }
    if (Y[mid] > Y[hi]) { s = mid; mid = hi; hi = s; swaps++; }
    if (Y[lo] > Y[mid]) { s = lo; lo = mid; mid = s; swaps++; }
    /* lo, mid, hi still counter-clockwise (an even permutation) puts the middle vertex
     * right of the line lo -> hi: the long edge bounds on the left */
    if (swaps & 1) {
        longw = &t->right;
        shortw = &t->left;
    } else {
        longw = &t->left;
        shortw = &t->right;
    }
    rowm = fx_shr32(Y[mid] - 128 + 255, FX_SUBPIXEL_BITS);
    rowm = rowm < row0 ? row0 : (rowm > row1 ? row1 : rowm);
    upper[0] = X[mid];
    upper[1] = Y[mid];
    upper[2] = X[hi];
    upper[3] = Y[hi];
    fx_walk_init(longw, X[lo], Y[lo], X[hi], Y[hi], row0);
    /* the lower short edge where it has rows, else the upper one from row0 on */
    if (row0 < rowm && Y[mid] > Y[lo])
        fx_walk_init(shortw, X[lo], Y[lo], X[mid], Y[mid], row0);
    else
        rowm = row0;
    fx_scan(r, t, shortw, row0, rowm, row1);
}

void fx_raster_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1,
                        const fx_vtx *v2)
{
    fx_tri *t = &r->work->tri;
    const fx_vtx *v[3];
    int32_t X[3], Y[3], k;
    int64_t area2;
    int ccw;
    int32_t row0, row1;
    v[0] = v0;
    v[1] = v1;
    v[2] = v2;
    for (k = 0; k < 3; k++) {
        X[k] = fx_vtx_snap(v[k]->x);
        Y[k] = fx_vtx_snap(v[k]->y);
    }
    area2 = ((int64_t)X[1] - X[0]) * ((int64_t)Y[2] - Y[0]) -
            ((int64_t)X[2] - X[0]) * ((int64_t)Y[1] - Y[0]);
    ccw = area2 > 0;
    if (area2 == 0)
        return;
    if (r->cull && (r->cull_face == 2 || ((ccw == r->front_ccw) == (r->cull_face == 0))))
        return;
    if (!ccw) {
        /* rasterize counter-clockwise; the provoking vertex (v2) keeps its colour */
        const fx_vtx *s = v[1];
        int32_t sx = X[1], sy = Y[1];
        v[1] = v[2];
        v[2] = s;
        X[1] = X[2];
        Y[1] = Y[2];
        X[2] = sx;
        Y[2] = sy;
        area2 = -area2;
    }
    /* rows whose centres lie in the triangle's y extent, within the clip rectangle */
    row0 = fx_shr32(fx_min3(Y[0], Y[1], Y[2]) - 128 + 255, FX_SUBPIXEL_BITS);
    row1 = fx_shr32(fx_max3(Y[0], Y[1], Y[2]) - 128, FX_SUBPIXEL_BITS) + 1;
    if (row0 < r->clip_y0) row0 = r->clip_y0;
    if (row1 > r->clip_y1) row1 = r->clip_y1;
    if (row0 >= row1)
        return;
    fx_dirty_triangle(r, X, row0, row1);
    t->back = (uint8_t)(ccw != r->front_ccw);
    t->r = r;
    fx_tri_setup(t, v, X, Y, r->offset ? fx_offset(r, v, X, Y, area2) : 0,
                 r->smooth ? NULL : v2);
    if (r->span_kind != FX_SPAN_FILL) {
        t->in_range = (uint8_t)fx_tri_in_range(r, t, X, Y);
        fx_run_start(&r->work->run, t);
    }
    fx_scan_halves(r, t, X, Y, row0, row1);
}
