/* An OSMESA_RGB_565 context (the panels' format): a smooth fan, a blended quad and a
 * depth-tested pair of triangles rendered into a 16-bit buffer, which the program
 * widens to RGBA by bit replication for its image. */
#include "prog.h"

static unsigned short pixels565[PROG_W * PROG_H];
static unsigned char rgba[PROG_W * PROG_H * 4];

int main(int argc, char **argv)
{
    int i;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, NULL);
    (void)argc;
    if (!c || !OSMesaMakeCurrent(c, pixels565, GL_UNSIGNED_SHORT_5_6_5, PROG_W, PROG_H)) {
        fprintf(stderr, "OSMESA_RGB_565 context refused\n");
        return 2;
    }
    glClearColor(0.0f, 0.25f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.25, 1.25, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.5f, 0.0f);
    for (i = 0; i <= 12; i++) {
        double a = 2.0 * PROG_PI * i / 12.0;
        glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * sin(a)), 0.0f);
        glVertex2d(-0.5 + 0.625 * cos(a), 0.625 * sin(a));
    }
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.0f, 1.0f, 0.5f);
    glRectf(-0.25f, -0.75f, 0.75f, 0.25f);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 0.5f); glVertex3f(0.25f, 0.0f, 0.5f); glVertex3f(1.125f, 0.25f, -0.5f); glVertex3f(0.5f, 0.875f, 0.0f);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex3f(0.25f, 0.75f, -0.25f); glVertex3f(1.0f, -0.25f, 0.25f); glVertex3f(1.125f, 0.875f, 0.0f);
    glEnd();
    glFinish();
    for (i = 0; i < PROG_W * PROG_H; i++) {
        unsigned v = pixels565[i], r = v >> 11, g = (v >> 5) & 63u, b = v & 31u;
        rgba[4 * i] = (unsigned char)(r << 3 | r >> 2);
        rgba[4 * i + 1] = (unsigned char)(g << 2 | g >> 4);
        rgba[4 * i + 2] = (unsigned char)(b << 3 | b >> 2);
        rgba[4 * i + 3] = 255;
    }
    return prog_finish(c, argv[1], rgba, PROG_W, PROG_H);
}
