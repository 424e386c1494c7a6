/* Billboards with the alpha test (docs/multipass.md): a tree texture whose alpha is 1 on
 * the tree and 0 around it, on quads turned to face the viewer (their corners follow the
 * modelview's right vector).  The alpha test drops the transparent texels, so the quads
 * need no sorting: they are drawn nearest first, and the far tree must show through
 * the near quad's transparent corner. */
#include "example.h"

static uint16_t frame[EX_W * EX_H];
static uint16_t zbuf[EX_W * EX_H];
static uint16_t tree[16 * 16];          /* FX_RGBA5551, row t = 0 first */
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
#define RGBA5551(r, g, b, a) (uint16_t)((r) << 11 | (g) << 6 | (b) << 1 | (a))

static void make_tree(void)
{
    int s, t;
    for (t = 0; t < 16; t++)
        for (s = 0; s < 16; s++) {
            int dx = 2 * s + 1 - 17, dy = 2 * t + 1 - 19;   /* from the canopy's centre (8.5, 9.5) */
            uint16_t v = 0;                                  /* transparent */
            if (dx * dx + dy * dy < 12 * 12)
                v = RGBA5551(2, 20, 2, 1);                   /* canopy */
            else if (t < 5 && s >= 7 && s <= 9)
                v = RGBA5551(14, 8, 3, 1);                   /* trunk */
            tree[t * 16 + s] = v;
        }
}

/* The four corners of an upright billboard of width w and height h standing on base,
 * turned to the viewer: along the modelview's right vector (its first row). */
static void billboard(fx_fixed *out, const fx_fixed base[3], fx_fixed w, fx_fixed h)
{
    fx_fixed m[16], r[3];
    int k, c;
    fx_get_matrix(&ctx, FX_MODELVIEW, m);
    r[0] = m[0];
    r[1] = 0;
    r[2] = m[8];
    for (k = 0; k < 4; k++)
        for (c = 0; c < 3; c++) {
            int64_t side = (k == 0 || k == 3) ? -1 : 1;
            fx_fixed v = base[c] + (fx_fixed)((side * r[c] * (w / 2)) >> 16);
            if (c == 1 && k >= 2) v += h;
            out[k * 3 + c] = v;
        }
}

int main(void)
{
    static fx_fixed pos[8 * 3];
    static const fx_fixed tc[8 * 2] = {0, 0, FX_ONE, 0, FX_ONE, FX_ONE, 0, FX_ONE,
                                       0, 0, FX_ONE, 0, FX_ONE, FX_ONE, 0, FX_ONE};
    static const fx_fixed near_base[3] = {F(-1), F(-2), F(-6)}, far_base[3] = {0, F(-3), F(-12)};
    static const uint16_t quads[12] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};   /* nearest first */
    fx_buffer color, depth;
    fx_texture tex;
    int fails = 0;

    make_tree();
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&depth, FX_DEPTH16, EX_W, EX_H, zbuf, sizeof zbuf);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_DEPTH, &depth);
    ex_camera(&ctx);
    fx_texture_init(&tex, FX_RGBA5551, 16, 16, tree, sizeof tree);
    fx_texture_filter(&tex, FX_NEAREST, FX_NEAREST);
    fx_texture_wrap(&tex, FX_CLAMP_TO_EDGE, FX_CLAMP_TO_EDGE);

    billboard(pos, near_base, F(2), F(2));
    billboard(pos + 12, far_base, F(8), F(8));
    fx_clear_color(&ctx, F(0.5), F(0.75), FX_ONE, FX_ONE);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_bind_texture(&ctx, &tex);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_REPLACE);
    fx_enable(&ctx, FX_ALPHA_TEST);
    fx_alpha_func(&ctx, FX_GREATER, FX_ONE / 2);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 8, FX_ONE, pos);
    fx_texcoord_array(&ctx, 0, 2, FX_FIXED_TYPE, 0, 8, FX_ONE, tc);
    fx_draw_elements(&ctx, FX_TRIANGLES, 12, FX_UNSIGNED_SHORT, quads);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    /* the near quad's transparent top-right corner, with the far tree's canopy behind */
    fails += ex_check(ex_chan(frame, 158, 118, 1) > 120 && ex_chan(frame, 158, 118, 0) < 64,
                      "far tree through the near quad's transparent texels", frame, 158, 118);
    /* the near tree's canopy */
    fails += ex_check(ex_chan(frame, 134, 98, 1) > 120 && ex_chan(frame, 134, 98, 0) < 64,
                      "near tree", frame, 134, 98);
    /* the sky above both */
    fails += ex_check(ex_chan(frame, 160, 232, 2) > 240, "sky", frame, 160, 232);
    return fails != 0;
}
