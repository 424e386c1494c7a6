/* Vertex arrays and the draw calls, end to end into a small RGBA8888 buffer: argument
 * validation (nothing drawn on any error), primitive assembly and strip winding under
 * culling, short/strided/unaligned arrays, colours and the flat provoking vertex, window
 * vertices, and a mesh through the near plane and the guard band covering every pixel. */
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define W 32
#define H 24

static uint8_t color_mem[W * H * 4];
static uint8_t saved[W * H * 4];

static void setup(fx_context *ctx)
{
    fx_buffer cb;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&cb, FX_RGBA8888, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &cb);
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

/* Pixel at window (x, y): memory rows run top row first. */
static const uint8_t *pixel(int x, int y)
{
    return color_mem + ((H - 1 - y) * W + x) * 4;
}

static int count_drawn(void)
{
    int k, n = 0;
    for (k = 0; k < W * H; k++)
        if (color_mem[k * 4 + 3] != 0) n++;
    return n;
}

static void save(void) { memcpy(saved, color_mem, sizeof saved); }
static int unchanged(void) { return memcmp(saved, color_mem, sizeof saved) == 0; }

/* The full viewport as a strip, in clip coordinates with identity matrices. */
static const fx_fixed quad_strip[8] = { -FX_ONE, -FX_ONE, FX_ONE, -FX_ONE,
                                        -FX_ONE, FX_ONE, FX_ONE, FX_ONE };

static void test_array_errors(void)
{
    fx_context ctx;
    fx_array before;
    fx_init(&ctx);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(ctx.vertex_array.stride, 8);
    before = ctx.vertex_array;
    fx_vertex_array(&ctx, 2, FX_UNSIGNED_BYTE, 0, 4, 0, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_vertex_array(&ctx, 1, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_vertex_array(&ctx, 5, FX_SHORT, 0, 4, 0, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, -4, 4, 0, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK(memcmp(&before, &ctx.vertex_array, sizeof before) == 0);
    fx_color_array(&ctx, 3, FX_UNSIGNED_BYTE, 0, 4, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_color_array(&ctx, 4, FX_SHORT, 0, 4, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, -1, 4, quad_strip);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK_EQ(ctx.color_array.type, 0);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 4, quad_strip);
    CHECK_EQ(ctx.color_array.stride, 4);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 4, NULL);       /* NULL disables */
    CHECK_EQ(ctx.color_array.type, 0);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, NULL);
    CHECK_EQ(ctx.vertex_array.type, 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_color(&ctx, FX_ONE / 2, -FX_ONE, 2 * FX_ONE, FX_ONE);
    CHECK_EQ(ctx.current_rgba[0], 128);
    CHECK_EQ(ctx.current_rgba[1], 0);
    CHECK_EQ(ctx.current_rgba[2], 255);
    CHECK_EQ(ctx.current_rgba[3], 255);
    fx_vertex_array(NULL, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    fx_color_array(NULL, 4, FX_FIXED_TYPE, 0, 4, quad_strip);
    fx_color(NULL, 0, 0, 0, 0);
}

static void test_draw_errors(void)
{
    fx_context ctx;
    const uint8_t ok_then_bad[6] = { 0, 1, 2, 1, 2, 4 };
    const uint8_t colors[3 * 4] = { 0 };
    fx_window_vertex wv[3];
    fx_context bare;
    int k;
    setup(&ctx);
    save();
    fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);                   /* no vertex array */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    fx_draw_arrays(&ctx, FX_POLYGON_OFFSET_FILL, 0, 4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 1, 4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, UINT32_MAX, 2);    /* first + count wraps */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 3, colors);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);             /* colours run out */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 0, NULL);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_BYTE, ok_then_bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_SHORT, ok_then_bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_draw_elements(&ctx, FX_FLAT, 3, FX_UNSIGNED_BYTE, ok_then_bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_UNSIGNED_BYTE, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    for (k = 0; k < 3; k++) {
        wv[k].x = FX_FIXED(k == 1 ? W : 0);
        wv[k].y = FX_FIXED(k == 2 ? H : 0);
        wv[k].z = FX_ONE / 2;
        wv[k].w = FX_ONE;
        memset(wv[k].rgba, 255, 4);
    }
    wv[2].z = FX_ONE + 1;
    fx_draw_window(&ctx, FX_TRIANGLES, wv, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    wv[2].z = 0;
    wv[1].w = 0;
    fx_draw_window(&ctx, FX_TRIANGLES, wv, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    wv[1].w = FX_ONE;
    wv[0].x = -FX_FIXED(FX_MAX_WINDOW_COORD) - 1;
    fx_draw_window(&ctx, FX_TRIANGLES, wv, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    wv[0].x = 0;
    fx_draw_window(&ctx, FX_TRIANGLE_FAN + 1, wv, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_draw_window(&ctx, FX_TRIANGLES, NULL, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK(unchanged());
    /* fewer than 3 vertices: nothing, and no error */
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 2);
    fx_draw_window(&ctx, FX_TRIANGLE_FAN, wv, 2);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK(unchanged());
    /* no colour buffer */
    fx_init(&bare);
    fx_vertex_array(&bare, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    fx_draw_arrays(&bare, FX_TRIANGLE_STRIP, 0, 4);
    CHECK_EQ(fx_get_error(&bare), FX_INVALID_OPERATION);
    fx_draw_window(&bare, FX_TRIANGLES, wv, 3);
    CHECK_EQ(fx_get_error(&bare), FX_INVALID_OPERATION);
    fx_draw_arrays(NULL, FX_TRIANGLES, 0, 3);
    fx_draw_elements(NULL, FX_TRIANGLES, 3, FX_UNSIGNED_BYTE, ok_then_bad);
    fx_draw_window(NULL, FX_TRIANGLES, wv, 3);
}

/* The quad as a strip, a fan, triangles through u8 and u16 indices: every pixel once,
 * with back faces culled (odd strip triangles keep the winding). */
static void test_primitives(void)
{
    static const fx_fixed fan[8] = { -FX_ONE, -FX_ONE, FX_ONE, -FX_ONE,
                                     FX_ONE, FX_ONE, -FX_ONE, FX_ONE };
    const uint8_t idx8[6] = { 0, 1, 2, 2, 1, 3 };
    const uint16_t idx16[6] = { 0, 1, 2, 2, 1, 3 };
    const uint16_t strip16[4] = { 0, 1, 2, 3 };
    fx_context ctx;
    setup(&ctx);
    fx_enable(&ctx, FX_CULL_FACE);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK_EQ(count_drawn(), W * H);
    save();
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_BYTE, idx8);
    CHECK(unchanged());
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, idx16);
    CHECK(unchanged());
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_draw_elements(&ctx, FX_TRIANGLE_STRIP, 4, FX_UNSIGNED_SHORT, strip16);
    CHECK(unchanged());
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, fan);
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 0, 4);
    CHECK(unchanged());
    /* clockwise: culled */
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_front_face(&ctx, FX_CW);
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 0, 4);
    CHECK_EQ(count_drawn(), 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* Shorts times scale, strided and unaligned data, and size 4 with w: same pixels. */
static void test_array_layouts(void)
{
    static const int16_t shorts[8] = { -64, -64, 64, -64, -64, 64, 64, 64 };
    uint8_t raw[1 + 4 * 13];
    fx_fixed xyzw[16];
    fx_context ctx;
    int k;
    setup(&ctx);
    fx_translate(&ctx, FX_ONE / 2, 0, 0);
    fx_scale(&ctx, FX_ONE / 2, FX_ONE / 2, FX_ONE);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK_EQ(count_drawn(), W * H / 4);
    CHECK(pixel(W - 1, H / 2)[3] != 0);
    CHECK(pixel(W / 2 - 1, H / 2)[3] == 0);
    save();
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(&ctx, 2, FX_SHORT, 0, 4, FX_ONE / 64, shorts);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(unchanged());
    for (k = 0; k < 4; k++) {
        memcpy(raw + 1 + 13 * k, &quad_strip[2 * k], 4);
        memcpy(raw + 1 + 13 * k + 4, &quad_strip[2 * k + 1], 4);
    }
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 13, 4, 0, raw + 1);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(unchanged());
    /* homogeneous: (2x, 2y, 0, 2) is the same point */
    for (k = 0; k < 4; k++) {
        xyzw[4 * k] = 2 * quad_strip[2 * k];
        xyzw[4 * k + 1] = 2 * quad_strip[2 * k + 1];
        xyzw[4 * k + 2] = 0;
        xyzw[4 * k + 3] = 2 * FX_ONE;
    }
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(&ctx, 4, FX_FIXED_TYPE, 0, 4, 0, xyzw);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(unchanged());
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* Flat shading takes the last vertex of each triangle, also when the triangle is cut by
 * the near plane; fixed colours are clamped; the current colour is used without an array. */
static void test_colors(void)
{
    static const fx_fixed tri[9] = { -FX_ONE, -FX_ONE, 0, FX_ONE, -FX_ONE, 0, 0, FX_ONE, 0 };
    static const fx_fixed cut[9] = { -FX_ONE, -FX_ONE, -3 * FX_ONE, FX_ONE, -FX_ONE, 0,
                                     0, FX_ONE, 0 };
    static const uint8_t bytes[12] = { 255, 0, 0, 255, 0, 255, 0, 255, 10, 20, 30, 255 };
    static const fx_fixed fixed_rgba[12] = { 2 * FX_ONE, 0, 0, FX_ONE, 0, 2 * FX_ONE, 0, FX_ONE,
                                             -FX_ONE, 2 * FX_ONE, FX_ONE, FX_ONE };
    fx_context ctx;
    const uint8_t *p;
    setup(&ctx);
    fx_shade_model(&ctx, FX_FLAT);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 3, 0, tri);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 3, bytes);
    fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
    p = pixel(W / 2, H / 4);
    CHECK(p[0] == 10 && p[1] == 20 && p[2] == 30 && p[3] == 255);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 3, 0, cut);
    fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
    CHECK(count_drawn() > 0);
    p = pixel(W / 2 + 2, H / 4);
    CHECK(p[0] == 10 && p[1] == 20 && p[2] == 30 && p[3] == 255);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_color_array(&ctx, 4, FX_FIXED_TYPE, 0, 3, fixed_rgba);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 3, 0, tri);
    fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
    p = pixel(W / 2, H / 4);
    CHECK(p[0] == 0 && p[1] == 255 && p[2] == 255 && p[3] == 255);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_color_array(&ctx, 4, FX_FIXED_TYPE, 0, 3, NULL);
    fx_color(&ctx, FX_ONE / 2, FX_ONE / 4, 0, FX_ONE);
    fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
    p = pixel(W / 2, H / 4);
    CHECK(p[0] == 128 && p[1] == 64 && p[2] == 0 && p[3] == 255);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* Window vertices are not bounded by the viewport; transformed ones are. */
static void test_window_and_viewport(void)
{
    fx_window_vertex wv[4];
    fx_context ctx;
    int k;
    setup(&ctx);
    for (k = 0; k < 4; k++) {
        wv[k].x = FX_FIXED((k & 1) ? W + 5 : -5);
        wv[k].y = FX_FIXED((k & 2) ? H + 5 : -5);
        wv[k].z = FX_ONE / 2;
        wv[k].w = FX_ONE;
        memset(wv[k].rgba, 200, 4);
    }
    fx_viewport(&ctx, 2, 2, 4, 4);
    fx_draw_window(&ctx, FX_TRIANGLE_STRIP, wv, 4);
    CHECK_EQ(count_drawn(), W * H);
    CHECK_EQ(pixel(0, 0)[0], 200);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_viewport(&ctx, 8, 4, 16, 12);
    fx_scale(&ctx, 5 * FX_ONE, 5 * FX_ONE, FX_ONE);   /* far past the guard band */
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad_strip);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK_EQ(count_drawn(), 16 * 12);
    CHECK(pixel(8, 4)[3] != 0 && pixel(23, 15)[3] != 0);
    CHECK(pixel(7, 4)[3] == 0 && pixel(24, 15)[3] == 0 && pixel(8, 16)[3] == 0);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_viewport(&ctx, 0, 0, 0, H);                    /* no area: nothing */
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK_EQ(count_drawn(), 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* A tilted wall z = -2 + x / 2 through a 90-degree frustum covers the whole view; its
 * jittered grid reaches behind the eye and past the guard band. */
#define GRID 10
static void test_mesh_covers(void)
{
    static fx_fixed pos[(GRID + 1) * (GRID + 1) * 3];
    static uint16_t idx[GRID * GRID * 6];
    fx_context ctx;
    uint32_t n = 0;
    int seed, i, j;
    setup(&ctx);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_frustum(&ctx, -FX_ONE / 2, FX_ONE / 2, -3 * FX_ONE / 8, 3 * FX_ONE / 8, FX_ONE / 2,
               100 * FX_ONE);
    srand(7);
    for (seed = 0; seed < 10; seed++) {
        for (j = 0; j <= GRID; j++) {
            for (i = 0; i <= GRID; i++) {
                fx_fixed *p = &pos[(j * (GRID + 1) + i) * 3];
                int32_t x = -50 * FX_ONE + i * (100 * FX_ONE / GRID);
                int32_t y = -50 * FX_ONE + j * (100 * FX_ONE / GRID);
                if (i > 0 && i < GRID && j > 0 && j < GRID) {
                    x += (rand() % 2001 - 1000) * (3 * FX_ONE / 1000);
                    y += (rand() % 2001 - 1000) * (3 * FX_ONE / 1000);
                }
                p[0] = x;
                p[1] = y;
                p[2] = -2 * FX_ONE + x / 2;
            }
        }
        n = 0;
        for (j = 0; j < GRID; j++) {
            for (i = 0; i < GRID; i++) {
                uint16_t a = (uint16_t)(j * (GRID + 1) + i), b = (uint16_t)(a + 1);
                uint16_t c = (uint16_t)(a + GRID + 1), d = (uint16_t)(c + 1);
                idx[n++] = a; idx[n++] = b; idx[n++] = d;
                idx[n++] = a; idx[n++] = d; idx[n++] = c;
            }
        }
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
        fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, (GRID + 1) * (GRID + 1), 0, pos);
        fx_draw_elements(&ctx, FX_TRIANGLES, n, FX_UNSIGNED_SHORT, idx);
        CHECK_EQ(count_drawn(), W * H);
    }
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

int main(void)
{
    test_array_errors();
    test_draw_errors();
    test_primitives();
    test_array_layouts();
    test_colors();
    test_window_and_viewport();
    test_mesh_covers();
    return CHECK_END(__FILE__);
}
