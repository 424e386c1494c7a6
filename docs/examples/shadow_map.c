/* Shadow mapping (docs/multipass.md): a spot light straight above a floor, a plate
 * between them.  Pass 1 draws the scene from the light into a 64x64 corner of the depth
 * buffer, with polygon offset against acne, and fx_copy_depth copies it into a DEPTH16
 * texture.  Pass 2 draws from the camera with the texture compared (LEQUAL) against
 * each fragment's r / q: texgen EYE_LINEAR gives the eye position, the texture matrix
 * moves it into the light's window coordinates (bias * light projection * light view *
 * inverse camera, the inverse coming from the eye planes given under the camera).
 * The checks: the floor under the plate is dark, beside it lit. */
#include "example.h"

#define MAP 64

static uint16_t frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H];
static uint16_t map[MAP * MAP];
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
static const fx_fixed pos[8 * 3] = {
    F(-6), F(0), F(-2),   F(6), F(0), F(-2),   F(6), F(0), F(-14),  F(-6), F(0), F(-14),  /* floor */
    F(-1), F(5), F(-7),   F(1), F(5), F(-7),   F(1), F(5), F(-9),   F(-1), F(5), F(-9),   /* plate */
};
static const uint16_t quads[12] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};

/* The light at (0, 10, -8) looking down: rotating the world +90 degrees about x turns
 * -y into the view direction -z. */
static void light_view(void)
{
    fx_rotate(&ctx, F(90), FX_ONE, 0, 0);
    fx_translate(&ctx, 0, F(-10), F(8));
}

static void light_projection(void)
{
    fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, F(2), F(20));
}

/* The camera at height 4, looking along -z. */
static void camera_view(void)
{
    fx_load_identity(&ctx);
    fx_translate(&ctx, 0, F(-4), 0);
}

static void draw_scene(void)
{
    fx_draw_elements(&ctx, FX_TRIANGLES, 12, FX_UNSIGNED_SHORT, quads);
}

int main(void)
{
    static const fx_fixed planes[4][4] = {
        {FX_ONE, 0, 0, 0}, {0, FX_ONE, 0, 0}, {0, 0, FX_ONE, 0}, {0, 0, 0, FX_ONE}};
    fx_buffer color, depth;
    fx_texture shadow;
    int fails = 0, k;
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 8, FX_ONE, pos);
    fx_color(&ctx, FX_ONE, FX_ONE, FX_ONE, FX_ONE);

    /* pass 1: depth from the light, pushed back by polygon offset */
    fx_viewport(&ctx, 0, 0, MAP, MAP);
    fx_scissor(&ctx, 0, 0, MAP, MAP);
    fx_enable(&ctx, FX_SCISSOR_TEST);
    fx_clear(&ctx, FX_DEPTH_BUFFER_BIT);
    fx_disable(&ctx, FX_SCISSOR_TEST);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_load_identity(&ctx);
    light_projection();
    fx_matrix_mode(&ctx, FX_MODELVIEW);
    fx_load_identity(&ctx);
    light_view();
    fx_polygon_offset(&ctx, F(2), F(4));
    fx_enable(&ctx, FX_POLYGON_OFFSET_FILL);
    fx_color_mask(&ctx, 0, 0, 0, 0);
    draw_scene();
    fx_color_mask(&ctx, 1, 1, 1, 1);
    fx_disable(&ctx, FX_POLYGON_OFFSET_FILL);
    fx_copy_depth(&ctx, 0, 0, MAP, MAP, FX_DEPTH16, map);
    fx_texture_init(&shadow, FX_DEPTH16, MAP, MAP, map, sizeof map);
    fx_texture_filter(&shadow, FX_NEAREST, FX_NEAREST);
    fx_texture_wrap(&shadow, FX_CLAMP_TO_EDGE, FX_CLAMP_TO_EDGE);
    fx_texture_compare(&shadow, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL);

    /* pass 2: the camera; s, t, r, q are the light's window coordinates */
    ex_camera(&ctx);
    camera_view();
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_bind_texture(&ctx, &shadow);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_MODULATE);
    for (k = 0; k < 4; k++) {
        fx_texgen_plane(&ctx, (fx_enum)(FX_TEXTURE_GEN_S + k), FX_EYE_LINEAR, planes[k]);
        fx_enable(&ctx, (fx_enum)(FX_TEXTURE_GEN_S + k));
    }
    fx_matrix_mode(&ctx, FX_TEXTURE);
    fx_load_identity(&ctx);
    fx_translate(&ctx, FX_ONE / 2, FX_ONE / 2, FX_ONE / 2);
    fx_scale(&ctx, FX_ONE / 2, FX_ONE / 2, FX_ONE / 2);
    light_projection();
    light_view();
    fx_matrix_mode(&ctx, FX_MODELVIEW);
    draw_scene();
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* floor (0, 0, -8) is at column 160, row 120 - 640 / 8 = 40: under the plate */
    fails += ex_check(ex_chan(frame, 160, 40, 0) < 16, "the floor under the plate in shadow",
                      frame, 160, 40);
    /* floor (3.5, 0, -8), column 230, and (0, 0, -12), row 67: beside the shadow, lit */
    fails += ex_check(ex_chan(frame, 230, 40, 0) > 240, "the floor beside it lit", frame, 230, 40);
    fails += ex_check(ex_chan(frame, 160, 67, 0) > 240, "the floor behind it lit", frame, 160, 67);
    return fails != 0;
}
