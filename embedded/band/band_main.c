/* Band-mode firmware (docs/bands.md): the stencil mirror and the shadow-volume scene at
 * 320 x 240 RGB565 with 16-bit depth, drawn in 16-row bands from static memory only: a
 * band's colour, depth and stencil, the context and a fixed command arena.  Each band is
 * hashed as it is finished (where firmware would send it to the panel): FNV-1a over the
 * rows in order, which is the hash of the whole frame's bytes.
 *
 * Prints "band SCENE color HASH depth HASH" per scene and the RAM it used ('#' lines).
 * The hosted build (-DBAND_HOST) also draws each scene into full-frame buffers and fails
 * unless the band-mode hashes equal the full frame's; the firmware's "band" lines must
 * equal the host's (embedded.mk). */
#include <stdint.h>
#include "band_scenes.h"
#include "fixel.h"
#include "fxp_fmt.h"
#include "fxp_hash.h"

#define W BAND_SCENE_W
#define H BAND_SCENE_H
#define BAND_ROWS 16
#define STENCIL_PLANES 2
#ifndef BAND_ARENA
#define BAND_ARENA 7168
#endif

#ifdef BAND_HOST
#include <stdio.h>
static void out(const char *s) { fputs(s, stdout); }
#else
#include "semihost.h"
static void out(const char *s) { sh_puts(s); }
#endif

/* -DBAND_BENCH (make embedded-bench, embedded/scripts/frame_ipp.py): bench_mark() at the
 * start and end of each frame and at the entry and exit of the band callback; the qemu
 * plugin records its instruction counters at each, so a frame's cost is its interval
 * less the callback's (the application's work on a finished band). */
#ifdef BAND_BENCH
volatile uint32_t bench_sink;
void bench_mark(uint32_t id);
__attribute__((noinline)) void bench_mark(uint32_t id)
{
    bench_sink = id;
}
#define BENCH_MARK(id) bench_mark(id)
#else
#define BENCH_MARK(id) ((void)0)
#endif

static fx_context ctx;
static uint16_t band_color[W * BAND_ROWS];
static uint16_t band_depth[W * BAND_ROWS];
static uint8_t band_stencil[STENCIL_PLANES * (W / 8) * BAND_ROWS];
static uint64_t arena[BAND_ARENA / 8];
#define ARENA_PAINT 0xA5u

typedef struct frame_hash {
    uint32_t color, depth;
    uint32_t next_row;
    uint32_t bands;
} frame_hash;

static void hash_start(frame_hash *h)
{
    h->color = h->depth = FXP_FNV_BASIS;
    h->next_row = 0;
    h->bands = 0;
}

/* fx_band_fn: bands arrive top first; a gap would make the hash meaningless. */
static int hash_band(void *user, const fx_context *c, uint16_t first_row, uint16_t rows)
{
    frame_hash *h = (frame_hash *)user;
    (void)c;
    BENCH_MARK(2);
    if (first_row != h->next_row)
        return 1;
    h->color = fxp_fnv_bytes(h->color, (const uint8_t *)band_color, (uint32_t)rows * W * 2u);
    h->depth = fxp_fnv_bytes(h->depth, (const uint8_t *)band_depth, (uint32_t)rows * W * 2u);
    h->next_row += rows;
    h->bands++;
    BENCH_MARK(3);
    return 0;
}

typedef struct scene {
    const char *name;
    void (*draw)(fx_context *ctx);
    uint8_t planes;     /* stencil planes the scene needs */
} scene;

static const scene scenes[] = {
    {"mirror", band_scene_mirror, 1},
    {"shadow", band_scene_shadow, 2},
};

/* The attachments of a scene: colour, depth and stencil of `rows` rows at the memory
 * given (the band's, or on the host the full frame's). */
static void attach(const scene *s, uint16_t rows, void *color, void *depth, void *stencil)
{
    fx_buffer cb, db, sb;
    fx_format sf = (fx_format)(FX_STENCIL1 + s->planes - 1);
    fx_init(&ctx);
    fx_buffer_init(&cb, FX_RGB565_BE, W, rows, color, fx_buffer_bytes(FX_RGB565_BE, W, rows));
    fx_buffer_init(&db, FX_DEPTH16, W, rows, depth, fx_buffer_bytes(FX_DEPTH16, W, rows));
    fx_buffer_init(&sb, sf, W, rows, stencil, fx_buffer_bytes(sf, W, rows));
    fx_attach(&ctx, FX_COLOR_BACK, &cb);
    fx_attach(&ctx, FX_DEPTH, &db);
    fx_attach(&ctx, FX_STENCIL, &sb);
    fx_draw_buffer(&ctx, FX_BACK);
}

/* Draws scene s in bands; returns the error, the hashes and the arena bytes used. */
static fx_error draw_in_bands(const scene *s, frame_hash *h, uint32_t *arena_used)
{
    uint8_t *a = (uint8_t *)arena;
    uint32_t k, used = 0;
    fx_error e;
    attach(s, BAND_ROWS, band_color, band_depth, band_stencil);
    for (k = 0; k < sizeof arena; k++)
        a[k] = ARENA_PAINT;
    hash_start(h);
    BENCH_MARK(1);
    e = fx_frame_begin(&ctx, arena, sizeof arena, H, BAND_ROWS);
    if (e == FX_NO_ERROR) {
        s->draw(&ctx);
        e = fx_frame_end(&ctx, hash_band, h);
    }
    BENCH_MARK(4);
    if (e == FX_NO_ERROR)
        e = fx_get_error(&ctx);
    for (k = 0; k < sizeof arena; k++)
        if (a[k] != ARENA_PAINT)
            used = k + 1;
    *arena_used = used;
    if (e == FX_NO_ERROR && h->next_row != H)
        e = FX_BAND_ABORTED;
    return e;
}

#ifdef BAND_HOST
static uint16_t full_color[W * H], full_depth[W * H];
static uint8_t full_stencil[STENCIL_PLANES * (W / 8) * H];

/* The same scene into full-frame buffers: the reference band mode must reproduce. */
static int full_frame_matches(const scene *s, const frame_hash *band)
{
    frame_hash f;
    attach(s, H, full_color, full_depth, full_stencil);
    s->draw(&ctx);
    hash_start(&f);
    f.color = fxp_fnv_bytes(f.color, (const uint8_t *)full_color, sizeof full_color);
    f.depth = fxp_fnv_bytes(f.depth, (const uint8_t *)full_depth, sizeof full_depth);
    return fx_get_error(&ctx) == FX_NO_ERROR && f.color == band->color && f.depth == band->depth;
}
#endif

int main(void)
{
    char line[200], *p;
    uint32_t i, used, stencil_bytes, total;
    int failed = 0;
    for (i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        const scene *s = &scenes[i];
        frame_hash h;
        fx_error e = draw_in_bands(s, &h, &used);
        p = fxp_fmt_str(line, "band ");
        p = fxp_fmt_str(p, s->name);
        if (e != FX_NO_ERROR) {
            p = fxp_fmt_str(p, " FAILED error ");
            p = fxp_fmt_dec(p, (uint32_t)e);
            failed = 1;
        } else {
            p = fxp_fmt_str(p, " color ");
            p = fxp_fmt_hex(p, h.color);
            p = fxp_fmt_str(p, " depth ");
            p = fxp_fmt_hex(p, h.depth);
        }
        p = fxp_fmt_str(p, "\n");
        *p = 0;
        out(line);
#ifdef BAND_BENCH
        p = fxp_fmt_str(line, "bench frame ");
        p = fxp_fmt_str(p, s->name);
        p = fxp_fmt_str(p, " bands ");
        p = fxp_fmt_dec(p, h.bands);
        p = fxp_fmt_str(p, "\n");
        *p = 0;
        out(line);
#endif
        stencil_bytes = fx_buffer_bytes((fx_format)(FX_STENCIL1 + s->planes - 1), W, BAND_ROWS);
        total = (uint32_t)sizeof band_color + (uint32_t)sizeof band_depth + stencil_bytes +
                (uint32_t)sizeof ctx + used;
        p = fxp_fmt_str(line, "# ");
        p = fxp_fmt_str(p, s->name);
        p = fxp_fmt_str(p, ": 320x240 in 16-row bands, RAM bytes: colour ");
        p = fxp_fmt_dec(p, (uint32_t)sizeof band_color);
        p = fxp_fmt_str(p, " + depth ");
        p = fxp_fmt_dec(p, (uint32_t)sizeof band_depth);
        p = fxp_fmt_str(p, " + stencil ");
        p = fxp_fmt_dec(p, stencil_bytes);
        p = fxp_fmt_str(p, " + context ");
        p = fxp_fmt_dec(p, (uint32_t)sizeof ctx);
        p = fxp_fmt_str(p, " + arena used ");
        p = fxp_fmt_dec(p, used);
        p = fxp_fmt_str(p, " (of ");
        p = fxp_fmt_dec(p, (uint32_t)sizeof arena);
        p = fxp_fmt_str(p, ") = ");
        p = fxp_fmt_dec(p, total);
        p = fxp_fmt_str(p, "\n");
        *p = 0;
        out(line);
#ifdef BAND_HOST
        if (e == FX_NO_ERROR && !full_frame_matches(s, &h)) {
            out("band FULL-FRAME MISMATCH: band mode differs from the whole frame\n");
            failed = 1;
        }
#endif
    }
    return failed;
}
