/* Spot lights (Red Book light.c with a spot): a finely tessellated floor lit by a red
 * spot (cutoff 30, exponent 8) and a blue positional light with linear and quadratic
 * attenuation, plus a lit sphere in the cone. */
#include "prog.h"

int main(int argc, char **argv)
{
    static const GLfloat red[4] = { 1, 0.25f, 0.25f, 1 }, blue[4] = { 0.25f, 0.375f, 1, 1 };
    static const GLfloat spot_pos[4] = { 0.0f, 3.0f, 0.0f, 1.0f }, spot_dir[3] = { 0.25f, -1.0f, -0.25f };
    static const GLfloat blue_pos[4] = { -2.0f, 0.75f, -1.0f, 1.0f }, white[4] = { 1, 1, 1, 1 };
    static const GLfloat grey[4] = { 0.75f, 0.75f, 0.75f, 1 }, dark[4] = { 0.0625f, 0.0625f, 0.0625f, 1 };
    int i, j;
    OSMesaContext c = prog_context(24, 0, 0);
    (void)argc;
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    prog_perspective(50.0, (double)PROG_W / PROG_H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -1.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_POSITION, spot_pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_POSITION, blue_pos);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.25f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.125f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dark);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (i = 0; i < 24; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 24; j++) {
            glVertex3f(-3.0f + 0.25f * (float)j, 0.0f, -3.0f + 0.25f * (float)i);
            glVertex3f(-3.0f + 0.25f * (float)j, 0.0f, -3.0f + 0.25f * (float)(i + 1));
        }
        glEnd();
    }
    glPushMatrix();
    glTranslatef(0.75f, 0.625f, -0.5f);
    prog_sphere(0.625, 24, 16);
    glPopMatrix();
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
