/* Shared by the GL programs of tests/gl (docs/gl.md section 5): each is an ordinary
 * OSMesa program, built once against Mesa's libOSMesa and once against fixel's
 * libfixel-osmesa with no source change.  It renders one image into its buffer and
 * writes it (bottom row first, as OSMesa's Y_UP buffer holds it) to argv[1] as a PAM
 * file with 8-bit RGBA. */
#ifndef GL_PROG_H
#define GL_PROG_H

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PROG_W 200
#define PROG_H 160
#define PROG_PI 3.14159265358979323846

static unsigned char prog_pixels[PROG_W * PROG_H * 4];

/* An RGBA context with the given buffers, made current on prog_pixels; exits on failure. */
static inline OSMesaContext prog_context(GLint depth, GLint stencil, GLint accum)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!c || !OSMesaMakeCurrent(c, prog_pixels, GL_UNSIGNED_BYTE, PROG_W, PROG_H)) {
        fprintf(stderr, "OSMesa context (depth %d, stencil %d, accum %d) refused\n",
                (int)depth, (int)stencil, (int)accum);
        exit(2);
    }
    return c;
}

/* glFinish, then the image to path (PAM, RGBA); non-zero exit on any GL error. */
static inline int prog_finish(OSMesaContext c, const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f;
    GLenum e;
    glFinish();
    e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "%s: GL error 0x%04x\n", path, (unsigned)e);
        return 1;
    }
    f = fopen(path, "wb");
    if (!f || fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h) < 0 ||
        fwrite(rgba, 4, (size_t)w * (size_t)h, f) != (size_t)w * (size_t)h || fclose(f) != 0) {
        fprintf(stderr, "%s: cannot write\n", path);
        return 1;
    }
    OSMesaDestroyContext(c);
    return 0;
}

/* gluPerspective's matrix through glFrustum (the programs use no GLU). */
static inline void prog_perspective(double fovy_deg, double aspect, double znear, double zfar)
{
    double top = znear * tan(fovy_deg * PROG_PI / 360.0);
    glFrustum(-top * aspect, top * aspect, -top, top, znear, zfar);
}

/* A unit sphere as quad strips with normals (glutSolidSphere's role). */
static inline void prog_sphere(double r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double a0 = PROG_PI * ((double)i / stacks - 0.5), a1 = PROG_PI * ((double)(i + 1) / stacks - 0.5);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double b = 2.0 * PROG_PI * j / slices;
            double x0 = cos(a0) * cos(b), y0 = sin(a0), z0 = cos(a0) * sin(b);
            double x1 = cos(a1) * cos(b), y1 = sin(a1), z1 = cos(a1) * sin(b);
            glNormal3d(x1, y1, z1);
            glTexCoord2d((double)j / slices, (double)(i + 1) / stacks);
            glVertex3d(r * x1, r * y1, r * z1);
            glNormal3d(x0, y0, z0);
            glTexCoord2d((double)j / slices, (double)i / stacks);
            glVertex3d(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

/* A torus (glutSolidTorus's role): tube radius r, ring radius R. */
static inline void prog_torus(double r, double R, int sides, int rings)
{
    int i, j;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            int k;
            for (k = 1; k >= 0; k--) {
                double s = 2.0 * PROG_PI * (i + k) / rings, t = 2.0 * PROG_PI * j / sides;
                double nx = cos(s) * cos(t), ny = sin(s) * cos(t), nz = sin(t);
                glNormal3d(nx, ny, nz);
                glVertex3d((R + r * cos(t)) * cos(s), (R + r * cos(t)) * sin(s), r * sin(t));
            }
        }
        glEnd();
    }
}

/* A cube of side 2s with face normals, as quads. */
static inline void prog_cube(double s)
{
    static const double n[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
    static const int f[6][4] = { { 1, 5, 7, 3 }, { 4, 0, 2, 6 }, { 2, 3, 7, 6 }, { 4, 5, 1, 0 }, { 0, 1, 3, 2 }, { 5, 4, 6, 7 } };
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glNormal3d(n[i][0], n[i][1], n[i][2]);
        for (k = 0; k < 4; k++) {
            int v = f[i][k];
            glTexCoord2d(k == 1 || k == 2 ? 1 : 0, k >= 2 ? 1 : 0);
            glVertex3d(v & 1 ? s : -s, v & 2 ? s : -s, v & 4 ? -s : s);
        }
    }
    glEnd();
}

/* A checkerboard RGBA texture of n x n texels in squares of `cell` texels. */
static inline void prog_checker(unsigned char *tex, int n, int cell, const unsigned char a[4], const unsigned char b[4])
{
    int x, y;
    for (y = 0; y < n; y++)
        for (x = 0; x < n; x++)
            memcpy(tex + 4 * (y * n + x), ((x / cell + y / cell) & 1) ? a : b, 4);
}

#endif /* GL_PROG_H */
