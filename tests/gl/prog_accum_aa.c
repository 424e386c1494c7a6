/* Scene antialiasing through the accumulation buffer (Red Book accpersp.c): the scene
 * drawn 8 times with the projection jittered by sub-pixel offsets, accumulated with
 * weight 1/8 and returned. */
#include "prog.h"

static const double jitter8[8][2] = {
    { 0.5625, 0.4375 }, { 0.0625, 0.9375 }, { 0.3125, 0.6875 }, { 0.6875, 0.8125 },
    { 0.8125, 0.1875 }, { 0.9375, 0.5625 }, { 0.4375, 0.0625 }, { 0.1875, 0.3125 },
};

static void scene(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-1.5f + (float)i, 0.25f * (float)(i % 2), -1.0f * (float)i);
        glRotatef(20.0f + 15.0f * (float)i, 0.3f, 1.0f, 0.2f);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.25f * (float)i, 0.0f); glVertex3f(-0.5f, -0.5f, 0.0f);
        glColor3f(0.0f, 1.0f, 0.25f * (float)i); glVertex3f(0.5f, -0.5f, 0.0f);
        glColor3f(0.25f * (float)i, 0.0f, 1.0f); glVertex3f(0.0f, 0.625f, 0.0f);
        glEnd();
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    int j;
    OSMesaContext c = prog_context(16, 0, 16);
    (void)argc;
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (j = 0; j < 8; j++) {
        /* a sub-pixel shift of the whole image: the frustum moved by jitter / pixel size */
        double dx = (jitter8[j][0] - 0.5) * 2.5 / PROG_W, dy = (jitter8[j][1] - 0.5) * 2.0 / PROG_H;
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.25 - dx, 1.25 - dx, -1.0 - dy, 1.0 - dy, 2.0, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -5.0f);
        scene();
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
