/* The error contract (docs/architecture.md 1): invalid enums, NULL and undersized buffers, zero and
 * huge sizes, out-of-range coordinates set the sticky error, change nothing, and never
 * write outside the caller's buffers (guard bytes around every buffer stay intact). */
#include <string.h>
#include "fixel.h"
#include "../check.h"

#define W 32
#define H 24
#define GUARD 64
#define PAT 0xA5

static uint32_t color_words[(GUARD * 2 + W * H * 4) / 4];
static uint32_t depth_words[(GUARD * 2 + W * H * 4) / 4];
static uint8_t *color_mem = (uint8_t *)color_words;
static uint8_t *depth_mem = (uint8_t *)depth_words;

static int guards_intact(const uint8_t *mem, size_t body)
{
    size_t i;
    for (i = 0; i < GUARD; i++)
        if (mem[i] != PAT || mem[GUARD + body + i] != PAT)
            return 0;
    return 1;
}

static void setup(fx_context *ctx)
{
    fx_buffer cb, db;
    /* the descriptions' padding bytes too: the tests compare whole contexts (MSan) */
    memset(&cb, 0, sizeof cb);
    memset(&db, 0, sizeof db);
    memset(color_words, PAT, sizeof color_words);
    memset(depth_words, PAT, sizeof depth_words);
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&cb, FX_RGBA8888, W, H, color_mem + GUARD, W * H * 4), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&db, FX_DEPTH24, W, H, depth_mem + GUARD, W * H * 4), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &cb);
    fx_attach(ctx, FX_DEPTH, &db);
    fx_viewport(ctx, 0, 0, W, H);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

static void check_guards(void)
{
    CHECK(guards_intact(color_mem, W * H * 4));
    CHECK(guards_intact(depth_mem, W * H * 4));
}

static void test_buffers(void)
{
    static uint32_t mem[64];
    fx_buffer b, before;
    memset(&b, 0x5A, sizeof b);
    before = b;
    CHECK_EQ(fx_buffer_bytes(FX_RGB565, 10, 10), 200);
    CHECK_EQ(fx_buffer_bytes(FX_STENCIL1 + 2, 10, 2), 2 * 2 * 3);
    CHECK_EQ(fx_buffer_bytes(FX_ACCUM16, 2, 2), 32);
    CHECK_EQ(fx_buffer_bytes(FX_RGB565, 0, 10), 0);
    CHECK_EQ(fx_buffer_bytes(FX_RGB565, FX_MAX_SIZE + 1, 10), 0);
    CHECK_EQ(fx_buffer_bytes((fx_format)99, 10, 10), 0);
    CHECK_EQ(fx_buffer_init(&b, (fx_format)99, 4, 4, mem, sizeof mem), FX_INVALID_ENUM);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 4, 4, NULL, sizeof mem), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 4, 4, mem, 63), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 0, 4, mem, sizeof mem), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_DEPTH24, 2, 2, (uint8_t *)mem + 1, 32), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(NULL, FX_RGBA8888, 4, 4, mem, sizeof mem), FX_INVALID_VALUE);
    CHECK(memcmp(&b, &before, sizeof b) == 0);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 4, 4, mem, sizeof mem), FX_NO_ERROR);
    CHECK_EQ(b.stride, 16);
}

static void test_attach(void)
{
    fx_context ctx;
    fx_buffer bad, small;
    static uint32_t mem[16];
    setup(&ctx);
    fx_attach(&ctx, (fx_enum)12345, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);           /* read clears */
    CHECK_EQ(fx_buffer_init(&small, FX_DEPTH16, 4, 4, mem, sizeof mem), FX_NO_ERROR);
    fx_attach(&ctx, FX_DEPTH, &small);                    /* size mismatch */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK_EQ(ctx.depth.width, W);
    fx_attach(&ctx, FX_COLOR_FRONT, &small);              /* depth format as colour */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    bad = small;
    bad.stride = 3;                                       /* shorter than a row */
    fx_attach(&ctx, FX_DEPTH, &bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    bad = small;
    bad.data = NULL;
    fx_attach(&ctx, FX_DEPTH, &bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    /* the first error sticks */
    fx_depth_func(&ctx, (fx_enum)1);
    fx_viewport(&ctx, 0, 0, -1, 5);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    check_guards();
}

static void test_state_enums(void)
{
    fx_context ctx, before;
    setup(&ctx);
    before = ctx;
    fx_enable(&ctx, (fx_enum)7);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_disable(&ctx, FX_TRIANGLES);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_depth_func(&ctx, (fx_enum)(FX_ALWAYS + 1));
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_shade_model(&ctx, FX_CW);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_cull_face(&ctx, FX_CCW);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_front_face(&ctx, FX_BACK);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_draw_buffer(&ctx, FX_FRONT_AND_BACK);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_viewport(&ctx, 0, 0, FX_MAX_VIEWPORT + 1, 4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_viewport(&ctx, -FX_MAX_VIEWPORT - 1, 0, 4, 4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_scissor(&ctx, 0, 0, 4, -4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_clear(&ctx, 0x1u);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK(memcmp(&ctx, &before, sizeof ctx) == 0);
    /* NULL contexts are ignored */
    fx_init(NULL);
    fx_enable(NULL, FX_DEPTH_TEST);
    fx_clear(NULL, FX_COLOR_BUFFER_BIT);
    CHECK_EQ(fx_get_error(NULL), FX_INVALID_VALUE);
    check_guards();
}

static void test_clamps(void)
{
    fx_context ctx;
    setup(&ctx);
    fx_depth_range(&ctx, -FX_ONE, 3 * FX_ONE);
    CHECK_EQ(ctx.state.depth_near, 0);
    CHECK_EQ(ctx.state.depth_far, FX_ONE);
    fx_clear_color(&ctx, -5, FX_ONE / 2, 2 * FX_ONE, FX_ONE);
    CHECK_EQ(ctx.state.clear_rgba[0], 0);
    CHECK_EQ(ctx.state.clear_rgba[1], 128);
    CHECK_EQ(ctx.state.clear_rgba[2], 255);
    fx_scissor(&ctx, -100000, 100000, 1 << 30, 1 << 30);  /* GL takes any box */
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_enable(&ctx, FX_SCISSOR_TEST);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    check_guards();
}

static void test_clear_scissor_and_masks(void)
{
    fx_context ctx;
    const uint8_t *p;
    setup(&ctx);
    fx_clear_color(&ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_clear_color(&ctx, 0, 0, 0, 0);
    fx_scissor(&ctx, 2, 3, 4, 5);                        /* window rows 3..7 */
    fx_enable(&ctx, FX_SCISSOR_TEST);
    fx_color_mask(&ctx, 1, 0, 1, 1);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    p = color_mem + GUARD + ((H - 1 - 3) * W + 2) * 4;  /* window (2, 3) */
    CHECK_EQ(p[0], 0);
    CHECK_EQ(p[1], 255);                                 /* masked */
    p = color_mem + GUARD + ((H - 1 - 8) * W + 2) * 4;  /* window (2, 8): outside */
    CHECK_EQ(p[0], 255);
    p = color_mem + GUARD + ((H - 1 - 3) * W + 6) * 4;  /* window (6, 3): outside */
    CHECK_EQ(p[0], 255);
    check_guards();
}

static void test_draw_without_target(void)
{
    fx_context ctx;
    fx_init(&ctx);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);                 /* nothing attached: no-op */
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* The dirty box covers what draws and clears wrote, in memory coordinates. */
static void test_dirty_rect(void)
{
    fx_context ctx;
    fx_rect d;
    fx_window_vertex v[3];
    int k;
    setup(&ctx);
    fx_dirty_rect(&ctx, &d);
    CHECK_EQ(d.w, 0);
    memset(v, 0, sizeof v);
    for (k = 0; k < 3; k++) {
        v[k].w = FX_ONE;
        v[k].rgba[3] = 255;
    }
    v[0].x = FX_FIXED(3); v[0].y = FX_FIXED(2);
    v[1].x = FX_FIXED(9); v[1].y = FX_FIXED(2);
    v[2].x = FX_FIXED(3); v[2].y = FX_FIXED(7);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    fx_dirty_rect(&ctx, &d);
    /* window rows 2..6 are memory rows H-7 .. H-3 */
    CHECK(d.x <= 3 && d.x + d.w >= 9 && d.x + d.w <= 10);
    CHECK(d.y <= H - 7 && d.y >= H - 8 && d.y + d.h == H - 2);
    fx_dirty_reset(&ctx);
    fx_scissor(&ctx, 1, 1, 2, 2);
    fx_enable(&ctx, FX_SCISSOR_TEST);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_dirty_rect(&ctx, &d);
    CHECK_EQ(d.x, 1);
    CHECK_EQ(d.w, 2);
    CHECK_EQ(d.y, H - 3);
    CHECK_EQ(d.h, 2);
    check_guards();
}

int main(void)
{
    test_dirty_rect();
    test_buffers();
    test_attach();
    test_state_enums();
    test_clamps();
    test_clear_scissor_and_masks();
    test_draw_without_target();
    return CHECK_END(__FILE__);
}
