/* COLOR_MATERIAL, NORMALIZE and RESCALE_NORMAL with vertex arrays (Red Book colormat.c,
 * scene.c): a torus mesh in float vertex, normal and colour arrays drawn with
 * glDrawElements, scaled non-uniformly under NORMALIZE and uniformly under
 * RESCALE_NORMAL, lit by a directional and a positional light with a local viewer. */
#include "prog.h"

#define RINGS 24
#define SIDES 12
static GLfloat pos[RINGS * SIDES * 3], nrm[RINGS * SIDES * 3];
static GLubyte col[RINGS * SIDES * 4];
static GLushort idx[RINGS * SIDES * 6];

static void build_torus(void)
{
    int i, j, n = 0;
    for (i = 0; i < RINGS; i++)
        for (j = 0; j < SIDES; j++) {
            double s = 2.0 * PROG_PI * i / RINGS, t = 2.0 * PROG_PI * j / SIDES;
            int v = i * SIDES + j;
            pos[3 * v] = (GLfloat)((1.0 + 0.375 * cos(t)) * cos(s));
            pos[3 * v + 1] = (GLfloat)((1.0 + 0.375 * cos(t)) * sin(s));
            pos[3 * v + 2] = (GLfloat)(0.375 * sin(t));
            nrm[3 * v] = (GLfloat)(cos(t) * cos(s));
            nrm[3 * v + 1] = (GLfloat)(cos(t) * sin(s));
            nrm[3 * v + 2] = (GLfloat)sin(t);
            col[4 * v] = (GLubyte)(128 + 127 * cos(s));
            col[4 * v + 1] = (GLubyte)(128 + 127 * sin(s));
            col[4 * v + 2] = 160;
            col[4 * v + 3] = 255;
        }
    for (i = 0; i < RINGS; i++)
        for (j = 0; j < SIDES; j++) {
            GLushort a = (GLushort)(i * SIDES + j), b = (GLushort)(((i + 1) % RINGS) * SIDES + j);
            GLushort c = (GLushort)(((i + 1) % RINGS) * SIDES + (j + 1) % SIDES);
            GLushort d = (GLushort)(i * SIDES + (j + 1) % SIDES);
            idx[n++] = a; idx[n++] = b; idx[n++] = c;
            idx[n++] = a; idx[n++] = c; idx[n++] = d;
        }
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = { 0.5f, 1.0f, 1.0f, 0.0f }, point[4] = { -2.0f, -1.0f, 1.0f, 1.0f };
    static const GLfloat white[4] = { 1, 1, 1, 1 }, warm[4] = { 0.75f, 0.625f, 0.5f, 1 };
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    build_torus();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    prog_perspective(45.0, (double)PROG_W / PROG_H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_POSITION, point);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);

    glPushMatrix();
    glTranslatef(-1.25f, 0.5f, 0.0f);
    glRotatef(50.0f, 1.0f, 0.25f, 0.0f);
    glScalef(1.0f, 0.5f, 2.0f);
    glEnable(GL_NORMALIZE);
    glDrawElements(GL_TRIANGLES, RINGS * SIDES * 6, GL_UNSIGNED_SHORT, idx);
    glDisable(GL_NORMALIZE);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.25f, -0.5f, 0.0f);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.25f);
    glScalef(0.75f, 0.75f, 0.75f);
    glEnable(GL_RESCALE_NORMAL);
    glDrawElements(GL_TRIANGLES, RINGS * SIDES * 6, GL_UNSIGNED_SHORT, idx);
    glDisable(GL_RESCALE_NORMAL);
    glPopMatrix();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
