/* The row walk of a triangle: its two edges stepped from row to row (fx_walk) and its
 * attribute planes' values at a row's pixels.  Shared by raster.c, which walks every
 * triangle, and span.c's row spans (fx_span_rows), which draw the linear triangles of
 * the commonest fast cases row after row in one function, with the same values, so the
 * same bytes. */
#ifndef FX_ROWS_H
#define FX_ROWS_H

#include "fx_internal.h"

/* raster.c */
void fx_walk_init(fx_walk *w, int32_t xl, int32_t yl, int32_t xu, int32_t yu, int32_t row);

/* The walk one row up. */
static inline void fx_walk_step(fx_walk *w)
{
    w->value += w->step_q;
    w->rem -= w->step_rem;
    if (w->rem < 0) {
        w->rem += w->den;
        w->value += 1;
    }
}

/* v (FX_PLANE_FRAC extra bits) in the attribute's units, rounded to nearest: values the
 * vertices give exactly come out exactly, whichever way the reciprocal erred. */
static inline int64_t fx_plane_round(int64_t v)
{
    return fx_shr64(v + ((int64_t)1 << (FX_PLANE_FRAC - 1)), FX_PLANE_FRAC);
}

/* Plane k's value at pixel x of row y, in the attribute's units, rounded: from the
 * formula, |g d| < 2^60 each for distances within the guard band. */
static FX_ALWAYS_INLINE int64_t fx_plane_value(const fx_tri *t, uint32_t k, int32_t x, int32_t y)
{
    const fx_plane *p = &t->plane[k];
    return fx_plane_round(p->base + p->gx * (int64_t)(x - t->ri) + p->gy * (int64_t)(y - t->rj));
}

/* Plane k's value at pixel i of the current row (fx_tri.y). */
static FX_ALWAYS_INLINE int64_t fx_plane_at(const fx_tri *t, uint32_t k, int32_t i)
{
    return fx_plane_value(t, k, i, t->y);
}

/* Row y's part of the row walk before its span (rows row0 .. of a half, the short walk
 * shortw set up anew at row rowm from t->upper): 0 when the upper short edge is
 * horizontal (no rows above it: GL's top edge rule), else the current row set and the
 * row's span [x0, x1) cut by the clip rectangle. */
static FX_ALWAYS_INLINE int fx_row_enter(const fx_raster *r, fx_tri *t, fx_walk *shortw,
                                         int32_t y, int32_t rowm, int32_t *x0, int32_t *x1)
{
    const int32_t *upper = t->upper;
    if (y == rowm) {
        if (upper[3] <= upper[1])
            return 0;
        fx_walk_init(shortw, upper[0], upper[1], upper[2], upper[3], rowm);
    }
    t->y = y;
    *x0 = t->left.value > r->clip_x0 ? t->left.value : r->clip_x0;
    *x1 = t->right.value < r->clip_x1 ? t->right.value : r->clip_x1;
    return 1;
}

/* Both walks one row up. */
static FX_ALWAYS_INLINE void fx_row_leave(fx_tri *t)
{
    fx_walk_step(&t->left);
    fx_walk_step(&t->right);
}

/* span.c, where FX_ROW_SPANS (fx_span.h): the rows [row0, row1) of triangle t as
 * fx_scan_rows draws them (shortw the short edge's walk, set up anew at row rowm), for
 * the cases fx_span_rows_take says it takes. */
int fx_span_rows_take(const fx_raster *r, const fx_tri *t);
void fx_span_rows(const fx_raster *r, fx_tri *t, fx_walk *shortw, int32_t row0, int32_t rowm,
                  int32_t row1);

#endif
