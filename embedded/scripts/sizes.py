#!/usr/bin/env python3
"""Flash bytes of the core per target and per feature (text + rodata + data of each
object, from `size`), as a Markdown table; fails when the full core on the flash target
is over budget.  Features are files: FEATURES maps each to the src/ files that implement
it; a new src/*.c file not in the map gets a row of its own, a feature with no file yet
reads "not built yet".  For every FX_CFG_* option the core honours (some source mentions
it), the core is also built with OPTION=0 on the flash target and the saving shown.

    sizes.py --emb OUT/embedded --targets "m0plus m4f ..." --flash-target m4f
             --flash-budget 32768 --options "FX_CFG_..." --honoured "FX_CFG_..." --out FILE
"""
import argparse
import glob
import os
import subprocess
import sys

FEATURES = [
    ("context, buffers, clears", ["context.c", "buffer.c", "clear.c"], None),
    ("rasterizer, draw set-up, spans, pixel formats", ["raster.c", "draw.c", "span.c", "pixel.c"], None),
    ("textured fast spans", ["span_tex.c"], None),
    ("vertex stage: matrices, arrays, clipping", ["matrix.c", "vertex.c", "clip.c"], None),
    ("depth test", ["depth.c"], None),
    ("alpha test", ["alpha.c"], None),
    ("stencil", ["stencil.c"], "FX_CFG_STENCIL"),
    ("blend, logic op", ["blend.c", "logic.c"], "FX_CFG_BLEND"),
    ("texture sampling, texture coordinates, texgen, combiner (texture environments, COMBINE)",
     ["texture.c", "texcoord.c", "texgen.c", "texenv.c", "combine.c"], "FX_CFG_TEXTURE"),
    ("fog", ["fog.c"], "FX_CFG_FOG"),
    ("accumulation buffer", ["accum.c"], "FX_CFG_ACCUM"),
    ("band (tiled) rendering", ["band.c"], "FX_CFG_BAND"),
    ("lighting, normals, sphere maps (FX_CFG_LIGHTING: 0 in the size profile, on in -speed)",
     ["light.c"], None),
    ("points and lines (FX_CFG_LINES: 0 in the size profile, on in -speed)", ["prim.c"], None),
    ("attribute groups saved and restored (glPushAttrib)", ["attrib.c"], None),
]
PREFIX = {"rv32imc": "riscv64-unknown-elf-", "armhf": "arm-linux-gnueabihf-",
          "aarch64": "aarch64-linux-gnu-"}


def obj_sizes(prefix, files):
    out = {}
    if not files:
        return out
    r = subprocess.run([prefix + "size"] + files, stdout=subprocess.PIPE, text=True, check=True)
    for line in r.stdout.splitlines()[1:]:
        p = line.split()
        if len(p) >= 6:
            out[os.path.basename(p[5])[:-2] + ".c"] = int(p[0]) + int(p[1])
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--emb", required=True)
    ap.add_argument("--targets", required=True)
    ap.add_argument("--size-tool", default="arm-none-eabi-size")
    ap.add_argument("--flash-target", default="m4f")
    ap.add_argument("--flash-budget", type=int, default=32768)
    ap.add_argument("--options", default="")
    ap.add_argument("--honoured", default="")
    ap.add_argument("--budget", action="append", default=[],
                    help="TARGET=BYTES: a further flash budget (the speed profile's)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    targets = a.targets.split()
    sizes = {}
    for t in targets:
        sizes[t] = obj_sizes(PREFIX.get(t, "arm-none-eabi-"),
                             sorted(glob.glob(os.path.join(a.emb, t, "core", "*.o"))))
    files = sorted(set().union(*[set(v) for v in sizes.values()]))
    honoured = set(a.honoured.split())
    ft = a.flash_target
    full = sum(sizes.get(ft, {}).values())
    saving = {}
    for o in honoured:
        s = obj_sizes("arm-none-eabi-", sorted(glob.glob(os.path.join(a.emb, "cfg-" + o, "core", "*.o"))))
        saving[o] = full - sum(s.values())

    rows, used = [], set()
    for name, fl, opt in FEATURES:
        mine = [f for f in fl if f in files]
        used.update(mine)
        rows.append((name, mine, opt))
    for f in files:
        if f not in used:
            rows.append(("other: " + f, [f], None))

    L = []
    L.append("Flash bytes (text + rodata + data) of the core, per feature and target; -Os on the")
    L.append("microcontrollers (the size profile), -O2 on the Linux boards and the -speed columns")
    L.append("(the speed profile, FX_CFG_FAST_SPANS 2).  Saving: the full %s core minus the core" % ft)
    L.append("built with that option = 0.")
    L.append("")
    L.append("| feature | files | " + " | ".join(targets) + " | saved by option=0 (%s) |" % ft)
    L.append("|---|---|" + "---:|" * len(targets) + "---|")
    for name, fl, opt in rows:
        if not fl:
            cells = ["not built yet"] + [""] * len(targets)
        else:
            cells = [" ".join(fl)] + [str(sum(sizes[t].get(f, 0) for f in fl)) for t in targets]
        if opt is None:
            sav = ""
        elif not fl:
            sav = "%s (to come)" % opt
        elif opt in honoured:
            sav = "%s=0: %d" % (opt, saving[opt])
        else:
            sav = "%s: not honoured yet" % opt
        L.append("| %s | %s | %s |" % (name, " | ".join(cells), sav))
    totals = [sum(sizes[t].values()) for t in targets]
    L.append("| **full core** | %d files | %s | |" % (len(files), " | ".join("**%d**" % v for v in totals)))
    for o in a.options.split():
        if o not in [r[2] for r in rows]:
            L.append("| option %s | | %s | %s |" % (o, " | ".join([""] * len(targets)),
                                                  "%d" % saving[o] if o in honoured else "not honoured yet"))
    L.append("")
    ok = full <= a.flash_budget
    L.append("size %s: full core %d bytes of flash, budget %d: %s" % (ft, full, a.flash_budget,
                                                                     "ok" if ok else "OVER BUDGET"))
    for b in a.budget:
        t, n = b.split("=")
        v = sum(sizes.get(t, {}).values())
        good = t in sizes and v <= int(n)
        ok = ok and good
        L.append("size %s: full core %d bytes of flash, budget %s: %s" % (t, v, n,
                                                                        "ok" if good else "OVER BUDGET"))
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
