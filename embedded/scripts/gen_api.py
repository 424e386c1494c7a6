#!/usr/bin/env python3
"""Generates the scene player's dispatch and the host recorder's wrappers from fixel.h.

The scene tables the firmware replays are recordings of real fx_* calls: a host program
(tools/util/pass2c.cpp running tools/harness/render_fixel.cpp, the code fixel-sim uses) is linked with
-Wl,--wrap=fx_... for every function of the public header, each wrapper calls the real
function and appends the call to the recording.  The player executes the recording with
one switch over the same functions.  Both sides are generated here from include/fixel.h,
so a new API call needs no hand-written code when its parameters are plain values, and
one rule below when it takes a pointer.

    gen_api.py include/fixel.h OUTDIR      writes OUTDIR/fxp_api.h, fxp_dispatch.inc,
                                           fxrec_wrap.cpp and wrap.flags

Parameter kinds (how a value travels in the 32-bit word stream):
  ctx      fx_context *                  the player's context
  scalar   any non-pointer type          one word (int32 bits)
  fixarr   const fx_fixed NAME[N]        N words
  obj      T * / const T *, T an object  index of a player-side object of type T (an
           type (a struct that non-ctx   object type is a struct some function takes as
           functions take first: fx_texture)  its first, non-const parameter); ~0 = NULL
  target   const fx_buffer * (fx_attach) index of a RAM buffer the player allocates
  array    const void *, with size,      blob index; count elements of `size` components
           type, stride, count params    of the element type `type` names
  indices  const void *, with type and   blob index; count indices of `type`
           count (no size)
  bytes    const void *, with a `bytes`  blob index; `bytes` bytes
  entries  const void *, with format and blob index; fx_buffer_bytes(format, count, 1)
           count                         bytes (palettes)
  structs  const T *, T a struct, with   blob index; count structs, emitted field by field
           a count param                 (fx_window_vertex)
  params   const fx_fixed *params        4 words: the lighting calls' values (fx_light,
           (fx_light, fx_material,       fx_material, fx_light_model read 1 to 4 of them
           fx_light_model)               by pname; every recorded caller, render_fixel.cpp,
                                         passes 4)
  normals  const void *, with type,      blob index; count normals of 3 components of
           stride, count (fx_normal_array) `type` (as array with size 3)
Functions with an output pointer (fx_get_matrix) and functions on neither a context nor
an object (fx_buffer_bytes, fx_buffer_init) are not recorded.  A recorded function that
returns a value has the value recorded and checked by the player.  A parameter no rule
covers makes the function unrecordable: its wrapper stops the recording with a message
naming it, and the player does not know it.
"""
import hashlib
import os
import re
import sys


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def parse_params(plist):
    plist = " ".join(plist.split())
    if plist in ("void", ""):
        return []
    out = []
    for p in plist.split(","):
        p = p.strip()
        m = re.match(r"^(.*?)(\w+)\s*((?:\[[^\]]*\])*)$", p)
        if not m:
            raise SystemExit("gen_api: cannot parse parameter '%s'" % p)
        ctype, name, dims = m.group(1).strip(), m.group(2), m.group(3)
        out.append({"type": ctype, "name": name, "dims": dims, "decl": p})
    return out


def parse_header(path):
    text = strip_comments(open(path).read())
    funcs = []
    for m in re.finditer(r"(?:^|[;}\n])\s*((?:const\s+)?[A-Za-z_]\w*(?:\s*\*)?)\s+(fx_\w+)\s*\(([^;{}()]*)\)\s*;",
                         text):
        ret, name, params = m.group(1).strip(), m.group(2), m.group(3)
        if ret.startswith("typedef") or ret in ("return",):
            continue
        funcs.append({"ret": ret, "name": name, "params": parse_params(params)})
    structs = {}
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
        body = m.group(2)
        if "{" in body:      # nested struct definitions: not needed for blobs
            continue
        fields = []
        for decl in body.split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            dm = re.match(r"^((?:const\s+)?\w+(?:\s*\*)?)\s+(.*)$", decl)
            if not dm:
                continue
            for part in dm.group(2).split(","):
                fm = re.match(r"^\s*\**\s*(\w+)", part)
                if fm:
                    fields.append(fm.group(1))
        structs[m.group(3)] = fields
    return funcs, structs


def base_type(t):
    return t.replace("const", "").replace("*", "").strip()


def classify(funcs, structs):
    obj_types = set()
    for f in funcs:
        if f["params"]:
            p0 = f["params"][0]
            if "*" in p0["type"] and "const" not in p0["type"] and base_type(p0["type"]) in structs \
                    and base_type(p0["type"]) not in ("fx_context", "fx_buffer"):
                obj_types.add(base_type(p0["type"]))
    for f in funcs:
        ps = f["params"]
        names = {p["name"] for p in ps}
        f["record"] = True
        f["why"] = ""
        if not ps:
            f["record"], f["why"] = False, "no context"
            continue
        p0 = base_type(ps[0]["type"])
        if not ((p0 == "fx_context" and "*" in ps[0]["type"]) or p0 in obj_types):
            f["record"], f["why"] = False, "neither context nor object"
            continue
        for i, p in enumerate(ps):
            t, bt = p["type"], base_type(p["type"])
            ptr = "*" in t
            const = t.startswith("const")
            if i == 0 and bt == "fx_context":
                p["kind"] = "ctx"
            elif not ptr and not p["dims"]:
                p["kind"] = "scalar"
            elif p["dims"]:
                m = re.match(r"^\[(\d+)\]$", p["dims"])
                if const and bt == "fx_fixed" and m:
                    p["kind"], p["n"] = "fixarr", int(m.group(1))
                else:
                    f["record"], f["why"] = False, "output array %s" % p["name"]
                    break
            elif bt in obj_types:
                p["kind"] = "obj"
                p["obj"] = bt
            elif bt == "fx_buffer" and const and f["name"] == "fx_attach":
                p["kind"] = "target"
            elif bt == "fx_fixed" and const and p["name"] == "params":
                p["kind"], p["n"] = "fixarr", 4
            elif bt == "void" and const:
                if {"size", "type", "stride", "count"} <= names:
                    p["kind"] = "array"
                elif f["name"] == "fx_normal_array":
                    p["kind"] = "normals"
                elif {"type", "count"} <= names:
                    p["kind"] = "indices"
                elif "bytes" in names:
                    p["kind"] = "bytes"
                elif {"format", "count"} <= names:
                    p["kind"] = "entries"
                else:
                    p["kind"] = "unknown"
            elif bt in structs and const and "count" in names:
                p["kind"] = "structs"
                p["struct"] = bt
            elif not const:
                f["record"], f["why"] = False, "output pointer %s" % p["name"]
                break
            else:
                p["kind"] = "unknown"
        if f["record"] and any(p.get("kind") == "unknown" for p in ps):
            f["unsupported"] = [p["name"] for p in ps if p.get("kind") == "unknown"]
    return sorted(obj_types)


def words_of(p):
    return p["n"] if p["kind"] == "fixarr" else (0 if p["kind"] == "ctx" else 1)


def gen(header, outdir):
    funcs, structs = parse_header(header)
    obj_types = classify(funcs, structs)
    rec = [f for f in funcs if f["record"] and not f.get("unsupported")]
    sig = "\n".join("%s %s(%s)" % (f["ret"], f["name"], ",".join(p["decl"] for p in f["params"]))
                    for f in rec)
    fp = int(hashlib.sha1(sig.encode()).hexdigest()[:8], 16)
    os.makedirs(outdir, exist_ok=True)

    # ---- fxp_api.h: op numbers, object types (C, shared by player, tables and recorder)
    h = ["/* Generated by embedded/scripts/gen_api.py from include/fixel.h: do not edit. */",
         "#ifndef FXP_API_H", "#define FXP_API_H", "",
         "#define FXP_API_FINGERPRINT 0x%08xu" % fp, "",
         "enum fxp_op {", "    FXP_OP_CHECKPOINT = 0,   /* name index, expected hash */"]
    for f in rec:
        h.append("    FXP_OP_%s," % f["name"])
    h += ["    FXP_OP_COUNT", "};", "",
          "/* Object types the player keeps per scene (index order of fxp_scene.objects). */",
          "#define FXP_OBJ_TYPES %d" % len(obj_types)]
    for i, t in enumerate(obj_types):
        h.append("#define FXP_OBJ_%s %d" % (t, i))
    h.append("#define FXP_OBJ_SIZES { %s }" % (", ".join("sizeof(%s)" % t for t in obj_types) or "0"))
    h += ["", "#endif", ""]
    open(os.path.join(outdir, "fxp_api.h"), "w").write("\n".join(h))

    # ---- fxp_dispatch.inc: the player's switch cases
    d = ["/* Generated by embedded/scripts/gen_api.py: the player's cases, one per recorded call.",
         " * In scope: fx_context *ctx; const uint32_t *w (the words after the op);",
         " * FXP_BLOB(i), FXP_OBJ(type, i), FXP_TARGET(i) and FXP_RET(call, expected, name). */"]
    for f in rec:
        args, k = [], 0
        for p in f["params"]:
            kind = p["kind"]
            if kind == "ctx":
                args.append("ctx")
                continue
            if kind == "scalar":
                t = p["type"]
                args.append("(%s)(int32_t)w[%d]" % (t, k))
            elif kind == "fixarr":
                args.append("(const fx_fixed *)(const void *)&w[%d]" % k)
            elif kind == "obj":
                args.append("(%s *)FXP_OBJ(%s, w[%d])" % (p["obj"], p["obj"], k))
            elif kind == "target":
                args.append("FXP_TARGET(w[%d])" % k)
            elif kind == "structs":
                args.append("(const %s *)FXP_BLOB(w[%d])" % (p["struct"], k))
            else:
                args.append("FXP_BLOB(w[%d])" % k)
            k += words_of(p)
        call = "%s(%s)" % (f["name"], ", ".join(args))
        if f["ret"] != "void":
            d.append("case FXP_OP_%s: FXP_RET(%s, w[%d], \"%s\"); w += %d; break;"
                     % (f["name"], call, k, f["name"], k + 1))
        else:
            d.append("case FXP_OP_%s: %s; w += %d; break;" % (f["name"], call, k))
    open(os.path.join(outdir, "fxp_dispatch.inc"), "w").write("\n".join(d) + "\n")

    # ---- fxrec_wrap.cpp: the recorder's wrappers
    c = ["// Generated by embedded/scripts/gen_api.py: --wrap wrappers that record fx_* calls.",
         "#include \"fxrec.h\"", "", "extern \"C\" {"]
    for f in funcs:
        if not f["record"]:
            continue
        decl = ", ".join(p["decl"] for p in f["params"])
        argn = ", ".join(p["name"] for p in f["params"])
        c.append("%s __real_%s(%s);" % (f["ret"], f["name"], decl))
        c.append("%s __wrap_%s(%s) {" % (f["ret"], f["name"], decl))
        if f.get("unsupported"):
            c.append("    fxrec::unsupported(\"%s\", \"%s\");" % (f["name"], ", ".join(f["unsupported"])))
        c.append("    fxrec::Guard guard;")
        if f["ret"] != "void":
            c.append("    %s ret = __real_%s(%s);" % (f["ret"], f["name"], argn))
        else:
            c.append("    __real_%s(%s);" % (f["name"], argn))
        c.append("    if (guard.nested) return%s;" % (" ret" if f["ret"] != "void" else ""))
        if f["name"] == "fx_get_error":
            # A call that returns no error changes nothing: only errors are worth replaying.
            c.append("    if (ret == FX_NO_ERROR) return ret;")
        if not f.get("unsupported"):
            c.append("    fxrec::Call call(FXP_OP_%s, \"%s\");" % (f["name"], f["name"]))
            for p in f["params"]:
                n, kind = p["name"], p["kind"]
                if kind == "ctx":
                    c.append("    call.ctx(%s);" % n)
                elif kind == "scalar":
                    c.append("    call.word((uint32_t)(int32_t)%s);" % n)
                elif kind == "fixarr":
                    c.append("    for (int k = 0; k < %d; k++) call.word((uint32_t)%s[k]);" % (p["n"], n))
                elif kind == "obj":
                    c.append("    call.obj(FXP_OBJ_%s, %s);" % (p["obj"], n))
                elif kind == "target":
                    c.append("    call.target(%s);" % n)
                elif kind == "array":
                    c.append("    call.array(%s, (uint32_t)size, (uint32_t)type, (int32_t)stride, (uint32_t)count);" % n)
                elif kind == "normals":
                    c.append("    call.array(%s, 3u, (uint32_t)type, (int32_t)stride, (uint32_t)count);" % n)
                elif kind == "indices":
                    c.append("    call.indices(%s, (uint32_t)type, (uint32_t)count);" % n)
                elif kind == "bytes":
                    c.append("    call.bytes(%s, (uint32_t)bytes);" % n)
                elif kind == "entries":
                    c.append("    call.bytes(%s, fx_buffer_bytes((fx_format)format, (uint16_t)count, 1));" % n)
                elif kind == "structs":
                    c.append("    call.structs(\"%s\", %s, sizeof(%s), (uint32_t)count, [](std::string &o, const void *e) {"
                             % (p["struct"], n, p["struct"]))
                    c.append("        const %s &v = *static_cast<const %s *>(e);" % (p["struct"], p["struct"]))
                    c.append("        o += '{';")
                    for i, fld in enumerate(structs[p["struct"]]):
                        c.append("        %sfxrec::init(o, v.%s);" % ("o += ','; " if i else "", fld))
                    c.append("        o += '}';")
                    c.append("    });")
            if f["ret"] != "void":
                c.append("    call.word((uint32_t)(int32_t)ret);")
            c.append("    call.end();")
        if f["ret"] != "void":
            c.append("    return ret;")
        c.append("}")
    c += ["}  // extern \"C\"", ""]
    open(os.path.join(outdir, "fxrec_wrap.cpp"), "w").write("\n".join(c))

    flags = ["-Wl,--wrap=%s" % f["name"] for f in funcs if f["record"]]
    open(os.path.join(outdir, "wrap.flags"), "w").write("\n".join(flags) + "\n")

    skipped = [(f["name"], f["why"]) for f in funcs if not f["record"]]
    unsup = [(f["name"], f["unsupported"]) for f in funcs if f.get("unsupported")]
    with open(os.path.join(outdir, "api.txt"), "w") as o:
        o.write("recorded: %d calls, fingerprint %08x\n" % (len(rec), fp))
        for n, why in skipped:
            o.write("not recorded: %s (%s)\n" % (n, why))
        for n, ps in unsup:
            o.write("UNSUPPORTED: %s (no rule for parameter %s)\n" % (n, ", ".join(ps)))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    gen(sys.argv[1], sys.argv[2])
