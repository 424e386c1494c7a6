/* Peer-scene benchmark firmware (issue 15, docs/embedded.md section 8): the scenes of
 * peer_scenes.h at 320 x 240 RGB565_BE + D16, drawn through fx_draw_window, one layer
 * per call.  Per scene:
 *
 *   mark(4n) peer_empty() mark(4n+1) mark(4n+2) peer_draw() mark(4n+3)
 *
 * peer_draw draws every layer; peer_empty is the same loop without the draw (the
 * measurement's own overhead, subtracted).  The qemu plugin (embedded/plugin/fxcount.c)
 * records its counters at each bench_mark.  Afterwards, outside the marks, the layers are
 * drawn again one by one on cleared buffers and the pixels each one writes are counted:
 * the depth values it changed (every layer is nearer), or without depth the colours; with
 * blending (which may leave a colour as it was) the first layer's coverage times the
 * layers.  Public API only; one line per scene:
 *
 *   peer scene NAME layers L tris T coverage0 C written W rows R hash H
 *
 * Built for Cortex-M and RISC-V (semihosting) at -O2 (speed profile) and -Os (size). */
#include <stdint.h>
#include "fixel.h"
#include "fxp_fmt.h"
#include "fxp_hash.h"
#include "peer_scenes.h"
#include "semihost.h"

#define NOINLINE __attribute__((noinline))
#define W PEER_W
#define H PEER_H

static fx_context ctx;
static uint16_t color[W * H], depth[W * H], snapshot[W * H];
static uint16_t texels[PEER_TEX * PEER_TEX];
static fx_texture tex;
static fx_window_vertex store[PEER_MAX_VERTICES];
static peer_scene scene;

volatile uint32_t bench_sink;
void bench_mark(uint32_t id);
NOINLINE void bench_mark(uint32_t id)
{
    bench_sink = id;
}

static void draw_layer(int k)
{
    fx_draw_window(&ctx, FX_TRIANGLES, scene.v + k * scene.triangles * 3,
                   (uint32_t)(scene.triangles * 3));
}

void peer_empty(void);
NOINLINE void peer_empty(void)
{
    int k;
    for (k = 0; k < scene.layers; k++)
        bench_sink = (uint32_t)k;
}

void peer_draw(void);
NOINLINE void peer_draw(void)
{
    int k;
    for (k = 0; k < scene.layers; k++)
        draw_layer(k);
}

static void set_up(void)
{
    fx_buffer cb, db;
    fx_init(&ctx);
    fx_buffer_init(&cb, FX_RGB565_BE, W, H, color, sizeof color);
    fx_buffer_init(&db, FX_DEPTH16, W, H, depth, sizeof depth);
    fx_attach(&ctx, FX_COLOR_BACK, &cb);
    fx_attach(&ctx, FX_DEPTH, &db);
    fx_draw_buffer(&ctx, FX_BACK);
    fx_viewport(&ctx, 0, 0, W, H);
    fx_clear_color(&ctx, 0, 0, 0, 0);
    fx_clear_depth(&ctx, FX_ONE);
    if (scene.flags & PEER_DEPTH) {
        fx_enable(&ctx, FX_DEPTH_TEST);
        fx_depth_func(&ctx, FX_LESS);
    }
    fx_shade_model(&ctx, (scene.flags & PEER_SMOOTH) ? FX_SMOOTH : FX_FLAT);
    if (scene.flags & PEER_TEXTURE) {
        peer_scene_texture(texels);
        fx_texture_init(&tex, FX_RGB565, PEER_TEX, PEER_TEX, texels, sizeof texels);
        fx_texture_filter(&tex, FX_NEAREST, FX_NEAREST);
        fx_texture_wrap(&tex, FX_REPEAT, FX_REPEAT);
        fx_bind_texture(&ctx, &tex);
        fx_enable(&ctx, FX_TEXTURE_2D);
        fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    }
    if (scene.flags & PEER_BLEND) {
        fx_enable(&ctx, FX_BLEND);
        fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    }
}

static void clear(void)
{
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
}

/* Pixels written by the scene's layers, each drawn on the result of the ones before. */
static void count_written(uint32_t *coverage0, uint32_t *written)
{
    const uint16_t *watch = (scene.flags & PEER_DEPTH) ? depth : color;
    uint32_t i, n, total = 0;
    int k;
    clear();
    *coverage0 = 0;
    for (k = 0; k < scene.layers; k++) {
        for (i = 0; i < W * H; i++)
            snapshot[i] = watch[i];
        draw_layer(k);
        for (n = 0, i = 0; i < W * H; i++)
            n += watch[i] != snapshot[i];
        if (k == 0)
            *coverage0 = n;
        total += n;
    }
    if (scene.flags & PEER_BLEND)
        total = *coverage0 * (uint32_t)scene.layers;
    *written = total;
}

/* Pixel rows the triangles' y extents span, over every layer: centres j + 1/2 with
 * ymin <= j + 1/2 < ymax (the set-up fit's per-row term). */
static uint32_t rows_spanned(void)
{
    uint32_t total = 0;
    int t, n = scene.layers * scene.triangles;
    for (t = 0; t < n; t++) {
        const fx_window_vertex *v = scene.v + 3 * t;
        int32_t lo = v[0].y, hi = v[0].y;
        int i;
        for (i = 1; i < 3; i++) {
            if (v[i].y < lo)
                lo = v[i].y;
            if (v[i].y > hi)
                hi = v[i].y;
        }
        /* ceil((y - 1/2) in pixels), y >= 1/2 here */
        total += (uint32_t)(((hi - FX_ONE / 2 + FX_ONE - 1) >> 16) - ((lo - FX_ONE / 2 + FX_ONE - 1) >> 16));
    }
    return total;
}

static const char *const names[] = {"a", "b", "c", "d", "e", "d75", "d50"};

int main(void)
{
    char line[200], *p;
    uint32_t s, hash, coverage0, written, err = 0;
    for (s = 0; s < sizeof names / sizeof names[0]; s++) {
        if (peer_scene_make(&scene, names[s], store) != 0) {
            sh_puts("peer: scene does not fit\n");
            return 1;
        }
        set_up();
        clear();
        bench_mark(4 * s);
        peer_empty();
        bench_mark(4 * s + 1);
        bench_mark(4 * s + 2);
        peer_draw();
        bench_mark(4 * s + 3);
        hash = fxp_fnv_bytes(FXP_FNV_BASIS, (const uint8_t *)color, sizeof color);
        count_written(&coverage0, &written);
        if (fx_get_error(&ctx) != FX_NO_ERROR)
            err = 1;
        p = fxp_fmt_str(line, "peer scene ");
        p = fxp_fmt_str(p, names[s]);
        p = fxp_fmt_str(p, " layers ");
        p = fxp_fmt_dec(p, (uint32_t)scene.layers);
        p = fxp_fmt_str(p, " tris ");
        p = fxp_fmt_dec(p, (uint32_t)(scene.layers * scene.triangles));
        p = fxp_fmt_str(p, " coverage0 ");
        p = fxp_fmt_dec(p, coverage0);
        p = fxp_fmt_str(p, " written ");
        p = fxp_fmt_dec(p, written);
        p = fxp_fmt_str(p, " rows ");
        p = fxp_fmt_dec(p, rows_spanned());
        p = fxp_fmt_str(p, " hash ");
        p = fxp_fmt_hex(p, hash);
        p = fxp_fmt_str(p, "\n");
        *p = 0;
        sh_puts(line);
    }
    p = fxp_fmt_str(line, "peer error ");
    p = fxp_fmt_dec(p, err);
    p = fxp_fmt_str(p, "\n");
    *p = 0;
    sh_puts(line);
    return (int)err;
}
