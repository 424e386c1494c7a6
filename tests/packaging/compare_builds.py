#!/usr/bin/env python3
"""Checks for make packaging-test (tests/packaging/run.sh): that the CMake, meson and Debian
builds of the core are the Makefile's.  Each mode prints what it compared and exits 1 with
the first difference.

  --commands compile_commands.json --sources "src/a.c ..." --flags "<CORE_CFLAGS>"
      the core's compile commands cover exactly the Makefile's sources with its flags
      (include paths aside: they are absolute in CMake, relative in the Makefile)
  --commands compile_commands.json --expect-flags "-DX=0 ..."
      every core compile command carries these flags
  --objects DIR [--object-prefix P] --object-suffix S --reference REFDIR
      DIR/P<name>S is byte-identical to REFDIR/<name>.o for every object of REFDIR, and
      DIR holds no other core object
  --archive LIB --object-suffix S --reference REFDIR [--normalise-as-dh-strip]
      the same for the members of a static library; with the option the reference
      objects are first stripped as dh_strip strips a static library
  --option-names fixel.h CMakeLists.txt meson_options.txt
      the FX_CFG_* options fixel.h defaults are the cache variables and the meson options
"""
import argparse
import filecmp
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile


def fail(msg):
    print("compare_builds: " + msg)
    sys.exit(1)


def core_commands(path):
    """(source path relative to src/.., argument list) of every compile of a src/*.c"""
    with open(path) as f:
        entries = json.load(f)
    out = []
    for e in entries:
        source = e["file"]
        if os.path.basename(os.path.dirname(source)) != "src":
            continue
        args = e["arguments"] if "arguments" in e else shlex.split(e["command"])
        out.append(("src/" + os.path.basename(source), args))
    if not out:
        fail(path + ": no compile of a src/*.c")
    return out


def compiler_flags(args):
    """the flags that shape the object: no compiler, include path, output, input, dependency file"""
    flags, skip = [], False
    for a in args[1:]:
        if skip:
            skip = False
            continue
        if a in ("-o", "-c", "-MF", "-MT", "-MQ", "-I"):
            skip = True
            continue
        if a.startswith("-I") or a == "-MD" or a.endswith(".c"):
            continue
        flags.append(a)
    return flags


def check_commands(opts):
    commands = core_commands(opts.commands)
    if opts.sources is not None:
        want = sorted(opts.sources.split())
        got = sorted(s for s, _ in commands)
        if got != want:
            fail("sources differ: only the Makefile's: %s; only this build's: %s"
                 % (sorted(set(want) - set(got)), sorted(set(got) - set(want))))
        print("sources: the Makefile's %d" % len(want))
    if opts.flags is not None:
        want = [f for f in opts.flags.split() if not f.startswith("-I")]
        for source, args in commands:
            got = compiler_flags(args)
            if got != want:
                fail("%s: flags %s, the Makefile's %s" % (source, " ".join(got), " ".join(want)))
        print("flags: the Makefile's: " + " ".join(want))
    if opts.expect_flags is not None:
        for source, args in commands:
            missing = [f for f in opts.expect_flags.split() if f not in args]
            if missing:
                fail("%s: compiled without %s" % (source, " ".join(missing)))
        print("flags present in every compile: " + opts.expect_flags)


def reference_objects(refdir):
    names = sorted(n[:-2] for n in os.listdir(refdir) if n.endswith(".o"))
    if not names:
        fail(refdir + ": no reference objects")
    return names


def compare_dir(objdir, prefix, suffix, refdir, normalise):
    names = reference_objects(refdir)
    present = sorted(n[len(prefix):-len(suffix)] for n in os.listdir(objdir)
                     if n.startswith(prefix) and n.endswith(suffix))
    if present != names:
        fail("objects differ in name: only the Makefile's: %s; only this build's: %s"
             % (sorted(set(names) - set(present)), sorted(set(present) - set(names))))
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            ref = os.path.join(refdir, n + ".o")
            if normalise:
                # dh_strip on a static library: debug sections, .comment and .note removed
                copy = os.path.join(tmp, n + ".o")
                shutil.copyfile(ref, copy)
                subprocess.run(["strip", "--strip-debug", "--remove-section=.comment",
                                "--remove-section=.note", copy], check=True)
                ref = copy
            obj = os.path.join(objdir, prefix + n + suffix)
            if not filecmp.cmp(ref, obj, shallow=False):
                fail("%s differs from the Makefile's %s" % (obj, os.path.join(refdir, n + ".o")))
    print("objects: %d byte-identical to %s" % (len(names), refdir))


def check_archive(opts):
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(["ar", "x", os.path.abspath(opts.archive)], cwd=tmp, check=True)
        compare_dir(tmp, "", opts.object_suffix, opts.reference, opts.normalise_as_dh_strip)


def check_option_names(header, cmake, meson):
    def names(path, pattern):
        with open(path) as f:
            return sorted(set(re.findall(pattern, f.read(), re.M)))
    want = names(header, r"^#ifndef (FX_CFG_\w+)")
    got_cmake = names(cmake, r"^set\((FX_CFG_\w+) ")
    got_meson = names(meson, r"^option\('(FX_CFG_\w+)'")
    for what, got in (("CMakeLists.txt", got_cmake), ("meson_options.txt", got_meson)):
        if got != want:
            fail("%s's options %s, fixel.h's %s" % (what, got, want))
    print("options: " + " ".join(want))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--commands")
    p.add_argument("--sources")
    p.add_argument("--flags")
    p.add_argument("--expect-flags")
    p.add_argument("--objects")
    p.add_argument("--archive")
    p.add_argument("--object-prefix", default="")
    p.add_argument("--object-suffix", default=".o")
    p.add_argument("--reference")
    p.add_argument("--normalise-as-dh-strip", action="store_true")
    p.add_argument("--option-names", nargs=3)
    opts = p.parse_args()
    if opts.commands:
        check_commands(opts)
    if opts.objects:
        compare_dir(opts.objects, opts.object_prefix, opts.object_suffix, opts.reference, False)
    if opts.archive:
        check_archive(opts)
    if opts.option_names:
        check_option_names(*opts.option_names)


if __name__ == "__main__":
    main()
