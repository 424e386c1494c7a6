/* Vertex arrays, the current colour and the draw calls: validation, primitive assembly
 * and the per-vertex transform; clip.c takes each triangle from there. */
#include <string.h>

#include "fx_internal.h"
#include "fx_xform.h"

/* One draw: where its vertices come from (pre-transformed window vertices, or the
 * arrays through element indices or from `first` on) and where they go. */
typedef struct fx_vertex_source {
    const fx_context *ctx;
    const fx_raster *raster;
    const fx_window_vertex *window;
    const uint8_t *indices;
    uint8_t index_bytes;        /* 1 or 2 */
    uint32_t first;
    fx_viewmap map;
    fx_light_work *light;       /* array draws: normals and lighting (light.c) */
} fx_vertex_source;

/* ---- arrays and the current colour --------------------------------------------------- */

static uint8_t fx_component_bytes(uint8_t type)
{
    return type == FX_ARRAY_SHORT ? 2 : (type == FX_ARRAY_UBYTE ? 1 : 4);
}

/* Stores an array; a zero stride is resolved to the packed size here, so fetches need
 * not check for it. */
static void fx_set_array(fx_array *a, uint8_t size, uint8_t type, int32_t stride, uint32_t count,
                      fx_fixed scale, const void *pointer)
{
    memset(a, 0, sizeof *a);
    if (pointer == NULL) return;
    a->pointer = pointer;
    a->count = count;
    a->stride = stride != 0 ? stride : (int32_t)size * fx_component_bytes(type);
    a->scale = scale;
    a->size = size;
    a->type = type;
}

void fx_vertex_array(fx_context *ctx, uint8_t size, fx_enum type, int32_t stride,
                     uint32_t count, fx_fixed scale, const void *pointer)
{
    uint8_t array_type;
    if (ctx == NULL) return;
    if (type == FX_FIXED_TYPE) array_type = FX_ARRAY_FIXED;
    else if (type == FX_SHORT) array_type = FX_ARRAY_SHORT;
    else {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (size < 2 || size > 4 || stride < 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    fx_set_array(&ctx->vertex_array, size, array_type, stride, count, scale, pointer);
}

void fx_color_array(fx_context *ctx, uint8_t size, fx_enum type, int32_t stride,
                    uint32_t count, const void *pointer)
{
    uint8_t array_type;
    if (ctx == NULL) return;
    if (type == FX_UNSIGNED_BYTE) array_type = FX_ARRAY_UBYTE;
    else if (type == FX_FIXED_TYPE) array_type = FX_ARRAY_FIXED;
    else {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (size != 4 || stride < 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    fx_set_array(&ctx->color_array, size, array_type, stride, count, 0, pointer);
}

void fx_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    if (ctx == NULL) return;
    ctx->current_rgba[0] = fx_unit_to_u8(r);
    ctx->current_rgba[1] = fx_unit_to_u8(g);
    ctx->current_rgba[2] = fx_unit_to_u8(b);
    ctx->current_rgba[3] = fx_unit_to_u8(a);
}

/* ---- fetching and transforming one vertex -------------------------------------------- */

static const uint8_t *fx_element_address(const fx_array *a, uint32_t element)
{
    return (const uint8_t *)a->pointer + (size_t)element * (size_t)a->stride;
}

/* Object position of an element; missing z is 0 and missing w is 1, as GL.  Components
 * are copied out with memcpy since the caller's data need not be aligned. */
static void fx_fetch_position(const fx_array *a, uint32_t element, fx_fixed p[4])
{
    const uint8_t *src = fx_element_address(a, element);
    uint8_t k;
    p[2] = 0;
    p[3] = FX_ONE;
    if (a->type == FX_ARRAY_SHORT) {
        int16_t s[4];
        memcpy(s, src, (size_t)a->size * sizeof s[0]);
        for (k = 0; k < a->size; k++) p[k] = fx_sat32((int64_t)s[k] * a->scale);
    } else {
        memcpy(p, src, (size_t)a->size * sizeof p[0]);
    }
}

/* Vertex colour in [0, FX_C_MAX]: fixed colours keep their 16 fraction bits
 * (clamp(c) * 255 is exactly 8.16), bytes and the current colour are shifted up. */
static void fx_fetch_color(const fx_context *ctx, uint32_t element, int32_t rgba[4])
{
    const fx_array *a = &ctx->color_array;
    uint8_t k;
    if (a->type == FX_ARRAY_FIXED) {
        fx_fixed c[4];
        memcpy(c, fx_element_address(a, element), sizeof c);
        for (k = 0; k < 4; k++) rgba[k] = fx_clamp32(c[k], 0, FX_ONE) * 255;
    } else {
        const uint8_t *bytes = a->type == FX_ARRAY_UBYTE ? fx_element_address(a, element)
                                                      : ctx->current_rgba;
        for (k = 0; k < 4; k++) rgba[k] = (int32_t)bytes[k] << FX_C_FRAC;
    }
}

/* Array element to clip space (triangle corner `corner`): eye = modelview * object
 * (S15.16: fog, texgen, user planes, lighting) and clip = (projection * modelview) *
 * object (the draw's product, kept in the modelview stack), whose precise value (win)
 * the clipper maps: both from the object position, so a panel's ortho or a near frustum
 * keeps its precision to the window. */
static void fx_load_vertex(const fx_vertex_source *src, uint32_t element, uint32_t corner,
                        fx_clip_vertex *out, fx_win_pos *win)
{
    fx_light_work *light = src->light;
    const fx_context *ctx = src->ctx;
    fx_fixed object[4], eye[4];
    int64_t clip[4];
    const fx_matrix_stack *mv = &ctx->modelview;
    uint32_t u;
    int frac;
    fx_fetch_position(&ctx->vertex_array, element, object);
    fx_pmat_apply(mv->m[mv->top], mv->shift[mv->top], object, eye, NULL);
    frac = fx_pmat_apply(mv->mvp, mv->mvp_shift, object, &out->a[FX_ATTR_POS], clip);
    /* the clip position with FX_W_FRAC bits (the precise one has 16 to 56, and below
     * 2^47 at 16) */
    for (u = 0; u < 4; u++)
        win->c[u] = frac >= FX_W_FRAC ? fx_shr64(clip[u], (unsigned)(frac - FX_W_FRAC))
                                      : clip[u] * ((int64_t)1 << (FX_W_FRAC - frac));
    fx_fetch_color(ctx, element, &out->a[FX_ATTR_RGBA]);
    if (light->normals) {
        fx_eye_normal(ctx, element, light->normal[corner]);
        memcpy(light->eye[corner], eye, sizeof eye);
    }
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        fx_vertex_texcoord(ctx, u, element, object, eye, light->normal[corner],
                           &out->a[FX_ATTR_TEX + 4 * u]);
    /* fog coordinate: the eye distance, approximated by |z_eye| as GL allows */
    out->a[FX_ATTR_FOG] = eye[2] < 0 ? fx_sat32(-(int64_t)eye[2]) : eye[2];
    for (u = 0; u < FX_USER_CLIP_PLANES; u++) {
        out->a[FX_ATTR_UCLIP + u] = fx_dot4(ctx->clip_plane[u], 1, eye);
    }
}

static uint32_t fx_read_index(const uint8_t *indices, uint8_t index_bytes, uint32_t i)
{
    uint16_t v;
    if (index_bytes == 1) return indices[i];
    memcpy(&v, indices + (size_t)i * 2u, sizeof v);
    return v;
}

/* Array element of the draw's i-th vertex. */
static uint32_t fx_source_element(const fx_vertex_source *src, uint32_t i)
{
    if (src->indices != NULL) return fx_read_index(src->indices, src->index_bytes, i);
    return src->first + i;
}

/* Window vertex to rasterizer vertex: x, y as given (S15.16 is FX_VTX_FRAC), z scaled
 * to the depth units, rounded (validated: |x|, |y| <= 2^29, z in [0, FX_ONE]). */
static void fx_window_to_vtx(const fx_window_vertex *v, int textured, fx_vtx *out)
{
    uint8_t k;
    out->x = v->x;
    out->y = v->y;
    out->z = (int32_t)(((int64_t)v->z * FX_Z_MAX + FX_ONE / 2) >> 16);
    out->w = v->w;
    for (k = 0; k < 4; k++) out->rgba[k] = (int32_t)v->rgba[k] << FX_C_FRAC;
    if (textured)   /* the rasterizer reads coordinates only of units that sample */
        memcpy(out->tex, v->tex, sizeof out->tex);
    out->fog = v->fog;
}

/* ---- primitive assembly -------------------------------------------------------------- */

static void fx_draw_window_triangle(const fx_vertex_source *src, uint32_t i0, uint32_t i1,
                                 uint32_t i2)
{
    fx_vtx *v = src->raster->work->clip_scratch.window;
    int textured = src->raster->texturing != 0;
    fx_window_to_vtx(&src->window[i0], textured, &v[0]);
    fx_window_to_vtx(&src->window[i1], textured, &v[1]);
    fx_window_to_vtx(&src->window[i2], textured, &v[2]);
    fx_submit_triangle(src->raster, &v[0], &v[1], &v[2]);
}

static void fx_draw_array_triangle(const fx_vertex_source *src, uint32_t i0, uint32_t i1,
                                uint32_t i2)
{
    fx_clip_vertex *tri = src->raster->work->clip;
    fx_win_pos *win = src->raster->work->clip_win;   /* 96 bytes off the stack */
    fx_load_vertex(src, fx_source_element(src, i0), 0, &tri[0], &win[0]);
    fx_load_vertex(src, fx_source_element(src, i1), 1, &tri[1], &win[1]);
    fx_load_vertex(src, fx_source_element(src, i2), 2, &tri[2], &win[2]);
    if (src->light->lighting) fx_light_triangle(src->ctx, tri);
    fx_clip_triangle_at(src->raster, &src->map, tri, win);
}

/* One triangle of the draw, its vertices given by draw position, the last provoking. */
static void fx_draw_triangle(const fx_vertex_source *src, uint32_t i0, uint32_t i1, uint32_t i2)
{
    if (src->window != NULL) fx_draw_window_triangle(src, i0, i1, i2);
    else fx_draw_array_triangle(src, i0, i1, i2);
}

#if FX_CFG_LINES
/* Corner `from` of the work triangle copied to `to` (clip vertex, precise position, and
 * lighting's eye position and normal), so the triangle helpers take a line or a point
 * (fx_light_triangle finds a degenerate triangle facing front). */
static void fx_copy_corner(const fx_vertex_source *src, uint32_t from, uint32_t to)
{
    fx_work *w = src->raster->work;
    w->clip[to] = w->clip[from];
    w->clip_win[to] = w->clip_win[from];
    if (src->light->normals) {
        memcpy(src->light->eye[to], src->light->eye[from], sizeof src->light->eye[0]);
        memcpy(src->light->normal[to], src->light->normal[from], sizeof src->light->normal[0]);
    }
}

/* Vertex i of the draw into corner `corner` of the work triangle, lit when `lit`. */
static void fx_load_corner(const fx_vertex_source *src, uint32_t i, uint32_t corner)
{
    fx_work *w = src->raster->work;
    fx_load_vertex(src, fx_source_element(src, i), corner, &w->clip[corner], &w->clip_win[corner]);
}

/* The segment from draw position i0 to i1 from stipple counter `stipple`; returns the
 * counter after it. */
static uint32_t fx_draw_line(const fx_vertex_source *src, uint32_t i0, uint32_t i1, uint32_t stipple)
{
    fx_work *w = src->raster->work;
    if (src->window != NULL) {
        fx_vtx *v = w->clip_scratch.window;
        int textured = src->raster->texturing != 0;
        fx_window_to_vtx(&src->window[i0], textured, &v[0]);
        fx_window_to_vtx(&src->window[i1], textured, &v[1]);
        return fx_submit_line(src->raster, &v[0], &v[1], stipple);
    }
    fx_load_corner(src, i0, 0);
    fx_load_corner(src, i1, 1);
    fx_copy_corner(src, 1, 2);
    if (src->light->lighting) fx_light_triangle(src->ctx, w->clip);
    return fx_clip_line_at(src->raster, &src->map, w->clip, w->clip_win, stipple);
}

static void fx_draw_point(const fx_vertex_source *src, uint32_t i)
{
    fx_work *w = src->raster->work;
    if (src->window != NULL) {
        fx_vtx *v = w->clip_scratch.window;
        fx_window_to_vtx(&src->window[i], src->raster->texturing != 0, &v[0]);
        fx_submit_point(src->raster, &v[0]);
        return;
    }
    fx_load_corner(src, i, 0);
    fx_copy_corner(src, 0, 1);
    fx_copy_corner(src, 0, 2);
    if (src->light->lighting) fx_light_triangle(src->ctx, w->clip);
    fx_clip_point_at(src->raster, &src->map, w->clip, w->clip_win);
}

/* Points and lines in GL order: the stipple counter starts again at each FX_LINES
 * segment and runs on through a strip or loop. */
static void fx_draw_points_lines(const fx_vertex_source *src, fx_enum mode, uint32_t count)
{
    uint32_t i, stipple = 0;
    if (mode == FX_POINTS) {
        for (i = 0; i < count; i++) fx_draw_point(src, i);
    } else if (mode == FX_LINES) {
        for (i = 0; count - i >= 2u; i += 2u) (void)fx_draw_line(src, i, i + 1u, 0);
    } else {
        for (i = 0; i + 1u < count; i++) stipple = fx_draw_line(src, i, i + 1u, stipple);
        if (mode == FX_LINE_LOOP && count >= 2u) (void)fx_draw_line(src, count - 1u, 0, stipple);
    }
}
#endif

/* Walks the triangles of `count` vertices in GL order.  Odd strip triangles swap their
 * first two vertices so all keep one winding while vertex i + 2 stays last (provoking). */
static void fx_draw_primitives(const fx_vertex_source *src, fx_enum mode, uint32_t count)
{
    uint32_t i;
    if (mode == FX_TRIANGLES) {
        for (i = 0; count - i >= 3u; i += 3u) fx_draw_triangle(src, i, i + 1u, i + 2u);
    } else if (mode == FX_TRIANGLE_STRIP) {
        for (i = 0; i + 2u < count; i++) {
            if (i & 1u) fx_draw_triangle(src, i + 1u, i, i + 2u);
            else fx_draw_triangle(src, i, i + 1u, i + 2u);
        }
    } else if (mode == FX_TRIANGLE_FAN) {
        for (i = 0; i + 2u < count; i++) fx_draw_triangle(src, 0, i + 1u, i + 2u);
    } else {
#if FX_CFG_LINES
        fx_draw_points_lines(src, mode, count);
#endif
    }
}

/* ---- validation and the draw calls --------------------------------------------------- */

static int fx_valid_mode(fx_enum mode)
{
    return mode == FX_TRIANGLES || mode == FX_TRIANGLE_STRIP || mode == FX_TRIANGLE_FAN ||
           (FX_CFG_LINES && mode >= FX_POINTS && mode <= FX_LINE_LOOP);
}

/* Number of elements every enabled array can supply; 0 without a vertex array. */
static uint32_t fx_element_limit(const fx_context *ctx)
{
    uint32_t limit = ctx->vertex_array.type != FX_ARRAY_NONE ? ctx->vertex_array.count : 0;
    uint32_t u;
    if (ctx->color_array.type != FX_ARRAY_NONE && ctx->color_array.count < limit)
        limit = ctx->color_array.count;
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        if (ctx->texcoord_array[u].type != FX_ARRAY_NONE && ctx->texcoord_array[u].count < limit)
            limit = ctx->texcoord_array[u].count;
    if (fx_light_array_count(ctx) < limit) limit = fx_light_array_count(ctx);
    return limit;
}

/* The last step before drawing, after validation: prepares the rasterizer (bounded to
 * the viewport unless the vertices are window coordinates) and the viewport mapping.
 * Returns 0 if nothing is to be drawn: no target (error set by fx_raster_begin) or a
 * viewport without area. */
static int fx_begin_draw(fx_context *ctx, fx_vertex_source *src, fx_raster *raster)
{
    int transformed = src->window == NULL;
    if (!fx_raster_begin(ctx, raster, transformed)) return 0;
    src->ctx = ctx;
    src->raster = raster;
    fx_viewmap_init(&src->map, &ctx->state);
    src->map.user_planes = ctx->clip_enables;
    if (!transformed) return 1;
    if (src->map.w <= 0 || src->map.h <= 0) return 0;
    /* the draw's projection * modelview (only for a draw that draws: one that does
     * nothing leaves the context as it was) */
    {
        fx_matrix_stack *mv = &ctx->modelview;
        const fx_matrix_stack_short *pr = &ctx->projection;
        fx_pmat_mul(pr->m[pr->top], pr->shift[pr->top], mv->m[mv->top], mv->shift[mv->top],
                    mv->mvp, mv->mvp_shift);
    }
    fx_light_begin(ctx);
    src->light = &ctx->light_work;
    return 1;
}

static void fx_source_init(fx_vertex_source *src)
{
    memset(src, 0, sizeof *src);
}

void fx_draw_arrays(fx_context *ctx, fx_enum mode, uint32_t first, uint32_t count)
{
    fx_vertex_source src;
    fx_raster *raster;
    uint32_t limit;
    if (ctx == NULL) return;
    if (!fx_valid_mode(mode)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    limit = fx_element_limit(ctx);
    if (ctx->vertex_array.type == FX_ARRAY_NONE || count > limit || first > limit - count) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    fx_source_init(&src);
    src.first = first;
    raster = &ctx->work.raster;
    if (fx_begin_draw(ctx, &src, raster)) fx_draw_primitives(&src, mode, count);
}

/* 1 if every one of the `count` indices is below limit. */
static int fx_indices_valid(const uint8_t *indices, uint8_t index_bytes, uint32_t count,
                         uint32_t limit)
{
    uint32_t i;
    for (i = 0; i < count; i++)
        if (fx_read_index(indices, index_bytes, i) >= limit) return 0;
    return 1;
}

void fx_draw_elements(fx_context *ctx, fx_enum mode, uint32_t count, fx_enum type,
                      const void *indices)
{
    fx_vertex_source src;
    fx_raster *raster;
    uint8_t index_bytes;
    if (ctx == NULL) return;
    if (type == FX_UNSIGNED_BYTE) index_bytes = 1;
    else if (type == FX_UNSIGNED_SHORT) index_bytes = 2;
    else index_bytes = 0;
    if (!fx_valid_mode(mode) || index_bytes == 0) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (ctx->vertex_array.type == FX_ARRAY_NONE || indices == NULL
        || !fx_indices_valid(indices, index_bytes, count, fx_element_limit(ctx))) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    fx_source_init(&src);
    src.indices = indices;
    src.index_bytes = index_bytes;
    raster = &ctx->work.raster;
    if (fx_begin_draw(ctx, &src, raster)) fx_draw_primitives(&src, mode, count);
}

static int fx_window_vertex_valid(const fx_window_vertex *v)
{
    const fx_fixed limit = FX_FIXED(FX_MAX_WINDOW_COORD);
    return v->x >= -limit && v->x <= limit && v->y >= -limit && v->y <= limit && v->z >= 0
           && v->z <= FX_ONE && v->w > 0;
}

void fx_draw_window(fx_context *ctx, fx_enum mode, const fx_window_vertex *vertices,
                    uint32_t count)
{
    fx_vertex_source src;
    fx_raster *raster;
    uint32_t i;
    if (ctx == NULL) return;
    if (!fx_valid_mode(mode)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (vertices == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    for (i = 0; i < count; i++) {
        if (!fx_window_vertex_valid(&vertices[i])) {
            fx_set_error(ctx, FX_INVALID_VALUE);
            return;
        }
    }
    fx_source_init(&src);
    src.window = vertices;
    raster = &ctx->work.raster;
    if (fx_begin_draw(ctx, &src, raster)) fx_draw_primitives(&src, mode, count);
}

/* ---- depth sort for transparency --------------------------------------------------- */

/* Eye-space z of triangle t's centroid (the sum of its three z, which sorts alike). */
static int64_t fx_triangle_eye_z(const fx_context *ctx, const uint16_t *idx)
{
    const fx_matrix_stack *mv = &ctx->modelview;
    int64_t z = 0;
    uint32_t k;
    for (k = 0; k < 3; k++) {
        fx_fixed p[4], eye[4];
        fx_fetch_position(&ctx->vertex_array, idx[k], p);
        fx_pmat_apply(mv->m[mv->top], mv->shift[mv->top], p, eye, NULL);
        z += eye[2];
    }
    return z;
}

void fx_depth_sort(fx_context *ctx, uint16_t *indices, uint32_t triangles, int32_t *keys)
{
    uint32_t i, k;
    if (ctx == NULL)
        return;
    if (indices == NULL || keys == NULL || ctx->vertex_array.type == FX_ARRAY_NONE ||
        triangles > UINT32_MAX / 3u) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    for (i = 0; i < 3u * triangles; i++)
        if (indices[i] >= ctx->vertex_array.count) {
            fx_set_error(ctx, FX_INVALID_VALUE);
            return;
        }
    /* the key is the centroid's eye z, the sum of three int32 over 3 (truncated, which
     * keeps the order): it fits int32 wherever the vertices are */
    for (i = 0; i < triangles; i++)
        keys[i] = (int32_t)(fx_triangle_eye_z(ctx, indices + 3u * i) / 3);
    /* binary insertion: stable, in place, no recursion; the farthest (most negative
     * eye z, GL looks down -z) first */
    for (i = 1; i < triangles; i++) {
        int32_t key = keys[i];
        uint16_t tri[3];
        uint32_t lo = 0, hi = i;
        while (lo < hi) {
            uint32_t mid = lo + (hi - lo) / 2u;
            if (keys[mid] <= key) lo = mid + 1u;
            else hi = mid;
        }
        if (lo == i) continue;
        memcpy(tri, indices + 3u * i, sizeof tri);
        for (k = i; k > lo; k--) {
            keys[k] = keys[k - 1u];
            memcpy(indices + 3u * k, indices + 3u * (k - 1u), sizeof tri);
        }
        keys[lo] = key;
        memcpy(indices + 3u * lo, tri, sizeof tri);
    }
}
