/* Matrix precision (issue 16): ortho, frustum, translate, rotate and scale with the
 * parameters real code uses (panel sizes, offsets, angles in degrees, near 0.1..10,
 * far up to 1000) give window x and y within 2^-12 pixel of a double-precision model,
 * over the viewport.  The model gets exactly fixel's inputs (every parameter and object
 * coordinate as the S15.16 value fixel receives) and computes GL's formulas in double;
 * fixel's side is the draw path's own seams: projection * modelview in the stacks'
 * precise format, the vertex transform and the window mapping (vertex.c load_vertex).
 * Every vertex lies inside the viewport and between the near and far planes.  The
 * worst error is printed per kind of set-up; the test fails above 2^-12 pixel.
 * Then the draw path end to end: a jittered mesh through a frustum, reaching behind the
 * eye and past the guard band (cut vertices from the precise clip positions), covers
 * every pixel exactly once. */
#include <math.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "fx_xform.h"
#include "../check.h"

#define PI 3.14159265358979323846
#define LIMIT (1.0 / 4096)

static uint32_t rng = 0x16u;
static double urand(void)   /* [0, 1) */
{
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / 16777216.0;
}
static double uniform(double lo, double hi) { return lo + (hi - lo) * urand(); }

static fx_fixed fx(double v) { return (fx_fixed)floor(v * 65536.0 + 0.5); }
static double dbl(fx_fixed v) { return (double)v / 65536.0; }

/* column-major 4x4 in double */
static void mul(const double a[16], const double b[16], double out[16])
{
    double t[16];
    int r, c, k;
    for (c = 0; c < 4; c++)
        for (r = 0; r < 4; r++) {
            double s = 0;
            for (k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
            t[c * 4 + r] = s;
        }
    memcpy(out, t, sizeof t);
}

static void ident(double m[16])
{
    int k;
    for (k = 0; k < 16; k++) m[k] = k % 5 == 0 ? 1 : 0;
}

/* Gauss-Jordan inverse with partial pivoting (the test's matrices are regular). */
static void invert(const double m[16], double inv[16])
{
    double a[4][8];
    int r, c, k;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++) {
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = r == c;
        }
    for (c = 0; c < 4; c++) {
        int p = c;
        for (r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c])) p = r;
        for (k = 0; k < 8; k++) {
            double t = a[c][k];
            a[c][k] = a[p][k];
            a[p][k] = t;
        }
        for (k = 7; k >= c; k--) a[c][k] /= a[c][c];
        for (r = 0; r < 4; r++)
            if (r != c)
                for (k = 7; k >= c; k--) a[r][k] -= a[r][c] * a[c][k];
    }
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++) inv[c * 4 + r] = a[r][c + 4];
}

/* One set-up: the calls made on both sides. */
typedef struct setup {
    fx_context ctx;
    double proj[16], mv[16];
    int vx, vy, vw, vh;
    double near_val, far_val;   /* eye distances vertices are drawn at */
    int perspective;
} setup;

static void s_ortho(setup *s, double l, double r, double b, double t, double n, double f)
{
    fx_fixed L = fx(l), R = fx(r), B = fx(b), T = fx(t), N = fx(n), F = fx(f);
    double m[16];
    l = dbl(L); r = dbl(R); b = dbl(B); t = dbl(T); n = dbl(N); f = dbl(F);
    ident(m);
    m[0] = 2 / (r - l);
    m[5] = 2 / (t - b);
    m[10] = -2 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
    fx_matrix_mode(&s->ctx, FX_PROJECTION);
    fx_ortho(&s->ctx, L, R, B, T, N, F);
    mul(s->proj, m, s->proj);
}

static void s_frustum(setup *s, double l, double r, double b, double t, double n, double f)
{
    fx_fixed L = fx(l), R = fx(r), B = fx(b), T = fx(t), N = fx(n), F = fx(f);
    double m[16];
    l = dbl(L); r = dbl(R); b = dbl(B); t = dbl(T); n = dbl(N); f = dbl(F);
    memset(m, 0, sizeof m);
    m[0] = 2 * n / (r - l);
    m[5] = 2 * n / (t - b);
    m[8] = (r + l) / (r - l);
    m[9] = (t + b) / (t - b);
    m[10] = -(f + n) / (f - n);
    m[11] = -1;
    m[14] = -2 * f * n / (f - n);
    fx_matrix_mode(&s->ctx, FX_PROJECTION);
    fx_frustum(&s->ctx, L, R, B, T, N, F);
    mul(s->proj, m, s->proj);
}

static void s_translate(setup *s, double x, double y, double z)
{
    fx_fixed X = fx(x), Y = fx(y), Z = fx(z);
    double m[16];
    ident(m);
    m[12] = dbl(X);
    m[13] = dbl(Y);
    m[14] = dbl(Z);
    fx_matrix_mode(&s->ctx, FX_MODELVIEW);
    fx_translate(&s->ctx, X, Y, Z);
    mul(s->mv, m, s->mv);
}

static void s_scale(setup *s, double x, double y, double z)
{
    fx_fixed X = fx(x), Y = fx(y), Z = fx(z);
    double m[16];
    ident(m);
    m[0] = dbl(X);
    m[5] = dbl(Y);
    m[10] = dbl(Z);
    fx_matrix_mode(&s->ctx, FX_MODELVIEW);
    fx_scale(&s->ctx, X, Y, Z);
    mul(s->mv, m, s->mv);
}

static void s_rotate(setup *s, double deg, double x, double y, double z)
{
    fx_fixed D = fx(deg), X = fx(x), Y = fx(y), Z = fx(z);
    double a = dbl(D) * PI / 180, c = cos(a), sn = sin(a), len, m[16];
    x = dbl(X); y = dbl(Y); z = dbl(Z);
    len = sqrt(x * x + y * y + z * z);
    x /= len; y /= len; z /= len;
    ident(m);
    m[0] = x * x * (1 - c) + c;      m[4] = x * y * (1 - c) - z * sn; m[8] = x * z * (1 - c) + y * sn;
    m[1] = y * x * (1 - c) + z * sn; m[5] = y * y * (1 - c) + c;      m[9] = y * z * (1 - c) - x * sn;
    m[2] = x * z * (1 - c) - y * sn; m[6] = y * z * (1 - c) + x * sn; m[10] = z * z * (1 - c) + c;
    fx_matrix_mode(&s->ctx, FX_MODELVIEW);
    fx_rotate(&s->ctx, D, X, Y, Z);
    mul(s->mv, m, s->mv);
}

static void s_init(setup *s, int w, int h)
{
    fx_init(&s->ctx);
    ident(s->proj);
    ident(s->mv);
    s->vx = (urand() < 0.5) ? 0 : (int)uniform(-40, 40);
    s->vy = (urand() < 0.5) ? 0 : (int)uniform(-40, 40);
    s->vw = w;
    s->vh = h;
    fx_viewport(&s->ctx, s->vx, s->vy, w, h);
}

static const int panels[][2] = { { 320, 240 }, { 240, 240 }, { 135, 240 }, { 480, 320 },
                                 { 160, 128 }, { 800, 480 }, { 240, 135 }, { 128, 160 },
                                 { 240, 320 }, { 480, 272 }, { 176, 220 }, { 1024, 600 } };
#define PANELS ((int)(sizeof panels / sizeof panels[0]))

/* Kinds of set-up. */
enum { UI_ORTHO, UI_ROTATED, ORTHO_3D, FRUSTUM_NEAR, FRUSTUM_WIDE, KINDS };
static const char *const kind_name[KINDS] = {
    "2D ortho 0 W 0 H, pixel translates", "2D ortho, rotated and scaled UI",
    "3D ortho, rotated model", "frustum near 0.1..1, far to 1000",
    "frustum near 1..10, far to 1000, offset window"
};

static void make_setup(setup *s, int kind)
{
    const int *p = panels[(int)(urand() * PANELS)];
    int w = p[0], h = p[1];
    double aspect = (double)w / h;
    s_init(s, w, h);
    s->perspective = 0;
    s->near_val = 0;
    s->far_val = 0;
    switch (kind) {
    case UI_ORTHO:
        s_ortho(s, 0, w, 0, h, -1, 1);
        s_translate(s, floor(uniform(-w, w)), floor(uniform(-h, h)), 0);
        break;
    case UI_ROTATED:
        if (urand() < 0.5) s_ortho(s, 0, w, 0, h, -1, 1);
        else s_ortho(s, 0, w, h, 0, -1, 1);        /* y down */
        s_translate(s, uniform(0, w), uniform(0, h), 0);
        s_rotate(s, uniform(-360, 360), 0, 0, 1);
        s_scale(s, uniform(0.25, 4), uniform(0.25, 4), 1);
        s_translate(s, uniform(-50, 50), uniform(-50, 50), 0);
        break;
    case ORTHO_3D: {
        double e = uniform(1, 50);
        s_ortho(s, -e * aspect, e * aspect, -e, e, uniform(-10, 1), uniform(20, 200));
        s_translate(s, uniform(-5, 5), uniform(-5, 5), -uniform(10, 20));
        s_rotate(s, uniform(-180, 180), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        s_scale(s, uniform(0.5, 2), uniform(0.5, 2), uniform(0.5, 2));
        break;
    }
    default: {
        double n = kind == FRUSTUM_NEAR ? uniform(0.1, 1) : uniform(1, 10);
        double f = n * exp(uniform(log(20), log(1000 / n)));
        double fov = uniform(30, 120) * PI / 180, t = n * tan(fov / 2);
        double ox = kind == FRUSTUM_WIDE ? uniform(-0.3, 0.3) * t : 0;
        if (f > 1000) f = 1000;
        s_frustum(s, -t * aspect + ox, t * aspect + ox, -t, t, n, f);
        s->perspective = 1;
        s->near_val = n;
        s->far_val = f;
        s_rotate(s, uniform(-30, 30), 1, 0, 0);
        s_translate(s, uniform(-20, 20), uniform(-5, 5), uniform(-20, 20));
        s_rotate(s, uniform(-180, 180), 0, 1, 0);
        s_scale(s, uniform(0.5, 2), uniform(0.5, 2), uniform(0.5, 2));
        break;
    }
    }
}

/* A vertex inside the viewport (and, under perspective, at an eye distance between near
 * and far): a window point is picked and taken back to object space, then rounded to
 * S15.16; the model's window position is that of the rounded point. */
static int pick_vertex(const setup *s, const double mvp[16], const double inv[16],
                       fx_fixed obj[4])
{
    double wx = uniform(0, s->vw), wy = uniform(0, s->vh);
    double nx = 2 * wx / s->vw - 1, ny = 2 * wy / s->vh - 1;
    double w = 1, clip[4], o[4];
    int r, k;
    (void)mvp;
    if (s->perspective) w = s->near_val * exp(uniform(0, log(s->far_val / s->near_val)));
    /* clip z: anywhere inside for ortho; under perspective the z that eye depth -w has,
     * which only the frustum's z row gives: solve with the inverse for both */
    clip[0] = nx * w;
    clip[1] = ny * w;
    clip[3] = w;
    if (s->perspective) {
        /* z_clip = p10 z_eye + p14, w = -z_eye */
        clip[2] = s->proj[10] * -w + s->proj[14];
    } else {
        clip[2] = uniform(-0.95, 0.95);
    }
    for (r = 0; r < 4; r++) {
        o[r] = 0;
        for (k = 0; k < 4; k++) o[r] += inv[k * 4 + r] * clip[k];
    }
    for (r = 0; r < 4; r++) o[r] /= o[3];
    for (r = 0; r < 3; r++) {
        if (fabs(o[r]) > 30000) return 0;
        obj[r] = fx(o[r]);
    }
    obj[3] = FX_ONE;
    return 1;
}

/* A tilted wall z = -2 + x / 2 seen through a 90-degree frustum covers the whole view;
 * its grid reaches behind the eye (x > 4) and past the guard band, interior vertices
 * jittered.  Drawn with additive blending: every pixel must be hit exactly once. */
#define GRID 14
static uint8_t mesh_pixels[320 * 240 * 4];
static void test_mesh_once(void)
{
    static fx_context ctx;
    static fx_fixed pos[GRID * GRID][3];
    static uint16_t idx[(GRID - 1) * (GRID - 1) * 6];
    fx_buffer color;
    int i, j, n = 0, wrong = 0, k, round_;
    for (round_ = 0; round_ < 8; round_++) {
        fx_init(&ctx);
        fx_buffer_init(&color, FX_RGBA8888, 320, 240, mesh_pixels, sizeof mesh_pixels);
        fx_attach(&ctx, FX_COLOR_BACK, &color);
        fx_viewport(&ctx, 0, 0, 320, 240);
        fx_matrix_mode(&ctx, FX_PROJECTION);
        fx_frustum(&ctx, -FX_ONE / 4, FX_ONE / 4, -3 * FX_ONE / 16, 3 * FX_ONE / 16, FX_ONE / 4,
                   FX_FIXED(100));
        fx_matrix_mode(&ctx, FX_MODELVIEW);
        fx_rotate(&ctx, fx(uniform(-3, 3)), 0, 0, FX_ONE);
        fx_enable(&ctx, FX_BLEND);
        fx_blend_func(&ctx, FX_FACTOR_ONE, FX_FACTOR_ONE);
        fx_color(&ctx, FX_ONE / 255, FX_ONE / 255, FX_ONE / 255, FX_ONE);
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
        for (j = 0; j < GRID; j++)
            for (i = 0; i < GRID; i++) {
                double x = -40 + 80.0 * i / (GRID - 1), y = -30 + 60.0 * j / (GRID - 1);
                if (i > 0 && i < GRID - 1 && j > 0 && j < GRID - 1) {
                    x += uniform(-2, 2);
                    y += uniform(-2, 2);
                }
                pos[j * GRID + i][0] = fx(x);
                pos[j * GRID + i][1] = fx(y);
                pos[j * GRID + i][2] = fx(-2 + x / 2 + uniform(-0.25, 0.25));
            }
        n = 0;
        for (j = 0; j + 1 < GRID; j++)
            for (i = 0; i + 1 < GRID; i++) {
                uint16_t a = (uint16_t)(j * GRID + i), b = (uint16_t)(a + 1);
                uint16_t c = (uint16_t)(a + GRID), d = (uint16_t)(c + 1);
                idx[n++] = a; idx[n++] = b; idx[n++] = d;
                idx[n++] = a; idx[n++] = d; idx[n++] = c;
            }
        fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, GRID * GRID, 0, pos);
        fx_draw_elements(&ctx, FX_TRIANGLES, (uint32_t)n, FX_UNSIGNED_SHORT, idx);
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        for (k = 0; k < 320 * 240; k++)
            if (mesh_pixels[4 * k] != 1) wrong++;
    }
    printf("mesh through the near plane and the guard band: %d of %d pixels not hit once\n",
           wrong, 8 * 320 * 240);
    CHECK_EQ(wrong, 0);
}

int main(void)
{
    static setup s;
    double worst[KINDS] = { 0 }, worst_all = 0;
    long vertices[KINDS] = { 0 };
    int kind, iter;
    for (kind = 0; kind < KINDS; kind++) {
        for (iter = 0; iter < 1500; iter++) {
            double mvp[16], inv[16];
            fx_fixed pmat[16];
            int8_t psh[4];
            fx_viewmap map;
            const fx_matrix_stack *mv;
            const fx_matrix_stack_short *pr;
            int v;
            make_setup(&s, kind);
            CHECK_EQ(fx_get_error(&s.ctx), FX_NO_ERROR);
            mul(s.proj, s.mv, mvp);
            invert(mvp, inv);
            /* fixel's draw path (vertex.c begin_draw, load_vertex) */
            mv = &s.ctx.modelview;
            pr = &s.ctx.projection;
            fx_pmat_mul(pr->m[pr->top], pr->shift[pr->top], mv->m[mv->top],
                        mv->shift[mv->top], pmat, psh);
            fx_viewmap_init(&map, &s.ctx.state);
            for (v = 0; v < 20; v++) {
                fx_fixed obj[4], clip16[4];
                int64_t clip[4];
                int32_t win[3];
                double o[4], c[4], ex, ey, err;
                int r, k, frac;
                if (!pick_vertex(&s, mvp, inv, obj)) continue;
                for (r = 0; r < 4; r++) o[r] = dbl(obj[r]);
                for (r = 0; r < 4; r++) {
                    c[r] = 0;
                    for (k = 0; k < 4; k++) c[r] += mvp[k * 4 + r] * o[k];
                }
                ex = s.vx + (c[0] / c[3] + 1) * s.vw / 2;
                ey = s.vy + (c[1] / c[3] + 1) * s.vh / 2;
                /* vertex.c: the clip position with FX_W_FRAC fraction bits, which the
                 * clipper maps (clip.c map_vertex) */
                frac = fx_pmat_apply(pmat, psh, obj, clip16, clip);
                for (r = 0; r < 4; r++)
                    clip[r] = frac >= FX_W_FRAC ? clip[r] >> (frac - FX_W_FRAC)
                                                : clip[r] * ((int64_t)1 << (FX_W_FRAC - frac));
                fx_window_xyz(&map, clip, win);
                err = fabs((double)win[0] / (1 << FX_VTX_FRAC) - ex);
                if (fabs((double)win[1] / (1 << FX_VTX_FRAC) - ey) > err)
                    err = fabs((double)win[1] / (1 << FX_VTX_FRAC) - ey);
                if (err > worst[kind]) worst[kind] = err;
                vertices[kind]++;
            }
        }
        printf("%-48s %6ld vertices, worst %.3g px (2^%.1f)\n", kind_name[kind],
               vertices[kind], worst[kind], log2(worst[kind] > 0 ? worst[kind] : 1e-30));
        if (worst[kind] > worst_all) worst_all = worst[kind];
        CHECK(vertices[kind] > 20000);
    }
    printf("worst window error %.3g px, limit 2^-12 = %.3g px\n", worst_all, LIMIT);
    CHECK(worst_all <= LIMIT);
    test_mesh_once();
    return CHECK_END(__FILE__);
}
