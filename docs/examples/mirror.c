/* A planar mirror with the stencil, in the seed's four steps (docs/multipass.md), on a
 * one-plane stencil.  The mirror is the wall z = -10 (x, y within 4 and 3); a yellow box
 * stands in front of it and a purple one hides behind it.
 * 1) the scene without the mirror; 2) the mirror into depth and stencil; 3) depth reset
 * to far inside the stencil; 4) the scene reflected (z -> -20 - z, front faces CW) with
 * a clip plane at the mirror, through the stencil test. */
#include "example.h"

static uint16_t frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H];
static uint8_t stencil[EX_W / 8 * EX_H];   /* 1 plane: 9.6 KB */
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
/* a box from (x0, y0, z0) to (x1, y1, z1) */
#define BOX(x0, y0, z0, x1, y1, z1) \
    F(x0), F(y0), F(z1), F(x1), F(y0), F(z1), F(x1), F(y1), F(z1), F(x0), F(y1), F(z1), \
    F(x0), F(y0), F(z0), F(x1), F(y0), F(z0), F(x1), F(y1), F(z0), F(x0), F(y1), F(z0)
static const fx_fixed pos[] = {
    BOX(1, -0.5, -7, 2, 0.5, -6),        /* yellow, in front of the mirror */
    BOX(-3, -0.5, -12, -2, 0.5, -11),    /* purple, behind it */
    F(-4), F(-3), F(-10), F(4), F(-3), F(-10), F(4), F(3), F(-10), F(-4), F(3), F(-10),   /* mirror */
};
static const uint8_t rgba[] = {
#define C8(r, g, b) r, g, b, 255, r, g, b, 255, r, g, b, 255, r, g, b, 255, \
                    r, g, b, 255, r, g, b, 255, r, g, b, 255, r, g, b, 255
    C8(240, 220, 40), C8(200, 60, 220),
#undef C8
    40, 48, 80, 255, 40, 48, 80, 255, 40, 48, 80, 255, 40, 48, 80, 255,
};
/* the six faces of a box, counter-clockwise from outside (vertices 0..3 the +z face) */
#define FACES(b) b+0, b+1, b+2, b+0, b+2, b+3,  b+5, b+4, b+7, b+5, b+7, b+6, \
                 b+1, b+5, b+6, b+1, b+6, b+2,  b+4, b+0, b+3, b+4, b+3, b+7, \
                 b+3, b+2, b+6, b+3, b+6, b+7,  b+4, b+5, b+1, b+4, b+1, b+0
static const uint16_t boxes[72] = {FACES(0), FACES(8)};
static const uint16_t mirror[6] = {16, 17, 18, 16, 18, 19};

static void scene(void)
{
    fx_draw_elements(&ctx, FX_TRIANGLES, 72, FX_UNSIGNED_SHORT, boxes);
}

int main(void)
{
    static const fx_fixed behind_mirror[4] = {0, 0, -FX_ONE, -F(10)};   /* keeps z <= -10 */
    fx_buffer color, depth, st;
    int fails = 0;
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_buffer_init(&st, FX_STENCIL1, EX_W, EX_H, stencil, sizeof stencil);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    fx_attach(&ctx, FX_STENCIL, &st);
    ex_camera(&ctx);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 20, FX_ONE, pos);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 20, rgba);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_enable(&ctx, FX_CULL_FACE);

    /* 1) the scene without the mirror */
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT);
    scene();
    /* 2) the mirror into depth, and into the stencil where it passes the depth test */
    fx_enable(&ctx, FX_STENCIL_TEST);
    fx_stencil_func(&ctx, FX_ALWAYS, 1, 1);
    fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_REPLACE);
    fx_color_mask(&ctx, 0, 0, 0, 0);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, mirror);
    fx_color_mask(&ctx, 1, 1, 1, 1);
    /* 3) inside the stencil, depth back to far (and the mirror's dark glass drawn) */
    fx_stencil_func(&ctx, FX_EQUAL, 1, 1);
    fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_KEEP);
    fx_depth_func(&ctx, FX_ALWAYS);
    fx_depth_range(&ctx, FX_ONE, FX_ONE);
    fx_draw_elements(&ctx, FX_TRIANGLES, 6, FX_UNSIGNED_SHORT, mirror);
    fx_depth_range(&ctx, 0, FX_ONE);
    fx_depth_func(&ctx, FX_LESS);
    /* 4) the reflected scene through the stencil, clipped at the mirror's plane */
    fx_clip_plane(&ctx, FX_CLIP_PLANE0, behind_mirror);
    fx_enable(&ctx, FX_CLIP_PLANE0);
    fx_push_matrix(&ctx);
    fx_translate(&ctx, 0, 0, -F(20));
    fx_scale(&ctx, FX_ONE, FX_ONE, -FX_ONE);
    fx_front_face(&ctx, FX_CW);
    scene();
    fx_front_face(&ctx, FX_CCW);
    fx_pop_matrix(&ctx);
    fx_disable(&ctx, FX_CLIP_PLANE0);
    fx_disable(&ctx, FX_STENCIL_TEST);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* the yellow box's reflection lies at z -13..-14: x 1..2 -> columns 171..184 */
    fails += ex_check(ex_chan(frame, 177, 120, 0) > 200 && ex_chan(frame, 177, 120, 2) < 100,
                      "yellow box in the mirror", frame, 177, 120);
    /* the box itself, nearer: columns 183..213 */
    fails += ex_check(ex_chan(frame, 200, 120, 0) > 200, "yellow box", frame, 200, 120);
    /* the purple box behind the mirror would reflect to z -8..-9 (column 113) without the
     * clip plane: there the mirror's dark glass must show */
    fails += ex_check(ex_chan(frame, 113, 120, 0) < 64, "nothing from behind the mirror", frame, 113, 120);
    /* outside the mirror: nothing reflected, the clear colour */
    fails += ex_check(ex_chan(frame, 40, 120, 0) == 0, "outside the mirror", frame, 40, 120);
    return fails != 0;
}
