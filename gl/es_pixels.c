/* libfixel-gl: glReadPixels (integer only).  fixel's buffers keep the top row first;
 * GL's images start at the bottom row, so window row y is memory row height - 1 - y. */
#include <string.h>
#include "fxgl_internal.h"

static const uint8_t *pixel_at(const fx_buffer *b, int32_t x, int32_t y, uint32_t bytes)
{
    return (const uint8_t *)b->data + (size_t)(b->height - 1 - y) * b->stride + (size_t)x * bytes;
}

/* n-bit field to 8 bits by bit replication */
static uint8_t widen(uint32_t v, int bits)
{
    return (uint8_t)((v << (8 - bits)) | (v >> (2 * bits - 8)));
}

void fxgl_read_pixel(const fx_buffer *b, int32_t x, int32_t y, uint8_t rgba[4])
{
    const uint8_t *p;
    uint32_t v;
    switch (b->format) {
    case FX_RGBA8888:
        memcpy(rgba, pixel_at(b, x, y, 4), 4);
        return;
    case FX_XRGB8888:
        p = pixel_at(b, x, y, 4);
        rgba[0] = p[2]; rgba[1] = p[1]; rgba[2] = p[0]; rgba[3] = 255;
        return;
    default:    /* FX_RGB565 (little-endian value) and FX_RGB565_BE */
        p = pixel_at(b, x, y, 2);
        v = b->format == FX_RGB565 ? (uint32_t)p[0] | (uint32_t)p[1] << 8 : (uint32_t)p[1] | (uint32_t)p[0] << 8;
        rgba[0] = widen(v >> 11, 5); rgba[1] = widen((v >> 5) & 63u, 6); rgba[2] = widen(v & 31u, 5);
        rgba[3] = 255;
        return;
    }
}

static int color_texel_bytes(GLenum format)
{
    switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_LUMINANCE: case GL_ALPHA: case GL_RED: case GL_GREEN: case GL_BLUE: return 1;
    default: return 0;
    }
}

static void put_color(GLenum format, const uint8_t c[4], uint8_t *out)
{
    switch (format) {
    case GL_RGBA: memcpy(out, c, 4); break;
    case GL_BGRA: out[0] = c[2]; out[1] = c[1]; out[2] = c[0]; out[3] = c[3]; break;
    case GL_RGB: memcpy(out, c, 3); break;
    case GL_BGR: out[0] = c[2]; out[1] = c[1]; out[2] = c[0]; break;
    case GL_LUMINANCE_ALPHA: out[0] = c[0]; out[1] = c[3]; break;  /* L = R (no sum: clamped R+G+B) */
    case GL_LUMINANCE: out[0] = c[0]; break;
    case GL_ALPHA: out[0] = c[3]; break;
    default: out[0] = c[format - GL_RED]; break;
    }
}

/* Depth as the top bits of a 32-bit value (the depth buffer's bits replicated down). */
static uint32_t depth32_at(const fx_buffer *b, int32_t x, int32_t y)
{
    const uint8_t *p;
    if (b->format == FX_DEPTH16) {
        uint16_t d;
        p = pixel_at(b, x, y, 2);
        memcpy(&d, p, 2);
        return (uint32_t)d << 16 | d;
    } else {
        uint32_t d;
        p = pixel_at(b, x, y, 4);
        memcpy(&d, p, 4);
        d &= 0xFFFFFFu;
        return d << 8 | d >> 16;
    }
}

static uint8_t stencil_at(const fx_buffer *b, int32_t x, int32_t y)
{
    uint32_t planes = (uint32_t)(b->format - FX_STENCIL1) + 1u, k;
    uint8_t s = 0;
    for (k = 0; k < planes; k++) {
        const uint8_t *plane = (const uint8_t *)b->data + (size_t)k * b->height * b->stride;
        const uint8_t *row = plane + (size_t)(b->height - 1 - y) * b->stride;
        s |= (uint8_t)(((row[x >> 3] >> (x & 7)) & 1u) << k);
    }
    return s;
}

void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  GLvoid *pixels)
{
    int32_t i, j, bytes;
    uint32_t row_bytes, a;
    const fx_buffer *src;
    FXGL_CTX(gl);
    if (width < 0 || height < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (format == GL_DEPTH_COMPONENT) {
        bytes = type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_INT ? 4 : 0;
        src = &gl->depth_buffer;
    } else if (format == GL_STENCIL_INDEX) {
        bytes = type == GL_UNSIGNED_BYTE ? 1 : 0;
        src = &gl->stencil_buffer;
    } else {
        bytes = type == GL_UNSIGNED_BYTE ? color_texel_bytes(format) : 0;
        src = &gl->color_buffer;
    }
    if (!bytes) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (src->format == FX_FORMAT_NONE || gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (!pixels)
        return;
    a = (uint32_t)gl->pack_alignment;
    row_bytes = ((uint32_t)bytes * (uint32_t)width + a - 1u) / a * a;
    for (j = 0; j < height; j++) {
        uint8_t *row = (uint8_t *)pixels + (size_t)j * row_bytes;
        int32_t wy = y + j;
        if (wy < 0 || wy >= src->height)
            continue;       /* outside the window: GL leaves those values undefined */
        for (i = 0; i < width; i++) {
            int32_t wx = x + i;
            uint8_t *out = row + (size_t)i * (size_t)bytes;
            if (wx < 0 || wx >= src->width)
                continue;
            if (format == GL_DEPTH_COMPONENT) {
                uint32_t d = depth32_at(src, wx, wy);
                if (bytes == 2) {
                    uint16_t d16 = (uint16_t)(d >> 16);
                    memcpy(out, &d16, 2);
                } else {
                    memcpy(out, &d, 4);
                }
            } else if (format == GL_STENCIL_INDEX) {
                out[0] = stencil_at(src, wx, wy);
            } else {
                uint8_t c[4];
                fxgl_read_pixel(src, wx, wy, c);
                put_color(format, c, out);
            }
        }
    }
}
