/* Clipping and the viewport transform, through the seams fx_clip_polygon and
 * fx_clip_to_window: known cuts, bit-identical vertices on shared edges, bounds on
 * extreme input, and a jittered mesh crossing the near plane and the guard band that
 * must cover every pixel exactly once under GL's fill rule. */
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

/* One pixel in the units of fx_vtx.x and .y. */
#define PX (1 << FX_VTX_FRAC)
#define VW 64
#define VH 48

static uint32_t rng_state = 2024u;
static uint32_t rnd32(void)
{
    rng_state = rng_state * 1103515245u + 12345u;
    return (rng_state >> 8) | (rng_state << 24);
}
static int32_t rnd(int32_t lo, int32_t hi)
{
    return lo + (int32_t)(rnd32() % (uint32_t)(hi - lo + 1));
}

static fx_fixed fx_of(double v) { return (fx_fixed)(v * 65536.0 + (v < 0 ? -0.5 : 0.5)); }

static fx_clip_vertex cv(double x, double y, double z, double w, int r, int g, int b, int a)
{
    fx_clip_vertex v;
    v.a[FX_ATTR_POS + 0] = fx_of(x);
    v.a[FX_ATTR_POS + 1] = fx_of(y);
    v.a[FX_ATTR_POS + 2] = fx_of(z);
    v.a[FX_ATTR_POS + 3] = fx_of(w);
    v.a[FX_ATTR_RGBA + 0] = r << 16;
    v.a[FX_ATTR_RGBA + 1] = g << 16;
    v.a[FX_ATTR_RGBA + 2] = b << 16;
    v.a[FX_ATTR_RGBA + 3] = a << 16;
    return v;
}

static void map_init(fx_viewmap *map, int32_t x, int32_t y, int32_t w, int32_t h, fx_fixed n,
                     fx_fixed f)
{
    fx_state s;
    memset(&s, 0, sizeof s);
    s.viewport.x = x;
    s.viewport.y = y;
    s.viewport.w = w;
    s.viewport.h = h;
    s.depth_near = n;
    s.depth_far = f;
    fx_viewmap_init(map, &s);
    map->user_planes = 0;
}

/* A VW x VH viewport at the origin, no user planes. */
static const fx_viewmap *small_map(void)
{
    static fx_viewmap map;
    map_init(&map, 0, 0, VW, VH, 0, FX_ONE);
    return &map;
}

static int bary_is(const fx_bary *b, int32_t b0, int32_t b1, int32_t b2)
{
    return b->b[0] == b0 && b->b[1] == b1 && b->b[2] == b2;
}

static void test_inside_unchanged(void)
{
    fx_clip_vertex tri[3];
    fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
    tri[0] = cv(-1, -1, -1, 1, 255, 0, 0, 255);
    tri[1] = cv(2, -2, 1, 1, 0, 255, 0, 255);     /* on the guard band and far plane */
    tri[2] = cv(0, 1, 0, 1, 0, 0, 255, 255);
    CHECK_EQ(fx_clip_polygon(tri, poly, scratch, small_map()), 3);
    CHECK(bary_is(&poly[0], FX_BARY_ONE, 0, 0));
    CHECK(bary_is(&poly[1], 0, FX_BARY_ONE, 0));
    CHECK(bary_is(&poly[2], 0, 0, FX_BARY_ONE));
}

/* The guard band is a window range, the same for every viewport (finding D15): a
 * vertex 4.5 viewports below a small viewport's centre is not cut, one beyond
 * FX_VTX_XY_MAX_PIXELS is, at that line. */
static void test_guard_band(void)
{
    fx_clip_vertex tri[3];
    fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
    fx_vtx v;
    double far_x = 2.0 * (FX_VTX_XY_MAX_PIXELS + 100) / VW - 1;
    uint8_t n, k;
    int on_band = 0;
    tri[0] = cv(0, 0, 0, 1, 255, 0, 0, 255);
    tri[1] = cv(1, 0, 0, 1, 0, 255, 0, 255);
    tri[2] = cv(0.5, -4.5, 0, 1, 0, 0, 255, 255);
    CHECK_EQ(fx_clip_polygon(tri, poly, scratch, small_map()), 3);
    CHECK(bary_is(&poly[2], 0, 0, FX_BARY_ONE));
    tri[2] = cv(far_x, 0.5, 0, 1, 0, 0, 255, 255);
    n = fx_clip_polygon(tri, poly, scratch, small_map());
    CHECK_EQ(n, 4);
    for (k = 0; k < n; k++) {
        fx_clip_to_window(small_map(), tri, &poly[k], 0, &v);
        CHECK(v.x <= FX_VTX_XY_MAX_PIXELS * PX);
        if (v.x >= FX_VTX_XY_MAX_PIXELS * PX - PX / 256) on_band++;   /* within 1/256 px */
    }
    CHECK_EQ(on_band, 2);
}

/* v0 beyond the near plane: both its edges are cut halfway, in the input's winding. */
static void test_near_cut(void)
{
    fx_clip_vertex tri[3];
    fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
    fx_viewmap map;
    fx_vtx v;
    const int32_t half = FX_BARY_ONE / 2;
    tri[0] = cv(0, 0, -2, 1, 255, 0, 0, 255);
    tri[1] = cv(1, 0, 0, 1, 0, 255, 0, 255);
    tri[2] = cv(0, 1, 0, 1, 0, 0, 255, 255);
    CHECK_EQ(fx_clip_polygon(tri, poly, scratch, small_map()), 4);
    CHECK(bary_is(&poly[0], half, half, 0));
    CHECK(bary_is(&poly[1], 0, FX_BARY_ONE, 0));
    CHECK(bary_is(&poly[2], 0, 0, FX_BARY_ONE));
    CHECK(bary_is(&poly[3], half, 0, half));

    map_init(&map, 0, 0, VW, VH, 0, FX_ONE);
    fx_clip_to_window(&map, tri, &poly[0], 0, &v);
    CHECK_EQ(v.x, (int32_t)(1.5 * VW / 2 * PX));
    CHECK_EQ(v.y, VH / 2 * PX);
    CHECK_EQ(v.z, 0);
    CHECK_EQ(v.w, FX_ONE);
    CHECK_EQ(v.rgba[0], 255 << 15);
    CHECK_EQ(v.rgba[1], 255 << 15);
    CHECK_EQ(v.rgba[2], 0);
    CHECK_EQ(v.rgba[3], 255 << 16);
    /* flat: the original triangle's last vertex gives the colour */
    fx_clip_to_window(&map, tri, &poly[0], 1, &v);
    CHECK_EQ(v.rgba[0], 0);
    CHECK_EQ(v.rgba[1], 0);
    CHECK_EQ(v.rgba[2], 255 << 16);
}

static void test_rejects(void)
{
    fx_clip_vertex tri[3];
    fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
    tri[0] = cv(0, 0, -3, 1, 0, 0, 0, 0);
    tri[1] = cv(1, 0, -2, 1, 0, 0, 0, 0);
    tri[2] = cv(0, 1, -5, 1, 0, 0, 0, 0);
    CHECK_EQ(fx_clip_polygon(tri, poly, scratch, small_map()), 0);
    /* all behind the eye */
    tri[0] = cv(0, 0, 0.5, -1, 0, 0, 0, 0);
    tri[1] = cv(1, 0, 0.5, -2, 0, 0, 0, 0);
    tri[2] = cv(0, 1, 0.5, -1, 0, 0, 0, 0);
    CHECK_EQ(fx_clip_polygon(tri, poly, scratch, small_map()), 0);
    /* degenerate: every vertex at w = 0 */
    tri[0] = cv(0, 0, 0, 0, 0, 0, 0, 0);
    tri[1] = cv(0, 0, 0, 0, 0, 0, 0, 0);
    tri[2] = cv(0, 0, 0, 0, 0, 0, 0, 0);
    CHECK_EQ(fx_clip_polygon(tri, poly, scratch, small_map()), 0);
}

static void test_viewport_mapping(void)
{
    fx_clip_vertex tri[3];
    fx_bary id[3];
    fx_viewmap map;
    fx_vtx v;
    memset(id, 0, sizeof id);
    id[0].b[0] = id[1].b[1] = id[2].b[2] = FX_BARY_ONE;
    tri[0] = cv(0, 0, 0, 1, 0, 0, 0, 0);
    tri[1] = cv(-2, -2, -2, 2, 0, 0, 0, 0);
    tri[2] = cv(1, -1.5, 1, 2, 0, 0, 0, 0);
    map_init(&map, 10, -20, VW, VH, 0, FX_ONE);
    fx_clip_to_window(&map, tri, &id[0], 0, &v);
    CHECK_EQ(v.x, (10 + VW / 2) * PX);
    CHECK_EQ(v.y, (-20 + VH / 2) * PX);
    CHECK_EQ(v.z, (FX_Z_MAX + 1) / 2);
    fx_clip_to_window(&map, tri, &id[1], 0, &v);
    CHECK_EQ(v.x, 10 * PX);
    CHECK_EQ(v.y, -20 * PX);
    CHECK_EQ(v.z, 0);
    CHECK_EQ(v.w, 2 * FX_ONE);
    fx_clip_to_window(&map, tri, &id[2], 0, &v);
    CHECK_EQ(v.x, (10 + VW * 3 / 4) * PX);
    CHECK_EQ(v.y, (-20 + VH / 8) * PX);
    CHECK_EQ(v.z, ((long long)FX_Z_MAX * 3 + 2) / 4);
    /* depth range [0.25, 0.75] */
    map_init(&map, 0, 0, VW, VH, FX_ONE / 4, 3 * FX_ONE / 4);
    fx_clip_to_window(&map, tri, &id[1], 0, &v);
    CHECK_EQ(v.z, (FX_Z_MAX + 2) / 4);
    fx_clip_to_window(&map, tri, &id[0], 0, &v);
    CHECK_EQ(v.z, (FX_Z_MAX + 1) / 2);
    /* reversed range, far plane maps to 0 */
    tri[0] = cv(0, 0, 1, 1, 0, 0, 0, 0);
    map_init(&map, 0, 0, VW, VH, FX_ONE, 0);
    fx_clip_to_window(&map, tri, &id[0], 0, &v);
    CHECK_EQ(v.z, 0);
}

/* Two triangles sharing edge PQ (given in opposite directions) produce the same cut
 * vertices on it, bit for bit, whatever their third vertices: the same window vertex
 * and the same weights of P and Q (window rounding alone would hide a cut computed from
 * the other end). */
static int on_edge(const fx_bary *b, int third) { return b->b[third] == 0; }

static void test_shared_edges(void)
{
    fx_viewmap map;
    int iter, mismatches = 0, edge_cuts = 0;
    map_init(&map, 0, 0, VW, VH, 0, FX_ONE);
    for (iter = 0; iter < 20000; iter++) {
        fx_clip_vertex a[3], b[3], p, q;
        fx_bary pa[FX_CLIP_MAX_VERTS], pb[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
        uint8_t na, nb, i, j, k;
        int32_t range = (iter & 1) ? (1 << 20) : (1 << 28);
        for (k = 0; k < FX_ATTR_COUNT; k++) {
            int32_t lo = k >= FX_ATTR_RGBA ? 0 : -range, hi = k >= FX_ATTR_RGBA ? FX_C_MAX : range;
            p.a[k] = rnd(lo, hi);
            q.a[k] = rnd(lo, hi);
            a[2].a[k] = rnd(lo, hi);
            b[2].a[k] = rnd(lo, hi);
        }
        a[0] = p;
        a[1] = q;
        b[0] = q;
        b[1] = p;
        if (iter & 2) {       /* rotate b: (S, Q, P) */
            fx_clip_vertex s = b[2];
            b[2] = b[1];
            b[1] = b[0];
            b[0] = s;
        }
        na = fx_clip_polygon(a, pa, scratch, &map);
        nb = fx_clip_polygon(b, pb, scratch, &map);
        for (i = 0; i < na; i++) {
            fx_vtx va;
            /* where P, Q and the third vertex sit in b */
            int found = 0, b_p = (iter & 2) ? 2 : 1, b_q = (iter & 2) ? 1 : 0;
            int b_third = (iter & 2) ? 0 : 2;
            if (!on_edge(&pa[i], 2) || pa[i].b[0] == FX_BARY_ONE || pa[i].b[1] == FX_BARY_ONE)
                continue;
            edge_cuts++;
            fx_clip_to_window(&map, a, &pa[i], 0, &va);
            for (j = 0; j < nb; j++) {
                fx_vtx vb;
                if (!on_edge(&pb[j], b_third)) continue;
                fx_clip_to_window(&map, b, &pb[j], 0, &vb);
                if (memcmp(&va, &vb, sizeof va) == 0 && pb[j].b[b_p] == pa[i].b[0]
                    && pb[j].b[b_q] == pa[i].b[1])
                    found = 1;
            }
            if (!found) mismatches++;
        }
    }
    printf("shared edges: %d cut vertices compared\n", edge_cuts);
    CHECK(edge_cuts > 1000);
    CHECK_EQ(mismatches, 0);
}

/* Any int32 input: the polygon fits, weights stay in [0, 1], window vertices stay in the
 * documented bounds (run under UBSan by make unit-san for the arithmetic). */
static void test_extremes(void)
{
    const int32_t special[] = { INT32_MIN, INT32_MIN + 1, -FX_ONE, -1, 0, 1, FX_ONE,
                                INT32_MAX - 1, INT32_MAX };
    const int32_t xy_max = FX_VTX_XY_MAX_PIXELS * PX;
    fx_viewmap map;
    int iter, bad = 0, clipped = 0;
    map_init(&map, -FX_MAX_VIEWPORT, FX_MAX_VIEWPORT, FX_MAX_VIEWPORT, FX_MAX_VIEWPORT, 0,
             FX_ONE);
    for (iter = 0; iter < 30000; iter++) {
        fx_clip_vertex tri[3];
        fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
        uint8_t n, i, k, j;
        for (i = 0; i < 3; i++) {
            for (k = 0; k < FX_ATTR_COUNT; k++) {
                uint32_t pick = rnd32() % 4u;
                if (pick == 0) tri[i].a[k] = special[rnd32() % 9u];
                else if (pick == 1) tri[i].a[k] = (int32_t)rnd32();
                else tri[i].a[k] = rnd(-(1 << 18), 1 << 18);
            }
        }
        n = fx_clip_polygon(tri, poly, scratch, &map);
        if (n > 0) clipped++;
        if (n > FX_CLIP_MAX_VERTS || n == 1 || n == 2) bad++;
        for (i = 0; i < n; i++) {
            fx_vtx v;
            for (j = 0; j < 3; j++)
                if (poly[i].b[j] < 0 || poly[i].b[j] > FX_BARY_ONE) bad++;
            fx_clip_to_window(&map, tri, &poly[i], 0, &v);
            if (v.x < -xy_max || v.x > xy_max || v.y < -xy_max || v.y > xy_max) bad++;
            if (v.z < 0 || v.z > FX_Z_MAX || v.w < FX_CLIP_W_MIN) bad++;
            for (j = 0; j < 4; j++)
                if (v.rgba[j] < 0 || v.rgba[j] > FX_C_MAX) bad++;
        }
    }
    printf("extremes: %d of 30000 triangles kept\n", clipped);
    CHECK(clipped > 100);
    CHECK_EQ(bad, 0);
}

/* GL's rule, evaluated directly at a pixel centre in 64-bit integers. */
static int covers(const fx_vtx *a, const fx_vtx *b, const fx_vtx *c, int px, int py)
{
    const fx_vtx *v[3];
    long long area = (long long)(b->x - a->x) * (c->y - a->y)
                     - (long long)(c->x - a->x) * (b->y - a->y);
    long long X = 256LL * px + 128, Y = 256LL * py + 128;
    int k;
    v[0] = a;
    v[1] = b;
    v[2] = c;
    if (area == 0) return 0;
    if (area < 0) {
        v[1] = c;
        v[2] = b;
    }
    for (k = 0; k < 3; k++) {
        const fx_vtx *p = v[k], *q = v[(k + 1) % 3];
        long long dx = q->x - p->x, dy = q->y - p->y;
        long long e = dx * (Y - p->y) - dy * (X - p->x);
        int inclusive = dy < 0 || (dy == 0 && dx > 0);
        if (e < 0 || (e == 0 && !inclusive)) return 0;
    }
    return 1;
}

static int clampi(long long v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : (int)v); }

/* Coverage is decided on the 1/256 grid the rasterizer snaps window x, y to. */
static void count_triangle(unsigned char *hits, const fx_vtx *fa, const fx_vtx *fb,
                           const fx_vtx *fc)
{
    fx_vtx sa = *fa, sb = *fb, sc = *fc;
    const fx_vtx *a = &sa, *b = &sb, *c = &sc;
    int x0, x1, y0, y1, x, y;
    sa.x = fx_vtx_snap(fa->x);
    sa.y = fx_vtx_snap(fa->y);
    sb.x = fx_vtx_snap(fb->x);
    sb.y = fx_vtx_snap(fb->y);
    sc.x = fx_vtx_snap(fc->x);
    sc.y = fx_vtx_snap(fc->y);
    x0 = clampi(((long long)(a->x < b->x ? (a->x < c->x ? a->x : c->x)
                                          : (b->x < c->x ? b->x : c->x))) / 256 - 1, 0, VW);
    x1 = clampi(((long long)(a->x > b->x ? (a->x > c->x ? a->x : c->x)
                                          : (b->x > c->x ? b->x : c->x))) / 256 + 1, 0, VW);
    y0 = clampi(((long long)(a->y < b->y ? (a->y < c->y ? a->y : c->y)
                                          : (b->y < c->y ? b->y : c->y))) / 256 - 1, 0, VH);
    y1 = clampi(((long long)(a->y > b->y ? (a->y > c->y ? a->y : c->y)
                                          : (b->y > c->y ? b->y : c->y))) / 256 + 1, 0, VH);
    for (y = y0; y < y1; y++)
        for (x = x0; x < x1; x++)
            if (covers(a, b, c, x, y)) hits[y * VW + x]++;
}

/* What fx_clip_triangle hands the rasterizer, rebuilt from the seams: the trivially
 * accepted triangle unchanged (identity weights map exactly like the direct path), a
 * clipped one as a fan. */
static void count_clipped(unsigned char *hits, const fx_viewmap *map, const fx_clip_vertex tri[3])
{
    fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
    fx_vtx v0, prev, cur;
    uint8_t n = fx_clip_polygon(tri, poly, scratch, map), k;
    if (n < 3) return;
    fx_clip_to_window(map, tri, &poly[0], 0, &v0);
    fx_clip_to_window(map, tri, &poly[1], 0, &prev);
    for (k = 2; k < n; k++) {
        fx_clip_to_window(map, tri, &poly[k], 0, &cur);
        count_triangle(hits, &v0, &prev, &cur);
        prev = cur;
    }
}

/* A tilted wall z = -2 + x / 2 seen through a 90-degree frustum covers the whole view;
 * its grid reaches behind the eye and past the guard band, interior vertices jittered. */
#define GRID 12
static void test_mesh_watertight(void)
{
    fx_context ctx;
    fx_viewmap map;
    int seed, bad = 0, near_cuts = 0;
    fx_init(&ctx);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_frustum(&ctx, -FX_ONE / 2, FX_ONE / 2, -3 * FX_ONE / 8, 3 * FX_ONE / 8, FX_ONE / 2,
               100 * FX_ONE);
    map_init(&map, 0, 0, VW, VH, 0, FX_ONE);
    for (seed = 0; seed < 20; seed++) {
        static fx_clip_vertex grid[GRID + 1][GRID + 1];
        unsigned char hits[VW * VH];
        fx_fixed proj[16];
        int i, j, k;
        fx_get_matrix(&ctx, FX_PROJECTION, proj);
        for (j = 0; j <= GRID; j++) {
            for (i = 0; i <= GRID; i++) {
                double x = -60.0 + 120.0 * i / GRID, y = -60.0 + 120.0 * j / GRID;
                fx_fixed eye[4];
                if (i > 0 && i < GRID && j > 0 && j < GRID) {
                    x += (rnd(-1000, 1000) / 1000.0) * 0.3 * 120.0 / GRID;
                    y += (rnd(-1000, 1000) / 1000.0) * 0.3 * 120.0 / GRID;
                }
                eye[0] = fx_of(x);
                eye[1] = fx_of(y);
                eye[2] = fx_of(-2.0 + x / 2);
                eye[3] = FX_ONE;
                fx_mat_transform(proj, eye, grid[j][i].a);
                for (k = 0; k < 4; k++) grid[j][i].a[FX_ATTR_RGBA + k] = FX_C_MAX;
            }
        }
        memset(hits, 0, sizeof hits);
        for (j = 0; j < GRID; j++) {
            for (i = 0; i < GRID; i++) {
                fx_clip_vertex t[3];
                /* alternate the diagonal and the winding */
                t[0] = grid[j][i];
                t[1] = grid[j][i + 1];
                t[2] = (i + j) & 1 ? grid[j + 1][i] : grid[j + 1][i + 1];
                count_clipped(hits, &map, t);
                t[0] = (i + j) & 1 ? grid[j][i + 1] : grid[j][i];
                t[1] = grid[j + 1][i];
                t[2] = grid[j + 1][i + 1];
                if (seed & 1) {
                    fx_clip_vertex s = t[0];
                    t[0] = t[2];
                    t[2] = s;
                }
                count_clipped(hits, &map, t);
                if (t[0].a[2] < -t[0].a[3] || t[1].a[2] < -t[1].a[3]) near_cuts++;
            }
        }
        for (k = 0; k < VW * VH; k++)
            if (hits[k] != 1) bad++;
    }
    CHECK(near_cuts > 0);
    CHECK_EQ(bad, 0);
}

/* A fan around a point inside the viewport whose outer vertices lie on a square 700
 * viewport half-widths out (22400 pixels, beyond the guard band): every triangle is cut
 * by the band planes, its neighbours share the cut edges, and every pixel is covered
 * exactly once (the band cuts stay watertight). */
static void test_guard_band_watertight(void)
{
    fx_viewmap map;
    unsigned char hits[VW * VH];
    fx_clip_vertex ring[16], centre;
    fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
    int k, bad = 0, cut = 0;
    uint8_t n, i;
    const double far = 700.0;
    map_init(&map, 0, 0, VW, VH, 0, FX_ONE);
    centre = cv(0.1, 0.05, 0, 1, 255, 255, 255, 255);
    for (k = 0; k < 16; k++) {
        int side = k / 4, step = k % 4;
        double u = -far + 2 * far * step / 4 + rnd(-1000, 1000) * 0.01;
        double x = side == 0 ? u : side == 1 ? far : side == 2 ? -u : -far;
        double y = side == 0 ? -far : side == 1 ? u : side == 2 ? far : -u;
        ring[k] = cv(x, y, 0, 1, 255, 255, 255, 255);
    }
    memset(hits, 0, sizeof hits);
    for (k = 0; k < 16; k++) {
        fx_clip_vertex t[3];
        t[0] = centre;
        t[1] = ring[k];
        t[2] = ring[(k + 1) % 16];
        n = fx_clip_polygon(t, poly, scratch, &map);
        for (i = 0; i < n; i++)
            if (poly[i].b[0] != FX_BARY_ONE && poly[i].b[1] != FX_BARY_ONE &&
                poly[i].b[2] != FX_BARY_ONE)
                break;
        if (i < n) cut++;           /* a vertex on a band plane, not one of t's */
        count_clipped(hits, &map, t);
    }
    for (k = 0; k < VW * VH; k++)
        if (hits[k] != 1) bad++;
    CHECK_EQ(cut, 16);
    CHECK_EQ(bad, 0);
}

/* The clipped polygon keeps the triangle's winding in window space. */
static void test_winding(void)
{
    fx_viewmap map;
    int iter, flips = 0, checked = 0;
    map_init(&map, 0, 0, VW, VH, 0, FX_ONE);
    for (iter = 0; iter < 5000; iter++) {
        fx_clip_vertex tri[3];
        fx_bary poly[FX_CLIP_MAX_VERTS], scratch[FX_CLIP_MAX_VERTS];
        fx_vtx v[FX_CLIP_MAX_VERTS];
        long long area = 0, orig;
        uint8_t n, k, i;
        for (i = 0; i < 3; i++) {
            for (k = 0; k < FX_ATTR_COUNT; k++) tri[i].a[k] = rnd(-3 * FX_ONE, 3 * FX_ONE);
            tri[i].a[3] = rnd(FX_ONE / 2, 2 * FX_ONE);   /* all in front: w > 0 */
        }
        /* orientation of the projected triangle */
        orig = (long long)((double)tri[1].a[0] / tri[1].a[3] * 65536 - (double)tri[0].a[0] / tri[0].a[3] * 65536)
                   * (long long)((double)tri[2].a[1] / tri[2].a[3] * 65536 - (double)tri[0].a[1] / tri[0].a[3] * 65536)
               - (long long)((double)tri[2].a[0] / tri[2].a[3] * 65536 - (double)tri[0].a[0] / tri[0].a[3] * 65536)
                     * (long long)((double)tri[1].a[1] / tri[1].a[3] * 65536 - (double)tri[0].a[1] / tri[0].a[3] * 65536);
        n = fx_clip_polygon(tri, poly, scratch, &map);
        if (n < 3 || n == 3) continue;
        for (k = 0; k < n; k++) fx_clip_to_window(&map, tri, &poly[k], 0, &v[k]);
        for (k = 0; k < n; k++) {
            const fx_vtx *p = &v[k], *q = &v[(k + 1) % n];
            area += (long long)p->x * q->y - (long long)q->x * p->y;
        }
        if (orig > (1LL << 36) || orig < -(1LL << 36)) {
            checked++;
            if ((area > 0) != (orig > 0)) flips++;
        }
    }
    CHECK(checked > 100);
    CHECK_EQ(flips, 0);
}

int main(void)
{
    test_inside_unchanged();
    test_near_cut();
    test_rejects();
    test_guard_band();
    test_viewport_mapping();
    test_shared_edges();
    test_extremes();
    test_mesh_watertight();
    test_guard_band_watertight();
    test_winding();
    return CHECK_END(__FILE__);
}
