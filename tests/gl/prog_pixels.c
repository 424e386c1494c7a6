/* Pixel rectangles (Red Book image.c): an image drawn with glDrawPixels at raster
 * positions, zoomed by 2, blended over a smooth triangle, a region copied with
 * glCopyPixels, and glReadPixels of the result drawn back. */
#include "prog.h"

static unsigned char img[24 * 20 * 4], rgb[17 * 9 * 3 + 64], back[40 * 30 * 4];

int main(int argc, char **argv)
{
    int x, y;
    OSMesaContext c = prog_context(16, 0, 0);
    (void)argc;
    for (y = 0; y < 20; y++)
        for (x = 0; x < 24; x++) {
            unsigned char *p = img + 4 * (y * 24 + x);
            p[0] = (unsigned char)(x * 10); p[1] = (unsigned char)(y * 12);
            p[2] = (unsigned char)(((x ^ y) & 1) ? 255 : 64); p[3] = (unsigned char)(128 + x * 5);
        }
    for (y = 0; y < 9; y++)         /* 17 RGB texels a row: rows padded to 4 bytes */
        for (x = 0; x < 17; x++) {
            unsigned char *p = rgb + y * 52 + 3 * x;
            p[0] = (unsigned char)(255 - x * 15); p[1] = (unsigned char)(y * 28); p[2] = 96;
        }
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, PROG_W, 0, PROG_H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(10, 10);
    glColor3f(0, 1, 0); glVertex2f(190, 30);
    glColor3f(0, 0, 1); glVertex2f(90, 150);
    glEnd();

    glRasterPos2i(8, 100);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(40, 60);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_BLEND);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(150, 120);
    glDrawPixels(17, 9, GL_RGB, GL_UNSIGNED_BYTE, rgb);

    glRasterPos2i(120, 70);
    glCopyPixels(40, 60, 30, 25, GL_COLOR);
    glReadPixels(30, 20, 40, 30, GL_RGBA, GL_UNSIGNED_BYTE, back);
    glRasterPos2i(155, 10);
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, back);
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
