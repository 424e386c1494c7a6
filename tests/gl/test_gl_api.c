/* libfixel-gl and libfixel-osmesa on their own (no Mesa): GL errors, glGet, texture
 * objects and the pool, display lists, primitive assembly across batch boundaries, and
 * the OSMesa calls (formats, Y_UP, ROW_LENGTH, depth buffer, refusals).  Built with
 * ASan + UBSan by make gl-test. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/fxgl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures;
#define CHECK(cond) do { if (!(cond)) { printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond); failures++; } } while (0)

#define W 64
#define H 48
static unsigned char px[W * H * 4], px2[W * H * 4];

static OSMesaContext make(GLenum format, GLint depth, GLint stencil, GLint accum, void *buf, GLenum type)
{
    OSMesaContext c = OSMesaCreateContextExt(format, depth, stencil, accum, NULL);
    CHECK(c != NULL);
    CHECK(OSMesaMakeCurrent(c, buf, type, W, H) == GL_TRUE);
    return c;
}

static void errors_and_get(void)
{
    GLint v[4];
    GLfloat m[16];
    OSMesaContext c = make(OSMESA_RGBA, 16, 8, 16, px, GL_UNSIGNED_BYTE);
    CHECK(glGetError() == GL_NO_ERROR);
    glEnable(0x1234);
    glEnable(GL_DEPTH_TEST);            /* the first error is kept until read */
    CHECK(glGetError() == GL_INVALID_ENUM);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);
    glBegin(GL_LINES);                  /* points and lines are the core's (FX_CFG_LINES) */
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0.25f);
    glEnd();
    CHECK(glGetError() == GL_NO_ERROR);
    {
        GLfloat f[2];
        glLineWidth(0.0f);
        CHECK(glGetError() == GL_INVALID_VALUE);
        glLineWidth(2.5f);              /* kept as given; the core rounds it to 3 */
        glPointSize(4.0f);
        glGetFloatv(GL_LINE_WIDTH, f);
        CHECK(f[0] == 2.5f);
        glGetFloatv(GL_POINT_SIZE, f);
        CHECK(f[0] == 4.0f);
        glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, f);
        CHECK(f[0] == 1.0f && f[1] == 64.0f);
        glLineStipple(300, 0x1234);     /* the factor is clamped to 256 */
        glGetIntegerv(GL_LINE_STIPPLE_PATTERN, v);
        CHECK(v[0] == 0x1234);
        glGetIntegerv(GL_LINE_STIPPLE_REPEAT, v);
        CHECK(v[0] == 256);
        glEnable(GL_LINE_STIPPLE);
        CHECK(glIsEnabled(GL_LINE_STIPPLE) == GL_TRUE);
        glDisable(GL_LINE_STIPPLE);
        glLineWidth(1.0f);
        glPointSize(1.0f);
        CHECK(glGetError() == GL_NO_ERROR);
    }
    {   /* every texture environment parameter reads back as set, per unit */
        GLfloat col[4] = { 0.5f, 0.25f, 1.0f, 0.0f }, got[4];
        glGetTexEnviv(GL_TEXTURE_ENV, GL_SRC1_RGB, v);
        CHECK(v[0] == GL_PREVIOUS);                 /* GL's initial value */
        glActiveTexture(GL_TEXTURE1);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_ALPHA, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col);
        CHECK(glGetError() == GL_NO_ERROR);
        glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);     /* refused: kept at 4 */
        CHECK(glGetError() == GL_INVALID_VALUE);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);   /* refused for alpha */
        CHECK(glGetError() != GL_NO_ERROR);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, v);
        CHECK(v[0] == GL_INTERPOLATE);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_SRC2_ALPHA, v);
        CHECK(v[0] == GL_PRIMARY_COLOR);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND1_RGB, v);
        CHECK(v[0] == GL_ONE_MINUS_SRC_ALPHA);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, v);
        CHECK(v[0] == GL_SRC_ALPHA);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, got);
        CHECK(got[0] == 4.0f);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got);
        CHECK(got[0] == 0.5f && got[1] == 0.25f && got[2] == 1.0f && got[3] == 0.0f);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v);
        CHECK(v[0] == GL_COMBINE);
        glActiveTexture(GL_TEXTURE0);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, v);
        CHECK(v[0] == GL_MODULATE);                 /* unit 0 untouched */
        glGetTexEnviv(GL_TEXTURE_ENV, GL_FOG_COLOR, v);
        CHECK(glGetError() == GL_INVALID_ENUM);
        glActiveTexture(GL_TEXTURE1);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
        glActiveTexture(GL_TEXTURE0);
        CHECK(glGetError() == GL_NO_ERROR);
    }
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glInitNames();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    {
        GLfloat d[4], spec[4] = { 0.5f, 0.25f, 0.125f, 1.0f };
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, d);     /* light 0's default diffuse is white */
        CHECK(d[0] == 1.0f && d[3] == 1.0f);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glGetMaterialfv(GL_FRONT, GL_SPECULAR, d);
        CHECK(d[0] == 0.5f && d[1] == 0.25f && d[2] == 0.125f);
        glGetMaterialfv(GL_BACK, GL_SPECULAR, d);
        CHECK(d[0] == 0.0f);
    }
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[0] == 0 && v[1] == 0 && v[2] == W && v[3] == H);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, v);
    CHECK(v[0] == 2048);
    glGetIntegerv(GL_STENCIL_BITS, v);
    CHECK(v[0] == 8);
    glGetIntegerv(GL_DEPTH_BITS, v);
    CHECK(v[0] == 24);                  /* 16 with a stencil buffer is 24, as OSMesa */
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.0f, 2.5f, -3.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    CHECK(m[12] == 1.0f && m[13] == 2.5f && m[14] == -3.0f && m[15] == 1.0f);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, m);
    CHECK(m[0] == 0.25f && m[1] == 0.5f && m[2] == 0.75f && m[3] == 1.0f);
    glGetIntegerv(0x9999, v);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glViewport(0, 0, -1, 4);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[2] == W);                   /* the failed call changed nothing */
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(px[0] == 64 && px[1] == 128 && px[2] == 191 && px[3] == 255);
    CHECK(strcmp((const char *)glGetString(GL_VERSION), "1.3 fixel") == 0);
    OSMesaDestroyContext(c);
    CHECK(OSMesaGetCurrentContext() == NULL);
}

static void textures(void)
{
    GLuint t[3];
    static unsigned char texels[8 * 8 * 4];
    GLint bound;
    OSMesaContext c = make(OSMESA_RGBA, 0, 0, 0, px, GL_UNSIGNED_BYTE);
    glGenTextures(3, t);
    CHECK(t[0] != t[1] && t[1] != t[2] && t[0] != 0);
    CHECK(glIsTexture(t[0]) == GL_FALSE);     /* a name is an object once bound */
    glBindTexture(GL_TEXTURE_2D, t[1]);
    CHECK(glIsTexture(t[1]) == GL_TRUE);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    CHECK(bound == (GLint)t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    CHECK(glGetError() == GL_INVALID_VALUE);  /* borders: none */
    {   /* INTENSITY: the core's FX_I8, (I, I, I, I) from the source's red */
        static const unsigned char grey[4] = { 128, 7, 9, 11 };
        glBindTexture(GL_TEXTURE_2D, t[2]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, grey);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
        glDisable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glFinish();
        CHECK(px[0] == 128 && px[1] == 128 && px[2] == 128 && px[3] == 128);
        glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, grey);
        CHECK(glGetError() == GL_INVALID_OPERATION);   /* a level of another format */
        glBindTexture(GL_TEXTURE_2D, t[1]);
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_FLOAT, texels);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    CHECK(glGetError() == GL_NO_ERROR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &bound);
    CHECK(bound == GL_MIRRORED_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &bound);
    CHECK(bound == GL_LINEAR_MIPMAP_NEAREST);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &bound);
    CHECK(bound == GL_REPEAT);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &bound);
    CHECK(bound == 8);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &bound);
    CHECK(bound == 0);
    glDeleteTextures(1, &t[1]);
    CHECK(glIsTexture(t[1]) == GL_FALSE);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    CHECK(bound == 0);                        /* deleting the bound object binds 0 */
    OSMesaDestroyContext(c);
}

/* Depth textures (GL 1.4): copies of the depth buffer, the compare parameters and the
 * refusals (colour copies, depth data for a colour texture). */
static void depth_textures(void)
{
    static unsigned short d16[4 * 4];
    GLuint t;
    GLint v;
    OSMesaContext c = make(OSMESA_RGBA, 16, 0, 0, px, GL_UNSIGNED_BYTE);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    CHECK(glGetError() == GL_INVALID_OPERATION);       /* colour copies: not implemented */
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0);
    CHECK(glGetError() == GL_NO_ERROR);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    CHECK(v == 4);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 0, 0, 4, 4);
    CHECK(glGetError() == GL_INVALID_VALUE);           /* beyond the level */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 0, 0, 2, 2);
    CHECK(glGetError() == GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, d16);
    CHECK(glGetError() == GL_INVALID_OPERATION);       /* depth data for a colour texture */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d16);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 4, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, d16);
    CHECK(glGetError() == GL_NO_ERROR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_ADD);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    CHECK(glGetError() == GL_NO_ERROR);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v);
    CHECK(v == GL_COMPARE_R_TO_TEXTURE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &v);
    CHECK(v == GL_GEQUAL);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
    CHECK(v == GL_ALPHA);
    OSMesaDestroyContext(c);
}

/* A caller pool too small for a texture: GL_OUT_OF_MEMORY, the object stays as it was. */
static void pool_limits(void)
{
    static fxgl_context gl;
    static unsigned char pool[512], color[16 * 16 * 4], texels[16 * 16 * 4];
    fx_buffer b;
    GLuint t = 5;
    fxgl_context *before = fxgl_current();
    fxgl_init(&gl, pool, sizeof pool);
    CHECK(fx_buffer_init(&b, FX_RGBA8888, 16, 16, color, sizeof color) == FX_NO_ERROR);
    fxgl_attach(&gl, &b, NULL, NULL, NULL);
    fxgl_make_current(&gl);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    CHECK(glGetError() == GL_NO_ERROR);       /* 256 bytes fit */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    CHECK(glGetError() == GL_OUT_OF_MEMORY);  /* 1024 do not */
    CHECK(gl.pool_used <= sizeof pool);
    fxgl_make_current(before);
}

/* Draws a long strip, fan and polygon (several batches each) and the same
 * triangles one by one: the images must be identical (batch carry, winding, culling). */
static void draw_long(GLenum mode, int n, int as_triangles)
{
    int i;
    double x[400], y[400];
    for (i = 0; i < n; i++) {
        double a = 2.0 * 3.14159265358979 * i / n;
        if (mode == GL_TRIANGLE_FAN || mode == GL_POLYGON) {
            x[i] = i == 0 ? 0.0 : 0.9 * cos(a);
            y[i] = i == 0 ? 0.0 : 0.9 * sin(a);
        } else {
            x[i] = -0.95 + 1.9 * (double)(i / 2) / (double)(n / 2);
            y[i] = (i & 1) ? -0.4 + 0.2 * cos(a * 3) : 0.4 + 0.2 * sin(a * 5);   /* counter-clockwise */
        }
    }
    if (!as_triangles) {
        glBegin(mode);
        for (i = 0; i < n; i++) {
            glColor3f((float)(i % 7) / 28.0f, (float)(i % 5) / 20.0f, 0.125f);
            glVertex2d(x[i], y[i]);
        }
        glEnd();
        return;
    }
    glBegin(GL_TRIANGLES);
    for (i = 0; i + 2 < n; i++) {
        int v[3], k;
        if (mode == GL_TRIANGLE_STRIP) {
            v[0] = (i & 1) ? i + 1 : i; v[1] = (i & 1) ? i : i + 1; v[2] = i + 2;
        } else {
            v[0] = mode == GL_POLYGON ? i + 1 : 0; v[1] = mode == GL_POLYGON ? i + 2 : i + 1;
            v[2] = mode == GL_POLYGON ? 0 : i + 2;
        }
        for (k = 0; k < 3; k++) {
            glColor3f((float)(v[k] % 7) / 28.0f, (float)(v[k] % 5) / 20.0f, 0.125f);
            glVertex2d(x[v[k]], y[v[k]]);
        }
    }
    glEnd();
}

static void batches(void)
{
    static const GLenum modes[3] = { GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_POLYGON };
    int m, shade;
    OSMesaContext c = make(OSMESA_RGBA, 0, 0, 0, px, GL_UNSIGNED_BYTE);
    OSMesaContext c2 = make(OSMESA_RGBA, 0, 0, 0, px2, GL_UNSIGNED_BYTE);
    for (shade = 0; shade < 2; shade++)
        for (m = 0; m < 3; m++) {
            int k;
            for (k = 0; k < 2; k++) {
                OSMesaMakeCurrent(k ? c2 : c, k ? px2 : px, GL_UNSIGNED_BYTE, W, H);
                glShadeModel(shade ? GL_FLAT : GL_SMOOTH);
                glEnable(GL_CULL_FACE);
                /* additive: a triangle drawn twice or missed changes the image */
                glEnable(GL_BLEND);
                glBlendFunc(GL_ONE, GL_ONE);
                glClear(GL_COLOR_BUFFER_BIT);
                draw_long(modes[m], 301, k);
                glFinish();
            }
            CHECK(glGetError() == GL_NO_ERROR);
            if (memcmp(px, px2, sizeof px) != 0)
                printf("FAIL batches: mode 0x%x shade %d differs from its triangles\n", modes[m], shade);
            failures += memcmp(px, px2, sizeof px) != 0;
        }
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(c2);
}

/* Vertex e of an n-vertex ring, with a colour of its own. */
static void ring_vertex(int e, int n)
{
    double a = 2.0 * 3.14159265358979 * e / n;
    glColor3f((float)(e % 7) / 28.0f, (float)(e % 5) / 20.0f, 0.125f);
    glVertex2d(0.9 * cos(a) * (0.6 + 0.4 * cos(a * 7)), 0.9 * sin(a));
}

/* A 301-vertex line strip and loop (several batches: the strip's carried vertex, the
 * loop's closing segment) against the same segments as GL_LINES, added up: a segment
 * drawn twice or missed changes the image. */
static void long_lines(void)
{
    static const GLenum modes[2] = { GL_LINE_STRIP, GL_LINE_LOOP };
    OSMesaContext c = make(OSMESA_RGBA, 0, 0, 0, px, GL_UNSIGNED_BYTE);
    OSMesaContext c2 = make(OSMESA_RGBA, 0, 0, 0, px2, GL_UNSIGNED_BYTE);
    int m, k, i, n = 301;
    for (m = 0; m < 2; m++) {
        for (k = 0; k < 2; k++) {
            OSMesaMakeCurrent(k ? c2 : c, k ? px2 : px, GL_UNSIGNED_BYTE, W, H);
            glShadeModel(GL_FLAT);
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(k ? GL_LINES : modes[m]);
            if (!k)
                for (i = 0; i < n; i++) ring_vertex(i, n);
            else
                for (i = 0; i < (m == 0 ? n - 1 : n); i++) {
                    ring_vertex(i, n);
                    ring_vertex((i + 1) % n, n);
                }
            glEnd();
            glFinish();
        }
        CHECK(glGetError() == GL_NO_ERROR);
        if (memcmp(px, px2, sizeof px) != 0)
            printf("FAIL long_lines: mode 0x%x differs from its segments\n", modes[m]);
        failures += memcmp(px, px2, sizeof px) != 0;
    }
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(c2);
}

/* glPushAttrib / glPopAttrib: the groups in the mask come back, the others keep their
 * changes; the same scene drawn before and after a push, changes and a pop is the same
 * image; the stack's limits. */
static void scene_for_attrib(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.9f, -0.9f, 0.5f);
    glVertex3f(0.9f, -0.5f, -0.5f);
    glVertex3f(0.0f, 0.9f, 0.0f);
    glEnd();
    glFinish();
}

static void attrib_stack(void)
{
    GLint v[4];
    GLfloat f[4];
    int i;
    OSMesaContext c = make(OSMESA_RGBA, 16, 0, 0, px, GL_UNSIGNED_BYTE);
    OSMesaContext c2 = make(OSMESA_RGBA, 16, 0, 0, px2, GL_UNSIGNED_BYTE);
    OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, W, H);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.5f, 0.25f, 0.5f);
    glClearColor(0.0f, 0.0f, 0.25f, 1.0f);
    scene_for_attrib();
    OSMesaMakeCurrent(c2, px2, GL_UNSIGNED_BYTE, W, H);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.5f, 0.25f, 0.5f);
    glClearColor(0.0f, 0.0f, 0.25f, 1.0f);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, v);
    CHECK(v[0] == 1);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glViewport(0, 0, 4, 4);
    glShadeModel(GL_FLAT);
    glLineWidth(5.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPopAttrib();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glIsEnabled(GL_BLEND) == GL_TRUE && glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
    glGetIntegerv(GL_BLEND_DST, v);
    CHECK(v[0] == GL_ONE_MINUS_SRC_ALPHA);
    glGetIntegerv(GL_DEPTH_FUNC, v);
    CHECK(v[0] == GL_LESS);
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[2] == W && v[3] == H);
    glGetFloatv(GL_CURRENT_COLOR, f);
    CHECK(f[0] == 1.0f && f[1] == 0.5f && f[3] == 0.5f);
    glGetFloatv(GL_LINE_WIDTH, f);
    CHECK(f[0] == 1.0f);
    glGetIntegerv(GL_SHADE_MODEL, v);
    CHECK(v[0] == GL_SMOOTH);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v);
    CHECK(v[0] == GL_MODULATE);
    scene_for_attrib();
    if (memcmp(px, px2, sizeof px) != 0)
        printf("FAIL attrib_stack: the scene after glPopAttrib differs\n");
    failures += memcmp(px, px2, sizeof px) != 0;
    /* only the groups pushed come back */
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_GREATER);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glPopAttrib();
    glGetIntegerv(GL_DEPTH_FUNC, v);
    CHECK(v[0] == GL_LESS && glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
    CHECK(glIsEnabled(GL_CULL_FACE) == GL_TRUE);
    glDisable(GL_CULL_FACE);
    /* limits */
    glPopAttrib();
    CHECK(glGetError() == GL_STACK_UNDERFLOW);
    for (i = 0; i < 16; i++)
        glPushAttrib(GL_CURRENT_BIT);
    CHECK(glGetError() == GL_NO_ERROR);
    glPushAttrib(GL_CURRENT_BIT);
    CHECK(glGetError() == GL_STACK_OVERFLOW);
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, v);
    CHECK(v[0] == 16);
    for (i = 0; i < 16; i++)
        glPopAttrib();
    CHECK(glGetError() == GL_NO_ERROR);
    glBegin(GL_TRIANGLES);
    glPushAttrib(GL_CURRENT_BIT);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(c2);
}

static void lists(void)
{
    GLuint l;
    OSMesaContext c = make(OSMESA_RGBA, 0, 0, 0, px, GL_UNSIGNED_BYTE);
    l = glGenLists(2);
    glNewList(l, GL_COMPILE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(-1.0f, -1.0f, 0.0f, 1.0f);
    glEndList();
    glNewList(l + 1, GL_COMPILE);
    glCallList(l);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glCallList(l);
    glEndList();
    glFinish();
    CHECK(px[0] == 0);                      /* GL_COMPILE drew nothing */
    glCallList(l + 1);
    glFinish();
    CHECK(px[0] == 255 && px[4 * (W - 1)] == 255);   /* both halves */
    glNewList(l, GL_COMPILE);
    glNewList(l + 1, GL_COMPILE);
    CHECK(glGetError() == GL_INVALID_OPERATION);      /* no nesting of glNewList */
    glEndList();
    glDeleteLists(l, 2);
    CHECK(glIsList(l) == GL_FALSE && glIsList(l + 1) == GL_FALSE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    CHECK(glGetError() == GL_INVALID_OPERATION);      /* enabled arrays without memory */
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glCallLists(2, GL_UNSIGNED_BYTE, NULL);
    CHECK(glGetError() == GL_INVALID_VALUE);
    {   /* glClearColor, glClear, glViewport, glFog, glLineWidth recorded, not executed */
        GLint vp[4];
        GLfloat f;
        l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glViewport(1, 2, 3, 4);
        glFogf(GL_FOG_DENSITY, 0.5f);
        glLineWidth(3.0f);
        glEndList();
        glFinish();
        glGetIntegerv(GL_VIEWPORT, vp);
        glGetFloatv(GL_FOG_DENSITY, &f);
        CHECK(px[1] == 0 && vp[2] == W && f == 1.0f);   /* nothing ran at compile time */
        glCallList(l);
        glFinish();
        glGetIntegerv(GL_VIEWPORT, vp);
        glGetFloatv(GL_FOG_DENSITY, &f);
        CHECK(px[1] == 255 && px[4 * (W * H - 1) + 1] == 255);
        CHECK(vp[0] == 1 && vp[1] == 2 && vp[2] == 3 && vp[3] == 4 && f == 0.5f);
        glGetFloatv(GL_LINE_WIDTH, &f);
        CHECK(f == 3.0f);
        CHECK(glGetError() == GL_NO_ERROR);
        glDeleteLists(l, 1);
    }
    OSMesaDestroyContext(c);
}

static void osmesa_formats(void)
{
    static unsigned char rows[W * H * 4 + W * 4];
    static unsigned short rgb565[W * H];
    GLint v, w, h, bpv;
    void *depth;
    OSMesaContext c;
    CHECK(OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 0, 0, 0, NULL) == NULL);
    c = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(c, px, GL_UNSIGNED_SHORT, W, H) == GL_FALSE);   /* wrong type */
    CHECK(OSMesaGetCurrentContext() == NULL);
    CHECK(OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    CHECK(v == W);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    CHECK(v == OSMESA_BGRA);
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* the bottom row red: with Y_UP row 0 of the buffer is the bottom */
    glScissor(0, 0, W, 1);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    CHECK(px[0] == 255 && px[1] == 0 && px[2] == 0);        /* B G R A: blue */
    CHECK(px[4 * W] == 0 && px[4 * W + 1] == 128 && px[4 * W + 2] == 255);
    CHECK(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &depth) == GL_TRUE);
    CHECK(w == W && h == H && bpv == 2 && ((unsigned short *)depth)[0] == 32768);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glFinish();
    CHECK(px[4 * W * (H - 1)] == 255 && px[0] == 0);        /* now the last row is the bottom */
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, W + 1);
    memset(rows, 7, sizeof rows);
    CHECK(OSMesaMakeCurrent(c, rows, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(rows[4 * W] == 7 && rows[4 * (W + 1)] == 255);    /* the padding pixel kept */
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    OSMesaDestroyContext(c);

    c = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(c, rgb565, GL_UNSIGNED_SHORT_5_6_5, W, H) == GL_TRUE);
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(rgb565[0] == 0xF81F);
    OSMesaDestroyContext(c);
}

/* The same mesh from client arrays and from buffer objects gives the same image; reads
 * past a buffer's end are refused. */
static void buffer_objects(void)
{
    static const GLfixed xyz[4 * 3] = { -60000, -60000, 0, 60000, -50000, 0, 50000, 60000, 0, -40000, 30000, 0 };
    static const GLubyte rgba[4 * 4] = { 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255 };
    static const GLushort tri[6] = { 0, 1, 2, 0, 2, 3 };
    GLuint b[2];
    GLint v;
    int k;
    OSMesaContext c = make(OSMESA_RGBA, 0, 0, 0, px, GL_UNSIGNED_BYTE);
    OSMesaContext c2 = make(OSMESA_RGBA, 0, 0, 0, px2, GL_UNSIGNED_BYTE);
    for (k = 0; k < 2; k++) {
        OSMesaMakeCurrent(k ? c2 : c, k ? px2 : px, GL_UNSIGNED_BYTE, W, H);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        if (k) {
            glGenBuffers(2, b);
            glBindBuffer(GL_ARRAY_BUFFER, b[0]);
            glBufferData(GL_ARRAY_BUFFER, sizeof xyz + sizeof rgba, NULL, GL_STATIC_DRAW);
            glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof xyz, xyz);
            glBufferSubData(GL_ARRAY_BUFFER, sizeof xyz, sizeof rgba, rgba);
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
            CHECK(v == (GLint)(sizeof xyz + sizeof rgba));
            glBufferSubData(GL_ARRAY_BUFFER, 4, sizeof xyz + sizeof rgba, xyz);
            CHECK(glGetError() == GL_INVALID_VALUE);
            glVertexPointer(3, GL_FIXED, 0, (const GLvoid *)0);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const GLvoid *)sizeof xyz);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
            glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
            CHECK(v == (GLint)b[0]);
            glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const GLvoid *)0);
            glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const GLvoid *)4);   /* past the end */
            CHECK(glGetError() == GL_INVALID_OPERATION);
            glDrawArrays(GL_TRIANGLE_FAN, 1, 4);                                    /* vertex 4: past */
            CHECK(glGetError() == GL_INVALID_OPERATION);
            glDeleteBuffers(2, b);
            CHECK(glIsBuffer(b[0]) == GL_FALSE);
            glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
            CHECK(v == 0);
            glDrawArrays(GL_TRIANGLES, 0, 3);      /* its arrays point nowhere now */
            CHECK(glGetError() == GL_INVALID_OPERATION);
        } else {
            glVertexPointer(3, GL_FIXED, 0, xyz);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba);
            glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, tri);
        }
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
        glFinish();
    }
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(memcmp(px, px2, sizeof px) == 0);
    CHECK(px[4 * (W / 2 + W * H / 2) + 3] == 255);      /* and something was drawn */
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(c2);
}

/* A paletted texture (OES_compressed_paletted_texture, 4- and 8-bit) draws as the same
 * texture given as RGBA. */
static void paletted(void)
{
    static unsigned char blob[16 * 3 + 8 * 8 / 2], blob8[256 * 2 + 8 * 8], rgba[8 * 8 * 4];
    static const GLenum kinds[2] = { GL_PALETTE4_RGB8_OES, GL_PALETTE8_R5_G6_B5_OES };
    int i, k, pass;
    GLuint t;
    OSMesaContext c = make(OSMESA_RGBA, 0, 0, 0, px, GL_UNSIGNED_BYTE);
    OSMesaContext c2 = make(OSMESA_RGBA, 0, 0, 0, px2, GL_UNSIGNED_BYTE);
    for (i = 0; i < 16; i++) {
        blob[3 * i] = (unsigned char)(i * 16); blob[3 * i + 1] = (unsigned char)(255 - i * 8); blob[3 * i + 2] = 77;
    }
    for (i = 0; i < 256; i++) {
        unsigned short e = (unsigned short)((i & 31) << 11 | ((i * 3) & 63) << 5 | (31 - (i & 31)));
        memcpy(blob8 + 2 * i, &e, 2);
    }
    for (i = 0; i < 64; i++) {
        int idx4 = (i * 7) & 15, idx8 = (i * 37) & 255;
        blob[48 + i / 2] |= (unsigned char)(i & 1 ? idx4 : idx4 << 4);   /* first texel high */
        blob8[512 + i] = (unsigned char)idx8;
    }
    for (k = 0; k < 2; k++) {
        for (i = 0; i < 64; i++) {     /* the expected RGBA texels */
            unsigned char *p = rgba + 4 * i;
            if (k == 0) {
                int idx = (blob[48 + i / 2] >> (i & 1 ? 0 : 4)) & 15;
                memcpy(p, blob + 3 * idx, 3);
            } else {
                unsigned short e;
                memcpy(&e, blob8 + 2 * blob8[512 + i], 2);
                p[0] = (unsigned char)((e >> 11) << 3 | (e >> 13));
                p[1] = (unsigned char)(((e >> 5) & 63) << 2 | ((e >> 9) & 3));
                p[2] = (unsigned char)((e & 31) << 3 | ((e >> 2) & 7));
            }
            p[3] = 255;
        }
        for (pass = 0; pass < 2; pass++) {
            OSMesaMakeCurrent(pass ? c2 : c, pass ? px2 : px, GL_UNSIGNED_BYTE, W, H);
            glGenTextures(1, &t);
            glBindTexture(GL_TEXTURE_2D, t);
            if (pass)
                glCompressedTexImage2D(GL_TEXTURE_2D, 0, kinds[k], 8, 8, 0,
                                       k ? (GLsizei)sizeof blob8 : (GLsizei)sizeof blob, k ? blob8 : blob);
            else
                glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glEnable(GL_TEXTURE_2D);
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_QUADS);
            glTexCoord2f(0, 0); glVertex2f(-0.9f, -0.9f);
            glTexCoord2f(1.5f, 0); glVertex2f(0.9f, -0.8f);
            glTexCoord2f(1.5f, 1.5f); glVertex2f(0.8f, 0.9f);
            glTexCoord2f(0, 1.5f); glVertex2f(-0.9f, 0.8f);
            glEnd();
            glFinish();
            CHECK(glGetError() == GL_NO_ERROR);
        }
        if (memcmp(px, px2, sizeof px) != 0) {
            printf("FAIL paletted: 0x%x differs from its RGBA texture\n", kinds[k]);
            failures++;
        }
    }
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 8, 8, 0, 10, blob);
    CHECK(glGetError() == GL_INVALID_VALUE);        /* the size does not match */
    glCompressedTexImage2D(GL_TEXTURE_2D, -3, GL_PALETTE4_RGB8_OES, 8, 8, 0, (GLsizei)sizeof blob, blob);
    CHECK(glGetError() == GL_INVALID_OPERATION);    /* several levels at once */
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(c2);
}

/* Every state call with an enum outside its set (and a few bad values) sets its error
 * and changes nothing glGet can see. */
#define BAD 0x7777u
static const GLenum watched[] = {
    GL_VIEWPORT, GL_SCISSOR_BOX, GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_COLOR_WRITEMASK,
    GL_SHADE_MODEL, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_MATRIX_MODE, GL_BLEND_SRC,
    GL_BLEND_DST, GL_BLEND_EQUATION, GL_ALPHA_TEST_FUNC, GL_LOGIC_OP_MODE, GL_FOG_MODE,
    GL_ACTIVE_TEXTURE, GL_CLIENT_ACTIVE_TEXTURE, GL_TEXTURE_BINDING_2D, GL_UNPACK_ALIGNMENT,
    GL_PACK_ALIGNMENT, GL_COLOR_CLEAR_VALUE, GL_DEPTH_CLEAR_VALUE, GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX, GL_DEPTH_TEST, GL_BLEND, GL_LIGHTING, GL_TEXTURE_2D,
};

static void snapshot(GLint *out)
{
    size_t i;
    for (i = 0; i < sizeof watched / sizeof watched[0]; i++)
        glGetIntegerv(watched[i], out + 16 * i);
}

static void bad_input(void)
{
    static GLint before[16 * sizeof watched / sizeof watched[0]], after[sizeof before / sizeof before[0]];
    static const GLfloat v4[4] = { 1, 2, 3, 4 };
    static const GLdouble d4[4] = { 1, 2, 3, 4 };
    static unsigned char texels[16];
    int i;
    OSMesaContext c = make(OSMESA_RGBA, 16, 8, 16, px, GL_UNSIGNED_BYTE);
    memset(before, 0, sizeof before);
    memset(after, 0, sizeof after);
    snapshot(before);
#define TRY(call, err) do { call; if (glGetError() != (err)) { \
    printf("FAIL bad_input: %s did not set 0x%x\n", #call, (unsigned)(err)); failures++; } } while (0)
    TRY(glDepthFunc(BAD), GL_INVALID_ENUM);
    TRY(glShadeModel(BAD), GL_INVALID_ENUM);
    TRY(glCullFace(BAD), GL_INVALID_ENUM);
    TRY(glFrontFace(BAD), GL_INVALID_ENUM);
    TRY(glMatrixMode(BAD), GL_INVALID_ENUM);
    TRY(glBlendFunc(BAD, GL_ONE), GL_INVALID_ENUM);
    TRY(glBlendEquation(BAD), GL_INVALID_ENUM);
    TRY(glAlphaFunc(BAD, 0.5f), GL_INVALID_ENUM);
    TRY(glLogicOp(BAD), GL_INVALID_ENUM);
    TRY(glStencilFunc(BAD, 0, 0xFF), GL_INVALID_ENUM);
    TRY(glStencilOp(GL_KEEP, BAD, GL_KEEP), GL_INVALID_ENUM);
    TRY(glFogi(GL_FOG_MODE, (GLint)BAD), GL_INVALID_ENUM);
    TRY(glFogf(GL_FOG_DENSITY, -1.0f), GL_INVALID_VALUE);
    TRY(glActiveTexture(GL_TEXTURE0 + 2), GL_INVALID_ENUM);
    TRY(glClientActiveTexture(BAD), GL_INVALID_ENUM);
    TRY(glBindTexture(BAD, 3), GL_INVALID_ENUM);
    TRY(glPixelStorei(GL_UNPACK_ALIGNMENT, 3), GL_INVALID_VALUE);
    TRY(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)BAD), GL_INVALID_ENUM);
    TRY(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels), GL_INVALID_VALUE);
    TRY(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels), GL_INVALID_VALUE);
    TRY(glLightfv(BAD, GL_DIFFUSE, v4), GL_INVALID_ENUM);
    TRY(glMaterialfv(GL_FRONT, GL_SPOT_DIRECTION, v4), GL_INVALID_ENUM);
    TRY(glLightModelfv(BAD, v4), GL_INVALID_ENUM);
    TRY(glColorMaterial(GL_FRONT, GL_SHININESS), GL_INVALID_ENUM);
    TRY(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)BAD), GL_INVALID_ENUM);
    TRY(glClipPlane(GL_CLIP_PLANE0 + 4, d4), GL_INVALID_ENUM);
    TRY(glEnableClientState(BAD), GL_INVALID_ENUM);
    TRY(glClear(0x1u), GL_INVALID_VALUE);
    TRY(glAccum(BAD, 1.0f), GL_INVALID_ENUM);
    TRY(glDrawArrays(BAD, 0, 3), GL_INVALID_ENUM);
    TRY(glDrawArrays(GL_TRIANGLES, 0, -1), GL_INVALID_VALUE);
    TRY(glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, texels), GL_INVALID_ENUM);
    TRY(glReadPixels(0, 0, 1, 1, BAD, GL_UNSIGNED_BYTE, texels), GL_INVALID_ENUM);
    TRY(glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, texels), GL_INVALID_OPERATION);
    TRY(glCopyPixels(0, 0, 1, 1, BAD), GL_INVALID_ENUM);
    TRY(glNewList(0, GL_COMPILE), GL_INVALID_VALUE);
    TRY(glCallLists(1, BAD, texels), GL_INVALID_ENUM);
    TRY(glGetString(BAD), GL_INVALID_ENUM);
#undef TRY
    snapshot(after);
    for (i = 0; i < (int)(sizeof before / sizeof before[0]); i++)
        if (before[i] != after[i]) {
            printf("FAIL bad_input: glGet 0x%x value %d changed (%d -> %d)\n",
                   (unsigned)watched[i / 16], i % 16, before[i], after[i]);
            failures++;
        }
    OSMesaDestroyContext(c);
}

int main(void)
{
    errors_and_get();
    textures();
    depth_textures();
    pool_limits();
    batches();
    long_lines();
    attrib_stack();
    lists();
    osmesa_formats();
    bad_input();
    buffer_objects();
    paletted();
    if (failures) {
        printf("test_gl_api: %d failures\n", failures);
        return 1;
    }
    printf("test_gl_api: errors, glGet, textures, depth textures, pool, batches, long lines, attribute stack, lists, OSMesa formats, bad input, buffer objects, paletted textures pass\n");
    return 0;
}
