/* Texture environments: REPLACE, MODULATE, DECAL, BLEND, ADD (GL 1.5 table 3.22) and
 * COMBINE (ARB_texture_env_combine with _dot3 and _crossbar).
 *
 * Values are 8.8 fixed point, 1.0 == FX_C88_ONE (255 << 8), so products of a texel and
 * an interpolated colour keep their fraction until the fragment is rounded to 8 bits,
 * as OSMesa's float pipeline keeps it. */
#include "fx_internal.h"
#include "fx_texel.h"

#if FX_CFG_TEXTURE

#define ONE FX_C88_ONE
#define HALF ((int32_t)(FX_C88_ONE / 2))

static uint32_t fx_min_one(uint32_t v)
{
    return v > ONE ? ONE : v;
}

static int32_t fx_enum_range(fx_enum v, fx_enum first, fx_enum last)
{
    return (v >= first && v <= last) ? (int32_t)v - (int32_t)first : -1;
}

static int32_t fx_env_mode_index(fx_enum v)
{
    switch (v) {
    case FX_REPLACE: return FX_ENV_REPLACE;
    case FX_MODULATE: return FX_ENV_MODULATE;
    case FX_DECAL: return FX_ENV_DECAL;
    case FX_BLEND: return FX_ENV_BLEND;
    case FX_ADD: return FX_ENV_ADD;
    case FX_COMBINE: return FX_ENV_COMBINE;
    default: return -1;
    }
}

static int32_t fx_combine_index(fx_enum v, int alpha)
{
    switch (v) {
    case FX_REPLACE: return FX_COMB_REPLACE;
    case FX_MODULATE: return FX_COMB_MODULATE;
    case FX_ADD: return FX_COMB_ADD;
    case FX_ADD_SIGNED: return FX_COMB_ADD_SIGNED;
    case FX_INTERPOLATE: return FX_COMB_INTERPOLATE;
    case FX_SUBTRACT: return FX_COMB_SUBTRACT;
    case FX_DOT3_RGB: return alpha ? -1 : FX_COMB_DOT3_RGB;
    case FX_DOT3_RGBA: return alpha ? -1 : FX_COMB_DOT3_RGBA;
    default: return -1;
    }
}

/* TEXTURE, TEXTURE0, TEXTURE1, CONSTANT, PRIMARY_COLOR, PREVIOUS to FX_CSRC_* */
static int32_t fx_source_index(fx_enum v)
{
    int32_t i;
    if (v == FX_TEXTURE)
        return FX_CSRC_TEXTURE;
    i = fx_enum_range(v, FX_TEXTURE0, FX_PREVIOUS);
    return i < 0 ? -1 : i + FX_CSRC_TEXTURE0;
}

/* Alpha operands are SRC_ALPHA or ONE_MINUS_SRC_ALPHA only. */
static int32_t fx_operand_index(fx_enum v, int alpha)
{
    switch (v) {
    case FX_SRC_COLOR: return alpha ? -1 : FX_COPND_COLOR;
    case FX_ONE_MINUS_SRC_COLOR: return alpha ? -1 : FX_COPND_ONE_MINUS_COLOR;
    case FX_SRC_ALPHA: return FX_COPND_ALPHA;
    case FX_ONE_MINUS_SRC_ALPHA: return FX_COPND_ONE_MINUS_ALPHA;
    default: return -1;
    }
}

static int fx_set_env(struct fx_texunit *u, fx_enum pname, int32_t value)
{
    int32_t i;
    fx_enum v = (fx_enum)value;
    switch (pname) {
    case FX_TEXTURE_ENV_MODE:
        i = fx_env_mode_index(v);
        if (i < 0) return 0;
        u->mode = (uint8_t)i;
        return 1;
    case FX_COMBINE_RGB:
    case FX_COMBINE_ALPHA:
        i = fx_combine_index(v, pname == FX_COMBINE_ALPHA);
        if (i < 0) return 0;
        if (pname == FX_COMBINE_RGB) u->combine_rgb = (uint8_t)i;
        else u->combine_a = (uint8_t)i;
        return 1;
    case FX_SRC0_RGB: case FX_SRC1_RGB: case FX_SRC2_RGB:
        i = fx_source_index(v);
        if (i < 0) return 0;
        u->src_rgb[pname - FX_SRC0_RGB] = (uint8_t)i;
        return 1;
    case FX_SRC0_ALPHA: case FX_SRC1_ALPHA: case FX_SRC2_ALPHA:
        i = fx_source_index(v);
        if (i < 0) return 0;
        u->src_a[pname - FX_SRC0_ALPHA] = (uint8_t)i;
        return 1;
    case FX_OPERAND0_RGB: case FX_OPERAND1_RGB: case FX_OPERAND2_RGB:
        i = fx_operand_index(v, 0);
        if (i < 0) return 0;
        u->op_rgb[pname - FX_OPERAND0_RGB] = (uint8_t)i;
        return 1;
    case FX_OPERAND0_ALPHA: case FX_OPERAND1_ALPHA: case FX_OPERAND2_ALPHA:
        i = fx_operand_index(v, 1);
        if (i < 0) return 0;
        u->op_a[pname - FX_OPERAND0_ALPHA] = (uint8_t)i;
        return 1;
    default:
        return 0;
    }
}

void fx_tex_env(fx_context *ctx, fx_enum pname, int32_t value)
{
    struct fx_texunit *u;
    if (ctx == NULL)
        return;
    u = &ctx->state.unit[ctx->active_texture];
    if (pname == FX_RGB_SCALE || pname == FX_ALPHA_SCALE) {
        uint8_t shift = value == 1 ? 0 : value == 2 ? 1 : value == 4 ? 2 : 3;
        if (shift == 3) {
            fx_set_error(ctx, FX_INVALID_VALUE);
            return;
        }
        if (pname == FX_RGB_SCALE) u->scale_rgb = shift;
        else u->scale_a = shift;
        return;
    }
    if (!fx_set_env(u, pname, value))
        fx_set_error(ctx, FX_INVALID_ENUM);
}

void fx_tex_env_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    struct fx_texunit *u;
    if (ctx == NULL)
        return;
    u = &ctx->state.unit[ctx->active_texture];
    u->env_color[0] = fx_unit_to_u8(r);
    u->env_color[1] = fx_unit_to_u8(g);
    u->env_color[2] = fx_unit_to_u8(b);
    u->env_color[3] = fx_unit_to_u8(a);
}

/* ---- applying an environment ------------------------------------------------------ */

/* GL 1.5 table 3.22: the fixed environments by the texture's base format.  INTENSITY
 * treats its alpha as a fourth colour channel: BLEND and ADD act on it as on RGB. */
static void fx_env_fixed(const struct fx_texunit *u, uint8_t base, const uint32_t cs[4],
                         uint32_t cp[4])
{
    uint32_t k, cc[4];
    int has_rgb = base != FX_BASE_ALPHA;
    int has_alpha = base == FX_BASE_ALPHA || base == FX_BASE_LUMINANCE_ALPHA ||
                    base == FX_BASE_RGBA || base == FX_BASE_INTENSITY;
    uint32_t channels = base == FX_BASE_INTENSITY ? 4u : 3u;
    FX_UNROLL4
    for (k = 0; k < 4; k++)
        cc[k] = (uint32_t)u->env_color[k] << 8;
    switch (u->mode) {
    case FX_ENV_REPLACE:
        if (has_rgb) for (k = 0; k < 3; k++) cp[k] = cs[k];
        if (has_alpha) cp[3] = cs[3];
        break;
    case FX_ENV_MODULATE:
        if (has_rgb) for (k = 0; k < 3; k++) cp[k] = fx_mul88(cp[k], cs[k]);
        if (has_alpha) cp[3] = fx_mul88(cp[3], cs[3]);
        break;
    case FX_ENV_DECAL:   /* RGB and RGBA only */
        if (base == FX_BASE_RGB)
            for (k = 0; k < 3; k++) cp[k] = cs[k];
        else if (base == FX_BASE_RGBA)
            for (k = 0; k < 3; k++)
                cp[k] = fx_mul88(cp[k], ONE - cs[3]) + fx_mul88(cs[k], cs[3]);
        break;
    case FX_ENV_BLEND:
        if (has_rgb)
            for (k = 0; k < channels; k++)
                cp[k] = fx_mul88(cp[k], ONE - cs[k]) + fx_mul88(cc[k], cs[k]);
        if (has_alpha && channels == 3) cp[3] = fx_mul88(cp[3], cs[3]);
        break;
    default:   /* FX_ENV_ADD */
        if (has_rgb) for (k = 0; k < channels; k++) cp[k] = fx_min_one(cp[k] + cs[k]);
        if (has_alpha && channels == 3) cp[3] = fx_mul88(cp[3], cs[3]);
        break;
    }
}

/* Source `src` of a combiner argument, all four channels. */
static FX_HOST_ALWAYS_INLINE const uint32_t *fx_source(uint8_t src, const fx_env_inputs *in,
                                                       uint32_t unit, const uint32_t cc[4])
{
    switch (src) {
    case FX_CSRC_TEXTURE: return in->texel[unit];
    case FX_CSRC_TEXTURE0: return in->texel[0];
    case FX_CSRC_TEXTURE1: return in->texel[1];
    case FX_CSRC_CONSTANT: return cc;
    case FX_CSRC_PRIMARY: return in->primary;
    default: return in->previous;   /* FX_CSRC_PREVIOUS */
    }
}

static FX_HOST_ALWAYS_INLINE uint32_t fx_operand(uint8_t op, const uint32_t *v, uint32_t ch)
{
    switch (op) {
    case FX_COPND_COLOR: return v[ch];
    case FX_COPND_ONE_MINUS_COLOR: return ONE - v[ch];
    case FX_COPND_ALPHA: return v[3];
    default: return ONE - v[3];   /* FX_COPND_ONE_MINUS_ALPHA */
    }
}

/* One combiner function on arguments a0..a2 (8.8); the result before scaling, as a
 * signed value (SUBTRACT and ADD_SIGNED may go below 0 until clamped). */
static FX_HOST_ALWAYS_INLINE int32_t fx_combine(uint8_t fn, uint32_t a0, uint32_t a1,
                                                uint32_t a2)
{
    switch (fn) {
    case FX_COMB_REPLACE: return (int32_t)a0;
    case FX_COMB_MODULATE: return (int32_t)fx_mul88(a0, a1);
    case FX_COMB_ADD: return (int32_t)(a0 + a1);
    case FX_COMB_ADD_SIGNED: return (int32_t)(a0 + a1) - HALF;
    case FX_COMB_INTERPOLATE: return (int32_t)(fx_mul88(a0, a2) + fx_mul88(a1, ONE - a2));
    default: return (int32_t)a0 - (int32_t)a1;   /* FX_COMB_SUBTRACT */
    }
}

/* v (8.8, signed) times 2^shift, clamped to [0, 1].  Negative values clamp to 0 before
 * the shift: a left shift of a negative value is undefined (issue 17, C2). */
static FX_HOST_ALWAYS_INLINE uint32_t fx_scale_clamp(int32_t v, uint8_t shift)
{
    uint32_t s;
    if (v <= 0)
        return 0;
    s = (uint32_t)v;
    if (s > (ONE >> shift))
        return ONE;
    return s << shift;
}

/* 4 * sum((a - 1/2)(b - 1/2)) over RGB, in 8.8 (ARB_texture_env_dot3). */
static int32_t fx_dot3(const uint32_t a[3], const uint32_t b[3])
{
    int64_t sum = 0;
    uint32_t k;
    FX_UNROLL4
    for (k = 0; k < 3; k++)
        sum += ((int64_t)a[k] - HALF) * ((int64_t)b[k] - HALF);
    sum *= 4;
    return (int32_t)((sum + (sum >= 0 ? ONE / 2 : -(int64_t)ONE / 2)) / ONE);
}

static void fx_env_combine(const struct fx_texunit *u, uint32_t unit, const fx_env_inputs *in,
                           uint32_t out[4])
{
    uint32_t cc[4], arg[3][4], k, ch;
    int32_t v;
    FX_UNROLL4
    for (k = 0; k < 4; k++)
        cc[k] = (uint32_t)u->env_color[k] << 8;
    FX_UNROLL4
    for (k = 0; k < 3; k++) {
        const uint32_t *s_rgb = fx_source(u->src_rgb[k], in, unit, cc);
        const uint32_t *s_a = fx_source(u->src_a[k], in, unit, cc);
        FX_UNROLL4
        for (ch = 0; ch < 3; ch++)
            arg[k][ch] = fx_operand(u->op_rgb[k], s_rgb, ch);
        arg[k][3] = fx_operand(u->op_a[k], s_a, 3);
    }
    if (u->combine_rgb >= FX_COMB_DOT3_RGB) {
        v = fx_dot3(arg[0], arg[1]);
        FX_UNROLL4
        for (ch = 0; ch < 3; ch++)
            out[ch] = fx_scale_clamp(v, u->scale_rgb);
        /* DOT3_RGBA puts the dot product into alpha too, replacing COMBINE_ALPHA; alpha
         * keeps ALPHA_SCALE (GL 1.5 3.8.13) */
        out[3] = u->combine_rgb == FX_COMB_DOT3_RGBA ? fx_scale_clamp(v, u->scale_a)
                                     : fx_scale_clamp(fx_combine(u->combine_a, arg[0][3],
                                                                 arg[1][3], arg[2][3]),
                                                      u->scale_a);
        return;
    }
    FX_UNROLL4
    for (ch = 0; ch < 3; ch++)
        out[ch] = fx_scale_clamp(fx_combine(u->combine_rgb, arg[0][ch], arg[1][ch], arg[2][ch]),
                                 u->scale_rgb);
    out[3] = fx_scale_clamp(fx_combine(u->combine_a, arg[0][3], arg[1][3], arg[2][3]),
                            u->scale_a);
}

void fx_texenv_apply(const struct fx_texunit *u, uint32_t unit, uint8_t base,
                     fx_env_inputs *in)
{
    uint32_t out[4], k;
    if (u->mode == FX_ENV_COMBINE) {
        fx_env_combine(u, unit, in, out);
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            in->previous[k] = out[k];
        return;
    }
    fx_env_fixed(u, base, in->texel[unit], in->previous);
}

#else /* FX_CFG_TEXTURE == 0: the calls report that the feature is not built */

void fx_tex_env(fx_context *ctx, fx_enum pname, int32_t value)
{
    (void)pname; (void)value;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_tex_env_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    (void)r; (void)g; (void)b; (void)a;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

#endif
