/* The scene player: replays recorded fx_* call streams (embedded/fxp_scene.h) through the
 * public API only, hashes the buffers at every checkpoint and compares with the hash the
 * host recorded.  Runs the same on the host, under qemu-user and on bare metal: no libc
 * beyond memset, output through a callback. */
#ifndef FXP_PLAYER_H
#define FXP_PLAYER_H

#include <stdint.h>
#include "fixel.h"
#include "fxp_scene.h"
#include "fxp_fmt.h"

typedef void (*fxp_puts_fn)(const char *s);

typedef struct fxp_result {
    uint32_t scenes, checks, failed, skipped;
} fxp_result;

/* Replays every scene of the set.  ctx is the caller's context, arena the memory the
 * scenes' buffers and objects are carved from (4-byte aligned).  Prints one line per
 * checkpoint:  "fxp SCENE PASS HASH ok"  (or "MISMATCH want HASH"), a skipped scene as
 * "fxp SCENE skip ...", and a last "fxp done ..." line. */
void fxp_run_set(const fxp_scene_set *set, fx_context *ctx, void *arena, uint32_t arena_bytes,
                 fxp_puts_fn out, fxp_result *res);

/* Runs scene `index` once without output or checks (benchmarks); 0 when it ran. */
int fxp_run_quiet(const fxp_scene_set *set, uint32_t index, fx_context *ctx, void *arena,
                  uint32_t arena_bytes);


#endif
