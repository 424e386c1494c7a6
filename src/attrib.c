/* Attribute groups (GL 1.5 6.1.14, glPushAttrib / glPopAttrib): the state of each group
 * copied out of the context and back, field by field; the groups are fixel.h's. */
#include <string.h>

#include "fx_internal.h"

#if FX_CFG_ATTRIB

/* Copies field f (a member path valid in both fx_context and fx_saved_state). */
#define FX_RESTORE(f) memcpy(&ctx->f, &saved->f, sizeof ctx->f)

/* The fx_state.enables bits a group owns besides FX_ENABLE_BIT, which owns them all. */
static const struct {
    uint32_t group;
    uint16_t enables;
} fx_group_enables[] = {
    { FX_LINE_BIT, FX_EN_LINE_STIPPLE },
    { FX_POLYGON_BIT, FX_EN_CULL | FX_EN_OFFSET_FILL },
    { FX_FOG_BIT, FX_EN_FOG },
    { FX_DEPTH_BUFFER_BIT, FX_EN_DEPTH_TEST },
    { FX_STENCIL_BUFFER_BIT, FX_EN_STENCIL_TEST },
    { FX_COLOR_BUFFER_BIT, FX_EN_ALPHA_TEST | FX_EN_BLEND | FX_EN_LOGIC_OP },
    { FX_SCISSOR_BIT, FX_EN_SCISSOR },
};

void fx_save_state(fx_context *ctx, fx_saved_state *out)
{
    if (ctx == NULL)
        return;
    if (out == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    out->state = ctx->state;
    out->lighting = ctx->lighting;
    memcpy(out->texgen, ctx->texgen, sizeof out->texgen);
    memcpy(out->clip_plane, ctx->clip_plane, sizeof out->clip_plane);
    memcpy(out->current_texcoord, ctx->current_texcoord, sizeof out->current_texcoord);
    memcpy(out->current_rgba, ctx->current_rgba, sizeof out->current_rgba);
    out->clip_enables = ctx->clip_enables;
    out->active_texture = ctx->active_texture;
    out->matrix_mode = ctx->matrix_mode;
}

/* The enables: state.enables bit by bit; the lighting, unit, texgen and clip enables
 * with ENABLE (LIGHTING, TEXTURE and TRANSFORM restore their own with the rest of their
 * state). */
static void fx_restore_enables(fx_context *ctx, const fx_saved_state *saved, uint32_t groups)
{
    uint16_t m = (groups & FX_ENABLE_BIT) ? 0xFFFFu : 0u;
    uint32_t k;
    for (k = 0; k < sizeof fx_group_enables / sizeof fx_group_enables[0]; k++)
        if (groups & fx_group_enables[k].group)
            m = (uint16_t)(m | fx_group_enables[k].enables);
    ctx->state.enables = (uint16_t)((ctx->state.enables & ~m) | (saved->state.enables & m));
    if (!(groups & FX_ENABLE_BIT))
        return;
    FX_RESTORE(lighting.enabled);
    FX_RESTORE(lighting.lights);
    FX_RESTORE(lighting.color_material);
    FX_RESTORE(lighting.normalize);
    FX_RESTORE(lighting.rescale_normal);
    FX_RESTORE(clip_enables);
    for (k = 0; k < FX_TEXTURE_UNITS; k++) {
        FX_RESTORE(state.unit[k].enabled);
        FX_RESTORE(texgen[k].enabled);
    }
}

/* LIGHTING: the whole lighting state but the current normal (CURRENT) and NORMALIZE,
 * RESCALE_NORMAL (TRANSFORM, ENABLE). */
static void fx_restore_lighting(fx_context *ctx, const fx_saved_state *saved)
{
    fx_fixed normal[3];
    uint8_t normalize = ctx->lighting.normalize, rescale = ctx->lighting.rescale_normal;
    memcpy(normal, ctx->lighting.current_normal, sizeof normal);
    ctx->lighting = saved->lighting;
    memcpy(ctx->lighting.current_normal, normal, sizeof normal);
    ctx->lighting.normalize = normalize;
    ctx->lighting.rescale_normal = rescale;
    FX_RESTORE(state.shade_smooth);
}

/* The groups of fragment and raster state in fx_state (their enables apart). */
static void fx_restore_fragment(fx_context *ctx, const fx_saved_state *saved, uint32_t groups)
{
    if (groups & FX_POLYGON_BIT) {
        FX_RESTORE(state.cull_face);
        FX_RESTORE(state.front_ccw);
        FX_RESTORE(state.offset_factor);
        FX_RESTORE(state.offset_units);
    }
    if (groups & FX_FOG_BIT) {
        FX_RESTORE(state.fog_mode);
        FX_RESTORE(state.fog_color);
        FX_RESTORE(state.fog_density);
        FX_RESTORE(state.fog_start);
        FX_RESTORE(state.fog_end);
    }
    if (groups & FX_DEPTH_BUFFER_BIT) {
        FX_RESTORE(state.depth_func);
        FX_RESTORE(state.depth_write);
        FX_RESTORE(state.clear_depth);
    }
    if (groups & FX_ACCUM_BUFFER_BIT)
        FX_RESTORE(state.clear_accum);
    if (groups & FX_STENCIL_BUFFER_BIT) {
        FX_RESTORE(state.stencil);
        FX_RESTORE(state.clear_stencil);
    }
    if (groups & FX_VIEWPORT_BIT) {
        FX_RESTORE(state.viewport);
        FX_RESTORE(state.depth_near);
        FX_RESTORE(state.depth_far);
    }
    if (groups & FX_COLOR_BUFFER_BIT) {
        FX_RESTORE(state.alpha_func);
        FX_RESTORE(state.alpha_ref);
        FX_RESTORE(state.blend_src_rgb);
        FX_RESTORE(state.blend_dst_rgb);
        FX_RESTORE(state.blend_src_a);
        FX_RESTORE(state.blend_dst_a);
        FX_RESTORE(state.blend_eq_rgb);
        FX_RESTORE(state.blend_eq_a);
        FX_RESTORE(state.blend_color);
        FX_RESTORE(state.logic_op);
        FX_RESTORE(state.color_mask);
        FX_RESTORE(state.clear_rgba);
        FX_RESTORE(state.draw_back);
    }
    if (groups & FX_SCISSOR_BIT)
        FX_RESTORE(state.scissor);
    if (groups & FX_POINT_BIT)
        FX_RESTORE(state.point_size);
    if (groups & FX_LINE_BIT) {
        FX_RESTORE(state.line_width);
        FX_RESTORE(state.stipple_factor);
        FX_RESTORE(state.stipple_pattern);
    }
}

void fx_restore_state(fx_context *ctx, const fx_saved_state *saved, uint32_t groups)
{
    if (ctx == NULL)
        return;
    if (saved == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    if (groups & FX_CURRENT_BIT) {
        FX_RESTORE(current_rgba);
        FX_RESTORE(current_texcoord);
        FX_RESTORE(lighting.current_normal);
    }
    if (groups & FX_LIGHTING_BIT)
        fx_restore_lighting(ctx, saved);
    if (groups & FX_TRANSFORM_BIT) {
        FX_RESTORE(matrix_mode);
        FX_RESTORE(clip_plane);
        FX_RESTORE(clip_enables);
        FX_RESTORE(lighting.normalize);
        FX_RESTORE(lighting.rescale_normal);
    }
    if (groups & FX_TEXTURE_BIT) {   /* each unit whole: texture, environment, enable */
        FX_RESTORE(state.unit);
        FX_RESTORE(texgen);
        FX_RESTORE(active_texture);
    }
    fx_restore_fragment(ctx, saved, groups);
    fx_restore_enables(ctx, saved, groups);
}

#else /* FX_CFG_ATTRIB == 0: the calls report that the feature is not built */

void fx_save_state(fx_context *ctx, fx_saved_state *out)
{
    (void)out;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_restore_state(fx_context *ctx, const fx_saved_state *saved, uint32_t groups)
{
    (void)saved; (void)groups;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

#endif
