/* Fog (GL 1.5 3.10): the factor f from the fragment's eye distance c, in integers.
 * LINEAR (e - c) / (e - s), EXP exp(-d c), EXP2 exp(-(d c)^2), clamped to [0, 1]; the
 * colour becomes f C + (1 - f) Cfog.  exp(-x) is 2^(-x log2 e): a shift for the integer
 * part and a 65-entry table of 2^(-k/64), linearly interpolated, for the fraction. */
#include "fx_internal.h"

#if FX_CFG_FOG

void fx_fog_mode(fx_context *ctx, fx_enum mode)
{
    if (ctx == NULL)
        return;
    if (mode == FX_LINEAR) ctx->state.fog_mode = 0;
    else if (mode == FX_EXP) ctx->state.fog_mode = 1;
    else if (mode == FX_EXP2) ctx->state.fog_mode = 2;
    else fx_set_error(ctx, FX_INVALID_ENUM);
}

void fx_fog_params(fx_context *ctx, fx_fixed density, fx_fixed start, fx_fixed end)
{
    if (ctx == NULL)
        return;
    if (density < 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    ctx->state.fog_density = density;
    ctx->state.fog_start = start;
    ctx->state.fog_end = end;
}

void fx_fog_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    if (ctx == NULL)
        return;
    ctx->state.fog_color[0] = fx_unit_to_u8(r);
    ctx->state.fog_color[1] = fx_unit_to_u8(g);
    ctx->state.fog_color[2] = fx_unit_to_u8(b);
    ctx->state.fog_color[3] = fx_unit_to_u8(a);
}

/* round(2^(-k/64) * 2^16), k = 0..64 (printed by tools/gen_tables.c) */
static const uint32_t fx_exp2_table[65] = {
    65536, 64830, 64132, 63441, 62757, 62081, 61413, 60751,
    60097, 59449, 58809, 58176, 57549, 56929, 56316, 55709,
    55109, 54515, 53928, 53347, 52773, 52204, 51642, 51085,
    50535, 49991, 49452, 48920, 48393, 47871, 47356, 46846,
    46341, 45842, 45348, 44859, 44376, 43898, 43425, 42958,
    42495, 42037, 41584, 41136, 40693, 40255, 39821, 39392,
    38968, 38548, 38133, 37722, 37316, 36914, 36516, 36123,
    35734, 35349, 34968, 34591, 34219, 33850, 33486, 33125,
    32768,
};

#define FX_LOG2E 94548  /* round(log2(e) * 2^16) */
#define FX_F_ONE ((int32_t)1 << 16)

/* 2^-y for y >= 0 in 16.16, as 0.16. */
static int32_t fx_exp2_neg(int64_t y)
{
    uint32_t n, frac, k, w;
    uint32_t a, b;
    if (y >= ((int64_t)17 << 16))
        return 0;
    n = (uint32_t)(y >> 16);
    frac = (uint32_t)y & 0xFFFFu;
    k = frac >> 10;
    w = frac & 1023u;
    a = fx_exp2_table[k];
    b = fx_exp2_table[k + 1u];
    return (int32_t)(((a * (1024u - w) + b * w + 512u) >> 10) >> n);
}

/* exp(-x) for x >= 0 in 16.16, as 0.16. */
static int32_t fx_exp_neg(int64_t x)
{
    if (x >= ((int64_t)12 << 16))   /* exp(-12) < 2^-17 */
        return 0;
    return fx_exp2_neg((x * FX_LOG2E) >> 16);
}

/* c is the fog coordinate; its magnitude (up to 2^31, INT32_MIN included) is taken in
 * 64 bits: density * |c| < 2^62, (end - |c|) * 2^16 < 2^49. */
int32_t fx_fog_factor(const fx_state *st, int32_t coord)
{
    int64_t c = coord < 0 ? -(int64_t)coord : coord, dc, f;
    switch (st->fog_mode) {
    case 0: /* LINEAR */
        if (st->fog_end == st->fog_start)
            return FX_F_ONE;
        f = ((int64_t)st->fog_end - c) * 65536 / ((int64_t)st->fog_end - st->fog_start);
        return (int32_t)(f < 0 ? 0 : (f > FX_F_ONE ? FX_F_ONE : f));
    case 1: /* EXP */
        return fx_exp_neg(((int64_t)st->fog_density * c) >> 16);
    default: /* EXP2 */
        dc = ((int64_t)st->fog_density * c) >> 16;
        if (dc >= ((int64_t)4 << 16))   /* exp(-16) < 2^-17 */
            return 0;
        return fx_exp_neg((dc * dc) >> 16);
    }
}

#if !FX_HOST_SPEED
void fx_fog_apply(const fx_state *st, int32_t f, uint32_t rgb[3])
{
    fx_fog_blend(st, f, rgb);
}
#endif

#else /* FX_CFG_FOG == 0 */

void fx_fog_mode(fx_context *ctx, fx_enum mode)
{
    (void)mode;
    fx_not_built(ctx);
}

void fx_fog_params(fx_context *ctx, fx_fixed density, fx_fixed start, fx_fixed end)
{
    (void)density; (void)start; (void)end;
    fx_not_built(ctx);
}

void fx_fog_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    (void)r; (void)g; (void)b; (void)a;
    fx_not_built(ctx);
}

#endif
