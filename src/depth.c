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
               bytes);
#else
    if (ctx != NULL)
        fx_set_error(ctx, FX_INVALID_OPERATION);   /* the feature is not built */
#endif
}

int fx_peel_prepare(const fx_context *ctx, fx_raster *r)
{
#if FX_CFG_DEPTH_TEXTURE
    if (!(ctx->state.enables & FX_EN_PEEL_TEST) || !r->depth_test || ctx->peel.data == NULL)
        return 1;
    if (!fx_peel_ready(ctx))
        return 0;
    r->peel_test = 1;
    r->peel = (const uint8_t *)ctx->peel.data;
    r->peel_stride = ctx->peel.stride;
    r->peel_func = ctx->state.peel_func;
#else
    (void)ctx;
    (void)r;
#endif
    return 1;
}
