/* libfixel-gl: matrices, client arrays and primitive assembly (integer only).
 * Every primitive, from glBegin/glEnd or from the arrays, is gathered into the batch
 * as S15.16 vertices and handed to the core in pieces of FXGL_CFG_BATCH vertices, the
 * quads and polygons as triangles (docs/gl.md section 2). */
#include <string.h>
#include "fxgl_internal.h"

#if FXGL_CFG_BATCH % 12 != 0 || FXGL_CFG_BATCH < 12
#error "FXGL_CFG_BATCH must be a multiple of 12 (whole triangles, quads and strip pairs)"
#endif

/* ---- matrices ------------------------------------------------------------------- */
static int outside_begin(fxgl_context *gl)
{
    if (gl->prim == FXGL_NO_PRIM)
        return 1;
    fxgl_error(gl, GL_INVALID_OPERATION);
    return 0;
}

void glMatrixMode(GLenum mode)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_MATRIX_MODE, 1, (const int32_t *)&mode) || !outside_begin(gl))
        return;
    switch (mode) {
    case GL_MODELVIEW: fx_matrix_mode(&gl->fx, FX_MODELVIEW); break;
    case GL_PROJECTION: fx_matrix_mode(&gl->fx, FX_PROJECTION); break;
    case GL_TEXTURE: fx_matrix_mode(&gl->fx, FX_TEXTURE); break;
    default: fxgl_error(gl, GL_INVALID_ENUM); return;
    }
    gl->matrix_mode = (uint16_t)mode;
}

void glLoadIdentity(void)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_LOAD_IDENTITY, 0, NULL) || !outside_begin(gl))
        return;
    fx_load_identity(&gl->fx);
}

void glPushMatrix(void)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_PUSH, 0, NULL) || !outside_begin(gl))
        return;
    fx_push_matrix(&gl->fx);
}

void glPopMatrix(void)
{
    FXGL_CTX(gl);
    if (fxgl_record(gl, FXGL_OP_POP, 0, NULL) || !outside_begin(gl))
        return;
    fx_pop_matrix(&gl->fx);
}

void glLoadMatrixx(const GLfixed *m)
{
    FXGL_CTX(gl);
    if (!m) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (fxgl_record(gl, FXGL_OP_LOAD, 16, m) || !outside_begin(gl))
        return;
    fx_load_matrix(&gl->fx, m);
}

void glMultMatrixx(const GLfixed *m)
{
    FXGL_CTX(gl);
    if (!m) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (fxgl_record(gl, FXGL_OP_MULT, 16, m) || !outside_begin(gl))
        return;
    fx_mult_matrix(&gl->fx, m);
}

void glTranslatex(GLfixed x, GLfixed y, GLfixed z)
{
    int32_t a[3];
    FXGL_CTX(gl);
    a[0] = x; a[1] = y; a[2] = z;
    if (fxgl_record(gl, FXGL_OP_TRANSLATE, 3, a) || !outside_begin(gl))
        return;
    fx_translate(&gl->fx, x, y, z);
}

void glScalex(GLfixed x, GLfixed y, GLfixed z)
{
    int32_t a[3];
    FXGL_CTX(gl);
    a[0] = x; a[1] = y; a[2] = z;
    if (fxgl_record(gl, FXGL_OP_SCALE, 3, a) || !outside_begin(gl))
        return;
    fx_scale(&gl->fx, x, y, z);
}

void glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z)
{
    int32_t a[4];
    FXGL_CTX(gl);
    a[0] = angle; a[1] = x; a[2] = y; a[3] = z;
    if (fxgl_record(gl, FXGL_OP_ROTATE, 4, a) || !outside_begin(gl))
        return;
    fx_rotate(&gl->fx, angle, x, y, z);
}

void glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f)
{
    int32_t a[6];
    FXGL_CTX(gl);
    a[0] = l; a[1] = r; a[2] = b; a[3] = t; a[4] = n; a[5] = f;
    if (fxgl_record(gl, FXGL_OP_FRUSTUM, 6, a) || !outside_begin(gl))
        return;
    fx_frustum(&gl->fx, l, r, b, t, n, f);
}

void glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f)
{
    int32_t a[6];
    FXGL_CTX(gl);
    a[0] = l; a[1] = r; a[2] = b; a[3] = t; a[4] = n; a[5] = f;
    if (fxgl_record(gl, FXGL_OP_ORTHO, 6, a) || !outside_begin(gl))
        return;
    fx_ortho(&gl->fx, l, r, b, t, n, f);
}

void glClipPlanex(GLenum plane, const GLfixed *equation)
{
    FXGL_CTX(gl);
    if (!equation) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (plane == GL_CLIP_PLANE0 || plane == GL_CLIP_PLANE1)
        fx_clip_plane(&gl->fx, plane == GL_CLIP_PLANE0 ? FX_CLIP_PLANE0 : FX_CLIP_PLANE1, equation);
    else
        fxgl_error(gl, GL_INVALID_ENUM);
}

/* ---- current attributes and client arrays --------------------------------------- */
static int unit_of(fxgl_context *gl, GLenum texture, uint8_t *unit)
{
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + FX_TEXTURE_UNITS) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return 0;
    }
    *unit = (uint8_t)(texture - GL_TEXTURE0);
    return 1;
}

void glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a)
{
    int32_t v[4];
    FXGL_CTX(gl);
    v[0] = r; v[1] = g; v[2] = b; v[3] = a;
    if (fxgl_record(gl, FXGL_OP_COLOR, 4, v))
        return;
    memcpy(gl->color, v, sizeof v);
}

/* 8-bit channel to S15.16: round(c * 65536 / 255), which the core's round(c * 255)
 * maps back to c exactly (the error is under 2^-9 of an LSB). */
static fx_fixed fixed_of_byte(GLubyte c)
{
    return (fx_fixed)(((uint32_t)c * (uint32_t)FX_ONE + 127u) / 255u);
}

void glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a)
{
    glColor4x(fixed_of_byte(r), fixed_of_byte(g), fixed_of_byte(b), fixed_of_byte(a));
}

void glNormal3x(GLfixed x, GLfixed y, GLfixed z)
{
    int32_t v[3];
    FXGL_CTX(gl);
    v[0] = x; v[1] = y; v[2] = z;
    if (fxgl_record(gl, FXGL_OP_NORMAL, 3, v))
        return;
    memcpy(gl->normal, v, sizeof v);
    if (gl->prim == FXGL_NO_PRIM)
        fx_normal(&gl->fx, x, y, z);
}

void glMultiTexCoord4x(GLenum target, GLfixed s, GLfixed t, GLfixed r, GLfixed q)
{
    int32_t v[5];
    uint8_t unit;
    FXGL_CTX(gl);
    v[0] = (int32_t)target; v[1] = s; v[2] = t; v[3] = r; v[4] = q;
    if (fxgl_record(gl, FXGL_OP_TEXCOORD, 5, v) || !unit_of(gl, target, &unit))
        return;
    memcpy(gl->texcoord[unit], v + 1, 4 * sizeof v[0]);
}

static int type_bytes(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_FIXED: case GL_FLOAT: case GL_INT: case GL_UNSIGNED_INT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
    }
}

static void set_pointer(fxgl_context *gl, fxgl_array *a, GLint size, GLenum type, GLsizei stride,
                        const GLvoid *ptr, int min_size, int max_size)
{
    if (size < min_size || size > max_size || stride < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (!type_bytes(type) || type == GL_UNSIGNED_INT || type == GL_INT ||
        (!FXGL_CFG_FLOAT && (type == GL_FLOAT || type == GL_DOUBLE))) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    a->pointer = ptr;
    a->buffer = gl->array_buffer;
    a->size = (uint8_t)size;
    a->type = (uint16_t)type;
    a->stride = stride ? stride : size * type_bytes(type);
}

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    FXGL_CTX(gl);
    set_pointer(gl, &gl->vertex_array, size, type, stride, ptr, 2, 4);
}

void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    FXGL_CTX(gl);
    set_pointer(gl, &gl->color_array, size, type, stride, ptr, 3, 4);
}

void glNormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    FXGL_CTX(gl);
    set_pointer(gl, &gl->normal_array, 3, type, stride, ptr, 3, 3);
}

void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    FXGL_CTX(gl);
    set_pointer(gl, &gl->texcoord_array[gl->client_texture], size, type, stride, ptr, 1, 4);
}

void glClientActiveTexture(GLenum texture)
{
    uint8_t unit;
    FXGL_CTX(gl);
    if (unit_of(gl, texture, &unit))
        gl->client_texture = unit;
}

/* Component k of element i as S15.16.  Integer types are the value itself for
 * positions and texture coordinates and normalised ([-1, 1] or [0, 1]) for colours and
 * normals, as GL converts them. */
static fx_fixed fetch(const fxgl_array *a, uint32_t i, int k, int normalized)
{
    const uint8_t *p = a->base + (size_t)i * (size_t)a->stride;
    switch (a->type) {
    case GL_FIXED: { int32_t v; memcpy(&v, p + 4 * k, 4); return v; }
#if FXGL_CFG_FLOAT
    case GL_FLOAT: { float v; memcpy(&v, p + 4 * k, 4); return fxgl_fixed_of_float(v); }
    case GL_DOUBLE: { double v; memcpy(&v, p + 8 * k, 8); return fxgl_fixed_of_float(v); }
#endif
    case GL_SHORT: {
        int16_t v; memcpy(&v, p + 2 * k, 2);
        /* GL 1.3 2.13: (2c + 1) / (2^16 - 1) for normals and colours */
        return normalized ? (fx_fixed)(((int64_t)v * 2 + 1) * FX_ONE / 65535) : (fx_fixed)(v * FX_ONE);
    }
    case GL_UNSIGNED_SHORT: {
        uint16_t v; memcpy(&v, p + 2 * k, 2);
        return normalized ? (fx_fixed)(((int64_t)v * FX_ONE + 32767) / 65535) : (fx_fixed)((int32_t)v * FX_ONE);
    }
    case GL_BYTE: {
        int8_t v = (int8_t)p[k];
        return normalized ? (fx_fixed)(((int32_t)v * 2 + 1) * FX_ONE / 255) : (fx_fixed)(v * FX_ONE);
    }
    default: /* GL_UNSIGNED_BYTE */
        return normalized ? fixed_of_byte(p[k]) : (fx_fixed)((int32_t)p[k] * FX_ONE);
    }
}

static void array_element(fxgl_context *gl, uint32_t i)
{
    int u, k;
    const fxgl_array *a;
    if (gl->color_array.enabled) {
        a = &gl->color_array;
        for (k = 0; k < 4; k++)
            gl->color[k] = k < a->size ? fetch(a, i, k, 1) : FX_ONE;
    }
    if (gl->normal_array.enabled)
        for (k = 0; k < 3; k++)
            gl->normal[k] = fetch(&gl->normal_array, i, k, 1);
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        a = &gl->texcoord_array[u];
        if (!a->enabled)
            continue;
        for (k = 0; k < 4; k++)
            gl->texcoord[u][k] = k < a->size ? fetch(a, i, k, 0) : (k == 3 ? FX_ONE : 0);
    }
    a = &gl->vertex_array;
    fxgl_emit(gl, fetch(a, i, 0, 0), fetch(a, i, 1, 0), a->size > 2 ? fetch(a, i, 2, 0) : 0,
              a->size > 3 ? fetch(a, i, 3, 0) : FX_ONE);
}

/* ---- primitive assembly ---------------------------------------------------------- */
/* Points and lines need a core with FX_CFG_LINES. */
int fxgl_prim_supported(GLenum mode)
{
    return mode <= GL_POLYGON && (FX_CFG_LINES || mode >= GL_TRIANGLES);
}

void fxgl_begin(fxgl_context *gl, GLenum mode)
{
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (mode > GL_POLYGON) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    gl->prim = (uint16_t)mode;
    gl->batch_count = 0;
    gl->loop_split = 0;
    /* points and lines without FX_CFG_LINES (docs/gl.md) */
    gl->prim_skipped = !fxgl_prim_supported(mode);
    if (gl->prim_skipped)
        fxgl_error(gl, GL_INVALID_OPERATION);
}

void fxgl_emit(fxgl_context *gl, fx_fixed x, fx_fixed y, fx_fixed z, fx_fixed w)
{
    fxgl_vertex *v;
    if (gl->prim_skipped)
        return;
    if (gl->batch_count == FXGL_CFG_BATCH)
        fxgl_flush_batch(gl, 0);
    v = &gl->batch[gl->batch_count++];
    v->position[0] = x; v->position[1] = y; v->position[2] = z; v->position[3] = w;
    memcpy(v->rgba, gl->color, sizeof v->rgba);
    memcpy(v->tex, gl->texcoord, sizeof v->tex);
    memcpy(v->normal, gl->normal, sizeof v->normal);
}

/* Triangles of quads and polygons, each with the vertex GL takes a flat colour from
 * last (GL 1.3 table 2.9: a quad's 4th, a quad strip's (2i + 2)th, a polygon's 1st),
 * cut along the diagonals Mesa's draw module cuts them. */
static uint32_t quad_indices(fxgl_context *gl, uint32_t n)
{
    uint16_t *ix = gl->batch_index;
    uint32_t q, c = 0;
    for (q = 0; q + 3 < n; q += 4) {
        uint16_t a = (uint16_t)q;
        ix[c++] = a; ix[c++] = (uint16_t)(a + 1); ix[c++] = (uint16_t)(a + 3);
        ix[c++] = (uint16_t)(a + 1); ix[c++] = (uint16_t)(a + 2); ix[c++] = (uint16_t)(a + 3);
    }
    return c;
}

static uint32_t quad_strip_indices(fxgl_context *gl, uint32_t n)
{
    uint16_t *ix = gl->batch_index;
    uint32_t q, c = 0;
    for (q = 0; q + 3 < n; q += 2) {
        uint16_t a = (uint16_t)q;
        ix[c++] = (uint16_t)(a + 2); ix[c++] = a; ix[c++] = (uint16_t)(a + 3);
        ix[c++] = a; ix[c++] = (uint16_t)(a + 1); ix[c++] = (uint16_t)(a + 3);
    }
    return c;
}

static uint32_t polygon_indices(fxgl_context *gl, uint32_t n)
{
    uint16_t *ix = gl->batch_index;
    uint32_t i, c = 0;
    for (i = 1; i + 1 < n; i++) {
        ix[c++] = (uint16_t)i; ix[c++] = (uint16_t)(i + 1); ix[c++] = 0;
    }
    return c;
}

static void set_core_arrays(fxgl_context *gl, uint32_t n)
{
    int u;
    const int32_t stride = (int32_t)sizeof(fxgl_vertex);
    fx_vertex_array(&gl->fx, 4, FX_FIXED_TYPE, stride, n, FX_ONE, gl->batch[0].position);
    fx_color_array(&gl->fx, 4, FX_FIXED_TYPE, stride, n, gl->batch[0].rgba);
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        fx_texcoord_array(&gl->fx, (uint8_t)u, 4, FX_FIXED_TYPE, stride, n, FX_ONE, gl->batch[0].tex[u]);
    fx_normal_array(&gl->fx, FX_FIXED_TYPE, stride, n, FX_ONE, gl->batch[0].normal);
}

/* The fewest vertices a piece of the primitive draws anything with. */
static uint32_t min_vertices(GLenum prim)
{
    return prim == GL_POINTS ? 1u : (prim <= GL_LINE_STRIP ? 2u : 3u);
}

static void draw_batch(fxgl_context *gl, uint32_t n)
{
    uint32_t count = 0;
    if (n < min_vertices(gl->prim))
        return;
    fxgl_bind_units(gl);
    set_core_arrays(gl, n);
    switch (gl->prim) {
#if FX_CFG_LINES
    case GL_POINTS: fx_draw_arrays(&gl->fx, FX_POINTS, 0, n); return;
    case GL_LINES: fx_draw_arrays(&gl->fx, FX_LINES, 0, n - n % 2); return;
    case GL_LINE_STRIP: fx_draw_arrays(&gl->fx, FX_LINE_STRIP, 0, n); return;
    case GL_LINE_LOOP:   /* in pieces, strips; fxgl_flush_batch closes it */
        fx_draw_arrays(&gl->fx, gl->loop_split ? FX_LINE_STRIP : FX_LINE_LOOP, 0, n);
        return;
#endif
    case GL_TRIANGLES: fx_draw_arrays(&gl->fx, FX_TRIANGLES, 0, n - n % 3); return;
    case GL_TRIANGLE_STRIP: fx_draw_arrays(&gl->fx, FX_TRIANGLE_STRIP, 0, n); return;
    case GL_TRIANGLE_FAN: fx_draw_arrays(&gl->fx, FX_TRIANGLE_FAN, 0, n); return;
    case GL_QUADS: count = quad_indices(gl, n); break;
    case GL_QUAD_STRIP: count = quad_strip_indices(gl, n); break;
    default: count = polygon_indices(gl, n); break;
    }
    if (count)
        fx_draw_elements(&gl->fx, FX_TRIANGLES, count, FX_UNSIGNED_SHORT, gl->batch_index);
}

/* A line loop longer than a batch: its pieces are strips, and the last piece ends with
 * the segment back to the loop's first vertex.  (The stipple counter starts again at
 * each piece: a limitation, docs/gl.md.) */
static void close_loop(fxgl_context *gl, uint32_t n)
{
    gl->batch[0] = gl->batch[n - 1];
    gl->batch[1] = gl->loop_first;
    set_core_arrays(gl, 2);
    fx_draw_arrays(&gl->fx, FX_LINES, 0, 2);
}

void fxgl_flush_batch(fxgl_context *gl, int at_end)
{
    uint32_t n = gl->batch_count;
    if (gl->prim == GL_LINE_LOOP && !at_end && !gl->loop_split && n > 0) {
        gl->loop_first = gl->batch[0];
        gl->loop_split = 1;
    }
    draw_batch(gl, n);
    gl->batch_count = 0;
    if (gl->prim == GL_LINE_LOOP && at_end && gl->loop_split && n > 0)
        close_loop(gl, n);
    if (at_end || n < min_vertices(gl->prim))
        return;
    switch (gl->prim) {
    case GL_LINE_STRIP: case GL_LINE_LOOP:
        gl->batch[0] = gl->batch[n - 1];
        gl->batch_count = 1;
        break;
    case GL_TRIANGLE_STRIP: case GL_QUAD_STRIP:
        /* the batch holds an even count, so the strip's winding carries on */
        gl->batch[0] = gl->batch[n - 2];
        gl->batch[1] = gl->batch[n - 1];
        gl->batch_count = 2;
        break;
    case GL_TRIANGLE_FAN: case GL_POLYGON:
        gl->batch[1] = gl->batch[n - 1];
        gl->batch_count = 2;
        break;
    default:
        break;
    }
}

void fxgl_end(fxgl_context *gl)
{
    if (gl->prim == FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (!gl->prim_skipped)
        fxgl_flush_batch(gl, 1);
    gl->prim = FXGL_NO_PRIM;
    gl->prim_skipped = 0;
    /* the core's current normal is the last one given, as GL's */
    fx_normal(&gl->fx, gl->normal[0], gl->normal[1], gl->normal[2]);
}

/* Sets each enabled array's base for a draw reading elements 0..max_index: its pointer,
 * or the offset into its buffer object, whose size every read must stay within.  0 when
 * an enabled array has no memory or would read past its buffer (GL_INVALID_OPERATION:
 * nothing is drawn). */
static int resolve(fxgl_array *a, const fxgl_context *gl, uint32_t max_index)
{
    const fxgl_buffer_object *b = fxgl_buffer(gl, a->buffer);
    uint64_t offset, end;
    if (!a->enabled)
        return 1;
    if (!b) {
        a->base = (const uint8_t *)a->pointer;
        return a->base != NULL;
    }
    offset = (uint64_t)(uintptr_t)a->pointer;
    end = offset + (uint64_t)max_index * (uint64_t)a->stride + (uint64_t)a->size * (uint64_t)type_bytes(a->type);
    a->base = b->data ? (const uint8_t *)b->data + offset : NULL;
    return b->data && end <= b->bytes;
}

static int resolve_arrays(fxgl_context *gl, uint32_t max_index)
{
    int u, ok = resolve(&gl->vertex_array, gl, max_index) && resolve(&gl->color_array, gl, max_index) &&
                resolve(&gl->normal_array, gl, max_index);
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        ok = ok && resolve(&gl->texcoord_array[u], gl, max_index);
    if (!ok)
        fxgl_error(gl, GL_INVALID_OPERATION);
    return ok;
}

static int draw_ok(fxgl_context *gl, GLenum mode, GLsizei count)
{
    if (count < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return 0;
    }
    if (mode > GL_POLYGON) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return 0;
    }
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return 0;
    }
    return gl->vertex_array.enabled;
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    GLsizei i;
    FXGL_CTX(gl);
    if (first < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (!draw_ok(gl, mode, count) || count == 0 ||
        !resolve_arrays(gl, (uint32_t)first + (uint32_t)count - 1u))
        return;
    fxgl_begin(gl, mode);
    for (i = 0; i < count; i++)
        array_element(gl, (uint32_t)first + (uint32_t)i);
    fxgl_end(gl);
}

static uint32_t index_at(GLenum type, const uint8_t *indices, GLsizei i)
{
    uint16_t v16;
    uint32_t v32;
    if (type == GL_UNSIGNED_BYTE)
        return indices[i];
    if (type == GL_UNSIGNED_SHORT) {
        memcpy(&v16, indices + 2 * i, 2);
        return v16;
    }
    memcpy(&v32, indices + 4 * i, 4);
    return v32;
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    GLsizei i;
    uint32_t max_index = 0, size;
    const uint8_t *ix = (const uint8_t *)indices;
    const fxgl_buffer_object *b;
    FXGL_CTX(gl);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (!draw_ok(gl, mode, count) || count == 0)
        return;
    size = type == GL_UNSIGNED_BYTE ? 1u : type == GL_UNSIGNED_SHORT ? 2u : 4u;
    b = fxgl_buffer(gl, gl->element_buffer);
    if (b) {    /* indices is an offset into the element buffer */
        uint64_t offset = (uint64_t)(uintptr_t)indices;
        if (!b->data || offset + (uint64_t)count * size > b->bytes) {
            fxgl_error(gl, GL_INVALID_OPERATION);
            return;
        }
        ix = (const uint8_t *)b->data + offset;
    }
    if (!ix) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    for (i = 0; i < count; i++) {
        uint32_t v = index_at(type, ix, i);
        max_index = v > max_index ? v : max_index;
    }
    if (!resolve_arrays(gl, max_index))
        return;
    fxgl_begin(gl, mode);
    for (i = 0; i < count; i++)
        array_element(gl, index_at(type, ix, i));
    fxgl_end(gl);
}

void glArrayElement(GLint i)
{
    FXGL_CTX(gl);
    if (i < 0) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (gl->vertex_array.enabled && resolve_arrays(gl, (uint32_t)i))
        array_element(gl, (uint32_t)i);
}

void glGetPointerv(GLenum pname, GLvoid **params)
{
    const fxgl_array *a;
    FXGL_CTX(gl);
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: a = &gl->vertex_array; break;
    case GL_NORMAL_ARRAY_POINTER: a = &gl->normal_array; break;
    case GL_COLOR_ARRAY_POINTER: a = &gl->color_array; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: a = &gl->texcoord_array[gl->client_texture]; break;
    default: fxgl_error(gl, GL_INVALID_ENUM); return;
    }
    *params = (GLvoid *)(uintptr_t)a->pointer;
}
