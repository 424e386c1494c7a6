// libFuzzer target: the pass-file parser (tools/harness/passfile.cpp) fed arbitrary text.
//
// Built with clang -fsanitize=fuzzer,address,undefined (tests/fuzz/fuzz.mk).  A finding
// is a crash, a sanitizer report, a hang or a memory blow-up; besides those, the target
// checks what the parser promises its two renderers (passfile.h):
//   - success and failure are exclusive: an error message exactly when parsing fails,
//     and it starts with "path:" (docs/passes.md 1: "file:line: message");
//   - a parsed file has a size within 1..2048, at least one pass, commands whose array
//     and texture indices are in range, draws whose first + count stay within their
//     array, indices below the array's count, every pass ending with a Snapshot;
//   - parsing is deterministic: the same text parses the same way twice.
//
// With -DFUZZ_RENDER the target also renders every file that parses (and is at most
// 64 x 64 pixels, so an execution stays short) with FixelRenderer, the fixel side of
// fixel-sim, without writing images: the parser turns random text into well-formed
// command streams that reach deep into the core.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "passfile.h"
#ifdef FUZZ_RENDER
#include "render_fixel.h"
#endif

namespace {

[[noreturn]] void fail(const char *what, const std::string &detail) {
    std::fprintf(stderr, "fuzz_passfile: %s: %s\n", what, detail.c_str());
    std::abort();
}

void check_file(const pf::File &f) {
    if (f.width < 1 || f.width > 2048 || f.height < 1 || f.height > 2048)
        fail("size out of range", std::to_string(f.width) + "x" + std::to_string(f.height));
    if (f.passes.empty()) fail("parsed without passes", f.path);
    size_t snapshots = 0;
    for (const pf::Command &c : f.cmds) {
        if (c.op == pf::Op::Snapshot) {
            if (c.pass < 0 || static_cast<size_t>(c.pass) >= f.passes.size())
                fail("snapshot names no pass", std::to_string(c.pass));
            snapshots++;
        }
        if (c.op == pf::Op::DrawArrays || c.op == pf::Op::DrawElements) {
            if (c.array < 0 || static_cast<size_t>(c.array) >= f.arrays.size())
                fail("draw names no array", std::to_string(c.array));
            const pf::Array &a = f.arrays[static_cast<size_t>(c.array)];
            if (c.op == pf::Op::DrawArrays) {
                if (static_cast<uint64_t>(c.first) + c.count > a.count)
                    fail("draw_arrays past its array", std::to_string(c.first) + "+" +
                                                           std::to_string(c.count));
            } else {
                if (c.idx.size() != c.count) fail("index count", std::to_string(c.count));
                for (uint32_t i : c.idx)
                    if (i >= a.count) fail("index past its array", std::to_string(i));
                if (c.itype == pf::Sym::Ubyte ? c.idx8.size() != c.count
                                              : c.idx16.size() != c.count)
                    fail("typed index count", std::to_string(c.count));
            }
        }
        if ((c.op == pf::Op::TextureFilter || c.op == pf::Op::TextureWrap) &&
            (c.texture < 0 || static_cast<size_t>(c.texture) >= f.textures.size()))
            fail("texture command names no texture", std::to_string(c.texture));
        if (c.op == pf::Op::BindTexture && c.texture >= 0 &&
            static_cast<size_t>(c.texture) >= f.textures.size())
            fail("bind_texture names no texture", std::to_string(c.texture));
    }
    if (snapshots != f.passes.size())
        fail("snapshots != passes", std::to_string(snapshots));
    if (f.cmds.empty() || f.cmds.back().op != pf::Op::Snapshot)
        fail("file does not end with a snapshot", f.path);
    for (const pf::Array &a : f.arrays) {
        if (a.count == 0) fail("empty array", a.name);
        if (a.size < 2 || a.size > 4) fail("array size", std::to_string(a.size));
        if (a.gl_pos.size() != static_cast<size_t>(a.count) * 4) fail("gl_pos size", a.name);
        size_t fx = a.is_short ? a.fx_spos.size() : a.fx_pos.size();
        if (fx != static_cast<size_t>(a.count) * static_cast<size_t>(a.size))
            fail("fx positions size", a.name);
        if (a.has_color && (a.gl_rgba.size() != static_cast<size_t>(a.count) * 4 ||
                            a.ub_rgba.size() != static_cast<size_t>(a.count) * 4 ||
                            (!a.color_ub && a.fx_rgba.size() != static_cast<size_t>(a.count) * 4)))
            fail("colour arrays size", a.name);
    }
    for (const pf::Texture &t : f.textures) {
        if (t.width < 1 || t.height < 1) fail("texture size", t.name);
        if (t.levels.empty()) fail("texture without levels", t.name);
        for (size_t l = 0; l < t.levels.size(); l++)
            if (t.levels[l].size() != static_cast<size_t>(pf::level_size(t.width, static_cast<int>(l))) *
                                           static_cast<size_t>(pf::level_size(t.height, static_cast<int>(l))))
                fail("texture level size", t.name);
    }
}

}  // namespace

// Every UBSan report is a finding: stop at the first one.
extern "C" const char *__ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string text(reinterpret_cast<const char *>(data), size);
    pf::File f;
    std::string err;
    bool ok = pf::parse_text("fuzz.pass", text, f, err);
    if (ok != err.empty()) fail("error message and result disagree", err);
    if (!ok) {
        if (err.compare(0, 10, "fuzz.pass:") != 0) fail("message without 'path:'", err);
        return 0;
    }
    check_file(f);
    pf::File again;
    std::string err2;
    if (!pf::parse_text("fuzz.pass", text, again, err2) || again.cmds.size() != f.cmds.size() ||
        again.arrays.size() != f.arrays.size())
        fail("parse is not deterministic", err2);
#ifdef FUZZ_RENDER
    if (static_cast<long>(f.width) * f.height <= 64 * 64 && f.cmds.size() <= 20000) {
        FixelRenderer r(f);
        std::string rerr;
        // A fixel error is reported by the renderer as a failure: fine, that is bad input
        // handled.  Crashes and sanitizer reports are the findings.
        if (r.setup(rerr)) r.run(nullptr, rerr);
    }
#endif
    return 0;
}
