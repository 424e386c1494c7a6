/* Matrices: products against exact references, rotation and the sine table against a
 * double-precision reference, frustum/ortho against GL's formulas, stacks and errors.
 * The unit tests link without libm, so the reference sine and square root are series and
 * Newton steps in double, far more accurate than the 2^-16 under test. */
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "../check.h"

#define PI 3.14159265358979323846

static double ref_sin(double x)
{
    double term, sum;
    int k;
    while (x > PI) x -= 2 * PI;
    while (x < -PI) x += 2 * PI;
    term = x;
    sum = x;
    for (k = 1; k < 30; k++) {
        term *= -x * x / ((2.0 * k) * (2.0 * k + 1));
        sum += term;
    }
    return sum;
}

static double ref_cos(double x) { return ref_sin(x + PI / 2); }

static double ref_sqrt(double v)
{
    double r = v > 1 ? v : 1;
    int k;
    if (v <= 0) return 0;
    for (k = 0; k < 200; k++) r = 0.5 * (r + v / r);
    return r;
}

static double fabs_(double v) { return v < 0 ? -v : v; }

static double to_d(fx_fixed v) { return (double)v / 65536.0; }

static const fx_fixed ident[16] = { FX_ONE, 0, 0, 0, 0, FX_ONE, 0, 0,
                                    0, 0, FX_ONE, 0, 0, 0, 0, FX_ONE };

static void get(fx_context *ctx, fx_enum mode, fx_fixed out[16])
{
    fx_get_matrix(ctx, mode, out);
}

static int same(const fx_fixed a[16], const fx_fixed b[16])
{
    return memcmp(a, b, 16 * sizeof a[0]) == 0;
}

static uint32_t rng_state = 12345u;
static int32_t rnd(int32_t lo, int32_t hi)
{
    rng_state = rng_state * 1103515245u + 12345u;
    return lo + (int32_t)((rng_state >> 8) % (uint32_t)(hi - lo + 1));
}

static void test_init_identity(void)
{
    fx_context ctx;
    fx_fixed m[16];
    fx_init(&ctx);
    get(&ctx, FX_MODELVIEW, m);
    CHECK(same(m, ident));
    get(&ctx, FX_PROJECTION, m);
    CHECK(same(m, ident));
    get(&ctx, FX_TEXTURE, m);
    CHECK(same(m, ident));
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* C = C * M, exactly rounded (values within +-64, so no element saturates). */
static void test_mult_exact(void)
{
    fx_context ctx;
    fx_fixed a[16], b[16], got[16];
    int iter, r, c, k, bad = 0;
    fx_init(&ctx);
    for (iter = 0; iter < 2000; iter++) {
        for (k = 0; k < 16; k++) {
            a[k] = rnd(-(1 << 22), 1 << 22);
            b[k] = rnd(-(1 << 22), 1 << 22);
        }
        fx_load_matrix(&ctx, a);
        fx_mult_matrix(&ctx, b);
        get(&ctx, FX_MODELVIEW, got);
        for (c = 0; c < 4; c++) {
            for (r = 0; r < 4; r++) {
                long long sum = 0, want;
                for (k = 0; k < 4; k++) sum += (long long)a[k * 4 + r] * b[c * 4 + k];
                /* round half up: floor((sum + 2^15) / 2^16) */
                want = (sum + 32768) >= 0 ? (sum + 32768) / 65536
                                          : -((-(sum + 32768) + 65535) / 65536);
                if (got[c * 4 + r] != want) bad++;
            }
        }
    }
    CHECK_EQ(bad, 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* Four products of 2^62 each must neither overflow nor wrap: they saturate. */
static void test_mult_saturates(void)
{
    fx_context ctx;
    fx_fixed a[16], m[16];
    int k;
    fx_init(&ctx);
    for (k = 0; k < 16; k++) a[k] = INT32_MIN;
    fx_load_matrix(&ctx, a);
    fx_mult_matrix(&ctx, a);
    get(&ctx, FX_MODELVIEW, m);
    for (k = 0; k < 16; k++) CHECK_EQ(m[k], INT32_MAX);
    for (k = 0; k < 16; k++) a[k] = (k & 1) ? INT32_MIN : INT32_MAX;
    fx_load_matrix(&ctx, a);
    fx_mult_matrix(&ctx, ident);
    get(&ctx, FX_MODELVIEW, m);
    CHECK(same(m, a));   /* identity is exact even at the extremes */
}

static void test_transform(void)
{
    fx_fixed m[16], v[4] = { FX_ONE, 2 * FX_ONE, 3 * FX_ONE, FX_ONE }, out[4];
    memcpy(m, ident, sizeof m);
    m[12] = 10 * FX_ONE;   /* translate x by 10 */
    m[5] = FX_ONE / 2;     /* scale y by 0.5 */
    fx_mat_transform(m, v, out);
    CHECK_EQ(out[0], 11 * FX_ONE);
    CHECK_EQ(out[1], FX_ONE);
    CHECK_EQ(out[2], 3 * FX_ONE);
    CHECK_EQ(out[3], FX_ONE);
}

/* Translate and scale give exactly what multiplying by their matrices gives. */
static void test_translate_scale_match_mult(void)
{
    fx_context ctx;
    fx_fixed base[16], t[16], s[16], want[16], got[16];
    int iter, k;
    fx_init(&ctx);
    for (iter = 0; iter < 500; iter++) {
        fx_fixed x = rnd(-(1 << 22), 1 << 22), y = rnd(-(1 << 22), 1 << 22);
        fx_fixed z = rnd(-(1 << 22), 1 << 22);
        for (k = 0; k < 16; k++) base[k] = rnd(-(1 << 20), 1 << 20);
        memcpy(t, ident, sizeof t);
        t[12] = x;
        t[13] = y;
        t[14] = z;
        memcpy(s, ident, sizeof s);
        s[0] = x;
        s[5] = y;
        s[10] = z;
        fx_load_matrix(&ctx, base);
        fx_mult_matrix(&ctx, t);
        get(&ctx, FX_MODELVIEW, want);
        fx_load_matrix(&ctx, base);
        fx_translate(&ctx, x, y, z);
        get(&ctx, FX_MODELVIEW, got);
        if (!same(got, want)) break;
        fx_load_matrix(&ctx, base);
        fx_mult_matrix(&ctx, s);
        get(&ctx, FX_MODELVIEW, want);
        fx_load_matrix(&ctx, base);
        fx_scale(&ctx, x, y, z);
        get(&ctx, FX_MODELVIEW, got);
        if (!same(got, want)) break;
    }
    CHECK_EQ(iter, 500);
}

/* cos and sin come out of a rotation about +z as m[0] and m[1]: both within 2^-16 of
 * the true values over many turns, both signs, and exact at multiples of 90 degrees. */
static void test_sine_table(void)
{
    fx_context ctx;
    fx_fixed m[16];
    double worst = 0;
    int32_t deg;
    fx_init(&ctx);
    for (deg = -800 * 65536; deg <= 800 * 65536; deg += 1237) {
        double rad = to_d(deg) * PI / 180.0, e1, e2;
        fx_load_identity(&ctx);
        fx_rotate(&ctx, deg, 0, 0, FX_ONE);
        get(&ctx, FX_MODELVIEW, m);
        e1 = fabs_(to_d(m[0]) - ref_cos(rad));
        e2 = fabs_(to_d(m[1]) - ref_sin(rad));
        if (e1 > worst) worst = e1;
        if (e2 > worst) worst = e2;
    }
    printf("sine/cosine worst error %.3g (2^-16 = %.3g)\n", worst, 1.0 / 65536);
    CHECK(worst <= 1.0 / 65536);
    for (deg = -720; deg <= 720; deg += 90) {
        int q = ((deg / 90) % 4 + 4) % 4;
        fx_load_identity(&ctx);
        fx_rotate(&ctx, FX_FIXED(deg), 0, 0, 3 * FX_ONE);
        get(&ctx, FX_MODELVIEW, m);
        CHECK_EQ(m[0], q == 0 ? FX_ONE : (q == 2 ? -FX_ONE : 0));
        CHECK_EQ(m[1], q == 1 ? FX_ONE : (q == 3 ? -FX_ONE : 0));
        CHECK_EQ(m[4], -m[1]);
        CHECK_EQ(m[5], m[0]);
    }
}

/* GL's glRotate matrix in double, column-major. */
static void ref_rotate(double deg, double x, double y, double z, double r[16])
{
    double len = ref_sqrt(x * x + y * y + z * z);
    double rad = deg * PI / 180.0, c = ref_cos(rad), s = ref_sin(rad), t = 1 - c;
    int k;
    x /= len;
    y /= len;
    z /= len;
    for (k = 0; k < 16; k++) r[k] = 0;
    r[0] = x * x * t + c;     r[4] = x * y * t - z * s; r[8] = x * z * t + y * s;
    r[1] = y * x * t + z * s; r[5] = y * y * t + c;     r[9] = y * z * t - x * s;
    r[2] = x * z * t - y * s; r[6] = y * z * t + x * s; r[10] = z * z * t + c;
    r[15] = 1;
}

static double rotate_error(fx_context *ctx, fx_fixed deg, fx_fixed x, fx_fixed y, fx_fixed z)
{
    fx_fixed m[16];
    double r[16], worst = 0;
    int k;
    fx_load_identity(ctx);
    fx_rotate(ctx, deg, x, y, z);
    get(ctx, FX_MODELVIEW, m);
    ref_rotate(to_d(deg), to_d(x), to_d(y), to_d(z), r);
    for (k = 0; k < 16; k++) {
        double e = fabs_(to_d(m[k]) - r[k]);
        if (e > worst) worst = e;
    }
    return worst;
}

static void test_rotate_accuracy(void)
{
    fx_context ctx;
    double worst = 0, e;
    int iter;
    fx_init(&ctx);
    for (iter = 0; iter < 5000; iter++) {
        fx_fixed deg = rnd(-400 * 65536, 400 * 65536);
        fx_fixed x = rnd(-(1 << 22), 1 << 22), y = rnd(-(1 << 22), 1 << 22);
        fx_fixed z = rnd(-(1 << 22), 1 << 22);
        if (x == 0 && y == 0 && z == 0) continue;
        e = rotate_error(&ctx, deg, x, y, z);
        if (e > worst) worst = e;
    }
    /* axes at the ends of the range: tiny, huge, INT32_MIN */
    e = rotate_error(&ctx, FX_FIXED(33), 1, 1, 0);
    if (e > worst) worst = e;
    e = rotate_error(&ctx, FX_FIXED(-71), 1, -2, 3);
    if (e > worst) worst = e;
    e = rotate_error(&ctx, FX_FIXED(123), INT32_MIN, INT32_MAX, INT32_MIN);
    if (e > worst) worst = e;
    e = rotate_error(&ctx, FX_FIXED(45), 0, INT32_MIN, 0);
    if (e > worst) worst = e;
    printf("rotate worst element error %.3g (2^-15 = %.3g)\n", worst, 1.0 / 32768);
    CHECK(worst <= 1.0 / 32768);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* A zero axis leaves the matrix alone and sets no error. */
static void test_rotate_zero_axis(void)
{
    fx_context ctx;
    fx_fixed m[16];
    fx_init(&ctx);
    fx_translate(&ctx, FX_ONE, 2, 3);
    fx_rotate(&ctx, FX_FIXED(30), 0, 0, 0);
    get(&ctx, FX_MODELVIEW, m);
    CHECK_EQ(m[12], FX_ONE);
    CHECK_EQ(m[0], FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

static void check_close(const fx_fixed m[16], const double r[16], int *bad)
{
    int k;
    for (k = 0; k < 16; k++) {
        double want = r[k] * 65536.0;
        if (want > 2147483647.0) want = 2147483647.0;
        if (want < -2147483648.0) want = -2147483648.0;
        if (fabs_((double)m[k] - want) > 0.5000001) (*bad)++;
    }
}

static void test_frustum_ortho(void)
{
    fx_context ctx;
    fx_fixed m[16];
    int iter, k, bad = 0;
    fx_init(&ctx);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    for (iter = 0; iter < 3000; iter++) {
        fx_fixed l = rnd(-(1 << 22), 1 << 22), r = rnd(-(1 << 22), 1 << 22);
        fx_fixed b = rnd(-(1 << 22), 1 << 22), t = rnd(-(1 << 22), 1 << 22);
        fx_fixed n = rnd(1 << 10, 1 << 20), f = rnd(1 << 12, 1 << 26);
        double L = to_d(l), R = to_d(r), B = to_d(b), T = to_d(t), N = to_d(n), F = to_d(f);
        double ref[16];
        if (l == r || b == t || n == f) continue;
        for (k = 0; k < 16; k++) ref[k] = 0;
        ref[0] = 2 * N / (R - L);
        ref[5] = 2 * N / (T - B);
        ref[8] = (R + L) / (R - L);
        ref[9] = (T + B) / (T - B);
        ref[10] = -(F + N) / (F - N);
        ref[11] = -1;
        ref[14] = -2 * F * N / (F - N);
        fx_load_identity(&ctx);
        fx_frustum(&ctx, l, r, b, t, n, f);
        get(&ctx, FX_PROJECTION, m);
        check_close(m, ref, &bad);

        for (k = 0; k < 16; k++) ref[k] = 0;
        ref[0] = 2 / (R - L);
        ref[5] = 2 / (T - B);
        ref[10] = -2 / (F - N);
        ref[12] = -(R + L) / (R - L);
        ref[13] = -(T + B) / (T - B);
        ref[14] = -(F + N) / (F - N);
        ref[15] = 1;
        fx_load_identity(&ctx);
        fx_ortho(&ctx, l, r, b, t, n, f);
        get(&ctx, FX_PROJECTION, m);
        check_close(m, ref, &bad);
    }
    CHECK_EQ(bad, 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);

    /* the extremes do not overflow: they saturate */
    fx_load_identity(&ctx);
    fx_frustum(&ctx, INT32_MIN, INT32_MAX, -1, 1, INT32_MAX - 1, INT32_MAX);
    get(&ctx, FX_PROJECTION, m);
    CHECK_EQ(m[14], INT32_MIN);
    CHECK_EQ(m[10], INT32_MIN);
    fx_load_identity(&ctx);
    fx_ortho(&ctx, -1, 1, INT32_MIN, INT32_MAX, INT32_MIN, INT32_MAX);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

static void test_frustum_ortho_errors(void)
{
    fx_context ctx;
    fx_fixed before[16], after[16];
    fx_init(&ctx);
    fx_translate(&ctx, 5, 6, 7);
    get(&ctx, FX_MODELVIEW, before);
    fx_frustum(&ctx, FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, 2 * FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_frustum(&ctx, -FX_ONE, FX_ONE, FX_ONE, FX_ONE, FX_ONE, 2 * FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, 0, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_frustum(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, FX_ONE, -FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_ortho(&ctx, FX_ONE, FX_ONE, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_ortho(&ctx, -FX_ONE, FX_ONE, 3, 3, -FX_ONE, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_ortho(&ctx, -FX_ONE, FX_ONE, -FX_ONE, FX_ONE, 9, 9);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    get(&ctx, FX_MODELVIEW, after);
    CHECK(same(before, after));
    /* ortho accepts a negative near plane, and mirrored boxes */
    fx_ortho(&ctx, FX_ONE, -FX_ONE, FX_ONE, -FX_ONE, -FX_ONE, FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

static void test_stacks(void)
{
    fx_context ctx;
    fx_fixed m[16];
    int k;
    fx_init(&ctx);
    for (k = 1; k < FX_MATRIX_STACK_DEPTH; k++) {
        fx_push_matrix(&ctx);
        fx_translate(&ctx, FX_ONE, 0, 0);
    }
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    get(&ctx, FX_MODELVIEW, m);
    CHECK_EQ(m[12], (FX_MATRIX_STACK_DEPTH - 1) * FX_ONE);
    fx_push_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_STACK_OVERFLOW);
    get(&ctx, FX_MODELVIEW, m);
    CHECK_EQ(m[12], (FX_MATRIX_STACK_DEPTH - 1) * FX_ONE);
    for (k = 1; k < FX_MATRIX_STACK_DEPTH; k++) fx_pop_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    get(&ctx, FX_MODELVIEW, m);
    CHECK(same(m, ident));
    fx_pop_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_STACK_UNDERFLOW);
    get(&ctx, FX_MODELVIEW, m);
    CHECK(same(m, ident));

    /* push copies the top; the stacks are separate, texture ones per unit */
    fx_scale(&ctx, 2 * FX_ONE, 2 * FX_ONE, 2 * FX_ONE);
    fx_push_matrix(&ctx);
    get(&ctx, FX_MODELVIEW, m);
    CHECK_EQ(m[0], 2 * FX_ONE);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_pop_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_STACK_UNDERFLOW);
    fx_matrix_mode(&ctx, FX_TEXTURE);
    fx_active_texture(&ctx, 1);
    fx_translate(&ctx, 0, 3 * FX_ONE, 0);
    get(&ctx, FX_TEXTURE, m);
    CHECK_EQ(m[13], 3 * FX_ONE);
    fx_active_texture(&ctx, 0);
    get(&ctx, FX_TEXTURE, m);
    CHECK(same(m, ident));
    get(&ctx, FX_PROJECTION, m);
    CHECK(same(m, ident));
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

static void test_invalid_arguments(void)
{
    fx_context ctx, copy;
    fx_fixed m[16], out[16];
    fx_init(&ctx);
    fx_matrix_mode(&ctx, FX_PROJECTION);
    fx_translate(&ctx, 1, 2, 3);
    memcpy(&copy, &ctx, sizeof ctx);
    fx_matrix_mode(&ctx, FX_TRIANGLES);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(ctx.matrix_mode, 1);
    fx_matrix_mode(&ctx, (fx_enum)0x605);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_active_texture(&ctx, FX_TEXTURE_UNITS);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK_EQ(ctx.active_texture, 0);
    fx_load_matrix(&ctx, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_mult_matrix(&ctx, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    memset(out, 0x5a, sizeof out);
    memcpy(m, out, sizeof m);
    fx_get_matrix(&ctx, FX_FLAT, out);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK(same(m, out));
    fx_get_matrix(&ctx, FX_MODELVIEW, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK(memcmp(&copy, &ctx, sizeof ctx) == 0);

    /* the first error is kept until read */
    fx_matrix_mode(&ctx, FX_TRIANGLES);
    fx_pop_matrix(&ctx);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);

    /* a NULL context is ignored */
    fx_matrix_mode(NULL, FX_MODELVIEW);
    fx_active_texture(NULL, 0);
    fx_load_identity(NULL);
    fx_load_matrix(NULL, ident);
    fx_mult_matrix(NULL, ident);
    fx_push_matrix(NULL);
    fx_pop_matrix(NULL);
    fx_translate(NULL, 1, 2, 3);
    fx_scale(NULL, 1, 2, 3);
    fx_rotate(NULL, 1, 2, 3, 4);
    fx_frustum(NULL, -1, 1, -1, 1, 1, 2);
    fx_ortho(NULL, -1, 1, -1, 1, 1, 2);
    fx_get_matrix(NULL, FX_MODELVIEW, out);
}

int main(void)
{
    test_init_identity();
    test_mult_exact();
    test_mult_saturates();
    test_transform();
    test_translate_scale_match_mult();
    test_sine_table();
    test_rotate_accuracy();
    test_rotate_zero_axis();
    test_frustum_ortho();
    test_frustum_ortho_errors();
    test_stacks();
    test_invalid_arguments();
    return CHECK_END(__FILE__);
}
