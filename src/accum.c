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

/* The channels are native-endian 16-bit words, 2-aligned (fixel.h FX_ACCUM16,
 * fx_buffer_init): one 16-bit access each where GCC can say the word aliases the
 * caller's bytes.  Elsewhere memcpy, which -fno-builtin makes a call per channel. */
#if defined(__GNUC__)
typedef uint16_t fx_acc_half __attribute__((__may_alias__));

static FX_ALWAYS_INLINE uint32_t fx_acc_load16(const uint8_t *p)
{
    return *(const fx_acc_half *)(const void *)p;
}

static FX_ALWAYS_INLINE void fx_acc_store16(uint8_t *p, uint32_t u)
{
    *(fx_acc_half *)(void *)p = (uint16_t)u;
}
#else
static uint32_t fx_acc_load16(const uint8_t *p)
{
    uint16_t u;
    memcpy(&u, p, sizeof u);
    return u;
}

static void fx_acc_store16(uint8_t *p, uint32_t u)
{
    uint16_t w = (uint16_t)u;
    memcpy(p, &w, sizeof w);
}
#endif

static FX_ALWAYS_INLINE int32_t fx_acc_get(const uint8_t *p)
{
    /* the two's-complement word's value: bias it by 2^15, then take the bias off */
    return (int32_t)(fx_acc_load16(p) ^ 0x8000u) - 32768;
}

/* Stores v as 16 bits: wrapped (Mesa) or saturated. */
static FX_ALWAYS_INLINE void fx_acc_put(uint8_t *p, int64_t v, int saturate)
{
    if (saturate)
        v = v > 32767 ? 32767 : (v < -32768 ? -32768 : v);
    fx_acc_store16(p, (uint32_t)((uint64_t)v & 0xFFFFu));
}

/* ACCUM and LOAD add a colour byte c8 scaled by value as trunc(c8 * S / D), S = value *
 * 32767, D = 255 * FX_ONE (Mesa's arithmetic).  With S = q D + r (both truncated, so q and
 * r have S's sign) that is c8 q + trunc(c8 r / D): |q| < 2^23 so |c8 q| < 2^31, and
 * c8 |r| < 255 D < 2^32, one unsigned 32-bit division by a constant per channel. */
#define FX_ACC_COLOUR_DIV (255u * (uint32_t)FX_ONE)

typedef struct fx_acc_scale {
    int32_t q;          /* S / D */
    uint32_t r;         /* |S % D| */
    uint32_t neg;       /* 0, or all ones where S < 0 */
} fx_acc_scale;

static fx_acc_scale fx_acc_scale_of(fx_fixed value)
{
    int64_t s = (int64_t)value * FX_ACC_ONE, rem;
    fx_acc_scale out;
    out.q = (int32_t)(s / (int64_t)FX_ACC_COLOUR_DIV);
    rem = s - (int64_t)out.q * (int64_t)FX_ACC_COLOUR_DIV;
    out.r = (uint32_t)(rem < 0 ? -rem : rem);
    out.neg = s < 0 ? 0xFFFFFFFFu : 0u;
    return out;
}

/* trunc(c8 * S / D) of the scale above. */
static FX_ALWAYS_INLINE int32_t fx_acc_term(uint32_t c8, const fx_acc_scale *sc)
{
    uint32_t f = c8 * sc->r / FX_ACC_COLOUR_DIV;
    return (int32_t)c8 * sc->q + (int32_t)((f ^ sc->neg) - sc->neg);
}

/* RETURN of one channel: round(clamp(acc * value / 32767) * 255). */
static FX_ALWAYS_INLINE uint8_t fx_accum_return(int32_t acc, fx_fixed value)
{
    int64_t num = (int64_t)acc * value * 255;
    int64_t den = (int64_t)FX_ACC_ONE * FX_ONE;
    if (num <= 0)
        return 0;
    if (num >= den * 255)
        return 255;
    return (uint8_t)((2 * num + den) / (2 * den));
}

/* ACCUM (add 1) or LOAD (add 0) of one channel at a: the colour byte's term, plus the
 * channel when add. */
static FX_ALWAYS_INLINE void fx_accum_add(uint8_t *a, uint32_t c8, const fx_acc_scale *sc,
                                          int add, int sat)
{
    int32_t t = fx_acc_term(c8, sc);
    fx_acc_put(a, add ? (int64_t)fx_acc_get(a) + t : t, sat);
}

/* ACCUM or LOAD of the pixels [x0, x1) of a row. */
static FX_HOST_ALWAYS_INLINE void fx_accum_colour(fx_format f, const uint8_t *crow,
                                                  uint8_t *arow, int32_t x0, int32_t x1,
                                                  const fx_acc_scale *scale, int add, int sat)
{
    fx_acc_scale sc = *scale;
    int32_t x;
    uint32_t k;
    for (x = x0; x < x1; x++) {
        uint8_t *a = arow + (uint32_t)x * 8u, rgba[4];
        fx_pixel_load(f, crow, x, rgba);
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            fx_accum_add(a + 2 * k, rgba[k], &sc, add, sat);
    }
}

/* RETURN of the pixels [x0, x1) of a row into the colour buffer under the colour mask. */
static FX_HOST_ALWAYS_INLINE void fx_accum_return_row(fx_format f, uint8_t *crow,
                                                      const uint8_t *arow, int32_t x0,
                                                      int32_t x1, fx_fixed value, uint8_t mask)
{
    int32_t x;
    uint32_t k;
    for (x = x0; x < x1; x++) {
        const uint8_t *a = arow + (uint32_t)x * 8u;
        uint8_t rgba[4];
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            rgba[k] = fx_accum_return(fx_acc_get(a + 2 * k), value);
        fx_pixel_store_masked(f, crow, x, rgba, mask);
    }
}

/* ADD or MULT of the channels [a, end) of a row: they read no colour, so the row is one
 * run of channels. */
static void fx_accum_channels(fx_enum op, uint8_t *a, uint8_t *end, fx_fixed value, int sat)
{
    int64_t bias = (int64_t)value * FX_ACC_ONE;
    for (; a < end; a += 2) {
        int64_t acc = fx_acc_get(a);
        fx_acc_put(a, op == FX_ADD ? (acc * FX_ONE + bias) / FX_ONE : acc * value / FX_ONE, sat);
    }
}

/* The colour-reading operations of the pixels [x0, x1) of a row. */
#define FX_ACCUM_PIXELS(fmt) \
    do { \
        if (op == FX_RETURN) \
            fx_accum_return_row(fmt, crow, arow, x0, x1, value, ctx->state.color_mask); \
        else \
            fx_accum_colour(fmt, crow, arow, x0, x1, &scale, op == FX_ACCUM_OP, sat); \
    } while (0)

static void fx_accum_row(fx_context *ctx, fx_enum op, fx_fixed value, int32_t row,
                         const fx_rect *box, const fx_buffer *cb)
{
    uint8_t *arow = (uint8_t *)ctx->accum.data + (uint32_t)row * ctx->accum.stride;
    uint8_t *crow = (uint8_t *)cb->data + (uint32_t)row * cb->stride;
    int sat = ctx->state.accum_saturate;
    int32_t x0 = box->x, x1 = box->x + box->w;
    fx_acc_scale scale;
    if (op == FX_ADD || op == FX_MULT) {
        fx_accum_channels(op, arow + (uint32_t)x0 * 8u, arow + (uint32_t)x1 * 8u, value, sat);
        return;
    }
    scale = fx_acc_scale_of(value);
#if FX_HOST_SPEED
    /* a loop per colour format: the format's switch leaves the pixel loop */
    switch (cb->format) {
    case FX_RGBA8888: FX_ACCUM_PIXELS(FX_RGBA8888); break;
    case FX_XRGB8888: FX_ACCUM_PIXELS(FX_XRGB8888); break;
    case FX_RGB565: FX_ACCUM_PIXELS(FX_RGB565); break;
    default: FX_ACCUM_PIXELS(FX_RGB565_BE); break;
    }
#else
    FX_ACCUM_PIXELS(cb->format);
#endif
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
                fx_acc_store16(arow + (uint32_t)x * 8u + 2 * k,
                               (uint16_t)ctx->state.clear_accum[k]);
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
