/* libfixel-osmesa: Mesa's off-screen interface over libfixel-gl (docs/gl.md section 3).
 * fixel keeps images top row first and in its own formats, so the context renders into
 * buffers of its own and copies the image into the program's buffer (flipped when
 * OSMESA_Y_UP, converted to the OSMesa format) at glFinish and glFlush, as OSMesa
 * programs already call before they read the buffer; OSMesaMakeCurrent copies the
 * program's buffer in.  Memory: the context, its buffers and a texel/list pool of
 * OSMESA_POOL_BYTES, allocated at OSMesaCreateContextExt/OSMesaMakeCurrent. */
#include <stdlib.h>
#include <string.h>
#include "GL/osmesa.h"
#include "fxgl_internal.h"

#define OSMESA_POOL_BYTES (32u << 20)   /* textures and display lists of one context */
#define MAX_STENCIL_BITS 8

struct osmesa_context {
    fxgl_context gl;
    GLenum format;
    GLint depth_bits, stencil_bits, accum_bits;
    void *user;                         /* the program's buffer */
    GLenum type;
    GLsizei width, height;
    void *color, *depth, *stencil, *accum, *depth_out;
    uint32_t color_bytes, depth_bytes, stencil_bytes, accum_bytes;
    fx_format color_format, depth_format;
};

static OSMesaContext current;
static GLint row_length;                /* OSMESA_ROW_LENGTH, pixels (0: the width) */
static GLint y_up = 1;                  /* OSMESA_Y_UP */

static int format_ok(GLenum format)
{
    return format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB ||
           format == OSMESA_RGB || format == OSMESA_BGR || format == OSMESA_RGB_565;
}

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depth_bits, GLint stencil_bits,
                                     GLint accum_bits, OSMesaContext sharelist)
{
    OSMesaContext c;
    (void)sharelist;    /* shared objects: not implemented, each context has its own */
    if (!format_ok(format) || depth_bits < 0 || depth_bits > 32 || stencil_bits < 0 ||
        stencil_bits > MAX_STENCIL_BITS || accum_bits < 0)
        return NULL;
    c = (OSMesaContext)calloc(1, sizeof *c);
    if (!c)
        return NULL;
    fxgl_init(&c->gl, malloc(OSMESA_POOL_BYTES), OSMESA_POOL_BYTES);
    if (!c->gl.pool) {
        free(c);
        return NULL;
    }
    c->format = format;
    c->depth_bits = depth_bits;
    c->stencil_bits = stencil_bits;
    c->accum_bits = accum_bits;
    c->color_format = format == OSMESA_RGB_565 ? FX_RGB565
                    : (format == OSMESA_RGB || format == OSMESA_BGR) ? FX_XRGB8888 : FX_RGBA8888;
    /* OSMesa's depth buffer is 24-bit above 16 bits and whenever there is a stencil
     * buffer (docs/passes.md section 4, OSMesa buffers) */
    c->depth_format = depth_bits == 0 ? FX_FORMAT_NONE
                    : (depth_bits > 16 || stencil_bits > 0) ? FX_DEPTH24 : FX_DEPTH16;
    return c;
}

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    return OSMesaCreateContextExt(format, 16, 0, 0, sharelist);
}

static void free_buffers(OSMesaContext c)
{
    free(c->color); free(c->depth); free(c->stencil); free(c->accum); free(c->depth_out);
    c->color = c->depth = c->stencil = c->accum = c->depth_out = NULL;
}

void OSMesaDestroyContext(OSMesaContext c)
{
    if (!c)
        return;
    if (current == c) {
        current = NULL;
        fxgl_make_current(NULL);
    }
    free_buffers(c);
    free(c->gl.pool);
    free(c);
}

static uint32_t user_pixel_bytes(GLenum format)
{
    return format == OSMESA_RGB_565 ? 2u : (format == OSMESA_RGB || format == OSMESA_BGR) ? 3u : 4u;
}

/* The program's row of window row y. */
static uint8_t *user_row(OSMesaContext c, int32_t y)
{
    int32_t stride_px = row_length > 0 ? row_length : c->width;
    int32_t row = y_up ? y : c->height - 1 - y;
    return (uint8_t *)c->user + (size_t)row * (size_t)stride_px * user_pixel_bytes(c->format);
}

/* fixel's row of window row y (top row first). */
static uint8_t *own_row(OSMesaContext c, int32_t y)
{
    uint32_t bytes = c->color_format == FX_RGB565 ? 2u : 4u;
    return (uint8_t *)c->color + (size_t)(c->height - 1 - y) * (size_t)c->width * bytes;
}

/* Channel order of each OSMesa format in memory, as indices into R, G, B, A. */
static const uint8_t *order_of(GLenum format)
{
    static const uint8_t rgba[4] = { 0, 1, 2, 3 }, bgra[4] = { 2, 1, 0, 3 }, argb[4] = { 3, 0, 1, 2 };
    return format == OSMESA_BGRA || format == OSMESA_BGR ? bgra : format == OSMESA_ARGB ? argb : rgba;
}

/* A row of 565 pixels between the program's native 16-bit values and fixel's
 * little-endian FX_RGB565 (to_native: fixel's to the program's). */
static void copy_565(uint8_t *dst, const uint8_t *src, int32_t width, int to_native)
{
    int32_t x;
    for (x = 0; x < width; x++) {
        uint16_t v;
        if (to_native) {
            v = (uint16_t)(src[2 * x] | src[2 * x + 1] << 8);
            memcpy(dst + 2 * x, &v, 2);
        } else {
            memcpy(&v, src + 2 * x, 2);
            dst[2 * x] = (uint8_t)v;
            dst[2 * x + 1] = (uint8_t)(v >> 8);
        }
    }
}

static void copy_out(void *user)
{
    OSMesaContext c = (OSMesaContext)user;
    int32_t x, y, k;
    const uint8_t *order = order_of(c->format);
    uint32_t n = user_pixel_bytes(c->format);
    if (!c->user)
        return;
    for (y = 0; y < c->height; y++) {
        uint8_t *dst = user_row(c, y);
        const uint8_t *src = own_row(c, y);
        if (c->color_format == FX_RGB565) {
            copy_565(dst, src, c->width, 1);
            continue;
        }
        for (x = 0; x < c->width; x++) {
            uint8_t rgba[4];
            const uint8_t *p = src + 4 * x;
            if (c->color_format == FX_XRGB8888) {
                rgba[0] = p[2]; rgba[1] = p[1]; rgba[2] = p[0]; rgba[3] = 255;
            } else {
                memcpy(rgba, p, 4);
            }
            if (n == 3) {
                /* RGB and BGR: the first three of the order */
                for (k = 0; k < 3; k++)
                    dst[3 * x + k] = rgba[order[k]];
            } else {
                for (k = 0; k < 4; k++)
                    dst[4 * x + k] = rgba[order[k]];
            }
        }
    }
}

static void copy_in(OSMesaContext c)
{
    int32_t x, y, k;
    const uint8_t *order = order_of(c->format);
    uint32_t n = user_pixel_bytes(c->format);
    for (y = 0; y < c->height; y++) {
        const uint8_t *src = user_row(c, y);
        uint8_t *dst = own_row(c, y);
        if (c->color_format == FX_RGB565) {
            copy_565(dst, src, c->width, 0);
            continue;
        }
        for (x = 0; x < c->width; x++) {
            uint8_t rgba[4] = { 0, 0, 0, 255 };
            for (k = 0; k < (int32_t)n; k++)
                rgba[order[k]] = src[n * (uint32_t)x + (uint32_t)k];
            if (c->color_format == FX_XRGB8888) {
                dst[4 * x] = rgba[2]; dst[4 * x + 1] = rgba[1]; dst[4 * x + 2] = rgba[0]; dst[4 * x + 3] = 255;
            } else {
                memcpy(dst + 4 * x, rgba, 4);
            }
        }
    }
}

static void *alloc_buffer(fx_buffer *b, fx_format f, GLsizei w, GLsizei h, uint32_t *bytes)
{
    void *mem;
    *bytes = fx_buffer_bytes(f, (uint16_t)w, (uint16_t)h);
    mem = *bytes ? calloc(1, *bytes) : NULL;
    if (mem && fx_buffer_init(b, f, (uint16_t)w, (uint16_t)h, mem, *bytes) != FX_NO_ERROR) {
        free(mem);
        mem = NULL;
    }
    return mem;
}

static int make_buffers(OSMesaContext c, GLsizei w, GLsizei h)
{
    fx_buffer color, depth, stencil, accum;
    int ok;
    if (c->color && c->width == w && c->height == h)
        return 1;
    free_buffers(c);
    c->width = w;
    c->height = h;
    c->color = alloc_buffer(&color, c->color_format, w, h, &c->color_bytes);
    ok = c->color != NULL;
    if (ok && c->depth_format != FX_FORMAT_NONE) {
        c->depth = alloc_buffer(&depth, c->depth_format, w, h, &c->depth_bytes);
        c->depth_out = c->depth ? malloc(c->depth_bytes) : NULL;
        ok = c->depth && c->depth_out;
    }
    if (ok && c->stencil_bits) {
        c->stencil = alloc_buffer(&stencil, (fx_format)(FX_STENCIL1 + c->stencil_bits - 1), w, h,
                                  &c->stencil_bytes);
        ok = c->stencil != NULL;
    }
    if (ok && c->accum_bits) {
        c->accum = alloc_buffer(&accum, FX_ACCUM16, w, h, &c->accum_bytes);
        ok = c->accum != NULL;
    }
    if (!ok) {
        free_buffers(c);
        return 0;
    }
    fxgl_attach(&c->gl, &color, c->depth ? &depth : NULL, c->stencil ? &stencil : NULL,
                c->accum ? &accum : NULL);
    return 1;
}

GLboolean OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type, GLsizei width, GLsizei height)
{
    GLenum want;
    if (!c) {
        if (current)
            copy_out(current);
        current = NULL;
        fxgl_make_current(NULL);
        return GL_TRUE;
    }
    want = c->format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
    if (!buffer || type != want || width < 1 || height < 1 || width > FX_MAX_SIZE ||
        height > FX_MAX_SIZE)
        return GL_FALSE;
    if (current && current != c)
        copy_out(current);
    if (!make_buffers(c, width, height))
        return GL_FALSE;
    c->user = buffer;
    c->type = type;
    copy_in(c);
    c->gl.flush = copy_out;
    c->gl.flush_user = c;
    current = c;
    fxgl_make_current(&c->gl);
    return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext(void)
{
    return current;
}

void OSMesaPixelStore(GLint pname, GLint value)
{
    if (pname == OSMESA_ROW_LENGTH && value >= 0)
        row_length = value;
    else if (pname == OSMESA_Y_UP)
        y_up = value != 0;
    else if (current)
        fxgl_error(&current->gl, pname == OSMESA_ROW_LENGTH ? GL_INVALID_VALUE : GL_INVALID_ENUM);
}

void OSMesaGetIntegerv(GLint pname, GLint *value)
{
    OSMesaContext c = current;
    switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; break;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; break;
    case OSMESA_FORMAT: *value = c ? (GLint)c->format : 0; break;
    case OSMESA_TYPE: *value = c ? (GLint)c->type : 0; break;
    case OSMESA_ROW_LENGTH: *value = row_length; break;
    case OSMESA_Y_UP: *value = y_up; break;
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = FX_MAX_SIZE; break;
    default:
        if (c)
            fxgl_error(&c->gl, GL_INVALID_ENUM);
        break;
    }
}

/* A copy of the depth buffer in the program's row order (OSMESA_Y_UP): 2 bytes a value
 * for 16-bit depth, 4 (the low 24 bits) for 24-bit, taken at the call. */
GLboolean OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *bytes_per_value,
                               void **buffer)
{
    int32_t y;
    uint32_t row;
    if (!c || !c->depth) {
        *width = *height = *bytes_per_value = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    row = c->depth_bytes / (uint32_t)c->height;
    for (y = 0; y < c->height; y++)
        memcpy((uint8_t *)c->depth_out + (size_t)(y_up ? y : c->height - 1 - y) * row,
               (const uint8_t *)c->depth + (size_t)(c->height - 1 - y) * row, row);
    *width = c->width;
    *height = c->height;
    *bytes_per_value = c->depth_format == FX_DEPTH16 ? 2 : 4;
    *buffer = c->depth_out;
    return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *format,
                               void **buffer)
{
    if (!c || !c->user) {
        *width = *height = *format = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    copy_out(c);
    *width = c->width;
    *height = c->height;
    *format = (GLint)c->format;
    *buffer = c->user;
    return GL_TRUE;
}

/* Entry points beyond OpenGL 1.1 that programs look up by name. */
typedef struct proc_entry {
    const char *name;
    OSMESAproc proc;
} proc_entry;

#define PROC(f) { #f, (OSMESAproc)f }
static const proc_entry procs[] = {
    PROC(glActiveTexture), PROC(glClientActiveTexture), PROC(glMultiTexCoord2f),
    PROC(glMultiTexCoord2fv), PROC(glMultiTexCoord4f), PROC(glBlendEquation),
    PROC(glBlendEquationSeparate), PROC(glBlendFuncSeparate), PROC(glBlendColor),
    PROC(glStencilFuncSeparate), PROC(glStencilOpSeparate), PROC(glStencilMaskSeparate),
};

OSMESAproc OSMesaGetProcAddress(const char *func_name)
{
    size_t i;
    if (!func_name)
        return NULL;
    for (i = 0; i < sizeof procs / sizeof procs[0]; i++)
        if (strcmp(procs[i].name, func_name) == 0)
            return procs[i].proc;
    return NULL;
}
