/* Sphere-mapped environment (Red Book texgen with GL_SPHERE_MAP): a lit torus with an
 * environment texture on s and t from SPHERE_MAP, MODULATE with the lit colour. */
#include "prog.h"

static unsigned char env[64 * 64 * 4];

int main(int argc, char **argv)
{
    static const GLfloat pos[4] = { 0.0f, 1.0f, 1.0f, 0.0f }, white[4] = { 1, 1, 1, 1 };
    int x, y;
    GLuint tex;
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    for (y = 0; y < 64; y++)
        for (x = 0; x < 64; x++) {
            unsigned char *p = env + 4 * (y * 64 + x);
            p[0] = (unsigned char)(y < 32 ? 96 + y * 4 : 40 + x);
            p[1] = (unsigned char)(y < 32 ? 160 + y * 2 : 80 + ((x / 8 + y / 8) & 1) * 80);
            p[2] = (unsigned char)(y < 32 ? 255 : 48);
            p[3] = 255;
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, env);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    prog_perspective(40.0, (double)PROG_W / PROG_H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    prog_torus(0.5, 1.0, 20, 32);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
