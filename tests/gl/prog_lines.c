/* Points and lines (Red Book lines.c, and a plot): stippled lines of three patterns and
 * widths, a stippled strip whose pattern runs on, a line loop, a smooth-shaded wire
 * fan, points of sizes 1 to 6, a depth-tested wire cube through a frustum cut by the
 * near plane, and a 150-vertex line strip from client arrays (longer than a batch). */
#include "prog.h"

#define PLOT_N 150

static GLfloat plot[PLOT_N][2];

static void segment(float x0, float y0, float x1, float y1)
{
    glBegin(GL_LINES);
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glEnd();
}

static void cube_edges(void)
{
    static const GLfloat v[8][3] = {
        { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 },
        { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
    };
    static const GLubyte edges[24] = { 0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4,
                                       0, 4, 1, 5, 2, 6, 3, 7 };
    int k;
    glBegin(GL_LINES);
    for (k = 0; k < 24; k++) {
        glColor3f(0.25f + 0.75f * (float)(edges[k] & 1), 0.5f, 0.25f + 0.25f * (float)(edges[k] >> 1));
        glVertex3fv(v[edges[k]]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* window-sized ortho with pixel centres at .5: the stipple rows of lines.c */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, PROG_W, 0.0, PROG_H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0101);
    segment(10.5f, 150.5f, 70.5f, 150.5f);
    glLineStipple(1, 0x00FF);
    segment(70.5f, 150.5f, 130.5f, 150.5f);
    glLineStipple(1, 0x1C47);
    segment(130.5f, 150.5f, 190.5f, 150.5f);
    glLineWidth(3.0f);
    glColor3f(1.0f, 0.75f, 0.25f);
    glLineStipple(2, 0x0F0F);
    segment(10.5f, 140.5f, 190.5f, 140.5f);
    glLineWidth(1.0f);
    /* a strip: the pattern runs on through its vertices */
    glLineStipple(1, 0x1C47);
    glColor3f(0.5f, 1.0f, 0.5f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++)
        glVertex2f(10.5f + 30.0f * (float)i, (i & 1) ? 132.5f : 122.5f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    /* a smooth wire fan and a closed loop */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        double a = 2.0 * PROG_PI * i / 12.0;
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(40.0f, 80.0f);
        glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * sin(a)), 0.25f);
        glVertex2d(40.0 + 28.0 * cos(a) + 0.1875, 80.0 + 28.0 * sin(a) + 0.0625);
    }
    glEnd();
    glLineWidth(2.0f);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) {
        double a = 2.0 * PROG_PI * (2 * i % 5) / 5.0 + 0.3;
        glColor3f(0.25f * (float)i, 0.5f, 1.0f - 0.125f * (float)i);
        glVertex2d(110.0 + 25.0 * cos(a), 82.0 + 25.0 * sin(a));
    }
    glEnd();
    glLineWidth(1.0f);
    /* points of sizes 1 to 6 */
    for (i = 1; i <= 6; i++) {
        glPointSize((float)i);
        glBegin(GL_POINTS);
        glColor3f(1.0f, 0.25f * (float)(i % 4), 0.5f);
        glVertex2f(150.0f + 7.0f * (float)i + 0.25f, 100.0f + 0.375f * (float)i);
        glVertex2f(150.0f + 7.0f * (float)i, 70.5f);
        glEnd();
    }
    glPointSize(1.0f);
    /* a plot from client arrays: one strip longer than a batch */
    for (i = 0; i < PLOT_N; i++) {
        plot[i][0] = 10.0f + 1.25f * (float)i;
        plot[i][1] = 30.0f + 18.0f * (float)sin(i / 9.0) * (float)cos(i / 31.0);
    }
    glColor3f(1.0f, 0.875f, 0.25f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, plot);
    glDrawArrays(GL_LINE_STRIP, 0, PLOT_N);
    glPointSize(3.0f);
    glColor3f(1.0f, 0.25f, 0.25f);
    glDrawArrays(GL_POINTS, 0, PLOT_N / 10);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPointSize(1.0f);
    /* a wire cube through a frustum, its near corner cut by the near plane */
    glEnable(GL_DEPTH_TEST);
    glViewport(120, 0, 80, 60);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -2.25f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    cube_edges();
    glFinish();
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
