/* Instruction-count benchmark (docs/embedded.md): per state class, BENCH_LAYERS
 * full-buffer quads (two window-coordinate triangles each, every pixel centre covered
 * exactly once) into a BENCH_W x BENCH_H RGB565 buffer with a 16-bit depth buffer and a
 * 1-plane stencil.  bench_mark() runs between classes: the qemu plugin
 * (embedded/plugin/fxcount.c) records its counters there, callgrind sees each class
 * as one function on the host.  Public API only.
 *
 * Built for Cortex-M (semihosting) or, with -DBENCH_HOST, as a hosted program. */
#include <stdint.h>
#include "fixel.h"
#include "fxp_fmt.h"

#ifndef BENCH_W
#define BENCH_W 64
#endif
#ifndef BENCH_H
#define BENCH_H 64
#endif
#ifndef BENCH_LAYERS
#define BENCH_LAYERS 4
#endif

#ifdef BENCH_HOST
#include <stdio.h>
#define NOINLINE __attribute__((noinline))
static void out(const char *s) { fputs(s, stdout); }
#else
#include "semihost.h"
#define NOINLINE __attribute__((noinline))
static void out(const char *s) { sh_puts(s); }
#endif

static fx_context ctx;
static uint16_t color[BENCH_W * BENCH_H];
static uint16_t depth[BENCH_W * BENCH_H];
static uint8_t stencil[((BENCH_W + 7) / 8) * BENCH_H];
static uint8_t texels[16 * 16 * 4];
static uint8_t light_texels[8 * 8];
static fx_texture tex, tex_bilinear, light;
static fx_window_vertex quad[6];
static int16_t accum[BENCH_W * BENCH_H * 4];
/* Small triangles over a 60 x 60 square: strips of 4 x 5-pixel cells (10-pixel
 * triangles) and of 10 x 10 cells (50-pixel triangles), one strip per row of cells. */
#define GRID 60
static fx_window_vertex strips10[12][2 * (15 + 1)];
static fx_window_vertex strips50[6][2 * (6 + 1)];

volatile uint32_t bench_sink;
void bench_mark(uint32_t id);
NOINLINE void bench_mark(uint32_t id)
{
    bench_sink = id;
}

static void set_quad(fx_fixed z, int varying)
{
    static const int32_t xy[6][2] = {{0, 0}, {BENCH_W, 0}, {BENCH_W, BENCH_H},
                                     {0, 0}, {BENCH_W, BENCH_H}, {0, BENCH_H}};
    int i, k;
    for (i = 0; i < 6; i++) {
        fx_window_vertex *v = &quad[i];
        uint8_t *p = (uint8_t *)v;
        for (k = 0; k < (int)sizeof *v; k++)
            p[k] = 0;
        v->x = FX_FIXED(xy[i][0]);
        v->y = FX_FIXED(xy[i][1]);
        v->z = z;
        v->w = FX_ONE;
        v->rgba[0] = (uint8_t)(varying ? 40 * i : 200);
        v->rgba[1] = (uint8_t)(varying ? 255 - 30 * i : 100);
        v->rgba[2] = (uint8_t)(varying ? 20 + 25 * i : 50);
        v->rgba[3] = (uint8_t)(varying ? 128 + 20 * i : 160);
        v->tex[0][0] = xy[i][0] ? FX_FIXED(4) : 0;
        v->tex[0][1] = xy[i][1] ? FX_FIXED(4) : 0;
        v->tex[0][3] = FX_ONE;
        v->tex[1][0] = xy[i][0] ? FX_ONE : 0;
        v->tex[1][1] = xy[i][1] ? FX_ONE : 0;
        v->tex[1][3] = FX_ONE;
        v->fog = xy[i][1] ? FX_ONE : FX_ONE / 8;   /* fog coordinate 0.125 .. 1 */
    }
}

static void grid_strips(fx_window_vertex *v, int cols, int rows, int cw, int ch)
{
    int i, j, k;
    uint8_t *b = (uint8_t *)v;
    for (k = 0; k < (int)sizeof(fx_window_vertex) * rows * 2 * (cols + 1); k++)
        b[k] = 0;
    for (j = 0; j < rows; j++)
        for (i = 0; i <= cols; i++)
            for (k = 0; k < 2; k++) {
                fx_window_vertex *w = &v[(j * (cols + 1) + i) * 2 + k];
                w->x = FX_FIXED(i * cw);
                w->y = FX_FIXED((j + 1 - k) * ch);
                w->z = FX_ONE / 2;
                w->w = FX_ONE;
                w->rgba[0] = (uint8_t)(40 * i);
                w->rgba[1] = (uint8_t)(255 - 20 * j);
                w->rgba[2] = (uint8_t)(60 + 30 * k);
                w->rgba[3] = 255;
            }
}

static void draw_strips(fx_window_vertex *v, int cols, int rows)
{
    int k, j;
    for (k = 0; k < BENCH_LAYERS; k++)
        for (j = 0; j < rows; j++)
            fx_draw_window(&ctx, FX_TRIANGLE_STRIP, v + j * 2 * (cols + 1), (uint32_t)(2 * (cols + 1)));
}

static void layers(void)
{
    int k;
    for (k = 0; k < BENCH_LAYERS; k++)
        fx_draw_window(&ctx, FX_TRIANGLES, quad, 6);
}

static void reset_state(void)
{
    fx_disable(&ctx, FX_DEPTH_TEST);
    fx_disable(&ctx, FX_STENCIL_TEST);
    fx_disable(&ctx, FX_BLEND);
    fx_active_texture(&ctx, 1);
    fx_disable(&ctx, FX_TEXTURE_2D);
    fx_active_texture(&ctx, 0);
    fx_disable(&ctx, FX_TEXTURE_2D);
    fx_disable(&ctx, FX_FOG);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT);
}

NOINLINE void bench_class_flat(void)
{
    fx_shade_model(&ctx, FX_FLAT);
    layers();
}

NOINLINE void bench_class_smooth(void)
{
    fx_shade_model(&ctx, FX_SMOOTH);
    layers();
}

NOINLINE void bench_class_depth(void)
{
    layers();
}

NOINLINE void bench_class_depth_stencil(void)
{
    layers();
}

NOINLINE void bench_class_blend(void)
{
    layers();
}

NOINLINE void bench_class_additive(void)
{
    layers();
}

NOINLINE void bench_class_texture(void)
{
    layers();
}

NOINLINE void bench_class_bilinear(void)
{
    layers();
}

NOINLINE void bench_class_two_units(void)
{
    layers();
}

NOINLINE void bench_class_fog(void)
{
    layers();
}

NOINLINE void bench_class_alpha_test(void)
{
    layers();
}

/* the jittered-AA pattern on the buffer: ACCUM 1/4 four times, then RETURN */
NOINLINE void bench_class_accum(void)
{
    int k;
    for (k = 0; k < BENCH_LAYERS; k++)
        fx_accum(&ctx, FX_ACCUM_OP, FX_ONE / 4);
    fx_accum(&ctx, FX_RETURN, FX_ONE);
}

NOINLINE void bench_class_tris10(void)
{
    draw_strips(&strips10[0][0], 15, 12);
}

NOINLINE void bench_class_tris50(void)
{
    draw_strips(&strips50[0][0], 6, 6);
}

static const char *const names[] = {"flat", "smooth", "depth", "depth_stencil", "blend",
                                    "additive", "texture", "bilinear", "two_units", "fog",
                                    "alpha_test", "accum", "tris10", "tris50"};
/* pixels each class draws (accum: pixel operations, BENCH_LAYERS ACCUM and a RETURN) */
static const uint32_t pixels[] = {
    BENCH_LAYERS * BENCH_W * BENCH_H, BENCH_LAYERS * BENCH_W * BENCH_H,
    BENCH_LAYERS * BENCH_W * BENCH_H, BENCH_LAYERS * BENCH_W * BENCH_H,
    BENCH_LAYERS * BENCH_W * BENCH_H, BENCH_LAYERS * BENCH_W * BENCH_H,
    BENCH_LAYERS * BENCH_W * BENCH_H, BENCH_LAYERS * BENCH_W * BENCH_H,
    BENCH_LAYERS * BENCH_W * BENCH_H, BENCH_LAYERS * BENCH_W * BENCH_H,
    BENCH_LAYERS * BENCH_W * BENCH_H, (BENCH_LAYERS + 1) * BENCH_W * BENCH_H,
    BENCH_LAYERS * GRID * GRID, BENCH_LAYERS * GRID * GRID};

int main(void)
{
    fx_buffer cb, db, sb, ab;
    char line[96], *p;
    uint32_t i, err;
    for (i = 0; i < sizeof texels; i++)
        texels[i] = (uint8_t)(i * 37u + (i >> 6));
    for (i = 0; i < sizeof light_texels; i++)
        light_texels[i] = (uint8_t)(96u + i * 2u);
    fx_init(&ctx);
    /* the SPI panel order: the format -Os builds specialise (FX_CFG_FAST_SPANS 1) */
    fx_buffer_init(&cb, FX_RGB565_BE, BENCH_W, BENCH_H, color, sizeof color);
    fx_buffer_init(&db, FX_DEPTH16, BENCH_W, BENCH_H, depth, sizeof depth);
    fx_buffer_init(&sb, FX_STENCIL1, BENCH_W, BENCH_H, stencil, sizeof stencil);
    fx_attach(&ctx, FX_COLOR_BACK, &cb);
    fx_attach(&ctx, FX_DEPTH, &db);
    fx_attach(&ctx, FX_STENCIL, &sb);
    fx_buffer_init(&ab, FX_ACCUM16, BENCH_W, BENCH_H, accum, sizeof accum);
    fx_attach(&ctx, FX_ACCUM, &ab);
    fx_draw_buffer(&ctx, FX_BACK);
    fx_viewport(&ctx, 0, 0, BENCH_W, BENCH_H);
    fx_texture_init(&tex, FX_RGBA8888, 16, 16, texels, sizeof texels);
    fx_texture_filter(&tex, FX_NEAREST, FX_NEAREST);
    tex_bilinear = tex;
    fx_texture_filter(&tex_bilinear, FX_LINEAR, FX_LINEAR);
    fx_texture_init(&light, FX_L8, 8, 8, light_texels, sizeof light_texels);
    fx_texture_filter(&light, FX_LINEAR, FX_LINEAR);
    fx_bind_texture(&ctx, &tex);

    /* Each class: state set up outside the marks, the drawing between them. */
    set_quad(FX_ONE / 2, 0);
    reset_state();
    bench_mark(0);
    bench_class_flat();
    bench_mark(1);
    set_quad(FX_ONE / 2, 1);
    reset_state();
    bench_mark(2);
    bench_class_smooth();
    bench_mark(3);
    reset_state();
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_depth_func(&ctx, FX_LEQUAL);
    bench_mark(4);
    bench_class_depth();
    bench_mark(5);
    reset_state();
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_enable(&ctx, FX_STENCIL_TEST);
    fx_stencil_func(&ctx, FX_EQUAL, 0, 1);
    fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_INCR);   /* first layer passes, the rest fail */
    bench_mark(6);
    bench_class_depth_stencil();
    bench_mark(7);
    reset_state();
    fx_enable(&ctx, FX_BLEND);
    fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    bench_mark(8);
    bench_class_blend();
    bench_mark(9);
    reset_state();
    fx_enable(&ctx, FX_BLEND);
    fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
    bench_mark(10);
    bench_class_additive();
    bench_mark(11);
    reset_state();
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_MODULATE);
    bench_mark(12);
    bench_class_texture();
    bench_mark(13);
    reset_state();
    fx_bind_texture(&ctx, &tex_bilinear);
    fx_enable(&ctx, FX_TEXTURE_2D);
    bench_mark(14);
    bench_class_bilinear();
    bench_mark(15);
    /* unit 0 nearest MODULATE, unit 1 a bilinear light map through COMBINE MODULATE */
    reset_state();
    fx_bind_texture(&ctx, &tex);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_active_texture(&ctx, 1);
    fx_bind_texture(&ctx, &light);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_COMBINE);
    fx_tex_env(&ctx, FX_COMBINE_RGB, FX_MODULATE);
    fx_tex_env(&ctx, FX_SRC0_RGB, FX_PREVIOUS);
    fx_tex_env(&ctx, FX_SRC1_RGB, FX_TEXTURE);
    fx_active_texture(&ctx, 0);
    bench_mark(16);
    bench_class_two_units();
    bench_mark(17);
    /* smooth colour, linear fog from the window fog coordinate */
    reset_state();
    fx_enable(&ctx, FX_FOG);
    fx_fog_mode(&ctx, FX_LINEAR);
    fx_fog_params(&ctx, FX_ONE, 0, FX_ONE + FX_ONE / 2);
    fx_fog_color(&ctx, FX_ONE / 2, FX_ONE * 3 / 5, FX_ONE * 7 / 10, FX_ONE);
    bench_mark(18);
    bench_class_fog();
    bench_mark(19);
    reset_state();
    fx_enable(&ctx, FX_ALPHA_TEST);
    fx_alpha_func(&ctx, FX_GREATER, FX_ONE / 4);   /* alpha 128..228: every fragment passes */
    bench_mark(20);
    bench_class_alpha_test();
    bench_mark(21);
    reset_state();
    fx_disable(&ctx, FX_ALPHA_TEST);
    layers();
    fx_clear(&ctx, FX_ACCUM_BUFFER_BIT);
    bench_mark(22);
    bench_class_accum();
    bench_mark(23);
    grid_strips(&strips10[0][0], 15, 12, 4, 5);
    grid_strips(&strips50[0][0], 6, 6, 10, 10);
    reset_state();
    fx_shade_model(&ctx, FX_SMOOTH);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_depth_func(&ctx, FX_ALWAYS);
    bench_mark(24);
    bench_class_tris10();
    bench_mark(25);
    bench_mark(26);
    bench_class_tris50();
    bench_mark(27);

    err = (uint32_t)fx_get_error(&ctx);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        p = fxp_fmt_str(line, "bench class ");
        p = fxp_fmt_str(p, names[i]);
        p = fxp_fmt_str(p, " ");
        p = fxp_fmt_dec(p, pixels[i]);
        p = fxp_fmt_str(p, " pixels\n");
        *p = 0;
        out(line);
    }
    p = fxp_fmt_str(line, "bench error ");
    p = fxp_fmt_dec(p, err);
    p = fxp_fmt_str(p, "\n");
    *p = 0;
    out(line);
    return err != 0;
}
