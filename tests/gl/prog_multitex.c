/* Multitexture and combiners (Red Book multitex.c, texture_env_combine): a base
 * checkerboard on unit 0 modulated by a light-map gradient on unit 1; a second quad
 * with COMBINE INTERPOLATE between the two textures by the primary alpha, a third with
 * DOT3_RGB of a normal-map texture against a constant, scaled by 2. */
#include "prog.h"

static unsigned char base[32 * 32 * 4], light[16 * 16 * 4], normals[16 * 16 * 4];

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f); glVertex2f(x0, y0);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glColor4f(1.0f, 0.75f, 1.0f, 1.0f); glVertex2f(x1, y0);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 2); glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glColor4f(0.75f, 1.0f, 1.0f, 1.0f); glVertex2f(x1, y1);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 2); glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glColor4f(1.0f, 1.0f, 0.75f, 0.0f); glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const unsigned char a[4] = { 255, 192, 64, 255 }, b[4] = { 64, 128, 255, 255 };
    static const GLfloat half_blue[4] = { 0.5f, 0.5f, 1.0f, 1.0f };
    GLuint tex[3];
    int x, y;
    OSMesaContext c = prog_context(0, 0, 0);
    (void)argc;
    prog_checker(base, 32, 4, a, b);
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            unsigned char *l = light + 4 * (y * 16 + x), *n = normals + 4 * (y * 16 + x);
            int d = (x - 8) * (x - 8) + (y - 8) * (y - 8);
            l[0] = l[1] = l[2] = (unsigned char)(d > 64 ? 48 : 255 - d * 3); l[3] = 255;
            n[0] = (unsigned char)(128 + (x - 8) * 12); n[1] = (unsigned char)(128 + (y - 8) * 12);
            n[2] = 224; n[3] = 255;
        }
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, light);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, normals);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 3, 0, 1.2, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* unit 0: base MODULATE primary colour; unit 1: light map MODULATE previous */
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    quad(0.05f, 0.1f, 0.95f, 1.1f);

    /* unit 1: COMBINE INTERPOLATE(texture1, previous, primary alpha) */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    quad(1.05f, 0.1f, 1.95f, 1.1f);

    /* unit 0: DOT3_RGB(normal map, constant) scaled 2; unit 1 off */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, half_blue);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    quad(2.05f, 0.1f, 2.95f, 1.1f);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
