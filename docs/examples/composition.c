/* Composition through stencil masks with front and back colour buffers
 * (docs/multipass.md).  Two stencil planes hold three regions: 0 the main view, 1 an
 * octagonal inset, 2 a status strip; each region is filled by its own pass through
 * stencil EQUAL.  Frame 1 is composed in the back buffer and swapped to the front
 * (displayed); frame 2 is composed in the back while an overlay is drawn straight into
 * the displayed front buffer through the strip's mask. */
#include "example.h"

static uint16_t frame_a[EX_W * EX_H], frame_b[EX_W * EX_H];
static uint8_t stencil[2 * EX_W / 8 * EX_H];   /* 2 planes: 19.2 KB */
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))

static fx_window_vertex v[10];

static void vertex(int k, fx_fixed x, fx_fixed y, const uint8_t rgba[4])
{
    int c;
    v[k].x = x;
    v[k].y = y;
    v[k].z = 0;
    v[k].w = FX_ONE;
    for (c = 0; c < 4; c++) v[k].rgba[c] = rgba[c];
}

/* x0 <= x < x1, y0 <= y < y1 in pixels (the far edges 1/16 in: no centre on them) */
static void rect(int x0, int y0, int x1, int y1, const uint8_t rgba[4])
{
    vertex(0, F(x0), F(y0), rgba);
    vertex(1, F(x1) - FX_ONE / 16, F(y0), rgba);
    vertex(2, F(x1) - FX_ONE / 16, F(y1) - FX_ONE / 16, rgba);
    vertex(3, F(x0), F(y1) - FX_ONE / 16, rgba);
    fx_draw_window(&ctx, FX_TRIANGLE_FAN, v, 4);
}

/* an octagon of radius 48 around (232, 150) */
static void octagon(const uint8_t rgba[4])
{
    static const fx_fixed r[8][2] = {
        {F(48), 0}, {F(33.9375), F(33.9375)}, {0, F(48)}, {-F(33.9375), F(33.9375)},
        {-F(48), 0}, {-F(33.9375), -F(33.9375)}, {0, -F(48)}, {F(33.9375), -F(33.9375)}};
    int k;
    vertex(0, F(232), F(150), rgba);
    for (k = 0; k <= 8; k++) vertex(k + 1, F(232) + r[k % 8][0], F(150) + r[k % 8][1], rgba);
    fx_draw_window(&ctx, FX_TRIANGLE_FAN, v, 10);
}

static const uint8_t red[4] = {200, 40, 40, 255}, green[4] = {40, 200, 40, 255},
                     navy[4] = {16, 24, 48, 255}, grey[4] = {120, 120, 120, 255},
                     yellow[4] = {230, 210, 40, 255}, white[4] = {255, 255, 255, 255};

/* one frame: a pass per stencil region */
static void compose(const uint8_t *view, const uint8_t *inset, int bar)
{
    fx_stencil_func(&ctx, FX_EQUAL, 0, 3);
    rect(0, 0, EX_W, EX_H, view);
    fx_stencil_func(&ctx, FX_EQUAL, 1, 3);
    rect(0, 0, EX_W, EX_H, inset);
    fx_stencil_func(&ctx, FX_EQUAL, 2, 3);
    rect(0, 0, EX_W, 36, navy);
    rect(8, 8, 8 + bar, 28, green);
}

int main(void)
{
    fx_buffer a, b, st;
    int fails = 0;
    fx_init(&ctx);
    fx_buffer_init(&a, FX_RGB565_BE, EX_W, EX_H, frame_a, sizeof frame_a);
    fx_buffer_init(&b, FX_RGB565_BE, EX_W, EX_H, frame_b, sizeof frame_b);
    fx_buffer_init(&st, (fx_format)(FX_STENCIL1 + 1), EX_W, EX_H, stencil, sizeof stencil);
    fx_attach(&ctx, FX_COLOR_BACK, &a);
    fx_attach(&ctx, FX_COLOR_FRONT, &b);
    fx_attach(&ctx, FX_STENCIL, &st);
    fx_viewport(&ctx, 0, 0, EX_W, EX_H);

    /* the masks */
    fx_clear(&ctx, FX_STENCIL_BUFFER_BIT);
    fx_enable(&ctx, FX_STENCIL_TEST);
    fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_REPLACE);
    fx_stencil_func(&ctx, FX_ALWAYS, 1, 3);
    fx_color_mask(&ctx, 0, 0, 0, 0);
    octagon(white);
    fx_stencil_func(&ctx, FX_ALWAYS, 2, 3);
    rect(0, 0, EX_W, 36, white);
    fx_color_mask(&ctx, 1, 1, 1, 1);
    fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_KEEP);

    fx_draw_buffer(&ctx, FX_BACK);
    compose(red, green, 120);        /* frame 1 into a */
    fx_swap_buffers(&ctx);           /* a is displayed, b is the back */
    compose(grey, yellow, 40);       /* frame 2 into b */
    fx_draw_buffer(&ctx, FX_FRONT);  /* an alert bar into the displayed frame 1 */
    fx_stencil_func(&ctx, FX_EQUAL, 2, 3);
    rect(200, 8, 312, 28, white);
    fx_draw_buffer(&ctx, FX_BACK);
    fx_disable(&ctx, FX_STENCIL_TEST);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    fails += ex_check(ex_chan(frame_a, 232, 150, 1) > 180, "front: frame 1's inset", frame_a, 232, 150);
    fails += ex_check(ex_chan(frame_a, 100, 150, 0) > 180, "front: frame 1's view", frame_a, 100, 150);
    fails += ex_check(ex_chan(frame_a, 250, 18, 2) > 240, "front: the overlay", frame_a, 250, 18);
    fails += ex_check(ex_chan(frame_a, 250, 60, 2) < 64, "front: no overlay above the strip", frame_a, 250, 60);
    fails += ex_check(ex_chan(frame_b, 232, 150, 0) > 200, "back: frame 2's inset", frame_b, 232, 150);
    fails += ex_check(ex_chan(frame_b, 250, 18, 2) < 64, "back: untouched by the overlay", frame_b, 250, 18);
    fails += ex_check(ex_chan(frame_b, 20, 18, 1) > 180, "back: frame 2's bar", frame_b, 20, 18);
    return fails != 0;
}
