#!/usr/bin/env python3
"""The named flash profiles (docs/embedded.md section 3): for each, the Cortex-M4 core's
flash bytes (text + rodata + data of its objects, from `size`) and its stack bound (the
"stack TARGET: worst case N bytes" line corecheck.py wrote into TARGET/report.txt),
against the profile's budgets.  Prints a Markdown table; fails when a profile is over.

    profiles.py --emb OUT/embedded --stack-budget 1024 --out FILE
                --profile "NAME:TARGET:FLAGS:FLASH_BUDGET" ...
"""
import argparse
import glob
import os
import re
import subprocess
import sys


def flash(prefix, objs):
    if not objs:
        return None
    r = subprocess.run([prefix + "size"] + objs, stdout=subprocess.PIPE, text=True, check=True)
    total = 0
    for line in r.stdout.splitlines()[1:]:
        p = line.split()
        if len(p) >= 6:
            total += int(p[0]) + int(p[1])
    return total


def stack(report, target):
    if not os.path.exists(report):
        return None
    for line in open(report):
        m = re.match(r"^stack %s: worst case (\d+) bytes" % re.escape(target), line)
        if m:
            return int(m.group(1))
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--emb", required=True)
    ap.add_argument("--prefix", default="arm-none-eabi-")
    ap.add_argument("--stack-budget", type=int, default=1024)
    ap.add_argument("--profile", action="append", default=[])
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    L = ["Flash profiles on Cortex-M4 (-mcpu=cortex-m4 -mthumb -mfloat-abi=hard): the full core's",
         "flash bytes (text + rodata + data) and its worst-case stack over every public entry",
         "point (corecheck.py), each against its budget.", "",
         "| profile | build | flags | flash bytes | flash budget | stack bound | stack budget | result |",
         "|---|---|---|---:|---:|---:|---:|---|"]
    ok_all = True
    for spec in a.profile:
        name, target, flags, budget = spec.split(":")
        budget = int(budget)
        objs = sorted(glob.glob(os.path.join(a.emb, target, "core", "*.o")))
        f = flash(a.prefix, objs)
        st = stack(os.path.join(a.emb, target, "report.txt"), target)
        ok = f is not None and st is not None and f <= budget and st <= a.stack_budget
        ok_all = ok_all and ok
        L.append("| %s | %s | `%s` | %s | %d | %s | %d | %s |" % (
            name, target, flags, f if f is not None else "not built",
            budget, st if st is not None else "not measured", a.stack_budget,
            "ok" if ok else "OVER BUDGET"))
    L.append("")
    L.append("profiles: %s" % ("all within budget" if ok_all else "OVER BUDGET"))
    with open(a.out, "w") as fo:
        fo.write("\n".join(L) + "\n")
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main())
