#!/usr/bin/env python3
"""Writes the texturing, fog and accumulation-buffer conformance corpus (issues 4 and 5)
into tests/passes/: tex_*.pass, fog_*.pass and accum_*.pass.

    tools/passgen/gen_texture.py [--out tests/passes]

Edit this script and regenerate rather than editing those files.  Every file is
deterministic (fixed-seed generators pick texels and colours).

Rules the files follow (docs/passes.md section 4, plus these):
- Window-coordinate quads have integer corners except the right edge at x - 1/16, so no
  pixel centre lies on an edge; their texture coordinates are affine in x and y and
  evaluated at the corners, with dyadic values (cells 2^k pixels wide, ranges in 1/64
  steps), so fixel's S15.16 coordinates equal GL's doubles exactly.
- Nearest sampling never meets a texel boundary at a pixel centre: coordinates are
  offset by 1/64 texel (window quads) where a boundary could land on a centre.
- Colours are bytes (colors=ub) or k/255, so both sides start from the same 8-bit values.
- Texel data of RGB565 / RGBA5551 textures in the environment and combiner tests use
  only 5- and 6-bit values whose bit replication (fixel, llvmpipe) equals GL's exact
  conversion c * 255 / 31 (softpipe): the format tests show the others.
- Tolerances come from the floor (softpipe vs llvmpipe) measured on each pass: fixel
  stays within max(floor, 1 LSB) of each driver.  The note of every pass with a
  non-zero tolerance says why (TOLERANCES below).
"""
import argparse
import math
import os
import random

import passlib
from passlib import num, unit

# 5-bit and 6-bit values whose bit-replicated expansion equals round(v * 255 / (2^n - 1))
SAFE5 = [v for v in range(32) if ((v << 3) | (v >> 2)) == round(v * 255 / 31)]
SAFE6 = [v for v in range(64) if ((v << 2) | (v >> 4)) == round(v * 255 / 63)]

FORMATS = ["rgba8888", "rgb565", "rgba4444", "rgba5551", "l8", "a8", "la88", "p4", "p8"]
BITS = {"rgba8888": 32, "rgb565": 16, "rgba4444": 16, "rgba5551": 16, "la88": 16,
        "l8": 8, "a8": 8, "i8": 8, "p8": 8, "p4": 4}


# Colours written as numbers become k/255 (the nearest), so that fixel's 8-bit colours and
# GL's floats start equal: 0.5 would be 127.5, a tie each side may round its own way.
COLOR_COMMANDS = ("color", "clear_color", "fog_color", "tex_env_color", "blend_color")


def to255(x):
    v = float(x)
    if v < 0 or v > 1:
        return x
    return unit(round(v * 255))


def hexv(v, bits):
    return "%0*x" % ((bits + 3) // 4, v)


# ---- texel values ------------------------------------------------------------------------
def rand_texel(rnd, fmt, safe=False):
    """A random packed value of fmt; safe: 5/6-bit channels from SAFE5/SAFE6 only."""
    c5 = (lambda: rnd.choice(SAFE5)) if safe else (lambda: rnd.randrange(32))
    c6 = (lambda: rnd.choice(SAFE6)) if safe else (lambda: rnd.randrange(64))
    if fmt == "rgba8888":
        return rnd.randrange(1 << 32)
    if fmt == "rgb565":
        return c5() << 11 | c6() << 5 | c5()
    if fmt == "rgba4444":
        return rnd.randrange(1 << 16)
    if fmt == "rgba5551":
        return c5() << 11 | c5() << 6 | c5() << 1 | rnd.randrange(2)
    if fmt == "la88":
        return rnd.randrange(1 << 16)
    if fmt == "p4":
        return rnd.randrange(16)
    return rnd.randrange(256)


def rand_palette(rnd, pfmt, n, safe=True):
    return [rand_texel(rnd, pfmt, safe) for _ in range(n)]


class Texture:
    """A texture block: explicit levels (lists of packed values, t = 0 row first) or
    generator lines."""

    def __init__(self, name, fmt, w, h, palette_fmt=None, mipmaps=False):
        self.name, self.fmt, self.w, self.h = name, fmt, w, h
        self.palette_fmt, self.mipmaps = palette_fmt, mipmaps
        self.levels = []      # each: list of lines (texels ... or a generator line)
        self.palette = None   # list of packed values

    def level_values(self, values):
        bits = BITS[self.fmt]
        w = max(1, self.w >> len(self.levels))
        lines = []
        for j in range(0, len(values), w):
            lines.append("  texels " + " ".join(hexv(v, bits) for v in values[j:j + w]))
        self.levels.append(lines)
        return self

    def level_line(self, line):
        self.levels.append(["  " + line])
        return self

    def lines(self):
        opts = ""
        if self.palette_fmt:
            opts += " palette=" + self.palette_fmt
        if self.mipmaps:
            opts += " mipmaps"
        out = ["texture %s %s %d %d%s" % (self.name, self.fmt, self.w, self.h, opts)]
        if self.palette is not None:
            pb = 16 if self.palette_fmt == "rgb565" else 32
            for k in range(0, len(self.palette), 16):
                out.append("  palette " + " ".join(hexv(v, pb) for v in self.palette[k:k + 16]))
        for l, ls in enumerate(self.levels):
            if l:
                out.append("  level %d" % l)
            out.extend(ls)
        out.append("end")
        return out


def noise_texture(name, fmt, w, h, seed, safe=False, palette_fmt=None, mipmaps=False):
    rnd = random.Random(seed)
    t = Texture(name, fmt, w, h, palette_fmt, mipmaps)
    if fmt in ("p4", "p8"):
        t.palette = rand_palette(rnd, palette_fmt, 16 if fmt == "p4" else 256, safe=safe)
    t.level_values([rand_texel(rnd, fmt, safe) for _ in range(w * h)])
    return t


# ---- geometry ----------------------------------------------------------------------------
class WQuad:
    """Window quad: pixels x0..x1-1, y0..y1-1 (GL window coordinates, y up).  tc maps a
    unit to (s0, t0, s1, t1): the coordinates at (x0, y0) and (x1, y1), affine between
    (evaluated at the right edge x1 - 1/16).  rgba: one colour or four (v0..v3 =
    lower-left, lower-right, upper-right, upper-left), bytes."""

    def __init__(self, x0, y0, x1, y1, rgba=(255, 255, 255, 255), tc=None, z=0.0, fog=None,
                 q=None):
        self.x0, self.y0, self.x1, self.y1 = x0, y0, x1, y1
        self.rgba = rgba if isinstance(rgba[0], (tuple, list)) else [rgba] * 4
        self.tc = tc or {}
        self.z = z
        self.fog = fog      # four fog coordinates or None
        self.q = q          # unit -> four q values (projective) or None

    def lines(self):
        xr = self.x1 - 0.0625
        vs = [(self.x0, self.y0), (xr, self.y0), (xr, self.y1), (self.x0, self.y1)]
        out = []
        for k, (x, y) in enumerate(vs):
            s = "  v %s %s %s" % (num(x), num(y), num(self.z))
            s += " rgba " + " ".join(str(c) for c in self.rgba[k])
            for u in sorted(self.tc):
                s0, t0, s1, t1 = self.tc[u]
                fs = (x - self.x0) / (self.x1 - self.x0)
                ft = (y - self.y0) / (self.y1 - self.y0)
                ss, tt = s0 + (s1 - s0) * fs, t0 + (t1 - t0) * ft
                if self.q and u in self.q:
                    qq = self.q[u][k]
                    s += " tc %d %s %s 0 %s" % (u, num(ss * qq), num(tt * qq), num(qq))
                else:
                    s += " tc %d %s %s" % (u, num(ss), num(tt))
            if self.fog:
                s += " fog %s" % num(self.fog[k])
            out.append(s)
        return out


class PassFile(passlib.PassFile):
    def __init__(self, name, about, w, h, color="rgba8888", depth=0, stencil=0, accum=0):
        super().__init__(name, passlib.generated_header(__file__) + ["# " + l for l in about] +
                         passlib.buffer_lines(w, h, color, depth, stencil, accum))
        self.w, self.h = w, h
        self.npass = 0

    def texture(self, t):
        self.lines.extend(t.lines())

    def pass_(self, name, notes):
        """Starts a pass; its tolerance (TOLERANCES, which the generator may fill after
        this call) is written with the file."""
        self.npass += 1
        self.start_pass(name, notes)
        self.lines.append(("TOL", "%s:%s" % (self.name, name)))

    def text(self):
        """The file with its tolerance and same_as markers resolved and colours written
        as numbers turned into k/255 (to255)."""
        lines = []
        ub_block = False
        for l in self.lines:
            if isinstance(l, tuple) and l[0] == "SAME":
                st = SAME_TOLERANCES.get("%s:%s" % (self.name, l[1]), "")
                lines.append(("same_as %s %s" % (l[1], st)).rstrip())
                continue
            if isinstance(l, tuple):
                tl, why = TOLERANCES.get(l[1], ([], []))
                lines += ["note " + n for n in why] + ["tolerance " + t for t in tl]
                continue
            w = l.split()
            if w and w[0] in ("begin", "array"):
                ub_block = "colors=ub" in w
            if w and w[0] in COLOR_COMMANDS:
                l = " ".join([w[0]] + [to255(x) for x in w[1:]])
            elif w and w[0] == "v" and "rgba" in w and not ub_block:
                k = w.index("rgba")
                w[k + 1:k + 5] = [to255(x) for x in w[k + 1:k + 5]]
                l = "  " + " ".join(w)
            lines.append(l)
        return "\n".join(lines) + "\n"


def grid(w, h, cols, rows, cell_w, cell_h, gap=2, ox=2, oy=2):
    """Lower-left corners of a grid of cells, row 0 at the top, in reading order."""
    out = []
    for r in range(rows):
        for c in range(cols):
            out.append((ox + c * (cell_w + gap), h - oy - cell_h - r * (cell_h + gap)))
    return out


def grid_size(cols, rows, cell_w, cell_h, gap=2, margin=2):
    return (2 * margin + cols * cell_w + (cols - 1) * gap,
            2 * margin + rows * cell_h + (rows - 1) * gap)


def smooth_colors(rnd):
    return [(rnd.randrange(256), rnd.randrange(256), rnd.randrange(256), rnd.randrange(256))
            for _ in range(4)]


# ---- tolerances --------------------------------------------------------------------------
# "file:pass" -> ([tolerance lines], [note lines justifying them]).  Measured floors
# (softpipe vs llvmpipe) decide them; see each note.
TOL_565_EXPANSION = ["Tolerance 1 LSB: 5- and 6-bit texel channels.  softpipe converts them",
                     "exactly (c * 255 / 31 rounded), llvmpipe and fixel replicate the top bits",
                     "(r << 3 | r >> 2): 4 of 32 5-bit and 10 of 64 6-bit values come out 1 LSB",
                     "apart (floor: the same pixels)."]
TOL_BILINEAR = ["Tolerance 1 LSB: bilinear filtering; llvmpipe uses 8-bit weights and is 1",
                "LSB off the exact value on a share of the pixels (measured), softpipe is",
                "exact in float, fixel uses 12-bit weights (floor: 1 LSB)."]
TOL_INTERP = ["Tolerance 1 LSB: interpolated colours and texture arithmetic round",
              "differently in the drivers (floor: 1 LSB)."]
TOL_ENV = ["Tolerance 1 LSB: texture environments on interpolated colours; softpipe",
           "computes in float, llvmpipe and fixel in 8-bit fixed point (floor: 1 LSB)."]
TOL_COMBINE = ["Tolerance 1 LSB: fixel rounds each combiner product to 8.8 before the final",
               "rounding, the drivers keep floats; ADD_SIGNED's a + b - 1/2 always ends",
               "in half an LSB, which each side rounds its own way (floor 0 to 1)."]
TOL_FOG = ["Tolerance 1 LSB: the fog blend of smooth colours (floor: 1 LSB)."]
TOL_SEAM = ["27 px over: softpipe's 4 subpixel bits at the floor / wall seam (floor: 27 px)."]
TOLERANCES = {}
SAME_TOLERANCES = {}   # "file:other pass" -> "max=.. over=.." of a same_as line


def tol(key, lines, why):
    TOLERANCES[key] = (lines, why)


# ---- tex_formats -------------------------------------------------------------------------
FORMAT_CASES = [("rgba8888", None), ("rgb565", None), ("rgba4444", None), ("rgba5551", None),
                ("l8", None), ("a8", None), ("la88", None), ("p4", "rgb565"), ("p4", "rgba8888"),
                ("p8", "rgb565"), ("p8", "rgba8888"), ("p4", "rgba8888")]
# sizes of the small and big texture of each case: the last one is odd-sized (p4 rows of
# a non-whole number of bytes)
FORMAT_SIZES = [((8, 8), (32, 32))] * 11 + [((7, 5), (29, 19))]


def gen_tex_formats():
    cols, rows, cell = 4, 3, 32
    w, h = grid_size(cols, rows, cell, cell)
    pf = PassFile("tex_formats", [
        "tex_formats.pass: every texture format (rgba8888 rgb565 rgba4444 rgba5551 l8 a8",
        "la88, p4 and p8 with rgb565 and rgba8888 palettes), each an 8x8 texture of random",
        "texels (a 32x32 one for the minified cells; the last cell a p4 texture of 7x5 and",
        "29x19), drawn with REPLACE (so A8 takes the",
        "primary colour's RGB and L8 / RGB the primary's alpha, GL 1.5 table 3.22) on window",
        "quads magnified 4x and minified (2.75 and 1.5 texels per pixel, REPEAT)."], w, h)
    small, big = [], []
    for k, (fmt, pal) in enumerate(FORMAT_CASES):
        name = fmt + ("_" + pal if pal else "")
        (sw, sh), (bw, bh) = FORMAT_SIZES[k]
        name += "" if (sw, sh) == (8, 8) else "_%dx%d" % (sw, sh)
        ts = noise_texture("s_" + name, fmt, sw, sh, 100 + k, palette_fmt=pal)
        tb = noise_texture("b_" + name, fmt, bw, bh, 200 + k, palette_fmt=pal)
        pf.texture(ts)
        pf.texture(tb)
        small.append(ts.name)
        big.append(tb.name)
    corners = grid(w, h, cols, rows, cell, cell)
    rnd = random.Random(5)
    prim = [(rnd.randrange(256), rnd.randrange(256), rnd.randrange(256), rnd.randrange(256))
            for _ in FORMAT_CASES]
    o = 1.0 / 64

    def cells(ratio, big):
        # ratio texels per pixel, offset by 1/64 texel (in s and t)
        qs = []
        for k in range(len(FORMAT_CASES)):
            x, y = corners[k]
            tw, th = FORMAT_SIZES[k][1 if big else 0]
            qs.append(WQuad(x, y, x + cell, y + cell, prim[k],
                            {0: (o / tw, o / th, (o + ratio * cell) / tw, (o + ratio * cell) / th)}))
        return qs
    pf.array("mag", cells(0.25, False))
    pf.array("min", cells(2.75, True))
    pf.array("min1", cells(1.5, True))

    def draw_all(arr, texs, minf, magf, notes, pname):
        pf.pass_(pname, notes)
        pf.add("clear_color 0 0 0 0", "clear color", "enable texture_2d",
               "tex_env texture_env_mode replace")
        for k, t in enumerate(texs):
            pf.add("texture_filter %s %s %s" % (t, minf, magf), "bind_texture " + t)
            pf.draw(arr, k, 1)
        pf.add("disable texture_2d")

    draw_all("mag", small, "nearest", "nearest",
             ["Magnified 4x, NEAREST: every texel as the format's expansion to 8 bits."],
             "nearest_mag")
    draw_all("mag", small, "nearest", "linear",
             ["Magnified 4x, LINEAR magnification (min NEAREST: the min/mag switch at 0)."],
             "linear_mag")
    draw_all("min", big, "nearest", "linear",
             ["Minified 2.75 texels per pixel, NEAREST minification (mag LINEAR)."],
             "nearest_min")
    draw_all("min", big, "linear", "nearest",
             ["Minified 2.75 texels per pixel, LINEAR minification without mipmaps."],
             "linear_min")
    draw_all("min1", big, "linear", "linear",
             ["Minified 1.5 texels per pixel with REPEAT (48 texels across), LINEAR."],
             "linear_min_repeat")
    return pf


# ---- tex_wrap ----------------------------------------------------------------------------
WRAPS = ["repeat", "clamp_to_edge", "mirrored_repeat"]


def gen_tex_wrap():
    cols, rows, cell = 9, 2, 32
    w, h = grid_size(cols, rows, cell, cell)
    pf = PassFile("tex_wrap", [
        "tex_wrap.pass: the nine wrap_s x wrap_t combinations (columns: s repeat, clamp,",
        "mirrored for t repeat, then t clamp, then t mirrored) on coordinates from -1.25 to",
        "2.25; top row magnified (a 4x4 / 5x3 texture), bottom row minified (32x32 / 24x40).",
        "Power-of-two and non-power-of-two textures, NEAREST and LINEAR."], w, h)
    textures = {
        "pot": (noise_texture("pot_small", "rgba8888", 4, 4, 11),
                noise_texture("pot_big", "rgba8888", 32, 32, 12)),
        "npot": (noise_texture("npot_small", "rgba8888", 5, 3, 13),
                 noise_texture("npot_big", "rgba8888", 24, 40, 14)),
    }
    for a, b in textures.values():
        pf.texture(a)
        pf.texture(b)
    corners = grid(w, h, cols, rows, cell, cell)
    rnd = random.Random(9)
    qs = []
    # 1/64-texel offsets keep texel boundaries off the centres for every size used
    for r in range(rows):
        for c in range(cols):
            x, y = corners[r * cols + c]
            o = 1.0 / 256
            qs.append(WQuad(x, y, x + cell, y + cell, (255, 255, 255, 255),
                            {0: (-1.25 + o, -1.25 + o, 2.25 + o, 2.25 + o)}))
    pf.array("cells", qs)
    for kind, (small, big) in textures.items():
        for filt in ("nearest", "linear"):
            pname = "%s_%s" % (kind, filt)
            pf.pass_(pname, ["%s textures, %s filtering." % (
                "Power-of-two" if kind == "pot" else "Non-power-of-two", filt.upper())])
            pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
                   "tex_env texture_env_mode replace")
            for r, t in enumerate((small.name, big.name)):
                pf.add("texture_filter %s %s %s" % (t, filt, filt), "bind_texture " + t)
                for c in range(cols):
                    pf.add("texture_wrap %s %s %s" % (t, WRAPS[c % 3], WRAPS[c // 3]))
                    pf.draw("cells", r * cols + c, 1)
            pf.add("disable texture_2d")
    return pf


# ---- tex_perspective ---------------------------------------------------------------------
def checker(name, fmt, n, c0, c1, size=1, mipmaps=False):
    t = Texture(name, fmt, n, n, mipmaps=mipmaps)
    t.level_line("checker %s %s size=%d" % (c0, c1, size))
    return t


def gen_tex_perspective():
    w, h = 128, 96
    pf = PassFile("tex_perspective", [
        "tex_perspective.pass: perspective-correct texture coordinates on steep planes in a",
        "frustum (near 1, far 64): checkerboards (8x8 texels, 2-texel squares) repeated 8",
        "times on a floor, a wall and a rotated plane, NEAREST and LINEAR without mipmaps,",
        "and a window-coordinate quad with w from 0.5 to 4."], w, h, depth=24)
    pf.texture(checker("chk", "rgba8888", 8, "ffffffff", "2040c0ff", size=2))
    pf.texture(checker("chk565", "rgb565", 8, "ffff", "f800", size=1))
    pf.add("matrix_mode projection", "load_identity", "frustum -0.75 0.75 -0.5625 0.5625 1 64",
           "matrix_mode modelview", "load_identity")

    def floor_plane(tcs=8):
        pf.add("begin quads",
               "  v -6 -1 -1.25 tc 0 0 0",
               "  v 6 -1 -1.25 tc 0 %d 0" % tcs,
               "  v 6 -1 -60 tc 0 %d %d" % (tcs, tcs * 4),
               "  v -6 -1 -60 tc 0 0 %d" % (tcs * 4),
               "end")

    for filt in ("nearest", "linear"):
        pname = "floor_" + filt
        pf.pass_(pname, ["A floor from z = -1.25 to -60 under the eye (y = -1), the checkerboard",
                         "repeated 8 x 32 times, %s filtering (both min and mag)." % filt.upper()])
        pf.add("clear_color 0.1 0.1 0.1 1", "clear_depth 1", "clear color depth",
               "enable depth_test", "enable texture_2d", "tex_env texture_env_mode replace",
               "texture_filter chk %s %s" % (filt, filt), "bind_texture chk")
        floor_plane()
        pf.add("disable texture_2d", "disable depth_test")
    pf.pass_("walls", ["A corridor: left and right walls and a ceiling receding from z = -1 to",
                       "-48, MODULATE with smooth vertex colours, NEAREST, REPEAT and MIRRORED."])
    pf.add("clear_color 0 0 0 1", "clear_depth 1", "clear color depth", "enable depth_test",
           "enable texture_2d", "tex_env texture_env_mode modulate",
           "texture_filter chk nearest nearest", "texture_wrap chk mirrored_repeat repeat",
           "bind_texture chk",
           "begin quads",
           "  v -2 -1 -1 rgba 1 0.5 0.5 1 tc 0 0 0",
           "  v -2 -1 -48 rgba 0.5 1 0.5 1 tc 0 12 0",
           "  v -2 1.5 -48 rgba 0.5 0.5 1 1 tc 0 12 1.5",
           "  v -2 1.5 -1 rgba 1 1 1 1 tc 0 0 1.5",
           "  v 2 -1 -48 rgba 1 0.5 0.5 1 tc 0 -12 0",
           "  v 2 -1 -1 rgba 0.5 1 0.5 1 tc 0 0 0",
           "  v 2 1.5 -1 rgba 0.5 0.5 1 1 tc 0 0 1.5",
           "  v 2 1.5 -48 rgba 1 1 1 1 tc 0 -12 1.5",
           "end",
           "texture_wrap chk repeat repeat", "texture_filter chk565 nearest nearest",
           "bind_texture chk565",
           "begin quads",
           "  v -2 1.5 -1 tc 0 0 0",
           "  v 2 1.5 -1 tc 0 4 0",
           "  v 2 1.5 -48 tc 0 4 24",
           "  v -2 1.5 -48 tc 0 0 24",
           "end",
           "disable texture_2d", "disable depth_test")
    pf.pass_("rotated", ["A plane rotated 65 degrees about x and 30 about z, checkerboard 8 x 8,",
                         "LINEAR filtering, REPEAT."])
    pf.add("clear_color 0 0 0 1", "clear_depth 1", "clear color depth", "enable depth_test",
           "enable texture_2d", "tex_env texture_env_mode replace",
           "texture_filter chk linear linear", "bind_texture chk",
           "push_matrix", "translate 0 -0.25 -6", "rotate -65 1 0 0", "rotate 30 0 0 1",
           "begin quads",
           "  v -4 -4 0 tc 0 0 0",
           "  v 4 -4 0 tc 0 8 0",
           "  v 4 4 0 tc 0 8 8",
           "  v -4 4 0 tc 0 0 8",
           "end", "pop_matrix", "disable texture_2d", "disable depth_test")
    pf.pass_("window_w", ["Window-coordinate quads with w = 0.5, 1, 4 and 2 at the corners:",
                          "attributes interpolated against w (fixel's fx_draw_window), NEAREST",
                          "and LINEAR side by side."])
    pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
           "tex_env texture_env_mode modulate")
    for k, filt in enumerate(("nearest", "linear")):
        x0 = 4 + 62 * k
        o = 1.0 / 1024   # keeps texel boundaries off the pixel centres here
        pf.add("texture_filter chk %s %s" % (filt, filt), "bind_texture chk",
               "begin quads window",
               "  v %d 4 0 0.5 rgba 1 1 1 1 tc 0 %s %s" % (x0, num(o), num(o)),
               "  v %s 4 0 1 rgba 1 0.5 0.25 1 tc 0 %s %s" % (num(x0 + 56 - 0.0625), num(4 + o), num(o)),
               "  v %s 90 0 4 rgba 0.25 0.5 1 1 tc 0 %s %s" % (num(x0 + 56 - 0.0625), num(4 + o), num(4 + o)),
               "  v %d 90 0 2 rgba 0.5 1 0.5 1 tc 0 %s %s" % (x0, num(o), num(4 + o)),
               "end")
    pf.add("disable texture_2d")
    pf.pass_("linear_magnified", [
        "A checkerboard (white / blue, 1-texel squares) magnified about 7 to 30 times on a",
        "window quad with w from 1 to 8 (strong perspective), LINEAR: across each texel",
        "edge the colour ramps over several pixels, so a texture coordinate off by d",
        "texels shows as about 220 d LSB.  Left: the quad's corners on the 1/256 grid."])
    pf.texture(checker("chk1", "rgba8888", 8, "ffffffff", "2040c0ff", size=1))
    o = 1.0 / 1024
    pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
           "tex_env texture_env_mode replace", "texture_filter chk1 linear linear",
           "bind_texture chk1", "begin quads window",
           "  v 4 4 0 1 tc 0 %s %s" % (num(o), num(o)),
           "  v 123.9375 4 0 8 tc 0 %s %s" % (num(4 + o), num(o)),
           "  v 123.9375 92 0 8 tc 0 %s %s" % (num(4 + o), num(3 + o)),
           "  v 4 92 0 1 tc 0 %s %s" % (num(o), num(3 + o)),
           "end", "disable texture_2d")
    pf.pass_("offgrid_vertices", [
        "Attributes of vertices that lie off the 1/256-pixel grid.  Window quads 64 px",
        "wide whose left edge is at x0 - 0.0015 px, NEAREST on a 64x1 texture of",
        "alternating texels mapped 1:1 so that the texel coordinate at each pixel centre",
        "is 0.0005 above an integer (GL: texel i).  Rasterizers snap the vertices (softpipe",
        "to 1/16, llvmpipe and fixel to 1/256 px); a renderer that also interpolates the",
        "attributes over the snapped triangle moves the mapping by up to 1/512 px and lands",
        "on the texel before.  Rows: x0 = 32, 32.25 (both minus 0.0015) and 32.25 exactly."])
    alt = Texture("alt", "rgba8888", 64, 1)
    alt.level_values([0xff2020ff if i % 2 == 0 else 0x20ff20ff for i in range(64)])
    pf.texture(alt)
    pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
           "tex_env texture_env_mode replace", "texture_filter alt nearest nearest",
           "bind_texture alt", "begin quads window")
    for k, (xg, off) in enumerate(((32, -0.0015), (32.25, -0.0015), (32.25, 0.0))):
        x0 = xg + off
        # u(x) = x - x0 + u0 with u(i + 0.5) = i + 0.0005 relative to the grid origin xg
        u0 = 0.0005 - 0.5 + off
        y0 = 60 - 10 * k
        xr = x0 + 64 - 0.0625   # the right edge 1/16 left of x0 + 64: no centre on the diagonal
        s0, s1 = u0 / 64, (u0 + 64 - 0.0625) / 64
        for x, sv, y in ((x0, s0, y0), (xr, s1, y0), (xr, s1, y0 + 8), (x0, s0, y0 + 8)):
            pf.add("  v %s %s 0 tc 0 %s 0.5" % (repr(round(x, 6)), y, repr(round(sv, 9))))
    pf.add("end", "disable texture_2d")
    return pf


# ---- tex_mipmap --------------------------------------------------------------------------
MIN_FILTERS = ["nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
               "nearest_mipmap_linear", "linear_mipmap_linear"]
# texels per pixel (x 16) for the constant-lambda cells; lambda = log2(k / 16)
RATIOS16 = [12, 16, 20, 22, 23, 24, 28, 32, 40, 48, 56, 72, 96, 160, 300]


def level_colors():
    # one colour per level of a 64x64 texture (7 levels), far apart in every channel
    return ["ff2000ff", "00ff40ff", "4000ffff", "ffff00ff", "00ffffff", "ff00ffff", "808080ff"]


def gen_tex_mipmap():
    cell = 16
    cols, rows = len(RATIOS16), len(MIN_FILTERS)
    w, h = grid_size(cols, rows, cell, cell)
    pf = PassFile("tex_mipmap", [
        "tex_mipmap.pass: mipmap level selection.  Each cell is a window quad whose",
        "texture coordinates step by k/16 texels per pixel in x and y (columns: k = %s)," % (
            " ".join(map(str, RATIOS16))),
        "so lambda = log2(k/16) is the same at every pixel (-0.42 .. 4.23); rows are the",
        "minification filters nearest linear nearest_mipmap_nearest linear_mipmap_nearest",
        "nearest_mipmap_linear linear_mipmap_linear, magnification LINEAR.  GL 3.8.8:",
        "with LINEAR magnification and NEAREST_MIPMAP_* minification the min/mag switch",
        "is at lambda = 0.5 (k = 22 magnifies, k = 23 minifies); MIPMAP_NEAREST takes",
        "level ceil(lambda + 1/2) - 1."], w, h)
    solid = Texture("solid", "rgba8888", 64, 64)
    for c in level_colors():
        solid.level_line("fill " + c)
    pf.texture(solid)
    noisy = noise_texture("noisy", "rgba8888", 64, 64, 31, mipmaps=True)
    pf.texture(noisy)
    corners = grid(w, h, cols, rows, cell, cell)
    qs = []
    rnd = random.Random(3)
    for r in range(rows):
        for c, k in enumerate(RATIOS16):
            x, y = corners[r * cols + c]
            ratio = k / 16.0
            o = (rnd.randrange(64) + 1.0 / 64) / 64   # texel offset, off the boundaries
            s0 = o
            s1 = s0 + ratio * cell / 64
            qs.append(WQuad(x, y, x + cell, y + cell, (255, 255, 255, 255), {0: (s0, s0, s1, s1)}))
    pf.array("cells", qs)
    for tex in ("solid", "noisy"):
        pname = "ratios_" + tex
        what = ("levels of one colour each (ff2000 00ff40 4000ff ffff00 00ffff ff00ff 808080):"
                " the colour shows the level and the LINEAR_MIPMAP blend weight"
                if tex == "solid" else "random texels, box-filtered mipmaps (the mipmaps flag)")
        pf.pass_(pname, ["Texture: 64x64, " + what + "."])
        pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
               "tex_env texture_env_mode replace", "bind_texture " + tex)
        for r, f in enumerate(MIN_FILTERS):
            pf.add("texture_filter %s %s linear" % (tex, f), "bind_texture " + tex)
            pf.draw("cells", r * cols, cols)
        pf.add("disable texture_2d")
    # incomplete chains: a mipmap filter with one level (GL: texturing off for the unit)
    pf.pass_("incomplete", [
        "A single-level texture with GL's default NEAREST_MIPMAP_LINEAR minification is",
        "incomplete: the unit acts as if texturing were disabled (the primary colour shows).",
        "Second row: a chain missing its last level (64x64 down to 2x2).  Third row: the",
        "same chain with LINEAR minification is complete."])
    one = noise_texture("one", "rgba8888", 64, 64, 41)
    pf.texture(one)
    part = Texture("part", "rgba8888", 64, 64)
    for c in level_colors()[:6]:
        part.level_line("fill " + c)
    pf.texture(part)
    pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
           "tex_env texture_env_mode modulate", "color 0.5 0.75 1 1", "bind_texture one")
    pf.draw("cells", 0, cols)
    pf.add("bind_texture part", "texture_filter part linear_mipmap_linear linear",
           "bind_texture part")
    pf.draw("cells", cols, cols)
    pf.add("texture_filter part linear linear", "bind_texture part")
    pf.draw("cells", 2 * cols, cols)
    pf.add("disable texture_2d", "color 1 1 1 1")

    # rotated mapping: u, v change along both x and y
    pf.pass_("rotated_ratio", [
        "Constant lambda with rotated coordinates: u and v both change along x and y",
        "(45 degrees), |d(u,v)/dx| = |d(u,v)/dy| = k/16 texels.  GL's rho is the length of",
        "the derivative vector, k/16; the max-of-components approximation GL allows gives",
        "k/16 / sqrt(2) (half a level lower)."])
    qs = []
    for r in range(2):
        for c, k in enumerate(RATIOS16):
            x, y = corners[r * cols + c]
            ratio = k / 16.0
            d = round(ratio / math.sqrt(2) / 64 * 65536) / 65536.0   # per pixel in s and t
            # rotated: s = s0 + d (x + y), t = t0 + d (y - x); exact coordinates at corners
            s0, t0 = 0.3125 + 1.0 / 4096, 0.6875 + 1.0 / 4096
            vs = []
            for (px, py) in [(x, y), (x + cell - 0.0625, y), (x + cell - 0.0625, y + cell),
                             (x, y + cell)]:
                dx, dy = px - x, py - y
                vs.append("  v %s %s 0 tc 0 %s %s" % (num(px), num(py), num(s0 + d * (dx + dy)),
                                                        num(t0 + d * (dy - dx))))
            qs.append(vs)
    pf.add("array rot window")
    for vs in qs:
        pf.add(*vs)
    pf.add("end")
    pf.add("clear_color 0 0 0 1", "clear color", "enable texture_2d",
           "tex_env texture_env_mode replace",
           "texture_filter solid linear_mipmap_linear linear", "bind_texture solid",
           "draw_arrays rot quads 0 %d" % (4 * cols),
           "texture_filter solid nearest_mipmap_nearest linear", "bind_texture solid",
           "draw_arrays rot quads %d %d" % (4 * cols, 4 * cols),
           "disable texture_2d")
    # receding planes
    def floor_pass(pname, tex, f, notes, frustum, near):
        pf.pass_(pname, notes)
        pf.add("clear_color 0.1 0.1 0.1 1", "clear color",
               "matrix_mode projection", "push_matrix", "load_identity",
               "frustum " + frustum, "matrix_mode modelview",
               "enable texture_2d", "tex_env texture_env_mode replace",
               "texture_filter %s %s linear" % (tex, f), "bind_texture " + tex,
               "begin quads",
               "  v -8 -1 %s tc 0 0 0" % num(-near),
               "  v 8 -1 %s tc 0 16 0" % num(-near),
               "  v 8 -1 -64 tc 0 16 64",
               "  v -8 -1 -64 tc 0 0 64",
               "end", "disable texture_2d",
               "matrix_mode projection", "pop_matrix", "matrix_mode modelview")
    for f in MIN_FILTERS[2:]:
        floor_pass("floor_" + f, "noisy", f, [
            "A floor receding from z = -3 to -64 seen through a narrow frustum (+-0.25 x",
            "+-0.1875 at the near plane), the noisy texture (box-filtered mipmaps) repeated",
            "16 x 64 times, %s minification, LINEAR magnification." % f,
            "The view is narrow so that u changes little along y: there rho's GL vector",
            "length and the drivers' approximations agree, and the pass checks the filter."],
            "-0.25 0.25 -0.1875 0.1875 1 64", 3)
    for f in ("nearest_mipmap_nearest", "linear_mipmap_linear"):
        floor_pass("wide_solid_" + f, "solid", f, [
            "The floor from z = -1 to -64 through a wide frustum (+-0.75), the texture with",
            "one colour per level, %s: the colour bands are the lines of equal" % f,
            "lambda.  Towards the sides u changes along y too, and rho differs by formula:",
            "GL 3.8.8's length of the derivative vectors (fixel; llvmpipe's bands bend the",
            "same way) or the max of the components GL also allows (softpipe: straight bands)."],
            "-0.75 0.75 -0.5625 0.5625 1 64", 1)
    return pf


# ---- tex_env -----------------------------------------------------------------------------
ENV_MODES = ["replace", "modulate", "decal", "blend", "add"]
BASE_TEXTURES = [("A", "a8", None), ("L", "l8", None), ("LA", "la88", None),
                 ("RGB", "rgb565", None), ("RGBA", "rgba8888", None), ("I", "i8", None)]


def gen_tex_env():
    cell = 32
    cols, rows = len(BASE_TEXTURES), len(ENV_MODES)
    w, h = grid_size(cols, rows, cell, cell)
    pf = PassFile("tex_env", [
        "tex_env.pass: the fixed texture environments REPLACE MODULATE DECAL BLEND ADD (rows)",
        "with each base format ALPHA LUMINANCE LUMINANCE_ALPHA RGB RGBA INTENSITY (columns: a8",
        "l8 la88 rgb565 rgba8888 i8 textures of random texels, 8x8 magnified 4x, NEAREST), on",
        "smooth primary colours with alpha; env colour (0.2 0.6 0.9 0.4) for BLEND.  GL 1.5",
        "table 3.22.  DECAL is undefined for A, L, LA and I in GL 1.5: Mesa (both drivers) and",
        "fixel pass the fragment colour through, and those cells check that they keep doing so."], w, h)
    texs = []
    for k, (base, fmt, pal) in enumerate(BASE_TEXTURES):
        t = noise_texture("t" + base, fmt, 8, 8, 300 + k, safe=True, palette_fmt=pal)
        pf.texture(t)
        texs.append(t.name)
    corners = grid(w, h, cols, rows, cell, cell)
    rnd = random.Random(17)
    qs = []
    for r in range(rows):
        for c in range(cols):
            x, y = corners[r * cols + c]
            o = 1.0 / 512
            qs.append(WQuad(x, y, x + cell, y + cell, smooth_colors(rnd), {0: (o, o, 1 + o, 1 + o)}))
    pf.array("cells", qs)
    for fb in ("flat", "smooth"):
        pname = "modes_" + fb
        pf.pass_(pname, ["Primary colours %s." % ("flat per cell (the provoking vertex's)"
                                                 if fb == "flat" else "smooth across each cell")])
        pf.add("clear_color 0 0 0 0", "clear color", "shade_model " + fb, "enable texture_2d",
               "tex_env_color %s %s %s %s" % (unit(51), unit(153), unit(230), unit(102)))
        for r, mode in enumerate(ENV_MODES):
            pf.add("tex_env texture_env_mode " + mode)
            for c, t in enumerate(texs):
                pf.add("texture_filter %s nearest nearest" % t, "bind_texture " + t)
                pf.draw("cells", r * cols + c, 1)
        pf.add("disable texture_2d", "shade_model smooth")
    return pf


# ---- tex_combine -------------------------------------------------------------------------
COMBINE_FUNCS = ["replace", "modulate", "add", "add_signed", "interpolate", "subtract",
                 "dot3_rgb", "dot3_rgba"]
NARGS = {"replace": 1, "modulate": 2, "add": 2, "add_signed": 2, "interpolate": 3,
         "subtract": 2, "dot3_rgb": 2, "dot3_rgba": 2}
SOURCES = ["texture", "texture0", "texture1", "constant", "primary_color", "previous"]
OPERANDS = ["src_color", "one_minus_src_color", "src_alpha", "one_minus_src_alpha"]
ENV_COLOR = (51, 153, 230, 102)


def combine_setup_lines():
    """Unit 1: a pass-through COMBINE (REPLACE of PREVIOUS) with its texture bound, so
    TEXTURE1 is a valid source on unit 0 (ARB_texture_env_crossbar)."""
    return ["active_texture 1", "enable texture_2d", "texture_filter t1 nearest nearest",
            "bind_texture t1", "tex_env texture_env_mode combine",
            "tex_env combine_rgb replace", "tex_env combine_alpha replace",
            "tex_env src0_rgb previous", "tex_env src0_alpha previous",
            "tex_env operand0_rgb src_color", "tex_env operand0_alpha src_alpha",
            "active_texture 0", "enable texture_2d", "texture_filter t0 nearest nearest",
            "bind_texture t0", "tex_env texture_env_mode combine",
            "tex_env_color %s" % " ".join(unit(c) for c in ENV_COLOR)]


def combine_defaults():
    return ["tex_env src0_rgb texture", "tex_env src1_rgb previous", "tex_env src2_rgb constant",
            "tex_env src0_alpha texture", "tex_env src1_alpha previous",
            "tex_env src2_alpha constant", "tex_env operand0_rgb src_color",
            "tex_env operand1_rgb src_color", "tex_env operand2_rgb src_alpha",
            "tex_env operand0_alpha src_alpha", "tex_env operand1_alpha src_alpha",
            "tex_env operand2_alpha src_alpha", "tex_env rgb_scale 1", "tex_env alpha_scale 1"]


class EnvState:
    """Emits tex_env lines only for values that change (per unit), so the grids stay
    small: the renderers see the same state either way."""

    def __init__(self, pf):
        self.pf, self.cur = pf, {}

    def reset(self):
        self.cur = {}

    def set(self, unit, lines):
        for l in lines:
            w = l.split()
            key = (unit, w[1])
            if self.cur.get(key) != w[2]:
                self.cur[key] = w[2]
                self.pf.add(l)


def gen_tex_combine():
    cell, gap = 8, 2
    cols, rows = 12, 6        # 72 cells: 3 slots x 6 sources x 4 operands
    w, h = grid_size(cols, rows, cell, cell, gap)
    pf = PassFile("tex_combine", [
        "tex_combine.pass: ARB_texture_env_combine on unit 0 with every function, each",
        "argument slot taking each source (texture texture0 texture1 constant",
        "primary_color previous) with each operand; the alpha combiner runs the same",
        "function (REPLACE for the dot products) with the same source and operand",
        "src_alpha / one_minus_src_alpha.  Cells (8x8 px): slot-major, then source, then",
        "operand; the other slots keep GL's defaults (texture, previous, constant).",
        "Textures: 4x4 random RGBA texels magnified 2x on both units; unit 1 passes",
        "unit 0's result through (COMBINE REPLACE of PREVIOUS) so TEXTURE1 is valid.",
        "Smooth primary colours with alpha, env colour (0.2 0.6 0.9 0.4)."], w, h)
    pf.texture(noise_texture("t0", "rgba8888", 4, 4, 401))
    pf.texture(noise_texture("t1", "rgba8888", 4, 4, 402))
    corners = grid(w, h, cols, rows, cell, cell, gap)
    rnd = random.Random(23)
    qs = []
    for k in range(cols * rows):
        x, y = corners[k]
        o = 1.0 / 512
        qs.append(WQuad(x, y, x + cell, y + cell, smooth_colors(rnd),
                        {0: (o, o, 1 + o, 1 + o), 1: (1 + o, o, o, 1 + o)}))
    pf.array("cells", qs)
    env = EnvState(pf)
    for fn in COMBINE_FUNCS:
        pname = fn
        pf.pass_(pname, ["COMBINE_RGB %s, %d argument(s)." % (fn, NARGS[fn])])
        pf.add("clear_color 0 0 0 0", "clear color")
        pf.add(*combine_setup_lines())
        pf.add(*combine_defaults())
        env.reset()
        env.set(0, combine_defaults())
        pf.add("tex_env combine_rgb " + fn,
               "tex_env combine_alpha " + (fn if not fn.startswith("dot3") else "replace"))
        k = 0
        for slot in range(NARGS[fn]):
            for src in SOURCES:
                for oi, op in enumerate(OPERANDS):
                    env.set(0, combine_defaults())
                    env.set(0, ["tex_env src%d_rgb %s" % (slot, src),
                                "tex_env operand%d_rgb %s" % (slot, op),
                                "tex_env src%d_alpha %s" % (slot, src),
                                "tex_env operand%d_alpha %s" % (slot, OPERANDS[2 + oi % 2])])
                    pf.draw("cells", k, 1)
                    k += 1
        pf.add("active_texture 1", "disable texture_2d", "active_texture 0", "disable texture_2d")
    # scales
    pf.pass_("scales", [
        "RGB_SCALE x ALPHA_SCALE (1 2 4 each: 9 cells per function, functions in rows of",
        "9 + 3 gap), arguments texture, primary_color, constant with their default operands",
        "for slots 0, 1, 2.  DOT3_RGBA writes the dot product to alpha too."])
    pf.add("clear_color 0 0 0 0", "clear color")
    pf.add(*combine_setup_lines())
    pf.add(*combine_defaults())
    pf.add("tex_env src1_rgb primary_color", "tex_env src1_alpha primary_color")
    k = 0
    for fn in COMBINE_FUNCS:
        pf.add("tex_env combine_rgb " + fn,
               "tex_env combine_alpha " + (fn if not fn.startswith("dot3") else "add"))
        for rs in (1, 2, 4):
            for as_ in (1, 2, 4):
                pf.add("tex_env rgb_scale %d" % rs, "tex_env alpha_scale %d" % as_)
                pf.draw("cells", k, 1)
                k += 1
    pf.add("active_texture 1", "disable texture_2d", "active_texture 0", "disable texture_2d")
    # unit 1 combining with unit 0's result
    pf.pass_("unit1", [
        "COMBINE on unit 1 (every function, each source in slot 0, operands src_color /",
        "src_alpha; slots 1 and 2 previous and constant) after unit 0 in MODULATE:",
        "PREVIOUS is unit 0's result, TEXTURE is unit 1's texture, TEXTURE0 unit 0's."])
    pf.add("clear_color 0 0 0 0", "clear color",
           "active_texture 0", "enable texture_2d", "texture_filter t0 nearest nearest",
           "bind_texture t0", "tex_env texture_env_mode modulate",
           "active_texture 1", "enable texture_2d", "texture_filter t1 nearest nearest",
           "bind_texture t1", "tex_env texture_env_mode combine",
           "tex_env_color %s %s %s %s" % (unit(200), unit(40), unit(90), unit(170)))
    k = 0
    pf.add(*combine_defaults())
    env.reset()
    env.set(1, combine_defaults())
    for fn in COMBINE_FUNCS:
        pf.add("tex_env combine_rgb " + fn,
               "tex_env combine_alpha " + (fn if not fn.startswith("dot3") else "modulate"))
        for si, src in enumerate(SOURCES):
            env.set(1, combine_defaults())
            env.set(1, ["tex_env src0_rgb " + src, "tex_env src0_alpha " + src,
                        "tex_env operand0_rgb " + ("src_color" if si % 2 == 0 else "one_minus_src_alpha")])
            pf.draw("cells", k, 1)
            k += 1
    pf.add("active_texture 1", "disable texture_2d", "active_texture 0", "disable texture_2d")
    return pf


# ---- tex_two_units ------------------------------------------------------------------------
def gen_tex_two_units():
    cell = 23
    cols = rows = 5
    w, h = 128, 128   # the ortho projection's scale 2/128 is exact in S15.16
    pf = PassFile("tex_two_units", [
        "tex_two_units.pass: both units together.  Unit 0 (an RGBA 8x8 texture, NEAREST)",
        "runs the environment of the row, unit 1 (an LA / RGB / RGBA texture, LINEAR, its",
        "coordinates rotated and scaled by the unit's texture matrix) the one of the",
        "column: REPLACE MODULATE DECAL BLEND ADD.  Object-space quads under an ortho",
        "projection in pixels, so the texture matrices apply."], w, h)
    pf.texture(noise_texture("u0", "rgba8888", 8, 8, 501))
    pf.texture(noise_texture("u1", "rgba8888", 8, 8, 502))
    pf.add("matrix_mode projection", "load_identity", "ortho 0 %d 0 %d -1 1" % (w, h),
           "matrix_mode modelview", "load_identity")
    corners = grid(w, h, cols, rows, cell, cell)
    rnd = random.Random(29)
    pf.pass_("modes", ["Rows: unit 0's mode, columns: unit 1's mode."])
    pf.add("clear_color 0 0 0 0", "clear color",
           "active_texture 0", "enable texture_2d", "texture_filter u0 nearest nearest",
           "bind_texture u0", "tex_env_color %s %s %s %s" % (unit(30), unit(200), unit(120), unit(60)),
           "active_texture 1", "enable texture_2d", "texture_filter u1 linear linear",
           "bind_texture u1", "tex_env_color %s %s %s %s" % (unit(250), unit(100), unit(10), unit(200)),
           "matrix_mode texture", "load_identity", "translate 0.5 0.5 0", "rotate 30 0 0 1",
           "scale 0.75 0.75 1", "translate -0.5 -0.5 0", "matrix_mode modelview")
    for r, m0 in enumerate(ENV_MODES):
        for c, m1 in enumerate(ENV_MODES):
            x, y = corners[r * cols + c]
            cols4 = smooth_colors(rnd)
            pf.add("active_texture 0", "tex_env texture_env_mode " + m0,
                   "active_texture 1", "tex_env texture_env_mode " + m1)
            o = 1.0 / 512
            q = WQuad(x, y, x + cell, y + cell, cols4, {0: (o, o, 1 + o, 1 + o), 1: (0, 0, 1, 1)})
            pf.add("begin quads colors=ub")
            pf.add(*q.lines())
            pf.add("end")
    pf.add("active_texture 1", "matrix_mode texture", "load_identity", "matrix_mode modelview",
           "disable texture_2d", "active_texture 0", "disable texture_2d")
    return pf


# ---- tex_texgen -------------------------------------------------------------------------
def spot_texture(name, n=32):
    """A light map: a bright spot fading to black, white-ish, L8."""
    t = Texture(name, "l8", n, n)
    vals = []
    for j in range(n):
        for i in range(n):
            d = math.hypot((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5) * 2
            vals.append(max(0, min(255, int(round(255 * (1 - d * d)))) if d < 1 else 0))
    t.level_values(vals)
    return t


def gen_tex_texgen():
    w, h = 128, 96
    pf = PassFile("tex_texgen", [
        "tex_texgen.pass: texture coordinate generation.  OBJECT_LINEAR checkerboards on",
        "rotated planes in perspective, EYE_LINEAR with planes given under one modelview",
        "and drawn under another, and a light map projected onto a floor and a wall",
        "(EYE_LINEAR s t r q, the light's projection in the texture matrix)."], w, h, depth=24)
    pf.texture(checker("chk", "rgba8888", 8, "ffffffff", "c02020ff", size=1))
    smooth = Texture("smooth", "rgba8888", 8, 8)
    smooth.level_line("gradient ffffffff ff4040ff 4040ffff 40ff40ff")
    pf.texture(smooth)
    pf.texture(spot_texture("spot"))
    wall = Texture("wall", "rgba8888", 16, 16)
    wall.level_line("gradient c0c0c0ff 40a0e0ff e0a040ff 60ff60ff")
    pf.texture(wall)
    pf.add("matrix_mode projection", "load_identity", "frustum -0.75 0.75 -0.5625 0.5625 1 40",
           "matrix_mode modelview", "load_identity")
    pf.pass_("object_linear", [
        "OBJECT_LINEAR s = x / 2, t = (y + z) / 2 on a rotated square and a floor; the",
        "vertices carry no texture coordinates.  The first quad takes a NEAREST",
        "checkerboard (texel edges show the generated coordinates), the floor a smooth",
        "gradient (MIRRORED_REPEAT: no seams) with LINEAR (a high-contrast texture would also measure the run stepping",
        "of perspective coordinates: tex_perspective:linear_magnified does that)."])
    pf.add("clear_color 0 0 0 1", "clear_depth 1", "clear color depth", "enable depth_test",
           "enable texture_2d", "texture_filter chk nearest nearest", "bind_texture chk",
           "tex_env texture_env_mode replace",
           "texgen_mode s object_linear", "texgen_mode t object_linear",
           "texgen_plane s object_plane 0.5 0 0 0", "texgen_plane t object_plane 0 0.5 0.5 0",
           "enable texture_gen_s", "enable texture_gen_t",
           "push_matrix", "translate -1 0.2 -5", "rotate 35 0 1 0", "rotate 20 1 0 0",
           "begin quads", "  v -1 -1 0", "  v 1 -1 0", "  v 1 1 0", "  v -1 1 0", "end",
           "pop_matrix",
           "texture_filter smooth linear linear",
           "texture_wrap smooth mirrored_repeat mirrored_repeat", "bind_texture smooth",
           "begin quads", "  v 0 -1 -2", "  v 5 -1 -2", "  v 5 -1 -30", "  v 0 -1 -30", "end",
           "disable texture_gen_s", "disable texture_gen_t", "disable texture_2d",
           "disable depth_test")
    pf.pass_("eye_linear", [
        "EYE_LINEAR planes s = x_e / 2, t = y_e / 2 given under a modelview translated by",
        "(0.5, 0.25, 0) (GL stores them times its inverse), then quads drawn under other",
        "modelviews: the pattern stays fixed to the eye's frame of that first modelview.",
        "A smooth gradient with LINEAR filtering (see object_linear)."])
    pf.add("clear_color 0 0 0 1", "clear_depth 1", "clear color depth", "enable depth_test",
           "enable texture_2d", "texture_filter smooth linear linear",
           "texture_wrap smooth mirrored_repeat mirrored_repeat", "bind_texture smooth",
           "tex_env texture_env_mode modulate",
           "texgen_mode s eye_linear", "texgen_mode t eye_linear",
           "push_matrix", "translate 0.5 0.25 0",
           "texgen_plane s eye_plane 0.5 0 0 0", "texgen_plane t eye_plane 0 0.5 0 0",
           "pop_matrix",
           "enable texture_gen_s", "enable texture_gen_t",
           "push_matrix", "translate -1.2 0 -4", "rotate 40 0 1 0",
           "begin quads", "  v -1 -1 0 rgba 1 1 1 1", "  v 1 -1 0 rgba 1 0.5 0.5 1",
           "  v 1 1 0 rgba 0.5 1 0.5 1", "  v -1 1 0 rgba 0.5 0.5 1 1", "end",
           "pop_matrix", "push_matrix", "translate 1.3 -0.2 -5", "rotate -25 1 1 0",
           "begin quads", "  v -1 -1 0", "  v 1 -1 0", "  v 1 1 0", "  v -1 1 0", "end",
           "pop_matrix",
           "disable texture_gen_s", "disable texture_gen_t", "disable texture_2d",
           "disable depth_test")
    pf.pass_("projected_light", [
        "A projected light map: EYE_LINEAR s t r q with identity planes (given under the",
        "identity modelview, so the generated coordinates are eye coordinates), the",
        "texture matrix = bias(0.5) x light frustum x light view x inverse camera view.",
        "The spot (L8, CLAMP_TO_EDGE, LINEAR) MODULATEs a floor and a wall textured by",
        "unit 0 (a smooth gradient); q varies per vertex (projective)."])
    # camera: identity (eye at origin looking down -z); light at (2, 3, -3) looking at (0, -1, -10)
    light_view = look_at((2.5, 3.0, -2.0), (0.0, -1.0, -11.0), (0.0, 1.0, 0.0))
    light_proj = frustum_m(-0.6, 0.6, -0.6, 0.6, 1.0, 40.0)
    bias = [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1]
    pf.add("clear_color 0 0 0 1", "clear_depth 1", "clear color depth", "enable depth_test",
           "active_texture 0", "enable texture_2d", "texture_filter wall linear linear",
           "bind_texture wall", "tex_env texture_env_mode replace",
           "active_texture 1", "enable texture_2d", "texture_filter spot linear linear",
           "texture_wrap spot clamp_to_edge clamp_to_edge", "bind_texture spot",
           "tex_env texture_env_mode modulate",
           "texgen_mode s eye_linear", "texgen_mode t eye_linear", "texgen_mode r eye_linear",
           "texgen_mode q eye_linear",
           "texgen_plane s eye_plane 1 0 0 0", "texgen_plane t eye_plane 0 1 0 0",
           "texgen_plane r eye_plane 0 0 1 0", "texgen_plane q eye_plane 0 0 0 1",
           "enable texture_gen_s", "enable texture_gen_t", "enable texture_gen_r",
           "enable texture_gen_q",
           "matrix_mode texture", "load_matrix " + mat_str(bias),
           "mult_matrix " + mat_str(light_proj), "mult_matrix " + mat_str(light_view),
           "matrix_mode modelview",
           "active_texture 0",
           "begin quads",
           "  v -5 -1 -2 tc 0 0 0", "  v 5 -1 -2 tc 0 4 0", "  v 5 -1 -24 tc 0 4 8",
           "  v -5 -1 -24 tc 0 0 8",
           "  v -5 -1 -24 tc 0 0 0", "  v 5 -1 -24 tc 0 4 0", "  v 5 6 -24 tc 0 4 3",
           "  v -5 6 -24 tc 0 0 3",
           "end",
           "active_texture 1", "matrix_mode texture", "load_identity", "matrix_mode modelview",
           "disable texture_gen_s", "disable texture_gen_t", "disable texture_gen_r",
           "disable texture_gen_q", "disable texture_2d", "active_texture 0",
           "disable texture_2d", "disable depth_test")
    return pf


def look_at(eye, at, up):
    f = [at[i] - eye[i] for i in range(3)]
    n = math.sqrt(sum(v * v for v in f))
    f = [v / n for v in f]
    s = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    n = math.sqrt(sum(v * v for v in s))
    s = [v / n for v in s]
    u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]]
    m = [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, 0, 0, 0, 1]
    # translation: -R eye
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2])
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2])
    m[14] = (f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2])
    return m


def frustum_m(l, r, b, t, n, f):
    return [2 * n / (r - l), 0, 0, 0, 0, 2 * n / (t - b), 0, 0,
            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1,
            0, 0, -2 * f * n / (f - n), 0]


def mat_str(m):
    # numbers rounded to 1/65536 so fixel and GL get the same matrix
    return " ".join(num(round(v * 65536) / 65536.0) for v in m)


# ---- fog ---------------------------------------------------------------------------------
def gen_fog():
    w, h = 128, 96
    pf = PassFile("fog_modes", [
        "fog_modes.pass: fog per fragment from the eye distance |z_eye| (GL 1.5 3.10) on a",
        "long receding plane (a floor from z = -1 to -100 in a frustum, near 1, far 100,",
        "smooth shaded) with a wall at z = -30 and a pillar near the eye, both textured (a",
        "smooth 8x8 gradient, MODULATE: fog comes after texturing): LINEAR (start 2, end 70), EXP",
        "(density 0.05) and EXP2 (density 0.03), fog colour (0.6 0.7 0.8 0.5); fog leaves",
        "alpha alone.  GL_FOG_HINT is left at its default (OSMesa fogs per fragment)."],
        w, h, depth=24)
    grad = Texture("chk", "rgba8888", 8, 8)
    grad.level_line("gradient ffffffff ff8040c0 4080ffff 80ff80a0")
    pf.texture(grad)
    pf.add("matrix_mode projection", "load_identity", "frustum -0.75 0.75 -0.5625 0.5625 1 100",
           "matrix_mode modelview", "load_identity")

    def scene(textured=True):
        pf.add("clear_color 0 0 0 0", "clear_depth 1", "clear color depth", "enable depth_test")
        # the floor: smooth colours only (a texture that far out would test sampling)
        pf.add("begin quads",
               "  v -6 -1 -1 rgba 1 1 1 1",
               "  v 6 -1 -1 rgba 1 0.6 0.4 0.8",
               "  v 6 -1 -100 rgba 0.4 0.6 1 0.6",
               "  v -6 -1 -100 rgba 0.8 1 0.6 1",
               "end")
        if textured:
            pf.add("enable texture_2d", "texture_filter chk linear linear", "bind_texture chk",
                   "tex_env texture_env_mode modulate")
        pf.add("begin quads",
               # a wall across the plane at z = -30 and a pillar near the eye
               "  v -3 -1 -30 rgba 1 0.9 0.2 1 tc 0 0 0",
               "  v 3 -1 -30 rgba 1 0.9 0.2 1 tc 0 3 0",
               "  v 3 2.5 -30 rgba 0.9 0.2 0.2 1 tc 0 3 2",
               "  v -3 2.5 -30 rgba 0.9 0.2 0.2 1 tc 0 0 2",
               "  v 1 -1 -4 rgba 0.2 0.9 0.3 1 tc 0 0 0",
               "  v 1.5 -1 -8 rgba 0.2 0.9 0.3 1 tc 0 1 0",
               "  v 1.5 3 -8 rgba 0.2 0.3 0.9 1 tc 0 1 3",
               "  v 1 3 -4 rgba 0.2 0.3 0.9 1 tc 0 0 3",
               "end", "disable texture_2d", "disable depth_test")

    pf.add("fog_color 0.6 0.7 0.8 0.5")
    for mode, params in (("linear", "fog_start 2\nfog_end 70"), ("exp", "fog_density 0.05"),
                         ("exp2", "fog_density 0.03")):
        pf.pass_(mode, ["Fog mode %s." % mode.upper()])
        pf.add("enable fog", "fog_mode " + mode, *params.split("\n"))
        scene()
        pf.add("disable fog")
    pf.pass_("params", ["fog_params (fixel's one call) with density 0.08, start 10, end 40:",
                        "EXP2 first, then LINEAR over it with a red fog colour, untextured."])
    pf.add("enable fog", "fog_mode exp2", "fog_params 0.08 10 40")
    scene(textured=False)
    pf.add("fog_mode linear", "fog_color 1 0 0 1", "enable depth_test", "depth_func lequal",
           "enable blend", "blend_func src_alpha one_minus_src_alpha",
           "begin quads",
           "  v -1.03 -1 -12 rgba 1 1 1 0.5",
           "  v 0.97 -1 -12 rgba 1 1 1 0.5",
           "  v 0.97 1.1 -40 rgba 1 1 1 0.5",
           "  v -1.03 1.1 -40 rgba 1 1 1 0.5",
           "end", "disable blend", "depth_func less", "disable depth_test", "disable fog",
           "fog_color 0.6 0.7 0.8 0.5")
    pf.pass_("window_fog", [
        "Window-coordinate quads with fog coordinates per vertex (fixel's fx_window_vertex",
        "fog, GL's glFogCoord with GL_FOG_COORD_SRC = GL_FOG_COORD): LINEAR 0..32, EXP",
        "0.125 and EXP2 0.0625 in three bands, fog coordinates 0 to 40 across, w 1 to 3."])
    pf.add("clear_color 0 0 0 0", "clear color", "enable fog", "fog_color 0.2 0.3 0.9 1")
    for k, (mode, p) in enumerate((("linear", "fog_params 1 0 32"), ("exp", "fog_params 0.125 0 1"),
                                   ("exp2", "fog_params 0.0625 0 1"))):
        y0 = 4 + 30 * k
        pf.add("fog_mode " + mode, p, "begin quads window",
               "  v 4 %d 0 1 rgba 1 1 1 1 fog 0" % y0,
               "  v 123.9375 %d 0 3 rgba 1 0.5 0 1 fog 40" % y0,
               "  v 123.9375 %d 0 3 rgba 0 1 0.5 1 fog 40" % (y0 + 26),
               "  v 4 %d 0 1 rgba 0.5 0 1 1 fog 10" % (y0 + 26),
               "end")
    pf.add("disable fog", "fog_color 0.6 0.7 0.8 0.5")
    return pf


# ---- the seed's example: texture x light map x fog, one pass and multi-pass --------------
def gen_tex_seed(name="tex_seed", w=128, h=96):
    """The frustum keeps 4:3, so the scene is the same at 128x96 and at the gallery's
    320x240 (tex_seed_320)."""
    pf = PassFile(name, [
        "%s.pass: the seed's multiple-texture example at %dx%d.  A floor and a wall textured" % (name, w, h),
        "with a brick-like map (unit 0) and a light map (unit 1, L8, LINEAR) MODULATEd,",
        "then fogged (LINEAR, start 3, end 30): once in a single pass on two units, once",
        "in four passes with blending over the same triangles (depth LEQUAL): texture;",
        "light map with blend (DST_COLOR, ZERO); fog factor with (DST_COLOR, ZERO) drawing",
        "white fogged to black; fog colour with (ONE, ONE) drawing black fogged to the fog",
        "colour.  The multi-pass image rounds to 8 bits between passes, the single pass",
        "once: same_as compares fixel's two images (and shows each driver's own pair)."],
        w, h, depth=24)
    # brick: rows of bricks in RGB565 with mortar lines
    brick = Texture("brick", "rgba8888", 32, 32)
    rnd = random.Random(77)
    vals = []
    for j in range(32):
        for i in range(32):
            row = j // 8
            ii = (i + (4 if row % 2 else 0)) % 16
            mortar = (j % 8 == 7) or ii == 15
            if mortar:
                r, g, b = 200, 200, 190
            else:
                r, g, b = 150 + rnd.randrange(60), 60 + rnd.randrange(30), 40 + rnd.randrange(20)
            vals.append(r << 24 | g << 16 | b << 8 | 255)
    brick.level_values(vals)
    pf.texture(brick)
    # the light map: ambient 0.3 plus two soft spots, L8
    lm = Texture("light", "l8", 16, 16)
    vals = []
    for j in range(16):
        for i in range(16):
            v = 0.3
            for cx, cy, r in ((0.3, 0.35, 0.3), (0.72, 0.7, 0.25)):
                d = math.hypot((i + 0.5) / 16 - cx, (j + 0.5) / 16 - cy) / r
                v += 0.7 * max(0.0, 1 - d * d)
            vals.append(min(255, int(round(255 * v))))
    lm.level_values(vals)
    pf.texture(lm)
    pf.add("matrix_mode projection", "load_identity", "frustum -0.75 0.75 -0.5625 0.5625 1 60",
           "matrix_mode modelview", "load_identity")
    geom = ["begin quads",
            "  v -3 -1 -2 tc 0 0 0 tc 1 0 0", "  v 3 -1 -2 tc 0 1.5 0 tc 1 1 0",
            "  v 3 -1 -20 tc 0 1.5 4.5 tc 1 1 1", "  v -3 -1 -20 tc 0 0 4.5 tc 1 0 1",
            "  v -3 -1 -20 tc 0 0 0 tc 1 0 0", "  v 3 -1 -20 tc 0 1.5 0 tc 1 1 0",
            "  v 3 3 -20 tc 0 1.5 1 tc 1 1 1", "  v -3 3 -20 tc 0 0 1 tc 1 0 1",
            "end"]
    tex0 = ["active_texture 0", "enable texture_2d",
            "texture_filter brick linear linear", "bind_texture brick",
            "tex_env texture_env_mode replace"]
    tex1 = ["active_texture 1", "enable texture_2d", "texture_filter light linear linear",
            "texture_wrap light clamp_to_edge clamp_to_edge", "bind_texture light",
            "tex_env texture_env_mode modulate", "active_texture 0"]
    off = ["active_texture 1", "disable texture_2d", "active_texture 0", "disable texture_2d"]
    fog = ["fog_mode linear", "fog_params 1 3 30", "fog_color 0.55 0.6 0.7 1"]

    def single():
        pf.add("clear_color 0.55 0.6 0.7 1", "clear_depth 1", "clear color depth",
               "enable depth_test", "depth_func less", *tex0)
        pf.add(*tex1)
        pf.add(*fog)
        pf.add("enable fog")
        pf.add(*geom)
        pf.add("disable fog", *off)
        pf.add("disable depth_test")

    def multi():
        pf.add("clear_color 0.55 0.6 0.7 1", "clear_depth 1", "clear color depth",
               "enable depth_test", "depth_func lequal", *tex0)
        pf.add(*geom)                                           # 1: texture
        pf.add("disable texture_2d", "active_texture 1", "enable texture_2d",
               "texture_filter light linear linear",
               "texture_wrap light clamp_to_edge clamp_to_edge", "bind_texture light",
               "tex_env texture_env_mode replace", "active_texture 0",
               "enable blend", "blend_func dst_color zero", "depth_mask 0")
        pf.add(*geom)                                           # 2: x light map
        pf.add("active_texture 1", "disable texture_2d", "active_texture 0")
        pf.add(*fog)
        pf.add("enable fog", "fog_color 0 0 0 1", "color 1 1 1 1")
        pf.add(*geom)                                           # 3: x f
        pf.add("fog_color 0.55 0.6 0.7 1", "color 0 0 0 1", "blend_func one one")
        pf.add(*geom)                                           # 4: + (1 - f) fog colour
        pf.add("disable fog", "disable blend", "depth_mask 1", "color 1 1 1 1",
               "depth_func less", "disable depth_test")

    pf.pass_("single", ["One pass: unit 0 brick (REPLACE), unit 1 light map (MODULATE), fog."])
    single()
    pf.pass_("multi", ["Four passes over the same triangles with blending (see above); same_as",
                       "compares fixel's image with fixel's single pass."])
    pf.add(("SAME", "single"))
    multi()
    return pf


# ---- accumulation buffer -----------------------------------------------------------------
def expand565(r5, g6, b5):
    return ((r5 << 3) | (r5 >> 2), (g6 << 2) | (g6 >> 4), (b5 << 3) | (b5 >> 2))


def gen_accum_ops(color="rgba8888", suffix=""):
    w, h = 64, 48
    is565 = color.startswith("rgb565")
    pf = PassFile("accum_ops" + suffix, [
        "accum_ops%s.pass: the accumulation operations on a %s colour buffer (GL 1.5" % (suffix, color),
        "4.2.4; Mesa's 16-bit signed buffer, 1.0 = 32767, truncated, wrapping): LOAD, ACCUM",
        "(also negative), ADD, MULT, RETURN (also > 1), clear values, the overflow wrap",
        "(LOAD 0.9 of white + ADD 0.5 gives a negative red: RETURN shows 0), RETURN under",
        "the colour mask and the scissor box." +
        (" Colours are 565 values, so the RGBA8 buffer OSMesa reads holds what fixel's" if is565 else ""),
        ("565 buffer holds (docs/passes.md section 5)." if is565 else "")],
        w, h, color=color, accum=16)
    rnd = random.Random(61 if not is565 else 62)

    def colour():
        if is565:
            r, g, b = expand565(rnd.randrange(32), rnd.randrange(64), rnd.randrange(32))
            return (r, g, b, 255)
        return (rnd.randrange(256), rnd.randrange(256), rnd.randrange(256), rnd.randrange(256))
    # 4 x 3 blocks of 16 x 16 px, each 4 quads of 8 x 8
    blocks = []
    for k in range(12):
        bx, by = (k % 4) * 16, (k // 4) * 16
        blocks.append([WQuad(bx + 8 * (q % 2), by + 8 * (q // 2), bx + 8 * (q % 2) + 8,
                             by + 8 * (q // 2) + 8, colour()) for q in range(4)])
    pf.array("a", [q for b in blocks for q in b])
    rnd2 = random.Random(63)
    pf.array("b", [WQuad(x0, y0, x0 + 16, y0 + 12, colour()) for x0, y0 in
                   [(rnd2.randrange(0, 48), rnd2.randrange(0, 36)) for _ in range(10)]])
    pf.array("white", [WQuad(0, 0, w, h, (255, 255, 255, 255))])

    pf.pass_("load_return", ["LOAD 1 of a colour pattern, then RETURN 1 over a cleared buffer: the",
                             "pattern comes back (each channel trunc(c / 255 * 32767) * 255 / 32767",
                             "rounded)."])
    pf.add("clear_color 0 0 0 0", "clear color")
    pf.draw("a")
    pf.add("accum load 1", "clear_color 0.5 0.25 0.75 1", "clear color", "accum return 1")
    pf.pass_("weights", ["LOAD 0.5 of pattern a, ACCUM 0.25 of pattern b, ACCUM -0.125 of a",
                         "again, RETURN 1.5 (values above 1 clamp)."])
    pf.add("clear_color 0 0 0 0", "clear color")
    pf.draw("a")
    pf.add("accum load 0.5", "clear color")
    pf.draw("b")
    pf.add("accum accum 0.25", "clear color")
    pf.draw("a")
    pf.add("accum accum -0.125", "accum return 1.5")
    pf.pass_("add_mult", ["LOAD 1 of pattern a, MULT 0.75, ADD 0.1, ADD -0.2, MULT 1.5, RETURN 1;",
                          "left half then RETURN 0.5 under scissor."])
    pf.add("clear_color 0 0 0 0", "clear color")
    pf.draw("a")
    pf.add("accum load 1", "accum mult 0.75", "accum add 0.1", "accum add -0.2", "accum mult 1.5",
           "accum return 1", "enable scissor_test", "scissor 0 0 32 48", "accum return 0.5",
           "disable scissor_test")
    pf.pass_("wrap", ["The wrap: LOAD 0.9 of white, ADD 0.5 overflows 32767 and wraps to a",
                      "negative value (Mesa's GLshort store): RETURN 1 gives 0 where the sum",
                      "wrapped; the right half loads 0.4 first (no wrap: 0.9).  Then MULT -1",
                      "and RETURN into the top half (negative again: 0; wrapped: positive)."])
    pf.add("clear_color 0 0 0 0", "clear color")
    pf.draw("white")
    pf.add("accum load 0.9", "enable scissor_test", "scissor 32 0 32 48", "accum load 0.4",
           "disable scissor_test", "accum add 0.5", "clear color", "accum return 1",
           "accum mult -1", "enable scissor_test", "scissor 0 24 64 24", "accum return 1",
           "disable scissor_test")
    pf.pass_("clear_values", ["clear_accum with values in [-1, 1] (and beyond: clamped) in four",
                              "scissored quarters, then ADD 0.25 and RETURN 1 and 2."])
    pf.add("clear_color 0 0 0 0", "clear color", "enable scissor_test")
    for k, vals in enumerate(((0.5, 0.25, 0.75, 1), (-0.5, 0.3, 2, 0.1),
                              (0.123, 0.456, 0.789, 0.5), (1, 0, -1, 0.6))):
        pf.add("scissor %d 0 16 48" % (16 * k), "clear_accum " + " ".join(num(v) for v in vals),
               "clear accum")
    pf.add("disable scissor_test", "accum add 0.25", "accum return 1", "enable scissor_test",
           "scissor 0 0 64 16", "accum return 2", "disable scissor_test")
    pf.pass_("mask_scissor", ["RETURN under colour masks (R only, G+A, none, all) in four",
                              "scissor boxes over a pattern in the colour buffer; ACCUM under a",
                              "scissor box only touches the box."])
    pf.add("clear_color 0 0 0 0", "clear color")
    pf.draw("b")
    pf.add("accum load 1", "clear color")
    pf.draw("a")
    pf.add("enable scissor_test", "scissor 8 8 24 24", "accum accum 0.5", "disable scissor_test")
    for k, m in enumerate(("1 0 0 0", "0 1 0 1", "0 0 0 0", "1 1 1 1")):
        pf.add("enable scissor_test", "scissor %d %d 24 20" % ((k % 2) * 32 + 4, (k // 2) * 24 + 2),
               "color_mask " + m, "accum return 0.75", "color_mask 1 1 1 1",
               "disable scissor_test")
    pf.pass_("saturate_off", ["accum_saturate 1 (fixel only; GL ignores it: Mesa always wraps) on",
                              "values that never overflow, then back to 0: the same image as GL.",
                              "The saturating overflow itself is covered by tests/unit/test_accum.c."])
    pf.add("accum_saturate 1", "clear_color 0 0 0 0", "clear color")
    pf.draw("a")
    pf.add("accum load 0.5", "accum add 0.25", "accum return 1", "accum_saturate 0")
    return pf


def tie_free(poly, jitters):
    """poly's corners (multiples of 1/16 pixel) nudged by multiples of 1/16 until no pixel
    centre lies on an edge (the quad's diagonal v0-v2 included) under any jitter: every
    edge vector, in 1/16 units, has coprime components (so the only grid points on it are
    its ends) and no corner lands on a centre.  There the drivers' tie rules differ
    (docs/passes.md section 4)."""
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
            if corner_ok(cand[k]) and all(edge_ok(a, b) for a, b in edges(cand)[:k + 1] +
                                          ([edges(cand)[-1]] if len(g) == 4 and k >= 2 else [])):
                g = cand
                break
        else:
            raise SystemExit("tie_free: no nudge found")
    assert all(edge_ok(a, b) for a, b in edges(g)) and all(corner_ok(c) for c in g)
    return [(x / 16.0, y / 16.0) for x, y in g]


ALL_JITTERS = []


def scene_lines(pf, dx=0.0, dy=0.0, t=0.0, s=1):
    """A small scene for the multi-sample accumulation passes: a rotated square, a fan
    and an overlapping triangle with depth; dx, dy shift it, t moves the square.  At
    s = 1 object coordinates in pixels under an ortho projection (64x64); at s > 1 the
    scene scaled by s in window coordinates, because a pixel ortho of a 320-pixel frame
    has a scale (1/160) that S15.16 and GL's doubles round differently: the images would
    differ along every edge."""
    win = s != 1
    z_tri, z_sq = ("0.25", "0.625") if win else ("0.5", "-0.25")   # the same window depths
    tri = tie_free([(6 * s, 6 * s), (58 * s, 14.5 * s), (20.25 * s, 44 * s)], ALL_JITTERS)
    pf.add("begin triangles%s colors=ub" % (" window" if win else ""),
           "  v %s %s %s rgba 255 51 25 255" % (num(tri[0][0] + dx), num(tri[0][1] + dy), z_tri),
           "  v %s %s %s rgba 51 255 25 255" % (num(tri[1][0] + dx), num(tri[1][1] + dy), z_tri),
           "  v %s %s %s rgba 25 51 255 255" % (num(tri[2][0] + dx), num(tri[2][1] + dy), z_tri),
           "end")
    # a square rotated by 25 degrees, its corners rounded to 1/16 pixel (softpipe's grid)
    a = math.radians(25)
    corners = []
    for cx, cy in ((-10 * s, -10 * s), (10 * s, -10 * s), (10 * s, 10 * s), (-10 * s, 10 * s)):
        x = (40 + t) * s + cx * math.cos(a) - cy * math.sin(a)
        y = 28 * s + cx * math.sin(a) + cy * math.cos(a)
        corners.append((round(x * 16) / 16.0, round(y * 16) / 16.0))
    corners = tie_free(corners, ALL_JITTERS)
    pf.add("color 1 %s %s 1" % (unit(230), unit(51)), "begin quads%s" % (" window" if win else ""))
    for x, y in corners:
        pf.add("  v %s %s %s" % (num(x + dx), num(y + dy), z_sq))
    pf.add("end", "color 1 1 1 1")


def gen_accum_scenes(name="accum_scenes", w=64, h=64, s=1):
    """w x h with the scene scaled by s (ortho 0 w 0 h: scale factors exact in S15.16);
    the 320x240 file is the gallery's (issue 5), the 64x64 one the quick corpus case."""
    pf = PassFile(name, [
        "%s.pass: the seed's accumulation-buffer techniques (issue 5 scene 6) at" % name,
        "%dx%d:" % (w, h),
        "full-scene antialiasing by jittering the projection by sub-pixel offsets and",
        "accumulating 1/N of each image (8 and 16 samples), motion blur, and depth of field",
        "(the frustum jittered about a focal plane).  Jitter offsets are multiples of",
        "1/16 pixel, so vertices stay on softpipe's 4-bit subpixel grid where they were,",
        "and no pixel centre lies on an edge for any of the offsets (tie_free)."],
        w, h, depth=24, accum=16)
    j8 = [(0.5625, 0.4375), (0.0625, 0.9375), (0.3125, 0.6875), (0.6875, 0.8125),
          (0.8125, 0.1875), (0.9375, 0.5625), (0.4375, 0.0625), (0.1875, 0.3125)]
    j16 = [((k * 5 % 16) / 16.0, ((k * 11 + 3) % 16) / 16.0) for k in range(16)]
    # the jitters as the image moves: ortho_jitter(j - 1/2) shifts it by j - 1/2
    ALL_JITTERS[:] = [(jx - 0.5, jy - 0.5) for jx, jy in j8 + j16] + [(0, 0)]

    def ortho_jitter(jx, jy):
        # shifting the ortho box by -j pixels moves the image by +j; the window-coordinate
        # scene of s > 1 moves its vertices instead (jitter_at)
        if s != 1:
            return
        pf.add("matrix_mode projection", "load_identity",
               "ortho %s %s %s %s -1 1" % (num(-jx), num(w - jx), num(-jy), num(h - jy)),
               "matrix_mode modelview", "load_identity")

    def jitter_at(jx, jy):
        return (jx, jy) if s != 1 else (0.0, 0.0)

    for n, jit in ((8, j8), (16, j16)):
        pname = "aa%d" % n
        pf.pass_(pname, ["Antialiasing with %d jittered samples, ACCUM 1/%d each, RETURN 1." % (n, n)])
        pf.add("clear_accum 0 0 0 0", "clear accum", "enable depth_test", "clear_color 0 0 0 1")
        for jx, jy in jit:
            ortho_jitter(jx - 0.5, jy - 0.5)
            pf.add("clear color depth")
            ddx, ddy = jitter_at(jx - 0.5, jy - 0.5)
            scene_lines(pf, ddx, ddy, s=s)
            pf.add("accum accum %s" % num(1.0 / n))
        pf.add("accum return 1", "disable depth_test")
    pf.pass_("aa8_general", ["aa8 again with force_general_spans 1 (fixel only: every span through",
                             "the general span function; GL ignores it): the same image."])
    pf.add("force_general_spans 1", "clear_accum 0 0 0 0", "clear accum", "enable depth_test",
           "clear_color 0 0 0 1")
    for jx, jy in j8:
        ortho_jitter(jx - 0.5, jy - 0.5)
        pf.add("clear color depth")
        ddx, ddy = jitter_at(jx - 0.5, jy - 0.5)
        scene_lines(pf, ddx, ddy, s=s)
        pf.add("accum accum 0.125")
    pf.add("accum return 1", "disable depth_test", "force_general_spans 0")
    pf.pass_("motion_blur", ["Motion blur: the square moves %d px per step over 8 steps; the" % (2 * s),
                             "oldest image weighs least (LOAD, then MULT 0.75 and ACCUM 0.25 per",
                             "step), RETURN 1."])
    ortho_jitter(0, 0)
    pf.add("enable depth_test", "clear_color 0 0 0 1")
    for k in range(8):
        pf.add("clear color depth")
        scene_lines(pf, t=-14 + 2 * k, s=s)
        if k == 0:
            pf.add("accum load 1")
        else:
            pf.add("accum mult 0.75", "accum accum 0.25")
    pf.add("accum return 1", "disable depth_test")
    pf.pass_("depth_of_field", [
        "Depth of field: 8 images with the eye moved on a small disc and the frustum",
        "sheared so the plane z = -6 stays fixed (sharp); nearer and farther objects blur."])
    pf.add("clear_accum 0 0 0 0", "clear accum", "enable depth_test", "clear_color 0 0 0 1")
    focus, near = 6.0, 1.0
    for k in range(8):
        a = 2 * math.pi * k / 8
        ex, ey = 0.12 * math.cos(a), 0.12 * math.sin(a)
        l, r = -0.5 - ex * near / focus, 0.5 - ex * near / focus
        b, t = -0.375 - ey * near / focus, 0.375 - ey * near / focus
        pf.add("matrix_mode projection", "load_identity",
               "frustum %s %s %s %s 1 30" % (num(round(l * 65536) / 65536), num(round(r * 65536) / 65536),
                                             num(round(b * 65536) / 65536), num(round(t * 65536) / 65536)),
               "matrix_mode modelview", "load_identity",
               "translate %s %s 0" % (num(round(-ex * 65536) / 65536), num(round(-ey * 65536) / 65536)),
               "clear color depth",
               "begin quads",
               "  v -1.6 -1.2 -6 rgba 1 0.2 0.2 1", "  v -0.2 -1.2 -6 rgba 1 0.2 0.2 1",
               "  v -0.2 0.2 -6 rgba 1 0.8 0.2 1", "  v -1.6 0.2 -6 rgba 1 0.8 0.2 1",
               "  v 0.1 -0.4 -2.5 rgba 0.2 1 0.3 1", "  v 0.6 -0.4 -2.5 rgba 0.2 1 0.3 1",
               "  v 0.6 0.4 -2.5 rgba 0.2 0.6 1 1", "  v 0.1 0.4 -2.5 rgba 0.2 0.6 1 1",
               "  v 0.5 0.3 -14 rgba 0.9 0.9 0.9 1", "  v 4 0.3 -14 rgba 0.9 0.9 0.9 1",
               "  v 4 3 -14 rgba 0.5 0.2 0.9 1", "  v 0.5 3 -14 rgba 0.5 0.2 0.9 1",
               "end",
               "accum accum 0.125")
    pf.add("accum return 1", "disable depth_test", "matrix_mode projection", "load_identity",
           "matrix_mode modelview")
    return pf


# ---- the tolerances, from the floors measured on each pass ---------------------------------
def set_tolerances():
    """Every non-zero tolerance and the note that justifies it.  The figures are the
    floor (softpipe vs llvmpipe) measured on the pass; fixel must stay within them.  A
    pass where fixel is known to go beyond the floor keeps the floor's tolerance (so it
    fails) and its note says why: those are fixel findings, not budgets."""
    for p in ("nearest_mag", "nearest_min"):
        tol("tex_formats:" + p, ["max=1"], TOL_565_EXPANSION)
    for p in ("linear_mag", "linear_min", "linear_min_repeat"):
        tol("tex_formats:" + p, ["max=1"], TOL_565_EXPANSION + TOL_BILINEAR)
    for p in ("pot_linear", "npot_linear"):
        tol("tex_wrap:" + p, ["max=1"], TOL_BILINEAR)
    for p in ("modes_flat", "modes_smooth"):
        tol("tex_env:" + p, ["max=1"], TOL_ENV)
    for p in COMBINE_FUNCS + ["unit1"]:
        tol("tex_combine:" + p, ["max=1"], TOL_COMBINE)
    tol("tex_combine:scales", ["max=1"], TOL_COMBINE)
    tol("tex_two_units:modes", ["max=1"], TOL_BILINEAR + TOL_ENV)
    for p in ("linear", "exp", "exp2", "params", "window_fog"):
        tol("fog_modes:" + p, ["max=1"], TOL_FOG)
    tol("tex_seed:single", ["max=1", "over=27"], TOL_BILINEAR + TOL_FOG + TOL_SEAM)
    tol("tex_seed:multi", ["max=2", "over=27"], [
        "Tolerance 2 LSB: four passes blend into the 8-bit buffer, each rounding (floor:",
        "46 px at 2)."] + TOL_SEAM)
    SAME_TOLERANCES["tex_seed:single"] = "max=2"
    edges_320 = ["47 px over: coverage along the floor's receding side edges and the floor /",
                 "wall seam, whose perspective vertices are off softpipe's 4-bit grid (docs/passes.md",
                 "section 4 rule 1; measured: fixel 47 px from softpipe, 44 from llvmpipe, the",
                 "drivers 17 apart; at 128x96 the same edges are 27 px)."]
    tol("tex_seed_320:single", ["max=1", "over=47"], TOL_BILINEAR + TOL_FOG + edges_320)
    tol("tex_seed_320:multi", ["max=2", "over=47"], [
        "Tolerance 2 LSB: four passes blend into the 8-bit buffer, each rounding."] + edges_320)
    SAME_TOLERANCES["tex_seed_320:single"] = "max=2"
    # mipmaps: constant-lambda cells
    lp_log2 = ["llvmpipe's level of detail uses approximate log2 and per-quad derivatives:",
               "LINEAR_MIPMAP blends of far-apart level colours move by up to %d LSB (the floor);",
               "fixel stays within 1 LSB of softpipe there, so softpipe keeps max=1."]
    c_switch = ["Allowance (measured, a deliberate difference): the NEAREST_MIPMAP_* rows at",
                "k = 20 and 22 (lambda 0.32 and 0.46).  GL 1.5 3.8.8 puts the min/mag switch at",
                "c = 0.5 for LINEAR magnification with NEAREST_MIPMAP_* minification and fixel",
                "follows it (LINEAR on level 0); both drivers use c = 0 and minify.  Exactly",
                "those rows' pixels are allowed; every other cell holds the tolerance."]
    tol("tex_mipmap:ratios_solid", ["max=1 over=512 driver=softpipe",
                                    "max=11 over=512 driver=llvmpipe"],
        ["Tolerance: " + lp_log2[0]] + [lp_log2[1] % 11, lp_log2[2]] + c_switch)
    tol("tex_mipmap:ratios_noisy", ["max=1 over=1042 driver=softpipe",
                                    "max=7 over=1012 driver=llvmpipe"],
        ["Tolerance: " + lp_log2[0]] + [lp_log2[1] % 7, lp_log2[2]] + c_switch)
    tol("tex_mipmap:rotated_ratio", ["max=255 driver=softpipe", "max=11 driver=llvmpipe"], [
        "Tolerance: softpipe's rho is the max of |du/dx| |dv/dx| |du/dy| |dv/dy| (GL's",
        "allowed lower bound), half a level below the vector length fixel and llvmpipe use",
        "here: the floor is 255 on every pixel, so the pass holds fixel to llvmpipe (max 11,",
        "its approximate log2 as in ratios_solid)."])
    per_quad = ["Allowance (measured, a deliberate difference): fixel's lambda is per pixel",
                "(GL 3.8.8 at the pixel, from the coordinates one pixel right and above), the",
                "drivers' per 2x2 quad: in the top row of each quad the drivers keep the lower",
                "level where GL's lambda (e.g. 3.516 at row 13, x 136 of the solid-level",
                "version) already selects the next one, so rows at each level boundary differ."]
    tol("tex_mipmap:floor_linear_mipmap_linear", ["max=4"], [
        "Tolerance 4 LSB: the drivers' level of detail differs by a few hundredths of a",
        "level (floor: 2 LSB); fixel's per-pixel lambda moves the blend weights of the top",
        "row of each quad by up to 4 LSB (measured)."] + per_quad)
    tol("tex_mipmap:floor_nearest_mipmap_linear", ["max=5"], [
        "Tolerance 5 LSB: as floor_linear_mipmap_linear (floor: 3 LSB; fixel 5, measured)."]
        + per_quad)
    for f, n, before in (("linear_mipmap_nearest", 453, 449), ("nearest_mipmap_nearest", 621, 619)):
        tol("tex_mipmap:floor_" + f, ["max=1", "over=%d" % n], [
            "Tolerance 1 LSB with %d px over it (measured; the floor alone is about 170:" % n,
            "the drivers put the level boundaries on different pixels)."] + per_quad + [
            "%d before the guard band became a window range (docs/errors.md D15): the" % before,
            "floor is no longer cut at 2 w, its texture coordinates round a little otherwise."])
    rho = ["Allowance (measured): rho by formula.  fixel (and, by the shape of its bands,",
           "llvmpipe) takes GL 3.8.8's length of the derivative vectors, softpipe the max of",
           "the components (GL's lower bound): fixel is further from softpipe than llvmpipe."]
    tol("tex_mipmap:wide_solid_nearest_mipmap_nearest", ["max=1 over=2514 driver=softpipe",
                                                          "max=1 over=2044 driver=llvmpipe"], [
        "Tolerance 1 LSB with 2044 px over against llvmpipe: the floor (the drivers' level",
        "boundaries lie on different rows across the whole width); 2514 against softpipe."]
        + rho)
    tol("tex_mipmap:wide_solid_linear_mipmap_linear", ["max=16 over=8582 driver=softpipe",
                                                       "max=16 over=5572 driver=llvmpipe"], [
        "Tolerance 16 LSB with 5572 px over: the floor (blends of far-apart level colours",
        "under different lambda approximations); 8582 against softpipe."] + rho)
    # perspective
    snap = ["Allowance (measured, a deliberate difference): fixel snaps vertices to 1/256 px",
            "(8 subpixel bits, docs/architecture.md) and interpolates attributes over the snapped vertices,",
            "both drivers over the exact ones (see offgrid_vertices); on the far rows, where a",
            "pixel spans over a hundred texels, that moves the samples."]
    tol("tex_perspective:floor_nearest", ["max=1", "over=37"], [
        "Tolerance: 37 px (measured; the floor is 10, NEAREST flips on the far rows)."] + snap)
    tol("tex_perspective:floor_linear", ["max=1", "over=33"], [
        "Tolerance 1 LSB, 33 px over (measured, one far row; floor 1 LSB)."] + snap)
    tol("tex_perspective:walls", ["max=1", "over=119"], [
        "Tolerance: 119 px (measured; the floor is 79, NEAREST flips where the walls",
        "recede)."] + snap)
    tol("tex_perspective:rotated", ["max=2"], TOL_BILINEAR + [
        "2 LSB on up to 7 px (measured): sample positions 1/512 px apart (snapping) on",
        "a bilinear edge."])
    tol("tex_perspective:window_w", ["max=1", "over=3"], [
        "Tolerance 1 LSB, 3 px over: the floor is 2 (LINEAR, w-weighted interpolation)."])
    tol("tex_perspective:linear_magnified", ["max=1", "over=1"], [
        "Tolerance 1 LSB, 1 px over: the floor."])
    tol("tex_perspective:offgrid_vertices", ["over=512"], [
        "The drivers agree exactly (floor 0); this pass is built to show the snapping:",
        "each centre sits 0.0005 texel above a texel boundary and the left edge 0.0015 px",
        "off the 1/256 grid.  fixel's attributes follow the snapped edge (1/512 px), so",
        "rows 1 and 2 (512 px) land on the texel before; the control row matches."] + snap)
    tol("tex_texgen:object_linear", ["max=1", "over=5"], [
        "Tolerance 1 LSB, 5 px over: the floor (coverage at the floor's far edge)."])
    tol("tex_texgen:eye_linear", ["max=1"], TOL_BILINEAR)
    tol("tex_texgen:projected_light", ["max=1", "over=16"], [
        "Tolerance 1 LSB, 16 px over: the floor (coverage at the floor / wall seam and the",
        "spot's edge under projective coordinates)."])
    tol("accum_scenes_320:motion_blur", ["max=1"], [
        "Tolerance 1 LSB: smooth colours of the large triangle, rounded differently on a few",
        "pixels before the accumulation (measured: fixel 1 LSB on 14 px, the drivers equal;",
        "docs/passes.md section 4 rule 5)."])
    for p in [f + ":" + q for f in ("accum_scenes", "accum_scenes_320")
              for q in ("aa8", "aa16", "aa8_general")]:
        tol(p, ["max=1"], [
            "Tolerance 1 LSB: smooth colours and 8 or 16 truncated accumulations (floor 0;",
            "fixel 1 LSB on 1 or 2 px)."])


# ------------------------------------------------------------------------------------------
GENERATORS = [gen_tex_formats, gen_tex_wrap, gen_tex_perspective, gen_tex_mipmap, gen_tex_env,
              gen_tex_combine, gen_tex_two_units, gen_tex_texgen, gen_tex_seed, gen_fog,
              lambda: gen_accum_ops(), lambda: gen_accum_ops("rgb565", "_rgb565"),
              lambda: gen_accum_ops("rgb565be", "_rgb565be"),
              lambda: gen_accum_ops("xrgb8888", "_xrgb8888"), gen_accum_scenes,
              lambda: gen_accum_scenes("accum_scenes_320", 320, 240, 5),
              lambda: gen_tex_seed("tex_seed_320", 320, 240)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="tests/passes")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    set_tolerances()
    n = 0
    for g in GENERATORS:
        pf = g()
        pf.write(args.out)
        n += pf.npass
        print("%s.pass: %d passes" % (pf.name, pf.npass))
    print("%d passes" % n)


if __name__ == "__main__":
    main()
