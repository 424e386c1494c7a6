/* Scene tables: recorded fx_* call streams the player replays (docs/embedded.md).
 *
 * A scene is the recording of one host run (one pass file through tools/harness/render_fixel.cpp,
 * the code fixel-sim runs).  Its code is a stream of 32-bit words: an op (enum fxp_op,
 * generated from include/fixel.h), then that call's argument words.  Pointers travel as
 * indices: into the set's blob table (const data: vertices, indices, texels), into the
 * scene's RAM buffers (what fx_attach gets) or into its objects (fx_texture).
 * FXP_OP_CHECKPOINT carries a pass name, the error and the FNV-1a hash of every RAM
 * buffer that the host saw at that point (embedded/fxp_hash.h).
 */
#ifndef FXP_SCENE_H
#define FXP_SCENE_H

#include <stdint.h>
#include "fixel.h"
#include "fxp_api.h"

#define FXP_NONE 0xFFFFFFFFu       /* a NULL pointer argument */
#define FXP_MAX_OBJ_TYPES 4

#if defined(__GNUC__)
#define FXP_ALIGNED __attribute__((aligned(4)))
#else
#define FXP_ALIGNED
#endif

typedef struct fxp_slot {          /* a RAM buffer: fx_buffer_bytes(format, w, h) */
    uint16_t format, width, height;
} fxp_slot;

typedef struct fxp_scene {
    const char *name;
    const uint32_t *code;
    uint32_t code_words;
    const fxp_slot *slots;
    uint16_t slot_count;
    uint16_t objects[FXP_MAX_OBJ_TYPES];   /* objects of each type (FXP_OBJ_*) */
    const char *const *names;              /* checkpoint (pass) names */
    uint16_t name_count;
    uint32_t ram_bytes;                    /* arena the player needs (host sizes, an upper bound) */
} fxp_scene;

typedef struct fxp_scene_set {
    uint32_t fingerprint;                  /* FXP_API_FINGERPRINT of the recorder */
    const void *const *blobs;
    uint32_t blob_count;
    const fxp_scene *scenes;
    uint32_t scene_count;
} fxp_scene_set;

extern const fxp_scene_set fxp_set;

#endif
