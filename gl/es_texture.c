/* libfixel-gl: texture objects, glTexImage2D into the pool, parameters, environments,
 * texgen (integer only; docs/gl.md section 4). */
#include <string.h>
#include "fxgl_internal.h"

#define MAX_CHANNEL 255u

/* ---- GL images: row size and texel reads --------------------------------------- */
static int32_t texel_bytes(GLenum format, GLenum type)
{
    if (format == GL_DEPTH_COMPONENT)   /* depth values as 16- or 32-bit fractions */
        return type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_INT ? 4 : 0;
    if (type == GL_UNSIGNED_SHORT_5_6_5)
        return format == GL_RGB ? 2 : 0;
    if (type == GL_UNSIGNED_SHORT_4_4_4_4 || type == GL_UNSIGNED_SHORT_5_5_5_1)
        return format == GL_RGBA ? 2 : 0;
    if (type != GL_UNSIGNED_BYTE)
        return 0;
    switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_LUMINANCE: case GL_ALPHA: return 1;
    default: return 0;
    }
}

uint32_t fxgl_image_row_bytes(GLenum format, GLenum type, int32_t width, int32_t alignment)
{
    uint32_t bytes = (uint32_t)texel_bytes(format, type) * (uint32_t)width;
    uint32_t a = (uint32_t)alignment;
    return (bytes + a - 1u) / a * a;
}

/* n-bit field to 8 bits by bit replication, as Mesa expands 4-, 5- and 6-bit texels */
static uint8_t expand(uint32_t v, int bits)
{
    return (uint8_t)((v << (8 - bits)) | (v >> (2 * bits - 8)));
}

void fxgl_read_texel(GLenum format, GLenum type, const uint8_t *row, int32_t x, uint8_t rgba[4])
{
    const uint8_t *p = row + (size_t)x * (size_t)texel_bytes(format, type);
    uint16_t v;
    if (type != GL_UNSIGNED_BYTE) {
        memcpy(&v, p, 2);
        if (type == GL_UNSIGNED_SHORT_5_6_5) {
            rgba[0] = expand(v >> 11, 5); rgba[1] = expand((v >> 5) & 63u, 6);
            rgba[2] = expand(v & 31u, 5); rgba[3] = (uint8_t)MAX_CHANNEL;
        } else if (type == GL_UNSIGNED_SHORT_4_4_4_4) {
            rgba[0] = expand(v >> 12, 4); rgba[1] = expand((v >> 8) & 15u, 4);
            rgba[2] = expand((v >> 4) & 15u, 4); rgba[3] = expand(v & 15u, 4);
        } else {
            rgba[0] = expand(v >> 11, 5); rgba[1] = expand((v >> 6) & 31u, 5);
            rgba[2] = expand((v >> 1) & 31u, 5); rgba[3] = (uint8_t)((v & 1u) ? MAX_CHANNEL : 0u);
        }
        return;
    }
    switch (format) {
    case GL_RGBA: memcpy(rgba, p, 4); break;
    case GL_BGRA: rgba[0] = p[2]; rgba[1] = p[1]; rgba[2] = p[0]; rgba[3] = p[3]; break;
    case GL_RGB: rgba[0] = p[0]; rgba[1] = p[1]; rgba[2] = p[2]; rgba[3] = (uint8_t)MAX_CHANNEL; break;
    case GL_BGR: rgba[0] = p[2]; rgba[1] = p[1]; rgba[2] = p[0]; rgba[3] = (uint8_t)MAX_CHANNEL; break;
    case GL_LUMINANCE_ALPHA: rgba[0] = rgba[1] = rgba[2] = p[0]; rgba[3] = p[1]; break;
    case GL_LUMINANCE: rgba[0] = rgba[1] = rgba[2] = p[0]; rgba[3] = (uint8_t)MAX_CHANNEL; break;
    default: /* GL_ALPHA */ rgba[0] = rgba[1] = rgba[2] = 0; rgba[3] = p[0]; break;
    }
}

/* The fixel format a texture of this internal format and source type is stored in:
 * the packed types keep their bits, everything else is 8 bits per channel.
 * FX_FORMAT_NONE when fixel has no such format. */
static fx_format storage_format(GLint internal_format, GLenum type)
{
    switch (internal_format) {
    case 4: case GL_RGBA: case GL_RGBA8: case GL_RGBA4: case GL_RGB5_A1:
        if (type == GL_UNSIGNED_SHORT_4_4_4_4) return FX_RGBA4444;
        if (type == GL_UNSIGNED_SHORT_5_5_5_1) return FX_RGBA5551;
        return FX_RGBA8888;
    case 3: case GL_RGB: case GL_RGB8: case GL_RGB5:
        return type == GL_UNSIGNED_SHORT_5_6_5 ? FX_RGB565 : FX_RGBA8888;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE8: return FX_L8;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE8_ALPHA8: return FX_LA88;
    case GL_ALPHA: case GL_ALPHA8: return FX_A8;
    case GL_INTENSITY: case GL_INTENSITY8: return FX_I8;
    /* depth textures: 16 or 24 bits (32 is kept in 24, the depth buffer's most) */
    case GL_DEPTH_COMPONENT16: return FX_DEPTH16;
    case GL_DEPTH_COMPONENT: return type == GL_UNSIGNED_SHORT ? FX_DEPTH16 : FX_DEPTH24;
    case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32: return FX_DEPTH24;
    default: return FX_FORMAT_NONE;
    }
}

static int is_depth_format(uint8_t format)
{
    return format == FX_DEPTH16 || format == FX_DEPTH24;
}

/* A depth value of the source (a 16- or 32-bit fraction of 1) stored in fixel's depth
 * texel (16 or 24 bits, native endian), rounded. */
static void write_depth_texel(fx_format format, uint8_t *dst, uint32_t i, GLenum type,
                              const uint8_t *src_texel)
{
    uint32_t d;
    uint16_t d16;
    if (type == GL_UNSIGNED_SHORT) {
        memcpy(&d16, src_texel, 2);
        d = (uint32_t)(((uint64_t)d16 * 16777215u + 32767u) / 65535u);
    } else {
        memcpy(&d, src_texel, 4);
        d = (uint32_t)(((uint64_t)d * 16777215u + 2147483647u) / 4294967295u);
    }
    if (format == FX_DEPTH16) {
        d16 = (uint16_t)(((uint64_t)d * 65535u + 8388607u) / 16777215u);
        memcpy(dst + 2 * i, &d16, 2);
    } else {
        memcpy(dst + 4 * i, &d, 4);
    }
}

/* base format of the internal format, for what the stored texel keeps */
static int keeps_alpha(GLint internal_format)
{
    return internal_format == 4 || internal_format == GL_RGBA || internal_format == GL_RGBA8 ||
           internal_format == GL_RGBA4 || internal_format == GL_RGB5_A1;
}

static uint32_t pack_channel(uint8_t c, uint32_t max)
{
    return ((uint32_t)c * max + MAX_CHANNEL / 2u) / MAX_CHANNEL;
}

static void store_le16(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
}

/* Writes one texel, rgba as read from the source, into fixel's storage format. */
static void write_texel(fx_format format, int alpha, uint8_t *dst, uint32_t i,
                        const uint8_t rgba[4], GLenum type, const uint8_t *src_texel)
{
    uint16_t raw;
    switch (format) {
    case FX_RGBA8888:
        memcpy(dst + 4 * i, rgba, 4);
        if (!alpha)
            dst[4 * i + 3] = (uint8_t)MAX_CHANNEL;
        break;
    case FX_RGB565: case FX_RGBA4444: case FX_RGBA5551:
        if (type != GL_UNSIGNED_BYTE) {          /* same packing: the bits as given */
            memcpy(&raw, src_texel, 2);
            store_le16(dst + 2 * i, raw);
        } else if (format == FX_RGB565) {
            store_le16(dst + 2 * i, pack_channel(rgba[0], 31u) << 11 | pack_channel(rgba[1], 63u) << 5 |
                                    pack_channel(rgba[2], 31u));
        } else if (format == FX_RGBA4444) {
            store_le16(dst + 2 * i, pack_channel(rgba[0], 15u) << 12 | pack_channel(rgba[1], 15u) << 8 |
                                    pack_channel(rgba[2], 15u) << 4 | pack_channel(rgba[3], 15u));
        } else {
            store_le16(dst + 2 * i, pack_channel(rgba[0], 31u) << 11 | pack_channel(rgba[1], 31u) << 6 |
                                    pack_channel(rgba[2], 31u) << 1 | (rgba[3] >= 128u ? 1u : 0u));
        }
        break;
    case FX_L8: case FX_I8: dst[i] = rgba[0]; break;   /* I takes R (GL 1.3 3.6.5) */
    case FX_A8: dst[i] = rgba[3]; break;
    default: /* FX_LA88 */ dst[2 * i] = rgba[0]; dst[2 * i + 1] = rgba[3]; break;
    }
}

/* ---- texture objects ------------------------------------------------------------ */
static fxgl_texture_object *find_object(fxgl_context *gl, GLuint name)
{
    int i;
    if (name == 0)
        return &gl->textures[0];
    for (i = 1; i < FXGL_CFG_TEXTURES; i++)
        if (gl->textures[i].used && gl->textures[i].name == name)
            return &gl->textures[i];
    return NULL;
}

static fxgl_texture_object *bound_object(fxgl_context *gl)
{
    return &gl->textures[gl->bound[gl->active_texture]];
}

static void reset_object(fxgl_texture_object *t, GLuint name)
{
    memset(t, 0, sizeof *t);
    t->used = 1;
    t->name = name;
    t->min_filter = FX_NEAREST_MIPMAP_LINEAR;
    t->mag_filter = FX_LINEAR;
    t->wrap_s = t->wrap_t = FX_REPEAT;
    t->compare_mode = FX_COMPARE_NONE;
    t->compare_func = FX_LEQUAL;
    t->depth_mode = FX_LUMINANCE;
}

/* Describes the object's levels to the core: level 0 and the levels after it that
 * halve its size, in order (the core checks the chain's completeness). */
static void rebuild(fxgl_texture_object *t)
{
    uint8_t l;
    t->complete = 0;
    if (!(t->levels & 1u))
        return;
    if (fx_texture_init(&t->tex, (fx_format)t->format, t->width[0], t->height[0], t->level[0],
                        t->level_bytes[0]) != FX_NO_ERROR)
        return;
    for (l = 1; l < FX_MAX_LEVELS && (t->levels >> l & 1u); l++) {
        uint16_t w = (uint16_t)(t->width[0] >> l), h = (uint16_t)(t->height[0] >> l);
        if (t->width[l] != (w ? w : 1) || t->height[l] != (h ? h : 1) ||
            fx_texture_level(&t->tex, l, t->level[l], t->level_bytes[l]) != FX_NO_ERROR)
            break;
    }
    fx_texture_filter(&t->tex, (fx_enum)t->min_filter, (fx_enum)t->mag_filter);
    fx_texture_wrap(&t->tex, (fx_enum)t->wrap_s, (fx_enum)t->wrap_t);
    if (is_depth_format(t->format) &&
        (fx_texture_compare(&t->tex, (fx_enum)t->compare_mode, (fx_enum)t->compare_func) != FX_NO_ERROR ||
         fx_texture_depth_mode(&t->tex, (fx_enum)t->depth_mode) != FX_NO_ERROR))
        return;
    if ((t->format == FX_P4 || t->format == FX_P8) &&
        fx_texture_palette(&t->tex, (fx_format)t->palette_format, t->palette_size, t->palette) != FX_NO_ERROR)
        return;
    t->complete = 1;
}

void fxgl_bind_units(fxgl_context *gl)
{
    uint8_t u;
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        const fxgl_texture_object *t = &gl->textures[gl->bound[u]];
        fx_active_texture(&gl->fx, u);
        fx_bind_texture(&gl->fx, t->complete ? &t->tex : NULL);
    }
    fx_active_texture(&gl->fx, gl->active_texture);
}

void glGenTextures(GLsizei n, GLuint *textures)
{
    GLsizei i;
    FXGL_CTX(gl);
    if (n < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    for (i = 0; i < n; i++) {
        while (find_object(gl, gl->next_texture_name))
            gl->next_texture_name++;
        textures[i] = gl->next_texture_name++;
    }
}

static void release_levels(fxgl_context *gl, fxgl_texture_object *t)
{
    int l;
    for (l = FX_MAX_LEVELS - 1; l >= 0; l--)
        if (t->level[l])
            fxgl_pool_release(gl, t->level[l], t->level_bytes[l]);
    if (t->palette)
        fxgl_pool_release(gl, t->palette, (uint32_t)t->palette_size * 4u);
}

void glDeleteTextures(GLsizei n, const GLuint *textures)
{
    GLsizei i;
    int u;
    FXGL_CTX(gl);
    if (n < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    for (i = 0; i < n; i++) {
        fxgl_texture_object *t = textures[i] ? find_object(gl, textures[i]) : NULL;
        if (!t)
            continue;
        for (u = 0; u < FX_TEXTURE_UNITS; u++)
            if (&gl->textures[gl->bound[u]] == t)
                gl->bound[u] = 0;
        release_levels(gl, t);
        memset(t, 0, sizeof *t);
    }
}

GLboolean glIsTexture(GLuint texture)
{
    fxgl_context *gl = fxgl_current_context;
    return (GLboolean)(gl && texture && find_object(gl, texture));
}

void glBindTexture(GLenum target, GLuint texture)
{
    fxgl_texture_object *t;
    int i;
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_BIND_TEXTURE, 1, (const int32_t *)&texture))
        return;
    (void)target;
    if (target != GL_TEXTURE_2D) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    t = find_object(gl, texture);
    for (i = 1; !t && i < FXGL_CFG_TEXTURES; i++)
        if (!gl->textures[i].used) {
            t = &gl->textures[i];
            reset_object(t, texture);
        }
    if (!t) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    gl->bound[gl->active_texture] = (uint32_t)(t - gl->textures);
}

void glActiveTexture(GLenum texture)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_ACTIVE_TEXTURE, 1, (const int32_t *)&texture))
        return;
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + FX_TEXTURE_UNITS) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->active_texture = (uint8_t)(texture - GL_TEXTURE0);
    fx_active_texture(&gl->fx, gl->active_texture);
}

static void convert_rows(const fxgl_context *gl, fx_format format, int alpha, uint8_t *dst,
                         uint32_t dst_stride_texels, int32_t x0, int32_t y0, int32_t w, int32_t h,
                         GLenum src_format, GLenum type, const uint8_t *src)
{
    int32_t x, y;
    uint32_t row_bytes = fxgl_image_row_bytes(src_format, type, w, gl->unpack_alignment);
    int32_t tb = texel_bytes(src_format, type);
    for (y = 0; y < h; y++) {
        const uint8_t *row = src + (size_t)y * row_bytes;
        for (x = 0; x < w; x++) {
            uint8_t rgba[4];
            uint32_t at = (uint32_t)(y0 + y) * dst_stride_texels + (uint32_t)(x0 + x);
            if (is_depth_format((uint8_t)format)) {
                write_depth_texel(format, dst, at, type, row + (size_t)x * (size_t)tb);
                continue;
            }
            fxgl_read_texel(src_format, type, row, x, rgba);
            write_texel(format, alpha, dst, at, rgba, type, row + (size_t)x * (size_t)tb);
        }
    }
}

void glTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    fxgl_texture_object *t;
    fx_format fmt;
    uint32_t bytes;
    uint8_t *store;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (level < 0 || level >= FX_MAX_LEVELS || border != 0 || width < 1 || height < 1 ||
        width > FX_MAX_SIZE || height > FX_MAX_SIZE) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (!texel_bytes(format, type)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fmt = storage_format(internal_format, type);
    if (fmt == FX_FORMAT_NONE) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if ((format == GL_DEPTH_COMPONENT) != is_depth_format((uint8_t)fmt)) {
        fxgl_error(gl, GL_INVALID_OPERATION);   /* depth data for a depth texture only */
        return;
    }
    t = bound_object(gl);
    if (level > 0 && (t->levels & 1u) && t->format != fmt) {
        fxgl_error(gl, GL_INVALID_OPERATION);   /* levels of one object share a format */
        return;
    }
    bytes = fx_texture_bytes(fmt, (uint16_t)width, (uint16_t)height, 0);
    store = (uint8_t *)t->level[level];
    if (!store || t->level_bytes[level] < bytes) {
        fxgl_pool_release(gl, store, t->level_bytes[level]);
        store = (uint8_t *)fxgl_pool_alloc(gl, bytes);
        if (!store) {
            t->level[level] = NULL;
            t->levels &= (uint8_t)~(1u << level);
            rebuild(t);
            fxgl_error(gl, GL_OUT_OF_MEMORY);
            return;
        }
    }
    if (pixels)
        convert_rows(gl, fmt, keeps_alpha(internal_format), store, (uint32_t)width, 0, 0, width,
                     height, format, type, (const uint8_t *)pixels);
    else
        memset(store, 0, bytes);
    t->level[level] = store;
    t->level_bytes[level] = bytes;
    t->width[level] = (uint16_t)width;
    t->height[level] = (uint16_t)height;
    if (t->palette && level == 0) {
        fxgl_pool_release(gl, t->palette, (uint32_t)t->palette_size * 4u);
        t->palette = NULL;
    }
    t->format = (uint8_t)fmt;
    t->opaque = (uint8_t)!keeps_alpha(internal_format);
    t->levels |= (uint16_t)(1u << level);
    rebuild(t);
}

/* A sub-image's rectangle lies inside an existing level of t. */
static int sub_rect_ok(const fxgl_texture_object *t, GLint level, GLint x, GLint y, GLsizei width,
                       GLsizei height)
{
    return level >= 0 && level < FX_MAX_LEVELS && (t->levels >> level & 1u) && x >= 0 && y >= 0 &&
           width >= 0 && height >= 0 && x + width <= t->width[level] && y + height <= t->height[level];
}

void glTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height,
                     GLenum format, GLenum type, const GLvoid *pixels)
{
    fxgl_texture_object *t;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D || !texel_bytes(format, type)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    t = bound_object(gl);
    if (!sub_rect_ok(t, level, x, y, width, height) || !pixels) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if ((format == GL_DEPTH_COMPONENT) != is_depth_format(t->format)) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    convert_rows(gl, (fx_format)t->format, !t->opaque, (uint8_t *)t->level[level],
                 t->width[level], x, y, width, height, format, type, (const uint8_t *)pixels);
}

/* ---- copies from the depth buffer (depth textures; colour copies are not implemented:
 * GL_INVALID_OPERATION, docs/gl.md) ------------------------------------------------- */

/* Rows y .. y + h - 1 of the depth buffer from column x into level `level` of t at
 * (xo, yo), one row at a time (the level's rows are its width apart); the core checks
 * the rectangle (inside the buffer) and converts the bits. */
static void copy_depth(fxgl_context *gl, const fxgl_texture_object *t, GLint level, GLint xo,
                       GLint yo, GLint x, GLint y, GLsizei w, GLsizei h)
{
    uint32_t word = t->format == FX_DEPTH16 ? 2u : 4u;
    GLsizei j;
    for (j = 0; j < h; j++)
        fx_copy_depth(&gl->fx, x, y + j, (uint16_t)w, 1, (fx_format)t->format,
                      (uint8_t *)t->level[level] +
                          ((uint32_t)(yo + j) * t->width[level] + (uint32_t)xo) * word);
}

void glCopyTexImage2D(GLenum target, GLint level, GLenum internal_format, GLint x, GLint y,
                      GLsizei width, GLsizei height, GLint border)
{
    fxgl_texture_object *t;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (!is_depth_format((uint8_t)storage_format((GLint)internal_format, GL_UNSIGNED_INT))) {
        fxgl_error(gl, GL_INVALID_OPERATION);   /* colour copies: not implemented */
        return;
    }
    /* the level as glTexImage2D makes it, then the copy; unsized: the depth buffer's bits */
    if (internal_format == GL_DEPTH_COMPONENT && gl->fx.depth.format == FX_DEPTH16)
        internal_format = GL_DEPTH_COMPONENT16;
    glTexImage2D(target, level, (GLint)internal_format, width, height, border,
                 GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    t = bound_object(gl);
    if (level < 0 || level >= FX_MAX_LEVELS || !(t->levels >> level & 1u) ||
        t->width[level] != width || t->height[level] != height || !is_depth_format(t->format))
        return;   /* glTexImage2D refused it (its error is set) */
    copy_depth(gl, t, level, 0, 0, x, y, width, height);
}

void glCopyTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLint x, GLint y,
                         GLsizei width, GLsizei height)
{
    const fxgl_texture_object *t;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    t = bound_object(gl);
    if (!sub_rect_ok(t, level, xo, yo, width, height)) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (!is_depth_format(t->format)) {
        fxgl_error(gl, GL_INVALID_OPERATION);   /* colour copies: not implemented */
        return;
    }
    copy_depth(gl, t, level, xo, yo, x, y, width, height);
}

/* ---- parameters ------------------------------------------------------------------ */
static uint16_t map_filter(GLint f)
{
    switch (f) {
    case GL_NEAREST: return FX_NEAREST;
    case GL_LINEAR: return FX_LINEAR;
    case GL_NEAREST_MIPMAP_NEAREST: return FX_NEAREST_MIPMAP_NEAREST;
    case GL_LINEAR_MIPMAP_NEAREST: return FX_LINEAR_MIPMAP_NEAREST;
    case GL_NEAREST_MIPMAP_LINEAR: return FX_NEAREST_MIPMAP_LINEAR;
    case GL_LINEAR_MIPMAP_LINEAR: return FX_LINEAR_MIPMAP_LINEAR;
    default: return 0;
    }
}

static uint16_t map_wrap(GLint w)
{
    switch (w) {
    case GL_REPEAT: return FX_REPEAT;
    case GL_CLAMP_TO_EDGE: return FX_CLAMP_TO_EDGE;
    case GL_MIRRORED_REPEAT: return FX_MIRRORED_REPEAT;
    default: return 0;  /* GL_CLAMP (the border colour): not implemented, docs/gl.md */
    }
}

void glTexParameteri(GLenum target, GLenum pname, GLint param)
{
    fxgl_texture_object *t;
    uint16_t v;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    t = bound_object(gl);
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: case GL_TEXTURE_MAG_FILTER:
        v = map_filter(param);
        if (!v || (pname == GL_TEXTURE_MAG_FILTER && v != FX_NEAREST && v != FX_LINEAR)) {
            fxgl_error(gl, GL_INVALID_ENUM);
            return;
        }
        if (pname == GL_TEXTURE_MIN_FILTER)
            t->min_filter = v;
        else
            t->mag_filter = v;
        break;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T:
        v = map_wrap(param);
        if (!v) {
            fxgl_error(gl, param == GL_CLAMP ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
            return;
        }
        if (pname == GL_TEXTURE_WRAP_S)
            t->wrap_s = v;
        else
            t->wrap_t = v;
        break;
    case GL_GENERATE_MIPMAP:
        fxgl_error(gl, param ? GL_INVALID_OPERATION : GL_NO_ERROR);
        return;
    /* depth textures (ARB_shadow): kept by any texture, used by depth ones */
    case GL_TEXTURE_COMPARE_MODE:
        if (param != GL_NONE && param != GL_COMPARE_R_TO_TEXTURE) {
            fxgl_error(gl, GL_INVALID_ENUM);
            return;
        }
        t->compare_mode = param == GL_NONE ? FX_COMPARE_NONE : FX_COMPARE_R_TO_TEXTURE;
        break;
    case GL_TEXTURE_COMPARE_FUNC:
        if (param < GL_NEVER || param > GL_ALWAYS) {
            fxgl_error(gl, GL_INVALID_ENUM);
            return;
        }
        t->compare_func = (uint16_t)(FX_NEVER + (param - GL_NEVER));   /* the same order */
        break;
    case GL_DEPTH_TEXTURE_MODE:
        if (param != GL_LUMINANCE && param != GL_INTENSITY && param != GL_ALPHA) {
            fxgl_error(gl, GL_INVALID_ENUM);
            return;
        }
        t->depth_mode = param == GL_LUMINANCE ? FX_LUMINANCE : param == GL_INTENSITY ? FX_INTENSITY : FX_ALPHA;
        break;
    default:
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    rebuild(t);
}

void glTexParameterx(GLenum target, GLenum pname, GLfixed param)
{
    /* every parameter fixel has is an enum: ES passes it as the integer value */
    glTexParameteri(target, pname, param);
}

/* GL's filter and wrap enums from fixel's: both list them in the same order. */
static GLint gl_filter(uint16_t f)
{
    return f <= FX_LINEAR ? (GLint)(GL_NEAREST + (f - FX_NEAREST))
                          : (GLint)(GL_NEAREST_MIPMAP_NEAREST + (f - FX_NEAREST_MIPMAP_NEAREST));
}

static GLint gl_wrap(uint16_t w)
{
    return w == FX_REPEAT ? GL_REPEAT : w == FX_CLAMP_TO_EDGE ? GL_CLAMP_TO_EDGE : GL_MIRRORED_REPEAT;
}

void glGetTexParameteriv(GLenum target, GLenum pname, GLint *params)
{
    const fxgl_texture_object *t;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    t = bound_object(gl);
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: params[0] = gl_filter(t->min_filter); break;
    case GL_TEXTURE_MAG_FILTER: params[0] = gl_filter(t->mag_filter); break;
    case GL_TEXTURE_WRAP_S: params[0] = gl_wrap(t->wrap_s); break;
    case GL_TEXTURE_WRAP_T: params[0] = gl_wrap(t->wrap_t); break;
    case GL_TEXTURE_COMPARE_MODE:
        params[0] = t->compare_mode == FX_COMPARE_NONE ? GL_NONE : GL_COMPARE_R_TO_TEXTURE;
        break;
    case GL_TEXTURE_COMPARE_FUNC: params[0] = (GLint)(GL_NEVER + (t->compare_func - FX_NEVER)); break;
    case GL_DEPTH_TEXTURE_MODE:
        params[0] = t->depth_mode == FX_LUMINANCE ? GL_LUMINANCE : t->depth_mode == FX_INTENSITY ? GL_INTENSITY : GL_ALPHA;
        break;
    default: fxgl_error(gl, GL_INVALID_ENUM); break;
    }
}

void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params)
{
    const fxgl_texture_object *t;
    FXGL_CTX(gl);
    if (target != GL_TEXTURE_2D || (pname != GL_TEXTURE_WIDTH && pname != GL_TEXTURE_HEIGHT)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (level < 0 || level >= FX_MAX_LEVELS) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    t = bound_object(gl);
    /* an unspecified level is 0 x 0, as GL's */
    params[0] = !(t->levels >> level & 1u) ? 0 : pname == GL_TEXTURE_WIDTH ? t->width[level] : t->height[level];
}

/* ---- texture environment ---------------------------------------------------------- */
/* The parameters glGetTexEnv returns besides the mode, in env_param's order, with GL
 * 1.3's initial values (table 6.17). */
static const struct {
    uint16_t pname;
    uint16_t initial;
} env_params[16] = {
    { GL_COMBINE_RGB, GL_MODULATE }, { GL_COMBINE_ALPHA, GL_MODULATE },
    { GL_SRC0_RGB, GL_TEXTURE }, { GL_SRC1_RGB, GL_PREVIOUS }, { GL_SRC2_RGB, GL_CONSTANT },
    { GL_SRC0_ALPHA, GL_TEXTURE }, { GL_SRC1_ALPHA, GL_PREVIOUS }, { GL_SRC2_ALPHA, GL_CONSTANT },
    { GL_OPERAND0_RGB, GL_SRC_COLOR }, { GL_OPERAND1_RGB, GL_SRC_COLOR },
    { GL_OPERAND2_RGB, GL_SRC_ALPHA }, { GL_OPERAND0_ALPHA, GL_SRC_ALPHA },
    { GL_OPERAND1_ALPHA, GL_SRC_ALPHA }, { GL_OPERAND2_ALPHA, GL_SRC_ALPHA },
    { GL_RGB_SCALE, 1 }, { GL_ALPHA_SCALE, 1 },
};

/* pname's slot in env_param, -1 if none. */
static int env_slot(GLenum pname)
{
    int i;
    for (i = 0; i < 16; i++)
        if (env_params[i].pname == pname)
            return i;
    return -1;
}

void fxgl_env_defaults(fxgl_context *gl)
{
    int u, i;
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        for (i = 0; i < 16; i++)
            gl->env_param[u][i] = env_params[i].initial;
    memset(gl->env_color, 0, sizeof gl->env_color);
}

static fx_enum map_env_pname(GLenum pname)
{
    switch (pname) {
    case GL_TEXTURE_ENV_MODE: return FX_TEXTURE_ENV_MODE;
    case GL_COMBINE_RGB: return FX_COMBINE_RGB;
    case GL_COMBINE_ALPHA: return FX_COMBINE_ALPHA;
    case GL_SRC0_RGB: return FX_SRC0_RGB;
    case GL_SRC1_RGB: return FX_SRC1_RGB;
    case GL_SRC2_RGB: return FX_SRC2_RGB;
    case GL_SRC0_ALPHA: return FX_SRC0_ALPHA;
    case GL_SRC1_ALPHA: return FX_SRC1_ALPHA;
    case GL_SRC2_ALPHA: return FX_SRC2_ALPHA;
    case GL_OPERAND0_RGB: return FX_OPERAND0_RGB;
    case GL_OPERAND1_RGB: return FX_OPERAND1_RGB;
    case GL_OPERAND2_RGB: return FX_OPERAND2_RGB;
    case GL_OPERAND0_ALPHA: return FX_OPERAND0_ALPHA;
    case GL_OPERAND1_ALPHA: return FX_OPERAND1_ALPHA;
    case GL_OPERAND2_ALPHA: return FX_OPERAND2_ALPHA;
    case GL_RGB_SCALE: return FX_RGB_SCALE;
    case GL_ALPHA_SCALE: return FX_ALPHA_SCALE;
    default: return (fx_enum)0;
    }
}

static fx_enum map_env_value(GLint v)
{
    switch (v) {
    case GL_REPLACE: return FX_REPLACE;
    case GL_MODULATE: return FX_MODULATE;
    case GL_DECAL: return FX_DECAL;
    case GL_BLEND: return FX_BLEND;
    case GL_ADD: return FX_ADD;
    case GL_COMBINE: return FX_COMBINE;
    case GL_ADD_SIGNED: return FX_ADD_SIGNED;
    case GL_INTERPOLATE: return FX_INTERPOLATE;
    case GL_SUBTRACT: return FX_SUBTRACT;
    case GL_DOT3_RGB: return FX_DOT3_RGB;
    case GL_DOT3_RGBA: return FX_DOT3_RGBA;
    case GL_TEXTURE: return FX_TEXTURE;
    case GL_TEXTURE0: return FX_TEXTURE0;
    case GL_TEXTURE1: return FX_TEXTURE1;
    case GL_CONSTANT: return FX_CONSTANT;
    case GL_PRIMARY_COLOR: return FX_PRIMARY_COLOR;
    case GL_PREVIOUS: return FX_PREVIOUS;
    case GL_SRC_COLOR: return FX_SRC_COLOR;
    case GL_ONE_MINUS_SRC_COLOR: return FX_ONE_MINUS_SRC_COLOR;
    case GL_SRC_ALPHA: return FX_SRC_ALPHA;
    case GL_ONE_MINUS_SRC_ALPHA: return FX_ONE_MINUS_SRC_ALPHA;
    default: return (fx_enum)0;
    }
}

/* glTexEnvi with the scales as integers 1, 2, 4 (the x and f forms convert). */
void fxgl_tex_env(fxgl_context *gl, GLenum target, GLenum pname, GLint param)
{
    fx_enum p = map_env_pname(pname), v;
    int32_t args[3];
    args[0] = (int32_t)target; args[1] = (int32_t)pname; args[2] = param;
    if (fxgl_record(gl, FXGL_OP_TEX_ENV, 3, args))
        return;
    if (target != GL_TEXTURE_ENV || !p) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    /* the scales are numbers the core checks (1, 2 or 4), the rest enums */
    v = p == FX_RGB_SCALE || p == FX_ALPHA_SCALE ? (fx_enum)param : map_env_value(param);
    if (!v && p != FX_RGB_SCALE && p != FX_ALPHA_SCALE) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fxgl_hold_core_error(gl);
    fx_tex_env(&gl->fx, p, v);
    if (!fxgl_core_accepted(gl))
        return;
    if (p == FX_TEXTURE_ENV_MODE)
        gl->env_mode[gl->active_texture] = (uint16_t)param;
    else
        gl->env_param[gl->active_texture][env_slot(pname)] = param;
}

void glTexEnvi(GLenum target, GLenum pname, GLint param)
{
    FXGL_CTX(gl);
    fxgl_tex_env(gl, target, pname, param);
}

void glTexEnvx(GLenum target, GLenum pname, GLfixed param)
{
    FXGL_CTX(gl);
    /* the scales are numbers (S15.16 here), the rest enums passed as integers */
    if (pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE)
        param /= FX_ONE;
    fxgl_tex_env(gl, target, pname, param);
}

void glTexEnvxv(GLenum target, GLenum pname, const GLfixed *params)
{
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (pname == GL_TEXTURE_ENV_COLOR) {
        if (target != GL_TEXTURE_ENV) {
            fxgl_error(gl, GL_INVALID_ENUM);
            return;
        }
        fx_tex_env_color(&gl->fx, params[0], params[1], params[2], params[3]);
        memcpy(gl->env_color[gl->active_texture], params, sizeof gl->env_color[0]);
        return;
    }
    glTexEnvx(target, pname, params[0]);
}

/* ---- texture coordinate generation ------------------------------------------------ */
static fx_enum map_coord(GLenum coord)
{
    return coord >= GL_S && coord <= GL_Q ? (fx_enum)(FX_TEXTURE_GEN_S + (coord - GL_S)) : (fx_enum)0;
}

void glTexGeni(GLenum coord, GLenum pname, GLint param)
{
    fx_enum c = map_coord(coord);
    FXGL_CTX(gl);
    if (!c || pname != GL_TEXTURE_GEN_MODE ||
        (param != GL_OBJECT_LINEAR && param != GL_EYE_LINEAR && param != GL_SPHERE_MAP)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_texgen_mode(&gl->fx, c, param == GL_OBJECT_LINEAR ? FX_OBJECT_LINEAR
                               : param == GL_EYE_LINEAR ? FX_EYE_LINEAR : FX_SPHERE_MAP);
}

void fxgl_texgen_plane(fxgl_context *gl, GLenum coord, GLenum pname, const fx_fixed plane[4])
{
    fx_enum c = map_coord(coord);
    if (!c || (pname != GL_OBJECT_PLANE && pname != GL_EYE_PLANE)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_texgen_plane(&gl->fx, c, pname == GL_OBJECT_PLANE ? FX_OBJECT_LINEAR : FX_EYE_LINEAR, plane);
}

/* ---- OES_compressed_paletted_texture: the palette then the indices --------------------- */
typedef struct palette_kind {
    uint16_t gl;
    uint8_t index_bits, entry_bytes;
    uint16_t entry_type;                /* how an entry reads: GL type of a GL_RGB(A) texel */
    uint16_t entry_format;
} palette_kind;

static const palette_kind palette_kinds[] = {
    { GL_PALETTE4_RGB8_OES, 4, 3, GL_UNSIGNED_BYTE, GL_RGB },
    { GL_PALETTE4_RGBA8_OES, 4, 4, GL_UNSIGNED_BYTE, GL_RGBA },
    { GL_PALETTE4_R5_G6_B5_OES, 4, 2, GL_UNSIGNED_SHORT_5_6_5, GL_RGB },
    { GL_PALETTE4_RGBA4_OES, 4, 2, GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA },
    { GL_PALETTE4_RGB5_A1_OES, 4, 2, GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA },
    { GL_PALETTE8_RGB8_OES, 8, 3, GL_UNSIGNED_BYTE, GL_RGB },
    { GL_PALETTE8_RGBA8_OES, 8, 4, GL_UNSIGNED_BYTE, GL_RGBA },
    { GL_PALETTE8_R5_G6_B5_OES, 8, 2, GL_UNSIGNED_SHORT_5_6_5, GL_RGB },
    { GL_PALETTE8_RGBA4_OES, 8, 2, GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA },
    { GL_PALETTE8_RGB5_A1_OES, 8, 2, GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA },
};

/* Level 0 of a paletted texture (one level a call; the palette is the object's, so a
 * later level must repeat it).  The palette becomes FX_RGB565 for R5_G6_B5 entries and
 * FX_RGBA8888 otherwise; the indices are kept as given (FX_P4: first texel in the
 * high nibble, rows of (w + 1) / 2 bytes, which needs w even or a single row). */
void glCompressedTexImage2D(GLenum target, GLint level, GLenum internal_format, GLsizei width,
                            GLsizei height, GLint border, GLsizei image_size, const GLvoid *data)
{
    const palette_kind *k = NULL;
    fxgl_texture_object *t;
    uint32_t entries, palette_bytes, index_bytes, i;
    uint8_t *store, *pal;
    fx_format fmt, pal_fmt;
    size_t n;
    FXGL_CTX(gl);
    for (n = 0; n < sizeof palette_kinds / sizeof palette_kinds[0]; n++)
        if (palette_kinds[n].gl == internal_format)
            k = &palette_kinds[n];
    if (target != GL_TEXTURE_2D || !k) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (level != 0) {
        /* several levels in one image (a negative level) and per-level palettes */
        fxgl_error(gl, level < 0 ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
        return;
    }
    if (border != 0 || width < 1 || height < 1 || width > FX_MAX_SIZE || height > FX_MAX_SIZE ||
        (k->index_bits == 4 && (width & 1) && height > 1) || !data) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    entries = 1u << k->index_bits;
    palette_bytes = entries * k->entry_bytes;
    fmt = k->index_bits == 4 ? FX_P4 : FX_P8;
    index_bytes = fx_texture_bytes(fmt, (uint16_t)width, (uint16_t)height, 0);
    if ((uint32_t)image_size != palette_bytes + index_bytes) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    pal_fmt = k->entry_type == GL_UNSIGNED_SHORT_5_6_5 ? FX_RGB565 : FX_RGBA8888;
    t = bound_object(gl);
    release_levels(gl, t);
    reset_object(t, t->name);
    pal = (uint8_t *)fxgl_pool_alloc(gl, entries * 4u);
    store = pal ? (uint8_t *)fxgl_pool_alloc(gl, index_bytes) : NULL;
    if (!store) {
        fxgl_pool_release(gl, pal, entries * 4u);
        rebuild(t);
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    for (i = 0; i < entries; i++) {
        const uint8_t *entry = (const uint8_t *)data + i * k->entry_bytes;
        uint8_t rgba[4];
        fxgl_read_texel(k->entry_format, k->entry_type, entry, 0, rgba);
        write_texel(pal_fmt, 1, pal, i, rgba, k->entry_type, entry);
    }
    memcpy(store, (const uint8_t *)data + palette_bytes, index_bytes);
    t->palette = pal;
    t->palette_size = (uint16_t)entries;
    t->palette_format = (uint8_t)pal_fmt;
    t->level[0] = store;
    t->level_bytes[0] = index_bytes;
    t->width[0] = (uint16_t)width;
    t->height[0] = (uint16_t)height;
    t->format = (uint8_t)fmt;
    t->levels = 1u;
    rebuild(t);
}

void glCompressedTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width,
                               GLsizei height, GLenum format, GLsizei image_size, const GLvoid *data)
{
    FXGL_CTX(gl);
    /* OES_compressed_paletted_texture forbids sub-images: GL_INVALID_OPERATION */
    (void)target; (void)level; (void)x; (void)y; (void)width; (void)height; (void)format;
    (void)image_size; (void)data;
    fxgl_error(gl, GL_INVALID_OPERATION);
}

void glTexParameteriv(GLenum target, GLenum pname, const GLint *params)
{
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    glTexParameteri(target, pname, params[0]);
}

/* Every texture parameter fixel has is an enum, passed and returned in the x forms as
 * its integer value (GLfixed and GLint differ in type on some targets). */
void glTexParameterxv(GLenum target, GLenum pname, const GLfixed *params)
{
    GLint v;
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    v = (GLint)params[0];
    glTexParameteriv(target, pname, &v);
}

void glGetTexParameterxv(GLenum target, GLenum pname, GLfixed *params)
{
    GLint v = 0;
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    glGetTexParameteriv(target, pname, &v);
    params[0] = (GLfixed)v;
}

void glTexEnviv(GLenum target, GLenum pname, const GLint *params)
{
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (pname == GL_TEXTURE_ENV_COLOR) {
        /* integer colours: [0, 2^31 - 1] is [0, 1] (GL 1.3 table 2.9) */
        fx_fixed c[4];
        int i;
        for (i = 0; i < 4; i++)
            c[i] = params[i] <= 0 ? 0 : (fx_fixed)(((int64_t)params[i] * FX_ONE + INT32_MAX / 2) / INT32_MAX);
        glTexEnvxv(target, pname, c);
        return;
    }
    fxgl_tex_env(gl, target, pname, params[0]);
}

/* The environment of the active unit as set: values[0] (or the colour's four, fixed set)
 * for pname; 0 after GL_INVALID_ENUM. */
int fxgl_get_tex_env(fxgl_context *gl, GLenum target, GLenum pname, int32_t values[4])
{
    int slot = env_slot(pname);
    if (target != GL_TEXTURE_ENV ||
        (pname != GL_TEXTURE_ENV_MODE && pname != GL_TEXTURE_ENV_COLOR && slot < 0)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return 0;
    }
    if (pname == GL_TEXTURE_ENV_COLOR)
        memcpy(values, gl->env_color[gl->active_texture], 4 * sizeof values[0]);
    else
        values[0] = pname == GL_TEXTURE_ENV_MODE ? gl->env_mode[gl->active_texture]
                                                 : gl->env_param[gl->active_texture][slot];
    return 1;
}

void glGetTexEnviv(GLenum target, GLenum pname, GLint *params)
{
    int32_t v[4];
    int i;
    FXGL_CTX(gl);
    if (!fxgl_get_tex_env(gl, target, pname, v))
        return;
    if (pname != GL_TEXTURE_ENV_COLOR) {
        params[0] = v[0];
        return;
    }
    /* integer colours: [0, 1] is [0, 2^31 - 1] (GL 1.3 6.1.2) */
    for (i = 0; i < 4; i++)
        params[i] = (GLint)(((int64_t)v[i] * INT32_MAX + FX_ONE / 2) / FX_ONE);
}

void glGetTexEnvxv(GLenum target, GLenum pname, GLfixed *params)
{
    int32_t v[4];
    FXGL_CTX(gl);
    if (!fxgl_get_tex_env(gl, target, pname, v))
        return;
    if (pname == GL_TEXTURE_ENV_COLOR)
        memcpy(params, v, sizeof v);
    else   /* the scales are numbers, the rest enums as integers */
        params[0] = pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE ? v[0] * FX_ONE : v[0];
}
