/*
 * fixel - an embedded-style C99 rasterizer for the OpenGL 1.x fixed-function pipeline.
 * Integer and fixed point only, no allocation, no globals: every byte it touches is the
 * caller's (the context below and the buffers attached to it).
 *
 * ===================================================================================
 * CONVENTIONS
 * ===================================================================================
 * Prefix      Every public name starts with fx_ (functions, types) or FX_ (constants).
 *
 * Numbers     fx_fixed is S15.16 (int32_t, 1.0 == FX_ONE == 65536), as in OpenGL ES 1.1
 *             Common-Lite.  Colours given as fx_fixed are clamped to [0, FX_ONE] and
 *             converted to 8 bits by round(c * 255).  Angles are degrees in S15.16.
 *
 * Coordinates Object, eye and clip space are GL's (right-handed eye space, -z forward).
 *             Window coordinates are GL's: origin at the lower-left corner of the buffer,
 *             y up, pixel (i, j) has its centre at (i + 0.5, j + 0.5).  Memory rows are
 *             stored top row first (the order a display scans them): window row j lives in
 *             memory row (height - 1 - j).  A buffer therefore holds exactly the image
 *             glReadPixels would return, flipped vertically.
 *
 * Subpixels   Window x and y are snapped to 1/256 pixel (8 subpixel bits), round to nearest.
 *
 * Fill rule   A pixel is covered when its centre is strictly inside the triangle, or lies on
 *             a left edge or a bottom edge (GL's y-up sense; a "top-left" rule in the y-down
 *             memory order).  A pixel centre on an edge shared by two triangles is therefore
 *             drawn by exactly one of them, and never missed.  Zero-area triangles draw nothing.
 *
 * Depth       Window z in [0, 1] maps to [0, 2^N - 1] for an N-bit depth buffer (16 or 24).
 *             Depth is interpolated linearly in window space; the same triangle drawn again
 *             with other fragment state gets the same coverage and the same depth values
 *             (invariance), so GL_EQUAL / GL_LEQUAL multi-pass works.
 *
 * Attributes  Colours, texture coordinates and depth are planes through the vertex values at
 *             the vertices' full-precision window positions (coverage uses the 1/256 grid);
 *             under perspective they are divided per pixel, or for fog, projective texture
 *             coordinates and mipmaps evaluated exactly at knots at most 16 pixels apart
 *             (docs/raster.md gives the error bounds).  Flat shading takes the colour of
 *             the last vertex of each triangle.
 *
 * Errors      GL style: the first error is kept in the context until fx_get_error() reads it.
 *             A call that sets an error changes nothing (or clamps, where GL clamps).  Bad
 *             input never writes outside the caller's buffers.
 *
 * Limits      Buffers up to FX_MAX_SIZE x FX_MAX_SIZE pixels.  Viewport width and height up to
 *             FX_MAX_VIEWPORT, origin within +-FX_MAX_VIEWPORT.  Window-coordinate vertices
 *             within +-FX_MAX_WINDOW_COORD pixels.
 * ===================================================================================
 *
 * BUILD OPTIONS (define when building the library; the sizes are Cortex-M4 -Os, measured
 * by `make embedded`, docs/embedded.md)
 *   FX_CFG_STENCIL 1|0  stencil planes and test.  0: fx_attach(FX_STENCIL) and the
 *                       stencil calls set FX_INVALID_OPERATION, FX_STENCIL_TEST is an
 *                       invalid enum
 *   FX_CFG_FOG 1|0      fog.  0: the fog calls set FX_INVALID_OPERATION, FX_FOG is an
 *                       invalid enum
 *   FX_CFG_ACCUM 1|0    the accumulation buffer.  0: fx_attach(FX_ACCUM) and fx_accum
 *                       set FX_INVALID_OPERATION
 *   FX_CFG_BAND 1|0     band rendering.  0: fx_frame_begin sets FX_INVALID_OPERATION
 *   FX_CFG_TEXTURE 1|0  textures, environments and COMBINE, texture coordinates and
 *                       texgen.  0: their calls set FX_INVALID_OPERATION (the fx_texture_*
 *                       ones return it), FX_TEXTURE_2D and FX_TEXTURE_GEN_* are invalid enums
 *   FX_CFG_BLEND 1|0    blending and logic op.  0: their calls set FX_INVALID_OPERATION,
 *                       FX_BLEND and FX_COLOR_LOGIC_OP are invalid enums
 *   FX_CFG_LIGHTING 1|0 per-vertex lighting (8 lights, materials, the light model,
 *                       COLOR_MATERIAL), normals and the normal matrix, and SPHERE_MAP
 *                       texgen.  0: the lighting and normal calls set
 *                       FX_INVALID_OPERATION, FX_LIGHTING, FX_LIGHT0..7, FX_COLOR_MATERIAL,
 *                       FX_NORMALIZE and FX_RESCALE_NORMAL are invalid enums and
 *                       FX_SPHERE_MAP is refused as without it.  The context keeps the
 *                       lighting state (about 1.4 KB with its scratch) either way, so
 *                       its layout does not depend on the option.  Flash of light.c on
 *                       Cortex-M4: 6.3 KB at -Os, 7.4 KB at -O2; the size profile of
 *                       `make embedded` builds with 0 (docs/lighting.md)
 *   FX_CFG_LINES 1|0    points and lines (FX_POINTS, FX_LINES, FX_LINE_STRIP, FX_LINE_LOOP;
 *                       fx_point_size, fx_line_width, fx_line_stipple, src/prim.c).  0:
 *                       those modes are invalid enums for the draw calls, FX_LINE_STIPPLE
 *                       is an invalid enum and the three calls set FX_INVALID_OPERATION;
 *                       the context keeps their state either way.  Flash on Cortex-M4:
 *                       3.8 KB at -Os (prim.c 2.3 KB, the line paths of vertex.c, clip.c
 *                       and band.c); the size profile of `make embedded` builds with 0
 *                       (docs/embedded.md)
 *   FX_CFG_ATTRIB 1|0   attribute groups saved and restored (fx_save_state,
 *                       fx_restore_state: glPushAttrib, glPopAttrib).  0: both set
 *                       FX_INVALID_OPERATION.  Flash on Cortex-M4: 1.2 KB at -Os (attrib.c);
 *                       the size profile of `make embedded` builds with 0
 *   FX_CFG_DEPTH_TEXTURE 1|0  the second depth reads: depth textures (FX_DEPTH16 and
 *                       FX_DEPTH24 as texture formats, fx_texture_compare,
 *                       fx_texture_depth_mode) and the read-only peel buffer
 *                       (FX_DEPTH_PEEL, FX_DEPTH_PEEL_TEST, fx_peel_func, fx_peel_copy).
 *                       0: fx_texture_init refuses the depth formats with
 *                       FX_INVALID_ENUM, the compare calls return FX_INVALID_OPERATION,
 *                       fx_attach(FX_DEPTH_PEEL), fx_peel_func and fx_peel_copy set it
 *                       and FX_DEPTH_PEEL_TEST is an invalid enum.  Flash on Cortex-M4:
 *                       2.0 KB at -Os (docs/embedded.md section 3); the size profile of
 *                       `make embedded` builds with 0 (its 43008-byte gate has no room),
 *                       the speed profile with 1.  Per fragment of a compared depth
 *                       texture: one 64-bit division (r / q)
 *   FX_CFG_FAST_SPANS  specialised span functions for the common states (the span table,
 *                      src/fx_span.h; FX_SPAN_INSTANCES counts them).  Flash of span.c +
 *                      span_tex.c on Cortex-M4:
 *     2  every colour format, every case (default, except with -Os): 46 KB at -Os,
 *        77 KB at -O2 (with the row spans, src/fx_span.h FX_ROW_SPANS): for hosts and
 *        large flash.  Not at -Os, 2 also builds the host's speed paths (src/fx_internal.h
 *        FX_HOST_SPEED): the fog, texel and combiner steps forced inline, the
 *        accumulation loops per colour format, the textured spans per environment mode,
 *        the stencil cases' runs a byte of the planes at a time (src/span_stencil.c); on
 *        x86-64 -O2 the core grows from 235 to 329 KB; neither M4 profile has them
 *     1  the RGB565_BE panel set: opaque and SRC_ALPHA blend with and without D16, D16
 *        with stencil, stencil-only with D16, SRC_ALPHA blend through the stencil,
 *        RGB565 textures (default with -Os):
 *        7.8 KB at -Os, 12.9 KB at -O2 (with the row spans)
 *     0  none: every state but constant-colour fills takes the general span (slower,
 *        identical bytes): 1.6 KB at -Os
 */
#ifndef FX_CFG_STENCIL
#define FX_CFG_STENCIL 1
#endif
#ifndef FX_CFG_FOG
#define FX_CFG_FOG 1
#endif
#ifndef FX_CFG_ACCUM
#define FX_CFG_ACCUM 1
#endif
#ifndef FX_CFG_BAND
#define FX_CFG_BAND 1
#endif
#ifndef FX_CFG_TEXTURE
#define FX_CFG_TEXTURE 1
#endif
#ifndef FX_CFG_BLEND
#define FX_CFG_BLEND 1
#endif
#ifndef FX_CFG_LIGHTING
#define FX_CFG_LIGHTING 1
#endif
#ifndef FX_CFG_LINES
#define FX_CFG_LINES 1
#endif
#ifndef FX_CFG_ATTRIB
#define FX_CFG_ATTRIB 1
#endif
#ifndef FX_CFG_DEPTH_TEXTURE
#define FX_CFG_DEPTH_TEXTURE 1
#endif
#ifndef FX_CFG_FAST_SPANS
#ifdef __OPTIMIZE_SIZE__
#define FX_CFG_FAST_SPANS 1
#else
#define FX_CFG_FAST_SPANS 2
#endif
#endif
#ifndef FIXEL_H
#define FIXEL_H

#include <stdint.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef int32_t fx_fixed;            /* S15.16 */
#define FX_ONE ((fx_fixed)65536)
#define FX_FIXED(i) ((fx_fixed)((int32_t)(i) * 65536))

#define FX_MAX_SIZE 2048
#define FX_MAX_VIEWPORT 4096
#define FX_MAX_WINDOW_COORD 8192
#define FX_MATRIX_STACK_DEPTH 8      /* the modelview stack */
#define FX_SHORT_STACK_DEPTH 2       /* projection and texture stacks: GL's minimum */
#define FX_TEXTURE_UNITS 2
#define FX_USER_CLIP_PLANES 2        /* GL asks 6, OpenGL ES 1.1 one: mirrors need one */
#define FX_MAX_LIGHTS 8              /* GL's minimum */
#define FX_MAX_POINT_SIZE 64         /* points and lines: sizes and widths in pixels */
#define FX_MAX_LINE_WIDTH 64

/* ---- errors ---------------------------------------------------------------------- */
typedef enum fx_error {
    FX_NO_ERROR = 0,
    FX_INVALID_ENUM = 1,        /* an enum argument out of its set */
    FX_INVALID_VALUE = 2,       /* a numeric argument out of range, a NULL or small buffer */
    FX_INVALID_OPERATION = 3,   /* a call not allowed in the current state */
    FX_STACK_OVERFLOW = 4,
    FX_STACK_UNDERFLOW = 5,
    FX_OUT_OF_MEMORY = 6,       /* a band-mode frame overflowed its command arena */
    FX_BAND_ABORTED = 7         /* a band callback asked to stop */
} fx_error;

/* ---- buffers --------------------------------------------------------------------- */
/* Memory layout of every format is defined byte by byte, so results are the same on
 * little- and big-endian machines. */
typedef enum fx_format {
    FX_FORMAT_NONE = 0,
    FX_RGB565 = 1,      /* 16-bit R5G6B5 value stored little-endian: byte0 = G2..0 B4..0 */
    FX_RGB565_BE = 2,   /* the same value big-endian: the byte order SPI panels take */
    FX_RGBA8888 = 3,    /* bytes R, G, B, A (GL_RGBA / GL_UNSIGNED_BYTE) */
    FX_XRGB8888 = 4,    /* 32-bit 0xXXRRGGBB little-endian: bytes B, G, R, X (fbdev, DRM) */
    FX_DEPTH16 = 16,    /* uint16_t per pixel, native endian (also a texture format) */
    FX_DEPTH24 = 17,    /* low 24 bits of a uint32_t per pixel, native endian (also a
                         * texture format: the top byte is ignored) */
    FX_STENCIL1 = 32,   /* FX_STENCIL1 + (n - 1): n packed 1-bit planes, n = 1..8 */
    FX_STENCIL8 = 39,
    FX_ACCUM16 = 48,    /* four int16_t per pixel (R, G, B, A), native endian */
    /* texture formats; FX_RGB565 and FX_RGBA8888 above are texture formats too */
    FX_RGBA4444 = 64,   /* 16-bit value R4 G4 B4 A4 (R in the top bits), little-endian */
    FX_RGBA5551 = 65,   /* 16-bit value R5 G5 B5 A1 (R in the top bits), little-endian */
    FX_L8 = 66,         /* luminance byte: (L, L, L, 1) */
    FX_A8 = 67,         /* alpha byte: (0, 0, 0, A) */
    FX_LA88 = 68,       /* bytes L, A */
    FX_P4 = 69,         /* 4-bit palette indices, two per byte, first texel in the high nibble */
    FX_P8 = 70,         /* 8-bit palette indices */
    FX_I8 = 71          /* intensity byte: (I, I, I, I), GL's INTENSITY base format */
} fx_format;

/* A caller-owned image: rows of `stride` bytes, top row first.  Stencil planes are stored
 * one after another, each `height` rows of `stride` bytes, 1 bit per pixel (bit x & 7 of
 * byte x >> 3, least significant first).  `data` and `stride` must be multiples of the
 * format's word: 2 bytes for FX_RGB565, FX_RGB565_BE, FX_DEPTH16 and FX_ACCUM16, 4 for
 * FX_RGBA8888, FX_XRGB8888 and FX_DEPTH24 (stencil: any); `stride` lies between the
 * row's bytes and 8 * FX_MAX_SIZE.  fx_buffer_init and fx_attach refuse other
 * descriptions with FX_INVALID_VALUE. */
typedef struct fx_buffer {
    void *data;
    uint16_t width;
    uint16_t height;
    uint32_t stride;        /* bytes from one row to the next */
    fx_format format;
} fx_buffer;

/* Bytes a buffer of this format and size needs with the tightest stride; 0 if the
 * format or size is invalid. */
uint32_t fx_buffer_bytes(fx_format format, uint16_t width, uint16_t height);

/* Describes `bytes` bytes at `memory` as a buffer with the tightest stride.  Returns
 * FX_NO_ERROR, or FX_INVALID_ENUM / FX_INVALID_VALUE and leaves *buffer untouched. */
fx_error fx_buffer_init(fx_buffer *buffer, fx_format format, uint16_t width, uint16_t height,
                        void *memory, uint32_t bytes);

/* ---- textures -------------------------------------------------------------------- */
/* A texture is caller memory too: level l is (width >> l) x (height >> l) texels (at
 * least 1), rows tightly packed (4-bit palettes: (w + 1) / 2 bytes a row), top row
 * first as glTexImage2D reads it: row 0 is t = 0 (the bottom in GL's sense).
 * Wrap modes and filters live in the texture, as in GL's texture objects. */
#define FX_MAX_LEVELS 12            /* 2048 down to 1 */

typedef struct fx_texture {
    const void *level[FX_MAX_LEVELS];
    const void *palette;
    uint16_t width, height;         /* level 0 */
    uint16_t palette_size;          /* entries */
    uint8_t levels;                 /* levels supplied; 1 = no mipmaps */
    uint8_t format;                 /* fx_format */
    uint8_t palette_format;         /* FX_RGB565 or FX_RGBA8888 */
    uint8_t wrap_s, wrap_t;         /* private: 0 REPEAT, 1 CLAMP_TO_EDGE, 2 MIRRORED_REPEAT */
    uint8_t min_filter, mag_filter; /* private: 0..5 in FX_NEAREST .. FX_LINEAR_MIPMAP_LINEAR order */
    uint8_t compare;                /* private: 0 off, else 1 + the function (0..7 NEVER..ALWAYS) */
    uint8_t depth_mode;             /* private: 0 LUMINANCE 1 INTENSITY 2 ALPHA */
} fx_texture;

/* Bytes level `level` of a width x height texture of this format needs; 0 if invalid. */
uint32_t fx_texture_bytes(fx_format format, uint16_t width, uint16_t height, uint8_t level);

/* Describes level 0 at `texels` (`bytes` long).  Sizes 1..FX_MAX_SIZE, any (powers of
 * two take a faster path).  Defaults as GL: REPEAT, NEAREST_MIPMAP_LINEAR minification
 * (which needs a complete chain: without one the unit is off, as GL's incomplete
 * texture), LINEAR magnification.  Returns the error; *tex is untouched on error. */
fx_error fx_texture_init(fx_texture *tex, fx_format format, uint16_t width, uint16_t height,
                         const void *texels, uint32_t bytes);
/* Supplies mipmap level `level` (1..); levels must come in order. */
fx_error fx_texture_level(fx_texture *tex, uint8_t level, const void *texels, uint32_t bytes);
/* Palette for FX_P4 (16 entries needed) or FX_P8 (256): `count` entries of
 * FX_RGB565 or FX_RGBA8888.  A short palette is FX_INVALID_VALUE. */
fx_error fx_texture_palette(fx_texture *tex, fx_format format, uint16_t count,
                            const void *palette);

/* ---- enums for the state calls --------------------------------------------------- */
typedef enum fx_enum {
    /* attachments */
    FX_COLOR_BACK = 0x100, FX_COLOR_FRONT, FX_DEPTH, FX_STENCIL, FX_ACCUM, FX_DEPTH_PEEL,
    /* draw buffer and faces */
    FX_FRONT = 0x200, FX_BACK, FX_FRONT_AND_BACK,
    FX_CW = 0x210, FX_CCW,
    /* capabilities for fx_enable / fx_disable */
    FX_DEPTH_TEST = 0x300, FX_SCISSOR_TEST, FX_CULL_FACE, FX_POLYGON_OFFSET_FILL,
    FX_ALPHA_TEST, FX_STENCIL_TEST, FX_BLEND, FX_COLOR_LOGIC_OP,
    FX_CLIP_PLANE0, FX_CLIP_PLANE1, FX_LINE_STIPPLE,
    FX_DEPTH_PEEL_TEST = 0x320,
    /* comparison functions */
    FX_NEVER = 0x400, FX_LESS, FX_EQUAL, FX_LEQUAL, FX_GREATER, FX_NOTEQUAL, FX_GEQUAL, FX_ALWAYS,
    /* shading */
    FX_FLAT = 0x500, FX_SMOOTH,
    /* matrix modes */
    FX_MODELVIEW = 0x600, FX_PROJECTION, FX_TEXTURE,
    /* primitives */
    FX_TRIANGLES = 0x700, FX_TRIANGLE_STRIP, FX_TRIANGLE_FAN,
    FX_POINTS = 0x710, FX_LINES, FX_LINE_STRIP, FX_LINE_LOOP,   /* FX_CFG_LINES */
    /* array and index types */
    FX_FIXED_TYPE = 0x800,  /* fx_fixed */
    FX_SHORT,               /* int16_t, multiplied by the array's scale */
    FX_UNSIGNED_BYTE,       /* uint8_t: colours (0..255) and indices */
    FX_UNSIGNED_SHORT,      /* uint16_t indices */
    FX_BYTE,                /* int8_t, multiplied by the array's scale (normals) */
    /* stencil operations (FX_INVERT is also a logic op, FX_ZERO also a blend factor) */
    FX_KEEP = 0x900, FX_ZERO, FX_REPLACE, FX_INCR, FX_DECR, FX_INCR_WRAP, FX_DECR_WRAP,
    /* blend factors */
    FX_FACTOR_ONE = 0xA00, FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR, FX_DST_COLOR,
    FX_ONE_MINUS_DST_COLOR, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA, FX_DST_ALPHA,
    FX_ONE_MINUS_DST_ALPHA, FX_CONSTANT_COLOR, FX_ONE_MINUS_CONSTANT_COLOR,
    FX_CONSTANT_ALPHA, FX_ONE_MINUS_CONSTANT_ALPHA, FX_SRC_ALPHA_SATURATE,
    /* blend equations */
    FX_FUNC_ADD = 0xB00, FX_FUNC_SUBTRACT, FX_FUNC_REVERSE_SUBTRACT, FX_MIN, FX_MAX,
    /* logic ops, in the order of their 4-bit codes (GL 1.5 table 4.5) */
    FX_CLEAR = 0xC00, FX_AND, FX_AND_REVERSE, FX_COPY, FX_AND_INVERTED, FX_NOOP, FX_XOR,
    FX_OR, FX_NOR, FX_EQUIV, FX_INVERT, FX_OR_REVERSE, FX_COPY_INVERTED, FX_OR_INVERTED,
    FX_NAND, FX_SET,
    /* texturing */
    FX_TEXTURE_2D = 0xD00, FX_FOG, FX_TEXTURE_GEN_S, FX_TEXTURE_GEN_T, FX_TEXTURE_GEN_R,
    FX_TEXTURE_GEN_Q,
    FX_REPEAT = 0xD10, FX_CLAMP_TO_EDGE, FX_MIRRORED_REPEAT,
    FX_NEAREST = 0xD20, FX_LINEAR, FX_NEAREST_MIPMAP_NEAREST, FX_LINEAR_MIPMAP_NEAREST,
    FX_NEAREST_MIPMAP_LINEAR, FX_LINEAR_MIPMAP_LINEAR,
    /* texture environment parameters */
    FX_TEXTURE_ENV_MODE = 0xD30, FX_COMBINE_RGB, FX_COMBINE_ALPHA,
    FX_SRC0_RGB, FX_SRC1_RGB, FX_SRC2_RGB, FX_SRC0_ALPHA, FX_SRC1_ALPHA, FX_SRC2_ALPHA,
    FX_OPERAND0_RGB, FX_OPERAND1_RGB, FX_OPERAND2_RGB,
    FX_OPERAND0_ALPHA, FX_OPERAND1_ALPHA, FX_OPERAND2_ALPHA,
    FX_RGB_SCALE, FX_ALPHA_SCALE,
    /* environment modes: FX_REPLACE, FX_MODULATE, FX_DECAL, FX_BLEND, FX_ADD, FX_COMBINE */
    FX_MODULATE = 0xD50, FX_DECAL, FX_ADD, FX_COMBINE,
    /* combine functions */
    FX_ADD_SIGNED = 0xD60, FX_INTERPOLATE, FX_SUBTRACT, FX_DOT3_RGB, FX_DOT3_RGBA,
    /* combine sources: FX_TEXTURE (the unit's own), FX_TEXTURE0, FX_TEXTURE1, FX_CONSTANT,
     * FX_PRIMARY_COLOR, FX_PREVIOUS; operands: FX_SRC_COLOR, FX_ONE_MINUS_SRC_COLOR,
     * FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA */
    FX_TEXTURE0 = 0xD70, FX_TEXTURE1, FX_CONSTANT, FX_PRIMARY_COLOR, FX_PREVIOUS,
    /* texture coordinate generation (FX_SPHERE_MAP: s and t only, see fx_texgen_mode) */
    FX_OBJECT_LINEAR = 0xD90, FX_EYE_LINEAR, FX_SPHERE_MAP,
    /* depth textures: compare modes and DEPTH_TEXTURE_MODE's results */
    FX_COMPARE_NONE = 0xD98, FX_COMPARE_R_TO_TEXTURE,
    FX_LUMINANCE = 0xD9C, FX_INTENSITY, FX_ALPHA,
    /* fog modes (FX_LINEAR above) */
    FX_EXP = 0xDA0, FX_EXP2,
    /* accumulation operations (FX_ADD above too) */
    FX_ACCUM_OP = 0xDB0, FX_LOAD, FX_MULT, FX_RETURN,
    /* lighting capabilities for fx_enable / fx_disable (FX_LIGHT0 + i is light i) */
    FX_LIGHTING = 0xE00, FX_COLOR_MATERIAL, FX_NORMALIZE, FX_RESCALE_NORMAL,
    FX_LIGHT0 = 0xE10, FX_LIGHT1, FX_LIGHT2, FX_LIGHT3, FX_LIGHT4, FX_LIGHT5, FX_LIGHT6,
    FX_LIGHT7,
    /* light and material parameters */
    FX_AMBIENT = 0xE20, FX_DIFFUSE, FX_SPECULAR, FX_POSITION, FX_SPOT_DIRECTION,
    FX_SPOT_EXPONENT, FX_SPOT_CUTOFF, FX_CONSTANT_ATTENUATION, FX_LINEAR_ATTENUATION,
    FX_QUADRATIC_ATTENUATION, FX_EMISSION, FX_SHININESS, FX_AMBIENT_AND_DIFFUSE,
    /* light model parameters */
    FX_LIGHT_MODEL_AMBIENT = 0xE40, FX_LIGHT_MODEL_TWO_SIDE, FX_LIGHT_MODEL_LOCAL_VIEWER
} fx_enum;

#define FX_COLOR_BUFFER_BIT 0x4000u
#define FX_DEPTH_BUFFER_BIT 0x0100u
#define FX_STENCIL_BUFFER_BIT 0x0400u
#define FX_ACCUM_BUFFER_BIT 0x0200u
#define FX_BLEND_FACTOR_COUNT 15

/* ---- the context ----------------------------------------------------------------- */
/* Everything below is private: use the calls.  It is in the header so the caller can
 * place the context in static memory, on the stack or in a section of its choice. */
typedef struct fx_array {
    const void *pointer;
    uint32_t count;         /* elements the caller guarantees are readable */
    int32_t stride;         /* bytes between elements (0: tightly packed) */
    fx_fixed scale;         /* FX_SHORT only */
    uint8_t size;           /* components per element */
    uint8_t type;           /* 0 none, 1 fixed, 2 short, 3 unsigned byte, 4 byte */
} fx_array;

/* Matrices keep more precision than S15.16: column j of matrix i is the int32 mantissas
 * m[i][4 j .. 4 j + 3] times 2^-(16 + shift[i][j]), shift in [0, 40], so a column of
 * small entries (2 / 320 of a panel's ortho) keeps 31 significant bits.  shift 0 is
 * S15.16.  fx_get_matrix rounds to S15.16 (docs/raster.md, matrix precision). */
typedef struct fx_matrix_stack {
    fx_fixed m[FX_MATRIX_STACK_DEPTH][16];   /* column-major, as GL */
    int8_t shift[FX_MATRIX_STACK_DEPTH][4];
    uint8_t top;
    int8_t mvp_shift[4];
    fx_fixed mvp[16];       /* the draw's projection * modelview (scratch of a draw) */
} fx_matrix_stack;

typedef struct fx_matrix_stack_short {
    fx_fixed m[FX_SHORT_STACK_DEPTH][16];
    int8_t shift[FX_SHORT_STACK_DEPTH][4];
    uint8_t top;
} fx_matrix_stack_short;

typedef struct fx_rect {
    int32_t x, y, w, h;
} fx_rect;

/* Stencil state of one face; ops are 0..7 = KEEP ZERO REPLACE INCR DECR INVERT
 * INCR_WRAP DECR_WRAP. */
struct fx_stencil_face {
    uint8_t func, ref, value_mask, write_mask;
    uint8_t sfail, dpfail, dppass;
};

/* Texturing state of one unit. */
struct fx_texunit {
    fx_texture tex;                 /* bound texture (a copy; texels stay the caller's) */
    uint8_t enabled;
    uint8_t mode;                   /* 0 REPLACE 1 MODULATE 2 DECAL 3 BLEND 4 ADD 5 COMBINE */
    uint8_t combine_rgb, combine_a; /* 0 REPLACE 1 MODULATE 2 ADD 3 ADD_SIGNED 4 INTERPOLATE
                                       5 SUBTRACT 6 DOT3_RGB 7 DOT3_RGBA */
    uint8_t src_rgb[3], src_a[3];   /* 0 TEXTURE 1 TEXTURE0 2 TEXTURE1 3 CONSTANT
                                       4 PRIMARY_COLOR 5 PREVIOUS */
    uint8_t op_rgb[3], op_a[3];     /* 0 SRC_COLOR 1 ONE_MINUS_SRC_COLOR 2 SRC_ALPHA
                                       3 ONE_MINUS_SRC_ALPHA */
    uint8_t scale_rgb, scale_a;     /* log2 of 1, 2, 4 */
    uint8_t env_color[4];
};

/* The fragment and raster state: plain data, so a draw can copy it, compare it and
 * (in band mode) record it. */
typedef struct fx_state {
    fx_rect viewport;
    fx_fixed depth_near, depth_far;
    fx_rect scissor;
    uint8_t clear_rgba[4];
    uint32_t clear_depth;               /* 0..2^24-1 scale of depth 1.0 */
    uint16_t enables;                   /* FX_EN_* bits (private) */
    uint8_t depth_func;                 /* 0..7 = NEVER..ALWAYS */
    uint8_t peel_func;                  /* the peel test's, 0..7 */
    uint8_t depth_write;
    uint8_t color_mask;                 /* bit 0 R .. bit 3 A */
    uint8_t shade_smooth;
    uint8_t cull_face;                  /* 0 front, 1 back, 2 both */
    uint8_t front_ccw;
    uint8_t draw_back;                  /* 1: draw into the back buffer */
    fx_fixed offset_factor, offset_units;
    /* alpha test */
    uint8_t alpha_func, alpha_ref;
    /* stencil, [0] front [1] back */
    struct fx_stencil_face stencil[2];
    uint8_t clear_stencil;
    /* blending: factors 0..14 in fx_enum order from FX_ZERO, equations 0..4 */
    uint8_t blend_src_rgb, blend_dst_rgb, blend_src_a, blend_dst_a;
    uint8_t blend_eq_rgb, blend_eq_a;
    uint8_t blend_color[4];
    uint8_t logic_op;                   /* 0..15 */
    /* texturing, per unit */
    struct fx_texunit unit[FX_TEXTURE_UNITS];
    /* fog */
    uint8_t fog_mode;                   /* 0 LINEAR 1 EXP 2 EXP2 */
    uint8_t fog_color[4];
    fx_fixed fog_density, fog_start, fog_end;
    /* accumulation buffer */
    int16_t clear_accum[4];             /* trunc(clamp(c, -1, 1) * 32767) */
    uint8_t accum_saturate;
    /* points and lines: sizes in whole pixels (rounded as GL 1.5 3.3 and 3.4.2 say) */
    uint8_t point_size, line_width;     /* 1..FX_MAX_POINT_SIZE, 1..FX_MAX_LINE_WIDTH */
    uint16_t stipple_factor;            /* 1..256 */
    uint16_t stipple_pattern;           /* bit k: stipple counter / factor = k (mod 16) draws */
} fx_state;

typedef struct fx_texgen {
    uint8_t enabled;                    /* bit k: coordinate k (s t r q) is generated */
    uint8_t mode[4];                    /* 0 OBJECT_LINEAR 1 EYE_LINEAR 2 SPHERE_MAP */
    fx_fixed object_plane[4][4];
    fx_fixed eye_plane[4][4];           /* as given, times the inverse modelview */
} fx_texgen;

/* Lighting state (GL 1.5 2.14), as given but for positions and directions, which are
 * kept in eye space as the modelview moved them when they were set. */
typedef struct fx_light_source {
    fx_fixed ambient[4], diffuse[4], specular[4];
    fx_fixed position[4];               /* eye space */
    fx_fixed spot_direction[3];         /* eye space */
    fx_fixed spot_exponent;             /* 0..128 */
    fx_fixed spot_cutoff;               /* degrees, 0..90 or 180 (no spot) */
    int32_t spot_cos;                   /* cos(spot_cutoff), 2^30 == 1 (derived) */
    fx_fixed attenuation[3];            /* constant, linear, quadratic, >= 0 */
} fx_light_source;

typedef struct fx_material_face {
    fx_fixed ambient[4], diffuse[4], specular[4], emission[4];
    fx_fixed shininess;                 /* 0..128 */
} fx_material_face;

typedef struct fx_lighting {
    fx_light_source light[FX_MAX_LIGHTS];
    fx_material_face material[2];       /* [0] front, [1] back */
    fx_fixed model_ambient[4];
    fx_fixed current_normal[3];
    uint8_t enabled;                    /* FX_LIGHTING */
    uint8_t lights;                     /* bit i: FX_LIGHT0 + i enabled */
    uint8_t two_side, local_viewer;
    uint8_t color_material;             /* FX_COLOR_MATERIAL enabled */
    uint8_t color_material_faces;       /* bit 0 front, bit 1 back */
    uint8_t color_material_mode;        /* private: 0 AMBIENT .. 3 EMISSION, 4 AMBIENT_AND_DIFFUSE */
    uint8_t normalize, rescale_normal;
} fx_lighting;

/* Lighting's scratch of one draw (light.c), like fx_work: the normal matrix, the unit
 * vectors each enabled light needs, and the eye positions and eye normals of the
 * triangle being lit.  Vectors carry 24 fraction bits (FX_LV_FRAC, src/fx_internal.h). */
typedef struct fx_light_work {
    int32_t normal_matrix[9];           /* mantissas, row-major: eye n_i = sum_j m[3 i + j] n_j */
    int16_t normal_shift;               /* the normal matrix is normal_matrix * 2^-normal_shift */
    uint8_t lighting;                   /* the draw lights its vertices */
    uint8_t normals;                    /* the draw needs eye normals (lighting, sphere maps) */
    int32_t direction[FX_MAX_LIGHTS][3];    /* unit vector to a directional light */
    int32_t half[FX_MAX_LIGHTS][3];         /* its half vector with the infinite viewer */
    int32_t spot[FX_MAX_LIGHTS][3];         /* unit spot direction */
    fx_fixed eye[3][4];
    int32_t normal[3][3];
} fx_light_work;

#include "fixel_work.h"

/* Band mode's command arena (fx_frame_begin). */
typedef struct fx_recorder {
    uint8_t *base;
    uint32_t size, used;
    uint32_t last_state;                /* offset + 1 of the last state record, 0 none */
    uint8_t mode;                       /* 0 immediate, 1 recording, 2 replaying */
    uint8_t overflow;
} fx_recorder;

typedef struct fx_context {
    fx_error error;
    fx_state state;
    fx_buffer color[2];                 /* [0] back, [1] front */
    fx_buffer depth;
    fx_buffer stencil;
    fx_buffer accum;
    fx_buffer peel;                     /* FX_DEPTH_PEEL: read-only second depth buffer */
    fx_matrix_stack modelview;
    fx_matrix_stack_short projection, texture[FX_TEXTURE_UNITS];
    uint8_t matrix_mode;                /* 0 modelview, 1 projection, 2 texture */
    uint8_t active_texture;
    fx_array vertex_array, color_array, texcoord_array[FX_TEXTURE_UNITS];
    uint8_t current_rgba[4];
    fx_fixed current_texcoord[FX_TEXTURE_UNITS][4];
    fx_texgen texgen[FX_TEXTURE_UNITS];
    fx_fixed clip_plane[FX_USER_CLIP_PLANES][4];   /* eye space */
    uint8_t clip_enables;
    uint8_t client_active_texture;
    fx_fixed current_fog;
    fx_lighting lighting;
    fx_array normal_array;
    fx_light_work light_work;           /* scratch of the draw path (light.c) */
    uint8_t force_general_spans;
    fx_rect dirty;                      /* memory rows/columns touched since the last reset */
    fx_recorder rec;
    uint16_t frame_height;              /* band mode: rows of the whole frame, else 0 */
    uint16_t band_rows;                 /* band mode: rows per band */
    uint16_t band_row0;                 /* band mode: the band's first memory row */
    fx_work work;                       /* scratch of the draw path (fixel_work.h) */
} fx_context;

/* ---- context calls --------------------------------------------------------------- */
/* Sets the GL initial state: identity matrices, viewport 0,0,0,0 (set it before drawing),
 * depth range [0,1], LESS, depth writes on, smooth shading, CCW front faces, culling
 * back faces when enabled, all tests off, colour mask all on, clear colour 0, clear
 * depth 1, current colour white, no buffers attached; alpha and stencil functions
 * ALWAYS, stencil ops KEEP, stencil masks all ones, blend ONE ZERO ADD, logic op COPY. */
void fx_init(fx_context *ctx);

/* Returns the first error since the last call and clears it (GL's glGetError). */
fx_error fx_get_error(fx_context *ctx);

/* Attaches a buffer (copied; its memory stays the caller's) or detaches with NULL.
 * FX_COLOR_BACK / FX_COLOR_FRONT take colour formats, FX_DEPTH a depth format.  The
 * attached buffers must have the same size as the first colour buffer attached;
 * a mismatch is FX_INVALID_VALUE and changes nothing. */
void fx_attach(fx_context *ctx, fx_enum attachment, const fx_buffer *buffer);
void fx_draw_buffer(fx_context *ctx, fx_enum front_or_back);
/* Exchanges the front and back colour buffers. */
void fx_swap_buffers(fx_context *ctx);

void fx_enable(fx_context *ctx, fx_enum cap);
void fx_disable(fx_context *ctx, fx_enum cap);
void fx_viewport(fx_context *ctx, int32_t x, int32_t y, int32_t width, int32_t height);
void fx_depth_range(fx_context *ctx, fx_fixed near_val, fx_fixed far_val);   /* clamped to [0,1] */
void fx_scissor(fx_context *ctx, int32_t x, int32_t y, int32_t width, int32_t height);
void fx_clear_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a);
void fx_clear_depth(fx_context *ctx, fx_fixed depth);                        /* clamped to [0,1] */
/* Clears the masked buffers inside the scissor box (if enabled), honouring the colour
 * mask and the depth write mask, as glClear does. */
void fx_clear(fx_context *ctx, uint32_t mask);
void fx_depth_func(fx_context *ctx, fx_enum func);
void fx_depth_mask(fx_context *ctx, int write);
void fx_color_mask(fx_context *ctx, int r, int g, int b, int a);
void fx_shade_model(fx_context *ctx, fx_enum mode);
void fx_cull_face(fx_context *ctx, fx_enum face);
void fx_front_face(fx_context *ctx, fx_enum winding);
void fx_polygon_offset(fx_context *ctx, fx_fixed factor, fx_fixed units);

/* The bounding box, in memory coordinates (x right, row 0 = top row), of every colour
 * pixel that draws and clears may have written since the last fx_dirty_reset (or
 * fx_init); w == 0 when none.  It is conservative: whole triangle bounds inside the
 * clip rectangle.  A display port sends only this window. */
void fx_dirty_rect(const fx_context *ctx, fx_rect *out);
void fx_dirty_reset(fx_context *ctx);

/* Testing aid: with on != 0 every draw uses the general span function instead of the
 * specialised ones, which must give identical bytes. */
void fx_force_general_spans(fx_context *ctx, int on);

/* ---- per-fragment operations (GL order: scissor, alpha, stencil, depth, blend,
 * logic op, colour mask) ---------------------------------------------------------- */
/* Alpha test against an 8-bit reference, round(clamp(ref) * 255). */
void fx_alpha_func(fx_context *ctx, fx_enum func, fx_fixed ref);

/* The peel test (FX_CFG_DEPTH_TEXTURE): a second, read-only depth comparison for depth
 * peeling, the seed's "two Z-buffers" (docs/multipass.md).  FX_DEPTH_PEEL attaches a
 * caller buffer of the depth buffer's format and size; while FX_DEPTH_PEEL_TEST and
 * FX_DEPTH_TEST are enabled a fragment lives on only if its depth compares true by
 * fx_peel_func (default FX_GREATER: behind the layer already peeled) with the peel
 * buffer's value at its pixel.  It runs after the alpha test and before the stencil
 * test, and a failing fragment is discarded as the alpha test discards (the order of
 * GL's ARB_shadow form of the same test: a compared depth texture and the alpha test).
 * The peel buffer is never written by drawing.  A draw with the test enabled and a peel
 * buffer whose format is not the depth buffer's sets FX_INVALID_OPERATION and draws
 * nothing; with no peel buffer the test passes. */
void fx_peel_func(fx_context *ctx, fx_enum func);
/* Copies the depth buffer into the peel buffer inside the scissor box (recorded in band
 * mode, so each band copies its own rows); FX_INVALID_OPERATION without both buffers or
 * with different formats. */
void fx_peel_copy(fx_context *ctx);

/* Stencil.  With an N-plane buffer, ref is clamped to [0, 2^N - 1] and the masks act on
 * the low N bits, as GL defines for an N-bit stencil buffer.  The _separate forms take
 * FX_FRONT, FX_BACK or FX_FRONT_AND_BACK (GL 2.0 two-sided stencil); facing is the
 * triangle's, after the front-face winding. */
void fx_stencil_func(fx_context *ctx, fx_enum func, int32_t ref, uint32_t mask);
void fx_stencil_func_separate(fx_context *ctx, fx_enum face, fx_enum func, int32_t ref,
                              uint32_t mask);
void fx_stencil_op(fx_context *ctx, fx_enum sfail, fx_enum dpfail, fx_enum dppass);
void fx_stencil_op_separate(fx_context *ctx, fx_enum face, fx_enum sfail, fx_enum dpfail,
                            fx_enum dppass);
void fx_stencil_mask(fx_context *ctx, uint32_t mask);
void fx_stencil_mask_separate(fx_context *ctx, fx_enum face, uint32_t mask);
void fx_clear_stencil(fx_context *ctx, int32_t s);

/* Blending in 8-bit arithmetic: each channel is round((s * fs + d * fd) / 255) with
 * 8-bit factors, clamped (equations ADD, SUBTRACT, REVERSE_SUBTRACT), or min / max.
 * Formats without alpha read destination alpha as 1.  Factors: FX_ZERO,
 * FX_FACTOR_ONE, FX_SRC_COLOR ... FX_SRC_ALPHA_SATURATE (source only, as in GL 1.5). */
void fx_blend_func(fx_context *ctx, fx_enum src, fx_enum dst);
void fx_blend_func_separate(fx_context *ctx, fx_enum src_rgb, fx_enum dst_rgb,
                            fx_enum src_alpha, fx_enum dst_alpha);
void fx_blend_equation(fx_context *ctx, fx_enum mode);
void fx_blend_equation_separate(fx_context *ctx, fx_enum mode_rgb, fx_enum mode_alpha);
void fx_blend_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a);
/* Logic op on the 8-bit channels; while enabled it replaces blending (GL 1.5 4.1.10). */
void fx_logic_op(fx_context *ctx, fx_enum op);

/* ---- texturing and fog (GL 1.5 3.8-3.10, ARB_texture_env_combine, _dot3,
 * _crossbar) ------------------------------------------------------------------------ */
/* Binds a copy of *tex to the active unit (NULL unbinds).  The texels stay the caller's
 * and must outlive the draws.  An incomplete chain with a mipmap filter samples as GL:
 * the unit acts as if texturing were off for it. */
void fx_bind_texture(fx_context *ctx, const fx_texture *tex);
/* Filters and wraps of a texture (FX_NEAREST .. FX_LINEAR_MIPMAP_LINEAR; magnification
 * only FX_NEAREST or FX_LINEAR; FX_REPEAT, FX_CLAMP_TO_EDGE, FX_MIRRORED_REPEAT).
 * Rebind after changing a bound texture. */
fx_error fx_texture_filter(fx_texture *tex, fx_enum min_filter, fx_enum mag_filter);
fx_error fx_texture_wrap(fx_texture *tex, fx_enum wrap_s, fx_enum wrap_t);
/* Depth textures (FX_DEPTH16, FX_DEPTH24; ARB_depth_texture and ARB_shadow, GL 1.4
 * 3.8.4, 3.8.14).  mode FX_COMPARE_R_TO_TEXTURE compares each texel's depth D with the
 * fragment's r / q clamped to [0, 1] and rounded to the texture's bits, by func (FX_NEVER
 * .. FX_ALWAYS; GL's LEQUAL passes when r <= D): 1 where it passes, 0 where not;
 * FX_LINEAR filters the four results (percentage-closer filtering).  r / q is evaluated
 * per fragment, corrected for perspective, from the triangle's vertices.  FX_COMPARE_NONE
 * (the default) samples D itself, rounded to 8 bits.  Other formats:
 * FX_INVALID_OPERATION. */
fx_error fx_texture_compare(fx_texture *tex, fx_enum mode, fx_enum func);
/* glCopyTexSubImage2D of depth: the window rectangle x, y, width, height (inside the
 * buffer) of the attached depth buffer into `texels`, a level of a width x height
 * FX_DEPTH16 or FX_DEPTH24 texture (rows t = 0 first, i.e. window row y first), each
 * value converted to the texture's bits by round(d * (2^M - 1) / (2^N - 1)).  Not while
 * a band frame records (the depth buffer holds one band): FX_INVALID_OPERATION, as
 * without a depth buffer; another format FX_INVALID_ENUM; a rectangle outside the buffer
 * or texels NULL FX_INVALID_VALUE.  Nothing is written on error. */
void fx_copy_depth(fx_context *ctx, int32_t x, int32_t y, uint16_t width, uint16_t height,
                   fx_format format, void *texels);
/* DEPTH_TEXTURE_MODE: the result R (0..1) as FX_LUMINANCE (R, R, R, 1, the default),
 * FX_INTENSITY (R, R, R, R) or FX_ALPHA (0, 0, 0, R) for the texture environment.
 * INTENSITY enters the environment as an RGBA texel (R, R, R, R): the same for every
 * mode but BLEND, whose alpha is then Af * R rather than GL's intensity blend. */
fx_error fx_texture_depth_mode(fx_texture *tex, fx_enum mode);
/* glTexEnv on the active unit: FX_TEXTURE_ENV_MODE, FX_COMBINE_RGB, FX_COMBINE_ALPHA,
 * FX_SRCn_RGB / _ALPHA, FX_OPERANDn_RGB / _ALPHA take enums; FX_RGB_SCALE and
 * FX_ALPHA_SCALE take 1, 2 or 4 (as an integer). */
void fx_tex_env(fx_context *ctx, fx_enum pname, int32_t value);
void fx_tex_env_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a);
/* Texture coordinates of unit `unit`: size 1..4 components (s; s t; s t r; s t r q, the
 * missing ones t = r = 0, q = 1, as glTexCoordPointer) of FX_FIXED_TYPE or FX_SHORT
 * (times scale); NULL disables the array and the current coordinates apply. */
void fx_texcoord_array(fx_context *ctx, uint8_t unit, uint8_t size, fx_enum type,
                       int32_t stride, uint32_t count, fx_fixed scale, const void *pointer);
void fx_texcoord(fx_context *ctx, uint8_t unit, fx_fixed s, fx_fixed t, fx_fixed r, fx_fixed q);
/* Texture coordinate generation on the active unit: coord FX_TEXTURE_GEN_S .. _Q (enable
 * each with fx_enable), mode FX_OBJECT_LINEAR, FX_EYE_LINEAR or (s and t only, as GL)
 * FX_SPHERE_MAP, plane as GL (the eye plane is transformed by the inverse of the
 * current modelview).  FX_SPHERE_MAP reflects the eye direction about the eye normal
 * (fx_normal, GL 1.5 2.11.4); without FX_CFG_LIGHTING it is refused with
 * FX_INVALID_ENUM, as is SPHERE_MAP for r and q. */
void fx_texgen_mode(fx_context *ctx, fx_enum coord, fx_enum mode);
void fx_texgen_plane(fx_context *ctx, fx_enum coord, fx_enum mode, const fx_fixed plane[4]);
/* Fog, per fragment from the interpolated eye distance |z_eye|: FX_LINEAR, FX_EXP,
 * FX_EXP2, as glFog. */
void fx_fog_mode(fx_context *ctx, fx_enum mode);
void fx_fog_params(fx_context *ctx, fx_fixed density, fx_fixed start, fx_fixed end);
void fx_fog_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a);

/* ---- accumulation buffer (GL 1.5 4.2.4) ------------------------------------------
 * 16 bits signed per channel, 1.0 == 32767, as Mesa stores it.  Inside the scissor box:
 *   FX_ACCUM_OP  A += trunc(C * value * 32767)      FX_LOAD  A = trunc(C * value * 32767)
 *   FX_ADD       A = trunc(A + value * 32767)       FX_MULT  A = trunc(A * value)
 *   FX_RETURN    C = round(clamp(A * value / 32767, 0, 1) * 255), under the colour mask
 * with C the 8-bit colour / 255 (formats without alpha read 1).  By default a result
 * beyond 16 bits wraps, exactly as Mesa's does (LOAD 0.9 of white then ADD 0.5 gives a
 * negative red, which RETURN clamps to 0); fx_accum_saturate(ctx, 1) clamps instead. */
void fx_accum(fx_context *ctx, fx_enum op, fx_fixed value);
void fx_clear_accum(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a);
void fx_accum_saturate(fx_context *ctx, int on);

/* ---- band rendering --------------------------------------------------------------
 * A frame of width x frame_height drawn into buffers of only band_rows rows: between
 * fx_frame_begin and fx_frame_end, clears, draws and accumulation operations are set up
 * (vertex stage, clipping) once and recorded with the state they use into the caller's
 * arena; fx_frame_end replays them once per band of band_rows rows (top band first) into
 * the attached buffers, whose rows are the band's, and hands each finished band to
 * `band_done` (e.g. to send it to a panel while the next one renders).  The result is
 * bit-identical to drawing the whole frame at once.  The attached buffers must be the
 * frame's width and at least band_rows high.
 * Arena overflow: the call that does not fit sets FX_OUT_OF_MEMORY, nothing more is
 * recorded, and fx_frame_end draws nothing and returns FX_OUT_OF_MEMORY.  A callback
 * returning nonzero stops the frame: fx_frame_end returns FX_BAND_ABORTED. */
typedef int (*fx_band_fn)(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows);

fx_error fx_frame_begin(fx_context *ctx, void *arena, uint32_t arena_bytes,
                        uint16_t frame_height, uint16_t band_rows);
fx_error fx_frame_end(fx_context *ctx, fx_band_fn band_done, void *user);

/* Memory a band-mode frame needs, in bytes (docs/bands.md). */
typedef struct fx_memory_plan {
    uint32_t color, depth, stencil, accum;  /* band buffers */
    uint32_t context;                       /* sizeof(fx_context) */
    uint32_t arena;                         /* for the counts given */
    uint32_t total;
} fx_memory_plan;

/* Fills *plan for a width x band_rows band (depth 0, 16 or 24 bits; 0..8 stencil planes;
 * accum 0 or 1) and an arena for `flat` flat-shaded, `smooth` smooth-shaded and
 * `textured` textured or fogged triangles (after clipping; count each point and line
 * as a textured triangle: its record is no larger), `states` state changes and `ops`
 * clears and accumulation operations.  FX_INVALID_VALUE for sizes out of range. */
fx_error fx_band_memory(fx_memory_plan *plan, fx_format color, uint16_t width, uint16_t band_rows,
                        uint8_t depth_bits, uint8_t stencil_planes, uint8_t accum,
                        uint32_t flat, uint32_t smooth, uint32_t textured, uint32_t states,
                        uint32_t ops);

/* ---- matrices -------------------------------------------------------------------- */
void fx_matrix_mode(fx_context *ctx, fx_enum mode);
/* Selects the unit that FX_TEXTURE matrices, texture enables, binding, environment and
 * texgen calls act on (0 or 1). */
void fx_active_texture(fx_context *ctx, uint8_t unit);
void fx_load_identity(fx_context *ctx);
void fx_load_matrix(fx_context *ctx, const fx_fixed m[16]);   /* column-major */
void fx_mult_matrix(fx_context *ctx, const fx_fixed m[16]);
void fx_push_matrix(fx_context *ctx);
void fx_pop_matrix(fx_context *ctx);
void fx_translate(fx_context *ctx, fx_fixed x, fx_fixed y, fx_fixed z);
void fx_scale(fx_context *ctx, fx_fixed x, fx_fixed y, fx_fixed z);
/* Rotation by `degrees` about (x, y, z), which need not be unit length (GL's glRotate).
 * Sine and cosine come from a quarter-wave table with linear interpolation, accurate
 * to 2^-16. */
void fx_rotate(fx_context *ctx, fx_fixed degrees, fx_fixed x, fx_fixed y, fx_fixed z);
void fx_frustum(fx_context *ctx, fx_fixed left, fx_fixed right, fx_fixed bottom, fx_fixed top,
                fx_fixed near_val, fx_fixed far_val);
void fx_ortho(fx_context *ctx, fx_fixed left, fx_fixed right, fx_fixed bottom, fx_fixed top,
              fx_fixed near_val, fx_fixed far_val);
/* Copies the top of the current stack out (for tests and tools). */
void fx_get_matrix(fx_context *ctx, fx_enum mode, fx_fixed out[16]);

/* User clip plane FX_CLIP_PLANE0 + k: points with (a, b, c, d) . p_eye >= 0 are kept;
 * the equation is given in object coordinates and moved to eye space by the inverse of
 * the current modelview, as glClipPlane does (modelview entries up to 64 in magnitude;
 * otherwise FX_INVALID_OPERATION).  Enable each with fx_enable. */
void fx_clip_plane(fx_context *ctx, fx_enum plane, const fx_fixed equation[4]);

/* ---- geometry -------------------------------------------------------------------- */
/* Vertex positions: `size` 2, 3 or 4 components of `type` FX_FIXED_TYPE or FX_SHORT
 * (value = short * scale, so integer meshes can stay in flash), `count` elements
 * readable at `pointer`, `stride` bytes apart (0 = packed).  NULL disables the array. */
void fx_vertex_array(fx_context *ctx, uint8_t size, fx_enum type, int32_t stride,
                     uint32_t count, fx_fixed scale, const void *pointer);
/* Vertex colours: 4 components of FX_UNSIGNED_BYTE or FX_FIXED_TYPE.  NULL disables
 * the array and the current colour is used. */
void fx_color_array(fx_context *ctx, uint8_t size, fx_enum type, int32_t stride,
                    uint32_t count, const void *pointer);
void fx_color(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a);

/* Draws `count` vertices from `first` as FX_TRIANGLES, FX_TRIANGLE_STRIP, FX_TRIANGLE_FAN,
 * or (FX_CFG_LINES) FX_POINTS, FX_LINES, FX_LINE_STRIP, FX_LINE_LOOP.
 *
 * Points and lines (GL 1.5 3.3, 3.4; not antialiased), through the same fragment stages
 * as triangles (one run per row of a point, per pixel of a line):
 * - A point is a square of fx_point_size pixels; its pixels are those whose centres lie
 *   in the square centred on the window position (rounded to 1/256): an odd size centres
 *   it on the pixel holding the position, an even one on the nearest pixel corner.
 *   Every fragment takes the vertex's colour, depth, texture coordinates and fog.  A
 *   point whose vertex lies outside the view volume or an enabled user plane is dropped.
 * - A line is clipped against the same planes as a triangle.  Width 1 follows GL's
 *   diamond-exit rule: in each column (x-major; rows for y-major) whose centre lies in
 *   [a, b) along the major axis, the pixel whose centre is nearest the line (ties to
 *   the lower or left one), plus the first pixel when a lies inside its diamond beyond
 *   the centre, minus the last when b lies inside its diamond; so strips draw shared
 *   vertices once.  A wide line of width w fills, in each of those columns, the w
 *   pixels whose centres lie within w / 2 of the line along the minor axis.
 * - Attributes are interpolated by the column centre's place between a and b along the
 *   major axis (every pixel of a wide line's column alike, as llvmpipe), perspective-
 *   correct (depth linear); flat colour from each segment's second vertex; a textured
 *   line takes one level of detail per segment (texels per pixel along it).
 * - FX_LINE_STIPPLE: a fragment of width-1 column k (counted from each FX_LINES
 *   segment's start, and on through a strip or loop) is drawn when bit
 *   (k / factor) mod 16 of the pattern is set; a wide line's column shares its bit. */
void fx_draw_arrays(fx_context *ctx, fx_enum mode, uint32_t first, uint32_t count);
/* The same through `count` indices of FX_UNSIGNED_BYTE or FX_UNSIGNED_SHORT.  An index
 * at or past an array's count is FX_INVALID_VALUE and nothing is drawn. */
void fx_draw_elements(fx_context *ctx, fx_enum mode, uint32_t count, fx_enum type,
                      const void *indices);

/* Point size and line width in pixels (S15.16 > 0, else FX_INVALID_VALUE), rounded to a
 * whole pixel (at least 1) and held to FX_MAX_POINT_SIZE / FX_MAX_LINE_WIDTH as GL
 * clamps to its range; default 1. */
void fx_point_size(fx_context *ctx, fx_fixed size);
void fx_line_width(fx_context *ctx, fx_fixed width);
/* glLineStipple: factor held to 1..256, the 16-bit pattern read from bit 0 on; default
 * 1, 0xFFFF.  Applies while FX_LINE_STIPPLE is enabled. */
void fx_line_stipple(fx_context *ctx, int32_t factor, uint16_t pattern);

/* ---- attribute groups (glPushAttrib, glPopAttrib) -------------------------------
 * The state of each group (GL 1.5 table 6.x's attribute column), saved into caller
 * memory and restored from it: the group bits are GL's GL_*_BIT values, and
 * FX_COLOR_BUFFER_BIT, FX_DEPTH_BUFFER_BIT, FX_STENCIL_BUFFER_BIT, FX_ACCUM_BUFFER_BIT
 * (above) are groups too.  What fixel keeps of each: CURRENT the current colour,
 * texture coordinates and normal; POINT the point size; LINE width, stipple and its
 * enable; POLYGON culling, front face, polygon offset and their enables; LIGHTING shade
 * model, lights, materials, light model, COLOR_MATERIAL and the lighting enables; FOG
 * the fog state and enable; DEPTH_BUFFER function, mask, clear value and test enable;
 * ACCUM_BUFFER the clear value; STENCIL_BUFFER both faces' state, clear value and
 * enable; VIEWPORT viewport and depth range; TRANSFORM matrix mode, user clip planes
 * and their enables, NORMALIZE, RESCALE_NORMAL; ENABLE every enable; COLOR_BUFFER
 * alpha test, blending, logic op, colour mask, clear colour, draw buffer and their
 * enables; TEXTURE every unit's texture, environment, texgen and enables, and the
 * active unit; SCISSOR the box and its enable.  Matrices, buffers and arrays are in
 * no group. */
#define FX_CURRENT_BIT 0x00001u
#define FX_POINT_BIT 0x00002u
#define FX_LINE_BIT 0x00004u
#define FX_POLYGON_BIT 0x00008u
#define FX_LIGHTING_BIT 0x00040u
#define FX_FOG_BIT 0x00080u
#define FX_VIEWPORT_BIT 0x00800u
#define FX_TRANSFORM_BIT 0x01000u
#define FX_ENABLE_BIT 0x02000u
#define FX_TEXTURE_BIT 0x40000u
#define FX_SCISSOR_BIT 0x80000u

/* The saved state: plain data, private like fx_context's (pass fx_restore_state only
 * what fx_save_state wrote, from a context of the same build). */
typedef struct fx_saved_state {
    fx_state state;
    fx_lighting lighting;
    fx_texgen texgen[FX_TEXTURE_UNITS];
    fx_fixed clip_plane[FX_USER_CLIP_PLANES][4];
    fx_fixed current_texcoord[FX_TEXTURE_UNITS][4];
    uint8_t current_rgba[4];
    uint8_t clip_enables, active_texture, matrix_mode;
} fx_saved_state;

/* Copies every group's state into *out (NULL: FX_INVALID_VALUE; FX_CFG_ATTRIB). */
void fx_save_state(fx_context *ctx, fx_saved_state *out);
/* Restores the groups of `groups` from *saved, the others untouched (NULL:
 * FX_INVALID_VALUE).  A bit that names no group is ignored, as glPopAttrib ignores
 * groups fixel has no state for. */
void fx_restore_state(fx_context *ctx, const fx_saved_state *saved, uint32_t groups);

/* Sorts `triangles` triangles of an FX_UNSIGNED_SHORT index list (3 per triangle) back
 * to front for transparency: by the eye-space depth of their centroids under the
 * current modelview and vertex array, farthest first, ties kept in order (stable).  In
 * place, no allocation: `keys` is caller scratch of `triangles` entries.  Binary
 * insertion: O(n log n) comparisons, O(n^2) moves, fine for a few hundred transparent
 * triangles.  An index past the vertex array is FX_INVALID_VALUE; nothing moves. */
void fx_depth_sort(fx_context *ctx, uint16_t *indices, uint32_t triangles, int32_t *keys);

/* ---- lighting (GL 1.5 2.14, FX_CFG_LIGHTING) -------------------------------------
 * Per-vertex lighting of triangles drawn from the arrays (fx_draw_arrays,
 * fx_draw_elements; window vertices are not lit), in fixed point: while FX_LIGHTING is
 * enabled each vertex colour is GL's
 *   e + a * a_model + sum over enabled lights of
 *       att * spot * (a * a_l + max(n.L, 0) d * d_l + [n.L > 0] max(n.h, 0)^s sp * sp_l)
 * clamped to [0, 1], with alpha the material's diffuse alpha.  n is the eye normal: the
 * current normal or the normal array's, times the normal matrix (the inverse transpose
 * of the modelview's upper 3x3 at the draw), times RESCALE_NORMAL's factor or made unit
 * by NORMALIZE when enabled; L the unit vector to the light (or its direction when the
 * position's w is 0); h the unit half vector of L and the eye direction ((0, 0, 1), or
 * the unit vector to the eye with the local viewer); att = 1 / (k0 + k1 d + k2 d^2) for
 * positional lights at distance d, else 1; spot = max(-L.s, 0)^exponent inside the
 * cone, 0 outside, 1 with cutoff 180.  With two-sided lighting a triangle facing back
 * (after fx_front_face) takes the back material and -n.  Precision and the ranges that
 * saturate (high shininess, far lights, normals of scaled models): docs/lighting.md.
 * Colours are S15.16 and may be negative or above 1 (GL does not clamp them). */

/* glLight: light FX_LIGHT0 + i.  FX_AMBIENT, FX_DIFFUSE, FX_SPECULAR: 4 values;
 * FX_POSITION: 4 values (x, y, z, w), moved to eye space by the current modelview;
 * FX_SPOT_DIRECTION: 3 values, moved by the modelview's upper 3x3; FX_SPOT_EXPONENT
 * (0..128), FX_SPOT_CUTOFF (0..90 or 180 degrees), FX_CONSTANT_ATTENUATION,
 * FX_LINEAR_ATTENUATION, FX_QUADRATIC_ATTENUATION (>= 0): 1 value.  Another light or
 * parameter is FX_INVALID_ENUM, a value out of range or NULL params FX_INVALID_VALUE.
 * Defaults as GL: light 0 diffuse and specular (1, 1, 1, 1), the others (0, 0, 0, 1);
 * ambient (0, 0, 0, 1); position (0, 0, 1, 0); spot direction (0, 0, -1), exponent 0,
 * cutoff 180; attenuation (1, 0, 0). */
void fx_light(fx_context *ctx, fx_enum light, fx_enum pname, const fx_fixed *params);
/* The values fx_light set (positions and directions in eye space), as glGetLight. */
void fx_get_light(fx_context *ctx, fx_enum light, fx_enum pname, fx_fixed *params);
/* glMaterial: face FX_FRONT, FX_BACK or FX_FRONT_AND_BACK; FX_AMBIENT, FX_DIFFUSE,
 * FX_SPECULAR, FX_EMISSION, FX_AMBIENT_AND_DIFFUSE: 4 values; FX_SHININESS: 1 value in
 * 0..128.  Defaults: ambient (0.2, 0.2, 0.2, 1), diffuse (0.8, 0.8, 0.8, 1), specular
 * and emission (0, 0, 0, 1), shininess 0. */
void fx_material(fx_context *ctx, fx_enum face, fx_enum pname, const fx_fixed *params);
/* One face's values (FX_FRONT or FX_BACK), as glGetMaterial. */
void fx_get_material(fx_context *ctx, fx_enum face, fx_enum pname, fx_fixed *params);
/* glLightModel: FX_LIGHT_MODEL_AMBIENT 4 values (default (0.2, 0.2, 0.2, 1));
 * FX_LIGHT_MODEL_TWO_SIDE and FX_LIGHT_MODEL_LOCAL_VIEWER 1 value, on when nonzero
 * (default off). */
void fx_light_model(fx_context *ctx, fx_enum pname, const fx_fixed *params);
/* glColorMaterial: while FX_COLOR_MATERIAL is enabled the vertex colour (the colour
 * array's or fx_color's) stands for the material's `mode` (FX_AMBIENT, FX_DIFFUSE,
 * FX_SPECULAR, FX_EMISSION or FX_AMBIENT_AND_DIFFUSE, the default) of `face`
 * (FX_FRONT, FX_BACK, FX_FRONT_AND_BACK, the default). */
void fx_color_material(fx_context *ctx, fx_enum face, fx_enum mode);
/* The current normal (default (0, 0, 1)), used where no normal array is enabled. */
void fx_normal(fx_context *ctx, fx_fixed nx, fx_fixed ny, fx_fixed nz);
/* Normals: 3 components of FX_FIXED_TYPE, FX_SHORT or FX_BYTE (the integer types
 * multiplied by scale), `count` elements `stride` bytes apart (0 = packed).  NULL
 * disables the array. */
void fx_normal_array(fx_context *ctx, fx_enum type, int32_t stride, uint32_t count,
                     fx_fixed scale, const void *pointer);

/* Pre-transformed vertices: window x, y in pixels, z in [0, 1], all S15.16; w > 0 is the
 * clip w the attributes are interpolated against (FX_ONE for plain 2D work). */
typedef struct fx_window_vertex {
    fx_fixed x, y, z, w;
    uint8_t rgba[4];
    fx_fixed tex[FX_TEXTURE_UNITS][4];  /* s, t, r, q per unit (q = FX_ONE for 2D) */
    fx_fixed fog;                       /* fog coordinate (eye distance) */
} fx_window_vertex;

/* Draws window-coordinate vertices in any mode of fx_draw_arrays: no transform and no
 * clipping (points are not dropped either), but culling, polygon offset and every
 * fragment operation apply.  |x|, |y| beyond FX_MAX_WINDOW_COORD, z
 * outside [0, 1] or w <= 0 is FX_INVALID_VALUE and the call draws nothing. */
void fx_draw_window(fx_context *ctx, fx_enum mode, const fx_window_vertex *vertices,
                    uint32_t count);

#ifdef __cplusplus
}
#endif

#endif /* FIXEL_H */
