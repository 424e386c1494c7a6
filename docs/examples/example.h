/* Shared by the examples of docs/multipass.md: a 320x240 RGB565 panel frame in SPI byte
 * order, read back pixel by pixel to check what a technique must produce.  Each example
 * uses only include/fixel.h and static memory. */
#ifndef FIXEL_EXAMPLE_H
#define FIXEL_EXAMPLE_H

#include <stdint.h>
#include <stdio.h>

#include "fixel.h"

#define EX_W 320
#define EX_H 240

/* The 8-bit expansion of window pixel (x, y) (GL's y up) of an FX_RGB565_BE buffer. */
static inline void ex_pixel(const uint16_t *frame, int x, int y, int rgb[3])
{
    const uint8_t *p = (const uint8_t *)&frame[(EX_H - 1 - y) * EX_W + x];
    unsigned v = (unsigned)p[0] << 8 | p[1];
    unsigned r = v >> 11, g = (v >> 5) & 63u, b = v & 31u;
    rgb[0] = (int)(r << 3 | r >> 2);
    rgb[1] = (int)(g << 2 | g >> 4);
    rgb[2] = (int)(b << 3 | b >> 2);
}

/* Counts a failed check, printing what was expected. */
static inline int ex_check(int ok, const char *what, const uint16_t *frame, int x, int y)
{
    int c[3];
    ex_pixel(frame, x, y, c);
    printf("%s %s: pixel (%d, %d) = %d %d %d\n", ok ? "ok  " : "FAIL", what, x, y, c[0], c[1], c[2]);
    return ok ? 0 : 1;
}

/* The channel of pixel (x, y). */
static inline int ex_chan(const uint16_t *frame, int x, int y, int k)
{
    int c[3];
    ex_pixel(frame, x, y, c);
    return c[k];
}

/* GL's glFrustum(-1, 1, -0.75, 0.75, 1, 50) for a 4:3 frame: object x at eye depth d
 * lands on pixel column 160 + 160 x / d. */
static inline void ex_camera(fx_context *ctx)
{
    fx_viewport(ctx, 0, 0, EX_W, EX_H);
    fx_matrix_mode(ctx, FX_PROJECTION);
    fx_load_identity(ctx);
    fx_frustum(ctx, -FX_ONE, FX_ONE, -FX_ONE * 3 / 4, FX_ONE * 3 / 4, FX_ONE, FX_FIXED(50));
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_load_identity(ctx);
}

#endif
