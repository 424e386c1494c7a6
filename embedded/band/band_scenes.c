/* The mirror and shadow-volume scenes of band_scenes.h.  Meshes are int16 in 1/16 units
 * (FX_SHORT arrays with scale 1/16) so they stay in flash; colours are bytes.  Winding is
 * counter-clockwise seen from outside (GL's front faces). */
#include "band_scenes.h"

#define U (FX_ONE / 16)     /* mesh unit: 1/16 */

/* A pyramid on a 1.5 x 1.5 base at y = 0.5, apex at y = 1.75: four sides and the base,
 * one colour per face (flat shading takes the last vertex's). */
static const int16_t pyramid_xyz[18 * 3] = {
    -12, 8, 12,   12, 8, 12,    0, 28, 0,     /* +z */
    12, 8, 12,    12, 8, -12,   0, 28, 0,     /* +x */
    12, 8, -12,   -12, 8, -12,  0, 28, 0,     /* -z */
    -12, 8, -12,  -12, 8, 12,   0, 28, 0,     /* -x */
    -12, 8, -12,  12, 8, -12,   12, 8, 12,    /* base */
    -12, 8, -12,  12, 8, 12,    -12, 8, 12,
};
static const uint8_t pyramid_rgba[18 * 4] = {
    230, 60, 40, 255,  230, 60, 40, 255,  230, 60, 40, 255,
    240, 200, 50, 255, 240, 200, 50, 255, 240, 200, 50, 255,
    60, 180, 80, 255,  60, 180, 80, 255,  60, 180, 80, 255,
    70, 90, 220, 255,  70, 90, 220, 255,  70, 90, 220, 255,
    120, 120, 120, 255, 120, 120, 120, 255, 120, 120, 120, 255,
    120, 120, 120, 255, 120, 120, 120, 255, 120, 120, 120, 255,
};

/* Horizontal squares facing up (triangle fans): the mirror (4 x 4 at y = 0), the ground
 * (6 x 6 at y = 0) and the occluder (1 x 1 at y = 1.25). */
static const int16_t mirror_xyz[4 * 3] = {-32, 0, 32, 32, 0, 32, 32, 0, -32, -32, 0, -32};
static const int16_t ground_xyz[4 * 3] = {-48, 0, 48, 48, 0, 48, 48, 0, -48, -48, 0, -48};
static const int16_t occluder_xyz[4 * 3] = {-8, 20, 8, 8, 20, 8, 8, 20, -8, -8, 20, -8};
/* The wall behind the mirror (z = -2.5), facing +z, with a vertical gradient. */
static const int16_t wall_xyz[4 * 3] = {-48, 0, -40, 48, 0, -40, 48, 48, -40, -48, 48, -40};
static const uint8_t wall_rgba[4 * 4] = {90, 60, 140, 255, 90, 60, 140, 255,
                                          200, 170, 230, 255, 200, 170, 230, 255};

static void camera(fx_context *ctx)
{
    fx_matrix_mode(ctx, FX_PROJECTION);
    fx_load_identity(ctx);
    fx_frustum(ctx, -FX_ONE * 4 / 5, FX_ONE * 4 / 5, -FX_ONE * 3 / 5, FX_ONE * 3 / 5, FX_ONE,
               FX_FIXED(20));
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_load_identity(ctx);
    fx_translate(ctx, 0, -FX_ONE / 2, -FX_ONE * 11 / 2);
    fx_rotate(ctx, FX_FIXED(25), FX_ONE, 0, 0);
    fx_viewport(ctx, 0, 0, BAND_SCENE_W, BAND_SCENE_H);
}

static void draw_mesh(fx_context *ctx, const int16_t *xyz, uint32_t n, const uint8_t *rgba,
                      fx_enum mode)
{
    fx_vertex_array(ctx, 3, FX_SHORT, 0, n, U, xyz);
    fx_color_array(ctx, 4, FX_UNSIGNED_BYTE, 0, rgba ? n : 0, rgba);
    fx_draw_arrays(ctx, mode, 0, n);
}

/* The mirror's world: wall and pyramid (the parts the mirror reflects). */
static void mirror_world(fx_context *ctx)
{
    fx_shade_model(ctx, FX_SMOOTH);
    draw_mesh(ctx, wall_xyz, 4, wall_rgba, FX_TRIANGLE_FAN);
    fx_shade_model(ctx, FX_FLAT);
    draw_mesh(ctx, pyramid_xyz, 18, pyramid_rgba, FX_TRIANGLES);
}

void band_scene_mirror(fx_context *ctx)
{
    static const fx_fixed above_mirror[4] = {0, FX_ONE, 0, 0};   /* keeps y >= 0 */
    camera(ctx);
    fx_enable(ctx, FX_CULL_FACE);
    fx_clear_color(ctx, FX_ONE / 10, FX_ONE / 10, FX_ONE / 8, FX_ONE);
    fx_clear_stencil(ctx, 0);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT);
    /* 1: the scene without the mirror */
    fx_enable(ctx, FX_DEPTH_TEST);
    mirror_world(ctx);
    /* 2: the mirror into depth and stencil (stencil 1 where it is visible) */
    fx_enable(ctx, FX_STENCIL_TEST);
    fx_stencil_func(ctx, FX_ALWAYS, 1, 1);
    fx_stencil_op(ctx, FX_KEEP, FX_KEEP, FX_REPLACE);
    fx_color_mask(ctx, 0, 0, 0, 0);
    fx_color(ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    draw_mesh(ctx, mirror_xyz, 4, 0, FX_TRIANGLE_FAN);
    /* 3: depth back to far inside the stencil */
    fx_stencil_func(ctx, FX_EQUAL, 1, 1);
    fx_stencil_op(ctx, FX_KEEP, FX_KEEP, FX_KEEP);
    fx_depth_func(ctx, FX_ALWAYS);
    fx_depth_range(ctx, FX_ONE, FX_ONE);
    draw_mesh(ctx, mirror_xyz, 4, 0, FX_TRIANGLE_FAN);
    fx_depth_range(ctx, 0, FX_ONE);
    fx_depth_func(ctx, FX_LESS);
    fx_color_mask(ctx, 1, 1, 1, 1);
    /* 4: the reflected scene through the stencil: reflected modelview, a clip plane at
     * the mirror, front faces flipped (the reflection reverses the winding) */
    fx_push_matrix(ctx);
    fx_scale(ctx, FX_ONE, -FX_ONE, FX_ONE);
    fx_clip_plane(ctx, FX_CLIP_PLANE0, above_mirror);
    fx_enable(ctx, FX_CLIP_PLANE0);
    fx_front_face(ctx, FX_CW);
    mirror_world(ctx);
    fx_front_face(ctx, FX_CCW);
    fx_disable(ctx, FX_CLIP_PLANE0);
    fx_pop_matrix(ctx);
    /* the mirror's own tint over the reflection */
    fx_disable(ctx, FX_DEPTH_TEST);
    fx_enable(ctx, FX_BLEND);
    fx_blend_func(ctx, FX_SRC_ALPHA, FX_ONE_MINUS_SRC_ALPHA);
    fx_color(ctx, FX_ONE * 3 / 5, FX_ONE * 7 / 10, FX_ONE * 9 / 10, FX_ONE * 7 / 20);
    draw_mesh(ctx, mirror_xyz, 4, 0, FX_TRIANGLE_FAN);
    fx_disable(ctx, FX_BLEND);
    fx_disable(ctx, FX_STENCIL_TEST);
    fx_disable(ctx, FX_CULL_FACE);
}

/* The shadow volume of the occluder from the point light: each corner q extruded to
 * l + 4 (q - l), well past the ground and inside the far plane (z-fail needs the back
 * cap drawn).  With the light above the occluder the square's counter-clockwise order
 * gives outward faces: the square itself (front cap), the extruded square reversed
 * (back cap) and a quad per edge. */
static int16_t volume_xyz[12 * 3 * 3];

static void extrude_volume(const int16_t light[3])
{
    int16_t e[4][3];
    int16_t *o = volume_xyz;
    int i, j, k, c;
    const int16_t *q = occluder_xyz;
    static const uint8_t caps[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
    for (i = 0; i < 4; i++)
        for (c = 0; c < 3; c++)
            e[i][c] = (int16_t)(light[c] + 4 * (q[3 * i + c] - light[c]));
    for (k = 0; k < 4; k++)                    /* front cap, then back cap */
        for (j = 0; j < 3; j++)
            for (c = 0; c < 3; c++)
                *o++ = k < 2 ? q[3 * caps[k][j] + c] : e[caps[k][j]][c];
    for (i = 0; i < 4; i++) {                  /* sides: (qi, ej, qj) and (qi, ei, ej) */
        j = (i + 1) % 4;
        for (c = 0; c < 3; c++) o[c] = q[3 * i + c];
        for (c = 0; c < 3; c++) o[3 + c] = e[j][c];
        for (c = 0; c < 3; c++) o[6 + c] = q[3 * j + c];
        for (c = 0; c < 3; c++) o[9 + c] = q[3 * i + c];
        for (c = 0; c < 3; c++) o[12 + c] = e[i][c];
        for (c = 0; c < 3; c++) o[15 + c] = e[j][c];
        o += 18;
    }
}

/* Ground, occluder and a pyramid beside the occluder's shadow, lit or in shadow. */
static void shadow_world(fx_context *ctx, int lit)
{
    static const uint8_t ground_lit[4 * 4] = {150, 190, 120, 255, 170, 200, 130, 255,
                                               210, 220, 160, 255, 190, 210, 150, 255};
    static const uint8_t ground_dark[4 * 4] = {40, 50, 40, 255, 45, 55, 42, 255,
                                                55, 60, 50, 255, 50, 58, 46, 255};
    fx_shade_model(ctx, FX_SMOOTH);
    draw_mesh(ctx, ground_xyz, 4, lit ? ground_lit : ground_dark, FX_TRIANGLE_FAN);
    fx_shade_model(ctx, FX_FLAT);
    fx_color(ctx, lit ? FX_ONE * 9 / 10 : FX_ONE / 4, lit ? FX_ONE / 2 : FX_ONE / 8,
             lit ? FX_ONE / 5 : FX_ONE / 16, FX_ONE);
    draw_mesh(ctx, occluder_xyz, 4, 0, FX_TRIANGLE_FAN);
    fx_push_matrix(ctx);
    fx_translate(ctx, -FX_ONE * 5 / 4, -FX_ONE / 2, -FX_ONE / 2);
    if (lit) {
        draw_mesh(ctx, pyramid_xyz, 18, pyramid_rgba, FX_TRIANGLES);
    } else {
        fx_color(ctx, FX_ONE / 5, FX_ONE / 5, FX_ONE / 4, FX_ONE);
        draw_mesh(ctx, pyramid_xyz, 18, 0, FX_TRIANGLES);
    }
    fx_pop_matrix(ctx);
}

void band_scene_shadow(fx_context *ctx)
{
    static const int16_t light[3] = {16, 64, 8};
    extrude_volume(light);
    camera(ctx);
    fx_clear_color(ctx, FX_ONE / 10, FX_ONE / 10, FX_ONE / 8, FX_ONE);
    fx_clear_stencil(ctx, 0);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT);
    /* 1: everything as if in shadow (ambient), filling depth */
    fx_enable(ctx, FX_DEPTH_TEST);
    shadow_world(ctx, 0);
    /* 2: the volume into the stencil, z-fail with two-sided stencil in one pass: back
     * faces behind the scene count up, front faces behind it count down */
    fx_color_mask(ctx, 0, 0, 0, 0);
    fx_depth_mask(ctx, 0);
    fx_enable(ctx, FX_STENCIL_TEST);
    fx_stencil_func(ctx, FX_ALWAYS, 0, 0xFF);
    fx_stencil_op_separate(ctx, FX_BACK, FX_KEEP, FX_INCR_WRAP, FX_KEEP);
    fx_stencil_op_separate(ctx, FX_FRONT, FX_KEEP, FX_DECR_WRAP, FX_KEEP);
    draw_mesh(ctx, volume_xyz, 36, 0, FX_TRIANGLES);
    /* 3: the lit scene where the count is 0, on exactly the depths of pass 1 */
    fx_color_mask(ctx, 1, 1, 1, 1);
    fx_depth_mask(ctx, 1);
    fx_depth_func(ctx, FX_EQUAL);
    fx_stencil_func(ctx, FX_EQUAL, 0, 0xFF);
    fx_stencil_op(ctx, FX_KEEP, FX_KEEP, FX_KEEP);
    shadow_world(ctx, 1);
    fx_depth_func(ctx, FX_LESS);
    fx_disable(ctx, FX_STENCIL_TEST);
}
