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
#include "port_test.h"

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
    return TEST_END("test_port");
}
