/* Display lists (Red Book list.c, torus.c): a flat-shaded torus compiled once into a
 * list, a second list that calls it with its own transform, glCallLists through a list
 * base, and a list compiled with GL_COMPILE_AND_EXECUTE. */
#include "prog.h"

int main(int argc, char **argv)
{
    GLuint base, torus, i;
    GLubyte calls[3] = { 0, 1, 2 };
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    glClearColor(0.0f, 0.0f, 0.125f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.25, 1.25, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);

    torus = glGenLists(1);
    glNewList(torus, GL_COMPILE);
    for (i = 0; i < 20; i++) {
        int j, k;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 12; j++)
            for (k = 1; k >= 0; k--) {
                double s = 2.0 * PROG_PI * (i + k) / 20, t = 2.0 * PROG_PI * j / 12;
                glColor3f((float)(i % 4) / 4.0f + 0.25f, (float)(j % 3) / 3.0f + 0.25f, 0.5f);
                glVertex3d((0.75 + 0.25 * cos(t)) * cos(s), (0.75 + 0.25 * cos(t)) * sin(s), 0.25 * sin(t));
            }
        glEnd();
    }
    glEndList();

    base = glGenLists(3);
    for (i = 0; i < 3; i++) {
        glNewList(base + i, i == 2 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
        glPushMatrix();
        glTranslatef(-1.75f + 1.75f * (float)i, 0.5f * (float)i - 0.5f, 0.0f);
        glRotatef(30.0f * (float)(i + 1), 1.0f, 0.5f, 0.0f);
        glScalef(0.75f, 0.75f, 0.75f);
        glCallList(torus);
        glPopMatrix();
        glEndList();
    }
    glListBase(base);
    glCallLists(2, GL_UNSIGNED_BYTE, calls);
    /* list 2 drew once while it was compiled; the third call draws it again, moved */
    glTranslatef(0.0f, -0.75f, -2.0f);
    glCallLists(1, GL_UNSIGNED_BYTE, calls + 2);
    if (!glIsList(torus) || glIsList(base + 7))
        return 1;
    glDeleteLists(base, 3);
    glDeleteLists(torus, 1);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
