#!/usr/bin/env python3
"""Random but valid pass files for differential testing (tests/fuzz/run-differential).

    tools/passgen/gen_random.py --seed S --passes N --out DIR [--manifest M.json]
                            [--features spine,fragment,texture,fog,accum,...] [--per-file K]

Writes DIR/rand_<seed>_<k>.pass, K passes per file (default 4..10 at random), N passes in
all, every file deterministic in the seed.  State carries over from pass to pass, so each
file is a random multi-pass sequence.  The manifest (JSON) lists per pass the feature
classes its draws used and whether its budget is relative to the floor (below).

What the files exercise (each feature group can be left out with --features):
  spine      colour formats (rgba8888 rgb565 rgb565be xrgb8888), depth 0/16/24, window
             and object-coordinate geometry (triangles, strips, fans, quads; indexed and
             not), clipping at the buffer and viewport edges, viewports, scissor, culling
             and front faces, flat and smooth shading, perspective w on window vertices,
             modelview translate / scale / 90-degree rotations, push / pop, colour masks,
             clears under scissor and masks, polygon offset (redraws), fixel's
             force_general_spans.
  fragment   alpha test, stencil (1..8 planes, two-sided, every op and function where
             rule 11 allows it) with read-backs, blending (separate factors and
             equations, constant colour), logic ops.
  texture    textures of every format (palettes, mipmap chains), wraps, filters,
             environments and COMBINE on both units, window quads with affine
             coordinates.
  fog        per-fragment fog from window fog coordinates, LINEAR / EXP / EXP2.
  accum      accumulation buffer operations.
texture, fog and accum are used only when the parser knows their commands (the
`--commands` list of fixel-ref, or --features).

Exactness (docs/passes.md section 4) is built in, so the default budget is identical
images: window vertices lie on the 1/16 grid (object vertices map onto it: power-of-two
buffer sizes, ortho 0 W 0 H, grid translations, scales of 1 or 2, quarter turns,
viewports of scale 1 or 2); no pixel centre lies on an edge (checked exactly, vertices
nudged by 1/16 until none does); colours are bytes or k/255; 565 files draw 565 colours
and blend / apply logic ops only onto 565 destinations; no destination alpha without
alpha; stencil values, references and value masks within the planes, no INCR / DECR
below 8 planes; depths in disjoint slots so triangles never intersect.  Budgets per
feature class (docs/architecture.md 3, docs/passes.md 4): smooth colours and perspective max=1;
blending max=1 (llvmpipe rounds products, softpipe's tile cache); 565 with smooth colours
or blending max=9; textures, fog, smooth alpha-tested or accumulated colours, and pixels
blended twice in a pass (softpipe's float tile cache), max=1 and relative: the pixels
over the budget may not exceed the floor's (softpipe vs llvmpipe) over that budget
("fixel stays within max(floor, 1 LSB) of each").  Logic ops see exact colours only
(a 1-LSB difference becomes any difference through them).
"""
import argparse
import functools
import json
import os
import random
import re
import subprocess
import sys
from fractions import Fraction as Fr

import passlib
from passlib import unit

ALL_FEATURES = ("spine", "fragment", "texture", "fog", "accum")

# Reference-side bugs the generator can step around while they are open (each has its
# reproducer in tests/regress/), GEN_KNOWN_TOOL_BUGS=1: none open now (fixel-ref left
# GL_FOG_COORD_SRC at GL_FOG_COORD after a window draw, tool_fog_coord_src.pass; fixed).
KNOWN_TOOL_BUGS = os.environ.get("GEN_KNOWN_TOOL_BUGS", "0") != "0"

FUNCS = ["never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"]
SOPS = ["keep", "zero", "replace", "incr", "decr", "invert", "incr_wrap", "decr_wrap"]
DFACTORS = ["zero", "one", "src_color", "one_minus_src_color", "dst_color",
            "one_minus_dst_color", "src_alpha", "one_minus_src_alpha", "dst_alpha",
            "one_minus_dst_alpha", "constant_color", "one_minus_constant_color",
            "constant_alpha", "one_minus_constant_alpha"]
SFACTORS = DFACTORS + ["src_alpha_saturate"]
DST_ALPHA_FACTORS = {"dst_alpha", "one_minus_dst_alpha", "src_alpha_saturate"}
EQUATIONS = ["func_add", "func_subtract", "func_reverse_subtract", "min", "max"]
LOGIC_OPS = ["clear", "and", "and_reverse", "copy", "and_inverted", "noop", "xor", "or", "nor",
             "equiv", "invert", "or_reverse", "copy_inverted", "or_inverted", "nand", "set"]
COLOR_FORMATS = ["rgba8888", "rgba8888", "rgb565", "rgb565be", "xrgb8888"]
TEX_FORMATS = ["rgba8888", "rgb565", "rgba4444", "rgba5551", "l8", "a8", "la88", "p4", "p8"]
TEX_BITS = {"rgba8888": 32, "rgb565": 16, "rgba4444": 16, "rgba5551": 16, "la88": 16,
            "l8": 8, "a8": 8, "p8": 8, "p4": 4}
MIN_FILTERS = ["nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
               "nearest_mipmap_linear", "linear_mipmap_linear"]
ENV_MODES = ["replace", "modulate", "decal", "blend", "add", "combine"]
COMBINE_RGB = ["replace", "modulate", "add", "add_signed", "interpolate", "subtract",
               "dot3_rgb", "dot3_rgba"]
COMBINE_ALPHA = ["replace", "modulate", "add", "add_signed", "interpolate", "subtract"]
SOURCES = ["texture", "texture0", "texture1", "constant", "primary_color", "previous"]
OPERANDS_RGB = ["src_color", "one_minus_src_color", "src_alpha", "one_minus_src_alpha"]
OPERANDS_ALPHA = ["src_alpha", "one_minus_src_alpha"]

EXP5 = [(v << 3) | (v >> 2) for v in range(32)]
EXP6 = [(v << 2) | (v >> 4) for v in range(64)]


# Dyadic numbers (floats or Fractions) written exactly.
num = functools.partial(passlib.num, places=12)


def supported_features(bin_dir):
    """The optional features whose commands the tools' parser knows."""
    feats = {"spine", "fragment"}
    ref = os.path.join(bin_dir, "fixel-ref")
    try:
        out = subprocess.run([ref, "--commands"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return feats
    words = {line.split()[0] for line in out.splitlines() if line.strip()}
    if {"texture", "bind_texture", "tex_env"} <= words:
        feats.add("texture")
    if {"fog_mode", "fog_params"} <= words:
        feats.add("fog")
    if {"accum", "clear_accum"} <= words:
        feats.add("accum")
    return feats


class Transform:
    """Object -> window for x, y: window = A obj + b with A a signed permutation times a
    scale of 1 or 2 per axis (exact on the grid), composed from the modelview, the ortho
    projection onto pixels and the viewport."""

    def __init__(self, a=((1, 0), (0, 1)), b=(0, 0)):
        self.a = (tuple(Fr(x) for x in a[0]), tuple(Fr(x) for x in a[1]))
        self.b = (Fr(b[0]), Fr(b[1]))

    def then(self, o):
        """o after self."""
        a = tuple(tuple(sum(o.a[i][k] * self.a[k][j] for k in range(2)) for j in range(2))
                  for i in range(2))
        b = tuple(sum(o.a[i][k] * self.b[k] for k in range(2)) + o.b[i] for i in range(2))
        return Transform(a, b)

    def apply(self, x, y):
        return (self.a[0][0] * x + self.a[0][1] * y + self.b[0],
                self.a[1][0] * x + self.a[1][1] * y + self.b[1])

    def inverse_apply(self, wx, wy):
        a, b, c, d = self.a[0][0], self.a[0][1], self.a[1][0], self.a[1][1]
        det = a * d - b * c
        x, y = wx - self.b[0], wy - self.b[1]
        return ((d * x - b * y) / det, (-c * x + a * y) / det)

    def det_sign(self):
        return 1 if self.a[0][0] * self.a[1][1] - self.a[0][1] * self.a[1][0] > 0 else -1


def centre_on_edge(p, q, w, h):
    """Whether a pixel centre of the w x h buffer lies on segment p-q (exact)."""
    (x0, y0), (x1, y1) = p, q
    half = Fr(1, 2)
    if x0 == x1:
        if (x0 - half).denominator != 1 or not (0 < x0 < w):
            return False
        lo, hi = min(y0, y1), max(y0, y1)
        j0 = max(0, int((lo - half).__ceil__()))
        return j0 + half <= hi and j0 < h
    if x0 > x1:
        x0, y0, x1, y1 = x1, y1, x0, y0
    i_lo = max(0, int((x0 - half).__ceil__()))
    i_hi = min(w - 1, int((x1 - half).__floor__()))
    slope = (y1 - y0) / (x1 - x0)
    for i in range(i_lo, i_hi + 1):
        y = y0 + (i + half - x0) * slope
        if (y - half).denominator == 1 and 0 <= y - half < h:
            return True
    return False


def triangles_of(mode, n):
    if mode == "triangles":
        return [(i, i + 1, i + 2) for i in range(0, n - 2, 3)]
    if mode == "triangle_strip":
        return [(i, i + 1, i + 2) for i in range(n - 2)]
    if mode == "triangle_fan":
        return [(0, i + 1, i + 2) for i in range(n - 2)]
    return [t for i in range(0, n - 3, 4) for t in ((i, i + 1, i + 2), (i, i + 2, i + 3))]


class FileGen:
    def __init__(self, rnd, features, name, npasses):
        self.r = rnd
        # "exact" files keep to what docs/architecture.md 3 says is identical to softpipe: flat
        # colours, coverage, depth, stencil, blending of flat colours
        self.exact = rnd.random() < 0.4
        self.f = features & {"spine", "fragment"} if self.exact else features
        self.name = name
        self.npasses = npasses
        r = rnd
        self.fmt = r.choice(COLOR_FORMATS)
        self.is565 = self.fmt.startswith("rgb565")
        self.has_alpha = self.fmt == "rgba8888"
        self.w = r.choice([16, 32, 32, 64])
        self.h = r.choice([16, 32, 32, 64])
        self.depth = r.choice([0, 16, 24, 24])
        self.stencil = r.choice([0, 0, 1, 2, 3, 4, 8, 8]) if "fragment" in features else 0
        self.accum = 16 if "accum" in features and r.random() < 0.3 else 0
        self.lines = []
        self.manifest = {}
        # state model (what the tolerance classes depend on)
        self.st = dict(depth_test=False, depth_func="less", blend=False, logic=False,
                       alpha_test=False, stencil_test=False, smooth=True, cull=False,
                       color_mask=(1, 1, 1, 1), scissor=False, tex=[False, False],
                       fog=False, offset=False, stencil_mask_full=False)
        self.mv_stack = [Transform()]
        self.viewport = (0, 0, self.w, self.h)
        self.dest565_clean = True
        self.acc_bound = Fr(0)     # largest |accumulation value| possible (st_accum)
        self.stencil_cleared = False
        self.z_slots = list(range(1, 63))
        r.shuffle(self.z_slots)
        self.last_draw = None
        self.textures = []
        self.tex_bound = [None, None]
        self.active_unit = 0
        self.pass_classes = set()
        self.inexact_written = False
        self.arrays = 0
        # classes of what the colour buffer still shows (until a full colour clear), and
        # of what depth and stencil still hold (alpha-tested varying alpha decides which
        # fragments write them)
        self.carry = set()
        self.carry_ds = set()
        self.window_drawn = False
        # the colour buffer holds only exact colours (flat bytes): logic ops may read it
        self.dest_exact = True

    # ---- helpers ----------------------------------------------------------------------
    def emit(self, s):
        self.lines.append(s)

    def byte_colour(self):
        r = self.r
        if self.is565:
            return (r.choice(EXP5), r.choice(EXP6), r.choice(EXP5), r.randrange(256))
        c = [r.randrange(256) for _ in range(4)]
        if r.random() < 0.3:
            c[3] = r.choice([0, 255, 128, 77])
        return tuple(c)

    def colour_cmd(self, cmd):
        c = self.byte_colour()
        self.emit("%s %s" % (cmd, " ".join(unit(k) for k in c)))

    def mv(self):
        return self.mv_stack[-1]

    def object_transform(self):
        """Object -> window of the current modelview, projection and viewport."""
        vx, vy, vw, vh = self.viewport
        vp = Transform(((Fr(vw, self.w), 0), (0, Fr(vh, self.h))), (vx, vy))
        return self.mv().then(vp)

    def grid(self, lo, hi):
        return Fr(self.r.randrange(int(lo * 16), int(hi * 16) + 1), 16)

    def next_z_slot(self):
        if not self.z_slots:
            self.z_slots = list(range(1, 63))
            self.r.shuffle(self.z_slots)
        return self.z_slots.pop()

    # ---- state ------------------------------------------------------------------------
    def mutate_state(self):
        r, f = self.r, self.f
        choices = ["depth", "depth", "cull", "scissor", "shade", "mask", "clear", "clear",
                   "matrix", "viewport", "general"]
        if "fragment" in f:
            choices += ["alpha", "blend", "blend", "logic"]
            if self.stencil:
                choices += ["stencil", "stencil", "stencil"]
        if "texture" in f:
            choices += ["texture", "texture", "texture"]
        if "fog" in f:
            choices += ["fog"]
        if "accum" in f and self.accum:
            choices += ["accum"]
        for _ in range(r.randint(1, 5)):
            getattr(self, "st_" + r.choice(choices))()

    def st_depth(self):
        r = self.r
        k = r.random()
        if k < 0.4:
            on = r.random() < 0.7
            self.emit(("enable" if on else "disable") + " depth_test")
            self.st["depth_test"] = on
        elif k < 0.7:
            fn = r.choice(FUNCS)
            self.emit("depth_func " + fn)
            self.st["depth_func"] = fn
        elif k < 0.85:
            self.emit("depth_mask %d" % (r.random() < 0.7))
        else:
            self.emit("clear_depth " + num(Fr(r.randrange(65), 64)))

    def st_cull(self):
        r = self.r
        k = r.random()
        if k < 0.4:
            on = r.random() < 0.5
            self.emit(("enable" if on else "disable") + " cull_face")
            self.st["cull"] = on
        elif k < 0.7:
            self.emit("cull_face " + r.choice(["front", "back", "front_and_back"]))
        else:
            self.emit("front_face " + r.choice(["cw", "ccw"]))

    def st_scissor(self):
        r = self.r
        if r.random() < 0.3:
            self.emit("disable scissor_test")
            self.st["scissor"] = False
            return
        x, y = r.randrange(-4, self.w), r.randrange(-4, self.h)
        self.emit("scissor %d %d %d %d" % (x, y, r.randrange(0, self.w + 8), r.randrange(0, self.h + 8)))
        self.emit("enable scissor_test")
        self.st["scissor"] = True

    def st_shade(self):
        smooth = self.r.random() < 0.5 and not self.exact
        self.emit("shade_model " + ("smooth" if smooth else "flat"))
        self.st["smooth"] = smooth

    def st_mask(self):
        m = tuple(int(self.r.random() < 0.75) for _ in range(4))
        self.emit("color_mask %d %d %d %d" % m)
        self.st["color_mask"] = m

    def st_general(self):
        self.emit("force_general_spans %d" % (self.r.random() < 0.5))

    def st_viewport(self):
        r = self.r
        if r.random() < 0.4:
            self.viewport = (0, 0, self.w, self.h)
        else:
            self.viewport = (r.randrange(-self.w // 2, self.w // 2), r.randrange(-self.h // 2, self.h // 2),
                             self.w * r.choice([1, 1, 2]), self.h * r.choice([1, 1, 2]))
        self.emit("viewport %d %d %d %d" % self.viewport)

    def st_matrix(self):
        r = self.r
        k = r.random()
        if k < 0.2 and len(self.mv_stack) < 7:
            self.emit("push_matrix")
            self.mv_stack.append(self.mv_stack[-1])
        elif k < 0.4 and len(self.mv_stack) > 1:
            self.emit("pop_matrix")
            self.mv_stack.pop()
        elif k < 0.6:
            tx, ty = self.grid(-8, 8), self.grid(-8, 8)
            self.emit("translate %s %s 0" % (num(tx), num(ty)))
            self.mv_stack[-1] = Transform(b=(tx, ty)).then(self.mv_stack[-1])
        elif k < 0.75:
            sx, sy = r.choice([1, -1, 2, -2, 1]), r.choice([1, -1, 2, -2, 1])
            # keep the buffer reachable: scale about the centre
            cx, cy = Fr(self.w, 2), Fr(self.h, 2)
            self.emit("translate %s %s 0" % (num(cx), num(cy)))
            self.emit("scale %d %d 1" % (sx, sy))
            self.emit("translate %s %s 0" % (num(-cx), num(-cy)))
            m = Transform(b=(-cx, -cy)).then(Transform(((sx, 0), (0, sy)))).then(Transform(b=(cx, cy)))
            self.mv_stack[-1] = m.then(self.mv_stack[-1])
        elif k < 0.9:
            q = r.choice([90, 180, 270, -90])
            cx, cy = Fr(self.w, 2), Fr(self.h, 2)
            self.emit("translate %s %s 0" % (num(cx), num(cy)))
            self.emit("rotate %d 0 0 1" % q)
            self.emit("translate %s %s 0" % (num(-cx), num(-cy)))
            c, s = {90: (0, 1), 180: (-1, 0), 270: (0, -1), -90: (0, -1)}[q]
            m = Transform(b=(-cx, -cy)).then(Transform(((c, -s), (s, c)))).then(Transform(b=(cx, cy)))
            self.mv_stack[-1] = m.then(self.mv_stack[-1])
        else:
            self.emit("load_identity")
            self.mv_stack[-1] = Transform()

    def st_clear(self):
        r = self.r
        bufs = ["color"] if r.random() < 0.8 else []
        if self.depth and r.random() < 0.6:
            bufs.append("depth")
        if self.stencil and r.random() < 0.6:
            bufs.append("stencil")
        if self.accum and r.random() < 0.4:
            bufs.append("accum")
        if not bufs:
            bufs = ["color"]
        full = not self.st["scissor"] and self.st["color_mask"] == (1, 1, 1, 1)
        if "color" in bufs:
            self.colour_cmd("clear_color")
            if full:
                self.carry = set()
                self.inexact_written = False
                self.dest_exact = True
            if self.is565 and full:
                self.dest565_clean = True
        if full and "color" in bufs and (not self.depth or "depth" in bufs) and \
                (not self.stencil or "stencil" in bufs):
            self.carry_ds = set()
        if "stencil" in bufs:
            if not self.stencil_cleared:
                # rule 11: OSMesa's bits above the planes are undefined until cleared
                self.emit("stencil_mask 255")
                self.stencil_cleared = True
            self.emit("clear_stencil %d" % r.randrange(1 << self.stencil))
        if "accum" in bufs:
            vals = [Fr(r.randrange(-8, 9), 8) for _ in range(4)]
            self.emit("clear_accum " + " ".join(num(x) for x in vals))
            m = max(abs(x) for x in vals)
            # a scissored clear leaves the rest of the buffer as it was
            self.acc_bound = max(self.acc_bound, m) if self.st["scissor"] else m
        self.emit("clear " + " ".join(bufs))

    def st_alpha(self):
        r = self.r
        if r.random() < 0.3:
            self.emit("disable alpha_test")
            self.st["alpha_test"] = False
            return
        self.emit("alpha_func %s %s" % (r.choice(FUNCS), unit(r.randrange(256))))
        self.emit("enable alpha_test")
        self.st["alpha_test"] = True

    def st_blend(self):
        r = self.r
        if self.is565 and not self.dest565_clean:
            return
        k = r.random()
        if k < 0.25:
            self.emit("disable blend")
            self.st["blend"] = False
            return
        ok_s = [x for x in SFACTORS if self.has_alpha or x not in DST_ALPHA_FACTORS]
        ok_d = [x for x in DFACTORS if self.has_alpha or x not in DST_ALPHA_FACTORS]
        if r.random() < 0.5:
            self.emit("blend_func %s %s" % (r.choice(ok_s), r.choice(ok_d)))
        else:
            self.emit("blend_func_separate %s %s %s %s" % (r.choice(ok_s), r.choice(ok_d),
                                                           r.choice(ok_s), r.choice(ok_d)))
        if r.random() < 0.4:
            if r.random() < 0.5:
                self.emit("blend_equation " + r.choice(EQUATIONS))
            else:
                self.emit("blend_equation_separate %s %s" % (r.choice(EQUATIONS), r.choice(EQUATIONS)))
        if r.random() < 0.3:
            self.colour_cmd("blend_color")
        self.emit("enable blend")
        self.st["blend"] = True

    def st_logic(self):
        r = self.r
        if self.is565 and not self.dest565_clean:
            return
        if r.random() < 0.4:
            self.emit("disable color_logic_op")
            self.st["logic"] = False
            return
        self.emit("logic_op " + r.choice(LOGIC_OPS))
        self.emit("enable color_logic_op")
        self.st["logic"] = True

    def stencil_ops(self):
        return SOPS if self.stencil == 8 else [o for o in SOPS if o not in ("incr", "decr")]

    def st_stencil(self):
        r = self.r
        mx = (1 << self.stencil) - 1
        if not self.stencil_cleared:
            self.emit("stencil_mask 255")
            self.emit("clear_stencil 0")
            self.emit("clear stencil")
            self.stencil_cleared = True
        k = r.random()
        if k < 0.15:
            self.emit("disable stencil_test")
            self.st["stencil_test"] = False
        elif k < 0.45:
            fn, ref, mask = r.choice(FUNCS), r.randrange(mx + 1), r.randrange(mx + 1)
            if r.random() < 0.3:
                mask = mx
            if r.random() < 0.5:
                self.emit("stencil_func %s %d %d" % (fn, ref, mask))
            else:
                self.emit("stencil_func_separate %s %s %d %d" % (r.choice(["front", "back", "front_and_back"]), fn, ref, mask))
            self.emit("enable stencil_test")
            self.st["stencil_test"] = True
        elif k < 0.8:
            ops = self.stencil_ops()
            if r.random() < 0.5:
                self.emit("stencil_op %s %s %s" % (r.choice(ops), r.choice(ops), r.choice(ops)))
            else:
                self.emit("stencil_op_separate %s %s %s %s" % (r.choice(["front", "back", "front_and_back"]),
                                                              r.choice(ops), r.choice(ops), r.choice(ops)))
        else:
            mask = r.choice([mx, r.randrange(256), 255])
            if r.random() < 0.5:
                self.emit("stencil_mask %d" % mask)
            else:
                self.emit("stencil_mask_separate %s %d" % (r.choice(["front", "back", "front_and_back"]), mask))

    def st_texture(self):
        r = self.r
        if not self.textures or r.random() < 0.25:
            self.declare_texture()
            return
        k = r.random()
        unit_ = r.randrange(2)
        if unit_ != self.active_unit:
            self.emit("active_texture %d" % unit_)
            self.active_unit = unit_
        if k < 0.3:
            t = r.choice(self.textures)
            self.emit("bind_texture " + t["name"])
            self.tex_bound[unit_] = t
        elif k < 0.45:
            on = r.random() < 0.7
            self.emit(("enable" if on else "disable") + " texture_2d")
            self.st["tex"][unit_] = on
        elif k < 0.6:
            t = r.choice(self.textures)
            mins = MIN_FILTERS if t["mipmaps"] else MIN_FILTERS[:2]
            t["min"], t["mag"] = r.choice(mins), r.choice(["nearest", "linear"])
            # (both renderers rebind a texture whose filters change: the bound one follows)
            self.emit("texture_filter %s %s %s" % (t["name"], t["min"], t["mag"]))
        elif k < 0.7:
            t = r.choice(self.textures)
            w = ["repeat", "clamp_to_edge", "mirrored_repeat"]
            self.emit("texture_wrap %s %s %s" % (t["name"], r.choice(w), r.choice(w)))
        elif k < 0.85:
            mode = r.choice(ENV_MODES)
            self.emit("tex_env texture_env_mode " + mode)
            if mode == "combine":
                crgb = r.choice(COMBINE_RGB)
                self.emit("tex_env combine_rgb " + crgb)
                self.emit("tex_env combine_alpha " + r.choice(COMBINE_ALPHA))
                for i in range(3):
                    if r.random() < 0.5:
                        self.emit("tex_env src%d_rgb %s" % (i, r.choice(SOURCES)))
                        self.emit("tex_env operand%d_rgb %s" % (i, r.choice(OPERANDS_RGB)))
                    if r.random() < 0.5:
                        self.emit("tex_env src%d_alpha %s" % (i, r.choice(SOURCES)))
                        self.emit("tex_env operand%d_alpha %s" % (i, r.choice(OPERANDS_ALPHA)))
                if r.random() < 0.3:
                    self.emit("tex_env rgb_scale %d" % r.choice([1, 2, 4]))
                if r.random() < 0.3:
                    self.emit("tex_env alpha_scale %d" % r.choice([1, 2, 4]))
        else:
            self.colour_cmd("tex_env_color")

    def declare_texture(self):
        r = self.r
        if len(self.textures) >= 6:
            return
        fmt = r.choice(TEX_FORMATS)
        tw, th = r.choice([1, 2, 4, 8, 16]), r.choice([1, 2, 4, 8, 16])
        name = "t%d" % len(self.textures)
        mip = fmt not in ("p4", "p8") and r.random() < 0.4
        opts = []
        if fmt in ("p4", "p8"):
            opts.append("palette=" + r.choice(["rgb565", "rgba8888"]))
        if mip:
            opts.append("mipmaps")
        # textures are declared before the first pass (in the header/prologue area):
        # insert at the prologue marker
        block = ["texture %s %s %d %d %s" % (name, fmt, tw, th, " ".join(opts)), ]
        if fmt in ("p4", "p8"):
            pf = opts[0].split("=")[1]
            bits = 16 if pf == "rgb565" else 32
            n = 16 if fmt == "p4" else 256
            block.append("palette " + " ".join("%0*x" % (bits // 4, r.randrange(1 << bits)) for _ in range(n)))
        kind = r.random()
        bits = TEX_BITS[fmt]
        if kind < 0.6:
            block.append("noise %d" % r.randrange(1 << 16))
        else:
            block.append("checker %0*x %0*x size=%d" % ((bits + 3) // 4, r.randrange(1 << bits),
                                                       (bits + 3) // 4, r.randrange(1 << bits),
                                                       r.choice([1, 2, 4])))
        block.append("end")
        self.prologue_textures.extend(block)
        self.textures.append({"name": name, "fmt": fmt, "w": tw, "h": th, "mipmaps": mip,
                              "min": "nearest_mipmap_linear", "mag": "linear"})

    def st_fog(self):
        r = self.r
        k = r.random()
        if k < 0.3:
            on = r.random() < 0.6
            self.emit(("enable" if on else "disable") + " fog")
            self.st["fog"] = on
        elif k < 0.6:
            self.emit("fog_mode " + r.choice(["linear", "exp", "exp2"]))
        elif k < 0.85:
            s = Fr(r.randrange(0, 16), 4)
            self.emit("fog_params %s %s %s" % (num(Fr(r.randrange(1, 17), 8)), num(s), num(s + Fr(r.randrange(1, 33), 4))))
        else:
            self.colour_cmd("fog_color")

    def st_accum(self):
        r = self.r
        op = r.choice(["accum", "load", "add", "mult", "return", "return", "load"])
        v = Fr(r.randrange(-8, 17), 8) if op in ("add", "mult") else Fr(r.randrange(0, 17), 8)
        if self.is565:
            # OSMesa accumulates from its unquantized RGBA8 buffer, fixel from the 565 one
            # (docs/passes.md rule 10): one 565 step of difference, fine unless the 16-bit
            # buffer wraps, which makes it 255.  So on 565 files the buffer's bound
            # (|value| <= acc_bound, in units of 1.0) must stay <= 1.
            bound = {"load": abs(v), "accum": self.acc_bound + abs(v),
                     "add": self.acc_bound + abs(v), "mult": self.acc_bound * abs(v),
                     "return": self.acc_bound}[op]
            if bound > 1:
                op, v, bound = "return", Fr(1), self.acc_bound
            self.acc_bound = bound
        self.emit("accum %s %s" % (op, num(v)))
        self.pass_classes.add("accum")

    # ---- geometry -----------------------------------------------------------------------
    def draw(self):
        r = self.r
        window = r.random() < 0.55
        if KNOWN_TOOL_BUGS and self.window_drawn and self.st["fog"] and "fog" in self.f:
            window = True   # tests/regress/tool_fog_coord_src.pass
        self.window_drawn = self.window_drawn or window
        mode = r.choice(["triangles", "triangles", "triangle_strip", "triangle_fan", "quads"])
        n = {"triangles": 3 * r.randint(1, 4), "triangle_strip": r.randint(3, 8),
             "triangle_fan": r.randint(3, 8), "quads": 4 * r.randint(1, 2)}[mode]
        textured = any(self.st["tex"][u] and self.tex_bound[u] for u in range(2))
        if textured and r.random() < 0.7:
            mode, n = "quads", 4 * r.randint(1, 2)
        if self.is565 and (self.st["blend"] or self.st["logic"]):
            if not self.dest565_clean:
                self.emit("disable blend")
                self.emit("disable color_logic_op")
                self.st["blend"] = self.st["logic"] = False
            else:
                # each pixel blended once: one triangle or one quad
                mode, n = r.choice([("triangles", 3), ("quads", 4)])
        # a logic op turns a 1-LSB difference of an interpolated, textured or fogged
        # colour into any difference: logic ops draw exact colours only
        if self.st["logic"] and (not self.logic_exact_ok() or not self.dest_exact):
            self.emit("disable color_logic_op")
            self.st["logic"] = False
        tr = Transform() if window else self.object_transform()
        slot = self.next_z_slot()
        # sloped depths only where the draw's triangles cannot overlap one another
        sloped = self.depth and len(triangles_of(mode, n)) == 1 and r.random() < 0.4
        for _ in range(30):
            pts = self.random_points(mode, n)
            if all(not centre_on_edge(pts[a], pts[b], self.w, self.h)
                   for t in triangles_of(mode, n) for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))):
                break
        else:
            return
        colours = [self.byte_colour() for _ in range(n)] if r.random() < 0.7 else None
        if colours and r.random() < 0.3:
            colours = [colours[0]] * n
        ws = [Fr(1)] * n
        if window and not self.exact and r.random() < 0.3:
            ws = [Fr(r.choice([2, 3, 4, 5, 6]), 2) for _ in range(n)]
        z = []
        for i in range(n):
            base = Fr(slot, 64)
            z.append(base + (Fr(r.randrange(0, 9), 1024) if sloped else 0))
        fogs = None
        if window and "fog" in self.f and r.random() < 0.5:
            fogs = [Fr(r.randrange(0, 65), 8) for _ in range(n)]
        tcs = {}
        if textured:
            for u in range(2):
                if self.st["tex"][u] and self.tex_bound[u]:
                    tcs[u] = self.texcoords(pts, self.tex_bound[u])
        lines = []
        opts = (" window" if window else "") + (" colors=ub" if colours else "")
        head = "begin %s%s" % (mode, opts)
        indexed = not window and r.random() < 0.25
        if indexed:
            self.arrays += 1
            aname = "a%d_%d" % (self.arrays, r.randrange(1000))
            head = "array %s%s" % (aname, opts)
        lines.append(head)
        for i in range(n):
            x, y = pts[i] if window else tr.inverse_apply(*pts[i])
            if window:
                zz = z[i]
                v = "  v %s %s %s %s" % (num(x), num(y), num(zz), num(ws[i]))
            else:
                zz = 1 - 2 * z[i]   # ortho -1 1: window z = (1 - z) / 2
                v = "  v %s %s %s" % (num(x), num(y), num(zz))
            if colours:
                v += " rgba %d %d %d %d" % colours[i]
            for u, tc in sorted(tcs.items()):
                v += " tc %d %s %s" % (u, num(tc[i][0]), num(tc[i][1]))
            if fogs:
                v += " fog " + num(fogs[i])
            lines.append(v)
        lines.append("end")
        if indexed:
            order = list(range(n))
            prim = mode if mode != "quads" else "triangles"
            idx = [k for t in triangles_of(mode, n) for k in t] if mode == "quads" else order
            if mode == "triangles":
                tri = [order[i:i + 3] for i in range(0, n, 3)]
                r.shuffle(tri)
                idx = [k for t in tri for k in t]
            lines.append("draw_elements %s %s %s %s" % (aname, prim, r.choice(["ubyte", "ushort"]),
                                                         " ".join(str(k) for k in idx)))
        self.lines.extend(lines)
        # classes of this draw
        varying = colours and len(set(colours)) > 1
        cls = self.pass_classes
        if self.st["smooth"] and varying:
            cls.add("smooth565" if self.is565 else "smooth")
            if self.is565:
                self.dest565_clean = False
        if window and any(wv != 1 for wv in ws) and (varying or textured):
            cls.add("perspective")
        if self.st["blend"] and not self.st["logic"]:
            cls.add("blend565" if self.is565 else "blend")
            # softpipe keeps a pass's colours in float until the snapshot: a blend that may
            # read a colour written in float earlier in the pass (or by its own triangles)
            # is 1 LSB off (docs/passes.md rule 9)
            if self.inexact_written or len(triangles_of(mode, n)) > 1:
                cls.add("blend_twice")
            if self.is565:
                self.dest565_clean = False
        if (self.st["blend"] and not self.st["logic"]) or (self.st["smooth"] and varying) or \
                textured or (self.st["fog"] and "fog" in self.f) or any(wv != 1 for wv in ws):
            self.inexact_written = True
            self.dest_exact = False
        if self.st["logic"] and self.is565:
            self.dest565_clean = False
        if self.st["alpha_test"] and (varying and self.st["smooth"] or textured or fogs):
            cls.add("alpha_varying")
        if textured:
            cls.add("texture")
            # a level of detail decides the filter or the level: GL lets implementations
            # approximate it, so a few pixels near its switches may sample otherwise
            if any(self.st["tex"][u] and self.tex_bound[u] and
                   self.tex_bound[u]["min"] != self.tex_bound[u]["mag"] for u in range(2)):
                cls.add("lod")
            if self.is565:
                self.dest565_clean = False
        if self.st["fog"] and "fog" in self.f:
            cls.add("fog")
            if self.is565:
                self.dest565_clean = False
        self.last_draw = lines if not indexed else None

    def logic_exact_ok(self):
        """Flat shading, no texturing or fog: the colours a logic op sees are exact."""
        return not self.st["smooth"] and not any(self.st["tex"][u] and self.tex_bound[u] for u in range(2)) \
            and not (self.st["fog"] and "fog" in self.f)

    def random_points(self, mode, n):
        r = self.r
        w, h = self.w, self.h
        if mode == "quads" or r.random() < 0.2:
            # axis-aligned-ish quads with integer corners, one corner moved by 1/16
            pts = []
            for _ in range(n // 4 if mode == "quads" else 0):
                x0, y0 = r.randrange(-4, w), r.randrange(-4, h)
                x1, y1 = x0 + r.randrange(1, w // 2 + 2), y0 + r.randrange(1, h // 2 + 2)
                pts += [(Fr(x0), Fr(y0)), (Fr(x1) - Fr(1, 16), Fr(y0)), (Fr(x1), Fr(y1)), (Fr(x0), Fr(y1))]
            if pts:
                return [(x + self.grid(-0.125, 0.125) if r.random() < 0.3 else x, y) for x, y in pts]
        pts = []
        cx, cy = self.grid(-w / 4, w * 1.25), self.grid(-h / 4, h * 1.25)
        spread = r.choice([4, 8, 16, 32, 64, 128])
        for _ in range(n):
            pts.append((cx + self.grid(-spread, spread), cy + self.grid(-spread, spread)))
        return pts

    def texcoords(self, pts, tex):
        """Affine coordinates, dyadic, 1/64 texel off the texel grid."""
        r = self.r
        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        x0, y0 = min(xs), min(ys)
        ds = Fr(r.choice([1, 2, 4, 8, 16, 32]), 16) / tex["w"]
        dt = Fr(r.choice([1, 2, 4, 8, 16, 32]), 16) / tex["h"]
        s0 = Fr(1, 64) / tex["w"] + Fr(r.randrange(-4, 5), 4)
        t0 = Fr(1, 64) / tex["h"] + Fr(r.randrange(-4, 5), 4)
        return [(s0 + (x - x0) * ds, t0 + (y - y0) * dt) for x, y in pts]

    def redraw_offset(self):
        """The last draw again under another depth test: invariance, polygon offset."""
        r = self.r
        if not self.last_draw or not self.depth:
            return
        fn = r.choice(["equal", "lequal", "less", "greater", "gequal", "notequal"])
        self.emit("depth_func " + fn)
        self.emit("enable depth_test")
        self.st["depth_test"] = True
        self.st["depth_func"] = fn
        if r.random() < 0.5:
            self.emit("polygon_offset 0 %d" % r.choice([-8, -4, -2, 2, 4, 8]))
            self.emit("enable polygon_offset_fill")
        self.colour_cmd("color")
        if self.is565 and not self.dest565_clean:
            self.emit("disable blend")
            self.emit("disable color_logic_op")
            self.st["blend"] = self.st["logic"] = False
        if self.st["blend"] and not self.st["logic"]:
            self.pass_classes.add("blend_twice")
        # the same vertices in the current colour: identical coverage and depth
        self.lines.append(self.last_draw[0].replace(" colors=ub", ""))
        for l in self.last_draw[1:]:
            self.lines.append(re.sub(r" rgba \d+ \d+ \d+ \d+", "", l))
        self.emit("disable polygon_offset_fill")

    def stencil_readback(self):
        """docs/passes.md rule 12: red is the stencil value."""
        if not self.stencil or not self.stencil_cleared:
            return
        e = self.emit
        e("disable depth_test")
        e("disable alpha_test")
        e("disable color_logic_op")
        e("disable cull_face")
        e("disable scissor_test")
        e("color_mask 1 1 1 1")
        e("shade_model flat")
        if "texture" in self.f:
            for u in range(2):
                e("active_texture %d" % u)
                e("disable texture_2d")
            self.active_unit = 1
        if "fog" in self.f:
            e("disable fog")
        e("clear_color 0 0 0 1")
        e("clear color")
        e("blend_func one one")
        e("blend_equation func_add")
        e("enable blend")
        e("enable stencil_test")
        e("stencil_op keep keep keep")
        for b in range(self.stencil):
            e("stencil_func equal %d %d" % (1 << b, 1 << b))
            e("begin quads window colors=ub")
            for x, y in ((0, 0), (self.w, 0), (self.w, self.h), (Fr(-1, 16), self.h)):
                e("  v %s %s 0 rgba %d %d 0 255" % ((num(x), num(y)) + self.readback_colour(b)))
            e("end")
        e("disable blend")
        self.st.update(depth_test=False, alpha_test=False, logic=False, cull=False, scissor=False,
                       color_mask=(1, 1, 1, 1), smooth=False, blend=False, stencil_test=True,
                       tex=[False, False], fog=False)
        if self.is565:
            self.dest565_clean = False

    def readback_colour(self, b):
        """Plane b's colour: red 2^b, or in 565 files 5- and 6-bit steps whose expansion
        adds up exactly (expand5 and expand6 are linear in the bits)."""
        if not self.is565:
            return (1 << b, 0)
        return (EXP5[1 << b], 0) if b < 5 else (0, EXP6[1 << (b - 5)])

    # ---- the file ------------------------------------------------------------------------
    def generate(self):
        r = self.r
        head = ["# Generated by tools/passgen/gen_random.py (differential testing).",
                "size %d %d" % (self.w, self.h), "color_buffer " + self.fmt]
        if self.depth:
            head.append("depth_buffer %d" % self.depth)
        if self.stencil:
            head.append("stencil_buffer %d" % self.stencil)
        if self.accum:
            head.append("accum_buffer 16")
        self.prologue_textures = []
        prologue = ["matrix_mode projection", "ortho 0 %d 0 %d -1 1" % (self.w, self.h),
                    "matrix_mode modelview"]
        if self.exact:
            prologue.append("shade_model flat")
            self.st["smooth"] = False
        passes = []
        for p in range(self.npasses):
            self.lines = []
            self.pass_classes = set()
            self.inexact_written = False
            pname = "p%d" % p
            if p == 0:
                # everything defined before anything is tested against it
                self.colour_cmd("clear_color")
                bufs = ["color"] + (["depth"] if self.depth else [])
                if self.stencil:
                    self.emit("stencil_mask 255")
                    self.emit("clear_stencil %d" % r.randrange(1 << self.stencil))
                    self.stencil_cleared = True
                    bufs.append("stencil")
                if self.accum:
                    bufs.append("accum")
                self.emit("clear " + " ".join(bufs))
            elif r.random() < 0.5:
                self.st_clear()
            for _ in range(r.randint(1, 4)):
                self.mutate_state()
                self.draw()
            if r.random() < 0.2:
                self.redraw_offset()
            if self.stencil and r.random() < 0.3:
                self.stencil_readback()
            if self.accum and r.random() < 0.3:
                self.emit("accum return 1")
                self.pass_classes.add("accum")
            self.carry |= self.pass_classes
            if "alpha_varying" in self.pass_classes:
                self.carry_ds.add("alpha_varying")
            cls = set(self.pass_classes) | self.carry | self.carry_ds
            if self.is565 and cls:
                cls.add("is565")
            tol, relative = tolerance_of(cls, self.w * self.h)
            body = ["pass " + pname, "note classes: " + (" ".join(sorted(cls)) or "exact")]
            body += ["tolerance " + t for t in tol]
            passes.append(body + self.lines)
            self.manifest[pname] = {"classes": sorted(cls), "relative": relative}
        return "\n".join(head + self.prologue_textures + prologue +
                         [l for p in passes for l in p]) + "\n"


def tolerance_of(cls, pixels=0):
    """The pass's tolerance lines and whether its budget is relative to the floor."""
    mx = {"softpipe": 0, "llvmpipe": 0}
    over = 2 + pixels // 256 if "lod" in cls else 0
    relative = False
    if cls & {"smooth", "perspective", "blend_twice", "accum"}:
        mx = {d: max(v, 1) for d, v in mx.items()}
    if "blend" in cls:
        mx["llvmpipe"] = max(mx["llvmpipe"], 1)
    if cls & {"smooth565", "blend565"} or ("is565" in cls and cls & {
            "texture", "fog", "accum", "perspective", "alpha_varying", "blend_twice"}):
        mx = {d: max(v, 9) for d, v in mx.items()}
    # softpipe's tile cache keeps twice-blended pixels in float (rule 9): 1 or 2 LSB
    # from fixel and llvmpipe, which the floor shows
    if cls & {"texture", "fog", "alpha_varying", "accum", "perspective", "blend_twice"}:
        mx = {d: max(v, 1) for d, v in mx.items()}
        relative = True
    out = []
    if mx["softpipe"] == mx["llvmpipe"]:
        if mx["softpipe"] or over:
            out.append(("max=%d" % mx["softpipe"]) + (" over=%d" % over if over else ""))
    else:
        for d in ("softpipe", "llvmpipe"):
            if mx[d] or over:
                out.append(("max=%d driver=%s" % (mx[d], d)) + (" over=%d" % over if over else ""))
    return out, relative


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", default="1")
    ap.add_argument("--passes", type=int, default=200)
    ap.add_argument("--out", required=True)
    ap.add_argument("--manifest")
    ap.add_argument("--features", help="comma list of " + ",".join(ALL_FEATURES))
    ap.add_argument("--bin", default="out", help="where fixel-ref is (feature detection)")
    ap.add_argument("--per-file", type=int, default=0, help="passes per file (default 4..10)")
    args = ap.parse_args()
    feats = set(args.features.split(",")) if args.features else supported_features(args.bin)
    os.makedirs(args.out, exist_ok=True)
    rnd = random.Random("gen-random-passes:" + str(args.seed))
    manifest = {"seed": args.seed, "features": sorted(feats), "files": {}}
    total, k = 0, 0
    while total < args.passes:
        n = args.per_file or rnd.randint(4, 10)
        n = min(n, args.passes - total)
        name = "rand_%s_%03d" % (args.seed, k)
        g = FileGen(random.Random("%s:%d" % (args.seed, k)), feats, name, n)
        text = g.generate()
        path = os.path.join(args.out, name + ".pass")
        with open(path, "w") as f:
            f.write(text)
        manifest["files"][path] = g.manifest
        total += n
        k += 1
    if args.manifest:
        with open(args.manifest, "w") as f:
            json.dump(manifest, f, indent=1)
    print("gen-random-passes: %d passes in %d files (features: %s) -> %s" % (total, k, ",".join(sorted(feats)), args.out))


if __name__ == "__main__":
    main()
