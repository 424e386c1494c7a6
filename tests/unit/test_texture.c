/* Texturing: texel formats, wraps, filters, mipmap selection, environments, combine,
 * fog factors against libm, texgen, and bad input. */
#include <math.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define W 32
#define H 32

static uint8_t color_mem[W * H * 4];

static void setup(fx_context *ctx)
{
    fx_buffer cb;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&cb, FX_RGBA8888, W, H, color_mem, sizeof color_mem), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &cb);
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
}

static const uint8_t *pixel(int x, int y)
{
    return color_mem + ((H - 1 - y) * W + x) * 4;
}

/* A window-coordinate quad over the whole buffer with texcoords (0,0)..(s1,t1). */
static void draw_quad(fx_context *ctx, fx_fixed s1, fx_fixed t1)
{
    fx_window_vertex v[4];
    int k;
    memset(v, 0, sizeof v);
    for (k = 0; k < 4; k++) {
        v[k].x = (k == 1 || k == 2) ? FX_FIXED(W) : 0;
        v[k].y = (k >= 2) ? FX_FIXED(H) : 0;
        v[k].w = FX_ONE;
        v[k].rgba[0] = v[k].rgba[1] = v[k].rgba[2] = v[k].rgba[3] = 255;
        v[k].tex[0][0] = (k == 1 || k == 2) ? s1 : 0;
        v[k].tex[0][1] = (k >= 2) ? t1 : 0;
        v[k].tex[0][3] = FX_ONE;
    }
    fx_draw_window(ctx, FX_TRIANGLE_FAN, v, 4);
    CHECK_EQ(fx_get_error(ctx), FX_NO_ERROR);
}

static void test_nearest_formats(void)
{
    static const uint8_t rgba[4 * 4] = { 255, 0, 0, 255, 0, 255, 0, 255,
                                         0, 0, 255, 255, 255, 255, 255, 128 };
    static const uint8_t l8[4] = { 10, 20, 30, 40 };
    static const uint8_t p4[2] = { 0x12, 0x30 };
    static const uint8_t pal[16 * 4] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16 };
    static const uint8_t r565[8] = { 0x00, 0xF8, 0xE0, 0x07, 0x1F, 0x00, 0xFF, 0xFF };
    fx_context ctx;
    fx_texture t;
    setup(&ctx);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 2, 2, rgba, sizeof rgba), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    draw_quad(&ctx, FX_ONE, FX_ONE);
    /* texture row 0 is t = 0, at the bottom of the window */
    CHECK_EQ(pixel(3, 3)[0], 255);
    CHECK_EQ(pixel(30, 3)[1], 255);
    CHECK_EQ(pixel(3, 30)[2], 255);
    CHECK_EQ(pixel(30, 30)[3], 128);
    /* REPEAT twice: quarter squares */
    draw_quad(&ctx, 2 * FX_ONE, 2 * FX_ONE);
    CHECK_EQ(pixel(10, 3)[1], 255);
    CHECK_EQ(pixel(17, 3)[0], 255);
    /* CLAMP_TO_EDGE: beyond 1 the edge texel */
    CHECK_EQ(fx_texture_wrap(&t, FX_CLAMP_TO_EDGE, FX_MIRRORED_REPEAT), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, 2 * FX_ONE, 2 * FX_ONE);
    CHECK_EQ(pixel(30, 3)[1], 255);      /* s = 1.9: clamped to texel 1 */
    CHECK_EQ(pixel(3, 20)[2], 255);      /* t = 1.25: mirrored back into row 1 */
    CHECK_EQ(pixel(3, 30)[0], 255);      /* t = 1.9: mirrored to row 0 */
    /* L8 replicates, palettes look up (4-bit: first texel in the high nibble) */
    CHECK_EQ(fx_texture_init(&t, FX_L8, 2, 2, l8, sizeof l8), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, FX_ONE, FX_ONE);
    CHECK_EQ(pixel(30, 30)[2], 40);
    CHECK_EQ(pixel(30, 30)[3], 255);
    CHECK_EQ(fx_texture_init(&t, FX_P4, 2, 2, p4, sizeof p4), FX_NO_ERROR);
    CHECK_EQ(fx_texture_palette(&t, FX_RGBA8888, 8, pal), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_palette(&t, FX_RGBA8888, 16, pal), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, FX_ONE, FX_ONE);
    CHECK_EQ(pixel(3, 3)[0], 5);         /* index 1 */
    CHECK_EQ(pixel(30, 3)[0], 9);        /* index 2 */
    CHECK_EQ(pixel(3, 30)[0], 13);       /* index 3 */
    CHECK_EQ(pixel(30, 30)[0], 1);       /* index 0 */
    CHECK_EQ(fx_texture_init(&t, FX_RGB565, 2, 2, r565, sizeof r565), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, FX_ONE, FX_ONE);
    CHECK_EQ(pixel(3, 3)[0], 255);
    CHECK_EQ(pixel(30, 3)[1], 255);
    CHECK_EQ(pixel(3, 30)[2], 255);
}

static void test_bilinear_and_mipmaps(void)
{
    static const uint8_t l8[4] = { 0, 255, 255, 0 };
    static uint8_t big[16 * 16], mid[8 * 8], small[4 * 4], l3[2 * 2], l4[1];
    fx_context ctx;
    fx_texture t;
    setup(&ctx);
    CHECK_EQ(fx_texture_init(&t, FX_L8, 2, 2, l8, sizeof l8), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_LINEAR, FX_LINEAR), FX_NO_ERROR);
    CHECK_EQ(fx_texture_wrap(&t, FX_CLAMP_TO_EDGE, FX_CLAMP_TO_EDGE), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    draw_quad(&ctx, FX_ONE, FX_ONE);
    /* centre pixel (15.5 / 32 texels of 2): weights near 1/2 everywhere */
    CHECK(pixel(15, 15)[0] >= 125 && pixel(15, 15)[0] <= 130);
    CHECK_EQ(pixel(0, 0)[0], 0);
    /* mipmaps: levels of distinct values; a 16x16 texture on 32x32 pixels magnifies,
     * on the same quad with texcoords 0..8 it minifies by 4: level 2 */
    memset(big, 10, sizeof big);
    memset(mid, 20, sizeof mid);
    memset(small, 30, sizeof small);
    memset(l3, 40, sizeof l3);
    memset(l4, 50, sizeof l4);
    CHECK_EQ(fx_texture_init(&t, FX_L8, 16, 16, big, sizeof big), FX_NO_ERROR);
    CHECK_EQ(fx_texture_level(&t, 2, small, sizeof small), FX_INVALID_VALUE); /* out of order */
    CHECK_EQ(fx_texture_level(&t, 1, mid, sizeof mid), FX_NO_ERROR);
    CHECK_EQ(fx_texture_level(&t, 2, small, 15), FX_INVALID_VALUE);          /* short */
    CHECK_EQ(fx_texture_level(&t, 2, small, sizeof small), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST_MIPMAP_NEAREST, FX_NEAREST), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, 8 * FX_ONE, 8 * FX_ONE);
    CHECK_EQ(pixel(9, 9)[0], 255);       /* incomplete chain: texturing off -> white */
    CHECK_EQ(fx_texture_level(&t, 3, l3, sizeof l3), FX_NO_ERROR);
    CHECK_EQ(fx_texture_level(&t, 4, l4, sizeof l4), FX_NO_ERROR);
    CHECK_EQ(fx_texture_level(&t, 5, l4, sizeof l4), FX_INVALID_VALUE);     /* past 1x1 */
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, 8 * FX_ONE, 8 * FX_ONE);
    CHECK_EQ(pixel(9, 9)[0], 30);        /* 4 texels per pixel: lambda 2 */
    draw_quad(&ctx, 2 * FX_ONE, 2 * FX_ONE);
    CHECK_EQ(pixel(9, 9)[0], 10);        /* lambda 0: magnification, level 0 */
    CHECK_EQ(fx_texture_filter(&t, FX_LINEAR_MIPMAP_LINEAR, FX_LINEAR), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    draw_quad(&ctx, 6 * FX_ONE, 6 * FX_ONE); /* lambda log2(3) = 1.585: 20..30 */
    CHECK(pixel(9, 9)[0] >= 25 && pixel(9, 9)[0] <= 26);
}

static void test_environments(void)
{
    static const uint8_t tex[4] = { 200, 100, 50, 128 };
    fx_context ctx;
    fx_texture t;
    fx_window_vertex v[3];
    int k;
    setup(&ctx);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 1, 1, tex, sizeof tex), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST), FX_NO_ERROR);
    fx_bind_texture(&ctx, &t);
    fx_enable(&ctx, FX_TEXTURE_2D);
    memset(v, 0, sizeof v);
    for (k = 0; k < 3; k++) {
        v[k].x = k == 1 ? FX_FIXED(64) : 0;
        v[k].y = k == 2 ? FX_FIXED(64) : 0;
        v[k].w = FX_ONE;
        v[k].rgba[0] = 100; v[k].rgba[1] = 200; v[k].rgba[2] = 255; v[k].rgba[3] = 255;
        v[k].tex[0][3] = FX_ONE;
    }
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);             /* MODULATE (default) */
    CHECK_EQ(pixel(2, 2)[0], 78);                          /* 100 * 200 / 255 */
    CHECK_EQ(pixel(2, 2)[2], 50);
    CHECK_EQ(pixel(2, 2)[3], 128);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_DECAL);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 150);                         /* 100 (1 - .502) + 200 .502 */
    CHECK_EQ(pixel(2, 2)[3], 255);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_ADD);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 255);
    CHECK_EQ(pixel(2, 2)[1], 255);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_BLEND);
    fx_tex_env_color(&ctx, 0, FX_ONE, 0, 0);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 22);                          /* 100 (1 - 200/255) + 0 */
    CHECK_EQ(pixel(2, 2)[1], 222);                         /* 200 .608 + 255 .392 */
    /* COMBINE: INTERPOLATE texture and primary by the texture's alpha, scale 2 */
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_COMBINE);
    fx_tex_env(&ctx, FX_COMBINE_RGB, FX_INTERPOLATE);
    fx_tex_env(&ctx, FX_SRC0_RGB, FX_TEXTURE);
    fx_tex_env(&ctx, FX_SRC1_RGB, FX_PRIMARY_COLOR);
    fx_tex_env(&ctx, FX_SRC2_RGB, FX_TEXTURE);
    fx_tex_env(&ctx, FX_OPERAND2_RGB, FX_SRC_ALPHA);
    fx_tex_env(&ctx, FX_COMBINE_ALPHA, FX_REPLACE);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 150);                         /* 200 .502 + 100 .498 */
    CHECK_EQ(pixel(2, 2)[2], 152);                         /* 50 .502 + 255 .498 */
    CHECK_EQ(pixel(2, 2)[3], 128);
    fx_tex_env(&ctx, FX_RGB_SCALE, 2);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 255);                         /* scaled by 2, clamped */
    CHECK_EQ(pixel(2, 2)[3], 128);                         /* alpha scale still 1 */
    /* DOT3_RGB of (200,100,50) with itself: 4 sum (c - .5)^2 */
    fx_tex_env(&ctx, FX_RGB_SCALE, 1);
    fx_tex_env(&ctx, FX_COMBINE_RGB, FX_DOT3_RGB);
    fx_tex_env(&ctx, FX_SRC1_RGB, FX_TEXTURE);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    {
        double a = 200 / 255.0 - .5, b = 100 / 255.0 - .5, c = 50 / 255.0 - .5;
        double d = 4 * (a * a + b * b + c * c);
        int want = (int)floor((d > 1 ? 1 : d) * 255 + 0.5);
        CHECK(pixel(2, 2)[0] >= want - 1 && pixel(2, 2)[0] <= want + 1);
    }
    /* issue 17 C2: SUBTRACT below 0 under RGB_SCALE 4 and ALPHA_SCALE 2 clamps to 0 (it
     * used to shift the negative value left: undefined, caught by make unit-san);
     * red: texture 200 - primary 100 > 0 stays scaled, green 100 - 200 and blue
     * 50 - 255 go below 0, alpha 128 - 255 too */
    fx_tex_env(&ctx, FX_COMBINE_RGB, FX_SUBTRACT);
    fx_tex_env(&ctx, FX_SRC0_RGB, FX_TEXTURE);
    fx_tex_env(&ctx, FX_SRC1_RGB, FX_PRIMARY_COLOR);
    fx_tex_env(&ctx, FX_COMBINE_ALPHA, FX_SUBTRACT);
    fx_tex_env(&ctx, FX_SRC0_ALPHA, FX_TEXTURE);
    fx_tex_env(&ctx, FX_SRC1_ALPHA, FX_PRIMARY_COLOR);
    fx_tex_env(&ctx, FX_RGB_SCALE, 4);
    fx_tex_env(&ctx, FX_ALPHA_SCALE, 2);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 255);                         /* (200 - 100) 4, clamped */
    CHECK_EQ(pixel(2, 2)[1], 0);
    CHECK_EQ(pixel(2, 2)[2], 0);
    CHECK_EQ(pixel(2, 2)[3], 0);
    fx_tex_env(&ctx, FX_COMBINE_RGB, FX_ADD_SIGNED);      /* 200 + 100 - 128 > 0; 50 + 255 - 128 */
    fx_tex_env(&ctx, FX_SRC1_RGB, FX_CONSTANT);
    fx_tex_env_color(&ctx, 0, 0, 0, 0);                    /* 200 - 128, 100 - 128 < 0, 50 - 128 < 0 */
    fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
    CHECK_EQ(pixel(2, 2)[0], 255);                         /* 72 * 4 clamped */
    CHECK_EQ(pixel(2, 2)[1], 0);
    CHECK_EQ(pixel(2, 2)[2], 0);
    fx_tex_env(&ctx, FX_RGB_SCALE, 1);
    fx_tex_env(&ctx, FX_ALPHA_SCALE, 1);
    /* bad enums change nothing */
    fx_tex_env(&ctx, FX_COMBINE_ALPHA, FX_DOT3_RGB);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_tex_env(&ctx, FX_RGB_SCALE, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_tex_env(&ctx, FX_OPERAND0_ALPHA, FX_SRC_COLOR);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_tex_env(&ctx, (fx_enum)1, 0);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
}

static void test_fog_factors(void)
{
    fx_context ctx;
    int32_t c;
    int bad = 0;
    fx_init(&ctx);
    for (c = 0; c < 40 * FX_ONE; c += FX_ONE / 8) {
        double x = c / 65536.0, d = 0.35;
        double e1 = exp(-d * x), e2 = exp(-(d * x) * (d * x)), l = (10.0 - x) / (10.0 - 2.0);
        ctx.state.fog_density = (fx_fixed)(d * 65536 + 0.5);
        ctx.state.fog_start = 2 * FX_ONE;
        ctx.state.fog_end = 10 * FX_ONE;
        ctx.state.fog_mode = 1;
        if (fabs(fx_fog_factor(&ctx.state, c) / 65536.0 - e1) > 2e-4) bad++;
        ctx.state.fog_mode = 2;
        if (fabs(fx_fog_factor(&ctx.state, c) / 65536.0 - e2) > 2e-4) bad++;
        ctx.state.fog_mode = 0;
        l = l < 0 ? 0 : (l > 1 ? 1 : l);
        if (fabs(fx_fog_factor(&ctx.state, c) / 65536.0 - l) > 2e-5) bad++;
    }
    CHECK_EQ(bad, 0);
    fx_fog_mode(&ctx, FX_EXP2 + 1);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_fog_params(&ctx, -1, 0, 0);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
}

static void test_texgen_and_bad_input(void)
{
    static const uint8_t tex[4] = { 1, 2, 3, 4 };
    fx_context ctx;
    fx_texture t, before;
    fx_fixed plane[4] = { FX_ONE, 0, 0, 0 };
    fx_fixed out[16], obj[4] = { 3 * FX_ONE, 5 * FX_ONE, 7 * FX_ONE, FX_ONE }, eye[4];
    int32_t tc[4];
    setup(&ctx);
    /* EYE_LINEAR planes are taken through the inverse modelview */
    fx_translate(&ctx, 2 * FX_ONE, 0, 0);
    fx_scale(&ctx, 2 * FX_ONE, 2 * FX_ONE, 2 * FX_ONE);
    fx_texgen_plane(&ctx, FX_TEXTURE_GEN_S, FX_EYE_LINEAR, plane);
    fx_texgen_mode(&ctx, FX_TEXTURE_GEN_S, FX_EYE_LINEAR);
    fx_enable(&ctx, FX_TEXTURE_GEN_S);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    fx_get_matrix(&ctx, FX_MODELVIEW, out);
    fx_mat_transform(out, obj, eye);
    fx_vertex_texcoord(&ctx, 0, 0, obj, eye, NULL, tc);
    CHECK_EQ(tc[0], 3 * FX_ONE);                /* (1,0,0,0) M^-1 M obj = obj.x */
    fx_texgen_mode(&ctx, FX_TEXTURE_GEN_S, FX_OBJECT_LINEAR);
    plane[3] = FX_ONE;
    fx_texgen_plane(&ctx, FX_TEXTURE_GEN_S, FX_OBJECT_LINEAR, plane);
    fx_vertex_texcoord(&ctx, 0, 0, obj, eye, NULL, tc);
    CHECK_EQ(tc[0], 4 * FX_ONE);
    fx_texgen_mode(&ctx, FX_TEXTURE_GEN_S, FX_SPHERE_MAP + 5);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    /* bad textures */
    memset(&t, 0x33, sizeof t);
    before = t;
    CHECK_EQ(fx_texture_init(&t, FX_ACCUM16, 1, 1, tex, 4), FX_INVALID_ENUM);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 0, 1, tex, 4), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, FX_MAX_SIZE + 1, 1, tex, 4), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 2, 1, tex, 4), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 1, 1, NULL, 4), FX_INVALID_VALUE);
    CHECK(memcmp(&t, &before, sizeof t) == 0);
    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 1, 1, tex, 4), FX_NO_ERROR);
    CHECK_EQ(fx_texture_filter(&t, FX_LINEAR_MIPMAP_LINEAR, FX_NEAREST_MIPMAP_NEAREST), FX_INVALID_ENUM);
    CHECK_EQ(fx_texture_wrap(&t, FX_REPEAT, FX_LINEAR), FX_INVALID_ENUM);
    CHECK_EQ(fx_texture_palette(&t, FX_RGBA8888, 16, tex), FX_INVALID_OPERATION);
    t.wrap_s = 9;                                 /* a corrupted description */
    fx_bind_texture(&ctx, &t);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_bytes(FX_P4, 3, 3, 0), 6);
    CHECK_EQ(fx_texture_bytes(FX_RGBA8888, 16, 8, 4), 4);  /* 1x1 at level 4 */
}

int main(void)
{
    test_nearest_formats();
    test_bilinear_and_mipmaps();
    test_environments();
    test_fog_factors();
    test_texgen_and_bad_input();
    return CHECK_END(__FILE__);
}
