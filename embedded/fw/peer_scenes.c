/* Scene generation for the peer benchmark (peer_scenes.h): integer arithmetic only. */
#include "peer_scenes.h"

/* The integer mix the scene description uses for jitter and vertex colours. */
static uint32_t peer_mix(uint32_t a, uint32_t b)
{
    uint32_t h = (a * 0x9E3779B1u) ^ ((b + 0x7F4A7C15u) * 0x85EBCA77u);
    h = (h ^ (h >> 15)) * 0x2C1B3C6Du;
    return h ^ (h >> 12);
}

/* A colour channel from 32 to 255 (a packed 565 value is then never 0). */
static uint8_t peer_channel(uint32_t h)
{
    return (uint8_t)(h % 224u + 32u);
}

/* One window vertex from the description's integer values. */
static void put_vertex(fx_window_vertex *w, int32_t X, int32_t Y, int32_t z16, int32_t w256,
                       const uint8_t rgba[4], int32_t u256, int32_t v256)
{
    uint8_t *p = (uint8_t *)w;
    unsigned i;
    for (i = 0; i < sizeof *w; i++)
        p[i] = 0;
    w->x = X * FX_ONE + FX_ONE / 2;
    w->y = PEER_H * FX_ONE - (Y * FX_ONE + FX_ONE / 2);
    w->z = z16;                         /* z16 / 65536 */
    w->w = w256 * 256;                  /* w256 / 256 in S15.16 */
    for (i = 0; i < 4; i++)
        w->rgba[i] = rgba[i];
    w->tex[0][0] = u256 * 4;            /* u256 / (256 * 64) of the texture, S15.16 */
    w->tex[0][1] = v256 * 4;
    w->tex[0][3] = FX_ONE;
}

/* A quad's corners c0 c1 c2 c3 as the triangles (c0, c1, c2), (c0, c2, c3). */
static fx_window_vertex *put_quad(fx_window_vertex *out, const fx_window_vertex c[4])
{
    out[0] = c[0];
    out[1] = c[1];
    out[2] = c[2];
    out[3] = c[0];
    out[4] = c[2];
    out[5] = c[3];
    return out + 6;
}

/* The grid scenes: cols x rows cells over the screen (scaled by num/den for the set-up
 * variants), interior grid points moved by up to +-jit pixels, depth a plane per layer
 * 6000 nearer each layer. */
typedef struct grid_spec {
    int cols, rows, jit, layers;
    unsigned flags;
    int num, den;
} grid_spec;

static void grid_point(const grid_spec *g, int gi, int gj, int layer, fx_window_vertex *w)
{
    int32_t X = (int32_t)(gi * (PEER_W - 1) * g->num / (g->cols * g->den));
    int32_t Y = (int32_t)(gj * (PEER_H - 1) * g->num / (g->rows * g->den));
    uint8_t rgba[4];
    int interior = gi > 0 && gi < g->cols && gj > 0 && gj < g->rows;
    if (interior && g->jit > 0) {
        uint32_t h = peer_mix((uint32_t)gi, (uint32_t)gj), span = (uint32_t)(2 * g->jit + 1);
        X += (int32_t)(h % span) - g->jit;
        Y += (int32_t)((h >> 16) % span) - g->jit;
    }
    if (g->flags & PEER_SMOOTH) {
        uint32_t h = peer_mix((uint32_t)(7 * gi + layer), (uint32_t)(13 * gj + 1));
        rgba[0] = peer_channel(h);
        rgba[1] = peer_channel(h >> 8);
        rgba[2] = peer_channel(h >> 16);
    } else {
        rgba[0] = (uint8_t)(200 - 40 * layer);
        rgba[1] = (uint8_t)(100 + 30 * layer);
        rgba[2] = (uint8_t)(50 + 50 * layer);
    }
    rgba[3] = (uint8_t)((g->flags & PEER_BLEND) ? 96 + 32 * layer : 255);
    put_vertex(w, X, Y, 30000 + 40 * X + 30 * Y - 6000 * layer, 256, rgba, 64 * X, 64 * Y);
}

static int make_grid(peer_scene *s, const grid_spec *g, fx_window_vertex *store)
{
    fx_window_vertex *out = store, c[4];
    int layer, i, j;
    s->flags = g->flags;
    s->layers = g->layers;
    s->triangles = 2 * g->cols * g->rows;
    s->v = store;
    if (s->layers * s->triangles * 3 > PEER_MAX_VERTICES)
        return -1;
    for (layer = 0; layer < g->layers; layer++)
        for (j = 0; j < g->rows; j++)
            for (i = 0; i < g->cols; i++) {
                grid_point(g, i, j, layer, &c[0]);
                grid_point(g, i + 1, j, layer, &c[1]);
                grid_point(g, i + 1, j + 1, layer, &c[2]);
                grid_point(g, i, j + 1, layer, &c[3]);
                out = put_quad(out, c);
            }
    return 0;
}

/* The room: the screen's corners at w = 2 (w256 512), a back wall at w = 8 (2048)
 * from (120, 90) to (199, 149); floor, ceiling, left, right and back quads with texel
 * coordinates per corner.  Layer k multiplies every w by (10 - k) / 10: the same screen
 * triangles and perspective, nearer. */
static const int16_t room_corner[8][3] = {
    {0, 0, 512}, {319, 0, 512}, {319, 239, 512}, {0, 239, 512},             /* near */
    {120, 90, 2048}, {199, 90, 2048}, {199, 149, 2048}, {120, 149, 2048},   /* back */
};
static const struct {
    uint8_t corner[4];
    int16_t st[4][2];      /* texels (the texture repeats every 64) times 4 */
} room_wall[5] = {
    {{3, 2, 6, 7}, {{0, 0}, {256, 0}, {256, 384}, {0, 384}}},     /* floor */
    {{0, 4, 5, 1}, {{0, 0}, {0, 384}, {256, 384}, {256, 0}}},     /* ceiling */
    {{0, 3, 7, 4}, {{0, 0}, {0, 192}, {384, 192}, {384, 0}}},     /* left */
    {{1, 5, 6, 2}, {{0, 0}, {384, 0}, {384, 192}, {0, 192}}},     /* right */
    {{4, 7, 6, 5}, {{0, 0}, {0, 128}, {192, 128}, {192, 0}}},     /* back */
};

static int make_room(peer_scene *s, fx_window_vertex *store)
{
    static const uint8_t white[4] = {255, 255, 255, 255};
    fx_window_vertex *out = store, c[4];
    int layer, q, m;
    s->flags = PEER_DEPTH | PEER_TEXTURE;
    s->layers = 4;
    s->triangles = 10;
    s->v = store;
    for (layer = 0; layer < s->layers; layer++)
        for (q = 0; q < 5; q++) {
            for (m = 0; m < 4; m++) {
                const int16_t *p = room_corner[room_wall[q].corner[m]];
                int32_t w256 = p[2] * (10 - layer) / 10;
                int32_t z16 = 65535 - (int32_t)(65535u * 256u / (uint32_t)w256);
                put_vertex(&c[m], p[0], p[1], z16, w256, white, 64 * room_wall[q].st[m][0],
                           64 * room_wall[q].st[m][1]);
            }
            out = put_quad(out, c);
        }
    return 0;
}

static int same(const char *a, const char *b)
{
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

int peer_scene_make(peer_scene *s, const char *name, fx_window_vertex *store)
{
    static const struct {
        const char *name;
        grid_spec g;
    } grids[] = {
        {"a", {4, 3, 12, 4, 0, 1, 1}},
        {"b", {4, 3, 12, 4, PEER_DEPTH | PEER_SMOOTH, 1, 1}},
        {"d", {40, 40, 1, 2, PEER_DEPTH | PEER_SMOOTH, 1, 1}},
        {"d75", {40, 40, 1, 2, PEER_DEPTH | PEER_SMOOTH, 3, 4}},
        {"d50", {40, 40, 1, 2, PEER_DEPTH | PEER_SMOOTH, 1, 2}},
        {"e", {4, 3, 12, 4, PEER_SMOOTH | PEER_BLEND, 1, 1}},
    };
    unsigned i;
    s->name = name;
    if (same(name, "c"))
        return make_room(s, store);
    for (i = 0; i < sizeof grids / sizeof grids[0]; i++)
        if (same(name, grids[i].name))
            return make_grid(s, &grids[i].g, store);
    return -1;
}

/* An 8 x 8 checker of two colour ramps with a white diagonal in every tile.  Off the
 * diagonal a texel whose red and green are both 31 gets green 63 (white) as well. */
void peer_scene_texture(uint16_t *texels)
{
    uint32_t x, y;
    for (y = 0; y < PEER_TEX; y++)
        for (x = 0; x < PEER_TEX; x++) {
            uint32_t r, g, b;
            if (((x ^ y) >> 3) & 1u) {
                r = 31u - x / 4u;
                g = 16u + y / 2u;
                b = 4u;
            } else {
                r = 4u;
                g = 8u + x / 2u;
                b = 31u - y / 4u;
            }
            if ((x & 7u) == (y & 7u))
                r = g = b = 31u;
            if (r == 31u && g == 31u)
                g = 63u;
            texels[y * PEER_TEX + x] = (uint16_t)(r << 11 | g << 5 | b);
        }
}
