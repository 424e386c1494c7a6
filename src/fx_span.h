/* The span table: the state key a draw is reduced to, and the specialised spans it
 * selects.  Read by draw.c (which picks a span once per draw), span.c and span_tex.c
 * (which instantiate them).
 *
 * PixelFlinger's shape: the fragment state that matters to a span is packed into one
 * key (FX_KEY_*); the key selects a specialised span from the case lists below; the
 * general span (span.c) handles every key and stands behind them.  Every specialised
 * span gives the same bytes as the general one (tests/unit/test_raster.c and
 * `make span-check` compare them).  A case list is written once here and expanded where
 * it is needed: into the per-format switch that calls the instances and into the
 * selection that finds a key's case. */
#ifndef FX_SPAN_H
#define FX_SPAN_H

#include "fx_internal.h"

/* The key (fx_raster.key). */
#define FX_KEY_FORMAT_MASK 0x0007u   /* colour format, 1..4 */
#define FX_KEY_DEPTH 0x0008u         /* depth test on with a depth buffer */
#define FX_KEY_DEPTH16 0x0010u       /* the depth buffer is 16-bit */
#define FX_KEY_DEPTH_WRITE 0x0020u
#define FX_KEY_FUNC_SHIFT 6          /* 3 bits: depth function */
#define FX_KEY_FULL_MASK 0x0200u     /* colour mask all on */
#define FX_KEY_VARYING 0x0400u       /* colour varies along spans */
#define FX_KEY_ALPHA 0x0800u         /* alpha test on */
#define FX_KEY_STENCIL 0x1000u       /* stencil test on with a stencil buffer */
#define FX_KEY_BLEND 0x2000u         /* blending on (and no logic op) */
#define FX_KEY_LOGIC 0x4000u         /* logic op on */
#define FX_KEY_TEXTURE 0x8000u       /* some unit samples */
#define FX_KEY_FOG 0x10000u          /* fog on */
#define FX_KEY_BLEND_SHIFT 17        /* 2 bits: blend class, FX_BLEND_* below */

/* Blend classes: no blending, and the two blend states with specialised spans:
 * SRC_ALPHA / ONE_MINUS_SRC_ALPHA and ONE / ONE, both with ADD on colour and alpha.  In
 * the case lists only: FX_BLEND_NO_COLOR, nothing reaches the colour buffer (colour mask
 * 0 and no alpha test), so the span does the stencil and depth tests alone. */
#define FX_BLEND_NONE 0u
#define FX_BLEND_OTHER 0u            /* in the key: blending on, no specialised span */
#define FX_BLEND_ALPHA 1u
#define FX_BLEND_ADDITIVE 2u
#define FX_BLEND_NO_COLOR 3u

/* Span kinds (fx_raster.span_kind) */
#define FX_SPAN_GENERAL 0
#define FX_SPAN_FILL 1
#define FX_SPAN_FAST 2
#define FX_SPAN_TEXTURED 3

/* Which specialised spans a build has (FX_CFG_FAST_SPANS, include/fixel.h): the size
 * builds keep the RGB565_BE fast spans only, the speed builds every format, the alpha
 * test and fog case, and the textured spans. */
#define FX_FAST_EXTRAS (FX_CFG_FAST_SPANS >= 2)
#define FX_FAST_TEXTURED (FX_CFG_FAST_SPANS >= 1 && FX_CFG_TEXTURE)
/* Fast spans built for speed (not -Os): they also get the row spans (span.c,
 * fx_span_rows) and the instances for runs divided per pixel, which at -Os cost the
 * other loops their registers. */
#if FX_CFG_FAST_SPANS >= 1 && !defined(__OPTIMIZE_SIZE__)
#define FX_FAST_SPEED 1
#else
#define FX_FAST_SPEED 0
#endif
#define FX_ROW_SPANS FX_FAST_SPEED

/* The fast spans (span.c's fx_span_fast), per colour format:
 * X(case name, depth bits, blend class, stencil test, extras).  depth bits 0: no depth
 * test; extras: the alpha test or fog on, with depth, stencil and blend read at run time
 * (one instance per format).  The size builds (FX_CFG_FAST_SPANS 1) keep the 2D and
 * 16-bit depth cases without additive blending, the stencil-only pass with D16
 * (shadow volumes, mirror masks) and SRC_ALPHA blending through the stencil with no
 * depth test (a mirror's tint, decals). */
#if FX_CFG_FAST_SPANS == 1
#define FX_FAST_PLAIN_CASES(X) \
    X(FX_FAST_OPAQUE, 0, FX_BLEND_NONE, 0, 0) \
    X(FX_FAST_BLEND, 0, FX_BLEND_ALPHA, 0, 0) \
    X(FX_FAST_D16, 16, FX_BLEND_NONE, 0, 0) \
    X(FX_FAST_D16_BLEND, 16, FX_BLEND_ALPHA, 0, 0)
#else
#define FX_FAST_PLAIN_CASES(X) \
    X(FX_FAST_OPAQUE, 0, FX_BLEND_NONE, 0, 0) \
    X(FX_FAST_BLEND, 0, FX_BLEND_ALPHA, 0, 0) \
    X(FX_FAST_ADD, 0, FX_BLEND_ADDITIVE, 0, 0) \
    X(FX_FAST_D16, 16, FX_BLEND_NONE, 0, 0) \
    X(FX_FAST_D16_BLEND, 16, FX_BLEND_ALPHA, 0, 0) \
    X(FX_FAST_D16_ADD, 16, FX_BLEND_ADDITIVE, 0, 0) \
    X(FX_FAST_D24, 24, FX_BLEND_NONE, 0, 0) \
    X(FX_FAST_D24_BLEND, 24, FX_BLEND_ALPHA, 0, 0) \
    X(FX_FAST_D24_ADD, 24, FX_BLEND_ADDITIVE, 0, 0) \
    X(FX_FAST_D16_NO_COLOR, 16, FX_BLEND_NO_COLOR, 0, 0) \
    X(FX_FAST_D24_NO_COLOR, 24, FX_BLEND_NO_COLOR, 0, 0)
#endif
#if FX_CFG_STENCIL && FX_CFG_FAST_SPANS == 1
#define FX_FAST_STENCIL_CASES(X) \
    X(FX_FAST_D16_STENCIL, 16, FX_BLEND_NONE, 1, 0) \
    X(FX_FAST_D16_STENCIL_ONLY, 16, FX_BLEND_NO_COLOR, 1, 0) \
    X(FX_FAST_STENCIL_BLEND, 0, FX_BLEND_ALPHA, 1, 0)
#elif FX_CFG_STENCIL
#define FX_FAST_STENCIL_CASES(X) \
    X(FX_FAST_D16_STENCIL, 16, FX_BLEND_NONE, 1, 0) \
    X(FX_FAST_D24_STENCIL, 24, FX_BLEND_NONE, 1, 0) \
    X(FX_FAST_STENCIL_ONLY, 0, FX_BLEND_NO_COLOR, 1, 0) \
    X(FX_FAST_D16_STENCIL_ONLY, 16, FX_BLEND_NO_COLOR, 1, 0) \
    X(FX_FAST_D24_STENCIL_ONLY, 24, FX_BLEND_NO_COLOR, 1, 0) \
    X(FX_FAST_STENCIL_BLEND, 0, FX_BLEND_ALPHA, 1, 0)
#else
#define FX_FAST_STENCIL_CASES(X)
#endif
#if FX_FAST_EXTRAS
#define FX_FAST_EXTRA_CASES(X) X(FX_FAST_EXTRAS_RUNTIME, 0, FX_BLEND_NONE, 0, 1)
#else
#define FX_FAST_EXTRA_CASES(X)
#endif
#define FX_FAST_CASES(X) FX_FAST_PLAIN_CASES(X) FX_FAST_STENCIL_CASES(X) FX_FAST_EXTRA_CASES(X)

/* The fast cases that also take runs divided per pixel (smooth colour under
 * perspective, fx_frag_run.persp): with depth, opaque, no extras; in their run-time
 * depth function instance only, so the others' loops carry no q. */
#define FX_FAST_PERSP(d, b, e) ((d) != 0 && (b) == FX_BLEND_NONE && !(e))

#define FX_CASE_NAME(name, d, b, s, e) name,
enum fx_fast_case { FX_FAST_CASES(FX_CASE_NAME) FX_FAST_CASE_COUNT };

/* The colour formats with fast spans in this build, and their count. */
#if FX_CFG_FAST_SPANS >= 2
#define FX_FAST_FORMATS 4
#elif FX_CFG_FAST_SPANS == 1
#define FX_FAST_FORMATS 1
#else
#define FX_FAST_FORMATS 0
#endif

/* The textured spans (span_tex.c's fx_span_tex), per colour format:
 * X(case name, texture format, filter).  The size builds keep RGB565 textures only. */
#define FX_TEX_RGBA8888 0u
#define FX_TEX_RGB565 1u
#if FX_CFG_FAST_SPANS == 1
#define FX_TEXTURED_CASES(X) \
    X(FX_TEXTURED_565_NEAREST, FX_TEX_RGB565, 0) \
    X(FX_TEXTURED_565_LINEAR, FX_TEX_RGB565, 1)
#else
#define FX_TEXTURED_CASES(X) \
    X(FX_TEXTURED_8888_NEAREST, FX_TEX_RGBA8888, 0) \
    X(FX_TEXTURED_8888_LINEAR, FX_TEX_RGBA8888, 1) \
    X(FX_TEXTURED_565_NEAREST, FX_TEX_RGB565, 0) \
    X(FX_TEXTURED_565_LINEAR, FX_TEX_RGB565, 1)
#endif
#define FX_TEX_CASE_NAME(name, f, l) name,
enum fx_textured_case { FX_TEXTURED_CASES(FX_TEX_CASE_NAME) FX_TEXTURED_CASE_COUNT };

/* The number of specialised span instances in this build: stated here only. */
#define FX_SPAN_INSTANCES \
    (FX_FAST_FORMATS * (FX_FAST_CASE_COUNT + (FX_FAST_TEXTURED ? FX_TEXTURED_CASE_COUNT : 0)))

/* span_stencil.c, in the host's speed builds: the run of a fast stencil case without
 * extras and not divided per pixel, its planes a byte at a time; 0 if the case is not
 * one of them (the template draws it). */
#define FX_HOST_STENCIL_SPANS (FX_HOST_SPEED && FX_CFG_STENCIL)
#if FX_HOST_STENCIL_SPANS
int fx_span_stencil(const fx_raster *r, const fx_frag_run *run);
#endif

#if FX_FAST_TEXTURED
/* span_tex.c: the textured case for the draw's texturing, or -1 when none handles it
 * (the key's other conditions are checked by the caller). */
int fx_textured_case(const fx_raster *r);
void fx_span_textured(const fx_raster *r, const fx_frag_run *run);
#endif

#endif
