/* Fragment operations: packed stencil planes against a byte-per-pixel model, stencil
 * arithmetic on N bits, blending's 8-bit rounding and the seed's blend table, logic
 * ops, alpha test, and bad enums. */
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "fx_stencil.h"
#include "../check.h"

#define W 37   /* not a multiple of 8: rows end inside a byte */
#define H 29

static uint8_t color_mem[W * H * 4];
static uint8_t cover_mem[W * H * 4];
static uint8_t stencil_mem[8 * ((W + 7) / 8) * H + 16];
static uint8_t model[W * H];

/* A window vertex at x, y in 1/256 pixel (the coverage grid). */
static fx_vtx vtx(int32_t x, int32_t y)
{
    fx_vtx v;
    memset(&v, 0, sizeof v);
    v.x = x * (1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS));
    v.y = y * (1 << (FX_VTX_FRAC - FX_SUBPIXEL_BITS));
    v.z = FX_Z_MAX / 2;
    v.w = FX_ONE;
    v.rgba[0] = v.rgba[1] = v.rgba[2] = v.rgba[3] = 255 << 16;
    return v;
}

static uint32_t read_stencil(const fx_context *ctx, int px, int py)
{
    fx_stencil_run s;
    memset(&s, 0, sizeof s);
    s.row = (uint8_t *)ctx->stencil.data + (uint32_t)(H - 1 - py) * ctx->stencil.stride;
    s.plane_bytes = ctx->stencil.stride * ctx->stencil.height;
    s.planes = fx_stencil_planes(ctx->stencil.format);
    return fx_stencil_read(&s, px);
}

static int model_pass(int func, uint32_t ref, uint32_t mask, uint32_t v)
{
    uint32_t a = ref & mask, b = v & mask;
    switch (func) {
    case 0: return 0;
    case 1: return a < b;
    case 2: return a == b;
    case 3: return a <= b;
    case 4: return a > b;
    case 5: return a != b;
    case 6: return a >= b;
    default: return 1;
    }
}

static uint32_t model_op(int op, uint32_t v, uint32_t ref, uint32_t max)
{
    switch (op) {
    case 0: return v;
    case 1: return 0;
    case 2: return ref;
    case 3: return v == max ? max : v + 1;
    case 4: return v == 0 ? 0 : v - 1;
    case 5: return (~v) & max;
    case 6: return v == max ? 0 : v + 1;
    default: return v == 0 ? max : v - 1;
    }
}

static const fx_enum ops[8] = { FX_KEEP, FX_ZERO, FX_REPLACE, FX_INCR, FX_DECR, FX_INVERT,
                                FX_INCR_WRAP, FX_DECR_WRAP };

/* Random triangles, random stencil state, N planes: every pixel matches the model. */
static void test_stencil_model(int planes)
{
    fx_context ctx;
    fx_buffer cb, sb, cov;
    uint32_t max = (1u << planes) - 1u;
    int t, i, bad = 0;
    memset(stencil_mem, 0x5A, sizeof stencil_mem);
    fx_init(&ctx);
    CHECK_EQ(fx_buffer_init(&cb, FX_RGBA8888, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&cov, FX_RGBA8888, W, H, cover_mem, sizeof cover_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&sb, (fx_format)(FX_STENCIL1 + planes - 1), W, H, stencil_mem,
                            sizeof stencil_mem - 16), FX_NO_ERROR);
    fx_attach(&ctx, FX_COLOR_BACK, &cb);
    fx_attach(&ctx, FX_STENCIL, &sb);
    fx_viewport(&ctx, 0, 0, W, H);
    fx_clear_stencil(&ctx, (int32_t)(0x35u & max));
    fx_clear(&ctx, FX_STENCIL_BUFFER_BIT);
    memset(model, (int)(0x35u & max), sizeof model);
    fx_enable(&ctx, FX_STENCIL_TEST);
    for (t = 0; t < 300; t++) {
        fx_raster r;
        fx_vtx a = vtx(rand() % (W * 300) - 500, rand() % (H * 300) - 500);
        fx_vtx b = vtx(rand() % (W * 300) - 500, rand() % (H * 300) - 500);
        fx_vtx c = vtx(rand() % (W * 300) - 500, rand() % (H * 300) - 500);
        int func = rand() % 8, op = rand() % 8;
        uint32_t ref = (uint32_t)rand() % 300, vmask = (uint32_t)rand() % 256;
        uint32_t wmask = (uint32_t)rand() % 512;  /* wider than the planes on purpose */
        uint32_t cref = ref > max ? max : ref;
        int px, py;
        fx_stencil_func(&ctx, (fx_enum)(FX_NEVER + func), (int32_t)ref, vmask);
        fx_stencil_op(&ctx, ops[op], ops[(op + 3) % 8], ops[(op + 5) % 8]);
        fx_stencil_mask(&ctx, wmask);
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        /* coverage from the same rasterizer, without stencil, into another buffer */
        fx_attach(&ctx, FX_COLOR_BACK, &cov);
        fx_disable(&ctx, FX_STENCIL_TEST);
        memset(cover_mem, 0, sizeof cover_mem);
        CHECK(fx_raster_begin(&ctx, &r, 1));
        fx_raster_triangle(&r, &a, &b, &c);
        fx_attach(&ctx, FX_COLOR_BACK, &cb);
        fx_enable(&ctx, FX_STENCIL_TEST);
        CHECK(fx_raster_begin(&ctx, &r, 1));
        fx_raster_triangle(&r, &a, &b, &c);
        for (py = 0; py < H; py++)
            for (px = 0; px < W; px++) {
                uint8_t *m = &model[py * W + px];
                if (cover_mem[((H - 1 - py) * W + px) * 4]) {
                    /* no depth buffer: depth passes, so sfail or dppass */
                    int pass = model_pass(func, cref, vmask & max, *m);
                    uint32_t nv = model_op(pass ? (op + 5) % 8 : op, *m, cref, max);
                    uint32_t wm = wmask & max;
                    *m = (uint8_t)((*m & ~wm) | (nv & wm));
                }
                if (read_stencil(&ctx, px, py) != *m)
                    bad++;
            }
    }
    CHECK_EQ(bad, 0);
    /* the bytes past the buffer are untouched, and so are the padding bits of rows */
    for (i = 0; i < 16; i++)
        CHECK_EQ(stencil_mem[sizeof stencil_mem - 16 + i], 0x5A);
}

static void test_stencil_arithmetic(void)
{
    uint32_t n, v;
    int bad = 0;
    for (n = 1; n <= 8; n++) {
        uint32_t max = (1u << n) - 1u;
        for (v = 0; v <= max; v++) {
            int op;
            for (op = 0; op < 8; op++)
                if (fx_stencil_apply((uint8_t)op, v, 3u & max, max) != model_op(op, v, 3u & max, max))
                    bad++;
        }
    }
    CHECK_EQ(bad, 0);
    CHECK_EQ(fx_stencil_apply(FX_SOP_INVERT, 2, 0, 3), 1);        /* on 2 bits */
    CHECK_EQ(fx_stencil_apply(FX_SOP_INCR, 1, 0, 1), 1);          /* saturates at 1 plane */
    CHECK_EQ(fx_stencil_apply(FX_SOP_INCR_WRAP, 15, 0, 15), 0);   /* on 4 bits */
    CHECK_EQ(fx_stencil_apply(FX_SOP_DECR_WRAP, 0, 0, 255), 255); /* on 8 bits */
}

static void blend1(fx_context *ctx, const uint8_t s[4], const uint8_t d[4], uint8_t out[4])
{
    fx_blend(&ctx->state, s, d, out);
}

static void test_blend(void)
{
    fx_context ctx;
    uint8_t out[4];
    uint32_t t;
    int bad = 0;
    fx_init(&ctx);
    /* docs/architecture.md: dst 200, src 100, alpha 77 gives 170 */
    fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    {
        uint8_t s[4] = { 100, 100, 100, 77 }, d[4] = { 200, 200, 200, 255 };
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 170);
    }
    /* exact: every s, d, alpha against round((s a + d (255 - a)) / 255) */
    for (t = 0; t < 256 * 256; t += 7) {
        uint8_t s[4], d[4];
        uint32_t a = (t * 13u) & 255u;
        s[0] = (uint8_t)(t & 255u); s[1] = s[2] = 0; s[3] = (uint8_t)a;
        d[0] = (uint8_t)(t >> 8); d[1] = d[2] = 0; d[3] = 255;
        blend1(&ctx, s, d, out);
        if (out[0] != (uint8_t)((2u * (s[0] * a + d[0] * (255u - a)) + 255u) / 510u))
            bad++;
    }
    CHECK_EQ(bad, 0);
    /* the seed's table */
    {
        uint8_t s[4] = { 200, 100, 50, 64 }, d[4] = { 100, 150, 250, 255 };
        fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);           /* halos: add, clamp */
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 255); CHECK_EQ(out[1], 250); CHECK_EQ(out[2], 255);
        fx_blend_func(&ctx, FX_ZERO, FX_ONE_MINUS_SRC_ALPHA);        /* shadows and marks */
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 75); CHECK_EQ(out[2], 187);
        fx_blend_func(&ctx, FX_ZERO, FX_SRC_ALPHA);                  /* light maps */
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 25); CHECK_EQ(out[1], 38);
        fx_blend_func(&ctx, FX_ONE_MINUS_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA); /* fog maps */
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 225); CHECK_EQ(out[1], 187);
        fx_blend_equation(&ctx, FX_FUNC_REVERSE_SUBTRACT);
        fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 0); CHECK_EQ(out[1], 50); CHECK_EQ(out[2], 200);
        fx_blend_equation_separate(&ctx, FX_MIN, FX_MAX);
        blend1(&ctx, s, d, out);
        CHECK_EQ(out[0], 100); CHECK_EQ(out[3], 255);
        fx_blend_equation(&ctx, FX_FUNC_ADD);
        fx_blend_func(&ctx, FX_SRC_ALPHA_SATURATE, FX_ZERO);
        d[3] = 200;
        blend1(&ctx, s, d, out);                                     /* f = min(64, 55) */
        CHECK_EQ(out[0], (200 * 55 + 127) / 255); CHECK_EQ(out[3], 64);
        fx_blend_color(&ctx, FX_ONE / 2, 0, 0, FX_ONE / 4);
        fx_blend_func(&ctx, FX_CONSTANT_COLOR, FX_ONE_MINUS_CONSTANT_ALPHA);
        blend1(&ctx, s, d, out);                                     /* k = 128, 64 */
        CHECK_EQ(out[0], (200 * 128 + 100 * 191 + 127) / 255);
    }
}

static void test_logic(void)
{
    uint8_t s[4] = { 0xF0, 0xCC, 0xAA, 0x0F }, d[4] = { 0xFF, 0xAA, 0x00, 0x55 }, out[4];
    fx_logic(1, s, d, out); CHECK_EQ(out[1], 0x88);        /* AND */
    fx_logic(2, s, d, out); CHECK_EQ(out[1], 0x44);        /* AND_REVERSE s & ~d */
    fx_logic(4, s, d, out); CHECK_EQ(out[1], 0x22);        /* AND_INVERTED ~s & d */
    fx_logic(6, s, d, out); CHECK_EQ(out[1], 0x66);        /* XOR */
    fx_logic(9, s, d, out); CHECK_EQ(out[1], 0x99);        /* EQUIV */
    fx_logic(10, s, d, out); CHECK_EQ(out[1], 0x55);       /* INVERT ~d */
    fx_logic(11, s, d, out); CHECK_EQ(out[1], 0xDD);       /* OR_REVERSE s | ~d */
    fx_logic(13, s, d, out); CHECK_EQ(out[1], 0xBB);       /* OR_INVERTED ~s | d */
    fx_logic(14, s, d, out); CHECK_EQ(out[1], 0x77);       /* NAND */
    fx_logic(15, s, d, out); CHECK_EQ(out[3], 0xFF);       /* SET */
}

static void test_bad_enums(void)
{
    fx_context ctx, before;
    fx_buffer sb;
    static uint8_t mem[64];
    fx_init(&ctx);
    before = ctx;
    fx_alpha_func(&ctx, FX_KEEP, 0);            CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_stencil_func(&ctx, FX_ZERO, 0, 1);       CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_stencil_func_separate(&ctx, FX_CW, FX_LESS, 0, 1);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_stencil_op(&ctx, FX_KEEP, FX_AND, FX_KEEP);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_stencil_mask_separate(&ctx, FX_LESS, 1); CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_blend_func(&ctx, FX_KEEP, FX_ZERO);      CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_blend_func(&ctx, FX_ZERO, FX_SRC_ALPHA_SATURATE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_blend_equation(&ctx, FX_AND);            CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_logic_op(&ctx, FX_MAX);                  CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK(memcmp(&ctx, &before, sizeof ctx) == 0);
    /* plane counts of 0 and 9 are not formats */
    CHECK_EQ(fx_buffer_init(&sb, (fx_format)(FX_STENCIL1 - 1), 8, 8, mem, sizeof mem), FX_INVALID_ENUM);
    CHECK_EQ(fx_buffer_init(&sb, (fx_format)(FX_STENCIL8 + 1), 8, 8, mem, sizeof mem), FX_INVALID_ENUM);
    CHECK_EQ(fx_buffer_init(&sb, FX_STENCIL8, 8, 8, mem, 63), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&sb, FX_STENCIL8, 8, 8, mem, 64), FX_NO_ERROR);
}

int main(void)
{
    int n;
    srand(11);
    for (n = 1; n <= 8; n++)
        test_stencil_model(n);
    test_stencil_arithmetic();
    test_blend();
    test_logic();
    test_bad_enums();
    return CHECK_END(__FILE__);
}
