/* Fast textured spans (FX_CFG_FAST_SPANS 2): the common textured state, chosen once per
 * draw.  Unit 0 alone, REPLACE or MODULATE, an RGBA8888 or RGB565 texture whose sides
 * are powers of two, REPEAT on both axes, one filter for minification and
 * magnification (so no level of detail), no stencil, blending or logic op, a full
 * colour mask; fog, the alpha test and the depth test optional (fogged terrain,
 * billboards).
 *
 * fx_span_tex is the template: its contract is the general span's (span.c) for those
 * keys, with the colour format, the texture format and the filter as constant
 * arguments.  It repeats the general path's arithmetic step for step (fx_shade,
 * fx_texture_sample, fx_env_fixed in texture.c and texenv.c), so the bytes are the
 * same: tests/unit/test_raster.c and `make span-check` compare it with the general
 * path. */
#include "fx_span.h"
#include "fx_depth.h"
#include "fx_pixel.h"
#include "fx_texel.h"

#if FX_FAST_TEXTURED

/* Texel (i, j) as 8-bit RGBA, as texture.c's fx_texel expands the two formats; in
 * 32-bit values, which the blend below keeps in registers. */
static FX_ALWAYS_INLINE void fx_fetch(const uint8_t *level, uint32_t row_bytes, uint32_t i,
                                      uint32_t j, uint32_t tex_format, uint32_t out[4])
{
    const uint8_t *p = level + j * row_bytes;
    if (tex_format == FX_TEX_RGBA8888) {
        p += 4u * i;
        out[0] = p[0];
        out[1] = p[1];
        out[2] = p[2];
        out[3] = p[3];
    } else {
        uint32_t v = (uint32_t)p[2u * i] | (uint32_t)p[2u * i + 1u] << 8;
        out[0] = fx_expand5(v >> 11);
        out[1] = fx_expand6((v >> 5) & 63u);
        out[2] = fx_expand5(v & 31u);
        out[3] = 255u;
    }
}

/* Level 0 as the loop reads it, in locals: the colour stores go through bytes, which
 * could alias the texture and the raster as far as the compiler knows. */
typedef struct fx_fast_level {
    const uint8_t *texels;
    uint32_t wm, hm;            /* width - 1, height - 1: REPEAT on powers of two */
    uint32_t row_bytes;
} fx_fast_level;

/* The sample at u, v (FX_UV_FRAC fraction bits), 8.8 per channel.  Masking with
 * size - 1 is REPEAT on a power of two for any integer, so the shifts may be logical. */
static FX_ALWAYS_INLINE void fx_sample_fast(const fx_fast_level *lv, uint32_t u, uint32_t v,
                                            uint32_t tex_format, uint32_t linear, uint32_t out[4])
{
    uint32_t c[4], k;
    if (!linear) {
        fx_fetch(lv->texels, lv->row_bytes, (u >> FX_UV_FRAC) & lv->wm, (v >> FX_UV_FRAC) & lv->hm,
                 tex_format, out);
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            out[k] <<= 8;
        return;
    }
    {
        /* GL: i0 = floor(u - 1/2), weight frac(u - 1/2) */
        uint32_t us = u - (1u << (FX_UV_FRAC - 1)), vs = v - (1u << (FX_UV_FRAC - 1));
        uint32_t x0 = (us >> FX_UV_FRAC) & lv->wm, x1 = ((us >> FX_UV_FRAC) + 1u) & lv->wm;
        uint32_t y0 = (vs >> FX_UV_FRAC) & lv->hm, y1 = ((vs >> FX_UV_FRAC) + 1u) & lv->hm;
        uint32_t w[4], i;
        fx_bilinear_weights(us, vs, w);
        /* fx_bilinear on 32-bit texels, one texel at a time (integer sums in any order) */
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            out[k] = 1u << 15;
        FX_UNROLL4
        for (i = 0; i < 4; i++) {
            fx_fetch(lv->texels, lv->row_bytes, (i & 1u) ? x1 : x0, (i & 2u) ? y1 : y0, tex_format, c);
            FX_UNROLL4
            for (k = 0; k < 4; k++)
                out[k] += c[k] * w[i];
        }
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            out[k] >>= 16;
    }
}

/* REPLACE of an RGB565 texture, NEAREST, onto a 565 target with no fog or alpha test:
 * the general path expands the texel to 8 bits by bit replication and packs it back,
 * which gives the texel's own 5 and 6 bits (tests/unit/test_pixel.c checks every
 * value), and an RGB texture leaves alpha, which 565 does not store.  So the pixel is
 * the texel, copied.  depth_bits, func and write as in fx_span_fast_loop (span.c). */
static FX_ALWAYS_INLINE void fx_span_copy565(const fx_raster *r, const fx_frag_run *run, fx_format f,
                                             uint32_t depth_bits, uint32_t func, uint32_t write,
                                             uint32_t persp)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    uint8_t *crow = r->color + row * r->color_stride;
    uint8_t *drow = depth_bits ? r->depth + row * r->depth_stride : NULL;
    const fx_texture *t = &r->st->unit[0].tex;
    const uint8_t *texels = (const uint8_t *)t->level[0];
    uint32_t wm = (uint32_t)t->width - 1u, hm = (uint32_t)t->height - 1u;
    uint32_t shift = fx_bits32(wm);   /* log2 of the width, a power of two */
    uint8_t depth_func = func == FX_CMP_RUNTIME ? r->depth_func : (uint8_t)func;
    uint8_t depth_write = func == FX_CMP_RUNTIME ? r->depth_write : (uint8_t)write;
    uint32_t z = (uint32_t)run->z, dz = (uint32_t)run->dz, q = run->q, dq = run->dq;
    uint32_t u = (uint32_t)run->u[0], du = (uint32_t)run->du[0];
    uint32_t v = (uint32_t)run->v[0], dv = (uint32_t)run->dv[0];
    int32_t x = run->x, end = run->x + run->n;
    for (; x < end; x++) {
        uint32_t tu = u, tv = v;
        if (persp) {
            uint32_t rq = fx_persp_recip_held(q);
            tu = (uint32_t)fx_persp_value((int32_t)u, rq);
            tv = (uint32_t)fx_persp_value((int32_t)v, rq);
        }
        if (depth_bits == 0 || fx_depth_test(drow, x, z, depth_bits, depth_func, depth_write)) {
            uint32_t i = ((tv >> FX_UV_FRAC) & hm) << shift | ((tu >> FX_UV_FRAC) & wm);
            fx_store565(f, crow + 2u * (uint32_t)x, fx_load565(FX_RGB565, texels + 2u * i));
        }
        z += dz;
        q += dq;
        u += du;
        v += dv;
    }
}

/* The copy's instances: perspective or not; no depth test, D16 LESS, or depth read at
 * run time. */
static FX_ALWAYS_INLINE void fx_span_copy(const fx_raster *r, const fx_frag_run *run, fx_format f)
{
    uint32_t depth_bits = r->depth_test ? r->depth_bits : 0u;
    if (depth_bits == 16u && r->depth_func == FX_CMP_LESS && r->depth_write) {
        if (run->persp) fx_span_copy565(r, run, f, 16u, FX_CMP_LESS, 1u, 1u);
        else fx_span_copy565(r, run, f, 16u, FX_CMP_LESS, 1u, 0u);
    } else if (depth_bits == 0u) {
        if (run->persp) fx_span_copy565(r, run, f, 0u, FX_CMP_RUNTIME, 0u, 1u);
        else fx_span_copy565(r, run, f, 0u, FX_CMP_RUNTIME, 0u, 0u);
    } else if (depth_bits == 16u) {
        fx_span_copy565(r, run, f, 16u, FX_CMP_RUNTIME, 0u, run->persp);
    } else {
        fx_span_copy565(r, run, f, 24u, FX_CMP_RUNTIME, 0u, run->persp);
    }
}

/* The environment's mode as fx_tex_pixels takes it: REPLACE and MODULATE as constants
 * (the host's instances, FX_HOST_SPEED), or read from the unit at run time. */
#define FX_TEX_REPLACE 0u
#define FX_TEX_MODULATE 1u
#define FX_TEX_MODE_RUNTIME 2u

static FX_ALWAYS_INLINE void fx_tex_pixels(const fx_raster *r, const fx_frag_run *run, fx_format f,
                                           uint32_t tex_format, uint32_t linear, uint32_t mode)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    uint8_t *crow = r->color + row * r->color_stride;
    uint8_t *drow = r->depth_test ? r->depth + row * r->depth_stride : NULL;
    uint32_t depth_bits = r->depth_test ? r->depth_bits : 0u;
    const fx_texture *t = &r->st->unit[0].tex;
    fx_fast_level lv;
    /* the state the loop tests, in locals (see fx_fast_level) */
    int modulate = mode == FX_TEX_MODE_RUNTIME ? r->st->unit[0].mode == FX_ENV_MODULATE
                                               : mode == FX_TEX_MODULATE;
    uint8_t depth_func = r->depth_func, depth_write = r->depth_write;
    uint8_t alpha_test = r->alpha_test, alpha_func = r->st->alpha_func;
    uint8_t alpha_ref = r->st->alpha_ref, fogged = r->fog;
    uint32_t z = (uint32_t)run->z, dz = (uint32_t)run->dz;
    uint32_t q = run->q, dq = run->dq, persp = run->persp;
    uint32_t u = (uint32_t)run->u[0], du = (uint32_t)run->du[0];
    uint32_t v = (uint32_t)run->v[0], dv = (uint32_t)run->dv[0];
    int32_t c[4], dc[4], x = run->x, end = run->x + run->n, k, fog = run->fog, dfog = run->dfog;
    if (tex_format == FX_TEX_RGB565 && !linear && fx_bytes_per_pixel(f) == 2u && !modulate &&
        !fogged && !alpha_test) {
        fx_span_copy(r, run, f);
        return;
    }
    lv.texels = (const uint8_t *)t->level[0];
    lv.wm = (uint32_t)t->width - 1u;
    lv.hm = (uint32_t)t->height - 1u;
    lv.row_bytes = (uint32_t)t->width * (tex_format == FX_TEX_RGBA8888 ? 4u : 2u);
    FX_UNROLL4
    for (k = 0; k < 4; k++) {
        c[k] = run->c[k];
        dc[k] = run->dc[k];
    }
    for (; x < end; x++) {
        uint32_t texel[4], out[4];
        uint8_t rgba[4];
        if (persp) {
            uint32_t rq = fx_persp_recip_held(q);
            fx_sample_fast(&lv, (uint32_t)fx_persp_value((int32_t)u, rq),
                           (uint32_t)fx_persp_value((int32_t)v, rq), tex_format, linear, texel);
        } else {
            fx_sample_fast(&lv, u, v, tex_format, linear, texel);
        }
        FX_UNROLL4
        for (k = 0; k < 3; k++) {
            uint32_t primary = (uint32_t)(c[k] + 128) >> 8;
            out[k] = modulate ? fx_mul88(primary, texel[k]) : texel[k];
        }
        /* an RGB texture leaves alpha to the primary colour in both modes */
        out[3] = (uint32_t)(c[3] + 128) >> 8;
        if (tex_format == FX_TEX_RGBA8888)
            out[3] = modulate ? fx_mul88(out[3], texel[3]) : texel[3];
#if FX_CFG_FOG
        if (fogged)
            fx_fog_apply(r->st, fog, out);
#endif
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            rgba[k] = (uint8_t)((out[k] + 128u) >> 8);
        /* the alpha test first: a fragment it rejects leaves the depth buffer alone */
        if ((!alpha_test || fx_compare(alpha_func, rgba[3], alpha_ref)) &&
            (depth_bits == 0 || fx_depth_test(drow, x, z, depth_bits, depth_func, depth_write)))
            fx_pixel_store(f, crow, x, rgba);
        z += dz;
        q += dq;
        u += du;
        v += dv;
        fog += dfog;
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            c[k] += dc[k];
    }
    (void)fogged;
}

/* The template's instances: in the host's speed builds REPLACE and MODULATE as
 * constants, so the environment leaves the pixel loop; one instance reading the mode
 * otherwise. */
static FX_ALWAYS_INLINE void fx_span_tex(const fx_raster *r, const fx_frag_run *run, fx_format f,
                                         uint32_t tex_format, uint32_t linear)
{
#if FX_HOST_SPEED
    if (r->st->unit[0].mode == FX_ENV_MODULATE)
        fx_tex_pixels(r, run, f, tex_format, linear, FX_TEX_MODULATE);
    else
        fx_tex_pixels(r, run, f, tex_format, linear, FX_TEX_REPLACE);
#else
    fx_tex_pixels(r, run, f, tex_format, linear, FX_TEX_MODE_RUNTIME);
#endif
}

/* One function per colour format whose switch is the textured case list
 * (FX_TEXTURED_CASES), each case an instance of the template in a function of its own:
 * the stack holds one instance's frame, not the largest of all (docs/embedded.md).
 * FX_SPAN_FORMAT and FX_SPAN_PREFIX name the format while its functions are expanded. */
#define FX_CAT2(a, b) a##b
#define FX_CAT(a, b) FX_CAT2(a, b)
#define FX_TEX_CASE_FUNCTION(name, tf, linear) \
    static FX_NOINLINE void FX_CAT(FX_SPAN_PREFIX, name)(const fx_raster *r, const fx_frag_run *run) \
    { \
        fx_span_tex(r, run, FX_SPAN_FORMAT, tf, linear); \
    }
#define FX_TEX_INSTANCE(name, tf, linear) \
    case name: FX_CAT(FX_SPAN_PREFIX, name)(r, run); break;
#define FX_TEX_FORMAT_FUNCTION(function) \
    FX_TEXTURED_CASES(FX_TEX_CASE_FUNCTION) \
    static void function(const fx_raster *r, const fx_frag_run *run) \
    { \
        switch (r->fast_case) { \
        FX_TEXTURED_CASES(FX_TEX_INSTANCE) \
        default: break; \
        } \
    }
#define FX_SPAN_FORMAT FX_RGB565_BE
#define FX_SPAN_PREFIX fx_tex_565be_
FX_TEX_FORMAT_FUNCTION(fx_span_tex_565be)
#undef FX_SPAN_FORMAT
#undef FX_SPAN_PREFIX
#if FX_FAST_FORMATS == 4
#define FX_SPAN_FORMAT FX_RGB565
#define FX_SPAN_PREFIX fx_tex_565_
FX_TEX_FORMAT_FUNCTION(fx_span_tex_565)
#undef FX_SPAN_FORMAT
#undef FX_SPAN_PREFIX
#define FX_SPAN_FORMAT FX_RGBA8888
#define FX_SPAN_PREFIX fx_tex_8888_
FX_TEX_FORMAT_FUNCTION(fx_span_tex_8888)
#undef FX_SPAN_FORMAT
#undef FX_SPAN_PREFIX
#define FX_SPAN_FORMAT FX_XRGB8888
#define FX_SPAN_PREFIX fx_tex_x888_
FX_TEX_FORMAT_FUNCTION(fx_span_tex_x888)
#undef FX_SPAN_FORMAT
#undef FX_SPAN_PREFIX
#endif

void fx_span_textured(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->color_format) {
#if FX_FAST_FORMATS == 4
    case FX_RGB565: fx_span_tex_565(r, run); break;
    case FX_RGBA8888: fx_span_tex_8888(r, run); break;
    case FX_XRGB8888: fx_span_tex_x888(r, run); break;
#endif
    default: fx_span_tex_565be(r, run); break;
    }
}

static int fx_pow2(uint32_t n)
{
    return (n & (n - 1u)) == 0;
}

int fx_textured_case(const fx_raster *r)
{
    const struct fx_texunit *u = &r->st->unit[0];
    const fx_texture *t = &u->tex;
    uint32_t tex_format;
    if (r->texturing != 1u || (r->tex_lod & 1u) || u->mode > FX_ENV_MODULATE ||
        t->wrap_s != FX_WRAP_REPEAT || t->wrap_t != FX_WRAP_REPEAT ||
        t->mag_filter > FX_FILTER_LINEAR || !fx_pow2(t->width) || !fx_pow2(t->height))
        return -1;
    if (t->format == FX_RGBA8888)
        tex_format = FX_TEX_RGBA8888;
    else if (t->format == FX_RGB565)
        tex_format = FX_TEX_RGB565;
    else
        return -1;
#define FX_TEX_MATCH(name, tf, linear) \
    if ((tf) == tex_format && (linear) == t->mag_filter) return name;
    FX_TEXTURED_CASES(FX_TEX_MATCH)
#undef FX_TEX_MATCH
    return -1;
}

#endif
