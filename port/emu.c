/* The bus-level panel emulator: a transport whose far end decodes the byte stream the
 * way a MIPI DBI controller does (DC-separated commands and parameters, CASET / RASET,
 * RAMWR / RAMWRC with address wrap, MADCTL MV/MX/MY/BGR, COLMOD 16/18-bit, INVON/INVOFF,
 * SLPIN/SLPOUT, DISPON/DISPOFF, SWRESET and the RESET line) on a virtual clock that the
 * transport's delays and the bytes' clocking advance.  Violations of the datasheet
 * timings and of the protocol are counted and the first one is kept as text. */
#include <stdarg.h>
#include <string.h>

#include "fixel_port.h"

/* FXP_FREESTANDING 1: no C library (the emulator compiled into bare-metal firmware):
 * fxp_emu_new_in only, violation texts without their values. */
#ifndef FXP_FREESTANDING
#define FXP_FREESTANDING 0
#endif
#if !FXP_FREESTANDING
#include <stdio.h>
#include <stdlib.h>
#endif

#define MS 1000000u
#define US 1000u

/* Controller + module models.  GRAM sizes and timings from the controllers' datasheets
 * (ILI9341, ST7789V, ST7735R, ILI9488: RESX pulse >= 10 us, 5 ms after reset / SWRESET /
 * SLPOUT / SLPIN before the next command, 120 ms between reset and SLPOUT and between
 * SLPOUT and SLPIN, serial write cycle 100 ns for commands).  Where the glass sits and
 * how it is mounted is a property of the module, written down here independently of the
 * profiles' offsets and MADCTL tables, which the tests check against it. */
/* Vendor registers and their parameter counts, (command, count) pairs, 0-terminated: the
 * counts the kernel's drivers send (drm/tiny/ili9341.c, st7735r.c, staging/fbtft
 * fb_ili9341.c, fb_st7789v.c) and TFT_eSPI's ST7789 table, which agree with each other. */
static const uint8_t ili9341_params[] = {
    0xB1, 2, 0xB6, 4, 0xB7, 1, 0xC0, 1, 0xC1, 1, 0xC5, 2, 0xC7, 1, 0xCB, 5, 0xCF, 3,
    0xE0, 15, 0xE1, 15, 0xE8, 3, 0xEA, 2, 0xED, 4, 0xF2, 1, 0xF7, 1, 0x26, 1, 0};
static const uint8_t st7789_params[] = {
    0xB2, 5, 0xB7, 1, 0xBB, 1, 0xC0, 1, 0xC2, 2, 0xC3, 1, 0xC4, 1, 0xC5, 1, 0xC6, 1,
    0xD0, 2, 0xE0, 14, 0xE1, 14, 0};
static const uint8_t st7735r_params[] = {
    0xB1, 3, 0xB2, 3, 0xB3, 6, 0xB4, 1, 0xC0, 3, 0xC1, 1, 0xC2, 2, 0xC3, 2, 0xC4, 2,
    0xC5, 1, 0xE0, 16, 0xE1, 16, 0};

#define F60 16666667u   /* 60 Hz refresh */
static const fxp_emu_model models[] = {
    {"ili9341", 240, 320, 0, 0, 240, 320, 1, 0, 1, 0, 3, 0x66, 10 * US, 5 * MS, 120 * MS,
     10000000, 0, ili9341_params, 0, F60, 8},
    /* the 1.3"/1.54" modules without a CS pin: mode 3 only */
    {"st7789-240x240", 240, 320, 0, 0, 240, 240, 0, 0, 0, 1, 3, 0x66, 10 * US, 5 * MS,
     120 * MS, 10000000, 0, st7789_params, 1, F60, 8},
    {"st7789-240x320", 240, 320, 0, 0, 240, 320, 0, 0, 0, 1, 3, 0x66, 10 * US, 5 * MS,
     120 * MS, 10000000, 0, st7789_params, 0, F60, 8},
    {"st7789-135x240", 240, 320, 52, 40, 135, 240, 0, 0, 0, 1, 3, 0x66, 10 * US, 5 * MS,
     120 * MS, 10000000, 0, st7789_params, 0, F60, 8},
    {"st7789-170x320", 240, 320, 35, 0, 170, 320, 0, 0, 0, 1, 3, 0x66, 10 * US, 5 * MS,
     120 * MS, 10000000, 0, st7789_params, 0, F60, 8},
    {"st7735r", 132, 162, 2, 1, 128, 160, 1, 1, 1, 0, 3, 0x66, 10 * US, 5 * MS, 120 * MS,
     10000000, 0, st7735r_params, 0, F60, 8},
    /* ILI9488 over SPI: 3-bit and 18-bit pixels only */
    {"ili9488", 320, 480, 0, 0, 320, 480, 1, 0, 1, 0, 2, 0x66, 10 * US, 5 * MS, 120 * MS,
     10000000, 0, NULL, 0, F60, 8},
};

const fxp_emu_model *fxp_emu_model_find(const char *name)
{
    size_t i;
    if (name == NULL) return NULL;
    for (i = 0; i < sizeof models / sizeof models[0]; i++)
        if (strcmp(models[i].name, name) == 0) return &models[i];
    return NULL;
}

#define UNWRITTEN 0x80000000u

struct fxp_emu {
    fxp_emu_model m;
    int owned;                  /* from fxp_emu_new: fxp_emu_free releases it */
    uint32_t *gram;
    fxp_transport t;
    uint32_t cmd_hz, pixel_hz, max_transfer, txn_ns;
    uint64_t now;
    /* controller state */
    fxp_emu_state st;
    uint64_t reset_start;       /* when RESET went active */
    uint64_t ready_at;          /* no command before this */
    uint64_t slpout_ok_at;      /* no SLPOUT before this */
    uint64_t slpin_ok_at;       /* no SLPIN before this */
    int cur;                    /* command taking parameters / data, -1 none */
    unsigned nparam;
    uint8_t param[16];
    int writing;                /* RAMWR / RAMWRC in progress */
    uint16_t col, page;         /* write pointer (logical) */
    uint8_t acc[3];
    unsigned nacc;
    uint8_t backlight;
    uint16_t brightness;
    /* tearing: the refresh index in which each pixel of the current write became
     * visible, lowest and highest */
    int tear_track;
    int64_t tear_min, tear_max;
    uint32_t tear_pixels, tear_writes, torn;
    uint64_t px_time;           /* when the pixel being stored left the wire */
    /* background transfer (data_start) */
    const uint8_t *dma_p;
    size_t dma_n;
    unsigned dma_flags;
    uint64_t dma_start;
    unsigned errors;
    char first[256];
    fxp_bus_stats stats;
    char lasterr[128];
};

static void violation(fxp_emu *e, const char *fmt, ...)
{
    va_list ap;
    e->errors++;
    if (e->errors > 1) return;
    va_start(ap, fmt);
#if FXP_FREESTANDING
    {
        size_t i;
        for (i = 0; fmt[i] && i + 1 < sizeof e->first; i++) e->first[i] = fmt[i];
        e->first[i] = 0;
    }
#else
    vsnprintf(e->first, sizeof e->first, fmt, ap);
#endif
    va_end(ap);
}

static double ms_of(uint64_t ns)
{
    return (double)ns / 1e6;
}

/* hardware: RESX released (or power-on); otherwise SWRESET.  The datasheets: 5 ms before
 * the next command either way; SLPOUT not within 120 ms of a RESX release, nor of a
 * SWRESET sent in Sleep Out mode (in Sleep In mode SWRESET adds no such wait), nor of
 * SLPIN. */
static void controller_reset(fxp_emu *e, int hardware)
{
    int was_awake = !e->st.sleeping;
    e->st.madctl = 0;
    e->st.colmod = e->m.reset_colmod;
    e->st.inverted = 0;
    e->st.sleeping = 1;
    e->st.display_on = 0;
    e->st.sc = 0;
    e->st.ec = (uint16_t)(e->m.gram_w - 1);
    e->st.sp = 0;
    e->st.ep = (uint16_t)(e->m.gram_h - 1);
    e->cur = -1;
    e->writing = 0;
    e->nacc = 0;
    e->col = e->page = 0;
    e->st.te_on = 0;
    e->ready_at = e->now + e->m.ready_ns;
    if (hardware || was_awake) {
        uint64_t t = e->now + e->m.sleep_ns;
        if (t > e->slpout_ok_at) e->slpout_ok_at = t;
    }
}

static uint64_t clock_ns(uint64_t bytes, uint32_t hz)
{
    return hz ? (bytes * 8u * 1000000000u + hz - 1) / hz : 0;
}

/* Charges n bytes at hz split into transfers of max_transfer. */
static void charge(fxp_emu *e, size_t n, uint32_t hz)
{
    uint64_t transfers = n ? (n + e->max_transfer - 1) / e->max_transfer : 1;
    uint64_t wire = clock_ns(n, hz);
    e->stats.transfers += transfers;
    e->stats.bus_ns += wire;
    e->stats.busy_ns += wire + transfers * e->txn_ns;
    e->now += wire + transfers * e->txn_ns;
}

/* Finishes the parameters of the command before a new one starts. */
static int expected_params(int c)
{
    switch (c) {
    case FXP_CMD_CASET:
    case FXP_CMD_RASET: return 4;
    case FXP_CMD_MADCTL:
    case FXP_CMD_COLMOD: return 1;
    case FXP_CMD_SWRESET:
    case FXP_CMD_SLPIN:
    case FXP_CMD_SLPOUT:
    case FXP_CMD_NORON:
    case FXP_CMD_INVOFF:
    case FXP_CMD_INVON:
    case FXP_CMD_DISPOFF:
    case FXP_CMD_DISPON: return 0;
    case FXP_CMD_TEON: return 1;
    case FXP_CMD_TEOFF: return 0;
    default: return -1;   /* NOP (data after it is ignored), pixel data, vendor: any count */
    }
}

/* The datasheet count of a vendor register the model knows, or -1. */
static int vendor_count(const fxp_emu *e, int c)
{
    const uint8_t *v = e->m.vendor_params;
    if (v == NULL) return -1;
    for (; v[0]; v += 2)
        if (v[0] == c) return v[1];
    return -1;
}

static void end_command(fxp_emu *e)
{
    int want;
    if (e->cur < 0) return;
    if (e->writing && e->nacc)
        violation(e, "t=%.3f ms: memory write ended %u byte(s) into a pixel", ms_of(e->now),
                  e->nacc);
    want = expected_params(e->cur);
    if (want > 0 && e->nparam < (unsigned)want)
        violation(e, "t=%.3f ms: command 0x%02X got %u of its %d parameters", ms_of(e->now),
                  e->cur, e->nparam, want);
    want = vendor_count(e, e->cur);
    if (want >= 0 && e->nparam != (unsigned)want)
        violation(e, "t=%.3f ms: %s register 0x%02X got %u parameter(s), the datasheet has %d",
                  ms_of(e->now), e->m.name, e->cur, e->nparam, want);
    if (want >= 0 && e->nparam == (unsigned)want && e->cur == 0xE0) e->st.gamma |= 1u;
    if (want >= 0 && e->nparam == (unsigned)want && e->cur == 0xE1) e->st.gamma |= 2u;
    if (e->tear_track) {
        /* a write of at least half a frame, checked against the refresh scan */
        if (e->tear_pixels >= (uint32_t)e->m.glass_w * e->m.glass_h / 2u) {
            e->tear_writes++;
            if (e->tear_max != e->tear_min) e->torn++;
        }
        e->tear_track = 0;
    }
    e->cur = -1;
    e->writing = 0;
    e->nacc = 0;
}

static void mode_check(fxp_emu *e)
{
    if (e->m.no_cs && e->st.spi_mode != 3)
        violation(e, "t=%.3f ms: SPI mode %u: %s has no CS pin and samples in mode 3 only",
                  ms_of(e->now), e->st.spi_mode, e->m.name);
}

static int emu_command(void *user, uint8_t c)
{
    fxp_emu *e = (fxp_emu *)user;
    uint64_t t = e->now;
    if (e->dma_p)
        violation(e, "t=%.3f ms: command 0x%02X while a background transfer is running",
                  ms_of(e->now), c);
    mode_check(e);
    end_command(e);
    e->stats.cmd_bytes++;
    if (e->cmd_hz && e->m.max_cmd_hz && e->cmd_hz > e->m.max_cmd_hz)
        violation(e, "command 0x%02X clocked at %u Hz, controller takes %u Hz", c, e->cmd_hz,
                  e->m.max_cmd_hz);
    charge(e, 1, e->cmd_hz);
    if (e->st.in_reset) {
        violation(e, "t=%.3f ms: command 0x%02X while RESET is held", ms_of(t), c);
        return 0;
    }
    if (t < e->ready_at) {
        violation(e, "t=%.3f ms: command 0x%02X only %.3f ms after reset/sleep change "
                  "(needs %.3f ms)", ms_of(t), c, ms_of(t - (e->ready_at - e->m.ready_ns)),
                  ms_of(e->m.ready_ns));
        return 0;   /* the controller ignores it */
    }
    e->st.commands++;
    e->cur = c;
    e->nparam = 0;
    switch (c) {
    case FXP_CMD_SWRESET:
        controller_reset(e, 0);
        e->cur = -1;
        break;
    case FXP_CMD_TEON: e->st.te_on = 1; break;
    case FXP_CMD_TEOFF: e->st.te_on = 0; break;
    case FXP_CMD_SLPOUT:
        if (t < e->slpout_ok_at)
            violation(e, "t=%.3f ms: SLPOUT %.3f ms after reset/SLPIN (needs %.3f ms)",
                      ms_of(t), ms_of(t - (e->slpout_ok_at - e->m.sleep_ns)),
                      ms_of(e->m.sleep_ns));
        if (e->st.sleeping) {
            e->st.sleeping = 0;
            e->ready_at = e->now + e->m.ready_ns;
            e->slpin_ok_at = e->now + e->m.sleep_ns;
        }
        break;
    case FXP_CMD_SLPIN:
        if (t < e->slpin_ok_at)
            violation(e, "t=%.3f ms: SLPIN %.3f ms after SLPOUT (needs %.3f ms)", ms_of(t),
                      ms_of(t - (e->slpin_ok_at - e->m.sleep_ns)), ms_of(e->m.sleep_ns));
        if (!e->st.sleeping) {
            e->st.sleeping = 1;
            e->ready_at = e->now + e->m.ready_ns;
            e->slpout_ok_at = e->now + e->m.sleep_ns;
        }
        break;
    case FXP_CMD_INVON: e->st.inverted = 1; break;
    case FXP_CMD_INVOFF: e->st.inverted = 0; break;
    case FXP_CMD_DISPON: e->st.display_on = 1; break;
    case FXP_CMD_DISPOFF: e->st.display_on = 0; break;
    case FXP_CMD_NOP:
    case FXP_CMD_NORON:
    case FXP_CMD_CASET:
    case FXP_CMD_RASET:
    case FXP_CMD_MADCTL:
    case FXP_CMD_COLMOD: break;
    case FXP_CMD_RAMWR:
        e->writing = 1;
        e->col = e->st.sc;
        e->page = e->st.sp;
        e->tear_track = 1;
        e->tear_pixels = 0;
        break;
    case FXP_CMD_RAMWRC:
        e->writing = 1;   /* from where the last write stopped */
        break;
    default:
        e->st.vendor_commands++;
        break;
    }
    return 0;
}

static uint16_t logical_w(const fxp_emu *e)
{
    return (e->st.madctl & FXP_MADCTL_MV) ? e->m.gram_h : e->m.gram_w;
}

static uint16_t logical_h(const fxp_emu *e)
{
    return (e->st.madctl & FXP_MADCTL_MV) ? e->m.gram_w : e->m.gram_h;
}

static void param_done(fxp_emu *e)
{
    uint16_t a, b;
    switch (e->cur) {
    case FXP_CMD_CASET:
    case FXP_CMD_RASET:
        if (e->nparam != 4) return;
        a = (uint16_t)(e->param[0] << 8 | e->param[1]);
        b = (uint16_t)(e->param[2] << 8 | e->param[3]);
        {
            uint16_t lim = e->cur == FXP_CMD_CASET ? logical_w(e) : logical_h(e);
            if (a > b || b >= lim)
                violation(e, "t=%.3f ms: %s %u..%u outside 0..%u (MADCTL 0x%02X)",
                          ms_of(e->now), e->cur == FXP_CMD_CASET ? "CASET" : "RASET", a, b,
                          lim - 1, e->st.madctl);
        }
        if (e->cur == FXP_CMD_CASET) {
            e->st.sc = a;
            e->st.ec = b;
        } else {
            e->st.sp = a;
            e->st.ep = b;
        }
        break;
    case FXP_CMD_MADCTL:
        if (e->nparam == 1) e->st.madctl = e->param[0];
        break;
    case FXP_CMD_COLMOD:
        if (e->nparam == 1) {
            unsigned dbi = e->param[0] & 7u;
            int ok = (dbi == 5 && (e->m.formats & 1)) || (dbi == 6 && (e->m.formats & 2));
            if (!ok)
                violation(e, "t=%.3f ms: COLMOD 0x%02X: %s takes %s over SPI", ms_of(e->now),
                          e->param[0], e->m.name,
                          e->m.formats == 2 ? "18-bit pixels (0x66) only" : "0x55 or 0x66");
            e->st.colmod = e->param[0];
        }
        break;
    default:
        break;
    }
}

/* The refresh whose scan of memory row y was the last at or before time t (scan of row
 * y in refresh k: k * frame + (vblank + y) * line). */
static int64_t last_scan(const fxp_emu *e, uint32_t y, uint64_t t)
{
    uint64_t lines = (uint64_t)e->m.gram_h + e->m.vblank_lines;
    uint64_t at = (uint64_t)(e->m.vblank_lines + y) * e->m.frame_ns / lines;
    if (e->m.frame_ns == 0) return 0;
    if (t < at) return -1;
    return (int64_t)((t - at) / e->m.frame_ns);
}

static void store_pixel(fxp_emu *e, uint32_t v)
{
    uint32_t x = e->col, y = e->page;
    if (e->st.madctl & FXP_MADCTL_MV) {
        uint32_t t = x;
        x = y;
        y = t;
    }
    if (e->st.madctl & FXP_MADCTL_MX) x = e->m.gram_w - 1u - x;
    if (e->st.madctl & FXP_MADCTL_MY) y = e->m.gram_h - 1u - y;
    if (x < e->m.gram_w && y < e->m.gram_h) e->gram[y * e->m.gram_w + x] = v;
    if (e->tear_track && y < e->m.gram_h) {
        int64_t k = last_scan(e, y, e->px_time);
        if (e->tear_pixels == 0 || k < e->tear_min) e->tear_min = k;
        if (e->tear_pixels == 0 || k > e->tear_max) e->tear_max = k;
        e->tear_pixels++;
    }
    /* column first, then page, both wrapping inside the window */
    if (e->col >= e->st.ec) {
        e->col = e->st.sc;
        e->page = (uint16_t)(e->page >= e->st.ep ? e->st.sp : e->page + 1);
    } else {
        e->col++;
    }
}

static void pixel_byte(fxp_emu *e, uint8_t b)
{
    unsigned dbi = e->st.colmod & 7u;
    unsigned need = dbi == 5 ? 2 : 3;
    e->acc[e->nacc++] = b;
    if (e->nacc < need) return;
    e->nacc = 0;
    if (dbi == 5) {
        uint32_t v = (uint32_t)e->acc[0] << 8 | e->acc[1];
        uint32_t r = v >> 11, g = (v >> 5) & 63u, bl = v & 31u;
        r = r << 1 | r >> 4;
        bl = bl << 1 | bl >> 4;
        store_pixel(e, r << 12 | g << 6 | bl);
    } else {
        store_pixel(e, (uint32_t)(e->acc[0] >> 2) << 12 | (uint32_t)(e->acc[1] >> 2) << 6 |
                           (uint32_t)(e->acc[2] >> 2));
    }
}

static int emu_data(void *user, const void *bytes, size_t n, unsigned flags)
{
    fxp_emu *e = (fxp_emu *)user;
    const uint8_t *p = (const uint8_t *)bytes;
    if (e->dma_p) {
        violation(e, "t=%.3f ms: data while a background transfer is running", ms_of(e->now));
        return FXP_EINVAL;
    }
    mode_check(e);
    uint32_t hz = (flags & FXP_DATA_PIXELS) ? e->pixel_hz : e->cmd_hz;
    size_t i;
    if (flags & FXP_DATA_PIXELS) {
        e->stats.pixel_bytes += n;
        if (e->m.max_pixel_hz && hz > e->m.max_pixel_hz)
            violation(e, "pixels clocked at %u Hz, controller takes %u Hz", hz,
                      e->m.max_pixel_hz);
    } else {
        e->stats.param_bytes += n;
        if (e->m.max_cmd_hz && hz > e->m.max_cmd_hz)
            violation(e, "parameters clocked at %u Hz, controller takes %u Hz", hz,
                      e->m.max_cmd_hz);
    }
    if ((flags & FXP_DATA_WORDS16) && (n & 1u)) {
        violation(e, "16-bit word transfer of an odd %zu bytes", n);
        return FXP_EINVAL;
    }
    {
        uint64_t t0 = e->now;
        charge(e, n, hz);
        e->px_time = t0;   /* advanced per byte below */
    }
    if (e->st.in_reset) {
        violation(e, "data while RESET is held");
        return 0;
    }
    if (e->cur < 0) {
        violation(e, "t=%.3f ms: %zu data byte(s) with no command", ms_of(e->now), n);
        return 0;
    }
    for (i = 0; i < n; i++) {
        /* 16-bit words go out MSB first: the host-order word's high byte */
        uint8_t b = p[i];
        if (flags & FXP_DATA_WORDS16) {
            uint16_t w;
            memcpy(&w, p + (i & ~(size_t)1), 2);
            b = (i & 1u) ? (uint8_t)w : (uint8_t)(w >> 8);
        }
        if (hz) e->px_time += 8000000000ull / hz;
        if (e->writing) {
            pixel_byte(e, b);
        } else if (e->cur == FXP_CMD_NOP) {
            continue;   /* the controller ignores data after NOP */
        } else {
            int want = expected_params(e->cur);
            if (want >= 0 && e->nparam >= (unsigned)want) {
                violation(e, "t=%.3f ms: command 0x%02X given more than %d parameter(s)",
                          ms_of(e->now), e->cur, want);
                return 0;
            }
            if (e->nparam < sizeof e->param) e->param[e->nparam] = b;
            e->nparam++;
            param_done(e);
        }
    }
    return 0;
}

static int emu_line(void *user, fxp_line line, int active)
{
    fxp_emu *e = (fxp_emu *)user;
    if (!((e->t.wired >> line) & 1u)) return FXP_ENODEV;
    switch (line) {
    case FXP_LINE_RESET:
        if (active && !e->st.in_reset) {
            end_command(e);
            e->st.in_reset = 1;
            e->reset_start = e->now;
        } else if (!active && e->st.in_reset) {
            uint64_t pulse = e->now - e->reset_start;
            e->st.in_reset = 0;
            if (pulse < e->m.reset_pulse_ns) {
                violation(e, "t=%.3f ms: RESET pulse %.1f us (needs %.1f us): not taken",
                          ms_of(e->now), (double)pulse / 1e3, (double)e->m.reset_pulse_ns / 1e3);
            } else {
                controller_reset(e, 1);
            }
        }
        break;
    case FXP_LINE_BACKLIGHT: e->backlight = (uint8_t)(active != 0); break;
    default: break;
    }
    return 0;
}

/* Background transfers: the bytes leave the wire from now on while the caller goes on;
 * they are read from memory when the transfer is waited for (as DMA reads them while it
 * runs), so a buffer changed before data_wait shows up as wrong pixels. */
static int emu_data_start(void *user, const void *bytes, size_t n, unsigned flags)
{
    fxp_emu *e = (fxp_emu *)user;
    if (e->dma_p) {
        violation(e, "t=%.3f ms: a second background transfer before the first ended",
                  ms_of(e->now));
        return FXP_EINVAL;
    }
    e->dma_p = (const uint8_t *)bytes;
    e->dma_n = n;
    e->dma_flags = flags;
    e->dma_start = e->now;
    return 0;
}

static int emu_data_wait(void *user)
{
    fxp_emu *e = (fxp_emu *)user;
    uint64_t cpu = e->now;
    const uint8_t *p = e->dma_p;
    int rc;
    if (p == NULL) return 0;
    e->dma_p = NULL;
    e->now = e->dma_start;
    rc = emu_data(e, p, e->dma_n, e->dma_flags);
    if (e->now < cpu) e->now = cpu;   /* the CPU went on meanwhile */
    return rc;
}

static int emu_set_mode(void *user, unsigned mode)
{
    fxp_emu *e = (fxp_emu *)user;
    e->st.spi_mode = (uint8_t)mode;
    return 0;
}

/* TE rises at the start of every refresh while TEON is on; without it the line stays low
 * and the wait times out. */
static int emu_wait_te(void *user, uint32_t timeout_us)
{
    fxp_emu *e = (fxp_emu *)user;
    uint64_t next;
    if (!e->st.te_on || e->m.frame_ns == 0 || e->st.sleeping || e->st.in_reset) {
        e->now += (uint64_t)timeout_us * US;
        return FXP_ETIMEDOUT;
    }
    next = (e->now / e->m.frame_ns + 1u) * e->m.frame_ns;
    if (next - e->now > (uint64_t)timeout_us * US) {
        e->now += (uint64_t)timeout_us * US;
        return FXP_ETIMEDOUT;
    }
    e->now = next;
    return 0;
}

static int emu_backlight_level(void *user, uint32_t permille)
{
    fxp_emu *e = (fxp_emu *)user;
    e->brightness = (uint16_t)(permille > 1000 ? 1000 : permille);
    e->backlight = (uint8_t)(e->brightness > 0);
    return 0;
}

static void emu_delay(void *user, uint32_t us)
{
    fxp_emu *e = (fxp_emu *)user;
    e->now += (uint64_t)us * US;
}

static const char *emu_error(void *user)
{
    fxp_emu *e = (fxp_emu *)user;
    return e->lasterr[0] ? e->lasterr : NULL;
}

static void emu_setup(fxp_emu *e);

size_t fxp_emu_bytes(const fxp_emu_model *m)
{
    size_t head = (sizeof(fxp_emu) + 7u) & ~(size_t)7u;
    return m ? head + (size_t)m->gram_w * m->gram_h * sizeof(uint32_t) : 0;
}

fxp_emu *fxp_emu_new_in(const fxp_emu_model *m, void *memory, size_t bytes)
{
    fxp_emu *e = (fxp_emu *)memory;
    if (m == NULL || memory == NULL || m->gram_w == 0 || m->gram_h == 0 ||
        bytes < fxp_emu_bytes(m))
        return NULL;
    memset(e, 0, sizeof *e);
    e->m = *m;
    e->gram = (uint32_t *)((uint8_t *)memory + ((sizeof(fxp_emu) + 7u) & ~(size_t)7u));
    emu_setup(e);
    return e;
}

#if !FXP_FREESTANDING
fxp_emu *fxp_emu_new(const fxp_emu_model *m)
{
    fxp_emu *e;
    size_t n;
    if (m == NULL || m->gram_w == 0 || m->gram_h == 0) return NULL;
    e = (fxp_emu *)calloc(1, sizeof *e);
    if (e == NULL) return NULL;
    e->m = *m;
    n = (size_t)m->gram_w * m->gram_h;
    e->gram = (uint32_t *)malloc(n * sizeof *e->gram);
    if (e->gram == NULL) {
        free(e);
        return NULL;
    }
    e->owned = 1;
    emu_setup(e);
    return e;
}
#endif

static void emu_setup(fxp_emu *e)
{
    size_t i, n = (size_t)e->m.gram_w * e->m.gram_h;
    uint32_t seed = 0x12345678u;
    /* power-up memory is noise */
    for (i = 0; i < n; i++) {
        seed = seed * 1664525u + 1013904223u;
        e->gram[i] = UNWRITTEN | (seed >> 14);
    }
    e->cur = -1;
    controller_reset(e, 1);   /* power-on reset at t = 0 */
    e->t.user = e;
    e->t.command = emu_command;
    e->t.data = emu_data;
    e->t.line = emu_line;
    e->t.delay_us = emu_delay;
    e->t.error = emu_error;
    e->t.set_mode = emu_set_mode;
    e->t.wait_te = emu_wait_te;
    e->t.backlight_level = emu_backlight_level;
    e->t.data_start = emu_data_start;
    e->t.data_wait = emu_data_wait;
    e->t.wired = 1u << FXP_LINE_DC | 1u << FXP_LINE_RESET | 1u << FXP_LINE_BACKLIGHT;
    e->t.caps = FXP_CAN_WORDS16 | FXP_CAN_TE;
    e->max_transfer = 4096;
}

void fxp_emu_free(fxp_emu *e)
{
    if (e == NULL || !e->owned) return;
#if !FXP_FREESTANDING
    free(e->gram);
    free(e);
#endif
}

fxp_transport *fxp_emu_transport(fxp_emu *e, uint32_t cmd_hz, uint32_t pixel_hz,
                                 uint32_t max_transfer, uint32_t txn_ns)
{
    e->cmd_hz = cmd_hz ? cmd_hz : pixel_hz;
    e->pixel_hz = pixel_hz;
    e->max_transfer = max_transfer ? max_transfer : 4096;
    e->txn_ns = txn_ns;
    return &e->t;
}

unsigned fxp_emu_errors(const fxp_emu *e) { return e->errors; }
const char *fxp_emu_first_error(const fxp_emu *e) { return e->errors ? e->first : "none"; }
void fxp_emu_clear_errors(fxp_emu *e)
{
    e->errors = 0;
    e->first[0] = 0;
}
uint64_t fxp_emu_now_ns(const fxp_emu *e) { return e->now; }
void fxp_emu_advance(fxp_emu *e, uint64_t ns) { e->now += ns; }
const fxp_bus_stats *fxp_emu_stats(const fxp_emu *e) { return &e->stats; }
void fxp_emu_reset_stats(fxp_emu *e) { memset(&e->stats, 0, sizeof e->stats); }
void fxp_emu_glass_size(const fxp_emu *e, uint16_t *w, uint16_t *h)
{
    *w = e->m.glass_w;
    *h = e->m.glass_h;
}
uint8_t fxp_emu_backlight(const fxp_emu *e) { return e->backlight; }
uint16_t fxp_emu_brightness(const fxp_emu *e) { return e->brightness; }
void fxp_emu_tearing(const fxp_emu *e, uint32_t *writes, uint32_t *torn)
{
    int open_write = e->tear_track && e->tear_pixels >= (uint32_t)e->m.glass_w * e->m.glass_h / 2u;
    *writes = e->tear_writes + (open_write ? 1u : 0u);   /* the write still open counts */
    *torn = e->torn + (open_write && e->tear_max != e->tear_min ? 1u : 0u);
}
void fxp_emu_get_state(const fxp_emu *e, fxp_emu_state *s) { *s = e->st; }

uint32_t fxp_emu_gram(const fxp_emu *e, uint16_t x, uint16_t y)
{
    if (x >= e->m.gram_w || y >= e->m.gram_h) return UNWRITTEN;
    return e->gram[(size_t)y * e->m.gram_w + x];
}

void fxp_emu_glass(const fxp_emu *e, uint8_t *rgba)
{
    uint32_t u, v;
    int shows = e->st.display_on && !e->st.sleeping && !e->st.in_reset;
    int swap = ((e->st.madctl & FXP_MADCTL_BGR) != 0) != (e->m.bgr_filter != 0);
    int inv = (e->st.inverted != 0) != (e->m.normally_inverted != 0);
    for (v = 0; v < e->m.glass_h; v++)
        for (u = 0; u < e->m.glass_w; u++) {
            uint32_t x = e->m.glass_x + (e->m.mirror_x ? e->m.glass_w - 1u - u : u);
            uint32_t y = e->m.glass_y + (e->m.mirror_y ? e->m.glass_h - 1u - v : v);
            uint32_t px = e->gram[(size_t)y * e->m.gram_w + x];
            uint32_t c[3], k;
            uint8_t *o = rgba + ((size_t)v * e->m.glass_w + u) * 4u;
            c[0] = (px >> 12) & 63u;
            c[1] = (px >> 6) & 63u;
            c[2] = px & 63u;
            if (swap) {
                k = c[0];
                c[0] = c[2];
                c[2] = k;
            }
            for (k = 0; k < 3; k++) {
                uint32_t c6 = inv ? 63u - c[k] : c[k];
                o[k] = shows ? (uint8_t)(c6 << 2 | c6 >> 4) : 0;
            }
            o[3] = 255;
        }
}
