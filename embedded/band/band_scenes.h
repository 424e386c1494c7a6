/* Two multi-pass scenes drawn through the public API only (docs/bands.md): the seed's
 * stencil mirror in four steps and two-sided z-fail shadow volumes.  Each call issues
 * the whole frame's work (clears included); the caller decides whether it goes straight
 * into full-frame buffers or is recorded between fx_frame_begin and fx_frame_end.
 * Frame: 320 x 240, a depth buffer and a stencil buffer (the mirror needs 1 plane, the
 * shadows 2 or more). */
#ifndef BAND_SCENES_H
#define BAND_SCENES_H

#include "fixel.h"

#define BAND_SCENE_W 320
#define BAND_SCENE_H 240

void band_scene_mirror(fx_context *ctx);
void band_scene_shadow(fx_context *ctx);

#endif
