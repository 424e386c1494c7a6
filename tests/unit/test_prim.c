/* Points and lines (src/prim.c, the rules of include/fixel.h at fx_draw_arrays): the
 * diamond-exit rule's first and last pixels, wide lines, point squares of odd and even
 * sizes, the stipple counter through strips and GL_LINES, smooth colour and depth along
 * a line, clipping (a line cut at the near plane, points outside dropped), band mode
 * giving the whole frame's bytes, and the calls' errors. */
#include <string.h>
#include "fixel.h"
#include "../check.h"

#define W 32
#define H 24

static uint8_t color[W * H * 4];
static uint16_t depth[W * H];
static uint8_t band_color[W * H * 4];
static uint64_t arena[4096];

static void setup(fx_context *ctx, uint8_t *c, uint16_t *d, uint16_t rows)
{
    fx_buffer b;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, W, rows, c, W * rows * 4), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &b);
    CHECK_EQ(fx_buffer_init(&b, FX_DEPTH16, W, rows, d, W * rows * 2), FX_NO_ERROR);
    fx_attach(ctx, FX_DEPTH, &b);
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear_color(ctx, 0, 0, 0, 0);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
}

/* Red of window pixel (x, y). */
static uint8_t red(int x, int y)
{
    return color[((H - 1 - y) * W + x) * 4];
}

static int lit_pixels(void)
{
    int n = 0, k;
    for (k = 0; k < W * H; k++) n += color[4 * k] != 0;
    return n;
}

static fx_window_vertex wv(double x, double y, uint8_t r)
{
    fx_window_vertex v;
    memset(&v, 0, sizeof v);
    v.x = (fx_fixed)(x * 65536.0);
    v.y = (fx_fixed)(y * 65536.0);
    v.z = FX_ONE / 2;
    v.w = FX_ONE;
    v.rgba[0] = r;
    v.rgba[3] = 255;
    return v;
}

static void draw(fx_context *ctx, fx_enum mode, const fx_window_vertex *v, uint32_t n)
{
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_draw_window(ctx, mode, v, n);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

static void test_diamond(fx_context *ctx)
{
    fx_window_vertex v[2];
    int x;
    /* centre to centre: the first pixel, not the last */
    v[0] = wv(2.5, 3.5, 200);
    v[1] = wv(10.5, 3.5, 200);
    draw(ctx, FX_LINES, v, 2);
    for (x = 0; x < W; x++) CHECK_EQ(red(x, 3) != 0, x >= 2 && x < 10);
    CHECK_EQ(lit_pixels(), 8);
    /* a past its centre but inside its diamond: drawn; b at 10.9, past the centre of
     * its pixel and inside its diamond: not drawn */
    v[0] = wv(2.75, 3.6, 200);
    v[1] = wv(10.875, 3.6, 200);
    draw(ctx, FX_LINES, v, 2);
    CHECK(red(2, 3) != 0);
    CHECK(red(10, 3) == 0);
    CHECK_EQ(lit_pixels(), 8);
    /* a past its centre outside the diamond (near the pixel's corner): the line starts
     * in the next column */
    v[0] = wv(2.9, 3.95, 200);
    v[1] = wv(10.5, 3.95, 200);
    draw(ctx, FX_LINES, v, 2);
    CHECK(red(2, 3) == 0);
    CHECK(red(3, 3) != 0);
    /* y-major: one pixel per row, the nearest centre */
    v[0] = wv(4.5, 2.5, 200);
    v[1] = wv(7.5, 20.5, 200);
    draw(ctx, FX_LINES, v, 2);
    CHECK_EQ(lit_pixels(), 18);
    CHECK(red(4, 2) != 0 && red(5, 8) != 0 && red(7, 19) != 0 && red(7, 20) == 0);
    /* zero length draws nothing */
    v[1] = v[0];
    draw(ctx, FX_LINES, v, 2);
    CHECK_EQ(lit_pixels(), 0);
}

static void test_wide(fx_context *ctx)
{
    fx_window_vertex v[2];
    int y;
    v[0] = wv(2.5, 10.25, 200);
    v[1] = wv(20.5, 10.25, 200);
    fx_line_width(ctx, FX_FIXED(3));
    draw(ctx, FX_LINES, v, 2);
    /* centres within 1.5 of y = 10.25: rows 9, 10, 11 */
    for (y = 0; y < H; y++) CHECK_EQ(red(5, y) != 0, y >= 9 && y <= 11);
    CHECK_EQ(lit_pixels(), 18 * 3);
    fx_line_width(ctx, FX_FIXED(2));
    draw(ctx, FX_LINES, v, 2);
    /* within 1 of 10.25: rows 9 (centre 9.5) and 10 (10.5) */
    for (y = 0; y < H; y++) CHECK_EQ(red(5, y) != 0, y == 9 || y == 10);
    fx_line_width(ctx, FX_ONE);
}

static void test_points(fx_context *ctx)
{
    fx_window_vertex v = wv(5.3, 5.7, 200);
    int x, y;
    draw(ctx, FX_POINTS, &v, 1);
    CHECK_EQ(lit_pixels(), 1);
    CHECK(red(5, 5) != 0);
    /* even sizes centre on the nearest pixel corner, (5, 6) */
    fx_point_size(ctx, FX_FIXED(2));
    draw(ctx, FX_POINTS, &v, 1);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            CHECK_EQ(red(x, y) != 0, x >= 4 && x <= 5 && y >= 5 && y <= 6);
    fx_point_size(ctx, FX_FIXED(3));
    draw(ctx, FX_POINTS, &v, 1);
    CHECK_EQ(lit_pixels(), 9);
    CHECK(red(4, 4) != 0 && red(6, 6) != 0 && red(7, 6) == 0);
    /* a point over the buffer's edge is cut to it */
    v = wv(0.5, 0.5, 200);
    fx_point_size(ctx, FX_FIXED(5));
    draw(ctx, FX_POINTS, &v, 1);
    CHECK_EQ(lit_pixels(), 9);
    fx_point_size(ctx, FX_ONE);
}

/* Pixels of row y lit. */
static int row_pixels(int y)
{
    int x, n = 0;
    for (x = 0; x < W; x++) n += red(x, y) != 0;
    return n;
}

static void test_stipple(fx_context *ctx)
{
    fx_window_vertex v[4];
    int x;
    fx_enable(ctx, FX_LINE_STIPPLE);
    fx_line_stipple(ctx, 2, 0x0003);   /* bits 0, 1: 4 pixels on, 28 off */
    v[0] = wv(0.5, 4.5, 200);
    v[1] = wv(31.5, 4.5, 200);
    draw(ctx, FX_LINES, v, 2);
    for (x = 0; x < W; x++) CHECK_EQ(red(x, 4) != 0, x < 4);
    /* the counter runs on through a strip: its second segment starts at 10 */
    v[0] = wv(0.5, 6.5, 200);
    v[1] = wv(10.5, 6.5, 200);
    v[2] = wv(31.5, 6.5, 200);
    draw(ctx, FX_LINE_STRIP, v, 3);
    CHECK_EQ(row_pixels(6), 4);
    /* ... and starts again at each FX_LINES segment */
    v[2] = v[1];
    v[3] = wv(31.5, 6.5, 200);
    draw(ctx, FX_LINES, v, 4);
    CHECK_EQ(row_pixels(6), 8);
    CHECK(red(10, 6) != 0 && red(13, 6) != 0 && red(14, 6) == 0);
    /* a loop closes back to its first vertex, the counter running on */
    fx_line_stipple(ctx, 1, 0xFFFF);
    v[0] = wv(2.5, 2.5, 200);
    v[1] = wv(12.5, 2.5, 200);
    v[2] = wv(12.5, 12.5, 200);
    draw(ctx, FX_LINE_LOOP, v, 3);
    CHECK(red(2, 2) != 0 && red(12, 2) != 0 && red(12, 11) != 0 && red(7, 7) != 0);
    CHECK_EQ(lit_pixels(), 30);
    fx_disable(ctx, FX_LINE_STIPPLE);
}

static void test_smooth_depth(fx_context *ctx)
{
    fx_window_vertex v[2];
    int x, prev = -1;
    v[0] = wv(0.5, 8.5, 0);
    v[1] = wv(30.5, 8.5, 240);
    draw(ctx, FX_LINES, v, 2);
    /* column x takes its centre's place between the ends: 240 * x / 30 */
    for (x = 0; x < 30; x++) {
        CHECK_MSG(red(x, 8) >= prev && red(x, 8) - 8 * x <= 1 && 8 * x - red(x, 8) <= 1,
                  "x %d red %d", x, red(x, 8));
        prev = red(x, 8);
    }
    /* flat: the second vertex's colour */
    fx_shade_model(ctx, FX_FLAT);
    draw(ctx, FX_LINES, v, 2);
    CHECK_EQ(red(0, 8), 240);
    fx_shade_model(ctx, FX_SMOOTH);
    /* depth along the line: a line from z 0 to 1 behind a horizontal one at 0.5 */
    fx_enable(ctx, FX_DEPTH_TEST);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    v[0] = wv(10.5, 0.5, 100);
    v[1] = wv(10.5, 20.5, 100);
    v[0].z = 0;
    v[1].z = FX_ONE;
    fx_draw_window(ctx, FX_LINES, v, 2);
    v[0] = wv(0.5, 5.5, 50);
    v[1] = wv(30.5, 5.5, 50);
    fx_draw_window(ctx, FX_LINES, v, 2);   /* z 0.5, behind the first line's 0.25 */
    CHECK_EQ(red(10, 5), 100);
    v[0] = wv(0.5, 15.5, 50);
    v[1] = wv(30.5, 15.5, 50);
    fx_draw_window(ctx, FX_LINES, v, 2);   /* z 0.5, in front of the first line's 0.75 */
    CHECK_EQ(red(10, 15), 50);
    CHECK_EQ(red(11, 15), 50);
    fx_disable(ctx, FX_DEPTH_TEST);
}

static void test_clipping(fx_context *ctx)
{
    /* from x -1 at z -4 (window (12, 11.1)) to x 3 at z 0: through the near plane at z
     * -1, where x is 2 (window 48, beyond the viewport) */
    const fx_fixed line[] = { -FX_ONE, -FX_ONE * 3 / 10, -FX_FIXED(4), FX_FIXED(3),
                              -FX_ONE * 3 / 10, 0 };
    const fx_fixed pts[] = { 0, 0, -FX_FIXED(2), FX_FIXED(3), 0, -FX_FIXED(2),
                             0, 0, FX_FIXED(5) };
    fx_matrix_mode(ctx, FX_PROJECTION);
    fx_frustum(ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, FX_FIXED(10));
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_color(ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(ctx, 3, FX_FIXED_TYPE, 0, 2, FX_ONE, line);
    fx_draw_arrays(ctx, FX_LINES, 0, 2);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
    /* cut at the near plane, then by the viewport: columns 12 .. 31 from y 11.1 down
     * towards 8.4 */
    CHECK_EQ(lit_pixels(), 20);
    CHECK(red(12, 11) != 0 && red(31, 9) != 0);
    /* the first point at the centre, the second beyond x = w, the third behind the eye */
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(ctx, 3, FX_FIXED_TYPE, 0, 3, FX_ONE, pts);
    fx_point_size(ctx, FX_FIXED(3));
    fx_draw_arrays(ctx, FX_POINTS, 0, 3);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
    CHECK_EQ(lit_pixels(), 9);
    fx_point_size(ctx, FX_ONE);
    fx_matrix_mode(ctx, FX_PROJECTION);
    fx_load_identity(ctx);
    fx_matrix_mode(ctx, FX_MODELVIEW);
}

static void scene(fx_context *ctx)
{
    fx_window_vertex v[6];
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_enable(ctx, FX_DEPTH_TEST);
    v[0] = wv(1.3, 1.1, 40);
    v[1] = wv(30.7, 22.9, 250);
    v[2] = wv(3.2, 20.6, 90);
    v[3] = wv(28.4, 2.2, 160);
    v[4] = wv(16.1, 23.5, 220);
    v[5] = wv(15.6, 0.4, 10);
    fx_line_width(ctx, FX_FIXED(3));
    fx_draw_window(ctx, FX_LINE_LOOP, v, 6);
    fx_enable(ctx, FX_LINE_STIPPLE);
    fx_line_stipple(ctx, 3, 0x5A5A);
    fx_line_width(ctx, FX_ONE);
    fx_draw_window(ctx, FX_LINE_STRIP, v + 1, 4);
    fx_disable(ctx, FX_LINE_STIPPLE);
    fx_point_size(ctx, FX_FIXED(4));
    fx_draw_window(ctx, FX_POINTS, v, 6);
    fx_disable(ctx, FX_DEPTH_TEST);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

static int rows_done(void *user, const fx_context *ctx, uint16_t row0, uint16_t rows)
{
    (void)ctx;
    memcpy(band_color + (size_t)row0 * W * 4, user, (size_t)rows * W * 4);
    return 0;
}

static void test_bands(void)
{
    static fx_context whole, banded;
    static uint8_t band_rows_mem[W * 7 * 4];
    static uint16_t band_depth_rows[W * 7];
    uint16_t rows[] = { 1, 7 };
    int k;
    setup(&whole, color, depth, H);
    scene(&whole);
    for (k = 0; k < 2; k++) {
        memset(band_color, 0xAA, sizeof band_color);
        setup(&banded, band_rows_mem, band_depth_rows, rows[k]);
        CHECK_EQ(fx_frame_begin(&banded, arena, sizeof arena, H, rows[k]), FX_NO_ERROR);
        scene(&banded);
        CHECK_EQ(fx_frame_end(&banded, rows_done, band_rows_mem), FX_NO_ERROR);
        CHECK_MSG(memcmp(color, band_color, sizeof color) == 0, "bands of %u rows", rows[k]);
    }
}

static void test_errors(fx_context *ctx)
{
    fx_state before = ctx->state;
    fx_point_size(ctx, 0);
    CHECK_EQ(fx_get_error(ctx), FX_INVALID_VALUE);
    fx_line_width(ctx, -FX_ONE);
    CHECK_EQ(fx_get_error(ctx), FX_INVALID_VALUE);
    CHECK(memcmp(&before, &ctx->state, sizeof before) == 0);
    /* sizes round to whole pixels and clamp to the range, as GL clamps */
    fx_point_size(ctx, FX_ONE / 4);
    CHECK_EQ(ctx->state.point_size, 1);
    fx_point_size(ctx, FX_FIXED(2) + FX_ONE / 2);
    CHECK_EQ(ctx->state.point_size, 3);
    fx_line_width(ctx, FX_FIXED(1000));
    CHECK_EQ(ctx->state.line_width, FX_MAX_LINE_WIDTH);
    fx_point_size(ctx, INT32_MAX);           /* rounding must not overflow (fuzz finding) */
    CHECK_EQ(ctx->state.point_size, FX_MAX_POINT_SIZE);
    fx_line_stipple(ctx, 0, 0x1234);
    CHECK_EQ(ctx->state.stipple_factor, 1);
    fx_line_stipple(ctx, 9999, 0x1234);
    CHECK_EQ(ctx->state.stipple_factor, 256);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
    fx_draw_window(ctx, (fx_enum)(FX_LINE_LOOP + 1), NULL, 0);
    CHECK_EQ(fx_get_error(ctx), FX_INVALID_ENUM);
    fx_point_size(ctx, FX_ONE);
    fx_line_width(ctx, FX_ONE);
    fx_line_stipple(ctx, 1, 0xFFFF);
}

int main(void)
{
    static fx_context ctx;
    setup(&ctx, color, depth, H);
    test_diamond(&ctx);
    test_wide(&ctx);
    test_points(&ctx);
    test_stipple(&ctx);
    test_smooth_depth(&ctx);
    test_clipping(&ctx);
    test_errors(&ctx);
    test_bands();
    return CHECK_END(__FILE__);
}
