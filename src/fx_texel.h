/* Texel arithmetic shared by the general sampler and combiner (texture.c, texenv.c) and
 * the fast textured spans (span_tex.c): one definition, so both give the same bytes. */
#ifndef FX_TEXEL_H
#define FX_TEXEL_H

#include "fx_internal.h"
#include "fx_pixel.h"   /* the channel expansions, shared with the colour buffers */

/* The 8.8 product of two 8.8 values (1.0 == FX_C88_ONE), rounded. */
static inline uint32_t fx_mul88(uint32_t a, uint32_t b)
{
    return (a * b + FX_C88_ONE / 2) / FX_C88_ONE;
}

/* Bilinear weights (GL: frac(u - 1/2), frac(v - 1/2), 12 bits each) from us = u - 1/2
 * and vs = v - 1/2 in FX_UV_FRAC bits: w[0..3] for texels (i0, j0) (i0 + 1, j0)
 * (i0, j0 + 1) (i0 + 1, j0 + 1), summing to 2^24. */
static inline void fx_bilinear_weights(uint32_t us, uint32_t vs, uint32_t w[4])
{
    uint32_t a = (us >> (FX_UV_FRAC - 12)) & 4095u, b = (vs >> (FX_UV_FRAC - 12)) & 4095u;
    w[0] = (4096u - a) * (4096u - b);
    w[1] = a * (4096u - b);
    w[2] = (4096u - a) * b;
    w[3] = a * b;
}

/* The four texels c[0..3] (8-bit RGBA, in fx_bilinear_weights' order) blended, 8.8. */
static inline void fx_bilinear(uint8_t c[4][4], const uint32_t w[4], uint32_t out[4])
{
    uint32_t k;
    FX_UNROLL4
    for (k = 0; k < 4; k++)
        out[k] = (c[0][k] * w[0] + c[1][k] * w[1] + c[2][k] * w[2] + c[3][k] * w[3] +
                  (1u << 15)) >> 16;
}

#endif
