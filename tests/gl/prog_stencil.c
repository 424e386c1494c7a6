/* Stencil (Red Book stencil.c): a diamond written into the stencil buffer only, then a
 * scene drawn where the stencil is 1 and another where it is not; INCR/DECR overlap
 * counting of three triangles shown through EQUAL tests. */
#include "prog.h"

static void ring_of_quads(float r, float g, float b)
{
    int i;
    for (i = 0; i < 12; i++) {
        double a = 2.0 * PROG_PI * i / 12.0;
        glPushMatrix();
        glRotated(a * 180.0 / PROG_PI, 0, 0, 1);
        glColor3f(r * (float)(i % 3 + 1) / 3.0f, g, b * (float)((i + 1) % 3 + 1) / 3.0f);
        glRectf(0.25f, -0.125f, 0.875f, 0.125f);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    int k;
    OSMesaContext c = prog_context(24, 8, 0);
    (void)argc;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.25, 1.25, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_STENCIL_TEST);
    /* the mask: a diamond, stencil only */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glBegin(GL_POLYGON);
    glVertex2f(0.0f, -0.75f); glVertex2f(0.75f, 0.0f); glVertex2f(0.0f, 0.75f); glVertex2f(-0.75f, 0.0f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    ring_of_quads(1.0f, 0.75f, 1.0f);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glPushMatrix();
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    ring_of_quads(0.25f, 0.5f, 1.0f);
    glPopMatrix();

    /* overlap counting in the right half: INCR per triangle, then each count a colour */
    glClear(GL_STENCIL_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    for (k = 0; k < 3; k++) {
        double a = 2.0 * PROG_PI * k / 3.0;
        glBegin(GL_TRIANGLES);
        glVertex2d(0.75 + 0.25 * cos(a), 0.5 + 0.25 * sin(a));
        glVertex2d(0.75 + 0.25 * cos(a) + 0.5 * cos(a + 2.2), 0.5 + 0.25 * sin(a) + 0.5 * sin(a + 2.2));
        glVertex2d(0.75 + 0.25 * cos(a) + 0.5 * cos(a - 2.2), 0.5 + 0.25 * sin(a) + 0.5 * sin(a - 2.2));
        glEnd();
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 1; k <= 3; k++) {
        glStencilFunc(GL_EQUAL, k, 0xFF);
        glColor3f(k == 1 ? 1.0f : 0.0f, k == 2 ? 1.0f : 0.0f, k == 3 ? 1.0f : 0.0f);
        glRectf(0.25f, 0.0f, 1.25f, 1.0f);
    }
    glDisable(GL_STENCIL_TEST);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
