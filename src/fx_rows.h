/* The row walk of a triangle: its two edges stepped from row to row (fx_walk) and its
 * attribute planes' values carried along the left edge (fx_plane.edge).  Shared by
 * raster.c, which walks every triangle, and span.c's row spans (fx_span_rows), which
 * draw the linear triangles of the commonest fast cases row after row in one function,
 * with the same values, so the same bytes. */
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

/* Plane k's value at pixel i of the current row, in the attribute's units, from its
 * edge value: |g d| < 2^60 for distances within the guard band.  i is the edge's
 * pixel but where the clip rectangle cuts the span or a knot lies inside it. */
static FX_ALWAYS_INLINE int64_t fx_plane_at(const fx_tri *t, uint32_t k, int32_t i)
{
    const fx_plane *p = &t->plane[k];
    int64_t v = p->edge;
    if (i != t->ex)
        v += p->gx * (int64_t)(i - t->ex);
    return fx_plane_round(v);
}

/* Plane k's value at pixel x of row y from the formula, rounded: the integer
 * fx_plane_at gives there from the carried edge values (exact additions of the same
 * products); |g d| < 2^57 for the triangles under 2^11 pixels the row spans take. */
static FX_ALWAYS_INLINE int64_t fx_plane_value(const fx_tri *t, uint32_t k, int32_t x, int32_t y)
{
    const fx_plane *p = &t->plane[k];
    return fx_plane_round(p->base + p->gx * (int64_t)(x - t->ri) + p->gy * (int64_t)(y - t->rj));
}

/* The planes' edge values at pixel x of row y (the first row a scan draws), from the
 * formula. */
static inline void fx_edges_start(fx_tri *t, int32_t x, int32_t y)
{
    uint32_t m = t->planes, k;
    for (k = 0; m != 0; k++, m >>= 1)
        if (m & 1u) {
            fx_plane *p = &t->plane[k];
            p->edge = p->base + p->gx * (int64_t)(x - t->ri) + p->gy * (int64_t)(y - t->rj);
        }
    t->ex = x;
    t->edge_q = INT32_MIN;   /* no inc yet */
}

/* The planes' edge values one row up, at pixel x: the same integers as fx_edges_start
 * would give there, by exact additions (|gx| (x - ex) < 2^61 in the guard band).  q is
 * the left walk's whole step: a move of q or q + 1 pixels adds inc, or inc and gx. */
static inline void fx_edges_up(fx_tri *t, int32_t x, int32_t q)
{
    uint32_t m;
    int32_t dx = x - t->ex;
    fx_plane *p;
    t->ex = x;
    if (q != t->edge_q) {
        t->edge_q = q;
        for (m = t->planes, p = t->plane; m != 0; m >>= 1, p++)
            if (m & 1u)
                p->inc = p->gy + p->gx * (int64_t)q;
    }
    if (dx == q) {
        for (m = t->planes, p = t->plane; m != 0; m >>= 1, p++)
            if (m & 1u)
                p->edge += p->inc;
    } else if (dx == q + 1) {
        for (m = t->planes, p = t->plane; m != 0; m >>= 1, p++)
            if (m & 1u)
                p->edge += p->inc + p->gx;
    } else {   /* the left walk was set up anew (the middle vertex's row) */
        for (m = t->planes, p = t->plane; m != 0; m >>= 1, p++)
            if (m & 1u)
                p->edge += p->gy + p->gx * (int64_t)dx;
    }
}

/* Row y's part of the row walk before its span (rows row0 .. of a half, the short walk
 * shortw set up anew at row rowm from t->upper): 0 when the upper short edge is
 * horizontal (no rows above it: GL's top edge rule), else the planes' edge values moved
 * to the row (with_planes) and the row's span [x0, x1) cut by the clip rectangle. */
static FX_ALWAYS_INLINE int fx_row_enter(const fx_raster *r, fx_tri *t, fx_walk *shortw,
                                         int32_t y, int32_t row0, int32_t rowm,
                                         uint32_t with_planes, int32_t *x0, int32_t *x1)
{
    const int32_t *upper = t->upper;
    if (y == rowm) {
        if (upper[3] <= upper[1])
            return 0;
        fx_walk_init(shortw, upper[0], upper[1], upper[2], upper[3], rowm);
    }
    if (with_planes && t->planes != 0) {
        if (y == row0)
            fx_edges_start(t, t->left.value, y);
        else
            fx_edges_up(t, t->left.value, t->left.step_q);
    }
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
