/* The accumulation buffer (GL 1.5 4.2.4) as Mesa implements it: signed 16-bit channels
 * with 1.0 == 32767, every result truncated toward zero and, by default, wrapped to 16
 * bits as Mesa's (GLshort) stores do.  All operations act inside the scissor box. */
#include <string.h>
#include "fx_pixel.h"

#if FX_CFG_ACCUM

#define FX_ACC_ONE 32767

void fx_clear_accum(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    fx_fixed c[4];
    uint32_t k;
    if (ctx == NULL)
        return;
    c[0] = r; c[1] = g; c[2] = b; c[3] = a;
    for (k = 0; k < 4; k++) {
        int64_t v = (int64_t)fx_clamp32(c[k], -FX_ONE, FX_ONE) * FX_ACC_ONE / FX_ONE;
        ctx->state.clear_accum[k] = (int16_t)v;
    }
}

void fx_accum_saturate(fx_context *ctx, int on)
{
    if (ctx == NULL)
        return;
    ctx->state.accum_saturate = on != 0;
}

static int32_t fx_acc_get(const uint8_t *p)
{
    uint16_t u;
    memcpy(&u, p, sizeof u);
    return u >= 32768u ? (int32_t)u - 65536 : (int32_t)u;
}

/* Stores v as 16 bits: wrapped (Mesa) or saturated. */
static void fx_acc_put(uint8_t *p, int64_t v, int saturate)
{
    uint16_t u;
    if (saturate)
        v = v > 32767 ? 32767 : (v < -32768 ? -32768 : v);
    u = (uint16_t)((uint64_t)v & 0xFFFFu);
    memcpy(p, &u, sizeof u);
}

/* One channel of ACCUM / LOAD / ADD / MULT: acc is the current value, c8 the colour. */
static int64_t fx_accum_channel(fx_enum op, int32_t acc, uint32_t c8, fx_fixed value)
{
    switch (op) {
    case FX_ACCUM_OP:
        return acc + (int64_t)c8 * value * FX_ACC_ONE / (255 * (int64_t)FX_ONE);
    case FX_LOAD:
        return (int64_t)c8 * value * FX_ACC_ONE / (255 * (int64_t)FX_ONE);
    case FX_ADD:
        return ((int64_t)acc * FX_ONE + (int64_t)value * FX_ACC_ONE) / FX_ONE;
    default: /* FX_MULT */
        return (int64_t)acc * value / FX_ONE;
    }
}

/* RETURN of one channel: round(clamp(acc * value / 32767) * 255). */
static uint8_t fx_accum_return(int32_t acc, fx_fixed value)
{
    int64_t num = (int64_t)acc * value * 255;
    int64_t den = (int64_t)FX_ACC_ONE * FX_ONE;
    if (num <= 0)
        return 0;
    if (num >= den * 255)
        return 255;
    return (uint8_t)((2 * num + den) / (2 * den));
}

static void fx_accum_row(fx_context *ctx, fx_enum op, fx_fixed value, int32_t row,
                         const fx_rect *box, const fx_buffer *cb)
{
    uint8_t *arow = (uint8_t *)ctx->accum.data + (uint32_t)row * ctx->accum.stride;
    uint8_t *crow = (uint8_t *)cb->data + (uint32_t)row * cb->stride;
    int sat = ctx->state.accum_saturate;
    int32_t x;
    uint32_t k;
    for (x = box->x; x < box->x + box->w; x++) {
        uint8_t *a = arow + (uint32_t)x * 8u, rgba[4];
        if (op == FX_RETURN) {
            for (k = 0; k < 4; k++)
                rgba[k] = fx_accum_return(fx_acc_get(a + 2 * k), value);
            fx_pixel_store_masked(cb->format, crow, x, rgba, ctx->state.color_mask);
            continue;
        }
        fx_pixel_load(cb->format, crow, x, rgba);
        for (k = 0; k < 4; k++)
            fx_acc_put(a + 2 * k, fx_accum_channel(op, fx_acc_get(a + 2 * k), rgba[k], value),
                       sat);
    }
}

void fx_accum(fx_context *ctx, fx_enum op, fx_fixed value)
{
    const fx_buffer *cb;
    fx_rect box;
    int32_t row;
    if (ctx == NULL)
        return;
    if (op != FX_ACCUM_OP && op != FX_LOAD && op != FX_ADD && op != FX_MULT && op != FX_RETURN) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    cb = fx_draw_target(ctx);
    /* GL: no accumulation buffer (or nothing to read) is an invalid operation; checked
     * before a band frame records the call (attachments cannot change while it does) */
    if (ctx->accum.data == NULL || cb == NULL) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return;
    }
    if (fx_record_op(ctx, FX_REC_ACCUM, (uint32_t)op, value))
        return;
    if (!fx_window_box(ctx, &ctx->accum, &box))
        return;
    if (op == FX_RETURN && ctx->state.color_mask != 0)
        fx_dirty_add(&ctx->dirty, box.x, box.y, box.x + box.w, box.y + box.h);
    for (row = box.y; row < box.y + box.h; row++)
        fx_accum_row(ctx, op, value, row, &box, cb);
}

void fx_accum_clear(const fx_context *ctx, const fx_rect *box)
{
    int32_t row, x;
    uint32_t k;
    for (row = box->y; row < box->y + box->h; row++) {
        uint8_t *arow = (uint8_t *)ctx->accum.data + (uint32_t)row * ctx->accum.stride;
        for (x = box->x; x < box->x + box->w; x++)
            for (k = 0; k < 4; k++)
                fx_acc_put(arow + (uint32_t)x * 8u + 2 * k, ctx->state.clear_accum[k], 0);
    }
}

#else /* FX_CFG_ACCUM == 0: the calls report that the feature is not built */

void fx_clear_accum(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    (void)r; (void)g; (void)b; (void)a;
    fx_not_built(ctx);
}

void fx_accum_saturate(fx_context *ctx, int on)
{
    (void)on;
    fx_not_built(ctx);
}

void fx_accum(fx_context *ctx, fx_enum op, fx_fixed value)
{
    (void)op; (void)value;
    fx_not_built(ctx);
}

#endif
