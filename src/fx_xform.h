/* Private: the precise vertex transform shared by matrix.c, vertex.c, texcoord.c and
 * clip.c.  Matrices are the stacks' format (fixel.h): int32 mantissas, column j scaled
 * by 2^-(16 + sh[j]).  (Kept apart from fx_internal.h only because that header was being
 * rewritten in the same session; it can move there.) */
#ifndef FX_XFORM_H
#define FX_XFORM_H

#include "fx_internal.h"

/* out = a * b; out must not alias a or b. */
void fx_pmat_mul(const fx_fixed a[16], const int8_t ash[4], const fx_fixed b[16],
                 const int8_t bsh[4], fx_fixed out[16], int8_t osh[4]);

/* (m, sh) * v: out in S15.16 rounded once; precise (may be NULL) the same four values
 * with 16 + min(sh) fraction bits, exact but for the shifts of finer columns.  Returns
 * that number of fraction bits. */
int fx_pmat_apply(const fx_fixed m[16], const int8_t sh[4], const fx_fixed v[4],
                  fx_fixed out[4], int64_t precise[4]);

/* fx_win_pos (fixel_work.h): an original vertex's precise clip position with
 * FX_W_FRAC fraction bits. */
#define FX_W_FRAC 30

/* The current modelview rounded to S15.16. */
void fx_modelview_fixed(const fx_context *ctx, fx_fixed out[16]);

/* Window x, y (1/2^FX_VTX_FRAC pixel) and z (FX_Z units) of clip position c (x, y, z, w
 * sharing any number of fraction bits, w > 0), as the viewport and depth range map it. */
void fx_window_xyz(const fx_viewmap *map, const int64_t c[4], int32_t out[3]);

/* fx_clip_triangle with the window x, y, z of the three original vertices given (from
 * their precise clip positions); NULL maps them from tri like every clipped vertex. */
void fx_clip_triangle_at(const fx_raster *r, const fx_viewmap *map,
                         const fx_clip_vertex tri[3], const fx_win_pos win[3]);

/* Points and lines (FX_CFG_LINES): the segment v[0] -> v[1] clipped (v[2] a copy of
 * v[1], win likewise) and drawn from stipple counter `stipple`, returning the counter
 * after it; the point v[0] (v[1], v[2] copies of it) kept whole or dropped. */
uint32_t fx_clip_line_at(const fx_raster *r, const fx_viewmap *map, const fx_clip_vertex v[3],
                         const fx_win_pos win[3], uint32_t stipple);
void fx_clip_point_at(const fx_raster *r, const fx_viewmap *map, const fx_clip_vertex v[3],
                      const fx_win_pos win[3]);

#endif
