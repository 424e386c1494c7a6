/* The consumer of tests/packaging: a program that uses fixel the way an application does
 * (only fixel.h and the library), built by CMake, meson, the Debian package and for
 * Cortex-M4 on picolibc (tests/packaging/run.sh).  It draws a perspective, depth-tested,
 * textured and smooth-shaded cube into a 64x48 RGB565 frame and prints
 *     consumer: 64x48 rgb565 d16 covered <pixels the cube wrote> hash 0x<FNV-1a of the
 *     colour and depth bytes>
 * Every build must print the same line; any fixel error, or a frame the cube left empty,
 * prints the reason and exits 1. */
#include <stdio.h>
#include <fixel.h>

enum { WIDTH = 64, HEIGHT = 48, FACES = 6, CHECKER = 8 };
#define DEPTH_CLEARED 0xFFFFu /* a 16-bit depth buffer cleared to 1.0 */

/* FNV-1a, 32 bits: a byte-order independent walk over 16-bit words, low byte first */
#define FNV_OFFSET 2166136261u
#define FNV_PRIME 16777619u

static uint32_t hash_words(uint32_t h, const uint16_t *w, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; i++) {
        h = (h ^ (uint32_t)(w[i] & 0xFFu)) * FNV_PRIME;
        h = (h ^ (uint32_t)(w[i] >> 8)) * FNV_PRIME;
    }
    return h;
}

/* A unit cube as 8 corners (x, y, z in 1/64 units) and 12 triangles. */
static const int16_t corners[8 * 3] = {
    -64, -64, -64, 64, -64, -64, 64, 64, -64, -64, 64, -64,
    -64, -64, 64,  64, -64, 64,  64, 64, 64,  -64, 64, 64,
};
static const uint8_t corner_rgba[8 * 4] = {
    255, 0, 0, 255,   0, 255, 0, 255,   0, 0, 255, 255,   255, 255, 0, 255,
    255, 0, 255, 255, 0, 255, 255, 255, 255, 255, 255, 255, 64, 64, 64, 255,
};
static const fx_fixed corner_st[8 * 2] = {
    0, 0, FX_ONE, 0, FX_ONE, FX_ONE, 0, FX_ONE,
    FX_ONE, 0, 0, 0, 0, FX_ONE, FX_ONE, FX_ONE,
};
static const uint8_t triangles[FACES * 2 * 3] = {
    0, 2, 1, 0, 3, 2,   4, 5, 6, 4, 6, 7,   0, 1, 5, 0, 5, 4,
    3, 7, 6, 3, 6, 2,   0, 4, 7, 0, 7, 3,   1, 2, 6, 1, 6, 5,
};

int main(void)
{
    static uint16_t colour[WIDTH * HEIGHT];
    static uint16_t depth[WIDTH * HEIGHT];
    static uint16_t checker[CHECKER * CHECKER];
    static fx_context ctx;
    fx_buffer colour_buffer, depth_buffer;
    fx_texture tex;
    fx_error err;
    uint32_t h, covered = 0;
    int i;

    for (i = 0; i < CHECKER * CHECKER; i++)
        checker[i] = ((i / CHECKER + i % CHECKER) & 1) ? 0xFFFFu : 0x39E7u;

    fx_init(&ctx);
    if (fx_buffer_init(&colour_buffer, FX_RGB565, WIDTH, HEIGHT, colour, sizeof colour) != FX_NO_ERROR ||
        fx_buffer_init(&depth_buffer, FX_DEPTH16, WIDTH, HEIGHT, depth, sizeof depth) != FX_NO_ERROR ||
        fx_texture_init(&tex, FX_RGB565, CHECKER, CHECKER, checker, sizeof checker) != FX_NO_ERROR ||
        fx_texture_filter(&tex, FX_LINEAR, FX_LINEAR) != FX_NO_ERROR) {
        printf("consumer: buffer or texture refused\n");
        return 1;
    }
    fx_attach(&ctx, FX_COLOR_BACK, &colour_buffer);
    fx_attach(&ctx, FX_DEPTH, &depth_buffer);
    fx_viewport(&ctx, 0, 0, WIDTH, HEIGHT);
    fx_enable(&ctx, FX_DEPTH_TEST);
    fx_clear_color(&ctx, 0, FX_ONE / 8, FX_ONE / 4, FX_ONE);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);

    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE * 3 / 4, FX_ONE * 3 / 4, FX_ONE, FX_FIXED(20));
    fx_matrix_mode(&ctx, FX_MODELVIEW);
    fx_translate(&ctx, 0, 0, FX_FIXED(-4));
    fx_rotate(&ctx, FX_FIXED(30), FX_ONE, 0, 0);
    fx_rotate(&ctx, FX_FIXED(40), 0, FX_ONE, 0);

    fx_enable(&ctx, FX_TEXTURE_2D);
    fx_bind_texture(&ctx, &tex);
    fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_MODULATE);
    fx_vertex_array(&ctx, 3, FX_SHORT, 0, 8, FX_ONE / 64, corners);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 8, corner_rgba);
    fx_texcoord_array(&ctx, 0, 2, FX_FIXED_TYPE, 0, 8, FX_ONE, corner_st);
    fx_draw_elements(&ctx, FX_TRIANGLES, sizeof triangles, FX_UNSIGNED_BYTE, triangles);

    err = fx_get_error(&ctx);
    if (err != FX_NO_ERROR) {
        printf("consumer: fixel error 0x%x\n", (unsigned)err);
        return 1;
    }
    for (i = 0; i < WIDTH * HEIGHT; i++)
        covered += depth[i] != DEPTH_CLEARED;
    if (covered == 0) {
        printf("consumer: the cube drew nothing\n");
        return 1;
    }
    h = hash_words(FNV_OFFSET, colour, WIDTH * HEIGHT);
    h = hash_words(h, depth, WIDTH * HEIGHT);
    printf("consumer: %dx%d rgb565 d16 covered %lu hash 0x%08lx\n", WIDTH, HEIGHT,
           (unsigned long)covered, (unsigned long)h);
    return 0;
}
