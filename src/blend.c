/* Blending and logic op on 8-bit channels (GL 1.5 4.1.7-4.1.10, GL 2.0 separate
 * equations).  OSMesa's softpipe blends in float and rounds once at the end; in 8-bit
 * integers that is round((s * fs + d * fd) / 255), which this file computes exactly. */
#include "fx_internal.h"

#if FX_CFG_BLEND

/* FX_ZERO and FX_FACTOR_ONE .. FX_SRC_ALPHA_SATURATE to 0..14, or -1. */
static int32_t fx_factor_index(fx_enum f)
{
    if (f == FX_ZERO)
        return 0;
    if (f >= FX_FACTOR_ONE && f <= FX_SRC_ALPHA_SATURATE)
        return (int32_t)f - (int32_t)FX_FACTOR_ONE + 1;
    return -1;
}

#define FX_FACTOR_SATURATE 14

void fx_blend_func_separate(fx_context *ctx, fx_enum src_rgb, fx_enum dst_rgb,
                            fx_enum src_alpha, fx_enum dst_alpha)
{
    int32_t sr = fx_factor_index(src_rgb), dr = fx_factor_index(dst_rgb);
    int32_t sa = fx_factor_index(src_alpha), da = fx_factor_index(dst_alpha);
    if (ctx == NULL)
        return;
    if (sr < 0 || dr < 0 || sa < 0 || da < 0 || dr == FX_FACTOR_SATURATE ||
        da == FX_FACTOR_SATURATE) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.blend_src_rgb = (uint8_t)sr;
    ctx->state.blend_dst_rgb = (uint8_t)dr;
    ctx->state.blend_src_a = (uint8_t)sa;
    ctx->state.blend_dst_a = (uint8_t)da;
}

void fx_blend_equation_separate(fx_context *ctx, fx_enum mode_rgb, fx_enum mode_alpha)
{
    if (ctx == NULL)
        return;
    if (mode_rgb < FX_FUNC_ADD || mode_rgb > FX_MAX || mode_alpha < FX_FUNC_ADD ||
        mode_alpha > FX_MAX) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.blend_eq_rgb = (uint8_t)((int32_t)mode_rgb - (int32_t)FX_FUNC_ADD);
    ctx->state.blend_eq_a = (uint8_t)((int32_t)mode_alpha - (int32_t)FX_FUNC_ADD);
}

void fx_blend_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    if (ctx == NULL)
        return;
    ctx->state.blend_color[0] = fx_unit_to_u8(r);
    ctx->state.blend_color[1] = fx_unit_to_u8(g);
    ctx->state.blend_color[2] = fx_unit_to_u8(b);
    ctx->state.blend_color[3] = fx_unit_to_u8(a);
}

void fx_logic_op(fx_context *ctx, fx_enum op)
{
    if (ctx == NULL)
        return;
    if (op < FX_CLEAR || op > FX_SET) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.logic_op = (uint8_t)((int32_t)op - (int32_t)FX_CLEAR);
}

/* Factor of channel ch (0..3) as 0..255. */
static uint32_t fx_factor(uint8_t f, uint32_t ch, const uint8_t s[4], const uint8_t d[4],
                          const uint8_t k[4])
{
    switch (f) {
    case 0: return 0;   /* FX_ZERO */
    case FX_BLEND_FACTOR(FX_FACTOR_ONE): return 255;
    case FX_BLEND_FACTOR(FX_SRC_COLOR): return s[ch];
    case FX_BLEND_FACTOR(FX_ONE_MINUS_SRC_COLOR): return 255u - s[ch];
    case FX_BLEND_FACTOR(FX_DST_COLOR): return d[ch];
    case FX_BLEND_FACTOR(FX_ONE_MINUS_DST_COLOR): return 255u - d[ch];
    case FX_BLEND_FACTOR(FX_SRC_ALPHA): return s[3];
    case FX_BLEND_FACTOR(FX_ONE_MINUS_SRC_ALPHA): return 255u - s[3];
    case FX_BLEND_FACTOR(FX_DST_ALPHA): return d[3];
    case FX_BLEND_FACTOR(FX_ONE_MINUS_DST_ALPHA): return 255u - d[3];
    case FX_BLEND_FACTOR(FX_CONSTANT_COLOR): return k[ch];
    case FX_BLEND_FACTOR(FX_ONE_MINUS_CONSTANT_COLOR): return 255u - k[ch];
    case FX_BLEND_FACTOR(FX_CONSTANT_ALPHA): return k[3];
    case FX_BLEND_FACTOR(FX_ONE_MINUS_CONSTANT_ALPHA): return 255u - k[3];
    default: /* SRC_ALPHA_SATURATE: (f, f, f, 1), f = min(As, 1 - Ad) */
        if (ch == 3) return 255;
        return s[3] < 255u - d[3] ? s[3] : 255u - d[3];
    }
}

/* round(t / 255) for 0 <= t <= 255 * 255, exact (checked for every t by the tests). */
static uint32_t fx_div255(uint32_t t)
{
    uint32_t q = t + 128u;
    return (q + (q >> 8)) >> 8;
}

static uint8_t fx_blend_channel(uint8_t eq, uint32_t s, uint32_t fs, uint32_t d, uint32_t fd)
{
    uint32_t a = s * fs, b = d * fd;
    switch (eq) {
    case 0: return (uint8_t)fx_div255(a + b > 65025u ? 65025u : a + b);
    case 1: return (uint8_t)(a > b ? fx_div255(a - b) : 0);
    case 2: return (uint8_t)(b > a ? fx_div255(b - a) : 0);
    case 3: return (uint8_t)(s < d ? s : d);
    default: return (uint8_t)(s > d ? s : d);
    }
}

void fx_blend(const fx_state *st, const uint8_t s[4], const uint8_t d[4], uint8_t out[4])
{
    uint32_t ch;
    for (ch = 0; ch < 3; ch++)
        out[ch] = fx_blend_channel(st->blend_eq_rgb, s[ch],
                                   fx_factor(st->blend_src_rgb, ch, s, d, st->blend_color),
                                   d[ch],
                                   fx_factor(st->blend_dst_rgb, ch, s, d, st->blend_color));
    out[3] = fx_blend_channel(st->blend_eq_a, s[3],
                              fx_factor(st->blend_src_a, 3, s, d, st->blend_color), d[3],
                              fx_factor(st->blend_dst_a, 3, s, d, st->blend_color));
}

/* The sixteen logic ops of GL 1.5 table 4.5, in code order, on each channel. */
void fx_logic(uint8_t op, const uint8_t s[4], const uint8_t d[4], uint8_t out[4])
{
    uint32_t ch;
    for (ch = 0; ch < 4; ch++) {
        uint32_t a = s[ch], b = d[ch], r;
        switch (op) {
        case 0: r = 0; break;
        case 1: r = a & b; break;
        case 2: r = a & ~b; break;
        case 3: r = a; break;
        case 4: r = ~a & b; break;
        case 5: r = b; break;
        case 6: r = a ^ b; break;
        case 7: r = a | b; break;
        case 8: r = ~(a | b); break;
        case 9: r = ~(a ^ b); break;
        case 10: r = ~b; break;
        case 11: r = a | ~b; break;
        case 12: r = ~a; break;
        case 13: r = ~a | b; break;
        case 14: r = ~(a & b); break;
        default: r = 0xFF; break;
        }
        out[ch] = (uint8_t)r;
    }
}

#else /* FX_CFG_BLEND == 0: the calls report that the feature is not built */

void fx_blend_func_separate(fx_context *ctx, fx_enum src_rgb, fx_enum dst_rgb,
                            fx_enum src_alpha, fx_enum dst_alpha)
{
    (void)src_rgb; (void)dst_rgb; (void)src_alpha; (void)dst_alpha;
    fx_not_built(ctx);
}

void fx_blend_equation_separate(fx_context *ctx, fx_enum mode_rgb, fx_enum mode_alpha)
{
    (void)mode_rgb; (void)mode_alpha;
    fx_not_built(ctx);
}

void fx_blend_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    (void)r; (void)g; (void)b; (void)a;
    fx_not_built(ctx);
}

void fx_logic_op(fx_context *ctx, fx_enum op)
{
    (void)op;
    fx_not_built(ctx);
}

#endif

/* The forms with one function or equation for colour and alpha, in every build. */
void fx_blend_func(fx_context *ctx, fx_enum src, fx_enum dst)
{
    fx_blend_func_separate(ctx, src, dst, src, dst);
}

void fx_blend_equation(fx_context *ctx, fx_enum mode)
{
    fx_blend_equation_separate(ctx, mode, mode);
}
