/* A panel on a transport: power-up and reset, rotation, whole-frame and dirty-region
 * flushes with the cost model, bus accounting. */
#include <stdarg.h>
#include <string.h>

#include "fixel_port.h"

/* FXP_FREESTANDING 1 (bare-metal builds without a C library): messages keep their
 * format text without the values; nothing else changes. */
#ifndef FXP_FREESTANDING
#define FXP_FREESTANDING 0
#endif
#if !FXP_FREESTANDING
#include <stdio.h>
#endif

static int fail(fxp_display *d, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
#if FXP_FREESTANDING
    {
        size_t i;
        for (i = 0; fmt[i] && i + 1 < sizeof d->msg; i++) d->msg[i] = fmt[i];
        d->msg[i] = 0;
    }
#else
    vsnprintf(d->msg, sizeof d->msg, fmt, ap);
#endif
    va_end(ap);
    return code;
}

static int bus_fail(fxp_display *d, int rc, const char *what)
{
    const char *why = d->bus->error ? d->bus->error(d->bus->user) : NULL;
    return fail(d, rc < 0 ? rc : FXP_EIO, "%s: %s", what, why ? why : "transport error");
}

const char *fxp_display_error(const fxp_display *d)
{
    return d->msg[0] ? d->msg : "no error";
}

/* A background transfer (data_start) must end before DC changes or its memory is
 * reused. */
int fxp_display_wait(fxp_display *d)
{
    int rc = 0;
    if (d == NULL || d->bus == NULL) return FXP_EINVAL;
    if (d->pending && d->bus->data_wait) rc = d->bus->data_wait(d->bus->user);
    d->pending = 0;
    return rc < 0 ? bus_fail(d, rc, "pixels (background transfer)") : 0;
}

static int cmd(fxp_display *d, uint8_t c, const uint8_t *params, size_t n)
{
    int rc = d->pending ? fxp_display_wait(d) : 0;
    if (rc < 0) return rc;
    rc = d->bus->command(d->bus->user, c);
    d->stats.commands++;
    d->stats.cmd_bytes++;
    if (rc < 0) return bus_fail(d, rc, "command");
    if (n) {
        rc = d->bus->data(d->bus->user, params, n, 0);
        d->stats.param_bytes += n;
        d->stats.data_writes++;
        if (rc < 0) return bus_fail(d, rc, "command parameters");
    }
    return 0;
}

static int cmd1(fxp_display *d, uint8_t c, uint8_t p)
{
    return cmd(d, c, &p, 1);
}

static void delay_ms(fxp_display *d, uint32_t ms)
{
    if (ms) d->bus->delay_us(d->bus->user, ms * 1000u);
}

static int wired(const fxp_display *d, fxp_line l)
{
    return (d->bus->wired >> l) & 1u;
}

static uint8_t bytes_per_pixel(const fxp_panel *p)
{
    return p->pixfmt == FXP_PIX_RGB666 ? 3 : 2;
}

void fxp_display_set_clocks(fxp_display *d, uint32_t cmd_hz, uint32_t pixel_hz,
                            uint32_t max_transfer, uint32_t txn_ns)
{
    d->cost.cmd_hz = cmd_hz ? cmd_hz : pixel_hz;
    d->cost.pixel_hz = pixel_hz;
    d->cost.max_transfer = max_transfer ? max_transfer : 4096;
    d->cost.txn_ns = txn_ns;
}

/* Runs a panel-mipi-dbi encoded sequence.  complete: exactly as the kernel does
 * (panel_mipi_dbi_commands_execute), nothing added; otherwise a missing wait after
 * SWRESET / SLPOUT / SLPIN in a vendor register list is supplied. */
static int run_sequence(fxp_display *d, const uint8_t *s, size_t len, int complete,
                        int *saw_slpout, int *saw_dispon)
{
    size_t i = 0;
    while (i < len) {
        uint8_t c, n;
        int rc;
        if (i + 2 > len) return fail(d, FXP_EPARSE, "init sequence truncated at byte %zu", i);
        c = s[i];
        n = s[i + 1];
        if (i + 2 + n > len)
            return fail(d, FXP_EPARSE, "init sequence: command 0x%02X wants %u bytes, %zu left",
                        c, n, len - i - 2);
        if (c == FXP_CMD_NOP && n == 1) {
            delay_ms(d, s[i + 2]);
        } else {
            rc = cmd(d, c, s + i + 2, n);
            if (rc < 0) return rc;
            if (c == FXP_CMD_SLPOUT) *saw_slpout = 1;
            if (c == FXP_CMD_DISPON) *saw_dispon = 1;
            if (!complete && (c == FXP_CMD_SWRESET || c == FXP_CMD_SLPOUT || c == FXP_CMD_SLPIN)) {
                /* the sequence's own delay should follow; make sure of the datasheet 5 ms */
                if (!(i + 2 + n + 3 <= len && s[i + 2 + n] == 0 && s[i + 3 + n] == 1 &&
                      s[i + 4 + n] >= 5))
                    delay_ms(d, c == FXP_CMD_SLPOUT ? 5 : 120);
            }
        }
        i += 2u + n;
    }
    return 0;
}

static int apply_rotation(fxp_display *d, unsigned rotation, int send_madctl)
{
    const fxp_panel *p = d->panel;
    uint8_t m;
    if (rotation > 3) return fail(d, FXP_EINVAL, "rotation %u: use 0..3 (x 90 degrees)", rotation);
    m = (uint8_t)(p->madctl[rotation] | (p->bgr ? FXP_MADCTL_BGR : 0));
    d->rotation = (uint8_t)rotation;
    d->width = (rotation & 1) ? p->height : p->width;
    d->height = (rotation & 1) ? p->width : p->height;
    d->xoff = p->xoff[rotation];
    d->yoff = p->yoff[rotation];
    d->madctl = m;
    d->win[0] = d->win[1] = d->win[2] = d->win[3] = -1;
    return send_madctl ? cmd1(d, FXP_CMD_MADCTL, m) : 0;
}

int fxp_display_open(fxp_display *d, const fxp_panel *p, fxp_transport *bus,
                     unsigned rotation)
{
    int rc, saw_slpout = 0, saw_dispon = 0;
    if (d == NULL) return FXP_EINVAL;
    memset(d, 0, sizeof *d);
    if (p == NULL || bus == NULL || bus->command == NULL || bus->data == NULL ||
        bus->line == NULL || bus->delay_us == NULL)
        return fail(d, FXP_EINVAL, "fxp_display_open: NULL panel or incomplete transport");
    if (p->width == 0 || p->height == 0 || p->width > FX_MAX_SIZE || p->height > FX_MAX_SIZE)
        return fail(d, FXP_EINVAL, "panel %s: bad size %ux%u", p->name, p->width, p->height);
    if (p->pixfmt != FXP_PIX_RGB565 && p->pixfmt != FXP_PIX_RGB666)
        return fail(d, FXP_EFORMAT, "panel %s: pixel format %u (16 or 18)", p->name, p->pixfmt);
    if (rotation > 3) return fail(d, FXP_EINVAL, "rotation %u: use 0..3", rotation);
    d->panel = p;
    d->bus = bus;
    d->cost.bytes_per_pixel = bytes_per_pixel(p);
    d->te_timeout_us = 50000;
    fxp_display_set_clocks(d, p->cmd_hz, p->pixel_hz, 4096, 0);
    /* the panel's SPI mode (3 for modules without CS): every transport that can set it */
    if (bus->set_mode && (rc = bus->set_mode(bus->user, p->spi_mode)) < 0)
        return bus_fail(d, rc, "SPI mode");

    /* supply, then a hardware reset pulse (or SWRESET), then the datasheet wait */
    if (wired(d, FXP_LINE_BACKLIGHT)) bus->line(bus->user, FXP_LINE_BACKLIGHT, 0);
    if (wired(d, FXP_LINE_POWER)) {
        if ((rc = bus->line(bus->user, FXP_LINE_POWER, 1)) < 0) return bus_fail(d, rc, "power on");
        delay_ms(d, p->power_wait_ms);
    }
    if (wired(d, FXP_LINE_RESET)) {
        if ((rc = bus->line(bus->user, FXP_LINE_RESET, 0)) < 0) return bus_fail(d, rc, "reset");
        bus->delay_us(bus->user, 1000);
        if ((rc = bus->line(bus->user, FXP_LINE_RESET, 1)) < 0) return bus_fail(d, rc, "reset");
        bus->delay_us(bus->user, p->reset_low_us ? p->reset_low_us : 20);
        if ((rc = bus->line(bus->user, FXP_LINE_RESET, 0)) < 0) return bus_fail(d, rc, "reset");
    } else {
        /* no RESET line: the power-on reset may still be running */
        delay_ms(d, 5);
        if ((rc = cmd(d, FXP_CMD_SWRESET, NULL, 0)) < 0) return rc;
    }
    delay_ms(d, p->reset_wait_ms ? p->reset_wait_ms : 120);

    if (p->flags & FXP_PANEL_SEQ_COMPLETE) {
        /* a panel-mipi-dbi firmware: mipi_dbi_poweron_reset_conditional's order (after a
         * RESET pulse and its 120 ms, SWRESET and 5 ms; without a RESET line the SWRESET
         * above and its 120 ms), then the file, then nothing of ours but a MADCTL the
         * user asked for */
        if (wired(d, FXP_LINE_RESET)) {
            if ((rc = cmd(d, FXP_CMD_SWRESET, NULL, 0)) < 0) return rc;
            delay_ms(d, 5);
        }
        if (p->init && p->init_len &&
            (rc = run_sequence(d, p->init, p->init_len, 1, &saw_slpout, &saw_dispon)) < 0)
            return rc;
        if ((rc = apply_rotation(d, rotation, rotation != 0 || (p->flags & FXP_PANEL_MADCTL_SET))) < 0)
            return rc;
        d->on = 1;
        d->msg[0] = 0;
        return 0;
    }
    if (p->init && p->init_len &&
        (rc = run_sequence(d, p->init, p->init_len, 0, &saw_slpout, &saw_dispon)) < 0)
        return rc;
    if ((rc = cmd1(d, FXP_CMD_COLMOD, p->pixfmt == FXP_PIX_RGB666 ? 0x66 : 0x55)) < 0) return rc;
    if ((rc = apply_rotation(d, rotation, 1)) < 0) return rc;
    if ((rc = cmd(d, p->invert ? FXP_CMD_INVON : FXP_CMD_INVOFF, NULL, 0)) < 0) return rc;
    if (!saw_slpout) {
        if ((rc = cmd(d, FXP_CMD_SLPOUT, NULL, 0)) < 0) return rc;
        delay_ms(d, 120);   /* 5 ms before any command; 120 ms before the picture settles */
    }
    if ((rc = cmd(d, FXP_CMD_NORON, NULL, 0)) < 0) return rc;
    if (!saw_dispon && (rc = cmd(d, FXP_CMD_DISPON, NULL, 0)) < 0) return rc;
    d->on = 1;
    d->msg[0] = 0;
    return 0;
}

int fxp_display_set_rotation(fxp_display *d, unsigned rotation)
{
    if (d == NULL || !d->on) return FXP_EINVAL;
    return apply_rotation(d, rotation, 1);
}

int fxp_display_backlight(fxp_display *d, int on)
{
    int rc;
    if (d == NULL || d->bus == NULL) return FXP_EINVAL;
    if (!wired(d, FXP_LINE_BACKLIGHT) && d->bus->backlight_level) {
        rc = d->bus->backlight_level(d->bus->user, on ? 1000u : 0u);   /* PWM only */
        return rc < 0 ? bus_fail(d, rc, "backlight") : 0;
    }
    if (!wired(d, FXP_LINE_BACKLIGHT)) return fail(d, FXP_ENODEV, "backlight: line not wired");
    rc = d->bus->line(d->bus->user, FXP_LINE_BACKLIGHT, on != 0);
    return rc < 0 ? bus_fail(d, rc, "backlight") : 0;
}

int fxp_display_brightness(fxp_display *d, uint32_t permille)
{
    int rc;
    if (d == NULL || d->bus == NULL) return FXP_EINVAL;
    if (permille > 1000) permille = 1000;
    if (d->bus->backlight_level) {
        rc = d->bus->backlight_level(d->bus->user, permille);
        return rc < 0 ? bus_fail(d, rc, "backlight brightness") : 0;
    }
    return fxp_display_backlight(d, permille > 0);
}


int fxp_display_te(fxp_display *d, int on, uint32_t offset_us, uint32_t timeout_us)
{
    int rc;
    if (d == NULL || !d->on) return FXP_EINVAL;
    if (on && (d->bus->wait_te == NULL || !(d->bus->caps & FXP_CAN_TE)))
        return fail(d, FXP_ENODEV, "tearing effect: the transport has no TE line");
    rc = on ? cmd1(d, FXP_CMD_TEON, 0x00) : cmd(d, FXP_CMD_TEOFF, NULL, 0);
    if (rc < 0) return rc;
    d->te = (uint8_t)(on != 0);
    d->te_timeout_us = timeout_us ? timeout_us : 50000;
    d->te_offset_us = offset_us;
    return 0;
}

/* Before a frame's first window: the next TE edge (the controller's V-blank), so the
 * write starts behind the scan. */
static int te_sync(fxp_display *d)
{
    int rc;
    if (!d->te) return 0;
    if ((rc = fxp_display_wait(d)) < 0) return rc;
    rc = d->bus->wait_te(d->bus->user, d->te_timeout_us);
    d->stats.te_waits++;
    if (rc == FXP_ETIMEDOUT)
        return fail(d, rc, "tearing effect: no TE edge within %u us (TEON sent; is TE wired?)",
                    d->te_timeout_us);
    if (rc < 0) return bus_fail(d, rc, "TE wait");
    if (d->te_offset_us) d->bus->delay_us(d->bus->user, d->te_offset_us);
    return 0;
}

int fxp_display_sleep(fxp_display *d, int sleep)
{
    int rc;
    if (d == NULL || !d->on) return FXP_EINVAL;
    rc = cmd(d, sleep ? FXP_CMD_SLPIN : FXP_CMD_SLPOUT, NULL, 0);
    /* SLPIN -> SLPOUT and SLPOUT -> SLPIN both need 120 ms; waiting here keeps every
     * later call legal */
    delay_ms(d, 120);
    return rc;
}

int fxp_display_close(fxp_display *d)
{
    int rc;
    if (d == NULL || !d->on) return FXP_EINVAL;
    if (wired(d, FXP_LINE_BACKLIGHT)) d->bus->line(d->bus->user, FXP_LINE_BACKLIGHT, 0);
    else if (d->bus->backlight_level) d->bus->backlight_level(d->bus->user, 0);
    if ((rc = cmd(d, FXP_CMD_DISPOFF, NULL, 0)) < 0) return rc;
    rc = fxp_display_sleep(d, 1);
    d->on = 0;
    return rc;
}

/* ---- cost model ------------------------------------------------------------------- */
static uint64_t bits_ns(uint64_t bytes, uint32_t hz)
{
    return hz ? (bytes * 8u * 1000000000u + hz - 1) / hz : 0;
}

/* CASET + 4, RASET + 4, RAMWR: 3 command transfers, 2 parameter transfers. */
#define WINDOW_CMD_BYTES 3u
#define WINDOW_PARAM_BYTES 8u

uint64_t fxp_cost_window_ns(const fxp_cost *c, uint32_t w, uint32_t h)
{
    uint64_t px;
    /* a window is at most 65535 on a side (CASET/RASET are 16-bit): larger rectangles,
     * unclipped yet, cost as much as that, and the product stays far from 2^64 */
    if (w > 65535u) w = 65535u;
    if (h > 65535u) h = 65535u;
    px = (uint64_t)w * h * c->bytes_per_pixel;
    uint32_t mt = c->max_transfer ? c->max_transfer : 4096;
    uint64_t transfers = 5u + (px + mt - 1) / mt;
    return bits_ns(WINDOW_CMD_BYTES + WINDOW_PARAM_BYTES, c->cmd_hz ? c->cmd_hz : c->pixel_hz) +
           bits_ns(px, c->pixel_hz) + transfers * c->txn_ns;
}

static uint64_t rect_cost(const fxp_cost *c, const fx_rect *r)
{
    return fxp_cost_window_ns(c, (uint32_t)r->w, (uint32_t)r->h);
}

/* Rectangle arithmetic in 64 bits: x + w of any two int32 values cannot overflow there,
 * and a box wider than INT32_MAX is held at INT32_MAX (it is clipped to the frame
 * before anything is sent). */
static int32_t sat32(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (int32_t)v;
}

static fx_rect bbox(const fx_rect *a, const fx_rect *b)
{
    fx_rect r;
    int64_t ax1 = (int64_t)a->x + a->w, bx1 = (int64_t)b->x + b->w;
    int64_t ay1 = (int64_t)a->y + a->h, by1 = (int64_t)b->y + b->h;
    int64_t x0 = a->x < b->x ? a->x : b->x, y0 = a->y < b->y ? a->y : b->y;
    r.x = (int32_t)x0;
    r.y = (int32_t)y0;
    r.w = sat32((ax1 > bx1 ? ax1 : bx1) - x0);
    r.h = sat32((ay1 > by1 ? ay1 : by1) - y0);
    return r;
}

void fxp_damage_clear(fxp_damage *d)
{
    d->count = 0;
}

/* The pair whose bounding box saves the most (or costs the least extra). */
static int64_t best_pair(const fxp_damage *d, const fxp_cost *c, int *bi, int *bj)
{
    int i, j;
    int64_t best = INT64_MIN;
    *bi = *bj = -1;
    for (i = 0; i < d->count; i++)
        for (j = i + 1; j < d->count; j++) {
            fx_rect m = bbox(&d->rect[i], &d->rect[j]);
            int64_t save = (int64_t)(rect_cost(c, &d->rect[i]) + rect_cost(c, &d->rect[j])) -
                           (int64_t)rect_cost(c, &m);
            if (save > best) {
                best = save;
                *bi = i;
                *bj = j;
            }
        }
    return best;
}

static void merge_pair(fxp_damage *d, int i, int j)
{
    d->rect[i] = bbox(&d->rect[i], &d->rect[j]);
    d->rect[j] = d->rect[--d->count];
}

void fxp_damage_add(fxp_damage *d, const fx_rect *r, const fxp_cost *c)
{
    if (r == NULL || r->w <= 0 || r->h <= 0) return;
    if (d->count == FXP_MAX_RECTS) {
        int i, j;
        best_pair(d, c, &i, &j);
        merge_pair(d, i, j);
    }
    d->rect[d->count++] = *r;
}

static int clip(fx_rect *r, uint16_t w, uint16_t h)
{
    int64_t x0 = r->x < 0 ? 0 : r->x, y0 = r->y < 0 ? 0 : r->y;
    int64_t x1 = (int64_t)r->x + r->w, y1 = (int64_t)r->y + r->h;
    if (x1 > w) x1 = w;
    if (y1 > h) y1 = h;
    if (x1 <= x0 || y1 <= y0) return 0;
    r->x = (int32_t)x0;
    r->y = (int32_t)y0;
    r->w = (int32_t)(x1 - x0);
    r->h = (int32_t)(y1 - y0);
    return 1;
}

uint64_t fxp_damage_plan(fxp_damage *d, const fxp_cost *c, uint16_t fb_w, uint16_t fb_h)
{
    int i, j, n = 0;
    uint64_t total = 0, full;
    for (i = 0; i < d->count; i++) {
        fx_rect r = d->rect[i];
        if (clip(&r, fb_w, fb_h)) d->rect[n++] = r;
    }
    d->count = (uint16_t)n;
    while (d->count > 1 && best_pair(d, c, &i, &j) >= 0) merge_pair(d, i, j);
    for (i = 0; i < d->count; i++) total += rect_cost(c, &d->rect[i]);
    full = fxp_cost_window_ns(c, fb_w, fb_h);
    if (d->count > 1 && full <= total) {
        d->count = 1;
        d->rect[0].x = d->rect[0].y = 0;
        d->rect[0].w = fb_w;
        d->rect[0].h = fb_h;
        total = full;
    }
    return total;
}

static uint32_t format_bpp(fx_format f)
{
    switch (f) {
    case FX_RGB565:
    case FX_RGB565_BE: return 2;
    case FX_RGBA8888:
    case FX_XRGB8888: return 4;
    default: return 0;
    }
}

int fxp_damage_diff(fxp_damage *d, const fx_buffer *cur, const fx_buffer *prev,
                    const fx_rect *within, const fxp_cost *c)
{
    fx_rect area;
    uint32_t bpp;
    int32_t y;
    /* a gap narrower than a window's fixed cost is cheaper to send than to skip */
    uint64_t fixed = fxp_cost_window_ns(c, 0, 0);
    uint64_t px_ns = fxp_cost_window_ns(c, 1, 1) - fixed;
    int32_t join_gap = px_ns ? (int32_t)(fixed / px_ns) : 0;
    if (cur == NULL || prev == NULL || cur->width != prev->width ||
        cur->height != prev->height || cur->format != prev->format)
        return FXP_EINVAL;
    bpp = format_bpp((fx_format)cur->format);
    if (bpp == 0) return FXP_EFORMAT;
    if (within) {
        area = *within;
    } else {
        area.x = area.y = 0;
        area.w = cur->width;
        area.h = cur->height;
    }
    if (!clip(&area, cur->width, cur->height)) return 0;
    for (y = area.y; y < area.y + area.h; y++) {
        const uint8_t *a = (const uint8_t *)cur->data + (size_t)y * cur->stride;
        const uint8_t *b = (const uint8_t *)prev->data + (size_t)y * prev->stride;
        int32_t x = area.x, end = area.x + area.w;
        if (memcmp(a + (size_t)x * bpp, b + (size_t)x * bpp, (size_t)area.w * bpp) == 0)
            continue;
        while (x < end) {
            int32_t s, e, gap;
            while (x < end && memcmp(a + (size_t)x * bpp, b + (size_t)x * bpp, bpp) == 0) x++;
            if (x == end) break;
            s = x;
            e = x + 1;   /* exclusive end of the changed run, joined over small gaps */
            for (x = e; x < end; x++) {
                if (memcmp(a + (size_t)x * bpp, b + (size_t)x * bpp, bpp) != 0) {
                    e = x + 1;
                    continue;
                }
                gap = x - e + 1;
                if (gap > join_gap) break;
            }
            {
                fx_rect span;
                int i, best = -1;
                int64_t best_save = -1;
                span.x = s;
                span.y = y;
                span.w = e - s;
                span.h = 1;
                /* stack onto a rectangle that ended on the previous row when that saves */
                for (i = 0; i < d->count; i++) {
                    fx_rect *r = &d->rect[i];
                    if (r->y + r->h == y) {
                        fx_rect m = bbox(r, &span);
                        int64_t save = (int64_t)(rect_cost(c, r) + rect_cost(c, &span)) -
                                       (int64_t)rect_cost(c, &m);
                        if (save > best_save) {
                            best_save = save;
                            best = i;
                        }
                    }
                }
                if (best >= 0)
                    d->rect[best] = bbox(&d->rect[best], &span);
                else
                    fxp_damage_add(d, &span, c);
            }
            x = e;
        }
    }
    return 0;
}

/* ---- flushing ------------------------------------------------------------------------ */
static int set_window(fxp_display *d, const fx_rect *r)
{
    int rc;
    int32_t c0 = r->x + d->xoff, c1 = r->x + r->w - 1 + d->xoff;
    int32_t p0 = r->y + d->yoff, p1 = r->y + r->h - 1 + d->yoff;
    uint8_t b[4];
    if (c0 != d->win[0] || c1 != d->win[1]) {
        b[0] = (uint8_t)(c0 >> 8); b[1] = (uint8_t)c0;
        b[2] = (uint8_t)(c1 >> 8); b[3] = (uint8_t)c1;
        if ((rc = cmd(d, FXP_CMD_CASET, b, 4)) < 0) return rc;
        d->win[0] = c0;
        d->win[1] = c1;
    }
    if (p0 != d->win[2] || p1 != d->win[3]) {
        b[0] = (uint8_t)(p0 >> 8); b[1] = (uint8_t)p0;
        b[2] = (uint8_t)(p1 >> 8); b[3] = (uint8_t)p1;
        if ((rc = cmd(d, FXP_CMD_RASET, b, 4)) < 0) return rc;
        d->win[2] = p0;
        d->win[3] = p1;
    }
    return cmd(d, FXP_CMD_RAMWR, NULL, 0);
}

static int send_pixels(fxp_display *d, const void *p, size_t n, unsigned flags)
{
    int rc = d->pending ? fxp_display_wait(d) : 0;
    if (rc < 0) return rc;
    rc = d->bus->data(d->bus->user, p, n, FXP_DATA_PIXELS | flags);
    d->stats.pixel_bytes += n;
    d->stats.data_writes++;
    return rc < 0 ? bus_fail(d, rc, "pixels") : 0;
}

/* Converts `count` pixels of a row into wire bytes; returns bytes written. */
static size_t convert(uint8_t *out, const uint8_t *in, uint32_t count, fx_format f, int p18)
{
    uint32_t i;
    uint8_t *o = out;
    for (i = 0; i < count; i++) {
        uint32_t r8, g8, b8;
        if (f == FX_RGB565 || f == FX_RGB565_BE) {
            uint32_t v = f == FX_RGB565 ? (uint32_t)in[0] | (uint32_t)in[1] << 8
                                        : (uint32_t)in[0] << 8 | in[1];
            in += 2;
            if (!p18) {
                *o++ = (uint8_t)(v >> 8);
                *o++ = (uint8_t)v;
                continue;
            }
            r8 = (v >> 11) & 31u;
            g8 = (v >> 5) & 63u;
            b8 = v & 31u;
            r8 = r8 << 3 | r8 >> 2;
            g8 = g8 << 2 | g8 >> 4;
            b8 = b8 << 3 | b8 >> 2;
        } else if (f == FX_RGBA8888) {
            r8 = in[0]; g8 = in[1]; b8 = in[2];
            in += 4;
        } else { /* FX_XRGB8888: bytes B, G, R, X */
            b8 = in[0]; g8 = in[1]; r8 = in[2];
            in += 4;
        }
        if (p18) {
            *o++ = (uint8_t)(r8 & 0xFC);
            *o++ = (uint8_t)(g8 & 0xFC);
            *o++ = (uint8_t)(b8 & 0xFC);
        } else {
            uint32_t v = (r8 >> 3) << 11 | (g8 >> 2) << 5 | b8 >> 3;
            *o++ = (uint8_t)(v >> 8);
            *o++ = (uint8_t)v;
        }
    }
    return (size_t)(o - out);
}

/* Sends rectangle r (frame coordinates) whose first row is row src_y of fb; background
 * (data_start) when allowed and the pixels go out as they are, in one piece. */
static int send_rect_from(fxp_display *d, const fx_buffer *fb, const fx_rect *r, int32_t src_y,
                          int background)
{
    fx_format f = (fx_format)fb->format;
    uint32_t bpp = format_bpp(f);
    int p18 = d->panel->pixfmt == FXP_PIX_RGB666;
    const uint8_t *base = (const uint8_t *)fb->data + (size_t)src_y * fb->stride +
                          (size_t)r->x * bpp;
    size_t row = (size_t)r->w * bpp;
    int32_t y;
    int rc;
    unsigned direct = 0;   /* 0: convert, 1: bytes as they are, 2: as 16-bit words */
    if (!p18 && f == FX_RGB565_BE) direct = 1;
    if (!p18 && f == FX_RGB565 && (d->bus->caps & FXP_CAN_WORDS16)) direct = 2;
    if ((rc = set_window(d, r)) < 0) return rc;
    d->stats.windows++;
    if (direct) {
        unsigned flags = direct == 2 ? FXP_DATA_WORDS16 : 0;
        if (fb->stride == row) { /* contiguous rows: one write, split by the transport */
            if (background && d->bus->data_start && d->bus->data_wait) {
                d->stats.pixel_bytes += row * (size_t)r->h;
                d->stats.data_writes++;
                rc = d->bus->data_start(d->bus->user, base, row * (size_t)r->h,
                                        FXP_DATA_PIXELS | flags);
                if (rc < 0) return bus_fail(d, rc, "pixels (background transfer)");
                d->pending = 1;
                return 0;
            }
            return send_pixels(d, base, row * (size_t)r->h, flags);
        }
        if (row >= FXP_SCRATCH_BYTES / 2) {
            for (y = 0; y < r->h; y++)
                if ((rc = send_pixels(d, base + (size_t)y * fb->stride, row, flags)) < 0)
                    return rc;
            return 0;
        }
        /* short rows: gather several into one transfer */
        {
            size_t fill = 0;
            for (y = 0; y < r->h; y++) {
                if (fill + row > FXP_SCRATCH_BYTES) {
                    if ((rc = send_pixels(d, d->scratch, fill, flags)) < 0) return rc;
                    fill = 0;
                }
                memcpy(d->scratch + fill, base + (size_t)y * fb->stride, row);
                fill += row;
            }
            return fill ? send_pixels(d, d->scratch, fill, flags) : 0;
        }
    }
    {
        uint32_t out_bpp = p18 ? 3u : 2u;
        uint32_t per = FXP_SCRATCH_BYTES / out_bpp;   /* pixels a scratch buffer holds */
        size_t fill = 0;
        for (y = 0; y < r->h; y++) {
            const uint8_t *src = base + (size_t)y * fb->stride;
            uint32_t left = (uint32_t)r->w;
            while (left) {
                uint32_t room = per - (uint32_t)(fill / out_bpp);
                uint32_t take = left < room ? left : room;
                fill += convert(d->scratch + fill, src, take, f, p18);
                src += (size_t)take * bpp;
                left -= take;
                if (fill / out_bpp == per) {
                    if ((rc = send_pixels(d, d->scratch, fill, 0)) < 0) return rc;
                    fill = 0;
                }
            }
        }
        return fill ? send_pixels(d, d->scratch, fill, 0) : 0;
    }
}

static int send_rect(fxp_display *d, const fx_buffer *fb, const fx_rect *r)
{
    return send_rect_from(d, fb, r, r->y, 0);
}

static int check_fb(fxp_display *d, const fx_buffer *fb)
{
    if (d == NULL) return FXP_EINVAL;
    if (!d->on) return fail(d, FXP_EINVAL, "flush: display not open");
    if (fb == NULL || fb->data == NULL)
        return fail(d, FXP_EINVAL, "flush: NULL framebuffer");
    if (fb->width != d->width || fb->height != d->height)
        return fail(d, FXP_EINVAL, "flush: framebuffer %ux%u, panel %s at rotation %u is %ux%u%s",
                    fb->width, fb->height, d->panel->name, d->rotation * 90u, d->width,
                    d->height, fb->width == d->width && fb->height < d->height
                                   ? " (a band buffer: fxp_flush_band / fxp_bands_done)" : "");
    if (format_bpp((fx_format)fb->format) == 0)
        return fail(d, FXP_EFORMAT, "flush: framebuffer format %d is not a colour format",
                    (int)fb->format);
    if (fb->stride < fb->width * format_bpp((fx_format)fb->format))
        return fail(d, FXP_EINVAL, "flush: stride %u too small", fb->stride);
    return 0;
}

int fxp_flush_rect(fxp_display *d, const fx_buffer *fb, const fx_rect *r)
{
    fx_rect c;
    int rc = check_fb(d, fb);
    if (rc < 0) return rc;
    if (r == NULL) return fail(d, FXP_EINVAL, "flush: NULL rectangle");
    c = *r;
    d->stats.flushes++;
    if (!clip(&c, fb->width, fb->height)) return 0;
    if (c.w == fb->width && c.h == fb->height) d->stats.full_flushes++;
    if ((rc = te_sync(d)) < 0) return rc;
    return send_rect(d, fb, &c);
}

int fxp_flush_full(fxp_display *d, const fx_buffer *fb)
{
    fx_rect r;
    r.x = r.y = 0;
    r.w = d ? d->width : 0;
    r.h = d ? d->height : 0;
    return fxp_flush_rect(d, fb, &r);
}

int fxp_flush_damage(fxp_display *d, const fx_buffer *fb, const fxp_damage *damage)
{
    fxp_damage plan;
    int i, rc = check_fb(d, fb);
    if (rc < 0) return rc;
    if (damage == NULL) return fxp_flush_full(d, fb);
    plan = *damage;
    fxp_damage_plan(&plan, &d->cost, fb->width, fb->height);
    d->stats.flushes++;
    if (plan.count == 1 && plan.rect[0].w == fb->width && plan.rect[0].h == fb->height)
        d->stats.full_flushes++;
    if (plan.count && (rc = te_sync(d)) < 0) return rc;
    for (i = 0; i < plan.count; i++)
        if ((rc = send_rect(d, fb, &plan.rect[i])) < 0) return rc;
    return 0;
}

int fxp_flush_dirty(fxp_display *d, fx_context *ctx, const fx_buffer *fb)
{
    fxp_damage dmg;
    fx_rect r;
    int rc;
    if (ctx == NULL) return FXP_EINVAL;
    fx_dirty_rect(ctx, &r);
    fxp_damage_clear(&dmg);
    if (r.w > 0 && r.h > 0) fxp_damage_add(&dmg, &r, &d->cost);
    rc = dmg.count ? fxp_flush_damage(d, fb, &dmg) : check_fb(d, fb);
    if (rc == 0) fx_dirty_reset(ctx);
    return rc;
}

void fxp_copy_rect(const fx_buffer *dst, const fx_buffer *src, const fx_rect *r)
{
    fx_rect c;
    uint32_t bpp;
    int32_t y;
    if (dst == NULL || src == NULL || r == NULL || dst->format != src->format ||
        dst->width != src->width || dst->height != src->height)
        return;
    bpp = format_bpp((fx_format)src->format);
    c = *r;
    if (bpp == 0 || !clip(&c, src->width, src->height)) return;
    for (y = c.y; y < c.y + c.h; y++)
        memcpy((uint8_t *)dst->data + (size_t)y * dst->stride + (size_t)c.x * bpp,
               (const uint8_t *)src->data + (size_t)y * src->stride + (size_t)c.x * bpp,
               (size_t)c.w * bpp);
}

/* ---- band streaming ------------------------------------------------------------------- */
int fxp_flush_band(fxp_display *d, const fx_buffer *band, uint16_t first_row, uint16_t rows)
{
    fx_rect r;
    uint32_t bpp;
    int rc;
    if (d == NULL) return FXP_EINVAL;
    if (!d->on) return fail(d, FXP_EINVAL, "band: display not open");
    if (band == NULL || band->data == NULL) return fail(d, FXP_EINVAL, "band: NULL buffer");
    bpp = format_bpp((fx_format)band->format);
    if (bpp == 0)
        return fail(d, FXP_EFORMAT, "band: format %d is not a colour format", (int)band->format);
    if (band->width != d->width || rows == 0 || rows > band->height ||
        (uint32_t)first_row + rows > d->height || band->stride < band->width * bpp)
        return fail(d, FXP_EINVAL, "band: rows %u..%u of a %ux%u buffer do not fit panel %s at "
                    "rotation %u (%ux%u)", first_row, first_row + rows - 1u, band->width,
                    band->height, d->panel->name, d->rotation * 90u, d->width, d->height);
    if (first_row == 0 && (rc = te_sync(d)) < 0) return rc;
    r.x = 0;
    r.y = first_row;
    r.w = d->width;
    r.h = rows;
    d->stats.bands++;
    return send_rect_from(d, band, &r, 0, 1);
}

int fxp_bands_init(fxp_bands *s, fxp_display *d, fx_context *ctx, fx_format f,
                   uint16_t band_rows, void *mem0, void *mem1, uint32_t bytes_each)
{
    uint32_t need;
    if (s == NULL || d == NULL || ctx == NULL || mem0 == NULL || mem1 == NULL || band_rows == 0)
        return FXP_EINVAL;
    memset(s, 0, sizeof *s);
    need = fx_buffer_bytes(f, d->width, band_rows);
    if (need == 0 || bytes_each < need)
        return fail(d, FXP_EINVAL, "bands: %u bytes a buffer, a %ux%u band needs %u", bytes_each,
                    d->width, band_rows, need);
    s->d = d;
    s->ctx = ctx;
    fx_buffer_init(&s->buf[0], f, d->width, band_rows, mem0, bytes_each);
    fx_buffer_init(&s->buf[1], f, d->width, band_rows, mem1, bytes_each);
    return 0;
}

const fx_buffer *fxp_bands_first(fxp_bands *s)
{
    s->cur = 0;
    s->status = 0;
    return &s->buf[0];
}

/* fx_frame_end's callback: band n is in buf[cur].  The transfer of band n-1 (from the
 * other buffer) ends first, band n starts (in the background when the transport has
 * DMA), and band n+1 renders into the buffer band n-1 came from. */
int fxp_bands_done(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    fxp_bands *s = (fxp_bands *)user;
    int rc;
    (void)ctx;
    if ((rc = fxp_display_wait(s->d)) < 0 ||
        (rc = fxp_flush_band(s->d, &s->buf[s->cur], first_row, rows)) < 0) {
        if (s->status == 0) s->status = rc;
        return 1;
    }
    s->sent++;
    s->cur ^= 1u;
    /* the same size, format and stride: only the memory the next band lands in changes */
    s->ctx->color[0].data = s->buf[s->cur].data;
    return 0;
}

int fxp_bands_finish(fxp_bands *s)
{
    int rc = fxp_display_wait(s->d);
    s->ctx->color[0].data = s->buf[0].data;
    s->cur = 0;
    return s->status ? s->status : rc;
}
