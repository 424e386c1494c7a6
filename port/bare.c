/* The bare-metal transport: what a firmware engineer writes for an MCU's SPI block is a
 * few functions (fxp_bare_ops: write bytes, set DC, wait, optionally start a DMA transfer
 * and report its end from the interrupt), and this file makes an fxp_transport of them,
 * so the same display, dirty-region and band code runs on it.  Freestanding C99: no
 * libc, no allocation, no static data. */
#include "fixel_port.h"

static void dma_next(fxp_bare *b)
{
    size_t n = b->left;
    if (b->ops.max_dma && n > b->ops.max_dma) n = b->ops.max_dma;
    b->left -= n;
    b->next += n;
    if (b->ops.dma_start(b->ops.user, b->next - n, n, b->hz) < 0) {
        b->failed = 1;
        b->left = 0;
        b->busy = 0;
    }
}

/* From the DMA-complete interrupt (or a poll loop): starts the next piece of a transfer
 * longer than max_dma, or marks the transfer done. */
void fxp_bare_dma_done(fxp_bare *b)
{
    if (b->left) dma_next(b);
    else b->busy = 0;
}

static void wait_idle(fxp_bare *b)
{
    while (b->busy) {
        if (b->ops.idle) b->ops.idle(b->ops.user);
    }
}

static int set_dc(fxp_bare *b, int data)
{
    if (b->dc != data) {
        b->ops.set_dc(b->ops.user, data);
        b->dc = data;
    }
    return 0;
}

static int bare_command(void *user, uint8_t c)
{
    fxp_bare *b = (fxp_bare *)user;
    wait_idle(b);
    set_dc(b, 0);
    return b->ops.write(b->ops.user, &c, 1, b->ops.cmd_hz);
}

static int bare_data(void *user, const void *bytes, size_t n, unsigned flags)
{
    fxp_bare *b = (fxp_bare *)user;
    wait_idle(b);
    set_dc(b, 1);
    return b->ops.write(b->ops.user, (const uint8_t *)bytes, n,
                        (flags & FXP_DATA_PIXELS) ? b->ops.pixel_hz : b->ops.cmd_hz);
}

static int bare_data_start(void *user, const void *bytes, size_t n, unsigned flags)
{
    fxp_bare *b = (fxp_bare *)user;
    wait_idle(b);
    set_dc(b, 1);
    if (n == 0) return 0;
    b->next = (const uint8_t *)bytes;
    b->left = n;
    b->hz = (flags & FXP_DATA_PIXELS) ? b->ops.pixel_hz : b->ops.cmd_hz;
    b->failed = 0;
    b->busy = 1;
    dma_next(b);
    return b->failed ? FXP_EIO : 0;
}

static int bare_data_wait(void *user)
{
    fxp_bare *b = (fxp_bare *)user;
    wait_idle(b);
    return b->failed ? FXP_EIO : 0;
}

static int bare_line(void *user, fxp_line line, int active)
{
    fxp_bare *b = (fxp_bare *)user;
    if (line == FXP_LINE_DC) return set_dc(b, active != 0);
    if (!((b->ops.lines >> line) & 1u) || b->ops.set_line == NULL) return FXP_ENODEV;
    return b->ops.set_line(b->ops.user, line, active);
}

static void bare_delay(void *user, uint32_t us)
{
    fxp_bare *b = (fxp_bare *)user;
    b->ops.delay_us(b->ops.user, us);
}

static int bare_wait_te(void *user, uint32_t timeout_us)
{
    fxp_bare *b = (fxp_bare *)user;
    return b->ops.wait_te(b->ops.user, timeout_us);
}

fxp_transport *fxp_bare_init(fxp_bare *b, const fxp_bare_ops *ops)
{
    fxp_transport *t;
    if (b == NULL || ops == NULL || ops->write == NULL || ops->set_dc == NULL ||
        ops->delay_us == NULL)
        return 0;
    b->ops = *ops;
    b->dc = -1;
    b->busy = 0;
    b->left = 0;
    b->failed = 0;
    t = &b->t;
    t->user = b;
    t->command = bare_command;
    t->data = bare_data;
    t->line = bare_line;
    t->delay_us = bare_delay;
    t->error = 0;
    t->wired = 1u << FXP_LINE_DC | (ops->set_line ? ops->lines & ~1u : 0u);
    t->caps = ops->wait_te ? FXP_CAN_TE : 0u;
    t->set_mode = 0;
    t->wait_te = ops->wait_te ? bare_wait_te : 0;
    t->backlight_level = 0;
    t->data_start = ops->dma_start ? bare_data_start : 0;
    t->data_wait = ops->dma_start ? bare_data_wait : 0;
    return t;
}
