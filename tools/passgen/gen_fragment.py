#!/usr/bin/env python3
"""Writes the per-fragment-operation conformance corpus (issue 3) into tests/passes/:
stencil_*.pass, blend_*.pass, alpha_test.pass, logic_op*.pass, color_mask*.pass and
fragment_*.pass.

    tools/passgen/gen_fragment.py [--out tests/passes]

The files are generated because they are grids: one small cell per state combination
(8 x 8 stencil functions x operations, 15 x 14 blend factor pairs, ...).  Edit this
script and regenerate rather than editing the files.  Every file is deterministic (a
fixed-seed generator picks the colours).

Rules every file follows (docs/passes.md section 4):
- window-coordinate quads only, whose corners are integers except the right edge at
  x - 1/16, so no pixel centre lies on an edge (not even the split diagonal: a centre
  on it would need odd * (16 w - 1) = odd * 16 h);
- colours given as bytes (colors=ub), blend colours and references as k/255, so fixel's
  8-bit values and GL's floats agree exactly;
- stencil values are made visible by a read-back: for each plane b, a full-screen quad
  is added (blend one one) where stencil bit b is set (stencil_func equal 2^b 2^b).
  The image then shows R = value exactly, and G and B the low and high nibble
  bit-reversed (bit 0 -> G 128, bit 1 -> G 64, ..., bit 4 -> B 128, ...), so that small
  values are bright;
- on rgb565 every destination colour is a 565 value (OSMesa blends in RGBA8 and the
  image is quantized afterwards, fixel blends with what the 565 buffer holds) and
  every pixel is blended at most once.
"""
import argparse
import os
import random

import passlib
from passlib import num, unit

FUNCS = ["never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"]
SOPS = ["keep", "zero", "replace", "incr", "decr", "invert", "incr_wrap", "decr_wrap"]
DFACTORS = ["zero", "one", "src_color", "one_minus_src_color", "dst_color", "one_minus_dst_color",
            "src_alpha", "one_minus_src_alpha", "dst_alpha", "one_minus_dst_alpha",
            "constant_color", "one_minus_constant_color", "constant_alpha",
            "one_minus_constant_alpha"]
SFACTORS = DFACTORS + ["src_alpha_saturate"]
EQS = ["func_add", "func_subtract", "func_reverse_subtract", "min", "max"]
LOGIC_OPS = ["clear", "and", "and_reverse", "copy", "and_inverted", "noop", "xor", "or", "nor",
             "equiv", "invert", "or_reverse", "copy_inverted", "or_inverted", "nand", "set"]

# ---- geometry -------------------------------------------------------------------------
class Quad:
    """Pixels x0..x1-1, y0..y1-1 (GL window coordinates, y up) in one flat colour."""

    def __init__(self, x0, y0, x1, y1, rgba, z=0.0, cw=False):
        self.x0, self.y0, self.x1, self.y1 = x0, y0, x1, y1
        self.rgba, self.z, self.cw = rgba, z, cw

    def lines(self):
        # The right edge sits 1/16 left of x1 (still right of the last centre, x1 - 1/2):
        # no centre lies on any edge, the (v0, v2) diagonal included, and full-screen
        # quads need no clipping.
        xr = self.x1 - 0.0625
        vs = [(self.x0, self.y0), (xr, self.y0), (xr, self.y1), (self.x0, self.y1)]
        if self.cw:
            vs = [vs[0], vs[3], vs[2], vs[1]]
        c = " ".join(str(k) for k in self.rgba)
        return ["  v %s %s %s rgba %s" % (num(x), num(y), num(self.z), c) for x, y in vs]


class PassFile(passlib.PassFile):
    def __init__(self, name, about, w, h, color="rgba8888", depth=0, stencil=0):
        super().__init__(name, passlib.generated_header(__file__) + ["# " + l for l in about] +
                         passlib.buffer_lines(w, h, color, depth, stencil))
        self.w, self.h, self.stencil = w, h, stencil

    def pass_(self, name, notes, tolerance=None):
        """tolerance: a key of TOLERANCES (its lines and the note justifying them), or a
        (tolerance line, [note lines]) pair."""
        if isinstance(tolerance, str):
            tolerance = TOLERANCES[tolerance]
        lines, why = tolerance or ([], [])
        self.start_pass(name, list(notes) + list(why))
        for t in lines:
            self.lines.append("tolerance " + t)

    # ---- stencil read-back ----
    def stencil_readback_array(self):
        quads = []
        for b in range(self.stencil):
            nib = 128 >> (b % 4)   # bit-reversed nibbles: small values are bright
            quads.append(Quad(0, 0, self.w, self.h,
                              (1 << b, nib if b < 4 else 0, nib if b >= 4 else 0, 0)))
        self.array("bits", quads)

    def stencil_readback(self):
        self.add("# read-back: R = stencil value, G and B its low and high nibble bit-reversed",
                 "disable depth_test", "disable alpha_test", "disable scissor_test",
                 "color_mask 1 1 1 1", "clear_color 0 0 0 1", "clear color",
                 "enable stencil_test", "stencil_op keep keep keep",
                 "enable blend", "blend_equation func_add", "blend_func one one")
        for b in range(self.stencil):
            self.add("stencil_func equal %d %d" % (1 << b, 1 << b))
            self.draw("bits", b, 1)
        self.add("disable blend", "disable stencil_test")


def grid_origin(h, c, r, pitch_x, pitch_y, cell_h, ox=2, oy=2):
    """Lower-left corner of cell (c, r); row 0 at the top."""
    return ox + c * pitch_x, h - oy - r * pitch_y - cell_h


# ---- stencil --------------------------------------------------------------------------
def stencil_stripes(values, ncols, pitch_x, col_w, ox, y0, y1):
    """Vertical stripes: sub-column k of every cell column gets values[k] (k > 0)."""
    quads = []
    for k in range(1, len(values)):
        for c in range(ncols):
            x = ox + c * pitch_x + k * col_w
            quads.append(Quad(x, y0, x + col_w, y1, (0, 0, 0, 255)))
    return quads


def stencil_set_stripes(pf, name, values, ncols, write_mask):
    """Writes values[k] into the k-th stripe set (values[0] comes from the clear)."""
    pf.add("enable stencil_test", "stencil_op replace replace replace",
           "stencil_mask %d" % write_mask)
    for k in range(1, len(values)):
        pf.add("stencil_func always %d 255" % values[k])
        pf.draw(name, (k - 1) * ncols, ncols)


def gen_stencil_ops():
    """8 functions x 8 operations, one pass per outcome slot (sfail, dpfail, dppass)."""
    values = [0, 1, 2, 3, 255]
    ref, vmask = 130, 127
    col_w, row_h = 2, 2
    cell_w, cell_h = col_w * len(values), 2 * row_h
    px, py = cell_w + 2, cell_h + 2
    w, h = 2 + 8 * px, 2 + 8 * py
    pf = PassFile("stencil_ops", [
        "stencil_ops.pass: every stencil function x every stencil operation, once in each",
        "of the three slots (stencil fail, depth fail, depth pass), on 8 planes.",
        "Cell column = operation (keep zero replace incr decr invert incr_wrap decr_wrap),",
        "cell row = function (never less equal lequal greater notequal gequal always).",
        "Inside a cell, five 2-px stencil columns hold 0 1 2 3 255 before the draw, and the",
        "lower half fails the depth test (an occluder at z 0.25, the cells at z 0.5, LESS).",
        "ref 130 with value mask 127: the masked reference is 2, so column 2 is 'equal'",
        "while REPLACE writes 130, and 255 compares as 127."], w, h, depth=24, stencil=8)
    stripes = stencil_stripes(values, 8, px, col_w, 2, 2, h - 2)
    occl, cells = [], []
    for r in range(8):
        x, y = grid_origin(h, 0, r, px, py, cell_h)
        occl.append(Quad(2, y, w - 2, y + row_h, (0, 0, 0, 255), z=0.25))
        for c in range(8):
            x, y = grid_origin(h, c, r, px, py, cell_h)
            cells.append(Quad(x, y, x + cell_w, y + cell_h, (255, 255, 255, 255), z=0.5))
    pf.array("stripes", stripes)
    pf.array("occluders", occl)
    pf.array("cells", cells)
    pf.stencil_readback_array()
    slots = [("sfail", "the stencil-fail slot: OP keep keep"),
             ("dpfail", "the depth-fail slot: keep OP keep"),
             ("dppass", "the depth-pass slot: keep keep OP")]
    for si, (sname, what) in enumerate(slots):
        pf.pass_(sname, ["Stencil operations in %s; the image is the stencil buffer" % what,
                         "(read-back: R = value).  The gaps between cell rows show the initial columns."])
        pf.add("clear_stencil 0", "clear_depth 1", "stencil_mask 255", "clear stencil depth")
        stencil_set_stripes(pf, "stripes", values, 8, 255)
        pf.add("disable stencil_test", "enable depth_test", "depth_func always",
               "color_mask 0 0 0 0")
        pf.draw("occluders")
        pf.add("color_mask 1 1 1 1", "depth_func less", "enable stencil_test")
        for r, func in enumerate(FUNCS):
            pf.add("stencil_func %s %d %d" % (func, ref, vmask))
            for c, op in enumerate(SOPS):
                ops = ["keep"] * 3
                ops[si] = op
                pf.add("stencil_op " + " ".join(ops))
                pf.draw("cells", r * 8 + c, 1)
        pf.stencil_readback()
    return pf


def gen_stencil_funcs():
    """Functions against references (incl. clamped ones) and value masks."""
    values = [0, 1, 6, 128, 130, 255]
    refs = [(0, 255), (1, 255), (128, 255), (255, 255), (300, 255), (-5, 255), (6, 3),
            (130, 127), (5, 0)]
    col_w = 2
    cell_w, cell_h = col_w * len(values), 2
    px, py = cell_w + 2, cell_h + 2
    w, h = 2 + len(refs) * px, 2 + 8 * py
    pf = PassFile("stencil_funcs", [
        "stencil_funcs.pass: the eight stencil functions against references and value masks:",
        "ref/mask 0/255 1/255 128/255 255/255 300/255 (clamped to 255) -5/255 (clamped to 0)",
        "6/3 130/127 5/0 (cell columns), functions never..always (cell rows).  Six 2-px",
        "stencil columns per cell hold 0 1 6 128 130 255.  Ops: fail INVERT, pass INCR, with",
        "the depth test disabled (depth pass is taken)."], w, h, stencil=8)
    stripes = stencil_stripes(values, len(refs), px, col_w, 2, 2, h - 2)
    cells = []
    for r in range(8):
        for c in range(len(refs)):
            x, y = grid_origin(h, c, r, px, py, cell_h)
            cells.append(Quad(x, y, x + cell_w, y + cell_h, (255, 255, 255, 255)))
    pf.array("stripes", stripes)
    pf.array("cells", cells)
    pf.stencil_readback_array()
    pf.pass_("funcs", ["Pass or fail of each function per stencil column: a failing pixel is",
                       "inverted, a passing one incremented (read-back: R = value)."])
    pf.add("clear_stencil 0", "stencil_mask 255", "clear stencil")
    stencil_set_stripes(pf, "stripes", values, len(refs), 255)
    pf.add("stencil_op invert keep incr")
    for r, func in enumerate(FUNCS):
        for c, (ref, mask) in enumerate(refs):
            pf.add("stencil_func %s %d %d" % (func, ref, mask))
            pf.draw("cells", r * len(refs) + c, 1)
    pf.stencil_readback()
    return pf


def gen_stencil_masks():
    """Write masks x operations, and masked, scissored clears."""
    values = [0, 3, 130, 255]
    masks = [255, 0, 15, 240, 85, 170, 1, 128]
    col_w = 2
    cell_w, cell_h = col_w * len(values), 2
    px, py = cell_w + 2, cell_h + 2
    w, h = 3 + 8 * px, 2 + 8 * py
    pf = PassFile("stencil_masks", [
        "stencil_masks.pass: the stencil write mask on every operation, and glClear of the",
        "stencil buffer under the write mask and the scissor box, on 8 planes."],
        w, h, stencil=8)
    stripes = stencil_stripes(values, 8, px, col_w, 3, 2, h - 2)
    cells = []
    for r in range(8):
        for c in range(8):
            x, y = grid_origin(h, c, r, px, py, cell_h, ox=3)
            cells.append(Quad(x, y, x + cell_w, y + cell_h, (255, 255, 255, 255)))
    pf.array("stripes", stripes)
    pf.array("cells", cells)
    pf.stencil_readback_array()
    pf.pass_("write_masks", [
        "Cell column = operation, cell row = write mask 255 0 15 240 85 170 1 128; stencil",
        "columns 0 3 130 255, func always with ref 90 (REPLACE writes 90 under the mask)."])
    pf.add("clear_stencil 0", "stencil_mask 255", "clear stencil")
    stencil_set_stripes(pf, "stripes", values, 8, 255)
    for r, m in enumerate(masks):
        pf.add("stencil_mask %d" % m, "stencil_func always 90 255")
        for c, op in enumerate(SOPS):
            pf.add("stencil_op keep keep " + op)
            pf.draw("cells", r * 8 + c, 1)
    pf.add("stencil_mask 255")
    pf.stencil_readback()
    pf.pass_("clear", [
        "Overlapping stencil clears inside scissor boxes at odd x (partial bytes of the",
        "packed planes, boxes reaching the right edge of a row that is not a multiple of 8",
        "wide) under write masks; the back-face write mask does not apply to clears."])
    pf.add("disable scissor_test", "stencil_mask 255", "clear_stencil 255", "clear stencil",
           "enable scissor_test")
    boxes = [(3, 3, 13, 9, 0x0F, 0x30), (9, 5, 31, 7, 0xFF, 0x5A), (17, 0, w - 17, 6, 0xF0, 0x00),
             (1, 20, 7, 11, 0x3C, 0xC3), (30, 14, w - 30, 5, 0x81, 0x7E), (40, 1, 1, h - 2, 0xFF, 7),
             (51, 9, 9, 19, 0x55, 0xFF), (0, h - 3, w, 3, 0xFF, 200)]
    for x, y, bw, bh, m, v in boxes:
        pf.add("scissor %d %d %d %d" % (x, y, bw, bh), "stencil_mask %d" % m,
               "clear_stencil %d" % v, "clear stencil")
    # front mask 0x0F applies, the back mask 0 does not
    pf.add("scissor 60 2 11 8", "stencil_mask_separate front 15", "stencil_mask_separate back 0",
           "clear_stencil 0", "clear stencil")
    pf.add("scissor 66 12 9 8", "stencil_mask_separate front 0", "stencil_mask_separate back 255",
           "clear_stencil 0", "clear stencil")
    pf.add("stencil_mask 255", "disable scissor_test")
    pf.stencil_readback()
    return pf


def gen_stencil_planes(n):
    """The function x operation grid on an n-plane buffer, values within n bits."""
    mx = (1 << n) - 1
    ref = (mx + 1) // 2
    values = sorted(set([0, 1, ref, mx - 1, mx]))
    col_w = 2
    cell_w, cell_h = col_w * len(values), 2
    px, py = cell_w + 1, cell_h + 1
    w, h = 3 + 8 * px + 2, 2 + 8 * py + 1
    if w % 8 == 0:
        w += 1
    pf = PassFile("stencil_planes%d" % n, [
        "stencil_planes%d.pass: a %d-plane stencil buffer (1 bit per pixel per plane, packed)." % (n, n),
        "OSMesa always has 8 stencil bits, so every value and reference stays within %d bits" % n,
        "(value masks of 255 only meet values without higher bits) and the write mask is",
        "%d: then GL's 8-bit results agree with %d-bit" % (mx, n),
        "ones for INVERT, INCR_WRAP and DECR_WRAP.  INCR saturates at %d in fixel but not in" % mx,
        "an 8-bit buffer, so INCR cells skip the column holding %d (unit tests cover it)." % mx,
        "Cells are 2-px columns at odd x, 1 px apart, so bytes of the packed planes are shared.",
        "Each pass first clears with stencil_mask 255: OSMesa's bits above %d are otherwise" % n,
        "undefined (fixel cuts the mask to its planes)."],
        w, h, depth=24, stencil=n)
    stripes = stencil_stripes(values, 8, px, col_w, 3, 1, h - 1)
    cells = []
    for r in range(8):
        for c in range(8):
            x, y = grid_origin(h, c, r, px, py, cell_h, ox=3, oy=1)
            ncol = len(values) - 1 if (SOPS[c] == "incr" and n < 8) else len(values)
            cells.append(Quad(x, y, x + col_w * ncol, y + cell_h, (255, 255, 255, 255)))
    pf.array("stripes", stripes)
    pf.array("cells", cells)
    pf.stencil_readback_array()
    vtext = " ".join(str(v) for v in values)
    for pname, slot, vmask in (("sfail", 0, 255), ("dppass", 2, mx)):
        pf.pass_(pname, [
            "Cell column = operation in the %s slot, cell row = function, ref %d," % (pname, ref),
            "value mask %d, stencil columns %s, depth test off (read-back: R = value)." % (vmask, vtext)])
        pf.add("clear_stencil 0", "stencil_mask 255", "clear stencil")
        stencil_set_stripes(pf, "stripes", values, 8, mx)
        for r, func in enumerate(FUNCS):
            pf.add("stencil_func %s %d %d" % (func, ref, vmask))
            for c, op in enumerate(SOPS):
                ops = ["keep"] * 3
                ops[slot] = op
                pf.add("stencil_op " + " ".join(ops))
                pf.draw("cells", r * 8 + c, 1)
        pf.stencil_readback()
    if n >= 2:
        wm = [mx, mx & 0x55, mx & 0xAA, 1, 1 << (n - 1), 0, mx & 0x0F, mx & 0x3C]
        vm = [mx, 1, mx & 0xAA, mx >> 1, 1 << (n - 1), 0, mx & 0x0F, mx & 0x3C]
        pf.pass_("masks", [
            "Write masks (cell rows: %s) on every operation (cell columns)" % " ".join(map(str, wm)),
            "in the depth-pass slot (INVERT on stencil fail), func equal with ref %d and value" % ref,
            "masks %s per row." % " ".join(map(str, vm))])
        pf.add("clear_stencil 0", "stencil_mask 255", "clear stencil")
        stencil_set_stripes(pf, "stripes", values, 8, mx)
        for r in range(8):
            pf.add("stencil_mask %d" % wm[r], "stencil_func equal %d %d" % (ref, vm[r]))
            for c, op in enumerate(SOPS):
                pf.add("stencil_op invert keep " + op)
                pf.draw("cells", r * 8 + c, 1)
        pf.add("stencil_mask %d" % mx)
        pf.stencil_readback()
    pf.pass_("clear", [
        "Stencil clears of %d planes inside scissor boxes at odd x and up to the row end" % n,
        "(width %d is not a multiple of 8), under write masks within %d bits." % (w, n)])
    pf.add("disable scissor_test", "stencil_mask 255", "clear_stencil %d" % ref,
           "clear stencil", "enable scissor_test")
    rnd = random.Random(100 + n)
    for k in range(10):
        x = rnd.randrange(0, w - 2)
        y = rnd.randrange(0, h - 2)
        bw = rnd.randrange(1, w - x + 1) if k % 3 else w - x
        bh = rnd.randrange(1, h - y + 1)
        m = rnd.randrange(1, mx + 1) if k % 4 else mx
        pf.add("scissor %d %d %d %d" % (x, y, bw, bh), "stencil_mask %d" % m,
               "clear_stencil %d" % rnd.randrange(0, mx + 1), "clear stencil")
    pf.add("stencil_mask %d" % mx, "disable scissor_test")
    pf.stencil_readback()
    return pf


def gen_stencil_two_sided():
    w, h = 64, 48
    pf = PassFile("stencil_two_sided", [
        "stencil_two_sided.pass: separate front and back stencil state (GL 2.0), chosen per",
        "triangle by its facing.  Culling is off and every draw holds counter-clockwise",
        "(front) and clockwise (back) quads together, overlapping, as shadow volumes do."],
        w, h, depth=24, stencil=8)
    rnd = random.Random(7)
    vol = []
    for k in range(14):
        x0, y0 = rnd.randrange(0, w - 8), rnd.randrange(0, h - 8)
        x1, y1 = rnd.randrange(x0 + 4, w + 1), rnd.randrange(y0 + 4, h + 1)
        vol.append(Quad(x0, y0, x1, y1, (255, 255, 255, 255), z=0.5, cw=bool(k % 2)))
    pf.array("volumes", vol)
    # stencil columns 0 1 2 3 4 255 (8 px each), a front band on top and a back band below
    values = [0, 1, 2, 3, 4, 255]
    stripes = [Quad(4 + 9 * k, 2, 4 + 9 * k + 8, h - 2, (0, 0, 0, 255)) for k in range(1, 6)]
    pf.array("stripes", stripes)
    bands = [Quad(2, h // 2 + 1, w - 2, h - 4, (255, 255, 255, 255)),
             Quad(2, 4, w - 2, h // 2 - 1, (255, 255, 255, 255), cw=True)]
    pf.array("bands", bands)
    pf.array("occluder", [Quad(20, 0, 44, h, (0, 0, 0, 255), z=0.25)])
    pf.stencil_readback_array()

    def setup(clear=64):
        pf.add("disable cull_face", "front_face ccw", "stencil_mask 255", "clear_stencil %d" % clear,
               "clear_depth 1", "clear stencil depth", "enable stencil_test")

    def columns():
        pf.add("stencil_op replace replace replace")
        for k in range(1, 6):
            pf.add("stencil_func always %d 255" % values[k])
            pf.draw("stripes", k - 1, 1)

    pf.pass_("ops", ["14 overlapping quads in one draw, odd ones clockwise: front faces INCR_WRAP,",
                     "back faces DECR_WRAP on depth pass (from 64): the value is 64 + fronts - backs."])
    setup()
    pf.add("stencil_func always 0 255", "stencil_op_separate front keep keep incr_wrap",
           "stencil_op_separate back keep keep decr_wrap")
    pf.draw("volumes")
    pf.stencil_readback()

    pf.pass_("front_face_cw", ["The same draw with front_face cw: the clockwise quads are now the",
                               "front faces and increment, the others decrement."])
    setup()
    pf.add("front_face cw", "stencil_func always 0 255",
           "stencil_op_separate front keep keep incr_wrap",
           "stencil_op_separate back keep keep decr_wrap")
    pf.draw("volumes")
    pf.add("front_face ccw")
    pf.stencil_readback()

    pf.pass_("culled", ["The same draw with back faces culled: only the front faces count."])
    setup()
    pf.add("enable cull_face", "cull_face back", "stencil_func always 0 255",
           "stencil_op_separate front keep keep incr_wrap",
           "stencil_op_separate back keep keep decr_wrap")
    pf.draw("volumes")
    pf.add("disable cull_face")
    pf.stencil_readback()

    pf.pass_("zfail", ["Depth-fail volumes (Carmack's reverse): an occluder band at z 0.25 in the",
                       "middle, volumes at z 0.5; back faces INCR_WRAP and front faces DECR_WRAP",
                       "on depth fail, KEEP on depth pass (from 64)."])
    setup()
    pf.add("disable stencil_test", "enable depth_test", "depth_func less", "color_mask 0 0 0 0")
    pf.draw("occluder")
    pf.add("color_mask 1 1 1 1", "depth_mask 0", "enable stencil_test", "stencil_func always 0 255",
           "stencil_op_separate front keep decr_wrap keep",
           "stencil_op_separate back keep incr_wrap keep")
    pf.draw("volumes")
    pf.add("depth_mask 1", "disable depth_test")
    pf.stencil_readback()

    pf.pass_("funcs", ["Separate functions: stencil columns 0 1 2 3 4 255; the front band (top)",
                       "tests less 2, the back band (bottom) gequal 3 with value mask 7; INVERT",
                       "on fail, INCR on pass."])
    setup(0)
    columns()
    pf.add("stencil_func_separate front less 2 255", "stencil_func_separate back gequal 3 7",
           "stencil_op invert keep incr")
    pf.draw("bands")
    pf.stencil_readback()

    pf.pass_("masks", ["Separate write masks: front 15, back 240, INVERT on pass, over the same",
                       "stencil columns."])
    setup(0)
    columns()
    pf.add("stencil_func always 0 255", "stencil_op keep keep invert",
           "stencil_mask_separate front 15", "stencil_mask_separate back 240")
    pf.draw("bands")
    pf.add("stencil_mask 255")
    pf.stencil_readback()

    pf.pass_("one_sided", ["After separate state, the one-sided calls set both faces again:",
                           "stencil_func notequal 3 255, stencil_op decr keep replace (ref 3)."])
    setup(0)
    columns()
    pf.add("stencil_func_separate back never 0 255", "stencil_op_separate back zero zero zero",
           "stencil_mask_separate back 0", "stencil_func notequal 3 255", "stencil_op decr keep replace",
           "stencil_mask 255")
    pf.draw("bands")
    pf.stencil_readback()

    pf.pass_("strip_fold", ["Facing per triangle inside strips and fans that fold over themselves",
                            "(GL decides it from each triangle's window-space area, with a strip's",
                            "odd triangles reversed): front INCR_WRAP, back DECR_WRAP, from 64."])
    setup()
    pf.add("stencil_func always 0 255", "stencil_op_separate front keep keep incr_wrap",
           "stencil_op_separate back keep keep decr_wrap")
    strip = [(4, 6), (6.0625, 40), (30.125, 8), (28.1875, 42), (58.25, 5.0625), (56, 38.3125),
             (20.0625, 14), (24, 30.0625), (44.125, 20.1875), (10.3125, 44.0625)]
    fan = [(32.0625, 24.125), (2.1875, 2), (61.0625, 3.125), (50.125, 45.0625), (40.3125, 10.1875),
           (12.0625, 46.125), (3.0625, 20.3125), (40.25, 30.0625)]
    for mode, vs in (("triangle_strip", strip), ("triangle_fan", fan)):
        pf.add("begin %s window colors=ub" % mode)
        pf.add(*["  v %s %s 0.5 rgba 255 255 255 255" % (num(x), num(y)) for x, y in vs])
        pf.add("end")
    pf.stencil_readback()
    return pf


def gen_fragment_misc():
    w, h = 48, 32
    pf = PassFile("fragment_misc", [
        "fragment_misc.pass: fragment operations on rgb565 without depth or stencil buffers:",
        "the stencil and depth tests then always pass and change nothing (GL 1.5 4.1.5, 4.1.6),",
        "the alpha test still sees the fragment's alpha, and the scissor box clips blending."],
        w, h, color="rgb565")
    rnd = random.Random(12)
    bg = [Quad(4 * i, 0, 4 * i + 4, h, dst_color("rgb565", rand_color(rnd))) for i in range(12)]
    pf.array("bg", bg)
    fg = []
    for j in range(4):
        for i in range(6):
            fg.append(Quad(8 * i + 1, 8 * j + 1, 8 * i + 7, 8 * j + 7,
                           rand_color(rnd)[:3] + (32 * (i + 1) + 8 * j - 1,)))
    pf.array("fg", fg)

    def scene():
        pf.add("disable blend", "clear_color 0 0 0 1", "clear color")
        pf.draw("bg")

    pf.pass_("no_stencil_buffer", ["stencil_test enabled with func never and REPLACE ops but no",
                                   "stencil buffer: every quad is drawn."])
    scene()
    pf.add("enable stencil_test", "stencil_func never 1 255", "stencil_op replace replace replace")
    pf.draw("fg")
    pf.add("disable stencil_test")
    pf.pass_("no_depth_buffer", ["depth_test enabled with func never but no depth buffer: every quad",
                                 "is drawn."])
    scene()
    pf.add("enable depth_test", "depth_func never")
    pf.draw("fg")
    pf.add("disable depth_test", "depth_func less")
    pf.pass_("alpha_test", ["The alpha test on a format without alpha: greater 127/255 keeps the",
                            "quads of the four right columns (alpha 128 and more).  Blended",
                            "src_alpha one_minus_src_alpha."])
    scene()
    pf.add("enable alpha_test", "alpha_func greater " + unit(127), "enable blend",
           "blend_func src_alpha one_minus_src_alpha")
    pf.draw("fg")
    pf.add("disable blend", "disable alpha_test")
    pf.pass_("scissored_blend", ["Additive blending (one one) inside a scissor box at odd edges."])
    scene()
    pf.add("enable scissor_test", "scissor 5 3 29 21", "enable blend", "blend_func one one")
    pf.draw("fg")
    pf.add("disable blend", "disable scissor_test")
    return pf


def gen_fragment_random():
    """Every fragment operation at once, with random state per pass (a fuzz with a fixed
    seed): state combinations the one-feature grids do not reach, and whatever fast path
    fixel picks for them."""
    w, h, npass = 64, 48, 24
    pf = PassFile("fragment_random", [
        "fragment_random.pass: %d passes, each one draw of disjoint quads (random windings," % npass,
        "depths k/8 and byte colours) under random state for every fragment operation at once:",
        "alpha test, two-sided stencil (functions, references, value and write masks, ops),",
        "depth test and depth mask, separate blend factors and equations with a blend colour,",
        "logic op, colour mask.  Buffer contents carry from pass to pass; the last pass shows",
        "the stencil buffer.  Quads never overlap within a pass (softpipe rounds blended",
        "colours to 8 bits at the end of a pass, see blend_seed_table.pass)."],
        w, h, depth=24, stencil=8)
    rnd = random.Random(2024)

    def partition():
        xs = [0] + sorted(rnd.sample(range(6, w - 6), 3)) + [w]
        ys = [0] + sorted(rnd.sample(range(6, h - 6), 2)) + [h]
        qs = []
        for j in range(3):
            for i in range(4):
                if rnd.random() < 0.25:
                    continue
                x0, x1 = xs[i] + rnd.randrange(0, 3), xs[i + 1] - rnd.randrange(0, 3)
                y0, y1 = ys[j] + rnd.randrange(0, 3), ys[j + 1] - rnd.randrange(0, 3)
                qs.append(Quad(x0, y0, x1, y1, rand_color(rnd), z=rnd.randrange(1, 8) / 8.0,
                               cw=rnd.random() < 0.5))
        return qs

    layers = [partition() for _ in range(npass)]
    for k, qs in enumerate(layers):
        pf.array("layer%d" % k, qs)
    pf.stencil_readback_array()

    def maybe(cap, p):
        on = rnd.random() < p
        pf.add(("enable " if on else "disable ") + cap)
        return on

    for k in range(npass):
        pf.pass_("state%02d" % k, ["Random fragment state, draw %d of %d." % (k + 1, npass)],
                 "random")
        if k == 0:
            pf.add("clear_color %s %s %s %s" % tuple(unit(v) for v in rand_color(rnd)),
                   "clear_depth 0.75", "clear_stencil %d" % rnd.randrange(256), "stencil_mask 255",
                   "clear color depth stencil", "disable cull_face")
        if maybe("alpha_test", 0.4):
            pf.add("alpha_func %s %s" % (rnd.choice(FUNCS), unit(rnd.randrange(256))))
        if maybe("stencil_test", 0.6):
            for face in ("front", "back"):
                pf.add("stencil_func_separate %s %s %d %d" % (
                    face, rnd.choice(FUNCS), rnd.randrange(256), rnd.choice([255, rnd.randrange(256)])),
                    "stencil_op_separate %s %s" % (face, " ".join(rnd.choice(SOPS) for _ in range(3))),
                    "stencil_mask_separate %s %d" % (face, rnd.choice([255, rnd.randrange(256)])))
        if maybe("depth_test", 0.5):
            pf.add("depth_func " + rnd.choice(FUNCS), "depth_mask %d" % (rnd.random() < 0.6))
        if maybe("blend", 0.6):
            pf.add("blend_func_separate %s %s %s %s" % (rnd.choice(SFACTORS), rnd.choice(DFACTORS),
                                                        rnd.choice(SFACTORS), rnd.choice(DFACTORS)),
                   "blend_equation_separate %s %s" % (rnd.choice(EQS), rnd.choice(EQS)),
                   blend_color_cmd(rand_color(rnd)))
        if maybe("color_logic_op", 0.2):
            pf.add("logic_op " + rnd.choice(LOGIC_OPS))
        if rnd.random() < 0.3:
            pf.add("color_mask " + mask_words(rnd.randrange(16)))
        else:
            pf.add("color_mask 1 1 1 1")
        pf.draw("layer%d" % k)
        pf.add("depth_mask 1")
    pf.pass_("stencil", ["The stencil buffer after the %d draws (read-back: R = value)." % npass])
    pf.stencil_readback()
    return pf


# ---- blending -------------------------------------------------------------------------
def to565(rgba):
    r, g, b, _ = rgba
    r5, g6, b5 = (r * 31 + 127) // 255, (g * 63 + 127) // 255, (b * 31 + 127) // 255
    return ((r5 << 3) | (r5 >> 2), (g6 << 2) | (g6 >> 4), (b5 << 3) | (b5 >> 2), 255)


def has_alpha(fmt):
    return fmt == "rgba8888"


def is565(fmt):
    return fmt in ("rgb565", "rgb565be")


def dst_color(fmt, c):
    """A destination colour fmt stores exactly, with alpha 1 where fmt has none (fixel
    reads alpha 1 there, OSMesa's RGBA8 buffer holds what was drawn)."""
    if is565(fmt):
        return to565(c)
    return c if has_alpha(fmt) else c[:3] + (255,)


FORMAT_SUFFIX = {"rgba8888": "", "rgb565": "_565", "rgb565be": "_565be", "xrgb8888": "_xrgb8888"}


def rand_color(rnd, alpha=True):
    def ch():
        u = rnd.random()
        if u < 0.08:
            return 0
        if u < 0.16:
            return 255
        return rnd.randrange(1, 255)
    return (ch(), ch(), ch(), ch() if alpha else 255)


class BlendGrid:
    """cols x rows cells of 4 x 2 px: 4 destination stripes (1 px columns, full height,
    so the gap rows show the destination), 2 source rows per cell (its own colours), 1 px
    gaps."""

    def __init__(self, pf, cols, rows, rnd, fmt):
        self.pf, self.cols, self.rows = pf, cols, rows
        h = pf.h
        dst, src = [], []
        for x in range(1, pf.w):
            if x % 5 == 0:
                continue   # the gap columns stay black, so the cells stand apart
            dst.append(Quad(x, 0, x + 1, h, dst_color(fmt, rand_color(rnd))))
        for r in range(rows):
            for c in range(cols):
                x, y = grid_origin(h, c, r, 5, 3, 2, ox=1, oy=1)
                src.append(Quad(x, y + 1, x + 4, y + 2, rand_color(rnd)))
                src.append(Quad(x, y, x + 4, y + 1, rand_color(rnd)))
        pf.array("dst", dst)
        pf.array("src", src)

    @staticmethod
    def size(cols, rows):
        return 1 + 5 * cols, 1 + 3 * rows

    def background(self):
        self.pf.add("disable blend", "disable color_logic_op", "color_mask 1 1 1 1",
                    "clear_color 0 0 0 1", "clear color")
        self.pf.draw("dst")

    def cell(self, c, r):
        self.pf.draw("src", 2 * (r * self.cols + c), 2)


BLEND_COLORS = [(51, 102, 204, 153), (200, 17, 85, 255), (128, 255, 0, 34), (0, 153, 51, 221),
                (255, 68, 119, 102)]


def blend_color_cmd(k):
    return "blend_color " + " ".join(unit(v) for v in k)


def gen_blend_factors(fmt, eqs=EQS):
    w, h = BlendGrid.size(15, 14)
    name = "blend_factors" + FORMAT_SUFFIX[fmt]
    about = [
        "%s.pass: every source x destination factor pair (15 x 14: src_alpha_saturate is" % name,
        "source only) under %s, on %s.  Cell column = source factor" % (
            "each blend equation" if len(eqs) > 1 else "the equation " + eqs[0], fmt),
        "(zero one src_color ... one_minus_constant_alpha src_alpha_saturate), cell row =",
        "destination factor (zero ... one_minus_constant_alpha).  Each 4 x 2 cell blends two",
        "source colours of its own over four 1-px destination stripes; the gaps show the",
        "destination.  Flat colours in bytes and a blend colour of k/255: identical to softpipe."]
    if not has_alpha(fmt):
        about += ["The destination colours are %s values with alpha 1: fixel reads alpha 1" % fmt,
                  "from a format without alpha, OSMesa's RGBA8 buffer holds what was drawn."]
    if is565(fmt):
        about += ["Each pixel is blended once (OSMesa blends in RGBA8, the image is quantized)."]
    pf = PassFile(name, about, w, h, color=fmt)
    grid = BlendGrid(pf, 15, 14, random.Random(sorted(FORMAT_SUFFIX).index(fmt) + 1), fmt)
    for e, eq in enumerate(eqs):
        notes = ["Blend equation %s with the blend colour %s." % (
            eq, " ".join(str(v) for v in BLEND_COLORS[e]))]
        if eq in ("min", "max"):
            notes.append("MIN and MAX ignore the factors (GL 1.5 4.1.7): each cell is the per-channel")
            notes.append("%s of its source and destination." % eq)
        pf.pass_(eq, notes, None if eq in ("min", "max") else blend_tol(fmt))
        grid.background()
        pf.add("enable blend", "blend_equation " + eq, blend_color_cmd(BLEND_COLORS[e]))
        for r, d in enumerate(DFACTORS):
            for c, s in enumerate(SFACTORS):
                pf.add("blend_func %s %s" % (s, d))
                grid.cell(c, r)
        pf.add("disable blend")
    return pf


def gen_blend_separate():
    w, h = BlendGrid.size(15, 14)
    pf = PassFile("blend_separate", [
        "blend_separate.pass: separate RGB and alpha blend factors and equations (GL 1.4",
        "glBlendFuncSeparate, GL 2.0 glBlendEquationSeparate) on rgba8888, where the",
        "destination alpha is stored and the image's alpha channel shows the alpha result.",
        "Same 4 x 2 cells as blend_factors.pass."], w, h)
    grid = BlendGrid(pf, 15, 14, random.Random(3), "rgba8888")
    pf.pass_("factors", [
        "Every alpha factor pair (cell column = source alpha factor, row = destination alpha",
        "factor) with RGB factors of another pair (source shifted by 5, destination by 3)."],
        "blend")
    grid.background()
    pf.add("enable blend", "blend_equation func_add", blend_color_cmd((34, 187, 102, 170)))
    for r, d in enumerate(DFACTORS):
        for c, s in enumerate(SFACTORS):
            srgb, drgb = SFACTORS[(c + 5) % 15], DFACTORS[(r + 3) % 14]
            pf.add("blend_func_separate %s %s %s %s" % (srgb, drgb, s, d))
            grid.cell(c, r)
    pf.add("disable blend")
    combos = [("src_alpha", "one_minus_src_alpha", "one", "one"),
              ("one", "one", "dst_alpha", "zero"),
              ("dst_color", "src_color", "one_minus_dst_alpha", "src_alpha"),
              ("constant_color", "one_minus_src_color", "zero", "constant_alpha"),
              ("src_alpha_saturate", "one_minus_constant_color", "one_minus_src_alpha", "one"),
              ("one_minus_dst_color", "dst_alpha", "src_alpha_saturate", "one_minus_dst_alpha"),
              ("src_color", "zero", "constant_alpha", "one_minus_constant_alpha"),
              ("one", "one_minus_dst_alpha", "src_color", "dst_color")]
    pf.pass_("equations", [
        "Every (RGB equation, alpha equation) pair, 25 cells in a run, under eight separate",
        "factor sets (one run each, the last one cut at 210 cells)."], "blend")
    grid.background()
    pf.add("enable blend", blend_color_cmd((119, 51, 238, 85)))
    for i in range(15 * 14):
        erg, ea = EQS[i % 5], EQS[(i // 5) % 5]
        f = combos[(i // 25) % len(combos)]
        pf.add("blend_equation_separate %s %s" % (erg, ea), "blend_func_separate " + " ".join(f))
        grid.cell(i % 15, i // 15)
    pf.add("blend_equation func_add", "disable blend")
    pf.pass_("one_call_after_separate", [
        "blend_func and blend_equation after separate state set RGB and alpha alike",
        "(cells alternate: separate state, then the one-call form over it)."], "blend")
    grid.background()
    pf.add("enable blend", blend_color_cmd((68, 136, 204, 17)))
    for i in range(15 * 14):
        f = combos[i % len(combos)]
        pf.add("blend_equation_separate %s %s" % (EQS[i % 5], EQS[(i + 2) % 5]),
               "blend_func_separate " + " ".join(f))
        if i % 2:
            pf.add("blend_equation " + EQS[(i // 2) % 3],
                   "blend_func %s %s" % (SFACTORS[i % 15], DFACTORS[i % 14]))
        grid.cell(i % 15, i // 15)
    pf.add("disable blend")
    return pf


def gen_blend_seed_table(name="blend_seed_table", w=96, h=64):
    """96x64 for the corpus, 320x240 (blend_seed_table_320) for the gallery."""
    pf = PassFile(name, [
        "%s.pass: the seed's blending table (transparency, halos and explosions," % name,
        "shadows and marks, light maps, fog maps) on rgba8888: each entry as one layer of",
        "disjoint quads over flat tiles, then a frame built from all of them, pass by pass.",
        "softpipe keeps a tile's colours in float between draws (its tile cache) and rounds",
        "them to 8 bits only when the tiles are written back, as at the end of each pass: a",
        "pixel blended twice within one pass is not rounded in between as in fixel, llvmpipe",
        "and GL's fixed-point framebuffer (1 at alpha 102 added twice by src_alpha one gives",
        "1 on softpipe, 0 on llvmpipe).  So layers that overlap go into passes of their own,",
        "and only transparency_layered overlaps within a pass."], w, h)
    rnd = random.Random(11)
    # a background of 8 x 4 flat tiles (12 x 16 px at 96x64)
    tiles = []
    tw, th = w // 8, h // 4
    for j in range(4):
        for i in range(8):
            tiles.append(Quad(tw * i, th * j, tw * i + tw, th * j + th, rand_color(rnd)))
    pf.array("tiles", tiles)

    def pieces(alpha_pick, seed):
        """Disjoint quads: a 4 x 3 partition at random cuts, each part shrunk by 0..3 px."""
        r = random.Random(seed)
        xs = [0] + sorted(r.sample(range(10, w - 10), 3)) + [w]
        ys = [0] + sorted(r.sample(range(10, h - 10), 2)) + [h]
        qs = []
        for j in range(3):
            for i in range(4):
                x0, x1 = xs[i] + r.randrange(0, 4), xs[i + 1] - r.randrange(0, 4)
                y0, y1 = ys[j] + r.randrange(0, 4), ys[j + 1] - r.randrange(0, 4)
                c = rand_color(r)
                qs.append(Quad(x0, y0, x1, y1, c[:3] + (alpha_pick(r),)))
        return qs

    def layers(alpha_pick, seed, n=6):
        r = random.Random(seed)
        qs = []
        for k in range(n):
            x0, y0 = r.randrange(0, w - 24), r.randrange(0, h - 16)
            x1, y1 = r.randrange(x0 + 12, min(w, x0 + 60) + 1), r.randrange(y0 + 8, min(h, y0 + 40) + 1)
            c = rand_color(r)
            qs.append(Quad(x0, y0, x1, y1, c[:3] + (alpha_pick(r),)))
        return qs

    table = [("transparency", "src_alpha", "one_minus_src_alpha", "alpha 51..230",
              lambda r: r.randrange(51, 231)),
             ("halos", "one", "one", "additive, saturating on bright tiles",
              lambda r: r.randrange(0, 256)),
             ("shadows", "zero", "one_minus_src_alpha", "darkening, alpha 40..200",
              lambda r: r.randrange(40, 201)),
             ("light_maps", "zero", "src_alpha", "the destination scaled by the map's alpha",
              lambda r: r.randrange(60, 256)),
             ("fog_maps", "one_minus_src_alpha", "one_minus_src_alpha", "(1 - alpha) on both sides",
              lambda r: r.randrange(0, 200))]
    for i, (name, s, d, what, pick) in enumerate(table):
        pf.array(name, pieces(pick, 20 + i))
        pf.array(name + "_layers", layers(pick, 40 + i))
    # GL's documented rounding example (docs/architecture.md): dst 200, src 100, alpha 77 -> 170
    pf.array("spec_example", [Quad(2, 2, 8, 8, (200, 200, 200, 255)),
                              Quad(2, 2, 8, 8, (100, 100, 100, 77))])

    def scene():
        pf.add("disable blend", "clear_color 0 0 0 1", "clear color")
        pf.draw("tiles")
        pf.add("enable blend")

    for name, s, d, what, _ in table:
        notes = ["%s: blend_func %s %s, %s; every pixel blended once." % (name, s, d, what)]
        if name == "transparency":
            notes += ["The square at the lower left is docs/architecture.md's example: dst 200, src 100,",
                      "alpha 77 gives 170."]
        # llvmpipe is exact where one side is ZERO or both are ONE (one product to round)
        two_products = s not in ("zero", "one")
        pf.pass_(name, notes, "blend" if two_products else None)
        scene()
        pf.add("blend_func %s %s" % (s, d))
        pf.draw(name)
        pf.add("disable blend")
        if name == "transparency":
            pf.draw("spec_example", 0, 1)
            pf.add("enable blend")
            pf.draw("spec_example", 1, 1)
            pf.add("disable blend")
    pf.pass_("transparency_layered", [
        "Six overlapping translucent quads drawn back to front (src_alpha one_minus_src_alpha)."],
        "layered")
    scene()
    pf.add("blend_func src_alpha one_minus_src_alpha")
    pf.draw("transparency_layers")
    pf.add("disable blend")
    order = ("light_maps", "shadows", "transparency", "halos", "fog_maps")
    rounded = []   # layers so far that llvmpipe rounds differently (two products)
    for k, name in enumerate(order):
        _, s, d, _, _ = [t for t in table if t[0] == name][0]
        if s not in ("zero", "one"):
            rounded.append(name)
        notes = ["A multi-pass frame, pass %d of %d: the %s layer over the previous passes'" % (
            k + 1, len(order), name), "image (blend_func %s %s)." % (s, d)]
        tol = None
        if rounded:
            tol = (["max=%d driver=llvmpipe" % len(rounded)], [
                "llvmpipe: max %d LSB, one per layer so far that blends two rounded products" % len(rounded),
                "(%s): its 1-LSB differences carry over; the floor is the same." % " ".join(rounded)])
        pf.pass_("frame_%d_%s" % (k + 1, name), notes, tol)
        if k == 0:
            scene()
        else:
            pf.add("enable blend")
        pf.add("blend_func %s %s" % (s, d))
        pf.draw(name)
        pf.add("disable blend")
    return pf


# ---- alpha test -----------------------------------------------------------------------
def gen_alpha_test():
    refs = [0, 1, 127, 128, 254, 255]
    sub = [(-1, (255, 64, 0)), (0, (0, 255, 64)), (1, (64, 128, 255))]
    cell_w, cell_h = 6, 2
    px, py = cell_w + 2, cell_h + 2
    w, h = 2 + len(refs) * px, 2 + 8 * py
    pf = PassFile("alpha_test", [
        "alpha_test.pass: the eight alpha functions at the reference boundaries.  Cell column =",
        "reference 0 1 127 128 254 255 (as k/255), cell row = function never..always.  Each",
        "cell has three 2-px columns with alpha ref-1 (orange), ref (green) and ref+1 (blue);",
        "columns outside 0..255 stay empty.  Passing fragments are written with their alpha."],
        w, h, stencil=8)
    cells = []
    for r in range(8):
        for c, k in enumerate(refs):
            x, y = grid_origin(h, c, r, px, py, cell_h)
            for j, (d, rgb) in enumerate(sub):
                a = k + d
                if 0 <= a <= 255:
                    cells.append(Quad(x + 2 * j, y, x + 2 * j + 2, y + cell_h, rgb + (a,)))
    counts = []
    for k in refs:
        counts.append(sum(1 for d, _ in sub if 0 <= k + d <= 255))
    pf.array("cells", cells)
    pf.stencil_readback_array()

    def draw_cells():
        first = 0
        for r, func in enumerate(FUNCS):
            for c, k in enumerate(refs):
                pf.add("alpha_func %s %s" % (func, unit(k)))
                pf.draw("cells", first, counts[c])
                first += counts[c]

    pf.pass_("funcs", ["Alpha ref-1, ref and ref+1 against each function and reference."])
    pf.add("clear_color 0 0 0.2 1", "clear color", "enable alpha_test")
    draw_cells()
    pf.add("disable alpha_test")
    pf.pass_("ref_clamped", ["References -0.5 and 1.5 are clamped to 0 and 1 (GL 1.5 4.1.4): the",
                             "cells of reference 0 and 255 drawn with those references instead.",
                             "softpipe compares against the unclamped reference (llvmpipe clamps),",
                             "which changes the 32 pixels of lequal/greater/gequal at -0.5 and",
                             "less/lequal/notequal at 1.5 (edges of the four-pixel sub-columns)."],
             (("over=32 driver=softpipe",), ()))
    pf.add("clear_color 0 0 0.2 1", "clear color", "enable alpha_test")
    first = 0
    for r, func in enumerate(FUNCS):
        for c, k in enumerate(refs):
            if k in (0, 255):
                pf.add("alpha_func %s %s" % (func, "-0.5" if k == 0 else "1.5"))
                pf.draw("cells", first, counts[c])
            first += counts[c]
    pf.add("disable alpha_test")
    pf.pass_("before_stencil", [
        "The alpha test comes before the stencil test: fragments it rejects run no stencil",
        "operation at all (not even stencil-fail).  Stencil ops are REPLACE in all three slots",
        "(ref 1 + cell column + 8 * row); the image is the stencil read-back."])
    pf.add("clear_stencil 0", "stencil_mask 255", "clear stencil", "enable alpha_test",
           "enable stencil_test", "stencil_op replace replace replace")
    first = 0
    for r, func in enumerate(FUNCS):
        for c, k in enumerate(refs):
            pf.add("alpha_func %s %s" % (func, unit(k)),
                   "stencil_func %s %d 255" % ("always" if (r + c) % 2 else "never", 1 + c + 8 * r))
            pf.draw("cells", first, counts[c])
            first += counts[c]
    pf.add("disable alpha_test")
    pf.stencil_readback()
    pf.pass_("with_blend", ["Alpha test and blending together (billboards): gequal 128/255 keeps",
                            "the upper half, blended src_alpha / one_minus_src_alpha."],
             "blend")
    pf.add("clear_color 0.2 0.4 0.6 1", "clear color", "enable alpha_test", "enable blend",
           "blend_func src_alpha one_minus_src_alpha")
    first = 0
    for r in range(8):
        for c, k in enumerate(refs):
            pf.add("alpha_func gequal %s" % unit(128))
            pf.draw("cells", first, counts[c])
            first += counts[c]
    pf.add("disable blend", "disable alpha_test")
    return pf


# ---- logic op and colour mask ---------------------------------------------------------
def gen_logic_op(fmt):
    rows = 6
    w, h = BlendGrid.size(16, rows)
    name = "logic_op" + FORMAT_SUFFIX[fmt]
    pf = PassFile(name, [
        "%s.pass: the sixteen logic ops (cell columns, in GL's table order: clear and" % name,
        "and_reverse copy and_inverted noop xor or nor equiv invert or_reverse copy_inverted",
        "or_inverted nand set) on %s; %d rows of cells with their own source colours over" % (fmt, rows),
        "1-px destination stripes."], w, h, color=fmt)
    grid = BlendGrid(pf, 16, rows, random.Random(4 if is565(fmt) else 5), fmt)
    pf.pass_("ops", ["Logic ops on flat colours."])
    grid.background()
    pf.add("enable color_logic_op")
    for r in range(rows):
        for c, op in enumerate(LOGIC_OPS):
            pf.add("logic_op " + op)
            grid.cell(c, r)
    pf.add("disable color_logic_op")
    pf.pass_("over_blend", ["With blending enabled too (one one, func_reverse_subtract): the logic op",
                            "replaces blending (GL 1.5 4.1.10)."])
    grid.background()
    pf.add("enable blend", "blend_func one one", "blend_equation func_reverse_subtract",
           "enable color_logic_op")
    for r in range(rows):
        for c, op in enumerate(LOGIC_OPS):
            pf.add("logic_op " + op)
            grid.cell(c, r)
    pf.add("disable color_logic_op", "disable blend", "blend_equation func_add",
           "blend_func one zero")
    pf.pass_("masked", ["Logic ops under a colour mask per row (1 0 1 1, 0 1 1 0, 1 1 0 1, ...)."])
    grid.background()
    pf.add("enable color_logic_op")
    masks = ["1 0 1 1", "0 1 1 0", "1 1 0 1", "0 0 1 0", "1 1 1 0", "0 1 0 1"]
    for r in range(rows):
        pf.add("color_mask " + masks[r])
        for c, op in enumerate(LOGIC_OPS):
            pf.add("logic_op " + op)
            grid.cell(c, r)
    pf.add("disable color_logic_op", "color_mask 1 1 1 1")
    return pf


def mask_words(m):
    return " ".join(str((m >> k) & 1) for k in range(4))


def gen_color_mask(fmt):
    rows = 4
    w, h = BlendGrid.size(16, rows)
    name = "color_mask" + FORMAT_SUFFIX[fmt]
    pf = PassFile(name, [
        "%s.pass: the sixteen colour masks (cell column c masks R G B A as bits 0..3 of c)" % name,
        "on %s, for drawing, for blending and for clears.%s" % (
            fmt, "  On 565 a channel mask keeps the whole 5- or 6-bit field." if is565(fmt) else "")],
        w, h, color=fmt)
    grid = BlendGrid(pf, 16, rows, random.Random(6 if is565(fmt) else 8), fmt)
    pf.pass_("draw", ["Flat quads drawn under each mask."])
    grid.background()
    for r in range(rows):
        for c in range(16):
            pf.add("color_mask " + mask_words(c))
            grid.cell(c, r)
    pf.add("color_mask 1 1 1 1")
    pf.pass_("blend", ["Blended quads (src_alpha one_minus_src_alpha, then one one on the lower",
                       "rows) under each mask."], blend_tol(fmt))
    grid.background()
    pf.add("enable blend")
    for r in range(rows):
        pf.add("blend_func " + ("src_alpha one_minus_src_alpha" if r < 2 else "one one"))
        for c in range(16):
            pf.add("color_mask " + mask_words(c))
            grid.cell(c, r)
    pf.add("color_mask 1 1 1 1", "disable blend")
    pf.pass_("clear", ["Scissored clears under each mask: glClear honours the colour mask."])
    grid.background()
    pf.add("enable scissor_test")
    rnd = random.Random(9)
    for c in range(16):
        x, y = grid_origin(h, c, 0, 5, 3, 2, ox=1, oy=1)
        pf.add("scissor %d 1 4 %d" % (x, h - 2), "color_mask " + mask_words(c),
               "clear_color " + " ".join(unit(v) for v in rand_color(rnd)), "clear color")
    pf.add("disable scissor_test", "color_mask 1 1 1 1")
    return pf


# Budgets that are not 0, each with the note that justifies it (the floor is softpipe
# against llvmpipe, printed by the runner).
TOLERANCES = {
    "blend": (["max=1 driver=llvmpipe"], [
        "llvmpipe: max 1 LSB.  It blends in 8-bit fixed point and rounds s*fs and d*fd",
        "separately, softpipe and fixel round the sum once; the floor is max 1 on the same",
        "pixels, and fixel is identical to softpipe."]),
    "blend565": (["max=9 driver=llvmpipe"], [
        "llvmpipe: one 565 step (8 or 9 in the expanded 8-bit image; 4 or 5 for green).",
        "Its 1-LSB blend differences (separately rounded products) cross a 565",
        "quantization boundary on a few pixels; the floor shows the same pixels, and fixel",
        "is identical to softpipe."]),
    "layered": (["max=1"], [
        "Both drivers: max 1 LSB where layers overlap.  softpipe keeps its tile cache in",
        "float between draws of a pass (no 8-bit rounding between layers, unlike fixel,",
        "llvmpipe and GL's fixed-point framebuffer); llvmpipe rounds products separately.",
        "The floor is max 1 too."]),
}


TOLERANCES["random"] = (["max=3 driver=llvmpipe"], [
    "llvmpipe: max 3 LSB.  Its 1-LSB blend differences (separately rounded products) carry",
    "from pass to pass and grow through later blends and logic ops (1 up to pass 19, 3 from",
    "pass 20 when measured); the floor is the same, and fixel is identical to softpipe."])


def blend_tol(fmt):
    return "blend565" if is565(fmt) else "blend"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="tests/passes")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    files = [gen_stencil_ops(), gen_stencil_funcs(), gen_stencil_masks()]
    files += [gen_stencil_planes(n) for n in (1, 2, 4, 8)]
    files += [gen_stencil_two_sided(), gen_fragment_misc(), gen_fragment_random()]
    files += [gen_blend_factors("rgba8888"), gen_blend_factors("rgb565"),
              gen_blend_factors("rgb565be", ["func_add"]), gen_blend_factors("xrgb8888", ["func_add"]),
              gen_blend_separate(),
              gen_blend_seed_table(), gen_blend_seed_table("blend_seed_table_320", 320, 240),
              gen_alpha_test()]
    files += [gen_logic_op("rgba8888"), gen_logic_op("rgb565")]
    files += [gen_color_mask("rgba8888"), gen_color_mask("rgb565")]
    for pf in files:
        print(pf.write(args.out))


if __name__ == "__main__":
    main()
