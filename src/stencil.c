/* Stencil state and clear on packed bit planes (GL 1.5 4.1.5, GL 2.0 two-sided); the
 * per-fragment test and operations, and the planes' layout, are in fx_stencil.h. */
#include <string.h>
#include "fx_stencil.h"

#if FX_CFG_STENCIL

static int fx_face_slots(fx_enum face, uint8_t *first, uint8_t *last)
{
    switch (face) {
    case FX_FRONT: *first = 0; *last = 0; return 1;
    case FX_BACK: *first = 1; *last = 1; return 1;
    case FX_FRONT_AND_BACK: *first = 0; *last = 1; return 1;
    default: return 0;
    }
}

/* The low N bits of the stencil buffer attached (all 8 when none is). */
static uint32_t fx_stencil_max(const fx_context *ctx)
{
    uint32_t n = fx_stencil_planes(ctx->stencil.format);
    return n ? ((uint32_t)1 << n) - 1u : 255u;
}

static int32_t fx_stencil_op_index(fx_enum op)
{
    switch (op) {
    case FX_KEEP: return FX_SOP_KEEP;
    case FX_ZERO: return FX_SOP_ZERO;
    case FX_REPLACE: return FX_SOP_REPLACE;
    case FX_INCR: return FX_SOP_INCR;
    case FX_DECR: return FX_SOP_DECR;
    case FX_INVERT: return FX_SOP_INVERT;
    case FX_INCR_WRAP: return FX_SOP_INCR_WRAP;
    case FX_DECR_WRAP: return FX_SOP_DECR_WRAP;
    default: return -1;
    }
}

void fx_stencil_func_separate(fx_context *ctx, fx_enum face, fx_enum func, int32_t ref,
                              uint32_t mask)
{
    uint8_t first, last, i;
    int32_t f;
    if (ctx == NULL)
        return;
    f = fx_func_index(func);
    if (!fx_face_slots(face, &first, &last) || f < 0) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    for (i = first; i <= last; i++) {
        ctx->state.stencil[i].func = (uint8_t)f;
        ctx->state.stencil[i].ref = (uint8_t)fx_clamp32(ref, 0, 255);
        ctx->state.stencil[i].value_mask = (uint8_t)(mask & 0xFFu);
    }
}

void fx_stencil_op_separate(fx_context *ctx, fx_enum face, fx_enum sfail, fx_enum dpfail,
                            fx_enum dppass)
{
    uint8_t first, last, i;
    int32_t a = fx_stencil_op_index(sfail), b = fx_stencil_op_index(dpfail);
    int32_t c = fx_stencil_op_index(dppass);
    if (ctx == NULL)
        return;
    if (!fx_face_slots(face, &first, &last) || a < 0 || b < 0 || c < 0) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    for (i = first; i <= last; i++) {
        ctx->state.stencil[i].sfail = (uint8_t)a;
        ctx->state.stencil[i].dpfail = (uint8_t)b;
        ctx->state.stencil[i].dppass = (uint8_t)c;
    }
}

void fx_stencil_mask_separate(fx_context *ctx, fx_enum face, uint32_t mask)
{
    uint8_t first, last, i;
    if (ctx == NULL)
        return;
    if (!fx_face_slots(face, &first, &last)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    for (i = first; i <= last; i++)
        ctx->state.stencil[i].write_mask = (uint8_t)(mask & 0xFFu);
}

void fx_clear_stencil(fx_context *ctx, int32_t s)
{
    if (ctx == NULL)
        return;
    /* GL masks the clear value to the buffer's bits when it clears */
    ctx->state.clear_stencil = (uint8_t)((uint32_t)s & 0xFFu);
}

/* Per-draw stencil state for an N-bit buffer: ref clamped, masks cut to N bits. */
void fx_stencil_prepare(const fx_context *ctx, fx_stencil_draw *out)
{
    uint32_t max = fx_stencil_max(ctx);
    uint8_t i;
    for (i = 0; i < 2; i++) {
        const struct fx_stencil_face *f = &ctx->state.stencil[i];
        out->face[i] = *f;
        out->face[i].ref = (uint8_t)(f->ref > max ? max : f->ref);
        out->face[i].value_mask = (uint8_t)(f->value_mask & max);
        out->face[i].write_mask = (uint8_t)(f->write_mask & max);
    }
    out->max = (uint8_t)max;
}

/* Sets bits x0 .. x1 - 1 of a packed row to `fill` (0x00 or 0xFF): partial bytes at
 * the ends, whole bytes between. */
static void fx_bits_fill(uint8_t *row, int32_t x0, int32_t x1, uint8_t fill)
{
    uint32_t a = (uint32_t)x0, b = (uint32_t)x1;
    while (a < b && (a & 7u) != 0) {
        uint8_t m = (uint8_t)(1u << (a & 7u));
        row[a >> 3] = (uint8_t)((row[a >> 3] & ~m) | (fill & m));
        a++;
    }
    if (b - a >= 8u) {
        memset(row + (a >> 3), fill, (size_t)((b - a) >> 3));
        a += (b - a) & ~7u;
    }
    while (a < b) {
        uint8_t m = (uint8_t)(1u << (a & 7u));
        row[a >> 3] = (uint8_t)((row[a >> 3] & ~m) | (fill & m));
        a++;
    }
}

/* Clears the planes under the front write mask inside the box (memory rows/columns). */
void fx_stencil_clear(const fx_context *ctx, const fx_rect *box)
{
    const fx_buffer *sb = &ctx->stencil;
    uint32_t planes = fx_stencil_planes(sb->format), p;
    uint32_t max = fx_stencil_max(ctx);
    uint32_t wmask = ctx->state.stencil[0].write_mask & max;
    uint32_t value = ctx->state.clear_stencil & max;
    int32_t row;
    for (p = 0; p < planes; p++) {
        uint8_t fill = ((value >> p) & 1u) ? 0xFF : 0x00;
        if (!(wmask & (1u << p)))
            continue;
        for (row = box->y; row < box->y + box->h; row++)
            fx_bits_fill((uint8_t *)sb->data + (p * sb->height + (uint32_t)row) * sb->stride,
                         box->x, box->x + box->w, fill);
    }
}

#else /* FX_CFG_STENCIL == 0: the calls report that the feature is not built */

void fx_stencil_func_separate(fx_context *ctx, fx_enum face, fx_enum func, int32_t ref,
                              uint32_t mask)
{
    (void)face; (void)func; (void)ref; (void)mask;
    fx_not_built(ctx);
}

void fx_stencil_op_separate(fx_context *ctx, fx_enum face, fx_enum sfail, fx_enum dpfail,
                            fx_enum dppass)
{
    (void)face; (void)sfail; (void)dpfail; (void)dppass;
    fx_not_built(ctx);
}

void fx_stencil_mask_separate(fx_context *ctx, fx_enum face, uint32_t mask)
{
    (void)face; (void)mask;
    fx_not_built(ctx);
}

void fx_clear_stencil(fx_context *ctx, int32_t s)
{
    (void)s;
    fx_not_built(ctx);
}

#endif

/* The forms for both faces, in every build (FX_CFG_STENCIL 0 reports the call). */
void fx_stencil_func(fx_context *ctx, fx_enum func, int32_t ref, uint32_t mask)
{
    fx_stencil_func_separate(ctx, FX_FRONT_AND_BACK, func, ref, mask);
}

void fx_stencil_op(fx_context *ctx, fx_enum sfail, fx_enum dpfail, fx_enum dppass)
{
    fx_stencil_op_separate(ctx, FX_FRONT_AND_BACK, sfail, dpfail, dppass);
}

void fx_stencil_mask(fx_context *ctx, uint32_t mask)
{
    fx_stencil_mask_separate(ctx, FX_FRONT_AND_BACK, mask);
}
