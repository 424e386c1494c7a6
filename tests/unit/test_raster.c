/* Rasterizer: fill rule against a brute-force edge-function reference, watertight
 * meshes, attribute interpolation, depth invariance, fast span == general span. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define W 64
#define H 48

static uint8_t color_mem[W * H * 4];
static uint32_t depth_mem[W * H];

static void setup(fx_context *ctx, fx_format cf)
{
    fx_buffer cb, db;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&cb, cf, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&db, FX_DEPTH24, W, H, depth_mem, sizeof depth_mem), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &cb);
    fx_attach(ctx, FX_DEPTH, &db);
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

/* A window vertex at x, y in 1/256 pixel (the coverage grid). */
static fx_vtx vtx(int32_t x, int32_t y, uint8_t r, uint8_t g, uint8_t b)
{
    fx_vtx v;
    memset(&v, 0, sizeof v);
    v.x = x * (1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS));
    v.y = y * (1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS));
    v.z = FX_Z_MAX / 2;
    v.w = FX_ONE;
    v.rgba[0] = (int32_t)r << 16;
    v.rgba[1] = (int32_t)g << 16;
    v.rgba[2] = (int32_t)b << 16;
    v.rgba[3] = 255 << 16;
    return v;
}

/* GL's rule, evaluated directly at a pixel centre in 64-bit integers. */
static int covers(const fx_vtx *a, const fx_vtx *b, const fx_vtx *c, int px, int py)
{
    const int sub = 1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS);
    long long vx[3], vy[3], area, X = 256LL * px + 128, Y = 256LL * py + 128;
    int k, o[3] = { 0, 1, 2 };
    vx[0] = a->x / sub; vy[0] = a->y / sub;
    vx[1] = b->x / sub; vy[1] = b->y / sub;
    vx[2] = c->x / sub; vy[2] = c->y / sub;
    area = (vx[1] - vx[0]) * (vy[2] - vy[0]) - (vx[2] - vx[0]) * (vy[1] - vy[0]);
    if (area == 0) return 0;
    if (area < 0) { o[1] = 2; o[2] = 1; }
    for (k = 0; k < 3; k++) {
        int p = o[k], q = o[(k + 1) % 3];
        long long dx = vx[q] - vx[p], dy = vy[q] - vy[p];
        long long e = dx * (Y - vy[p]) - dy * (X - vx[p]);
        int inclusive = dy < 0 || (dy == 0 && dx > 0);
        if (e < 0 || (e == 0 && !inclusive)) return 0;
    }
    return 1;
}

static int lit(int px, int py)
{
    const uint8_t *p = color_mem + ((H - 1 - py) * W + px) * 4;
    return p[0] | p[1] | p[2];
}

static void test_fill_rule_random(void)
{
    fx_context ctx;
    fx_raster r;
    int t, px, py, bad = 0;
    srand(7);
    for (t = 0; t < 400; t++) {
        fx_vtx a, b, c;
        int32_t span = t < 200 ? 256 * 4 : 256 * 70; /* small and large (clipped) */
        setup(&ctx, FX_RGBA8888);
        a = vtx(rand() % span - span / 8, rand() % span - span / 8, 255, 255, 255);
        b = vtx(rand() % span - span / 8, rand() % span - span / 8, 255, 255, 255);
        c = vtx(rand() % span - span / 8, rand() % span - span / 8, 255, 255, 255);
        if (t % 3 == 0) { b.y = a.y; }         /* horizontal edges */
        if (t % 5 == 0) { c.x = b.x; }         /* vertical edges */
        if (t % 7 == 0) { a.x &= ~0xFFFF; a.y = (a.y & ~0xFFFF) + 0x8000; } /* on centres */
        CHECK(fx_raster_begin(&ctx, &r, 1));
        fx_raster_triangle(&r, &a, &b, &c);
        for (py = 0; py < H; py++)
            for (px = 0; px < W; px++)
                if ((lit(px, py) != 0) != covers(&a, &b, &c, px, py))
                    bad++;
    }
    CHECK_EQ(bad, 0);
}

/* A jittered grid of quads split into triangles: every centre inside exactly once. */
static void test_watertight_mesh(void)
{
    enum { N = 6 };
    static int count[W * H];
    fx_context ctx;
    fx_raster r;
    int32_t gx[N + 1][N + 1], gy[N + 1][N + 1];
    int i, j, px, py, over = 0, under = 0;
    srand(3);
    for (i = 0; i <= N; i++)
        for (j = 0; j <= N; j++) {
            int jit = (i > 0 && i < N && j > 0 && j < N) ? 1 : 0;
            gx[i][j] = i * 256 * W / N + jit * (rand() % 600 - 300);
            gy[i][j] = j * 256 * H / N + jit * (rand() % 600 - 300);
        }
    memset(count, 0, sizeof count);
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            fx_vtx q[4];
            int k;
            q[0] = vtx(gx[i][j], gy[i][j], 255, 0, 0);
            q[1] = vtx(gx[i + 1][j], gy[i + 1][j], 255, 0, 0);
            q[2] = vtx(gx[i + 1][j + 1], gy[i + 1][j + 1], 255, 0, 0);
            q[3] = vtx(gx[i][j + 1], gy[i][j + 1], 255, 0, 0);
            for (k = 0; k < 2; k++) {
                setup(&ctx, FX_RGBA8888);
                CHECK(fx_raster_begin(&ctx, &r, 1));
                if (k == 0) fx_raster_triangle(&r, &q[0], &q[1], &q[2]);
                else fx_raster_triangle(&r, &q[0], &q[3], &q[2]); /* clockwise one too */
                for (py = 0; py < H; py++)
                    for (px = 0; px < W; px++)
                        count[py * W + px] += lit(px, py) != 0;
            }
        }
    for (i = 0; i < W * H; i++) {
        if (count[i] > 1) over++;
        if (count[i] < 1) under++;
    }
    CHECK_EQ(over, 0);
    CHECK_EQ(under, 0);
}

static void test_smooth_and_flat(void)
{
    fx_context ctx;
    fx_raster r;
    fx_vtx a = vtx(0, 0, 255, 0, 0), b = vtx(256 * W, 0, 0, 255, 0), c = vtx(0, 256 * H, 0, 0, 255);
    const uint8_t *p;
    setup(&ctx, FX_RGBA8888);
    CHECK(fx_raster_begin(&ctx, &r, 1));
    fx_raster_triangle(&r, &a, &b, &c);
    /* pixel (0,0): centre (0.5, 0.5): weights b = 0.5/64, c = 0.5/48 */
    p = color_mem + ((H - 1) * W) * 4;
    CHECK_EQ(p[0], 250);
    CHECK_EQ(p[1], 2);
    CHECK_EQ(p[2], 3);
    CHECK_EQ(p[3], 255);
    fx_shade_model(&ctx, FX_FLAT);
    CHECK(fx_raster_begin(&ctx, &r, 1));
    fx_raster_triangle(&r, &a, &b, &c);
    CHECK_EQ(p[0], 0);
    CHECK_EQ(p[2], 255);  /* the last vertex provokes */
}

static void test_depth_invariance(void)
{
    fx_context ctx;
    fx_raster r;
    int px, py, drawn = 0, equal_hits = 0;
    fx_vtx a = vtx(310, 77, 255, 255, 255), b = vtx(15000, 3000, 255, 255, 255),
           c = vtx(4000, 11000, 255, 255, 255);
    a.z = 100;
    b.z = FX_Z_MAX - 5;
    c.z = FX_Z_MAX / 3;
    a.w = FX_ONE / 3;   /* perspective: the colour runs are cut by the chord test */
    b.w = 4 * FX_ONE;
    a.fog = 0;
    b.fog = 5 * FX_ONE;
    c.fog = FX_ONE;
    setup(&ctx, FX_RGBA8888);
    fx_enable(&ctx, FX_DEPTH_TEST);
    CHECK(fx_raster_begin(&ctx, &r, 1));
    fx_raster_triangle(&r, &a, &b, &c);
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++)
            drawn += lit(px, py) != 0;
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_depth_func(&ctx, FX_EQUAL);
    fx_shade_model(&ctx, FX_FLAT);
    /* EXP fog makes the spans cut into shorter runs: depth must not notice */
    fx_enable(&ctx, FX_FOG);
    fx_fog_params(&ctx, FX_ONE * 3, 0, FX_ONE);
    fx_fog_color(&ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    CHECK(fx_raster_begin(&ctx, &r, 1));
    fx_raster_triangle(&r, &a, &b, &c);
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++)
            equal_hits += lit(px, py) != 0;
    CHECK(drawn > 100);
    CHECK_EQ(equal_hits, drawn);
}

/* Every specialised span gives the bytes of the general one: each colour format, depth
 * none / 16 / 24 under each function, blending off / alpha / additive, flat and smooth,
 * over random triangles on random contents (colour and depth compared). */
static void test_fast_equals_general(void)
{
    static uint8_t ref_color[W * H * 4], start_color[W * H * 4];
    static uint8_t stencil_mem[2 * (W / 8) * H], ref_stencil[sizeof stencil_mem];
    static uint32_t ref_depth[W * H], start_depth[W * H];
    static const fx_format formats[4] = { FX_RGB565, FX_RGB565_BE, FX_RGBA8888, FX_XRGB8888 };
    int f, d, b, sm, st, t, i, bad = 0;
    srand(5);
    for (i = 0; i < W * H * 4; i++) start_color[i] = (uint8_t)rand();
    for (i = 0; i < W * H; i++) start_depth[i] = (uint32_t)rand() & 0xFFFFFFu;
    for (f = 0; f < 4; f++)
        for (d = 0; d < 3; d++)
            for (b = 0; b < 3; b++)
                for (sm = 0; sm < 4; sm++) {
                    int pass;
                    st = sm >= 2;          /* stencil: with depth and without blending */
                    if (st && (d == 0 || b != 0))
                        continue;
                    for (pass = 0; pass < 2; pass++) {
                        fx_context ctx;
                        fx_raster r;
                        fx_buffer cb, db;
                        srand(100 + f * 36 + d * 12 + b * 4 + sm);
                        memcpy(color_mem, start_color, sizeof color_mem);
                        memset(stencil_mem, 0x3C, sizeof stencil_mem);
                        memcpy(depth_mem, start_depth, sizeof depth_mem);
                        fx_init(&ctx);
                        fx_buffer_init(&cb, formats[f], W, H, color_mem, sizeof color_mem);
                        fx_buffer_init(&db, d == 1 ? FX_DEPTH16 : FX_DEPTH24, W, H, depth_mem,
                                       sizeof depth_mem);
                        fx_attach(&ctx, FX_COLOR_BACK, &cb);
                        fx_attach(&ctx, FX_DEPTH, &db);
                        if (st) {
                            fx_buffer sb;
                            fx_buffer_init(&sb, FX_STENCIL1 + 1, W, H, stencil_mem,
                                           sizeof stencil_mem);
                            fx_attach(&ctx, FX_STENCIL, &sb);
                            fx_enable(&ctx, FX_STENCIL_TEST);
                        }
                        fx_viewport(&ctx, 0, 0, W, H);
                        if (d) fx_enable(&ctx, FX_DEPTH_TEST);
                        if (b) fx_enable(&ctx, FX_BLEND);
                        if (b == 1) fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
                        if (b == 2) fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
                        fx_shade_model(&ctx, (sm & 1) ? FX_SMOOTH : FX_FLAT);
                        fx_force_general_spans(&ctx, pass);
                        for (t = 0; t < 40; t++) {
                            fx_vtx v[3];
                            int k;
                            fx_depth_func(&ctx, (fx_enum)(FX_NEVER + t % 8));
                            fx_depth_mask(&ctx, t % 3 != 0);
                            fx_stencil_func(&ctx, (fx_enum)(FX_NEVER + rand() % 8), rand() % 4, 3);
                            fx_stencil_op_separate(&ctx, FX_FRONT, FX_INCR, FX_DECR_WRAP, FX_INVERT);
                            fx_stencil_op_separate(&ctx, FX_BACK, FX_REPLACE, FX_INCR_WRAP, FX_ZERO);
                            for (k = 0; k < 3; k++) {
                                v[k] = vtx(rand() % (W * 300) - 800, rand() % (H * 300) - 800,
                                           (uint8_t)rand(), (uint8_t)rand(), (uint8_t)rand());
                                v[k].rgba[3] = (rand() & 255) << 16;
                                v[k].z = (int32_t)((uint32_t)rand() % (uint32_t)FX_Z_MAX);
                            }
                            CHECK(fx_raster_begin(&ctx, &r, 1));
                            fx_raster_triangle(&r, &v[0], &v[1], &v[2]);
                        }
                        if (pass == 0) {
                            memcpy(ref_color, color_mem, sizeof ref_color);
                            memcpy(ref_depth, depth_mem, sizeof ref_depth);
                            memcpy(ref_stencil, stencil_mem, sizeof ref_stencil);
                        } else if (memcmp(ref_color, color_mem, sizeof ref_color) != 0 ||
                                   memcmp(ref_depth, depth_mem, sizeof ref_depth) != 0 ||
                                   memcmp(ref_stencil, stencil_mem, sizeof ref_stencil) != 0) {
                            printf("fast span differs: format %d depth %d blend %d shading %d\n",
                                   f, d, b, sm);
                            bad++;
                        }
                    }
                }
    CHECK_EQ(bad, 0);
}

static void test_depth16_units(void)
{
    /* round(z * 65535 / (2^24 - 1)) for z over the whole range, fractions included */
    long long z;
    int bad = 0;
    for (z = 0; z <= FX_Z_MAX; z += 97) {
        long long exact = (z * 65535 * 2 + 16777215) / (2LL * 16777215);
        long long got = fx_depth_units(16, (int32_t)z);
        if (got != exact && bad++ < 3)
            printf("z %lld: %lld vs %lld\n", z, got, exact);
    }
    CHECK_EQ(fx_depth_units(16, FX_Z_MAX), 65535 << FX_Z_FRAC);
    CHECK_EQ(fx_depth_units(24, 12345), 12345);
    CHECK_EQ(bad, 0);
}

/* fx_persp_recip against the exact quotient floor(2^56 / q) over q in [2^24, 2^31):
 * within 2^-24 relative (docs/raster.md), never above 2^32 - 1. */
static void test_persp_recip(void)
{
    uint64_t worst_num = 0, worst_den = 1;
    uint32_t q;
    for (q = (uint32_t)1 << 24; q < ((uint32_t)1 << 31) - 4093u; q += 4093u) {
        uint64_t exact = ((uint64_t)1 << 56) / q, r = fx_persp_recip(q);
        uint64_t err = r > exact ? r - exact : exact - r;
        if (exact > 0xFFFFFFFFu) exact = 0xFFFFFFFFu;
        CHECK(r <= 0xFFFFFFFFu);
        if (err * worst_den > worst_num * exact) {
            worst_num = err;
            worst_den = exact;
        }
    }
    printf("fx_persp_recip worst relative error %.3g (limit 2^-24 = %.3g)\n",
           (double)worst_num / (double)worst_den, 1.0 / 16777216.0);
    CHECK(worst_num * 16777216u <= worst_den);
}

/* A grazing perspective floor as a clipped scene gives it: two near vertices 8000
 * pixels off to the sides and below, the far edge across the window's top rows, w 256
 * times larger there (a knot triangle).  Just below the far edge u changes by tens of
 * texels per row, so far vertices placed 1/512 pixel off (what 23-bit position deltas
 * left of an 8000-pixel triangle) moved the samples of the top row by 16 LSB.  The
 * texture is a 2-texel black and white LINEAR REPEAT ramp: 255 per texel of u.  Every
 * drawn pixel is compared with GL's perspective-correct u from the exact window
 * positions, sampled in double precision; fixel's own budget (1/1024 texel of knot
 * chord, 12-bit bilinear weights, the final rounding) stays within 1 LSB. */
static void test_grazing_texcoords(void)
{
    static const uint8_t ramp[2] = { 0, 255 };
    /* near left, near right, far right, far left: x, y, w in S15.16, s in texels / 2 */
    static const int32_t corner[4][4] = {
        { -524307157, -19705041, FX_ONE / 4, -9830400 },
        { 524307157, -19705041, FX_ONE / 4, 9830400 },
        { 3939512, 2673869, 64 * FX_ONE, 2621440 },
        { 281805, 2673869, 64 * FX_ONE, -2621440 },
    };
    static const int tri[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
    fx_context ctx;
    fx_texture tex;
    fx_window_vertex wv[6];
    int k, px, py, drawn = 0, worst = 0, worst_x = 0, worst_y = 0;
    setup(&ctx, FX_RGBA8888);
    CHECK_EQ(fx_texture_init(&tex, FX_L8, 2, 1, ramp, sizeof ramp), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&tex, FX_LINEAR, FX_LINEAR), FX_NO_ERROR);
    CHECK_EQ(fx_texture_wrap(&tex, FX_REPEAT, FX_REPEAT), FX_NO_ERROR);
    fx_bind_texture(&ctx, &tex);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    fx_enable(&ctx, FX_TEXTURE_2D);
    memset(wv, 0, sizeof wv);
    for (k = 0; k < 6; k++) {
        const int32_t *c = corner[tri[k / 3][k % 3]];
        wv[k].x = c[0];
        wv[k].y = c[1];
        wv[k].w = c[2];
        wv[k].z = FX_ONE / 2;
        wv[k].tex[0][0] = c[3];
        wv[k].tex[0][3] = FX_ONE;
        wv[k].rgba[3] = 255;
    }
    fx_draw_window(&ctx, FX_TRIANGLES, wv, 6);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++) {
            const uint8_t *p = color_mem + ((H - 1 - py) * W + px) * 4;
            double X = px + 0.5, Y = py + 0.5, num = 0, den = 0, u, us, a, expect;
            const int *t;
            int err, i0;
            if (p[3] == 0)
                continue;   /* cleared to 0: not drawn */
            /* the triangle holding the centre (the diagonal's pixels belong to one) */
            for (t = tri[0]; t <= tri[1]; t += 3) {
                double l[3], area = 0;
                int inside = 1;
                for (k = 0; k < 3; k++) {
                    const int32_t *a0 = corner[t[(k + 1) % 3]], *a1 = corner[t[(k + 2) % 3]];
                    double x0 = a0[0] / 65536.0, y0 = a0[1] / 65536.0;
                    double x1 = a1[0] / 65536.0, y1 = a1[1] / 65536.0;
                    l[k] = (x1 - x0) * (Y - y0) - (y1 - y0) * (X - x0);
                    area += l[k];
                }
                for (k = 0; k < 3; k++) {
                    l[k] /= area;
                    inside &= l[k] >= -1e-9;
                }
                if (!inside && t == tri[0])
                    continue;
                for (k = 0; k < 3; k++) {
                    const int32_t *c = corner[t[k]];
                    num += l[k] / c[2] * (c[3] / 65536.0 * 2);
                    den += l[k] / c[2];
                }
                break;
            }
            u = num / den;
            us = u - 0.5;
            i0 = (int)floor(us);
            a = us - i0;
            expect = 255.0 * ((i0 & 1) ? 1.0 - a : a);
            err = abs(p[0] - (int)floor(expect + 0.5));
            drawn++;
            if (err > worst) {
                worst = err;
                worst_x = px;
                worst_y = py;
            }
        }
    printf("grazing floor: %d pixels, worst %d LSB at (%d, %d) (limit 1)\n", drawn, worst,
           worst_x, worst_y);
    CHECK(drawn > 40 * W);
    CHECK(worst <= 1);
}

int main(void)
{
    test_persp_recip();
    test_fill_rule_random();
    test_watertight_mesh();
    test_smooth_and_flat();
    test_depth_invariance();
    test_fast_equals_general();
    test_depth16_units();
    test_grazing_texcoords();
    return CHECK_END(__FILE__);
}
