/* The second depth reads (FX_CFG_DEPTH_TEXTURE): the peel buffer and its test (layers
 * peeled one by one, 16 and 24 bits, band mode equal to the whole frame, refusals that
 * change nothing) and depth textures with compare (every function against a model,
 * NEAREST and the 4-sample LINEAR result, DEPTH_TEXTURE_MODE, r / q under perspective
 * against a double-precision model). */
#include <math.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define W 24
#define H 20

static uint8_t color_mem[W * H * 4];
static uint32_t depth_mem[W * H], peel_mem[W * H];
static uint8_t arena[16384];
static fx_context ctx;
static fx_buffer color, depth, peel;

static void setup(fx_format depth_format)
{
    fx_init(&ctx);
    CHECK_EQ(fx_buffer_init(&color, FX_RGBA8888, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&depth, depth_format, W, H, depth_mem, sizeof depth_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&peel, depth_format, W, H, peel_mem, sizeof peel_mem), FX_NO_ERROR);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    fx_attach(&ctx, FX_DEPTH_PEEL, &peel);
    fx_viewport(&ctx, 0, 0, W, H);
    fx_enable(&ctx, FX_DEPTH_TEST);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

static fx_window_vertex wv(int32_t x, int32_t y, fx_fixed z, uint8_t r, uint8_t g, uint8_t b)
{
    fx_window_vertex v;
    memset(&v, 0, sizeof v);
    v.x = FX_FIXED(x);
    v.y = FX_FIXED(y);
    v.z = z;
    v.w = FX_ONE;
    v.rgba[0] = r;
    v.rgba[1] = g;
    v.rgba[2] = b;
    v.rgba[3] = 255;
    v.tex[0][3] = v.tex[1][3] = FX_ONE;
    return v;
}

/* An axis-aligned rectangle [x0, x1) x [y0, y1) at depth z in one colour. */
static void rect(int32_t x0, int32_t y0, int32_t x1, int32_t y1, fx_fixed z, uint8_t r,
                 uint8_t g, uint8_t b)
{
    fx_window_vertex v[4];
    v[0] = wv(x0, y0, z, r, g, b);
    v[1] = wv(x1, y0, z, r, g, b);
    v[2] = wv(x0, y1, z, r, g, b);
    v[3] = wv(x1, y1, z, r, g, b);
    fx_draw_window(&ctx, FX_TRIANGLE_STRIP, v, 4);
}

static const uint8_t *pixel(int x, int y)
{
    return color_mem + ((H - 1 - y) * W + x) * 4;
}

/* Three overlapping rectangles: red near (z 0.25), green (0.5), blue far (0.75), drawn
 * out of order; pixel (10, 10) is covered by all three. */
static void scene(void)
{
    rect(4, 4, 16, 16, FX_ONE / 2, 0, 255, 0);
    rect(8, 8, 20, 18, FX_ONE / 4, 255, 0, 0);
    rect(2, 6, 12, 14, FX_ONE * 3 / 4, 0, 0, 255);
}

/* Layer k (1 = nearest) of the scene by peeling: depth LESS, the peel test GREATER
 * against the layer before. */
static void peel_layers(int layers)
{
    int k;
    fx_clear_color(&ctx, 0, 0, 0, 0);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    scene();
    for (k = 1; k < layers; k++) {
        fx_peel_copy(&ctx);
        fx_enable(&ctx, FX_DEPTH_PEEL_TEST);
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
        scene();
    }
    fx_disable(&ctx, FX_DEPTH_PEEL_TEST);
}

static void test_layers(fx_format f)
{
    setup(f);
    peel_layers(1);
    CHECK_EQ(pixel(10, 10)[0], 255);   /* red, the nearest */
    peel_layers(2);
    CHECK_EQ(pixel(10, 10)[1], 255);   /* green */
    CHECK_EQ(pixel(10, 10)[0], 0);
    CHECK_EQ(pixel(9, 17)[0], 0);      /* red only there: nothing behind it */
    CHECK_EQ(pixel(3, 10)[2], 0);      /* blue alone there: its own first layer */
    peel_layers(1);
    CHECK_EQ(pixel(3, 10)[2], 255);
    peel_layers(3);
    CHECK_EQ(pixel(10, 10)[2], 255);   /* blue */
    CHECK_EQ(pixel(10, 10)[1], 0);
    peel_layers(4);
    CHECK_EQ(pixel(10, 10)[0] | pixel(10, 10)[1] | pixel(10, 10)[2], 0);   /* all peeled */
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    /* the peel buffer is read only: it keeps the layer-3 depths drawing did not touch */
    fx_peel_func(&ctx, FX_LESS);
    CHECK_EQ(ctx.state.peel_func, 1);
    fx_peel_func(&ctx, FX_ADD);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(ctx.state.peel_func, 1);
}

static int band_done(void *user, const fx_context *c, uint16_t first_row, uint16_t rows)
{
    uint8_t *frame = (uint8_t *)user;
    (void)c;
    memcpy(frame + (uint32_t)first_row * W * 4, color_mem, (uint32_t)rows * W * 4);
    return 0;
}

/* Band mode: the peel copy is recorded, each band copies its own rows. */
static void test_bands(void)
{
    static uint8_t whole[W * H * 4], banded[W * H * 4];
    fx_buffer band_color, band_depth, band_peel;
    setup(FX_DEPTH24);
    peel_layers(2);
    memcpy(whole, color_mem, sizeof whole);
    CHECK_EQ(fx_buffer_init(&band_color, FX_RGBA8888, W, 7, color_mem, sizeof color_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&band_depth, FX_DEPTH24, W, 7, depth_mem, sizeof depth_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&band_peel, FX_DEPTH24, W, 7, peel_mem, sizeof peel_mem), FX_NO_ERROR);
    fx_attach(&ctx, FX_COLOR_BACK, NULL);
    fx_attach(&ctx, FX_DEPTH, NULL);
    fx_attach(&ctx, FX_DEPTH_PEEL, NULL);
    fx_attach(&ctx, FX_COLOR_BACK, &band_color);
    fx_attach(&ctx, FX_DEPTH, &band_depth);
    fx_attach(&ctx, FX_DEPTH_PEEL, &band_peel);
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, H, 7), FX_NO_ERROR);
    peel_layers(2);
    CHECK_EQ(fx_frame_end(&ctx, band_done, banded), FX_NO_ERROR);
    CHECK(memcmp(whole, banded, sizeof whole) == 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* Refusals: a peel buffer of another format than the depth buffer's. */
static void test_refusals(void)
{
    static uint8_t before[W * H * 4];
    static uint16_t small[W * H];
    fx_buffer p16;
    setup(FX_DEPTH24);
    CHECK_EQ(fx_buffer_init(&p16, FX_DEPTH16, W, H, small, sizeof small), FX_NO_ERROR);
    fx_attach(&ctx, FX_DEPTH_PEEL, &p16);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    memcpy(before, color_mem, sizeof before);
    fx_enable(&ctx, FX_DEPTH_PEEL_TEST);
    scene();
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK(memcmp(before, color_mem, sizeof before) == 0);
    fx_peel_copy(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_attach(&ctx, FX_DEPTH_PEEL, &color);   /* a colour format */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_attach(&ctx, FX_DEPTH_PEEL, NULL);
    scene();                                   /* no peel buffer: the test passes */
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(pixel(10, 10)[0], 255);
}

/* ---- depth textures ---- */

static uint16_t tex16[4 * 4];
static uint32_t tex24[4 * 4];

static int model_compare(int func, double r, double d)
{
    switch (func) {
    case 0: return 0;
    case 1: return r < d;
    case 2: return r == d;
    case 3: return r <= d;
    case 4: return r > d;
    case 5: return r != d;
    case 6: return r >= d;
    default: return 1;
    }
}

/* A quad over the whole buffer with s, t covering the texture once and r constant. */
static void textured_quad(fx_fixed r)
{
    fx_window_vertex v[4];
    int k;
    v[0] = wv(0, 0, 0, 255, 255, 255);
    v[1] = wv(W, 0, 0, 255, 255, 255);
    v[2] = wv(0, H, 0, 255, 255, 255);
    v[3] = wv(W, H, 0, 255, 255, 255);
    for (k = 0; k < 4; k++) {
        v[k].tex[0][0] = (k & 1) ? FX_ONE : 0;
        v[k].tex[0][1] = (k & 2) ? FX_ONE : 0;
        v[k].tex[0][2] = r;
    }
    fx_draw_window(&ctx, FX_TRIANGLE_STRIP, v, 4);
}

static void test_compare(fx_format f)
{
    fx_texture t;
    int func, i, x, y;
    uint32_t max = f == FX_DEPTH16 ? 0xFFFFu : 0xFFFFFFu;
    double dvals[16];
    setup(f);
    fx_disable(&ctx, FX_DEPTH_TEST);
    for (i = 0; i < 16; i++) {
        uint32_t d = (uint32_t)(i * 16 + 3) * (max / 256u);
        tex16[i] = (uint16_t)d;
        tex24[i] = d | 0xAB000000u;   /* the top byte is not depth */
        dvals[i] = (double)d / max;
    }
    CHECK_EQ(fx_texture_init(&t, f, 4, 4, f == FX_DEPTH16 ? (void *)tex16 : (void *)tex24,
                             f == FX_DEPTH16 ? sizeof tex16 : sizeof tex24), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    CHECK_EQ(fx_texture_depth_mode(&t, FX_DIFFUSE), FX_INVALID_ENUM);
    CHECK_EQ(fx_texture_compare(&t, FX_COMPARE_R_TO_TEXTURE, FX_ADD), FX_INVALID_ENUM);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    /* without compare: the depth itself, rounded to 8 bits, as luminance */
    fx_bind_texture(&ctx, &t);
    textured_quad(FX_ONE / 2);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            int texel = (y * 4 / H) * 4 + x * 4 / W;
            CHECK_EQ(pixel(x, y)[0], (int)floor(dvals[texel] * 255 + 0.5));
            CHECK_EQ(pixel(x, y)[3], 255);
        }
    for (func = 0; func < 8; func++) {
        CHECK_EQ(fx_texture_compare(&t, FX_COMPARE_R_TO_TEXTURE, (fx_enum)(FX_NEVER + func)),
                 FX_NO_ERROR);
        CHECK_EQ(fx_texture_depth_mode(&t, (fx_enum)(FX_LUMINANCE + func % 3)), FX_NO_ERROR);
        fx_bind_texture(&ctx, &t);
        textured_quad(FX_ONE / 2);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++) {
                int texel = (y * 4 / H) * 4 + x * 4 / W;
                int v = model_compare(func, 0.5, dvals[texel]) ? 255 : 0;
                const uint8_t *p = pixel(x, y);
                switch (func % 3) {
                case 0: CHECK(p[0] == v && p[3] == 255); break;   /* LUMINANCE */
                case 1: CHECK(p[0] == v && p[3] == v); break;     /* INTENSITY */
                default: CHECK(p[0] == 255 && p[3] == v); break;  /* ALPHA: RGB is Cf */
                }
            }
    }
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* LINEAR: the four comparisons weighted as bilinear texels (percentage-closer). */
static void test_pcf(void)
{
    fx_texture t;
    uint16_t d[4] = { 10000, 50000, 50000, 10000 };   /* a 2x2 checkerboard */
    setup(FX_DEPTH16);
    fx_disable(&ctx, FX_DEPTH_TEST);
    CHECK_EQ(fx_texture_init(&t, FX_DEPTH16, 2, 2, d, sizeof d), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_LINEAR, FX_LINEAR), FX_NO_ERROR);
    CHECK_EQ(fx_texture_wrap(&t, FX_CLAMP_TO_EDGE, FX_CLAMP_TO_EDGE), FX_NO_ERROR);
    CHECK_EQ(fx_texture_compare(&t, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL), FX_NO_ERROR);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    fx_bind_texture(&ctx, &t);
    textured_quad(FX_ONE / 2);   /* r = 0.5: passes against 50000, fails against 10000 */
    /* the centre (s = t = 1/2) weighs all four equally: 2 of 4 pass */
    CHECK(pixel(W / 2, H / 2)[0] >= 126 && pixel(W / 2, H / 2)[0] <= 129);
    /* the corners clamp to one texel */
    CHECK_EQ(pixel(0, 0)[0], 0);
    CHECK_EQ(pixel(W - 1, 0)[0], 255);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    /* only depth textures compare */
    {
        fx_texture c;
        CHECK_EQ(fx_texture_init(&c, FX_RGBA8888, 2, 2, color_mem, 16), FX_NO_ERROR);
        CHECK_EQ(fx_texture_compare(&c, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL), FX_INVALID_OPERATION);
        CHECK_EQ(fx_texture_depth_mode(&c, FX_ALPHA), FX_INVALID_OPERATION);
        CHECK_EQ(c.compare, 0);
    }
}

/* r / q under perspective: vertices with unequal w and q; each pixel's result against
 * the double-precision r / q at its centre, except within 1e-4 of the texel's depth. */
static void test_perspective_r(void)
{
    static const double X[3] = { 1.0, 23.0, 5.0 }, Y[3] = { 1.0, 3.0, 19.0 };
    static const double Wc[3] = { 1.0, 3.0, 0.5 }, R[3] = { 0.1, 1.4, 0.6 }, Q[3] = { 1.0, 2.0, 0.8 };
    uint16_t d = 32768;   /* 0.50001 */
    fx_texture t;
    fx_window_vertex v[3];
    int k, x, y, checked = 0;
    setup(FX_DEPTH16);
    fx_disable(&ctx, FX_DEPTH_TEST);
    fx_clear_color(&ctx, 0, 0, FX_ONE, 0);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    CHECK_EQ(fx_texture_init(&t, FX_DEPTH16, 1, 1, &d, sizeof d), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    CHECK_EQ(fx_texture_compare(&t, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL), FX_NO_ERROR);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    fx_bind_texture(&ctx, &t);
    for (k = 0; k < 3; k++) {
        v[k] = wv(0, 0, 0, 255, 255, 255);
        v[k].x = (fx_fixed)(X[k] * 65536);
        v[k].y = (fx_fixed)(Y[k] * 65536);
        v[k].w = (fx_fixed)(Wc[k] * 65536);
        v[k].tex[0][2] = (fx_fixed)(R[k] * 65536);
        v[k].tex[0][3] = (fx_fixed)(Q[k] * 65536);
    }
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            double px = x + 0.5, py = y + 0.5, l[3], num = 0, den = 0, area;
            const uint8_t *p = pixel(x, y);
            area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
            l[0] = ((X[1] - px) * (Y[2] - py) - (X[2] - px) * (Y[1] - py)) / area;
            l[1] = ((X[2] - px) * (Y[0] - py) - (X[0] - px) * (Y[2] - py)) / area;
            l[2] = 1 - l[0] - l[1];
            if (l[0] < 0.02 || l[1] < 0.02 || l[2] < 0.02)
                continue;   /* edge pixels: coverage is another test's */
            for (k = 0; k < 3; k++) {
                num += l[k] * R[k] * 65536 / 65536 / Wc[k];
                den += l[k] * Q[k] / Wc[k];
            }
            if (fabs(num / den - d / 65535.0) < 1e-4)
                continue;
            CHECK_MSG(p[0] == (num / den <= d / 65535.0 ? 255 : 0), "pixel %d %d r/q %f", x, y,
                      num / den);
            checked++;
        }
    CHECK(checked > 60);
}

/* fx_copy_depth: rows from window row y up, converted between 24 and 16 bits rounded. */
static void test_copy_depth(void)
{
    static uint16_t t16[W * 4];
    static uint32_t t24[W * 4];
    int x, y;
    setup(FX_DEPTH24);
    fx_clear_depth(&ctx, FX_ONE / 3);
    fx_clear(&ctx, FX_DEPTH_BUFFER_BIT);
    rect(0, 0, W, 2, FX_ONE / 5, 255, 255, 255);   /* window rows 0 and 1 nearer */
    fx_copy_depth(&ctx, 0, 1, W, 4, FX_DEPTH16, t16);
    fx_copy_depth(&ctx, 0, 1, W, 4, FX_DEPTH24, t24);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    for (y = 0; y < 4; y++)
        for (x = 0; x < W; x++) {
            uint32_t d = depth_mem[(H - 1 - (y + 1)) * W + x] & 0xFFFFFFu;
            CHECK_EQ(t24[y * W + x], d);
            CHECK_EQ(t16[y * W + x], (uint32_t)floor(d * 65535.0 / 16777215.0 + 0.5));
        }
    CHECK(t24[0] < t24[W]);   /* texel row 0 is window row 1, the rectangle's */
    /* 16 to 24 bits */
    setup(FX_DEPTH16);
    fx_clear_depth(&ctx, FX_ONE / 3);
    fx_clear(&ctx, FX_DEPTH_BUFFER_BIT);
    fx_copy_depth(&ctx, 0, 0, 2, 1, FX_DEPTH24, t24);
    CHECK_EQ(t24[0], (uint32_t)floor((depth_mem[(H - 1) * W / 2] & 0xFFFFu) * 16777215.0 / 65535.0 + 0.5));
}

int main(void)
{
    test_layers(FX_DEPTH16);
    test_layers(FX_DEPTH24);
    test_bands();
    test_refusals();
    test_compare(FX_DEPTH16);
    test_compare(FX_DEPTH24);
    test_pcf();
    test_perspective_r();
    test_copy_depth();
    return CHECK_END(__FILE__);
}
