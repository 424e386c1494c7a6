/* The error contract of docs/errors.md, one test per row.
 *
 * Every row of the tables in docs/errors.md has an id (A1, G12, ...); each test below
 * names the rows it proves with ROW("id").  At the end the test reads docs/errors.md
 * (when run from the repository root, as `make unit` does) and fails for any row that
 * no test named, so the document and the tests cannot drift apart.
 *
 * A row's test makes the call with the erroneous input on a context with buffers
 * attached (each between guard bytes), then checks the code fx_get_error returns, that
 * the context is byte for byte what it was (fx_work, the draw path's scratch, aside),
 * that the buffers are unchanged and that the guards are intact.
 *
 * The findings of docs/errors.md section 4 that touched a row (D1, D2, D3, D5, D9 ..
 * D13) are fixed: the rows' tests check the contract as written, with no switch. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define W 16
#define H 12
#define GUARD 32
#define PAT 0xC3

/* ---- rows named ----------------------------------------------------------------------- */
#define MAX_ROWS 256
static const char *rows_named[MAX_ROWS];
static int nrows;

static void ROW(const char *id)
{
    int k;
    for (k = 0; k < nrows; k++)
        if (strcmp(rows_named[k], id) == 0) return;
    if (nrows < MAX_ROWS) rows_named[nrows++] = id;
}

/* ---- the world: a context and buffers between guards ------------------------------------ */
static fx_context ctx, before_ctx;
static uint32_t color_mem[(2 * GUARD + W * H * 4) / 4], front_mem[(2 * GUARD + W * H * 4) / 4];
static uint32_t depth_mem[(2 * GUARD + W * H * 4) / 4];
static uint8_t stencil_mem[2 * GUARD + 2 * H * 8];
static uint16_t accum_mem[(2 * GUARD + W * H * 8) / 2];
static uint8_t before_bytes[5][2 * GUARD + W * H * 8];
static uint8_t *const mem[5] = {(uint8_t *)color_mem, (uint8_t *)front_mem, (uint8_t *)depth_mem,
                                stencil_mem, (uint8_t *)accum_mem};
static const size_t mem_len[5] = {sizeof color_mem, sizeof front_mem, sizeof depth_mem,
                                  sizeof stencil_mem, sizeof accum_mem};
static fx_buffer cb, fb, db, sb, ab;

static void setup(void)
{
    int k;
    for (k = 0; k < 5; k++) memset(mem[k], PAT, mem_len[k]);
    fx_init(&ctx);
    fx_buffer_init(&cb, FX_RGBA8888, W, H, mem[0] + GUARD, W * H * 4);
    fx_buffer_init(&fb, FX_RGBA8888, W, H, mem[1] + GUARD, W * H * 4);
    fx_buffer_init(&db, FX_DEPTH24, W, H, mem[2] + GUARD, W * H * 4);
    fx_buffer_init(&sb, (fx_format)(FX_STENCIL1 + 1), W, H, mem[3] + GUARD, 2 * H * 2);
    fx_buffer_init(&ab, FX_ACCUM16, W, H, mem[4] + GUARD, W * H * 8);
    fx_attach(&ctx, FX_COLOR_BACK, &cb);
    fx_attach(&ctx, FX_COLOR_FRONT, &fb);
    fx_attach(&ctx, FX_DEPTH, &db);
    fx_attach(&ctx, FX_STENCIL, &sb);
    fx_attach(&ctx, FX_ACCUM, &ab);
    fx_viewport(&ctx, 0, 0, W, H);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT | FX_STENCIL_BUFFER_BIT |
                       FX_ACCUM_BUFFER_BIT);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

static int guards_ok(void)
{
    int k;
    size_t i;
    static const size_t body[5] = {W * H * 4, W * H * 4, W * H * 4, 2 * H * 2, W * H * 8};
    for (k = 0; k < 5; k++)
        for (i = 0; i < GUARD; i++)
            if (mem[k][i] != PAT || mem[k][GUARD + body[k] + i] != PAT) return 0;
    return 1;
}

static void snap(void)
{
    int k;
    memcpy(&before_ctx, &ctx, sizeof ctx);
    for (k = 0; k < 5; k++) memcpy(before_bytes[k], mem[k], mem_len[k]);
}

/* The context (but its error flag and fx_work) and every buffer as snap() saw them. */
static int unchanged(void)
{
    int k;
    fx_context now;
    memcpy(&now, &ctx, sizeof now);
    now.error = before_ctx.error;
    if (memcmp(&now, &before_ctx, offsetof(fx_context, work)) != 0) return 0;
    for (k = 0; k < 5; k++)
        if (memcmp(before_bytes[k], mem[k], mem_len[k]) != 0) return 0;
    return guards_ok();
}

/* One erroneous call: the code, nothing changed, the guards intact. */
#define EXPECT(row, call, code)                                                  \
    do {                                                                         \
        ROW(row);                                                                \
        snap();                                                                  \
        call;                                                                    \
        CHECK_EQ(fx_get_error(&ctx), code);                                      \
        if (!unchanged()) printf("%s:%d: row %s: %s changed something\n",       \
                                 __FILE__, __LINE__, row, #call);                \
        CHECK(unchanged());                                                      \
    } while (0)

/* A call that must succeed (for the rows that say what is not an error). */
#define OK(row, call)                                                            \
    do {                                                                         \
        ROW(row);                                                                \
        call;                                                                    \
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);                               \
        CHECK(guards_ok());                                                      \
    } while (0)

static const fx_fixed identity[16] = {FX_ONE, 0, 0, 0, 0, FX_ONE, 0, 0,
                                      0, 0, FX_ONE, 0, 0, 0, 0, FX_ONE};

/* ---- general rules ---------------------------------------------------------------------- */
static void test_general(void)
{
    fx_rect r;
    setup();
    /* E1: the first error sticks; fx_get_error returns it once */
    ROW("E1");
    fx_depth_func(&ctx, (fx_enum)0);
    fx_viewport(&ctx, 0, 0, -1, -1);
    fx_pop_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    /* E2: NULL contexts: nothing happens, fx_get_error(NULL) is FX_INVALID_VALUE */
    ROW("E2");
    fx_init(NULL);
    fx_enable(NULL, FX_BLEND);
    fx_clear(NULL, FX_COLOR_BUFFER_BIT);
    fx_draw_arrays(NULL, FX_TRIANGLES, 0, 3);
    fx_dirty_rect(NULL, &r);
    CHECK_EQ(fx_get_error(NULL), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_begin(NULL, color_mem, 64, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_end(NULL, NULL, NULL), FX_INVALID_VALUE);
    CHECK(guards_ok());
    /* E3: fx_init resets everything, the error included */
    ROW("E3");
    fx_depth_func(&ctx, (fx_enum)0);
    fx_init(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK(ctx.color[0].data == NULL);
}

/* ---- buffers ------------------------------------------------------------------------------- */
static void test_buffers(void)
{
    static uint32_t m[64];
    fx_buffer b, before;
    memset(&b, 0x5A, sizeof b);
    before = b;
    ROW("B1");
    CHECK_EQ(fx_buffer_bytes((fx_format)99, 4, 4), 0);
    CHECK_EQ(fx_buffer_bytes(FX_RGB565, 0, 4), 0);
    CHECK_EQ(fx_buffer_bytes(FX_RGB565, 4, FX_MAX_SIZE + 1), 0);
    CHECK_EQ(fx_buffer_bytes(FX_STENCIL8, 9, 2), 2 * 2 * 8);
    ROW("B2");
    CHECK_EQ(fx_buffer_init(NULL, FX_RGBA8888, 4, 4, m, sizeof m), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 4, 4, NULL, sizeof m), FX_INVALID_VALUE);
    ROW("B3");
    CHECK_EQ(fx_buffer_init(&b, FX_L8, 4, 4, m, sizeof m), FX_INVALID_ENUM);
    CHECK_EQ(fx_buffer_init(&b, (fx_format)47, 4, 4, m, sizeof m), FX_INVALID_ENUM);
    ROW("B4");
    CHECK_EQ(fx_buffer_init(&b, FX_RGB565, 2, 2, (uint8_t *)m + 1, 16), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_XRGB8888, 2, 2, (uint8_t *)m + 2, 16), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_STENCIL1, 2, 2, (uint8_t *)m + 1, 16), FX_NO_ERROR);
    memset(&b, 0x5A, sizeof b);
    ROW("B5");
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 0, 4, m, sizeof m), FX_INVALID_VALUE);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 4, FX_MAX_SIZE + 1, m, sizeof m), FX_INVALID_VALUE);
    ROW("B6");
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, 4, 4, m, 63), FX_INVALID_VALUE);
    CHECK(memcmp(&b, &before, sizeof b) == 0);
}

/* ---- textures ------------------------------------------------------------------------------ */
static void test_textures(void)
{
    static uint8_t texels[64 * 64 * 4], palette[256 * 4];
    fx_texture t, before;
    memset(&t, 0x5A, sizeof t);
    before = t;
    ROW("T1");
    CHECK_EQ(fx_texture_bytes(FX_ACCUM16, 4, 4, 0), 0);
    CHECK_EQ(fx_texture_bytes(FX_DEPTH16, 4, 4, 0), FX_CFG_DEPTH_TEXTURE ? 32 : 0);
    CHECK_EQ(fx_texture_bytes(FX_P4, 3, 2, 0), 4);
    CHECK_EQ(fx_texture_bytes(FX_RGBA8888, 4, 4, FX_MAX_LEVELS), 0);
    ROW("T2");
    CHECK_EQ(fx_texture_init(NULL, FX_L8, 4, 4, texels, 16), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_init(&t, FX_L8, 4, 4, NULL, 16), FX_INVALID_VALUE);
    ROW("T3");
    CHECK_EQ(fx_texture_init(&t, FX_STENCIL8, 4, 4, texels, 64), FX_INVALID_ENUM);
    CHECK_EQ(fx_texture_init(&t, FX_XRGB8888, 4, 4, texels, 64), FX_INVALID_ENUM);
    ROW("T4");
    CHECK_EQ(fx_texture_init(&t, FX_L8, 0, 4, texels, 16), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_init(&t, FX_L8, FX_MAX_SIZE + 1, 1, texels, sizeof texels), FX_INVALID_VALUE);
    ROW("T5");
    CHECK_EQ(fx_texture_init(&t, FX_L8, 4, 4, texels, 15), FX_INVALID_VALUE);
    CHECK(memcmp(&t, &before, sizeof t) == 0);

    CHECK_EQ(fx_texture_init(&t, FX_RGBA8888, 4, 2, texels, 32), FX_NO_ERROR);
    before = t;
    ROW("T6");
    CHECK_EQ(fx_texture_level(NULL, 1, texels, 8), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_level(&t, 1, NULL, 8), FX_INVALID_VALUE);
    {
        fx_texture empty;
        memset(&empty, 0, sizeof empty);
        CHECK_EQ(fx_texture_level(&empty, 1, texels, 8), FX_INVALID_VALUE);
    }
    ROW("T7");
    CHECK_EQ(fx_texture_level(&t, 0, texels, 8), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_level(&t, 2, texels, 8), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_level(&t, FX_MAX_LEVELS, texels, 8), FX_INVALID_VALUE);
    ROW("T9");
    CHECK_EQ(fx_texture_level(&t, 1, texels, 7), FX_INVALID_VALUE);
    CHECK(memcmp(&t, &before, sizeof t) == 0);
    ROW("T8");
    CHECK_EQ(fx_texture_level(&t, 1, texels, 8), FX_NO_ERROR);   /* 2x1 */
    CHECK_EQ(fx_texture_level(&t, 2, texels, 4), FX_NO_ERROR);   /* 1x1 */
    before = t;
    CHECK_EQ(fx_texture_level(&t, 3, texels, 4), FX_INVALID_VALUE);
    CHECK(memcmp(&t, &before, sizeof t) == 0);

    ROW("T10");
    CHECK_EQ(fx_texture_init(&t, FX_P4, 4, 4, texels, 8), FX_NO_ERROR);
    before = t;
    CHECK_EQ(fx_texture_palette(NULL, FX_RGB565, 16, palette), FX_INVALID_VALUE);
    CHECK_EQ(fx_texture_palette(&t, FX_RGB565, 16, NULL), FX_INVALID_VALUE);
    ROW("T11");
    CHECK_EQ(fx_texture_palette(&t, FX_RGBA4444, 16, palette), FX_INVALID_ENUM);
    ROW("T13");
    CHECK_EQ(fx_texture_palette(&t, FX_RGB565, 15, palette), FX_INVALID_VALUE);
    CHECK(memcmp(&t, &before, sizeof t) == 0);
    ROW("T12");
    CHECK_EQ(fx_texture_init(&t, FX_L8, 4, 4, texels, 16), FX_NO_ERROR);
    before = t;
    CHECK_EQ(fx_texture_palette(&t, FX_RGB565, 256, palette), FX_INVALID_OPERATION);
    CHECK(memcmp(&t, &before, sizeof t) == 0);
    ROW("T14");
    CHECK_EQ(fx_texture_filter(NULL, FX_NEAREST, FX_NEAREST), FX_INVALID_VALUE);
    ROW("T15");
    CHECK_EQ(fx_texture_filter(&t, FX_NEAREST, FX_NEAREST_MIPMAP_NEAREST), FX_INVALID_ENUM);
    CHECK_EQ(fx_texture_filter(&t, FX_REPEAT, FX_NEAREST), FX_INVALID_ENUM);
    ROW("T16");
    CHECK_EQ(fx_texture_wrap(NULL, FX_REPEAT, FX_REPEAT), FX_INVALID_VALUE);
    ROW("T17");
    CHECK_EQ(fx_texture_wrap(&t, FX_REPEAT, FX_NEAREST), FX_INVALID_ENUM);
    CHECK(memcmp(&t, &before, sizeof t) == 0);
}

/* ---- attachments ------------------------------------------------------------------------- */
static void test_attach(void)
{
    static uint32_t small[16 * 16];
    static uint8_t arena[4096];
    fx_buffer b;
    setup();
    EXPECT("A2", fx_attach(&ctx, (fx_enum)0x2FF, &cb), FX_INVALID_ENUM);
    EXPECT("A2", fx_attach(&ctx, FX_FRONT, NULL), FX_INVALID_ENUM);
    b = db;
    b.data = NULL;
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    b = db;
    b.stride = W * 4 - 4;                               /* shorter than a row */
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    b.stride = W * 4 + 2;                               /* not a multiple of 4 */
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    b.stride = 8u * FX_MAX_SIZE + 4;                    /* beyond the stride limit */
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    b = db;
    b.data = (uint8_t *)db.data + 2;                    /* misaligned */
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    b = db;
    b.height = 0;
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    b = db;
    b.format = (fx_format)50;                           /* no such layout */
    EXPECT("A3", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    EXPECT("A4", fx_attach(&ctx, FX_COLOR_BACK, &db), FX_INVALID_ENUM);
    EXPECT("A4", fx_attach(&ctx, FX_DEPTH, &cb), FX_INVALID_ENUM);
    EXPECT("A4", fx_attach(&ctx, FX_STENCIL, &ab), FX_INVALID_ENUM);
    EXPECT("A4", fx_attach(&ctx, FX_ACCUM, &sb), FX_INVALID_ENUM);
    fx_buffer_init(&b, FX_DEPTH24, W, H - 1, small, sizeof small);
    EXPECT("A5", fx_attach(&ctx, FX_DEPTH, &b), FX_INVALID_VALUE);
    OK("A5", fx_attach(&ctx, FX_DEPTH, NULL));          /* NULL detaches */
    CHECK(ctx.depth.data == NULL);
    EXPECT("A6", fx_draw_buffer(&ctx, FX_FRONT_AND_BACK), FX_INVALID_ENUM);
    fx_attach(&ctx, FX_DEPTH, &db);
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, H, 4), FX_NO_ERROR);
    EXPECT("A1", fx_attach(&ctx, FX_DEPTH, NULL), FX_INVALID_OPERATION);
    EXPECT("A7", fx_swap_buffers(&ctx), FX_INVALID_OPERATION);
    CHECK_EQ(fx_frame_end(&ctx, NULL, NULL), FX_NO_ERROR);
}

/* ---- state ----------------------------------------------------------------------------------- */
static void test_state(void)
{
    fx_rect r;
    setup();
    EXPECT("S1", fx_enable(&ctx, FX_TRIANGLES), FX_INVALID_ENUM);
    EXPECT("S1", fx_disable(&ctx, (fx_enum)0x30F), FX_INVALID_ENUM);
    EXPECT("S2", fx_viewport(&ctx, 0, 0, -1, 4), FX_INVALID_VALUE);
    EXPECT("S2", fx_viewport(&ctx, 0, 0, 4, FX_MAX_VIEWPORT + 1), FX_INVALID_VALUE);
    EXPECT("S2", fx_viewport(&ctx, -FX_MAX_VIEWPORT - 1, 0, 4, 4), FX_INVALID_VALUE);
    EXPECT("S2", fx_viewport(&ctx, 0, FX_MAX_VIEWPORT + 1, 4, 4), FX_INVALID_VALUE);
    EXPECT("S3", fx_scissor(&ctx, 0, 0, 4, -1), FX_INVALID_VALUE);
    OK("S3", fx_scissor(&ctx, INT32_MIN, INT32_MAX, INT32_MAX, INT32_MAX));   /* clamped */
    CHECK_EQ(ctx.state.scissor.x, -FX_MAX_VIEWPORT);
    CHECK_EQ(ctx.state.scissor.w, 2 * FX_MAX_VIEWPORT);
    /* S4: the clamping setters never fail */
    OK("S4", fx_depth_range(&ctx, -FX_ONE, 2 * FX_ONE));
    CHECK_EQ(ctx.state.depth_near, 0);
    CHECK_EQ(ctx.state.depth_far, FX_ONE);
    OK("S4", fx_clear_color(&ctx, INT32_MIN, INT32_MAX, FX_ONE / 2, FX_ONE));
    CHECK_EQ(ctx.state.clear_rgba[0], 0);
    CHECK_EQ(ctx.state.clear_rgba[1], 255);
    CHECK_EQ(ctx.state.clear_rgba[2], 128);
    OK("S4", fx_clear_depth(&ctx, INT32_MAX));
    OK("S4", fx_polygon_offset(&ctx, INT32_MIN, INT32_MAX));
    OK("S4", fx_color_mask(&ctx, -5, 0, 7, 1));
    CHECK_EQ(ctx.state.color_mask, 0xD);
    OK("S4", fx_depth_mask(&ctx, 12345));
    OK("S4", fx_blend_color(&ctx, INT32_MIN, 0, 0, INT32_MAX));
    OK("S4", fx_color(&ctx, -1, 2 * FX_ONE, 0, FX_ONE));
    OK("S4", fx_clear_stencil(&ctx, -1));
    OK("S4", fx_stencil_mask(&ctx, 0xFFFFFFFFu));
    OK("S4", fx_clear_accum(&ctx, INT32_MIN, INT32_MAX, 0, 0));
    OK("S4", fx_accum_saturate(&ctx, 9));
    OK("S4", fx_force_general_spans(&ctx, 0));
    OK("S4", fx_tex_env_color(&ctx, INT32_MAX, 0, 0, 0));
    OK("S4", fx_fog_color(&ctx, INT32_MAX, 0, 0, 0));
    fx_init(&ctx);
    setup();
    EXPECT("S5", fx_clear(&ctx, 0x1u), FX_INVALID_VALUE);
    EXPECT("S5", fx_clear(&ctx, FX_COLOR_BUFFER_BIT | 0x8000u), FX_INVALID_VALUE);
    {
        fx_context bare;
        fx_init(&bare);
        fx_clear(&bare, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);   /* nothing attached */
        CHECK_EQ(fx_get_error(&bare), FX_NO_ERROR);
    }
    EXPECT("S6", fx_depth_func(&ctx, (fx_enum)(FX_ALWAYS + 1)), FX_INVALID_ENUM);
    EXPECT("S7", fx_shade_model(&ctx, FX_FRONT), FX_INVALID_ENUM);
    EXPECT("S8", fx_cull_face(&ctx, FX_CCW), FX_INVALID_ENUM);
    EXPECT("S9", fx_front_face(&ctx, FX_FRONT), FX_INVALID_ENUM);
    OK("S10", fx_dirty_rect(&ctx, NULL));
    OK("S10", fx_dirty_rect(&ctx, &r));
    EXPECT("S11", fx_point_size(&ctx, 0), FX_INVALID_VALUE);
    EXPECT("S11", fx_line_width(&ctx, -FX_ONE), FX_INVALID_VALUE);
    OK("S11", fx_point_size(&ctx, FX_FIXED(1000)));                  /* held to 64 */
    CHECK_EQ(ctx.state.point_size, FX_MAX_POINT_SIZE);
    OK("S12", fx_line_stipple(&ctx, -5, 0x00FF));                    /* factor held to 1 */
    CHECK_EQ(ctx.state.stipple_factor, 1);
    EXPECT("S13", fx_save_state(&ctx, NULL), FX_INVALID_VALUE);
    EXPECT("S13", fx_restore_state(&ctx, NULL, FX_ENABLE_BIT), FX_INVALID_VALUE);
    {
        static fx_saved_state saved;
        OK("S13", fx_save_state(&ctx, &saved));
        OK("S13", fx_restore_state(&ctx, &saved, 0x00100000u));   /* no group: ignored */
    }
}

/* ---- fragment operations ----------------------------------------------------------------- */
static void test_fragment(void)
{
    setup();
    EXPECT("F1", fx_alpha_func(&ctx, FX_ZERO, FX_ONE), FX_INVALID_ENUM);
    OK("F1", fx_alpha_func(&ctx, FX_GREATER, 5 * FX_ONE));          /* ref clamped */
    CHECK_EQ(ctx.state.alpha_ref, 255);
    EXPECT("F2", fx_stencil_func(&ctx, FX_KEEP, 0, 0xFF), FX_INVALID_ENUM);
    EXPECT("F2", fx_stencil_func_separate(&ctx, FX_CW, FX_LESS, 0, 0xFF), FX_INVALID_ENUM);
    OK("F2", fx_stencil_func(&ctx, FX_LESS, 1000, 0xFFFFFFFFu));    /* ref clamped */
    EXPECT("F3", fx_stencil_op(&ctx, FX_KEEP, FX_LESS, FX_KEEP), FX_INVALID_ENUM);
    EXPECT("F3", fx_stencil_op(&ctx, FX_KEEP, FX_KEEP, FX_AND), FX_INVALID_ENUM);
    EXPECT("F3", fx_stencil_op_separate(&ctx, FX_FRONT_AND_BACK + 1, FX_KEEP, FX_KEEP, FX_KEEP),
           FX_INVALID_ENUM);
    EXPECT("F4", fx_stencil_mask_separate(&ctx, FX_CCW, 1), FX_INVALID_ENUM);
    EXPECT("F5", fx_blend_func(&ctx, FX_KEEP, FX_ZERO), FX_INVALID_ENUM);
    EXPECT("F5", fx_blend_func(&ctx, FX_FACTOR_ONE, FX_SRC_ALPHA_SATURATE), FX_INVALID_ENUM);
    EXPECT("F5", fx_blend_func_separate(&ctx, FX_ZERO, FX_ZERO, FX_ZERO, FX_SRC_ALPHA_SATURATE),
           FX_INVALID_ENUM);
    OK("F5", fx_blend_func(&ctx, FX_SRC_ALPHA_SATURATE, FX_ZERO));
    EXPECT("F6", fx_blend_equation(&ctx, FX_ADD), FX_INVALID_ENUM);
    EXPECT("F6", fx_blend_equation_separate(&ctx, FX_FUNC_ADD, FX_MAX + 1), FX_INVALID_ENUM);
    EXPECT("F7", fx_logic_op(&ctx, FX_SET + 1), FX_INVALID_ENUM);
    EXPECT("F8", fx_peel_func(&ctx, FX_ADD), FX_INVALID_ENUM);
    EXPECT("F9", fx_peel_copy(&ctx), FX_INVALID_OPERATION);          /* no peel buffer */
    {
        static uint16_t peel16[W * H];
        static fx_buffer pb;   /* static: no uninitialised padding for the comparisons */
        fx_window_vertex v[3];
        int k;
        fx_buffer_init(&pb, FX_DEPTH16, W, H, peel16, sizeof peel16);
        fx_attach(&ctx, FX_DEPTH_PEEL, &pb);                          /* 16 bits, depth 24 */
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        EXPECT("F9", fx_peel_copy(&ctx), FX_INVALID_OPERATION);
        memset(v, 0, sizeof v);
        for (k = 0; k < 3; k++) {
            v[k].x = FX_FIXED(k == 1 ? W : 0);
            v[k].y = FX_FIXED(k == 2 ? H : 0);
            v[k].w = FX_ONE;
            v[k].rgba[0] = 255;
        }
        fx_enable(&ctx, FX_DEPTH_TEST);
        fx_enable(&ctx, FX_DEPTH_PEEL_TEST);
        EXPECT("F10", fx_draw_window(&ctx, FX_TRIANGLES, v, 3), FX_INVALID_OPERATION);
        fx_attach(&ctx, FX_DEPTH_PEEL, NULL);
        fx_disable(&ctx, FX_DEPTH_PEEL_TEST);
        fx_disable(&ctx, FX_DEPTH_TEST);
    }
}

/* ---- texturing and fog ------------------------------------------------------------------- */
static void test_texturing(void)
{
    static uint8_t texels[64];
    static const fx_fixed plane[4] = {FX_ONE, 0, 0, 0};
    fx_texture t, bad;
    setup();
    fx_texture_init(&t, FX_RGBA8888, 4, 4, texels, sizeof texels);
    bad = t;
    bad.levels = 0;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.levels = FX_MAX_LEVELS + 1;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.level[0] = NULL;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.width = FX_MAX_SIZE + 1;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.wrap_t = 3;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.min_filter = 6;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.mag_filter = 2;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    /* issue 17 C3: not a texture format, a level pointer missing, a bad palette */
    bad = t;
    bad.format = FX_XRGB8888;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.format = 0;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.format = FX_ACCUM16;
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    bad = t;
    bad.levels = 2;                                                  /* level[1] NULL */
    EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
    {
        static uint8_t p4[8];
        static uint16_t pal[256];
        fx_texture pt;
        CHECK_EQ(fx_texture_init(&pt, FX_P4, 4, 4, p4, sizeof p4), FX_NO_ERROR);
        OK("X1", fx_bind_texture(&ctx, &pt));          /* no palette yet: incomplete, allowed */
        CHECK_EQ(fx_texture_palette(&pt, FX_RGB565, 16, pal), FX_NO_ERROR);
        OK("X1", fx_bind_texture(&ctx, &pt));
        bad = pt;
        bad.palette_format = FX_L8;
        EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
        bad = pt;
        bad.palette_format = 0;
        EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
        bad = pt;
        bad.palette_size = 15;
        EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
        bad = pt;
        bad.format = FX_P8;                                          /* 16 entries, 256 needed */
        EXPECT("X1", fx_bind_texture(&ctx, &bad), FX_INVALID_VALUE);
        fx_bind_texture(&ctx, NULL);
    }
    OK("X1", fx_bind_texture(&ctx, &t));
    OK("X1", fx_bind_texture(&ctx, NULL));                           /* unbinds */
    EXPECT("X2", fx_active_texture(&ctx, FX_TEXTURE_UNITS), FX_INVALID_VALUE);
    EXPECT("X3", fx_tex_env(&ctx, FX_MODULATE, FX_REPLACE), FX_INVALID_ENUM);
    EXPECT("X3", fx_tex_env(&ctx, FX_TEXTURE_ENV_MODE, FX_INTERPOLATE), FX_INVALID_ENUM);
    EXPECT("X3", fx_tex_env(&ctx, FX_COMBINE_ALPHA, FX_DOT3_RGB), FX_INVALID_ENUM);
    EXPECT("X3", fx_tex_env(&ctx, FX_SRC1_RGB, FX_MODULATE), FX_INVALID_ENUM);
    EXPECT("X3", fx_tex_env(&ctx, FX_OPERAND0_ALPHA, FX_SRC_COLOR), FX_INVALID_ENUM);
    EXPECT("X4", fx_tex_env(&ctx, FX_RGB_SCALE, 3), FX_INVALID_VALUE);
    EXPECT("X4", fx_tex_env(&ctx, FX_ALPHA_SCALE, 0), FX_INVALID_VALUE);
    EXPECT("X5", fx_texcoord_array(&ctx, 0, 2, FX_UNSIGNED_BYTE, 0, 4, 0, texels), FX_INVALID_ENUM);
    EXPECT("X6", fx_texcoord_array(&ctx, 2, 2, FX_FIXED_TYPE, 0, 4, 0, texels), FX_INVALID_VALUE);
    EXPECT("X6", fx_texcoord_array(&ctx, 0, 5, FX_FIXED_TYPE, 0, 4, 0, texels), FX_INVALID_VALUE);
    EXPECT("X6", fx_texcoord_array(&ctx, 0, 0, FX_FIXED_TYPE, 0, 4, 0, texels), FX_INVALID_VALUE);
    EXPECT("X6", fx_texcoord_array(&ctx, 0, 2, FX_SHORT, -2, 4, FX_ONE, texels), FX_INVALID_VALUE);
    {
        /* size 1 (finding D1, fixed: fixel.h says 1..4): s from the array, then t = r = 0
         * and q = 1 whatever the current coordinates are */
        static const fx_fixed s1[4] = {FX_ONE / 4, FX_ONE / 2, 3 * FX_ONE / 4, FX_ONE};
        static const fx_fixed obj[4] = {0, 0, 0, FX_ONE};
        int32_t tc[4];
        fx_texcoord(&ctx, 0, 7 * FX_ONE, 7 * FX_ONE, 7 * FX_ONE, 7 * FX_ONE);
        OK("X6", fx_texcoord_array(&ctx, 0, 1, FX_FIXED_TYPE, 0, 4, 0, s1));
        fx_vertex_texcoord(&ctx, 0, 2, obj, obj, NULL, tc);
        CHECK_EQ(tc[0], 3 * FX_ONE / 4);
        CHECK_EQ(tc[1], 0);
        CHECK_EQ(tc[2], 0);
        CHECK_EQ(tc[3], FX_ONE);
        fx_texcoord(&ctx, 0, 0, 0, 0, FX_ONE);
    }
    OK("X6", fx_texcoord_array(&ctx, 0, 2, FX_FIXED_TYPE, 0, 4, 0, NULL));      /* disables */
    EXPECT("X7", fx_texcoord(&ctx, 2, 0, 0, 0, FX_ONE), FX_INVALID_VALUE);
    EXPECT("X8", fx_texgen_mode(&ctx, FX_TEXTURE_GEN_S + 4, FX_OBJECT_LINEAR), FX_INVALID_ENUM);
    EXPECT("X8", fx_texgen_mode(&ctx, FX_TEXTURE_GEN_S, FX_LINEAR), FX_INVALID_ENUM);
    EXPECT("X8", fx_texgen_mode(&ctx, FX_TEXTURE_GEN_R, FX_SPHERE_MAP), FX_INVALID_ENUM);   /* s, t only */
    EXPECT("X9", fx_texgen_plane(&ctx, FX_TEXTURE_2D, FX_OBJECT_LINEAR, plane), FX_INVALID_ENUM);
    EXPECT("X9", fx_texgen_plane(&ctx, FX_TEXTURE_GEN_T, FX_SPHERE_MAP, plane), FX_INVALID_ENUM);
    EXPECT("X10", fx_texgen_plane(&ctx, FX_TEXTURE_GEN_T, FX_EYE_LINEAR, NULL), FX_INVALID_VALUE);
    fx_scale(&ctx, 0, FX_ONE, FX_ONE);                                /* singular */
    EXPECT("X11", fx_texgen_plane(&ctx, FX_TEXTURE_GEN_T, FX_EYE_LINEAR, plane),
           FX_INVALID_OPERATION);
    fx_load_identity(&ctx);
    fx_scale(&ctx, 65 * FX_ONE, FX_ONE, FX_ONE);                      /* beyond 64 */
    EXPECT("X11", fx_texgen_plane(&ctx, FX_TEXTURE_GEN_T, FX_EYE_LINEAR, plane),
           FX_INVALID_OPERATION);
    OK("X11", fx_texgen_plane(&ctx, FX_TEXTURE_GEN_T, FX_OBJECT_LINEAR, plane));   /* no inverse needed */
    EXPECT("X12", fx_fog_mode(&ctx, FX_ADD), FX_INVALID_ENUM);
    EXPECT("X13", fx_fog_params(&ctx, -1, 0, FX_ONE), FX_INVALID_VALUE);
    OK("X13", fx_fog_params(&ctx, 0, FX_ONE, FX_ONE));               /* start == end: f = 1 */
    {
        static uint16_t d16[4];
        fx_texture dt, ct, keep;
        CHECK_EQ(fx_texture_init(&dt, FX_DEPTH16, 2, 2, d16, sizeof d16), FX_NO_ERROR);
        CHECK_EQ(fx_texture_init(&ct, FX_L8, 2, 2, d16, sizeof d16), FX_NO_ERROR);
        ROW("X14");
        CHECK_EQ(fx_texture_compare(NULL, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL), FX_INVALID_VALUE);
        CHECK_EQ(fx_texture_depth_mode(NULL, FX_ALPHA), FX_INVALID_VALUE);
        keep = dt;
        ROW("X15");
        CHECK_EQ(fx_texture_compare(&dt, FX_LEQUAL, FX_LEQUAL), FX_INVALID_ENUM);
        CHECK_EQ(fx_texture_compare(&dt, FX_COMPARE_R_TO_TEXTURE, FX_ALWAYS + 1), FX_INVALID_ENUM);
        CHECK_EQ(fx_texture_depth_mode(&dt, FX_COMPARE_NONE), FX_INVALID_ENUM);
        CHECK(memcmp(&dt, &keep, sizeof dt) == 0);
        keep = ct;
        ROW("X16");
        CHECK_EQ(fx_texture_compare(&ct, FX_COMPARE_R_TO_TEXTURE, FX_LEQUAL), FX_INVALID_OPERATION);
        CHECK_EQ(fx_texture_depth_mode(&ct, FX_ALPHA), FX_INVALID_OPERATION);
        CHECK(memcmp(&ct, &keep, sizeof ct) == 0);
        ct.compare = 4;
        EXPECT("X1", fx_bind_texture(&ctx, &ct), FX_INVALID_VALUE);
        ROW("X20");
        CHECK_EQ(fx_texture_init(&ct, FX_DEPTH16, 1, 1, (uint8_t *)d16 + 1, 2), FX_INVALID_VALUE);
        keep = dt;
        keep.level[0] = (uint8_t *)d16 + 1;
        EXPECT("X20", fx_bind_texture(&ctx, &keep), FX_INVALID_VALUE);
    }
    {
        static uint32_t out24[4];
        EXPECT("X18", fx_copy_depth(&ctx, 0, 0, 2, 2, FX_RGBA8888, out24), FX_INVALID_ENUM);
        EXPECT("X19", fx_copy_depth(&ctx, 0, 0, 2, 2, FX_DEPTH24, NULL), FX_INVALID_VALUE);
        EXPECT("X19", fx_copy_depth(&ctx, W - 1, 0, 2, 2, FX_DEPTH24, out24), FX_INVALID_VALUE);
        EXPECT("X19", fx_copy_depth(&ctx, -1, 0, 1, 1, FX_DEPTH24, out24), FX_INVALID_VALUE);
        EXPECT("X19", fx_copy_depth(&ctx, 0, 0, 0, 1, FX_DEPTH24, out24), FX_INVALID_VALUE);
        CHECK_EQ(out24[0], 0);
        OK("X19", fx_copy_depth(&ctx, 0, 0, 2, 2, FX_DEPTH24, out24));
        fx_attach(&ctx, FX_DEPTH, NULL);
        EXPECT("X17", fx_copy_depth(&ctx, 0, 0, 2, 2, FX_DEPTH24, out24), FX_INVALID_OPERATION);
        fx_attach(&ctx, FX_DEPTH, &db);
    }
}

/* ---- accumulation ----------------------------------------------------------------------- */
static void test_accum(void)
{
    setup();
    EXPECT("Y1", fx_accum(&ctx, FX_ADD_SIGNED, FX_ONE), FX_INVALID_ENUM);
    EXPECT("Y1", fx_accum(&ctx, FX_RETURN + 1, FX_ONE), FX_INVALID_ENUM);
    fx_attach(&ctx, FX_ACCUM, NULL);
    EXPECT("Y2", fx_accum(&ctx, FX_LOAD, FX_ONE), FX_INVALID_OPERATION);
    fx_attach(&ctx, FX_ACCUM, &ab);
    fx_attach(&ctx, FX_COLOR_BACK, NULL);
    EXPECT("Y2", fx_accum(&ctx, FX_RETURN, FX_ONE), FX_INVALID_OPERATION);
}

/* ---- band mode --------------------------------------------------------------------------- */
static int bands;
static int abort_second(void *user, const fx_context *c, uint16_t first, uint16_t rows)
{
    (void)user; (void)c; (void)first; (void)rows;
    return ++bands == 2;
}

static void test_band(void)
{
    static uint64_t arena[1024];
    static const fx_window_vertex tri[3] = {
        {0, 0, 0, FX_ONE, {255, 0, 0, 255}, {{0}}, 0},
        {FX_FIXED(W), 0, 0, FX_ONE, {255, 0, 0, 255}, {{0}}, 0},
        {0, FX_FIXED(H), 0, FX_ONE, {255, 0, 0, 255}, {{0}}, 0}};
    fx_memory_plan plan, plan_before;
    setup();
    /* W2 .. W4: nothing starts */
    EXPECT("W3", fx_frame_begin(&ctx, NULL, sizeof arena, H, 4), FX_INVALID_VALUE);
    EXPECT("W3", fx_frame_begin(&ctx, arena, sizeof arena, H, 0), FX_INVALID_VALUE);
    EXPECT("W3", fx_frame_begin(&ctx, arena, sizeof arena, 0, 1), FX_INVALID_VALUE);
    EXPECT("W3", fx_frame_begin(&ctx, arena, sizeof arena, FX_MAX_SIZE + 1, 4), FX_INVALID_VALUE);
    EXPECT("W3", fx_frame_begin(&ctx, arena, sizeof arena, 4, 5), FX_INVALID_VALUE);
    EXPECT("W3", fx_frame_begin(&ctx, arena, sizeof arena, 2 * H, H + 1), FX_INVALID_VALUE);
    EXPECT("W4", fx_frame_begin(&ctx, arena, 63, H, 4), FX_INVALID_VALUE);
    EXPECT("W4", fx_frame_begin(&ctx, (uint8_t *)arena + 1, 70, H, 4), FX_INVALID_VALUE);
    ROW("W1");
    CHECK_EQ(fx_frame_begin(NULL, arena, sizeof arena, H, 4), FX_INVALID_VALUE);
    CHECK_EQ(fx_frame_end(NULL, NULL, NULL), FX_INVALID_VALUE);
    EXPECT("W6", fx_frame_end(&ctx, NULL, NULL), FX_INVALID_OPERATION);
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, H, 4), FX_NO_ERROR);
    EXPECT("W2", fx_frame_begin(&ctx, arena, sizeof arena, H, 4), FX_INVALID_OPERATION);
    CHECK_EQ(fx_frame_end(&ctx, NULL, NULL), FX_NO_ERROR);
    /* W5: a returned code is the one set */
    ROW("W5");
    CHECK_EQ(fx_frame_end(&ctx, NULL, NULL), FX_INVALID_OPERATION);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_OPERATION);
    /* W7: an overflowing arena draws nothing */
    ROW("W7");
    setup();
    snap();
    CHECK_EQ(fx_frame_begin(&ctx, arena, 80, H, 4), FX_NO_ERROR);
    fx_draw_window(&ctx, FX_TRIANGLES, tri, 3);
    CHECK_EQ(fx_get_error(&ctx), FX_OUT_OF_MEMORY);
    fx_clear(&ctx, FX_COLOR_BUFFER_BIT);                 /* not recorded, no new error */
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(fx_frame_end(&ctx, NULL, NULL), FX_OUT_OF_MEMORY);
    CHECK(memcmp(before_bytes[0], mem[0], mem_len[0]) == 0);
    CHECK_EQ(ctx.rec.mode, 0);
    /* W8: a callback stops the frame */
    ROW("W8");
    setup();
    bands = 0;
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, H, 4), FX_NO_ERROR);
    fx_draw_window(&ctx, FX_TRIANGLES, tri, 3);
    CHECK_EQ(fx_frame_end(&ctx, abort_second, NULL), FX_BAND_ABORTED);
    CHECK_EQ(bands, 2);
    CHECK_EQ(fx_get_error(&ctx), FX_BAND_ABORTED);
    CHECK(guards_ok());
    /* W9: fx_band_memory */
    ROW("W9");
    memset(&plan, 0x33, sizeof plan);
    plan_before = plan;
    CHECK_EQ(fx_band_memory(NULL, FX_RGB565, 32, 8, 16, 1, 0, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&plan, FX_DEPTH16, 32, 8, 16, 1, 0, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565, 0, 8, 16, 1, 0, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565, 32, FX_MAX_SIZE + 1, 16, 1, 0, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565, 32, 8, 8, 1, 0, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565, 32, 8, 16, 9, 0, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565, 32, 8, 16, 1, 2, 1, 1, 1, 1, 1), FX_INVALID_VALUE);
    CHECK(memcmp(&plan, &plan_before, sizeof plan) == 0);
    ROW("W10");
    CHECK_EQ(fx_band_memory(&plan, FX_RGB565, 32, 8, 16, 1, 0, 0xFFFFFFFFu, 0, 0, 0, 0), FX_INVALID_VALUE);
    CHECK(memcmp(&plan, &plan_before, sizeof plan) == 0);      /* the contract */
    /* W11: fx_accum recorded without an accumulation buffer */
    ROW("W11");
    setup();
    fx_attach(&ctx, FX_ACCUM, NULL);
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, H, 4), FX_NO_ERROR);
    /* finding D5, fixed: the error comes from fx_accum, which changes nothing (the frame
     * records nothing of it), and the frame ends without error */
    EXPECT("W11", fx_accum(&ctx, FX_LOAD, FX_ONE), FX_INVALID_OPERATION);
    CHECK_EQ(fx_frame_end(&ctx, NULL, NULL), FX_NO_ERROR);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    /* with the accumulation buffer but no colour buffer to read (the draw buffer FRONT
     * detached) it is the same */
    setup();
    fx_attach(&ctx, FX_COLOR_FRONT, NULL);
    CHECK_EQ(fx_frame_begin(&ctx, arena, sizeof arena, H, 4), FX_NO_ERROR);
    fx_draw_buffer(&ctx, FX_FRONT);
    EXPECT("W11", fx_accum(&ctx, FX_ACCUM_OP, FX_ONE), FX_INVALID_OPERATION);
    fx_draw_buffer(&ctx, FX_BACK);
    CHECK_EQ(fx_frame_end(&ctx, NULL, NULL), FX_NO_ERROR);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* ---- matrices ------------------------------------------------------------------------------ */
static void test_matrices(void)
{
    fx_fixed out[16];
    int k;
    setup();
    EXPECT("M1", fx_matrix_mode(&ctx, FX_TEXTURE_2D), FX_INVALID_ENUM);
    EXPECT("M2", fx_load_matrix(&ctx, NULL), FX_INVALID_VALUE);
    EXPECT("M2", fx_mult_matrix(&ctx, NULL), FX_INVALID_VALUE);
    for (k = 1; k < FX_MATRIX_STACK_DEPTH; k++) fx_push_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    EXPECT("M3", fx_push_matrix(&ctx), FX_STACK_OVERFLOW);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    for (k = 1; k < FX_SHORT_STACK_DEPTH; k++) fx_push_matrix(&ctx);
    EXPECT("M3", fx_push_matrix(&ctx), FX_STACK_OVERFLOW);
    fx_matrix_mode(&ctx, FX_TEXTURE);
    EXPECT("M4", fx_pop_matrix(&ctx), FX_STACK_UNDERFLOW);
    fx_matrix_mode(&ctx, FX_MODELVIEW);
    EXPECT("M5", fx_frustum(&ctx, FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, 2 * FX_ONE), FX_INVALID_VALUE);
    EXPECT("M5", fx_frustum(&ctx, -FX_ONE, FX_ONE, FX_ONE, FX_ONE, FX_ONE, 2 * FX_ONE), FX_INVALID_VALUE);
    EXPECT("M5", fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, FX_ONE), FX_INVALID_VALUE);
    EXPECT("M5", fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, 0, FX_ONE), FX_INVALID_VALUE);
    EXPECT("M5", fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, -FX_ONE), FX_INVALID_VALUE);
    EXPECT("M6", fx_ortho(&ctx, 0, 0, 0, FX_ONE, 0, FX_ONE), FX_INVALID_VALUE);
    EXPECT("M6", fx_ortho(&ctx, 0, FX_ONE, FX_ONE, FX_ONE, 0, FX_ONE), FX_INVALID_VALUE);
    EXPECT("M6", fx_ortho(&ctx, 0, FX_ONE, 0, FX_ONE, FX_ONE, FX_ONE), FX_INVALID_VALUE);
    OK("M6", fx_ortho(&ctx, INT32_MIN, INT32_MAX, INT32_MIN, INT32_MAX, INT32_MIN, INT32_MAX));
    EXPECT("M7", fx_rotate(&ctx, FX_FIXED(30), 0, 0, 0), FX_NO_ERROR);   /* zero axis: nothing */
    OK("M7", fx_translate(&ctx, INT32_MAX, INT32_MIN, INT32_MAX));      /* saturates */
    OK("M7", fx_scale(&ctx, INT32_MAX, INT32_MIN, 0));
    EXPECT("M8", fx_get_matrix(&ctx, FX_DEPTH, out), FX_INVALID_ENUM);
    EXPECT("M9", fx_get_matrix(&ctx, FX_MODELVIEW, NULL), FX_INVALID_VALUE);
    fx_load_identity(&ctx);
    EXPECT("M10", fx_clip_plane(&ctx, FX_CLIP_PLANE0 + FX_USER_CLIP_PLANES, identity), FX_INVALID_ENUM);
    EXPECT("M11", fx_clip_plane(&ctx, FX_CLIP_PLANE0, NULL), FX_INVALID_VALUE);
    fx_load_matrix(&ctx, identity);
    ctx.modelview.m[ctx.modelview.top][3] = 1;                       /* not affine */
    EXPECT("M12", fx_clip_plane(&ctx, FX_CLIP_PLANE1, identity), FX_INVALID_OPERATION);
}

/* ---- lighting ------------------------------------------------------------------------------ */
static void test_lighting(void)
{
    fx_fixed v[4] = {FX_ONE, FX_ONE, FX_ONE, FX_ONE}, big = FX_FIXED(129), neg = -1;
    fx_fixed cut = FX_FIXED(90) + 1, out[4] = {7, 7, 7, 7};
    setup();
    EXPECT("L1", fx_light(&ctx, (fx_enum)(FX_LIGHT7 + 1), FX_DIFFUSE, v), FX_INVALID_ENUM);
    EXPECT("L1", fx_light(&ctx, FX_LIGHT0, FX_EMISSION, v), FX_INVALID_ENUM);
    EXPECT("L2", fx_light(&ctx, FX_LIGHT0, FX_POSITION, NULL), FX_INVALID_VALUE);
    EXPECT("L2", fx_light(&ctx, FX_LIGHT1, FX_SPOT_EXPONENT, &big), FX_INVALID_VALUE);
    EXPECT("L2", fx_light(&ctx, FX_LIGHT1, FX_SPOT_CUTOFF, &cut), FX_INVALID_VALUE);
    EXPECT("L2", fx_light(&ctx, FX_LIGHT1, FX_LINEAR_ATTENUATION, &neg), FX_INVALID_VALUE);
    OK("L2", fx_light(&ctx, FX_LIGHT1, FX_SPOT_CUTOFF, &(fx_fixed){FX_FIXED(180)}));
    EXPECT("L3", fx_get_light(&ctx, FX_LIGHT0, FX_SHININESS, out), FX_INVALID_ENUM);
    EXPECT("L3", fx_get_light(&ctx, FX_LIGHT0, FX_DIFFUSE, NULL), FX_INVALID_VALUE);
    CHECK_EQ(out[0], 7);
    EXPECT("L4", fx_material(&ctx, FX_CCW, FX_DIFFUSE, v), FX_INVALID_ENUM);
    EXPECT("L4", fx_material(&ctx, FX_FRONT, FX_SPOT_CUTOFF, v), FX_INVALID_ENUM);
    EXPECT("L5", fx_material(&ctx, FX_BACK, FX_SHININESS, &big), FX_INVALID_VALUE);
    EXPECT("L5", fx_material(&ctx, FX_BACK, FX_AMBIENT, NULL), FX_INVALID_VALUE);
    EXPECT("L6", fx_get_material(&ctx, FX_FRONT_AND_BACK, FX_AMBIENT, out), FX_INVALID_ENUM);
    EXPECT("L6", fx_get_material(&ctx, FX_FRONT, FX_AMBIENT_AND_DIFFUSE, out), FX_INVALID_ENUM);
    EXPECT("L6", fx_get_material(&ctx, FX_FRONT, FX_AMBIENT, NULL), FX_INVALID_VALUE);
    EXPECT("L7", fx_light_model(&ctx, FX_AMBIENT, v), FX_INVALID_ENUM);
    EXPECT("L7", fx_light_model(&ctx, FX_LIGHT_MODEL_AMBIENT, NULL), FX_INVALID_VALUE);
    EXPECT("L8", fx_color_material(&ctx, FX_CW, FX_DIFFUSE), FX_INVALID_ENUM);
    EXPECT("L8", fx_color_material(&ctx, FX_FRONT, FX_SHININESS), FX_INVALID_ENUM);
    EXPECT("L9", fx_normal_array(&ctx, FX_UNSIGNED_SHORT, 0, 1, 0, v), FX_INVALID_ENUM);
    EXPECT("L9", fx_normal_array(&ctx, FX_BYTE, -1, 1, 0, v), FX_INVALID_VALUE);
    OK("L9", fx_normal_array(&ctx, FX_SHORT, 0, 1, FX_ONE, NULL));
}

/* ---- geometry ------------------------------------------------------------------------------ */
static void test_geometry(void)
{
    static const fx_fixed pos[4][2] = {{0, 0}, {FX_FIXED(4), 0}, {0, FX_FIXED(4)}, {FX_FIXED(4), FX_FIXED(4)}};
    static const uint8_t rgba[2][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}};
    static const uint8_t idx8[3] = {0, 1, 4};
    static uint16_t idx16[6] = {0, 1, 2, 1, 3, 2};
    static int32_t keys[2];
    fx_window_vertex wv[3];
    int k;
    setup();
    EXPECT("G1", fx_vertex_array(&ctx, 2, FX_UNSIGNED_BYTE, 0, 4, FX_ONE, pos), FX_INVALID_ENUM);
    EXPECT("G2", fx_vertex_array(&ctx, 1, FX_FIXED_TYPE, 0, 4, FX_ONE, pos), FX_INVALID_VALUE);
    EXPECT("G2", fx_vertex_array(&ctx, 5, FX_FIXED_TYPE, 0, 4, FX_ONE, pos), FX_INVALID_VALUE);
    EXPECT("G2", fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, -8, 4, FX_ONE, pos), FX_INVALID_VALUE);
    EXPECT("G3", fx_color_array(&ctx, 4, FX_SHORT, 0, 2, rgba), FX_INVALID_ENUM);
    EXPECT("G4", fx_color_array(&ctx, 3, FX_UNSIGNED_BYTE, 0, 2, rgba), FX_INVALID_VALUE);
    EXPECT("G4", fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, -1, 2, rgba), FX_INVALID_VALUE);
    EXPECT("G6", fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3), FX_INVALID_VALUE);   /* no array */
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, FX_ONE, pos);
    EXPECT("G5", fx_draw_arrays(&ctx, FX_LINEAR, 0, 3), FX_INVALID_ENUM);
    EXPECT("G5", fx_draw_arrays(&ctx, (fx_enum)(FX_LINE_LOOP + 1), 0, 3), FX_INVALID_ENUM);
    EXPECT("G6", fx_draw_arrays(&ctx, FX_TRIANGLES, 2, 3), FX_INVALID_VALUE);
    EXPECT("G6", fx_draw_arrays(&ctx, FX_TRIANGLES, 0xFFFFFFFFu, 2), FX_INVALID_VALUE);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 2, rgba);           /* limit: 2 elements */
    EXPECT("G6", fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3), FX_INVALID_VALUE);
    EXPECT("G9", fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_UNSIGNED_BYTE, idx8), FX_INVALID_VALUE);
    fx_color_array(&ctx, 4, FX_UNSIGNED_BYTE, 0, 0, NULL);
    EXPECT("G8", fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_FIXED_TYPE, idx8), FX_INVALID_ENUM);
    EXPECT("G8", fx_draw_elements(&ctx, FX_POLYGON_OFFSET_FILL, 3, FX_UNSIGNED_BYTE, idx8), FX_INVALID_ENUM);
    EXPECT("G9", fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_UNSIGNED_BYTE, NULL), FX_INVALID_VALUE);
    EXPECT("G9", fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_UNSIGNED_BYTE, idx8), FX_INVALID_VALUE);
    fx_texcoord_array(&ctx, 1, 2, FX_FIXED_TYPE, 0, 1, 0, pos);      /* limit: 1 element */
    EXPECT("G9", fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_UNSIGNED_SHORT, idx16), FX_INVALID_VALUE);
    fx_texcoord_array(&ctx, 1, 2, FX_FIXED_TYPE, 0, 0, 0, NULL);
    memset(wv, 0, sizeof wv);
    for (k = 0; k < 3; k++) wv[k].w = FX_ONE;
    wv[1].x = FX_FIXED(4);
    wv[2].y = FX_FIXED(4);
    EXPECT("G11", fx_draw_window(&ctx, (fx_enum)(FX_TRIANGLE_FAN + 1), wv, 3), FX_INVALID_ENUM);
    EXPECT("G12", fx_draw_window(&ctx, FX_TRIANGLES, NULL, 3), FX_INVALID_VALUE);
    wv[2].x = FX_FIXED(FX_MAX_WINDOW_COORD) + 1;
    EXPECT("G12", fx_draw_window(&ctx, FX_TRIANGLES, wv, 3), FX_INVALID_VALUE);
    wv[2].x = 0;
    wv[1].z = FX_ONE + 1;
    EXPECT("G12", fx_draw_window(&ctx, FX_TRIANGLES, wv, 3), FX_INVALID_VALUE);
    wv[1].z = -1;
    EXPECT("G12", fx_draw_window(&ctx, FX_TRIANGLE_FAN, wv, 3), FX_INVALID_VALUE);
    wv[1].z = 0;
    wv[0].w = 0;
    EXPECT("G12", fx_draw_window(&ctx, FX_TRIANGLE_STRIP, wv, 3), FX_INVALID_VALUE);
    wv[0].w = FX_ONE;
    /* G7, G10, G13: no colour buffer to draw into */
    fx_draw_buffer(&ctx, FX_FRONT);
    fx_attach(&ctx, FX_COLOR_FRONT, NULL);
    EXPECT("G7", fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3), FX_INVALID_OPERATION);
    EXPECT("G10", fx_draw_elements(&ctx, FX_TRIANGLES, 3, FX_UNSIGNED_SHORT, idx16), FX_INVALID_OPERATION);
    EXPECT("G13", fx_draw_window(&ctx, FX_TRIANGLES, wv, 3), FX_INVALID_OPERATION);
    fx_draw_buffer(&ctx, FX_BACK);
    /* G14: fx_depth_sort */
    EXPECT("G14", fx_depth_sort(&ctx, NULL, 2, keys), FX_INVALID_VALUE);
    EXPECT("G14", fx_depth_sort(&ctx, idx16, 2, NULL), FX_INVALID_VALUE);
    EXPECT("G14", fx_depth_sort(&ctx, idx16, 0x55555556u, keys), FX_INVALID_VALUE);
    idx16[5] = 4;
    EXPECT("G14", fx_depth_sort(&ctx, idx16, 2, keys), FX_INVALID_VALUE);
    idx16[5] = 2;
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 0, 0, NULL);
    EXPECT("G14", fx_depth_sort(&ctx, idx16, 2, keys), FX_INVALID_VALUE);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, FX_ONE, pos);
    /* G15: a viewport without area draws nothing, without an error */
    fx_viewport(&ctx, 0, 0, 0, H);
    EXPECT("G15", fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3), FX_NO_ERROR);
    fx_viewport(&ctx, 0, 0, W, H);
    /* huge, degenerate and clipped geometry is not an error */
    ROW("G16");
    {
        static const fx_fixed huge[3][4] = {{INT32_MIN, INT32_MIN, 0, FX_ONE},
                                            {INT32_MAX, INT32_MIN, 0, 1},
                                            {0, INT32_MAX, INT32_MAX, INT32_MIN}};
        fx_vertex_array(&ctx, 4, FX_FIXED_TYPE, 0, 3, FX_ONE, huge);
        fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
        fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 2);            /* too few: nothing */
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        CHECK(guards_ok());
    }
}

/* ---- extreme values that are not errors must not be undefined behaviour ----------------- */
static void test_extremes(void)
{
    ROW("G17");
    {
        /* tests/fuzz/reproducers/plane_transform_overflow.c: int64 sums of four products */
        static const fx_fixed big[4] = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX};
        static const fx_fixed verts[3][4] = {{INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX},
                                             {INT32_MAX, 0, INT32_MAX, INT32_MAX},
                                             {0, INT32_MAX, INT32_MAX, INT32_MAX}};
        setup();
        fx_vertex_array(&ctx, 4, FX_FIXED_TYPE, 0, 3, FX_ONE, verts);
        fx_clip_plane(&ctx, FX_CLIP_PLANE0, big);
        fx_enable(&ctx, FX_CLIP_PLANE0);
        fx_texgen_plane(&ctx, FX_TEXTURE_GEN_S, FX_OBJECT_LINEAR, big);
        fx_enable(&ctx, FX_TEXTURE_GEN_S);
        fx_draw_arrays(&ctx, FX_TRIANGLES, 0, 3);
        fx_translate(&ctx, INT32_MAX, INT32_MAX, INT32_MAX);
        fx_clip_plane(&ctx, FX_CLIP_PLANE1, big);
        fx_texgen_plane(&ctx, FX_TEXTURE_GEN_T, FX_EYE_LINEAR, big);
        CHECK(guards_ok());
    }
    {
        /* D9: the polygon-offset slope of a steep sliver times an extreme factor */
        fx_window_vertex v[3];
        memset(v, 0, sizeof v);
        v[0].y = -FX_FIXED(8000); v[0].w = FX_ONE;
        v[1].x = FX_ONE / 256; v[1].y = -FX_FIXED(8000); v[1].z = FX_ONE; v[1].w = FX_ONE;
        v[2].y = FX_FIXED(8000); v[2].w = FX_ONE;
        setup();
        fx_polygon_offset(&ctx, INT32_MAX, 0);
        fx_enable(&ctx, FX_POLYGON_OFFSET_FILL);
        fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
        /* D11: a fog coordinate INT32_MIN */
        memset(v, 0, sizeof v);
        v[0].w = v[1].w = v[2].w = FX_ONE;
        v[0].fog = v[1].fog = v[2].fog = INT32_MIN;
        v[1].x = FX_FIXED(W);
        v[2].y = FX_FIXED(H);
        fx_disable(&ctx, FX_POLYGON_OFFSET_FILL);
        fx_enable(&ctx, FX_FOG);
        fx_draw_window(&ctx, FX_TRIANGLES, v, 3);
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        CHECK(guards_ok());
    }
}

/* ---- the rows of docs/errors.md ---------------------------------------------------------- */
static void check_rows_named(void)
{
    FILE *f = fopen("docs/errors.md", "r");
    char line[1024];
    int missing = 0, rows = 0;
    if (f == NULL) {
        printf("test_contract: docs/errors.md not found (run from the repository root): rows not cross-checked\n");
        return;
    }
    while (fgets(line, sizeof line, f)) {
        char id[16];
        int k, n = 0, found = 0;
        /* table rows start "| ID |" with ID a capital letter and a number */
        if (line[0] != '|' || line[1] != ' ' || line[2] < 'A' || line[2] > 'Z') continue;
        while (n < 15 && line[2 + n] != ' ' && line[2 + n] != '|' && line[2 + n]) {
            id[n] = line[2 + n];
            n++;
        }
        id[n] = 0;
        if (n < 2 || id[1] < '0' || id[1] > '9') continue;
        rows++;
        for (k = 0; k < nrows; k++)
            if (strcmp(rows_named[k], id) == 0) found = 1;
        if (!found) {
            printf("test_contract: row %s of docs/errors.md has no test\n", id);
            missing++;
        }
    }
    fclose(f);
    CHECK_EQ(missing, 0);
    CHECK(rows >= nrows);
    printf("test_contract: %d rows in docs/errors.md, %d named by tests\n", rows, nrows);
}

int main(void)
{
    test_general();
    test_buffers();
    test_textures();
    test_attach();
    test_state();
    test_fragment();
    test_texturing();
    test_accum();
    test_band();
    test_matrices();
    test_lighting();
    test_geometry();
    test_extremes();
    check_rows_named();
    return CHECK_END(__FILE__);
}
