/* Depth peeling with two depth buffers (docs/multipass.md): transparency without sorting.
 * Two transparent panes cross in front of a grey wall, so no order of the two polygons
 * is right everywhere: left of the crossing the red pane is nearer, right of it the blue
 * one.  Back-to-front peeling with the peel buffer (FX_DEPTH_PEEL, a second, read-only
 * depth buffer) finds, layer by layer, the farthest surface in front of the layer
 * before, and blends it over the image.  The checks: the nearer pane's colour dominates
 * on both sides, where drawing the panes in one fixed order gets one side wrong. */
#include "example.h"

static uint16_t frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H], peelbuf[EX_W * EX_H];
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
static const fx_fixed pos[12 * 3] = {
    F(-20), F(-20), F(-20),  F(20), F(-20), F(-20),  F(20), F(20), F(-20),  F(-20), F(20), F(-20),  /* wall */
    F(-4), F(-2), F(-6),     F(4), F(-2), F(-10),    F(4), F(2), F(-10),    F(-4), F(2), F(-6),     /* red: near on the left */
    F(-4), F(-2), F(-10),    F(4), F(-2), F(-6),     F(4), F(2), F(-6),     F(-4), F(2), F(-10),    /* blue: near on the right */
};
static const uint8_t rgba[12 * 4] = {
    128, 128, 128, 255, 128, 128, 128, 255, 128, 128, 128, 255, 128, 128, 128, 255,
    255, 0, 0, 128, 255, 0, 0, 128, 255, 0, 0, 128, 255, 0, 0, 128,
    0, 0, 255, 128, 0, 0, 255, 128, 0, 0, 255, 128, 0, 0, 255, 128,
};
static const uint16_t wall[6] = {0, 1, 2, 0, 2, 3};
static const uint16_t panes[12] = {4, 5, 6, 4, 6, 7, 8, 9, 10, 8, 10, 11};

#define LAYERS 2   /* at most two panes over a pixel */

static void draw_panes(void)
{
    fx_draw_elements(&ctx, FX_TRIANGLES, 12, FX_UNSIGNED_SHORT, panes);
}

static void opaque(void)
{
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, wall);
}

/* Each layer: the farthest pane fragment in front of the peel buffer (depth cleared to
 * 0, GREATER, the peel test LESS, colour writes off), then that layer blended where its
 * depth is EQUAL, then its depth copied into the peel buffer for the next layer. */
static void peel(void)
{
    int layer;
    fx_peel_copy(&ctx);                    /* the opaque depth bounds the first layer */
    fx_peel_func(&ctx, FX_LESS);
    fx_enable(&ctx, FX_DEPTH_PEEL_TEST);
    fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    for (layer = 0; layer < LAYERS; layer++) {
        fx_clear_depth(&ctx, 0);
        fx_clear(&ctx, FX_DEPTH_BUFFER_BIT);
        fx_depth_func(&ctx, FX_GREATER);
        fx_color_mask(&ctx, 0, 0, 0, 0);
        draw_panes();
        fx_depth_func(&ctx, FX_EQUAL);
        fx_depth_mask(&ctx, 0);
        fx_color_mask(&ctx, 1, 1, 1, 1);
        fx_enable(&ctx, FX_BLEND);
        draw_panes();
        fx_disable(&ctx, FX_BLEND);
        fx_depth_mask(&ctx, 1);
        fx_peel_copy(&ctx);
    }
    fx_disable(&ctx, FX_DEPTH_PEEL_TEST);
    fx_clear_depth(&ctx, FX_ONE);
    fx_depth_func(&ctx, FX_LESS);
}

int main(void)
{
    fx_buffer color, depth, peel_buffer;
    int fails = 0;
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_buffer_init(&peel_buffer, FX_DEPTH16, EX_W, EX_H, peelbuf, sizeof peelbuf);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    fx_attach(&ctx, FX_DEPTH_PEEL, &peel_buffer);
    ex_camera(&ctx);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 12, FX_ONE, pos);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 12, rgba);

    /* one fixed order, depth writes off: the blue pane is blended last everywhere */
    opaque();
    fx_enable(&ctx, FX_BLEND);
    fx_blend_func(&ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    fx_depth_mask(&ctx, 0);
    draw_panes();
    fx_depth_mask(&ctx, 1);
    fx_disable(&ctx, FX_BLEND);
    fails += ex_check(ex_chan(frame, 100, 120, 2) > ex_chan(frame, 100, 120, 0),
                      "one order: the far blue pane wrongly on top at the left", frame, 100, 120);

    opaque();
    peel();
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* red over (blue over grey) = 160 32 96 at the left, the mirror image at the right */
    fails += ex_check(ex_chan(frame, 100, 120, 0) > ex_chan(frame, 100, 120, 2) + 48,
                      "peeled: the near red pane on top at the left", frame, 100, 120);
    fails += ex_check(ex_chan(frame, 220, 120, 2) > ex_chan(frame, 220, 120, 0) + 48,
                      "peeled: the near blue pane on top at the right", frame, 220, 120);
    fails += ex_check(ex_chan(frame, 20, 20, 0) == 132 && ex_chan(frame, 20, 20, 2) == 132,
                      "the wall alone untouched", frame, 20, 20);
    return fails != 0;
}
