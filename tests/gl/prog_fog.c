/* Fog (Red Book fog.c): rows of coloured cubes receding into linear, EXP and EXP2 fog,
 * one band of the image each, unlit, smooth-shaded quads. */
#include "prog.h"

static void colored_cube(double s)
{
    static const float col[6][3] = { { 1, 0.5f, 0.25f }, { 0.25f, 0.75f, 1 }, { 0.5f, 1, 0.5f },
                                     { 1, 1, 0.25f }, { 0.75f, 0.25f, 1 }, { 1, 0.25f, 0.5f } };
    static const int f[6][4] = { { 1, 5, 7, 3 }, { 4, 0, 2, 6 }, { 2, 3, 7, 6 }, { 4, 5, 1, 0 }, { 0, 1, 3, 2 }, { 5, 4, 6, 7 } };
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++)
        for (k = 0; k < 4; k++) {
            int v = f[i][k];
            glColor3f(col[i][0] * (k == 2 ? 0.5f : 1.0f), col[i][1], col[i][2]);
            glVertex3d(v & 1 ? s : -s, v & 2 ? s : -s, v & 4 ? -s : s);
        }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum modes[3] = { GL_LINEAR, GL_EXP, GL_EXP2 };
    GLfloat fog_color[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
    int band, i;
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_DENSITY, 0.25f);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 12.0f);
    glHint(GL_FOG_HINT, GL_NICEST);
    for (band = 0; band < 3; band++) {
        glViewport(0, band * PROG_H / 3, PROG_W, PROG_H / 3);
        glFogi(GL_FOG_MODE, (GLint)modes[band]);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.5, 1.5, -0.375, 0.375, 1.0, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        for (i = 0; i < 5; i++) {
            glPushMatrix();
            glTranslatef(-2.0f + (float)i * 1.25f, 0.0f, -2.5f - (float)i * 2.25f);
            glRotatef(25.0f + (float)i * 10.0f, 1.0f, 1.0f, 0.0f);
            colored_cube(0.5);
            glPopMatrix();
        }
    }
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
