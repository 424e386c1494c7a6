/* Texture coordinates per vertex: arrays or the current coordinates, generation
 * (OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP; GL 1.5 2.11.4), the texture matrix of each unit, and the
 * binding of textures to units. */
#include <string.h>
#include "fx_internal.h"
#include "fx_xform.h"

#if FX_CFG_TEXTURE

void fx_texcoord_array(fx_context *ctx, uint8_t unit, uint8_t size, fx_enum type,
                       int32_t stride, uint32_t count, fx_fixed scale, const void *pointer)
{
    fx_array *a;
    if (ctx == NULL)
        return;
    if (type != FX_FIXED_TYPE && type != FX_SHORT) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (unit >= FX_TEXTURE_UNITS || size < 1 || size > 4 || stride < 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    a = &ctx->texcoord_array[unit];
    memset(a, 0, sizeof *a);
    if (pointer == NULL)
        return;
    a->pointer = pointer;
    a->count = count;
    a->size = size;
    a->type = type == FX_SHORT ? FX_ARRAY_SHORT : FX_ARRAY_FIXED;
    a->stride = stride != 0 ? stride : (int32_t)size * (type == FX_SHORT ? 2 : 4);
    a->scale = scale;
}

void fx_texcoord(fx_context *ctx, uint8_t unit, fx_fixed s, fx_fixed t, fx_fixed r, fx_fixed q)
{
    if (ctx == NULL)
        return;
    if (unit >= FX_TEXTURE_UNITS) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    ctx->current_texcoord[unit][0] = s;
    ctx->current_texcoord[unit][1] = t;
    ctx->current_texcoord[unit][2] = r;
    ctx->current_texcoord[unit][3] = q;
}

/* The fields of a texture description the sampler relies on: a texture format, level
 * pointers for every level supplied, and for FX_P4 / FX_P8 with a palette its format
 * and enough entries (a palette-less FX_P4 / FX_P8 is an incomplete texture: the unit
 * is off, as fx_texture_complete says).  Issue 17, C3: a format that is no texture
 * format, a bad palette format or a short palette used to be accepted and read out of
 * bounds when sampled. */
static int fx_texture_fields_ok(const fx_texture *tex)
{
    uint32_t k;
    switch (tex->format) {
    case FX_RGBA8888: case FX_RGB565: case FX_RGBA4444: case FX_RGBA5551: case FX_LA88:
    case FX_L8: case FX_A8: case FX_I8:
        break;
#if FX_CFG_DEPTH_TEXTURE
    case FX_DEPTH16:
    case FX_DEPTH24:
        /* compare: 0 off or 1 + NEVER..ALWAYS; depth_mode: LUMINANCE, INTENSITY, ALPHA */
        if (tex->compare > 8 || tex->depth_mode > 2)
            return 0;
        break;
#endif
    case FX_P4:
    case FX_P8:
        if (tex->palette == NULL)
            break;
        if (tex->palette_format != FX_RGB565 && tex->palette_format != FX_RGBA8888)
            return 0;
        if (tex->palette_size < (tex->format == FX_P4 ? 16u : 256u))
            return 0;
        break;
    default:
        return 0;
    }
    if (tex->levels == 0 || tex->levels > FX_MAX_LEVELS ||
        (tex->compare != 0 && tex->format != FX_DEPTH16 && tex->format != FX_DEPTH24))
        return 0;
    for (k = 0; k < tex->levels; k++)
        if (tex->level[k] == NULL || !fx_texel_aligned((fx_format)tex->format, tex->level[k]))
            return 0;
    return 1;
}

void fx_bind_texture(fx_context *ctx, const fx_texture *tex)
{
    struct fx_texunit *u;
    if (ctx == NULL)
        return;
    u = &ctx->state.unit[ctx->active_texture];
    if (tex == NULL) {
        memset(&u->tex, 0, sizeof u->tex);
        return;
    }
    if (tex->levels == 0 || tex->levels > FX_MAX_LEVELS || tex->level[0] == NULL ||
        tex->width == 0 || tex->height == 0 || tex->width > FX_MAX_SIZE ||
        tex->height > FX_MAX_SIZE || tex->wrap_s > FX_WRAP_MIRRORED_REPEAT ||
        tex->wrap_t > FX_WRAP_MIRRORED_REPEAT || tex->min_filter > FX_FILTER_LINEAR_MIPMAP_LINEAR ||
        tex->mag_filter > FX_FILTER_LINEAR || !fx_texture_fields_ok(tex)) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    u->tex = *tex;
}

/* ---- generation ------------------------------------------------------------------ */

static int32_t fx_texgen_coord(fx_enum coord)
{
    return (coord >= FX_TEXTURE_GEN_S && coord <= FX_TEXTURE_GEN_Q)
               ? (int32_t)coord - (int32_t)FX_TEXTURE_GEN_S
               : -1;
}

/* SPHERE_MAP needs the eye normal (FX_CFG_LIGHTING) and, as GL, s or t. */
static int fx_texgen_mode_valid(int32_t c, fx_enum mode)
{
    if (mode == FX_SPHERE_MAP)
        return FX_CFG_LIGHTING && (c == 0 || c == 1);
    return c >= 0 && (mode == FX_OBJECT_LINEAR || mode == FX_EYE_LINEAR);
}

void fx_texgen_mode(fx_context *ctx, fx_enum coord, fx_enum mode)
{
    int32_t c = fx_texgen_coord(coord);
    if (ctx == NULL)
        return;
    if (!fx_texgen_mode_valid(c, mode)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->texgen[ctx->active_texture].mode[c] =
        mode == FX_OBJECT_LINEAR ? 0 : (mode == FX_EYE_LINEAR ? 1 : FX_TEXGEN_SPHERE);
}

void fx_texgen_plane(fx_context *ctx, fx_enum coord, fx_enum mode, const fx_fixed plane[4])
{
    int32_t c = fx_texgen_coord(coord);
    fx_texgen *g;
    if (ctx == NULL)
        return;
    if (c < 0 || (mode != FX_OBJECT_LINEAR && mode != FX_EYE_LINEAR)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (plane == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    g = &ctx->texgen[ctx->active_texture];
    if (mode == FX_OBJECT_LINEAR) {
        memcpy(g->object_plane[c], plane, 4 * sizeof plane[0]);
    } else {
        /* GL: p' = p M^-1 with the modelview current now */
        fx_fixed mv[16], inv[16];
        fx_modelview_fixed(ctx, mv);
        if (!fx_mat_affine_inverse(mv, inv)) {
            fx_set_error(ctx, FX_INVALID_OPERATION);
            return;
        }
        fx_plane_transform(plane, inv, g->eye_plane[c]);
    }
}


#if FX_CFG_LIGHTING
/* Sphere map s, t (GL 1.5 2.11.4): r = u - 2 n (n . u) with u the unit vector from the
 * eye to the vertex and n the eye normal, then s, t = r_x / m + 1/2, r_y / m + 1/2 with
 * m = 2 |(r_x, r_y, r_z + 1)|, i.e. half the x, y of that vector made unit, plus 1/2.
 * FX_LV_FRAC bits throughout: components of n below 2^31 keep n (n . u) below 2^63
 * and r below 2^40.  r = (0, 0, -1) (m = 0) gives (1/2, 1/2). */
static void fx_sphere_map(const fx_fixed eye[4], const int32_t normal[3], fx_fixed st[2])
{
    int64_t e[3], r[3], nu;
    int32_t unit[3], p[3];
    uint32_t k;
    for (k = 0; k < 3; k++)
        e[k] = eye[k];
    fx_unit_vector(e, unit);
    nu = (int64_t)normal[0] * unit[0] + (int64_t)normal[1] * unit[1] +
         (int64_t)normal[2] * unit[2];
    nu = fx_shr64(nu, FX_LV_FRAC);                      /* below 2^32 */
    for (k = 0; k < 3; k++)
        r[k] = unit[k] - fx_shr64((int64_t)normal[k] * nu, FX_LV_FRAC - 1);
    r[2] += (int64_t)1 << FX_LV_FRAC;
    fx_unit_vector(r, p);
    for (k = 0; k < 2; k++)   /* p / 2 + 1/2, FX_LV_FRAC to 16 bits, rounded */
        st[k] = (fx_fixed)fx_shr32(p[k] + ((int32_t)1 << FX_LV_FRAC) + (1 << 8), 9);
}
#endif

/* The s, t, r, q of unit u for a vertex: array or current, generated where enabled,
 * then times the unit's texture matrix. */
void fx_vertex_texcoord(const fx_context *ctx, uint32_t u, uint32_t element,
                        const fx_fixed object[4], const fx_fixed eye[4],
                        const int32_t normal[3], int32_t out[4])
{
    const fx_array *a = &ctx->texcoord_array[u];
    const fx_texgen *g = &ctx->texgen[u];
    const fx_matrix_stack_short *tm = &ctx->texture[u];
    fx_fixed tc[4];
    uint32_t k;
    memcpy(tc, ctx->current_texcoord[u], sizeof tc);
    if (a->type != 0) {
        const uint8_t *src = (const uint8_t *)a->pointer + (size_t)element * (size_t)a->stride;
        tc[1] = 0;
        tc[2] = 0;
        tc[3] = FX_ONE;
        if (a->type == FX_ARRAY_SHORT) {
            int16_t sv[4];
            memcpy(sv, src, (size_t)a->size * sizeof sv[0]);
            for (k = 0; k < a->size; k++)
                tc[k] = fx_sat32((int64_t)sv[k] * a->scale);
        } else {
            memcpy(tc, src, (size_t)a->size * sizeof tc[0]);
        }
    }
#if FX_CFG_LIGHTING
    if (((g->enabled & 1u) && g->mode[0] == FX_TEXGEN_SPHERE) ||
        ((g->enabled & 2u) && g->mode[1] == FX_TEXGEN_SPHERE)) {
        fx_fixed st[2];
        fx_sphere_map(eye, normal, st);
        for (k = 0; k < 2; k++)
            if ((g->enabled & (1u << k)) && g->mode[k] == FX_TEXGEN_SPHERE) tc[k] = st[k];
    }
#else
    (void)normal;
#endif
    for (k = 0; k < 4; k++)
        if ((g->enabled & (1u << k)) && g->mode[k] != FX_TEXGEN_SPHERE)
            tc[k] = g->mode[k] == 0 ? fx_dot4(g->object_plane[k], 1, object)
                                    : fx_dot4(g->eye_plane[k], 1, eye);
    fx_pmat_apply(tm->m[tm->top], tm->shift[tm->top], tc, out, NULL);
}

#else /* FX_CFG_TEXTURE == 0: the calls report that the feature is not built */

void fx_texcoord_array(fx_context *ctx, uint8_t unit, uint8_t size, fx_enum type,
                       int32_t stride, uint32_t count, fx_fixed scale, const void *pointer)
{
    (void)unit; (void)size; (void)type; (void)stride; (void)count; (void)scale; (void)pointer;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_texcoord(fx_context *ctx, uint8_t unit, fx_fixed s, fx_fixed t, fx_fixed r, fx_fixed q)
{
    (void)unit; (void)s; (void)t; (void)r; (void)q;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_bind_texture(fx_context *ctx, const fx_texture *tex)
{
    (void)tex;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_texgen_mode(fx_context *ctx, fx_enum coord, fx_enum mode)
{
    (void)coord; (void)mode;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

void fx_texgen_plane(fx_context *ctx, fx_enum coord, fx_enum mode, const fx_fixed plane[4])
{
    (void)coord; (void)mode; (void)plane;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
}

/* No unit samples: the coordinates are never read. */
void fx_vertex_texcoord(const fx_context *ctx, uint32_t u, uint32_t element,
                        const fx_fixed object[4], const fx_fixed eye[4],
                        const int32_t normal[3], int32_t out[4])
{
    (void)ctx; (void)u; (void)element; (void)object; (void)eye; (void)normal;
    out[0] = out[1] = out[2] = 0;
    out[3] = FX_ONE;
}

#endif
