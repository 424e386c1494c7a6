/* Textures: descriptions of caller memory, texel fetch per format, wrap modes, and
 * sampling with NEAREST / LINEAR filters and mipmaps (GL 1.5 3.8.7-3.8.9).
 *
 * Sampled values come out in 8.8 fixed point (1.0 == 255 << 8), so bilinear weights
 * keep 12 bits of precision before the combiner rounds once at the end. */
#include <string.h>
#include "fx_internal.h"
#include "fx_texel.h"

#if FX_CFG_TEXTURE

/* Bits per texel, 0 if not a texture format. */
static uint32_t fx_texel_bits(fx_format f)
{
    switch (f) {
    case FX_RGBA8888: return 32;
    case FX_RGB565:
    case FX_RGBA4444:
    case FX_RGBA5551:
    case FX_LA88: return 16;
    case FX_L8:
    case FX_A8:
    case FX_I8:
    case FX_P8: return 8;
    case FX_P4: return 4;
#if FX_CFG_DEPTH_TEXTURE
    case FX_DEPTH16: return 16;
    case FX_DEPTH24: return 32;
#endif
    default: return 0;
    }
}

static uint16_t fx_level_size(uint16_t size, uint8_t level)
{
    uint16_t s = (uint16_t)(size >> level);
    return s ? s : 1;
}

static uint32_t fx_texel_row_bytes(fx_format f, uint16_t width)
{
    return ((uint32_t)width * fx_texel_bits(f) + 7u) / 8u;
}

uint32_t fx_texture_bytes(fx_format format, uint16_t width, uint16_t height, uint8_t level)
{
    if (fx_texel_bits(format) == 0 || width == 0 || height == 0 || width > FX_MAX_SIZE ||
        height > FX_MAX_SIZE || level >= FX_MAX_LEVELS)
        return 0;
    return fx_texel_row_bytes(format, fx_level_size(width, level)) *
           fx_level_size(height, level);
}

#if FX_CFG_DEPTH_TEXTURE
/* Depth texels are read as 16- or 32-bit words: a depth level must be aligned to its
 * word (rows are whole words, tightly packed). */
int fx_texel_aligned(fx_format f, const void *texels)
{
    if (f != FX_DEPTH16 && f != FX_DEPTH24)
        return 1;
    return ((uintptr_t)texels % (fx_texel_bits(f) / 8u)) == 0;
}
#endif

fx_error fx_texture_init(fx_texture *tex, fx_format format, uint16_t width, uint16_t height,
                         const void *texels, uint32_t bytes)
{
    uint32_t need;
    if (tex == NULL || texels == NULL || !fx_texel_aligned(format, texels))
        return FX_INVALID_VALUE;
    if (fx_texel_bits(format) == 0)
        return FX_INVALID_ENUM;
    need = fx_texture_bytes(format, width, height, 0);
    if (need == 0 || bytes < need)
        return FX_INVALID_VALUE;
    memset(tex, 0, sizeof *tex);
    tex->level[0] = texels;
    tex->width = width;
    tex->height = height;
    tex->levels = 1;
    tex->format = (uint8_t)format;
    tex->min_filter = FX_FILTER_NEAREST_MIPMAP_LINEAR;   /* GL's default */
    tex->mag_filter = FX_FILTER_LINEAR;
    return FX_NO_ERROR;
}

fx_error fx_texture_level(fx_texture *tex, uint8_t level, const void *texels, uint32_t bytes)
{
    uint32_t need;
    if (tex == NULL || texels == NULL || tex->levels == 0 ||
        !fx_texel_aligned((fx_format)tex->format, texels))
        return FX_INVALID_VALUE;
    if (level == 0 || level != tex->levels || level >= FX_MAX_LEVELS)
        return FX_INVALID_VALUE;
    /* a complete chain ends at 1x1: no level past it */
    if (fx_level_size(tex->width, (uint8_t)(level - 1)) == 1 &&
        fx_level_size(tex->height, (uint8_t)(level - 1)) == 1)
        return FX_INVALID_VALUE;
    need = fx_texture_bytes((fx_format)tex->format, tex->width, tex->height, level);
    if (bytes < need)
        return FX_INVALID_VALUE;
    tex->level[level] = texels;
    tex->levels = (uint8_t)(level + 1u);
    return FX_NO_ERROR;
}

fx_error fx_texture_palette(fx_texture *tex, fx_format format, uint16_t count,
                            const void *palette)
{
    uint16_t need;
    if (tex == NULL || palette == NULL)
        return FX_INVALID_VALUE;
    if (format != FX_RGB565 && format != FX_RGBA8888)
        return FX_INVALID_ENUM;
    if (tex->format != FX_P4 && tex->format != FX_P8)
        return FX_INVALID_OPERATION;
    need = tex->format == FX_P4 ? 16 : 256;
    if (count < need)
        return FX_INVALID_VALUE;
    tex->palette = palette;
    tex->palette_size = count;
    tex->palette_format = (uint8_t)format;
    return FX_NO_ERROR;
}

fx_error fx_texture_filter(fx_texture *tex, fx_enum min_filter, fx_enum mag_filter)
{
    if (tex == NULL)
        return FX_INVALID_VALUE;
    if (min_filter < FX_NEAREST || min_filter > FX_LINEAR_MIPMAP_LINEAR ||
        (mag_filter != FX_NEAREST && mag_filter != FX_LINEAR))
        return FX_INVALID_ENUM;
    tex->min_filter = (uint8_t)((int32_t)min_filter - (int32_t)FX_NEAREST);
    tex->mag_filter = (uint8_t)((int32_t)mag_filter - (int32_t)FX_NEAREST);
    return FX_NO_ERROR;
}

static int32_t fx_wrap_index(fx_enum w)
{
    if (w < FX_REPEAT || w > FX_MIRRORED_REPEAT)
        return -1;
    return (int32_t)w - (int32_t)FX_REPEAT;
}

fx_error fx_texture_wrap(fx_texture *tex, fx_enum wrap_s, fx_enum wrap_t)
{
    int32_t s = fx_wrap_index(wrap_s), t = fx_wrap_index(wrap_t);
    if (tex == NULL)
        return FX_INVALID_VALUE;
    if (s < 0 || t < 0)
        return FX_INVALID_ENUM;
    tex->wrap_s = (uint8_t)s;
    tex->wrap_t = (uint8_t)t;
    return FX_NO_ERROR;
}

#if FX_CFG_DEPTH_TEXTURE
static int fx_is_depth_texture(const fx_texture *t)
{
    return t->format == FX_DEPTH16 || t->format == FX_DEPTH24;
}
#endif

fx_error fx_texture_compare(fx_texture *tex, fx_enum mode, fx_enum func)
{
#if FX_CFG_DEPTH_TEXTURE
    int32_t f = fx_func_index(func);
    if (tex == NULL)
        return FX_INVALID_VALUE;
    if ((mode != FX_COMPARE_NONE && mode != FX_COMPARE_R_TO_TEXTURE) || f < 0)
        return FX_INVALID_ENUM;
    if (!fx_is_depth_texture(tex))
        return FX_INVALID_OPERATION;
    tex->compare = (uint8_t)(mode == FX_COMPARE_NONE ? 0 : 1 + f);
    return FX_NO_ERROR;
#else
    (void)tex; (void)mode; (void)func;
    return FX_INVALID_OPERATION;
#endif
}

fx_error fx_texture_depth_mode(fx_texture *tex, fx_enum mode)
{
#if FX_CFG_DEPTH_TEXTURE
    if (tex == NULL)
        return FX_INVALID_VALUE;
    if (mode < FX_LUMINANCE || mode > FX_ALPHA)
        return FX_INVALID_ENUM;
    if (!fx_is_depth_texture(tex))
        return FX_INVALID_OPERATION;
    tex->depth_mode = (uint8_t)((int32_t)mode - (int32_t)FX_LUMINANCE);
    return FX_NO_ERROR;
#else
    (void)mode;
    return fx_texture_compare(tex, FX_COMPARE_NONE, FX_NEVER);   /* FX_INVALID_OPERATION */
#endif
}

int fx_texture_complete(const fx_texture *t)
{
    uint8_t needed = 1;
    if (t->levels == 0)
        return 0;
    if ((t->format == FX_P4 || t->format == FX_P8) && t->palette == NULL)
        return 0;
    if (t->min_filter >= FX_FILTER_NEAREST_MIPMAP_NEAREST) {   /* a mipmap filter */
        /* mipmap filters need every level down to 1x1 */
        while (fx_level_size(t->width, (uint8_t)(needed - 1)) > 1 ||
               fx_level_size(t->height, (uint8_t)(needed - 1)) > 1)
            needed++;
    }
    return t->levels >= needed;
}

/* GL's base format of the texture (table 3.22's columns). */
uint8_t fx_texture_base(const fx_texture *t)
{
    switch (t->format) {
    case FX_A8: return FX_BASE_ALPHA;
    case FX_L8: return FX_BASE_LUMINANCE;
    case FX_LA88: return FX_BASE_LUMINANCE_ALPHA;
    case FX_I8: return FX_BASE_INTENSITY;
    case FX_RGB565: return FX_BASE_RGB;
#if FX_CFG_DEPTH_TEXTURE
    /* DEPTH_TEXTURE_MODE: INTENSITY enters as RGBA (fx_texture_depth_mode) */
    case FX_DEPTH16:
    case FX_DEPTH24:
        return t->depth_mode == FX_DEPTH_MODE_LUMINANCE ? FX_BASE_LUMINANCE
               : t->depth_mode == FX_DEPTH_MODE_ALPHA ? FX_BASE_ALPHA : FX_BASE_RGBA;
#endif
    case FX_P4:
    case FX_P8: return t->palette_format == FX_RGB565 ? FX_BASE_RGB : FX_BASE_RGBA;
    default: return FX_BASE_RGBA;
    }
}

static void fx_palette_entry(const fx_texture *t, uint32_t index, uint8_t out[4])
{
    const uint8_t *p = (const uint8_t *)t->palette;
    if (t->palette_format == FX_RGB565) {
        fx_unpack565((uint32_t)p[2 * index] | (uint32_t)p[2 * index + 1] << 8, out);
    } else {
        memcpy(out, p + 4 * index, 4);
    }
}

#if FX_CFG_DEPTH_TEXTURE
/* A depth texel d (the texture's bits, largest value max) as DEPTH_TEXTURE_MODE gives
 * it: compared with ref (0 or 255) or itself rounded to 8 bits. */
static void fx_depth_texel(const fx_texture *t, uint32_t d, uint32_t max, uint32_t ref,
                           uint8_t out[4])
{
    /* d * 255 < 2^32 for d < 2^24 */
    uint8_t v = t->compare ? (fx_compare((uint8_t)(t->compare - 1u), ref, d) ? 255u : 0u)
                           : (uint8_t)((d * 255u + max / 2u) / max);
    out[0] = out[1] = out[2] = t->depth_mode == FX_DEPTH_MODE_ALPHA ? 0u : v;
    out[3] = t->depth_mode == FX_DEPTH_MODE_LUMINANCE ? 255u : v;
}
#endif

/* Texel (i, j) of a level as 8-bit RGBA, with GL's expansion of each base format
 * (table 3.20: L -> (L, L, L, 1), A -> (0, 0, 0, A), I -> (I, I, I, I), RGB -> (R, G,
 * B, 1)); ref is a depth texture's comparison value (fx_texture_sample). */
static FX_HOST_ALWAYS_INLINE void fx_texel(const fx_texture *t, const uint8_t *base,
                                           uint32_t row_bytes, uint32_t i, uint32_t j,
                                           uint32_t ref, uint8_t out[4])
{
    const uint8_t *row = base + j * row_bytes;
    uint32_t v;
#if !FX_CFG_DEPTH_TEXTURE
    (void)ref;   /* no depth textures: nothing compares */
#endif
    switch (t->format) {
#if FX_CFG_DEPTH_TEXTURE
    /* native-endian words, as the depth buffers they are copied from (levels aligned to
     * their word: fx_texel_aligned) */
    case FX_DEPTH16:
        fx_depth_texel(t, ((const uint16_t *)(const void *)row)[i], FX_DEPTH16_MAX, ref, out);
        break;
    case FX_DEPTH24:
        fx_depth_texel(t, ((const uint32_t *)(const void *)row)[i] & FX_DEPTH24_MAX, FX_DEPTH24_MAX,
                       ref, out);
        break;
#endif
    case FX_RGBA8888:
        /* byte by byte: -fno-builtin makes memcpy a call */
        out[0] = row[4 * i];
        out[1] = row[4 * i + 1];
        out[2] = row[4 * i + 2];
        out[3] = row[4 * i + 3];
        break;
    case FX_RGB565:
        fx_unpack565((uint32_t)row[2 * i] | (uint32_t)row[2 * i + 1] << 8, out);
        break;
    case FX_RGBA4444:
        v = (uint32_t)row[2 * i] | (uint32_t)row[2 * i + 1] << 8;
        out[0] = fx_expand4(v >> 12);
        out[1] = fx_expand4((v >> 8) & 15u);
        out[2] = fx_expand4((v >> 4) & 15u);
        out[3] = fx_expand4(v & 15u);
        break;
    case FX_RGBA5551:
        v = (uint32_t)row[2 * i] | (uint32_t)row[2 * i + 1] << 8;
        out[0] = fx_expand5(v >> 11);
        out[1] = fx_expand5((v >> 6) & 31u);
        out[2] = fx_expand5((v >> 1) & 31u);
        out[3] = (v & 1u) ? 255 : 0;
        break;
    case FX_L8:
        out[0] = out[1] = out[2] = row[i];
        out[3] = 255;
        break;
    case FX_A8:
        out[0] = out[1] = out[2] = 0;
        out[3] = row[i];
        break;
    case FX_LA88:
        out[0] = out[1] = out[2] = row[2 * i];
        out[3] = row[2 * i + 1];
        break;
    case FX_I8:
        out[0] = out[1] = out[2] = out[3] = row[i];
        break;
    case FX_P8:
        fx_palette_entry(t, row[i], out);
        break;
    default: /* FX_P4 */
        v = row[i >> 1];
        fx_palette_entry(t, (i & 1u) ? (v & 15u) : (v >> 4), out);
        break;
    }
}

/* Index i (any integer) into [0, size) by the wrap mode. */
static FX_HOST_ALWAYS_INLINE uint32_t fx_wrap(uint8_t mode, int32_t i, uint32_t size)
{
    int32_t n = (int32_t)size, m;
    switch (mode) {
    case 1: /* CLAMP_TO_EDGE */
        return (uint32_t)(i < 0 ? 0 : (i >= n ? n - 1 : i));
    case 2: /* MIRRORED_REPEAT */
        m = i % (2 * n);
        if (m < 0) m += 2 * n;
        return (uint32_t)(m < n ? m : 2 * n - 1 - m);
    default: /* REPEAT; powers of two take the mask */
        if ((size & (size - 1u)) == 0)
            return (uint32_t)i & (size - 1u);
        m = i % n;
        return (uint32_t)(m < 0 ? m + n : m);
    }
}

/* One level, NEAREST or LINEAR, at u, v in texels of that level (FX_UV_FRAC bits). */
static FX_HOST_ALWAYS_INLINE void fx_sample_level(const fx_texture *t, uint8_t level,
                                                  int linear, int32_t u, int32_t v,
                                                  uint32_t ref, uint32_t out[4])
{
    uint32_t w = fx_level_size(t->width, level), h = fx_level_size(t->height, level);
    uint32_t row_bytes = fx_texel_row_bytes((fx_format)t->format, (uint16_t)w);
    const uint8_t *base = (const uint8_t *)t->level[level];
    uint8_t c[4][4];
    uint32_t k;
    if (!linear) {
        fx_texel(t, base, row_bytes, fx_wrap(t->wrap_s, fx_shr32(u, FX_UV_FRAC), w),
                 fx_wrap(t->wrap_t, fx_shr32(v, FX_UV_FRAC), h), ref, c[0]);
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            out[k] = (uint32_t)c[0][k] << 8;
        return;
    }
    {
        /* GL: i0 = floor(u - 1/2), weight frac(u - 1/2); 12-bit weights */
        int32_t us = u - (1 << (FX_UV_FRAC - 1)), vs = v - (1 << (FX_UV_FRAC - 1));
        int32_t i0 = fx_shr32(us, FX_UV_FRAC), j0 = fx_shr32(vs, FX_UV_FRAC);
        uint32_t x0 = fx_wrap(t->wrap_s, i0, w), x1 = fx_wrap(t->wrap_s, i0 + 1, w);
        uint32_t y0 = fx_wrap(t->wrap_t, j0, h), y1 = fx_wrap(t->wrap_t, j0 + 1, h);
        uint32_t wt[4];
        fx_bilinear_weights((uint32_t)us, (uint32_t)vs, wt);
        fx_texel(t, base, row_bytes, x0, y0, ref, c[0]);
        fx_texel(t, base, row_bytes, x1, y0, ref, c[1]);
        fx_texel(t, base, row_bytes, x0, y1, ref, c[2]);
        fx_texel(t, base, row_bytes, x1, y1, ref, c[3]);
        fx_bilinear(c, wt, out);
    }
}

#if FX_CFG_DEPTH_TEXTURE
/* The shift that brings v > 0 below 2^30. */
static uint32_t fx_shift_to_30_bits(int64_t v)
{
    uint64_t hi = (uint64_t)v >> 30;
    return hi >> 32 ? 32u + fx_bits32((uint32_t)(hi >> 32)) : fx_bits32((uint32_t)hi);
}

/* v held within the int32 range. */
static int64_t fx_hold32(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : v);
}

/* The weights e_k (the areas of the sub-triangles opposite each vertex, from window
 * positions in 1/4096 pixel relative to the centre: below 2^26, products below 2^53)
 * times q_k = w_min / w_k (0.30) are the perspective-correct weights up to a common
 * factor; held within 2^30 at each step, and each sum of products of up to 2^31 by
 * 2^31 taken a quarter at a time, so nothing leaves int64. */
uint32_t fx_depth_ref(const fx_tri *t, uint32_t unit, int32_t x, int32_t y, uint32_t max)
{
    const int32_t one = (int32_t)1 << FX_VTX_FRAC, half = one / 2;
    int32_t dx[3], dy[3];
    int64_t e[3], sum, num = 0, den = 0;
    uint32_t k, sh;
    for (k = 0; k < 3; k++) {
        dx[k] = fx_shr32(t->v[k]->x - (x * one + half), 4);
        dy[k] = fx_shr32(t->v[k]->y - (y * one + half), 4);
    }
    for (k = 0; k < 3; k++) {
        uint32_t a = (k + 1u) % 3u, b = (k + 2u) % 3u;
        e[k] = (int64_t)dx[a] * dy[b] - (int64_t)dx[b] * dy[a];
    }
    sum = e[0] + e[1] + e[2];
    if (sum == 0)
        return 0;
    sh = fx_shift_to_30_bits(sum < 0 ? -sum : sum);
    for (k = 0; k < 3; k++)   /* covered pixels lie inside up to rounding: |e_k| ~ sum */
        e[k] = fx_hold32(fx_shr64(sum < 0 ? -e[k] : e[k], (unsigned)sh)) * t->q[k];
    sum = e[0] + e[1] + e[2];
    if (sum <= 0)
        return 0;
    sh = fx_shift_to_30_bits(sum);
    for (k = 0; k < 3; k++) {
        int64_t b = fx_hold32(fx_shr64(e[k], (unsigned)sh));
        num += fx_shr64(b * t->v[k]->tex[unit][2], 2);
        den += fx_shr64(b * t->v[k]->tex[unit][3], 2);
    }
    if (den < 0) {
        num = -num;
        den = -den;
    }
    if (den == 0 || num <= 0)
        return 0;
    if (num >= den)
        return max;
    /* 0 < num < den: both below 2^38, so num * max (max < 2^24) fits */
    while (den >= ((int64_t)1 << 38)) {
        num >>= 1;
        den >>= 1;
    }
    return (uint32_t)((num * (int64_t)max + den / 2) / den);
}
#endif

/* u, v at level 0 scaled to level l. */
static int32_t fx_at_level(int32_t u, uint8_t level)
{
    return fx_shr32(u, level);
}

void fx_texture_sample(const fx_texture *t, int32_t u, int32_t v, int32_t lod, uint32_t ref,
                       uint32_t out[4])
{
    uint8_t f = t->min_filter, last = (uint8_t)(t->levels - 1u);
    /* GL 3.8.8: magnification when lod <= c; c = 0.5 for LINEAR magnification with a
     * NEAREST_MIPMAP_* minification, else 0 */
    int32_t c = (t->mag_filter == FX_FILTER_LINEAR && (f == FX_FILTER_NEAREST_MIPMAP_NEAREST ||
                                                     f == FX_FILTER_NEAREST_MIPMAP_LINEAR))
                    ? (1 << (FX_LOD_FRAC - 1)) : 0;
    if (lod <= c) {
        fx_sample_level(t, 0, t->mag_filter == FX_FILTER_LINEAR, u, v, ref, out);
        return;
    }
    if (f == FX_FILTER_NEAREST || f == FX_FILTER_LINEAR) {
        fx_sample_level(t, 0, f == FX_FILTER_LINEAR, u, v, ref, out);
        return;
    }
    if (f == FX_FILTER_NEAREST_MIPMAP_NEAREST || f == FX_FILTER_LINEAR_MIPMAP_NEAREST) {
        /* MIPMAP_NEAREST: level ceil(lod + 1/2) - 1, i.e. lod rounded half down */
        int32_t d = (lod + (1 << (FX_LOD_FRAC - 1)) - 1) >> FX_LOD_FRAC;
        uint8_t l = (uint8_t)(d > last ? last : d);
        fx_sample_level(t, l, f == FX_FILTER_LINEAR_MIPMAP_NEAREST, fx_at_level(u, l),
                        fx_at_level(v, l), ref, out);
        return;
    }
    {
        /* MIPMAP_LINEAR: blend floor(lod) and the next level by frac(lod) */
        int32_t d = lod >> FX_LOD_FRAC;
        uint32_t frac = (uint32_t)lod & ((1u << FX_LOD_FRAC) - 1u), k;
        uint32_t lo[4], hi[4];
        int linear = f == FX_FILTER_LINEAR_MIPMAP_LINEAR;
        uint8_t l0 = (uint8_t)(d > last ? last : d);
        uint8_t l1 = (uint8_t)(d + 1 > last ? last : d + 1);
        fx_sample_level(t, l0, linear, fx_at_level(u, l0), fx_at_level(v, l0), ref, lo);
        if (l1 == l0 || frac == 0) {
            memcpy(out, lo, sizeof lo);
            return;
        }
        fx_sample_level(t, l1, linear, fx_at_level(u, l1), fx_at_level(v, l1), ref, hi);
        for (k = 0; k < 4; k++)
            out[k] = (lo[k] * ((1u << FX_LOD_FRAC) - frac) + hi[k] * frac +
                      (1u << (FX_LOD_FRAC - 1))) >> FX_LOD_FRAC;
    }
}

#else /* FX_CFG_TEXTURE == 0: the calls report that the feature is not built */

uint32_t fx_texture_bytes(fx_format format, uint16_t width, uint16_t height, uint8_t level)
{
    (void)format; (void)width; (void)height; (void)level;
    return 0;
}

fx_error fx_texture_init(fx_texture *tex, fx_format format, uint16_t width, uint16_t height,
                         const void *texels, uint32_t bytes)
{
    (void)tex; (void)format; (void)width; (void)height; (void)texels; (void)bytes;
    return FX_INVALID_OPERATION;
}

fx_error fx_texture_level(fx_texture *tex, uint8_t level, const void *texels, uint32_t bytes)
{
    (void)tex; (void)level; (void)texels; (void)bytes;
    return FX_INVALID_OPERATION;
}

fx_error fx_texture_palette(fx_texture *tex, fx_format format, uint16_t count,
                            const void *palette)
{
    (void)tex; (void)format; (void)count; (void)palette;
    return FX_INVALID_OPERATION;
}

fx_error fx_texture_filter(fx_texture *tex, fx_enum min_filter, fx_enum mag_filter)
{
    (void)tex; (void)min_filter; (void)mag_filter;
    return FX_INVALID_OPERATION;
}

fx_error fx_texture_wrap(fx_texture *tex, fx_enum wrap_s, fx_enum wrap_t)
{
    (void)tex; (void)wrap_s; (void)wrap_t;
    return FX_INVALID_OPERATION;
}

fx_error fx_texture_compare(fx_texture *tex, fx_enum mode, fx_enum func)
{
    (void)tex; (void)mode; (void)func;
    return FX_INVALID_OPERATION;
}

fx_error fx_texture_depth_mode(fx_texture *tex, fx_enum mode)
{
    (void)tex; (void)mode;
    return FX_INVALID_OPERATION;
}

#endif
