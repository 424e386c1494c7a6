/* The context: initial state, the error flag, attachments and the state setters. */
#include <string.h>
#include "fx_internal.h"

static void fx_identity(fx_fixed m[16])
{
    uint8_t i;
    for (i = 0; i < 16; i++)
        m[i] = (i % 5u == 0) ? FX_ONE : 0;
}

/* GL's initial texture state of a unit: MODULATE; COMBINE's defaults; texgen EYE_LINEAR
 * with planes s = (1, 0, 0, 0), t = (0, 1, 0, 0); current coordinates (0, 0, 0, 1). */
static void fx_init_unit(fx_context *ctx, uint8_t u)
{
    struct fx_texunit *t = &ctx->state.unit[u];
    uint8_t k;
    t->mode = 1;
    t->combine_rgb = 1;
    t->combine_a = 1;
    t->src_rgb[0] = t->src_a[0] = 0;    /* TEXTURE */
    t->src_rgb[1] = t->src_a[1] = 5;    /* PREVIOUS */
    t->src_rgb[2] = t->src_a[2] = 3;    /* CONSTANT */
    t->op_rgb[0] = t->op_rgb[1] = 0;    /* SRC_COLOR */
    t->op_rgb[2] = 2;                   /* SRC_ALPHA */
    for (k = 0; k < 3; k++)
        t->op_a[k] = 2;
    for (k = 0; k < 4; k++)
        ctx->texgen[u].mode[k] = 1;
    ctx->texgen[u].object_plane[0][0] = ctx->texgen[u].eye_plane[0][0] = FX_ONE;
    ctx->texgen[u].object_plane[1][1] = ctx->texgen[u].eye_plane[1][1] = FX_ONE;
    ctx->current_texcoord[u][3] = FX_ONE;
}

void fx_init(fx_context *ctx)
{
    uint8_t u;
    if (ctx == NULL)
        return;
    memset(ctx, 0, sizeof *ctx);
    fx_identity(ctx->modelview.m[0]);
    fx_identity(ctx->projection.m[0]);
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        fx_identity(ctx->texture[u].m[0]);
    ctx->state.depth_near = 0;
    ctx->state.depth_far = FX_ONE;
    ctx->state.clear_depth = ((uint32_t)1 << 24) - 1u;
    ctx->state.depth_func = 1; /* LESS */
#if FX_CFG_DEPTH_TEXTURE
    ctx->state.peel_func = 4;  /* GREATER: behind the layer peeled */
#endif
    ctx->state.depth_write = 1;
    ctx->state.color_mask = 0xF;
    ctx->state.shade_smooth = 1;
    ctx->state.point_size = 1;
    ctx->state.line_width = 1;
    ctx->state.stipple_factor = 1;
    ctx->state.stipple_pattern = 0xFFFFu;
    ctx->state.cull_face = 1; /* BACK */
    ctx->state.front_ccw = 1;
    ctx->state.draw_back = 1;
    ctx->state.alpha_func = 7; /* ALWAYS */
    for (u = 0; u < 2; u++) {
        ctx->state.stencil[u].func = 7;
        ctx->state.stencil[u].value_mask = 0xFF;
        ctx->state.stencil[u].write_mask = 0xFF;
    }
    ctx->state.blend_src_rgb = 1; /* ONE */
    ctx->state.blend_src_a = 1;
    ctx->state.logic_op = 3;      /* COPY */
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        fx_init_unit(ctx, u);
    ctx->state.fog_mode = 1;      /* EXP */
    ctx->state.fog_density = FX_ONE;
    ctx->state.fog_end = FX_ONE;
    memset(ctx->current_rgba, 255, sizeof ctx->current_rgba);
    fx_light_init(ctx);
}

void fx_set_error(fx_context *ctx, fx_error err)
{
    if (ctx->error == FX_NO_ERROR)
        ctx->error = err;
}

void fx_not_built(fx_context *ctx)
{
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

fx_error fx_get_error(fx_context *ctx)
{
    fx_error e;
    if (ctx == NULL)
        return FX_INVALID_VALUE;
    e = ctx->error;
    ctx->error = FX_NO_ERROR;
    return e;
}

const fx_buffer *fx_draw_target(const fx_context *ctx)
{
    const fx_buffer *b = &ctx->color[ctx->state.draw_back ? 0 : 1];
    return b->data != NULL ? b : NULL;
}

int fx_have_target(fx_context *ctx)
{
    if (fx_draw_target(ctx) == NULL) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return 0;
    }
    return 1;
}

/* Size every attached buffer must share: that of any one already attached. */
static const fx_buffer *fx_any_attached(const fx_context *ctx, fx_enum skip)
{
    if (skip != FX_COLOR_BACK && ctx->color[0].data) return &ctx->color[0];
    if (skip != FX_COLOR_FRONT && ctx->color[1].data) return &ctx->color[1];
    if (skip != FX_DEPTH && ctx->depth.data) return &ctx->depth;
    if (skip != FX_STENCIL && ctx->stencil.data) return &ctx->stencil;
    if (skip != FX_ACCUM && ctx->accum.data) return &ctx->accum;
#if FX_CFG_DEPTH_TEXTURE
    if (skip != FX_DEPTH_PEEL && ctx->peel.data) return &ctx->peel;
#endif
    return NULL;
}

static int fx_format_fits(fx_enum attachment, fx_format f)
{
    switch (attachment) {
    case FX_COLOR_BACK:
    case FX_COLOR_FRONT:
        return fx_is_color_format(f);
    case FX_DEPTH:
#if FX_CFG_DEPTH_TEXTURE
    case FX_DEPTH_PEEL:
#endif
        return f == FX_DEPTH16 || f == FX_DEPTH24;
    case FX_STENCIL:
        return fx_stencil_planes(f) != 0;
    case FX_ACCUM:
        return f == FX_ACCUM16;
    default:
        return 0;
    }
}

static fx_buffer *fx_attachment_slot(fx_context *ctx, fx_enum attachment)
{
    switch (attachment) {
    case FX_COLOR_BACK: return &ctx->color[0];
    case FX_COLOR_FRONT: return &ctx->color[1];
    case FX_DEPTH: return &ctx->depth;
    case FX_STENCIL: return &ctx->stencil;
    case FX_ACCUM: return &ctx->accum;
    case FX_DEPTH_PEEL: return &ctx->peel;
    default: return NULL;
    }
}

void fx_attach(fx_context *ctx, fx_enum attachment, const fx_buffer *buffer)
{
    fx_buffer *slot;
    const fx_buffer *other;
    if (ctx == NULL)
        return;
    if (ctx->rec.mode != FX_REC_OFF) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return;
    }
    slot = fx_attachment_slot(ctx, attachment);
    if (slot == NULL) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (buffer == NULL) {
        memset(slot, 0, sizeof *slot);
        return;
    }
    if (!fx_buffer_valid(buffer)) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    if ((attachment == FX_STENCIL && !FX_CFG_STENCIL) || (attachment == FX_ACCUM && !FX_CFG_ACCUM) ||
        (attachment == FX_DEPTH_PEEL && !FX_CFG_DEPTH_TEXTURE)) {
        fx_set_error(ctx, FX_INVALID_OPERATION);   /* the feature is not built */
        return;
    }
    if (!fx_format_fits(attachment, buffer->format)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    other = fx_any_attached(ctx, attachment);
    if (other && (other->width != buffer->width || other->height != buffer->height)) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    *slot = *buffer;
}

void fx_draw_buffer(fx_context *ctx, fx_enum front_or_back)
{
    if (ctx == NULL)
        return;
    if (front_or_back != FX_FRONT && front_or_back != FX_BACK) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.draw_back = front_or_back == FX_BACK;
}

void fx_swap_buffers(fx_context *ctx)
{
    fx_buffer t;
    if (ctx == NULL)
        return;
    if (ctx->rec.mode != FX_REC_OFF) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return;
    }
    t = ctx->color[0];
    ctx->color[0] = ctx->color[1];
    ctx->color[1] = t;
}

static uint16_t fx_enable_bit(fx_enum cap)
{
    switch (cap) {
    case FX_DEPTH_TEST: return FX_EN_DEPTH_TEST;
    case FX_SCISSOR_TEST: return FX_EN_SCISSOR;
    case FX_CULL_FACE: return FX_EN_CULL;
    case FX_POLYGON_OFFSET_FILL: return FX_EN_OFFSET_FILL;
    case FX_ALPHA_TEST: return FX_EN_ALPHA_TEST;
    case FX_STENCIL_TEST: return FX_CFG_STENCIL ? FX_EN_STENCIL_TEST : 0;
    case FX_BLEND: return FX_CFG_BLEND ? FX_EN_BLEND : 0;
    case FX_COLOR_LOGIC_OP: return FX_CFG_BLEND ? FX_EN_LOGIC_OP : 0;
    case FX_FOG: return FX_CFG_FOG ? FX_EN_FOG : 0;
    case FX_LINE_STIPPLE: return FX_CFG_LINES ? FX_EN_LINE_STIPPLE : 0;
    case FX_DEPTH_PEEL_TEST: return FX_CFG_DEPTH_TEXTURE ? FX_EN_PEEL_TEST : 0;
    default: return 0;
    }
}

/* Vertex-side capabilities: FX_TEXTURE_2D and texgen of the active unit, clip planes. */
static int fx_set_unit_enable(fx_context *ctx, fx_enum cap, int on)
{
    uint8_t u = ctx->active_texture;
    if (!FX_CFG_TEXTURE && (cap == FX_TEXTURE_2D || (cap >= FX_TEXTURE_GEN_S && cap <= FX_TEXTURE_GEN_Q)))
        return 0;    /* not built: an invalid enum */
    if (cap == FX_TEXTURE_2D) {
        ctx->state.unit[u].enabled = on != 0;
        return 1;
    }
    if (cap >= FX_TEXTURE_GEN_S && cap <= FX_TEXTURE_GEN_Q) {
        uint8_t bit = (uint8_t)(1u << ((uint32_t)cap - (uint32_t)FX_TEXTURE_GEN_S));
        ctx->texgen[u].enabled = (uint8_t)(on ? ctx->texgen[u].enabled | bit
                                              : ctx->texgen[u].enabled & ~bit);
        return 1;
    }
    if (cap >= FX_CLIP_PLANE0 && cap < FX_CLIP_PLANE0 + FX_USER_CLIP_PLANES) {
        uint8_t bit = (uint8_t)(1u << ((uint32_t)cap - (uint32_t)FX_CLIP_PLANE0));
        ctx->clip_enables = (uint8_t)(on ? ctx->clip_enables | bit : ctx->clip_enables & ~bit);
        return 1;
    }
    return 0;
}

static void fx_set_enable(fx_context *ctx, fx_enum cap, int on)
{
    uint16_t bit;
    if (ctx == NULL)
        return;
    if (fx_set_unit_enable(ctx, cap, on) || fx_light_enable(ctx, cap, on))
        return;
    bit = fx_enable_bit(cap);
    if (bit == 0) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (on)
        ctx->state.enables = (uint16_t)(ctx->state.enables | bit);
    else
        ctx->state.enables = (uint16_t)(ctx->state.enables & ~bit);
}

void fx_enable(fx_context *ctx, fx_enum cap) { fx_set_enable(ctx, cap, 1); }
void fx_disable(fx_context *ctx, fx_enum cap) { fx_set_enable(ctx, cap, 0); }

static int fx_rect_valid(int32_t x, int32_t y, int32_t w, int32_t h, int32_t limit)
{
    return w >= 0 && h >= 0 && w <= limit && h <= limit && x >= -limit && x <= limit &&
           y >= -limit && y <= limit;
}

void fx_viewport(fx_context *ctx, int32_t x, int32_t y, int32_t width, int32_t height)
{
    if (ctx == NULL)
        return;
    if (!fx_rect_valid(x, y, width, height, FX_MAX_VIEWPORT)) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    ctx->state.viewport.x = x;
    ctx->state.viewport.y = y;
    ctx->state.viewport.w = width;
    ctx->state.viewport.h = height;
}

void fx_scissor(fx_context *ctx, int32_t x, int32_t y, int32_t width, int32_t height)
{
    if (ctx == NULL)
        return;
    /* GL accepts any non-negative box; larger than the limits is the same as the limits. */
    if (width < 0 || height < 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    ctx->state.scissor.x = fx_clamp32(x, -FX_MAX_VIEWPORT, FX_MAX_VIEWPORT);
    ctx->state.scissor.y = fx_clamp32(y, -FX_MAX_VIEWPORT, FX_MAX_VIEWPORT);
    ctx->state.scissor.w = fx_clamp32(width, 0, 2 * FX_MAX_VIEWPORT);
    ctx->state.scissor.h = fx_clamp32(height, 0, 2 * FX_MAX_VIEWPORT);
}

static fx_fixed fx_clamp_unit(fx_fixed v)
{
    return fx_clamp32(v, 0, FX_ONE);
}

void fx_depth_range(fx_context *ctx, fx_fixed near_val, fx_fixed far_val)
{
    if (ctx == NULL)
        return;
    ctx->state.depth_near = fx_clamp_unit(near_val);
    ctx->state.depth_far = fx_clamp_unit(far_val);
}

uint8_t fx_unit_to_u8(fx_fixed v)
{
    /* round(c * 255) for c in [0, 1] */
    uint32_t c = (uint32_t)fx_clamp_unit(v);
    return (uint8_t)((c * 255u + 32768u) >> 16);
}

void fx_clear_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    if (ctx == NULL)
        return;
    ctx->state.clear_rgba[0] = fx_unit_to_u8(r);
    ctx->state.clear_rgba[1] = fx_unit_to_u8(g);
    ctx->state.clear_rgba[2] = fx_unit_to_u8(b);
    ctx->state.clear_rgba[3] = fx_unit_to_u8(a);
}

void fx_clear_depth(fx_context *ctx, fx_fixed depth)
{
    uint64_t d;
    if (ctx == NULL)
        return;
    d = (uint64_t)(uint32_t)fx_clamp_unit(depth) * (((uint32_t)1 << 24) - 1u);
    ctx->state.clear_depth = (uint32_t)((d + 32768u) >> 16);
}

/* FX_NEVER..FX_ALWAYS to 0..7, or -1. */
int32_t fx_func_index(fx_enum func)
{
    if (func < FX_NEVER || func > FX_ALWAYS)
        return -1;
    return (int32_t)func - (int32_t)FX_NEVER;
}

/* The comparison func as 0..7 into *out; FX_INVALID_ENUM and *out unchanged if it is
 * none. */
static void fx_set_func(fx_context *ctx, fx_enum func, uint8_t *out)
{
    int32_t f = fx_func_index(func);
    if (f < 0) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    *out = (uint8_t)f;
}

void fx_depth_func(fx_context *ctx, fx_enum func)
{
    if (ctx == NULL)
        return;
    fx_set_func(ctx, func, &ctx->state.depth_func);
}

void fx_peel_func(fx_context *ctx, fx_enum func)
{
#if FX_CFG_DEPTH_TEXTURE
    if (ctx == NULL)
        return;
    fx_set_func(ctx, func, &ctx->state.peel_func);
#else
    (void)func;
    fx_peel_copy(ctx);   /* not built: the same FX_INVALID_OPERATION */
#endif
}

void fx_depth_mask(fx_context *ctx, int write)
{
    if (ctx == NULL)
        return;
    ctx->state.depth_write = write != 0;
}

void fx_color_mask(fx_context *ctx, int r, int g, int b, int a)
{
    if (ctx == NULL)
        return;
    ctx->state.color_mask = (uint8_t)((r != 0) | (g != 0) << 1 | (b != 0) << 2 | (a != 0) << 3);
}

void fx_shade_model(fx_context *ctx, fx_enum mode)
{
    if (ctx == NULL)
        return;
    if (mode != FX_FLAT && mode != FX_SMOOTH) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.shade_smooth = mode == FX_SMOOTH;
}

void fx_cull_face(fx_context *ctx, fx_enum face)
{
    if (ctx == NULL)
        return;
    if (face != FX_FRONT && face != FX_BACK && face != FX_FRONT_AND_BACK) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.cull_face = (uint8_t)((int32_t)face - (int32_t)FX_FRONT);
}

void fx_front_face(fx_context *ctx, fx_enum winding)
{
    if (ctx == NULL)
        return;
    if (winding != FX_CW && winding != FX_CCW) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->state.front_ccw = winding == FX_CCW;
}

void fx_polygon_offset(fx_context *ctx, fx_fixed factor, fx_fixed units)
{
    if (ctx == NULL)
        return;
    ctx->state.offset_factor = factor;
    ctx->state.offset_units = units;
}

void fx_dirty_rect(const fx_context *ctx, fx_rect *out)
{
    if (ctx == NULL || out == NULL)
        return;
    *out = ctx->dirty;
}

void fx_dirty_reset(fx_context *ctx)
{
    if (ctx == NULL)
        return;
    memset(&ctx->dirty, 0, sizeof ctx->dirty);
}

void fx_dirty_add(fx_rect *dirty, int32_t x0, int32_t row0, int32_t x1, int32_t row1)
{
    if (dirty == NULL || x0 >= x1 || row0 >= row1)
        return;
    if (dirty->w == 0) {
        dirty->x = x0;
        dirty->y = row0;
        dirty->w = x1 - x0;
        dirty->h = row1 - row0;
        return;
    }
    if (x0 > dirty->x) x0 = dirty->x;
    if (row0 > dirty->y) row0 = dirty->y;
    if (x1 < dirty->x + dirty->w) x1 = dirty->x + dirty->w;
    if (row1 < dirty->y + dirty->h) row1 = dirty->y + dirty->h;
    dirty->x = x0;
    dirty->y = row0;
    dirty->w = x1 - x0;
    dirty->h = row1 - row0;
}

void fx_force_general_spans(fx_context *ctx, int on)
{
    if (ctx == NULL)
        return;
    ctx->force_general_spans = on != 0;
}
