/* User clip planes: eye-space half-spaces, specified through the modelview; plus the
 * array-count check covering texture coordinate arrays. */
#include <string.h>
#include "fixel.h"
#include "../check.h"

#define W 32
#define H 32

static uint8_t color_mem[W * H * 4];

static const fx_fixed quad[] = {
    -FX_ONE, -FX_ONE, 0, FX_ONE, -FX_ONE, 0, FX_ONE, FX_ONE, 0, -FX_ONE, FX_ONE, 0,
};

static int lit(int x, int y)
{
    return color_mem[((H - 1 - y) * W + x) * 4] != 0;
}

static void setup(fx_context *ctx)
{
    fx_buffer cb;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&cb, FX_RGBA8888, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &cb);
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    fx_vertex_array(ctx, 3, FX_FIXED_TYPE, 0, 4, 0, quad);
}

static void test_half_space(void)
{
    fx_context ctx;
    const fx_fixed keep_right[4] = { FX_ONE, 0, 0, 0 };
    int x, y, bad = 0;
    setup(&ctx);
    /* specified under a translation by -0.5 in x: the eye plane is x_eye >= -0.5 */
    fx_translate(&ctx, -FX_ONE / 2, 0, 0);
    fx_clip_plane(&ctx, FX_CLIP_PLANE0, keep_right);
    fx_load_identity(&ctx);
    fx_enable(&ctx, FX_CLIP_PLANE0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 0, 4);
    /* x_eye = -0.5 is window x 8 */
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            if (lit(x, y) != (x >= 8))
                bad++;
    CHECK_EQ(bad, 0);
    fx_disable(&ctx, FX_CLIP_PLANE0);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 0, 4);
    CHECK(lit(0, 0) && lit(W - 1, H - 1));
    fx_clip_plane(&ctx, FX_CLIP_PLANE0 + FX_USER_CLIP_PLANES, keep_right);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_clip_plane(&ctx, FX_CLIP_PLANE1, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_scale(&ctx, 100 * FX_ONE, FX_ONE, FX_ONE);   /* beyond the inverse's range */
    fx_clip_plane(&ctx, FX_CLIP_PLANE1, keep_right);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
}

static void test_two_planes_strip(void)
{
    fx_context ctx;
    const fx_fixed below[4] = { 0, -FX_ONE, 0, FX_ONE / 4 };   /* y_eye <= 0.25 */
    const fx_fixed left[4] = { -FX_ONE, 0, 0, 0 };             /* x_eye <= 0 */
    int x, y, bad = 0;
    setup(&ctx);
    fx_clip_plane(&ctx, FX_CLIP_PLANE0, below);
    fx_clip_plane(&ctx, FX_CLIP_PLANE1, left);
    fx_enable(&ctx, FX_CLIP_PLANE0);
    fx_enable(&ctx, FX_CLIP_PLANE1);
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 0, 4);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            if (lit(x, y) != (x < 16 && y < 20))
                bad++;
    CHECK_EQ(bad, 0);
}

static void test_texcoord_count(void)
{
    fx_context ctx;
    const fx_fixed tc[2 * 2] = { 0, 0, FX_ONE, 0 };
    setup(&ctx);
    fx_texcoord_array(&ctx, 1, 2, FX_FIXED_TYPE, 0, 2, 0, tc);  /* only 2 of 4 */
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 0, 4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK(!lit(5, 5));
}

int main(void)
{
    test_half_space();
    test_two_planes_strip();
    test_texcoord_count();
    return CHECK_END(__FILE__);
}
