/* Accumulation buffer: Mesa's arithmetic (truncation, wrap), the saturating option,
 * RETURN under the colour mask and scissor, clears, and bad input. */
#include <string.h>
#include "fixel.h"
#include "../check.h"

#define W 8
#define H 4

static uint8_t color_mem[W * H * 4];
static int16_t accum_mem[W * H * 4 + 8];

static void setup(fx_context *ctx, fx_format f)
{
    fx_buffer cb, ab;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&cb, f, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&ab, FX_ACCUM16, W, H, accum_mem, W * H * 8), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &cb);
    fx_attach(ctx, FX_ACCUM, &ab);
    fx_viewport(ctx, 0, 0, W, H);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

static void fill(fx_context *ctx, fx_fixed r, fx_fixed g, fx_fixed b, fx_fixed a)
{
    fx_clear_color(ctx, r, g, b, a);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
}

static void test_mesa_wrap(void)
{
    fx_context ctx;
    setup(&ctx, FX_RGBA8888);
    fill(&ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    fx_accum(&ctx, FX_LOAD, FX_ONE * 9 / 10);
    CHECK_EQ(accum_mem[0], 29490);              /* trunc(0.9 * 32767) */
    fx_accum(&ctx, FX_ADD, FX_ONE / 2);          /* 29490 + 16383.5 wraps */
    CHECK_EQ(accum_mem[0], (int16_t)(29490 + 16383 - 65536));
    fx_accum(&ctx, FX_RETURN, FX_ONE);
    CHECK_EQ(color_mem[0], 0);                  /* OSMesa returns R = 0 here too (measured) */
    /* the saturating option instead */
    fx_accum_saturate(&ctx, 1);
    fill(&ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    fx_accum(&ctx, FX_LOAD, FX_ONE * 9 / 10);
    fx_accum(&ctx, FX_ADD, FX_ONE / 2);
    CHECK_EQ(accum_mem[0], 32767);
    fx_accum(&ctx, FX_RETURN, FX_ONE);
    CHECK_EQ(color_mem[0], 255);
}

static void test_average_and_mult(void)
{
    fx_context ctx;
    int i;
    setup(&ctx, FX_RGB565);
    fx_clear_accum(&ctx, 0, 0, 0, 0);
    fx_clear(&ctx, FX_ACCUM_BUFFER_BIT);
    CHECK_EQ(accum_mem[5], 0);
    for (i = 0; i < 8; i++) {
        fill(&ctx, (i & 1) ? FX_ONE : 0, FX_ONE / 2, 0, FX_ONE);
        fx_accum(&ctx, FX_ACCUM_OP, FX_ONE / 8);
    }
    fx_accum(&ctx, FX_RETURN, FX_ONE);
    {
        /* red: half the frames white: 4 * trunc(255/255 * 4095.875) = 16380 -> 127.5 */
        uint32_t v = (uint32_t)color_mem[0] | (uint32_t)color_mem[1] << 8;
        CHECK_EQ(v >> 11, 15);                  /* 16380 / 32767 * 255 = 127.47 -> 127 -> 15 */
    }
    fx_accum(&ctx, FX_MULT, FX_ONE * 2);
    CHECK_EQ(accum_mem[0], 32760);
    /* green 0.5 is 130 in 565: 8 * trunc(130 / 255 * 4095.875) = 16704, doubled past
     * 16 bits it wraps */
    CHECK_EQ(accum_mem[1], (int16_t)(2 * 16704 - 65536));
    /* minus the colour RETURN left (red 15 in 565 reads as 123) */
    fx_accum(&ctx, FX_ACCUM_OP, -FX_ONE);
    CHECK_EQ(accum_mem[0], 32760 - 15805);
    fx_accum(&ctx, (fx_enum)12345, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
}

static void test_mask_scissor_clear(void)
{
    fx_context ctx;
    setup(&ctx, FX_RGBA8888);
    fx_clear_accum(&ctx, FX_ONE / 2, -3 * FX_ONE, FX_ONE, FX_ONE);
    fx_clear(&ctx, FX_ACCUM_BUFFER_BIT);
    CHECK_EQ(accum_mem[0], 16383);
    CHECK_EQ(accum_mem[1], -32767);              /* clamped to -1 */
    fill(&ctx, 0, 0, 0, 0);
    fx_color_mask(&ctx, 1, 0, 1, 0);
    fx_scissor(&ctx, 2, 1, 3, 2);                /* window rows 1..2: memory rows 1..2 */
    fx_enable(&ctx, FX_SCISSOR_TEST);
    fx_accum(&ctx, FX_RETURN, FX_ONE);
    CHECK_EQ(color_mem[(1 * W + 2) * 4 + 0], 127);  /* round(16383 / 32767 * 255) */
    CHECK_EQ(color_mem[(1 * W + 2) * 4 + 2], 255);
    CHECK_EQ(color_mem[(1 * W + 2) * 4 + 3], 0);    /* alpha masked */
    CHECK_EQ(color_mem[(1 * W + 1) * 4 + 0], 0);    /* outside the box */
    CHECK_EQ(color_mem[(0 * W + 2) * 4 + 0], 0);
    fx_disable(&ctx, FX_SCISSOR_TEST);
    /* no accumulation buffer: invalid operation, nothing written */
    fx_attach(&ctx, FX_ACCUM, NULL);
    fx_accum(&ctx, FX_RETURN, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK_EQ(accum_mem[W * H * 4], 0);               /* guard words past the buffer */
}

int main(void)
{
    test_mesa_wrap();
    test_average_and_mult();
    test_mask_scissor_clear();
    return CHECK_END(__FILE__);
}
