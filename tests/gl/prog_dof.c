/* Depth of field through the accumulation buffer (Red Book dof.c): five teapot-like
 * shapes (tori here) at several depths, drawn from 6 eye positions around the lens
 * that all keep the plane of focus fixed, accumulated and returned. */
#include "prog.h"

static void accum_frustum(double l, double r, double b, double t, double n, double f,
                          double pixdx, double pixdy, double eyedx, double eyedy, double focus)
{
    double xwsize = r - l, ywsize = t - b;
    double dx = -(pixdx * xwsize / PROG_W + eyedx * n / focus);
    double dy = -(pixdy * ywsize / PROG_H + eyedy * n / focus);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(l + dx, r + dx, b + dy, t + dy, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-eyedx, -eyedy, 0.0);
}

static void torus_flat(float r, float g, float b)
{
    int i, j, k;
    for (i = 0; i < 16; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 10; j++)
            for (k = 1; k >= 0; k--) {
                double s = 2.0 * PROG_PI * (i + k) / 16, t = 2.0 * PROG_PI * j / 10;
                float shade = (float)(0.625 + 0.375 * cos(t) * cos(s - 0.7));
                glColor3f(r * shade, g * shade, b * shade);
                glVertex3d((0.6 + 0.25 * cos(t)) * cos(s), (0.6 + 0.25 * cos(t)) * sin(s), 0.25 * sin(t));
            }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const double lens[6][2] = { { 0.5, 0.0 }, { 0.25, 0.433 }, { -0.25, 0.433 },
                                       { -0.5, 0.0 }, { -0.25, -0.433 }, { 0.25, -0.433 } };
    int j, i;
    OSMesaContext c = prog_context(16, 0, 16);
    (void)argc;
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (j = 0; j < 6; j++) {
        accum_frustum(-1.25, 1.25, -1.0, 1.0, 2.0, 30.0, 0.0, 0.0, 0.1 * lens[j][0], 0.1 * lens[j][1], 7.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (i = 0; i < 5; i++) {
            glPushMatrix();
            glTranslated(-2.0 + i * 1.0, -0.5 + 0.25 * i, -4.0 - 2.0 * i);
            glRotated(60.0 + 10 * i, 1.0, 0.25, 0.0);
            torus_flat(i == 0 || i == 3 ? 1.0f : 0.25f, i == 1 || i == 3 ? 1.0f : 0.375f, i >= 2 ? 1.0f : 0.25f);
            glPopMatrix();
        }
        glAccum(GL_ACCUM, 1.0f / 6.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
