/* Draw set-up: the context's state mapped once per draw onto the raster (fx_raster), the
 * state key built and the span chosen from the span table (fx_span.h).  The flow of a
 * draw: vertex.c -> clip.c -> fx_submit_* here (band.c records while a frame is being
 * recorded, else raster.c / prim.c rasterise) -> span.c / span_tex.c -> the fragment
 * stages. */
#include <string.h>
#include "fx_span.h"

/* Keys the fast spans handle: no logic op or texturing, and a full colour mask; stencil
 * with depth and no blending (constant colour without depth, blending, alpha test or
 * fog is a plain fill); the alpha test and fog only where FX_FAST_EXTRAS. */
#define FX_FAST_MASK (FX_KEY_LOGIC | FX_KEY_TEXTURE | FX_KEY_FULL_MASK | \
                      (FX_FAST_EXTRAS ? 0u : FX_KEY_ALPHA | FX_KEY_FOG))

/* The colour formats with fast spans in this build (FX_CFG_FAST_SPANS). */
static int fx_fast_format(uint32_t format)
{
#if FX_FAST_FORMATS == 4
    (void)format;
    return 1;
#elif FX_FAST_FORMATS == 1
    return format == (uint32_t)FX_RGB565_BE;
#else
    (void)format;
    return 0;
#endif
}

/* The fast case with these constant arguments, from the one case list; -1 if none. */
static int fx_fast_case(uint32_t depth_bits, uint32_t blend, uint32_t stencil, uint32_t extras)
{
#define FX_CASE_MATCH(name, d, b, s, e) \
    if ((d) == depth_bits && (b) == blend && (s) == stencil && (e) == extras) return name;
    FX_FAST_CASES(FX_CASE_MATCH)
#undef FX_CASE_MATCH
    return -1;
}

static void fx_choose(fx_raster *r, uint8_t kind, int fast_case)
{
    if (fast_case < 0)
        return;
    r->span_kind = kind;
    r->fast_case = (uint8_t)fast_case;
}

/* Chooses the span for the key: r->span_kind, and r->fast_case for the fast ones. */
static void fx_pick_span(fx_raster *r, uint32_t key, int force_general)
{
    uint32_t blend = (key & FX_KEY_BLEND) ? (key >> FX_KEY_BLEND_SHIFT) & 3u : FX_BLEND_NONE;
    uint32_t depth_bits = (key & FX_KEY_DEPTH) ? ((key & FX_KEY_DEPTH16) ? 16u : 24u) : 0u;
    uint32_t stencil = (key & FX_KEY_STENCIL) ? 1u : 0u;
    r->span_kind = FX_SPAN_GENERAL;
    if (force_general)
        return;
    if (!(key & FX_KEY_ALPHA) && r->color_mask == 0) {
        /* nothing reaches the colour buffer: whatever the colour state and format (the
         * size builds' one format function takes the others, writing no colour) */
        fx_choose(r, FX_SPAN_FAST, fx_fast_case(depth_bits, FX_BLEND_NO_COLOR, stencil, 0));
        return;
    }
#if FX_FAST_TEXTURED
    /* textured: unit 0 alone with no other fragment operation but the depth test */
    if ((key & (FX_FAST_MASK | FX_KEY_STENCIL | FX_KEY_BLEND)) ==
        (FX_KEY_TEXTURE | FX_KEY_FULL_MASK)) {
        if (!fx_fast_format(key & FX_KEY_FORMAT_MASK))
            return;
        fx_choose(r, FX_SPAN_TEXTURED, fx_textured_case(r));
        return;
    }
#endif
    if ((key & FX_FAST_MASK) != FX_KEY_FULL_MASK ||
        ((key & FX_KEY_BLEND) && blend == FX_BLEND_OTHER))
        return;
    if (key & (FX_KEY_ALPHA | FX_KEY_FOG)) {
        /* only where FX_FAST_EXTRAS let them through FX_FAST_MASK; stencil only with
         * depth and no blending, as in the plain cases */
        if (stencil && (depth_bits == 0 || blend != FX_BLEND_NONE))
            return;
        fx_choose(r, FX_SPAN_FAST, fx_fast_case(0, FX_BLEND_NONE, 0, 1));
        return;
    }
    if (!stencil && depth_bits == 0 && blend == FX_BLEND_NONE && !(key & FX_KEY_VARYING)) {
        r->span_kind = FX_SPAN_FILL;
        return;
    }
    if (fx_fast_format(key & FX_KEY_FORMAT_MASK)) {
        fx_choose(r, FX_SPAN_FAST, fx_fast_case(depth_bits, blend, stencil, 0));
        r->fast_persp = (uint8_t)FX_FAST_PERSP(depth_bits, blend, 0u);
    }
}

static uint32_t fx_blend_class(const fx_state *s)
{
    int same = s->blend_src_rgb == s->blend_src_a && s->blend_dst_rgb == s->blend_dst_a &&
               s->blend_eq_rgb == FX_BLEND_EQ_ADD && s->blend_eq_a == FX_BLEND_EQ_ADD;
    if (same && s->blend_src_rgb == FX_BLEND_FACTOR(FX_SRC_ALPHA) &&
        s->blend_dst_rgb == FX_BLEND_FACTOR(FX_ONE_MINUS_SRC_ALPHA))
        return FX_BLEND_ALPHA;
    if (same && s->blend_src_rgb == FX_BLEND_FACTOR(FX_FACTOR_ONE) &&
        s->blend_dst_rgb == FX_BLEND_FACTOR(FX_FACTOR_ONE))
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
#if FX_CFG_DEPTH_TEXTURE
        if (t->compare)
            r->tex_compare = (uint8_t)(r->tex_compare | (1u << u));
#endif
    }
#else
    (void)r;
    (void)s;
#endif
}

/* The buffers: colour target, depth and stencil as the spans address them. */
static void fx_raster_buffers(fx_context *ctx, fx_raster *r, const fx_buffer *cb)
{
    r->color = (uint8_t *)cb->data;
    r->color_stride = cb->stride;
    r->color_format = cb->format;
    /* memory row of window row y is height - 1 - y, relative to the band in band mode */
    r->height = fx_frame_rows(ctx, cb) - ctx->band_row0;
    r->clip_x1 = cb->width;
    fx_band_window_rows(ctx, cb, &r->clip_y0, &r->clip_y1);
    if (ctx->depth.data) {
        r->depth = (uint8_t *)ctx->depth.data;
        r->depth_stride = ctx->depth.stride;
        r->depth_bits = ctx->depth.format == FX_DEPTH16 ? 16 : 24;
    }
    if (ctx->stencil.data) {
        r->stencil.data = (uint8_t *)ctx->stencil.data;
        r->stencil.stride = ctx->stencil.stride;
        r->stencil.plane_bytes = ctx->stencil.stride * ctx->stencil.height;
        r->stencil.planes = (uint8_t)fx_stencil_planes(ctx->stencil.format);
    }
}

/* The fragment state the spans read, as flags. */
static void fx_raster_state(fx_raster *r, const fx_state *s)
{
    /* GL: with no depth buffer the depth test always passes and nothing is written;
     * with no stencil buffer the stencil test always passes. */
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
    r->stencil_test = (s->enables & FX_EN_STENCIL_TEST) && r->stencil.data != NULL;
    r->alpha_test = (s->enables & FX_EN_ALPHA_TEST) != 0;
    r->logic_op = (s->enables & FX_EN_LOGIC_OP) != 0;
    r->blend = (s->enables & FX_EN_BLEND) != 0 && !r->logic_op;
    fx_texturing_prepare(r, s);
    r->fog = (s->enables & FX_EN_FOG) != 0;
    /* fog changes colour only; without these, alpha is computed for nothing */
    r->alpha_used = (uint8_t)(r->color_format == FX_RGBA8888 || r->alpha_test || r->blend ||
                              r->logic_op || r->texturing);
    if (r->color_mask == 0 && !r->alpha_test) {
        /* nothing of the colour reaches the buffer: the draw is its stencil and depth
         * tests, with no colour planes, texel coordinates or knots to set up */
        r->smooth = r->texturing = r->tex_lod = r->fog = 0;
        r->blend = r->logic_op = r->alpha_used = 0;
    }
}

int fx_raster_begin(fx_context *ctx, fx_raster *r, int with_viewport)
{
    const fx_state *s = &ctx->state;
    if (!fx_have_target(ctx))
        return 0;
    memset(r, 0, sizeof *r);
    fx_raster_buffers(ctx, r, fx_draw_target(ctx));
    r->with_viewport = (uint8_t)(with_viewport != 0);
    if (with_viewport)
        fx_clip_to(r, s->viewport.x, s->viewport.y, s->viewport.w, s->viewport.h);
    if (s->enables & FX_EN_SCISSOR)
        fx_clip_to(r, s->scissor.x, s->scissor.y, s->scissor.w, s->scissor.h);
#if FX_CFG_STENCIL
    fx_stencil_prepare(ctx, &r->sd);
#endif
    r->st = s;
    r->work = &ctx->work;
    r->dirty = ctx->rec.mode == FX_REC_REPLAYING ? NULL : &ctx->dirty;
    if (ctx->rec.mode == FX_REC_RECORDING && !fx_record_state(ctx))
        return 0;
    r->rec = ctx->rec.mode == FX_REC_RECORDING ? ctx : NULL;
    fx_raster_state(r, s);
    if (!fx_peel_prepare(ctx, r)) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return 0;
    }
    r->key = fx_raster_key(r);
    /* the peel test is the general span's only (never on without FX_CFG_DEPTH_TEXTURE) */
    fx_pick_span(r, r->key, ctx->force_general_spans || (FX_CFG_DEPTH_TEXTURE && r->peel_test));
    return 1;
}

void fx_submit_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2)
{
    if (r->rec)
        fx_record_triangle(r, v0, v1, v2);
    else
        fx_raster_triangle(r, v0, v1, v2);
}

#if FX_CFG_LINES
uint32_t fx_submit_line(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple)
{
    int32_t columns;
    if (!r->rec)
        return fx_raster_line(r, a, b, stipple);
    columns = fx_line_columns(r, a, b);
    if (columns == FX_NO_LINE)
        return stipple;
    fx_record_prim(r, a, b, stipple);
    return stipple + (uint32_t)columns;
}

void fx_submit_point(const fx_raster *r, const fx_vtx *v)
{
    if (r->rec)
        fx_record_prim(r, v, NULL, 0);
    else
        fx_raster_point(r, v);
}
#endif
