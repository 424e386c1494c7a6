/* libfixel-gl internals: the current context, errors, enum maps shared by the files of
 * gl/ (docs/gl.md).  The ES part (es_*.c) is integer only; gl13.c and osmesa.c are the
 * float and host layers. */
#ifndef FXGL_INTERNAL_H
#define FXGL_INTERNAL_H

#include "GL/gl.h"
#include "GL/fxgl.h"

/* FXGL_CFG_FLOAT 1|0: the float and double entry points and array types (gl13.c).  0
 * for integer-only targets: GL_FLOAT and GL_DOUBLE arrays are GL_INVALID_ENUM. */
#ifndef FXGL_CFG_FLOAT
#define FXGL_CFG_FLOAT 1
#endif
#if FXGL_CFG_FLOAT
/* round(v * 65536), clamped to the S15.16 range (gl13.c) */
fx_fixed fxgl_fixed_of_float(double v);
#endif

/* Bits of fxgl_context.enabled, for glIsEnabled (the per-unit ones live apart). */
enum fxgl_cap_bit {
    FXGL_CAP_DEPTH_TEST, FXGL_CAP_SCISSOR_TEST, FXGL_CAP_CULL_FACE, FXGL_CAP_POLYGON_OFFSET,
    FXGL_CAP_ALPHA_TEST, FXGL_CAP_STENCIL_TEST, FXGL_CAP_BLEND, FXGL_CAP_LOGIC_OP,
    FXGL_CAP_CLIP0, FXGL_CAP_CLIP1, FXGL_CAP_FOG, FXGL_CAP_LIGHTING, FXGL_CAP_COLOR_MATERIAL,
    FXGL_CAP_NORMALIZE, FXGL_CAP_RESCALE_NORMAL, FXGL_CAP_DITHER, FXGL_CAP_LINE_STIPPLE,
    FXGL_CAP_LIGHT0,
    FXGL_CAP_COUNT = FXGL_CAP_LIGHT0 + 8
};

/* The context every gl* call acts on; calls without one do nothing. */
extern fxgl_context *fxgl_current_context;
#define FXGL_CTX(gl) fxgl_context *gl = fxgl_current_context; if (!gl) return

/* Keeps the first error, as GL's error flag. */
void fxgl_error(fxgl_context *gl, GLenum error);
/* Around a core call whose acceptance decides what the GL layer mirrors: the first
 * moves a pending core error to the GL flag, the second says whether the core accepted
 * the call since (and moves its error there too when it did not). */
void fxgl_hold_core_error(fxgl_context *gl);
int fxgl_core_accepted(fxgl_context *gl);
/* glPushAttrib's stack depth: GL's minimum (entries on the pool, gl/gl13.c). */
#define FXGL_ATTRIB_STACK_DEPTH 16

/* glLineStipple (GL 1.x; here so display lists of the ES build play it back). */
void fxgl_line_stipple(fxgl_context *gl, GLint factor, GLushort pattern);
/* GL's initial texture environment of every unit into the mirror. */
void fxgl_env_defaults(fxgl_context *gl);
/* glGetTexEnv's values for pname (GL_TEXTURE_ENV_COLOR: four, S15.16); 0 after
 * GL_INVALID_ENUM. */
int fxgl_get_tex_env(fxgl_context *gl, GLenum target, GLenum pname, int32_t values[4]);
/* GL enum -> fixel enum; 0 when outside the set (the caller reports GL_INVALID_ENUM). */
fx_enum fxgl_map_func(GLenum func);
fx_enum fxgl_map_stencil_op(GLenum op);
fx_enum fxgl_map_blend_factor(GLenum factor);
fx_enum fxgl_map_blend_equation(GLenum mode);
fx_enum fxgl_map_face(GLenum face);
fx_enum fxgl_map_light(GLenum light);
fx_enum fxgl_map_light_param(GLenum pname);

/* Pool: a stack of 8-byte aligned blocks; NULL when it does not fit. */
void *fxgl_pool_alloc(fxgl_context *gl, uint32_t bytes);
/* Gives the block back when it is the top of the stack (otherwise it stays used). */
void fxgl_pool_release(fxgl_context *gl, const void *block, uint32_t bytes);

/* The buffer object of a slot + 1, NULL for 0 (es_buffer.c). */
const fxgl_buffer_object *fxgl_buffer(const fxgl_context *gl, uint8_t slot);

/* Primitive assembly (es_draw.c). */
int fxgl_prim_supported(GLenum mode);
void fxgl_begin(fxgl_context *gl, GLenum mode);
void fxgl_emit(fxgl_context *gl, fx_fixed x, fx_fixed y, fx_fixed z, fx_fixed w);
void fxgl_end(fxgl_context *gl);
/* Draws what is complete in the batch and keeps what the next vertices need. */
void fxgl_flush_batch(fxgl_context *gl, int at_end);
/* Binds each unit's texture object to the core before a draw (es_texture.c). */
void fxgl_bind_units(fxgl_context *gl);

/* Texel conversion (es_texture.c): the bytes of a GL image row, unpack alignment
 * applied; 0 for an unsupported format/type pair. */
uint32_t fxgl_image_row_bytes(GLenum format, GLenum type, int32_t width, int32_t alignment);
/* Texel x of a GL image row as 8-bit RGBA. */
void fxgl_read_texel(GLenum format, GLenum type, const uint8_t *row, int32_t x, uint8_t rgba[4]);

/* Display lists (gl13.c): nonzero when the call is only recorded (GL_COMPILE). */
typedef enum fxgl_op {
    FXGL_OP_BEGIN = 1, FXGL_OP_END, FXGL_OP_VERTEX, FXGL_OP_COLOR, FXGL_OP_NORMAL,
    FXGL_OP_TEXCOORD, FXGL_OP_ENABLE, FXGL_OP_DISABLE, FXGL_OP_MATRIX_MODE,
    FXGL_OP_LOAD_IDENTITY, FXGL_OP_PUSH, FXGL_OP_POP, FXGL_OP_MULT, FXGL_OP_LOAD,
    FXGL_OP_TRANSLATE, FXGL_OP_SCALE, FXGL_OP_ROTATE, FXGL_OP_MATERIAL, FXGL_OP_LIGHT,
    FXGL_OP_LIGHT_MODEL, FXGL_OP_BIND_TEXTURE, FXGL_OP_SHADE_MODEL, FXGL_OP_CALL_LIST,
    FXGL_OP_BLEND_FUNC, FXGL_OP_DEPTH_FUNC, FXGL_OP_DEPTH_MASK, FXGL_OP_COLOR_MATERIAL,
    FXGL_OP_TEX_ENV, FXGL_OP_FRONT_FACE, FXGL_OP_CULL_FACE, FXGL_OP_ALPHA_FUNC,
    FXGL_OP_ACTIVE_TEXTURE, FXGL_OP_FRUSTUM, FXGL_OP_ORTHO, FXGL_OP_CLEAR, FXGL_OP_VIEWPORT,
    FXGL_OP_SCISSOR, FXGL_OP_CLEAR_COLOR, FXGL_OP_FOG, FXGL_OP_LINE_WIDTH, FXGL_OP_POINT_SIZE,
    FXGL_OP_LINE_STIPPLE
} fxgl_op;
int fxgl_record(fxgl_context *gl, fxgl_op op, int n, const int32_t *args);
/* The recorded forms of glBegin, glEnd and glVertex (es_list.c). */
void fxgl_begin_call(fxgl_context *gl, GLenum mode);
void fxgl_end_call(fxgl_context *gl);
void fxgl_vertex4x(fxgl_context *gl, fx_fixed x, fx_fixed y, fx_fixed z, fx_fixed w);
/* glTexEnvi with the scales as the integers 1, 2, 4; glTexGen's planes (es_texture.c). */
void fxgl_tex_env(fxgl_context *gl, GLenum target, GLenum pname, GLint param);
void fxgl_texgen_plane(fxgl_context *gl, GLenum coord, GLenum pname, const fx_fixed plane[4]);
/* glGet's values for the float forms (es_state.c): count, *fixed set when S15.16. */
int fxgl_get_raw(GLenum pname, int32_t *values, int *fixed);
/* Pixel reads of the colour buffer (es_pixels.c): window pixel (x, y) as 8-bit RGBA. */
void fxgl_read_pixel(const fx_buffer *b, int32_t x, int32_t y, uint8_t rgba[4]);

#endif /* FXGL_INTERNAL_H */
