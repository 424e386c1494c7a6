/* The core built with FX_CFG_STENCIL, FX_CFG_FOG, FX_CFG_ACCUM, FX_CFG_BAND,
 * FX_CFG_TEXTURE, FX_CFG_BLEND, FX_CFG_LIGHTING, FX_CFG_LINES, FX_CFG_ATTRIB and
 * FX_CFG_DEPTH_TEXTURE at 0:
 * the left-out calls report FX_INVALID_OPERATION (or an invalid enum for their
 * capabilities), change nothing, and the rest still draws. */
#include <string.h>
#include "fixel.h"
#include "../check.h"

static uint8_t color_mem[16 * 16 * 4];
static uint8_t stencil_mem[2 * 16];
static int16_t accum_mem[16 * 16 * 4];
static uint16_t depth_mem[16 * 16], peel_mem[16 * 16];
static uint64_t arena[64];

int main(void)
{
    fx_context ctx;
    fx_buffer cb, sb, ab, db, pb;
    fx_window_vertex v[3];
    int k;
    fx_init(&ctx);
    CHECK_EQ(fx_buffer_init(&cb, FX_RGBA8888, 16, 16, color_mem, sizeof color_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&sb, FX_STENCIL1, 16, 16, stencil_mem, sizeof stencil_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&ab, FX_ACCUM16, 16, 16, accum_mem, sizeof accum_mem), FX_NO_ERROR);
    fx_attach(&ctx, FX_COLOR_BACK, &cb);
    fx_viewport(&ctx, 0, 0, 16, 16);
    fx_attach(&ctx, FX_STENCIL, &sb);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK(ctx.stencil.data == NULL);
    fx_attach(&ctx, FX_ACCUM, &ab);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_enable(&ctx, FX_STENCIL_TEST);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    /* FX_CFG_DEPTH_TEXTURE 0: no peel buffer, no depth copies */
    CHECK_EQ(fx_buffer_init(&db, FX_DEPTH16, 16, 16, depth_mem, sizeof depth_mem), FX_NO_ERROR);
    CHECK_EQ(fx_buffer_init(&pb, FX_DEPTH16, 16, 16, peel_mem, sizeof peel_mem), FX_NO_ERROR);
    fx_attach(&ctx, FX_DEPTH_PEEL, &pb);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK(ctx.peel.data == NULL);
    fx_enable(&ctx, FX_DEPTH_PEEL_TEST);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_peel_func(&ctx, FX_LESS);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_attach(&ctx, FX_DEPTH, &db);
    fx_peel_copy(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_copy_depth(&ctx, 0, 0, 4, 4, FX_DEPTH16, peel_mem);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK_EQ(peel_mem[0], 0);
    fx_attach(&ctx, FX_DEPTH, NULL);
    CHECK_EQ(fx_texture_compare(NULL, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL), FX_INVALID_OPERATION);
    CHECK_EQ(fx_texture_depth_mode(NULL, FX_ALPHA), FX_INVALID_OPERATION);
    fx_enable(&ctx, FX_FOG);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_stencil_func(&ctx, FX_LESS, 1, 1);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_fog_mode(&ctx, FX_LINEAR);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_accum(&ctx, FX_LOAD, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, 16, 8), FX_INVALID_OPERATION);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    {
        fx_texture t;
        static const uint8_t texel[4] = { 1, 2, 3, 4 };
        CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 1, 1, texel, 4), FX_INVALID_OPERATION);
        CHECK_EQ(fx_texture_bytes(FX_RGBA8888, 1, 1, 0), 0);
    }
    fx_enable(&ctx, FX_TEXTURE_2D);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_enable(&ctx, FX_BLEND);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    fx_logic_op(&ctx, FX_XOR);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    {
        const fx_lighting before = ctx.lighting;
        fx_fixed p[4] = {0, 0, FX_ONE, 0};
        fx_enable(&ctx, FX_LIGHTING);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
        fx_enable(&ctx, FX_LIGHT0);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
        fx_enable(&ctx, FX_NORMALIZE);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
        fx_light(&ctx, FX_LIGHT0, FX_POSITION, p);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        fx_material(&ctx, FX_FRONT, FX_DIFFUSE, p);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        fx_normal(&ctx, 0, FX_ONE, 0);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        fx_normal_array(&ctx, FX_FIXED_TYPE, 0, 1, 0, p);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        CHECK(memcmp(&before, &ctx.lighting, sizeof before) == 0);
        CHECK_EQ(ctx.normal_array.type, 0);
    }
    {
        const fx_state before = ctx.state;
        fx_point_size(&ctx, FX_FIXED(3));
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        fx_line_width(&ctx, FX_FIXED(2));
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        fx_line_stipple(&ctx, 2, 0x0F0F);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        fx_enable(&ctx, FX_LINE_STIPPLE);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
        CHECK(memcmp(&before, &ctx.state, sizeof before) == 0);
    }
    {
        static fx_saved_state saved;
        memset(&saved, 0x5A, sizeof saved);
        fx_save_state(&ctx, &saved);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
        CHECK_EQ(saved.current_rgba[0], 0x5A);
        fx_restore_state(&ctx, &saved, FX_ENABLE_BIT);
        CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    }
    /* the rest draws */
    memset(v, 0, sizeof v);
    for (k = 0; k < 3; k++) {
        v[k].w = FX_ONE;
        v[k].rgba[0] = 200;
        v[k].rgba[3] = 255;
    }
    v[1].x = FX_FIXED(16);
    v[2].y = FX_FIXED(16);
    fx_draw_window(&ctx, FX_LINES, v, 2);   /* not built: an invalid mode, nothing drawn */
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(color_mem[(15 * 16 + 1) * 4], 200);
    return CHECK_END(__FILE__);
}
