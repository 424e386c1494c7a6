/* Stencil shadow volumes (docs/multipass.md): a square plate at z = -6 between a point
 * light at (0, 0, -2) and a wall at z = -12.  The firmware extrudes the plate's edges
 * away from the light itself, then counts in a one-plane stencil (one occluder: the
 * count is 0 or 1) and lights the scene where it is 0.  z-pass with two-sided stencil
 * in one draw, and z-fail (capped volume) in two culled passes, must give the same
 * frame. */
#include <string.h>

#include "example.h"

static uint16_t frame[EX_W * EX_H], zpass_frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H];
static uint8_t stencil[EX_W / 8 * EX_H];
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
static const fx_fixed scene_pos[] = {
    F(-20), F(-20), F(-12), F(20), F(-20), F(-12), F(20), F(20), F(-12), F(-20), F(20), F(-12),   /* wall */
    F(-1), F(-1), F(-6), F(1), F(-1), F(-6), F(1), F(1), F(-6), F(-1), F(1), F(-6),               /* plate */
};
static const uint8_t ambient[] = {
    60, 60, 60, 255, 60, 60, 60, 255, 60, 60, 60, 255, 60, 60, 60, 255,
    70, 50, 30, 255, 70, 50, 30, 255, 70, 50, 30, 255, 70, 50, 30, 255,
};
static const uint8_t lit[] = {
    220, 220, 220, 255, 220, 220, 220, 255, 220, 220, 220, 255, 220, 220, 220, 255,
    240, 160, 80, 255, 240, 160, 80, 255, 240, 160, 80, 255, 240, 160, 80, 255,
};
static const uint16_t scene_idx[12] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
static const fx_fixed light[3] = {0, 0, -F(2)};

/* The volume: the plate's corners p0..p3 (counter-clockwise seen from the light) and
 * their extrusions e0..e3 = p + 3 (p - light), far behind the wall and inside the far
 * plane.  Sides (p[k+1], p[k], e[k], e[k+1]) face out of the volume, the plate is the
 * near cap and (e0 e3 e2 e1) the far cap. */
static fx_fixed volume_pos[8 * 3];
static uint16_t sides[24], capped[36];
static const uint16_t caps[12] = {0, 1, 2, 0, 2, 3, 4, 7, 6, 4, 6, 5};

static void extrude(void)
{
    int k, c;
    for (k = 0; k < 4; k++)
        for (c = 0; c < 3; c++) {
            fx_fixed p = scene_pos[(4 + k) * 3 + c];
            volume_pos[k * 3 + c] = p;
            volume_pos[(4 + k) * 3 + c] = p + 3 * (p - light[c]);
        }
    for (k = 0; k < 4; k++) {
        uint16_t a = (uint16_t)((k + 1) % 4), b = (uint16_t)k;
        uint16_t q[6] = {a, b, (uint16_t)(4 + b), a, (uint16_t)(4 + b), (uint16_t)(4 + a)};
        memcpy(&sides[k * 6], q, sizeof q);
    }
    memcpy(capped, sides, sizeof sides);
    memcpy(&capped[24], caps, sizeof caps);
}

static void draw_scene(const uint8_t *colors)
{
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 8, FX_ONE, scene_pos);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 8, colors);
    fx_draw_elements(&ctx, FX_TRIANGLES, 12, FX_UNSIGNED_SHORT, scene_idx);
}

static void render(int zfail)
{
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT);
    draw_scene(ambient);
    /* count: colour and depth writes off */
    fx_color_mask(&ctx, 0, 0, 0, 0);
    fx_depth_mask(&ctx, 0);
    fx_enable(&ctx, FX_STENCIL_TEST);
    fx_stencil_func(&ctx, FX_ALWAYS, 0, 1);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 8, FX_ONE, volume_pos);
    if (!zfail) {   /* z-pass, two-sided: front faces up, back faces down, one draw */
        fx_stencil_op_separate(&ctx, FX_FRONT, FX_KEEP, FX_KEEP, FX_INCR_WRAP);
        fx_stencil_op_separate(&ctx, FX_BACK, FX_KEEP, FX_KEEP, FX_DECR_WRAP);
        fx_draw_elements(&ctx, FX_TRIANGLES, 24, FX_UNSIGNED_SHORT, sides);
    } else {        /* z-fail, two passes: back faces up, front faces down on depth fail */
        fx_enable(&ctx, FX_CULL_FACE);
        fx_cull_face(&ctx, FX_FRONT);
        fx_stencil_op(&ctx, FX_KEEP, FX_INCR_WRAP, FX_KEEP);
        fx_draw_elements(&ctx, FX_TRIANGLES, 36, FX_UNSIGNED_SHORT, capped);
        fx_cull_face(&ctx, FX_BACK);
        fx_stencil_op(&ctx, FX_KEEP, FX_DECR_WRAP, FX_KEEP);
        fx_draw_elements(&ctx, FX_TRIANGLES, 36, FX_UNSIGNED_SHORT, capped);
        fx_disable(&ctx, FX_CULL_FACE);
    }
    /* light where the count is 0: the same triangles again, depth EQUAL */
    fx_color_mask(&ctx, 1, 1, 1, 1);
    fx_depth_mask(&ctx, 1);
    fx_stencil_func(&ctx, FX_EQUAL, 0, 1);
    fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_KEEP);
    fx_depth_func(&ctx, FX_EQUAL);
    draw_scene(lit);
    fx_depth_func(&ctx, FX_LESS);
    fx_disable(&ctx, FX_STENCIL_TEST);
}

int main(void)
{
    fx_buffer color, depth, st;
    int fails = 0;
    extrude();
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_buffer_init(&st, FX_STENCIL1, EX_W, EX_H, stencil, sizeof stencil);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    fx_attach(&ctx, FX_STENCIL, &st);
    ex_camera(&ctx);
    fx_enable(&ctx, FX_DEPTH_TEST);

    render(0);
    memcpy(zpass_frame, frame, sizeof frame);
    render(1);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* the shadow on the wall spans x, y within 2.5 (columns 127..193): the plate hides
     * up to 1/6 (columns 134..186), so column 190 is wall in shadow, 210 lit wall */
    fails += ex_check(ex_chan(frame, 190, 120, 0) < 80, "wall in the plate's shadow", frame, 190, 120);
    fails += ex_check(ex_chan(frame, 210, 120, 0) > 200, "lit wall", frame, 210, 120);
    fails += ex_check(ex_chan(frame, 160, 120, 0) > 200, "the plate, lit", frame, 160, 120);
    fails += ex_check(memcmp(frame, zpass_frame, sizeof frame) == 0, "z-fail frame equals z-pass frame",
                      frame, 160, 120);
    return fails != 0;
}
