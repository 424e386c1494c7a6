/* Lighting (src/light.c) against a double-precision model of GL 1.5 2.14 as Mesa
 * evaluates it (spot cones for directional lights too, distance attenuation for
 * positional ones only, x^0 = 1): random states of up to 8 lights, the range traps of
 * docs/lighting.md at their extremes (powers up to 128, lights at the far end of S15.16,
 * normals of models scaled by 1/1000 and 1000, uniform and not), the power function
 * alone, sphere maps, the state calls' errors and defaults, and lit draws end to end
 * (flat and two-sided, normal arrays of every type).  Each group prints its worst
 * error in 8-bit steps (LSB) and fails past the bound docs/lighting.md gives. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fixel.h"
#include "fx_internal.h"
#include "fx_xform.h"
#include "../check.h"

/* Bounds of docs/lighting.md: lit colour channels within LIT_LSB_MAX of the model (in
 * 1/255 steps) for light and material colours up to 1, BRIGHT_LSB_MAX for the far lights
 * of colours up to 2000 (attenuation's 24 fraction bits times the colour); the power
 * function within POW_ABS_MAX (and POW_REL_MAX relative from 1/16 up); sphere-map s, t
 * within SPHERE_MAX (their S15.16 step and 1e-6). */
#define LIT_LSB_MAX 0.01
#define BRIGHT_LSB_MAX 0.03
#define POW_REL_MAX 1e-6
#define POW_ABS_MAX 2.5e-7
#define SPHERE_MAX (1.0 / 65536 + 1e-6)
/* Samples the model finds within this of a discontinuity of GL's equations (a spot
 * cone's edge, n.L = 0 where the specular term starts) are skipped: there either side
 * is right. */
#define EDGE_MARGIN 1e-5

#define PI 3.14159265358979323846

static uint32_t rng = 12345u;

static uint32_t next_random(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * (next_random() / 4294967296.0);
}

static fx_fixed to_fx(double v) { return (fx_fixed)lrint(v * 65536.0); }
static double from_fx(fx_fixed v) { return v / 65536.0; }

/* ---- the model ------------------------------------------------------------------------ */

typedef struct model_light {
    double ambient[4], diffuse[4], specular[4], position[4], spot[3];
    double exponent, cutoff, att[3];
    int on;
} model_light;

typedef struct model_material {
    double ambient[4], diffuse[4], specular[4], emission[4], shininess;
} model_material;

typedef struct model {
    model_light light[FX_MAX_LIGHTS];
    model_material material[2];
    double model_ambient[4];
    double modelview[16];           /* column-major, as loaded */
    int local_viewer, two_side, color_material, cm_faces, cm_mode, normalize, rescale;
} model;

static void mat_vec(const double m[16], const double v[4], double out[4])
{
    int i;
    for (i = 0; i < 4; i++)
        out[i] = m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * v[3];
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalize3(double v[3])
{
    double l = sqrt(dot3(v, v));
    if (l > 0) {
        v[0] /= l;
        v[1] /= l;
        v[2] /= l;
    }
}

/* The inverse transpose of the modelview's upper 3x3, row-major. */
static void normal_matrix(const double m[16], double n[9])
{
    double a[3][3], det;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            a[i][j] = m[4 * j + i];
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            n[3 * i + j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
        }
    det = a[0][0] * n[0] + a[0][1] * n[1] + a[0][2] * n[2];
    for (i = 0; i < 9; i++)
        n[i] /= det;
}

static void eye_normal(const model *md, const double obj[3], double out[3])
{
    double n[9];
    int i;
    normal_matrix(md->modelview, n);
    for (i = 0; i < 3; i++)
        out[i] = n[3 * i] * obj[0] + n[3 * i + 1] * obj[1] + n[3 * i + 2] * obj[2];
    if (md->normalize) {
        normalize3(out);
    } else if (md->rescale) {
        double f = sqrt(n[2] * n[2] + n[5] * n[5] + n[8] * n[8]);
        for (i = 0; i < 3; i++) out[i] /= f;
    }
}

/* The lit colour of a vertex at eye position eye with eye normal n on face `face`;
 * *edge is set when the sample lies within EDGE_MARGIN of a discontinuity. */
static void model_vertex(const model *md, const double eye[3], const double normal[3],
                         const double vcolor[4], int face, double out[4], int *edge)
{
    model_material m = md->material[face];
    double n[3], acc[3];
    int i, c;
    if (md->color_material && (md->cm_faces & (1 << face))) {
        double *dst[2] = {NULL, NULL};
        switch (md->cm_mode) {
        case 0: dst[0] = m.ambient; break;
        case 1: dst[0] = m.diffuse; break;
        case 2: dst[0] = m.specular; break;
        case 3: dst[0] = m.emission; break;
        default: dst[0] = m.ambient; dst[1] = m.diffuse; break;
        }
        for (i = 0; i < 2; i++)
            if (dst[i]) memcpy(dst[i], vcolor, 4 * sizeof(double));
    }
    for (c = 0; c < 3; c++) {
        n[c] = face ? -normal[c] : normal[c];
        acc[c] = m.emission[c] + m.ambient[c] * md->model_ambient[c];
    }
    for (i = 0; i < FX_MAX_LIGHTS; i++) {
        const model_light *l = &md->light[i];
        double L[3], h[3], att = 1, nl, spec = 0;
        if (!l->on) continue;
        if (l->position[3] == 0) {
            memcpy(L, l->position, sizeof L);
            normalize3(L);
        } else {
            double d;
            for (c = 0; c < 3; c++) L[c] = l->position[c] - eye[c];
            d = sqrt(dot3(L, L));
            normalize3(L);
            att = 1 / (l->att[0] + l->att[1] * d + l->att[2] * d * d);
        }
        if (l->cutoff != 180) {
            double s[3], sd;
            memcpy(s, l->spot, sizeof s);
            normalize3(s);
            sd = -dot3(L, s);
            if (fabs(sd - cos(l->cutoff * PI / 180)) < EDGE_MARGIN) *edge = 1;
            att *= sd > cos(l->cutoff * PI / 180) ? pow(sd, l->exponent) : 0;
        }
        nl = dot3(n, L);
        if (fabs(nl) < EDGE_MARGIN) *edge = 1;
        if (nl > 0) {
            if (md->local_viewer) {
                double e[3];
                memcpy(e, eye, sizeof e);
                normalize3(e);
                for (c = 0; c < 3; c++) h[c] = L[c] - e[c];
            } else {
                for (c = 0; c < 3; c++) h[c] = L[c];
                h[2] += 1;
            }
            normalize3(h);
            spec = m.shininess == 0 ? 1 : pow(fmax(dot3(n, h), 0), m.shininess);
        }
        for (c = 0; c < 3; c++)
            acc[c] += att * (l->ambient[c] * m.ambient[c] + fmax(nl, 0) * l->diffuse[c] *
                             m.diffuse[c] + spec * l->specular[c] * m.specular[c]);
    }
    for (c = 0; c < 3; c++) out[c] = fmin(fmax(acc[c], 0), 1);
    out[3] = fmin(fmax(m.diffuse[3], 0), 1);
}

/* ---- driving fixel and the model with the same state ----------------------------------- */

static void set_colour(fx_context *ctx, fx_enum light, fx_enum pname, double v[4], double lo,
                       double hi)
{
    fx_fixed f[4];
    int c;
    for (c = 0; c < 4; c++) {
        f[c] = to_fx(c == 3 ? uniform(0, 1) : uniform(lo, hi));
        v[c] = from_fx(f[c]);
    }
    fx_light(ctx, light, pname, f);
}

static void set_material_colour(fx_context *ctx, int face, fx_enum pname, double v[4])
{
    fx_fixed f[4];
    int c;
    for (c = 0; c < 4; c++) {
        f[c] = to_fx(uniform(0, 1));
        v[c] = from_fx(f[c]);
    }
    fx_material(ctx, face ? FX_BACK : FX_FRONT, pname, f);
}

/* A modelview of a rotation times a scale (uniform, or per axis), loaded as S15.16. */
static void random_modelview(fx_context *ctx, model *md, double s0, double s1, double s2)
{
    double ax[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}, angle = uniform(0, 360);
    double r[9], cs, sn, t;
    fx_fixed m[16];
    int i, j;
    normalize3(ax);
    cs = cos(angle * PI / 180);
    sn = sin(angle * PI / 180);
    t = 1 - cs;
    r[0] = t * ax[0] * ax[0] + cs; r[3] = t * ax[0] * ax[1] - sn * ax[2]; r[6] = t * ax[0] * ax[2] + sn * ax[1];
    r[1] = t * ax[0] * ax[1] + sn * ax[2]; r[4] = t * ax[1] * ax[1] + cs; r[7] = t * ax[1] * ax[2] - sn * ax[0];
    r[2] = t * ax[0] * ax[2] - sn * ax[1]; r[5] = t * ax[1] * ax[2] + sn * ax[0]; r[8] = t * ax[2] * ax[2] + cs;
    memset(m, 0, sizeof m);
    for (j = 0; j < 3; j++) {
        double s = j == 0 ? s0 : (j == 1 ? s1 : s2);
        for (i = 0; i < 3; i++) m[4 * j + i] = to_fx(r[3 * j + i] * s);
    }
    m[12] = to_fx(uniform(-2, 2));
    m[13] = to_fx(uniform(-2, 2));
    m[14] = to_fx(uniform(-8, -3));
    m[15] = FX_ONE;
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_load_matrix(ctx, m);
    for (i = 0; i < 16; i++) md->modelview[i] = from_fx(m[i]);
}

/* Light i of a random kind: directional, point or spot, attenuated or not.  Positions
 * and directions are given in eye space (identity modelview at the call). */
static void random_light(fx_context *ctx, model *md, int i, double far_scale)
{
    model_light *l = &md->light[i];
    fx_enum id = (fx_enum)(FX_LIGHT0 + i);
    fx_fixed p[4], s[3], k[3], e, cut;
    int kind = (int)(next_random() % 3), c;
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_push_matrix(ctx);
    fx_load_identity(ctx);
    set_colour(ctx, id, FX_AMBIENT, l->ambient, 0, 0.3);
    set_colour(ctx, id, FX_DIFFUSE, l->diffuse, 0, 1);
    set_colour(ctx, id, FX_SPECULAR, l->specular, 0, 1);
    for (c = 0; c < 3; c++) p[c] = to_fx(uniform(-1, 1) * far_scale);
    p[3] = kind == 0 ? 0 : FX_ONE;
    fx_light(ctx, id, FX_POSITION, p);
    for (c = 0; c < 4; c++) l->position[c] = from_fx(p[c]);
    for (c = 0; c < 3; c++) {
        s[c] = to_fx(-from_fx(p[c]) + uniform(-0.5, 0.5));
        l->spot[c] = from_fx(s[c]);
    }
    fx_light(ctx, id, FX_SPOT_DIRECTION, s);
    e = to_fx(uniform(0, 1) < 0.2 ? 128 : uniform(0, 20));
    cut = kind == 2 ? to_fx(uniform(5, 90)) : FX_FIXED(180);
    fx_light(ctx, id, FX_SPOT_EXPONENT, &e);
    fx_light(ctx, id, FX_SPOT_CUTOFF, &cut);
    l->exponent = from_fx(e);
    l->cutoff = from_fx(cut);
    k[0] = to_fx(uniform(0.2, 1.5));
    k[1] = to_fx(uniform(0, 1) < 0.5 ? 0 : uniform(0, 0.5));
    k[2] = to_fx(uniform(0, 1) < 0.5 ? 0 : uniform(0, 0.2));
    for (c = 0; c < 3; c++) {
        fx_light(ctx, id, (fx_enum)(FX_CONSTANT_ATTENUATION + c), &k[c]);
        l->att[c] = from_fx(k[c]);
    }
    fx_pop_matrix(ctx);
    fx_enable(ctx, id);
    l->on = 1;
}

static void random_state(fx_context *ctx, model *md, int lights, double far_scale)
{
    static const fx_enum modes[5] = {FX_AMBIENT, FX_DIFFUSE, FX_SPECULAR, FX_EMISSION,
                                     FX_AMBIENT_AND_DIFFUSE};
    fx_fixed v[4], sh;
    int i, f, c;
    fx_init(ctx);
    memset(md, 0, sizeof *md);
    for (i = 0; i < lights; i++) random_light(ctx, md, i, far_scale);
    for (f = 0; f < 2; f++) {
        model_material *m = &md->material[f];
        set_material_colour(ctx, f, FX_AMBIENT, m->ambient);
        set_material_colour(ctx, f, FX_DIFFUSE, m->diffuse);
        set_material_colour(ctx, f, FX_SPECULAR, m->specular);
        set_material_colour(ctx, f, FX_EMISSION, m->emission);
        for (c = 0; c < 3; c++) {   /* emission dim, so that fewer channels saturate */
            v[c] = to_fx(m->emission[c] * 0.2);
            m->emission[c] = from_fx(v[c]);
        }
        v[3] = to_fx(m->emission[3]);
        fx_material(ctx, f ? FX_BACK : FX_FRONT, FX_EMISSION, v);
        sh = to_fx(uniform(0, 1) < 0.2 ? 0 : (uniform(0, 1) < 0.2 ? 128 : uniform(0, 60)));
        fx_material(ctx, f ? FX_BACK : FX_FRONT, FX_SHININESS, &sh);
        m->shininess = from_fx(sh);
    }
    for (c = 0; c < 4; c++) {
        v[c] = to_fx(uniform(0, 0.3));
        md->model_ambient[c] = from_fx(v[c]);
    }
    fx_light_model(ctx, FX_LIGHT_MODEL_AMBIENT, v);
    md->local_viewer = (int)(next_random() & 1);
    md->two_side = (int)(next_random() & 1);
    v[0] = md->local_viewer;
    fx_light_model(ctx, FX_LIGHT_MODEL_LOCAL_VIEWER, v);
    v[0] = md->two_side;
    fx_light_model(ctx, FX_LIGHT_MODEL_TWO_SIDE, v);
    md->color_material = (next_random() % 3) == 0;
    md->cm_mode = (int)(next_random() % 5);
    md->cm_faces = 1 + (int)(next_random() % 3);
    fx_color_material(ctx, md->cm_faces == 1 ? FX_FRONT : (md->cm_faces == 2 ? FX_BACK
                                                                            : FX_FRONT_AND_BACK),
                      modes[md->cm_mode]);
    if (md->color_material) fx_enable(ctx, FX_COLOR_MATERIAL);
    fx_enable(ctx, FX_LIGHTING);
}

/* Lights one vertex of both faces through light.c, as vertex.c does: eye position from
 * the modelview, eye normal from the current normal, the corner lit in place.  Returns
 * the worst channel error against the model in LSB; *skipped counts edge samples. */
static double compare_vertex(fx_context *ctx, const model *md, const double obj[3],
                             const double nobj[3], int face, int *skipped)
{
    const fx_matrix_stack *mv = &ctx->modelview;
    fx_clip_vertex tri[3];
    fx_fixed p[4] = {to_fx(obj[0]), to_fx(obj[1]), to_fx(obj[2]), FX_ONE}, eyef[4];
    fx_fixed n[3] = {to_fx(nobj[0]), to_fx(nobj[1]), to_fx(nobj[2])};
    double pd[4], eye[4], ne[3], nd[3], vcol[4], want[4], worst = 0;
    int c, k, edge = 0;
    fx_normal(ctx, n[0], n[1], n[2]);
    fx_light_begin(ctx);
    fx_pmat_apply(mv->m[mv->top], mv->shift[mv->top], p, eyef, NULL);
    memset(tri, 0, sizeof tri);
    for (k = 0; k < 3; k++) {
        memcpy(ctx->light_work.eye[k], eyef, sizeof eyef);
        fx_eye_normal(ctx, 0, ctx->light_work.normal[k]);
        for (c = 0; c < 4; c++) tri[k].a[FX_ATTR_RGBA + c] = (int32_t)((40 + 50 * c) << FX_C_FRAC);
    }
    /* a triangle in clip space facing front (counter-clockwise) or back */
    tri[0].a[FX_ATTR_POS] = 0;
    tri[1].a[FX_ATTR_POS] = face ? 0 : FX_ONE;
    tri[1].a[FX_ATTR_POS + 1] = face ? FX_ONE : 0;
    tri[2].a[FX_ATTR_POS] = face ? FX_ONE : 0;
    tri[2].a[FX_ATTR_POS + 1] = face ? 0 : FX_ONE;
    for (k = 0; k < 3; k++) tri[k].a[FX_ATTR_POS + 3] = FX_ONE;
    fx_light_triangle(ctx, tri);
    for (c = 0; c < 4; c++) {
        pd[c] = c < 3 ? from_fx(p[c]) : 1;
        vcol[c] = (40 + 50 * c) / 255.0;
    }
    for (c = 0; c < 3; c++) nd[c] = from_fx(n[c]);
    mat_vec(md->modelview, pd, eye);
    eye_normal(md, nd, ne);
    model_vertex(md, eye, ne, vcol, md->two_side ? face : 0, want, &edge);
    if (edge) {
        (*skipped)++;
        return 0;
    }
    for (k = 0; k < 3; k++)
        for (c = 0; c < 4; c++) {
            double got = tri[k].a[FX_ATTR_RGBA + c] / (double)FX_C_MAX;
            double e = fabs(got - want[c]) * 255;
            if (e > worst) worst = e;
        }
    return worst;
}

static void random_direction(double v[3], double length)
{
    int c;
    for (c = 0; c < 3; c++) v[c] = uniform(-1, 1);
    normalize3(v);
    for (c = 0; c < 3; c++) v[c] *= length;
}

/* Random states and vertices: `cases` of them, the modelview scaled by scale (per axis
 * when anisotropic), normals of length nlen, lights within far_scale. */
static double run_group(const char *name, int cases, double scale, int anisotropic,
                        int normalize, int rescale, double nlen, double far_scale)
{
    static fx_context ctx;
    static model md;
    double worst = 0;
    int i, skipped = 0;
    for (i = 0; i < cases; i++) {
        double obj[3], nobj[3], e;
        double sx = scale, sy = scale, sz = scale;
        if (anisotropic) {
            sy = scale * uniform(0.05, 20);
            sz = scale * uniform(0.05, 20);
        }
        random_state(&ctx, &md, 1 + (int)(next_random() % FX_MAX_LIGHTS), far_scale);
        random_modelview(&ctx, &md, sx, sy, sz);
        md.normalize = normalize;
        md.rescale = rescale;
        if (normalize) fx_enable(&ctx, FX_NORMALIZE);
        if (rescale) fx_enable(&ctx, FX_RESCALE_NORMAL);
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        random_direction(obj, uniform(0, 1.5) / scale);
        random_direction(nobj, nlen);
        e = compare_vertex(&ctx, &md, obj, nobj, (int)(next_random() & 1), &skipped);
        if (e > worst) worst = e;
    }
    printf("%-44s %5d vertices (%d at an edge), worst %.5f LSB\n", name, cases, skipped, worst);
    CHECK(worst <= LIT_LSB_MAX);
    return worst;
}

static void test_random_states(void)
{
    run_group("random states, unit normals", 3000, 1, 0, 0, 0, 1, 10);
    run_group("NORMALIZE, normals of length 0.01 .. 100", 500, 1, 0, 1, 0, 37, 10);
    run_group("scaled by 1/1000, NORMALIZE", 1000, 0.001, 0, 1, 0, 1, 10);
    run_group("scaled by 1000, NORMALIZE", 1000, 1000, 0, 1, 0, 1, 10);
    run_group("scaled by 1/1000, RESCALE_NORMAL", 1000, 0.001, 0, 0, 1, 1, 10);
    run_group("scaled by 200, RESCALE_NORMAL", 1000, 200, 0, 0, 1, 1, 10);
    run_group("scaled by 3, neither (normals 1/3 long)", 500, 3, 0, 0, 0, 1, 10);
    run_group("anisotropic scale (1/20 .. 20), NORMALIZE", 1000, 1, 1, 1, 0, 1, 10);
    run_group("lights out to 20000 units", 1000, 1, 0, 1, 0, 1, 20000);
}

/* ---- extremes ---------------------------------------------------------------------- */

/* x^e over the whole domain against pow(): absolute error, and relative error where
 * the result is at least 1/16 (below, the result's own 2^-24 steps dominate). */
static void test_power(void)
{
    static const double exps[] = {0, 1.0 / 65536, 0.25, 1, 2.5, 10, 33.3, 64, 100, 128};
    double worst_rel = 0, worst_abs = 0;
    unsigned i, k;
    for (i = 0; i < sizeof exps / sizeof exps[0]; i++) {
        fx_fixed e = to_fx(exps[i]);
        for (k = 0; k < 20000; k++) {
            int32_t x = k < 10000 ? (int32_t)(1 + next_random() % (1u << FX_LV_FRAC))
                                  : (int32_t)((1 << FX_LV_FRAC) - (int32_t)(next_random() % 200000));
            double xd = x / (double)(1 << FX_LV_FRAC), want = pow(xd, from_fx(e));
            double got = fx_light_pow(x, e) / (double)(1 << FX_LV_FRAC);
            if (fabs(got - want) > worst_abs) worst_abs = fabs(got - want);
            if (want >= 1.0 / 16 && fabs(got - want) / want > worst_rel)
                worst_rel = fabs(got - want) / want;
        }
    }
    CHECK_EQ(fx_light_pow(0, FX_ONE), 0);
    CHECK_EQ(fx_light_pow(0, 0), 1 << FX_LV_FRAC);
    CHECK_EQ(fx_light_pow(1 << FX_LV_FRAC, FX_FIXED(128)), 1 << FX_LV_FRAC);
    CHECK_EQ(fx_light_pow(2 << FX_LV_FRAC, FX_FIXED(128)), INT32_MAX);   /* saturates */
    printf("x^e, e in [0, 128]: worst absolute error %.3g, relative %.3g from 1/16 up\n",
           worst_abs, worst_rel);
    CHECK(worst_rel <= POW_REL_MAX);
    CHECK(worst_abs <= POW_ABS_MAX);
}

/* One light and one vertex set by hand: the traps of docs/lighting.md at their ends. */
static double one_light(double pos[4], double att[3], double shininess, double normal[3],
                        double vertex[3], double colour)
{
    static fx_context ctx;
    static model md;
    fx_fixed p[4], k[3], sh, col[4], zero[4] = {0, 0, 0, FX_ONE};
    double obj[3], worst;
    int c, skipped = 0;
    fx_init(&ctx);
    memset(&md, 0, sizeof md);
    for (c = 0; c < 4; c++) {
        p[c] = to_fx(pos[c]);
        md.light[0].position[c] = from_fx(p[c]);
        col[c] = c == 3 ? FX_ONE : to_fx(colour);
        md.light[0].diffuse[c] = md.light[0].specular[c] = from_fx(col[c]);
        md.light[0].ambient[c] = c == 3 ? 1 : 0;
        md.material[0].ambient[c] = md.material[0].emission[c] = md.model_ambient[c] = c == 3;
        md.material[0].diffuse[c] = md.material[0].specular[c] = c == 3 ? 1 : 0.5;
    }
    fx_light(&ctx, FX_LIGHT0, FX_POSITION, p);
    fx_light(&ctx, FX_LIGHT0, FX_DIFFUSE, col);
    fx_light(&ctx, FX_LIGHT0, FX_SPECULAR, col);
    for (c = 0; c < 3; c++) {
        k[c] = to_fx(att[c]);
        md.light[0].att[c] = from_fx(k[c]);
        fx_light(&ctx, FX_LIGHT0, (fx_enum)(FX_CONSTANT_ATTENUATION + c), &k[c]);
    }
    md.light[0].cutoff = 180;
    md.light[0].on = 1;
    col[0] = col[1] = col[2] = FX_ONE / 2;
    fx_material(&ctx, FX_FRONT, FX_DIFFUSE, col);
    fx_material(&ctx, FX_FRONT, FX_SPECULAR, col);
    fx_material(&ctx, FX_FRONT, FX_AMBIENT, zero);
    fx_light_model(&ctx, FX_LIGHT_MODEL_AMBIENT, zero);
    sh = to_fx(shininess);
    fx_material(&ctx, FX_FRONT, FX_SHININESS, &sh);
    md.material[0].shininess = from_fx(sh);
    for (c = 0; c < 16; c++) md.modelview[c] = c % 5 == 0;
    fx_enable(&ctx, FX_LIGHTING);
    fx_enable(&ctx, FX_LIGHT0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    memcpy(obj, vertex, sizeof obj);
    worst = compare_vertex(&ctx, &md, obj, normal, 0, &skipped);
    CHECK_EQ(skipped, 0);
    return worst;
}

static void test_extremes(void)
{
    double worst = 0, e;
    int k;
    /* specular power 128 across the highlight: n . h from 0.9 to 1 */
    for (k = 0; k <= 200; k++) {
        double a = k * 0.0025, pos[4] = {0, 0, 1, 0}, att[3] = {1, 0, 0};
        double n[3] = {sin(a), 0, cos(a)}, v[3] = {0, 0, -2};
        e = one_light(pos, att, 128, n, v, 1);
        if (e > worst) worst = e;
    }
    printf("shininess 128 across the highlight: worst %.5f LSB\n", worst);
    CHECK(worst <= LIT_LSB_MAX);
    /* lights at the far end of S15.16: up to 30000 units away, linear and quadratic
     * attenuation, light colours up to 2000 so the attenuated light stays visible */
    worst = 0;
    for (k = 0; k < 50; k++) {
        double d = 100 + k * 599, pos[4] = {30000, 0, 0, 1}, v[3] = {30000 - d, 0, 0};
        double n[3] = {1, 0, 0}, lin[3] = {0, 2, 0}, quad[3] = {0, 0, 0.1};
        double big = 2000;   /* times the material's 0.5: PRODUCT_MAX, light.c */
        e = one_light(pos, lin, 0, n, v, fmin(big, d));
        if (e > worst) worst = e;
        e = one_light(pos, quad, 0, n, v, fmin(big, d * d / 10));
        if (e > worst) worst = e;
    }
    /* a light at the vertex: k2 d^2 with d 1/1000, and no attenuation constant */
    {
        double pos[4] = {0.001, 0, -1, 1}, v[3] = {0, 0, -1}, n[3] = {1, 0, 0};
        double att[3] = {0, 0, 1};
        e = one_light(pos, att, 0, n, v, 0.5);
        if (e > worst) worst = e;
    }
    printf("attenuation from 1/1000 to 30000 units: worst %.5f LSB\n", worst);
    CHECK(worst <= BRIGHT_LSB_MAX);
}

/* Normals longer than 128 (FX_LV_FRAC in int32) are shortened to 128, keeping their
 * direction: a lit colour that GL gives as saturated stays saturated. */
static void test_long_normals(void)
{
    double pos[4] = {0, 0, 1, 0}, att[3] = {1, 0, 0}, v[3] = {0, 0, -2};
    double n[3] = {0.6 * 1000, 0, 0.8 * 1000}, e;
    e = one_light(pos, att, 0, n, v, 1);
    printf("normal 1000 long (shortened to 128): %.5f LSB\n", e);
    CHECK(e <= LIT_LSB_MAX);
}

/* ---- sphere map ----------------------------------------------------------------------- */

static void test_sphere_map(void)
{
    static fx_context ctx;
    double worst = 0;
    int i;
    for (i = 0; i < 2000; i++) {
        model md;
        double obj[3], nobj[3], pd[4], eye[4], ne[3], u[3], r[3], m, nu, want[2];
        fx_fixed p[4], eyef[4];
        int32_t tc[4];
        int c;
        fx_init(&ctx);
        memset(&md, 0, sizeof md);
        random_modelview(&ctx, &md, 1, 1, 1);
        md.normalize = 1;
        fx_enable(&ctx, FX_NORMALIZE);
        fx_texgen_mode(&ctx, FX_TEXTURE_GEN_S, FX_SPHERE_MAP);
        fx_texgen_mode(&ctx, FX_TEXTURE_GEN_T, FX_SPHERE_MAP);
        fx_enable(&ctx, FX_TEXTURE_GEN_S);
        fx_enable(&ctx, FX_TEXTURE_GEN_T);
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        random_direction(obj, uniform(0, 1.5));
        random_direction(nobj, 1);
        fx_normal(&ctx, to_fx(nobj[0]), to_fx(nobj[1]), to_fx(nobj[2]));
        fx_light_begin(&ctx);
        CHECK_EQ(ctx.light_work.normals, 1);
        for (c = 0; c < 3; c++) p[c] = to_fx(obj[c]);
        p[3] = FX_ONE;
        fx_pmat_apply(ctx.modelview.m[0], ctx.modelview.shift[0], p, eyef, NULL);
        fx_eye_normal(&ctx, 0, ctx.light_work.normal[0]);
        fx_vertex_texcoord(&ctx, 0, 0, p, eyef, ctx.light_work.normal[0], tc);
        for (c = 0; c < 4; c++) pd[c] = c < 3 ? from_fx(p[c]) : 1;
        for (c = 0; c < 3; c++) nobj[c] = from_fx(to_fx(nobj[c]));
        mat_vec(md.modelview, pd, eye);
        eye_normal(&md, nobj, ne);
        memcpy(u, eye, sizeof u);
        normalize3(u);
        nu = dot3(ne, u);
        for (c = 0; c < 3; c++) r[c] = u[c] - 2 * ne[c] * nu;
        m = 2 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
        if (m < 1e-3) continue;   /* r near (0, 0, -1): s, t undefined */
        want[0] = r[0] / m + 0.5;
        want[1] = r[1] / m + 0.5;
        for (c = 0; c < 2; c++)
            if (fabs(from_fx(tc[c]) - want[c]) > worst) worst = fabs(from_fx(tc[c]) - want[c]);
        CHECK_EQ(tc[3], FX_ONE);
    }
    printf("sphere map s, t: worst error %.3g\n", worst);
    CHECK(worst <= SPHERE_MAX);
    fx_init(&ctx);
    fx_texgen_mode(&ctx, FX_TEXTURE_GEN_R, FX_SPHERE_MAP);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_texgen_mode(&ctx, FX_TEXTURE_GEN_Q, FX_SPHERE_MAP);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    CHECK_EQ(ctx.texgen[0].mode[2], 1);
}

/* ---- state calls -------------------------------------------------------------------- */

static void test_state(void)
{
    static fx_context ctx;
    fx_lighting before;
    fx_fixed v[4], bad = -1, big = FX_FIXED(129), cut = FX_FIXED(91), ok = FX_FIXED(45);
    fx_fixed dir[3] = {0, 0, FX_ONE}, pos[4] = {FX_ONE, 2 * FX_ONE, 3 * FX_ONE, FX_ONE};
    fx_init(&ctx);
    /* GL's defaults */
    fx_get_light(&ctx, FX_LIGHT0, FX_DIFFUSE, v);
    CHECK(v[0] == FX_ONE && v[1] == FX_ONE && v[2] == FX_ONE && v[3] == FX_ONE);
    fx_get_light(&ctx, FX_LIGHT1, FX_SPECULAR, v);
    CHECK(v[0] == 0 && v[3] == FX_ONE);
    fx_get_light(&ctx, FX_LIGHT3, FX_POSITION, v);
    CHECK(v[0] == 0 && v[1] == 0 && v[2] == FX_ONE && v[3] == 0);
    fx_get_light(&ctx, FX_LIGHT7, FX_SPOT_DIRECTION, v);
    CHECK(v[0] == 0 && v[1] == 0 && v[2] == -FX_ONE);
    fx_get_light(&ctx, FX_LIGHT2, FX_SPOT_CUTOFF, v);
    CHECK_EQ(v[0], FX_FIXED(180));
    fx_get_light(&ctx, FX_LIGHT2, FX_CONSTANT_ATTENUATION, v);
    CHECK_EQ(v[0], FX_ONE);
    fx_get_material(&ctx, FX_BACK, FX_DIFFUSE, v);
    CHECK(v[0] == FX_ONE * 4 / 5 && v[3] == FX_ONE);
    fx_get_material(&ctx, FX_FRONT, FX_AMBIENT, v);
    CHECK(v[0] == FX_ONE / 5 && v[3] == FX_ONE);
    CHECK_EQ(ctx.lighting.model_ambient[0], FX_ONE / 5);
    CHECK_EQ(ctx.lighting.current_normal[2], FX_ONE);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    /* errors change nothing */
    before = ctx.lighting;
    fx_light(&ctx, (fx_enum)(FX_LIGHT7 + 1), FX_DIFFUSE, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_light(&ctx, FX_LIGHT0, FX_SHININESS, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_light(&ctx, FX_LIGHT0, FX_DIFFUSE, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_light(&ctx, FX_LIGHT0, FX_SPOT_EXPONENT, &big);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_light(&ctx, FX_LIGHT0, FX_SPOT_EXPONENT, &bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_light(&ctx, FX_LIGHT0, FX_SPOT_CUTOFF, &cut);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_light(&ctx, FX_LIGHT0, FX_QUADRATIC_ATTENUATION, &bad);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_material(&ctx, FX_FRONT, FX_SHININESS, &big);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_material(&ctx, FX_CW, FX_DIFFUSE, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_material(&ctx, FX_FRONT, FX_POSITION, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_light_model(&ctx, FX_LIGHTING, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_light_model(&ctx, FX_LIGHT_MODEL_TWO_SIDE, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    fx_color_material(&ctx, FX_FRONT, FX_SHININESS);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_color_material(&ctx, FX_CCW, FX_DIFFUSE);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_get_material(&ctx, FX_FRONT_AND_BACK, FX_DIFFUSE, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_normal_array(&ctx, FX_UNSIGNED_BYTE, 0, 4, FX_ONE, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_ENUM);
    fx_normal_array(&ctx, FX_SHORT, -2, 4, FX_ONE, v);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    CHECK(memcmp(&before, &ctx.lighting, sizeof before) == 0);
    CHECK_EQ(ctx.normal_array.type, 0);
    /* positions and spot directions move by the modelview at the call */
    fx_translate(&ctx, FX_ONE, 0, 0);
    fx_rotate(&ctx, FX_FIXED(90), 0, FX_ONE, 0);
    fx_light(&ctx, FX_LIGHT1, FX_POSITION, pos);
    fx_light(&ctx, FX_LIGHT1, FX_SPOT_DIRECTION, dir);
    fx_light(&ctx, FX_LIGHT1, FX_SPOT_CUTOFF, &ok);
    fx_get_light(&ctx, FX_LIGHT1, FX_POSITION, v);
    CHECK(v[0] == 4 * FX_ONE && v[1] == 2 * FX_ONE && v[2] == -FX_ONE && v[3] == FX_ONE);
    fx_get_light(&ctx, FX_LIGHT1, FX_SPOT_DIRECTION, v);
    CHECK(v[0] == FX_ONE && v[1] == 0 && v[2] == 0);
    CHECK(abs(ctx.lighting.light[1].spot_cos - (int32_t)lrint(cos(PI / 4) * (1 << 30))) < 4);
    fx_material(&ctx, FX_FRONT_AND_BACK, FX_AMBIENT_AND_DIFFUSE, pos);
    fx_get_material(&ctx, FX_BACK, FX_AMBIENT, v);
    CHECK_EQ(v[1], 2 * FX_ONE);
    fx_get_material(&ctx, FX_FRONT, FX_DIFFUSE, v);
    CHECK_EQ(v[2], 3 * FX_ONE);
    /* capabilities */
    fx_enable(&ctx, FX_LIGHT5);
    fx_enable(&ctx, FX_LIGHTING);
    fx_enable(&ctx, FX_NORMALIZE);
    CHECK_EQ(ctx.lighting.lights, 1 << 5);
    CHECK(ctx.lighting.enabled && ctx.lighting.normalize && !ctx.lighting.rescale_normal);
    fx_disable(&ctx, FX_LIGHT5);
    CHECK_EQ(ctx.lighting.lights, 0);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

/* ---- lit draws end to end ------------------------------------------------------------ */

#define W 16
#define H 16
static uint8_t pixels[W * H * 4];

static void draw_setup(fx_context *ctx)
{
    fx_buffer b;
    fx_init(ctx);
    CHECK_EQ(fx_buffer_init(&b, FX_RGBA8888, W, H, pixels, sizeof pixels), FX_NO_ERROR);
    fx_attach(ctx, FX_COLOR_BACK, &b);
    fx_viewport(ctx, 0, 0, W, H);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
}

static const uint8_t *centre(void)
{
    return pixels + ((H / 2) * W + W / 2) * 4;
}

/* A quad over the viewport, lit by one directional light from +z with a white diffuse
 * material, normals from each array type: the flat colour is round(255 n.L). */
static void test_draws(void)
{
    static fx_context ctx;
    static const fx_fixed quad[8] = {-FX_ONE, -FX_ONE, FX_ONE, -FX_ONE,
                                     -FX_ONE, FX_ONE, FX_ONE, FX_ONE};
    static const fx_fixed cw_quad[8] = {-FX_ONE, -FX_ONE, -FX_ONE, FX_ONE,
                                        FX_ONE, -FX_ONE, FX_ONE, FX_ONE};
    /* n = (0.6, 0, 0.8) in each type (the integer ones times their scale) */
    static const fx_fixed nfixed[12] = {39322, 0, 52429, 39322, 0, 52429,
                                        39322, 0, 52429, 39322, 0, 52429};
    static const int16_t nshort[12] = {3, 0, 4, 3, 0, 4, 3, 0, 4, 3, 0, 4};
    static const int8_t nbyte[24] = {3, 0, 4, 9, 9, 9, 3, 0, 4, 9, 9, 9,
                                     3, 0, 4, 9, 9, 9, 3, 0, 4, 9, 9, 9};   /* stride 6 */
    fx_fixed white[4] = {FX_ONE, FX_ONE, FX_ONE, FX_ONE}, black[4] = {0, 0, 0, FX_ONE};
    fx_fixed red[4] = {FX_ONE, 0, 0, FX_ONE}, green[4] = {0, FX_ONE, 0, FX_ONE}, on = 1;
    int t;
    for (t = 0; t < 3; t++) {
        draw_setup(&ctx);
        fx_shade_model(&ctx, FX_FLAT);
        fx_material(&ctx, FX_FRONT_AND_BACK, FX_DIFFUSE, white);
        fx_material(&ctx, FX_FRONT_AND_BACK, FX_AMBIENT, black);
        fx_light_model(&ctx, FX_LIGHT_MODEL_AMBIENT, black);
        fx_enable(&ctx, FX_LIGHTING);
        fx_enable(&ctx, FX_LIGHT0);
        fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad);
        if (t == 0) fx_normal_array(&ctx, FX_FIXED_TYPE, 0, 4, 0, nfixed);
        if (t == 1) fx_normal_array(&ctx, FX_SHORT, 0, 4, FX_ONE / 5, nshort);
        if (t == 2) fx_normal_array(&ctx, FX_BYTE, 6, 4, FX_ONE / 5, nbyte);
        fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
        CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
        CHECK(abs(centre()[0] - 204) <= 1 && centre()[0] == centre()[1] && centre()[3] == 255);
    }
    /* the normal array bounds the draw like the others */
    fx_normal_array(&ctx, FX_FIXED_TYPE, 0, 3, 0, nfixed);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    /* two-sided: a clockwise quad faces back and takes the back material (red); one
     * side only, it takes the front material (green) lit from behind: dark */
    draw_setup(&ctx);
    fx_material(&ctx, FX_FRONT, FX_DIFFUSE, green);
    fx_material(&ctx, FX_BACK, FX_DIFFUSE, red);
    fx_material(&ctx, FX_FRONT_AND_BACK, FX_AMBIENT, black);
    fx_light_model(&ctx, FX_LIGHT_MODEL_AMBIENT, black);
    fx_normal(&ctx, 0, 0, -FX_ONE);
    fx_enable(&ctx, FX_LIGHTING);
    fx_enable(&ctx, FX_LIGHT0);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, cw_quad);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(centre()[0] == 0 && centre()[1] == 0);
    fx_light_model(&ctx, FX_LIGHT_MODEL_TWO_SIDE, &on);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(centre()[0] == 255 && centre()[1] == 0);
    fx_front_face(&ctx, FX_CW);   /* now it faces front: green, lit from behind */
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(centre()[0] == 0 && centre()[1] == 0);
    /* COLOR_MATERIAL: the vertex colour is the diffuse material */
    fx_front_face(&ctx, FX_CCW);
    fx_normal(&ctx, 0, 0, FX_ONE);
    fx_vertex_array(&ctx, 2, FX_FIXED_TYPE, 0, 4, 0, quad);
    fx_color(&ctx, 0, 0, FX_ONE, FX_ONE / 2);
    fx_color_material(&ctx, FX_FRONT, FX_DIFFUSE);
    fx_enable(&ctx, FX_COLOR_MATERIAL);
    fx_draw_arrays(&ctx, FX_TRIANGLE_STRIP, 0, 4);
    CHECK(centre()[0] == 0 && centre()[1] == 0 && centre()[2] == 255 && centre()[3] == 128);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
}

int main(void)
{
    test_power();
    test_random_states();
    test_extremes();
    test_long_normals();
    test_sphere_map();
    test_state();
    test_draws();
    return CHECK_END(__FILE__);
}
