/* Span functions: the per-fragment work, and the choice of one per draw.
 *
 * The whole fragment state that matters to a span is packed into one key (FX_KEY_*),
 * built once per draw; fx_pick_span maps it to a specialised span where one exists, and
 * fx_span_general, which handles every state, stands behind them.  Every specialised
 * span must give the same bytes as the general one.  Dispatch is by switch, with direct
 * calls only, so the static stack bound follows every path.
 */
#include <string.h>
#include "fx_internal.h"
#include "fx_pixel.h"
#include "fx_depth.h"

#define FX_KEY_FORMAT_MASK 0x0007u   /* colour format, 1..4 */
#define FX_KEY_DEPTH 0x0008u         /* depth test on with a depth buffer */
#define FX_KEY_DEPTH16 0x0010u       /* the depth buffer is 16-bit */
#define FX_KEY_DEPTH_WRITE 0x0020u
#define FX_KEY_FUNC_SHIFT 6          /* 3 bits: depth function */
#define FX_KEY_FULL_MASK 0x0200u     /* colour mask all on */
#define FX_KEY_VARYING 0x0400u       /* colour varies along spans */
#define FX_KEY_ALPHA 0x0800u         /* alpha test on */
#define FX_KEY_STENCIL 0x1000u       /* stencil test on with a stencil buffer */
#define FX_KEY_BLEND 0x2000u         /* blending on (and no logic op) */
#define FX_KEY_LOGIC 0x4000u         /* logic op on */
#define FX_KEY_TEXTURE 0x8000u       /* some unit samples */
#define FX_KEY_FOG 0x10000u          /* fog on */
#define FX_KEY_BLEND_SHIFT 17        /* 2 bits: blend class, FX_BLEND_* below */

/* Blend states with a specialised span: SRC_ALPHA / ONE_MINUS_SRC_ALPHA and ONE / ONE,
 * both with ADD, on colour and alpha alike. */
#define FX_BLEND_OTHER 0u
#define FX_BLEND_ALPHA 1u
#define FX_BLEND_ADDITIVE 2u

/* ---- spans ---------------------------------------------------------------------- */

static uint8_t *fx_color_row(const fx_raster *r, int32_t y)
{
    return r->color + (uint32_t)(r->height - 1 - y) * r->color_stride;
}

static void fx_rgba8_of(const int32_t c[4], uint8_t out[4])
{
    out[0] = (uint8_t)((uint32_t)(c[0] + 0x8000) >> 16);
    out[1] = (uint8_t)((uint32_t)(c[1] + 0x8000) >> 16);
    out[2] = (uint8_t)((uint32_t)(c[2] + 0x8000) >> 16);
    out[3] = (uint8_t)((uint32_t)(c[3] + 0x8000) >> 16);
}

/* Stencil test, depth test (drow NULL and depth_bits 0 without one) and the stencil
 * operation their outcome selects, for one fragment; 1 if it lives on. */
static FX_ALWAYS_INLINE int fx_stencil_depth(const fx_raster *r, uint32_t row, int32_t x,
                                             uint32_t z, uint8_t *drow, uint32_t depth_bits,
                                             int back)
{
#if FX_CFG_STENCIL
    const struct fx_stencil_face *sf = &r->sd.face[back];
    uint32_t sv = fx_stencil_read(&r->stencil, row, x);
    uint8_t op;
    int live = 0;
    if (!fx_stencil_pass(sf, sv))
        op = sf->sfail;
    else if (depth_bits != 0 && !fx_depth_stage(r, drow, x, z, depth_bits))
        op = sf->dpfail;
    else {
        op = sf->dppass;
        live = 1;
    }
    if (op != 0)
        fx_stencil_write(&r->stencil, row, x, fx_stencil_apply(op, sv, sf->ref, r->sd.max),
                         sf->write_mask);
    return live;
#else
    /* without stencil (FX_CFG_STENCIL 0) the test never runs: only depth remains */
    (void)row;
    (void)back;
    return depth_bits == 0 || fx_depth_stage(r, drow, x, z, depth_bits);
#endif
}

/* One fragment through alpha test, stencil, depth, blend, logic op and colour mask,
 * in GL order.  row is the fragment's memory row. */
static void fx_fragment(const fx_raster *r, uint32_t row, int32_t x, uint32_t z, int back,
                        uint8_t rgba[4])
{
    if (r->alpha_test && !fx_compare(r->st->alpha_func, rgba[3], r->st->alpha_ref))
        return;
    if (r->stencil_test) {
        if (!fx_stencil_depth(r, row, x, z, r->depth_test ? r->depth + row * r->depth_stride : NULL,
                              r->depth_test ? r->depth_bits : 0u, back))
            return;
    } else if (r->depth_test &&
               !fx_depth_stage(r, r->depth + row * r->depth_stride, x, z, r->depth_bits)) {
        return;
    }
#if FX_CFG_BLEND
    if (r->blend || r->logic_op) {
        uint8_t dst[4], out[4];
        uint8_t *crow = r->color + row * r->color_stride;
        fx_pixel_load(r->color_format, crow, x, dst);
        if (r->logic_op)
            fx_logic(r->st->logic_op, rgba, dst, out);
        else
            fx_blend(r->st, rgba, dst, out);
        fx_pixel_store_masked(r->color_format, crow, x, out, r->color_mask);
        return;
    }
#endif
    fx_pixel_store_masked(r->color_format, r->color + row * r->color_stride, x, rgba,
                          r->color_mask);
}

/* Texturing and fog of one fragment: the primary colour c (8.16) through each enabled
 * unit's environment, then fog, rounded once to 8 bits. */
static void fx_shade(const fx_raster *r, const int32_t c[4], const uint32_t *u,
                     const uint32_t *v, const int32_t *lod, int32_t fog, uint8_t rgba[4])
{
    fx_env_inputs in;
    uint32_t k, unit;
    for (k = 0; k < 4; k++)
        in.primary[k] = in.previous[k] = (uint32_t)(c[k] + 128) >> 8;
#if FX_CFG_TEXTURE
    for (unit = 0; unit < FX_TEXTURE_UNITS; unit++)
        if (r->texturing & (1u << unit))
            fx_texture_sample(&r->st->unit[unit].tex, (int32_t)u[unit], (int32_t)v[unit],
                              lod[unit], in.texel[unit]);
    for (unit = 0; unit < FX_TEXTURE_UNITS; unit++)
        if (r->texturing & (1u << unit))
            fx_texenv_apply(&r->st->unit[unit], unit, r->tex_base[unit], &in);
#else
    (void)r; (void)unit; (void)u; (void)v; (void)lod;
#endif
#if FX_CFG_FOG
    if (r->fog)
        fx_fog_apply(r->st, fog, in.previous);
#else
    (void)fog;
#endif
    for (k = 0; k < 4; k++)
        rgba[k] = (uint8_t)((in.previous[k] + 128u) >> 8);
}

/* Handles every state. */
static void fx_span_general(const fx_raster *r, const fx_frag_run *run)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    /* z and texel coordinates step in unsigned arithmetic: the step after the last
     * pixel may leave their range. */
    uint32_t z = (uint32_t)run->z, u[FX_TEXTURE_UNITS], v[FX_TEXTURE_UNITS];
    int32_t c[4], lod[FX_TEXTURE_UNITS], fog = run->fog, i, k;
    uint8_t rgba[4];
    for (k = 0; k < 4; k++)
        c[k] = run->c[k];
    for (k = 0; k < FX_TEXTURE_UNITS; k++) {
        u[k] = (uint32_t)run->u[k];
        v[k] = (uint32_t)run->v[k];
        lod[k] = run->lod[k];
    }
    for (i = 0; i < run->n; i++) {
        if (r->texturing || r->fog)
            fx_shade(r, c, u, v, lod, fog, rgba);
        else
            fx_rgba8_of(c, rgba);
        fx_fragment(r, row, run->x + i, z, run->back, rgba);
        z += (uint32_t)run->dz;
        for (k = 0; k < 4; k++)
            c[k] += run->dc[k];
        for (k = 0; k < FX_TEXTURE_UNITS; k++) {
            u[k] += (uint32_t)run->du[k];
            v[k] += (uint32_t)run->dv[k];
            lod[k] += run->dlod[k];
        }
        fog += run->dfog;
    }
}

/* Constant colour, no depth test, all channels written: a fill. */
static void fx_span_fill(const fx_raster *r, const fx_frag_run *run)
{
    uint8_t rgba[4];
    fx_rgba8_of(run->c, rgba);
    fx_pixel_fill(r->color_format, fx_color_row(r, run->y), run->x, run->n, rgba);
}

/* ---- specialised spans ------------------------------------------------------------
 * fx_span_fast is the template: it is written once and each case below inlines it with
 * constant arguments, so the compiler folds away every test on them.  Its contract: the
 * key has no logic op or texturing, the colour mask is full; the alpha test and fog
 * only with extras = 1 (case 11, FX_FAST_ALPHA and FX_FAST_FOG), as run-time branches;
 * depth_bits (0: no depth test, 16 or 24), blend (FX_BLEND_* but OTHER; 0: none) and
 * stencil (1: the stencil test is on) are the draw's.  The depth function and depth writes stay run-time values. */

#define FX_FAST_ALPHA (FX_CFG_FAST_SPANS >= 2)
#define FX_FAST_FOG (FX_CFG_FAST_SPANS >= 2 && FX_CFG_FOG)

#if FX_FAST_FOG
/* A fogged untextured fragment as fx_shade makes it: the colour in 8.8, fog, rounded. */
static FX_ALWAYS_INLINE void fx_fog_fast(const fx_raster *r, const int32_t c[4], int32_t fog,
                                         uint8_t rgba[4])
{
    uint32_t p[4], k;
    for (k = 0; k < 4; k++)
        p[k] = (uint32_t)(c[k] + 128) >> 8;
    fx_fog_apply(r->st, fog, p);
    for (k = 0; k < 4; k++)
        rgba[k] = (uint8_t)((p[k] + 128u) >> 8);
}
#endif

#if FX_CFG_FAST_SPANS >= 1
static uint8_t fx_blend_fast(uint32_t blend, uint32_t s, uint32_t a, uint32_t d)
{
    uint32_t t;
    if (blend == FX_BLEND_ADDITIVE)
        return (uint8_t)(s + d > 255u ? 255u : s + d);
    /* round((s a + d (255 - a)) / 255), as fx_blend computes it */
    t = s * a + d * (255u - a) + 128u;
    return (uint8_t)((t + (t >> 8)) >> 8);
}
#endif

#if FX_CFG_FAST_SPANS >= 1
static FX_ALWAYS_INLINE void fx_span_fast(const fx_raster *r, const fx_frag_run *run, fx_format f,
                                uint32_t depth_bits, uint32_t blend, uint32_t stencil,
                                uint32_t extras)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    uint8_t *crow = r->color + row * r->color_stride;
    uint8_t *drow = depth_bits ? r->depth + row * r->depth_stride : NULL;
    /* locals: the stores below could alias the run as far as the compiler knows */
    uint32_t z = (uint32_t)run->z, dz = (uint32_t)run->dz;
    int32_t c[4], dc[4], x = run->x, end = run->x + run->n, k, fog = run->fog;
    uint8_t rgba[4];
    for (k = 0; k < 4; k++) {
        c[k] = run->c[k];
        dc[k] = run->dc[k];
    }
    for (; x < end; x++) {
        int live = 1;
        if (extras) {
            /* the colour first: the alpha test rejects before depth and stencil */
#if FX_FAST_FOG
            if (r->fog)
                fx_fog_fast(r, c, fog, rgba);
            else
#endif
                fx_rgba8_of(c, rgba);
            live = !r->alpha_test || fx_compare(r->st->alpha_func, rgba[3], r->st->alpha_ref);
        }
        if (live)
            live = stencil ? fx_stencil_depth(r, row, x, z, drow, depth_bits, run->back)
                           : (depth_bits == 0 || fx_depth_stage(r, drow, x, z, depth_bits));
        if (live) {
            if (!extras)
                fx_rgba8_of(c, rgba);
            if (blend) {
                uint8_t dst[4];
                fx_pixel_load(f, crow, x, dst);
                rgba[0] = fx_blend_fast(blend, rgba[0], rgba[3], dst[0]);
                rgba[1] = fx_blend_fast(blend, rgba[1], rgba[3], dst[1]);
                rgba[2] = fx_blend_fast(blend, rgba[2], rgba[3], dst[2]);
                rgba[3] = fx_blend_fast(blend, rgba[3], rgba[3], dst[3]);
            }
            fx_pixel_store_masked(f, crow, x, rgba, 0xF);
        }
        z += dz;
        c[0] += dc[0];
        c[1] += dc[1];
        c[2] += dc[2];
        c[3] += dc[3];
        if (extras)
            fog += run->dfog;
    }
}

#if FX_CFG_FAST_SPANS >= 2
/* Case 11 of every format: the alpha test or fog on, with the depth, stencil and blend
 * classes read at run time (one instance per format, not one per class). */
static FX_ALWAYS_INLINE void fx_span_fast_extras(const fx_raster *r, const fx_frag_run *run,
                                                 fx_format f)
{
    uint32_t blend = r->blend ? (r->key >> FX_KEY_BLEND_SHIFT) & 3u : 0u;
    fx_span_fast(r, run, f, r->depth_test ? r->depth_bits : 0u, blend, r->stencil_test, 1);
}
#endif
#endif

/* One function per colour format, its cases (depth class * 3 + blend class, then 9 and
 * 10 for stencil with D16 or D24, opaque, and 11 for the alpha test or fog) each an
 * inlined instance of the template: direct calls only, no table of pointers. */
#if FX_CFG_FAST_SPANS >= 2
static void fx_span_fast_565(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->fast_case) {
    case 0: fx_span_fast(r, run, FX_RGB565, 0, 0, 0, 0); break;
    case 1: fx_span_fast(r, run, FX_RGB565, 0, FX_BLEND_ALPHA, 0, 0); break;
    case 2: fx_span_fast(r, run, FX_RGB565, 0, FX_BLEND_ADDITIVE, 0, 0); break;
    case 3: fx_span_fast(r, run, FX_RGB565, 16, 0, 0, 0); break;
    case 4: fx_span_fast(r, run, FX_RGB565, 16, FX_BLEND_ALPHA, 0, 0); break;
    case 5: fx_span_fast(r, run, FX_RGB565, 16, FX_BLEND_ADDITIVE, 0, 0); break;
    case 6: fx_span_fast(r, run, FX_RGB565, 24, 0, 0, 0); break;
    case 7: fx_span_fast(r, run, FX_RGB565, 24, FX_BLEND_ALPHA, 0, 0); break;
    case 8: fx_span_fast(r, run, FX_RGB565, 24, FX_BLEND_ADDITIVE, 0, 0); break;
#if FX_CFG_STENCIL
    case 9: fx_span_fast(r, run, FX_RGB565, 16, 0, 1, 0); break;
    case 10: fx_span_fast(r, run, FX_RGB565, 24, 0, 1, 0); break;
#endif
#if FX_CFG_FAST_SPANS >= 2
    case 11: fx_span_fast_extras(r, run, FX_RGB565); break;
#endif
    default: break;
    }
}
#endif

#if FX_CFG_FAST_SPANS >= 1
static void fx_span_fast_565be(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->fast_case) {
    case 0: fx_span_fast(r, run, FX_RGB565_BE, 0, 0, 0, 0); break;
    case 1: fx_span_fast(r, run, FX_RGB565_BE, 0, FX_BLEND_ALPHA, 0, 0); break;
    case 2: fx_span_fast(r, run, FX_RGB565_BE, 0, FX_BLEND_ADDITIVE, 0, 0); break;
    case 3: fx_span_fast(r, run, FX_RGB565_BE, 16, 0, 0, 0); break;
    case 4: fx_span_fast(r, run, FX_RGB565_BE, 16, FX_BLEND_ALPHA, 0, 0); break;
    case 5: fx_span_fast(r, run, FX_RGB565_BE, 16, FX_BLEND_ADDITIVE, 0, 0); break;
    case 6: fx_span_fast(r, run, FX_RGB565_BE, 24, 0, 0, 0); break;
    case 7: fx_span_fast(r, run, FX_RGB565_BE, 24, FX_BLEND_ALPHA, 0, 0); break;
    case 8: fx_span_fast(r, run, FX_RGB565_BE, 24, FX_BLEND_ADDITIVE, 0, 0); break;
#if FX_CFG_STENCIL
    case 9: fx_span_fast(r, run, FX_RGB565_BE, 16, 0, 1, 0); break;
    case 10: fx_span_fast(r, run, FX_RGB565_BE, 24, 0, 1, 0); break;
#endif
#if FX_CFG_FAST_SPANS >= 2
    case 11: fx_span_fast_extras(r, run, FX_RGB565_BE); break;
#endif
    default: break;
    }
}
#endif

#if FX_CFG_FAST_SPANS >= 2
static void fx_span_fast_8888(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->fast_case) {
    case 0: fx_span_fast(r, run, FX_RGBA8888, 0, 0, 0, 0); break;
    case 1: fx_span_fast(r, run, FX_RGBA8888, 0, FX_BLEND_ALPHA, 0, 0); break;
    case 2: fx_span_fast(r, run, FX_RGBA8888, 0, FX_BLEND_ADDITIVE, 0, 0); break;
    case 3: fx_span_fast(r, run, FX_RGBA8888, 16, 0, 0, 0); break;
    case 4: fx_span_fast(r, run, FX_RGBA8888, 16, FX_BLEND_ALPHA, 0, 0); break;
    case 5: fx_span_fast(r, run, FX_RGBA8888, 16, FX_BLEND_ADDITIVE, 0, 0); break;
    case 6: fx_span_fast(r, run, FX_RGBA8888, 24, 0, 0, 0); break;
    case 7: fx_span_fast(r, run, FX_RGBA8888, 24, FX_BLEND_ALPHA, 0, 0); break;
    case 8: fx_span_fast(r, run, FX_RGBA8888, 24, FX_BLEND_ADDITIVE, 0, 0); break;
#if FX_CFG_STENCIL
    case 9: fx_span_fast(r, run, FX_RGBA8888, 16, 0, 1, 0); break;
    case 10: fx_span_fast(r, run, FX_RGBA8888, 24, 0, 1, 0); break;
#endif
#if FX_CFG_FAST_SPANS >= 2
    case 11: fx_span_fast_extras(r, run, FX_RGBA8888); break;
#endif
    default: break;
    }
}
#endif

#if FX_CFG_FAST_SPANS >= 2
static void fx_span_fast_x888(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->fast_case) {
    case 0: fx_span_fast(r, run, FX_XRGB8888, 0, 0, 0, 0); break;
    case 1: fx_span_fast(r, run, FX_XRGB8888, 0, FX_BLEND_ALPHA, 0, 0); break;
    case 2: fx_span_fast(r, run, FX_XRGB8888, 0, FX_BLEND_ADDITIVE, 0, 0); break;
    case 3: fx_span_fast(r, run, FX_XRGB8888, 16, 0, 0, 0); break;
    case 4: fx_span_fast(r, run, FX_XRGB8888, 16, FX_BLEND_ALPHA, 0, 0); break;
    case 5: fx_span_fast(r, run, FX_XRGB8888, 16, FX_BLEND_ADDITIVE, 0, 0); break;
    case 6: fx_span_fast(r, run, FX_XRGB8888, 24, 0, 0, 0); break;
    case 7: fx_span_fast(r, run, FX_XRGB8888, 24, FX_BLEND_ALPHA, 0, 0); break;
    case 8: fx_span_fast(r, run, FX_XRGB8888, 24, FX_BLEND_ADDITIVE, 0, 0); break;
#if FX_CFG_STENCIL
    case 9: fx_span_fast(r, run, FX_XRGB8888, 16, 0, 1, 0); break;
    case 10: fx_span_fast(r, run, FX_XRGB8888, 24, 0, 1, 0); break;
#endif
#if FX_CFG_FAST_SPANS >= 2
    case 11: fx_span_fast_extras(r, run, FX_XRGB8888); break;
#endif
    default: break;
    }
}
#endif

void fx_span(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->span_kind) {
    case FX_SPAN_FILL: fx_span_fill(r, run); break;
#if FX_CFG_FAST_SPANS >= 1
    case FX_SPAN_FAST: {
        switch (r->color_format) {
#if FX_CFG_FAST_SPANS >= 2
        case FX_RGB565: fx_span_fast_565(r, run); break;
        case FX_RGBA8888: fx_span_fast_8888(r, run); break;
        case FX_XRGB8888: fx_span_fast_x888(r, run); break;
#endif
        default: fx_span_fast_565be(r, run); break;
        }
        break;
    }
#endif
#if FX_CFG_FAST_SPANS >= 2 && FX_CFG_TEXTURE
    case FX_SPAN_TEXTURED: fx_span_textured(r, run); break;
#endif
    default: fx_span_general(r, run); break;
    }
}

/* Keys the fast spans handle: no logic op or texturing, and a full colour mask; stencil
 * with depth and no blending (constant colour without depth, blending, alpha test or
 * fog is a plain fill); the alpha test and fog only where FX_FAST_ALPHA and FX_FAST_FOG
 * (FX_CFG_FAST_SPANS 2: the size builds keep their spans small). */
#define FX_FAST_MASK (FX_KEY_LOGIC | FX_KEY_TEXTURE | FX_KEY_FULL_MASK | \
                      (FX_FAST_ALPHA ? 0u : FX_KEY_ALPHA) | (FX_FAST_FOG ? 0u : FX_KEY_FOG))

/* The colour formats with fast spans in this build (FX_CFG_FAST_SPANS). */
static int fx_fast_format(uint32_t format)
{
#if FX_CFG_FAST_SPANS >= 2
    (void)format;
    return 1;
#elif FX_CFG_FAST_SPANS == 1
    return format == (uint32_t)FX_RGB565_BE;
#else
    (void)format;
    return 0;
#endif
}

/* Chooses the span for the key: r->span_kind, and r->fast_case for the fast ones. */
static void fx_pick_span(fx_raster *r, uint32_t key, int force_general)
{
    uint32_t blend = (key >> FX_KEY_BLEND_SHIFT) & 3u;
    uint32_t depth = (key & FX_KEY_DEPTH) ? ((key & FX_KEY_DEPTH16) ? 1u : 2u) : 0u;
    r->span_kind = FX_SPAN_GENERAL;
#if FX_CFG_FAST_SPANS >= 2 && FX_CFG_TEXTURE
    /* textured: unit 0 alone with no other fragment operation but the depth test */
    if (!force_general && (key & (FX_FAST_MASK | FX_KEY_STENCIL | FX_KEY_BLEND)) ==
                              (FX_KEY_TEXTURE | FX_KEY_FULL_MASK) && fx_pick_textured(r))
        return;
#endif
    if (force_general || (key & FX_FAST_MASK) != FX_KEY_FULL_MASK ||
        ((key & FX_KEY_BLEND) && blend == FX_BLEND_OTHER))
        return;
    if (FX_CFG_FAST_SPANS >= 2 && (key & (FX_KEY_ALPHA | FX_KEY_FOG))) {
        /* only where FX_FAST_ALPHA / FX_FAST_FOG let them through FX_FAST_MASK */
        if ((key & FX_KEY_STENCIL) && (depth == 0 || blend != 0))
            return;
        r->span_kind = FX_SPAN_FAST;
        r->fast_case = 11;
        return;
    }
    if (key & FX_KEY_STENCIL) {
        if (depth == 0 || blend != 0 || !fx_fast_format(key & FX_KEY_FORMAT_MASK))
            return;
        r->span_kind = FX_SPAN_FAST;
        r->fast_case = (uint8_t)(8u + depth);
        return;
    }
    if (depth == 0 && blend == 0 && !(key & (FX_KEY_VARYING | FX_KEY_ALPHA | FX_KEY_FOG))) {
        r->span_kind = FX_SPAN_FILL;
        return;
    }
    if (!fx_fast_format(key & FX_KEY_FORMAT_MASK))
        return;
    r->span_kind = FX_SPAN_FAST;
    r->fast_case = (uint8_t)(depth * 3u + blend);
}

static uint32_t fx_blend_class(const fx_state *s)
{
    int same = s->blend_src_rgb == s->blend_src_a && s->blend_dst_rgb == s->blend_dst_a &&
               s->blend_eq_rgb == 0 && s->blend_eq_a == 0;
    if (same && s->blend_src_rgb == 6 && s->blend_dst_rgb == 7)
        return FX_BLEND_ALPHA;
    if (same && s->blend_src_rgb == 1 && s->blend_dst_rgb == 1)
        return FX_BLEND_ADDITIVE;
    return FX_BLEND_OTHER;
}

static uint32_t fx_raster_key(const fx_raster *r)
{
    uint32_t key = (uint32_t)r->color_format & FX_KEY_FORMAT_MASK;
    if (r->depth_test) {
        key |= FX_KEY_DEPTH | ((uint32_t)r->depth_func << FX_KEY_FUNC_SHIFT);
        if (r->depth_bits == 16) key |= FX_KEY_DEPTH16;
        if (r->depth_write) key |= FX_KEY_DEPTH_WRITE;
    }
    if (r->color_mask == 0xF) key |= FX_KEY_FULL_MASK;
    if (r->smooth) key |= FX_KEY_VARYING;
    if (r->alpha_test) key |= FX_KEY_ALPHA;
    if (r->stencil_test) key |= FX_KEY_STENCIL;
    if (r->blend) key |= FX_KEY_BLEND | (fx_blend_class(r->st) << FX_KEY_BLEND_SHIFT);
    if (r->logic_op) key |= FX_KEY_LOGIC;
    if (r->texturing) key |= FX_KEY_TEXTURE;
    if (r->fog) key |= FX_KEY_FOG;
    return key;
}

/* ---- per-draw preparation ------------------------------------------------------- */

static void fx_clip_to(fx_raster *r, int32_t x, int32_t y, int32_t w, int32_t h)
{
    if (x > r->clip_x0) r->clip_x0 = x;
    if (y > r->clip_y0) r->clip_y0 = y;
    if (x + w < r->clip_x1) r->clip_x1 = x + w;
    if (y + h < r->clip_y1) r->clip_y1 = y + h;
}

/* Units that sample: enabled with a complete texture (GL treats an incomplete one as
 * texturing off).  A unit needs its level of detail unless minification and
 * magnification sample alike. */
static void fx_texturing_prepare(fx_raster *r, const fx_state *s)
{
#if FX_CFG_TEXTURE
    uint32_t u;
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        const fx_texture *t = &s->unit[u].tex;
        if (!s->unit[u].enabled || !fx_texture_complete(t))
            continue;
        r->texturing = (uint8_t)(r->texturing | (1u << u));
        if (t->min_filter != t->mag_filter)
            r->tex_lod = (uint8_t)(r->tex_lod | (1u << u));
        r->tex_base[u] = fx_texture_base(t);
    }
#else
    (void)r;
    (void)s;
#endif
}

int fx_raster_begin(fx_context *ctx, fx_raster *r, int with_viewport)
{
    const fx_state *s = &ctx->state;
    const fx_buffer *cb;
    if (!fx_have_target(ctx))
        return 0;
    cb = fx_draw_target(ctx);
    memset(r, 0, sizeof *r);
    r->color = (uint8_t *)cb->data;
    r->color_stride = cb->stride;
    r->color_format = cb->format;
    /* memory row of window row y is height - 1 - y, relative to the band in band mode */
    r->height = fx_frame_rows(ctx, cb) - ctx->band_row0;
    r->clip_x1 = cb->width;
    fx_band_window_rows(ctx, cb, &r->clip_y0, &r->clip_y1);
    r->with_viewport = (uint8_t)(with_viewport != 0);
    if (with_viewport)
        fx_clip_to(r, s->viewport.x, s->viewport.y, s->viewport.w, s->viewport.h);
    if (s->enables & FX_EN_SCISSOR)
        fx_clip_to(r, s->scissor.x, s->scissor.y, s->scissor.w, s->scissor.h);
    if (ctx->depth.data) {
        r->depth = (uint8_t *)ctx->depth.data;
        r->depth_stride = ctx->depth.stride;
        r->depth_bits = ctx->depth.format == FX_DEPTH16 ? 16 : 24;
    }
    /* GL: with no depth buffer the depth test always passes and nothing is written. */
    r->depth_test = (s->enables & FX_EN_DEPTH_TEST) && r->depth != NULL;
    r->depth_func = s->depth_func;
    r->depth_write = s->depth_write;
    r->color_mask = s->color_mask;
    r->smooth = s->shade_smooth;
    r->cull = (s->enables & FX_EN_CULL) != 0;
    r->cull_face = s->cull_face;
    r->front_ccw = s->front_ccw;
    r->offset = (s->enables & FX_EN_OFFSET_FILL) != 0;
    r->offset_factor = s->offset_factor;
    r->offset_units = s->offset_units;
    if (ctx->stencil.data) {
        r->stencil.data = (uint8_t *)ctx->stencil.data;
        r->stencil.stride = ctx->stencil.stride;
        r->stencil.plane_bytes = ctx->stencil.stride * ctx->stencil.height;
        r->stencil.planes = (uint8_t)fx_stencil_planes(ctx->stencil.format);
    }
#if FX_CFG_STENCIL
    fx_stencil_prepare(ctx, &r->sd);
#endif
    r->st = s;
    r->work = &ctx->work;
    r->dirty = ctx->rec.mode == FX_REC_REPLAYING ? NULL : &ctx->dirty;
    if (ctx->rec.mode == FX_REC_RECORDING && !fx_record_state(ctx))
        return 0;
    r->rec = ctx->rec.mode == FX_REC_RECORDING ? ctx : NULL;
    /* GL: with no stencil buffer the stencil test always passes */
    r->stencil_test = (s->enables & FX_EN_STENCIL_TEST) && r->stencil.data != NULL;
    r->alpha_test = (s->enables & FX_EN_ALPHA_TEST) != 0;
    r->logic_op = (s->enables & FX_EN_LOGIC_OP) != 0;
    r->blend = (s->enables & FX_EN_BLEND) != 0 && !r->logic_op;
    fx_texturing_prepare(r, s);
    r->fog = (s->enables & FX_EN_FOG) != 0;
    r->needs_knots = r->smooth || r->depth_test || r->texturing || r->fog;
    r->key = fx_raster_key(r);
    fx_pick_span(r, r->key, ctx->force_general_spans);
    return 1;
}
