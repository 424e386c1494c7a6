/* The fast stencil cases' runs on the host (FX_HOST_SPEED): the planes read and written
 * a byte at a time, 8 pixels at once, instead of a bit of every plane per pixel.
 *
 * For the opaque and no-colour cases of FX_FAST_STENCIL_CASES (fx_span.h), on runs not
 * divided per pixel, fx_span hands the run here before the fast template (span.c).
 * Each group of 8 pixels sharing a byte of the planes loads that byte of every plane
 * once; a pixel's value is gathered from the loaded words (fx_stencil_gather4), the
 * stencil and depth tests and the operation run per pixel as the template's stencil
 * fragment does, and the changed bits are collected and flipped in each plane once per
 * group.  The colour is the template's, so the bytes are the same: `make span-check`
 * compares these cases with the general span (tests/passes/spans_*.pass,
 * tests/bench/depth_stencil.pass select them). */
#include "fx_span.h"

#if FX_HOST_STENCIL_SPANS
#include "fx_pixel.h"
#include "fx_depth.h"
#include "fx_stencil.h"

/* The pixel's bit of 4 planes in one word: plane i's byte at bits 8i..8i+7, shifted so
 * the pixel's bit is each byte's bit 0, the 4 bits collected by one 32-bit product: bit
 * 8i times 2^(28 - 7j) lands on bit 28 + i for i = j, and for i != j on distinct bits
 * below 28 or above 31, so no carry reaches bits 28..31. */
#define FX_STENCIL_BYTE_LSBS 0x01010101u
#define FX_STENCIL_GATHER 0x10204080u

static FX_ALWAYS_INLINE uint32_t fx_stencil_gather4(uint32_t bytes, uint32_t bit)
{
    return (((bytes >> bit) & FX_STENCIL_BYTE_LSBS) * FX_STENCIL_GATHER) >> 28;
}

/* The plane bytes of one group: planes 0..3 in lo, 4..7 in hi (bits 8i..8i+7 of
 * plane i or i - 4), the absent planes 0. */
static FX_ALWAYS_INLINE void fx_group_load(const uint8_t *p, uint32_t step, uint32_t planes,
                                           uint32_t *lo, uint32_t *hi)
{
    uint32_t i, w[2] = {0, 0};
    for (i = 0; i < planes; i++, p += step)
        w[i >> 2] |= (uint32_t)*p << (8u * (i & 3u));
    *lo = w[0];
    *hi = w[1];
}

/* Flips, in each plane i, the group's pixels whose bit i is set in their changes: the
 * changes of pixels 0..3 are bytes of dlo, of 4..7 bytes of dhi, so plane i's mask is
 * bit i of every byte, gathered as a value is. */
static FX_ALWAYS_INLINE void fx_group_flip(uint8_t *p, uint32_t step, uint32_t planes,
                                           uint32_t dlo, uint32_t dhi)
{
    uint32_t i;
    if ((dlo | dhi) == 0)
        return;
    for (i = 0; i < planes; i++, p += step)
        *p = (uint8_t)(*p ^ (fx_stencil_gather4(dlo, i) | fx_stencil_gather4(dhi, i) << 4));
}

/* One case's run: depth_bits 0, 16 or 24, blend FX_BLEND_NONE (colour written where the
 * fragment lives) or FX_BLEND_NO_COLOR (stencil and depth only). */
static FX_ALWAYS_INLINE void fx_stencil_bytes_run(const fx_raster *r, const fx_frag_run *run,
                                                  fx_format f, uint32_t depth_bits,
                                                  uint32_t blend)
{
    uint32_t row = (uint32_t)(r->height - 1 - run->y);
    uint8_t *crow = r->color + row * r->color_stride;
    uint8_t *drow = depth_bits ? r->depth + row * r->depth_stride : NULL;
    /* the state in locals: the buffer stores could alias the raster as far as the
     * compiler knows */
    uint8_t depth_func = r->depth_func, depth_write = r->depth_write;
    uint32_t z = (uint32_t)run->z, dz = (uint32_t)run->dz, mref;
    int32_t c[4], dc[4], x = run->x, end = run->x + run->n, k;
    fx_stencil_run s;
    fx_stencil_run_init(&s, r, row, run->back);
    mref = (uint32_t)s.f.ref & s.f.value_mask;
    FX_UNROLL4
    for (k = 0; k < 4; k++) {
        c[k] = run->c[k];
        dc[k] = run->dc[k];
    }
    while (x < end) {
        /* the pixels [x, gend) share the byte x >> 3 of every plane */
        int32_t gend = (x | 7) + 1 < end ? (x | 7) + 1 : end;
        uint8_t *sp = s.row + ((uint32_t)x >> 3);
        uint32_t lo, hi, dlo = 0, dhi = 0;
        fx_group_load(sp, s.plane_bytes, s.planes, &lo, &hi);
        for (; x < gend; x++) {
            uint32_t bit = (uint32_t)x & 7u;
            uint32_t sv = fx_stencil_gather4(lo, bit) | fx_stencil_gather4(hi, bit) << 4;
            uint8_t op;
            int live = 0;
            if (!fx_compare(s.f.func, mref, sv & s.f.value_mask))
                op = s.f.sfail;
            else if (depth_bits != 0 &&
                     !fx_depth_test(drow, x, z, depth_bits, depth_func, depth_write))
                op = s.f.dpfail;
            else {
                op = s.f.dppass;
                live = 1;
            }
            if (op != FX_SOP_KEEP) {
                uint32_t change = (sv ^ fx_stencil_apply(op, sv, s.f.ref, s.max)) & s.f.write_mask;
                if (bit < 4u)
                    dlo |= change << (8u * bit);
                else
                    dhi |= change << (8u * (bit - 4u));
            }
            if (live && blend != FX_BLEND_NO_COLOR) {
                if (fx_bytes_per_pixel(f) == 2u) {
                    fx_store565(f, crow + 2 * x, fx_pack565_c(c));
                } else {
                    uint8_t rgba[4];
                    fx_rgba8_of(c, rgba);
                    fx_pixel_store(f, crow, x, rgba);
                }
            }
            z += dz;
            FX_UNROLL4
            for (k = 0; k < 4; k++)
                c[k] = (int32_t)((uint32_t)c[k] + (uint32_t)dc[k]);
        }
        fx_group_flip(sp, s.plane_bytes, s.planes, dlo, dhi);
    }
}

/* A colour case in each colour format. */
static FX_ALWAYS_INLINE void fx_stencil_colour_run(const fx_raster *r, const fx_frag_run *run,
                                                   uint32_t depth_bits)
{
    switch (r->color_format) {
    case FX_RGB565: fx_stencil_bytes_run(r, run, FX_RGB565, depth_bits, FX_BLEND_NONE); break;
    case FX_RGBA8888: fx_stencil_bytes_run(r, run, FX_RGBA8888, depth_bits, FX_BLEND_NONE); break;
    case FX_XRGB8888: fx_stencil_bytes_run(r, run, FX_XRGB8888, depth_bits, FX_BLEND_NONE); break;
    default: fx_stencil_bytes_run(r, run, FX_RGB565_BE, depth_bits, FX_BLEND_NONE); break;
    }
}

/* The opaque and no-colour cases; the blended one (FX_FAST_STENCIL_BLEND) stays the
 * template's. */
#define FX_STENCIL_INSTANCE(name, d, b, s, e) \
    case name: \
        if ((b) == FX_BLEND_NO_COLOR) \
            fx_stencil_bytes_run(r, run, FX_RGB565, d, FX_BLEND_NO_COLOR); \
        else if ((b) == FX_BLEND_NONE) \
            fx_stencil_colour_run(r, run, d); \
        else \
            return 0; \
        return 1;

int fx_span_stencil(const fx_raster *r, const fx_frag_run *run)
{
    switch (r->fast_case) {
    FX_FAST_STENCIL_CASES(FX_STENCIL_INSTANCE)
    default: return 0;
    }
}

#endif
