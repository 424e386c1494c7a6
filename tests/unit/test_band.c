/* Band rendering: the same scene drawn whole and in bands of 1, 7, 16 and 48 rows gives
 * identical colour, depth and stencil bytes; arena overflow, bad band heights and a
 * callback that stops are clear errors. */
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "../check.h"

#define W 40
#define H 48

static uint16_t full_color[W * H], full_depth[W * H];
static uint8_t full_stencil[2 * (W / 8) * H];
static int16_t full_accum[W * H * 4];
static uint16_t band_color[W * H], band_depth[W * H];
static uint8_t band_stencil[2 * (W / 8) * H];
static int16_t band_accum[W * H * 4];
static uint16_t out_color[W * H], out_depth[W * H];
static uint8_t out_stencil[2 * (W / 8) * H];
static uint64_t arena_words[8192];

static void attach(fx_context *ctx, uint16_t rows, uint16_t *c, uint16_t *d, uint8_t *s,
                   int16_t *a)
{
    fx_buffer b;
    CHECK_EQ(fx_buffer_init(&b, FX_RGB565, W, rows, c, W * rows * 2), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &b);
    CHECK_EQ(fx_buffer_init(&b, FX_DEPTH16, W, rows, d, W * rows * 2), FX_NO_ERROR);
    fx_attach(ctx, FX_DEPTH, &b);
    CHECK_EQ(fx_buffer_init(&b, FX_STENCIL1 + 1, W, rows, s, 2 * (W / 8) * rows), FX_NO_ERROR);
    fx_attach(ctx, FX_STENCIL, &b);
    CHECK_EQ(fx_buffer_init(&b, FX_ACCUM16, W, rows, a, W * rows * 8), FX_NO_ERROR);
    fx_attach(ctx, FX_ACCUM, &b);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

static const fx_fixed quad[] = {
    -FX_ONE, -FX_ONE, 0, FX_ONE, -FX_ONE, 0, FX_ONE, FX_ONE, 0, -FX_ONE, FX_ONE, 0,
};
static const uint8_t quad_idx[] = { 0, 1, 2, 0, 2, 3 };

/* A multi-pass frame: clears, a perspective scene with depth, a stencil mask, blending
 * through it, window-coordinate triangles, and an accumulation of two shifted draws. */
static void scene(fx_context *ctx)
{
    fx_window_vertex wv[3];
    int k, pass;
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear_color(ctx, FX_ONE / 4, 0, FX_ONE / 2, FX_ONE);
    fx_clear_accum(ctx, 0, 0, 0, 0);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                      FX_ACCUM_BUFFER_BIT);
    fx_matrix_mode(ctx, FX_PROJECTION);
    fx_load_identity(ctx);
    fx_frustum(ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, FX_FIXED(20));
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_vertex_array(ctx, 3, FX_FIXED_TYPE, 0, 4, 0, quad);
    fx_enable(ctx, FX_DEPTH_TEST);
    fx_enable(ctx, FX_STENCIL_TEST);
    for (pass = 0; pass < 2; pass++) {
        /* the second pass is flat shaded: compact flat records in band mode */
        fx_shade_model(ctx, pass ? FX_FLAT : FX_SMOOTH);
        fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
        fx_stencil_func(ctx, FX_ALWAYS, 1, 3);
        fx_stencil_op(ctx, FX_KEEP, FX_INCR, FX_INCR);
        for (k = 0; k < 5; k++) {
            fx_load_identity(ctx);
            fx_translate(ctx, FX_ONE * (k - 2) / 3 + pass * FX_ONE / 50, FX_ONE * (k % 3 - 1) / 4,
                         -FX_FIXED(3) - k * FX_ONE / 2);
            fx_rotate(ctx, FX_FIXED(20 * k + 10), FX_ONE, FX_ONE / 2, 0);
            fx_color(ctx, FX_ONE * k / 5, FX_ONE - FX_ONE * k / 6, FX_ONE / 3, FX_ONE);
            fx_draw_elements(ctx, FX_TRIANGLES, 6, FX_UNSIGNED_BYTE, quad_idx);
        }
        /* blend a window triangle where the stencil count is 2 */
        fx_stencil_func(ctx, FX_EQUAL, 2, 3);
        fx_stencil_op(ctx, FX_KEEP, FX_KEEP, FX_KEEP);
        fx_enable(ctx, FX_BLEND);
        fx_blend_func(ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
        fx_disable(ctx, FX_DEPTH_TEST);
        memset(wv, 0, sizeof wv);
        for (k = 0; k < 3; k++) {
            wv[k].w = FX_ONE;
            wv[k].rgba[0] = 255;
            wv[k].rgba[1] = (uint8_t)(80 * k);
            wv[k].w = FX_ONE + k * FX_ONE / 2;   /* perspective colours when smooth */
            wv[k].rgba[3] = 128;
        }
        wv[0].x = FX_FIXED(1); wv[0].y = FX_FIXED(2) + 5000;
        wv[1].x = FX_FIXED(39); wv[1].y = FX_FIXED(20);
        wv[2].x = FX_FIXED(10); wv[2].y = FX_FIXED(47) - 3000;
        fx_draw_window(ctx, FX_TRIANGLES, wv, 3);
        fx_disable(ctx, FX_BLEND);
        fx_enable(ctx, FX_DEPTH_TEST);
        fx_accum(ctx, FX_ACCUM_OP, FX_ONE / 2);
    }
    fx_accum(ctx, FX_RETURN, FX_ONE);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

typedef struct band_copy {
    uint16_t rows;
    int calls, stop_after;
} band_copy;

static int copy_band(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    band_copy *bc = (band_copy *)user;
    (void)ctx;
    memcpy(out_color + first_row * W, band_color, (size_t)rows * W * 2);
    memcpy(out_depth + first_row * W, band_depth, (size_t)rows * W * 2);
    /* plane p of the band is rows of W/8 bytes at p * band_rows * W/8 */
    memcpy(out_stencil + first_row * (W / 8), band_stencil, (size_t)rows * (W / 8));
    memcpy(out_stencil + H * (W / 8) + first_row * (W / 8),
           band_stencil + bc->rows * (W / 8), (size_t)rows * (W / 8));
    bc->calls++;
    return bc->stop_after != 0 && bc->calls >= bc->stop_after;
}

static void test_bands_identical(void)
{
    static const uint16_t heights[4] = { 1, 7, 16, H };
    fx_context ctx;
    int i;
    fx_init(&ctx);
    attach(&ctx, H, full_color, full_depth, full_stencil, full_accum);
    scene(&ctx);
    for (i = 0; i < 4; i++) {
        band_copy bc;
        bc.rows = heights[i];
        bc.calls = 0;
        bc.stop_after = 0;
        memset(out_color, 0, sizeof out_color);
        fx_init(&ctx);
        attach(&ctx, heights[i], band_color, band_depth, band_stencil, band_accum);
        CHECK_EQ(fx_frame_begin(&ctx, arena_words, sizeof arena_words, H, heights[i]),
                 FX_NO_ERROR);
        scene(&ctx);
        CHECK_EQ(fx_frame_end(&ctx, copy_band, &bc), FX_NO_ERROR);
        CHECK_EQ(bc.calls, (H + heights[i] - 1) / heights[i]);
        CHECK(memcmp(out_color, full_color, sizeof out_color) == 0);
        CHECK(memcmp(out_depth, full_depth, sizeof out_depth) == 0);
        CHECK(memcmp(out_stencil, full_stencil, sizeof out_stencil) == 0);
    }
    /* the scene is not trivial: several colours */
    {
        int distinct = 0;
        for (i = 1; i < W * H; i++)
            distinct += full_color[i] != full_color[i - 1];
        CHECK(distinct > 50);
    }
}

static void test_band_errors(void)
{
    fx_context ctx;
    band_copy bc;
    memset(&bc, 0, sizeof bc);
    fx_init(&ctx);
    attach(&ctx, 8, band_color, band_depth, band_stencil, band_accum);
    CHECK_EQ(fx_frame_begin(&ctx, arena_words, sizeof arena_words, H, 0), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_begin(&ctx, arena_words, sizeof arena_words, H, 9), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_begin(&ctx, arena_words, sizeof arena_words, 4, 8), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_begin(&ctx, NULL, sizeof arena_words, H, 8), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_end(&ctx, copy_band, &bc), FX_INVALID_OPERATION);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    /* overflow: the scene does not fit in 600 bytes */
    CHECK_EQ(fx_frame_begin(&ctx, arena_words, 600, H, 8), FX_NO_ERROR);
    memset(band_color, 0x5A, sizeof band_color);

    {
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
        fx_viewport(&ctx, 0, 0, W, H);
        fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 4, 0, quad);
        fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_BYTE, quad_idx);
        fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_BYTE, quad_idx);
    }
    CHECK_EQ(fx_get_error(&ctx), FX_OUT_OF_MEMORY);
    bc.rows = 8;
    CHECK_EQ(fx_frame_end(&ctx, copy_band, &bc), FX_OUT_OF_MEMORY);
    CHECK_EQ(bc.calls, 0);
    CHECK_EQ(band_color[0], 0x5A5A);            /* nothing drawn */
    /* a callback that stops after the second band */
    bc.stop_after = 2;
    CHECK_EQ(fx_frame_begin(&ctx, arena_words, sizeof arena_words, H, 8), FX_NO_ERROR);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_attach(&ctx, FX_DEPTH, NULL);            /* not while recording */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK_EQ(fx_frame_end(&ctx, copy_band, &bc), FX_BAND_ABORTED);
    CHECK_EQ(bc.calls, 2);
    CHECK_EQ(fx_get_error(&ctx), FX_BAND_ABORTED);
    CHECK(ctx.depth.data != NULL);
}

/* Issue 17 C4: fx_dirty_rect after a band frame is the whole frame's box (memory rows
 * of the frame), for a triangle alone and for a scissored clear plus a triangle. */
static void dirty_scene(fx_context *ctx, int with_clear)
{
    fx_window_vertex wv[3];
    int k;
    fx_viewport(ctx, 0, 0, W, H);
    if (with_clear) {
        fx_enable(ctx, FX_SCISSOR_TEST);
        fx_scissor(ctx, 3, 30, 9, 11);             /* window rows 30..40: memory 7..17 */
        fx_clear(ctx, FX_COLOR_BUFFER_BIT);
        fx_disable(ctx, FX_SCISSOR_TEST);
    }
    memset(wv, 0, sizeof wv);
    for (k = 0; k < 3; k++) {
        wv[k].w = FX_ONE;
        wv[k].rgba[0] = wv[k].rgba[3] = 255;
    }
    wv[0].x = FX_FIXED(20); wv[0].y = FX_FIXED(2);
    wv[1].x = FX_FIXED(33); wv[1].y = FX_FIXED(9);
    wv[2].x = FX_FIXED(25); wv[2].y = FX_FIXED(21);
    fx_draw_window(ctx, FX_TRIANGLES, wv, 3);
}

static void test_band_dirty(void)
{
    static const uint16_t heights[4] = { 1, 7, 16, H };
    int with_clear, i;
    for (with_clear = 0; with_clear < 2; with_clear++) {
        fx_context ctx;
        fx_rect whole, band;
        fx_init(&ctx);
        attach(&ctx, H, full_color, full_depth, full_stencil, full_accum);
        dirty_scene(&ctx, with_clear);
        fx_dirty_rect(&ctx, &whole);
        CHECK(whole.w > 0 && whole.h > 0);
        for (i = 0; i < 4; i++) {
            band_copy bc;
            memset(&bc, 0, sizeof bc);
            bc.rows = heights[i];
            fx_init(&ctx);
            attach(&ctx, heights[i], band_color, band_depth, band_stencil, band_accum);
            CHECK_EQ(fx_frame_begin(&ctx, arena_words, sizeof arena_words, H, heights[i]),
                     FX_NO_ERROR);
            dirty_scene(&ctx, with_clear);
            CHECK_EQ(fx_frame_end(&ctx, copy_band, &bc), FX_NO_ERROR);
            fx_dirty_rect(&ctx, &band);
            CHECK_EQ(band.x, whole.x);
            CHECK_EQ(band.y, whole.y);
            CHECK_EQ(band.w, whole.w);
            CHECK_EQ(band.h, whole.h);
        }
    }
}

static void test_memory_plan(void)
{
    fx_memory_plan p;
    CHECK_EQ(fx_band_memory(&p, FX_RGB565, 320, 16, 16, 1, 0, 50, 100, 0, 10, 4), FX_NO_ERROR);
    CHECK_EQ(p.color, 320 * 16 * 2);
    CHECK_EQ(p.depth, 320 * 16 * 2);
    CHECK_EQ(p.stencil, 40 * 16);
    CHECK_EQ(p.accum, 0);
    CHECK_EQ(p.context, sizeof(fx_context));
    CHECK(p.arena > 50 * 52 + 100 * 96);
    CHECK_EQ(p.total, p.color + p.depth + p.stencil + p.context + p.arena);
    CHECK_EQ(fx_band_memory(&p, FX_RGB565, 320, 0, 16, 1, 0, 0, 0, 0, 0, 0), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&p, FX_RGB565, 320, 16, 8, 1, 0, 0, 0, 0, 0, 0), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&p, FX_RGB565, 320, 16, 16, 9, 0, 0, 0, 0, 0, 0), FX_INVALID_VALUE);
}

int main(void)
{
    test_bands_identical();
    test_band_errors();
    test_band_dirty();
    test_memory_plan();
    return CHECK_END(__FILE__);
}
