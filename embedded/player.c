/* The scene player (player.h).  Public fixel.h API only. */
#include <string.h>
#include "player.h"
#include "fxp_hash.h"

#define LINE_MAX_CHARS 160

typedef struct fxp_line {
    char s[LINE_MAX_CHARS];
    uint32_t n;
} fxp_line;

static void line_add(fxp_line *l, const char *s)
{
    while (*s && l->n + 1 < LINE_MAX_CHARS)
        l->s[l->n++] = *s++;
    l->s[l->n] = 0;
}

static void line_hex(fxp_line *l, uint32_t v)
{
    char b[12];
    *fxp_fmt_hex(b, v) = 0;
    line_add(l, b);
}

static void line_dec(fxp_line *l, uint32_t v)
{
    char b[12];
    *fxp_fmt_dec(b, v) = 0;
    line_add(l, b);
}

static const uint32_t obj_sizes[FXP_OBJ_TYPES > 0 ? FXP_OBJ_TYPES : 1] = FXP_OBJ_SIZES;

typedef struct fxp_play {
    const fxp_scene_set *set;
    const fxp_scene *sc;
    fx_buffer *bufs;
    uint8_t *objs[FXP_MAX_OBJ_TYPES];
    fxp_puts_fn out;
    uint32_t checks, failed;
} fxp_play;

static uint32_t align4(uint32_t v)
{
    return (v + 3u) & ~3u;
}

static void say(const fxp_play *p, fxp_line *l)
{
    line_add(l, "\n");
    if (p->out)
        p->out(l->s);
}

static void mismatch(fxp_play *p, const char *what, uint32_t got, uint32_t want)
{
    fxp_line l = {{0}, 0};
    p->failed++;
    if (!p->out)
        return;
    line_add(&l, "fxp ");
    line_add(&l, p->sc->name);
    line_add(&l, " MISMATCH ");
    line_add(&l, what);
    line_add(&l, " got ");
    line_hex(&l, got);
    line_add(&l, " want ");
    line_hex(&l, want);
    say(p, &l);
}

static const void *blob(const fxp_play *p, uint32_t i)
{
    return i < p->set->blob_count ? p->set->blobs[i] : (const void *)0;
}

static void *object(const fxp_play *p, uint32_t type, uint32_t i)
{
    if (type >= FXP_MAX_OBJ_TYPES || i >= p->sc->objects[type])
        return (void *)0;
    return p->objs[type] + i * obj_sizes[type];
}

static const fx_buffer *target(const fxp_play *p, uint32_t i)
{
    return i < p->sc->slot_count ? &p->bufs[i] : (const fx_buffer *)0;
}

#define FXP_BLOB(i) blob(p, (i))
#define FXP_OBJ(type, i) object(p, FXP_OBJ_##type, (i))
#define FXP_TARGET(i) target(p, (i))
#define FXP_RET(call, expected, name)                                          \
    do {                                                                       \
        uint32_t got_ = (uint32_t)(int32_t)(call);                             \
        if (got_ != (expected))                                                \
            mismatch(p, name, got_, (expected));                               \
    } while (0)

/* Lays out the scene's buffers and objects in the arena; 0 if it does not fit. */
static int layout(fxp_play *p, void *arena, uint32_t arena_bytes)
{
    const fxp_scene *sc = p->sc;
    uint8_t *a = (uint8_t *)arena;
    uint32_t used = align4((uint32_t)(sc->slot_count * sizeof(fx_buffer))), i;
    if (sc->ram_bytes > arena_bytes || used > arena_bytes)
        return 0;
    memset(arena, 0, sc->ram_bytes);
    p->bufs = (fx_buffer *)arena;
    for (i = 0; i < sc->slot_count; i++) {
        const fxp_slot *s = &sc->slots[i];
        uint32_t bytes = fx_buffer_bytes((fx_format)s->format, s->width, s->height);
        if (bytes == 0 || used + align4(bytes) > arena_bytes)
            return 0;
        if (fx_buffer_init(&p->bufs[i], (fx_format)s->format, s->width, s->height, a + used,
                           bytes) != FX_NO_ERROR)
            return 0;
        used += align4(bytes);
    }
    for (i = 0; i < FXP_MAX_OBJ_TYPES; i++) {
        uint32_t bytes = i < FXP_OBJ_TYPES ? align4(sc->objects[i] * obj_sizes[i]) : 0;
        if (used + bytes > arena_bytes)
            return 0;
        p->objs[i] = a + used;
        used += bytes;
    }
    return 1;
}

static uint32_t hash_all(const fxp_play *p)
{
    uint32_t h = FXP_FNV_BASIS, i;
    for (i = 0; i < p->sc->slot_count; i++)
        h = fxp_hash_buffer(h, &p->bufs[i]);
    return h;
}

/* Executes the scene's code; returns 0 on a malformed stream. */
static int play(fxp_play *p, fx_context *ctx)
{
    const uint32_t *w = p->sc->code, *end = p->sc->code + p->sc->code_words;
    while (w < end) {
        uint32_t op = *w++;
        switch (op) {
        case FXP_OP_CHECKPOINT: {
            uint32_t name = w[0], err = (uint32_t)fx_get_error(ctx), h = hash_all(p);
            int ok = h == w[2] && err == w[1];
            p->checks++;
            if (!ok)
                p->failed++;
            if (p->out) {
                fxp_line l = {{0}, 0};
                line_add(&l, "fxp ");
                line_add(&l, p->sc->name);
                line_add(&l, " ");
                line_add(&l, name < p->sc->name_count ? p->sc->names[name] : "?");
                line_add(&l, " ");
                line_hex(&l, h);
                if (ok) {
                    line_add(&l, " ok");
                } else {
                    line_add(&l, " MISMATCH want ");
                    line_hex(&l, w[2]);
                    if (err != w[1]) {
                        line_add(&l, " error ");
                        line_dec(&l, err);
                        line_add(&l, " want ");
                        line_dec(&l, w[1]);
                    }
                }
                say(p, &l);
            }
            w += 3;
            break;
        }
#include "fxp_dispatch.inc"
        default:
            return 0;
        }
        if (w > end)
            return 0;
    }
    return 1;
}

void fxp_run_set(const fxp_scene_set *set, fx_context *ctx, void *arena, uint32_t arena_bytes,
                 fxp_puts_fn out, fxp_result *res)
{
    uint32_t i;
    fxp_line l = {{0}, 0};
    res->scenes = res->checks = res->failed = res->skipped = 0;
    if (set->fingerprint != FXP_API_FINGERPRINT) {
        line_add(&l, "fxp tables were recorded for another fixel.h: rebuild them");
        if (out) {
            line_add(&l, "\n");
            out(l.s);
        }
        res->failed = 1;
        return;
    }
    for (i = 0; i < set->scene_count; i++) {
        fxp_play p;
        memset(&p, 0, sizeof p);
        p.set = set;
        p.sc = &set->scenes[i];
        p.out = out;
        if (!layout(&p, arena, arena_bytes)) {
            l.n = 0;
            line_add(&l, "fxp ");
            line_add(&l, p.sc->name);
            line_add(&l, " skip needs ");
            line_dec(&l, p.sc->ram_bytes);
            line_add(&l, " bytes");
            say(&p, &l);
            res->skipped++;
            continue;
        }
        res->scenes++;
        if (!play(&p, ctx)) {
            l.n = 0;
            line_add(&l, "fxp ");
            line_add(&l, p.sc->name);
            line_add(&l, " MISMATCH malformed scene code");
            say(&p, &l);
            p.failed++;
        }
        res->checks += p.checks;
        res->failed += p.failed;
    }
    l.n = 0;
    line_add(&l, "fxp done scenes ");
    line_dec(&l, res->scenes);
    line_add(&l, " checks ");
    line_dec(&l, res->checks);
    line_add(&l, " failed ");
    line_dec(&l, res->failed);
    line_add(&l, " skipped ");
    line_dec(&l, res->skipped);
    line_add(&l, "\n");
    if (out)
        out(l.s);
}

int fxp_run_quiet(const fxp_scene_set *set, uint32_t index, fx_context *ctx, void *arena,
                  uint32_t arena_bytes)
{
    fxp_play p;
    if (index >= set->scene_count || set->fingerprint != FXP_API_FINGERPRINT)
        return 1;
    memset(&p, 0, sizeof p);
    p.set = set;
    p.sc = &set->scenes[index];
    if (!layout(&p, arena, arena_bytes))
        return 1;
    return play(&p, ctx) && p.failed == 0 ? 0 : 1;
}
