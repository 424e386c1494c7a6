/* Depth test and depth values (GL 1.5 4.1.6). */
#include <string.h>
#include "fx_depth.h"

int32_t fx_depth_units(uint8_t bits, int32_t z)
{
    uint64_t p;
    int32_t neg = z < 0;
    if (bits != 16)
        return z;
    /* |z| * 65535 / (2^24 - 1), rounded; x / (2^24 - 1) == (x + (x >> 24) + 1) >> 24
     * for x < 2^48, and here x < 2^47 */
    p = (uint64_t)(neg ? -(int64_t)z : z) * 65535u + 8388607u;
    p = (p + (p >> 24) + 1u) >> 24;
    return neg ? -(int32_t)p : (int32_t)p;
}

uint32_t fx_depth_clear_value(uint8_t bits, uint32_t z24)
{
    return fx_frag_depth((uint32_t)fx_depth_units(bits, (int32_t)(z24 << FX_Z_FRAC)));
}


#if FX_CFG_DEPTH_TEXTURE
/* Both depth buffers of one format: what the peel copy and the peel test need. */
static int fx_peel_ready(const fx_context *ctx)
{
    return ctx->depth.data != NULL && ctx->peel.data != NULL &&
           ctx->depth.format == ctx->peel.format;
}
#endif

void fx_peel_copy(fx_context *ctx)
{
#if FX_CFG_DEPTH_TEXTURE
    fx_rect box;
    int32_t row;
    uint32_t word, skip, bytes;
    if (ctx == NULL)
        return;
    if (!fx_peel_ready(ctx)) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return;
    }
    if (fx_record_op(ctx, FX_REC_PEEL_COPY, 0, 0) || !fx_window_box(ctx, &ctx->depth, &box))
        return;
    /* both buffers hold the same words per pixel: 2 bytes for 16 bits, 4 for 24 */
    word = ctx->depth.format == FX_DEPTH16 ? 2u : 4u;
    skip = (uint32_t)box.x * word;
    bytes = (uint32_t)box.w * word;
    for (row = box.y; row < box.y + box.h; row++)
        memcpy((uint8_t *)ctx->peel.data + (uint32_t)row * ctx->peel.stride + skip,
               (const uint8_t *)ctx->depth.data + (uint32_t)row * ctx->depth.stride + skip,
               (size_t)bytes);   /* at most FX_MAX_SIZE * 4 bytes, within a 16-bit size_t */
#else
    if (ctx != NULL)
        fx_set_error(ctx, FX_INVALID_OPERATION);   /* the feature is not built */
#endif
}

#if FX_CFG_DEPTH_TEXTURE
int fx_peel_prepare(const fx_context *ctx, fx_raster *r)
{
    if (!(ctx->state.enables & FX_EN_PEEL_TEST) || !r->depth_test || ctx->peel.data == NULL)
        return 1;
    if (!fx_peel_ready(ctx))
        return 0;
    r->peel_test = 1;
    r->peel = (const uint8_t *)ctx->peel.data;
    r->peel_stride = ctx->peel.stride;
    r->peel_func = ctx->state.peel_func;
    return 1;
}
#endif

#if FX_CFG_DEPTH_TEXTURE
/* d of a `from`-bit buffer in `to` bits (16 or 24), rounded: d (2^to - 1) / (2^from - 1). */
static uint32_t fx_depth_convert(uint32_t d, uint32_t from, uint32_t to)
{
    uint32_t max_from = (1u << from) - 1u, max_to = (1u << to) - 1u;
    if (from == to)
        return d;
    /* d * max_to < 2^48 */
    return (uint32_t)(((uint64_t)d * max_to + max_from / 2u) / max_from);
}
#endif

void fx_copy_depth(fx_context *ctx, int32_t x, int32_t y, uint16_t width, uint16_t height,
                   fx_format format, void *texels)
{
#if FX_CFG_DEPTH_TEXTURE
    const fx_buffer *b;
    uint32_t from, to, i, j;
    if (ctx == NULL)
        return;
    b = &ctx->depth;
    if (ctx->rec.mode != FX_REC_OFF || b->data == NULL) {
        fx_set_error(ctx, FX_INVALID_OPERATION);
        return;
    }
    if (format != FX_DEPTH16 && format != FX_DEPTH24) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (texels == NULL || x < 0 || y < 0 || width == 0 || height == 0 ||
        x + (int32_t)width > (int32_t)b->width || y + (int32_t)height > (int32_t)b->height) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    from = b->format == FX_DEPTH16 ? 16u : 24u;
    to = format == FX_DEPTH16 ? 16u : 24u;
    for (j = 0; j < height; j++) {
        /* window row y + j is memory row height - 1 - (y + j) */
        const uint8_t *row = (const uint8_t *)b->data +
                             (uint32_t)(b->height - 1 - (y + (int32_t)j)) * b->stride;
        for (i = 0; i < width; i++) {
            uint32_t d, at = j * width + i;
            if (from == 16)
                d = ((const uint16_t *)(const void *)row)[(uint32_t)x + i];
            else
                d = ((const uint32_t *)(const void *)row)[(uint32_t)x + i] & FX_DEPTH24_MAX;
            d = fx_depth_convert(d, from, to);
            if (to == 16) {
                uint16_t v = (uint16_t)d;
                memcpy((uint8_t *)texels + 2u * at, &v, sizeof v);
            } else {
                memcpy((uint8_t *)texels + 4u * at, &d, sizeof d);
            }
        }
    }
#else
    (void)x; (void)y; (void)width; (void)height; (void)format; (void)texels;
    fx_peel_copy(ctx);   /* not built: the same FX_INVALID_OPERATION */
#endif
}
