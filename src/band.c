/* Band rendering: record a frame's work into the caller's arena, replay it per band.
 *
 * Records, each 8-byte aligned, start with a header {type, flags, payload bytes}:
 *   STATE     a copy of fx_state (the fragment state every later record uses)
 *   CLEAR     the clear mask
 *   ACCUM     operation and value
 *   TRI       three vertices after the vertex stage: x, y, z, w and colour (32 bytes
 *             each), or the whole fx_vtx when texturing or fog need the rest, or for
 *             flat shading without them x, y, z (12 bytes each) and the provoking colour
 *   PRIM      a point or a line (FX_REC_LINE): the stipple counter at its start and one
 *             or two whole fx_vtx (no more than a textured TRI, as fx_band_memory counts)
 * The vertex stage runs once, at record time; a band replays the records in order,
 * skipping triangles whose rows miss it, so a band costs its own triangles.  Replay
 * calls the same rasterizer with the band's rows as its clip rectangle: every value it
 * computes depends on the triangle and the pixel only, so bands are bit-identical to a
 * whole frame. */
#include <string.h>
#include "fx_internal.h"

/* The record types are listed once, in fx_internal.h (FX_REC_STATE ..). */

#define FX_REC_FULL 1u          /* TRI: whole fx_vtx records */
#define FX_REC_VIEWPORT 2u      /* TRI: clip to the viewport (transformed geometry) */
#define FX_REC_FLAT 4u          /* TRI: flat, untextured, unfogged: positions and one colour */
#define FX_REC_LINE 1u          /* PRIM: a line, else a point (FX_REC_VIEWPORT as for TRI) */

/* A triangle's window rows: a band [y0, y1) can hold one of its pixel centres only if
 * y0 <= row_hi and row_lo <= y1 (the band test reads the header alone). */
typedef struct fx_rec_header {
    uint8_t type, flags;
    uint16_t bytes;             /* payload, after the header */
    int16_t row_hi;             /* TRI: floor((max y - 128) / 256) */
    int16_t row_lo;             /* TRI: ceil((min y + 128) / 256) */
} fx_rec_header;

typedef struct fx_rec_op {
    uint32_t arg;
    fx_fixed value;
} fx_rec_op;

/* What a triangle needs when nothing samples a texture and fog is off. */
typedef struct fx_rec_vtx {
    int32_t x, y, z, w;
    int32_t rgba[4];
} fx_rec_vtx;

/* A point or line. */
typedef struct fx_rec_prim {
    uint32_t stipple, unused;   /* the vertices 8-byte aligned */
    fx_vtx v[2];
} fx_rec_prim;

/* ... and when it is flat shaded too: colour and w are unused but the provoking colour
 * (the rasterizer reads no w without texturing or smooth colour). */
typedef struct fx_rec_flat {
    int32_t xyz[3][3];
    int32_t rgba[4];
} fx_rec_flat;

static uint32_t fx_align8(uint32_t n)
{
    return (n + 7u) & ~7u;
}

/* ---- band geometry: where the attached buffers lie in the frame (every build: a frame
 * outside band mode is one band of the buffers' height) ---- */

int32_t fx_frame_rows(const fx_context *ctx, const fx_buffer *b)
{
    return ctx->frame_height ? ctx->frame_height : b->height;
}

void fx_band_window_rows(const fx_context *ctx, const fx_buffer *b, int32_t *y0, int32_t *y1)
{
    int32_t frame = fx_frame_rows(ctx, b);
    int32_t rows = ctx->frame_height ? ctx->band_rows : b->height;
    *y1 = frame - ctx->band_row0;
    *y0 = *y1 - rows < 0 ? 0 : *y1 - rows;
}

int fx_window_box(const fx_context *ctx, const fx_buffer *b, fx_rect *box)
{
    int32_t x0 = 0, x1 = b->width, y0, y1;
    int32_t top = fx_frame_rows(ctx, b) - ctx->band_row0;  /* window row of memory row -1 */
    const fx_rect *s = &ctx->state.scissor;
    fx_band_window_rows(ctx, b, &y0, &y1);
    if (ctx->state.enables & FX_EN_SCISSOR) {
        if (s->x > x0) x0 = s->x;
        if (s->y > y0) y0 = s->y;
        if (s->x + s->w < x1) x1 = s->x + s->w;
        if (s->y + s->h < y1) y1 = s->y + s->h;
    }
    if (x0 >= x1 || y0 >= y1)
        return 0;
    /* window rows y0..y1-1 are memory rows top-y1 .. top-1-y0 */
    box->x = x0;
    box->w = x1 - x0;
    box->y = top - y1;
    box->h = y1 - y0;
    return 1;
}

#if FX_CFG_BAND

/* Room for a record of `bytes` payload: its payload pointer, or NULL after setting
 * FX_OUT_OF_MEMORY (and stopping the recording of this frame). */
static uint8_t *fx_rec_alloc(fx_context *ctx, uint8_t type, uint8_t flags, uint32_t bytes)
{
    fx_recorder *rec = &ctx->rec;
    uint32_t need = (uint32_t)sizeof(fx_rec_header) + fx_align8(bytes);
    fx_rec_header h;
    uint8_t *p;
    if (rec->overflow || need > rec->size - rec->used) {
        if (!rec->overflow)
            fx_set_error(ctx, FX_OUT_OF_MEMORY);
        rec->overflow = 1;
        return NULL;
    }
    p = rec->base + rec->used;
    h.type = type;
    h.flags = flags;
    h.bytes = (uint16_t)fx_align8(bytes);
    h.row_hi = 0;
    h.row_lo = 0;
    memcpy(p, &h, sizeof h);
    rec->used += need;
    return p + sizeof h;
}

/* memcmp is not among the libc calls the core may use. */
static int fx_same_bytes(const uint8_t *a, const uint8_t *b, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (a[i] != b[i])
            return 0;
    return 1;
}

int fx_record_state(fx_context *ctx)
{
    fx_recorder *rec = &ctx->rec;
    uint8_t *p;
    if (rec->last_state != 0 &&
        fx_same_bytes(rec->base + rec->last_state - 1u + sizeof(fx_rec_header),
                      (const uint8_t *)&ctx->state, (uint32_t)sizeof ctx->state))
        return !rec->overflow;
    p = fx_rec_alloc(ctx, FX_REC_STATE, 0, sizeof ctx->state);
    if (p == NULL)
        return 0;
    memcpy(p, &ctx->state, sizeof ctx->state);
    rec->last_state = (uint32_t)(p - rec->base) - (uint32_t)sizeof(fx_rec_header) + 1u;
    return 1;
}

int fx_record_op(fx_context *ctx, uint8_t type, uint32_t arg, fx_fixed value)
{
    fx_rec_op op;
    uint8_t *p;
    if (ctx->rec.mode != FX_REC_RECORDING)
        return 0;
    if (!fx_record_state(ctx))
        return 1;
    p = fx_rec_alloc(ctx, type, 0, sizeof op);
    if (p != NULL) {
        op.arg = arg;
        op.value = value;
        memcpy(p, &op, sizeof op);
    }
    return 1;
}

/* The window rows of a triangle's y extent into its record's header.  Window y (1/256
 * pixel) lies within the guard band, |y| <= 256 FX_GUARD_PIXELS < 2^22, so the offset
 * 2^22 keeps the divisions by 256 on non-negative numbers and the rows fit 16 bits. */
#define FX_ROW_OFFSET ((int32_t)1 << 22)

/* The rows of window y extent [lo, hi] (1/256 pixel) into a record's header. */
static void fx_record_extent(uint8_t *payload, int32_t lo, int32_t hi)
{
    fx_rec_header h;
    memcpy(&h, payload - sizeof h, sizeof h);
    h.row_hi = (int16_t)(((hi - 128 + FX_ROW_OFFSET) >> 8) - (FX_ROW_OFFSET >> 8));
    h.row_lo = (int16_t)(((lo + 128 + 255 + FX_ROW_OFFSET) >> 8) - (FX_ROW_OFFSET >> 8));
    memcpy(payload - sizeof h, &h, sizeof h);
}

static void fx_record_rows(uint8_t *payload, const fx_vtx *v[3])
{
    int32_t lo = fx_vtx_snap(v[0]->y), hi = lo, k;
    for (k = 1; k < 3; k++) {
        int32_t y = fx_vtx_snap(v[k]->y);
        if (y < lo) lo = y;
        if (y > hi) hi = y;
    }
    fx_record_extent(payload, lo, hi);
}

static void fx_record_flat(fx_context *ctx, uint8_t flags, const fx_vtx *v[3])
{
    fx_rec_flat f;
    uint8_t *p = fx_rec_alloc(ctx, FX_REC_TRI, (uint8_t)(flags | FX_REC_FLAT), sizeof f);
    uint32_t k;
    if (p == NULL)
        return;
    for (k = 0; k < 3; k++) {
        f.xyz[k][0] = v[k]->x;
        f.xyz[k][1] = v[k]->y;
        f.xyz[k][2] = v[k]->z;
    }
    memcpy(f.rgba, v[2]->rgba, sizeof f.rgba);
    memcpy(p, &f, sizeof f);
    fx_record_rows(p, v);
}

void fx_record_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2)
{
    const fx_vtx *v[3];
    int full = r->texturing != 0 || r->fog;
    uint32_t one = full ? (uint32_t)sizeof(fx_vtx) : (uint32_t)sizeof(fx_rec_vtx), k;
    uint8_t flags = (uint8_t)((full ? FX_REC_FULL : 0u) | (r->with_viewport ? FX_REC_VIEWPORT : 0u));
    uint8_t *p;
    v[0] = v0;
    v[1] = v1;
    v[2] = v2;
    if (!full && !r->smooth) {
        fx_record_flat(r->rec, flags, v);
        return;
    }
    p = fx_rec_alloc(r->rec, FX_REC_TRI, flags, 3u * one);
    if (p == NULL)
        return;
    fx_record_rows(p, v);
    for (k = 0; k < 3; k++, p += one) {
        if (full) {
            memcpy(p, v[k], sizeof(fx_vtx));
        } else {
            fx_rec_vtx c;
            c.x = v[k]->x;
            c.y = v[k]->y;
            c.z = v[k]->z;
            c.w = v[k]->w;
            memcpy(c.rgba, v[k]->rgba, sizeof c.rgba);
            memcpy(p, &c, sizeof c);
        }
    }
}

#if FX_CFG_LINES
void fx_record_prim(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple)
{
    /* the pixels it reaches beyond its vertices along y: half its width or size (<= 64
     * pixels: FX_MAX_LINE_WIDTH, FX_MAX_POINT_SIZE), in 1/256 pixel */
    int32_t half = (int32_t)(b != NULL ? r->st->line_width : r->st->point_size) *
                   ((1 << FX_SUBPIXEL_BITS) / 2);
    fx_rec_prim p;
    size_t bytes = sizeof p - (b != NULL ? 0u : sizeof p.v[0]);   /* a point: one vertex */
    uint8_t flags = (uint8_t)((b != NULL ? FX_REC_LINE : 0u) | (r->with_viewport ? FX_REC_VIEWPORT : 0u));
    uint8_t *out = fx_rec_alloc(r->rec, FX_REC_PRIM, flags, (uint32_t)bytes);
    int32_t lo = fx_vtx_snap(a->y), hi = lo;
    if (out == NULL)
        return;
    if (b != NULL) {
        int32_t y = fx_vtx_snap(b->y);
        lo = y < lo ? y : lo;
        hi = y > hi ? y : hi;
    }
    p.stipple = stipple;
    p.unused = 0;
    p.v[0] = *a;
    if (b != NULL)
        p.v[1] = *b;
    memcpy(out, &p, bytes);
    /* a pixel beyond the width for the rounding of the rows */
    fx_record_extent(out, lo - half - 256, hi + half + 256);
}
#endif

fx_error fx_frame_begin(fx_context *ctx, void *arena, uint32_t arena_bytes,
                        uint16_t frame_height, uint16_t band_rows)
{
    const fx_buffer *cb;
    uintptr_t misalign;
    if (ctx == NULL)
        return FX_INVALID_VALUE;
    if (ctx->rec.mode != FX_REC_OFF) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return FX_INVALID_OPERATION;
    }
    cb = fx_draw_target(ctx);
    if (arena == NULL || band_rows == 0 || frame_height == 0 || frame_height > FX_MAX_SIZE ||
        band_rows > frame_height || cb == NULL || cb->height < band_rows ||
        (ctx->depth.data && ctx->depth.height < band_rows) ||
        (ctx->stencil.data && ctx->stencil.height < band_rows) ||
        (ctx->accum.data && ctx->accum.height < band_rows)) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return FX_INVALID_VALUE;
    }
    /* records hold pointers (in fx_state): start on an 8-byte boundary */
    misalign = (8u - ((uintptr_t)arena & 7u)) & 7u;
    if (arena_bytes < misalign + 64u) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return FX_INVALID_VALUE;
    }
    ctx->rec.base = (uint8_t *)arena + misalign;
    ctx->rec.size = (arena_bytes - (uint32_t)misalign) & ~7u;
    ctx->rec.used = 0;
    ctx->rec.last_state = 0;
    ctx->rec.overflow = 0;
    ctx->rec.mode = FX_REC_RECORDING;
    ctx->frame_height = frame_height;
    ctx->band_rows = band_rows;
    ctx->band_row0 = 0;
    return FX_NO_ERROR;
}

/* Out of line: its copies are not on the stack while the triangle is drawn. */
static FX_NOINLINE void fx_load_tri(const uint8_t *p, uint8_t flags, fx_vtx v[3])
{
    uint32_t k;
    memset(v, 0, 3 * sizeof v[0]);
    if (flags & FX_REC_FLAT) {
        fx_rec_flat f;
        memcpy(&f, p, sizeof f);
        for (k = 0; k < 3; k++) {
            v[k].x = f.xyz[k][0];
            v[k].y = f.xyz[k][1];
            v[k].z = f.xyz[k][2];
            v[k].w = FX_ONE;
            memcpy(v[k].rgba, f.rgba, sizeof f.rgba);
        }
        return;
    }
    for (k = 0; k < 3; k++) {
        if (flags & FX_REC_FULL) {
            memcpy(&v[k], p + k * sizeof(fx_vtx), sizeof(fx_vtx));
        } else {
            fx_rec_vtx c;
            memcpy(&c, p + k * sizeof(fx_rec_vtx), sizeof c);
            v[k].x = c.x;
            v[k].y = c.y;
            v[k].z = c.z;
            v[k].w = c.w;
            memcpy(v[k].rgba, c.rgba, sizeof c.rgba);
        }
    }
}

#if FX_CFG_LINES
/* A point or line record: the raster prepared for its kind of geometry unless it is. */
static FX_NOINLINE void fx_replay_prim(fx_context *ctx, const uint8_t *p, uint8_t flags,
                                       int *ready, uint8_t *ready_vp)
{
    fx_raster *r = &ctx->work.raster;
    fx_vtx *v = ctx->work.replay;
    uint32_t stipple;
    uint8_t vp = (uint8_t)((flags & FX_REC_VIEWPORT) != 0);
    memcpy(&stipple, p, sizeof stipple);
    memcpy(v, p + offsetof(fx_rec_prim, v), ((flags & FX_REC_LINE) ? 2u : 1u) * sizeof v[0]);
    if (!*ready || vp != *ready_vp) {
        *ready = fx_raster_begin(ctx, r, vp);
        *ready_vp = vp;
        r->dirty = &ctx->dirty;
    }
    if (!*ready)
        return;
    if (flags & FX_REC_LINE)
        (void)fx_raster_line(r, &v[0], &v[1], stipple);
    else
        fx_raster_point(r, &v[0]);
}
#endif

/* Replays every record into the band now set in ctx. */
static void fx_replay_band(fx_context *ctx)
{
    const fx_recorder *rec = &ctx->rec;
    uint32_t at = 0;
    fx_raster *r = &ctx->work.raster;
    fx_vtx *v = ctx->work.replay;
    int ready = 0;
    uint8_t ready_vp = 0;
    int32_t y0, y1;
    fx_band_window_rows(ctx, fx_draw_target(ctx), &y0, &y1);
    while (at < rec->used) {
        fx_rec_header h;
        const uint8_t *p = rec->base + at + sizeof h;
        memcpy(&h, rec->base + at, sizeof h);
        at += (uint32_t)sizeof h + h.bytes;
        if (h.type == FX_REC_STATE) {
            memcpy(&ctx->state, p, sizeof ctx->state);
            ready = 0;
        } else if (h.type == FX_REC_TRI) {
            uint8_t vp = (uint8_t)((h.flags & FX_REC_VIEWPORT) != 0);
            if (h.row_hi < y0 || h.row_lo > y1)
                continue;
            fx_load_tri(p, h.flags, v);
            if (!ready || vp != ready_vp) {
                ready = fx_raster_begin(ctx, r, vp);
                ready_vp = vp;
                /* the band's dirty box, in band memory rows (fx_frame_end moves it) */
                r->dirty = &ctx->dirty;
            }
            if (ready)
                fx_raster_triangle(r, &v[0], &v[1], &v[2]);
#if FX_CFG_LINES
        } else if (h.type == FX_REC_PRIM) {
            if (h.row_hi < y0 || h.row_lo > y1)
                continue;
            fx_replay_prim(ctx, p, h.flags, &ready, &ready_vp);
#endif
        } else {
            fx_rec_op op;
            memcpy(&op, p, sizeof op);
            if (h.type == FX_REC_CLEAR)
                fx_clear(ctx, op.arg);
#if FX_CFG_DEPTH_TEXTURE
            else if (h.type == FX_REC_PEEL_COPY)
                fx_peel_copy(ctx);
#endif
            else
                fx_accum(ctx, (fx_enum)op.arg, op.value);
        }
    }
}

fx_error fx_frame_end(fx_context *ctx, fx_band_fn band_done, void *user)
{
    fx_error result = FX_NO_ERROR;
    uint32_t row0;
    if (ctx == NULL)
        return FX_INVALID_VALUE;
    if (ctx->rec.mode != FX_REC_RECORDING) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return FX_INVALID_OPERATION;
    }
    if (ctx->rec.overflow) {
        result = FX_OUT_OF_MEMORY;
    } else {
        fx_rect frame_dirty = ctx->dirty;
        /* the state after recording, kept in the context's scratch (not the stack:
         * fx_state is several hundred bytes) while the replay changes it */
        ctx->work.band_saved = ctx->state;
        ctx->rec.mode = FX_REC_REPLAYING;
        for (row0 = 0; row0 < ctx->frame_height; row0 += ctx->band_rows) {
            uint16_t rows = (uint16_t)(ctx->frame_height - row0 < ctx->band_rows
                                           ? ctx->frame_height - row0 : ctx->band_rows);
            fx_rect d;
            ctx->band_row0 = (uint16_t)row0;
            /* Draws and clears of a band grow the dirty box in the band's memory rows:
             * each band's box, moved down by the band's first row, joins the frame's,
             * so fx_dirty_rect gives the whole frame's box (issue 17, C4).  The
             * callback sees the frame's box so far. */
            memset(&ctx->dirty, 0, sizeof ctx->dirty);
            fx_replay_band(ctx);
            d = ctx->dirty;
            if (d.w != 0)
                fx_dirty_add(&frame_dirty, d.x, d.y + (int32_t)row0, d.x + d.w,
                             d.y + d.h + (int32_t)row0);
            ctx->dirty = frame_dirty;
            if (band_done && band_done(user, ctx, (uint16_t)row0, rows) != 0) {
                result = FX_BAND_ABORTED;
                fx_set_error(ctx, FX_BAND_ABORTED);
                break;
            }
        }
        ctx->state = ctx->work.band_saved;
    }
    memset(&ctx->rec, 0, sizeof ctx->rec);
    ctx->frame_height = 0;
    ctx->band_rows = 0;
    ctx->band_row0 = 0;
    return result;
}

#else /* FX_CFG_BAND == 0: nothing is ever recorded */

int fx_record_state(fx_context *ctx)
{
    (void)ctx;
    return 1;
}

int fx_record_op(fx_context *ctx, uint8_t type, uint32_t arg, fx_fixed value)
{
    (void)ctx; (void)type; (void)arg; (void)value;
    return 0;
}

void fx_record_triangle(const fx_raster *r, const fx_vtx *v0, const fx_vtx *v1, const fx_vtx *v2)
{
    (void)r; (void)v0; (void)v1; (void)v2;
}

#if FX_CFG_LINES
void fx_record_prim(const fx_raster *r, const fx_vtx *a, const fx_vtx *b, uint32_t stipple)
{
    (void)r; (void)a; (void)b; (void)stipple;
}
#endif

fx_error fx_frame_begin(fx_context *ctx, void *arena, uint32_t arena_bytes,
                        uint16_t frame_height, uint16_t band_rows)
{
    (void)arena; (void)arena_bytes; (void)frame_height; (void)band_rows;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
    return FX_INVALID_OPERATION;
}

fx_error fx_frame_end(fx_context *ctx, fx_band_fn band_done, void *user)
{
    (void)band_done; (void)user;
    if (ctx) fx_set_error(ctx, FX_INVALID_OPERATION);
    return FX_INVALID_OPERATION;
}

#endif

static uint32_t fx_band_buffer(fx_format f, uint16_t width, uint16_t rows)
{
    return f == FX_FORMAT_NONE ? 0 : fx_buffer_bytes(f, width, rows);
}

fx_error fx_band_memory(fx_memory_plan *plan, fx_format color, uint16_t width, uint16_t band_rows,
                        uint8_t depth_bits, uint8_t stencil_planes, uint8_t accum,
                        uint32_t flat, uint32_t smooth, uint32_t textured, uint32_t states,
                        uint32_t ops)
{
    uint32_t hdr = (uint32_t)sizeof(fx_rec_header);
    uint64_t arena;
    fx_memory_plan p;
    if (plan == NULL || !fx_is_color_format(color) || width == 0 || band_rows == 0 ||
        width > FX_MAX_SIZE || band_rows > FX_MAX_SIZE ||
        (depth_bits != 0 && depth_bits != 16 && depth_bits != 24) || stencil_planes > 8 ||
        accum > 1)
        return FX_INVALID_VALUE;
    p.color = fx_buffer_bytes(color, width, band_rows);
    p.depth = depth_bits ? fx_band_buffer(depth_bits == 16 ? FX_DEPTH16 : FX_DEPTH24,
                                              width, band_rows) : 0;
    p.stencil = stencil_planes
                        ? fx_band_buffer((fx_format)(FX_STENCIL1 + stencil_planes - 1), width,
                                         band_rows)
                        : 0;
    p.accum = accum ? fx_band_buffer(FX_ACCUM16, width, band_rows) : 0;
    p.context = (uint32_t)sizeof(fx_context);
    arena = (uint64_t)flat * (hdr + fx_align8(sizeof(fx_rec_flat))) +
            (uint64_t)smooth * (hdr + fx_align8(3u * sizeof(fx_rec_vtx))) +
            (uint64_t)textured * (hdr + fx_align8(3u * sizeof(fx_vtx))) +
            (uint64_t)states * (hdr + fx_align8(sizeof(fx_state))) +
            (uint64_t)ops * (hdr + fx_align8(sizeof(fx_rec_op))) + 8u;
    if (arena > 0xFFFFFFFFu)
        return FX_INVALID_VALUE;   /* *plan untouched */
    p.arena = (uint32_t)arena;
    p.total = p.color + p.depth + p.stencil + p.accum + p.context +
                  p.arena;
    *plan = p;
    return FX_NO_ERROR;
}
