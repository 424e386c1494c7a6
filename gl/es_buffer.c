/* libfixel-gl: buffer objects (OpenGL ES 1.1, GL 1.5), integer only.  Their bytes are
 * copied into the pool at glBufferData; array pointers given while a GL_ARRAY_BUFFER is
 * bound are offsets into it, and draws check every read against the buffer's size. */
#include <string.h>
#include "fxgl_internal.h"

static fxgl_buffer_object *find_buffer(fxgl_context *gl, GLuint name)
{
    int i;
    for (i = 0; i < FXGL_CFG_BUFFERS; i++)
        if (gl->buffers[i].used && gl->buffers[i].name == name)
            return &gl->buffers[i];
    return NULL;
}

/* The binding point of target, NULL (GL_INVALID_ENUM set) when it is none. */
static uint8_t *binding(fxgl_context *gl, GLenum target)
{
    if (target == GL_ARRAY_BUFFER)
        return &gl->array_buffer;
    if (target == GL_ELEMENT_ARRAY_BUFFER)
        return &gl->element_buffer;
    fxgl_error(gl, GL_INVALID_ENUM);
    return NULL;
}

const fxgl_buffer_object *fxgl_buffer(const fxgl_context *gl, uint8_t slot)
{
    return slot ? &gl->buffers[slot - 1] : NULL;
}

void glGenBuffers(GLsizei n, GLuint *buffers)
{
    GLsizei i;
    FXGL_CTX(gl);
    if (n < 0 || (n > 0 && !buffers)) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (gl->next_buffer_name == 0)
        gl->next_buffer_name = 1;
    for (i = 0; i < n; i++) {
        while (find_buffer(gl, gl->next_buffer_name))
            gl->next_buffer_name++;
        buffers[i] = gl->next_buffer_name++;
    }
}

void glBindBuffer(GLenum target, GLuint buffer)
{
    fxgl_buffer_object *b;
    uint8_t *point;
    int i;
    FXGL_CTX(gl);
    point = binding(gl, target);
    if (!point)
        return;
    if (buffer == 0) {
        *point = 0;
        return;
    }
    b = find_buffer(gl, buffer);
    for (i = 0; !b && i < FXGL_CFG_BUFFERS; i++)
        if (!gl->buffers[i].used) {
            b = &gl->buffers[i];
            memset(b, 0, sizeof *b);
            b->used = 1;
            b->name = buffer;
            b->usage = GL_STATIC_DRAW;
        }
    if (!b) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    *point = (uint8_t)(b - gl->buffers + 1);
}

GLboolean glIsBuffer(GLuint buffer)
{
    fxgl_context *gl = fxgl_current_context;
    return (GLboolean)(gl && buffer && find_buffer(gl, buffer));
}

static void detach(fxgl_array *a, uint8_t slot)
{
    if (a->buffer == slot) {
        a->buffer = 0;
        a->pointer = NULL;
    }
}

void glDeleteBuffers(GLsizei n, const GLuint *buffers)
{
    GLsizei i;
    FXGL_CTX(gl);
    if (n < 0 || (n > 0 && !buffers)) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    for (i = 0; i < n; i++) {
        fxgl_buffer_object *b = buffers[i] ? find_buffer(gl, buffers[i]) : NULL;
        uint8_t slot;
        int u;
        if (!b)
            continue;
        slot = (uint8_t)(b - gl->buffers + 1);
        /* GL: deleting a bound buffer unbinds it; arrays using it point nowhere */
        if (gl->array_buffer == slot) gl->array_buffer = 0;
        if (gl->element_buffer == slot) gl->element_buffer = 0;
        detach(&gl->vertex_array, slot);
        detach(&gl->color_array, slot);
        detach(&gl->normal_array, slot);
        for (u = 0; u < FX_TEXTURE_UNITS; u++)
            detach(&gl->texcoord_array[u], slot);
        fxgl_pool_release(gl, b->data, b->capacity);
        memset(b, 0, sizeof *b);
    }
}

static fxgl_buffer_object *bound_buffer(fxgl_context *gl, GLenum target)
{
    uint8_t *point = binding(gl, target);
    if (!point)
        return NULL;
    if (!*point) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return NULL;
    }
    return &gl->buffers[*point - 1];
}

void glBufferData(GLenum target, GLsizeiptr size, const GLvoid *data, GLenum usage)
{
    fxgl_buffer_object *b;
    FXGL_CTX(gl);
    if (usage != GL_STATIC_DRAW && usage != GL_DYNAMIC_DRAW && usage != GL_STREAM_DRAW) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (size < 0 || (uint64_t)size > UINT32_MAX) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    b = bound_buffer(gl, target);
    if (!b)
        return;
    if (!b->data || b->capacity < (uint32_t)size) {
        void *mem = fxgl_pool_alloc(gl, (uint32_t)size);
        if (!mem) {
            fxgl_error(gl, GL_OUT_OF_MEMORY);    /* the buffer keeps its old contents */
            return;
        }
        fxgl_pool_release(gl, b->data, b->capacity);
        b->data = mem;
        b->capacity = (uint32_t)size;
    }
    b->bytes = (uint32_t)size;
    b->usage = (uint16_t)usage;
    if (data)
        memcpy(b->data, data, (size_t)size);
    else if (size)
        memset(b->data, 0, (size_t)size);
}

void glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid *data)
{
    fxgl_buffer_object *b;
    FXGL_CTX(gl);
    b = bound_buffer(gl, target);
    if (!b)
        return;
    if (offset < 0 || size < 0 || (uint64_t)offset + (uint64_t)size > b->bytes || (size && !data)) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (size)
        memcpy((uint8_t *)b->data + offset, data, (size_t)size);
}

void glGetBufferParameteriv(GLenum target, GLenum pname, GLint *params)
{
    fxgl_buffer_object *b;
    FXGL_CTX(gl);
    b = bound_buffer(gl, target);
    if (!b)
        return;
    if (pname == GL_BUFFER_SIZE)
        params[0] = (GLint)b->bytes;
    else if (pname == GL_BUFFER_USAGE)
        params[0] = b->usage;
    else
        fxgl_error(gl, GL_INVALID_ENUM);
}
