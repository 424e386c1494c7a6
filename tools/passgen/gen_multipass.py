#!/usr/bin/env python3
"""Writes the seed's multi-pass scenes (issue 5) into tests/passes/ as mp_*.pass, at
320x240: sorted transparency, alpha-tested billboards, decals and halos, the stencil
mirror, shadow volumes (z-pass and z-fail, two-sided and two-pass), and composition
through stencil masks with front/back draw buffers.  docs/multipass.md explains them.

    tools/passgen/gen_multipass.py [--out tests/passes]

Edit this script and regenerate rather than editing those files.  Everything the host
side computes (camera matrices, the back-to-front order of the transparent polygons,
billboard corners facing the camera, the silhouettes of the occluders and their
extruded shadow volumes) is computed here and written into the files as numbers.

How the files stay comparable (docs/passes.md section 4):
- Matrices are computed here and written with load_matrix, rounded to 1/65536, so fixel
  (S15.16) and GL (double) start from the same matrix; object coordinates are multiples
  of 1/256.  Perspective still puts vertices off softpipe's 1/16-pixel grid: edges differ
  by a few pixels, which the tolerances below allow (measured, TOLERANCES).
- Colours are bytes (colors=ub), flat shaded unless a gradient is the point.
- Passes that test depth EQUAL against an earlier pass redraw the same triangles
  (invariance); decals use polygon offset.
- Stencil files with N < 8 planes keep values, references and masks within N bits and
  the write mask at 2^N - 1 (rule 11), and clear under stencil_mask 255 first.
"""
import argparse
import functools
import math
import os

import passlib

W, H = 320, 240
NEAR, FAR = 1, 64
FRUSTUM = "frustum -0.5 0.5 -0.375 0.375 %d %d" % (NEAR, FAR)


# Coordinates and matrix entries on a grid of 1/256, written exactly.
num = functools.partial(passlib.num, step=256)


# ---- vectors and matrices (column-major 4x4, as GL) ----------------------------------
def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def mul(a, s):
    return [x * s for x in a]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    l = math.sqrt(dot(a, a))
    return [x / l for x in a]


def look_at(eye, target, up=(0, 1, 0)):
    """gluLookAt's matrix, entries rounded to 1/65536 (what both renderers get)."""
    f = norm(sub(target, eye))
    s = norm(cross(f, up))
    u = cross(s, f)
    m = [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
         -dot(s, eye), -dot(u, eye), dot(f, eye), 1]
    return [round(x * 65536) / 65536 for x in m]


def transform(m, p):
    return [m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
            m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
            m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]]


def matrix_line(cmd, m):
    return cmd + " " + " ".join(num(x, step=65536) for x in m)


# ---- geometry: quads as (4 corners, rgba bytes), counter-clockwise from outside -------
def quad(a, b, c, d, rgba):
    return ([list(a), list(b), list(c), list(d)], rgba)


def box(lo, hi, colors):
    """An axis-aligned box; colors: dict face -> rgba for faces +x -x +y -y +z -z (a
    missing face is left out)."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    faces = {
        "+x": [(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)],
        "-x": [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],
        "+y": [(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)],
        "-y": [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],
        "+z": [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],
        "-z": [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)],
    }
    return [quad(*faces[k], colors[k]) for k in ("+x", "-x", "+y", "-y", "+z", "-z") if k in colors]


def shade(rgb, f, a=255):
    return tuple(min(255, int(round(c * f))) for c in rgb) + (a,)


def box_shaded(lo, hi, rgb, factor=1.0, skip=()):
    """A box whose faces are rgb darkened by a fixed amount per face (no lighting in the
    fixed-function subset: the faces carry it)."""
    k = {"+y": 1.0, "+z": 0.85, "+x": 0.7, "-x": 0.6, "-z": 0.5, "-y": 0.4}
    return box(lo, hi, {f: shade(rgb, k[f] * factor) for f in k if f not in skip})


def tiles(x0, z0, x1, z1, n, m, c0, c1, y=0.0, hole=None):
    """An n x m checker of floor quads (facing +y); hole = (x0, z0, x1, z1) left out."""
    out = []
    for i in range(n):
        for j in range(m):
            a = x0 + (x1 - x0) * i / n
            b = x0 + (x1 - x0) * (i + 1) / n
            c = z0 + (z1 - z0) * j / m
            d = z0 + (z1 - z0) * (j + 1) / m
            if hole and a >= hole[0] and b <= hole[2] and c >= hole[1] and d <= hole[3]:
                continue
            out.append(quad((a, y, d), (b, y, d), (b, y, c), (a, y, c), c0 if (i + j) % 2 == 0 else c1))
    return out


def block(quads, name=None):
    """An array (named) or begin block of quads with byte colours."""
    lines = ["array %s colors=ub" % name if name else "begin quads colors=ub"]
    for corners, rgba in quads:
        for p in corners:
            lines.append("  v %s %s %s rgba %d %d %d %d" % (num(p[0]), num(p[1]), num(p[2]), *rgba))
    lines.append("end")
    return lines


def fan_block(center, rim, c_rgba, r_rgba, window=False):
    """A triangle fan: centre colour c_rgba, rim colour r_rgba (a closed rim)."""
    lines = ["begin triangle_fan colors=ub" + (" window" if window else "")]
    pts = [center] + rim + [rim[0]]
    for k, p in enumerate(pts):
        rgba = c_rgba if k == 0 else r_rgba
        lines.append("  v %s %s %s rgba %d %d %d %d" % (num(p[0]), num(p[1]), num(p[2]), *rgba))
    lines.append("end")
    return lines


# ---- files ------------------------------------------------------------------------------
class PassFile(passlib.PassFile):
    def __init__(self, name, description, header):
        # the description is the file's note, which the gallery shows
        super().__init__(name, passlib.generated_header(__file__) + ["size %d %d" % (W, H)] +
                         header + ["note " + l.strip() for l in description.strip().split("\n")])

    def start(self, name, note):
        self.start_pass(name, [l.strip() for l in note.strip().split("\n")])
        self.lines += TOLERANCES.get("%s:%s" % (self.name, name), [])


# Tolerances, each with the figures that justify it (softpipe / llvmpipe spread measured
# by tools/harness/run-conformance -v; 'floor' is softpipe against llvmpipe).
TOLERANCES = {}


def tol(key, *lines):
    TOLERANCES[key] = list(lines)


EDGES = ("Tolerance {n} px: edge pixels; the vertices are perspective-projected, off softpipe's "
         "1/16-pixel grid, and the drivers disagree on them too (measured: fixel {fs} px from "
         "softpipe, {fl} from llvmpipe; floor {fl0} px).")
BLEND = ("Tolerance 1 LSB: blending rounds once in fixel and softpipe, per product in llvmpipe, "
         "and softpipe keeps overlapping layers in float within a pass (rule 9); measured "
         "above 1 LSB: fixel {fs} px from softpipe, {fl} from llvmpipe, floor {fl0} px (edges).")


def tol_edges(key, fs, fl, fl0, blend=False):
    n = max(fs, fl, fl0)
    text = (BLEND if blend else EDGES).format(n=n, fs=fs, fl=fl, fl0=fl0)
    lines = ["note " + l for l in wrap(text)]
    tol(key, *(lines + ["tolerance %sover=%d" % ("max=1 " if blend else "", n)]))


def wrap(text, width=84):
    out, line = [], ""
    for w in text.split():
        if line and len(line) + 1 + len(w) > width:
            out.append(line)
            line = w
        else:
            line = (line + " " + w).strip()
    return out + [line]


def set_tolerances():
    """Budgets measured with tools/harness/run-conformance (figures of this corpus at 320x240:
    pixels over the budget's max, fixel against each driver and softpipe against llvmpipe)."""
    tol_edges("mp_transparency:opaque", 1, 1, 0)
    tol_edges("mp_transparency:sorted", 3, 2, 1, blend=True)
    tol_edges("mp_transparency:unsorted", 3, 2, 1, blend=True)
    for p in ("quads", "alpha_test", "blend_unsorted"):
        tol("mp_billboards:" + p, *(["note " + l for l in wrap(
            "Tolerance 17 px: NEAREST texel choice where a pixel centre's texture coordinate lies "
            "within fixel's perspective interpolation error of a texel boundary (docs/raster.md: exact "
            "at knots at most 16 pixels apart, within 1/1024 texel between them), plus edges (measured: fixel 16-17 px from "
            "softpipe, 13-14 from llvmpipe, all at texel boundaries of the magnified tree; floor 3 px).")]
            + ["tolerance over=17"]))
    tol_edges("mp_decals:scene", 3, 1, 2)
    tol_edges("mp_decals:shadows_marks", 3, 1, 2, blend=True)
    tol_edges("mp_decals:halos", 5, 3, 2, blend=True)
    for f in ("mp_mirror", "mp_mirror_planes1", "mp_mirror_planes4", "mp_mirror_rgb565"):
        for p in ("step1_scene", "step2_mirror_stencil", "step3_depth_far"):
            tol_edges(f + ":" + p, 3, 1, 4)
        for p in ("step4_reflection", "without_clip_plane"):
            tol_edges(f + ":" + p, 4, 1, 5, blend=True)
            if f == "mp_mirror_rgb565":
                TOLERANCES[f + ":" + p] += [
                    "note llvmpipe: max 9 (one 565 step), rule 10: its 1-LSB blend differences cross",
                    "note quantization steps (measured: 358 px over 1, 1 over 8; floor 362 and 5).",
                    "tolerance max=9 driver=llvmpipe"]
    for f in ("mp_shadow_volumes", "mp_shadow_volumes_planes1", "mp_shadow_volumes_planes4"):
        for p in ("ambient", "zpass_two_sided", "zpass_two_pass", "zfail_two_sided", "zfail_two_pass"):
            tol_edges(f + ":" + p, 7, 1, 7)
    tol("mp_composition:masks", "note Tolerance 9 px on softpipe: the round inset's rim (a 32-sided fan), where softpipe's 4",
        "note subpixel bits decide (floor 9 px; llvmpipe and fixel agree).", "tolerance over=9 driver=softpipe")
    tol_edges("mp_composition:frame1", 10, 1, 9)
    tol_edges("mp_composition:frame2", 10, 1, 11)
    tol_edges("mp_composition:front_overlay", 10, 1, 9)
    tol_edges("mp_composition:frame2_again", 10, 1, 11)
    # peeling: (softpipe, llvmpipe, floor) px over the budget, 24- then 16-bit depth
    peel = {"opaque": ((2, 0, 2), (6, 0, 6)), "sorted_parallel": ((2, 0, 2), (6, 0, 6)),
            "peeled_parallel": ((2, 0, 2), (11, 3, 8)), "sorted_crossing": ((3, 0, 3), (7, 0, 7)),
            "peeled_crossing": ((3, 0, 3), (7, 0, 7))}
    for p, figures in peel.items():
        for f, (fs, fl, fl0) in zip(("mp_peeling", "mp_peeling_d16"), figures):
            tol_edges(f + ":" + p, fs, fl, fl0, blend=p != "opaque")
            if p.startswith("peeled"):
                TOLERANCES[f + ":" + p][:0] = ["note " + l for l in wrap(
                    "OSMesa's peel test is a depth texture compared with each fragment's float "
                    "window depth, moved 32 (24-bit) or 2 (16-bit) LSB towards failing so that "
                    "the layer just peeled fails as in fixel's exact comparison; layers closer "
                    "than that, at the panes' crossings, are the pixels over 1 LSB.")]
    tol("mp_shadow_map:light_view", "note The light's view: flat colours, identical.")
    tol("mp_shadow_map_d16:light_view", "note The light's view: flat colours, identical.")
    acne = ("Acne pixels: without polygon offset each lit surface compares its own depth with "
            "itself, and where r / q and the stored depth round to the same value the outcome is "
            "each renderer's own (fixel's r / q exact from 16-bit fractions at the vertices, "
            "OSMesa's in float); measured fixel {fs} px from softpipe, {fl} from llvmpipe, floor "
            "{fl0} px.")
    soft = ("softpipe: {fs} px over 1 LSB, along the shadow edges where softpipe's comparison of "
            "a {b}-bit map differs from llvmpipe's (floor {fl0} px, the same pixels); fixel is "
            "within {fl} px of llvmpipe.")
    # no_offset: the larger of the figures on cb25c69 and merged with b2ec3c3's rasterizer
    # (25 / 27 px; 602 / 604 px): acne moves with any change of the map's depths
    for f, b, no_off, off, lin in (("mp_shadow_map", 24, (27, 27, 2), (1, 0, 1), (1877, 0, 1874)),
                                   ("mp_shadow_map_d16", 16, (604, 110, 492), (750, 2, 752),
                                    (2462, 5, 2459))):
        fs, fl, fl0 = no_off
        tol(f + ":no_offset", *(["note " + l for l in wrap(acne.format(fs=fs, fl=fl, fl0=fl0))] +
                                ["tolerance max=1 over=%d" % max(fs, fl, fl0)]))
        for p, (fs, fl, fl0) in (("offset", off), ("offset_linear", lin)):
            lines = ["note " + l for l in wrap(soft.format(fs=fs, fl=fl, fl0=fl0, b=b))]
            tol(f + ":" + p, *(lines + ["tolerance max=1 over=%d" % max(fl, 1),
                                        "tolerance max=1 over=%d driver=softpipe" % max(fs, fl0)]))


def camera_setup(pf, eye, target):
    cam = look_at(eye, target)
    pf.add("matrix_mode projection", "load_identity", FRUSTUM, "matrix_mode modelview",
           matrix_line("load_matrix", cam))
    return cam


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="tests/passes")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    set_tolerances()
    files = []
    for g in GENERATORS:
        files += g()
    for f in files:
        f.write(args.out)
    print("wrote %d files to %s" % (len(files), args.out))


GENERATORS = []

# ---- 1. sorted transparency --------------------------------------------------------------
def pane(x0, x1, y0, y1, z, rgba):
    return quad((x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z), rgba)


def triangles_of(quads):
    """Each quad as the triangles (v0 v1 v2) (v0 v2 v3), the split both renderers use."""
    out = []
    for c, rgba in quads:
        out.append(([c[0], c[1], c[2]], rgba))
        out.append(([c[0], c[2], c[3]], rgba))
    return out


def depth_sorted(tris, m):
    """Back to front as fx_depth_sort orders them: by the eye-space z of the centroid
    under modelview m, farthest (most negative) first, ties kept in order."""
    def key(t):
        c = [sum(p[i] for p in t[0]) / 3 for i in range(3)]
        return transform(m, c)[2]
    return sorted(tris, key=key)


def tri_block(tris):
    lines = ["begin triangles colors=ub"]
    for corners, rgba in tris:
        for p in corners:
            lines.append("  v %s %s %s rgba %d %d %d %d" % (num(p[0]), num(p[1]), num(p[2]), *rgba))
    lines.append("end")
    return lines


SKY = "clear_color 0.301960784314 0.4 0.6 1"     # bytes 77 102 153
FLOOR_A, FLOOR_B = (176, 168, 150, 255), (112, 104, 96, 255)


def scene_boxes():
    return (box_shaded((-3, 0, -2), (-1, 2, 0), (208, 64, 40)) +
            box_shaded((1.5, 0, -4.5), (3, 3, -3), (64, 96, 208)))


def gen_transparency():
    pf = PassFile("mp_transparency", """
mp_transparency.pass: the seed's sorted transparency.  1) opaque objects with the depth
test, 2) the transparent polygons sorted back to front, drawn with blend_func src_alpha
one_minus_src_alpha and the depth test on (writes off).  Alpha writes are masked
(color_mask 1 1 1 0) so the images stay opaque.  The order is computed on the
host exactly as fx_depth_sort computes it (eye-space depth of each triangle's centroid,
farthest first, stable), and written sorted.  docs/multipass.md, docs/examples/transparency.c.""",
                  ["color_buffer rgba8888", "depth_buffer 24"])
    cam = camera_setup(pf, (2.5, 5, 12), (0, 1, -1))
    floor = tiles(-8, -8, 8, 8, 8, 8, FLOOR_A, FLOOR_B)
    pf.add(block(floor, "floor"), block(scene_boxes(), "boxes"))
    panes = [pane(-2.5, 0.75, 0.25, 3.0, 1.25, (255, 200, 40, 128)),
             pane(-0.5, 2.5, 0.5, 2.5, 3.0, (40, 200, 255, 112)),
             pane(-1.75, 1.25, 1.0, 4.0, -1.0, (240, 64, 200, 144)),
             pane(0.25, 3.5, 0.125, 1.75, 4.5, (96, 255, 96, 96))]
    tris = depth_sorted(triangles_of(panes), cam)
    opaque = ["clear color depth", "draw_arrays floor quads 0 %d" % (4 * len(floor)),
              "draw_arrays boxes quads 0 %d" % (4 * len(scene_boxes()))]
    pf.add(SKY, "enable depth_test")
    pf.start("opaque", "Step 1: the opaque floor and boxes with the depth test.")
    pf.add(opaque)
    pf.start("sorted", """Step 2: four transparent panes, eight triangles sorted back to front on
the host (fx_depth_sort's order), blended over the opaque image with the depth test
on and depth writes off.""")
    pf.add(opaque, "enable blend", "blend_func src_alpha one_minus_src_alpha", "depth_mask 0",
           "color_mask 1 1 1 0", tri_block(tris), "color_mask 1 1 1 1", "depth_mask 1", "disable blend")
    pf.start("unsorted", """The same panes front to back with depth writes on: a near pane hides the
panes behind it (they fail the depth test), which is why the seed sorts them.""")
    pf.add(opaque, "enable blend", "blend_func src_alpha one_minus_src_alpha", "color_mask 1 1 1 0",
           tri_block(list(reversed(tris))), "color_mask 1 1 1 1", "disable blend")
    return [pf]


GENERATORS.append(gen_transparency)


# ---- 2. billboards with the alpha test --------------------------------------------------
def tree_texels():
    """32x32 RGBA: a tree (alpha 255), transparent (alpha 0) around it; row t = 0 first."""
    rows = []
    for t in range(32):
        row = []
        for s in range(32):
            dx = abs(s - 15.5)
            if t < 8 and dx < 2.5:
                v = (112, 72, 32, 255)
            elif 6 <= t and dx < (31 - t) * 0.55 + 1:
                k = (s * 7 + t * 3) % 3
                v = (24 + 16 * k, 112 + 24 * k, 40, 255)
            else:
                v = (0, 0, 0, 0)
            row.append("%02x%02x%02x%02x" % v)
        rows.append("  texels " + " ".join(row))
    return rows


def gen_billboards():
    pf = PassFile("mp_billboards", """
mp_billboards.pass: billboards (the seed's trees): textured quads turned to face the
viewer (corners computed on the host from the camera's right vector, upright), with a
32x32 texture whose alpha is 1 on the tree and 0 elsewhere.  The alpha test (greater
0.5) discards the transparent texels, so the quads need no sorting: they are drawn
nearest first.  Alpha writes are masked so the images stay opaque.  docs/multipass.md, docs/examples/billboard.c.""",
                  ["color_buffer rgba8888", "depth_buffer 24"])
    eye, target = (1, 3, 11), (0, 1.5, -2)
    cam = camera_setup(pf, eye, target)
    floor = tiles(-12, -12, 12, 8, 6, 5, (96, 152, 72, 255), (80, 136, 64, 255))
    pf.add(block(floor, "floor"))
    pf.add("texture tree rgba8888 32 32")
    pf.add(tree_texels())
    pf.add("end", "texture_filter tree nearest nearest", "texture_wrap tree clamp_to_edge clamp_to_edge")
    right = [cam[0], cam[4], cam[8]]
    right = norm([right[0], 0, right[2]])
    trees = [((0, 0, 1), 2.5, 3.5), ((-2.5, 0, -1), 3, 4), ((2, 0, -3), 3, 4.5),
             ((-4.5, 0, -5), 3.5, 5), ((4.5, 0, -7), 3.5, 5), ((0.5, 0, -9), 4, 6)]
    lines = ["array trees"]
    for p, w, h in trees:   # listed nearest first
        a = add(p, mul(right, -w / 2))
        b = add(p, mul(right, w / 2))
        for q, (s_, t_) in ((a, (0, 0)), (b, (1, 0)), (add(b, (0, h, 0)), (1, 1)), (add(a, (0, h, 0)), (0, 1))):
            lines.append("  v %s %s %s tc 0 %s %s" % (num(q[0]), num(q[1]), num(q[2]), s_, t_))
    lines.append("end")
    pf.add(lines)
    pf.add("clear_color 0.6 0.8 0.941176470588 1", "enable depth_test")
    draw = ["clear color depth", "draw_arrays floor quads 0 %d" % (4 * len(floor)),
            "enable texture_2d", "bind_texture tree", "tex_env texture_env_mode replace",
            "color_mask 1 1 1 0"]
    done = ["draw_arrays trees quads 0 %d" % (4 * len(trees)), "disable texture_2d", "color_mask 1 1 1 1"]
    pf.start("quads", "The billboard quads without the alpha test: the transparent texels are drawn too.")
    pf.add(draw, done)
    pf.start("alpha_test", """alpha_func greater 0.5: only the tree's texels pass and write colour and
depth, so the quads can be drawn in any order (here nearest first).""")
    pf.add(draw, "enable alpha_test", "alpha_func greater 0.5", done, "disable alpha_test")
    pf.start("blend_unsorted", """Blending instead of the alpha test, in the same nearest-first order: the
transparent texels of the near quads still write depth and hide the trees behind.""")
    pf.add(draw, "enable blend", "blend_func src_alpha one_minus_src_alpha", done, "disable blend")
    return [pf]


GENERATORS.append(gen_billboards)


# ---- 3. decals (shadows and marks) with polygon offset, halos (additive) -----------------
def ring(center, r1, r2, n, axes, phase=0.0):
    """n points around center in the plane of axes (u, v); radius r1 on even points and
    r2 on odd ones (a star when they differ)."""
    u, v = axes
    pts = []
    for k in range(n):
        a = 2 * math.pi * (k + phase) / n
        r = r1 if k % 2 == 0 else r2
        pts.append(add(center, add(mul(u, r * math.cos(a)), mul(v, r * math.sin(a)))))
    return pts


def gen_decals():
    pf = PassFile("mp_decals", """
mp_decals.pass: the seed's blend table in a scene.  Shadows and marks: decals coplanar
with the floor and a wall, drawn with polygon_offset -1 -1 (depth_func lequal, depth
writes off) and blend_func zero one_minus_src_alpha, which darkens by the decal's
alpha.  Halos and explosions: camera-facing fans with blend_func one one, added to the
image (saturating).  Alpha writes are masked so the images stay opaque.  docs/multipass.md, docs/examples/decal.c.""",
                  ["color_buffer rgba8888", "depth_buffer 24"])
    cam = camera_setup(pf, (1.5, 5, 11), (0, 1, -1))
    floor = tiles(-8, -8, 8, 8, 8, 8, FLOOR_A, FLOOR_B)
    crate = box_shaded((-2.5, 0, -1.5), (-0.5, 1.5, 0.5), (176, 128, 72))
    pillar = box_shaded((1.5, 0, -3), (2.5, 3, -2), (160, 160, 176))
    pf.add(block(floor, "floor"), block(crate + pillar, "objects"), SKY, "enable depth_test")
    scene = ["clear color depth", "draw_arrays floor quads 0 %d" % (4 * len(floor)),
             "draw_arrays objects quads 0 %d" % (4 * len(crate + pillar))]
    pf.start("scene", "The scene without decals.")
    pf.add(scene)
    pf.start("shadows_marks", """Decals: two soft shadows (alpha 176 at the centre to 0 at the rim), a
scorch mark (a star, alpha 208) on the floor and a mark on the crate's front face,
all coplanar with what they mark and pulled forward by polygon_offset -1 -1.""")
    flo = ([1, 0, 0], [0, 0, -1])   # floor plane axes, counter-clockwise seen from +y
    pf.add(scene, "enable polygon_offset_fill", "polygon_offset -1 -1", "depth_func lequal",
           "depth_mask 0", "enable blend", "blend_func zero one_minus_src_alpha", "color_mask 1 1 1 0",
           fan_block([-1.25, 0, 0.25], ring([-1.25, 0, 0.25], 1.75, 1.75, 24, flo), (0, 0, 0, 176), (0, 0, 0, 0)),
           fan_block([2.25, 0, -1.75], ring([2.25, 0, -1.75], 1.25, 1.25, 24, flo), (0, 0, 0, 176), (0, 0, 0, 0)),
           fan_block([0.75, 0, 2.0], ring([0.75, 0, 2.0], 1.0, 0.45, 16, flo), (24, 16, 8, 208), (24, 16, 8, 208)),
           fan_block([-1.5, 0.75, 0.5], ring([-1.5, 0.75, 0.5], 0.45, 0.2, 10, ([1, 0, 0], [0, 1, 0])),
                     (0, 0, 0, 224), (0, 0, 0, 224)),
           "color_mask 1 1 1 1", "disable blend", "depth_mask 1", "depth_func less",
           "disable polygon_offset_fill")
    s = [cam[0], cam[4], cam[8]]
    u = [cam[1], cam[5], cam[9]]
    pf.start("halos", """Halos and explosions over the previous image: fans facing the camera from a
hot centre to a black rim, blend_func one one, depth test on and writes off (the crate
hides part of one).  The two explosions overlap.""")
    pf.add("enable blend", "blend_func one one", "depth_mask 0",
           fan_block([2.0, 3.5, -2.5], ring([2.0, 3.5, -2.5], 1.25, 1.25, 24, (s, u)), (255, 192, 96, 255), (0, 0, 0, 255)),
           fan_block([-1.0, 1.25, -2.5], ring([-1.0, 1.25, -2.5], 1.75, 1.0, 18, (s, u)), (255, 128, 32, 255), (0, 0, 0, 255)),
           fan_block([0.25, 1.5, -2.0], ring([0.25, 1.5, -2.0], 1.0, 1.0, 20, (s, u), 0.5), (160, 96, 255, 255), (0, 0, 0, 255)),
           "depth_mask 1", "disable blend")
    return [pf]


GENERATORS.append(gen_decals)


# ---- 4. planar mirror through the stencil -------------------------------------------------
def c565(rgba):
    """The nearest colour an RGB565 buffer holds (5/6/5 bits expanded by replication), so
    that the 565 files blend over destinations both sides hold alike (rule 10)."""
    r, g, b = (round(rgba[0] * 31 / 255), round(rgba[1] * 63 / 255), round(rgba[2] * 31 / 255))
    return ((r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)) + tuple(rgba[3:])


def colored(quads, f):
    return [(c, f(rgba)) for c, rgba in quads]


def gen_mirror_file(name, planes, fmt):
    m = (1 << planes) - 1
    pf = PassFile(name, """
%s.pass: a planar mirror in the floor with the stencil, in the seed's four steps,
on %s with %d stencil plane%s:
1) the scene without the mirror (depth test on, stencil test off);
2) the mirror polygon into the depth buffer and, where it passes the depth test, into
   the stencil (value 1, colour writes off);
3) the depth reset to the far plane inside the stencil (the mirror again with
   depth_range 1 1 and depth_func always, drawing the reflected sky's colour);
4) the reflected scene through the stencil test: modelview times scale 1 -1 1,
   clip_plane 0 at the mirror (keeps world y <= 0), front_face cw because the
   reflection reverses the winding, back faces culled; then a blue tint over the
   mirror (blend_func src_alpha one_minus_src_alpha, alpha 64/255).
A post goes through the mirror and a crate lies under it: the clip plane keeps what is
under the floor out of the reflection (last pass: the same without the clip plane,
where the crate's reflection floats above the mirror).  Stencil values,
references and masks stay within %d (docs/passes.md section 4 rule 11).
docs/multipass.md, docs/examples/mirror.c.""" % (name, fmt, planes, "" if planes == 1 else "s", m),
                  ["color_buffer " + fmt, "depth_buffer 24", "stencil_buffer %d" % planes])
    camera_setup(pf, (0.5, 4.5, 9), (0, 0, -1))
    q = c565
    hole = (-3, -2, 3, 2)
    floor = colored(tiles(-8, -8, 8, 8, 16, 16, FLOOR_A, FLOOR_B, hole=hole), q)
    objects = (box_shaded((-2.5, 0, -3.5), (-1, 1.5, -2.25), (208, 64, 40)) +
               box_shaded((1.5, 0, -4.25), (3, 2.5, -3), (64, 96, 208)) +
               box_shaded((0.5, -1, -0.75), (1.25, 2.25, 0), (232, 200, 48)) +
               box_shaded((-1.75, 0, 0.5), (-0.75, 0.75, 1.5), (96, 200, 96)) +
               box_shaded((0.25, -1.5, 0.5), (1.5, -0.5, 1.5), (200, 96, 224)))
    objects = colored(objects, q)
    mirror = [(-3, 0, 2), (3, 0, 2), (3, 0, -2), (-3, 0, -2)]
    pf.add(block(floor, "floor"), block(objects, "objects"),
           block([quad(*mirror, q((40, 52, 80, 255)))], "mirror_far"),
           block([quad(*mirror, (200, 220, 255, 64))], "mirror_tint"),
           "clear_color %s 1" % " ".join("%.12g" % (c / 255) for c in q((77, 102, 153))),
           "enable depth_test", "enable cull_face")
    nf, no = 4 * len(floor), 4 * len(objects)
    step1 = ["stencil_mask 255", "clear color depth stencil", "stencil_mask %d" % m,
             "draw_arrays floor quads 0 %d" % nf, "draw_arrays objects quads 0 %d" % no]
    step2 = ["enable stencil_test", "stencil_func always 1 %d" % m, "stencil_op keep keep replace",
             "color_mask 0 0 0 0", "draw_arrays mirror_far quads 0 4", "color_mask 1 1 1 1"]
    step3 = ["stencil_func equal 1 %d" % m, "stencil_op keep keep keep", "depth_func always",
             "depth_range 1 1", "draw_arrays mirror_far quads 0 4", "depth_range 0 1", "depth_func less"]

    def step4(clip):
        out = ["push_matrix"]
        if clip:
            out += ["clip_plane 0 0 -1 0 0", "enable clip_plane0"]
        out += ["scale 1 -1 1", "front_face cw", "draw_arrays objects quads 0 %d" % no, "front_face ccw",
                "pop_matrix"]
        if clip:
            out.append("disable clip_plane0")
        out += ["enable blend", "blend_func src_alpha one_minus_src_alpha", "disable depth_test",
                "draw_arrays mirror_tint quads 0 4", "enable depth_test", "disable blend",
                "disable stencil_test"]
        return out
    pf.start("step1_scene", "Step 1: the scene without the mirror (the hole shows the post and the crate under the floor).")
    pf.add(step1)
    pf.start("step2_mirror_stencil", """Step 2: the mirror into depth and stencil (colour writes off, so the image is
step 1's: same_as).""")
    pf.lines.append("same_as step1_scene")
    pf.add(step2)
    pf.start("step3_depth_far", """Step 3: inside the stencil, depth reset to far (depth_range 1 1) and the
reflected sky's colour drawn.""")
    pf.add(step3)
    pf.start("step4_reflection", """Step 4: the reflected scene (scale 1 -1 1, clip plane at the mirror, front
faces clockwise) through the stencil test, then the tint.""")
    pf.add(step4(True))
    pf.start("without_clip_plane", """All four steps again with the clip plane left off: the crate under the
floor is reflected above the mirror and shows in it.""")
    pf.add(step1, step2, step3, step4(False))
    return pf


def gen_mirror():
    return [gen_mirror_file("mp_mirror", 8, "rgba8888"), gen_mirror_file("mp_mirror_planes1", 1, "rgba8888"),
            gen_mirror_file("mp_mirror_planes4", 4, "rgba8888"), gen_mirror_file("mp_mirror_rgb565", 1, "rgb565be")]


GENERATORS.append(gen_mirror)


# ---- 5. shadow volumes ----------------------------------------------------------------------
LIGHT = (1.0, 9.0, 2.5)
EXTRUDE = 3.0   # extruded vertex = v + (v - light) * EXTRUDE: far below the floor, inside the far plane


def normal(c):
    return norm(cross(sub(c[1], c[0]), sub(c[2], c[0])))


def shadow_volume(faces, light):
    """The shadow volume of a closed convex occluder (faces: corner lists, counter-clockwise
    from outside) from a point light: the side quads on the silhouette edges (an edge
    between a face turned to the light and one turned away) extruded away from the
    light, the light-facing faces as the near cap and the other faces extruded as the
    far cap.  Every polygon faces out of the volume, so front faces enter it."""
    def lit(c):
        centre = [sum(p[i] for p in c) / len(c) for i in range(3)]
        return dot(normal(c), sub(light, centre)) > 0
    def ext(p):
        return add(p, mul(sub(p, light), EXTRUDE))
    centre = [sum(p[i] for c in faces for p in c) / (4 * len(faces)) for i in range(3)]
    edges = {}
    for f, c in enumerate(faces):
        for k in range(len(c)):
            edges[(tuple(c[k]), tuple(c[(k + 1) % len(c)]))] = f
    sides, near, far = [], [], []
    for f, c in enumerate(faces):
        if not lit(c):
            far.append([ext(p) for p in c])
            continue
        near.append(c)
        for k in range(len(c)):
            a, b = c[k], c[(k + 1) % len(c)]
            if lit(faces[edges[(tuple(b), tuple(a))]]):
                continue
            q = [b, a, ext(a), ext(b)]
            if dot(normal(q), sub(centre, a)) > 0:   # the occluder lies behind a side plane
                q = [a, b, ext(b), ext(a)]
            sides.append(q)
    return sides, near, far


def gen_shadow_file(name, planes):
    m = (1 << planes) - 1
    pf = PassFile(name, """
%s.pass: stencil shadow volumes with %d stencil plane%s.  Two floating cubes
occlude a point light at (%s); their volumes (silhouette edges extruded away from the
light, computed by tools/passgen/gen_multipass.py, capped by the light-facing faces and by
the extruded far faces) are drawn into the stencil with colour and depth writes off,
counting with INCR_WRAP / DECR_WRAP.  Every method passes: the scene in ambient
colours, the count, then the scene again in lit colours with depth_func equal (the
same triangles: invariance) where the count is 0.  z-pass counts front faces up and
back faces down where the depth test passes; z-fail (Carmack's reverse) counts back
faces up and front faces down where it fails, which needs the caps and a far plane
beyond the volumes.  Each comes two-sided (stencil_op_separate, culling off, one
draw) and as two passes (cull_face back, then front).  Counts, references and masks
stay within %d (rule 11).
%s
docs/multipass.md, docs/examples/shadow_volume.c.""" % (
        name, planes, "" if planes == 1 else "s", ", ".join(num(x) for x in LIGHT), m,
        "With one plane the count is its parity: where the two volumes overlap, the count\n"
        "2 reads as 0 and that overlap is lit, the same on every renderer." if planes == 1 else
        "The counts (0 to 2) fit."),
                  ["color_buffer rgba8888", "depth_buffer 24", "stencil_buffer %d" % planes])
    camera_setup(pf, (-3.5, 6.0, 12), (-0.5, 1.5, -1))
    cubes = [((-1.75, 2.0, -0.75), (-0.25, 3.5, 0.75)), ((-1.25, 4.5, -0.5), (0.25, 5.5, 1.0))]
    scene = (tiles(-8, -8, 8, 8, 8, 8, (184, 176, 160, 255), (136, 128, 120, 255)) +
             tiles(-8, 0, 8, 8, 8, 4, (160, 168, 192, 255), (128, 136, 168, 255), y=-6.0) +
             box_shaded((1.0, 0, -2.5), (3.0, 1.25, -0.75), (200, 120, 64)))
    # the back wall: tiles() lays quads facing +y, turn them upright (y, z) -> (z + 6, -6)
    scene = scene[:64] + [([[p[0], p[2], -6.0] for p in c], rgba) for c, rgba in scene[64:96]] + scene[96:]
    occluders = []
    for lo, hi in cubes:
        occluders += box_shaded(lo, hi, (232, 224, 208))
    lit_q = scene + occluders
    amb_q = [(c, shade(rgba[:3], 0.35)) for c, rgba in lit_q]
    sides, near, far = [], [], []
    for lo, hi in cubes:
        a, b, c = shadow_volume([q[0] for q in box(lo, hi, {f: (0, 0, 0, 0) for f in ("+x", "-x", "+y", "-y", "+z", "-z")})], LIGHT)
        sides += a
        near += b
        far += c
    white = (255, 255, 255, 255)
    pf.add(block(amb_q, "ambient"), block(lit_q, "lit"),
           block([(c, white) for c in sides], "sides"),
           block([(c, white) for c in sides + near + far], "capped"),
           "clear_color 0.101960784314 0.109803921569 0.149019607843 1", "enable depth_test")
    n = 4 * len(lit_q)
    ns, nc = 4 * len(sides), 4 * len(sides + near + far)
    ambient = ["stencil_mask 255", "clear color depth stencil", "stencil_mask %d" % m,
               "draw_arrays ambient quads 0 %d" % n]
    count_on = ["color_mask 0 0 0 0", "depth_mask 0", "enable stencil_test", "stencil_func always 0 %d" % m]
    lit = ["color_mask 1 1 1 1", "depth_mask 1", "stencil_func equal 0 %d" % m, "stencil_op keep keep keep",
           "depth_func equal", "draw_arrays lit quads 0 %d" % n, "depth_func less", "disable stencil_test"]

    def method(zfail, two_sided):
        arr, cnt = ("capped", nc) if zfail else ("sides", ns)
        draw = "draw_arrays %s quads 0 %d" % (arr, cnt)
        up, down = "incr_wrap", "decr_wrap"
        if two_sided:
            if zfail:
                ops = ["stencil_op_separate back keep %s keep" % up, "stencil_op_separate front keep %s keep" % down]
            else:
                ops = ["stencil_op_separate front keep keep %s" % up, "stencil_op_separate back keep keep %s" % down]
            return ops + [draw]
        if zfail:
            return ["enable cull_face", "cull_face front", "stencil_op keep %s keep" % up, draw,
                    "cull_face back", "stencil_op keep %s keep" % down, draw, "disable cull_face"]
        return ["enable cull_face", "cull_face back", "stencil_op keep keep %s" % up, draw,
                "cull_face front", "stencil_op keep keep %s" % down, draw, "cull_face back", "disable cull_face"]
    pf.start("ambient", "The scene in ambient colours only (what the shadows show).")
    pf.add(ambient)
    names = {(False, True): "zpass_two_sided", (False, False): "zpass_two_pass",
             (True, True): "zfail_two_sided", (True, False): "zfail_two_pass"}
    notes = {(False, True): "z-pass, two-sided: front faces INCR_WRAP and back faces DECR_WRAP on depth pass, one draw of the side quads (no caps needed: the eye is outside the volumes).",
             (False, False): "z-pass in two passes: back faces culled and INCR_WRAP, then front faces culled and DECR_WRAP.",
             (True, True): "z-fail, two-sided: back faces INCR_WRAP and front faces DECR_WRAP on depth fail, one draw of the capped volumes.",
             (True, False): "z-fail in two passes: front faces culled and INCR_WRAP on depth fail, then back faces culled and DECR_WRAP."}
    for key in ((False, True), (False, False), (True, True), (True, False)):
        pf.start(names[key], notes[key])
        if key != (False, True):
            pf.lines.append("same_as zpass_two_sided")
        pf.add(ambient, count_on, method(*key), lit)
    pf.start("counts", """The z-pass count itself, read back (rule 12): for each plane b, a window
quad with stencil_func equal 2^b 2^b adds 2^b to red and 2^(7-b) to green
(blend_func one one), so red is the count and small counts are bright.""")
    pf.add(ambient, count_on, method(False, True), "color_mask 1 1 1 1", "depth_mask 1",
           "stencil_op keep keep keep", "clear_color 0 0 0 1", "clear color", "disable depth_test",
           "enable blend", "blend_func one one")
    for b in range(planes):
        pf.add("stencil_func equal %d %d" % (1 << b, 1 << b),
               "begin quads window colors=ub",
               "  v 0 0 0 rgba %d %d 0 255" % (1 << b, 1 << (7 - b)),
               "  v 320 0 0 rgba %d %d 0 255" % (1 << b, 1 << (7 - b)),
               "  v 320 240 0 rgba %d %d 0 255" % (1 << b, 1 << (7 - b)),
               "  v 0 240 0 rgba %d %d 0 255" % (1 << b, 1 << (7 - b)), "end")
    pf.add("disable blend", "enable depth_test", "disable stencil_test",
           "clear_color 0.101960784314 0.109803921569 0.149019607843 1")
    return pf


def gen_shadows():
    return [gen_shadow_file("mp_shadow_volumes", 8), gen_shadow_file("mp_shadow_volumes_planes1", 1),
            gen_shadow_file("mp_shadow_volumes_planes4", 4)]


GENERATORS.append(gen_shadows)


# ---- 6. composition through stencil masks, front and back draw buffers -----------------------
def window_quad(x0, y0, x1, y1, rgba):
    """A window-coordinate quad; the right and top edges 1/16 in, so no pixel centre lies on
    its diagonal (docs/passes.md section 4 rule 2)."""
    return quad((x0, y0, 0), (x1 - 0.0625, y0, 0), (x1 - 0.0625, y1 - 0.0625, 0), (x0, y1 - 0.0625, 0), rgba)


def window_block(quads):
    lines = block(quads)
    lines[0] = "begin quads window colors=ub"
    return lines


def gen_composition():
    pf = PassFile("mp_composition", """
mp_composition.pass: composition of several passes through stencil masks (the seed's
"composicion"), with draw-buffer selection between the front and back colour buffers.
Two stencil planes hold three regions: 0 the main view, 1 a round inset (a second
camera), 2 a status strip.  Each region is drawn by its own pass through stencil_func
equal.  Frame 1 is composed in the back buffer and swap_buffers shows it (front);
frame 2 is composed in the back while the displayed frame 1 gets an overlay drawn
straight into the front (draw_buffer front) through the same stencil mask.  Images
show the back buffer, so the passes that show the front swap first.  On OSMesa, whose
colour buffer is single (front-left only), fixel-ref keeps the second colour buffer in
host memory and exchanges it with glReadPixels / glDrawPixels (docs/passes.md).
docs/multipass.md, docs/examples/composition.c.""",
                  ["color_buffer rgba8888", "depth_buffer 24", "stencil_buffer 2"])
    floor = tiles(-8, -8, 8, 8, 8, 8, FLOOR_A, FLOOR_B)
    boxes = scene_boxes() + box_shaded((-0.5, 0, 1), (0.5, 1, 2), (96, 200, 96))
    pf.add(block(floor, "floor"), block(boxes, "boxes"), "enable depth_test")
    rim = ring([232, 150, 0], 56, 56, 32, ([1, 0, 0], [0, 1, 0]))
    porthole = fan_block([232, 150, 0], rim, (40, 40, 40, 255), (40, 40, 40, 255), window=True)
    strip = window_quad(0, 0, 320, 36, (16, 24, 48, 255))
    cams = {"a1": ((2.5, 5, 12), (0, 1, -1)), "b": ((0.5, 12, 3.5), (0, 0, -1)), "a2": ((-3, 5.5, 11), (0, 1, -1))}

    def view(cam, ref, sky):
        return ["stencil_func equal %d 3" % ref, "matrix_mode projection", "load_identity", FRUSTUM,
                "matrix_mode modelview", matrix_line("load_matrix", look_at(*cams[cam])),
                "clear depth", "disable depth_test",
                # the sky: a window quad through the stencil (glClear ignores the stencil)
                window_block([window_quad(0, 0, 320, 240, sky + (255,))]), "enable depth_test",
                "draw_arrays floor quads 0 %d" % (4 * len(floor)), "draw_arrays boxes quads 0 %d" % (4 * len(boxes))]

    def bars(values, rgba, background=True):
        return ["stencil_func equal 2 3", window_block(
            ([strip] if background else []) +
            [window_quad(8 + 104 * k, 8, 8 + 104 * k + v, 28, rgba) for k, v in enumerate(values) if v])]
    masks = ["stencil_mask 255", "clear stencil", "stencil_mask 3", "enable stencil_test", "stencil_op keep keep replace",
             "stencil_func always 1 3", porthole, "stencil_func always 2 3", window_block([strip]),
             "stencil_op keep keep keep"]
    sky1, sky2 = (77, 102, 153), (102, 77, 128)
    pf.start("masks", "The stencil masks: value 1 in the round inset, 2 in the status strip (drawn in colour too).")
    pf.add("clear_color 0 0 0 1", "clear color depth", "disable depth_test", masks, "enable depth_test",
           "disable stencil_test")
    pf.start("frame1", """Frame 1 in the back buffer, three passes through the stencil: the main
view (stencil 0), the inset from a second camera (1, depth cleared first), the
status bars (2).""")
    pf.add("enable stencil_test", view("a1", 0, sky1), view("b", 1, sky2), "disable depth_test",
           bars([40, 72, 24], (96, 224, 96, 255)), "enable depth_test", "disable stencil_test")
    pf.start("frame2", """swap_buffers: frame 1 is now the front (displayed); frame 2 is composed in
the back the same way from a moved camera.""")
    pf.add("swap_buffers", "enable stencil_test", view("a2", 0, sky1), view("b", 1, sky2),
           "disable depth_test", bars([88, 16, 64], (96, 224, 96, 255)), "enable depth_test",
           "disable stencil_test")
    pf.start("front_overlay", """draw_buffer front: an alert bar drawn into the displayed frame 1 through
the strip's stencil value, without touching frame 2; then swap_buffers to show it.""")
    pf.add("draw_buffer front", "enable stencil_test", "disable depth_test", bars([0, 0, 96], (240, 64, 48, 255), False),
           "enable depth_test", "disable stencil_test", "draw_buffer back", "swap_buffers")
    pf.start("frame2_again", """swap_buffers again: frame 2 is back where it was, untouched by the
front-buffer overlay (same_as frame2).""")
    pf.lines.append("same_as frame2")
    pf.add("swap_buffers")
    return [pf]


GENERATORS.append(gen_composition)

# ---- 8. depth peeling with two depth buffers (the peel buffer) ---------------------------
def mat_mul(a, b):
    """a * b, column-major 4x4."""
    return [sum(a[k * 4 + r] * b[c * 4 + k] for k in range(4)) for c in range(4) for r in range(4)]


def frustum_matrix(l, r, b, t, n, f):
    return [2 * n / (r - l), 0, 0, 0, 0, 2 * n / (t - b), 0, 0,
            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1,
            0, 0, -2 * f * n / (f - n), 0]


def rotated_pane(angle, half_w, y0, y1, rgba):
    """A vertical pane through the y axis turned by angle degrees about it."""
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    a, b = (-half_w * c, 0, half_w * s), (half_w * c, 0, -half_w * s)
    return quad((a[0], y0, a[2]), (b[0], y0, b[2]), (b[0], y1, b[2]), (a[0], y1, a[2]), rgba)


def peel_layers(draw, layers):
    """Back-to-front peeling with the peel buffer: after the opaque scene the peel buffer
    holds its depth; each layer takes two passes over the transparent geometry: the
    farthest fragment in front of the peel buffer (depth cleared to 0, depth_func greater,
    peel_func less, colour writes off), then that layer blended (depth_func equal), and
    its depth copied into the peel buffer for the next layer."""
    out = ["peel_copy", "peel_func less", "peel_test 1"]
    for _ in range(layers):
        out += ["clear_depth 0", "clear depth", "depth_func greater", "color_mask 0 0 0 0", draw,
                "depth_func equal", "depth_mask 0", "color_mask 1 1 1 0", "enable blend", draw,
                "disable blend", "depth_mask 1", "peel_copy"]
    return out + ["peel_test 0", "clear_depth 1", "depth_func less", "color_mask 1 1 1 1"]


def gen_peeling_file(name, depth):
    pf = PassFile(name, """
%s.pass: transparency without sorting, the seed's "two Z-buffers": depth peeling with
fixel's peel buffer (a second, read-only depth buffer and its own comparison; OSMesa
renders it with a depth texture of the copied depth buffer, ARB_shadow and the alpha
test).  Each layer is peeled from the back in two passes (find it, blend it), as
docs/multipass.md explains.  Four parallel panes, where a sort is exact, peeled give the
sorted image (same_as); four panes crossing on one axis, where no order of the polygons
is right, peeled are right per pixel.""" % name,
                  ["color_buffer rgba8888", "depth_buffer %d" % depth, "peel_buffer 1"])
    cam = camera_setup(pf, (3, 4.5, 10), (0, 1.25, 0))
    floor = tiles(-8, -8, 8, 8, 8, 8, FLOOR_A, FLOOR_B)
    boxes = box_shaded((-4, 0, -5), (-2, 2.5, -3), (208, 64, 40)) + box_shaded((2.5, 0, -4), (4, 1.5, -2.5), (64, 96, 208))
    parallel = [pane(-3.0, 0.5, 0.25, 2.75, 1.5, (255, 200, 40, 128)),
                pane(-1.5, 2.0, 0.75, 3.25, 0.5, (40, 200, 255, 112)),
                pane(-0.5, 3.0, 0.0, 2.25, -0.5, (240, 64, 200, 144)),
                pane(-2.25, 1.25, 1.25, 3.75, -1.5, (96, 255, 96, 96))]
    crossing = [rotated_pane(a, 1.75, 0.125, 2.875, rgba) for a, rgba in
                ((15, (255, 200, 40, 128)), (60, (40, 200, 255, 112)),
                 (105, (240, 64, 200, 144)), (150, (96, 255, 96, 96)))]
    pf.add(block(floor, "floor"), block(boxes, "boxes"), block(parallel, "parallel"),
           block(crossing, "crossing"))
    opaque = ["clear color depth", "draw_arrays floor quads 0 %d" % (4 * len(floor)),
              "draw_arrays boxes quads 0 %d" % (4 * len(boxes))]
    pf.add(SKY, "enable depth_test", "blend_func src_alpha one_minus_src_alpha")
    pf.start("opaque", "The opaque floor and boxes with the depth test.")
    pf.add(opaque)
    pf.start("sorted_parallel", """Four parallel panes sorted back to front on the host (fx_depth_sort's
order), blended with depth writes off: exact, since no two of them interpenetrate.""")
    pf.add(opaque, "enable blend", "depth_mask 0", "color_mask 1 1 1 0",
           tri_block(depth_sorted(triangles_of(parallel), cam)), "color_mask 1 1 1 1",
           "depth_mask 1", "disable blend")
    pf.start("peeled_parallel", """The same panes drawn in the file's order, nearest first, and peeled in four
layers: the sorted image again (same_as sorted_parallel).""")
    pf.lines.append("same_as sorted_parallel")
    pf.add(opaque, peel_layers("draw_arrays parallel quads 0 16", 4))
    pf.start("sorted_crossing", """Four panes crossing on one vertical axis, sorted by their centroids as
fx_depth_sort does: every pane is partly in front of and partly behind another, so
any order of the polygons is wrong somewhere (the near halves of the far panes are
drawn under the far halves of the near ones).""")
    pf.add(opaque, "enable blend", "depth_mask 0", "color_mask 1 1 1 0",
           tri_block(depth_sorted(triangles_of(crossing), cam)), "color_mask 1 1 1 1",
           "depth_mask 1", "disable blend")
    pf.start("peeled_crossing", """The crossing panes peeled in four layers (at most four lie over a pixel):
right per pixel, with no sort.""")
    pf.add(opaque, peel_layers("draw_arrays crossing quads 0 16", 4))
    return [pf]


def gen_peeling():
    return gen_peeling_file("mp_peeling", 24) + gen_peeling_file("mp_peeling_d16", 16)


GENERATORS.append(gen_peeling)


# ---- 9. shadow map: a spot light's depth texture, compared (ARB_shadow) -----------------
MAP = 128
LIGHT_EYE, LIGHT_AT = (-4, 9, 3), (0.5, 0, -0.5)
LIGHT_NEAR, LIGHT_FAR, LIGHT_HALF = 4, 20, 2.0
BIAS = [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1]


def shadow_scene():
    """Floor, two boxes and a plate on a post: the plate shades the boxes and the floor."""
    floor = tiles(-7, -7, 7, 7, 7, 7, (200, 190, 170, 255), (150, 140, 128, 255))
    objects = (box_shaded((-2.5, 0, -1.5), (-1, 1.5, 0), (208, 96, 64)) +
               box_shaded((1, 0, -3), (2.5, 3, -1.5), (96, 128, 216)) +
               box_shaded((-0.25, 0, 1), (0.25, 2.25, 1.5), (160, 160, 160)) +
               box_shaded((-1.5, 2.25, 0), (1, 2.5, 2.5), (96, 200, 120)))
    return floor + objects


def scaled(quads, f):
    return [(c, shade(rgba[:3], f)) for c, rgba in quads]


def gen_shadow_map_file(name, depth, shadow_unit):
    other = 1 - shadow_unit
    pf = PassFile(name, """
%s.pass: shadow mapping with a spot light (ARB_depth_texture + ARB_shadow, GL 1.4).
The scene is drawn from the light into a %dx%d corner of the buffer (its border
cleared to depth 0: outside the square spot everything is shaded), the depth buffer
copied into a depth%d texture (copy_tex_depth), then the scene from the camera: in
ambient colours, then again with depth_func equal and blend one one in the lit
colours, modulated by the map compared with each fragment's r / q (texgen
eye_linear on s, t, r, q, the texture matrix the light's bias * projection * view).
Without polygon offset on the map the lit surfaces shade themselves (acne); with it
they do not; LINEAR filters four comparisons (percentage-closer).  The map is on
texture unit %d.""" % (name, MAP, MAP, depth, shadow_unit),
                  ["color_buffer rgba8888", "depth_buffer %d" % depth])
    scene = shadow_scene()
    n = 4 * len(scene)
    pf.add(block(scene, "lit"), block(scaled(scene, 0.35), "ambient"), block(scaled(scene, 0.65), "direct"))
    pf.add("texture shadow depth%d %d %d" % (depth, MAP, MAP), "  fill " + "0" * (4 if depth == 16 else 8), "end")
    light_view = look_at(LIGHT_EYE, LIGHT_AT)
    light_proj = frustum_matrix(-LIGHT_HALF, LIGHT_HALF, -LIGHT_HALF, LIGHT_HALF, LIGHT_NEAR, LIGHT_FAR)
    tex_matrix = mat_mul(BIAS, mat_mul(light_proj, light_view))

    def light_pass(offset):
        out = ["viewport 0 0 %d %d" % (MAP, MAP), "matrix_mode projection", "load_identity",
               "frustum %s %s %s %s %d %d" % (num(-LIGHT_HALF), num(LIGHT_HALF), num(-LIGHT_HALF),
                                              num(LIGHT_HALF), LIGHT_NEAR, LIGHT_FAR),
               "matrix_mode modelview", matrix_line("load_matrix", light_view),
               "clear_color 0 0 0 1", "clear color",
               "enable scissor_test", "scissor 0 0 %d %d" % (MAP, MAP), "clear_depth 0",
               "clear depth", "scissor 1 1 %d %d" % (MAP - 2, MAP - 2),
               "clear_depth 1", "clear depth", "disable scissor_test"]
        if offset:
            out += ["polygon_offset 1.5 4", "enable polygon_offset_fill"]
        out += ["draw_arrays lit quads 0 %d" % n, "disable polygon_offset_fill",
                "copy_tex_depth shadow 0 0", "viewport 0 0 %d %d" % (W, H)]
        return out

    cam = look_at((7, 7.5, 10), (0, 0.75, -0.5))

    def camera_pass(filt, func="lequal"):
        out = ["matrix_mode projection", "load_identity", FRUSTUM, "matrix_mode modelview",
               matrix_line("load_matrix", cam), SKY, "clear color depth",
               "draw_arrays ambient quads 0 %d" % n, "texture_filter shadow %s %s" % (filt, filt),
               "texture_compare shadow compare_r_to_texture %s" % func,
               "active_texture %d" % shadow_unit, "bind_texture shadow", "enable texture_2d",
               "tex_env texture_env_mode modulate"]
        for c in "strq":
            row = ["1" if k == "strq".index(c) else "0" for k in range(4)]
            out += ["texgen_mode %s eye_linear" % c, "texgen_plane %s eye_plane %s" % (c, " ".join(row)),
                    "enable texture_gen_%s" % c]
        out += ["matrix_mode texture", matrix_line("load_matrix", tex_matrix), "matrix_mode modelview",
                "depth_func equal", "enable blend", "blend_func one one",
                "draw_arrays direct quads 0 %d" % n, "disable blend", "depth_func less",
                "disable texture_2d"] + ["disable texture_gen_%s" % c for c in "strq"] + [
                "matrix_mode texture", "load_identity", "matrix_mode modelview",
                "active_texture %d" % other]
        return out

    pf.add("enable depth_test", "texture_wrap shadow clamp_to_edge clamp_to_edge",
           "depth_texture_mode shadow luminance", "active_texture %d" % other)
    pf.start("light_view", """The scene as the light sees it, in the %dx%d corner whose depth becomes
the map (border depth 0).""" % (MAP, MAP))
    pf.add(light_pass(False))
    pf.start("no_offset", """The map drawn without polygon offset, NEAREST: each lit surface compares
its own depth with itself, so half of it shades (acne).""")
    pf.add(light_pass(False), camera_pass("nearest"))
    pf.start("offset", """The map drawn with polygon_offset 1.5 4 (pushed back a little): the acne
is gone; shadows of the plate and the boxes remain.""")
    pf.add(light_pass(True), camera_pass("nearest"))
    pf.start("offset_linear", """The same map filtered LINEAR: four comparisons weighted bilinearly
(percentage-closer filtering), soft shadow edges one texel wide.""")
    pf.add(light_pass(True), camera_pass("linear"))
    return [pf]


def gen_shadow_map():
    return gen_shadow_map_file("mp_shadow_map", 24, 0) + gen_shadow_map_file("mp_shadow_map_d16", 16, 1)


GENERATORS.append(gen_shadow_map)


if __name__ == "__main__":
    main()
