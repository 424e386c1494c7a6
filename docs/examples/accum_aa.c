/* Antialiasing with the accumulation buffer (docs/multipass.md): the frame drawn four
 * times with the projection shifted by sub-pixel offsets, each image accumulated with
 * weight 1/4, the sum returned.  Pixels on the triangle's edges come out between the
 * background and the triangle's colour. */
#include "example.h"

static uint16_t frame[EX_W * EX_H];
static int16_t accum[EX_W * EX_H * 4];   /* FX_ACCUM16: R G B A per pixel */
static fx_context ctx;

#define F(x) ((fx_fixed)((x) * 65536))
static const fx_fixed tri[9] = {F(40), F(40), 0, F(280), F(60), 0, F(100), F(200), 0};
/* sample offsets in pixels: a rotated grid, every one inside the pixel */
static const fx_fixed jitter[4][2] = {
    {F(0.125), F(0.375)}, {F(0.375), -F(0.125)}, {-F(0.125), -F(0.375)}, {-F(0.375), F(0.125)}};

/* pixels of row y strictly between the background and full white */
static int partial(int y)
{
    int x, n = 0;
    for (x = 0; x < EX_W; x++) {
        int r = ex_chan(frame, x, y, 0);
        n += r > 24 && r < 231;
    }
    return n;
}

int main(void)
{
    fx_buffer color, acc;
    int k, fails = 0;
    fx_init(&ctx);
    fx_buffer_init(&color, FX_RGB565_BE, EX_W, EX_H, frame, sizeof frame);
    fx_buffer_init(&acc, FX_ACCUM16, EX_W, EX_H, accum, sizeof accum);
    fx_attach(&ctx, FX_COLOR_BACK, &color);
    fx_attach(&ctx, FX_ACCUM, &acc);
    fx_viewport(&ctx, 0, 0, EX_W, EX_H);
    fx_clear(&ctx, FX_ACCUM_BUFFER_BIT);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 3, FX_ONE, tri);

    /* one sample first: its edges are hard */
    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_ortho(&ctx, 0, F(EX_W), 0, F(EX_H), -FX_ONE, FX_ONE);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
    fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
    fails += ex_check(partial(100) == 0, "one sample: no partial pixels on row 100", frame, 62, 100);

    for (k = 0; k < 4; k++) {
        /* shifting the volume by -d moves the image by +d pixels */
        fx_load_identity(&ctx);
        fx_ortho(&ctx, -jitter[k][0], F(EX_W) - jitter[k][0], -jitter[k][1], F(EX_H) - jitter[k][1],
                 -FX_ONE, FX_ONE);
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
        fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
        fx_accum(&ctx, FX_ACCUM_OP, FX_ONE / 4);
    }
    fx_accum(&ctx, FX_RETURN, FX_ONE);
    if (fx_get_error(&ctx) != FX_NO_ERROR) {
        printf("FAIL a fixel call set an error\n");
        return 1;
    }
    printf("%d partial pixels on row 100\n", partial(100));
    fails += ex_check(partial(100) >= 2, "four samples: partial pixels on both edges of row 100", frame, 62, 100);
    fails += ex_check(ex_chan(frame, 120, 100, 0) > 240, "inside the triangle", frame, 120, 100);
    fails += ex_check(ex_chan(frame, 20, 100, 0) == 0, "outside", frame, 20, 100);
    return fails != 0;
}
