/* Homogeneous clipping and the viewport transform.
 *
 * A triangle inside every plane (the common case) goes straight to the rasterizer; one
 * outside a plane with all three vertices is dropped; any other is clipped by
 * Sutherland-Hodgman against all planes in a fixed order.  A clipped vertex is held as
 * three weights of the original vertices, so the polygon buffers stay small whatever the
 * attributes, and every attribute is rebuilt from the weights only when it is mapped.
 *
 * Watertightness: an intersection depends only on the edge's two endpoints, taken from
 * the inside one, so two triangles sharing an edge cut it at the same points; the
 * weights of one triangle are those of the other permuted, and rebuilt values are exact
 * int64 sums rounded once, so the new vertices are bit-identical. */
#include <string.h>

#include "fx_internal.h"
#include "fx_xform.h"

/* Plane distance d = w_scale * w + sign * p[coord] - bias; a point is inside if d >= 0.
 * User planes (attr != 0) take d from that attribute: the eye-space distance, which is
 * affine in the clip-space interpolation parameter like every attribute.  The guard band
 * (w_scale 0) is a window range, the same for every viewport (plane_distance). */
typedef struct fx_clip_bound {
    uint8_t coord;
    int8_t sign;
    uint8_t w_scale;
    uint8_t bias;
    uint8_t attr;
} fx_clip_bound;

static const fx_clip_bound fx_planes[FX_CLIP_PLANES] = {
    { 2, 1, 1, 0, 0 },                  /* near: z >= -w */
    { 2, -1, 1, 0, 0 },                 /* far: z <= w */
    { 3, 0, 1, FX_CLIP_W_MIN, 0 },      /* w >= FX_CLIP_W_MIN: the divide by w is safe */
    { 0, 1, 0, 0, 0 },                  /* window x >= -FX_GUARD_PIXELS */
    { 0, -1, 0, 0, 0 },                 /* window x <= FX_GUARD_PIXELS */
    { 1, 1, 0, 0, 0 },                  /* window y >= -FX_GUARD_PIXELS */
    { 1, -1, 0, 0, 0 },                 /* window y <= FX_GUARD_PIXELS */
};

static const fx_clip_bound fx_user_plane_table[FX_USER_CLIP_PLANES] = {
    { 0, 0, 0, 0, FX_ATTR_UCLIP },
    { 0, 0, 0, 0, FX_ATTR_UCLIP + 1 },
};

/* The guard band: window x (o + (x / w + 1) b, o the viewport origin, b = 128 times its
 * width, in 1/256 pixel) >= -G is (G + o + b) w + b x >= 0, and <= G is (G - o - b) w -
 * b x >= 0; likewise y.  G + |o| + b <= 2^22 and b <= 2^19: |d| < 2^54.  Every viewport
 * lies inside with 2048 pixels to spare (|o| <= 2^20, 2 b <= 2^20, G = 2.5 * 2^20), so
 * no triangle with its vertices in the band is cut and its edges stay exactly those of
 * its vertices. */
static int64_t fx_plane_distance(const fx_clip_bound *pl, const int32_t p[4], const fx_viewmap *m)
{
    if (pl->w_scale == 0) {
        int64_t b = (int64_t)(pl->coord ? m->h : m->w) * 128;
        int64_t o = pl->coord ? m->y0 : m->x0;
        return ((int64_t)FX_GUARD_PIXELS * 256 + pl->sign * (o + b)) * p[3] +
               pl->sign * b * p[pl->coord];
    }
    return (int64_t)pl->w_scale * p[3] + (int64_t)pl->sign * p[pl->coord] - pl->bias;
}

/* Bit k set: v is outside frustum plane k; bit FX_CLIP_PLANES + k: outside enabled user
 * plane k. */
static uint16_t fx_outcode(const fx_clip_vertex *v, const fx_viewmap *m)
{
    uint16_t code = 0;
    uint8_t k;
    for (k = 0; k < FX_CLIP_PLANES; k++)
        if (fx_plane_distance(&fx_planes[k], &v->a[FX_ATTR_POS], m) < 0)
            code = (uint16_t)(code | (1u << k));
    for (k = 0; k < FX_USER_CLIP_PLANES; k++)
        if ((m->user_planes & (1u << k)) && v->a[FX_ATTR_UCLIP + k] < 0)
            code = (uint16_t)(code | (1u << (FX_CLIP_PLANES + k)));
    return code;
}

/* Attributes first .. first + count - 1 of polygon vertex b.  Weights stay in
 * [0, FX_BARY_ONE] (each is a rounded interpolation between two such weights), so the
 * three products sum below 3 * 2^61; the exact sum is rounded once.  The original
 * vertices come back exactly. */
static void fx_bary_attrs(const fx_clip_vertex tri[3], const fx_bary *b, uint8_t first,
                       uint8_t count, int32_t *out)
{
    uint8_t j;
    for (j = first; j < first + count; j++) {
        int64_t sum = (int64_t)b->b[0] * tri[0].a[j] + (int64_t)b->b[1] * tri[1].a[j]
                      + (int64_t)b->b[2] * tri[2].a[j];
        out[j - first] = fx_sat32(fx_shr64(sum + (FX_BARY_ONE / 2), 30));
    }
}

static int64_t fx_bary_distance(const fx_clip_vertex tri[3], const fx_clip_bound *pl,
                             const fx_bary *b, const fx_viewmap *m)
{
    int32_t p[4];
    if (pl->attr != 0) {
        fx_bary_attrs(tri, b, pl->attr, 1, p);
        return p[0];
    }
    fx_bary_attrs(tri, b, FX_ATTR_POS, 4, p);
    return fx_plane_distance(pl, p, m);
}

/* Appends b to the polygon unless it is full (only rounding-only crossings can get
 * there, see FX_CLIP_MAX_VERTS); returns the new count. */
static uint8_t fx_emit(fx_bary *poly, uint8_t n, const fx_bary *b)
{
    if (n >= FX_CLIP_MAX_VERTS) return n;
    poly[n] = *b;
    return (uint8_t)(n + 1u);
}

/* Appends the point where edge inside -> outside meets the plane (d_in > 0 > d_out):
 * t = d_in / (d_in - d_out) in S1.30, then each weight moves from the inside vertex by t
 * towards the outside one.  Both terms are halved until the divisor is below 2^33, so
 * d_in << 30 fits: only guard-band distances (up to 2^54) need it, and there t keeps
 * 30 bits. */
static uint8_t fx_emit_crossing(fx_bary *poly, uint8_t n, const fx_bary *in, int64_t d_in,
                             const fx_bary *out, int64_t d_out)
{
    fx_bary cut;
    int64_t den = d_in - d_out, t;
    uint8_t k;
    while (den >= ((int64_t)1 << 33)) {
        d_in >>= 1;
        den >>= 1;
    }
    t = fx_div_round64(d_in * FX_BARY_ONE, den);
    for (k = 0; k < 3; k++) {
        int64_t step = t * ((int64_t)out->b[k] - in->b[k]);
        cut.b[k] = in->b[k] + (int32_t)fx_shr64(step + (FX_BARY_ONE / 2), 30);
    }
    return fx_emit(poly, n, &cut);
}

/* One Sutherland-Hodgman pass: the n-vertex polygon `in` against plane pl into `out`.
 * A vertex on the plane counts as inside and adds no crossing, so no duplicates appear.
 * Returns the new count. */
static uint8_t fx_clip_pass(const fx_clip_vertex tri[3], const fx_clip_bound *pl, const fx_bary *in,
                         uint8_t n, fx_bary *out, const fx_viewmap *map)
{
    int64_t d_first = fx_bary_distance(tri, pl, &in[0], map);
    int64_t d_cur = d_first;
    uint8_t m = 0, k;
    for (k = 0; k < n; k++) {
        uint8_t next = (uint8_t)(k + 1u < n ? k + 1u : 0u);
        int64_t d_next = next != 0 ? fx_bary_distance(tri, pl, &in[next], map) : d_first;
        if (d_cur >= 0) m = fx_emit(out, m, &in[k]);
        if (d_cur > 0 && d_next < 0) m = fx_emit_crossing(out, m, &in[k], d_cur, &in[next], d_next);
        else if (d_cur < 0 && d_next > 0)
            m = fx_emit_crossing(out, m, &in[next], d_next, &in[k], d_cur);
        d_cur = d_next;
    }
    return m;
}

/* Plane k of the clipping order (the frustum's, then the user planes), NULL for a user
 * plane not enabled. */
static const fx_clip_bound *fx_clip_plane_at(const fx_viewmap *map, uint8_t k)
{
    if (k < FX_CLIP_PLANES)
        return &fx_planes[k];
    if (map->user_planes & (1u << (k - FX_CLIP_PLANES)))
        return &fx_user_plane_table[k - FX_CLIP_PLANES];
    return NULL;
}

uint8_t fx_clip_polygon(const fx_clip_vertex tri[3], fx_bary poly[FX_CLIP_MAX_VERTS],
                        fx_bary scratch[FX_CLIP_MAX_VERTS], const fx_viewmap *map)
{
    fx_bary *in = scratch, *out = poly, *swap;
    uint8_t n = 3, k;
    memset(scratch, 0, 3 * sizeof scratch[0]);
    scratch[0].b[0] = FX_BARY_ONE;
    scratch[1].b[1] = FX_BARY_ONE;
    scratch[2].b[2] = FX_BARY_ONE;
    for (k = 0; k < FX_CLIP_PLANES + FX_USER_CLIP_PLANES; k++) {
        const fx_clip_bound *pl = fx_clip_plane_at(map, k);
        if (pl == NULL)
            continue;
        n = fx_clip_pass(tri, pl, in, n, out, map);
        if (n < 3) return 0;
        swap = in;
        in = out;
        out = swap;
    }
    /* the last pass wrote `in` */
    if (in != poly)
        memcpy(poly, in, (size_t)n * sizeof poly[0]);
    return n;
}

/* ---- viewport transform ------------------------------------------------------------ */

void fx_viewmap_init(fx_viewmap *map, const fx_state *state)
{
    const fx_rect *v = &state->viewport;
    map->x0 = fx_clamp32(v->x, -FX_MAX_VIEWPORT, FX_MAX_VIEWPORT) * 256;
    map->y0 = fx_clamp32(v->y, -FX_MAX_VIEWPORT, FX_MAX_VIEWPORT) * 256;
    map->w = fx_clamp32(v->w, 0, FX_MAX_VIEWPORT);
    map->h = fx_clamp32(v->h, 0, FX_MAX_VIEWPORT);
    map->depth_near = fx_clamp32(state->depth_near, 0, FX_ONE);
    map->depth_far = fx_clamp32(state->depth_far, 0, FX_ONE);
}

/* Window coordinate o + (n / w) * size / 2 in 1/2^FX_VTX_FRAC pixel, n = c + w, o the
 * viewport origin in 1/256 pixel, w below 2^28 (fx_window_xyz): n * size is held to
 * +-2^46 (guard-band vertices need 2^44), so times 2^15 it stays below 2^62.  The
 * result is held to the guard band, which only vertices moved off it by the rounding
 * of an intersection can leave. */
static int32_t fx_map_axis(int32_t o, int64_t n, int64_t w, int32_t size)
{
    const int64_t lim = (int64_t)FX_GUARD_PIXELS << FX_VTX_FRAC;
    const int64_t big = (int64_t)1 << 46;
    int64_t q, p = n * size;
    p = p < -big ? -big : (p > big ? big : p);
    q = (int64_t)o * (1 << (FX_VTX_FRAC - 8)) +
        fx_div_round64(p * ((int64_t)1 << (FX_VTX_FRAC - 1)), w);
    return (int32_t)(q < -lim ? -lim : (q > lim ? lim : q));
}

/* Window depth n + (z / w + 1) / 2 * (f - n) in FX_Z units.  First as a fraction of
 * 2^32: z + w held to +-2^31 (inside the near and far planes it is below 2 w), times
 * |f - n| <= 2^16 and 2^15 stays below 2^63; clamped to [0, 1], then scaled by
 * FX_Z_MAX < 2^31, again below 2^63. */
static int32_t fx_map_depth(const fx_viewmap *m, int64_t zw, int64_t w)
{
    const int64_t one = (int64_t)1 << 32;
    int64_t span, frac;
    zw = zw < -one / 2 ? -one / 2 : (zw > one / 2 ? one / 2 : zw);
    span = zw * (m->depth_far - m->depth_near) * 32768;
    frac = ((int64_t)m->depth_near << 16) + fx_div_round64(span, w);
    if (frac < 0) frac = 0;
    if (frac > one) frac = one;
    return (int32_t)(((uint64_t)frac * (uint64_t)FX_Z_MAX + ((uint64_t)1 << 31)) >> 32);
}

/* The homogeneous position is scale-free: all four are shifted down (floor) until w is
 * below 2^28, which keeps 27 significant bits of w, and x, y, z held far beyond the
 * guard band so no product overflows. */
void fx_window_xyz(const fx_viewmap *map, const int64_t c[4], int32_t out[3])
{
    int64_t v[4];
    unsigned k = 0, j;
    const int64_t big = (int64_t)1 << 44;
    if (c[3] <= 0) {
        out[0] = out[1] = out[2] = 0;
        return;
    }
    while ((c[3] >> k) >= ((int64_t)1 << 28)) k++;
    for (j = 0; j < 4; j++) {
        v[j] = fx_shr64(c[j], k);
        if (j < 3) v[j] = v[j] < -big ? -big : (v[j] > big ? big : v[j]);
    }
    for (j = 0; j < 2; j++)
        out[j] = fx_map_axis(j ? map->y0 : map->x0, v[j] + v[3], v[3], j ? map->h : map->w);
    out[2] = fx_map_depth(map, v[2] + v[3], v[3]);
}

/* Clip-space vertex v to window coordinates, colour taken from `colour`; x, y, z from
 * the precise clip position c when given, else from v's position with w below
 * FX_CLIP_W_MIN (rounding of a cut on that plane) raised to it; w as given (the
 * triangle's scale), at least 1. */
static void fx_map_vertex(const fx_viewmap *m, const fx_clip_vertex *v,
                       const fx_clip_vertex *colour, const int64_t *c, int64_t w, fx_vtx *out)
{
    const int32_t *p = &v->a[FX_ATTR_POS];
    const int64_t c16[4] = { p[0], p[1], p[2], p[3] < FX_CLIP_W_MIN ? FX_CLIP_W_MIN : p[3] };
    int32_t xyz[3];
    uint8_t k;
    fx_window_xyz(m, c != NULL ? c : c16, xyz);
    out->x = xyz[0];
    out->y = xyz[1];
    out->z = xyz[2];
    out->w = w < 1 ? 1 : fx_sat32(w);
    for (k = 0; k < 4; k++) out->rgba[k] = fx_clamp32(colour->a[FX_ATTR_RGBA + k], 0, FX_C_MAX);
    memcpy(out->tex, &v->a[FX_ATTR_TEX], sizeof out->tex);
    out->fog = v->a[FX_ATTR_FOG];
}

/* The scale of a triangle's w: FX_W_FRAC - s fraction bits, s the smallest shift that
 * brings the largest original w below 2^30 (every w of its clipped polygon is a convex
 * combination of those); S15.16 (s = 14) without precise positions. */
static unsigned fx_w_shift(const fx_win_pos *win)
{
    int64_t big = 0;
    unsigned s = 0;
    uint8_t k;
    if (win == NULL) return FX_W_FRAC - 16;
    for (k = 0; k < 3; k++)
        if (win[k].c[3] > big) big = win[k].c[3];
    while ((big >> s) >= ((int64_t)1 << 30)) s++;
    return s;
}

/* v / 2^s rounded (half up); s < 0 multiplies. */
static int64_t fx_round_shift(int64_t v, int s)
{
    if (s <= 0) return v * ((int64_t)1 << -s);
    return fx_shr64(v + ((int64_t)1 << (s - 1)), (unsigned)s);
}

/* Polygon vertex b of tri to window coordinates, w with FX_W_FRAC - ws fraction bits.
 * With win, its position comes from the precise clip positions of the vertices it
 * weighs: those are shifted down together until they fit int32 (a shift that depends
 * only on them, so a cut on an edge two triangles share comes out the same in both),
 * weighed like every attribute (below 3 * 2^61) and mapped; an original vertex is mapped
 * from its own position. */
static void fx_clip_to_window_at(const fx_viewmap *map, const fx_clip_vertex tri[3],
                           const fx_bary *b, int flat, const fx_win_pos *win, unsigned ws,
                           fx_vtx *out)
{
    fx_clip_vertex v;
    int64_t c[4] = { 0, 0, 0, 0 }, w, big = 0;
    const int64_t *pc = NULL;
    unsigned sc = 0;
    uint8_t k, j;
    fx_bary_attrs(tri, b, 0, FX_ATTR_COUNT, v.a);
    w = fx_round_shift(v.a[FX_ATTR_POS + 3], (int)ws - (FX_W_FRAC - 16));
    for (k = 0; k < 3 && win != NULL; k++)
        for (j = 0; j < 4 && b->b[k] != 0; j++) {
            int64_t a = win[k].c[j] < 0 ? -win[k].c[j] : win[k].c[j];
            if (a > big) big = a;
        }
    while ((big >> sc) > INT32_MAX) sc++;
    for (j = 0; j < 4 && win != NULL; j++)
        for (k = 0; k < 3; k++) c[j] += (int64_t)b->b[k] * fx_shr64(win[k].c[j], sc);
    if (c[3] > 0) {
        pc = c;
        w = fx_round_shift(c[3], FX_W_FRAC - (int)sc + (int)ws);
    }
    for (k = 0; k < 3 && win != NULL; k++)
        if (b->b[k] == FX_BARY_ONE) {       /* an original vertex: its own position */
            pc = win[k].c;
            w = fx_round_shift(pc[3], (int)ws);
        }
    fx_map_vertex(map, &v, flat ? &tri[2] : &v, pc, w, out);
}

void fx_clip_to_window(const fx_viewmap *map, const fx_clip_vertex tri[3], const fx_bary *b,
                       int flat, fx_vtx *out)
{
    fx_clip_to_window_at(map, tri, b, flat, NULL, FX_W_FRAC - 16, out);
}

/* ---- to the rasterizer ------------------------------------------------------------- */

static void fx_raster_unclipped(const fx_raster *r, const fx_viewmap *m,
                             const fx_clip_vertex tri[3], const fx_win_pos *win, fx_vtx v[3])
{
    unsigned ws = fx_w_shift(win);
    uint8_t k;
    for (k = 0; k < 3; k++)
        fx_map_vertex(m, &tri[k], &tri[k], win ? win[k].c : NULL,
                   win ? fx_round_shift(win[k].c[3], (int)ws) : tri[k].a[FX_ATTR_POS + 3], &v[k]);
    fx_submit_triangle(r, &v[0], &v[1], &v[2]);
}

/* The polygon as a fan from its first vertex, in its winding, through window vertices
 * v[3].  Slots 1 and 2 alternate as the fan's previous and current vertex. */
static void fx_raster_fan(const fx_raster *r, const fx_viewmap *m, const fx_clip_vertex tri[3],
                       const fx_bary *poly, uint8_t n, const fx_win_pos *win, fx_vtx v[3])
{
    int flat = !r->smooth;
    unsigned ws = fx_w_shift(win);
    uint8_t k, prev = 1, cur = 2;
    fx_clip_to_window_at(m, tri, &poly[0], flat, win, ws, &v[0]);
    fx_clip_to_window_at(m, tri, &poly[1], flat, win, ws, &v[1]);
    for (k = 2; k < n; k++) {
        fx_clip_to_window_at(m, tri, &poly[k], flat, win, ws, &v[cur]);
        fx_submit_triangle(r, &v[0], &v[prev], &v[cur]);
        prev = cur;
        cur = (uint8_t)(3u - cur);
    }
}

/* The polygons live in the context's scratch (fx_work); the window vertices handed to
 * the rasterizer share memory with the clipper's second polygon, dead once clipping is
 * done. */
void fx_clip_triangle_at(const fx_raster *r, const fx_viewmap *map,
                         const fx_clip_vertex tri[3], const fx_win_pos win[3])
{
    fx_bary *poly = r->work->poly;
    fx_bary *scratch_poly = r->work->clip_scratch.poly;
    fx_vtx *window = r->work->clip_scratch.window;
    uint16_t c0 = fx_outcode(&tri[0], map);
    uint16_t c1 = fx_outcode(&tri[1], map);
    uint16_t c2 = fx_outcode(&tri[2], map);
    uint8_t n;
    if ((c0 & c1 & c2) != 0) return;
    if ((c0 | c1 | c2) == 0) {
        fx_raster_unclipped(r, map, tri, win, window);
        return;
    }
    n = fx_clip_polygon(tri, poly, scratch_poly, map);
    if (n >= 3) fx_raster_fan(r, map, tri, poly, n, win, window);
}

void fx_clip_triangle(const fx_raster *r, const fx_viewmap *map, const fx_clip_vertex tri[3])
{
    fx_clip_triangle_at(r, map, tri, NULL);
}

#if FX_CFG_LINES
/* The segment v[0] -> v[1] (v[2] a copy of v[1]: the triangle helpers take three, and
 * flat colour comes from v[2]) cut at each plane it crosses, from the inside end as a
 * triangle's edge is, so a strip's segments meet at bit-identical vertices. */
uint32_t fx_clip_line_at(const fx_raster *r, const fx_viewmap *map, const fx_clip_vertex v[3],
                         const fx_win_pos win[3], uint32_t stipple)
{
    fx_bary end[2], cut;
    fx_vtx *window = r->work->clip_scratch.window;
    unsigned ws = fx_w_shift(win);
    uint16_t c0 = fx_outcode(&v[0], map), c1 = fx_outcode(&v[1], map);
    uint8_t k;
    if ((c0 & c1) != 0)
        return stipple;
    memset(end, 0, sizeof end);
    end[0].b[0] = FX_BARY_ONE;
    end[1].b[1] = FX_BARY_ONE;
    for (k = 0; (c0 | c1) != 0 && k < FX_CLIP_PLANES + FX_USER_CLIP_PLANES; k++) {
        const fx_clip_bound *pl = fx_clip_plane_at(map, k);
        int64_t d0, d1;
        if (pl == NULL)
            continue;
        d0 = fx_bary_distance(v, pl, &end[0], map);
        d1 = fx_bary_distance(v, pl, &end[1], map);
        if ((d0 < 0 && d1 <= 0) || (d1 < 0 && d0 <= 0))
            return stipple;     /* outside, or touching the plane at one point */
        if (d0 < 0) {
            (void)fx_emit_crossing(&cut, 0, &end[1], d1, &end[0], d0);
            end[0] = cut;
        } else if (d1 < 0) {
            (void)fx_emit_crossing(&cut, 0, &end[0], d0, &end[1], d1);
            end[1] = cut;
        }
    }
    fx_clip_to_window_at(map, v, &end[0], !r->smooth, win, ws, &window[0]);
    fx_clip_to_window_at(map, v, &end[1], !r->smooth, win, ws, &window[1]);
    return fx_submit_line(r, &window[0], &window[1], stipple);
}

/* A point is kept whole or dropped: its vertex inside the view volume (|x|, |y|, |z| <=
 * w, w >= FX_CLIP_W_MIN) and every enabled user plane. */
void fx_clip_point_at(const fx_raster *r, const fx_viewmap *map, const fx_clip_vertex v[3],
                      const fx_win_pos win[3])
{
    const int32_t *p = &v[0].a[FX_ATTR_POS];
    fx_vtx *window = r->work->clip_scratch.window;
    uint8_t k;
    if (fx_outcode(&v[0], map) != 0)
        return;
    for (k = 0; k < 2; k++)
        if (p[k] > p[3] || p[k] < -p[3])
            return;
    fx_map_vertex(map, &v[0], &v[0], win[0].c, fx_round_shift(win[0].c[3], (int)fx_w_shift(win)),
               &window[0]);
    fx_submit_point(r, &window[0]);
}
#endif
