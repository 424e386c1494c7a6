/* Pixel exactness on the panel sizes (issue 16): through fx_ortho(0, W, 0, H, -1, 1) a
 * rectangle with integer corners (x0, y0) - (x1, y1) covers exactly the pixels i in
 * [x0, x1), j in [y0, y1): no more, no fewer, each once (the two triangles of the quad
 * are drawn with additive blending, so a pixel drawn twice on the diagonal shows).
 * Public API only; rectangles random, plus the whole panel, 1-pixel lines and the
 * borders, also under an integer fx_translate and as FX_SHORT arrays. */
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "../check.h"

static const int panels[][2] = { { 320, 240 }, { 240, 240 }, { 135, 240 }, { 480, 320 },
                                 { 160, 128 }, { 800, 480 } };

static uint32_t rng = 0x9e3779b9u;
static int rnd(int lo, int hi)   /* [lo, hi] */
{
    rng = rng * 1664525u + 1013904223u;
    return lo + (int)((rng >> 8) % (uint32_t)(hi - lo + 1));
}

static uint8_t pixels[800 * 480 * 4];

/* Draws the rectangle: way 0 S15.16 corners, 1 from the origin moved by an integer
 * fx_translate, 2 an FX_SHORT array. */
static void draw_rect(fx_context *ctx, int x0, int y0, int x1, int y1, int way)
{
    fx_fixed v[8];
    int16_t sv[8];
    int i, dx = 0, dy = 0;
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_load_identity(ctx);
    if (way == 1) {
        fx_translate(ctx, FX_FIXED(x0), FX_FIXED(y0), 0);
        dx = x0;
        dy = y0;
    }
    v[0] = FX_FIXED(x0 - dx); v[1] = FX_FIXED(y0 - dy);
    v[2] = FX_FIXED(x1 - dx); v[3] = FX_FIXED(y0 - dy);
    v[4] = FX_FIXED(x1 - dx); v[5] = FX_FIXED(y1 - dy);
    v[6] = FX_FIXED(x0 - dx); v[7] = FX_FIXED(y1 - dy);
    if (way == 2) {
        for (i = 0; i < 8; i++) sv[i] = (int16_t)(v[i] / FX_ONE);
        fx_vertex_array(ctx, 2, FX_SHORT, 0, 4, FX_ONE, sv);
    } else {
        fx_vertex_array(ctx, 2, FX_FIXED_TYPE, 0, 4, 0, v);
    }
    fx_draw_arrays(ctx, FX_TRIANGLE_FAN, 0, 4);
}

int main(void)
{
    long total_wrong = 0, rects = 0;
    size_t p;
    for (p = 0; p < sizeof panels / sizeof panels[0]; p++) {
        const int w = panels[p][0], h = panels[p][1];
        static fx_context ctx;
        fx_buffer color;
        long wrong_here = 0;
        int iter;
        fx_init(&ctx);
        fx_buffer_init(&color, FX_RGBA8888, (uint16_t)w, (uint16_t)h, pixels, sizeof pixels);
        fx_attach(&ctx, FX_COLOR_BACK, &color);
        fx_viewport(&ctx, 0, 0, w, h);
        fx_matrix_mode(&ctx, FX_PROJECTION);
        fx_ortho(&ctx, 0, FX_FIXED(w), 0, FX_FIXED(h), -FX_ONE, FX_ONE);
        fx_enable(&ctx, FX_BLEND);
        fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
        fx_color(&ctx, FX_ONE / 255, FX_ONE / 255, FX_ONE / 255, FX_ONE);
        fx_clear_color(&ctx, 0, 0, 0, 0);
        for (iter = 0; iter < 400; iter++) {
            int x0, y0, x1, y1, how = iter % 3, i, j;
            long wrong = 0;
            if (iter == 0) { x0 = 0; y0 = 0; x1 = w; y1 = h; }
            else if (iter < 5) {                 /* 1-pixel lines on the borders */
                x0 = iter == 2 ? w - 1 : 0;
                y0 = iter == 4 ? h - 1 : 0;
                x1 = iter <= 2 ? x0 + 1 : w;
                y1 = iter <= 2 ? h : y0 + 1;
            } else if (iter < 60) {              /* thin lines anywhere */
                x0 = rnd(0, w - 1);
                y0 = rnd(0, h - 1);
                x1 = (iter & 1) ? x0 + 1 : rnd(x0 + 1, w);
                y1 = (iter & 1) ? rnd(y0 + 1, h) : y0 + 1;
            } else {
                x0 = rnd(0, w - 1);
                x1 = rnd(x0 + 1, w);
                y0 = rnd(0, h - 1);
                y1 = rnd(y0 + 1, h);
            }
            draw_rect(&ctx, x0, y0, x1, y1, how);
            CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
            for (j = 0; j < h; j++) {
                const uint8_t *row = pixels + (size_t)(h - 1 - j) * (size_t)w * 4;
                for (i = 0; i < w; i++) {
                    int want = i >= x0 && i < x1 && j >= y0 && j < y1;
                    if (row[4 * i] != want) wrong++;
                }
            }
            if (wrong != 0 && wrong_here == 0)
                printf("%dx%d: rectangle (%d, %d)-(%d, %d) (way %d): %ld pixels wrong\n", w, h,
                       x0, y0, x1, y1, how, wrong);
            wrong_here += wrong;
            rects++;
        }
        printf("%dx%d: 400 rectangles, %ld pixels wrong\n", w, h, wrong_here);
        total_wrong += wrong_here;
    }
    CHECK_EQ(rects, 2400);
    CHECK_EQ(total_wrong, 0);
    return CHECK_END(__FILE__);
}
