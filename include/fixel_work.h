/* Private: the types of fixel's working memory inside fx_context (fx_work).  They are
 * in a header only so that the caller can allocate the context; use the calls. */
#ifndef FIXEL_WORK_H
#define FIXEL_WORK_H

struct fx_context;

/* Window x and y of a vertex carry FX_VTX_FRAC fraction bits (S15.16 pixels): the
 * attributes are set up from them; coverage snaps them to 1/256 pixel (FX_SUBPIXEL_BITS). */
#define FX_VTX_FRAC 16
#define FX_SUBPIXEL_BITS 8

/* A vertex after clipping and the viewport transform: what the rasterizer consumes.
 * x, y in 1/2^FX_VTX_FRAC pixel (GL window coordinates, y up), within the guard band
 * (+-FX_GUARD_PIXELS, below 2^30 in these units) so setup products fit in int64;
 * z in [0, FX_Z_MAX]; w the clip-space w (S15.16, > 0) the attributes are interpolated
 * against; rgba in [0, FX_C_MAX]; tex the s, t, r, q of each unit after its texture
 * matrix (S15.16); fog the fog coordinate (eye distance, S15.16). */
typedef struct fx_vtx {
    int32_t x, y;
    int32_t z;
    int32_t w;
    int32_t rgba[4];
    int32_t tex[FX_TEXTURE_UNITS][4];
    int32_t fog;
} fx_vtx;

/* Spans are cut into runs of at most FX_RUN pixels whose attributes step linearly
 * between exactly evaluated ends. */
#define FX_RUN 16

/* Texture coordinates in texels of level 0 carry FX_UV_FRAC fraction bits; levels of
 * detail (log2 of the texel-to-pixel ratio) FX_LOD_FRAC. */
#define FX_UV_FRAC 16
#define FX_LOD_FRAC 8

/* A run of fragments on window row y: pixels x .. x + n - 1.  z is in units of the
 * depth buffer's LSB with FX_Z_FRAC fraction bits; colours are 8.16; u, v texel
 * coordinates of each enabled unit (stepped modulo 2^32, as z); fog the fog factor
 * (0.16).  Each value steps by its d after every pixel. */
typedef struct fx_frag_run {
    int32_t x, y, n;
    uint8_t back;           /* the triangle faces backwards (two-sided stencil) */
    /* persp: c (smooth colour), u and v hold the values times q (FX_PERSP_SHIFT, src/
     * fx_internal.h), which steps by dq, and each pixel divides (fx_persp_recip) */
    uint8_t persp;
    uint32_t q, dq;
    int32_t z, dz;
    int32_t c[4], dc[4];
    int32_t u[FX_TEXTURE_UNITS], du[FX_TEXTURE_UNITS];
    int32_t v[FX_TEXTURE_UNITS], dv[FX_TEXTURE_UNITS];
    int32_t lod[FX_TEXTURE_UNITS], dlod[FX_TEXTURE_UNITS];
    int32_t fog, dfog;
} fx_frag_run;

/* An attached stencil buffer as the spans see it. */
typedef struct fx_stencil_buf {
    uint8_t *data;
    uint32_t stride;        /* bytes per row of one plane */
    uint32_t plane_bytes;   /* stride * height */
    uint8_t planes;
} fx_stencil_buf;

/* The stencil state of a draw, cut to the buffer's N bits. */
typedef struct fx_stencil_draw {
    struct fx_stencil_face face[2];
    uint8_t max;            /* 2^N - 1 */
} fx_stencil_draw;

/* What one draw call needs from the context, prepared once per draw (fx_raster_begin). */
typedef struct fx_raster {
    uint8_t span_kind;          /* FX_SPAN_* */
    uint8_t fast_case;          /* FX_SPAN_FAST: the case of the span table */
    uint8_t fast_persp;         /* FX_SPAN_FAST: the case divides per pixel too */
    uint32_t key;               /* FX_KEY_* bits of the state */
    uint8_t *color;             /* first byte of memory row 0 */
    uint8_t *depth;
    uint32_t color_stride, depth_stride;
    int32_t height;             /* memory row of window row y: height - 1 - y */
    int32_t clip_x0, clip_y0, clip_x1, clip_y1;  /* window pixels, end exclusive */
    fx_format color_format;
    uint8_t depth_bits;         /* 0 none, 16, 24 */
    uint8_t depth_test, depth_func, depth_write;
    uint8_t peel_test, peel_func;   /* the peel test (FX_DEPTH_PEEL_TEST) and its function */
    const uint8_t *peel;            /* the peel buffer: the depth buffer's format */
    uint32_t peel_stride;
    uint8_t color_mask;
    uint8_t smooth, cull, cull_face, front_ccw, offset;
    uint8_t alpha_used;         /* the fragment's alpha reaches a test, blend or the buffer */
    uint8_t needs_knots;        /* some attribute varies along a span */
    uint8_t alpha_test, stencil_test, blend, logic_op, fog;
    uint8_t texturing;          /* bit u: unit u samples (enabled and complete) */
    uint8_t tex_lod;            /* bit u: unit u needs its level of detail */
    uint8_t tex_compare;        /* bit u: unit u compares a depth texture (FX_CFG_DEPTH_TEXTURE) */
    uint8_t tex_base[FX_TEXTURE_UNITS];
    fx_fixed offset_factor, offset_units;
    const fx_state *st;         /* the context's state, unchanged during a draw */
    fx_rect *dirty;             /* the context's dirty box, grown by each triangle */
    struct fx_context *rec;     /* recording: triangles go to this context's arena */
    uint8_t with_viewport;
    fx_stencil_buf stencil;
    fx_stencil_draw sd;
    struct fx_work *work;       /* the context's scratch (below) */
} fx_raster;

/* Clip planes: near z >= -w, far z <= w, w >= FX_CLIP_W_MIN, and the guard band: window
 * x and y within +-FX_GUARD_PIXELS, whatever the viewport (an origin within
 * +-FX_MAX_VIEWPORT and 1.5 of the largest viewport's width beyond it).  Triangles
 * crossing only the viewport edge are not cut (the rasterizer bounds itself to the
 * viewport), so they keep their exact edges. */
#define FX_GUARD_PIXELS (FX_MAX_VIEWPORT + 3 * FX_MAX_VIEWPORT / 2)
#define FX_CLIP_W_MIN 1
#define FX_CLIP_PLANES 7
/* A triangle gains at most one vertex per plane (3 + 7 + user planes); two spare slots
 * absorb rounding-only crossings of a vertex lying on a plane, further ones are dropped. */
#define FX_CLIP_MAX_VERTS (12 + FX_USER_CLIP_PLANES)

/* Per-vertex attributes carried through clipping, as one array so adding an attribute
 * is one more index range: clip position x, y, z, w (S15.16), then r, g, b, a in
 * [0, FX_C_MAX]. */
#define FX_ATTR_POS 0
#define FX_ATTR_RGBA 4
#define FX_ATTR_TEX 8       /* 4 per unit */
#define FX_ATTR_FOG (FX_ATTR_TEX + 4 * FX_TEXTURE_UNITS)
#define FX_ATTR_UCLIP (FX_ATTR_FOG + 1)   /* eye-space distance to each user clip plane */
#define FX_ATTR_COUNT (FX_ATTR_UCLIP + FX_USER_CLIP_PLANES)

typedef struct fx_clip_vertex {
    int32_t a[FX_ATTR_COUNT];
} fx_clip_vertex;

/* An original vertex of a triangle: its precise clip position (FX_W_FRAC fraction bits,
 * src/fx_xform.h), from which the clipper maps it and builds its cut vertices' positions
 * and every triangle's w (the rasterizer takes w only as ratios within a triangle, so it
 * gets w at a common scale with as many bits as fit). */
typedef struct fx_win_pos {
    int64_t c[4];
} fx_win_pos;

/* A clipped polygon vertex as weights of the three triangle vertices, 1.0 ==
 * FX_BARY_ONE: 12 bytes however many attributes there are. */
#define FX_BARY_ONE ((int32_t)1 << 30)
typedef struct fx_bary {
    int32_t b[3];
} fx_bary;

/* ---- triangle setup (raster.c) ---- */

/* The bound one edge puts on the spans of the rows it spans: on the current row, value
 * is the first covered pixel (an edge on the left) or the first uncovered one (on the
 * right): ceil(N / den) with rem = value den - N in [0, den), N growing by
 * step_q den + step_rem per row.  32 bits: the value lies within the edge's own x
 * extent, den = 256 dy < 2^31 in the guard band. */
typedef struct fx_walk {
    int32_t value, rem, den, step_q, step_rem;
} fx_walk;

/* Attribute planes of a triangle (fx_tri.plane): depth in the buffer's units, the four
 * colours, the barycentric weights of vertices 1 and 2 (0.30, for the knots of triangles
 * whose values are not linear in window space), the texel coordinates u, v of each unit
 * (linear triangles), and for perspective divided per pixel q = w_min / w with the
 * colours and coordinates times q in the colour and coordinate planes. */
#define FX_PL_Z 0
#define FX_PL_C 1
#define FX_PL_L1 5
#define FX_PL_L2 6
#define FX_PL_U 7           /* 2 per unit: u then v */
#define FX_PL_Q (FX_PL_U + 2 * FX_TEXTURE_UNITS)   /* perspective: w_min / w, 0.30 */
#define FX_PL_COUNT (FX_PL_Q + 1)
/* Fraction bits a plane keeps below its attribute's own units. */
#define FX_PLANE_FRAC 16

/* An attribute plane: the value at pixel i of window row j is base + gx (i - ri) +
 * gy (j - rj) (FX_PLANE_FRAC extra fraction bits), step its gx in the attribute's units.
 * Every value is an exact integer function of the triangle and the pixel, so cutting
 * spans into runs or frames into bands changes nothing.  edge is the value at pixel
 * fx_tri.ex of the current row, carried from row to row by exact additions (the same
 * integer as the formula gives, without its two products per span). */
typedef struct fx_plane {
    int64_t base, gx, gy;
    int64_t edge;
    int64_t inc;       /* gy + gx fx_tri.edge_q: the edge value's change for that move */
    int32_t step;
} fx_plane;

/* The geometry a triangle's planes share: vertices 1 and 2 minus vertex 0 (normalised
 * below 2^23, or whole for the knots' weight planes), the area's reciprocal mantissa
 * and the shift that turns a numerator times it into a gradient per pixel with
 * FX_PLANE_FRAC bits, and the reference pixel's centre minus vertex 0. */
typedef struct fx_plane_geom {
    int32_t dx1, dy1, dx2, dy2;
    uint32_t recip;               /* floor((2^63 - 1) / (area >> e)), area >> e in [2^31, 2^32) */
    int32_t sh;
    int32_t ox, oy;
    int32_t rj;                   /* the reference row */
} fx_plane_geom;

/* Everything span emission needs of a triangle. */
typedef struct fx_tri {
    fx_walk left, right;  /* the edges that bound the current row's span */
    const fx_vtx *v[3];
    const struct fx_raster *r;
    const int32_t *rgba[3];  /* per vertex, or all the provoking vertex's (flat) */
    fx_plane plane[FX_PL_COUNT];
    int32_t ri, rj;    /* the planes' reference pixel */
    int32_t ex;        /* the pixel of the current row the planes' edge values are at */
    int32_t edge_q;    /* the move from row to row the planes' inc are for */
    uint32_t planes;   /* bit k: plane k is set up */
    uint8_t fill[4];   /* the fill span's pixel, in the colour format's bytes */
    /* set-up scratch, here rather than on the stack (docs/embedded.md): */
    fx_plane_geom geom;
    int64_t texel[2 * FX_TEXTURE_UNITS][3];   /* texel coordinates of each vertex */
    int32_t upper[4];  /* the upper short edge: x, y of its ends (1/256 pixel) */
    int32_t lod[FX_TEXTURE_UNITS];   /* linear triangles: constant level of detail */
    uint8_t affine;    /* all w equal: no perspective correction */
    uint8_t q_one;     /* bit u: unit u's q is 1 at every vertex (no projective division) */
    uint8_t persp;     /* perspective divided per pixel (fx_persp_planes) */
    uint8_t nonlinear; /* some value needs the chord test (fx_tri_nonlinear) */
    uint8_t back;      /* faces backwards after the front-face winding */
    uint8_t colours;   /* colour planes the spans read (0, 3 or 4); the rest are constant */
    uint8_t in_range;  /* every span's colours and depth proven in range (fx_tri_in_range) */
    int32_t q[3];      /* w_min / w_k, 0.30 */
} fx_tri;

/* Attribute values at a knot.  u, v are texel coordinates of level 0 (FX_UV_FRAC bits),
 * kept in 64 bits until a run takes them. */
typedef struct fx_knot {
    int32_t c[4];
    int64_t u[FX_TEXTURE_UNITS], v[FX_TEXTURE_UNITS];
    int32_t lod[FX_TEXTURE_UNITS];
    int32_t fog;
} fx_knot;

/* ---- line set-up (prim.c) ---- */

/* ceil(n / den) with the remainder value den - n in [0, den), stepped by adding a fixed
 * step to n: a line's first row, column by column, exactly. */
typedef struct fx_line_walk {
    int64_t value, rem, den, step_q, step_rem;
} fx_line_walk;

/* A line in its own frame: the major axis (x, or y for a y-major line), mirrored when
 * it runs towards smaller coordinates, and the minor axis.  Coordinates in 1/256 pixel
 * (the guard band: below 2^22), so products of two differences stay below 2^46. */
typedef struct fx_line {
    int32_t ax, ay, dx, dy;     /* window start and b - a */
    int32_t ma, dm;             /* minor coordinate of a and its change to b */
    int32_t major_a, major_d;   /* mirrored major coordinate of a, and b's minus it (> 0) */
    int32_t first, count;       /* mirrored columns [first, first + count) */
    int8_t dir;                 /* +1, or -1 when mirrored */
    uint8_t ymajor;
    fx_line_walk walk;          /* the first row of the current column */
    int32_t box[4];             /* window pixels drawn: x0, y0, x1, y1 (end exclusive) */
} fx_line;

/* Scratch memory of the draw path, kept in the caller's context rather than on the
 * stack so the worst-case stack stays small and static (docs/embedded.md).  One draw
 * uses it at a time; nothing in it survives a call. */
typedef struct fx_work {
    fx_raster raster;                           /* the draw's prepared state */
    fx_clip_vertex clip[3];                     /* the triangle in clip space */
    fx_win_pos clip_win[3];                     /* and its precise positions */
    fx_bary poly[FX_CLIP_MAX_VERTS];            /* the clipped polygon */
    union {
        fx_bary poly[FX_CLIP_MAX_VERTS];        /* clipping's other buffer */
        fx_vtx window[3];                       /* then the fan's window vertices */
    } clip_scratch;
    fx_vtx replay[3];                           /* band replay's triangle */
    fx_state band_saved;                        /* the state fx_frame_end restores */
    fx_tri tri;                                 /* triangle setup */
    fx_knot knot[3];                            /* a run's two ends and midpoint */
    fx_line line;                               /* a line's set-up (prim.c) */
    fx_frag_run run;
} fx_work;

#endif
