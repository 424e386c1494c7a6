/* Sorted transparency (docs/multipass.md): opaque geometry with the depth test first,
 * then the transparent triangles back to front with blending, depth writes off.  The
 * triangles come in the wrong order (near pane first) and fx_depth_sort puts them back
 * to front; the check is the colour where the panes overlap: the near (blue) pane must
 * be on top. */
#include "example.h"

static uint16_t frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H];
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
static const fx_fixed pos[12 * 3] = {
    F(-20), F(-20), F(-20),  F(20), F(-20), F(-20),  F(20), F(20), F(-20),  F(-20), F(20), F(-20),  /* wall */
    F(-3), F(-2), F(-10),    F(1), F(-2), F(-10),    F(1), F(2), F(-10),    F(-3), F(2), F(-10),    /* far pane */
    F(-1), F(-2), F(-6),     F(3), F(-2), F(-6),     F(3), F(2), F(-6),     F(-1), F(2), F(-6),     /* near pane */
};
static const uint8_t rgba[12 * 4] = {
    128, 128, 128, 255, 128, 128, 128, 255, 128, 128, 128, 255, 128, 128, 128, 255,
    255, 0, 0, 128, 255, 0, 0, 128, 255, 0, 0, 128, 255, 0, 0, 128,
    0, 0, 255, 128, 0, 0, 255, 128, 0, 0, 255, 128, 0, 0, 255, 128,
};
static const uint16_t wall[6] = {0, 1, 2, 0, 2, 3};
/* transparent triangles as an application might hold them: near pane first */
static uint16_t panes[12] = {8, 9, 10, 8, 10, 11, 4, 5, 6, 4, 6, 7};
static int32_t keys[4];

int main(void)
{
    fx_buffer color, depth;
    int fails = 0;
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    ex_camera(&ctx);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 12, FX_ONE, pos);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 12, rgba);

    /* 1) opaque */
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, wall);
    /* 2) sort the transparent triangles back to front under the current modelview */
    fx_depth_sort(&ctx, panes, 4, keys);
    fails += panes[0] != 4;   /* the far pane's triangles come first now */
    printf("%s fx_depth_sort: first triangle %u %u %u\n", panes[0] == 4 ? "ok  " : "FAIL",
           panes[0], panes[1], panes[2]);
    /* 3) draw them in that order, blended, depth test on and depth writes off */
    fx_enable(&ctx, FX_BLEND);
    fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    fx_depth_mask(&ctx, 0);
    fx_draw_elements(&ctx, FX_TRIANGLES, 12, FX_UNSIGNED_SHORT, panes);
    fx_depth_mask(&ctx, 1);
    fx_disable(&ctx, FX_BLEND);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* where both panes cover the wall: blue over (red over grey) = 96 0 160 */
    fails += ex_check(ex_chan(frame, 160, 120, 2) > ex_chan(frame, 160, 120, 0) + 48,
                      "near pane on top where the panes overlap", frame, 160, 120);
    /* the far pane alone: red over grey = 192 64 64 */
    fails += ex_check(ex_chan(frame, 120, 120, 0) > 160 && ex_chan(frame, 120, 120, 2) < 96,
                      "far pane alone", frame, 120, 120);
    return fails != 0;
}
