/* The integer findings of the overflow audit (docs/errors.md section 4, D9 .. D14),
 * from the reproducers that found them (once tests/fuzz/reproducers/audit_overflows.c
 * and lod_weights_overflow.c).  Each case checks a value the overflow used to
 * get wrong where it can, and every one runs under UBSan in `make unit-san`, which
 * fails on the signed overflows and shifts themselves. */
#include <string.h>

#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define W 16
#define H 16

static fx_context ctx;
static uint32_t px[W * H], dz[W * H];

static void target(void)
{
    fx_buffer b, d;
    fx_init(&ctx);
    fx_buffer_init(&b, FX_RGBA8888, W, H, px, sizeof px);
    fx_buffer_init(&d, FX_DEPTH24, W, H, dz, sizeof dz);
    fx_attach(&ctx, FX_COLOR_BACK, &b);
    fx_attach(&ctx, FX_DEPTH, &d);
    fx_viewport(&ctx, 0, 0, W, H);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
}

/* Window row y, column x of the colour buffer (memory rows top first). */
static const uint8_t *pixel(int x, int y)
{
    return (const uint8_t *)&px[(H - 1 - y) * W + x];
}

/* D9: polygon offset of a steep sliver (slope 2^61) times the largest factor. */
static void test_offset_slope(void)
{
    fx_window_vertex v[3];
    target();
    memset(v, 0, sizeof v);
    v[0].y = -FX_FIXED(8000); v[0].w = FX_ONE;
    v[1].x = FX_ONE / 256; v[1].y = -FX_FIXED(8000); v[1].z = FX_ONE; v[1].w = FX_ONE;
    v[2].y = FX_FIXED(8000); v[2].w = FX_ONE;
    fx_polygon_offset(&ctx, INT32_MAX, 0);
    fx_enable(&ctx, FX_POLYGON_OFFSET_FILL);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    /* the same factor on a visible triangle whose depth rises by 1/32 a pixel: the
     * offset saturates, the depth test against the cleared 1.0 fails everywhere */
    memset(v, 0, sizeof v);
    v[0].w = v[1].w = v[2].w = FX_ONE;
    v[1].x = FX_FIXED(W);
    v[1].z = FX_ONE / 2;
    v[2].y = FX_FIXED(H);
    v[0].rgba[0] = v[1].rgba[0] = v[2].rgba[0] = 255;
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(1, 1)[0], 0);
    fx_disable(&ctx, FX_POLYGON_OFFSET_FILL);     /* without the offset it is drawn */
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(1, 1)[0], 255);
}

/* D10: the inverse modelview's translation: three products of up to 2^62.  A
 * near-singular 3x3 part (entries within +-64) whose inverse's first row saturates to
 * +2^31 each, and a translation of INT32_MAX: -A^-1 t, about -3 * 2^46, saturates
 * (the sum of the products saturates to INT32_MAX, its negation is -INT32_MAX). */
static void test_affine_inverse(void)
{
    static const fx_fixed m[16] = {-1, 3, -1, 0, 3, -4194304, 4194304, 0,
                                   4128768, 3, -4194304, 0,
                                   INT32_MAX, INT32_MAX, INT32_MAX, FX_ONE};
    static const fx_fixed p[4] = {FX_ONE, 0, 0, 0};
    fx_fixed inv[16];
    target();
    CHECK(fx_mat_affine_inverse(m, inv));
    CHECK_EQ(inv[0], INT32_MAX);
    CHECK_EQ(inv[4], INT32_MAX);
    CHECK_EQ(inv[8], INT32_MAX);
    CHECK_EQ(inv[12], -INT32_MAX);
    fx_load_matrix(&ctx, m);
    fx_clip_plane(&ctx, FX_CLIP_PLANE0, p);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(ctx.clip_plane[0][3], -INT32_MAX);    /* p times the inverse: its x row */
    /* an ordinary inverse is still exact: translate (3, -5, 1.5), scale 2 */
    {
        static const fx_fixed n[16] = {2 * FX_ONE, 0, 0, 0, 0, 2 * FX_ONE, 0, 0,
                                       0, 0, 2 * FX_ONE, 0, 3 * FX_ONE, -5 * FX_ONE, 3 * FX_ONE / 2, FX_ONE};
        CHECK(fx_mat_affine_inverse(n, inv));
        CHECK_EQ(inv[0], FX_ONE / 2);
        CHECK_EQ(inv[12], -3 * FX_ONE / 2);
        CHECK_EQ(inv[13], 5 * FX_ONE / 2);
        CHECK_EQ(inv[14], -3 * FX_ONE / 4);
    }
}

/* D11: a fog coordinate of INT32_MIN is the distance 2^31: LINEAR fog from 0 to 1 gives
 * the factor 0, the fog colour (|INT32_MIN| used to stay negative: the factor 1). */
static void test_fog_int32_min(void)
{
    fx_window_vertex v[3];
    int k;
    target();
    memset(v, 0, sizeof v);
    for (k = 0; k < 3; k++) {
        v[k].w = FX_ONE;
        v[k].fog = INT32_MIN;
        v[k].rgba[0] = v[k].rgba[3] = 255;
    }
    v[1].x = FX_FIXED(W);
    v[2].y = FX_FIXED(H);
    fx_enable(&ctx, FX_FOG);
    fx_fog_color(&ctx, 0, FX_ONE, 0, FX_ONE);
    fx_fog_mode(&ctx, FX_LINEAR);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 0);
    CHECK_EQ(pixel(2, 2)[1], 255);
    fx_fog_mode(&ctx, FX_EXP);          /* exp(-d 2^15) and exp(-(d 2^15)^2): 0 too */
    fx_fog_params(&ctx, FX_ONE, 0, FX_ONE);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    fx_fog_mode(&ctx, FX_EXP2);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 0);
    CHECK_EQ(fx_fog_factor(&ctx.state, INT32_MIN), 0);
    fx_fog_mode(&ctx, FX_EXP);
    CHECK_EQ(fx_fog_factor(&ctx.state, INT32_MIN), 0);
    CHECK_EQ(fx_fog_factor(&ctx.state, 0), 65536);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* D12: depth-sort keys of triangles at eye z INT32_MIN: the farthest comes first. */
static void test_depth_sort_keys(void)
{
    static const fx_fixed pos[9][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0},
                                       {0, 0, INT32_MIN}, {0, 0, INT32_MIN}, {0, 0, INT32_MIN},
                                       {0, 0, INT32_MAX}, {0, 0, INT32_MAX}, {0, 0, INT32_MAX}};
    uint16_t idx[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    int32_t keys[3];
    target();
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 9, FX_ONE, pos);
    fx_depth_sort(&ctx, idx, 3, keys);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(idx[0], 3);
    CHECK_EQ(idx[3], 0);
    CHECK_EQ(idx[6], 6);
    CHECK_EQ(keys[0], INT32_MIN);       /* the centroid's eye z */
    CHECK_EQ(keys[2], INT32_MAX);
}

/* D13: level-of-detail neighbours off a triangle with a w ratio of about 2^25 (the
 * perspective weights b1 * r, b2 * r) and LINEAR / NEAREST filters (found by a targeted
 * search after reading the bound comments). */
static void test_lod_weights(void)
{
    static uint8_t texels[8 * 8 * 4];
    static const int32_t tri[3][5] = {{771072, 556544, 46, 161865152, -2106648384},
                                      {1611520, 1039872, 2147482660, -291309120, 1562574528},
                                      {-536320, -169472, 52, -1034161280, 308232192}};
    fx_window_vertex v[3];
    fx_texture t;
    int k;
    target();
    memset(texels, 0x80, sizeof texels);
    fx_texture_init(&t, FX_RGBA8888, 8, 8, texels, sizeof texels);
    fx_texture_filter(&t, FX_LINEAR, FX_NEAREST);
    fx_bind_texture(&ctx, &t);
    fx_enable(&ctx, FX_TEXTURE_2D);
    memset(v, 0, sizeof v);
    for (k = 0; k < 3; k++) {
        v[k].x = tri[k][0];
        v[k].y = tri[k][1];
        v[k].w = tri[k][2];
        v[k].tex[0][0] = tri[k][3];
        v[k].tex[0][1] = tri[k][4];
        v[k].tex[0][3] = FX_ONE;
        v[k].rgba[0] = v[k].rgba[1] = v[k].rgba[2] = v[k].rgba[3] = 255;
    }
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    {
        /* the flat texture wherever drawn, whatever the level */
        int x, y, drawn = 0, other = 0;
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++) {
                if (pixel(x, y)[0] == 0x80) drawn++;
                else if (pixel(x, y)[0] != 0) other++;
            }
        CHECK(drawn > 0);
        CHECK_EQ(other, 0);
    }
}

/* D14: fog factors from a run's steps a few 2^-16 outside [0, 1] apply as 1 and 0. */
static void test_fog_apply_range(void)
{
    uint32_t rgb[3];
    target();
    fx_fog_color(&ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    rgb[0] = rgb[1] = rgb[2] = 0;
    fx_fog_apply(&ctx.state, 65538, rgb);       /* 65536 - g used to wrap */
    CHECK_EQ(rgb[0], 0);
    rgb[0] = rgb[1] = rgb[2] = 100 << 8;
    fx_fog_apply(&ctx.state, -2, rgb);
    CHECK_EQ(rgb[0], 255 << 8);
}

int main(void)
{
    test_offset_slope();
    test_affine_inverse();
    test_fog_int32_min();
    test_depth_sort_keys();
    test_lod_weights();
    test_fog_apply_range();
    return CHECK_END(__FILE__);
}
