/* libfixel-gl: the OpenGL 1.3 float and double entry points (converted to S15.16 at
 * the boundary), immediate mode, glRasterPos, glDrawPixels, glCopyPixels, glAccum and
 * the GL 1.3 calls fixel does not implement (docs/gl.md).  For hosts and FPU targets;
 * the ES part (es_*.c) does not need this file. */
#include <string.h>
#include "fxgl_internal.h"

#define S15_16_MAX 32767.99998474121
#define S15_16_MIN (-32768.0)

fx_fixed fxgl_fixed_of_float(double v)
{
    double s;
    if (!(v == v))
        return 0;       /* NaN */
    if (v >= S15_16_MAX)
        return INT32_MAX;
    if (v <= S15_16_MIN)
        return INT32_MIN;
    s = v * 65536.0;
    return (fx_fixed)(s >= 0 ? s + 0.5 : s - 0.5);
}

#define X(v) fxgl_fixed_of_float(v)

static double float_of_fixed(fx_fixed v)
{
    return (double)v / 65536.0;
}

/* ---- state with float arguments --------------------------------------------------- */
void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) { glClearColorx(X(r), X(g), X(b), X(a)); }
void glClearDepth(GLclampd depth) { glClearDepthx(X(depth)); }
void glClearDepthf(GLclampf depth) { glClearDepthx(X(depth)); }
void glDepthRange(GLclampd n, GLclampd f) { glDepthRangex(X(n), X(f)); }
void glDepthRangef(GLclampf n, GLclampf f) { glDepthRangex(X(n), X(f)); }
void glAlphaFunc(GLenum func, GLclampf ref) { glAlphaFuncx(func, X(ref)); }
void glPolygonOffset(GLfloat factor, GLfloat units) { glPolygonOffsetx(X(factor), X(units)); }
void glLineWidth(GLfloat width) { glLineWidthx(X(width)); }
void glPointSize(GLfloat size) { glPointSizex(X(size)); }

void glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    FXGL_CTX(gl);
    fx_blend_color(&gl->fx, X(r), X(g), X(b), X(a));
}

void glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    FXGL_CTX(gl);
    fx_clear_accum(&gl->fx, X(r), X(g), X(b), X(a));
}

void glAccum(GLenum op, GLfloat value)
{
    fx_enum o;
    FXGL_CTX(gl);
    switch (op) {
    case GL_ACCUM: o = FX_ACCUM_OP; break;
    case GL_LOAD: o = FX_LOAD; break;
    case GL_RETURN: o = FX_RETURN; break;
    case GL_MULT: o = FX_MULT; break;
    case GL_ADD: o = FX_ADD; break;
    default: fxgl_error(gl, GL_INVALID_ENUM); return;
    }
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    fx_accum(&gl->fx, o, X(value));
}

/* ---- matrices ------------------------------------------------------------------------ */
static void load_or_mult(const GLdouble *md, const GLfloat *mf, int mult)
{
    GLfixed m[16];
    int i;
    if (!md && !mf) {
        if (mult) glMultMatrixx(NULL); else glLoadMatrixx(NULL);
        return;
    }
    for (i = 0; i < 16; i++)
        m[i] = X(md ? md[i] : mf[i]);
    if (mult)
        glMultMatrixx(m);
    else
        glLoadMatrixx(m);
}

void glLoadMatrixf(const GLfloat *m) { load_or_mult(NULL, m, 0); }
void glLoadMatrixd(const GLdouble *m) { load_or_mult(m, NULL, 0); }
void glMultMatrixf(const GLfloat *m) { load_or_mult(NULL, m, 1); }
void glMultMatrixd(const GLdouble *m) { load_or_mult(m, NULL, 1); }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { glTranslatex(X(x), X(y), X(z)); }
void glTranslated(GLdouble x, GLdouble y, GLdouble z) { glTranslatex(X(x), X(y), X(z)); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { glScalex(X(x), X(y), X(z)); }
void glScaled(GLdouble x, GLdouble y, GLdouble z) { glScalex(X(x), X(y), X(z)); }
void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { glRotatex(X(a), X(x), X(y), X(z)); }
void glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { glRotatex(X(a), X(x), X(y), X(z)); }
void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    glFrustumx(X(l), X(r), X(b), X(t), X(n), X(f));
}
void glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f)
{
    glFrustumx(X(l), X(r), X(b), X(t), X(n), X(f));
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    glOrthox(X(l), X(r), X(b), X(t), X(n), X(f));
}
void glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f)
{
    glOrthox(X(l), X(r), X(b), X(t), X(n), X(f));
}

void glClipPlane(GLenum plane, const GLdouble *e)
{
    GLfixed q[4];
    int i;
    if (!e) {
        glClipPlanex(plane, NULL);
        return;
    }
    for (i = 0; i < 4; i++)
        q[i] = X(e[i]);
    glClipPlanex(plane, q);
}

void glClipPlanef(GLenum plane, const GLfloat *e)
{
    GLdouble d[4];
    int i;
    if (!e) {
        glClipPlanex(plane, NULL);
        return;
    }
    for (i = 0; i < 4; i++)
        d[i] = e[i];
    glClipPlane(plane, d);
}

/* ---- immediate mode ------------------------------------------------------------------ */
void glBegin(GLenum mode)
{
    FXGL_CTX(gl);
    fxgl_begin_call(gl, mode);
}

void glEnd(void)
{
    FXGL_CTX(gl);
    fxgl_end_call(gl);
}

static void vertex(double x, double y, double z, double w)
{
    FXGL_CTX(gl);
    fxgl_vertex4x(gl, X(x), X(y), X(z), X(w));
}

void glVertex2f(GLfloat x, GLfloat y) { vertex(x, y, 0, 1); }
void glVertex2i(GLint x, GLint y) { vertex(x, y, 0, 1); }
void glVertex2d(GLdouble x, GLdouble y) { vertex(x, y, 0, 1); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex(x, y, z, 1); }
void glVertex3d(GLdouble x, GLdouble y, GLdouble z) { vertex(x, y, z, 1); }
void glVertex3i(GLint x, GLint y, GLint z) { vertex(x, y, z, 1); }
void glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vertex(x, y, z, w); }
void glVertex2fv(const GLfloat *v) { vertex(v[0], v[1], 0, 1); }
void glVertex3fv(const GLfloat *v) { vertex(v[0], v[1], v[2], 1); }
void glVertex3dv(const GLdouble *v) { vertex(v[0], v[1], v[2], 1); }
void glVertex4fv(const GLfloat *v) { vertex(v[0], v[1], v[2], v[3]); }

void glColor3f(GLfloat r, GLfloat g, GLfloat b) { glColor4x(X(r), X(g), X(b), FX_ONE); }
void glColor3d(GLdouble r, GLdouble g, GLdouble b) { glColor4x(X(r), X(g), X(b), FX_ONE); }
void glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { glColor4x(X(r), X(g), X(b), X(a)); }
void glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) { glColor4x(X(r), X(g), X(b), X(a)); }
void glColor3ub(GLubyte r, GLubyte g, GLubyte b) { glColor4ub(r, g, b, 255); }
void glColor3fv(const GLfloat *v) { glColor3f(v[0], v[1], v[2]); }
void glColor4fv(const GLfloat *v) { glColor4f(v[0], v[1], v[2], v[3]); }
void glColor3ubv(const GLubyte *v) { glColor4ub(v[0], v[1], v[2], 255); }
void glColor4ubv(const GLubyte *v) { glColor4ub(v[0], v[1], v[2], v[3]); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { glNormal3x(X(x), X(y), X(z)); }
void glNormal3d(GLdouble x, GLdouble y, GLdouble z) { glNormal3x(X(x), X(y), X(z)); }
void glNormal3fv(const GLfloat *v) { glNormal3x(X(v[0]), X(v[1]), X(v[2])); }

static void texcoord(GLenum unit, double s, double t, double r, double q)
{
    glMultiTexCoord4x(unit, X(s), X(t), X(r), X(q));
}

void glTexCoord1f(GLfloat s) { texcoord(GL_TEXTURE0, s, 0, 0, 1); }
void glTexCoord2f(GLfloat s, GLfloat t) { texcoord(GL_TEXTURE0, s, t, 0, 1); }
void glTexCoord2d(GLdouble s, GLdouble t) { texcoord(GL_TEXTURE0, s, t, 0, 1); }
void glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) { texcoord(GL_TEXTURE0, s, t, r, 1); }
void glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { texcoord(GL_TEXTURE0, s, t, r, q); }
void glTexCoord2fv(const GLfloat *v) { texcoord(GL_TEXTURE0, v[0], v[1], 0, 1); }
void glMultiTexCoord2f(GLenum u, GLfloat s, GLfloat t) { texcoord(u, s, t, 0, 1); }
void glMultiTexCoord2fv(GLenum u, const GLfloat *v) { texcoord(u, v[0], v[1], 0, 1); }
void glMultiTexCoord4f(GLenum u, GLfloat s, GLfloat t, GLfloat r, GLfloat q) { texcoord(u, s, t, r, q); }

void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2)
{
    glBegin(GL_POLYGON);
    glVertex2f(x1, y1);
    glVertex2f(x2, y1);
    glVertex2f(x2, y2);
    glVertex2f(x1, y2);
    glEnd();
}

void glRecti(GLint x1, GLint y1, GLint x2, GLint y2)
{
    glRectf((GLfloat)x1, (GLfloat)y1, (GLfloat)x2, (GLfloat)y2);
}

/* ---- lights, materials, fog, environments, texgen, parameters ------------------------ */
static int count_of(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: case GL_FOG_COLOR:
    case GL_TEXTURE_ENV_COLOR: case GL_OBJECT_PLANE: case GL_EYE_PLANE: return 4;
    case GL_SPOT_DIRECTION: return 3;
    default: return 1;
    }
}

static void to_fixed(GLenum pname, const GLfloat *p, GLfixed *out)
{
    int i, n = count_of(pname);
    for (i = 0; i < n; i++)
        out[i] = X(p[i]);
}

void glLightfv(GLenum light, GLenum pname, const GLfloat *params)
{
    GLfixed v[4];
    if (!params) {
        glLightxv(light, pname, NULL);
        return;
    }
    to_fixed(pname, params, v);
    glLightxv(light, pname, v);
}
void glLightf(GLenum light, GLenum pname, GLfloat param) { glLightx(light, pname, X(param)); }
void glLighti(GLenum light, GLenum pname, GLint param) { glLightx(light, pname, X(param)); }

void glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    GLfixed v[4];
    if (!params) {
        glMaterialxv(face, pname, NULL);
        return;
    }
    to_fixed(pname, params, v);
    glMaterialxv(face, pname, v);
}
void glMaterialf(GLenum face, GLenum pname, GLfloat param) { glMaterialx(face, pname, X(param)); }
void glMateriali(GLenum face, GLenum pname, GLint param) { glMaterialx(face, pname, X(param)); }

void glLightModelfv(GLenum pname, const GLfloat *params)
{
    GLfixed v[4];
    if (!params) {
        glLightModelxv(pname, NULL);
        return;
    }
    to_fixed(pname, params, v);
    glLightModelxv(pname, v);
}
void glLightModelf(GLenum pname, GLfloat param) { glLightModelx(pname, X(param)); }
void glLightModeli(GLenum pname, GLint param) { glLightModelx(pname, X(param)); }

/* GL_FOG_MODE's value is an enum (passed as is); the others are numbers. */
void glFogf(GLenum pname, GLfloat param)
{
    glFogx(pname, pname == GL_FOG_MODE ? (GLfixed)param : X(param));
}
void glFogi(GLenum pname, GLint param)
{
    glFogx(pname, pname == GL_FOG_MODE ? param : X(param));
}
void glFogfv(GLenum pname, const GLfloat *params)
{
    GLfixed v[4];
    if (!params || pname != GL_FOG_COLOR) {
        if (params)
            glFogf(pname, params[0]);
        else
            glFogxv(pname, NULL);
        return;
    }
    to_fixed(pname, params, v);
    glFogxv(pname, v);
}

void glTexEnvf(GLenum target, GLenum pname, GLfloat param)
{
    FXGL_CTX(gl);
    fxgl_tex_env(gl, target, pname, (GLint)param);
}

void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params)
{
    int32_t v[4];
    int i;
    FXGL_CTX(gl);
    if (!fxgl_get_tex_env(gl, target, pname, v))
        return;
    if (pname == GL_TEXTURE_ENV_COLOR)
        for (i = 0; i < 4; i++)
            params[i] = (GLfloat)float_of_fixed(v[i]);
    else
        params[0] = (GLfloat)v[0];
}

void glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params)
{
    GLfixed v[4];
    if (params && pname == GL_TEXTURE_ENV_COLOR) {
        to_fixed(pname, params, v);
        glTexEnvxv(target, pname, v);
    } else if (params) {
        glTexEnvf(target, pname, params[0]);
    } else {
        glTexEnvxv(target, pname, NULL);
    }
}

void glTexParameterf(GLenum target, GLenum pname, GLfloat param)
{
    glTexParameteri(target, pname, (GLint)param);
}

void glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (!params) {
        glTexParameteriv(target, pname, NULL);
        return;
    }
    glTexParameteri(target, pname, (GLint)params[0]);
}

void glSampleCoverage(GLclampf value, GLboolean invert)
{
    glSampleCoveragex(X(value), invert);
}

void glTexGenfv(GLenum coord, GLenum pname, const GLfloat *params)
{
    GLfixed v[4];
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    if (pname == GL_TEXTURE_GEN_MODE) {
        glTexGeni(coord, pname, (GLint)params[0]);
        return;
    }
    to_fixed(pname, params, v);
    fxgl_texgen_plane(gl, coord, pname, v);
}

/* ---- glGet in float ---------------------------------------------------------------- */
static int get_doubles(GLenum pname, double *out)
{
    int32_t v[16];
    int fixed = 0, n = fxgl_get_raw(pname, v, &fixed), i;
    for (i = 0; i < n; i++)
        out[i] = fixed ? float_of_fixed(v[i]) : (double)v[i];
    return n;
}

void glGetFloatv(GLenum pname, GLfloat *params)
{
    double d[16];
    int n = get_doubles(pname, d), i;
    for (i = 0; i < n; i++)
        params[i] = (GLfloat)d[i];
}

void glGetDoublev(GLenum pname, GLdouble *params)
{
    double d[16];
    int n = get_doubles(pname, d), i;
    for (i = 0; i < n; i++)
        params[i] = d[i];
}

/* ---- raster position and pixel rectangles --------------------------------------------- */
static void mat_vec(const fx_fixed m[16], const double in[4], double out[4])
{
    int r;
    for (r = 0; r < 4; r++)
        out[r] = float_of_fixed(m[r]) * in[0] + float_of_fixed(m[4 + r]) * in[1] +
                 float_of_fixed(m[8 + r]) * in[2] + float_of_fixed(m[12 + r]) * in[3];
}

static void raster_pos(double x, double y, double z, double w)
{
    fx_fixed mv[16], pr[16];
    double obj[4], eye[4], clip[4];
    FXGL_CTX(gl);
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    obj[0] = x; obj[1] = y; obj[2] = z; obj[3] = w;
    fx_get_matrix(&gl->fx, FX_MODELVIEW, mv);
    fx_get_matrix(&gl->fx, FX_PROJECTION, pr);
    mat_vec(mv, obj, eye);
    mat_vec(pr, eye, clip);
    gl->raster_valid = clip[3] > 0 && clip[0] >= -clip[3] && clip[0] <= clip[3] &&
                       clip[1] >= -clip[3] && clip[1] <= clip[3] && clip[2] >= -clip[3] && clip[2] <= clip[3];
    if (!gl->raster_valid)
        return;
    gl->raster[0] = X(gl->viewport[0] + (clip[0] / clip[3] + 1.0) * gl->viewport[2] / 2.0);
    gl->raster[1] = X(gl->viewport[1] + (clip[1] / clip[3] + 1.0) * gl->viewport[3] / 2.0);
    gl->raster[2] = X(float_of_fixed(gl->depth_range[0]) +
                      (clip[2] / clip[3] + 1.0) * float_of_fixed(gl->depth_range[1] - gl->depth_range[0]) / 2.0);
    gl->raster[3] = X(eye[2] < 0 ? -eye[2] : eye[2]);     /* the eye distance, for fog */
}

void glRasterPos2f(GLfloat x, GLfloat y) { raster_pos(x, y, 0, 1); }
void glRasterPos2i(GLint x, GLint y) { raster_pos(x, y, 0, 1); }
void glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) { raster_pos(x, y, z, 1); }

void glPixelZoom(GLfloat xfactor, GLfloat yfactor)
{
    FXGL_CTX(gl);
    gl->zoom[0] = X(xfactor);
    gl->zoom[1] = X(yfactor);
}

/* Draws a bottom-row-first RGBA8888 image at the raster position as one window-space
 * quad textured texel for pixel (NEAREST, REPLACE on unit 0, unit 1 and texgen off):
 * every pixel whose centre falls in the zoomed rectangle takes the texel under it, as
 * GL 1.3 3.6.4 defines, and every fragment operation applies. */
static void draw_image(fxgl_context *gl, int32_t w, int32_t h, const uint8_t *rgba)
{
    fx_texture tex;
    fx_window_vertex v[4];
    int i, u, k;
    fx_fixed x0 = gl->raster[0], y0 = gl->raster[1];
    fx_fixed x1 = x0 + (fx_fixed)(((int64_t)w * gl->zoom[0])), y1 = y0 + (fx_fixed)(((int64_t)h * gl->zoom[1]));
    if (fx_texture_init(&tex, FX_RGBA8888, (uint16_t)w, (uint16_t)h, rgba,
                        (uint32_t)w * (uint32_t)h * 4u) != FX_NO_ERROR) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    fx_texture_filter(&tex, FX_NEAREST, FX_NEAREST);
    fx_texture_wrap(&tex, FX_CLAMP_TO_EDGE, FX_CLAMP_TO_EDGE);
    memset(v, 0, sizeof v);
    for (i = 0; i < 4; i++) {
        int right = i == 1 || i == 2, top = i >= 2;
        v[i].x = right ? x1 : x0;
        v[i].y = top ? y1 : y0;
        v[i].z = gl->raster[2];
        v[i].w = FX_ONE;
        v[i].tex[0][0] = right ? FX_ONE : 0;
        v[i].tex[0][1] = top ? FX_ONE : 0;
        v[i].tex[0][3] = FX_ONE;
        v[i].fog = gl->raster[3];
        for (k = 0; k < 4; k++)
            v[i].rgba[k] = 255;
    }
    for (u = FX_TEXTURE_UNITS - 1; u >= 0; u--) {
        fx_active_texture(&gl->fx, (uint8_t)u);
        for (k = 0; k < 4; k++)
            fx_disable(&gl->fx, (fx_enum)(FX_TEXTURE_GEN_S + k));
        if (u) {
            fx_disable(&gl->fx, FX_TEXTURE_2D);
        } else {
            fx_enable(&gl->fx, FX_TEXTURE_2D);
            fx_bind_texture(&gl->fx, &tex);
            fx_tex_env(&gl->fx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
        }
    }
    fx_draw_window(&gl->fx, FX_TRIANGLE_FAN, v, 4);
    /* the units as the program left them */
    for (u = 0; u < FX_TEXTURE_UNITS; u++) {
        fx_active_texture(&gl->fx, (uint8_t)u);
        if (gl->tex2d_enabled[u])
            fx_enable(&gl->fx, FX_TEXTURE_2D);
        else
            fx_disable(&gl->fx, FX_TEXTURE_2D);
        for (k = 0; k < 4; k++)
            if (gl->texgen_enabled[u] >> k & 1u)
                fx_enable(&gl->fx, (fx_enum)(FX_TEXTURE_GEN_S + k));
    }
    fx_active_texture(&gl->fx, 0);
    fx_tex_env(&gl->fx, FX_TEXTURE_ENV_MODE, (fx_enum)(gl->env_mode[0] == GL_REPLACE ? FX_REPLACE
                                              : gl->env_mode[0] == GL_MODULATE ? FX_MODULATE
                                              : gl->env_mode[0] == GL_DECAL ? FX_DECAL
                                              : gl->env_mode[0] == GL_BLEND ? FX_BLEND
                                              : gl->env_mode[0] == GL_ADD ? FX_ADD : FX_COMBINE));
    fxgl_bind_units(gl);
}

static int pixels_ok(fxgl_context *gl, GLsizei w, GLsizei h)
{
    if (w < 0 || h < 0 || w > FX_MAX_SIZE || h > FX_MAX_SIZE) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return 0;
    }
    if (gl->prim != FXGL_NO_PRIM || gl->zoom[0] <= 0 || gl->zoom[1] <= 0) {
        fxgl_error(gl, GL_INVALID_OPERATION);   /* negative zooms: docs/gl.md */
        return 0;
    }
    return w > 0 && h > 0 && gl->raster_valid;
}

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *pixels)
{
    uint8_t *img;
    uint32_t bytes, row_bytes;
    int32_t x, y;
    FXGL_CTX(gl);
    if (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    row_bytes = fxgl_image_row_bytes(format, type, width, gl->unpack_alignment);
    if (!row_bytes && width > 0) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    if (!pixels_ok(gl, width, height) || !pixels)
        return;
    if (format == GL_RGBA && type == GL_UNSIGNED_BYTE && row_bytes == (uint32_t)width * 4u) {
        draw_image(gl, width, height, (const uint8_t *)pixels);
        return;
    }
    bytes = (uint32_t)width * (uint32_t)height * 4u;
    img = (uint8_t *)fxgl_pool_alloc(gl, bytes);
    if (!img) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    for (y = 0; y < height; y++)
        for (x = 0; x < width; x++)
            fxgl_read_texel(format, type, (const uint8_t *)pixels + (size_t)y * row_bytes, x,
                            img + ((size_t)y * (size_t)width + (size_t)x) * 4u);
    draw_image(gl, width, height, img);
    fxgl_pool_release(gl, img, bytes);
}

void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type)
{
    uint8_t *img;
    uint32_t bytes;
    int32_t i, j;
    FXGL_CTX(gl);
    if (type != GL_COLOR) {
        fxgl_error(gl, type == GL_DEPTH || type == GL_STENCIL ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
        return;
    }
    if (!pixels_ok(gl, width, height))
        return;
    bytes = (uint32_t)width * (uint32_t)height * 4u;
    img = (uint8_t *)fxgl_pool_alloc(gl, bytes);
    if (!img) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    memset(img, 0, bytes);
    for (j = 0; j < height; j++)
        for (i = 0; i < width; i++)
            if (x + i >= 0 && x + i < gl->width && y + j >= 0 && y + j < gl->height)
                fxgl_read_pixel(&gl->color_buffer, x + i, y + j, img + ((size_t)j * (size_t)width + (size_t)i) * 4u);
    draw_image(gl, width, height, img);
    fxgl_pool_release(gl, img, bytes);
}

void glLineStipple(GLint factor, GLushort pattern)
{
    FXGL_CTX(gl);
    fxgl_line_stipple(gl, factor, pattern);
}

/* ---- the attribute stack (glPushAttrib, glPopAttrib) -------------------------------
 * An entry, on the pool: the mask, the entry below, the core's groups (fx_save_state)
 * and the GL layer's mirror of them (attrib_fields, in order). */
typedef struct attrib_entry {
    uint32_t mask;
    uint32_t below;                 /* pool offset + 1 of the entry below, 0 none */
    uint32_t enabled;               /* the glIsEnabled bits (FXGL_CAP_*) */
    fx_saved_state core;
} attrib_entry;

#define MIRROR(groups, f) { (groups), (uint32_t)offsetof(fxgl_context, f), \
                            (uint32_t)sizeof(((fxgl_context *)0)->f) }

static const struct {
    uint32_t groups, offset, size;
} attrib_fields[] = {
    MIRROR(GL_CURRENT_BIT, color), MIRROR(GL_CURRENT_BIT, normal),
    MIRROR(GL_CURRENT_BIT, texcoord), MIRROR(GL_CURRENT_BIT, raster),
    MIRROR(GL_CURRENT_BIT, raster_valid),
    MIRROR(GL_POINT_BIT, point_size),
    MIRROR(GL_LINE_BIT, line_width), MIRROR(GL_LINE_BIT, stipple_repeat),
    MIRROR(GL_LINE_BIT, stipple_pattern),
    MIRROR(GL_POLYGON_BIT, cull_mode), MIRROR(GL_POLYGON_BIT, front_face),
    MIRROR(GL_LIGHTING_BIT, shade_model),
    MIRROR(GL_FOG_BIT, fog_mode), MIRROR(GL_FOG_BIT, fog_density), MIRROR(GL_FOG_BIT, fog_start),
    MIRROR(GL_FOG_BIT, fog_end), MIRROR(GL_FOG_BIT, fog_color),
    MIRROR(GL_DEPTH_BUFFER_BIT, depth_func), MIRROR(GL_DEPTH_BUFFER_BIT, depth_mask),
    MIRROR(GL_DEPTH_BUFFER_BIT, clear_depth),
    MIRROR(GL_STENCIL_BUFFER_BIT, clear_stencil),
    MIRROR(GL_VIEWPORT_BIT, viewport), MIRROR(GL_VIEWPORT_BIT, depth_range),
    MIRROR(GL_TRANSFORM_BIT, matrix_mode),
    MIRROR(GL_COLOR_BUFFER_BIT, blend_src_rgb), MIRROR(GL_COLOR_BUFFER_BIT, blend_dst_rgb),
    MIRROR(GL_COLOR_BUFFER_BIT, blend_src_a), MIRROR(GL_COLOR_BUFFER_BIT, blend_dst_a),
    MIRROR(GL_COLOR_BUFFER_BIT, blend_eq_rgb), MIRROR(GL_COLOR_BUFFER_BIT, blend_eq_a),
    MIRROR(GL_COLOR_BUFFER_BIT, alpha_func), MIRROR(GL_COLOR_BUFFER_BIT, alpha_ref),
    MIRROR(GL_COLOR_BUFFER_BIT, logic_op), MIRROR(GL_COLOR_BUFFER_BIT, color_mask),
    MIRROR(GL_COLOR_BUFFER_BIT, clear_color),
    MIRROR(GL_TEXTURE_BIT, env_mode), MIRROR(GL_TEXTURE_BIT, env_param),
    MIRROR(GL_TEXTURE_BIT, env_color), MIRROR(GL_TEXTURE_BIT, bound),
    MIRROR(GL_TEXTURE_BIT, active_texture),
    MIRROR(GL_TEXTURE_BIT | GL_ENABLE_BIT, tex2d_enabled),
    MIRROR(GL_TEXTURE_BIT | GL_ENABLE_BIT, texgen_enabled),
    MIRROR(GL_SCISSOR_BIT, scissor),
    MIRROR(GL_LIST_BIT, list_base),
    MIRROR(GL_PIXEL_MODE_BIT, zoom),
};

#define CAP(c) (1u << (c))
/* The glIsEnabled bits each group restores (GL_ENABLE_BIT: all of them). */
static const struct {
    uint32_t group, caps;
} attrib_caps[] = {
    { GL_DEPTH_BUFFER_BIT, CAP(FXGL_CAP_DEPTH_TEST) },
    { GL_SCISSOR_BIT, CAP(FXGL_CAP_SCISSOR_TEST) },
    { GL_POLYGON_BIT, CAP(FXGL_CAP_CULL_FACE) | CAP(FXGL_CAP_POLYGON_OFFSET) },
    { GL_COLOR_BUFFER_BIT, CAP(FXGL_CAP_ALPHA_TEST) | CAP(FXGL_CAP_BLEND) |
                           CAP(FXGL_CAP_LOGIC_OP) | CAP(FXGL_CAP_DITHER) },
    { GL_STENCIL_BUFFER_BIT, CAP(FXGL_CAP_STENCIL_TEST) },
    { GL_FOG_BIT, CAP(FXGL_CAP_FOG) },
    { GL_LIGHTING_BIT, CAP(FXGL_CAP_LIGHTING) | CAP(FXGL_CAP_COLOR_MATERIAL) |
                       (((1u << 8) - 1u) << FXGL_CAP_LIGHT0) },
    { GL_TRANSFORM_BIT, CAP(FXGL_CAP_CLIP0) | CAP(FXGL_CAP_CLIP1) | CAP(FXGL_CAP_NORMALIZE) |
                        CAP(FXGL_CAP_RESCALE_NORMAL) },
    { GL_LINE_BIT, CAP(FXGL_CAP_LINE_STIPPLE) },
    { GL_ENABLE_BIT, 0xFFFFFFFFu },
};

static uint32_t mirror_bytes(void)
{
    uint32_t k, n = 0;
    for (k = 0; k < sizeof attrib_fields / sizeof attrib_fields[0]; k++)
        n += attrib_fields[k].size;
    return n;
}

void glPushAttrib(GLbitfield mask)
{
    uint32_t bytes = (uint32_t)sizeof(attrib_entry) + mirror_bytes(), k;
    attrib_entry *e;
    uint8_t *m;
    FXGL_CTX(gl);
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (gl->attrib_depth >= FXGL_ATTRIB_STACK_DEPTH) {
        fxgl_error(gl, GL_STACK_OVERFLOW);
        return;
    }
    /* on the pool: none while a list is being compiled (its top is the list's) */
    e = (attrib_entry *)fxgl_pool_alloc(gl, bytes);
    if (!e) {
        fxgl_error(gl, GL_OUT_OF_MEMORY);
        return;
    }
    fxgl_hold_core_error(gl);
    fx_save_state(&gl->fx, &e->core);
    if (!fxgl_core_accepted(gl)) {     /* a core without FX_CFG_ATTRIB */
        fxgl_pool_release(gl, e, bytes);
        return;
    }
    e->mask = mask;
    e->below = gl->attrib_top;
    e->enabled = gl->enabled;
    m = (uint8_t *)(e + 1);
    for (k = 0; k < sizeof attrib_fields / sizeof attrib_fields[0]; k++) {
        memcpy(m, (const uint8_t *)gl + attrib_fields[k].offset, attrib_fields[k].size);
        m += attrib_fields[k].size;
    }
    gl->attrib_top = (uint32_t)((uint8_t *)e - gl->pool) + 1u;
    gl->attrib_depth++;
}

void glPopAttrib(void)
{
    uint32_t k, caps = 0;
    attrib_entry *e;
    const uint8_t *m;
    FXGL_CTX(gl);
    if (gl->prim != FXGL_NO_PRIM) {
        fxgl_error(gl, GL_INVALID_OPERATION);
        return;
    }
    if (gl->attrib_depth == 0) {
        fxgl_error(gl, GL_STACK_UNDERFLOW);
        return;
    }
    e = (attrib_entry *)(gl->pool + gl->attrib_top - 1u);
    fx_restore_state(&gl->fx, &e->core, e->mask);
    m = (const uint8_t *)(e + 1);
    for (k = 0; k < sizeof attrib_fields / sizeof attrib_fields[0]; k++) {
        if (attrib_fields[k].groups & e->mask)
            memcpy((uint8_t *)gl + attrib_fields[k].offset, m, attrib_fields[k].size);
        m += attrib_fields[k].size;
    }
    for (k = 0; k < sizeof attrib_caps / sizeof attrib_caps[0]; k++)
        if (attrib_caps[k].group & e->mask)
            caps |= attrib_caps[k].caps;
    gl->enabled = (gl->enabled & ~caps) | (e->enabled & caps);
    gl->attrib_top = e->below;
    gl->attrib_depth--;
    fxgl_pool_release(gl, e, (uint32_t)sizeof(attrib_entry) + mirror_bytes());
}

/* ---- GL 1.3 calls fixel does not implement: GL_INVALID_OPERATION (docs/gl.md) -------- */
static void not_implemented(void)
{
    FXGL_CTX(gl);
    fxgl_error(gl, GL_INVALID_OPERATION);
}

void glPolygonStipple(const GLubyte *mask) { (void)mask; not_implemented(); }
void glBitmap(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym, const GLubyte *b)
{
    (void)w; (void)h; (void)xo; (void)yo; (void)xm; (void)ym; (void)b;
    not_implemented();
}
void glTexImage1D(GLenum t, GLint l, GLint i, GLsizei w, GLint b, GLenum f, GLenum ty, const GLvoid *p)
{
    (void)t; (void)l; (void)i; (void)w; (void)b; (void)f; (void)ty; (void)p;
    not_implemented();
}

void glEdgeFlag(GLboolean flag) { (void)flag; not_implemented(); }
void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid *pointer)
{
    (void)format; (void)stride; (void)pointer;
    not_implemented();
}
void glInitNames(void) { not_implemented(); }
void glLoadName(GLuint name) { (void)name; not_implemented(); }
void glPushName(GLuint name) { (void)name; not_implemented(); }
void glPopName(void) { not_implemented(); }
void glSelectBuffer(GLsizei size, GLuint *buffer) { (void)size; (void)buffer; not_implemented(); }
void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer)
{
    (void)size; (void)type; (void)buffer;
    not_implemented();
}
void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points)
{
    (void)target; (void)u1; (void)u2; (void)stride; (void)order; (void)points;
    not_implemented();
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
             GLint vstride, GLint vorder, const GLfloat *points)
{
    (void)target; (void)u1; (void)u2; (void)ustride; (void)uorder; (void)v1; (void)v2;
    (void)vstride; (void)vorder; (void)points;
    not_implemented();
}
void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    (void)un; (void)u1; (void)u2; (void)vn; (void)v1; (void)v2;
    not_implemented();
}
void glEvalCoord1f(GLfloat u) { (void)u; not_implemented(); }
void glEvalCoord2f(GLfloat u, GLfloat v) { (void)u; (void)v; not_implemented(); }
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    (void)mode; (void)i1; (void)i2; (void)j1; (void)j2;
    not_implemented();
}
void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid *pixels)
{
    (void)target; (void)level; (void)format; (void)type; (void)pixels;
    not_implemented();
}
void glPixelTransferf(GLenum pname, GLfloat param) { (void)pname; (void)param; not_implemented(); }
void glPixelTransferi(GLenum pname, GLint param) { (void)pname; (void)param; not_implemented(); }
void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat *values)
{
    (void)map; (void)mapsize; (void)values;
    not_implemented();
}

/* ---- lights and materials read back (the core keeps them) ---------------------------- */
void glGetLightfv(GLenum light, GLenum pname, GLfloat *params)
{
    GLfixed v[4];
    int i;
    glGetLightxv(light, pname, v);
    for (i = 0; i < count_of(pname); i++)
        params[i] = (GLfloat)float_of_fixed(v[i]);
}

void glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    GLfixed v[4];
    int i;
    glGetMaterialxv(face, pname, v);
    for (i = 0; i < count_of(pname); i++)
        params[i] = (GLfloat)float_of_fixed(v[i]);
}

GLint glRenderMode(GLenum mode)
{
    if (mode != GL_RENDER)
        not_implemented();
    return 0;
}

void glPolygonMode(GLenum face, GLenum mode)
{
    (void)face;
    if (mode != GL_FILL)
        not_implemented();
}
