/* The port on bare metal: a 320x240 ILI9341 frame rendered in 16-row bands into two
 * band buffers and streamed through the bare-metal transport (port/bare.c) by "DMA",
 * band n+1 rendering while band n is on the bus.  The SPI peripheral at the far end is
 * the bus-level panel emulator compiled into the image.  Built for the host and for
 * Cortex-M3 (qemu mps2-an385, semihosting); both print the same panel-memory hashes.
 * (docs/port.md, "Bare metal") */
#include <stddef.h>
#include <stdint.h>

#include "fixel.h"
#include "fixel_port.h"
#include "fxp_fmt.h"
#include "fxp_hash.h"

#ifdef BARE_HOST
#include <stdio.h>
#include <stdlib.h>
static void out(const char *s) { fputs(s, stdout); }
#else
#include "semihost.h"
static void out(const char *s) { sh_puts(s); }
/* the C library functions the port calls besides memset / memcpy / memcmp (mem.c) */
int strcmp(const char *a, const char *b);
int strcmp(const char *a, const char *b)
{
    while (*a && *a == *b) a++, b++;
    return (unsigned char)*a - (unsigned char)*b;
}
#endif

enum { W = 320, H = 240, ROWS = 16 };

/* ---- the "SPI block": bytes go to the emulator's decoder -------------------------- */
typedef struct board {
    fxp_emu *emu;
    fxp_transport *wire;        /* the emulator's side */
    fxp_bare bare;
    int dc;
    uint32_t dma_starts, dma_done;
} board;

static int spi_write(void *user, const uint8_t *p, size_t n, uint32_t hz)
{
    board *b = (board *)user;
    size_t i;
    if (b->dc == 0) {   /* DC low: each byte a command */
        for (i = 0; i < n; i++)
            if (b->wire->command(b->wire->user, p[i]) < 0) return -1;
        return 0;
    }
    return b->wire->data(b->wire->user, p, n, hz == b->bare.ops.pixel_hz ? FXP_DATA_PIXELS : 0);
}

static void spi_dc(void *user, int data)
{
    ((board *)user)->dc = data;
}

static void spi_delay(void *user, uint32_t us)
{
    board *b = (board *)user;
    b->wire->delay_us(b->wire->user, us);
}

static int spi_line(void *user, fxp_line line, int active)
{
    board *b = (board *)user;
    return b->wire->line(b->wire->user, line, active);
}

/* DMA: the emulator reads the bytes when the transfer completes */
static int spi_dma_start(void *user, const uint8_t *p, size_t n, uint32_t hz)
{
    board *b = (board *)user;
    b->dma_starts++;
    return b->wire->data_start(b->wire->user, p, n, hz == b->bare.ops.pixel_hz ? FXP_DATA_PIXELS : 0);
}

/* Waiting for DMA: here the "interrupt" comes when the emulator finished the bytes. */
static void spi_idle(void *user)
{
    board *b = (board *)user;
    b->wire->data_wait(b->wire->user);
    b->dma_done++;
    fxp_bare_dma_done(&b->bare);
}

/* ---- the frame ---------------------------------------------------------------------- */
static fx_window_vertex wv(int32_t x, int32_t y, uint8_t r, uint8_t g, uint8_t bl)
{
    fx_window_vertex v;
    int i;
    for (i = 0; i < (int)sizeof v; i++) ((uint8_t *)&v)[i] = 0;
    v.x = x;
    v.y = y;
    v.z = FX_ONE / 2;
    v.w = FX_ONE;
    v.rgba[0] = r;
    v.rgba[1] = g;
    v.rgba[2] = bl;
    v.rgba[3] = 255;
    v.tex[0][3] = v.tex[1][3] = FX_ONE;
    return v;
}

static void draw(fx_context *ctx, int seed)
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

static uint16_t band0[W * ROWS], band1[W * ROWS];
static uint8_t arena[4096];
static fx_context ctx;
static fxp_display disp;
static board brd;
static uint64_t emu_mem[(240 * 320 * 4 + 4096) / 8];

static void line(const char *a, uint32_t v, const char *b)
{
    char buf[96], *p = buf;
    p = fxp_fmt_str(p, a);
    p = fxp_fmt_dec(p, v);
    p = fxp_fmt_str(p, b);
    *p = 0;
    out(buf);
}

int main(void)
{
    fxp_bare_ops ops;
    fxp_transport *t;
    fxp_bands bands;
    int frame, rc;
    const fxp_emu_model *m = fxp_emu_model_find("ili9341");
    if (fxp_emu_bytes(m) > sizeof emu_mem) {
        out("port-bare: emulator memory too small\n");
        return 1;
    }
    brd.emu = fxp_emu_new_in(m, emu_mem, sizeof emu_mem);
    brd.wire = fxp_emu_transport(brd.emu, 10000000, 62500000, 65536, 0);
    ops.user = &brd;
    ops.write = spi_write;
    ops.set_dc = spi_dc;
    ops.delay_us = spi_delay;
    ops.set_line = spi_line;
    ops.lines = 1u << FXP_LINE_RESET | 1u << FXP_LINE_BACKLIGHT;
    ops.dma_start = spi_dma_start;
    ops.idle = spi_idle;
    ops.wait_te = 0;
    ops.cmd_hz = 10000000;
    ops.pixel_hz = 62500000;
    ops.max_dma = 4095;     /* a 12-bit DMA count: the band goes in chained pieces */
    t = fxp_bare_init(&brd.bare, &ops);
    if (t == 0 || fxp_display_open(&disp, fxp_panel_find("ili9341"), t, 1) < 0) {
        out("port-bare: display open failed\n");
        return 1;
    }
    fx_init(&ctx);
    if (fxp_bands_init(&bands, &disp, &ctx, FX_RGB565_BE, ROWS, band0, band1, sizeof band0) < 0) {
        out("port-bare: bands\n");
        return 1;
    }
    fx_attach(&ctx, FX_COLOR_BACK, fxp_bands_first(&bands));
    for (frame = 0; frame < 3; frame++) {
        uint32_t hash = FXP_FNV_BASIS;
        uint16_t x, y;
        fxp_bands_first(&bands);
        ctx.color[0].data = band0;
        if (fx_frame_begin(&ctx, arena, sizeof arena, H, ROWS) != FX_NO_ERROR) {
            out("port-bare: frame_begin\n");
            return 1;
        }
        draw(&ctx, frame);
        rc = fx_frame_end(&ctx, fxp_bands_done, &bands);
        if (rc != FX_NO_ERROR || fxp_bands_finish(&bands) < 0) {
            out("port-bare: frame failed: ");
            out(fxp_display_error(&disp));
            out("\n");
            return 1;
        }
        for (y = 0; y < 320; y++)
            for (x = 0; x < 240; x++) hash = fxp_fnv_le(hash, fxp_emu_gram(brd.emu, x, y), 4);
        {
            char buf[64], *p = buf;
            p = fxp_fmt_str(p, "port-bare frame ");
            p = fxp_fmt_dec(p, (uint32_t)frame);
            p = fxp_fmt_str(p, " panel memory ");
            p = fxp_fmt_hex(p, hash);
            p = fxp_fmt_str(p, "\n");
            *p = 0;
            out(buf);
        }
    }
    line("# bands sent ", bands.sent, "");
    line(", DMA pieces ", brd.dma_starts, "");
    line(", emulator violations ", fxp_emu_errors(brd.emu), "\n");
    line("# RAM: band buffers 2 x ", (uint32_t)sizeof band0, " B");
    line(", arena ", (uint32_t)sizeof arena, " B");
    line(", fx_context ", (uint32_t)sizeof ctx, " B");
    line(", fxp_display ", (uint32_t)sizeof disp, " B\n");
    line("# bus time per frame (emulated) ", (uint32_t)(fxp_emu_stats(brd.emu)->busy_ns / 3000u), " us\n");
    return fxp_emu_errors(brd.emu) != 0 || bands.sent != 3u * (H / ROWS);
}
