#!/usr/bin/env python3
"""Writes the panel-size corpus (issue 16) into tests/passes/ as panel_<W>x<H>.pass, one
file per size small SPI and parallel panels have: 320x240, 240x240, 135x240, 480x320,
160x128 and 800x480.  Each file draws through the matrix calls a user writes (`ortho 0 W
0 H`, `frustum`, `rotate`, `translate`), not through window coordinates or host-side
matrices, because those calls are what issue 16 found imprecise:

  ui        a pixel-aligned 2D UI through ortho 0 W 0 H: panels, buttons and a progress
            bar (rectangles with integer corners), 1-pixel lines drawn as thin quads (the
            borders of the screen among them), and a concave polygon (a star) filled by
            stencil INVERT: a fan from one vertex inverts the stencil, a screen quad
            draws where it is odd
  aa        jittered-ortho accumulation antialiasing: the projection's box moved by 8
            sub-pixel offsets (ortho -jx W-jx -jy H-jy), ACCUM 1/8 each, RETURN 1, of a
            scene of rotated shapes
  blend     a blend grid with every factor: 15 source factors (src_alpha_saturate too)
            by 14 destination factors, one cell each, over destinations of known alpha
  floor     a perspective textured floor at a grazing angle (camera 1 unit up, looking
            3 degrees down, the floor running 64 units out and behind the eye: near
            plane cuts), LINEAR filtering and REPEAT with a seam in the texture (its
            left and right columns differ), tiled 10 x 4 times

    tools/passgen/gen_panel.py [--out tests/passes] [--measure]

--measure writes the files with `tolerance max=1` on every pass instead of the budgets
below: run them through tools/harness/run-conformance -v to read the figures the budgets take.

Edit this script and regenerate rather than editing those files.

How the files stay comparable (docs/passes.md section 4):
- UI geometry has integer corners, so no pixel centre lies on an edge of a rectangle or
  a line; the star's edges and its fan's edges from vertex 0 are integer vectors (dx,
  dy) with dx / g or dy / g even (g their gcd), which keeps every centre off them
  (rule 2; `tie_free_int`).
- The antialiased scene's corners are multiples of 1/16 whose edge vectors have coprime
  components in 1/16 units, and no corner meets a centre under any jitter (rule 14,
  `tie_free`); the jitters are multiples of 1/16.
- Colours are bytes (colors=ub); the blend constant and clear colours are k/255
  (rules 3, 8).  Each grid cell is blended once per pass (rule 9); rgba8888 with every
  destination alpha drawn first (rule 7).
- Matrix parameters are dyadic (exact in S15.16), so fixel and GL get the same
  matrices up to their arithmetic: the point of the files is that fixel's arithmetic
  now keeps the precision (docs/raster.md, matrix precision).
Tolerances are measured (TOLERANCES below): each pass allows max(floor, 1 LSB), the
floor being softpipe against llvmpipe as tools/harness/run-conformance prints it.
"""
import argparse
import functools
import math
import os

import passlib

PANELS = [(320, 240), (240, 240), (135, 240), (480, 320), (160, 128), (800, 480)]

FACTORS_SRC = ["zero", "one", "src_color", "one_minus_src_color", "dst_color",
               "one_minus_dst_color", "src_alpha", "one_minus_src_alpha", "dst_alpha",
               "one_minus_dst_alpha", "constant_color", "one_minus_constant_color",
               "constant_alpha", "one_minus_constant_alpha", "src_alpha_saturate"]
FACTORS_DST = FACTORS_SRC[:-1]


# Coordinates on a grid of 2^-16 (S15.16), written exactly.
num = functools.partial(passlib.num, step=65536)


def quad_lines(x0, y0, x1, y1, rgba, z=0):
    return ["  v %s %s %s rgba %d %d %d %d" % (num(x), num(y), num(z), *rgba)
            for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))]


def rects_block(rects):
    """Axis-aligned rectangles (x0, y0, x1, y1, rgba) as one quads block."""
    lines = ["begin quads colors=ub"]
    for x0, y0, x1, y1, rgba in rects:
        lines += quad_lines(x0, y0, x1, y1, rgba)
    return lines + ["end"]


class Rng:
    """A small LCG, so the files do not depend on Python's random module."""

    def __init__(self, seed):
        self.x = seed & 0xFFFFFFFF

    def next(self):
        self.x = (self.x * 1103515245 + 12345) & 0xFFFFFFFF
        return (self.x >> 16) & 0x7FFF

    def int(self, lo, hi):
        return lo + self.next() % (hi - lo + 1)


# ---- tie rules -------------------------------------------------------------------------
def int_edge_ok(a, b):
    """An edge between integer points passes through no pixel centre (k + 1/2, l + 1/2)
    unless both dx / g and dy / g are odd."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    g = math.gcd(abs(dx), abs(dy))
    return g != 0 and ((dx // g) % 2 == 0 or (dy // g) % 2 == 0)


def tie_free_int(poly):
    """poly's integer corners nudged by up to 3 pixels until no centre lies on an edge of
    the polygon or of its fan from corner 0 (the INVERT fan draws both)."""
    g = [tuple(p) for p in poly]

    def edges(c, upto):
        e = [(c[k], c[(k + 1) % len(c)]) for k in range(upto + 1) if k + 1 < len(c) or upto == len(c) - 1]
        e += [(c[0], c[k]) for k in range(2, upto + 1)]
        return e
    steps = [(a, b) for r in range(0, 4) for a in range(-r, r + 1) for b in range(-r, r + 1)
             if max(abs(a), abs(b)) == r]
    for k in range(len(g)):
        for dx, dy in steps:
            cand = list(g)
            cand[k] = (g[k][0] + dx, g[k][1] + dy)
            es = [(cand[i], cand[i + 1]) for i in range(k)] + [(cand[0], cand[i]) for i in range(2, k + 1)]
            if k == len(g) - 1:
                es.append((cand[k], cand[0]))
            if all(int_edge_ok(a, b) for a, b in es):
                g = cand
                break
        else:
            raise SystemExit("tie_free_int: no nudge found")
    closed = [(g[i], g[(i + 1) % len(g)]) for i in range(len(g))] + [(g[0], g[i]) for i in range(2, len(g) - 1)]
    assert all(int_edge_ok(a, b) for a, b in closed)
    return g


def tie_free(poly, jitters):
    """poly's corners (multiples of 1/16 pixel) nudged by multiples of 1/16 until no pixel
    centre lies on an edge (a quad's diagonal v0-v2 included) under any jitter: every edge
    vector, in 1/16 units, has coprime components and no corner lands on a centre
    (as tools/passgen/gen_texture.py does)."""
    g = [(round(x * 16), round(y * 16)) for x, y in poly]
    jit = [(round(jx * 16), round(jy * 16)) for jx, jy in jitters]

    def corner_ok(c):
        return all((c[0] + jx) % 16 != 8 or (c[1] + jy) % 16 != 8 for jx, jy in jit)

    def edge_ok(a, b):
        return math.gcd(abs(b[0] - a[0]), abs(b[1] - a[1])) == 1

    def edges(c):
        e = [(c[k], c[(k + 1) % len(c)]) for k in range(len(c))]
        if len(c) == 4:
            e.append((c[0], c[2]))
        return e
    steps = [(a, b) for r in range(0, 4) for a in range(-r, r + 1) for b in range(-r, r + 1)
             if max(abs(a), abs(b)) == r]
    for k in range(len(g)):
        for dx, dy in steps:
            cand = list(g)
            cand[k] = (g[k][0] + dx, g[k][1] + dy)
            es = [(cand[i], cand[i + 1]) for i in range(k)]
            if k == len(g) - 1:
                es += [(cand[k], cand[0])]
            if len(g) == 4 and k >= 2:
                es.append((cand[0], cand[2]))
            if corner_ok(cand[k]) and all(edge_ok(a, b) for a, b in es):
                g = cand
                break
        else:
            raise SystemExit("tie_free: no nudge found")
    assert all(edge_ok(a, b) for a, b in edges(g)) and all(corner_ok(c) for c in g)
    return [(x / 16.0, y / 16.0) for x, y in g]


# ---- files -------------------------------------------------------------------------------
class PassFile(passlib.PassFile):
    def __init__(self, name, w, h, description, header):
        super().__init__(name, passlib.generated_header(__file__) + ["size %d %d" % (w, h)] +
                         header + ["note " + l.strip() for l in description.strip().split("\n")])

    def start(self, name, note):
        self.start_pass(name, [l.strip() for l in note.strip().split("\n")])
        self.lines += TOLERANCES.get("%s:%s" % (self.name, name), TOLERANCES.get("*:" + name, []))


# Tolerances with the figures that justify them: 'floor' is softpipe against llvmpipe
# (tools/harness/run-conformance -v), measured on every panel file; see set_tolerances().
TOLERANCES = {}

# Measured with tools/harness/run-conformance -v at every size: for the aa pass, per size,
# the pixels over 1 LSB on softpipe (where the floor, softpipe against llvmpipe, has a
# coverage pixel of its own).
AA_SOFTPIPE_OVER = {(480, 320): 1}


def set_tolerances():
    for (w, h) in PANELS:
        name = "panel_%dx%d" % (w, h)
        TOLERANCES[name + ":ui"] = [
            "note Tolerance 0: identical on both drivers (integer corners, no centre on an",
            "note edge; the floor is 0 too)."]
        over = AA_SOFTPIPE_OVER.get((w, h), 0)
        TOLERANCES[name + ":aa"] = [
            "note Tolerance 1 LSB: 8 truncated accumulations of smooth colours (floor: 1 LSB on",
            "note at most 4 px%s)." % (
                "; softpipe differs from llvmpipe by up to 29 on %d px at an edge, which fixel"
                "\nnote and llvmpipe agree on" % over if over else ""),
            "tolerance max=1"] + (["tolerance over=%d driver=softpipe" % over] if over else [])
        TOLERANCES[name + ":blend"] = [
            "note Tolerance 1 LSB on llvmpipe: it rounds s fs and d fd separately (rule 9; the",
            "note floor is 1 LSB on every fractional cell); softpipe identical.",
            "tolerance max=1 driver=llvmpipe"]
        TOLERANCES[name + ":floor"] = [
            "note Tolerance 1 LSB: the floor (the drivers agree within 1 LSB everywhere).  The",
            "note seam on the far rows is where it is tight: there u changes by tens of texels",
            "note per row, and the near-plane cuts put vertices on the guard band, 10240 pixels out,",
            "note whose position deltas the knots' weights keep whole (docs/raster.md, knots).",
            "tolerance max=1"]


# ---- the passes ---------------------------------------------------------------------------
def ortho_2d(w, h, jx=0.0, jy=0.0):
    return ["matrix_mode projection", "load_identity",
            "ortho %s %s %s %s -1 1" % (num(-jx), num(w - jx), num(-jy), num(h - jy)),
            "matrix_mode modelview", "load_identity"]


def ui_pass(pf, w, h):
    r = Rng(w * 1000 + h)
    s = min(w, h)
    m = max(2, s // 24)                       # margin
    bar = max(12, h // 10)                    # title bar height
    rects = [(0, h - bar, w, h, (40, 56, 96, 255)),                  # title bar
             (m, m, w - m, h - bar - m, (224, 224, 216, 255))]      # client area
    # buttons: a row of k, integer sizes from the panel size
    k = 3 if w < 200 else 4
    bw = (w - 2 * m - (k + 1) * m) // k
    bh = max(8, h // 8)
    for i in range(k):
        x0 = 2 * m + i * (bw + m)
        rgba = [(200, 64, 48, 255), (64, 160, 72, 255), (56, 96, 200, 255), (208, 168, 40, 255)][i]
        rects.append((x0, 2 * m, x0 + bw, 2 * m + bh, rgba))
        rects.append((x0 + 1, 2 * m + 1, x0 + bw - 1, 2 * m + 2, (255, 255, 255, 255)))   # highlight
    # a progress bar: trough and a fill of r.int() pixels
    py = 2 * m + bh + m
    rects.append((2 * m, py, w - 2 * m, py + max(4, h // 30), (96, 96, 104, 255)))
    rects.append((2 * m, py, 2 * m + r.int(1, w - 4 * m - 1), py + max(4, h // 30), (48, 200, 224, 255)))
    # 1-px lines as thin quads: the screen border, separators, a grid of ticks
    lines = [(0, 0, w, 1), (0, h - 1, w, h), (0, 0, 1, h), (w - 1, 0, w, h),
             (m, h - bar - 1, w - m, h - bar)]
    for i in range(1, 8):
        x = m + i * (w - 2 * m) // 8
        lines.append((x, py + max(4, h // 30) + 2, x + 1, py + max(4, h // 30) + 2 + m))
    for i in range(6):
        y0 = r.int(m, h - bar - m - 1)
        x0 = r.int(m, w // 2)
        lines.append((x0, y0, r.int(x0 + 1, w - m), y0 + 1))
    line_rgba = (16, 16, 24, 255)
    pf.start("ui", """A pixel-aligned 2D UI through ortho 0 W 0 H: panels, buttons, a
progress bar (rectangles with integer corners), 1-pixel lines as thin quads (the
screen's border among them) and a star filled by stencil INVERT: a fan from one of its
vertices inverts the stencil (colour writes off), then a screen quad draws where the
stencil is 1.""")
    pf.add(ortho_2d(w, h), "clear_color 0 0 0 1", "stencil_mask 255", "clear color stencil",
           rects_block(rects), rects_block([l + (line_rgba,) for l in lines]))
    # the star: 5 points, in the upper client area, integer corners kept tie free
    cx, cy = w // 2, (py + h - bar) // 2 + m
    ro = max(8, min(w // 4, (h - bar - py) // 2 - m))
    ri = ro * 2 // 5
    star = []
    for i in range(10):
        a = math.pi / 2 + i * math.pi / 5
        rr = ro if i % 2 == 0 else ri
        star.append((cx + round(rr * math.cos(a)), cy + round(rr * math.sin(a))))
    star = tie_free_int(star)
    pf.add("color_mask 0 0 0 0", "enable stencil_test", "stencil_func always 0 255",
           "stencil_op keep keep invert", "begin triangle_fan colors=ub")
    pf.add(["  v %d %d 0 rgba 255 255 255 255" % p for p in star])
    pf.add("end", "color_mask 1 1 1 1", "stencil_func equal 255 255", "stencil_op keep keep keep",
           rects_block([(0, 0, w, h, (232, 184, 24, 255))]), "disable stencil_test")


def aa_scene(w, h, jitters):
    """Rotated shapes in pixel units: a big triangle, a rotated square and a thin sliver,
    tie free under every jitter."""
    def rot(cx, cy, rr, n, phase):
        return [(cx + rr * math.cos(phase + 2 * math.pi * i / n), cy + rr * math.sin(phase + 2 * math.pi * i / n))
                for i in range(n)]
    tri = tie_free([(w * 0.08, h * 0.1), (w * 0.9, h * 0.28), (w * 0.3, h * 0.92)], jitters)
    sq = tie_free(rot(w * 0.62, h * 0.6, min(w, h) * 0.22, 4, 0.4), jitters)
    sliver = tie_free([(w * 0.12, h * 0.8), (w * 0.95, h * 0.86), (w * 0.13, h * 0.83)], jitters)
    lines = ["begin triangles colors=ub"]
    for (x, y), rgba in zip(tri, [(255, 51, 25, 255), (51, 255, 25, 255), (25, 51, 255, 255)]):
        lines.append("  v %s %s 0 rgba %d %d %d %d" % (num(x), num(y), *rgba))
    for (x, y) in sliver:
        lines.append("  v %s %s 0 rgba 16 16 16 255" % (num(x), num(y)))
    lines.append("end")
    lines.append("begin quads colors=ub")
    for (x, y) in sq:
        lines.append("  v %s %s 0 rgba 255 230 51 255" % (num(x), num(y)))
    lines.append("end")
    return lines


JITTERS = [(0.5, 0.3125), (0.1875, 0.6875), (0.8125, 0.0625), (0.375, 0.9375),
           (0.9375, 0.5625), (0.0625, 0.1875), (0.625, 0.8125), (0.3125, 0.4375)]


def aa_pass(pf, w, h):
    pf.start("aa", """Accumulation antialiasing through a jittered ortho: for each of 8 offsets
(multiples of 1/16 pixel) the projection is ortho -jx W-jx -jy H-jy, the scene (a
smooth triangle, a rotated square, a thin dark sliver) drawn and ACCUM 1/8 added;
RETURN 1.""")
    pf.add("clear_accum 0 0 0 0", "clear accum", "clear_color 0 0 0 1")
    scene = aa_scene(w, h, JITTERS)
    for jx, jy in JITTERS:
        pf.add(ortho_2d(w, h, jx, jy), "clear color", scene, "accum accum 0.125")
    pf.add("accum return 1", ortho_2d(w, h))


def blend_pass(pf, w, h):
    cols, rows = len(FACTORS_DST), len(FACTORS_SRC)
    cw, ch = w // cols, h // rows
    x0, y0 = (w - cw * cols) // 2, (h - ch * rows) // 2
    r = Rng(w * 7 + h * 13)
    dst = []
    for j in range(rows):
        for i in range(cols):
            rgba = (r.int(0, 255), r.int(0, 255), r.int(0, 255), r.int(0, 255))
            dst.append((x0 + i * cw, y0 + j * ch, x0 + (i + 1) * cw, y0 + (j + 1) * ch, rgba))
    pf.start("blend", """A blend grid with every factor: row j the source factor (zero ... src_alpha_saturate,
bottom to top), column i the destination factor (zero ... one_minus_constant_alpha,
left to right).  Each cell holds a destination of known colour and alpha (drawn
without blending), then one source quad blended with blend_color 0.2 0.4 0.6 0.8 (k/255).""")
    pf.add(ortho_2d(w, h), "clear_color 0 0 0 0", "clear color", rects_block(dst),
           "blend_color 0.2 0.4 0.6 0.8", "enable blend")
    for j, sf in enumerate(FACTORS_SRC):
        for i, df in enumerate(FACTORS_DST):
            rgba = (r.int(0, 255), r.int(0, 255), r.int(0, 255), r.int(0, 255))
            pf.add("blend_func %s %s" % (sf, df),
                   rects_block([(x0 + i * cw, y0 + j * ch, x0 + (i + 1) * cw, y0 + (j + 1) * ch, rgba)]))
    pf.add("disable blend")


def seam_texture():
    """64x16 RGBA: a ramp across s, dark at s = 0 and bright at s = 1, so REPEAT puts a
    hard seam where s wraps (LINEAR blends texel 63 with texel 0 there); across t the
    ramp is slight, so t, which a grazing view squeezes most, wraps smoothly."""
    return ["texture seam rgba8888 64 16",
            "  gradient 182040ff f0d860ff 1c2844ff f4dc68ff",
            "end", "texture_filter seam linear linear", "texture_wrap seam repeat repeat"]


# The floor: camera FLOOR_EYE over the plane y = 0, pitched down FLOOR_PITCH degrees;
# the floor runs from 4 units behind the eye (cut by the near plane) to FLOOR_FAR ahead,
# 80 wide, s = x / 8 (10 repeats across) and t = -z / 16.  The far rows then sample
# about one texel per pixel across and several along (the grazing view), where LINEAR
# without mipmaps is still well defined; the drivers agree there to 1 LSB.
FLOOR_EYE, FLOOR_PITCH, FLOOR_NEAR, FLOOR_FAR = 1, 3, 0.25, 64


def floor_pass(pf, w, h):
    top = FLOOR_NEAR * 0.5        # 53 degrees vertical field of view
    right = top * w / h
    pf.start("floor", """A perspective textured floor at a grazing angle: frustum with near %s and
far 128, the camera %d unit over the floor and pitched %d degrees down (rotate and
translate); the floor runs from 4 units behind the eye to %d ahead (near-plane cuts), 80
wide, tiled 10 x 4 times by a 64x16 texture with LINEAR filtering, REPEAT and a seam
where s wraps (its left and right columns differ).""" % (num(FLOOR_NEAR), FLOOR_EYE, FLOOR_PITCH, FLOOR_FAR))
    pf.add("matrix_mode projection", "load_identity",
           "frustum %s %s %s %s %s 128" % (num(-right), num(right), num(-top), num(top), num(FLOOR_NEAR)),
           "matrix_mode modelview", "load_identity", "rotate %d 1 0 0" % FLOOR_PITCH,
           "translate 0 -%d 0" % FLOOR_EYE,
           "clear_color 0.6 0.8 0.941176470588 1", "clear color depth", "enable depth_test",
           "enable texture_2d", "bind_texture seam", "tex_env texture_env_mode replace",
           "begin quads",
           "  v -40 0 4 tc 0 -5 -0.25",
           "  v 40 0 4 tc 0 5 -0.25",
           "  v 40 0 %d tc 0 5 %s" % (-FLOOR_FAR, num(FLOOR_FAR / 16)),
           "  v -40 0 %d tc 0 -5 %s" % (-FLOOR_FAR, num(FLOOR_FAR / 16)),
           "end", "disable texture_2d", "disable depth_test")


def gen_panel(w, h):
    name = "panel_%dx%d" % (w, h)
    pf = PassFile(name, w, h, """
%s.pass: a %dx%d panel drawn through the matrix calls a user writes (issue 16):
a pixel-aligned UI through ortho 0 %d 0 %d, accumulation antialiasing through a
jittered ortho, a blend grid with every factor, and a perspective textured floor at a
grazing angle (LINEAR, REPEAT, a texture seam).  Generated by tools/passgen/gen_panel.py.""" % (
        name, w, h, w, h),
                  ["color_buffer rgba8888", "depth_buffer 24", "stencil_buffer 8", "accum_buffer 16"])
    pf.add(seam_texture())
    ui_pass(pf, w, h)
    aa_pass(pf, w, h)
    blend_pass(pf, w, h)
    floor_pass(pf, w, h)
    return pf


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="tests/passes")
    ap.add_argument("--measure", action="store_true",
                    help="write every pass with 'tolerance max=1' only, so that "
                         "tools/harness/run-conformance -v prints the pixels over 1 LSB to budget")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    set_tolerances()
    if args.measure:
        for k in TOLERANCES:
            TOLERANCES[k] = ["tolerance max=1"]
    files = [gen_panel(w, h) for w, h in PANELS]
    for f in files:
        f.write(args.out)
    print("wrote %d files to %s" % (len(files), args.out))


if __name__ == "__main__":
    main()
