/* The port against the bus-level panel emulator: every profile at every rotation, full
 * and partial flushes of scenes the core renders, pixel-exact panel memory, timing and
 * protocol violations, bus accounting, the cost model, profile files and firmware, and
 * the flush thread.  Usage: test_port [PNG_DIR] */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fixel.h"
#include "fixel_port.h"
#include "../check.h"

static const char *png_dir;

/* ---- scenes ------------------------------------------------------------------------ */
static fx_window_vertex wv(int32_t x, int32_t y, uint8_t r, uint8_t g, uint8_t b)
{
    fx_window_vertex v;
    memset(&v, 0, sizeof v);
    v.x = x;
    v.y = y;
    v.z = FX_ONE / 2;
    v.w = FX_ONE;
    v.rgba[0] = r;
    v.rgba[1] = g;
    v.rgba[2] = b;
    v.rgba[3] = 255;
    v.tex[0][3] = v.tex[1][3] = FX_ONE;
    return v;
}

static void setup_ctx(fx_context *ctx, fx_buffer *fb)
{
    fx_init(ctx);
    fx_attach(ctx, FX_COLOR_BACK, fb);
    fx_viewport(ctx, 0, 0, fb->width, fb->height);
}

/* A smooth-shaded scene that depends on the size, so every rotation differs. */
static void draw_scene(fx_context *ctx, int seed)
{
    int32_t W = ctx->color[0].width, H = ctx->color[0].height;
    fx_window_vertex v[9];
    fx_clear_color(ctx, FX_ONE / 5 + seed * 1000, FX_ONE / 3, FX_ONE / 2 - seed * 500, FX_ONE);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    v[0] = wv(FX_FIXED(2), FX_FIXED(3), 255, 0, 0);
    v[1] = wv(FX_FIXED(W - 5), FX_FIXED(H / 3), 0, 255, 0);
    v[2] = wv(FX_FIXED(W / 4), FX_FIXED(H - 2), 0, 0, 255);
    v[3] = wv(FX_FIXED(W / 2 + seed), FX_FIXED(H / 2), 255, 255, 0);
    v[4] = wv(FX_FIXED(W - 1), FX_FIXED(H - 1), 0, 255, 255);
    v[5] = wv(FX_FIXED(W / 3), FX_FIXED(H - 7), 255, 0, 255);
    v[6] = wv(FX_FIXED(1) + 3000, FX_FIXED(H / 2) + 777, 17, 200, 90);
    v[7] = wv(FX_FIXED(W / 5), FX_FIXED(1), 250, 128, 3);
    v[8] = wv(FX_FIXED(W / 6), FX_FIXED(H / 4 + seed), 3, 64, 250);
    fx_draw_window(ctx, FX_TRIANGLES, v, 9);
}

/* A small square object at (x, y) (window coordinates) over a flat background: the old
 * place is repainted with a scissored clear, so the dirty box is old + new. */
static void draw_object(fx_context *ctx, int32_t x, int32_t y, int32_t s)
{
    fx_window_vertex v[4];
    v[0] = wv(FX_FIXED(x), FX_FIXED(y), 255, 255, 255);
    v[1] = wv(FX_FIXED(x + s), FX_FIXED(y), 255, 0, 0);
    v[2] = wv(FX_FIXED(x + s), FX_FIXED(y + s), 0, 255, 0);
    v[3] = wv(FX_FIXED(x), FX_FIXED(y + s), 0, 0, 255);
    fx_draw_window(ctx, FX_TRIANGLE_FAN, v, 4);
}

/* ---- expected pixels ------------------------------------------------------------------ */
/* The 18-bit value the panel must hold for framebuffer pixel (x, y) (fixel_port.h,
 * "Pixels"). */
static uint32_t expect18(const fx_buffer *fb, int x, int y, int p18)
{
    const uint8_t *p = (const uint8_t *)fb->data + (size_t)y * fb->stride;
    uint32_t r, g, b;
    if (fb->format == FX_RGB565 || fb->format == FX_RGB565_BE) {
        uint32_t v = fb->format == FX_RGB565 ? (uint32_t)p[2 * x] | (uint32_t)p[2 * x + 1] << 8
                                             : (uint32_t)p[2 * x] << 8 | p[2 * x + 1];
        r = v >> 11;
        g = (v >> 5) & 63u;
        b = v & 31u;
        return (r << 1 | r >> 4) << 12 | g << 6 | (b << 1 | b >> 4);
    }
    if (fb->format == FX_XRGB8888) {
        b = p[4 * x];
        g = p[4 * x + 1];
        r = p[4 * x + 2];
    } else {
        r = p[4 * x];
        g = p[4 * x + 1];
        b = p[4 * x + 2];
    }
    if (p18) return (r >> 2) << 12 | (g >> 2) << 6 | (b >> 2);
    r >>= 3;
    b >>= 3;
    return (r << 1 | r >> 4) << 12 | (g >> 2) << 6 | (b << 1 | b >> 4);
}

/* Framebuffer pixel shown at glass (u, v) for a rotation (fixel_port.h, "Geometry"). */
static void glass_to_fb(int rot, int u, int v, int gw, int gh, int *x, int *y)
{
    switch (rot) {
    case 0: *x = u; *y = v; break;
    case 1: *x = v; *y = gw - 1 - u; break;
    case 2: *x = gw - 1 - u; *y = gh - 1 - v; break;
    default: *x = gh - 1 - v; *y = u; break;
    }
}

/* Compares controller memory and the glass with the framebuffer; returns mismatches
 * (and prints the first).  flags: 1 also require memory outside the glass untouched,
 * 2 quiet (a mismatch is expected). */
static long compare_panel(const fxp_emu *e, const fxp_emu_model *m, const fx_buffer *fb,
                          int rot, int p18, int check_outside)
{
    uint16_t gw, gh;
    uint8_t *glass;
    long bad = 0;
    int u, v, x, y;
    fxp_emu_glass_size(e, &gw, &gh);
    glass = (uint8_t *)malloc((size_t)gw * gh * 4);
    fxp_emu_glass(e, glass);
    for (v = 0; v < gh; v++)
        for (u = 0; u < gw; u++) {
            int px = m->glass_x + (m->mirror_x ? gw - 1 - u : u);
            int py = m->glass_y + (m->mirror_y ? gh - 1 - v : v);
            uint32_t want, got;
            uint8_t want8[3];
            const uint8_t *g8 = glass + ((size_t)v * gw + u) * 4;
            glass_to_fb(rot, u, v, gw, gh, &x, &y);
            want = expect18(fb, x, y, p18);
            got = fxp_emu_gram(e, (uint16_t)px, (uint16_t)py);
            want8[0] = (uint8_t)(((want >> 12) & 63u) << 2 | ((want >> 12) & 63u) >> 4);
            want8[1] = (uint8_t)(((want >> 6) & 63u) << 2 | ((want >> 6) & 63u) >> 4);
            want8[2] = (uint8_t)((want & 63u) << 2 | (want & 63u) >> 4);
            if (got != want || memcmp(g8, want8, 3) != 0) {
                if (bad == 0 && !(check_outside & 2))
                    printf("  %s rot %d: glass (%d,%d) <- fb (%d,%d): memory %05X want %05X, "
                           "glass %02X%02X%02X want %02X%02X%02X\n",
                           m->name, rot, u, v, x, y, got, want, g8[0], g8[1], g8[2], want8[0],
                           want8[1], want8[2]);
                bad++;
            }
        }
    if (check_outside & 1) {
        for (y = 0; y < m->gram_h; y++)
            for (x = 0; x < m->gram_w; x++) {
                int inside = x >= m->glass_x && x < m->glass_x + gw && y >= m->glass_y &&
                             y < m->glass_y + gh;
                if (!inside && !(fxp_emu_gram(e, (uint16_t)x, (uint16_t)y) & 0x80000000u)) {
                    if (bad == 0 && !(check_outside & 2)) printf("  %s rot %d: memory (%d,%d) outside the glass written\n",
                                         m->name, rot, x, y);
                    bad++;
                }
            }
    }
    free(glass);
    return bad;
}

static fx_buffer make_fb(fx_format f, uint16_t w, uint16_t h)
{
    fx_buffer b;
    uint32_t n = fx_buffer_bytes(f, w, h);
    void *mem = calloc(1, n);
    fx_buffer_init(&b, f, w, h, mem, n);
    return b;
}

static void save_png(const fxp_emu *e, const char *name)
{
    char path[512];
    if (png_dir == NULL) return;
    snprintf(path, sizeof path, "%s/%s.png", png_dir, name);
    CHECK_MSG(fxp_emu_write_png(e, path) == 0, "writing %s", path);
}

/* ---- every profile, every rotation ---------------------------------------------------- */
static void test_profiles_rotations(void)
{
    unsigned i;
    int rot;
    for (i = 0; i < fxp_panel_count; i++) {
        const fxp_panel *p = fxp_panels[i];
        const fxp_emu_model *m = fxp_emu_model_find(p->name);
        int p18 = p->pixfmt == FXP_PIX_RGB666;
        CHECK_MSG(m != NULL, "no emulator model for %s", p->name);
        if (m == NULL) continue;
        for (rot = 0; rot < 4; rot++) {
            fxp_emu *e = fxp_emu_new(m);
            fxp_transport *t = fxp_emu_transport(e, p->cmd_hz, p->pixel_hz, 4096, 0);
            fxp_display d;
            fxp_emu_state st;
            fx_context ctx;
            fx_buffer fb;
            fxp_damage dmg;
            fx_buffer prev;
            char name[96];
            int rc = fxp_display_open(&d, p, t, (unsigned)rot);
            CHECK_MSG(rc == 0, "%s rot %d: open: %s", p->name, rot, fxp_display_error(&d));
            CHECK_MSG(fxp_emu_errors(e) == 0, "%s rot %d: %s", p->name, rot, fxp_emu_first_error(e));
            fxp_emu_get_state(e, &st);
            CHECK_EQ(st.colmod, p18 ? 0x66 : 0x55);
            CHECK_EQ(st.madctl, p->madctl[rot] | (p->bgr ? FXP_MADCTL_BGR : 0));
            CHECK_EQ(st.inverted, p->invert);
            CHECK(st.display_on && !st.sleeping && !st.in_reset);
            CHECK(st.vendor_commands > 0);
            CHECK_EQ(d.width, (rot & 1) ? p->height : p->width);
            CHECK_EQ(d.height, (rot & 1) ? p->width : p->height);

            fb = make_fb(FX_RGB565_BE, d.width, d.height);
            setup_ctx(&ctx, &fb);
            draw_scene(&ctx, rot * 7);
            CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
            CHECK_EQ(fxp_flush_full(&d, &fb), 0);
            fx_dirty_reset(&ctx);
            CHECK_MSG(fxp_emu_errors(e) == 0, "%s rot %d: %s", p->name, rot, fxp_emu_first_error(e));
            CHECK_MSG(compare_panel(e, m, &fb, rot, p18, 1) == 0, "%s rot %d full flush", p->name,
                      rot);
            snprintf(name, sizeof name, "%s-rot%d", p->name, rot * 90);
            save_png(e, name);

            /* partial: a triangle drawn over a part, the dirty box flushed */
            {
                fx_window_vertex v[3];
                fx_rect r;
                uint64_t before = fxp_emu_stats(e)->pixel_bytes;
                v[0] = wv(FX_FIXED(d.width / 3), FX_FIXED(d.height / 3), 255, 255, 255);
                v[1] = wv(FX_FIXED(d.width / 2), FX_FIXED(d.height / 3 + 5), 0, 0, 0);
                v[2] = wv(FX_FIXED(d.width / 3 + 9), FX_FIXED(d.height / 2), 90, 10, 200);
                fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
                fx_dirty_rect(&ctx, &r);
                CHECK(r.w > 0 && r.w < d.width && r.h < d.height);
                CHECK_EQ(fxp_flush_dirty(&d, &ctx, &fb), 0);
                CHECK_EQ(fxp_emu_stats(e)->pixel_bytes - before,
                         (uint64_t)r.w * (uint64_t)r.h * (p18 ? 3u : 2u));
                CHECK_MSG(compare_panel(e, m, &fb, rot, p18, 1) == 0, "%s rot %d dirty flush",
                          p->name, rot);
            }
            /* partial from a frame difference */
            prev = make_fb(FX_RGB565_BE, d.width, d.height);
            memcpy(prev.data, fb.data, fb.stride * fb.height);
            draw_scene(&ctx, rot * 7 + 3);   /* moves two vertices */
            fxp_damage_clear(&dmg);
            CHECK_EQ(fxp_damage_diff(&dmg, &fb, &prev, NULL, &d.cost), 0);
            CHECK(dmg.count > 0);
            CHECK_EQ(fxp_flush_damage(&d, &fb, &dmg), 0);
            CHECK_MSG(compare_panel(e, m, &fb, rot, p18, 1) == 0, "%s rot %d diff flush",
                      p->name, rot);
            CHECK_MSG(fxp_emu_errors(e) == 0, "%s rot %d: %s", p->name, rot, fxp_emu_first_error(e));
            free(prev.data);
            free(fb.data);
            fxp_emu_free(e);
        }
    }
}

/* ---- framebuffer formats and transports without 16-bit words --------------------------- */
static void test_formats(void)
{
    static const fx_format formats[] = {FX_RGB565_BE, FX_RGB565, FX_XRGB8888, FX_RGBA8888};
    const char *panels[] = {"ili9341", "ili9488", "st7789-135x240"};
    unsigned i, k;
    for (k = 0; k < 3; k++)
        for (i = 0; i < 4; i++) {
            int words;
            for (words = 0; words < 2; words++) {
                const fxp_panel *p = fxp_panel_find(panels[k]);
                const fxp_emu_model *m = fxp_emu_model_find(panels[k]);
                fxp_emu *e = fxp_emu_new(m);
                fxp_transport *t = fxp_emu_transport(e, 10000000, 32000000, 4096, 0);
                fxp_display d;
                fx_context ctx;
                fx_buffer fb;
                fx_rect r = {7, 9, 61, 33};
                if (!words) t->caps &= ~FXP_CAN_WORDS16;
                CHECK_EQ(fxp_display_open(&d, p, t, 1), 0);
                fb = make_fb(formats[i], d.width, d.height);
                setup_ctx(&ctx, &fb);
                draw_scene(&ctx, (int)i);
                CHECK_EQ(fxp_flush_full(&d, &fb), 0);
                CHECK_MSG(compare_panel(e, m, &fb, 1, p->pixfmt == FXP_PIX_RGB666, 1) == 0,
                          "%s format %d words %d", p->name, formats[i], words);
                {
                    /* a rectangle of another frame: the panel must show the composite */
                    fx_buffer first = make_fb(formats[i], d.width, d.height);
                    memcpy(first.data, fb.data, (size_t)fb.stride * fb.height);
                    draw_scene(&ctx, (int)i + 20);
                    CHECK_EQ(fxp_flush_rect(&d, &fb, &r), 0);   /* short rows gathered */
                    CHECK(compare_panel(e, m, &first, 1, p->pixfmt == FXP_PIX_RGB666, 2) > 0);
                    CHECK(compare_panel(e, m, &fb, 1, p->pixfmt == FXP_PIX_RGB666, 2) > 0);
                    fxp_copy_rect(&first, &fb, &r);
                    CHECK_MSG(compare_panel(e, m, &first, 1, p->pixfmt == FXP_PIX_RGB666, 0) == 0,
                              "%s format %d words %d: rectangle", p->name, formats[i], words);
                    free(first.data);
                }
                CHECK_EQ(fxp_flush_full(&d, &fb), 0);
                CHECK_EQ(compare_panel(e, m, &fb, 1, p->pixfmt == FXP_PIX_RGB666, 0), 0);
                CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
                free(fb.data);
                fxp_emu_free(e);
            }
        }
}

/* ---- timing and protocol violations must be caught --------------------------------- */
static fxp_emu *fresh(const char *name, fxp_transport **t)
{
    fxp_emu *e = fxp_emu_new(fxp_emu_model_find(name));
    *t = fxp_emu_transport(e, 10000000, 40000000, 4096, 0);
    return e;
}

static int has(const char *s, const char *sub)
{
    return strstr(s, sub) != NULL;
}

static void test_violations(void)
{
    fxp_transport *t;
    fxp_emu *e;
    fxp_display d;
    fxp_panel bad;
    uint8_t b4[4] = {0, 0, 1, 0};   /* 0..256: beyond 240 columns */

    /* the port's own sequence is clean on every profile (checked above); a profile that
     * waits 2 ms after reset breaks the 5 ms rule */
    bad = *fxp_panel_find("ili9341");
    bad.reset_wait_ms = 2;
    e = fresh("ili9341", &t);
    fxp_display_open(&d, &bad, t, 0);
    CHECK(fxp_emu_errors(e) > 0);
    CHECK_MSG(has(fxp_emu_first_error(e), "after reset"), "%s", fxp_emu_first_error(e));
    fxp_emu_free(e);

    /* RESET pulse shorter than 10 us is not taken */
    bad = *fxp_panel_find("st7789-240x240");
    bad.reset_low_us = 3;
    e = fresh("st7789-240x240", &t);
    fxp_display_open(&d, &bad, t, 0);
    CHECK_MSG(has(fxp_emu_first_error(e), "RESET pulse"), "%s", fxp_emu_first_error(e));
    fxp_emu_free(e);

    /* SLPOUT 10 ms after reset (needs 120 ms) */
    e = fresh("ili9341", &t);
    t->line(t->user, FXP_LINE_RESET, 1);
    t->delay_us(t->user, 20);
    t->line(t->user, FXP_LINE_RESET, 0);
    t->delay_us(t->user, 10000);
    t->command(t->user, FXP_CMD_SLPOUT);
    CHECK_MSG(has(fxp_emu_first_error(e), "SLPOUT"), "%s", fxp_emu_first_error(e));
    /* a command right after SLPOUT (needs 5 ms) */
    fxp_emu_clear_errors(e);
    t->command(t->user, FXP_CMD_DISPON);
    CHECK_MSG(has(fxp_emu_first_error(e), "0x29"), "%s", fxp_emu_first_error(e));
    /* SLPIN 10 ms after SLPOUT (needs 120 ms) */
    fxp_emu_clear_errors(e);
    t->delay_us(t->user, 10000);
    t->command(t->user, FXP_CMD_SLPIN);
    CHECK_MSG(has(fxp_emu_first_error(e), "SLPIN"), "%s", fxp_emu_first_error(e));
    /* a command while RESET is held */
    fxp_emu_clear_errors(e);
    t->line(t->user, FXP_LINE_RESET, 1);
    t->command(t->user, FXP_CMD_NOP);
    CHECK_MSG(has(fxp_emu_first_error(e), "RESET is held"), "%s", fxp_emu_first_error(e));
    t->delay_us(t->user, 50);
    t->line(t->user, FXP_LINE_RESET, 0);
    t->delay_us(t->user, 130000);
    /* CASET beyond the memory, short parameter lists, stray data, a cut pixel */
    fxp_emu_clear_errors(e);
    t->command(t->user, FXP_CMD_CASET);
    t->data(t->user, b4, 4, 0);
    CHECK_MSG(has(fxp_emu_first_error(e), "CASET 0..256"), "%s", fxp_emu_first_error(e));
    fxp_emu_clear_errors(e);
    t->command(t->user, FXP_CMD_RASET);
    t->data(t->user, b4, 2, 0);
    t->command(t->user, FXP_CMD_NOP);
    CHECK_MSG(has(fxp_emu_first_error(e), "2 of its 4"), "%s", fxp_emu_first_error(e));
    fxp_emu_clear_errors(e);
    t->data(t->user, b4, 1, 0);   /* data after NOP is ignored, as the controllers do */
    CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
    t->command(t->user, FXP_CMD_NORON);
    t->data(t->user, b4, 1, 0);   /* NORON takes no parameters */
    CHECK_MSG(has(fxp_emu_first_error(e), "more than 0"), "%s", fxp_emu_first_error(e));
    fxp_emu_clear_errors(e);
    t->command(t->user, FXP_CMD_SWRESET);
    t->delay_us(t->user, 130000);
    t->data(t->user, b4, 1, 0);
    CHECK_MSG(has(fxp_emu_first_error(e), "no command"), "%s", fxp_emu_first_error(e));
    fxp_emu_clear_errors(e);
    t->command(t->user, FXP_CMD_COLMOD);
    t->data(t->user, "\x55", 1, 0);
    t->command(t->user, FXP_CMD_RAMWR);
    t->data(t->user, b4, 3, FXP_DATA_PIXELS);
    t->command(t->user, FXP_CMD_NOP);
    CHECK_MSG(has(fxp_emu_first_error(e), "into a pixel"), "%s", fxp_emu_first_error(e));
    fxp_emu_free(e);

    /* ILI9488 over SPI refuses 16-bit pixels */
    bad = *fxp_panel_find("ili9488");
    bad.pixfmt = FXP_PIX_RGB565;
    e = fresh("ili9488", &t);
    fxp_display_open(&d, &bad, t, 0);
    CHECK_MSG(has(fxp_emu_first_error(e), "18-bit"), "%s", fxp_emu_first_error(e));
    fxp_emu_free(e);

    /* commands clocked above the controller's 10 MHz */
    e = fxp_emu_new(fxp_emu_model_find("ili9341"));
    t = fxp_emu_transport(e, 40000000, 40000000, 4096, 0);
    fxp_display_open(&d, fxp_panel_find("ili9341"), t, 0);
    CHECK_MSG(has(fxp_emu_first_error(e), "clocked at 40000000"), "%s", fxp_emu_first_error(e));
    fxp_emu_free(e);

    /* a profile with the wrong rotation table / offsets shows up as wrong pixels */
    {
        const fxp_emu_model *m = fxp_emu_model_find("st7789-135x240");
        fx_buffer fb;
        fx_context ctx;
        bad = *fxp_panel_find("st7789-135x240");
        bad.xoff[2] = 52;   /* the 105-column margin is 52 + 53: rotation 2 needs 53 */
        e = fresh("st7789-135x240", &t);
        CHECK_EQ(fxp_display_open(&d, &bad, t, 2), 0);
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, 1);
        fxp_flush_full(&d, &fb);
        CHECK(compare_panel(e, m, &fb, 2, 0, 3) > 0);
        fxp_emu_free(e);
        bad = *fxp_panel_find("st7789-135x240");
        bad.madctl[1] = FXP_MADCTL_MV;   /* mirrored picture */
        e = fresh("st7789-135x240", &t);
        CHECK_EQ(fxp_display_open(&d, &bad, t, 1), 0);
        free(fb.data);
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, 1);
        fxp_flush_full(&d, &fb);
        CHECK(compare_panel(e, m, &fb, 1, 0, 2) > 0);
        fxp_emu_free(e);
        /* no INVON on an IPS panel: every colour inverted on the glass */
        bad = *fxp_panel_find("st7789-135x240");
        bad.invert = 0;
        e = fresh("st7789-135x240", &t);
        CHECK_EQ(fxp_display_open(&d, &bad, t, 0), 0);
        free(fb.data);
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, 1);
        fxp_flush_full(&d, &fb);
        CHECK(compare_panel(e, m, &fb, 0, 0, 2) > 0);
        free(fb.data);
        fxp_emu_free(e);
    }
}

/* ---- the controller decoder itself --------------------------------------------------- */
static void test_decoder(void)
{
    fxp_transport *t;
    fxp_emu *e = fresh("ili9341", &t);
    fxp_emu_state st;
    uint8_t c[4] = {0, 10, 0, 11}, r[4] = {0, 20, 0, 20};
    uint8_t px[10] = {0xF8, 0x00, 0x07, 0xE0, 0x00, 0x1F, 0xFF, 0xFF, 0x00, 0x00};
    uint8_t mv = FXP_MADCTL_MV, colmod = 0x55;
    fxp_emu_advance(e, 200000000u);
    t->command(t->user, FXP_CMD_SLPOUT);
    t->delay_us(t->user, 5000);
    t->command(t->user, FXP_CMD_COLMOD);
    t->data(t->user, &colmod, 1, 0);
    /* window columns 10..11 on row 20, 5 pixels: the fifth wraps to (10, 20) */
    t->command(t->user, FXP_CMD_CASET);
    t->data(t->user, c, 4, 0);
    t->command(t->user, FXP_CMD_RASET);
    t->data(t->user, r, 4, 0);
    t->command(t->user, FXP_CMD_RAMWR);
    t->data(t->user, px, 10, FXP_DATA_PIXELS);
    /* red (10,20) green (11,20), then blue white black wrap over them */
    CHECK_EQ(fxp_emu_gram(e, 11, 20), 0x3FFFFu);
    CHECK_EQ(fxp_emu_gram(e, 10, 20), 0u);
    /* RAMWRC continues where the write stopped: at (11, 20) */
    t->command(t->user, FXP_CMD_RAMWRC);
    t->data(t->user, px + 2, 2, FXP_DATA_PIXELS);
    CHECK_EQ(fxp_emu_gram(e, 11, 20), 63u << 6);
    /* MV: columns run down memory y */
    t->command(t->user, FXP_CMD_MADCTL);
    t->data(t->user, &mv, 1, 0);
    t->command(t->user, FXP_CMD_CASET);
    t->data(t->user, c, 4, 0);            /* logical columns 10..11 = memory rows */
    t->command(t->user, FXP_CMD_RASET);
    t->data(t->user, r, 4, 0);            /* logical row 20 = memory column 20 */
    t->command(t->user, FXP_CMD_RAMWR);
    t->data(t->user, px + 4, 4, FXP_DATA_PIXELS);
    CHECK_EQ(fxp_emu_gram(e, 20, 10), 63u);           /* blue */
    CHECK_EQ(fxp_emu_gram(e, 20, 11), 0x3FFFFu);      /* white */
    /* 16-bit words in host order decode as the same bytes */
    {
        uint16_t w[2] = {0xF800, 0x001F};
        t->command(t->user, FXP_CMD_RAMWR);
        t->data(t->user, w, 4, FXP_DATA_PIXELS | FXP_DATA_WORDS16);
        CHECK_EQ(fxp_emu_gram(e, 20, 10), 63u << 12);
        CHECK_EQ(fxp_emu_gram(e, 20, 11), 63u);
    }
    fxp_emu_get_state(e, &st);
    CHECK_EQ(st.sc, 10);
    CHECK_EQ(st.ep, 20);
    CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
    fxp_emu_free(e);

    /* no RESET line: the port falls back to SWRESET and its waits */
    e = fresh("st7789-240x320", &t);
    t->wired &= ~(1u << FXP_LINE_RESET);
    {
        fxp_display d;
        CHECK_EQ(fxp_display_open(&d, fxp_panel_find("st7789-240x320"), t, 0), 0);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        /* sleep in and out again, backlight */
        CHECK_EQ(fxp_display_sleep(&d, 1), 0);
        fxp_emu_get_state(e, &st);
        CHECK(st.sleeping);
        CHECK_EQ(fxp_display_sleep(&d, 0), 0);
        CHECK_EQ(fxp_display_backlight(&d, 1), 0);
        CHECK_EQ(fxp_emu_backlight(e), 1);
        CHECK_EQ(fxp_display_close(&d), 0);
        fxp_emu_get_state(e, &st);
        CHECK(st.sleeping && !st.display_on);
        CHECK_EQ(fxp_emu_backlight(e), 0);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        /* argument errors */
        CHECK(fxp_display_open(&d, NULL, t, 0) == FXP_EINVAL);
        CHECK(fxp_display_open(&d, fxp_panel_find("ili9341"), t, 4) == FXP_EINVAL);
    }
    fxp_emu_free(e);
}

/* ---- bus accounting and the frame rates it implies ----------------------------------- */
static void test_accounting(void)
{
    static const uint32_t clocks[3] = {32000000, 62500000, 80000000};
    const char *names[3] = {"ili9341", "st7789-240x240", "ili9488"};
    unsigned k, c;
    printf("bus accounting, whole frames (commands at 10 MHz, spidev bufsiz 4096):\n");
    for (k = 0; k < 3; k++) {
        const fxp_panel *p = fxp_panel_find(names[k]);
        for (c = 0; c < 3; c++) {
            fxp_emu *e = fxp_emu_new(fxp_emu_model_find(names[k]));
            fxp_transport *t = fxp_emu_transport(e, 10000000, clocks[c], 4096, 0);
            fxp_display d;
            fx_buffer fb;
            fx_context ctx;
            const fxp_bus_stats *s = fxp_emu_stats(e);
            uint64_t frame_px, first_transfers;
            int bpp = p->pixfmt == FXP_PIX_RGB666 ? 3 : 2;
            CHECK_EQ(fxp_display_open(&d, p, t, 1), 0);
            fb = make_fb(FX_RGB565_BE, d.width, d.height);
            setup_ctx(&ctx, &fb);
            draw_scene(&ctx, 0);
            frame_px = (uint64_t)d.width * d.height * (uint64_t)bpp;
            fxp_emu_reset_stats(e);
            CHECK_EQ(fxp_flush_full(&d, &fb), 0);
            /* first frame: CASET + RASET + RAMWR, 8 parameter bytes, the pixels */
            CHECK_EQ(s->pixel_bytes, frame_px);
            CHECK_EQ(s->cmd_bytes, 3);
            CHECK_EQ(s->param_bytes, 8);
            first_transfers = 5 + (frame_px + 4095) / 4096;
            CHECK_EQ(s->transfers, first_transfers);
            fxp_emu_reset_stats(e);
            CHECK_EQ(fxp_flush_full(&d, &fb), 0);
            /* later frames: the window is unchanged, RAMWR alone */
            CHECK_EQ(s->cmd_bytes, 1);
            CHECK_EQ(s->param_bytes, 0);
            CHECK_EQ(s->transfers, 1 + (frame_px + 4095) / 4096);
            CHECK_EQ(d.stats.pixel_bytes, 2 * frame_px);
            printf("  %-15s %3ux%-3u %7llu B/frame %3llu transfers  %5.1f MHz: %6.2f fps "
                   "(ceiling f/(W*H*%d) = %6.2f)\n",
                   p->name, d.width, d.height, (unsigned long long)(s->pixel_bytes + s->cmd_bytes),
                   (unsigned long long)s->transfers, clocks[c] / 1e6, 1e9 / (double)s->busy_ns,
                   bpp * 8, clocks[c] / (double)(frame_px * 8));
            CHECK(1e9 / (double)s->busy_ns <= clocks[c] / (double)(frame_px * 8));
            CHECK(1e9 / (double)s->busy_ns > 0.99 * clocks[c] / (double)(frame_px * 8));
            free(fb.data);
            fxp_emu_free(e);
        }
    }
}

/* ---- a small moving object: at most the dirty area plus the window commands --------- */
static void test_moving_object(void)
{
    const fxp_panel *p = fxp_panel_find("ili9341");
    const fxp_emu_model *m = fxp_emu_model_find("ili9341");
    fxp_emu *e = fxp_emu_new(m);
    fxp_transport *t = fxp_emu_transport(e, 10000000, 62500000, 4096, 0);
    fxp_display d;
    fx_buffer fb, prev;
    fx_context ctx;
    const fxp_bus_stats *s = fxp_emu_stats(e);
    int frame, S = 16;
    int32_t x = 10, y = 20;
    uint64_t sum_dirty = 0, sum_diff = 0;
    CHECK_EQ(fxp_display_open(&d, p, t, 1), 0);
    fb = make_fb(FX_RGB565_BE, d.width, d.height);
    prev = make_fb(FX_RGB565_BE, d.width, d.height);
    setup_ctx(&ctx, &fb);
    fx_clear_color(&ctx, 0, 0, FX_ONE / 4, FX_ONE);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    draw_object(&ctx, x, y, S);
    CHECK_EQ(fxp_flush_dirty(&d, &ctx, &fb), 0);   /* the clear made it a whole frame */
    CHECK_EQ(d.stats.full_flushes, 1);
    for (frame = 0; frame < 30; frame++) {
        fx_rect dirty;
        uint64_t bytes;
        int mode = frame & 1;   /* even: the core's dirty box; odd: a frame difference */
        memcpy(prev.data, fb.data, fb.stride * fb.height);
        /* repaint the old place, draw at the new one */
        fx_enable(&ctx, FX_SCISSOR_TEST);
        fx_scissor(&ctx, x, y, S, S);
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
        fx_disable(&ctx, FX_SCISSOR_TEST);
        x += 7;
        y += 3;
        draw_object(&ctx, x, y, S);
        fx_dirty_rect(&ctx, &dirty);
        CHECK(dirty.w <= 2 * S + 8 && dirty.h <= 2 * S + 4);
        fxp_emu_reset_stats(e);
        if (mode == 0) {
            CHECK_EQ(fxp_flush_dirty(&d, &ctx, &fb), 0);
            bytes = s->pixel_bytes;
            /* at most the dirty area, plus CASET/RASET/RAMWR with their 8 parameters */
            CHECK(bytes <= (uint64_t)dirty.w * dirty.h * 2);
            sum_dirty += bytes;
        } else {
            fxp_damage dmg;
            fxp_damage_clear(&dmg);
            CHECK_EQ(fxp_damage_diff(&dmg, &fb, &prev, &dirty, &d.cost), 0);
            CHECK_EQ(fxp_flush_damage(&d, &fb, &dmg), 0);
            fx_dirty_reset(&ctx);
            bytes = s->pixel_bytes;
            CHECK(bytes <= (uint64_t)dirty.w * dirty.h * 2);
            sum_diff += bytes;
        }
        CHECK(s->cmd_bytes <= 3u * (mode ? FXP_MAX_RECTS : 1u));
        CHECK(s->param_bytes <= 8u * (mode ? FXP_MAX_RECTS : 1u));
        if (mode == 0) {
            CHECK(s->cmd_bytes <= 3 && s->param_bytes <= 8);
            CHECK(s->transfers <= 5 + (s->pixel_bytes + 4095) / 4096);
        }
        CHECK_MSG(compare_panel(e, m, &fb, 1, 0, 0) == 0, "moving object frame %d", frame);
    }
    CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
    CHECK(sum_diff <= sum_dirty);
    printf("moving 16x16 object on 320x240: %.0f B/frame through the dirty box, %.0f B/frame "
           "through the frame difference (whole frame 153600 B)\n",
           (double)sum_dirty / 15, (double)sum_diff / 15);
    free(fb.data);
    free(prev.data);
    fxp_emu_free(e);
}

/* ---- cost model and planning --------------------------------------------------------- */
static void test_plan(void)
{
    fxp_cost c = {62500000, 10000000, 20000, 4096, 2};
    fxp_damage d;
    fx_rect a = {0, 0, 10, 10}, b = {300, 200, 10, 10}, n = {11, 0, 10, 10};
    fx_rect far1 = {0, 0, 40, 40}, far2 = {280, 200, 40, 40};
    uint64_t ns;
    int i;
    /* near neighbours merge (one window is cheaper than two at 20 us per transfer) */
    fxp_damage_clear(&d);
    fxp_damage_add(&d, &a, &c);
    fxp_damage_add(&d, &n, &c);
    fxp_damage_plan(&d, &c, 320, 240);
    CHECK_EQ(d.count, 1);
    CHECK_EQ(d.rect[0].w, 21);
    /* far apart they stay separate */
    fxp_damage_clear(&d);
    fxp_damage_add(&d, &far1, &c);
    fxp_damage_add(&d, &far2, &c);
    ns = fxp_damage_plan(&d, &c, 320, 240);
    CHECK_EQ(d.count, 2);
    CHECK(ns < fxp_cost_window_ns(&c, 320, 240));
    /* a grid of tiles with 1-pixel gaps: one window over all of them is cheaper */
    fxp_damage_clear(&d);
    for (i = 0; i < 40; i++) {
        fx_rect r = {(i % 8) * 40, (i / 8) * 48, 39, 47};   /* 1-pixel gaps */
        fxp_damage_add(&d, &r, &c);
    }
    CHECK(d.count <= FXP_MAX_RECTS);
    ns = fxp_damage_plan(&d, &c, 320, 240);
    CHECK_EQ(d.count, 1);
    CHECK(d.rect[0].w >= 319 && d.rect[0].h >= 239);
    CHECK(ns <= fxp_cost_window_ns(&c, 320, 240));
    /* tiles 4 pixels apart stay separate columns: skipping the gaps is cheaper */
    fxp_damage_clear(&d);
    for (i = 0; i < 40; i++) {
        fx_rect r = {(i % 8) * 40, (i / 8) * 48, 36, 44};
        fxp_damage_add(&d, &r, &c);
    }
    ns = fxp_damage_plan(&d, &c, 320, 240);
    CHECK(d.count > 1);
    CHECK(ns < fxp_cost_window_ns(&c, 320, 240));
    /* overlapping windows: the whole frame is cheaper than sending pixels twice */
    fxp_damage_clear(&d);
    {
        fx_rect r1 = {0, 0, 320, 200}, r2 = {0, 40, 320, 200};
        d.rect[0] = r1;
        d.rect[1] = r2;
        d.count = 2;
    }
    fxp_damage_plan(&d, &c, 320, 240);
    CHECK_EQ(d.count, 1);
    CHECK_EQ(d.rect[0].w, 320);
    CHECK_EQ(d.rect[0].h, 240);
    /* clipping: off-screen rectangles vanish */
    fxp_damage_clear(&d);
    fxp_damage_add(&d, &b, &c);
    d.rect[0].x = 400;
    fxp_damage_plan(&d, &c, 320, 240);
    CHECK_EQ(d.count, 0);
    /* the cost: bits at both clocks plus transfers */
    CHECK_EQ(fxp_cost_window_ns(&c, 320, 240),
             (11 * 8 * 1000000000ull + 9999999) / 10000000 +
                 (153600ull * 8 * 1000000000ull + 62499999) / 62500000 + (5 + 38) * 20000ull);
}

/* ---- profile files and panel-mipi-dbi firmware --------------------------------------- */
static void run_profile(const fxp_panel *p, const char *model, const char *what)
{
    const fxp_emu_model *m = fxp_emu_model_find(model);
    int rot;
    for (rot = 0; rot < 4; rot++) {
        fxp_emu *e = fxp_emu_new(m);
        fxp_transport *t = fxp_emu_transport(e, 10000000, 40000000, 4096, 0);
        fxp_display d;
        fx_buffer fb;
        fx_context ctx;
        CHECK_MSG(fxp_display_open(&d, p, t, (unsigned)rot) == 0, "%s: %s", what,
                  fxp_display_error(&d));
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, rot);
        CHECK_EQ(fxp_flush_full(&d, &fb), 0);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s rot %d: %s", what, rot, fxp_emu_first_error(e));
        CHECK_MSG(compare_panel(e, m, &fb, rot, p->pixfmt == FXP_PIX_RGB666, 1) == 0, "%s rot %d",
                  what, rot);
        free(fb.data);
        fxp_emu_free(e);
    }
}

static void test_profile_files(const char *tmpdir)
{
    fxp_panel_store st;
    char err[256], path[512], text[1024];
    const fxp_panel *ref = fxp_panel_find("st7789-135x240");
    int r;
    /* offsets derived from where the glass sits equal the built-in tables */
    {
        static const char txt[] =
            "# T-Display\nname tdisplay\nsize 135x240\ngram 240x320\norigin 52 40\n"
            "madctl 0x00 0x60 0xC0 0xA0\ninvert 1\nformat 16\npixel-clock 40000000\n"
            "init 0xB7 0x35\ninit 0xBB 0x19\ndelay 10\n";
        CHECK_MSG(fxp_panel_parse(&st, txt, sizeof txt - 1, err, sizeof err) == 0, "%s", err);
        for (r = 0; r < 4; r++) {
            CHECK_EQ(st.panel.xoff[r], ref->xoff[r]);
            CHECK_EQ(st.panel.yoff[r], ref->yoff[r]);
        }
        CHECK(strcmp(st.panel.name, "tdisplay") == 0);
        CHECK_EQ(st.panel.init_len, 3 + 3 + 3);
        run_profile(&st.panel, "st7789-135x240", "text profile");
    }
    /* every built-in profile's offsets follow from its model's glass position */
    {
        unsigned i;
        for (i = 0; i < fxp_panel_count; i++) {
            fxp_panel q = *fxp_panels[i];
            const fxp_emu_model *m = fxp_emu_model_find(q.name);
            /* the model says where the glass sits in memory (as MADCTL 0 addresses it);
             * the profile's offset tables must follow from that for every MADCTL */
            fxp_panel_derive_offsets(&q, m->gram_w, m->gram_h, m->glass_x, m->glass_y);
            for (r = 0; r < 4; r++) {
                CHECK_MSG(q.xoff[r] == fxp_panels[i]->xoff[r] && q.yoff[r] == fxp_panels[i]->yoff[r],
                          "%s rotation %d: derived %u,%u table %u,%u", q.name, r, q.xoff[r],
                          q.yoff[r], fxp_panels[i]->xoff[r], fxp_panels[i]->yoff[r]);
            }
        }
    }
    /* based on a built-in, init from a panel-mipi-dbi firmware file */
    {
        static const uint8_t seq[] = {
            FXP_CMD_SWRESET, 0, FXP_SEQ_DELAY(150), FXP_CMD_SLPOUT, 0, FXP_SEQ_DELAY(255),
            0x3A, 1, 0x55, 0xB2, 5, 0x0C, 0x0C, 0x00, 0x33, 0x33, 0xBB, 1, 0x19,
            FXP_CMD_INVON, 0, FXP_CMD_DISPON, 0, FXP_SEQ_DELAY(100)};
        uint8_t out[256], file[256];
        size_t len;
        FILE *f;
        snprintf(path, sizeof path, "%s/st7789.bin", tmpdir);
        CHECK_EQ(fxp_mipi_dbi_write(path, seq, sizeof seq), 0);
        f = fopen(path, "rb");
        len = f ? fread(file, 1, sizeof file, f) : 0;
        if (f) fclose(f);
        CHECK_EQ(len, 16 + sizeof seq);
        CHECK(memcmp(file, "MIPI DBI\0\0\0\0\0\0\0\1", 16) == 0);
        CHECK_EQ(fxp_mipi_dbi_parse(file, len, out, sizeof out, &len, err, sizeof err), 0);
        CHECK_EQ(len, sizeof seq);
        CHECK(memcmp(out, seq, sizeof seq) == 0);
        /* damaged files */
        file[3] = 'X';
        CHECK_EQ(fxp_mipi_dbi_parse(file, 16 + sizeof seq, out, sizeof out, &len, err, sizeof err),
                 FXP_EPARSE);
        CHECK(has(err, "magic"));
        file[3] = 'I';
        file[15] = 2;
        CHECK_EQ(fxp_mipi_dbi_parse(file, 16 + sizeof seq, out, sizeof out, &len, err, sizeof err),
                 FXP_EPARSE);
        CHECK(has(err, "version"));
        file[15] = 1;
        CHECK_EQ(fxp_mipi_dbi_parse(file, 16 + sizeof seq - 1, out, sizeof out, &len, err,
                                    sizeof err),
                 FXP_EPARSE);
        CHECK(has(err, "wants"));
        snprintf(text, sizeof text, "base st7789-240x240\nname fw-panel\nfirmware %s\n", path);
        CHECK_MSG(fxp_panel_parse(&st, text, strlen(text), err, sizeof err) == 0, "%s", err);
        CHECK_EQ(st.panel.init_len, sizeof seq);
        run_profile(&st.panel, "st7789-240x240", "firmware profile");
        /* a firmware file that resets in Sleep Out mode and leaves sleep 10 ms later
         * breaks the 120 ms rule (SWRESET in Sleep In mode would need only 5 ms) */
        {
            static const uint8_t quick[] = {FXP_CMD_SLPOUT, 0, FXP_SEQ_DELAY(120),
                                            FXP_CMD_SWRESET, 0, FXP_SEQ_DELAY(10),
                                            FXP_CMD_SLPOUT, 0, FXP_SEQ_DELAY(120),
                                            FXP_CMD_DISPON, 0};
            fxp_emu *e;
            fxp_transport *t;
            fxp_display d;
            st.panel.init = quick;
            st.panel.init_len = sizeof quick;
            e = fresh("st7789-240x240", &t);
            fxp_display_open(&d, &st.panel, t, 0);
            CHECK_MSG(has(fxp_emu_first_error(e), "SLPOUT"), "%s", fxp_emu_first_error(e));
            fxp_emu_free(e);
        }
    }
    /* parse errors name the line */
    {
        static const char txt[] = "size 240x320\nfrobnicate 3\n";
        CHECK_EQ(fxp_panel_parse(&st, txt, sizeof txt - 1, err, sizeof err), FXP_EPARSE);
        CHECK(has(err, "line 2") && has(err, "frobnicate"));
        CHECK_EQ(fxp_panel_parse(&st, "name x\n", 7, err, sizeof err), FXP_EPARSE);
        CHECK(has(err, "no size"));
        snprintf(text, sizeof text, "base ili9341\nfirmware %s/missing.bin\n", tmpdir);
        CHECK_EQ(fxp_panel_parse(&st, text, strlen(text), err, sizeof err), FXP_EPARSE);
        CHECK(has(err, "missing.bin"));
    }
    /* a profile file on disk */
    {
        FILE *f;
        snprintf(path, sizeof path, "%s/ili.panel", tmpdir);
        f = fopen(path, "w");
        if (f) {
            fputs("base ili9341\nname my-ili\npixel-clock 20000000\nbgr 1\n", f);
            fclose(f);
        }
        CHECK_MSG(fxp_panel_load(&st, path, err, sizeof err) == 0, "%s", err);
        CHECK_EQ(st.panel.pixel_hz, 20000000);
        run_profile(&st.panel, "ili9341", "profile file");
    }
}

/* ---- the flush thread: frame N on the bus while N+1 renders ---------------------------- */
typedef struct gate {
    fxp_transport inner, outer;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int armed, released, waited_ok;
} gate;

static int g_command(void *u, uint8_t c)
{
    gate *g = (gate *)u;
    return g->inner.command(g->inner.user, c);
}

/* The first pixel write after arming blocks until the renderer says it has started the
 * next frame: the flush only completes if it really runs beside the rendering. */
static int g_data(void *u, const void *p, size_t n, unsigned flags)
{
    gate *g = (gate *)u;
    if (flags & FXP_DATA_PIXELS) {
        pthread_mutex_lock(&g->mu);
        if (g->armed) {
            struct timespec ts;
            int rc = 0;
            clock_gettime(CLOCK_REALTIME, &ts);
            ts.tv_sec += 5;
            while (!g->released && rc == 0) rc = pthread_cond_timedwait(&g->cv, &g->mu, &ts);
            g->waited_ok = g->released;
            g->armed = 0;
        }
        pthread_mutex_unlock(&g->mu);
    }
    return g->inner.data(g->inner.user, p, n, flags);
}

static int g_line(void *u, fxp_line l, int a)
{
    gate *g = (gate *)u;
    return g->inner.line(g->inner.user, l, a);
}

static void g_delay(void *u, uint32_t us)
{
    gate *g = (gate *)u;
    g->inner.delay_us(g->inner.user, us);
}

static int g_set_mode(void *u, unsigned mode)
{
    gate *g = (gate *)u;
    return g->inner.set_mode(g->inner.user, mode);
}

static void test_async(void)
{
    const fxp_panel *p = fxp_panel_find("st7789-240x240");
    const fxp_emu_model *m = fxp_emu_model_find(p->name);
    fxp_emu *e = fxp_emu_new(m);
    gate g;
    fxp_display d;
    fx_buffer buf[2];
    fx_context ctx;
    fxp_async *a;
    void *mem = malloc(fxp_async_bytes());
    int frame;
    memset(&g, 0, sizeof g);
    g.inner = *fxp_emu_transport(e, 10000000, 62500000, 4096, 0);
    g.outer = g.inner;
    g.outer.user = &g;
    g.outer.command = g_command;
    g.outer.data = g_data;
    g.outer.line = g_line;
    g.outer.delay_us = g_delay;
    g.outer.error = NULL;
    /* the hooks below take the emulator as user: not through the gate */
    g.outer.set_mode = g_set_mode;
    g.outer.wait_te = NULL;
    g.outer.backlight_level = NULL;
    g.outer.data_start = NULL;
    g.outer.data_wait = NULL;
    pthread_mutex_init(&g.mu, NULL);
    pthread_cond_init(&g.cv, NULL);
    CHECK_EQ(fxp_display_open(&d, p, &g.outer, 3), 0);
    buf[0] = make_fb(FX_RGB565_BE, d.width, d.height);
    buf[1] = make_fb(FX_RGB565_BE, d.width, d.height);
    fx_init(&ctx);
    fx_attach(&ctx, FX_COLOR_BACK, &buf[0]);
    fx_attach(&ctx, FX_COLOR_FRONT, &buf[1]);
    fx_viewport(&ctx, 0, 0, d.width, d.height);
    CHECK_EQ(fxp_async_start(&a, mem, &d), 0);
    for (frame = 0; frame < 6; frame++) {
        const fx_buffer *sent;
        draw_scene(&ctx, frame * 5);
        fx_swap_buffers(&ctx);   /* the finished frame is now the front buffer */
        sent = &ctx.color[1];
        if (frame == 2) {
            CHECK_EQ(fxp_async_wait(a), 0);   /* frame 1 is out: arm for frame 2 only */
            pthread_mutex_lock(&g.mu);
            g.armed = 1;
            g.released = 0;
            pthread_mutex_unlock(&g.mu);
        }
        CHECK_EQ(fxp_async_submit(a, sent, NULL), 0);
        if (frame == 2) {
            /* the flush is blocked in its first pixel write until this point: render the
             * next frame's first half, then let it go */
            draw_scene(&ctx, 99);
            pthread_mutex_lock(&g.mu);
            g.released = 1;
            pthread_cond_broadcast(&g.cv);
            pthread_mutex_unlock(&g.mu);
        }
    }
    CHECK_EQ(fxp_async_wait(a), 0);
    CHECK(g.waited_ok);
    /* the panel holds the last submitted frame */
    CHECK_MSG(compare_panel(e, m, &ctx.color[1], 3, 0, 1) == 0, "async last frame");
    CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
    CHECK_EQ(d.stats.flushes, 6);
    /* partial double buffering: sync the new back buffer from the one just sent */
    {
        fxp_damage dmg;
        fx_rect r = {20, 30, 50, 40};
        fx_buffer *back = &ctx.color[0];
        fxp_copy_rect(back, &ctx.color[1], &r);
        CHECK(memcmp((uint8_t *)back->data + 30 * back->stride + 40,
                     (uint8_t *)ctx.color[1].data + 30 * back->stride + 40, 100) == 0);
        fxp_damage_clear(&dmg);
        fxp_damage_add(&dmg, &r, &d.cost);
        CHECK_EQ(fxp_async_submit(a, &ctx.color[1], &dmg), 0);
        CHECK_EQ(fxp_async_wait(a), 0);
    }
    fxp_async_stop(a);
    free(mem);
    free(buf[0].data);
    free(buf[1].data);
    fxp_emu_free(e);
}

/* ---- argument checks -------------------------------------------------------------------- */
static void test_arguments(void)
{
    fxp_transport *t;
    fxp_emu *e = fresh("ili9341", &t);
    fxp_display d;
    fx_buffer small = make_fb(FX_RGB565_BE, 100, 100);
    fx_buffer depth;
    uint16_t z[16];
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("ili9341"), t, 0), 0);
    CHECK_EQ(fxp_flush_full(&d, &small), FXP_EINVAL);
    CHECK(has(fxp_display_error(&d), "100x100"));
    fx_buffer_init(&depth, FX_DEPTH16, 4, 4, z, sizeof z);
    depth.width = 240;
    depth.height = 320;
    CHECK_EQ(fxp_flush_full(&d, &depth), FXP_EFORMAT);
    CHECK_EQ(fxp_flush_full(&d, NULL), FXP_EINVAL);
    CHECK(fxp_panel_find("nope") == NULL);
    CHECK(fxp_emu_model_find(NULL) == NULL);
    free(small.data);
    fxp_emu_free(e);
}

/* ==== issue 18: the port on real boards ======================================== */
#ifndef TEST_NO_PNG_READ
int test_read_png(const char *path, int *w, int *h, uint8_t **rgba);
#endif

/* A transport that records the command bytes and forwards everything to another. */
typedef struct rec {
    fxp_transport inner, outer;
    uint8_t cmds[1024];
    unsigned n;
} rec;

static int r_command(void *u, uint8_t c)
{
    rec *r = (rec *)u;
    if (r->n < sizeof r->cmds) r->cmds[r->n++] = c;
    return r->inner.command(r->inner.user, c);
}
static int r_data(void *u, const void *p, size_t n, unsigned f)
{
    rec *r = (rec *)u;
    return r->inner.data(r->inner.user, p, n, f);
}
static int r_line(void *u, fxp_line l, int a)
{
    rec *r = (rec *)u;
    return r->inner.line(r->inner.user, l, a);
}
static void r_delay(void *u, uint32_t us)
{
    rec *r = (rec *)u;
    r->inner.delay_us(r->inner.user, us);
}
static int r_set_mode(void *u, unsigned m)
{
    rec *r = (rec *)u;
    return r->inner.set_mode(r->inner.user, m);
}

static fxp_transport *rec_wrap(rec *r, const fxp_transport *inner)
{
    memset(r, 0, sizeof *r);
    r->inner = *inner;
    r->outer.user = r;
    r->outer.command = r_command;
    r->outer.data = r_data;
    r->outer.line = r_line;
    r->outer.delay_us = r_delay;
    r->outer.set_mode = inner->set_mode ? r_set_mode : NULL;
    r->outer.wired = inner->wired;
    r->outer.caps = inner->caps & ~(uint32_t)FXP_CAN_TE;
    return &r->outer;
}

/* The commands of a panel-mipi-dbi sequence, delays left out. */
static unsigned seq_commands(const uint8_t *s, size_t len, uint8_t *out)
{
    size_t i = 0;
    unsigned n = 0;
    while (i + 1 < len) {
        if (!(s[i] == FXP_CMD_NOP && s[i + 1] == 1)) out[n++] = s[i];
        i += 2u + s[i + 1];
    }
    return n;
}

static int write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    int ok;
    if (f == NULL) return -1;
    ok = fputs(text, f) >= 0;
    return (fclose(f) == 0 && ok) ? 0 : -1;
}

/* An ST7789 240x240 IPS module's complete power-up, written as the panel-mipi-dbi
 * documentation describes such a file (sleep out, format, address mode, the vendor
 * registers, inversion on, normal mode, display on). */
static const uint8_t st7789_fw[] = {
    FXP_CMD_SLPOUT, 0, FXP_SEQ_DELAY(120),
    FXP_CMD_COLMOD, 1, 0x55, FXP_SEQ_DELAY(10),
    FXP_CMD_MADCTL, 1, 0x00,
    0xB2, 5, 0x0C, 0x0C, 0x00, 0x33, 0x33,
    0xB7, 1, 0x35, 0xBB, 1, 0x19, 0xC0, 1, 0x2C, 0xC2, 2, 0x01, 0xFF, 0xC3, 1, 0x12,
    0xC4, 1, 0x20, 0xC6, 1, 0x0F, 0xD0, 2, 0xA4, 0xA1,
    0xE0, 14, 0xD0, 0x04, 0x0D, 0x11, 0x13, 0x2B, 0x3F, 0x54, 0x4C, 0x18, 0x0D, 0x0B, 0x1F, 0x23,
    0xE1, 14, 0xD0, 0x04, 0x0C, 0x11, 0x13, 0x2C, 0x3F, 0x44, 0x51, 0x2F, 0x1F, 0x1F, 0x20, 0x23,
    FXP_CMD_INVON, 0, FXP_CMD_NORON, 0, FXP_SEQ_DELAY(10), FXP_CMD_DISPON, 0, FXP_SEQ_DELAY(10)};

/* Defect 1: panel-mipi-dbi names its firmware <compatible>.bin, with a comma. */
static void test_firmware_comma(const char *tmp)
{
    fxp_panel_store st;
    char err[512], path[512], text[1024], prof[512];
    snprintf(path, sizeof path, "%s/adafruit,st7789-pitft.bin", tmp);
    CHECK_EQ(fxp_mipi_dbi_write(path, st7789_fw, sizeof st7789_fw), 0);
    snprintf(text, sizeof text, "base st7789-240x240\nname adafruit,st7789-pitft\nfirmware %s\n", path);
    CHECK_MSG(fxp_panel_parse(&st, text, strlen(text), err, sizeof err) == 0, "%s", err);
    CHECK_EQ(st.panel.init_len, sizeof st7789_fw);
    CHECK(strcmp(st.panel.name, "adafruit,st7789-pitft") == 0);
    /* a relative name is looked up next to the profile file */
    snprintf(prof, sizeof prof, "%s/pitft.panel", tmp);
    CHECK_EQ(write_text(prof, "base st7789-240x240\nfirmware adafruit,st7789-pitft.bin\n"), 0);
    CHECK_MSG(fxp_panel_load(&st, prof, err, sizeof err) == 0, "%s", err);
    CHECK_EQ(st.panel.init_len, sizeof st7789_fw);
}

/* Defect 2 and the interop test: a firmware file made with the kernel's format
 * drives the emulator to the image of the built-in profile, and the display sends the
 * file as the whole sequence (the kernel's SWRESET after the RESET pulse, then the file,
 * nothing else). */
static void test_firmware_complete(const char *tmp)
{
    const fxp_emu_model *m = fxp_emu_model_find("st7789-240x240");
    fxp_panel_store st;
    char err[512], path[512], text[1024];
    uint8_t want[256], glass_fw[240 * 240 * 4], glass_ref[240 * 240 * 4];
    unsigned nw, i;
    int rot;
    snprintf(path, sizeof path, "%s/adafruit,st7789-pitft.bin", tmp);
    CHECK_EQ(fxp_mipi_dbi_write(path, st7789_fw, sizeof st7789_fw), 0);
    /* no `invert` or `base` line: the file alone says INVON */
    snprintf(text, sizeof text,
             "name adafruit,st7789-pitft\nsize 240x240\ngram 240x320\norigin 0 0\nspi-mode 3\n"
             "firmware %s\n", path);
    CHECK_MSG(fxp_panel_parse(&st, text, strlen(text), err, sizeof err) == 0, "%s", err);
    CHECK(st.panel.flags & FXP_PANEL_SEQ_COMPLETE);
    CHECK(!(st.panel.flags & FXP_PANEL_MADCTL_SET));
    nw = seq_commands(st7789_fw, sizeof st7789_fw, want);
    {
        fxp_emu *e = fxp_emu_new(m), *ref = fxp_emu_new(m);
        fxp_transport *t = fxp_emu_transport(e, 10000000, 62500000, 4096, 0);
        rec r;
        fxp_display d, dr;
        fxp_emu_state es;
        fx_buffer fb = make_fb(FX_RGB565_BE, 240, 240);
        fx_context ctx;
        CHECK_MSG(fxp_display_open(&d, &st.panel, rec_wrap(&r, t), 0) == 0, "%s", fxp_display_error(&d));
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        CHECK_EQ(r.n, 1 + nw);
        CHECK_EQ(r.cmds[0], FXP_CMD_SWRESET);
        CHECK(r.n == 1 + nw && memcmp(r.cmds + 1, want, nw) == 0);
        fxp_emu_get_state(e, &es);
        CHECK_EQ(es.inverted, 1);   /* an INVOFF after the file would invert the IPS glass */
        CHECK_EQ(es.madctl, 0x00);
        CHECK_EQ(es.colmod, 0x55);
        CHECK_EQ(es.gamma, 3);
        CHECK(es.display_on && !es.sleeping);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, 4);
        CHECK_EQ(fxp_flush_full(&d, &fb), 0);
        CHECK_MSG(compare_panel(e, m, &fb, 0, 0, 1) == 0, "firmware profile image");
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        /* the built-in profile on another emulator: the same glass */
        CHECK_EQ(fxp_display_open(&dr, fxp_panel_find("st7789-240x240"), fxp_emu_transport(ref, 10000000, 62500000, 4096, 0), 0), 0);
        CHECK_EQ(fxp_flush_full(&dr, &fb), 0);
        fxp_emu_glass(e, glass_fw);
        fxp_emu_glass(ref, glass_ref);
        CHECK(memcmp(glass_fw, glass_ref, sizeof glass_fw) == 0);
        free(fb.data);
        fxp_emu_free(e);
        fxp_emu_free(ref);
    }
    /* rotations: a `madctl` line asks for MADCTL, sent once after the file */
    snprintf(text, sizeof text,
             "name fw\nsize 240x240\ngram 240x320\norigin 0 0\nspi-mode 3\n"
             "madctl 0x00 0x60 0xC0 0xA0\nfirmware %s\n", path);
    CHECK_MSG(fxp_panel_parse(&st, text, strlen(text), err, sizeof err) == 0, "%s", err);
    for (rot = 0; rot < 4; rot++) {
        fxp_emu *e = fxp_emu_new(m);
        rec r;
        fxp_display d;
        fx_buffer fb;
        fx_context ctx;
        unsigned madctls = 0;
        CHECK_EQ(fxp_display_open(&d, &st.panel, rec_wrap(&r, fxp_emu_transport(e, 10000000, 62500000, 4096, 0)), (unsigned)rot), 0);
        for (i = 1 + nw; i < r.n; i++) madctls += r.cmds[i] == FXP_CMD_MADCTL;
        CHECK_EQ(r.n, 2 + nw);
        CHECK_EQ(madctls, 1);
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, rot);
        CHECK_EQ(fxp_flush_full(&d, &fb), 0);
        CHECK_MSG(compare_panel(e, m, &fb, rot, 0, 1) == 0, "firmware rot %d", rot);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        free(fb.data);
        fxp_emu_free(e);
    }
}

/* Every built-in profile written as a firmware file (fxp_panel_firmware, the kernel's
 * format) and loaded back as a complete sequence shows the built-in profile's glass. */
static void test_firmware_every_profile(const char *tmp)
{
    unsigned i;
    for (i = 0; i < fxp_panel_count; i++) {
        const fxp_panel *p = fxp_panels[i];
        const fxp_emu_model *m = fxp_emu_model_find(p->name);
        uint8_t seq[FXP_INIT_MAX + 64];
        size_t len;
        char path[512], text[1024], err[512];
        fxp_panel_store st;
        fxp_emu *e = fxp_emu_new(m), *ref = fxp_emu_new(m);
        fxp_display d, dr;
        fx_buffer fb;
        fx_context ctx;
        uint8_t *g1 = (uint8_t *)malloc((size_t)m->glass_w * m->glass_h * 4);
        uint8_t *g2 = (uint8_t *)malloc((size_t)m->glass_w * m->glass_h * 4);
        CHECK_EQ(fxp_panel_firmware(p, seq, sizeof seq, &len), 0);
        snprintf(path, sizeof path, "%s/fixel,%s.bin", tmp, p->name);
        CHECK_EQ(fxp_mipi_dbi_write(path, seq, len), 0);
        snprintf(text, sizeof text, "base %s\nfirmware %s\n", p->name, path);
        CHECK_MSG(fxp_panel_parse(&st, text, strlen(text), err, sizeof err) == 0, "%s", err);
        CHECK_EQ(fxp_display_open(&d, &st.panel, fxp_emu_transport(e, 10000000, 32000000, 4096, 0), 0), 0);
        CHECK_EQ(fxp_display_open(&dr, p, fxp_emu_transport(ref, 10000000, 32000000, 4096, 0), 0), 0);
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        setup_ctx(&ctx, &fb);
        draw_scene(&ctx, (int)i);
        CHECK_EQ(fxp_flush_full(&d, &fb), 0);
        CHECK_EQ(fxp_flush_full(&dr, &fb), 0);
        fxp_emu_glass(e, g1);
        fxp_emu_glass(ref, g2);
        CHECK_MSG(memcmp(g1, g2, (size_t)m->glass_w * m->glass_h * 4) == 0, "%s firmware glass", p->name);
        CHECK_MSG(compare_panel(e, m, &fb, 0, p->pixfmt == FXP_PIX_RGB666, 1) == 0, "%s firmware", p->name);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s firmware: %s", p->name, fxp_emu_first_error(e));
        free(g1);
        free(g2);
        free(fb.data);
        fxp_emu_free(e);
        fxp_emu_free(ref);
    }
}

/* Defect 3: sequences the kernel sends to real panels pass the emulator; its rule is the
 * datasheet's (120 ms before SLPOUT after a RESX release or a SWRESET sent in Sleep Out
 * mode; SWRESET in Sleep In mode needs only 5 ms before the next command). */
static void send(fxp_transport *t, const uint8_t *s, size_t len)
{
    size_t i = 0;
    while (i + 1 < len) {
        if (s[i] == FXP_CMD_NOP && s[i + 1] == 1) {
            t->delay_us(t->user, s[i + 2] * 1000u);
        } else {
            t->command(t->user, s[i]);
            if (s[i + 1]) t->data(t->user, s + i + 2, s[i + 1], 0);
        }
        i += 2u + s[i + 1];
    }
}

static void fbtft_reset(fxp_transport *t)
{
    /* fbtft_reset: RESET asserted 20-40 us, released, 120 ms */
    t->line(t->user, FXP_LINE_RESET, 1);
    t->delay_us(t->user, 20);
    t->line(t->user, FXP_LINE_RESET, 0);
    t->delay_us(t->user, 120000);
}

static void test_kernel_sequences(const char *tmp)
{
    /* staging/fbtft/fb_ili9341.c init_display (the MI0283QT-9A sequence) */
    static const uint8_t fb_ili9341[] = {
        0x01, 0, FXP_SEQ_DELAY(5), 0x28, 0,
        0xCF, 3, 0x00, 0x83, 0x30, 0xED, 4, 0x64, 0x03, 0x12, 0x81, 0xE8, 3, 0x85, 0x01, 0x79,
        0xCB, 5, 0x39, 0x2C, 0x00, 0x34, 0x02, 0xF7, 1, 0x20, 0xEA, 2, 0x00, 0x00,
        0xC0, 1, 0x26, 0xC1, 1, 0x11, 0xC5, 2, 0x35, 0x3E, 0xC7, 1, 0xBE, 0x3A, 1, 0x55,
        0xB1, 2, 0x00, 0x1B, 0x26, 1, 0x01, 0xB7, 1, 0x07, 0xB6, 4, 0x0A, 0x82, 0x27, 0x00,
        0x11, 0, FXP_SEQ_DELAY(100), 0x29, 0, FXP_SEQ_DELAY(20), 0x36, 1, 0x48};
    /* staging/fbtft/fb_st7789v.c init_display (HSD20 IPS) after the same reset */
    static const uint8_t fb_st7789v[] = {
        0x11, 0, FXP_SEQ_DELAY(120), 0x3A, 1, 0x55, 0xB2, 5, 0x05, 0x05, 0x00, 0x33, 0x33,
        0xB7, 1, 0x75, 0xC2, 2, 0x01, 0xFF, 0xC3, 1, 0x13, 0xC4, 1, 0x20, 0xBB, 1, 0x22,
        0xC5, 1, 0x20, 0xD0, 2, 0xA4, 0xA1, 0x29, 0, 0x21, 0, 0x36, 1, 0x00};
    /* drm/tiny/ili9341.c (yx240qv29) enable, as a panel-mipi-dbi file: the driver's
     * own reset, SWRESET and 5 ms come first */
    static const uint8_t drm_ili9341[] = {
        0x28, 0, 0xCF, 3, 0x00, 0xC1, 0x30, 0xED, 4, 0x64, 0x03, 0x12, 0x81,
        0xE8, 3, 0x85, 0x00, 0x78, 0xCB, 5, 0x39, 0x2C, 0x00, 0x34, 0x02, 0xF7, 1, 0x20,
        0xEA, 2, 0x00, 0x00, 0xC0, 1, 0x23, 0xC1, 1, 0x10, 0xC5, 2, 0x3E, 0x28, 0xC7, 1, 0x86,
        0x3A, 1, 0x55, 0xB1, 2, 0x00, 0x1B, 0xF2, 1, 0x00, 0x26, 1, 0x01,
        0xE0, 15, 0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03, 0x0E, 0x09, 0x00,
        0xE1, 15, 0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C, 0x31, 0x36, 0x0F,
        0xB7, 1, 0x07, 0xB6, 4, 0x08, 0x82, 0x27, 0x00, 0x11, 0, FXP_SEQ_DELAY(100),
        0x29, 0, FXP_SEQ_DELAY(100), 0x36, 1, 0x48};
    fxp_transport *t;
    fxp_emu *e;
    fxp_emu_state st;
    e = fresh("ili9341", &t);
    fbtft_reset(t);
    send(t, fb_ili9341, sizeof fb_ili9341);
    CHECK_MSG(fxp_emu_errors(e) == 0, "fb_ili9341: %s", fxp_emu_first_error(e));
    fxp_emu_get_state(e, &st);
    CHECK(st.display_on && !st.sleeping);
    fxp_emu_free(e);
    e = fresh("st7789-240x320", &t);
    fbtft_reset(t);
    send(t, fb_st7789v, sizeof fb_st7789v);
    CHECK_MSG(fxp_emu_errors(e) == 0, "fb_st7789v: %s", fxp_emu_first_error(e));
    fxp_emu_free(e);
    {
        fxp_panel_store ps;
        char err[512], path[512], text[1024];
        fxp_display d;
        snprintf(path, sizeof path, "%s/adafruit,yx240qv29.bin", tmp);
        CHECK_EQ(fxp_mipi_dbi_write(path, drm_ili9341, sizeof drm_ili9341), 0);
        snprintf(text, sizeof text, "base ili9341\nfirmware %s\n", path);
        CHECK_MSG(fxp_panel_parse(&ps, text, strlen(text), err, sizeof err) == 0, "%s", err);
        run_profile(&ps.panel, "ili9341", "drm ili9341 firmware");
        e = fresh("ili9341", &t);
        CHECK_EQ(fxp_display_open(&d, &ps.panel, t, 0), 0);
        CHECK_MSG(fxp_emu_errors(e) == 0, "drm ili9341 firmware: %s", fxp_emu_first_error(e));
        fxp_emu_get_state(e, &st);
        CHECK_EQ(st.gamma, 3);
        fxp_emu_free(e);
    }
    /* the firmware checks are the kernel's, no stricter: a NOP with two parameters is a
     * command like any other; a stray byte or no command at all is refused */
    {
        uint8_t file[64], out[64];
        size_t len;
        char err[256];
        static const uint8_t nop2[] = {0x00, 2, 0xAA, 0xBB, 0x29, 0};
        memcpy(file, "MIPI DBI\0\0\0\0\0\0\0\1", 16);
        memcpy(file + 16, nop2, sizeof nop2);
        CHECK_MSG(fxp_mipi_dbi_parse(file, 16 + sizeof nop2, out, sizeof out, &len, err, sizeof err) == 0, "%s", err);
        CHECK_EQ(len, sizeof nop2);
        file[16 + sizeof nop2] = 0x13;   /* one byte more: malformed */
        CHECK_EQ(fxp_mipi_dbi_parse(file, 16 + sizeof nop2 + 1, out, sizeof out, &len, err, sizeof err), FXP_EPARSE);
        CHECK(has(err, "malformed"));
        CHECK_EQ(fxp_mipi_dbi_parse(file, 17, out, sizeof out, &len, err, sizeof err), FXP_EPARSE);
        file[16] = 0x29;
        file[17] = 0;
        CHECK_EQ(fxp_mipi_dbi_parse(file, 18, out, sizeof out, &len, err, sizeof err), 0);
        /* and the emulator ignores the NOP's data, as the controllers do */
        e = fresh("ili9341", &t);
        fbtft_reset(t);
        send(t, nop2, sizeof nop2);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        fxp_emu_free(e);
    }
}

/* Defect 5: the panel's SPI mode reaches the transport without fixel-panel. */
static void test_spi_mode(void)
{
    const char *names[2] = {"st7789-240x240", "ili9341"};
    int k;
    for (k = 0; k < 2; k++) {
        fxp_transport *t;
        fxp_emu *e = fresh(names[k], &t);
        fxp_display d;
        fxp_emu_state st;
        fx_buffer fb;
        CHECK_EQ(fxp_display_open(&d, fxp_panel_find(names[k]), t, 0), 0);
        fb = make_fb(FX_RGB565_BE, d.width, d.height);
        CHECK_EQ(fxp_flush_full(&d, &fb), 0);
        fxp_emu_get_state(e, &st);
        CHECK_EQ(st.spi_mode, fxp_panel_find(names[k])->spi_mode);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s: %s", names[k], fxp_emu_first_error(e));
        free(fb.data);
        fxp_emu_free(e);
    }
}

/* Defect 6: every built-in profile sends both gamma tables with the datasheet's counts
 * (the emulator checks the vendor registers' parameter counts, C2 included). */
static void test_profile_registers(void)
{
    unsigned i;
    for (i = 0; i < fxp_panel_count; i++) {
        const fxp_panel *p = fxp_panels[i];
        const fxp_emu_model *m = fxp_emu_model_find(p->name);
        fxp_emu *e = fxp_emu_new(m);
        fxp_display d;
        fxp_emu_state st;
        CHECK_EQ(fxp_display_open(&d, p, fxp_emu_transport(e, 10000000, 32000000, 4096, 0), 0), 0);
        fxp_emu_get_state(e, &st);
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s: %s", p->name, fxp_emu_first_error(e));
        if (m->vendor_params) CHECK_MSG(st.gamma == 3, "%s: gamma %u", p->name, st.gamma);
        fxp_emu_free(e);
    }
}

/* P1: nothing is cut: 50 parameters stay 50, a 1025-byte line is read whole, longer
 * lines and lists are errors naming the line. */
static void test_profile_limits(const char *tmp)
{
    fxp_panel_store st;
    char err[512], path[512];
    static char text[6000];
    size_t n;
    int k;
    n = (size_t)snprintf(text, sizeof text, "size 240x320\ninit 0xE0");
    for (k = 0; k < 50; k++) n += (size_t)snprintf(text + n, sizeof text - n, " %d", k + 1);
    text[n++] = '\n';
    CHECK_MSG(fxp_panel_parse(&st, text, n, err, sizeof err) == 0, "%s", err);
    CHECK_EQ(st.panel.init_len, 52);
    CHECK_EQ(st.init[1], 50);
    CHECK_EQ(st.init[51], 50);
    /* a 1025-byte line whose last value is past byte 1023 */
    n = (size_t)snprintf(text, sizeof text, "size 240x320\ninit 0xB0");
    while (n < 13 + 1025 - 5) text[n++] = ' ';
    n += (size_t)snprintf(text + n, sizeof text - n, " 0x07\n");
    CHECK_MSG(fxp_panel_parse(&st, text, n, err, sizeof err) == 0, "%s", err);
    CHECK_EQ(st.panel.init_len, 3);
    CHECK_EQ(st.init[2], 0x07);
    /* 5000 bytes on one line */
    memset(text, ' ', 5000);
    memcpy(text, "size 240x320\n# ", 15);
    text[5000] = '\n';
    CHECK_EQ(fxp_panel_parse(&st, text, 5001, err, sizeof err), FXP_EPARSE);
    CHECK_MSG(has(err, "line 2") && has(err, "longer"), "%s", err);
    /* 256 parameters do not fit the count byte */
    n = (size_t)snprintf(text, sizeof text, "size 240x320\ninit 0xE0");
    for (k = 0; k < 256; k++) n += (size_t)snprintf(text + n, sizeof text - n, " 1");
    CHECK_EQ(fxp_panel_parse(&st, text, n, err, sizeof err), FXP_EPARSE);
    CHECK_MSG(has(err, "255"), "%s", err);
    /* P3: errors from a file name the file */
    snprintf(path, sizeof path, "%s/bogus.panel", tmp);
    CHECK_EQ(write_text(path, "size 240x320\nbogus 1\n"), 0);
    CHECK_EQ(fxp_panel_load(&st, path, err, sizeof err), FXP_EPARSE);
    CHECK_MSG(strncmp(err, path, strlen(path)) == 0 && has(err, "line 2: unknown key 'bogus'"), "%s", err);
}

/* P2: rectangles near INT32_MAX are clipped without signed overflow (the sanitizer build
 * aborts on one) and give the right area. */
static void test_rect_overflow(void)
{
    fxp_transport *t;
    fxp_emu *e = fresh("ili9341", &t);
    fxp_display d;
    fx_buffer fb, prev;
    fxp_damage dmg;
    fx_rect wide = {100, 0, INT32_MAX, 10}, far = {INT32_MAX - 5, 0, 100, 10};
    fx_rect big = {-10, -10, INT32_MAX, INT32_MAX}, high = {0, INT32_MAX - 1, 10, 10};
    int i;
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("ili9341"), t, 1), 0);
    fb = make_fb(FX_RGB565_BE, d.width, d.height);
    prev = make_fb(FX_RGB565_BE, d.width, d.height);
    fxp_emu_reset_stats(e);
    CHECK_EQ(fxp_flush_rect(&d, &fb, &wide), 0);
    CHECK_EQ(fxp_emu_stats(e)->pixel_bytes, (320 - 100) * 10 * 2);
    fxp_emu_reset_stats(e);
    CHECK_EQ(fxp_flush_rect(&d, &fb, &far), 0);
    CHECK_EQ(fxp_flush_rect(&d, &fb, &high), 0);
    CHECK_EQ(fxp_emu_stats(e)->pixel_bytes, 0);
    fxp_damage_clear(&dmg);
    fxp_damage_add(&dmg, &wide, &d.cost);
    fxp_damage_add(&dmg, &far, &d.cost);
    fxp_damage_add(&dmg, &high, &d.cost);
    for (i = 0; i < FXP_MAX_RECTS; i++) {   /* a full list: merges (bbox) of huge boxes */
        fx_rect r = {INT32_MAX - 100 + i, INT32_MAX - 50, INT32_MAX, 40};
        fxp_damage_add(&dmg, &r, &d.cost);
    }
    fxp_damage_plan(&dmg, &d.cost, d.width, d.height);
    CHECK(dmg.count <= 1);
    /* the cost of an unclipped giant is that of the largest window, not a wrapped product */
    CHECK(fxp_cost_window_ns(&d.cost, (uint32_t)INT32_MAX, (uint32_t)INT32_MAX) ==
          fxp_cost_window_ns(&d.cost, 65535, 65535));
    CHECK(fxp_cost_window_ns(&d.cost, 65535, 65535) > fxp_cost_window_ns(&d.cost, 320, 240));
    CHECK_EQ(fxp_damage_diff(&dmg, &fb, &prev, &big, &d.cost), 0);
    fxp_copy_rect(&prev, &fb, &big);
    CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
    free(fb.data);
    free(prev.data);
    fxp_emu_free(e);
}

/* Defect 9: the PNG writer is the port's own; an independent decoder reads it back. */
static void test_png(const char *tmp)
{
    fxp_transport *t;
    fxp_emu *e = fresh("st7789-135x240", &t);
    fxp_display d;
    fx_buffer fb;
    fx_context ctx;
    char path[512];
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("st7789-135x240"), t, 1), 0);
    fb = make_fb(FX_RGB565_BE, d.width, d.height);
    setup_ctx(&ctx, &fb);
    draw_scene(&ctx, 3);
    CHECK_EQ(fxp_flush_full(&d, &fb), 0);
    snprintf(path, sizeof path, "%s/glass.png", tmp);
    CHECK_EQ(fxp_emu_write_png(e, path), 0);
#ifndef TEST_NO_PNG_READ
    {
        int w = 0, h = 0;
        uint8_t *back = NULL, *glass = (uint8_t *)malloc(135 * 240 * 4);
        CHECK_EQ(test_read_png(path, &w, &h, &back), 0);
        CHECK_EQ(w, 135);
        CHECK_EQ(h, 240);
        fxp_emu_glass(e, glass);
        CHECK(back && w == 135 && h == 240 && memcmp(back, glass, 135 * 240 * 4) == 0);
        free(back);
        free(glass);
    }
#endif
    /* a failed write says so and leaves no temporary file */
    snprintf(path, sizeof path, "%s/no-such-dir/glass.png", tmp);
    CHECK(fxp_emu_write_png(e, path) != 0);
    free(fb.data);
    fxp_emu_free(e);
}

/* ---- band streaming with double-buffered band memory ---------------------------------- */
typedef struct band_run {
    fxp_bands s;
    fxp_emu *e;
    struct timespec last;
    uint64_t render_ns, render_max;
    int misuse;                 /* send without swapping buffers or waiting (must fail) */
    fxp_display *d;
    fx_buffer *only;
} band_run;

static uint64_t since(struct timespec *t)
{
    struct timespec n;
    uint64_t d;
    clock_gettime(CLOCK_MONOTONIC, &n);
    d = (uint64_t)(n.tv_sec - t->tv_sec) * 1000000000u + (uint64_t)(n.tv_nsec - t->tv_nsec);
    *t = n;
    return d;
}

static int band_cb(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    band_run *b = (band_run *)user;
    uint64_t r = since(&b->last);
    b->render_ns += r;
    if (r > b->render_max) b->render_max = r;
    fxp_emu_advance(b->e, r);   /* the band's rendering on the emulator's clock */
    if (b->misuse) return fxp_flush_band(b->d, b->only, first_row, rows) < 0;
    return fxp_bands_done(&b->s, ctx, first_row, rows);
}

static void draw_band_scene(fx_context *ctx, int32_t W, int32_t H, int seed)
{
    fx_window_vertex v[9];
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear_color(ctx, FX_ONE / 5 + seed * 1000, FX_ONE / 3, FX_ONE / 2, FX_ONE);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    v[0] = wv(FX_FIXED(2), FX_FIXED(3), 255, 0, 0);
    v[1] = wv(FX_FIXED(W - 5), FX_FIXED(H / 3), 0, 255, 0);
    v[2] = wv(FX_FIXED(W / 4), FX_FIXED(H - 2), 0, 0, 255);
    v[3] = wv(FX_FIXED(W / 2 + seed), FX_FIXED(H / 2), 255, 255, 0);
    v[4] = wv(FX_FIXED(W - 1), FX_FIXED(H - 1), 0, 255, 255);
    v[5] = wv(FX_FIXED(W / 3), FX_FIXED(H - 7), 255, 0, 255);
    v[6] = wv(FX_FIXED(1) + 3000, FX_FIXED(H / 2) + 777, 17, 200, 90);
    v[7] = wv(FX_FIXED(W / 5), FX_FIXED(1), 250, 128, 3);
    v[8] = wv(FX_FIXED(W / 6), FX_FIXED(H / 4 + seed), 3, 64, 250);
    fx_draw_window(ctx, FX_TRIANGLES, v, 9);
}

static void test_bands(void)
{
    enum { W = 320, H = 240, ROWS = 16 };
    const fxp_panel *p = fxp_panel_find("ili9341");
    const fxp_emu_model *m = fxp_emu_model_find("ili9341");
    static uint16_t band0[W * ROWS], band1[W * ROWS];
    static uint8_t arena[12288];
    fx_memory_plan plan;
    fx_buffer whole;
    fx_context wctx;
    int frame, misuse;
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565_BE, W, ROWS, 0, 0, 0, 0, 9, 0, 4, 2), FX_NO_ERROR);
    CHECK(plan.arena <= sizeof arena);
    whole = make_fb(FX_RGB565_BE, W, H);
    for (misuse = 0; misuse < 2; misuse++) {
        fxp_emu *e = fxp_emu_new(m);
        fxp_transport *t = fxp_emu_transport(e, 10000000, 62500000, 65536, 0);
        fxp_display *d = (fxp_display *)calloc(1, sizeof *d);
        fx_context *ctx = (fx_context *)calloc(1, sizeof *ctx);
        band_run b;
        uint64_t t0, bus0, frames_ns = 0, bus_ns = 0, render_ns = 0;
        memset(&b, 0, sizeof b);
        b.e = e;
        b.misuse = misuse;
        b.d = d;
        CHECK_EQ(fxp_display_open(d, p, t, 1), 0);
        CHECK_EQ(fxp_bands_init(&b.s, d, ctx, FX_RGB565_BE, ROWS, band0, band1, sizeof band0), 0);
        fx_init(ctx);
        fx_attach(ctx, FX_COLOR_BACK, fxp_bands_first(&b.s));
        b.only = &b.s.buf[0];
        for (frame = 0; frame < (misuse ? 1 : 4); frame++) {
            fx_error fe;
            t0 = fxp_emu_now_ns(e);
            bus0 = fxp_emu_stats(e)->busy_ns;
            b.render_ns = 0;
            fxp_bands_first(&b.s);
            ctx->color[0].data = band0;
            CHECK_EQ(fx_frame_begin(ctx, arena, sizeof arena, H, ROWS), FX_NO_ERROR);
            draw_band_scene(ctx, W, H, frame);
            since(&b.last);
            fe = fx_frame_end(ctx, band_cb, &b);
            CHECK_EQ(fe, FX_NO_ERROR);
            CHECK_EQ(misuse ? fxp_display_wait(d) : fxp_bands_finish(&b.s), 0);
            frames_ns += fxp_emu_now_ns(e) - t0;
            bus_ns += fxp_emu_stats(e)->busy_ns - bus0;
            render_ns += b.render_ns;
            /* the same frame drawn whole */
            setup_ctx(&wctx, &whole);
            draw_band_scene(&wctx, W, H, frame);
            if (!misuse) {
                CHECK_EQ(b.s.sent, (uint32_t)((frame + 1) * (H / ROWS)));
                CHECK_MSG(compare_panel(e, m, &whole, 1, 0, 1) == 0, "bands frame %d", frame);
            } else {
                /* one band buffer reused while its DMA runs: the panel shows wrong rows */
                CHECK(compare_panel(e, m, &whole, 1, 0, 2) > 0);
            }
        }
        CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
        if (!misuse) {
            uint32_t ram = (uint32_t)(sizeof band0 + sizeof band1) + plan.arena;
            CHECK(ram <= 32768);
            /* rendering overlapped the bus: the frame took less than both one after the other */
            CHECK(frames_ns < bus_ns + render_ns);
            printf("bands: 320x240 RGB565 in %d-row bands at 62.5 MHz: band memory 2 x %u B + arena "
                   "%u B = %u B (fx_context %u B, fxp_display %u B beside); %.3f ms a frame "
                   "(bus %.3f ms, host render %.3f ms: %.1f%% of the bus-limited rate)\n",
                   ROWS, (unsigned)sizeof band0, plan.arena, ram, (unsigned)sizeof(fx_context),
                   (unsigned)sizeof(fxp_display), frames_ns / 4e6, bus_ns / 4e6, render_ns / 4e6,
                   100.0 * (double)bus_ns / (double)frames_ns);
        }
        /* argument checks: a band of another width, rows past the frame */
        {
            fx_buffer narrow = make_fb(FX_RGB565_BE, 240, ROWS);
            CHECK_EQ(fxp_flush_band(d, &narrow, 0, ROWS), FXP_EINVAL);
            CHECK_EQ(fxp_flush_band(d, &b.s.buf[0], H - 8, ROWS), FXP_EINVAL);
            CHECK(has(fxp_display_error(d), "do not fit"));
            CHECK_EQ(fxp_flush_full(d, &b.s.buf[0]), FXP_EINVAL);   /* a band to the frame call */
            CHECK(has(fxp_display_error(d), "fxp_flush_band"));
            free(narrow.data);
        }
        free(ctx);
        free(d);
        fxp_emu_free(e);
    }
    free(whole.data);
}

/* ---- tearing effect --------------------------------------------------------------------- */
/* 24 full frames, each started at another phase of the 60 Hz refresh (steps of 1/24):
 * without TE the phase decides; with TE every frame starts at the edge (+ offset). */
static void te_run(const char *name, uint32_t hz, int te, uint32_t offset_us, uint32_t *writes,
                   uint32_t *torn)
{
    const fxp_panel *p = fxp_panel_find(name);
    const fxp_emu_model *m = fxp_emu_model_find(name);
    fxp_emu *e = fxp_emu_new(m);
    fxp_display d;
    fx_buffer fb;
    fx_context ctx;
    int frame;
    CHECK_EQ(fxp_display_open(&d, p, fxp_emu_transport(e, 10000000, hz, 65536, 0), 0), 0);
    if (te) CHECK_EQ(fxp_display_te(&d, 1, offset_us, 0), 0);
    fb = make_fb(FX_RGB565_BE, d.width, d.height);
    setup_ctx(&ctx, &fb);
    for (frame = 0; frame < 24; frame++) {
        uint64_t phase = (uint64_t)m->frame_ns * (uint64_t)frame / 24u, now = fxp_emu_now_ns(e);
        draw_scene(&ctx, frame);
        fxp_emu_advance(e, (phase + m->frame_ns - now % m->frame_ns) % m->frame_ns);
        CHECK_EQ(fxp_flush_full(&d, &fb), 0);
    }
    fxp_emu_tearing(e, writes, torn);
    CHECK_EQ(d.stats.te_waits, te ? 24u : 0u);
    CHECK_MSG(fxp_emu_errors(e) == 0, "%s", fxp_emu_first_error(e));
    free(fb.data);
    fxp_emu_free(e);
}

static void test_te(void)
{
    uint32_t w, t0, t1, t2, t3, t4;
    /* 80 MHz: a row (240 px) in 48 us, the scan takes 50.8 us: start at the edge */
    te_run("st7789-240x240", 80000000, 1, 0, &w, &t0);
    CHECK_EQ(w, 24);
    CHECK_EQ(t0, 0);
    te_run("st7789-240x240", 80000000, 0, 0, &w, &t1);
    CHECK(t1 > 0);
    /* 62.5 MHz: 61 us a row, slower than the scan: at the edge the scan overtakes; 1 ms
     * after it (behind the scan) it never meets it */
    te_run("st7789-240x240", 62500000, 1, 0, &w, &t2);
    CHECK_EQ(t2, 24);
    te_run("st7789-240x240", 62500000, 1, 1000, &w, &t3);
    CHECK_EQ(t3, 0);
    te_run("st7789-240x240", 62500000, 0, 0, &w, &t4);
    CHECK(t4 > 0 && t4 < 24);
    printf("TE: st7789-240x240, frames torn of 24 (phases 1/24 apart): 80 MHz TE %u, no TE %u; "
           "62.5 MHz TE at the edge %u, TE + 1 ms %u, no TE %u\n", t0, t1, t2, t3, t4);
    {
        fxp_transport *t;
        fxp_emu *e = fresh("ili9341", &t);
        fxp_display d;
        CHECK_EQ(fxp_display_open(&d, fxp_panel_find("ili9341"), t, 0), 0);
        /* no TEON: the line never rises */
        CHECK_EQ(t->wait_te(t->user, 30000), FXP_ETIMEDOUT);
        t->caps &= ~FXP_CAN_TE;
        CHECK_EQ(fxp_display_te(&d, 1, 0, 0), FXP_ENODEV);
        /* PWM brightness through the transport */
        CHECK_EQ(fxp_display_brightness(&d, 300), 0);
        CHECK_EQ(fxp_emu_brightness(e), 300);
        fxp_emu_free(e);
    }
}

int main(int argc, char **argv)
{
    const char *tmp = argc > 2 ? argv[2] : "/tmp";
    png_dir = argc > 1 ? argv[1] : NULL;
    test_profiles_rotations();
    test_formats();
    test_violations();
    test_decoder();
    test_accounting();
    test_moving_object();
    test_plan();
    test_profile_files(tmp);
    test_async();
    test_arguments();
    test_firmware_comma(tmp);
    test_firmware_complete(tmp);
    test_kernel_sequences(tmp);
    test_firmware_every_profile(tmp);
    test_spi_mode();
    test_profile_registers();
    test_profile_limits(tmp);
    test_rect_overflow();
    test_png(tmp);
    test_bands();
    test_te();
    return CHECK_END("test_port");
}
