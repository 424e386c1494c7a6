/*
 * libfixel-gl: OpenGL ES 1.1 Common-Lite and OpenGL 1.3 immediate mode over the fixel
 * core (docs/gl.md).  This header is for code that sets a GL context up itself (an MCU
 * without malloc, or a port); hosts use <GL/osmesa.h> instead.
 *
 * Memory: everything the GL layer keeps is the fxgl_context below (place it anywhere)
 * plus a caller pool for texels and display lists; nothing is allocated.  The only
 * global is the current-context pointer the gl* calls act on.
 *
 * BUILD OPTIONS (define when building libfixel-gl and the code that includes this
 * header; sizes measured on x86-64 and Cortex-M4, docs/gl.md section 6)
 *   FXGL_CFG_BATCH 12..       vertices gathered before they go to the core, a multiple
 *                             of 12 (default 96): 76 B each plus 6 B of indices in the
 *                             context.  Primitives of any length are drawn in pieces.
 *   FXGL_CFG_TEXTURES 1..     texture objects, the default texture included (default
 *                             64): 360 B each in the context; more are GL_OUT_OF_MEMORY
 *   FXGL_CFG_LISTS 1..        display lists (default 128): 12 B each
 *   FXGL_CFG_BUFFERS 1..      buffer objects (default 16): 24 B each (64-bit hosts)
 *   FXGL_CFG_FLOAT 1|0        the GL_FLOAT and GL_DOUBLE array types in es_draw.c
 *                             (default 1; 0 for integer-only targets, where gl13.c is
 *                             left out and those types are GL_INVALID_ENUM)
 * The defaults make a 39968 B context on x86-64; the Cortex-M4 program of gl-test
 * (8 textures, 4 lists, 48-vertex batches) has a 12944 B one.
 */
#ifndef FIXEL_GL_FXGL_H
#define FIXEL_GL_FXGL_H

#include <stdint.h>
#include <stddef.h>
#include "fixel.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef FXGL_CFG_BATCH
#define FXGL_CFG_BATCH 96
#endif
#ifndef FXGL_CFG_TEXTURES
#define FXGL_CFG_TEXTURES 64
#endif
#ifndef FXGL_CFG_LISTS
#define FXGL_CFG_LISTS 128
#endif
#ifndef FXGL_CFG_BUFFERS
#define FXGL_CFG_BUFFERS 16
#endif

/* One gathered vertex: what the core's arrays read (all S15.16). */
typedef struct fxgl_vertex {
    fx_fixed position[4];
    fx_fixed rgba[4];
    fx_fixed tex[FX_TEXTURE_UNITS][4];
    fx_fixed normal[3];
} fxgl_vertex;

/* A client array as glVertexPointer and friends describe it. */
typedef struct fxgl_array {
    const void *pointer;        /* or the offset into the buffer object */
    const uint8_t *base;        /* where a draw reads element 0 (resolved per draw) */
    int32_t stride;             /* bytes between elements (0 given: packed) */
    uint16_t type;              /* GL type enum */
    uint8_t size;
    uint8_t enabled;
    uint8_t buffer;             /* slot + 1 of the GL_ARRAY_BUFFER bound at the call, 0 none */
} fxgl_array;

/* A buffer object (ES 1.1 / GL 1.5 VBOs): its bytes live in the pool. */
typedef struct fxgl_buffer_object {
    uint32_t name;
    uint8_t used;
    uint16_t usage;
    void *data;
    uint32_t bytes, capacity;
} fxgl_buffer_object;

/* A texture object: its levels live in the pool (GL copies texels at glTexImage2D). */
typedef struct fxgl_texture_object {
    uint32_t name;
    uint8_t used;
    uint8_t format;                     /* fx_format of the stored levels */
    uint8_t opaque;                     /* an RGB internal format: alpha stored as 1 */
    uint16_t levels;                    /* levels specified: bit l = level l */
    uint16_t width[FX_MAX_LEVELS], height[FX_MAX_LEVELS];
    void *level[FX_MAX_LEVELS];
    uint32_t level_bytes[FX_MAX_LEVELS];
    uint16_t min_filter, mag_filter, wrap_s, wrap_t;   /* fx_enum values */
    uint16_t compare_mode, compare_func, depth_mode;   /* fx_enum values (depth textures) */
    const void *palette;                /* FX_P4 / FX_P8 levels: in the pool */
    uint16_t palette_size;
    uint8_t palette_format;             /* FX_RGB565 or FX_RGBA8888 */
    fx_texture tex;                     /* the core's description, rebuilt on change */
    uint8_t complete;                   /* level 0 present: tex is valid */
} fxgl_texture_object;

typedef struct fxgl_list {
    uint32_t name;
    uint32_t offset, bytes;             /* commands in the pool */
} fxgl_list;

/* Called by glFinish and glFlush (the OSMesa layer copies the image out there). */
typedef void (*fxgl_flush_fn)(void *user);

typedef struct fxgl_context {
    fx_context fx;
    uint32_t error;                     /* the GL error flag (GLenum), 0 none */
    uint16_t width, height;             /* of the attached colour buffer */
    fx_buffer color_buffer, depth_buffer, stencil_buffer;  /* as attached (format NONE: absent) */
    uint8_t depth_bits, stencil_bits, accum_bits, color_bits[4];
    /* caller pool for texels and lists: a stack, the top reclaimed on delete */
    uint8_t *pool;
    uint32_t pool_bytes, pool_used;
    /* mirrored state for glGet (the core's is private) */
    int32_t viewport[4], scissor[4];
    fx_fixed clear_color[4], clear_depth, depth_range[2];
    int32_t clear_stencil;
    uint16_t depth_func, shade_model, cull_mode, front_face, matrix_mode;
    uint16_t blend_src_rgb, blend_dst_rgb, blend_src_a, blend_dst_a, blend_eq_rgb, blend_eq_a;
    uint16_t alpha_func, logic_op;
    fx_fixed alpha_ref;
    fx_fixed point_size, line_width;    /* as given (the core rounds them) */
    int32_t stipple_repeat;
    uint16_t stipple_pattern;
    uint8_t depth_mask, color_mask[4];
    uint32_t enabled;                   /* FXGL_CAP_* bits (gl/fxgl_internal.h) */
    uint8_t tex2d_enabled[FX_TEXTURE_UNITS];
    uint8_t texgen_enabled[FX_TEXTURE_UNITS];
    uint16_t env_mode[FX_TEXTURE_UNITS];
    /* the other environment parameters as given (GL enums, scales 1, 2, 4), in the order
     * of GL_COMBINE_RGB .. GL_ALPHA_SCALE in gl/es_texture.c's table, and the colour */
    int32_t env_param[FX_TEXTURE_UNITS][16];
    fx_fixed env_color[FX_TEXTURE_UNITS][4];
    uint16_t fog_mode;
    fx_fixed fog_density, fog_start, fog_end, fog_color[4];
    uint8_t active_texture, client_texture;
    int32_t unpack_alignment, pack_alignment;
    /* texture objects: [0] is each target's default texture */
    uint32_t bound[FX_TEXTURE_UNITS];   /* slot of the object bound to each unit */
    uint32_t next_texture_name;
    fxgl_texture_object textures[FXGL_CFG_TEXTURES];
    /* current attributes and client arrays */
    fx_fixed color[4], normal[3], texcoord[FX_TEXTURE_UNITS][4];
    fxgl_array vertex_array, color_array, normal_array, texcoord_array[FX_TEXTURE_UNITS];
    /* buffer objects: slot + 1 of the bound GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER */
    uint8_t array_buffer, element_buffer;
    uint32_t next_buffer_name;
    fxgl_buffer_object buffers[FXGL_CFG_BUFFERS];
    /* primitive assembly: glBegin .. glEnd and the array draws */
    uint16_t prim;                      /* GL primitive mode, FXGL_NO_PRIM outside */
    uint16_t batch_count;
    uint8_t prim_skipped;               /* a mode fixel cannot draw: vertices dropped */
    uint8_t loop_split;                 /* a line loop drawn in pieces: loop_first closes it */
    fxgl_vertex loop_first;
    fxgl_vertex batch[FXGL_CFG_BATCH];
    uint16_t batch_index[3 * FXGL_CFG_BATCH];   /* a quad strip or polygon of n: 3n - 6 */
    /* display lists */
    uint32_t list_base, next_list_name;
    uint32_t compiling;                 /* slot + 1 of the list being compiled, 0 none */
    uint32_t compiling_name;
    uint8_t compile_execute, list_depth;
    fxgl_list lists[FXGL_CFG_LISTS];
    /* raster position (glRasterPos) in window coordinates */
    fx_fixed raster[4];
    uint8_t raster_valid;
    fx_fixed zoom[2];
    /* the attribute stack (glPushAttrib): entries on the pool, the top's offset + 1 */
    uint32_t attrib_top;
    uint8_t attrib_depth;
    fxgl_flush_fn flush;
    void *flush_user;
} fxgl_context;

#define FXGL_NO_PRIM 0xFFFFu

/* Sets the GL initial state in *gl, with `pool` (may be NULL) for texels and lists. */
void fxgl_init(fxgl_context *gl, void *pool, uint32_t pool_bytes);
/* Attaches the framebuffer (colour required; the others may be NULL).  The first call
 * sets the viewport and scissor box to the whole buffer, as GL's first make-current. */
void fxgl_attach(fxgl_context *gl, const fx_buffer *color, const fx_buffer *depth,
                 const fx_buffer *stencil, const fx_buffer *accum);
void fxgl_make_current(fxgl_context *gl);
fxgl_context *fxgl_current(void);

#ifdef __cplusplus
}
#endif

#endif /* FIXEL_GL_FXGL_H */
