/* libfixel-gl: display lists (integer only).  A list is the calls it records, their
 * arguments converted to S15.16 once, in the pool: a header word (op, argument count)
 * then the arguments; glCallList plays them back through the same entry points.  The
 * calls of fxgl_op are recorded; every other call executes at once, also under
 * GL_COMPILE (docs/gl.md section 2). */
#include <string.h>
#include "fxgl_internal.h"

#define MAX_NESTING 64
#define MAX_ARGS 16

static fxgl_list *find_list(fxgl_context *gl, GLuint name)
{
    int i;
    for (i = 0; i < FXGL_CFG_LISTS; i++)
        if (gl->lists[i].name == name && name)
            return &gl->lists[i];
    return NULL;
}

int fxgl_record(fxgl_context *gl, fxgl_op op, int n, const int32_t *args)
{
    fxgl_list *l;
    uint32_t bytes = (uint32_t)(1 + n) * 4u;
    uint8_t *at;
    if (!gl->compiling || gl->list_depth)
        return 0;
    l = &gl->lists[gl->compiling - 1];
    /* the list grows at the top of the pool in whole words; glEndList realigns the top */
    if (bytes > gl->pool_bytes - gl->pool_used) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return !gl->compile_execute;
    }
    at = gl->pool + gl->pool_used;
    gl->pool_used += bytes;
    {
        uint32_t head = (uint32_t)op << 16 | (uint32_t)n;
        memcpy(at, &head, 4);
    }
    if (n)
        memcpy(at + 4, args, (size_t)n * 4u);
    l->bytes += bytes;
    return !gl->compile_execute;
}

GLuint glGenLists(GLsizei range)
{
    GLuint first;
    fxgl_context *gl = fxgl_current_context;
    if (!gl)
        return 0;
    if (range < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return 0;
    }
    first = gl->next_list_name;
    gl->next_list_name += (uint32_t)range;
    return range ? first : 0;
}

void glNewList(GLuint list, GLenum mode)
{
    fxgl_list *l;
    int i;
    FXGL_CTX(gl);
    if (list == 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (gl->compiling || gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    l = find_list(gl, list);
    if (l) {
        fxgl_pool_release(gl, gl->pool + l->offset, l->bytes);
        l->name = 0;
    }
    for (i = 0; i < FXGL_CFG_LISTS && gl->lists[i].name; i++)
        ;
    if (i == FXGL_CFG_LISTS) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    l = &gl->lists[i];
    /* name set at glEndList: a list being compiled is not callable yet */
    l->offset = gl->pool_used;
    l->bytes = 0;
    gl->compiling = (uint32_t)i + 1u;
    gl->compile_execute = mode == GL_COMPILE_AND_EXECUTE;
    if (list >= gl->next_list_name)
        gl->next_list_name = list + 1;
    gl->compiling_name = list;
}

void glEndList(void)
{
    FXGL_CTX(gl);
    if (!gl->compiling) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    gl->lists[gl->compiling - 1].name = gl->compiling_name;
    gl->compiling = 0;
    /* back to the pool's 8-byte alignment (fxgl_pool_release rounds the list the same way) */
    gl->pool_used = (gl->pool_used + 7u) & ~7u;
    if (gl->pool_used > gl->pool_bytes)
        gl->pool_used = gl->pool_bytes;
}

GLboolean glIsList(GLuint list)
{
    fxgl_context *gl = fxgl_current_context;
    return (GLboolean)(gl && find_list(gl, list) != NULL);
}

void glDeleteLists(GLuint list, GLsizei range)
{
    GLsizei i;
    FXGL_CTX(gl);
    if (range < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    /* from the last, so lists made in order give their memory back */
    for (i = range - 1; i >= 0; i--) {
        fxgl_list *l = find_list(gl, list + (GLuint)i);
        if (l) {
            fxgl_pool_release(gl, gl->pool + l->offset, l->bytes);
            l->name = 0;
        }
    }
}

void glListBase(GLuint base)
{
    FXGL_CTX(gl);
    gl->list_base = base;
}

static void play(fxgl_context *gl, fxgl_op op, const int32_t *a)
{
    switch (op) {
    case FXGL_OP_BEGIN: fxgl_begin_call(gl, (GLenum)a[0]); break;
    case FXGL_OP_END: fxgl_end_call(gl); break;
    case FXGL_OP_VERTEX: fxgl_vertex4x(gl, a[0], a[1], a[2], a[3]); break;
    case FXGL_OP_COLOR: glColor4x(a[0], a[1], a[2], a[3]); break;
    case FXGL_OP_NORMAL: glNormal3x(a[0], a[1], a[2]); break;
    case FXGL_OP_TEXCOORD: glMultiTexCoord4x((GLenum)a[0], a[1], a[2], a[3], a[4]); break;
    case FXGL_OP_ENABLE: glEnable((GLenum)a[0]); break;
    case FXGL_OP_DISABLE: glDisable((GLenum)a[0]); break;
    case FXGL_OP_MATRIX_MODE: glMatrixMode((GLenum)a[0]); break;
    case FXGL_OP_LOAD_IDENTITY: glLoadIdentity(); break;
    case FXGL_OP_PUSH: glPushMatrix(); break;
    case FXGL_OP_POP: glPopMatrix(); break;
    case FXGL_OP_MULT: glMultMatrixx(a); break;
    case FXGL_OP_LOAD: glLoadMatrixx(a); break;
    case FXGL_OP_TRANSLATE: glTranslatex(a[0], a[1], a[2]); break;
    case FXGL_OP_SCALE: glScalex(a[0], a[1], a[2]); break;
    case FXGL_OP_ROTATE: glRotatex(a[0], a[1], a[2], a[3]); break;
    case FXGL_OP_MATERIAL: glMaterialxv((GLenum)a[0], (GLenum)a[1], a + 2); break;
    case FXGL_OP_LIGHT: glLightxv((GLenum)a[0], (GLenum)a[1], a + 2); break;
    case FXGL_OP_LIGHT_MODEL: glLightModelxv((GLenum)a[0], a + 1); break;
    case FXGL_OP_BIND_TEXTURE: glBindTexture(GL_TEXTURE_2D, (GLuint)a[0]); break;
    case FXGL_OP_SHADE_MODEL: glShadeModel((GLenum)a[0]); break;
    case FXGL_OP_CALL_LIST: glCallList((GLuint)a[0]); break;
    case FXGL_OP_BLEND_FUNC: glBlendFunc((GLenum)a[0], (GLenum)a[1]); break;
    case FXGL_OP_DEPTH_FUNC: glDepthFunc((GLenum)a[0]); break;
    case FXGL_OP_DEPTH_MASK: glDepthMask((GLboolean)a[0]); break;
    case FXGL_OP_COLOR_MATERIAL: glColorMaterial((GLenum)a[0], (GLenum)a[1]); break;
    case FXGL_OP_TEX_ENV: fxgl_tex_env(gl, (GLenum)a[0], (GLenum)a[1], a[2]); break;
    case FXGL_OP_FRONT_FACE: glFrontFace((GLenum)a[0]); break;
    case FXGL_OP_CULL_FACE: glCullFace((GLenum)a[0]); break;
    case FXGL_OP_ALPHA_FUNC: glAlphaFuncx((GLenum)a[0], a[1]); break;
    case FXGL_OP_ACTIVE_TEXTURE: glActiveTexture((GLenum)a[0]); break;
    case FXGL_OP_FRUSTUM: glFrustumx(a[0], a[1], a[2], a[3], a[4], a[5]); break;
    case FXGL_OP_ORTHO: glOrthox(a[0], a[1], a[2], a[3], a[4], a[5]); break;
    case FXGL_OP_CLEAR: glClear((GLbitfield)a[0]); break;
    case FXGL_OP_VIEWPORT: glViewport(a[0], a[1], a[2], a[3]); break;
    case FXGL_OP_SCISSOR: glScissor(a[0], a[1], a[2], a[3]); break;
    case FXGL_OP_CLEAR_COLOR: glClearColorx(a[0], a[1], a[2], a[3]); break;
    case FXGL_OP_FOG: glFogxv((GLenum)a[0], a + 1); break;
    case FXGL_OP_LINE_WIDTH: glLineWidthx(a[0]); break;
    case FXGL_OP_POINT_SIZE: glPointSizex(a[0]); break;
    case FXGL_OP_LINE_STIPPLE: fxgl_line_stipple(gl, a[0], (GLushort)a[1]); break;
    }
}

void glCallList(GLuint list)
{
    const fxgl_list *l;
    uint32_t at;
    int32_t args[MAX_ARGS];
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_CALL_LIST, 1, (const int32_t *)&list))
        return;
    l = find_list(gl, list);
    if (!l || gl->list_depth >= MAX_NESTING)
        return;     /* GL: an undefined list does nothing; deeper nesting is ignored */
    gl->list_depth++;
    for (at = 0; at < l->bytes;) {
        uint32_t head, n;
        memcpy(&head, gl->pool + l->offset + at, 4);
        n = head & 0xFFFFu;
        memcpy(args, gl->pool + l->offset + at + 4, n * 4u);
        at += (1u + n) * 4u;
        play(gl, (fxgl_op)(head >> 16), args);
    }
    gl->list_depth--;
}

void glCallLists(GLsizei n, GLenum type, const GLvoid *lists)
{
    GLsizei i;
    FXGL_CTX(gl);
    if (n < 0 || (n > 0 && !lists)) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    for (i = 0; i < n; i++) {
        const uint8_t *p = (const uint8_t *)lists;
        uint32_t name;
        switch (type) {
        case GL_UNSIGNED_BYTE: name = p[i]; break;
        case GL_BYTE: name = (uint32_t)(int32_t)(int8_t)p[i]; break;
        case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, p + 2 * i, 2); name = v; break; }
        case GL_SHORT: { int16_t v; memcpy(&v, p + 2 * i, 2); name = (uint32_t)(int32_t)v; break; }
        case GL_UNSIGNED_INT: case GL_INT: memcpy(&name, p + 4 * i, 4); break;
        default: fxgl_error(gl, GL_INVALID_ENUM); return;
        }
        glCallList(gl->list_base + name);
    }
}

/* ---- the immediate-mode calls lists record (the float forms convert to these) ---- */
void fxgl_begin_call(fxgl_context *gl, GLenum mode)
{
    if (!fxgl_record(gl, FXGL_OP_BEGIN, 1, (const int32_t *)&mode))
        fxgl_begin(gl, mode);
}

void fxgl_end_call(fxgl_context *gl)
{
    if (!fxgl_record(gl, FXGL_OP_END, 0, NULL))
        fxgl_end(gl);
}

void fxgl_vertex4x(fxgl_context *gl, fx_fixed x, fx_fixed y, fx_fixed z, fx_fixed w)
{
    int32_t v[4];
    v[0] = x; v[1] = y; v[2] = z; v[3] = w;
    if (fxgl_record(gl, FXGL_OP_VERTEX, 4, v))
        return;
    if (gl->prim == FXGL_NO_PRIM)
        return;     /* GL: a vertex outside glBegin/glEnd is undefined; fixel drops it */
    fxgl_emit(gl, x, y, z, w);
}
