/*
 * fixel port layer: MIPI DBI type C (4-wire SPI) TFT panels driven from a framebuffer
 * that fixel rendered into.  Host / embedded Linux code (C99 + libc; the optional flush
 * thread needs POSIX threads).  docs/port.md shows the wiring and a complete program.
 *
 * ===================================================================================
 * CONVENTIONS
 * ===================================================================================
 * Prefix      fxp_ / FXP_.
 *
 * Layers      transport    moves bytes: a command byte (DC low), data bytes (DC high) at
 *                          the command or the pixel clock, the RESET / backlight / power
 *                          lines and delays.  Two come with fixel: the Linux one (spidev +
 *                          libgpiod, fxp_linux_*) and the bus-level panel emulator
 *                          (fxp_emu_*), which decodes the byte stream as a controller would.
 *             panel        a profile as data (fxp_panel): geometry, offsets and MADCTL per
 *                          rotation, BGR, inversion, pixel format, the init sequence with
 *                          its delays, the reset timings and clocks.
 *             display      a panel on a transport (fxp_display): power-up, rotation,
 *                          whole-frame and dirty-region flushes, bus accounting.
 *
 * Geometry    A framebuffer is the picture as the viewer sees it after rotation:
 *             rotation 0 and 2 use the panel's width x height, 1 and 3 height x width.
 *             Memory row 0 (fixel's top row) is the top of the picture.  Rotation r turns
 *             the picture r * 90 degrees clockwise onto the glass (the viewer turns the
 *             panel r * 90 degrees anticlockwise to see it upright).
 *
 * Pixels      FX_RGB565_BE framebuffers go to a 16-bit panel untouched (zero copy when
 *             the flushed rows are contiguous).  FX_RGB565 is byte-swapped (or sent as
 *             16-bit SPI words by a transport that can), FX_XRGB8888 / FX_RGBA8888 keep
 *             the top 5/6/5 bits.  18-bit panels (ILI9488 over SPI) take 3 bytes a pixel,
 *             each channel in the top 6 bits: 5-bit channels are widened by replicating
 *             their top bits (r6 = r5 << 1 | r5 >> 4), which is also what the controllers
 *             store for 16-bit input, so a frame reads back the same either way.
 *
 * Errors      Every call returns 0 or a negative FXP_E* code; fxp_display_error() gives a
 *             one-line message naming what failed and why.
 * ===================================================================================
 */
#ifndef FIXEL_PORT_H
#define FIXEL_PORT_H

#include <stddef.h>
#include <stdint.h>

#include "fixel.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- MIPI DCS / controller commands the port and the emulator know ---------------- */
#define FXP_CMD_NOP 0x00
#define FXP_CMD_SWRESET 0x01
#define FXP_CMD_SLPIN 0x10
#define FXP_CMD_SLPOUT 0x11
#define FXP_CMD_NORON 0x13
#define FXP_CMD_INVOFF 0x20
#define FXP_CMD_INVON 0x21
#define FXP_CMD_DISPOFF 0x28
#define FXP_CMD_DISPON 0x29
#define FXP_CMD_CASET 0x2A
#define FXP_CMD_RASET 0x2B     /* PASET on ILI93xx */
#define FXP_CMD_RAMWR 0x2C
#define FXP_CMD_MADCTL 0x36
#define FXP_CMD_COLMOD 0x3A
#define FXP_CMD_RAMWRC 0x3C    /* write memory continue */
#define FXP_CMD_TEOFF 0x34     /* tearing effect line off */
#define FXP_CMD_TEON 0x35      /* tearing effect line on; parameter 0: V-blank only */

#define FXP_MADCTL_MY 0x80
#define FXP_MADCTL_MX 0x40
#define FXP_MADCTL_MV 0x20
#define FXP_MADCTL_ML 0x10
#define FXP_MADCTL_BGR 0x08
#define FXP_MADCTL_MH 0x04

/* Init sequences use the kernel's panel-mipi-dbi encoding: command, parameter count,
 * parameters; command 0x00 (NOP) with exactly one parameter is a delay of that many ms. */
#define FXP_SEQ_DELAY(ms) 0x00, 1, (ms)

/* ---- errors ------------------------------------------------------------------------ */
#define FXP_OK 0
#define FXP_EINVAL (-1)     /* bad argument: NULL, out of range, size mismatch */
#define FXP_EIO (-2)        /* the transport failed (its message is kept) */
#define FXP_EFORMAT (-3)    /* unsupported framebuffer format / panel pixel format */
#define FXP_EPARSE (-4)     /* a profile or firmware file could not be read */
#define FXP_ENODEV (-5)     /* no such device, chip or line */
#define FXP_EBUSY (-6)      /* line or device held by someone else */
#define FXP_EPERM (-7)      /* permission denied */
#define FXP_ETIMEDOUT (-8)  /* an awaited edge (TE) did not come */

/* ---- transport --------------------------------------------------------------------- */
typedef enum fxp_line {
    FXP_LINE_DC = 0,        /* the transport drives it itself in command()/data() */
    FXP_LINE_RESET = 1,     /* active = held in reset (the pin low on every controller) */
    FXP_LINE_BACKLIGHT = 2, /* active = lit */
    FXP_LINE_POWER = 3      /* active = panel supply on */
} fxp_line;

#define FXP_DATA_PIXELS 1u  /* send at the pixel clock (otherwise the command clock) */
#define FXP_DATA_WORDS16 2u /* the buffer holds host-order 16-bit words, each sent MSB first */

#define FXP_CAN_WORDS16 1u  /* transport caps: accepts FXP_DATA_WORDS16 */
#define FXP_CAN_TE 2u       /* transport caps: wait_te waits for a wired TE line */

typedef struct fxp_transport {
    void *user;
    /* One command byte with DC low, at the command clock. */
    int (*command)(void *user, uint8_t cmd);
    /* n data bytes with DC high; flags FXP_DATA_*.  The transport splits them into
     * transfers as its bus needs (spidev's bufsiz); n may be any size. */
    int (*data)(void *user, const void *bytes, size_t n, unsigned flags);
    /* Drives a line; returns FXP_ENODEV when the line is not wired. */
    int (*line)(void *user, fxp_line line, int active);
    void (*delay_us)(void *user, uint32_t us);
    const char *(*error)(void *user);   /* last failure, or NULL */
    uint32_t wired;                     /* bit (1 << fxp_line) per wired line */
    uint32_t caps;                      /* FXP_CAN_* */
    /* Optional members (NULL: not supported).  The display calls set_mode with the
     * panel's SPI mode when it opens; wait_te blocks until the next rising edge of the
     * TE line (0, or FXP_ETIMEDOUT); backlight_level sets a PWM duty in 1/1000;
     * data_start starts n pixel bytes (flags as data) and returns at once (DMA): the
     * bytes must stay untouched until data_wait returns, and the display calls
     * data_wait before any other call that uses the bus. */
    int (*set_mode)(void *user, unsigned mode);
    int (*wait_te)(void *user, uint32_t timeout_us);
    int (*backlight_level)(void *user, uint32_t permille);
    int (*data_start)(void *user, const void *bytes, size_t n, unsigned flags);
    int (*data_wait)(void *user);
} fxp_transport;

/* ---- panel profiles ---------------------------------------------------------------- */
typedef enum fxp_pixfmt {
    FXP_PIX_RGB565 = 16,    /* COLMOD 0x55, 2 bytes a pixel */
    FXP_PIX_RGB666 = 18     /* COLMOD 0x66, 3 bytes a pixel (top 6 bits of each byte) */
} fxp_pixfmt;

typedef struct fxp_panel {
    const char *name;
    uint16_t width, height;         /* the glass at rotation 0 */
    uint16_t xoff[4], yoff[4];      /* added to the window per rotation */
    uint8_t madctl[4];              /* MADCTL per rotation, without the BGR bit */
    uint8_t bgr;                    /* set MADCTL's BGR bit */
    uint8_t invert;                 /* send INVON (IPS panels) instead of INVOFF */
    uint8_t pixfmt;                 /* fxp_pixfmt */
    uint8_t spi_mode;               /* 0 or 3 */
    uint32_t cmd_hz;                /* command clock: init, windows (<= 10 MHz for most) */
    uint32_t pixel_hz;              /* default pixel clock */
    uint16_t reset_low_us;          /* RESET pulse */
    uint16_t reset_wait_ms;         /* after RESET (or SWRESET without a RESET line) */
    uint16_t power_wait_ms;         /* after the supply is switched on */
    const uint8_t *init;            /* init sequence (see FXP_SEQ_DELAY), may be NULL */
    uint16_t init_len;
    uint8_t flags;                  /* FXP_PANEL_* */
} fxp_panel;

/* fxp_panel.flags.  SEQ_COMPLETE: the init sequence is the whole power-up (a
 * panel-mipi-dbi firmware file): after the reset the display runs it as the kernel does
 * and sends nothing of its own (no COLMOD, MADCTL, INVON/INVOFF, SLPOUT, NORON, DISPON),
 * except a MADCTL when MADCTL_SET is also set (the profile has a `madctl` line) or the
 * rotation is not 0. */
#define FXP_PANEL_SEQ_COMPLETE 1u
#define FXP_PANEL_MADCTL_SET 2u

/* The built-in profiles: "ili9341", "st7789-240x240", "st7789-240x320",
 * "st7789-135x240", "st7789-170x320", "st7735r", "ili9488". */
extern const fxp_panel *const fxp_panels[];
extern const unsigned fxp_panel_count;
const fxp_panel *fxp_panel_find(const char *name);

/* Profiles without code: a text file of `key value` lines (docs/port.md lists the
 * keys), optionally starting from a built-in profile (`base ili9341`) and taking its init
 * sequence from a panel-mipi-dbi firmware file (`firmware path`).  The result and the
 * bytes it points to live in *store. */
#define FXP_INIT_MAX 1024
typedef struct fxp_panel_store {
    fxp_panel panel;
    char name[64];
    uint8_t init[FXP_INIT_MAX];
} fxp_panel_store;
int fxp_panel_parse(fxp_panel_store *store, const char *text, size_t len, char *err,
                    size_t errlen);
int fxp_panel_load(fxp_panel_store *store, const char *path, char *err, size_t errlen);

/* The kernel's panel-mipi-dbi firmware format: "MIPI DBI" + 7 NUL bytes, version 1,
 * then the init sequence.  Checks every entry; copies the sequence into out (at most
 * cap bytes) and sets *len.  A second file may be written with fxp_mipi_dbi_write. */
int fxp_mipi_dbi_parse(const uint8_t *file, size_t size, uint8_t *out, size_t cap,
                       size_t *len, char *err, size_t errlen);
int fxp_mipi_dbi_write(const char *path, const uint8_t *seq, size_t len);
/* The complete power-up of a profile as panel-mipi-dbi runs a firmware file (after its
 * own RESET and SWRESET): the init registers, COLMOD, MADCTL for rotation 0, INVON or
 * INVOFF, SLPOUT and 120 ms, NORON, DISPON.  A profile that already is a complete
 * sequence is copied.  0, or FXP_EINVAL when cap is too small. */
int fxp_panel_firmware(const fxp_panel *p, uint8_t *out, size_t cap, size_t *len);

/* Offsets that put the glass at (x0, y0)..(x0+width, y0+height) of a gram_w x gram_h
 * controller memory (as MADCTL 0 addresses it) for each rotation's MADCTL. */
void fxp_panel_derive_offsets(fxp_panel *p, uint16_t gram_w, uint16_t gram_h, uint16_t x0,
                              uint16_t y0);

/* ---- cost model and damage --------------------------------------------------------- */
typedef struct fxp_cost {
    uint32_t pixel_hz, cmd_hz;
    uint32_t txn_ns;            /* fixed cost of one transfer (CS, DC, syscall), ns */
    uint32_t max_transfer;      /* bytes per transfer (spidev bufsiz) */
    uint8_t bytes_per_pixel;
} fxp_cost;

/* Estimated time to send a w x h window (window commands + pixels), in ns. */
uint64_t fxp_cost_window_ns(const fxp_cost *c, uint32_t w, uint32_t h);

#define FXP_MAX_RECTS 32
typedef struct fxp_damage {
    uint16_t count;
    fx_rect rect[FXP_MAX_RECTS];    /* framebuffer (memory) coordinates */
} fxp_damage;

void fxp_damage_clear(fxp_damage *d);
/* Adds a rectangle (clipped to 0..fb_w, 0..fb_h by the flush); when the list is full
 * the two rectangles whose bounding box costs least extra are merged. */
void fxp_damage_add(fxp_damage *d, const fx_rect *r, const fxp_cost *c);
/* Adds the rows spans where cur and prev differ inside `within` (NULL: everything):
 * spans closer than a window's cost are joined, rows are stacked into rectangles while
 * that is cheaper than separate windows.  Both buffers: same size and format. */
int fxp_damage_diff(fxp_damage *d, const fx_buffer *cur, const fx_buffer *prev,
                    const fx_rect *within, const fxp_cost *c);
/* Rewrites d into the cheapest set the greedy merge finds; a single full-frame window
 * when that costs no more.  Returns the estimated ns. */
uint64_t fxp_damage_plan(fxp_damage *d, const fxp_cost *c, uint16_t fb_w, uint16_t fb_h);

/* ---- display ----------------------------------------------------------------------- */
typedef struct fxp_stats {
    uint64_t cmd_bytes;         /* command bytes (DC low) */
    uint64_t param_bytes;       /* data bytes at the command clock */
    uint64_t pixel_bytes;       /* data bytes at the pixel clock */
    uint64_t commands;
    uint64_t data_writes;       /* data() calls */
    uint64_t windows;           /* RAMWR windows sent */
    uint64_t flushes;
    uint64_t full_flushes;
    uint64_t te_waits;          /* flushes that waited for a TE edge */
    uint64_t bands;             /* bands sent (fxp_flush_band) */
} fxp_stats;

#ifndef FXP_SCRATCH_BYTES
#define FXP_SCRATCH_BYTES 4096  /* conversion buffer: one transfer of converted pixels */
#endif

typedef struct fxp_display {
    const fxp_panel *panel;
    fxp_transport *bus;
    uint8_t rotation;
    uint16_t width, height;     /* framebuffer size at this rotation */
    uint16_t xoff, yoff;
    uint8_t madctl;
    uint8_t on;                 /* opened */
    uint8_t te;                 /* TEON sent: flushes wait for the TE edge (fxp_display_te) */
    uint8_t pending;            /* a data_start transfer may still be running */
    uint32_t te_timeout_us;
    uint32_t te_offset_us;      /* start this long after the TE edge (fxp_display_te) */
    int32_t win[4];             /* last CASET / RASET values sent, -1: unknown */
    fxp_cost cost;
    fxp_stats stats;
    char msg[256];
    uint8_t scratch[FXP_SCRATCH_BYTES];
} fxp_display;

/* Power, reset (RESET line, or SWRESET when it is not wired), the init sequence, COLMOD,
 * MADCTL for the rotation, inversion, sleep out and display on.  The cost model starts
 * from the panel's clocks; set d->cost (or fxp_display_set_clocks) to match the bus. */
int fxp_display_open(fxp_display *d, const fxp_panel *panel, fxp_transport *bus,
                     unsigned rotation);
int fxp_display_set_rotation(fxp_display *d, unsigned rotation);
void fxp_display_set_clocks(fxp_display *d, uint32_t cmd_hz, uint32_t pixel_hz,
                            uint32_t max_transfer, uint32_t txn_ns);
int fxp_display_backlight(fxp_display *d, int on);
/* Brightness in 1/1000 through the transport's PWM (backlight_level); without one, any
 * level above 0 is on.  0 is off. */
int fxp_display_brightness(fxp_display *d, uint32_t permille);
/* Tearing effect: on sends TEON (V-blank only) and makes every flush wait for the TE
 * line's rising edge first (timeout_us, 0: 50 ms), then offset_us more; FXP_ENODEV when
 * the transport has no TE line (caps FXP_CAN_TE).  Off sends TEOFF.
 * offset 0 suits a bus that writes a row faster than the panel scans one: the write
 * starts at the top in V-blank and stays ahead of the scan.  A slower bus must start
 * behind the scan instead (after V-blank and the first rows, about 1 ms at 60 Hz) and
 * finish before the next refresh reaches it; slower than one refresh, nothing helps. */
int fxp_display_te(fxp_display *d, int on, uint32_t offset_us, uint32_t timeout_us);
int fxp_display_sleep(fxp_display *d, int sleep);   /* SLPIN / SLPOUT with their waits */
int fxp_display_close(fxp_display *d);              /* display off, sleep in, backlight off */
const char *fxp_display_error(const fxp_display *d);

/* Sends a framebuffer (d->width x d->height, any colour format) whole. */
int fxp_flush_full(fxp_display *d, const fx_buffer *fb);
/* Sends one rectangle of it (clipped; empty: nothing). */
int fxp_flush_rect(fxp_display *d, const fx_buffer *fb, const fx_rect *r);
/* Plans (fxp_damage_plan) and sends the damage; falls back to a whole frame when cheaper. */
int fxp_flush_damage(fxp_display *d, const fx_buffer *fb, const fxp_damage *damage);
/* The common case: the context's dirty box since the last flush, then fx_dirty_reset. */
int fxp_flush_dirty(fxp_display *d, fx_context *ctx, const fx_buffer *fb);
/* Band streaming: `band` is d->width wide and holds frame rows first_row ..
 * first_row + rows - 1 in its rows 0 .. rows - 1 (what fx_frame_end hands its callback).
 * Sends them as one window.  With a transport that has data_start (DMA), the pixels of an
 * RGB565_BE band whose rows are contiguous go out in the background: the band memory
 * must not change until the next bus call returns (fxp_display_wait). */
int fxp_flush_band(fxp_display *d, const fx_buffer *band, uint16_t first_row, uint16_t rows);
/* Waits for a background transfer (data_wait); 0 when none is running. */
int fxp_display_wait(fxp_display *d);

/* Double-buffered band memory for fx_frame_end: two band buffers of width x band_rows;
 * band n renders into one while band n-1 is on the bus from the other.  Attach
 * fxp_bands_first(s) as FX_COLOR_BACK before fx_frame_begin and pass fxp_bands_done as
 * the band callback with s as its user pointer; after fx_frame_end, fxp_bands_finish
 * waits for the last band.  The context must not move while a frame is replayed. */
typedef struct fxp_bands {
    fxp_display *d;
    fx_context *ctx;
    fx_buffer buf[2];
    uint8_t cur;                /* the buffer being rendered into */
    int status;                 /* first failure, or 0 */
    uint32_t sent;              /* bands sent */
} fxp_bands;
int fxp_bands_init(fxp_bands *s, fxp_display *d, fx_context *ctx, fx_format f,
                   uint16_t band_rows, void *mem0, void *mem1, uint32_t bytes_each);
const fx_buffer *fxp_bands_first(fxp_bands *s);
int fxp_bands_done(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows);
int fxp_bands_finish(fxp_bands *s);

/* ---- the bare-metal transport (port/bare.c: freestanding, no libc) ----------------- */
/* Filled in by the firmware for its SPI block.  write sends n bytes at hz with CS held
 * (blocking); set_dc drives DC (1: data); delay_us waits.  Optional: set_line for RESET /
 * backlight / power (bit (1 << fxp_line) in lines); dma_start starts n bytes and returns,
 * its end reported by calling fxp_bare_dma_done from the DMA interrupt (transfers longer
 * than max_dma, when set, are chained there); idle is called while waiting for it (WFI);
 * wait_te waits for the TE edge (0 or FXP_ETIMEDOUT). */
typedef struct fxp_bare_ops {
    void *user;
    int (*write)(void *user, const uint8_t *bytes, size_t n, uint32_t hz);
    void (*set_dc)(void *user, int data);
    void (*delay_us)(void *user, uint32_t us);
    int (*set_line)(void *user, fxp_line line, int active);
    uint32_t lines;
    int (*dma_start)(void *user, const uint8_t *bytes, size_t n, uint32_t hz);
    void (*idle)(void *user);
    int (*wait_te)(void *user, uint32_t timeout_us);
    uint32_t cmd_hz, pixel_hz;
    size_t max_dma;
} fxp_bare_ops;

typedef struct fxp_bare {
    fxp_transport t;
    fxp_bare_ops ops;
    int dc;
    volatile int busy;          /* a DMA transfer is running */
    int failed;
    const uint8_t *next;        /* the rest of a chained transfer */
    size_t left;
    uint32_t hz;
} fxp_bare;

fxp_transport *fxp_bare_init(fxp_bare *b, const fxp_bare_ops *ops);
void fxp_bare_dma_done(fxp_bare *b);

/* ---- optional flush thread with double buffering (port/async.c, POSIX threads) ---- */
typedef struct fxp_async fxp_async;     /* opaque; fxp_async_bytes() tells its size */
size_t fxp_async_bytes(void);
/* Starts the thread that sends frames of d; `memory` holds fxp_async_bytes() bytes. */
int fxp_async_start(fxp_async **out, void *memory, fxp_display *d);
/* Waits until the previous frame is on the glass, then hands this one over and returns
 * at once: render the next frame into the other buffer meanwhile.  The buffer must not
 * change until the next submit or wait returns.  damage NULL: whole frame. */
int fxp_async_submit(fxp_async *a, const fx_buffer *fb, const fxp_damage *damage);
int fxp_async_wait(fxp_async *a);       /* waits until idle; returns the thread's status */
void fxp_async_stop(fxp_async *a);
/* Copies rectangle r from src to dst (same size and format): brings the buffer that is
 * about to be drawn into up to date with the one just sent (partial double buffering). */
void fxp_copy_rect(const fx_buffer *dst, const fx_buffer *src, const fx_rect *r);

/* ---- the bus-level panel emulator (port/emu.c) ------------------------------------- */
typedef struct fxp_emu_model {
    const char *name;
    uint16_t gram_w, gram_h;        /* controller memory, as MADCTL 0 addresses it */
    uint16_t glass_x, glass_y;      /* where the glass sits in it */
    uint16_t glass_w, glass_h;
    uint8_t mirror_x, mirror_y;     /* the module's mounting: gram x/y runs right/left */
    uint8_t bgr_filter;             /* the glass has a BGR colour filter */
    uint8_t normally_inverted;      /* IPS: colours show inverted unless INVON */
    uint8_t formats;                /* bit 0: 16-bit over SPI, bit 1: 18-bit */
    uint8_t reset_colmod;           /* COLMOD after reset */
    uint32_t reset_pulse_ns;        /* shortest RESET pulse taken */
    uint32_t ready_ns;              /* reset / SWRESET / SLPOUT / SLPIN -> next command */
    uint32_t sleep_ns;              /* reset / SWRESET / SLPIN -> SLPOUT, SLPOUT -> SLPIN */
    uint32_t max_cmd_hz;            /* 0: unchecked */
    uint32_t max_pixel_hz;          /* 0: unchecked */
    /* Vendor registers whose parameter count the datasheet fixes: pairs (command, count),
     * ended by a 0 command; a different count is a violation.  NULL: none checked. */
    const uint8_t *vendor_params;
    uint8_t no_cs;                  /* the module has no CS pin: SPI mode 3 only */
    uint32_t frame_ns;              /* refresh period (TE edge to TE edge) */
    uint16_t vblank_lines;          /* lines of V-blank after the TE edge */
} fxp_emu_model;

/* Controller + module models keyed by the same names as the profiles. */
const fxp_emu_model *fxp_emu_model_find(const char *name);

typedef struct fxp_bus_stats {
    uint64_t cmd_bytes, param_bytes, pixel_bytes;
    uint64_t transfers;             /* chip-select assertions */
    uint64_t bus_ns;                /* clocking time on the wire */
    uint64_t busy_ns;               /* bus_ns + per-transfer overhead */
} fxp_bus_stats;

typedef struct fxp_emu fxp_emu;     /* opaque, allocated by fxp_emu_new (libc) */

fxp_emu *fxp_emu_new(const fxp_emu_model *m);
/* Without an allocator (FXP_FREESTANDING builds): the emulator in caller memory of
 * fxp_emu_bytes(m) bytes, 8-byte aligned. */
size_t fxp_emu_bytes(const fxp_emu_model *m);
fxp_emu *fxp_emu_new_in(const fxp_emu_model *m, void *memory, size_t bytes);
void fxp_emu_free(fxp_emu *e);
/* The transport that feeds this emulator, clocked at cmd_hz / pixel_hz; max_transfer
 * splits data the way spidev would (0: 4096); txn_ns is charged per transfer. */
fxp_transport *fxp_emu_transport(fxp_emu *e, uint32_t cmd_hz, uint32_t pixel_hz,
                                 uint32_t max_transfer, uint32_t txn_ns);
/* Violations seen (timing, protocol, out-of-range windows); the first one's text. */
unsigned fxp_emu_errors(const fxp_emu *e);
const char *fxp_emu_first_error(const fxp_emu *e);
void fxp_emu_clear_errors(fxp_emu *e);
uint64_t fxp_emu_now_ns(const fxp_emu *e);
void fxp_emu_advance(fxp_emu *e, uint64_t ns);
const fxp_bus_stats *fxp_emu_stats(const fxp_emu *e);
void fxp_emu_reset_stats(fxp_emu *e);
/* Controller memory, 18 bits a pixel (r6 << 12 | g6 << 6 | b6) as MADCTL 0 addresses it;
 * bit 31 set: never written since power-up. */
uint32_t fxp_emu_gram(const fxp_emu *e, uint16_t x, uint16_t y);
/* What the glass shows, glass_w x glass_h RGBA8888 (black while asleep / display off),
 * after mounting, inversion and the colour filter. */
void fxp_emu_glass(const fxp_emu *e, uint8_t *rgba);
void fxp_emu_glass_size(const fxp_emu *e, uint16_t *w, uint16_t *h);
uint8_t fxp_emu_backlight(const fxp_emu *e);
uint16_t fxp_emu_brightness(const fxp_emu *e);   /* PWM duty in 1/1000 (backlight_level) */
/* Tearing: memory writes that ran from RAMWR to their end were checked against the
 * refresh scan (a scan line every frame_ns / (gram_h + vblank_lines) after V-blank,
 * memory row 0 first): a write is torn when the scan showed part of it in one refresh and
 * the rest in a later one.  writes counts the checked ones (at least frame/2 pixels). */
void fxp_emu_tearing(const fxp_emu *e, uint32_t *writes, uint32_t *torn);
/* Decoder state for tests: MADCTL, COLMOD, inversion, sleeping, display on. */
typedef struct fxp_emu_state {
    uint8_t madctl, colmod, inverted, sleeping, display_on, in_reset;
    uint16_t sc, ec, sp, ep;
    uint32_t commands;              /* commands decoded since power-up */
    uint32_t vendor_commands;       /* commands not in the DCS set (accepted as-is) */
    uint8_t gamma;                  /* bit 0: positive gamma (E0) set, bit 1: negative (E1) */
    uint8_t te_on;                  /* TEON received */
    uint8_t spi_mode;               /* mode the transport clocks in */
} fxp_emu_state;
void fxp_emu_get_state(const fxp_emu *e, fxp_emu_state *s);
/* Writes the glass as PNG (port/emu_png.cpp, OpenImageIO); 0 on success. */
int fxp_emu_write_png(const fxp_emu *e, const char *path);

/* ---- the Linux transport (port/linux.c: spidev + libgpiod v1 or v2) ----------------- */
/* A GPIO line: a line name (searched on every chip: "GPIO25" on a Raspberry Pi, whatever
 * gpioinfo shows), or a chip ("gpiochip0", "/dev/gpiochip0", "0", or its label such as
 * "pinctrl-rp1", with libgpiod v1 and v2 alike) and an offset.  Names and labels do not
 * depend on the order chips were probed in (Pi 5 kernels number them differently).
 * Neither name nor chip set: the line is not wired, so a zeroed config wires nothing. */
typedef struct fxp_gpio {
    const char *chip;
    int offset;
    const char *name;
    uint8_t active_low;         /* RESET is active low by itself; this inverts further */
} fxp_gpio;

typedef struct fxp_linux_config {
    const char *spidev;         /* "/dev/spidev0.0" */
    uint8_t mode;               /* SPI mode 0 or 3 until the display sets the panel's */
    uint8_t bits_per_word;      /* pixel transfers: 8 (default) or 16; a controller that
                                 * takes 8-bit words only (spi-bcm2835) gets 8-bit words
                                 * with the pixels byte-swapped, as the kernel's mipi_dbi */
    uint8_t no_cs;              /* SPI_NO_CS (panels with CS tied low) */
    uint32_t cmd_hz, pixel_hz;
    uint32_t bufsiz;            /* 0: /sys/module/spidev/parameters/bufsiz, else 4096 */
    fxp_gpio dc, reset, backlight, power;
    fxp_gpio te;                /* optional TE input: rising edges through edge events */
    const char *consumer;       /* label shown by gpioinfo; NULL: "fixel" */
    /* The SPI controller's input clock in Hz, to know the real SCK: spi-bcm2835 divides
     * it by an even number (62.5 MHz asked of a 400 MHz core gives 50 MHz).  0: read from
     * debugfs when possible (clk/vpu/clk_rate), else unknown. */
    uint32_t controller_hz;
    /* PWM backlight through /sys/class/pwm: "pwmchip0:0" (chip and channel), the period
     * in ns (0: 1000000, 1 kHz).  Replaces the backlight line for brightness. */
    const char *pwm;
    uint32_t pwm_period_ns;
} fxp_linux_config;

typedef struct fxp_linux fxp_linux;  /* opaque, allocated by fxp_linux_open */

/* The syscalls the transport makes, replaceable for tests (NULL members: the real ones). */
typedef struct fxp_linux_sys {
    int (*ioctl)(void *user, int fd, unsigned long request, void *arg);
    void *user;
    const char *sysfs;          /* where /sys is (NULL: "/sys"), for tests */
} fxp_linux_sys;

/* Opens spidev (mode, word size, speed read back), reads bufsiz and requests the lines,
 * keeping every request for the life of the transport.  On failure returns NULL and
 * puts a message naming the device or line and the cause in err. */
fxp_linux *fxp_linux_open(const fxp_linux_config *cfg, char *err, size_t errlen);
fxp_linux *fxp_linux_open_sys(const fxp_linux_config *cfg, const fxp_linux_sys *sys,
                              int spi_fd, char *err, size_t errlen);
fxp_transport *fxp_linux_transport(fxp_linux *l);
uint32_t fxp_linux_bufsiz(const fxp_linux *l);
/* What the bus really gives.  info->controller names the SPI controller driver when
 * sysfs tells ("spi-bcm2835"); cmd_hz / pixel_hz are the clocks on the wire (the
 * requested ones when the controller's divider is not known, then exact = 0);
 * bits_per_word is what pixels go as (8 after a 16-bit refusal). */
typedef struct fxp_linux_info {
    char controller[64];
    uint32_t controller_hz;
    uint32_t cmd_hz, pixel_hz;
    uint32_t requested_cmd_hz, requested_pixel_hz;
    uint8_t exact;
    uint8_t bits_per_word;
    uint8_t words16_refused;
    /* measured: pixel transfers of 256 bytes or more, their bytes and the time their ioctls
     * took (bytes * 8e9 / ns is the rate the bus really moves, gaps included) */
    uint64_t measured_bytes, measured_ns;
} fxp_linux_info;
void fxp_linux_get_info(const fxp_linux *l, fxp_linux_info *info);
/* The SCK spi-bcm2835 makes of `hz` from a controller clock: clk / cdiv, cdiv the even
 * divider at least clk / hz (2 at most speed). */
uint32_t fxp_bcm2835_spi_hz(uint32_t controller_hz, uint32_t hz);
const char *fxp_linux_gpiod_api(void);  /* "libgpiod v1" / "libgpiod v2" */
void fxp_linux_close(fxp_linux *l);

#ifdef __cplusplus
}
#endif

#endif /* FIXEL_PORT_H */
