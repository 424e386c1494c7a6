#!/usr/bin/env python3
"""Whole-frame instruction counts of the band firmware (embedded/band, built with
-DBAND_BENCH) on Cortex-M4 under qemu with the fxcount plugin (issue 15 part 6).

    frame_ipp.py --plugin libfxcount.so --qemu "qemu-system-arm -M mps2-an386 ..."
                 [--host-run band-host/run.txt] [--mhz 168] --out FILE
                 --run "NAME|ELF|LIBFIXEL.a" ...

The firmware calls bench_mark at the start of each frame (before fx_frame_begin), at the
entry and exit of its band callback and at the end of the frame (after fx_frame_end),
and prints "bench frame SCENE bands N".  A frame's instructions: its interval less the
callback intervals (the application's handling of a finished band, here hashing it).
Frames per second at MHZ and one instruction a cycle.  The firmware's "band" lines
(frame hashes) must equal the host's full-frame render.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ipp  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--prefix", default="arm-none-eabi-")
    ap.add_argument("--host-run")
    ap.add_argument("--mhz", type=float, default=168.0)
    ap.add_argument("--run", action="append", default=[])
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    want = None
    if a.host_run and os.path.exists(a.host_run):
        want = [l for l in open(a.host_run).read().splitlines() if l.startswith("band ")]
    rows, bad = [], []
    for spec in a.run:
        name, elf, lib = spec.split("|")
        mark = None
        for line in ipp.nm(a.prefix, elf):
            p = line.split()
            if len(p) == 3 and p[2] == "bench_mark":
                mark = int(p[0], 16)
        lo, hi, _ = ipp.core_range(a.prefix, elf, lib)
        cnt = tempfile.mktemp(prefix="fxframe", suffix=".txt")
        plug = "%s,mark=0x%x,lo=0x%x,hi=0x%x,out=%s" % (a.plugin, mark, lo, hi, cnt)
        r = subprocess.run(["nice", "-n", "10"] + a.qemu.split() + ["-plugin", plug, "-kernel", elf],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=900)
        if r.returncode != 0:
            sys.exit("frame_ipp: %s failed:\n%s" % (elf, r.stdout))
        marks = [(int(l.split()[3]), int(l.split()[5])) for l in open(cnt) if l.startswith("mark ")]
        os.unlink(cnt)
        got = [l for l in r.stdout.splitlines() if l.startswith("band ")]
        if want is not None and got != want:
            bad.append(name)
        k = 0
        for line in r.stdout.splitlines():
            m = re.match(r"^bench frame (\w+) bands (\d+)$", line)
            if not m:
                continue
            n = int(m.group(2))
            seq = marks[k:k + 2 + 2 * n]
            k += 2 + 2 * n
            if len(seq) != 2 + 2 * n:
                sys.exit("frame_ipp: %s: marks do not match the bands" % elf)
            cb_all = sum(seq[1 + 2 * i + 1][0] - seq[1 + 2 * i][0] for i in range(n))
            cb_core = sum(seq[1 + 2 * i + 1][1] - seq[1 + 2 * i][1] for i in range(n))
            total = seq[-1][0] - seq[0][0] - cb_all
            core = seq[-1][1] - seq[0][1] - cb_core
            rows.append((m.group(1), name, n, total, core, cb_all))
    L = ["Whole frames on Cortex-M4 (qemu mps2-an386, fxcount): the band firmware's 320x240",
         "RGB565_BE scenes with D16 and stencil in 16-row bands, fx_frame_begin .. fx_frame_end",
         "(recording and replay), less the band callback (hashing each band: the application's",
         "part).  Frames/s at %g MHz and one instruction a cycle; core and firmware built with" % a.mhz,
         "the profile's flags.", "",
         "| scene | profile | bands | instructions a frame | core only | frames/s at %g MHz | callback (not counted) |" % a.mhz,
         "|---|---|---:|---:|---:|---:|---:|"]
    for scene, name, n, total, core, cb in rows:
        L.append("| %s | %s | %d | %.2f M | %.2f M | %.1f | %.2f M |" % (
            scene, {"Os": "size (-Os)", "O2": "speed (-O2)"}.get(name, name), n, total / 1e6, core / 1e6, a.mhz * 1e6 / total if total else 0, cb / 1e6))
    L.append("")
    if want is None:
        L.append("frames: no host reference to compare with")
    elif bad:
        L.append("frames: hashes DIFFER from the host's full frame on %s" % ", ".join(bad))
    else:
        L.append("frames: every frame's hashes equal the host's full-frame render")
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
