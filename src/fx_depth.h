/* The depth test of one fragment, inline so span functions specialise it. */
#ifndef FX_DEPTH_H
#define FX_DEPTH_H

#include "fx_internal.h"

/* A fragment's depth value: its z (FX_Z_FRAC fraction bits, buffer units) rounded. */
static inline uint32_t fx_frag_depth(uint32_t z)
{
    return (z + (1u << (FX_Z_FRAC - 1))) >> FX_Z_FRAC;
}

/* Depth test of the fragment at pixel x of depth row drow with z (buffer units,
 * FX_Z_FRAC fraction bits, within [0, 2^bits - 1] (the rasterizer cuts runs where
 * polygon offset takes the plane outside: fx_span_run) against a `bits`-bit buffer by
 * comparison `func`, writing on a pass when `write`; 1 if the fragment passes.  A span
 * whose stores could alias the raster passes func and write as locals. */
static FX_ALWAYS_INLINE int fx_depth_test(uint8_t *drow, int32_t x, uint32_t z, uint32_t bits,
                                          uint8_t func, uint8_t write)
{
    uint32_t frag = fx_frag_depth(z);
    if (bits == 16) {
        uint16_t *d = (uint16_t *)(void *)drow + x;
        if (!fx_compare(func, frag, *d))
            return 0;
        if (write)
            *d = (uint16_t)frag;
    } else {
        uint32_t *d = (uint32_t *)(void *)drow + x;
        if (!fx_compare(func, frag, *d & 0xFFFFFFu))
            return 0;
        if (write)
            *d = (*d & 0xFF000000u) | frag;
    }
    return 1;
}

/* The same with the raster's depth function and write mask. */
static FX_ALWAYS_INLINE int fx_depth_stage(const fx_raster *r, uint8_t *drow, int32_t x, uint32_t z,
                                 uint32_t bits)
{
    return fx_depth_test(drow, x, z, bits, r->depth_func, r->depth_write);
}

/* The peel test of the fragment at pixel x of memory row `row` with z (as fx_depth_test's)
 * against the read-only peel buffer, which has the depth buffer's `bits`. */
static inline int fx_peel_pass(const fx_raster *r, uint32_t row, int32_t x, uint32_t z,
                               uint32_t bits)
{
    const uint8_t *prow = r->peel + row * r->peel_stride;
    uint32_t frag = fx_frag_depth(z), d;
    if (bits == 16)
        d = ((const uint16_t *)(const void *)prow)[x];
    else
        d = ((const uint32_t *)(const void *)prow)[x] & FX_DEPTH24_MAX;
    return fx_compare(r->peel_func, frag, d);
}

#endif
