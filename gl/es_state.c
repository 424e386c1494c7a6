/* libfixel-gl: the context, errors, capabilities, fragment state, glGet (integer only;
 * docs/gl.md). */
#include <string.h>
#include "fxgl_internal.h"

fxgl_context *fxgl_current_context;

#define FIXED_MAX_CHANNEL FX_ONE
#define POOL_ALIGN 8u

void fxgl_error(fxgl_context *gl, GLenum error)
{
    if (gl->error == GL_NO_ERROR)
        gl->error = error;
}

void *fxgl_pool_alloc(fxgl_context *gl, uint32_t bytes)
{
    uint32_t rounded = (bytes + POOL_ALIGN - 1u) & ~(POOL_ALIGN - 1u);
    void *block;
    /* a list being compiled owns the top of the pool until glEndList (es_list.c) */
    if (gl->compiling || rounded < bytes || rounded > gl->pool_bytes - gl->pool_used)
        return NULL;
    block = gl->pool + gl->pool_used;
    gl->pool_used += rounded;
    return block;
}

void fxgl_pool_release(fxgl_context *gl, const void *block, uint32_t bytes)
{
    uint32_t rounded = (bytes + POOL_ALIGN - 1u) & ~(POOL_ALIGN - 1u);
    if (block && (const uint8_t *)block + rounded == gl->pool + gl->pool_used)
        gl->pool_used -= rounded;
}

static void set_gl_defaults(fxgl_context *gl)
{
    int u;
    gl->depth_func = GL_LESS;
    gl->shade_model = GL_SMOOTH;
    gl->cull_mode = GL_BACK;
    gl->front_face = GL_CCW;
    gl->matrix_mode = GL_MODELVIEW;
    gl->blend_src_rgb = gl->blend_src_a = GL_ONE;
    gl->blend_dst_rgb = gl->blend_dst_a = GL_ZERO;
    gl->blend_eq_rgb = gl->blend_eq_a = GL_FUNC_ADD;
    gl->alpha_func = GL_ALWAYS;
    gl->logic_op = GL_COPY;
    gl->depth_mask = 1;
    memset(gl->color_mask, 1, sizeof gl->color_mask);
    gl->clear_depth = FX_ONE;
    gl->depth_range[1] = FX_ONE;
    gl->fog_mode = GL_EXP;
    gl->fog_density = FX_ONE;
    gl->fog_end = FX_ONE;
    gl->unpack_alignment = gl->pack_alignment = 4;
    gl->enabled = 1u << FXGL_CAP_DITHER;
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        gl->env_mode[u] = GL_MODULATE;
        gl->texcoord[u][3] = FX_ONE;
    }
    fxgl_env_defaults(gl);
    gl->color[0] = gl->color[1] = gl->color[2] = gl->color[3] = FX_ONE;
    gl->normal[2] = FX_ONE;
    gl->raster[3] = FX_ONE;
    gl->raster_valid = 1;
    gl->zoom[0] = gl->zoom[1] = FX_ONE;
    gl->point_size = gl->line_width = FX_ONE;
    gl->stipple_repeat = 1;
    gl->stipple_pattern = 0xFFFFu;
}

void fxgl_init(fxgl_context *gl, void *pool, uint32_t pool_bytes)
{
    int i;
    memset(gl, 0, sizeof *gl);
    fx_init(&gl->fx);
    gl->pool = (uint8_t *)pool;
    gl->pool_bytes = pool ? pool_bytes : 0;
    set_gl_defaults(gl);
    for (i = 0; i < FXGL_CFG_TEXTURES; i++) {
        fxgl_texture_object *t = &gl->textures[i];
        t->min_filter = FX_NEAREST_MIPMAP_LINEAR;
        t->mag_filter = FX_LINEAR;
        t->wrap_s = t->wrap_t = FX_REPEAT;
    }
    gl->textures[0].used = 1;
    gl->next_texture_name = 1;
    gl->next_list_name = 1;
    gl->prim = FXGL_NO_PRIM;
}

static uint8_t bits_of(fx_format format, int channel)
{
    switch (format) {
    case FX_RGB565: case FX_RGB565_BE: return (uint8_t)(channel == 3 ? 0 : channel == 1 ? 6 : 5);
    case FX_RGBA8888: return 8;
    case FX_XRGB8888: return (uint8_t)(channel == 3 ? 0 : 8);
    default: return 0;
    }
}

void fxgl_attach(fxgl_context *gl, const fx_buffer *color, const fx_buffer *depth,
                 const fx_buffer *stencil, const fx_buffer *accum)
{
    int first = gl->width == 0, c;
    if (!color) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    fx_attach(&gl->fx, FX_COLOR_BACK, color);
    fx_attach(&gl->fx, FX_DEPTH, depth);
    fx_attach(&gl->fx, FX_STENCIL, stencil);
    fx_attach(&gl->fx, FX_ACCUM, accum);
    gl->color_buffer = *color;
    memset(&gl->depth_buffer, 0, sizeof gl->depth_buffer);
    memset(&gl->stencil_buffer, 0, sizeof gl->stencil_buffer);
    if (depth)
        gl->depth_buffer = *depth;
    if (stencil)
        gl->stencil_buffer = *stencil;
    gl->width = color->width;
    gl->height = color->height;
    for (c = 0; c < 4; c++)
        gl->color_bits[c] = bits_of(color->format, c);
    gl->depth_bits = (uint8_t)(!depth ? 0 : depth->format == FX_DEPTH24 ? 24 : 16);
    gl->stencil_bits = (uint8_t)(stencil ? stencil->format - FX_STENCIL1 + 1 : 0);
    gl->accum_bits = (uint8_t)(accum ? 16 : 0);
    if (first) {
        gl->viewport[2] = gl->scissor[2] = color->width;
        gl->viewport[3] = gl->scissor[3] = color->height;
        fx_viewport(&gl->fx, 0, 0, color->width, color->height);
        fx_scissor(&gl->fx, 0, 0, color->width, color->height);
    }
}

void fxgl_make_current(fxgl_context *gl)
{
    fxgl_current_context = gl;
}

fxgl_context *fxgl_current(void)
{
    return fxgl_current_context;
}

static GLenum gl_error_of(fx_error e)
{
    switch (e) {
    case FX_NO_ERROR: return GL_NO_ERROR;
    case FX_INVALID_ENUM: return GL_INVALID_ENUM;
    case FX_INVALID_VALUE: return GL_INVALID_VALUE;
    case FX_STACK_OVERFLOW: return GL_STACK_OVERFLOW;
    case FX_STACK_UNDERFLOW: return GL_STACK_UNDERFLOW;
    case FX_OUT_OF_MEMORY: return GL_OUT_OF_MEMORY;
    default: return GL_INVALID_OPERATION;
    }
}

void fxgl_hold_core_error(fxgl_context *gl)
{
    fx_error e = fx_get_error(&gl->fx);
    if (e != FX_NO_ERROR)
        fxgl_error(gl, gl_error_of(e));
}

int fxgl_core_accepted(fxgl_context *gl)
{
    fx_error e = fx_get_error(&gl->fx);
    if (e == FX_NO_ERROR)
        return 1;
    fxgl_error(gl, gl_error_of(e));
    return 0;
}

GLenum glGetError(void)
{
    GLenum e;
    fxgl_context *gl = fxgl_current_context;
    if (!gl)
        return GL_NO_ERROR;
    e = gl->error;
    gl->error = GL_NO_ERROR;
    if (e == GL_NO_ERROR)
        e = gl_error_of(fx_get_error(&gl->fx));
    return e;
}

/* ---- enum maps ---------------------------------------------------------------- */
fx_enum fxgl_map_func(GLenum func)
{
    return func >= GL_NEVER && func <= GL_ALWAYS ? (fx_enum)(FX_NEVER + (func - GL_NEVER)) : (fx_enum)0;
}

fx_enum fxgl_map_stencil_op(GLenum op)
{
    switch (op) {
    case GL_KEEP: return FX_KEEP;
    case GL_ZERO: return FX_ZERO;
    case GL_REPLACE: return FX_REPLACE;
    case GL_INCR: return FX_INCR;
    case GL_DECR: return FX_DECR;
    case GL_INVERT: return FX_INVERT;
    case GL_INCR_WRAP: return FX_INCR_WRAP;
    case GL_DECR_WRAP: return FX_DECR_WRAP;
    default: return (fx_enum)0;
    }
}

fx_enum fxgl_map_blend_factor(GLenum factor)
{
    switch (factor) {
    case GL_ZERO: return FX_ZERO;
    case GL_ONE: return FX_FACTOR_ONE;
    case GL_SRC_COLOR: return FX_SRC_COLOR;
    case GL_ONE_MINUS_SRC_COLOR: return FX_ONE_MINUS_SRC_COLOR;
    case GL_DST_COLOR: return FX_DST_COLOR;
    case GL_ONE_MINUS_DST_COLOR: return FX_ONE_MINUS_DST_COLOR;
    case GL_SRC_ALPHA: return FX_SRC_ALPHA;
    case GL_ONE_MINUS_SRC_ALPHA: return FX_ONE_MINUS_SRC_ALPHA;
    case GL_DST_ALPHA: return FX_DST_ALPHA;
    case GL_ONE_MINUS_DST_ALPHA: return FX_ONE_MINUS_DST_ALPHA;
    case GL_CONSTANT_COLOR: return FX_CONSTANT_COLOR;
    case GL_ONE_MINUS_CONSTANT_COLOR: return FX_ONE_MINUS_CONSTANT_COLOR;
    case GL_CONSTANT_ALPHA: return FX_CONSTANT_ALPHA;
    case GL_ONE_MINUS_CONSTANT_ALPHA: return FX_ONE_MINUS_CONSTANT_ALPHA;
    case GL_SRC_ALPHA_SATURATE: return FX_SRC_ALPHA_SATURATE;
    default: return (fx_enum)0;
    }
}

fx_enum fxgl_map_blend_equation(GLenum mode)
{
    switch (mode) {
    case GL_FUNC_ADD: return FX_FUNC_ADD;
    case GL_FUNC_SUBTRACT: return FX_FUNC_SUBTRACT;
    case GL_FUNC_REVERSE_SUBTRACT: return FX_FUNC_REVERSE_SUBTRACT;
    case GL_MIN: return FX_MIN;
    case GL_MAX: return FX_MAX;
    default: return (fx_enum)0;
    }
}

fx_enum fxgl_map_face(GLenum face)
{
    switch (face) {
    case GL_FRONT: return FX_FRONT;
    case GL_BACK: return FX_BACK;
    case GL_FRONT_AND_BACK: return FX_FRONT_AND_BACK;
    default: return (fx_enum)0;
    }
}

/* ---- capabilities -------------------------------------------------------------- */
typedef struct cap_entry {
    uint16_t gl;
    uint16_t fx;
    uint8_t bit;
} cap_entry;

static const cap_entry cap_table[] = {
    { GL_DEPTH_TEST, FX_DEPTH_TEST, FXGL_CAP_DEPTH_TEST },
    { GL_SCISSOR_TEST, FX_SCISSOR_TEST, FXGL_CAP_SCISSOR_TEST },
    { GL_CULL_FACE, FX_CULL_FACE, FXGL_CAP_CULL_FACE },
    { GL_POLYGON_OFFSET_FILL, FX_POLYGON_OFFSET_FILL, FXGL_CAP_POLYGON_OFFSET },
    { GL_ALPHA_TEST, FX_ALPHA_TEST, FXGL_CAP_ALPHA_TEST },
    { GL_STENCIL_TEST, FX_STENCIL_TEST, FXGL_CAP_STENCIL_TEST },
    { GL_BLEND, FX_BLEND, FXGL_CAP_BLEND },
    { GL_COLOR_LOGIC_OP, FX_COLOR_LOGIC_OP, FXGL_CAP_LOGIC_OP },
    { GL_CLIP_PLANE0, FX_CLIP_PLANE0, FXGL_CAP_CLIP0 },
    { GL_CLIP_PLANE1, FX_CLIP_PLANE1, FXGL_CAP_CLIP1 },
    { GL_FOG, FX_FOG, FXGL_CAP_FOG },
    { GL_LIGHTING, FX_LIGHTING, FXGL_CAP_LIGHTING },
    { GL_COLOR_MATERIAL, FX_COLOR_MATERIAL, FXGL_CAP_COLOR_MATERIAL },
    { GL_NORMALIZE, FX_NORMALIZE, FXGL_CAP_NORMALIZE },
    { GL_RESCALE_NORMAL, FX_RESCALE_NORMAL, FXGL_CAP_RESCALE_NORMAL },
    { GL_DITHER, 0, FXGL_CAP_DITHER },   /* accepted: OSMesa does not dither either */
#if FX_CFG_LINES
    { GL_LINE_STIPPLE, FX_LINE_STIPPLE, FXGL_CAP_LINE_STIPPLE },
#endif
};

static const cap_entry *find_cap(GLenum cap)
{
    size_t i;
    static const cap_entry lights[8] = {
        { GL_LIGHT0, FX_LIGHT0, FXGL_CAP_LIGHT0 }, { GL_LIGHT1, FX_LIGHT1, FXGL_CAP_LIGHT0 + 1 },
        { GL_LIGHT2, FX_LIGHT2, FXGL_CAP_LIGHT0 + 2 }, { GL_LIGHT3, FX_LIGHT3, FXGL_CAP_LIGHT0 + 3 },
        { GL_LIGHT4, FX_LIGHT4, FXGL_CAP_LIGHT0 + 4 }, { GL_LIGHT5, FX_LIGHT5, FXGL_CAP_LIGHT0 + 5 },
        { GL_LIGHT6, FX_LIGHT6, FXGL_CAP_LIGHT0 + 6 }, { GL_LIGHT7, FX_LIGHT7, FXGL_CAP_LIGHT0 + 7 },
    };
    if (cap >= GL_LIGHT0 && cap <= GL_LIGHT7)
        return &lights[cap - GL_LIGHT0];
    for (i = 0; i < sizeof cap_table / sizeof cap_table[0]; i++)
        if (cap_table[i].gl == cap)
            return &cap_table[i];
    return NULL;
}

/* Per-unit capabilities of the active unit: 1 TEXTURE_2D, 2 + k TEXTURE_GEN_k. */
static int unit_cap(GLenum cap)
{
    if (cap == GL_TEXTURE_2D)
        return 1;
    if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q)
        return 2 + (int)(cap - GL_TEXTURE_GEN_S);
    return 0;
}

static void set_cap(fxgl_context *gl, GLenum cap, int on)
{
    const cap_entry *e;
    int u = unit_cap(cap);
    if (fxgl_record(gl, on ? FXGL_OP_ENABLE : FXGL_OP_DISABLE, 1, (const int32_t *)&cap))
        return;
    if (u) {
        uint8_t unit = gl->active_texture;
        fx_enum fxcap = u == 1 ? FX_TEXTURE_2D : (fx_enum)(FX_TEXTURE_GEN_S + (u - 2));
        if (u == 1)
            gl->tex2d_enabled[unit] = (uint8_t)on;
        else if (on)
            gl->texgen_enabled[unit] |= (uint8_t)(1u << (u - 2));
        else
            gl->texgen_enabled[unit] &= (uint8_t)~(1u << (u - 2));
        if (on)
            fx_enable(&gl->fx, fxcap);
        else
            fx_disable(&gl->fx, fxcap);
        return;
    }
    e = find_cap(cap);
    if (!e) {
        /* GL 1.3 capabilities fixel has no rasterisation for (docs/gl.md) */
        if (cap == GL_POLYGON_STIPPLE || cap == GL_TEXTURE_1D || cap == GL_POLYGON_SMOOTH ||
            cap == GL_POINT_SMOOTH || cap == GL_LINE_SMOOTH ||
            (cap >= GL_CLIP_PLANE2 && cap <= GL_CLIP_PLANE5))
            fxgl_error(gl, on ? GL_INVALID_OPERATION : GL_NO_ERROR);
        else
            fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (e->fx) {
        if (on)
            fx_enable(&gl->fx, (fx_enum)e->fx);
        else
            fx_disable(&gl->fx, (fx_enum)e->fx);
    }
    if (on)
        gl->enabled |= 1u << e->bit;
    else
        gl->enabled &= ~(1u << e->bit);
}

void glEnable(GLenum cap)
{
    FXGL_CTX(gl);
    set_cap(gl, cap, 1);
}

void glDisable(GLenum cap)
{
    FXGL_CTX(gl);
    set_cap(gl, cap, 0);
}

static fxgl_array *client_array(fxgl_context *gl, GLenum array)
{
    switch (array) {
    case GL_VERTEX_ARRAY: return &gl->vertex_array;
    case GL_COLOR_ARRAY: return &gl->color_array;
    case GL_NORMAL_ARRAY: return &gl->normal_array;
    case GL_TEXTURE_COORD_ARRAY: return &gl->texcoord_array[gl->client_texture];
    default: return NULL;
    }
}

GLboolean glIsEnabled(GLenum cap)
{
    const cap_entry *e;
    const fxgl_array *a;
    int u;
    fxgl_context *gl = fxgl_current_context;
    if (!gl)
        return GL_FALSE;
    u = unit_cap(cap);
    if (u == 1)
        return gl->tex2d_enabled[gl->active_texture];
    if (u)
        return (GLboolean)((gl->texgen_enabled[gl->active_texture] >> (u - 2)) & 1u);
    a = client_array(gl, cap);
    if (a)
        return a->enabled;
    e = find_cap(cap);
    if (!e) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return (GLboolean)((gl->enabled >> e->bit) & 1u);
}

void glEnableClientState(GLenum array)
{
    fxgl_array *a;
    FXGL_CTX(gl);
    a = client_array(gl, array);
    if (a)
        a->enabled = 1;
    else
        fxgl_error(gl, GL_INVALID_ENUM);
}

void glDisableClientState(GLenum array)
{
    fxgl_array *a;
    FXGL_CTX(gl);
    a = client_array(gl, array);
    if (a)
        a->enabled = 0;
    else
        fxgl_error(gl, GL_INVALID_ENUM);
}

/* ---- framebuffer state --------------------------------------------------------- */
void glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    int32_t a[4];
    FXGL_CTX(gl);
    a[0] = x; a[1] = y; a[2] = width; a[3] = height;
    if (fxgl_record(gl, FXGL_OP_VIEWPORT, 4, a))
        return;
    if (width < 0 || height < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    gl->viewport[0] = x; gl->viewport[1] = y;
    gl->viewport[2] = width; gl->viewport[3] = height;
    fx_viewport(&gl->fx, x, y, width, height);
}

void glScissor(GLint x, GLint y, GLsizei width, GLsizei height)
{
    int32_t a[4];
    FXGL_CTX(gl);
    a[0] = x; a[1] = y; a[2] = width; a[3] = height;
    if (fxgl_record(gl, FXGL_OP_SCISSOR, 4, a))
        return;
    if (width < 0 || height < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    gl->scissor[0] = x; gl->scissor[1] = y;
    gl->scissor[2] = width; gl->scissor[3] = height;
    fx_scissor(&gl->fx, x, y, width, height);
}

static fx_fixed clamp_unit(fx_fixed v)
{
    return v < 0 ? 0 : v > FIXED_MAX_CHANNEL ? FIXED_MAX_CHANNEL : v;
}

void glDepthRangex(GLclampx near_val, GLclampx far_val)
{
    FXGL_CTX(gl);
    gl->depth_range[0] = clamp_unit(near_val);
    gl->depth_range[1] = clamp_unit(far_val);
    fx_depth_range(&gl->fx, near_val, far_val);
}

void glClearColorx(GLclampx r, GLclampx g, GLclampx b, GLclampx a)
{
    int32_t c[4];
    FXGL_CTX(gl);
    c[0] = r; c[1] = g; c[2] = b; c[3] = a;
    if (fxgl_record(gl, FXGL_OP_CLEAR_COLOR, 4, c))
        return;
    gl->clear_color[0] = clamp_unit(r); gl->clear_color[1] = clamp_unit(g);
    gl->clear_color[2] = clamp_unit(b); gl->clear_color[3] = clamp_unit(a);
    fx_clear_color(&gl->fx, r, g, b, a);
}

void glClearDepthx(GLclampx depth)
{
    FXGL_CTX(gl);
    gl->clear_depth = clamp_unit(depth);
    fx_clear_depth(&gl->fx, depth);
}

void glClearStencil(GLint s)
{
    FXGL_CTX(gl);
    gl->clear_stencil = s;
    fx_clear_stencil(&gl->fx, s);
}

#define GL_CLEAR_BITS (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)

void glClear(GLbitfield mask)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_CLEAR, 1, (const int32_t *)&mask))
        return;
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (mask & ~(GLbitfield)GL_CLEAR_BITS) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    /* GL's buffer bits are fixel's (FX_*_BUFFER_BIT have GL's values) */
    fx_clear(&gl->fx, mask);
}

void glDrawBuffer(GLenum mode)
{
    FXGL_CTX(gl);
    /* one colour buffer (OSMesa's are single-buffered): every colour buffer name is it */
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK && mode != GL_LEFT &&
        mode != GL_FRONT_LEFT && mode != GL_BACK_LEFT)
        fxgl_error(gl, mode == GL_NONE ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
}

void glReadBuffer(GLenum mode)
{
    glDrawBuffer(mode);
}

void glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a)
{
    FXGL_CTX(gl);
    gl->color_mask[0] = r != 0; gl->color_mask[1] = g != 0;
    gl->color_mask[2] = b != 0; gl->color_mask[3] = a != 0;
    fx_color_mask(&gl->fx, r, g, b, a);
}

void glDepthMask(GLboolean flag)
{
    int32_t arg = flag;
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_DEPTH_MASK, 1, &arg))
        return;
    gl->depth_mask = flag != 0;
    fx_depth_mask(&gl->fx, flag);
}

void glDepthFunc(GLenum func)
{
    fx_enum f = fxgl_map_func(func);
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_DEPTH_FUNC, 1, (const int32_t *)&func))
        return;
    if (!f) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->depth_func = (uint16_t)func;
    fx_depth_func(&gl->fx, f);
}

void glAlphaFuncx(GLenum func, GLclampx ref)
{
    int32_t args[2];
    fx_enum f = fxgl_map_func(func);
    FXGL_CTX(gl);
    args[0] = (int32_t)func; args[1] = ref;
    if (fxgl_record(gl, FXGL_OP_ALPHA_FUNC, 2, args))
        return;
    if (!f) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->alpha_func = (uint16_t)func;
    gl->alpha_ref = clamp_unit(ref);
    fx_alpha_func(&gl->fx, f, ref);
}

void glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask)
{
    fx_enum f = fxgl_map_func(func), fc = fxgl_map_face(face);
    FXGL_CTX(gl);
    if (!f || !fc) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_stencil_func_separate(&gl->fx, fc, f, ref, mask);
}

void glStencilFunc(GLenum func, GLint ref, GLuint mask)
{
    glStencilFuncSeparate(GL_FRONT_AND_BACK, func, ref, mask);
}

void glStencilOpSeparate(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass)
{
    fx_enum a = fxgl_map_stencil_op(sfail), b = fxgl_map_stencil_op(dpfail);
    fx_enum c = fxgl_map_stencil_op(dppass), fc = fxgl_map_face(face);
    FXGL_CTX(gl);
    /* GL_ZERO maps to FX_ZERO, which is nonzero: 0 only marks a bad enum */
    if (!a || !b || !c || !fc) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_stencil_op_separate(&gl->fx, fc, a, b, c);
}

void glStencilOp(GLenum sfail, GLenum dpfail, GLenum dppass)
{
    glStencilOpSeparate(GL_FRONT_AND_BACK, sfail, dpfail, dppass);
}

void glStencilMaskSeparate(GLenum face, GLuint mask)
{
    fx_enum fc = fxgl_map_face(face);
    FXGL_CTX(gl);
    if (!fc) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_stencil_mask_separate(&gl->fx, fc, mask);
}

void glStencilMask(GLuint mask)
{
    glStencilMaskSeparate(GL_FRONT_AND_BACK, mask);
}

void glBlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha)
{
    fx_enum a = fxgl_map_blend_factor(src_rgb), b = fxgl_map_blend_factor(dst_rgb);
    fx_enum c = fxgl_map_blend_factor(src_alpha), d = fxgl_map_blend_factor(dst_alpha);
    FXGL_CTX(gl);
    if (!a || !b || !c || !d) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->blend_src_rgb = (uint16_t)src_rgb; gl->blend_dst_rgb = (uint16_t)dst_rgb;
    gl->blend_src_a = (uint16_t)src_alpha; gl->blend_dst_a = (uint16_t)dst_alpha;
    fx_blend_func_separate(&gl->fx, a, b, c, d);
}

void glBlendFunc(GLenum sfactor, GLenum dfactor)
{
    int32_t args[2];
    FXGL_CTX(gl);
    args[0] = (int32_t)sfactor; args[1] = (int32_t)dfactor;
    if (fxgl_record(gl, FXGL_OP_BLEND_FUNC, 2, args))
        return;
    glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}

void glBlendEquationSeparate(GLenum mode_rgb, GLenum mode_alpha)
{
    fx_enum a = fxgl_map_blend_equation(mode_rgb), b = fxgl_map_blend_equation(mode_alpha);
    FXGL_CTX(gl);
    if (!a || !b) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->blend_eq_rgb = (uint16_t)mode_rgb;
    gl->blend_eq_a = (uint16_t)mode_alpha;
    fx_blend_equation_separate(&gl->fx, a, b);
}

void glBlendEquation(GLenum mode)
{
    glBlendEquationSeparate(mode, mode);
}

void glLogicOp(GLenum opcode)
{
    FXGL_CTX(gl);
    if (opcode < GL_CLEAR || opcode > GL_SET) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->logic_op = (uint16_t)opcode;
    /* GL and fixel number the 16 operations in the same order (their 4-bit codes) */
    fx_logic_op(&gl->fx, (fx_enum)(FX_CLEAR + (opcode - GL_CLEAR)));
}

void glShadeModel(GLenum mode)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_SHADE_MODEL, 1, (const int32_t *)&mode))
        return;
    if (mode != GL_FLAT && mode != GL_SMOOTH) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->shade_model = (uint16_t)mode;
    fx_shade_model(&gl->fx, mode == GL_FLAT ? FX_FLAT : FX_SMOOTH);
}

void glCullFace(GLenum mode)
{
    fx_enum f = fxgl_map_face(mode);
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_CULL_FACE, 1, (const int32_t *)&mode))
        return;
    if (!f) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->cull_mode = (uint16_t)mode;
    fx_cull_face(&gl->fx, f);
}

void glFrontFace(GLenum mode)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_FRONT_FACE, 1, (const int32_t *)&mode))
        return;
    if (mode != GL_CW && mode != GL_CCW) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->front_face = (uint16_t)mode;
    fx_front_face(&gl->fx, mode == GL_CW ? FX_CW : FX_CCW);
}

void glPolygonOffsetx(GLfixed factor, GLfixed units)
{
    FXGL_CTX(gl);
    fx_polygon_offset(&gl->fx, factor, units);
}

/* The core rounds sizes to whole pixels up to FX_MAX_POINT_SIZE / FX_MAX_LINE_WIDTH;
 * glGet returns them as given, as GL does. */
void glLineWidthx(GLfixed width)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_LINE_WIDTH, 1, &width))
        return;
    if (width <= 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    fxgl_hold_core_error(gl);
    fx_line_width(&gl->fx, width);
    if (fxgl_core_accepted(gl))   /* not without FX_CFG_LINES */
        gl->line_width = width;
}

void glPointSizex(GLfixed size)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_POINT_SIZE, 1, &size))
        return;
    if (size <= 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    fxgl_hold_core_error(gl);
    fx_point_size(&gl->fx, size);
    if (fxgl_core_accepted(gl))
        gl->point_size = size;
}

/* The core holds the factor to 1..256, as GL clamps it. */
void fxgl_line_stipple(fxgl_context *gl, GLint factor, GLushort pattern)
{
    int32_t a[2];
    a[0] = factor; a[1] = pattern;
    if (fxgl_record(gl, FXGL_OP_LINE_STIPPLE, 2, a))
        return;
    fxgl_hold_core_error(gl);
    fx_line_stipple(&gl->fx, factor, pattern);
    if (!fxgl_core_accepted(gl))
        return;
    gl->stipple_repeat = factor < 1 ? 1 : (factor > 256 ? 256 : factor);
    gl->stipple_pattern = pattern;
}

/* No multisample buffer: the coverage value is accepted and has no effect (GL 1.3
 * 4.1.3 applies it only with one). */
void glSampleCoveragex(GLclampx value, GLboolean invert)
{
    (void)value; (void)invert;
}

/* Point parameters: fixel has no point attenuation or fade (docs/gl.md section 7). */
void glPointParameterx(GLenum pname, GLfixed param)
{
    FXGL_CTX(gl);
    (void)pname; (void)param;
    fxgl_error(gl, GL_INVALID_OPERATION);
}

void glPointParameterxv(GLenum pname, const GLfixed *params)
{
    glPointParameterx(pname, params ? params[0] : 0);
}

void glHint(GLenum target, GLenum mode)
{
    FXGL_CTX(gl);
    if (mode != GL_DONT_CARE && mode != GL_FASTEST && mode != GL_NICEST)
        fxgl_error(gl, GL_INVALID_ENUM);
    (void)target;
}

void glPixelStorei(GLenum pname, GLint param)
{
    FXGL_CTX(gl);
    if (pname != GL_UNPACK_ALIGNMENT && pname != GL_PACK_ALIGNMENT) {
        /* other pixel-store modes are not implemented (docs/gl.md) */
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (param != 1 && param != 2 && param != 4 && param != 8) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (pname == GL_UNPACK_ALIGNMENT)
        gl->unpack_alignment = param;
    else
        gl->pack_alignment = param;
}

void glFinish(void)
{
    FXGL_CTX(gl);
    if (gl->flush)
        gl->flush(gl->flush_user);
}

void glFlush(void)
{
    glFinish();
}

/* ---- glGet --------------------------------------------------------------------- */
/* What a glGet query returns: integers, or S15.16 values (colours, ranges, matrices),
 * which glGetIntegerv maps as GL does (colours to the integer range). */
typedef struct fxgl_value {
    int32_t v[16];
    uint8_t count;
    uint8_t fixed;      /* v holds S15.16 values */
    uint8_t color;      /* ... that are colours (glGetIntegerv scales them) */
} fxgl_value;

static void put_ints(fxgl_value *out, int n, const int32_t *v)
{
    int i;
    out->count = (uint8_t)n;
    for (i = 0; i < n; i++)
        out->v[i] = v[i];
}

static void put_int(fxgl_value *out, int32_t v)
{
    put_ints(out, 1, &v);
}

static void put_fixed(fxgl_value *out, int n, const fx_fixed *v, int color)
{
    put_ints(out, n, v);
    out->fixed = 1;
    out->color = (uint8_t)color;
}

static int get_matrix(fxgl_context *gl, GLenum pname, fxgl_value *out)
{
    fx_fixed m[16];
    fx_enum mode = pname == GL_MODELVIEW_MATRIX ? FX_MODELVIEW
                 : pname == GL_PROJECTION_MATRIX ? FX_PROJECTION : FX_TEXTURE;
    fx_get_matrix(&gl->fx, mode, m);
    put_fixed(out, 16, m, 0);
    return 1;
}

/* Fills *out for pname; 0 when fixel has no such state. */
static int get_value(fxgl_context *gl, GLenum pname, fxgl_value *out)
{
    memset(out, 0, sizeof *out);
    switch (pname) {
    case GL_VIEWPORT: put_ints(out, 4, gl->viewport); return 1;
    case GL_SCISSOR_BOX: put_ints(out, 4, gl->scissor); return 1;
    case GL_MAX_VIEWPORT_DIMS: { int32_t d[2] = { FX_MAX_VIEWPORT, FX_MAX_VIEWPORT }; put_ints(out, 2, d); return 1; }
    case GL_MAX_TEXTURE_SIZE: put_int(out, FX_MAX_SIZE); return 1;
    case GL_MAX_TEXTURE_UNITS: put_int(out, FX_TEXTURE_UNITS); return 1;
    case GL_MAX_LIGHTS: put_int(out, FX_MAX_LIGHTS); return 1;
    case GL_MAX_CLIP_PLANES: put_int(out, FX_USER_CLIP_PLANES); return 1;
    case GL_MAX_MODELVIEW_STACK_DEPTH: put_int(out, FX_MATRIX_STACK_DEPTH); return 1;
    case GL_MAX_PROJECTION_STACK_DEPTH:
    case GL_MAX_TEXTURE_STACK_DEPTH: put_int(out, FX_SHORT_STACK_DEPTH); return 1;
    case GL_MAX_LIST_NESTING: put_int(out, 64); return 1;
    case GL_SUBPIXEL_BITS: put_int(out, 8); return 1;
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS:
        put_int(out, gl->color_bits[pname - GL_RED_BITS]); return 1;
    case GL_DEPTH_BITS: put_int(out, gl->depth_bits); return 1;
    case GL_STENCIL_BITS: put_int(out, gl->stencil_bits); return 1;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS: put_int(out, gl->accum_bits); return 1;
    case GL_DOUBLEBUFFER: put_int(out, 0); return 1;
    case GL_MATRIX_MODE: put_int(out, gl->matrix_mode); return 1;
    case GL_MODELVIEW_MATRIX: case GL_PROJECTION_MATRIX: case GL_TEXTURE_MATRIX:
        return get_matrix(gl, pname, out);
    case GL_CURRENT_COLOR: put_fixed(out, 4, gl->color, 1); return 1;
    case GL_CURRENT_NORMAL: put_fixed(out, 3, gl->normal, 0); return 1;
    case GL_CURRENT_TEXTURE_COORDS: put_fixed(out, 4, gl->texcoord[gl->active_texture], 0); return 1;
    case GL_CURRENT_RASTER_POSITION: put_fixed(out, 4, gl->raster, 0); return 1;
    case GL_CURRENT_RASTER_POSITION_VALID: put_int(out, gl->raster_valid); return 1;
    case GL_COLOR_CLEAR_VALUE: put_fixed(out, 4, gl->clear_color, 1); return 1;
    case GL_DEPTH_CLEAR_VALUE: put_fixed(out, 1, &gl->clear_depth, 1); return 1;
    case GL_DEPTH_RANGE: put_fixed(out, 2, gl->depth_range, 1); return 1;
    case GL_STENCIL_CLEAR_VALUE: put_int(out, gl->clear_stencil); return 1;
    case GL_DEPTH_FUNC: put_int(out, gl->depth_func); return 1;
    case GL_DEPTH_WRITEMASK: put_int(out, gl->depth_mask); return 1;
    case GL_COLOR_WRITEMASK: {
        int32_t m[4] = { gl->color_mask[0], gl->color_mask[1], gl->color_mask[2], gl->color_mask[3] };
        put_ints(out, 4, m); return 1;
    }
    case GL_SHADE_MODEL: put_int(out, gl->shade_model); return 1;
    case GL_CULL_FACE_MODE: put_int(out, gl->cull_mode); return 1;
    case GL_FRONT_FACE: put_int(out, gl->front_face); return 1;
    case GL_BLEND_SRC: case GL_BLEND_SRC_RGB: put_int(out, gl->blend_src_rgb); return 1;
    case GL_BLEND_DST: case GL_BLEND_DST_RGB: put_int(out, gl->blend_dst_rgb); return 1;
    case GL_BLEND_SRC_ALPHA: put_int(out, gl->blend_src_a); return 1;
    case GL_BLEND_DST_ALPHA: put_int(out, gl->blend_dst_a); return 1;
    case GL_BLEND_EQUATION: put_int(out, gl->blend_eq_rgb); return 1;
    case GL_BLEND_EQUATION_ALPHA: put_int(out, gl->blend_eq_a); return 1;
    case GL_ALPHA_TEST_FUNC: put_int(out, gl->alpha_func); return 1;
    case GL_ALPHA_TEST_REF: put_fixed(out, 1, &gl->alpha_ref, 1); return 1;
    case GL_LOGIC_OP_MODE: put_int(out, gl->logic_op); return 1;
    case GL_POINT_SIZE: put_fixed(out, 1, &gl->point_size, 0); return 1;
    case GL_LINE_WIDTH: put_fixed(out, 1, &gl->line_width, 0); return 1;
    case GL_ALIASED_POINT_SIZE_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE: {
        int32_t r[2] = { 1, pname == GL_ALIASED_POINT_SIZE_RANGE ? FX_MAX_POINT_SIZE : FX_MAX_LINE_WIDTH };
        put_ints(out, 2, r); return 1;
    }
    case GL_LINE_STIPPLE_PATTERN: put_int(out, gl->stipple_pattern); return 1;
    case GL_ATTRIB_STACK_DEPTH: put_int(out, gl->attrib_depth); return 1;
    case GL_MAX_ATTRIB_STACK_DEPTH: put_int(out, FXGL_ATTRIB_STACK_DEPTH); return 1;
    case GL_LINE_STIPPLE_REPEAT: put_int(out, gl->stipple_repeat); return 1;
    case GL_FOG_MODE: put_int(out, gl->fog_mode); return 1;
    case GL_FOG_DENSITY: put_fixed(out, 1, &gl->fog_density, 0); return 1;
    case GL_FOG_START: put_fixed(out, 1, &gl->fog_start, 0); return 1;
    case GL_FOG_END: put_fixed(out, 1, &gl->fog_end, 0); return 1;
    case GL_FOG_COLOR: put_fixed(out, 4, gl->fog_color, 1); return 1;
    case GL_ACTIVE_TEXTURE: put_int(out, (int32_t)(GL_TEXTURE0 + gl->active_texture)); return 1;
    case GL_CLIENT_ACTIVE_TEXTURE: put_int(out, (int32_t)(GL_TEXTURE0 + gl->client_texture)); return 1;
    case GL_TEXTURE_BINDING_2D:
        put_int(out, (int32_t)gl->textures[gl->bound[gl->active_texture]].name); return 1;
    case GL_ARRAY_BUFFER_BINDING:
        put_int(out, gl->array_buffer ? (int32_t)gl->buffers[gl->array_buffer - 1].name : 0); return 1;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:
        put_int(out, gl->element_buffer ? (int32_t)gl->buffers[gl->element_buffer - 1].name : 0); return 1;
    case GL_UNPACK_ALIGNMENT: put_int(out, gl->unpack_alignment); return 1;
    case GL_PACK_ALIGNMENT: put_int(out, gl->pack_alignment); return 1;
    case GL_LIST_BASE: put_int(out, (int32_t)gl->list_base); return 1;
    case GL_LIST_INDEX:
        put_int(out, gl->compiling ? (int32_t)gl->lists[gl->compiling - 1].name : 0); return 1;
    case GL_LIST_MODE:
        put_int(out, gl->compiling ? (gl->compile_execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE) : 0);
        return 1;
    default:
        break;
    }
    if (unit_cap(pname) || find_cap(pname)) {
        put_int(out, glIsEnabled(pname));
        return 1;
    }
    return 0;
}

/* A query of state fixel does not keep: GL_INVALID_ENUM, as for an unknown name. */
static int query(fxgl_context *gl, GLenum pname, fxgl_value *out)
{
    if (get_value(gl, pname, out))
        return 1;
    fxgl_error(gl, GL_INVALID_ENUM);
    return 0;
}

/* S15.16 colour in [0, 1] to GL's integer mapping: [0, 1] -> [0, 2^31 - 1]. */
static int32_t color_to_int(fx_fixed c)
{
    int64_t v = ((int64_t)clamp_unit(c) * INT32_MAX + FX_ONE / 2) / FX_ONE;
    return (int32_t)v;
}

void glGetIntegerv(GLenum pname, GLint *params)
{
    fxgl_value val;
    int i;
    FXGL_CTX(gl);
    if (!query(gl, pname, &val))
        return;
    for (i = 0; i < val.count; i++) {
        if (!val.fixed)
            params[i] = val.v[i];
        else if (val.color)
            params[i] = color_to_int(val.v[i]);
        else    /* rounded to the nearest integer, as GL's conversion of a float */
            params[i] = (GLint)((val.v[i] + (val.v[i] >= 0 ? FX_ONE / 2 : -FX_ONE / 2)) / FX_ONE);
    }
}

void glGetBooleanv(GLenum pname, GLboolean *params)
{
    fxgl_value val;
    int i;
    FXGL_CTX(gl);
    if (!query(gl, pname, &val))
        return;
    for (i = 0; i < val.count; i++)
        params[i] = val.v[i] != 0;
}

void glGetFixedv(GLenum pname, GLfixed *params)
{
    fxgl_value val;
    int i;
    FXGL_CTX(gl);
    if (!query(gl, pname, &val))
        return;
    for (i = 0; i < val.count; i++)
        params[i] = val.fixed ? val.v[i] : (GLfixed)((uint32_t)val.v[i] << 16);
}

/* Shared by glGetFloatv and glGetDoublev (gl13.c): the values and whether they are fixed. */
int fxgl_get_raw(GLenum pname, int32_t *values, int *fixed)
{
    fxgl_value val;
    int i;
    fxgl_context *gl = fxgl_current_context;
    if (!gl || !query(gl, pname, &val))
        return 0;
    for (i = 0; i < val.count; i++)
        values[i] = val.v[i];
    *fixed = val.fixed;
    return val.count;
}

const GLubyte *glGetString(GLenum name)
{
    fxgl_context *gl = fxgl_current_context;
    switch (name) {
    case GL_VENDOR: return (const GLubyte *)"fixel";
    case GL_RENDERER: return (const GLubyte *)"fixel (integer rasterizer)";
    case GL_VERSION: return (const GLubyte *)"1.3 fixel";
    case GL_EXTENSIONS:
        return (const GLubyte *)"GL_ARB_multitexture GL_ARB_texture_env_combine "
                                "GL_ARB_texture_env_dot3 GL_ARB_texture_env_crossbar "
                                "GL_ARB_texture_mirrored_repeat GL_EXT_blend_color "
                                "GL_EXT_blend_minmax GL_EXT_blend_subtract "
                                "GL_EXT_stencil_wrap GL_EXT_rescale_normal "
                                "GL_OES_fixed_point GL_OES_compressed_paletted_texture "
                                "GL_SGIS_texture_edge_clamp";
    default:
        if (gl)
            fxgl_error(gl, GL_INVALID_ENUM);
        return NULL;
    }
}
