/* Texture objects (Red Book texbind.c): two checkerboards in two texture objects, bound
 * in turn, on a floor in perspective (REPEAT, mipmapped by hand) and a tilted quad
 * (CLAMP_TO_EDGE, NEAREST), MODULATE with vertex colours and REPLACE. */
#include "prog.h"

static unsigned char tex_a[64 * 64 * 4], tex_b[16 * 16 * 4];
static unsigned char mip[6][32 * 32 * 4];

int main(int argc, char **argv)
{
    static const unsigned char white[4] = { 255, 255, 255, 255 }, red[4] = { 224, 32, 32, 255 };
    static const unsigned char blue[4] = { 32, 64, 224, 255 }, yellow[4] = { 240, 224, 16, 255 };
    GLuint names[2];
    int l, size;
    OSMesaContext c = prog_context(24, 0, 0);
    (void)argc;

    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    prog_checker(tex_a, 64, 8, white, blue);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_a);
    /* levels 1..6 by hand: a flat colour per level shows the level chosen */
    for (l = 1, size = 32; size >= 1; l++, size /= 2) {
        int i;
        for (i = 0; i < size * size; i++)
            memcpy(mip[l - 1] + 4 * i, (l & 1) ? yellow : white, 4);
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, mip[l - 1]);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glBindTexture(GL_TEXTURE_2D, names[1]);
    prog_checker(tex_b, 16, 4, red, white);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_b);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glClearColor(0.125f, 0.125f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    prog_perspective(60.0, (double)PROG_W / PROG_H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -1.0f, -3.6f);

    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);   glTexCoord2f(0.0f, 0.0f); glVertex3f(-4.0f, 0.0f, 2.0f);
    glColor3f(0.75f, 1.0f, 0.75f); glTexCoord2f(8.0f, 0.0f); glVertex3f(4.0f, 0.0f, 2.0f);
    glColor3f(1.0f, 0.75f, 1.0f);  glTexCoord2f(8.0f, 8.0f); glVertex3f(4.0f, 0.0f, -14.0f);
    glColor3f(1.0f, 1.0f, 0.5f);   glTexCoord2f(0.0f, 8.0f); glVertex3f(-4.0f, 0.0f, -14.0f);
    glEnd();

    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPushMatrix();
    glTranslatef(0.25f, 1.0f, -0.5f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(-0.25f, -0.25f); glVertex3f(-0.75f, -0.75f, 0.0f);
    glTexCoord2f(1.25f, -0.25f);  glVertex3f(0.75f, -0.75f, 0.0f);
    glTexCoord2f(1.25f, 1.25f);   glVertex3f(0.75f, 0.75f, 0.0f);
    glTexCoord2f(-0.25f, 1.25f);  glVertex3f(-0.75f, 0.75f, 0.0f);
    glEnd();
    glPopMatrix();
    if (!glIsTexture(names[0]) || !glIsTexture(names[1]))
        return 1;
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
