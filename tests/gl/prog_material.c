/* Materials (Red Book material.c): a 4 x 3 grid of lit spheres, each row a kind of
 * material (diffuse only; diffuse and specular with low and high shininess; emission),
 * each column an ambient term, one directional light and the light model ambient. */
#include "prog.h"

int main(int argc, char **argv)
{
    static const GLfloat no_mat[4] = { 0, 0, 0, 1 }, mat_ambient[4] = { 0.75f, 0.75f, 0.25f, 1 };
    static const GLfloat mat_ambient_color[4] = { 0.75f, 0.75f, 0.25f, 1 };
    static const GLfloat mat_diffuse[4] = { 0.125f, 0.5f, 0.75f, 1 }, mat_specular[4] = { 1, 1, 1, 1 };
    static const GLfloat mat_emission[4] = { 0.25f, 0.125f, 0.125f, 0 };
    static const GLfloat light_ambient[4] = { 0, 0, 0, 1 }, light_diffuse[4] = { 1, 1, 1, 1 };
    static const GLfloat light_position[4] = { 1, 1, 1, 0 }, model_ambient[4] = { 0.375f, 0.375f, 0.375f, 1 };
    int row, col;
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    glClearColor(0.0f, 0.125f, 0.125f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-6.0, 6.0, -4.8, 4.8, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (row = 0; row < 3; row++)
        for (col = 0; col < 4; col++) {
            glPushMatrix();
            glTranslatef(-4.5f + 3.0f * (float)col, 3.0f - 3.0f * (float)row, 0.0f);
            glMaterialfv(GL_FRONT, GL_AMBIENT, col == 0 ? no_mat : col == 1 ? mat_ambient : mat_ambient_color);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
            glMaterialfv(GL_FRONT, GL_SPECULAR, row == 0 ? no_mat : mat_specular);
            glMaterialf(GL_FRONT, GL_SHININESS, row == 0 ? 0.0f : row == 1 ? 5.0f : 100.0f);
            glMaterialfv(GL_FRONT, GL_EMISSION, col == 3 ? mat_emission : no_mat);
            prog_sphere(1.25, 24, 16);
            glPopMatrix();
        }
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
