/* Alpha (Red Book alpha.c, alpha3D.c): translucent quads blended back to front over an
 * opaque scene with the depth mask off, and a texture with transparent holes cut by the
 * alpha test (GL_GREATER 0.5) on a rotated quad. */
#include "prog.h"

static unsigned char holes[32 * 32 * 4];

int main(int argc, char **argv)
{
    int x, y, i;
    GLuint tex;
    OSMesaContext c = prog_context(24, 0, 0);
    (void)argc;
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            unsigned char *t = holes + 4 * (y * 32 + x);
            int dx = x % 8 - 4, dy = y % 8 - 4;
            t[0] = (unsigned char)(x * 8); t[1] = 200; t[2] = (unsigned char)(y * 8);
            t[3] = (unsigned char)(dx * dx + dy * dy < 8 ? 0 : 255);
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, holes);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.25, 1.25, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);

    /* the opaque back: a smooth fan */
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.0f, 0.0f, -2.0f);
    for (i = 0; i <= 8; i++) {
        double a = 2.0 * PROG_PI * i / 8.0;
        glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * sin(a)), 0.25f);
        glVertex3d(3.0 * cos(a), 3.0 * sin(a), -2.0);
    }
    glEnd();

    /* the holed quad: alpha test */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glPushMatrix();
    glTranslatef(-0.75f, 0.5f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-1.0f, -1.0f, 0.0f);
    glTexCoord2f(1, 0); glVertex3f(1.0f, -1.0f, 0.0f);
    glTexCoord2f(1, 1); glVertex3f(1.0f, 1.0f, 0.0f);
    glTexCoord2f(0, 1); glVertex3f(-1.0f, 1.0f, 0.0f);
    glEnd();
    glPopMatrix();
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_TEXTURE_2D);

    /* translucent quads, farthest first, depth tested but not written */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (i = 0; i < 3; i++) {
        glColor4f(i == 0 ? 1.0f : 0.0f, i == 1 ? 1.0f : 0.0f, i == 2 ? 1.0f : 0.0f, 0.5f);
        glBegin(GL_QUADS);
        glVertex3f(-0.25f + 0.5f * (float)i, -1.25f + 0.25f * (float)i, -1.0f + 0.5f * (float)i);
        glVertex3f(1.0f + 0.5f * (float)i, -1.25f + 0.25f * (float)i, -1.0f + 0.5f * (float)i);
        glVertex3f(1.0f + 0.5f * (float)i, 0.0f + 0.25f * (float)i, -1.0f + 0.5f * (float)i);
        glVertex3f(-0.25f + 0.5f * (float)i, 0.0f + 0.25f * (float)i, -1.0f + 0.5f * (float)i);
        glEnd();
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
