/* Decals and halos (docs/multipass.md, the seed's blend table): a shadow decal lying on
 * the floor, coplanar with it, drawn with polygon offset so that it wins the depth test
 * (LEQUAL, depth writes off) and blended with ZERO, ONE_MINUS_SRC_ALPHA (darkening by
 * its alpha); then a halo added with ONE, ONE. */
#include "example.h"

static uint16_t frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H];
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
static const fx_fixed pos[] = {
    F(-10), F(-2), F(-2),  F(10), F(-2), F(-2),  F(10), F(-2), F(-30),  F(-10), F(-2), F(-30),   /* floor */
    F(-1), F(-2), F(-7),   F(1), F(-2), F(-7),   F(1), F(-2), F(-9),    F(-1), F(-2), F(-9),     /* decal */
    F(3), F(0), F(-8),                                                                           /* halo fan */
    F(4), F(0), F(-8), F(3), F(1), F(-8), F(2), F(0), F(-8), F(3), F(-1), F(-8), F(4), F(0), F(-8),
};
static const uint8_t rgba[] = {
    160, 160, 160, 255, 160, 160, 160, 255, 160, 160, 160, 255, 160, 160, 160, 255,
    0, 0, 0, 128, 0, 0, 0, 128, 0, 0, 0, 128, 0, 0, 0, 128,
    96, 64, 32, 255,
    0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255,
};
static const uint16_t floor_quad[6] = {0, 1, 2, 0, 2, 3}, decal_quad[6] = {4, 5, 6, 4, 6, 7};

int main(void)
{
    fx_buffer color, depth;
    int fails = 0, before;
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    ex_camera(&ctx);
    fx_clear_color(&ctx, F(0.25), F(0.25), F(0.5), FX_ONE);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 14, FX_ONE, pos);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 14, rgba);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, floor_quad);
    before = ex_chan(frame, 160, 80, 0);

    /* the shadow: coplanar with the floor, pulled forward by polygon offset */
    fx_enable(&ctx, FX_POLYGON_OFFSET_FILL);
    fx_polygon_offset(&ctx, -FX_ONE, -FX_ONE);
    fx_depth_func(&ctx, FX_LEQUAL);
    fx_depth_mask(&ctx, 0);
    fx_enable(&ctx, FX_BLEND);
    fx_blend_func(&ctx, FX_ZERO, FX_ONE_MINUS_SRC_ALPHA);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, decal_quad);
    fx_disable(&ctx, FX_POLYGON_OFFSET_FILL);

    /* the halo: added, hot centre to black rim */
    fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
    fx_draw_arrays(&ctx, FX_TRIANGLE_FAN, 8, 6);
    fx_disable(&ctx, FX_BLEND);
    fx_depth_mask(&ctx, 1);
    fx_depth_func(&ctx, FX_LESS);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* (0, -2, -8) is the decal's centre: the floor's 160 times (1 - 128/255) */
    fails += ex_check(before > 150 && ex_chan(frame, 160, 80, 0) > 70 && ex_chan(frame, 160, 80, 0) < 92,
                      "shadow decal halves the floor", frame, 160, 80);
    fails += ex_check(ex_chan(frame, 160, 60, 0) > 150, "floor outside the decal", frame, 160, 60);
    /* (3, 0, -8), the halo's centre: the sky 64 64 128 plus 96 64 32 */
    fails += ex_check(ex_chan(frame, 220, 120, 0) > 150 && ex_chan(frame, 220, 120, 2) > 150,
                      "halo added to the sky", frame, 220, 120);
    return fails != 0;
}
