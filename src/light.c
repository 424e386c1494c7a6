/* Per-vertex lighting (GL 1.5 2.14) in fixed point: the light, material and light-model
 * state, normals and the normal matrix, and the lit colour of each vertex of a triangle.
 * Vectors carry FX_LV_FRAC (24) fraction bits; the ranges and error bounds are in
 * docs/lighting.md, measured by tests/unit/test_light.c. */
#include <string.h>
#include "fx_internal.h"
#include "fx_xform.h"

#if FX_CFG_LIGHTING

/* fx_lighting.color_material_mode */
#define CM_AMBIENT 0
#define CM_DIFFUSE 1
#define CM_SPECULAR 2
#define CM_EMISSION 3
#define CM_AMBIENT_AND_DIFFUSE 4

#define LV_ONE ((int32_t)1 << FX_LV_FRAC)
#define COS_ONE ((int32_t)1 << 30)          /* fx_light_source.spot_cos */
#define SPOT_NONE FX_FIXED(180)
#define MAX_EXPONENT FX_FIXED(128)          /* spot exponent and shininess, as GL */
#define MAX_CUTOFF FX_FIXED(90)
/* Colours are summed with PRODUCT_FRAC fraction bits (2^-20 rounding per term instead of
 * S15.16's 2^-16).  Light times material colours are held to +-1024 and lighting
 * factors (attenuation times spot times n.L or the specular power) to 128 (INT32_MAX
 * with FX_LV_FRAC bits), so a term stays below 2^61 before its shift and the sum of all
 * of them in int64 (docs/lighting.md: where either bound can show). */
#define PRODUCT_FRAC 20
#define PRODUCT_MAX ((int64_t)1024 << PRODUCT_FRAC)
/* An attenuation denominator at or above 2^40 (S15.16: 2^56) gives att 0: the light's
 * contribution would be below 2^-40 of its colour. */
#define DENOM_MAX ((uint64_t)1 << 56)

/* ---- fixed-point helpers ------------------------------------------------------------ */

static unsigned fx_bits64(uint64_t v)
{
    return v >> 32 ? 32u + fx_bits32((uint32_t)(v >> 32)) : fx_bits32((uint32_t)v);
}

static uint64_t fx_magnitude64(int64_t v)
{
    return v < 0 ? 0u - (uint64_t)v : (uint64_t)v;
}

/* v (components below 2^62 in magnitude, any common scale) as a unit vector with
 * FX_LV_FRAC bits.  Returns |v| in v's units, or 0 for the zero vector (out is then
 * zero too).  v is first brought to a largest component in [2^29, 2^30), so the length
 * keeps 29 significant bits however large or small v is. */
static uint64_t fx_unit_length(const int64_t v[3], int32_t out[3])
{
    int64_t w[3];
    uint64_t top = 0, sum = 0;
    uint32_t len;
    int shift;
    unsigned k;
    for (k = 0; k < 3; k++)
        if (fx_magnitude64(v[k]) > top) top = fx_magnitude64(v[k]);
    if (top == 0) {
        out[0] = out[1] = out[2] = 0;
        return 0;
    }
    shift = (int)fx_bits64(top) - 30;
    for (k = 0; k < 3; k++) {
        w[k] = shift >= 0 ? fx_shr64(v[k], (unsigned)shift) : v[k] * ((int64_t)1 << -shift);
        sum += (uint64_t)(w[k] * w[k]);      /* each below 2^60 */
    }
    len = fx_isqrt64(sum);                  /* at least 2^29 - 1 */
    for (k = 0; k < 3; k++)
        out[k] = (int32_t)fx_div_round64(w[k] * LV_ONE, (int64_t)len);
    return shift >= 0 ? (uint64_t)len << shift : (uint64_t)len >> -shift;
}

void fx_unit_vector(const int64_t v[3], int32_t out[3])
{
    (void)fx_unit_length(v, out);
}

/* Dot product of FX_LV_FRAC vectors whose components stay below 2^31 and 2^25 (one of
 * them unit length), so the sum is below 2^57. */
static int64_t fx_dot(const int32_t a[3], const int32_t b[3])
{
    int64_t s = (int64_t)a[0] * b[0] + (int64_t)a[1] * b[1] + (int64_t)a[2] * b[2];
    return fx_shr64(s, FX_LV_FRAC);
}

static int32_t fx_cap_factor(int64_t v)
{
    return fx_clamp64(v, 0, INT32_MAX);
}

/* 2^(2^-i) for i = 1..24, 2^30 == 1: the factors of 2^f bit by bit. */
static const uint32_t fx_exp2_bits[24] = {
    1518500250u, 1276901417u, 1170923762u, 1121280436u, 1097253708u, 1085434106u,
    1079572136u, 1076653033u, 1075196443u, 1074468888u, 1074105294u, 1073923544u,
    1073832680u, 1073787251u, 1073764537u, 1073753181u, 1073747502u, 1073744663u,
    1073743244u, 1073742534u, 1073742179u, 1073742001u, 1073741913u, 1073741868u,
};

/* log2 of x / 2^FX_LV_FRAC (x > 0) with LOG_FRAC fraction bits, in [-24, 7]: the
 * integer part from x's length, the fraction bit by bit from the mantissa m in [1, 2)
 * (2^30 == 1): squaring m doubles its logarithm, whose next bit is 1 when m^2 reaches
 * 2.  Each squaring rounds down by under 2^-30, which moves the result by under 2^-29. */
#define LOG_FRAC 30
static int64_t fx_log2_lv(uint32_t x)
{
    unsigned b = fx_bits32(x), i;            /* 1..31: x is a positive int32 */
    int64_t result = ((int64_t)b - 1 - FX_LV_FRAC) * ((int64_t)1 << LOG_FRAC);
    uint64_t m = (uint64_t)x << (31u - b);   /* [2^30, 2^31) */
    for (i = 1; i <= LOG_FRAC; i++) {
        m = (m * m) >> 30;                   /* below 2^32 */
        if (m >= ((uint64_t)1 << 31)) {
            m >>= 1;
            result += (int64_t)1 << (LOG_FRAC - i);
        }
    }
    return result;
}

/* 2^(y / 2^24) with FX_LV_FRAC bits: INT32_MAX from 128 up, 0 below 2^-26; the fraction
 * as the product of exp2_bits over its set bits (each product rounded: within 2^-25
 * relative in all). */
static int32_t fx_exp2_lv(int64_t y)
{
    int64_t n = fx_shr64(y, 24);
    uint32_t f = (uint32_t)(y - n * LV_ONE), i;
    uint64_t r = (uint64_t)1 << 30;
    unsigned shift;
    if (n >= 7) return INT32_MAX;
    if (n < -26) return 0;
    for (i = 1; i <= 24; i++)
        if (f & ((uint32_t)1 << (24u - i)))
            r = (r * fx_exp2_bits[i - 1] + ((uint64_t)1 << 29)) >> 30;   /* r < 2^31 */
    shift = (unsigned)(6 - n);               /* 0..32 */
    if (shift > 0) r = (r + ((uint64_t)1 << (shift - 1))) >> shift;
    return r > INT32_MAX ? INT32_MAX : (int32_t)r;
}

/* x^e for x >= 0 (FX_LV_FRAC bits) and e in [0, 128] (S15.16), as 2^(e log2 x); x^0 is
 * 1, as GL's LIT gives with shininess 0.  Within 2.5e-7, and 1e-6 relative from 1/16 up
 * (docs/lighting.md). */
int32_t fx_light_pow(int32_t x, fx_fixed e)
{
    if (e == 0) return LV_ONE;
    if (x <= 0) return 0;
    /* e (S15.16, up to 2^23) times log2 x (below 2^35): below 2^58 */
    return fx_exp2_lv(fx_shr64((int64_t)e * fx_log2_lv((uint32_t)x), 16 + LOG_FRAC - 24));
}

/* ---- state -------------------------------------------------------------------------- */

static void fx_set4(fx_fixed d[4], fx_fixed a, fx_fixed b, fx_fixed c, fx_fixed e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

void fx_light_init(fx_context *ctx)
{
    fx_lighting *l = &ctx->lighting;
    const fx_fixed grey2 = FX_ONE / 5, grey8 = FX_ONE * 4 / 5;   /* 0.2, 0.8 */
    uint32_t i;
    for (i = 0; i < FX_MAX_LIGHTS; i++) {
        fx_light_source *s = &l->light[i];
        fx_fixed c = i == 0 ? FX_ONE : 0;
        fx_set4(s->ambient, 0, 0, 0, FX_ONE);
        fx_set4(s->diffuse, c, c, c, FX_ONE);
        fx_set4(s->specular, c, c, c, FX_ONE);
        fx_set4(s->position, 0, 0, FX_ONE, 0);
        s->spot_direction[0] = s->spot_direction[1] = 0;
        s->spot_direction[2] = -FX_ONE;
        s->spot_exponent = 0;
        s->spot_cutoff = SPOT_NONE;
        s->spot_cos = -COS_ONE;
        s->attenuation[0] = FX_ONE;
        s->attenuation[1] = s->attenuation[2] = 0;
    }
    for (i = 0; i < 2; i++) {
        fx_material_face *m = &l->material[i];
        fx_set4(m->ambient, grey2, grey2, grey2, FX_ONE);
        fx_set4(m->diffuse, grey8, grey8, grey8, FX_ONE);
        fx_set4(m->specular, 0, 0, 0, FX_ONE);
        fx_set4(m->emission, 0, 0, 0, FX_ONE);
        m->shininess = 0;
    }
    fx_set4(l->model_ambient, grey2, grey2, grey2, FX_ONE);
    l->current_normal[0] = l->current_normal[1] = 0;
    l->current_normal[2] = FX_ONE;
    l->color_material_faces = 3;
    l->color_material_mode = CM_AMBIENT_AND_DIFFUSE;
}

int fx_light_enable(fx_context *ctx, fx_enum cap, int on)
{
    fx_lighting *l = &ctx->lighting;
    uint8_t v = on != 0;
    if (cap >= FX_LIGHT0 && cap <= FX_LIGHT7) {
        uint8_t bit = (uint8_t)(1u << ((uint32_t)cap - (uint32_t)FX_LIGHT0));
        l->lights = (uint8_t)(v ? l->lights | bit : l->lights & ~bit);
        return 1;
    }
    switch (cap) {
    case FX_LIGHTING: l->enabled = v; return 1;
    case FX_COLOR_MATERIAL: l->color_material = v; return 1;
    case FX_NORMALIZE: l->normalize = v; return 1;
    case FX_RESCALE_NORMAL: l->rescale_normal = v; return 1;
    default: return 0;
    }
}

static fx_light_source *fx_light_of(fx_context *ctx, fx_enum light)
{
    if (light < FX_LIGHT0 || light > FX_LIGHT7) return NULL;
    return &ctx->lighting.light[(uint32_t)light - (uint32_t)FX_LIGHT0];
}

/* The modelview at the call moves positions (w as given) and, as a direction (w 0),
 * the spot direction, as glLight does. */
static void fx_to_eye(const fx_context *ctx, const fx_fixed v[4], fx_fixed out[4])
{
    const fx_matrix_stack *mv = &ctx->modelview;
    fx_pmat_apply(mv->m[mv->top], mv->shift[mv->top], v, out, NULL);
}

static int fx_scalar_valid(fx_enum pname, fx_fixed v)
{
    switch (pname) {
    case FX_SPOT_EXPONENT: return v >= 0 && v <= MAX_EXPONENT;
    case FX_SPOT_CUTOFF: return (v >= 0 && v <= MAX_CUTOFF) || v == SPOT_NONE;
    default: return v >= 0;   /* attenuation */
    }
}

void fx_light(fx_context *ctx, fx_enum light, fx_enum pname, const fx_fixed *params)
{
    fx_light_source *s;
    if (ctx == NULL) return;
    s = fx_light_of(ctx, light);
    if (s == NULL || pname < FX_AMBIENT || pname > FX_QUADRATIC_ATTENUATION) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (params == NULL || (pname >= FX_SPOT_EXPONENT && !fx_scalar_valid(pname, params[0]))) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    switch (pname) {
    case FX_AMBIENT: memcpy(s->ambient, params, sizeof s->ambient); break;
    case FX_DIFFUSE: memcpy(s->diffuse, params, sizeof s->diffuse); break;
    case FX_SPECULAR: memcpy(s->specular, params, sizeof s->specular); break;
    case FX_POSITION: fx_to_eye(ctx, params, s->position); break;
    case FX_SPOT_DIRECTION: {
        fx_fixed d[4], e[4];
        memcpy(d, params, 3 * sizeof d[0]);
        d[3] = 0;
        fx_to_eye(ctx, d, e);
        memcpy(s->spot_direction, e, sizeof s->spot_direction);
        break;
    }
    case FX_SPOT_EXPONENT: s->spot_exponent = params[0]; break;
    case FX_SPOT_CUTOFF: {
        int32_t sine;
        s->spot_cutoff = params[0];
        if (params[0] == SPOT_NONE) s->spot_cos = -COS_ONE;
        else fx_sin_cos(params[0], &sine, &s->spot_cos);
        break;
    }
    default: s->attenuation[pname - FX_CONSTANT_ATTENUATION] = params[0]; break;
    }
}

void fx_get_light(fx_context *ctx, fx_enum light, fx_enum pname, fx_fixed *params)
{
    const fx_light_source *s;
    if (ctx == NULL) return;
    s = fx_light_of(ctx, light);
    if (s == NULL || pname < FX_AMBIENT || pname > FX_QUADRATIC_ATTENUATION) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (params == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    switch (pname) {
    case FX_AMBIENT: memcpy(params, s->ambient, sizeof s->ambient); break;
    case FX_DIFFUSE: memcpy(params, s->diffuse, sizeof s->diffuse); break;
    case FX_SPECULAR: memcpy(params, s->specular, sizeof s->specular); break;
    case FX_POSITION: memcpy(params, s->position, sizeof s->position); break;
    case FX_SPOT_DIRECTION: memcpy(params, s->spot_direction, sizeof s->spot_direction); break;
    case FX_SPOT_EXPONENT: params[0] = s->spot_exponent; break;
    case FX_SPOT_CUTOFF: params[0] = s->spot_cutoff; break;
    default: params[0] = s->attenuation[pname - FX_CONSTANT_ATTENUATION]; break;
    }
}

/* Bit 0 front, bit 1 back; 0 for an invalid face. */
static uint8_t fx_face_bits(fx_enum face)
{
    switch (face) {
    case FX_FRONT: return 1;
    case FX_BACK: return 2;
    case FX_FRONT_AND_BACK: return 3;
    default: return 0;
    }
}

static int fx_material_pname(fx_enum pname)
{
    return (pname >= FX_AMBIENT && pname <= FX_SPECULAR) || pname == FX_EMISSION ||
           pname == FX_SHININESS || pname == FX_AMBIENT_AND_DIFFUSE;
}

static void fx_set_material(fx_material_face *m, fx_enum pname, const fx_fixed *params)
{
    size_t colour = 4 * sizeof params[0];
    switch (pname) {
    case FX_AMBIENT: memcpy(m->ambient, params, colour); break;
    case FX_DIFFUSE: memcpy(m->diffuse, params, colour); break;
    case FX_SPECULAR: memcpy(m->specular, params, colour); break;
    case FX_EMISSION: memcpy(m->emission, params, colour); break;
    case FX_SHININESS: m->shininess = params[0]; break;
    default:
        memcpy(m->ambient, params, colour);
        memcpy(m->diffuse, params, colour);
        break;
    }
}

void fx_material(fx_context *ctx, fx_enum face, fx_enum pname, const fx_fixed *params)
{
    uint8_t faces = fx_face_bits(face), f;
    if (ctx == NULL) return;
    if (faces == 0 || !fx_material_pname(pname)) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (params == NULL ||
        (pname == FX_SHININESS && (params[0] < 0 || params[0] > MAX_EXPONENT))) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    for (f = 0; f < 2; f++)
        if (faces & (1u << f)) fx_set_material(&ctx->lighting.material[f], pname, params);
}

void fx_get_material(fx_context *ctx, fx_enum face, fx_enum pname, fx_fixed *params)
{
    const fx_material_face *m;
    size_t colour = 4 * sizeof params[0];
    if (ctx == NULL) return;
    if ((face != FX_FRONT && face != FX_BACK) || !fx_material_pname(pname) ||
        pname == FX_AMBIENT_AND_DIFFUSE) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (params == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    m = &ctx->lighting.material[face == FX_BACK];
    switch (pname) {
    case FX_AMBIENT: memcpy(params, m->ambient, colour); break;
    case FX_DIFFUSE: memcpy(params, m->diffuse, colour); break;
    case FX_SPECULAR: memcpy(params, m->specular, colour); break;
    case FX_EMISSION: memcpy(params, m->emission, colour); break;
    default: params[0] = m->shininess; break;
    }
}

void fx_light_model(fx_context *ctx, fx_enum pname, const fx_fixed *params)
{
    fx_lighting *l;
    if (ctx == NULL) return;
    l = &ctx->lighting;
    if (pname != FX_LIGHT_MODEL_AMBIENT && pname != FX_LIGHT_MODEL_TWO_SIDE &&
        pname != FX_LIGHT_MODEL_LOCAL_VIEWER) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (params == NULL) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    if (pname == FX_LIGHT_MODEL_AMBIENT) memcpy(l->model_ambient, params, sizeof l->model_ambient);
    else if (pname == FX_LIGHT_MODEL_TWO_SIDE) l->two_side = params[0] != 0;
    else l->local_viewer = params[0] != 0;
}

void fx_color_material(fx_context *ctx, fx_enum face, fx_enum mode)
{
    uint8_t faces = fx_face_bits(face), m;
    if (ctx == NULL) return;
    switch (mode) {
    case FX_AMBIENT: m = CM_AMBIENT; break;
    case FX_DIFFUSE: m = CM_DIFFUSE; break;
    case FX_SPECULAR: m = CM_SPECULAR; break;
    case FX_EMISSION: m = CM_EMISSION; break;
    case FX_AMBIENT_AND_DIFFUSE: m = CM_AMBIENT_AND_DIFFUSE; break;
    default: faces = 0; m = 0; break;
    }
    if (faces == 0) {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    ctx->lighting.color_material_faces = faces;
    ctx->lighting.color_material_mode = m;
}

void fx_normal(fx_context *ctx, fx_fixed nx, fx_fixed ny, fx_fixed nz)
{
    if (ctx == NULL) return;
    ctx->lighting.current_normal[0] = nx;
    ctx->lighting.current_normal[1] = ny;
    ctx->lighting.current_normal[2] = nz;
}

void fx_normal_array(fx_context *ctx, fx_enum type, int32_t stride, uint32_t count,
                     fx_fixed scale, const void *pointer)
{
    fx_array *a;
    uint8_t t, bytes;
    if (ctx == NULL) return;
    if (type == FX_FIXED_TYPE) { t = FX_ARRAY_FIXED; bytes = 4; }
    else if (type == FX_SHORT) { t = FX_ARRAY_SHORT; bytes = 2; }
    else if (type == FX_BYTE) { t = FX_ARRAY_BYTE; bytes = 1; }
    else {
        fx_set_error(ctx, FX_INVALID_ENUM);
        return;
    }
    if (stride < 0) {
        fx_set_error(ctx, FX_INVALID_VALUE);
        return;
    }
    a = &ctx->normal_array;
    memset(a, 0, sizeof *a);
    if (pointer == NULL) return;
    a->pointer = pointer;
    a->count = count;
    a->stride = stride != 0 ? stride : 3 * bytes;
    a->scale = scale;
    a->size = 3;
    a->type = t;
}

/* ---- the draw: the normal matrix and the lights' vectors ----------------------------- */

/* The int64 values v[9] (all times 2^exp) as int32 mantissas below 2^30 with one shift:
 * v = normal_matrix * 2^-normal_shift. */
static void fx_set_normal_matrix(fx_light_work *w, const int64_t v[9], int exp)
{
    uint64_t top = 0;
    int shift;
    unsigned k;
    for (k = 0; k < 9; k++)
        if (fx_magnitude64(v[k]) > top) top = fx_magnitude64(v[k]);
    shift = top == 0 ? 0 : (int)fx_bits64(top) - 30;
    for (k = 0; k < 9; k++)
        w->normal_matrix[k] = (int32_t)(shift >= 0 ? fx_shr64(v[k], (unsigned)shift)
                                                   : v[k] * ((int64_t)1 << -shift));
    w->normal_shift = (int16_t)-(exp + shift);
}

/* The inverse transpose N of the modelview's upper 3x3 A from the stack's mantissas
 * (A_ij = m[4 j + i] 2^-(16 + sh_j)), so scaled models keep their precision: N = cof(A) /
 * det(A).  Each column's mantissas are first brought to [2^29, 2^30) (a_ij = A_ij
 * 2^e_j), so the cofactors stay below 2^61; the cofactor of (i, j) is made of the two
 * other columns, so N_ij = (cof_ij / D) 2^e_j with D = det(a).  D is summed from the
 * cofactors shifted by cs (below 2^31) and brought to [2^30, 2^31) (dshift), the
 * cofactors up to [2^60, 2^61) (up) before dividing: each quotient q keeps 30
 * significant bits and N_ij = q_ij 2^(e_j - cs - dshift - up).  A singular matrix
 * gives N = I. */
static void fx_normal_matrix(const fx_context *ctx, fx_light_work *w)
{
    const fx_matrix_stack *mv = &ctx->modelview;
    const fx_fixed *m = mv->m[mv->top];
    const int8_t *sh = mv->shift[mv->top];
    int64_t a[3][3], cof[9], v[9], det = 0;
    uint64_t top = 0;
    int e[3], cs, dshift, up, col_exp[3], exp;
    unsigned i, j;
    for (j = 0; j < 3; j++) {
        uint64_t col_top = 0;
        int s;
        for (i = 0; i < 3; i++)
            if (fx_magnitude64(m[4 * j + i]) > col_top) col_top = fx_magnitude64(m[4 * j + i]);
        s = (int)fx_bits64(col_top) - 30;
        for (i = 0; i < 3; i++)
            a[i][j] = s >= 0 ? fx_shr32(m[4 * j + i], (unsigned)s)
                             : (int64_t)m[4 * j + i] * ((int64_t)1 << -s);
        e[j] = 16 + sh[j] - s;
    }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            unsigned i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            cof[3 * i + j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
            if (fx_magnitude64(cof[3 * i + j]) > top) top = fx_magnitude64(cof[3 * i + j]);
        }
    cs = (int)fx_bits64(top) > 31 ? (int)fx_bits64(top) - 31 : 0;
    for (j = 0; j < 3; j++)
        det += a[0][j] * fx_shr64(cof[j], (unsigned)cs);   /* each below 2^61 */
    if (det == 0) {
        memset(v, 0, sizeof v);
        v[0] = v[4] = v[8] = 1;
        fx_set_normal_matrix(w, v, 0);
        return;
    }
    dshift = (int)fx_bits64(fx_magnitude64(det)) - 31;
    det = dshift >= 0 ? fx_shr64(det, (unsigned)dshift) : det * ((int64_t)1 << -dshift);
    up = 61 - (int)fx_bits64(top);
    for (j = 0; j < 3; j++)
        col_exp[j] = e[j] - cs - dshift - up;
    exp = col_exp[0] > col_exp[1] ? col_exp[0] : col_exp[1];
    if (col_exp[2] > exp) exp = col_exp[2];
    for (i = 0; i < 9; i++) {
        int down = exp - col_exp[i % 3];
        int64_t q = fx_div_round64(cof[i] * ((int64_t)1 << up), det);   /* below 2^31 */
        v[i] = down >= 63 ? 0 : fx_shr64(q, (unsigned)down);
    }
    fx_set_normal_matrix(w, v, exp);
}

/* RESCALE_NORMAL: N divided by the length of its third column (the inverse's third
 * row, GL 1.5 2.11.3), a ratio of N's own entries. */
static void fx_rescale_normal_matrix(fx_light_work *w)
{
    int64_t v[9];
    uint64_t sum = 0;
    uint32_t len;
    unsigned k;
    for (k = 2; k < 9; k += 3)
        sum += (uint64_t)((int64_t)w->normal_matrix[k] * w->normal_matrix[k]);
    len = fx_isqrt64(sum);
    if (len == 0) return;
    for (k = 0; k < 9; k++)
        v[k] = fx_div_round64((int64_t)w->normal_matrix[k] * ((int64_t)1 << 30), (int64_t)len);
    fx_set_normal_matrix(w, v, -30);
}

static int fx_sphere_map_used(const fx_context *ctx)
{
    uint32_t u, k;
    for (u = 0; u < FX_TEXTURE_UNITS; u++)
        for (k = 0; k < 2; k++)
            if ((ctx->texgen[u].enabled & (1u << k)) && ctx->texgen[u].mode[k] == FX_TEXGEN_SPHERE)
                return 1;
    return 0;
}

/* The unit vectors of each enabled light that do not depend on the vertex. */
static void fx_light_vectors(const fx_context *ctx, fx_light_work *w)
{
    const fx_lighting *l = &ctx->lighting;
    uint32_t i, k;
    for (i = 0; i < FX_MAX_LIGHTS; i++) {
        const fx_light_source *s = &l->light[i];
        int64_t v[3];
        if (!(l->lights & (1u << i))) continue;
        for (k = 0; k < 3; k++) v[k] = s->spot_direction[k];
        fx_unit_vector(v, w->spot[i]);
        if (s->position[3] != 0) continue;
        for (k = 0; k < 3; k++) v[k] = s->position[k];
        fx_unit_vector(v, w->direction[i]);
        for (k = 0; k < 3; k++) v[k] = w->direction[i][k];
        v[2] += LV_ONE;
        fx_unit_vector(v, w->half[i]);
    }
}

void fx_light_begin(fx_context *ctx)
{
    fx_light_work *w = &ctx->light_work;
    const fx_lighting *l = &ctx->lighting;
    w->lighting = l->enabled;
    w->normals = (uint8_t)(l->enabled || fx_sphere_map_used(ctx));
    if (!w->normals) return;
    fx_normal_matrix(ctx, w);
    if (l->rescale_normal && !l->normalize) fx_rescale_normal_matrix(w);
    if (w->lighting) fx_light_vectors(ctx, w);
}

uint32_t fx_light_array_count(const fx_context *ctx)
{
    return ctx->normal_array.type != 0 ? ctx->normal_array.count : UINT32_MAX;
}

/* ---- per vertex ---------------------------------------------------------------------- */

static void fx_fetch_normal(const fx_context *ctx, uint32_t element, fx_fixed n[3])
{
    const fx_array *a = &ctx->normal_array;
    const uint8_t *src;
    unsigned k;
    if (a->type == 0) {
        memcpy(n, ctx->lighting.current_normal, 3 * sizeof n[0]);
        return;
    }
    src = (const uint8_t *)a->pointer + (size_t)element * (size_t)a->stride;
    if (a->type == FX_ARRAY_FIXED) {
        memcpy(n, src, 3 * sizeof n[0]);
    } else if (a->type == FX_ARRAY_SHORT) {
        int16_t s[3];
        memcpy(s, src, sizeof s);
        for (k = 0; k < 3; k++) n[k] = fx_sat32((int64_t)s[k] * a->scale);
    } else {
        int8_t b[3];
        memcpy(b, src, sizeof b);
        for (k = 0; k < 3; k++) n[k] = fx_sat32((int64_t)b[k] * a->scale);
    }
}

/* The eye normal of an element with FX_LV_FRAC bits: N n (products below 2^61, exact in
 * int64), made unit length with NORMALIZE, else shifted to FX_LV_FRAC bits; a normal
 * longer than 128 is shortened to fit, keeping its direction (docs/lighting.md). */
void fx_eye_normal(const fx_context *ctx, uint32_t element, int32_t out[3])
{
    const fx_light_work *w = &ctx->light_work;
    fx_fixed n[3];
    int64_t e[3];
    uint64_t top = 0;
    int shift;
    unsigned i;
    fx_fetch_normal(ctx, element, n);
    for (i = 0; i < 3; i++) {
        const int32_t *row = &w->normal_matrix[3 * i];
        e[i] = (int64_t)row[0] * n[0] + (int64_t)row[1] * n[1] + (int64_t)row[2] * n[2];
        if (fx_magnitude64(e[i]) > top) top = fx_magnitude64(e[i]);
    }
    if (ctx->lighting.normalize) {
        fx_unit_vector(e, out);
        return;
    }
    /* e carries 16 + normal_shift fraction bits */
    shift = 16 + w->normal_shift - FX_LV_FRAC;
    if (top != 0 && (int)fx_bits64(top) - shift > 31) shift = (int)fx_bits64(top) - 31;
    for (i = 0; i < 3; i++) {
        if (shift >= 63) out[i] = 0;
        else if (shift >= 0) out[i] = (int32_t)fx_shr64(e[i], (unsigned)shift);
        else out[i] = (int32_t)(e[i] * ((int64_t)1 << -shift));
    }
}

/* A material colour, or the vertex colour where COLOR_MATERIAL stands for it. */
typedef struct fx_face_material {
    const fx_fixed *ambient, *diffuse, *specular, *emission;
    fx_fixed shininess;
} fx_face_material;

static void fx_material_of(const fx_lighting *l, uint32_t face, const fx_fixed *vertex_color,
                        fx_face_material *m)
{
    const fx_material_face *f = &l->material[face];
    m->ambient = f->ambient;
    m->diffuse = f->diffuse;
    m->specular = f->specular;
    m->emission = f->emission;
    m->shininess = f->shininess;
    if (!l->color_material || !(l->color_material_faces & (1u << face))) return;
    switch (l->color_material_mode) {
    case CM_AMBIENT: m->ambient = vertex_color; break;
    case CM_DIFFUSE: m->diffuse = vertex_color; break;
    case CM_SPECULAR: m->specular = vertex_color; break;
    case CM_EMISSION: m->emission = vertex_color; break;
    default: m->ambient = m->diffuse = vertex_color; break;
    }
}

/* Light colour times material colour (S15.16 each) with PRODUCT_FRAC bits, held to
 * +-PRODUCT_MAX. */
static int64_t fx_product(fx_fixed a, fx_fixed b)
{
    const unsigned shift = 32 - PRODUCT_FRAC;
    int64_t p = fx_shr64((int64_t)a * b + ((int64_t)1 << (shift - 1)), shift);
    return p < -PRODUCT_MAX ? -PRODUCT_MAX : (p > PRODUCT_MAX ? PRODUCT_MAX : p);
}

/* acc += light colour * material colour * factor (FX_LV_FRAC bits) on r, g, b, with
 * PRODUCT_FRAC bits. */
static void fx_add_term(int64_t acc[3], const fx_fixed *light, const fx_fixed *mat, int32_t factor)
{
    unsigned c;
    if (factor == 0) return;
    for (c = 0; c < 3; c++)
        acc[c] += fx_shr64(fx_product(light[c], mat[c]) * factor, FX_LV_FRAC);
}

/* att = 1 / (k0 + k1 d + k2 d^2) with FX_LV_FRAC bits for distance d (S15.16, below
 * 2^33: eye coordinates are S15.16): the denominator in S15.16 in uint64, k1 d exactly (below 2^64), k2 d^2 where
 * it stays below 2^62; larger ones give att 0 (DENOM_MAX).  A zero denominator gives
 * the largest factor. */
static int32_t fx_attenuation(const fx_light_source *s, uint64_t d)
{
    uint64_t d2, denom, t2 = DENOM_MAX;
    uint32_t k2 = (uint32_t)s->attenuation[2];
    d2 = d < ((uint64_t)1 << 32) ? (d * d) >> 16 : (d >> 8) * (d >> 8);
    if (k2 == 0) t2 = 0;
    else if (fx_bits32(k2) + fx_bits64(d2) <= 62) t2 = ((uint64_t)k2 * d2) >> 16;
    denom = (uint64_t)(uint32_t)s->attenuation[0] + (((uint64_t)(uint32_t)s->attenuation[1] * d) >> 16);
    denom = denom >= DENOM_MAX || t2 >= DENOM_MAX ? DENOM_MAX : denom + t2;
    if (denom >= DENOM_MAX) return 0;
    if (denom == 0) return INT32_MAX;
    return fx_cap_factor((int64_t)((((uint64_t)1 << (16 + FX_LV_FRAC)) + denom / 2) / denom));
}

/* What one vertex needs of the draw for the lit colour. */
typedef struct fx_vertex_in {
    const fx_fixed *eye;
    int32_t n[3];           /* the eye normal, negated for a back face */
    int32_t eye_dir[3];     /* local viewer: unit vector from the eye to the vertex */
} fx_vertex_in;

/* Light i's ambient, diffuse and specular terms at the vertex, added to acc. */
static void fx_add_light(const fx_lighting *l, const fx_light_work *w, uint32_t i,
                      const fx_vertex_in *v, const fx_face_material *m, int64_t acc[3])
{
    const fx_light_source *s = &l->light[i];
    int32_t to_light[3], half[3], att = LV_ONE, diffuse, specular = 0;
    int64_t nl;
    unsigned k;
    if (s->position[3] == 0) {
        memcpy(to_light, w->direction[i], sizeof to_light);
    } else {
        int64_t vp[3];
        for (k = 0; k < 3; k++) vp[k] = (int64_t)s->position[k] - v->eye[k];
        att = fx_attenuation(s, fx_unit_length(vp, to_light));
    }
    if (s->spot_cutoff != SPOT_NONE) {
        int64_t sd = -fx_dot(to_light, w->spot[i]);
        /* outside the cone (GL: -L.s below cos cutoff) the light gives nothing */
        int32_t spot = sd * (1 << (30 - FX_LV_FRAC)) > s->spot_cos
                           ? fx_light_pow((int32_t)sd, s->spot_exponent) : 0;
        att = fx_cap_factor(fx_shr64((int64_t)att * spot, FX_LV_FRAC));
    }
    if (att == 0) return;
    fx_add_term(acc, s->ambient, m->ambient, att);
    nl = fx_dot(v->n, to_light);
    if (nl <= 0) return;
    diffuse = fx_cap_factor(fx_shr64((int64_t)att * fx_cap_factor(nl), FX_LV_FRAC));
    fx_add_term(acc, s->diffuse, m->diffuse, diffuse);
    if (m->shininess == 0) {
        specular = att;   /* n.h ^ 0 is 1 while n.L > 0, as GL's LIT */
    } else {
        int64_t h[3], nh;
        for (k = 0; k < 3; k++)
            h[k] = l->local_viewer ? (int64_t)to_light[k] - v->eye_dir[k]
                   : s->position[3] == 0 ? w->half[i][k] : to_light[k];
        if (!l->local_viewer && s->position[3] != 0) h[2] += LV_ONE;
        fx_unit_vector(h, half);
        nh = fx_dot(v->n, half);
        if (nh > 0)
            specular = fx_cap_factor(fx_shr64((int64_t)att *
                                           fx_light_pow(fx_cap_factor(nh), m->shininess),
                                           FX_LV_FRAC));
    }
    fx_add_term(acc, s->specular, m->specular, specular);
}

/* A colour channel with PRODUCT_FRAC bits clamped to [0, 1], in the pipeline's colour
 * units (1.0 is 255 << 16), rounded. */
static int32_t fx_to_pipeline(int64_t c)
{
    const int64_t one = (int64_t)1 << PRODUCT_FRAC;
    int64_t clamped = c < 0 ? 0 : (c > one ? one : c);
    return (int32_t)fx_shr64(clamped * 255 + ((int64_t)1 << (PRODUCT_FRAC - 17)), PRODUCT_FRAC - 16);
}

/* The lit colour of triangle corner k on `face`; rgba holds the vertex colour
 * (COLOR_MATERIAL's source) and receives the result. */
static void fx_light_corner(const fx_context *ctx, uint32_t k, uint32_t face, int32_t rgba[4])
{
    const fx_lighting *l = &ctx->lighting;
    const fx_light_work *w = &ctx->light_work;
    fx_fixed vertex_color[4];
    fx_face_material m;
    fx_vertex_in v;
    int64_t acc[3];
    uint32_t c, i;
    for (c = 0; c < 4; c++)   /* [0, 255 << 16] to [0, 1] in S15.16 */
        vertex_color[c] = (fx_fixed)(((int64_t)rgba[c] + 127) / 255);
    fx_material_of(l, face, vertex_color, &m);
    v.eye = w->eye[k];
    for (c = 0; c < 3; c++) v.n[c] = face ? -w->normal[k][c] : w->normal[k][c];
    if (l->local_viewer) {
        int64_t e[3];
        for (c = 0; c < 3; c++) e[c] = v.eye[c];
        fx_unit_vector(e, v.eye_dir);
    }
    for (c = 0; c < 3; c++)
        acc[c] = (int64_t)m.emission[c] * (1 << (PRODUCT_FRAC - 16)) +
                 fx_product(m.ambient[c], l->model_ambient[c]);
    for (i = 0; i < FX_MAX_LIGHTS; i++)
        if (l->lights & (1u << i)) fx_add_light(l, w, i, &v, &m, acc);
    for (c = 0; c < 3; c++) rgba[c] = fx_to_pipeline(acc[c]);
    rgba[3] = fx_to_pipeline((int64_t)m.diffuse[3] * (1 << (PRODUCT_FRAC - 16)));
}

/* 1 if the triangle faces back: the sign of det(x y w) of its clip positions is the
 * orientation of its visible part in window space (y up), w of any sign.  Each vertex's
 * row is scaled down (by a positive factor: the sign stays) to below 2^20, so the
 * six products stay below 2^61. */
static int fx_faces_back(const fx_clip_vertex tri[3], uint8_t front_ccw)
{
    int64_t r[3][3], det;
    unsigned k, c;
    for (k = 0; k < 3; k++) {
        uint32_t top = 0;
        unsigned down;
        const int32_t *p = &tri[k].a[FX_ATTR_POS];
        int32_t xyw[3];
        xyw[0] = p[0];
        xyw[1] = p[1];
        xyw[2] = p[3];
        for (c = 0; c < 3; c++) {
            uint32_t mag = xyw[c] < 0 ? 0u - (uint32_t)xyw[c] : (uint32_t)xyw[c];
            if (mag > top) top = mag;
        }
        down = fx_bits32(top) > 20 ? fx_bits32(top) - 20 : 0;
        for (c = 0; c < 3; c++) r[k][c] = fx_shr32(xyw[c], down);
    }
    det = r[0][0] * (r[1][1] * r[2][2] - r[2][1] * r[1][2]) -
          r[0][1] * (r[1][0] * r[2][2] - r[2][0] * r[1][2]) +
          r[0][2] * (r[1][0] * r[2][1] - r[2][0] * r[1][1]);
    if (det == 0) return 0;
    return (det > 0) != (front_ccw != 0);
}

void fx_light_triangle(const fx_context *ctx, fx_clip_vertex tri[3])
{
    uint32_t face = 0, k;
    if (ctx->lighting.two_side) face = (uint32_t)fx_faces_back(tri, ctx->state.front_ccw);
    /* flat shading takes the last vertex's colour only */
    for (k = ctx->state.shade_smooth ? 0 : 2; k < 3; k++)
        fx_light_corner(ctx, k, face, &tri[k].a[FX_ATTR_RGBA]);
}

#else /* FX_CFG_LIGHTING == 0: the calls report that the feature is not built */

void fx_light(fx_context *ctx, fx_enum light, fx_enum pname, const fx_fixed *params)
{
    (void)light; (void)pname; (void)params;
    fx_not_built(ctx);
}

void fx_get_light(fx_context *ctx, fx_enum light, fx_enum pname, fx_fixed *params)
{
    (void)light; (void)pname; (void)params;
    fx_not_built(ctx);
}

void fx_material(fx_context *ctx, fx_enum face, fx_enum pname, const fx_fixed *params)
{
    (void)face; (void)pname; (void)params;
    fx_not_built(ctx);
}

void fx_get_material(fx_context *ctx, fx_enum face, fx_enum pname, fx_fixed *params)
{
    (void)face; (void)pname; (void)params;
    fx_not_built(ctx);
}

void fx_light_model(fx_context *ctx, fx_enum pname, const fx_fixed *params)
{
    (void)pname; (void)params;
    fx_not_built(ctx);
}

void fx_color_material(fx_context *ctx, fx_enum face, fx_enum mode)
{
    (void)face; (void)mode;
    fx_not_built(ctx);
}

void fx_normal(fx_context *ctx, fx_fixed nx, fx_fixed ny, fx_fixed nz)
{
    (void)nx; (void)ny; (void)nz;
    fx_not_built(ctx);
}

void fx_normal_array(fx_context *ctx, fx_enum type, int32_t stride, uint32_t count,
                     fx_fixed scale, const void *pointer)
{
    (void)type; (void)stride; (void)count; (void)scale; (void)pointer;
    fx_not_built(ctx);
}

#endif
