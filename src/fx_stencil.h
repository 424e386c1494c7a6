/* The stencil test of one fragment on packed bit planes, inline so span functions
 * specialise it (as fx_depth.h does the depth test).  An N-plane buffer stores plane p
 * of memory row y at data + (p * height + y) * stride, one bit per pixel, bit (x & 7) of
 * byte (x >> 3); a value is read and written plane by plane, touching only the one bit
 * of the pixel in each plane (stencil.c holds the state calls and the clear). */
#ifndef FX_STENCIL_H
#define FX_STENCIL_H

#include "fx_internal.h"

#if FX_CFG_STENCIL
/* What a run's fragments need of the stencil, in locals: the stores to the buffers could
 * alias the raster as far as the compiler knows. */
typedef struct fx_stencil_run {
    uint8_t *row;              /* plane 0 of the run's memory row */
    uint32_t plane_bytes, planes, max;
    struct fx_stencil_face f;  /* the run's facing's state */
} fx_stencil_run;

static FX_SPEED_INLINE void fx_stencil_run_init(fx_stencil_run *s, const fx_raster *r, uint32_t row,
                                                int back)
{
    s->row = r->stencil.data == NULL ? NULL : r->stencil.data + row * r->stencil.stride;
    s->plane_bytes = r->stencil.plane_bytes;
    s->planes = r->stencil.planes;
    s->max = r->sd.max;
    s->f = r->sd.face[back];
}

/* The first two planes written out (the usual mirror and shadow-volume buffers have one
 * or two), the rest by a loop; a stencil test runs only with a buffer attached, whose
 * format has at least one plane (fx_attach). */
static FX_SPEED_INLINE uint32_t fx_stencil_read(const fx_stencil_run *s, int32_t x)
{
    const uint8_t *p = s->row + ((uint32_t)x >> 3);
    uint32_t bit = (uint32_t)x & 7u, v = ((uint32_t)*p >> bit) & 1u, i;
    if (s->planes > 1) {
        p += s->plane_bytes;
        v |= (((uint32_t)*p >> bit) & 1u) << 1;
        for (i = 2; i < s->planes; i++) {
            p += s->plane_bytes;
            v |= (((uint32_t)*p >> bit) & 1u) << i;
        }
    }
    return v;
}

/* The planes of write_mask get v's bits. */
static FX_SPEED_INLINE void fx_stencil_write(const fx_stencil_run *s, int32_t x, uint32_t v,
                                             uint32_t write_mask)
{
    uint8_t *p = s->row + ((uint32_t)x >> 3);
    uint32_t bit = (uint32_t)x & 7u, i;
    for (i = 0; i < s->planes; i++, p += s->plane_bytes) {
        if (write_mask & (1u << i)) {
            if (v & (1u << i))
                *p = (uint8_t)(*p | (1u << bit));
            else
                *p = (uint8_t)(*p & ~(1u << bit));
        }
    }
}

static FX_SPEED_INLINE int fx_stencil_pass(const struct fx_stencil_face *f, uint32_t v)
{
    return fx_compare(f->func, (uint32_t)f->ref & f->value_mask, v & f->value_mask);
}

/* Operation op on value v of a buffer whose values are at most max (2^N - 1). */
static FX_SPEED_INLINE uint32_t fx_stencil_apply(uint8_t op, uint32_t v, uint32_t ref, uint32_t max)
{
    switch (op) {
    case FX_SOP_KEEP: return v;
    case FX_SOP_ZERO: return 0;
    case FX_SOP_REPLACE: return ref;
    case FX_SOP_INCR: return v < max ? v + 1u : max;
    case FX_SOP_DECR: return v > 0 ? v - 1u : 0;
    case FX_SOP_INVERT: return ~v & max;
    case FX_SOP_INCR_WRAP: return (v + 1u) & max;
    default: return (v - 1u) & max;   /* FX_SOP_DECR_WRAP */
    }
}
#endif

#endif
