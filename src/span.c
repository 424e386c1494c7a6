/* Span functions: the per-fragment work of a run of pixels.
 *
 * fx_span_general handles every state; the specialised spans of the span table
 * (fx_span.h) handle the common keys faster with the same bytes.  Dispatch is by switch,
 * with direct calls only, so the static stack bound follows every path.
 */
#include <string.h>
#include "fx_span.h"
#include "fx_stencil.h"
#include "fx_pixel.h"
#include "fx_depth.h"
#include "fx_rows.h"

/* ---- spans ---------------------------------------------------------------------- */

#if FX_CFG_STENCIL
/* Stencil test, depth test (drow NULL and depth_bits 0 without one, else by depth_func
 * with depth_write) and the stencil operation their outcome selects, for the fragment
 * at pixel x of the run s; 1 if it lives on. */
static FX_ALWAYS_INLINE int fx_stencil_depth(const fx_stencil_run *s, int32_t x, uint32_t z,
                                             uint8_t *drow, uint32_t depth_bits,
                                             uint8_t depth_func, uint8_t depth_write)
{
    uint32_t sv = fx_stencil_read(s, x);
    uint8_t op;
    int live = 0;
    if (!fx_stencil_pass(&s->f, sv))
        op = s->f.sfail;
    else if (depth_bits != 0 && !fx_depth_test(drow, x, z, depth_bits, depth_func, depth_write))
        op = s->f.dpfail;
    else {
        op = s->f.dppass;
        live = 1;
    }
    if (op != FX_SOP_KEEP)
        fx_stencil_write(s, x, fx_stencil_apply(op, sv, s->f.ref, s->max), s->f.write_mask);
    return live;
}
#endif

/* One fragment through alpha test, stencil, depth, blend, logic op and colour mask,
 * in GL order.  row is the fragment's memory row. */
static void fx_fragment(const fx_raster *r, uint32_t row, int32_t x, uint32_t z, int back,
                        uint8_t rgba[4])
{
    if (r->alpha_test && !fx_compare(r->st->alpha_func, rgba[3], r->st->alpha_ref))
        return;
#if FX_CFG_DEPTH_TEXTURE
    if (r->peel_test && !fx_peel_pass(r, row, x, z, r->depth_bits))
        return;
#endif
#if !FX_CFG_STENCIL
    (void)back;
#else
    if (r->stencil_test) {
        fx_stencil_run s;
        fx_stencil_run_init(&s, r, row, back);
        if (!fx_stencil_depth(&s, x, z, r->depth_test ? r->depth + row * r->depth_stride : NULL,
                              r->depth_test ? r->depth_bits : 0u, r->depth_func, r->depth_write))
            return;
    } else
#endif
    if (r->depth_test &&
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

/* A unit's comparison reference: none without depth textures (ref is then NULL). */
#if FX_CFG_DEPTH_TEXTURE
#define FX_REF_OF(ref, unit) ((ref)[unit])
#else
#define FX_REF_OF(ref, unit) ((void)(ref), 0u)
#endif

#if FX_CFG_DEPTH_TEXTURE
/* The comparison references of the units that sample a compared depth texture
 * (r->tex_compare) at pixel (x, y); the others' are never read.  Out of line: its
 * frame is off the sampling path's stack. */
static FX_NOINLINE void fx_depth_refs(const fx_raster *r, int32_t x, int32_t y, uint32_t *ref)
{
    uint32_t unit;
    for (unit = 0; unit < FX_TEXTURE_UNITS; unit++)
        if (r->tex_compare & (1u << unit))
            ref[unit] = fx_depth_ref(&r->work->tri, unit, x, y,
                                     r->st->unit[unit].tex.format == FX_DEPTH16 ? FX_DEPTH16_MAX : FX_DEPTH24_MAX);
}
#endif

/* Texturing and fog of one fragment: the primary colour c (8.16) through each enabled
 * unit's environment (ref: the compared depth textures' references), then fog, rounded
 * once to 8 bits. */
static void fx_shade(const fx_raster *r, const int32_t c[4], const uint32_t *u,
                     const uint32_t *v, const int32_t *lod, const uint32_t *ref, int32_t fog,
                     uint8_t rgba[4])
{
    fx_env_inputs in;
    uint32_t k, unit;
    FX_UNROLL4
    for (k = 0; k < 4; k++)
        in.primary[k] = in.previous[k] = (uint32_t)(c[k] + 128) >> 8;
#if FX_CFG_TEXTURE
    /* A COMBINE source naming a unit that does not sample reads (0, 0, 0, 0): GL leaves
     * it undefined, fixel defines it so every draw is deterministic (issue 17, C1). */
    FX_UNROLL4
    for (unit = 0; unit < FX_TEXTURE_UNITS; unit++)
        if (r->texturing & (1u << unit))
            fx_texture_sample(&r->st->unit[unit].tex, (int32_t)u[unit], (int32_t)v[unit],
                              lod[unit], FX_REF_OF(ref, unit), in.texel[unit]);
        else
            in.texel[unit][0] = in.texel[unit][1] = in.texel[unit][2] = in.texel[unit][3] = 0;
    FX_UNROLL4
    for (unit = 0; unit < FX_TEXTURE_UNITS; unit++)
        if (r->texturing & (1u << unit))
            fx_texenv_apply(&r->st->unit[unit], unit, r->tex_base[unit], &in);
#else
    (void)r; (void)unit; (void)u; (void)v; (void)lod; (void)ref;
#endif
#if FX_CFG_FOG
    if (r->fog)
        fx_fog_apply(r->st, fog, in.previous);
#else
    (void)fog;
#endif
    FX_UNROLL4
    for (k = 0; k < 4; k++)
        rgba[k] = (uint8_t)((in.previous[k] + 128u) >> 8);
}

/* The byte fx_rgba8_of gives of colour v held to [0, 1] first, for any v:
 * floor((v + 2^15) / 2^16) saturated, taken as (floor(v / 2) + 2^14) / 2^15 (the floors
 * nest) so that no addition overflows. */
static FX_ALWAYS_INLINE uint8_t fx_byte_of(int32_t v)
{
    return (uint8_t)fx_clamp32(fx_shr32(fx_shr32(v, 1) + 0x4000, 15), 0, 255);
}

/* The colours of fx_persp_colours as the fast spans store them, straight to bytes: one
 * saturation instead of a clamp and a rounding, the same bytes.  Out of line at -Os,
 * where inlined it costs the other loops of its span function their registers (M4 b
 * 35.2 -> 38.5). */
#if FX_FAST_SPEED
#define FX_PERSP_BYTES_INLINE FX_ALWAYS_INLINE
#else
#define FX_PERSP_BYTES_INLINE FX_NOINLINE
#endif
static FX_PERSP_BYTES_INLINE void fx_persp_bytes(const int32_t c[4], uint32_t q, uint32_t channels,
                                                  uint8_t rgba[4])
{
    uint32_t rq = fx_persp_recip_held(q);
    /* written out: as a loop GCC keeps it rolled */
    rgba[0] = fx_byte_of(fx_persp_value(c[0], rq));
    rgba[1] = fx_byte_of(fx_persp_value(c[1], rq));
    rgba[2] = fx_byte_of(fx_persp_value(c[2], rq));
    if (channels == 4)
        rgba[3] = fx_byte_of(fx_persp_value(c[3], rq));
}

/* The reciprocal of a pixel's q (fx_frag_run.persp), and the colours times q divided by
 * it into pc, held to [0, 1] (centres off the exact triangle), or copied (flat): the
 * general span's (the fast spans take bytes straight away: fx_persp_bytes). */
static uint32_t fx_persp_colours(const int32_t c[4], uint32_t q, int smooth, int32_t pc[4])
{
    uint32_t rq = fx_persp_recip_held(q), k;
    for (k = 0; k < 4; k++)
        pc[k] = smooth ? fx_clamp32(fx_persp_value(c[k], rq), 0, FX_C_MAX) : c[k];
    return rq;
}

/* Handles every state.  Out of line: fx_span, through which the specialised spans are
 * reached, keeps a small frame. */
static FX_NOINLINE void fx_span_general(const fx_raster *r, const fx_frag_run *run)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    /* z and texel coordinates step in unsigned arithmetic: the step after the last
     * pixel may leave their range. */
    uint32_t z = (uint32_t)run->z, u[FX_TEXTURE_UNITS], v[FX_TEXTURE_UNITS];
#if FX_CFG_DEPTH_TEXTURE
    uint32_t ref[FX_TEXTURE_UNITS] = {0};
#else
    const uint32_t *ref = NULL;
#endif
    int32_t c[4], lod[FX_TEXTURE_UNITS], fog = run->fog, i, k;
    uint8_t rgba[4];
    FX_UNROLL4
    for (k = 0; k < 4; k++)
        c[k] = run->c[k];
    FX_UNROLL4
    for (k = 0; k < FX_TEXTURE_UNITS; k++) {
        u[k] = (uint32_t)run->u[k];
        v[k] = (uint32_t)run->v[k];
        lod[k] = run->lod[k];
    }
    uint32_t q = run->q;
    for (i = 0; i < run->n; i++) {
#if FX_CFG_DEPTH_TEXTURE
        if (r->tex_compare)
            fx_depth_refs(r, run->x + i, run->y, ref);
#endif
        if (run->persp) {
            /* the values of this pixel: the stepped ones over q */
            int32_t pc[4];
            uint32_t pu[FX_TEXTURE_UNITS], pv[FX_TEXTURE_UNITS];
            uint32_t rq = fx_persp_colours(c, q, r->smooth, pc);
            FX_UNROLL4
            for (k = 0; k < FX_TEXTURE_UNITS; k++) {
                pu[k] = (uint32_t)fx_persp_value((int32_t)u[k], rq);
                pv[k] = (uint32_t)fx_persp_value((int32_t)v[k], rq);
            }
            if (r->texturing || r->fog)
                fx_shade(r, pc, pu, pv, lod, ref, fog, rgba);
            else
                fx_rgba8_of(pc, rgba);
        } else if (r->texturing || r->fog) {
            fx_shade(r, c, u, v, lod, ref, fog, rgba);
        } else {
            fx_rgba8_of(c, rgba);
        }
        fx_fragment(r, row, run->x + i, z, run->back, rgba);
        q += run->dq;
        z += (uint32_t)run->dz;
        /* modulo 2^32: the step after the last pixel may leave the range (colours times q
         * reach 2^30) */
        FX_UNROLL4
        for (k = 0; k < 4; k++)
            c[k] = (int32_t)((uint32_t)c[k] + (uint32_t)run->dc[k]);
        FX_UNROLL4
        for (k = 0; k < FX_TEXTURE_UNITS; k++) {
            u[k] += (uint32_t)run->du[k];
            v[k] += (uint32_t)run->dv[k];
            lod[k] += run->dlod[k];
        }
        fog += run->dfog;
    }
}

/* ---- specialised spans ------------------------------------------------------------
 * fx_span_fast is the template: it is written once and each case of the span table
 * (FX_FAST_CASES, fx_span.h) inlines it with constant arguments, so the compiler folds
 * away every test on them.  Its contract: the key has no logic op or texturing, the
 * colour mask is full; the alpha test and fog only with extras = 1, as run-time
 * branches; depth_bits (0: no depth test, 16 or 24), blend (FX_BLEND_*, not OTHER) and
 * stencil (1: the stencil test is on) are the draw's.  blend FX_BLEND_NO_COLOR instead:
 * the colour mask is 0 and the alpha test off, any other colour state (nothing of the
 * colour is computed or written, so any colour format).  The depth function and depth
 * writes are run-time values, read into locals once per run. */

#define FX_FAST_FOG (FX_FAST_EXTRAS && FX_CFG_FOG)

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
static FX_ALWAYS_INLINE uint8_t fx_blend_fast(uint32_t blend, uint32_t s, uint32_t a, uint32_t d)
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
/* func: a depth function as a constant (FX_CMP_*, with write the depth write mask), or
 * FX_CMP_RUNTIME to read both from the raster once per run.  persp_ok: the run may be
 * divided per pixel (FX_FAST_PERSP), its colours then as fx_span_general divides them. */
/* The pixels [x, end) of memory row `row` (crow, drow its colour and depth rows) from
 * the values at x (z, c) and their steps; run gives what only some cases read: fog, q
 * (persp: 1 to divide) and the facing. */
static FX_ALWAYS_INLINE void fx_fast_pixels(const fx_raster *r, const fx_frag_run *run,
                                            uint8_t *crow, uint8_t *drow, uint32_t row,
                                            int32_t x, int32_t end, uint32_t z, uint32_t dz,
                                            const int32_t cin[4], const int32_t dcin[4],
                                            uint32_t persp, fx_format f, uint32_t depth_bits,
                                            uint32_t blend, uint32_t stencil, uint32_t extras,
                                            uint32_t func, uint32_t write, uint32_t persp_ok)
{
    /* locals: the stores below could alias the run as far as the compiler knows */
    int32_t c[4], dc[4], fog = extras ? run->fog : 0;
    uint8_t depth_func = func == FX_CMP_RUNTIME ? r->depth_func : (uint8_t)func;
    uint8_t depth_write = func == FX_CMP_RUNTIME ? r->depth_write : (uint8_t)write;
    uint32_t q = persp_ok ? run->q : 0u, dq = persp_ok ? run->dq : 0u;
    uint8_t rgba[4];
#if !FX_CFG_STENCIL
    (void)row;
    (void)stencil;
#else
    fx_stencil_run srun;   /* set in every instance: dead stores where stencil is 0 */
    fx_stencil_run_init(&srun, r, row, run->back);
#endif
    /* written out: as a loop GCC copies them through the stack */
    c[0] = cin[0];
    c[1] = cin[1];
    c[2] = cin[2];
    c[3] = cin[3];
    dc[0] = dcin[0];
    dc[1] = dcin[1];
    dc[2] = dcin[2];
    dc[3] = dcin[3];
    for (; x < end; x++) {
        int live = 1;
        if (persp)   /* no blending, no extras (FX_FAST_PERSP): alpha only where stored */
            fx_persp_bytes(c, q, fx_bytes_per_pixel(f) != 2u ? 4u : 3u, rgba);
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
        if (live) {
#if FX_CFG_STENCIL
            if (stencil)
                live = fx_stencil_depth(&srun, x, z, drow, depth_bits, depth_func, depth_write);
            else
#endif
                live = depth_bits == 0 ||
                       fx_depth_test(drow, x, z, depth_bits, depth_func, depth_write);
        }
        if (blend == FX_BLEND_NO_COLOR) {
            /* stencil and depth only */
        } else if (live && !extras && !blend && fx_bytes_per_pixel(f) == 2u) {
            fx_store565(f, crow + 2 * x, persp ? fx_pack565(rgba) : fx_pack565_c(c));
        } else if (live) {
            if (!extras && !persp)
                fx_rgba8_of(c, rgba);
            if (blend) {
                uint8_t dst[4];
                fx_pixel_load(f, crow, x, dst);
                rgba[0] = fx_blend_fast(blend, rgba[0], rgba[3], dst[0]);
                rgba[1] = fx_blend_fast(blend, rgba[1], rgba[3], dst[1]);
                rgba[2] = fx_blend_fast(blend, rgba[2], rgba[3], dst[2]);
                rgba[3] = fx_blend_fast(blend, rgba[3], rgba[3], dst[3]);
            }
            fx_pixel_store(f, crow, x, rgba);
        }
        z += dz;
        q += dq;
        if (persp_ok) {
            /* modulo 2^32, as fx_span_general: colours times q reach 2^30 */
            c[0] = (int32_t)((uint32_t)c[0] + (uint32_t)dc[0]);
            c[1] = (int32_t)((uint32_t)c[1] + (uint32_t)dc[1]);
            c[2] = (int32_t)((uint32_t)c[2] + (uint32_t)dc[2]);
            c[3] = (int32_t)((uint32_t)c[3] + (uint32_t)dc[3]);
        } else {
            /* colours in [0, 1] and one step past them: signed, so GCC folds the
             * packing's rounding into the accumulators */
            c[0] += dc[0];
            c[1] += dc[1];
            c[2] += dc[2];
            c[3] += dc[3];
        }
        if (extras)
            fog += run->dfog;
    }
}

/* fx_span_fast_loop's persp_ok for runs known to be divided per pixel */
#define FX_PERSP_ALWAYS 2u

/* A run's pixels; persp_ok 1: the run may be divided per pixel (run->persp says),
 * FX_PERSP_ALWAYS: it is. */
static FX_ALWAYS_INLINE void fx_span_fast_loop(const fx_raster *r, const fx_frag_run *run,
                                               fx_format f, uint32_t depth_bits, uint32_t blend,
                                               uint32_t stencil, uint32_t extras, uint32_t func,
                                               uint32_t write, uint32_t persp_ok)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    uint8_t *crow = r->color + row * r->color_stride;
    uint8_t *drow = depth_bits ? r->depth + row * r->depth_stride : NULL;
    fx_fast_pixels(r, run, crow, drow, row, run->x, run->x + run->n, (uint32_t)run->z,
                   (uint32_t)run->dz, run->c, run->dc,
                   persp_ok == FX_PERSP_ALWAYS ? 1u : persp_ok ? run->persp : 0u, f,
                   depth_bits, blend, stencil, extras, func, write, persp_ok != 0);
}

/* The template's instances: the plain depth cases also get the two usual depth tests,
 * LESS and LEQUAL with writes, with the comparison folded into the loop, for runs not
 * divided per pixel; and in the speed builds LESS with writes for the runs divided per
 * pixel (every pixel of a perspective 3D scene's smooth triangles). */
static FX_ALWAYS_INLINE void fx_span_fast(const fx_raster *r, const fx_frag_run *run, fx_format f,
                                          uint32_t depth_bits, uint32_t blend, uint32_t stencil,
                                          uint32_t extras)
{
#if FX_FAST_SPEED
    if (FX_FAST_PERSP(depth_bits, blend, extras) && run->persp) {
        if (!stencil && r->depth_write && r->depth_func == FX_CMP_LESS) {
            fx_span_fast_loop(r, run, f, depth_bits, blend, 0, 0, FX_CMP_LESS, 1, FX_PERSP_ALWAYS);
            return;
        }
        if (stencil) {   /* a lit pass through a shadow or mirror mask */
            fx_span_fast_loop(r, run, f, depth_bits, blend, 1, 0, FX_CMP_RUNTIME, 0,
                              FX_PERSP_ALWAYS);
            return;
        }
    }
#endif
    if (depth_bits != 0 && !stencil && !extras && r->depth_write && !run->persp) {
        if (r->depth_func == FX_CMP_LESS) {
            fx_span_fast_loop(r, run, f, depth_bits, blend, 0, 0, FX_CMP_LESS, 1, 0);
            return;
        }
        if (r->depth_func == FX_CMP_LEQUAL) {
            fx_span_fast_loop(r, run, f, depth_bits, blend, 0, 0, FX_CMP_LEQUAL, 1, 0);
            return;
        }
    }
    /* where the stencil's divided runs have their own instance (above), this one has none */
    fx_span_fast_loop(r, run, f, depth_bits, blend, stencil, extras, FX_CMP_RUNTIME, 0,
                      FX_FAST_PERSP(depth_bits, blend, extras) && !(FX_FAST_SPEED && stencil));
}

#if FX_FAST_EXTRAS
/* The extras case of every format: the alpha test or fog on, with the depth, stencil and blend
 * classes read at run time (one instance per format, not one per class). */
static FX_ALWAYS_INLINE void fx_span_fast_extras(const fx_raster *r, const fx_frag_run *run,
                                                 fx_format f)
{
    uint32_t blend = r->blend ? (r->key >> FX_KEY_BLEND_SHIFT) & 3u : 0u;
    fx_span_fast(r, run, f, r->depth_test ? r->depth_bits : 0u, blend, r->stencil_test, 1);
}
#endif
#endif

/* One function per colour format whose switch is the case list (FX_FAST_CASES), each
 * case an inlined instance of the template: direct calls only, no table of pointers.
 * FX_SPAN_FORMAT names the format while a function is being expanded. */
#if FX_CFG_FAST_SPANS >= 1
#if FX_FAST_EXTRAS
#define FX_FAST_INSTANCE(name, d, b, s, e) \
    case name: \
        if (e) fx_span_fast_extras(r, run, FX_SPAN_FORMAT); \
        else fx_span_fast(r, run, FX_SPAN_FORMAT, d, b, s, 0); \
        break;
#else
#define FX_FAST_INSTANCE(name, d, b, s, e) \
    case name: fx_span_fast(r, run, FX_SPAN_FORMAT, d, b, s, e); break;
#endif
#define FX_FAST_FORMAT_FUNCTION(function) \
    static FX_NOINLINE void function(const fx_raster *r, const fx_frag_run *run) \
    { \
        switch (r->fast_case) { \
        FX_FAST_CASES(FX_FAST_INSTANCE) \
        default: break; \
        } \
    }

#define FX_SPAN_FORMAT FX_RGB565_BE
FX_FAST_FORMAT_FUNCTION(fx_span_fast_565be)
#undef FX_SPAN_FORMAT
#if FX_FAST_FORMATS == 4
#define FX_SPAN_FORMAT FX_RGB565
FX_FAST_FORMAT_FUNCTION(fx_span_fast_565)
#undef FX_SPAN_FORMAT
#define FX_SPAN_FORMAT FX_RGBA8888
FX_FAST_FORMAT_FUNCTION(fx_span_fast_8888)
#undef FX_SPAN_FORMAT
#define FX_SPAN_FORMAT FX_XRGB8888
FX_FAST_FORMAT_FUNCTION(fx_span_fast_x888)
#undef FX_SPAN_FORMAT
#endif
#endif

/* ---- row spans ------------------------------------------------------------------
 * A linear triangle proven in range (fx_tri.in_range) whose fast case is opaque with a
 * depth test LESS or LEQUAL with writes, or with no depth test, is drawn here whole: its
 * rows walked as raster.c's fx_scan_rows walks them, each row's pixels by the template
 * above inlined, so no row pays the run hand-off, the span dispatch or a call.  The
 * values are the planes' as fx_emit_linear takes them: the same bytes.  Not at -Os
 * (FX_ROW_SPANS): there GCC spills the pixel loop's accumulators in a function this
 * large, which costs more than the rows save. */
#if FX_ROW_SPANS
static FX_ALWAYS_INLINE void fx_rows_fast(const fx_raster *r, fx_tri *t, fx_walk *shortw,
                                          int32_t row0, int32_t rowm, int32_t row1, fx_format f,
                                          uint32_t depth_bits, uint32_t blend, uint32_t func)
{
    const fx_frag_run *run = &r->work->run;   /* fx_run_start's constant colours */
    uint32_t colours = t->colours, row = (uint32_t)(r->height - 1 - row0);
    uint8_t *crow = r->color + row * r->color_stride;
    uint8_t *drow = depth_bits ? r->depth + row * r->depth_stride : NULL;
    int32_t c[4], dc[4], dz = depth_bits ? t->plane[FX_PL_Z].step : 0, y;
    c[0] = run->c[0];
    c[1] = run->c[1];
    c[2] = run->c[2];
    c[3] = run->c[3];
    dc[0] = colours ? t->plane[FX_PL_C].step : 0;
    dc[1] = colours ? t->plane[FX_PL_C + 1].step : 0;
    dc[2] = colours ? t->plane[FX_PL_C + 2].step : 0;
    dc[3] = colours == 4 ? t->plane[FX_PL_C + 3].step : 0;
    for (y = row0; y < row1; y++, row--, crow -= r->color_stride) {
        int32_t x0, x1, z = 0;
        if (!fx_row_enter(r, t, shortw, y, row0, rowm, !FX_LONG_MULTIPLY, &x0, &x1))
            return;
        if (x0 < x1) {
#if FX_LONG_MULTIPLY   /* the values by their formula: no edge values to carry */
#define FX_ROW_VALUE(k) fx_plane_value(t, k, x0, y)
#else
#define FX_ROW_VALUE(k) fx_plane_at(t, k, x0)
#endif
            if (depth_bits)
                z = (int32_t)FX_ROW_VALUE(FX_PL_Z);
            if (colours) {
                c[0] = (int32_t)FX_ROW_VALUE(FX_PL_C);
                c[1] = (int32_t)FX_ROW_VALUE(FX_PL_C + 1);
                c[2] = (int32_t)FX_ROW_VALUE(FX_PL_C + 2);
                if (colours == 4)
                    c[3] = (int32_t)FX_ROW_VALUE(FX_PL_C + 3);
            }
#undef FX_ROW_VALUE
            fx_fast_pixels(r, run, crow, drow, row, x0, x1, (uint32_t)z, (uint32_t)dz, c, dc, 0u,
                           f, depth_bits, blend, 0, 0, func, func != FX_CMP_RUNTIME, 0);
        }
        if (depth_bits)
            drow -= r->depth_stride;
        fx_row_leave(t);
    }
}

/* The row cases of format f: fx_span_rows_take's. */
static FX_ALWAYS_INLINE void fx_rows_of_format(const fx_raster *r, fx_tri *t, fx_walk *shortw,
                                               int32_t row0, int32_t rowm, int32_t row1,
                                               fx_format f)
{
    uint32_t leq = r->depth_func == FX_CMP_LEQUAL;
    switch (r->fast_case) {
    case FX_FAST_OPAQUE:
        fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 0, FX_BLEND_NONE, FX_CMP_RUNTIME);
        break;
#if FX_CFG_FAST_SPANS >= 2
    case FX_FAST_BLEND:
        fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 0, FX_BLEND_ALPHA, FX_CMP_RUNTIME);
        break;
    case FX_FAST_D16_BLEND:
        fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 16, FX_BLEND_ALPHA, FX_CMP_LESS);
        break;
    case FX_FAST_D24:
        if (leq)
            fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 24, FX_BLEND_NONE, FX_CMP_LEQUAL);
        else
            fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 24, FX_BLEND_NONE, FX_CMP_LESS);
        break;
#endif
    default:   /* FX_FAST_D16 */
        if (leq)
            fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 16, FX_BLEND_NONE, FX_CMP_LEQUAL);
        else
            fx_rows_fast(r, t, shortw, row0, rowm, row1, f, 16, FX_BLEND_NONE, FX_CMP_LESS);
        break;
    }
}

/* The cases with row spans: opaque with depth LESS or LEQUAL and writes, or no depth
 * test; and in the full builds SRC_ALPHA blending with no depth test or D16 LESS with
 * writes. */
int fx_span_rows_take(const fx_raster *r, const fx_tri *t)
{
    int usual = r->depth_write && (r->depth_func == FX_CMP_LESS || r->depth_func == FX_CMP_LEQUAL);
    if (r->span_kind != FX_SPAN_FAST || !t->in_range)
        return 0;
    switch (r->fast_case) {
    case FX_FAST_OPAQUE: return 1;
    case FX_FAST_D16: return usual;
#if FX_CFG_FAST_SPANS >= 2
    case FX_FAST_D24: return usual;
    case FX_FAST_BLEND: return 1;
    case FX_FAST_D16_BLEND: return r->depth_write && r->depth_func == FX_CMP_LESS;
#endif
    default: return 0;
    }
}

void fx_span_rows(const fx_raster *r, fx_tri *t, fx_walk *shortw, int32_t row0, int32_t rowm,
                  int32_t row1)
{
    switch (r->color_format) {
#if FX_FAST_FORMATS == 4
    case FX_RGB565: fx_rows_of_format(r, t, shortw, row0, rowm, row1, FX_RGB565); break;
    case FX_RGBA8888: fx_rows_of_format(r, t, shortw, row0, rowm, row1, FX_RGBA8888); break;
    case FX_XRGB8888: fx_rows_of_format(r, t, shortw, row0, rowm, row1, FX_XRGB8888); break;
#endif
    default: fx_rows_of_format(r, t, shortw, row0, rowm, row1, FX_RGB565_BE); break;
    }
}
#endif

void fx_span(const fx_raster *r, const fx_frag_run *run)
{
    uint8_t kind = r->span_kind;   /* fills never get here: raster.c writes them whole */
    /* divided per pixel: the textured spans of flat triangles, the fast cases that take
     * it (FX_FAST_PERSP), else the general span */
    if (run->persp && !(kind == FX_SPAN_TEXTURED && !r->smooth) &&
        !(kind == FX_SPAN_FAST && r->fast_persp))
        kind = FX_SPAN_GENERAL;
    switch (kind) {
#if FX_CFG_FAST_SPANS >= 1
    case FX_SPAN_FAST: {
#if FX_HOST_STENCIL_SPANS
        if (r->stencil_test && !run->persp && fx_span_stencil(r, run))
            break;
#endif
        switch (r->color_format) {
#if FX_FAST_FORMATS == 4
        case FX_RGB565: fx_span_fast_565(r, run); break;
        case FX_RGBA8888: fx_span_fast_8888(r, run); break;
        case FX_XRGB8888: fx_span_fast_x888(r, run); break;
#endif
        default: fx_span_fast_565be(r, run); break;
        }
        break;
    }
#endif
#if FX_FAST_TEXTURED
    case FX_SPAN_TEXTURED: fx_span_textured(r, run); break;
#endif
    default: fx_span_general(r, run); break;
    }
}
