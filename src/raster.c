/* Triangle setup and scan conversion.
 *
 * Coverage: each edge i->j of the counter-clockwise (GL y-up) triangle has the edge
 * function E(X, Y) = dx * (Y - Yi) - dy * (X - Xi), positive inside, with X, Y in 1/256
 * pixel.  On a row of pixel centres E is linear in X, so every edge with dy != 0 bounds
 * the row's span from one side: the first (or one past the last) covered pixel is
 * ceil(N / D) for integers N and D that change by a constant per row.  An exact
 * quotient/remainder walk keeps it, with no division per row.  Left edges (dy < 0) and
 * bottom edges (dy == 0, dx > 0) include pixel centres on them; right and top edges do
 * not.  That is GL's rule, and makes shared edges watertight.
 *
 * Attributes: at a "knot" (every FX_RUN-th pixel of a span, and its last pixel) the
 * barycentric weights are computed exactly from the edge functions, corrected for
 * perspective, and the attributes evaluated; between knots the span function steps them
 * linearly.  Depth uses the uncorrected weights (window z is linear in window space).
 * Every value depends only on the triangle, so a triangle drawn twice with other
 * fragment state gets identical coverage and depth.
 */
#include "fx_internal.h"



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

static void fx_walk_init(fx_walk *w, int64_t n, int64_t d, int64_t dn)
{
    int64_t v = fx_ceil_div64(n, d);
    int64_t q = fx_floor_div64(dn, d);
    w->den = d;
    w->value = v;
    w->rem = v * d - n;
    w->step_q = q;
    w->step_rem = dn - q * d;
}

static void fx_walk_step(fx_walk *w)
{
    w->value += w->step_q;
    w->rem -= w->step_rem;
    if (w->rem < 0) {
        w->rem += w->den;
        w->value += 1;
    }
}

/* Edge from (xi, yi) to (xj, yj); yc is the first row's centre, 1/256 pixel. */
static void fx_edge_init(fx_edge *e, int32_t xi, int32_t yi, int32_t xj, int32_t yj, int32_t yc)
{
    int64_t dx = (int64_t)xj - xi;
    int64_t dy = (int64_t)yj - yi;
    e->a = (int32_t)-dy;
    e->b = dx * ((int64_t)yc - yi) + dy * xi;
    e->db = dx * 256;
    if (dy < 0) {
        /* inclusive: a*(256 i + 128) + b >= 0  <=>  i >= ceil(-(128 a + b) / (256 a)) */
        e->kind = 1;
        fx_walk_init(&e->walk, -(128 * (int64_t)e->a + e->b), 256 * (int64_t)e->a, -e->db);
    } else if (dy > 0) {
        /* exclusive: a*(256 i + 128) + b > 0  <=>  i < ceil((b - 128 a') / (256 a')), a' = -a */
        e->kind = -1;
        fx_walk_init(&e->walk, e->b - 128 * dy, 256 * dy, e->db);
    } else {
        e->kind = 0;
    }
}

/* A horizontal edge admits a row when E > 0, or E == 0 on a bottom edge (dx > 0). */
static int fx_edge_admits_row(const fx_edge *e)
{
    return e->b > 0 || (e->b == 0 && e->db > 0);
}

static int32_t fx_bit_length64(int64_t v) /* v >= 0 */
{
    int32_t n = 0;
    while (v > 0) {
        v >>= 1;
        n++;
    }
    return n;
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
 * finding D16), or a projective texture coordinate (q differs between the vertices). */
static int fx_tri_nonlinear(const fx_tri *t)
{
    const fx_raster *r = t->r;
    uint32_t u;
    if (!t->affine || r->fog)
        return 1;
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        if ((r->texturing & (1u << u)) &&
            (t->v[0]->tex[u][3] != t->v[1]->tex[u][3] || t->v[0]->tex[u][3] != t->v[2]->tex[u][3]))
            return 1;
    return 0;
}

/* dz/dx per pixel: the weights' x gradients are 256 a_k / area2 (a_k = E_k's step per
 * subpixel).  |dz a| < 2^55, so the sum is exact; the quotient is taken in two parts to
 * keep the 256 inside 64 bits.  Converted to the buffer's units. */
static int32_t fx_dzdx(const fx_tri *t)
{
    int64_t num = t->dz1 * t->e[1].a + t->dz2 * t->e[2].a;
    int64_t mag = num < 0 ? -num : num;
    int64_t q = (mag / t->area2) * 256 + ((mag % t->area2) * 256) / t->area2;
    int32_t d = fx_depth_units(t->r->depth_bits, fx_clamp64(q, 0, INT32_MAX));
    return num < 0 ? -d : d;
}

/* provoking: the vertex whose colour a flat triangle takes, or NULL when smooth. */
static void fx_tri_attributes(fx_tri *t, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2,
                              int64_t zoff, const fx_vtx *provoking)
{
    int32_t wmin = v0->w;
    int32_t nbits = fx_bit_length64(t->area2);
    t->shift = (uint8_t)(nbits > 31 ? nbits - 31 : 0);
    t->recip = ((int64_t)1 << 62) / (t->area2 >> t->shift);
    t->affine = v0->w == v1->w && v0->w == v2->w;
    if (v1->w < wmin) wmin = v1->w;
    if (v2->w < wmin) wmin = v2->w;
    t->q[0] = (int32_t)(((int64_t)wmin << 30) / v0->w);
    t->q[1] = (int32_t)(((int64_t)wmin << 30) / v1->w);
    t->q[2] = (int32_t)(((int64_t)wmin << 30) / v2->w);
    t->z0 = fx_offset_z(v0->z, zoff);
    t->dz1 = fx_offset_z(v1->z, zoff) - t->z0;
    t->dz2 = fx_offset_z(v2->z, zoff) - t->z0;
    t->dzdx = fx_dzdx(t);
    t->v[0] = v0;
    t->v[1] = v1;
    t->v[2] = v2;
    t->rgba[0] = provoking ? provoking->rgba : v0->rgba;
    t->rgba[1] = provoking ? provoking->rgba : v1->rgba;
    t->rgba[2] = provoking ? provoking->rgba : v2->rgba;
    t->nonlinear = (uint8_t)fx_tri_nonlinear(t);
}


/* Interpolation weights of vertices 1 and 2 at a point (vertex 0 has the rest): l
 * linear in window space (depth), m corrected for perspective (everything else). */
typedef struct fx_weights {
    int64_t l1, l2, m1, m2;
} fx_weights;

static int64_t fx_edge_at(const fx_edge *e, int32_t x)
{
    return (int64_t)e->a * x + e->b;
}

/* Weight of a vertex, 0.30, from its edge function value.  Covered centres have
 * 0 <= E <= area2 exactly; points off the triangle (the neighbours a level of detail
 * looks at) are held to [-area2 / 2, 3 area2 / 2], so |E >> shift| * recip < 2^63. */
static int64_t fx_lambda(const fx_tri *t, int64_t e)
{
    if (e < -t->area2 / 2) e = -t->area2 / 2;
    if (e > t->area2 + t->area2 / 2) e = t->area2 + t->area2 / 2;
    return fx_shr64(fx_shr64(e, t->shift) * t->recip, 32);
}

/* Perspective weights off the triangle may grow without bound: held within +-(2^30 - 1)
 * so that d1 w1 + d2 w2 < 2^63 for |d| < 2^32 (inside, w1 + w2 <= 2^30 anyway). */
static int64_t fx_weight_clamp(int64_t w)
{
    const int64_t lim = ((int64_t)1 << 30) - 1;
    return w > lim ? lim : (w < -lim ? -lim : w);
}

/* b / sum as 0.30 through r = 2^60 / sum, clamped.  |b| < 2^32 (l < 2^31, q <= 2^30);
 * b * r overflows only where |b| >= 2 sum, and there the quotient is beyond 2^31 - 12,
 * so the clamp's value is known without it.  Out of line: one copy for both weights. */
static FX_NOINLINE int64_t fx_persp_weight(int64_t b, int64_t sum, int64_t r)
{
    const int64_t lim = ((int64_t)1 << 30) - 1;
    if (b >= 2 * sum) return lim;
    if (b <= -2 * sum) return -lim;
    return fx_weight_clamp(fx_shr64(b * r, 30));
}

/* Weights at the point whose edge functions are e1, e2 (opposite vertices 1 and 2). */
static void fx_weights_at(const fx_tri *t, int64_t e1, int64_t e2, fx_weights *w)
{
    int64_t l1 = fx_lambda(t, e1), l2 = fx_lambda(t, e2);
    int64_t l0 = ((int64_t)1 << 30) - l1 - l2;
    w->l1 = w->m1 = l1;
    w->l2 = w->m2 = l2;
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

/* base + (d1 w1 + d2 w2) / 2^30, floored, for |d| < 2^32 and weights from
 * fx_weights_at (within [-2^29, 1.5 * 2^30] off the triangle): each product is below
 * 1.5 * 2^62 but their sum may not be, so the two are shifted apart and their low 30
 * bits added separately (exactly the floor of the whole sum). */
static int64_t fx_lerp2(int64_t base, int64_t d1, int64_t d2, int64_t w1, int64_t w2)
{
    const int64_t low = ((int64_t)1 << 30) - 1;
    int64_t p1 = d1 * w1, p2 = d2 * w2;
    return base + fx_shr64(p1, 30) + fx_shr64(p2, 30) + (((p1 & low) + (p2 & low)) >> 30);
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
    int64_t q = fx_attr(w, t->v[0]->tex[u][3], t->v[1]->tex[u][3], t->v[2]->tex[u][3]);
    const int64_t lim = (int64_t)1 << 56;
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
    int32_t p = 63;
    uint32_t m, k, f;
    while (p > 0 && !(v >> p))
        p--;
    /* 10 mantissa bits below the top one */
    m = p >= 10 ? (uint32_t)(v >> (p - 10)) & 1023u : (uint32_t)(v << (10 - p)) & 1023u;
    k = m >> 5;
    f = m & 31u;
    return p * (1 << FX_LOD_FRAC) +
           (int32_t)((fx_log2_table[k] * (32u - f) + fx_log2_table[k + 1u] * f + 16u) >> 5);
}

/* GL 3.8.8: lambda = log2(rho), rho = max(|d(u,v)/dx|, |d(u,v)/dy|), from the texel
 * coordinates one pixel right of and one pixel above the knot. */
static int32_t fx_lod(int64_t u, int64_t v, int64_t ux, int64_t vx, int64_t uy, int64_t vy)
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

static void fx_knot_eval(const fx_tri *t, int32_t x, fx_knot *k)
{
    const fx_raster *r = t->r;
    int64_t e1 = fx_edge_at(&t->e[1], x), e2 = fx_edge_at(&t->e[2], x);
    fx_weights w;
    uint32_t i;
    fx_weights_at(t, e1, e2, &w);
    k->z = fx_depth_units(r->depth_bits, (int32_t)fx_lerp2(t->z0, t->dz1, t->dz2, w.l1, w.l2));
    for (i = 0; i < 4; i++)
        k->c[i] = fx_clamp64(fx_attr(&w, t->rgba[0][i], t->rgba[1][i], t->rgba[2][i]), 0,
                             FX_C_MAX);
    for (i = 0; i < FX_TEXTURE_UNITS; i++) {
        if (!(r->texturing & (1u << i)))
            continue;
        fx_texcoord_at(t, &w, i, &k->u[i], &k->v[i]);
        k->lod[i] = 0;
        if (r->tex_lod & (1u << i)) {
            fx_weights wx, wy;
            int64_t ux, vx, uy, vy;
            fx_weights_at(t, e1 + 256 * (int64_t)t->e[1].a, e2 + 256 * (int64_t)t->e[2].a, &wx);
            fx_weights_at(t, e1 + t->e[1].db, e2 + t->e[2].db, &wy);
            fx_texcoord_at(t, &wx, i, &ux, &vx);
            fx_texcoord_at(t, &wy, i, &uy, &vy);
            k->lod[i] = fx_lod(k->u[i], k->v[i], ux, vx, uy, vy);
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
 * (1/64 of an 8-bit step; the 0.16 fog factor within 4), texel coordinates within 1/1024 texel (a magnified
 * high-contrast texture turns 1/64 texel into several LSB, and NEAREST flips texels
 * within that distance of an edge).  The chord error of a
 * perspective-correct value peaks near the midpoint. */
#define FX_CHORD_ERROR ((int64_t)1 << (FX_C_FRAC - 6))

static int fx_near_chord(int64_t a, int64_t b, int64_t m, int32_t k, int32_t n, int64_t tol)
{
    int64_t d = m - (a + (b - a) * k / n);
    return d <= tol && d >= -tol;
}

static int fx_chord_fits(const fx_raster *r, const fx_knot *a, const fx_knot *b,
                         const fx_knot *m, int32_t k, int32_t n)
{
    uint32_t i;
    for (i = 0; i < 4; i++)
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

/* (to - from) / n for a run of n steps; the ends meet their knots within a step's
 * rounding, and the next run starts from its knot again.  Held to +-2^26. */
static int32_t fx_step_of(int64_t from, int64_t to, int32_t n)
{
    int64_t d = to - from;
    if (d > ((int64_t)1 << 30)) d = (int64_t)1 << 30;
    if (d < -((int64_t)1 << 30)) d = -((int64_t)1 << 30);
    d = n <= FX_RUN ? fx_shr64(d * fx_recip16[n], 16) : d / n;
    return fx_clamp64(d, -((int32_t)1 << 26), (int32_t)1 << 26);
}

/* Texel coordinate at a run's start, brought near 0 by whole periods of the wrap (the
 * texture size for REPEAT, twice it for MIRRORED_REPEAT) or held to +-2^29 for
 * CLAMP_TO_EDGE, so the run's steps (at most 2^26 each, 16 of them) stay in 32 bits. */
static int32_t fx_run_texcoord(int64_t u, uint8_t wrap, uint16_t size)
{
    int64_t period = ((int64_t)size << FX_UV_FRAC) * (wrap == 2 ? 2 : 1);
    if (wrap == 1)
        return fx_clamp64(u, -((int32_t)1 << 29), (int32_t)1 << 29);
    u %= period;
    return (int32_t)(u < 0 ? u + period : u);
}

/* The run [x, x + n) from knot a to knot b, e - x pixels apart.  Depth does not follow
 * the knots: it starts from the span's first pixel (x0, z0) and steps by the triangle's
 * dz/dx, so a pixel's depth depends on the coverage only, never on how the span was cut
 * (fragment state changes the cuts), which keeps multi-pass depth invariant. */
static void fx_fill_run(const fx_raster *r, const fx_tri *t, fx_frag_run *run,
                        const fx_knot *a, const fx_knot *b, int32_t x, int32_t n,
                        int32_t steps, int32_t x0, int32_t z0)
{
    uint32_t i;
    run->x = x;
    run->n = n;
    run->z = (int32_t)((uint32_t)z0 + (uint32_t)(x - x0) * (uint32_t)t->dzdx);
    run->dz = t->dzdx;
    for (i = 0; i < 4; i++) {
        run->c[i] = a->c[i];
        run->dc[i] = fx_step_of(a->c[i], b->c[i], steps);
    }
    for (i = 0; i < FX_TEXTURE_UNITS; i++) {
        const fx_texture *tex = &r->st->unit[i].tex;
        if (!(r->texturing & (1u << i))) {
            run->u[i] = run->du[i] = run->v[i] = run->dv[i] = run->lod[i] = run->dlod[i] = 0;
            continue;
        }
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

/* Hands the span [x0, x1) of window row y to the span function: in one piece when no
 * attribute varies along it, else in runs with exact knots at both ends, short enough
 * that linear steps stay near the perspective-correct values (fx_chord_fits). */
static void fx_emit_span(const fx_raster *r, const fx_tri *t, int32_t y, int32_t x0, int32_t x1)
{
    /* the run and the knots live in the context's scratch: a and b are the run's ends,
     * m its midpoint; the three swap roles instead of being copied */
    fx_frag_run *run = &r->work->run;
    fx_knot *a = &r->work->knot[0], *b = &r->work->knot[1], *m = &r->work->knot[2], *k;
    int32_t x = x0, z0;
    fx_knot_eval(t, 256 * x + 128, a);
    z0 = a->z;
    run->y = y;
    run->back = t->back;
    if (!r->needs_knots) {
        fx_fill_run(r, t, run, a, a, x0, x1 - x0, 0, x0, a->z);
        fx_span(r, run);
        return;
    }
    while (x < x1) {
        /* the run is [x, e) with its end knot at e, or [x, x1) ending on the last pixel;
         * values linear in window space need no knots between the span's ends */
        int32_t len = t->nonlinear ? FX_RUN : x1 - x;
        int32_t e = x + len < x1 ? x + len : x1 - 1;
        int final = x + len >= x1;
        int32_t n;
        if (e != x)
            fx_knot_eval(t, 256 * e + 128, b);
        else
            *b = *a;
        /* halve the run until its midpoint sits on the chord (perspective, fog) */
        while (t->nonlinear && e - x >= 2) {
            int32_t mid = x + (e - x) / 2;
            fx_knot_eval(t, 256 * mid + 128, m);
            if (fx_chord_fits(r, a, b, m, mid - x, e - x))
                break;
            e = mid;
            k = b;
            b = m;
            m = k;
            final = 0;
        }
        n = final ? e - x + 1 : e - x;
        fx_fill_run(r, t, run, a, b, x, n, e - x, x0, z0);
        fx_span(r, run);
        x += n;
        k = a;
        a = b;
        b = k;
    }
}

static void fx_scan(const fx_raster *r, fx_tri *t, int32_t row0, int32_t row1)
{
    int32_t y, k;
    for (y = row0; y < row1; y++) {
        int32_t x0 = r->clip_x0, x1 = r->clip_x1;
        int row_ok = 1;
        for (k = 0; k < 3; k++) {
            const fx_edge *e = &t->e[k];
            if (e->kind > 0) {
                if (e->walk.value > x0) x0 = (int32_t)e->walk.value;
            } else if (e->kind < 0) {
                if (e->walk.value < x1) x1 = (int32_t)e->walk.value;
            } else if (!fx_edge_admits_row(e)) {
                row_ok = 0;
            }
        }
        if (row_ok && x0 < x1)
            fx_emit_span(r, t, y, x0, x1);
        for (k = 0; k < 3; k++) {
            fx_edge *e = &t->e[k];
            e->b += e->db;
            if (e->kind != 0)
                fx_walk_step(&e->walk);
        }
    }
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
 * where r is one LSB of the attached depth buffer.  The slope of a sliver reaches 2^61;
 * held to 2^47 it still saturates the depth (fx_offset_z) for any factor but 0: a factor
 * of one LSB gives 2^31, units add at most 2^29 (2^14 * 2^31 >> 16).  The product is
 * taken in two parts: (slope >> 16) * factor < 2^62, the low part and units < 2^48. */
static int64_t fx_offset(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1,
                         const fx_vtx *v2, int64_t area2)
{
    int64_t dz1 = (int64_t)v1->z - v0->z, dz2 = (int64_t)v2->z - v0->z;
    int64_t dx1 = (int64_t)v1->x - v0->x, dx2 = (int64_t)v2->x - v0->x;
    int64_t dy1 = (int64_t)v1->y - v0->y, dy2 = (int64_t)v2->y - v0->y;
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
static void fx_dirty_triangle(const fx_raster *r, const fx_vtx *a, const fx_vtx *b,
                              const fx_vtx *c, int32_t row0, int32_t row1)
{
    int32_t x0 = (int32_t)fx_floor_div64((int64_t)fx_min3(a->x, b->x, c->x), 256);
    int32_t x1 = (int32_t)fx_floor_div64((int64_t)fx_max3(a->x, b->x, c->x), 256) + 1;
    if (x0 < r->clip_x0) x0 = r->clip_x0;
    if (x1 > r->clip_x1) x1 = r->clip_x1;
    if (r->color_mask != 0)
        fx_dirty_add(r->dirty, x0, r->height - row1, x1, r->height - row0);
}

void fx_raster_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1,
                        const fx_vtx *v2)
{
    fx_tri *t = &r->work->tri;
    const fx_vtx *a = v0, *b = v1, *c = v2;
    int64_t area2;
    int ccw;
    int32_t row0, row1, yc;
    if (r->rec) {
        fx_record_triangle(r, v0, v1, v2);
        return;
    }
    area2 = ((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) -
            ((int64_t)c->x - a->x) * ((int64_t)b->y - a->y);
    ccw = area2 > 0;
    if (area2 == 0)
        return;
    if (r->cull && (r->cull_face == 2 || ((ccw == r->front_ccw) == (r->cull_face == 0))))
        return;
    if (!ccw) {
        /* rasterize counter-clockwise; the provoking vertex (c) keeps its colour */
        const fx_vtx *s = b;
        b = c;
        c = s;
        area2 = -area2;
    }
    /* rows whose centres lie in the triangle's y extent, within the clip rectangle */
    row0 = (int32_t)fx_ceil_div64((int64_t)fx_min3(a->y, b->y, c->y) - 128, 256);
    row1 = (int32_t)fx_floor_div64((int64_t)fx_max3(a->y, b->y, c->y) - 128, 256) + 1;
    if (row0 < r->clip_y0) row0 = r->clip_y0;
    if (row1 > r->clip_y1) row1 = r->clip_y1;
    if (row0 >= row1)
        return;
    fx_dirty_triangle(r, a, b, c, row0, row1);
    yc = 256 * row0 + 128;
    fx_edge_init(&t->e[0], b->x, b->y, c->x, c->y, yc);
    fx_edge_init(&t->e[1], c->x, c->y, a->x, a->y, yc);
    fx_edge_init(&t->e[2], a->x, a->y, b->x, b->y, yc);
    t->area2 = area2;
    t->back = (uint8_t)(ccw != r->front_ccw);
    t->r = r;
    fx_tri_attributes(t, a, b, c, r->offset ? fx_offset(r, a, b, c, area2) : 0,
                      r->smooth ? NULL : (ccw ? c : b));
    fx_scan(r, t, row0, row1);
}
