#!/usr/bin/env python3
"""Instructions per written pixel for the peer scenes (issue 15; docs/embedded.md
section 8): each run is one firmware image (embedded/fw/peer_bench.c) of one core build
under qemu with the fxcount plugin.

    peer_ipp.py --plugin libfxcount.so --out FILE.md [--json FILE.json]
                [--profile RUN ...] --run "NAME|ELF|PREFIX|LIBFIXEL.a|QEMU COMMAND" ...

Per scene: (instructions of peer_draw) - (instructions of peer_empty, the same loop
without the draw), over the pixels written (counted by the firmware afterwards).  "core"
is the same difference counted only inside the core's .text.  Scene d's set-up per
triangle comes from d, d75 and d50: the same 3200 triangles a layer on the grid scaled to
1, 3/4 and 1/2, so that cost = N s + R r + P p (N triangles, R rows they span, P pixels
written) is solved exactly for s (per triangle), r (per row) and p (per pixel); the
two-point fit cost = N s + P p from d and d50 is given as well.  --profile RUN: that run
also gets a per-function profile of each scene's draw (peer-profile-RUN.md).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ipp  # noqa: E402  (core_range, nm)

SCENES = [("a", "flat, no depth"), ("b", "smooth + D16 LESS"),
          ("c", "perspective NEAREST 64x64 RGB565 texture + D16"),
          ("d", "~24-px triangles, smooth + D16"), ("e", "SRC_ALPHA blend, smooth")]
VARIANTS = ["d75", "d50"]
ARCH_NAME = {"m4f": "Cortex-M4", "m0plus": "Cortex-M0+", "rv32imc": "rv32imc"}
LINE = re.compile(r"^peer scene (\w+) layers (\d+) tris (\d+) coverage0 (\d+) written (\d+) "
                  r"rows (\d+) hash ([0-9a-f]+)$")


def functions(prefix, elf):
    """(start, size, name) of every text symbol; a symbol without a size (assembly
    helpers such as __aeabi_uldivmod) reaches up to the next one."""
    out = []
    for line in ipp.nm(prefix, elf, sizes=True):
        p = line.split()
        if len(p) == 4 and p[2] in "Tt":
            out.append((int(p[0], 16) & ~1, int(p[1], 16), p[3]))
        elif len(p) == 3 and p[1] in "Tt":
            out.append((int(p[0], 16) & ~1, 0, p[2]))
    out.sort()
    fixed = []
    for i, (a, n, name) in enumerate(out):
        if n == 0:
            n = (out[i + 1][0] - a) if i + 1 < len(out) else 4096
        if n > 0:
            fixed.append((a, n, name))
    return fixed


def run_one(plugin, name, elf, prefix, lib, qemu, profile):
    mark = None
    for line in ipp.nm(prefix, elf):
        p = line.split()
        if len(p) == 3 and p[2] == "bench_mark":
            mark = int(p[0], 16)
    lo, hi, _ = ipp.core_range(prefix, elf, lib)
    cnt = tempfile.mktemp(prefix="fxpeer", suffix=".txt")
    plug = "%s,mark=0x%x,lo=0x%x,hi=0x%x,out=%s" % (plugin, mark, lo, hi, cnt)
    prof = None
    if profile:
        prof = tempfile.mktemp(prefix="fxprof", suffix=".txt")
        plug += ",prof=%s,pevery=4,pphase=2" % prof
    r = subprocess.run(["nice", "-n", "10"] + qemu.split() + ["-plugin", plug, "-kernel", elf],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1800)
    if r.returncode != 0:
        sys.exit("peer_ipp: %s failed:\n%s" % (elf, r.stdout))
    scenes = []
    for line in r.stdout.splitlines():
        m = LINE.match(line)
        if m:
            scenes.append({"scene": m.group(1), "layers": int(m.group(2)), "tris": int(m.group(3)),
                           "coverage0": int(m.group(4)), "written": int(m.group(5)),
                           "rows": int(m.group(6)), "hash": m.group(7)})
    marks = []
    for line in open(cnt):
        p = line.split()
        if p[0] == "mark":
            marks.append((int(p[3]), int(p[5])))
    os.unlink(cnt)
    if len(marks) < 4 * len(scenes) or not scenes:
        sys.exit("peer_ipp: %s: %d marks for %d scenes:\n%s" % (elf, len(marks), len(scenes), r.stdout))
    res = {}
    for k, s in enumerate(scenes):
        m = marks[4 * k:4 * k + 4]
        s["empty"] = m[1][0] - m[0][0]
        s["instr"] = (m[3][0] - m[2][0]) - s["empty"]
        s["core"] = (m[3][1] - m[2][1]) - (m[1][1] - m[0][1])
        s["ipp"] = s["instr"] / s["written"] if s["written"] else None
        s["core_ipp"] = s["core"] / s["written"] if s["written"] else None
        res[s["scene"]] = s
    if prof:
        funcs = functions(prefix, elf)
        starts = [f[0] for f in funcs]
        import bisect
        per = {}
        for line in open(prof):
            p = line.split()
            if p[0] != "win":
                continue
            w, a, c = int(p[1]), int(p[2], 16), int(p[3])
            i = bisect.bisect_right(starts, a) - 1
            fn = funcs[i][2] if i >= 0 and a < funcs[i][0] + funcs[i][1] else "?%x" % a
            per.setdefault(w, {}).setdefault(fn, 0)
            per[w][fn] += c
        os.unlink(prof)
        for k, s in enumerate(scenes):
            s["profile"] = sorted(per.get(k, {}).items(), key=lambda x: -x[1])
    return res


def solve3(A, b):
    """Cramer's rule for a 3 x 3 system."""
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(A)
    if d == 0:
        return None
    out = []
    for c in range(3):
        m = [row[:] for row in A]
        for r in range(3):
            m[r][c] = b[r]
        out.append(det(m) / d)
    return out


def setup_fit(res):
    if not all(k in res for k in ("d", "d75", "d50")):
        return None
    rows = [res[k] for k in ("d", "d75", "d50")]
    A = [[float(r["tris"]), float(r["rows"]), float(r["written"])] for r in rows]
    b = [float(r["instr"]) for r in rows]
    three = solve3(A, b)
    d, h = res["d"], res["d50"]
    p2 = (d["instr"] - h["instr"]) / (d["written"] - h["written"]) if d["written"] != h["written"] else None
    s2 = (d["instr"] - p2 * d["written"]) / d["tris"] if p2 is not None else None
    return {"three": three, "two": (s2, p2)}


def fmt(v, nd=1):
    return "n/a" if v is None else ("%.*f" % (nd, v))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--run", action="append", default=[])
    ap.add_argument("--profile", action="append", default=[])
    ap.add_argument("--out", required=True)
    ap.add_argument("--json")
    a = ap.parse_args()
    runs, order = {}, []
    for spec in a.run:
        name, elf, prefix, lib, qemu = spec.split("|")
        runs[name] = run_one(a.plugin, name, elf, prefix, lib, qemu, name in a.profile)
        order.append(name)
        print("peer_ipp: %s: %s" % (name, ", ".join(
            "%s %s" % (k, fmt(v["ipp"])) for k, v in runs[name].items())), flush=True)
    # the same bytes on every target and build
    hashes = {}
    for name in order:
        for k, s in runs[name].items():
            hashes.setdefault(k, set()).add((s["hash"], s["written"]))
    differ = sorted(k for k, v in hashes.items() if len(v) > 1)

    arches = []
    for name in order:
        base = name.rsplit("-", 1)[0]
        if base not in arches:
            arches.append(base)
    opts = ["O2", "Os"]

    def get(base, opt, scene, key="ipp"):
        r = runs.get("%s-%s" % (base, opt), {}).get(scene)
        return r[key] if r else None

    L = ["Peer scenes (issue 15): instructions per written pixel at 320x240 RGB565_BE + D16,",
         "fx_draw_window, counted exactly under qemu with the fxcount plugin: (instructions of",
         "the draw) - (the same loop without it), over the pixels written.  -O2: the speed",
         "profile (core and firmware -O2, FX_CFG_FAST_SPANS 2); -Os: the size profile (-Os, 1).",
         "Cortex-M4: mps2-an386; Cortex-M0+ (ARMv6-M code, no divide instruction): mps2-an385,",
         "whose Cortex-M3 runs it unchanged; rv32imc: virt.  Includes libgcc helpers and the",
         "firmware's word-wide memset/memcpy (embedded/fw/mem_fast.c).", ""]
    head = "| scene | what | written px |"
    sep = "|---|---|---:|"
    for base in arches:
        for o in opts:
            head += " %s -%s |" % (ARCH_NAME.get(base, base), o)
            sep += "---:|"
    L += [head, sep]
    for k, what in SCENES:
        w = next((runs[n][k]["written"] for n in order if k in runs[n]), None)
        row = "| %s | %s | %s |" % (k, what, w if w is not None else "n/a")
        for base in arches:
            for o in opts:
                row += " %s |" % fmt(get(base, o, k))
        L.append(row)
    if len(arches) > 1 and arches[0] == "m4f":
        L += ["", "Ratio to Cortex-M4 (same scene, same profile):", ""]
        head, sep = "| scene |", "|---|"
        for base in arches[1:]:
            for o in opts:
                head += " %s / M4 -%s |" % (ARCH_NAME.get(base, base), o)
                sep += "---:|"
        L += [head, sep]
        for k, _ in SCENES:
            row = "| %s |" % k
            for base in arches[1:]:
                for o in opts:
                    x, m4 = get(base, o, k), get("m4f", o, k)
                    row += " %s |" % (fmt(x / m4, 2) if x and m4 else "n/a")
            L.append(row)
    L += ["", "Inside the core's .text only (the rest is libgcc: 64-bit division, and memset/memcpy):", ""]
    head, sep = "| scene |", "|---|"
    for base in arches:
        for o in opts:
            head += " %s -%s core |" % (ARCH_NAME.get(base, base), o)
            sep += "---:|"
    L += [head, sep]
    for k, _ in SCENES:
        row = "| %s |" % k
        for base in arches:
            for o in opts:
                row += " %s |" % fmt(get(base, o, k, "core_ipp"))
        L.append(row)
    L += ["", "Scene d set-up: the same 3200 triangles a layer (6400 drawn) on the grid scaled to 1,",
          "3/4 and 1/2 (d, d75, d50); cost = N s + R r + P p solved exactly (N triangles, R pixel",
          "rows their y extents span, P pixels written), and the two-point fit cost = N s + P p",
          "from d and d50.  Instructions per triangle s, per row r, per pixel p:", "",
          "| build | d px | d75 px | d50 px | s (3-point) | r | p | s (2-point) | p (2-point) |",
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    fits = {}
    for name in order:
        f = setup_fit(runs[name])
        if not f:
            continue
        fits[name] = f
        base, o = name.rsplit("-", 1)
        t = f["three"] or [None] * 3
        r = runs[name]
        L.append("| %s -%s | %d | %d | %d | %s | %s | %s | %s | %s |" % (
            ARCH_NAME.get(base, base), o, r["d"]["written"], r["d75"]["written"], r["d50"]["written"],
            fmt(t[0], 0), fmt(t[1], 1), fmt(t[2], 1), fmt(f["two"][0], 0), fmt(f["two"][1], 1)))
    L.append("")
    if differ:
        L.append("hashes: DIFFER between runs for scene(s) %s" % ", ".join(differ))
    else:
        L.append("hashes: every scene's frame and written count identical on every run (%d runs)" % len(order))
    text = "\n".join(L) + "\n"
    with open(a.out, "w") as f:
        f.write(text)
    for name in a.profile:
        if name not in runs:
            continue
        P = ["Per-function profile, %s: instructions per written pixel of each function inside" % name,
             "the draw (fxcount prof=, every instruction address counted).", ""]
        for k, what in SCENES:
            s = runs[name].get(k)
            if not s or "profile" not in s:
                continue
            P += ["scene %s (%s): %s instructions per written pixel" % (k, what, fmt(s["ipp"])), "",
                  "| function | instructions | per written px | share |", "|---|---:|---:|---:|"]
            tot = sum(c for _, c in s["profile"]) or 1
            for fn, c in s["profile"][:14]:
                P.append("| %s | %d | %.1f | %.1f%% |" % (fn, c, c / s["written"], 100.0 * c / tot))
            P.append("")
        with open(os.path.join(os.path.dirname(a.out), "peer-profile-%s.md" % name), "w") as f:
            f.write("\n".join(P) + "\n")
    if a.json:
        slim = {n: {k: {x: y for x, y in v.items() if x != "profile"} for k, v in r.items()}
                for n, r in runs.items()}
        json.dump({"runs": slim, "fits": fits}, open(a.json, "w"), indent=1, sort_keys=True)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
