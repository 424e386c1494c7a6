/* Two-sided lighting with a clip plane (Red Book clip.c with two-sided materials): a
 * sphere cut open by a user clip plane shows its inside lit with the back material. */
#include "prog.h"

int main(int argc, char **argv)
{
    static const GLfloat front_diffuse[4] = { 0.75f, 0.5f, 0.25f, 1 }, back_diffuse[4] = { 0.25f, 0.5f, 1, 1 };
    static const GLfloat specular[4] = { 0.5f, 0.5f, 0.5f, 1 }, pos[4] = { 1.0f, 1.5f, 3.0f, 0.0f };
    static const GLdouble cut[4] = { -0.5, 0.25, 1.0, 0.125 };
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    glClearColor(0.125f, 0.125f, 0.125f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    prog_perspective(40.0, (double)PROG_W / PROG_H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front_diffuse);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glClipPlane(GL_CLIP_PLANE0, cut);
    glEnable(GL_CLIP_PLANE0);
    prog_sphere(1.25, 32, 24);
    glDisable(GL_CLIP_PLANE0);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
