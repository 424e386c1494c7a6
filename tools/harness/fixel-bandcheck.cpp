// fixel-bandcheck: band mode must give the bytes of full-frame mode (docs/bands.md).
//
//   fixel-bandcheck [--bands 1,7,16,240] FILE.pass...
//   fixel-bandcheck --general FILE.pass...
//
// Each file is rendered by fixel once whole, then for every band height H (clamped to
// the file's height) twice in band mode (fx_frame_begin / fx_frame_end into H-row band
// buffers):
//   per pass:   every pass one frame; at each pass's end every frame-size buffer (back
//               and front colour, depth, stencil planes, accumulation) must equal the
//               full-frame render's at the same point;
//   one frame:  the whole file recorded as a single frame (a multi-pass effect drawn
//               band by band, as firmware does); the buffers at the end must equal the
//               full-frame render's at its end.
// With --general instead: each file is rendered twice whole, with the span the state
// key picks and with every draw forced through the general span; every buffer must be
// identical after every pass (the fast spans' contract, src/span.c).
// Prints one line per file and the first differing byte (buffer, pixel row, offset) of
// each failure; exit status 1 when any file fails.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include "passfile.h"
#include "render_fixel.h"

namespace {

using Buffers = std::vector<std::vector<uint8_t>>;   // frame_bytes' buffers, copied

Buffers copy_of(const FixelRenderer &r) {
    std::vector<std::pair<const char *, const std::vector<uint8_t> *>> b;
    r.frame_bytes(b);
    Buffers out;
    for (const auto &x : b) out.push_back(*x.second);
    return out;
}

const char *buffer_name(const FixelRenderer &r, size_t k) {
    std::vector<std::pair<const char *, const std::vector<uint8_t> *>> b;
    r.frame_bytes(b);
    return b[k].first;
}

// Renders f; band_rows 0 is full-frame mode.  snaps gets the buffers at every pass's end
// (per-pass and full-frame mode) or once at the end (one frame).
bool render(const pf::File &f, int band_rows, bool per_pass, std::vector<Buffers> &snaps,
            std::string &err, std::unique_ptr<FixelRenderer> &r, bool general = false) {
    r.reset(new FixelRenderer(f));
    r->set_bands(band_rows, per_pass);
    r->set_force_general(general);
    SnapFn snap = [&](const pf::Pass &, const std::vector<uint8_t> &, std::string &) {
        snaps.push_back(copy_of(*r));
        return true;
    };
    if (!r->setup(err) || !r->run(&snap, err)) return false;
    if (band_rows > 0 && !per_pass) snaps.push_back(copy_of(*r));
    return true;
}

// "" when equal, else where the first difference is.
std::string diff(const FixelRenderer &r, const pf::File &f, const Buffers &a, const Buffers &b) {
    for (size_t k = 0; k < a.size(); k++) {
        if (a[k] == b[k]) continue;
        size_t at = 0;
        while (at < a[k].size() && at < b[k].size() && a[k][at] == b[k][at]) at++;
        size_t row_bytes = a[k].size() / static_cast<size_t>(f.height);
        if (k == 3) row_bytes = a[k].size() / (static_cast<size_t>(f.height) * f.stencil_bits);
        char m[160];
        std::snprintf(m, sizeof m, "%s differs at byte %zu (memory row %zu, byte %zu of the row)",
                      buffer_name(r, k), at, row_bytes ? at / row_bytes : 0,
                      row_bytes ? at % row_bytes : 0);
        return m;
    }
    return "";
}

bool check_file(const std::string &path, const std::vector<int> &heights) {
    pf::File f;
    std::string err;
    if (!pf::parse_file(path, f, err)) {
        std::printf("error %s\n", err.c_str());
        return false;
    }
    std::vector<Buffers> full;
    std::unique_ptr<FixelRenderer> fr;
    bool ok = render(f, 0, true, full, err, fr);
    if (!ok || full.empty()) {
        std::printf("error %s: full-frame render: %s\n", path.c_str(), err.c_str());
        return false;
    }
    int checks = 0;
    for (int h : heights) {
        int rows = std::min(h, f.height);
        for (int mode = 0; mode < 2 && ok; mode++) {
            std::vector<Buffers> band;
            std::unique_ptr<FixelRenderer> br;
            std::string e;
            if (!render(f, rows, mode == 0, band, e, br)) {
                std::printf("error %s: bands of %d rows: %s\n", path.c_str(), rows, e.c_str());
                ok = false;
            } else if (mode == 0 && band.size() != full.size()) {
                std::printf("error %s: bands of %d rows: %zu snapshots, full frame %zu\n",
                            path.c_str(), rows, band.size(), full.size());
                ok = false;
            } else {
                for (size_t s = 0; s < band.size() && ok; s++) {
                    const Buffers &want = mode == 0 ? full[s] : full.back();
                    std::string d = diff(*br, f, want, band[s]);
                    if (!d.empty()) {
                        std::printf("error %s: bands of %d rows, %s, pass '%s': %s\n", path.c_str(),
                                    rows, mode == 0 ? "a frame per pass" : "one frame",
                                    mode == 0 ? f.passes[s].name.c_str() : f.passes.back().name.c_str(),
                                    d.c_str());
                        ok = false;
                    }
                    checks++;
                }
            }
        }
    }
    if (ok)
        std::printf("ok %s: %zu passes, %d band comparisons identical\n", path.c_str(), full.size(),
                    checks);
    return ok;
}

// The specialised spans of a FX_CFG_FAST_SPANS 2 build, as the span table in
// src/fx_span.h lists them: the fill (kind 1); per colour format the 18 cases of
// FX_FAST_CASES (kind 2) and the 4 of FX_TEXTURED_CASES (kind 3).  (kind, case,
// format), format -1: any.  A chosen span outside this list fails the check (the
// table grew: this list must follow it).
const int fast_cases = 18, textured_cases = 4;
std::vector<std::tuple<int, int, int>> specialised_spans() {
    std::vector<std::tuple<int, int, int>> all = {std::make_tuple(1, 0, -1)};
    const int formats[4] = {FX_RGB565, FX_RGB565_BE, FX_RGBA8888, FX_XRGB8888};
    for (int f : formats) {
        for (int c = 0; c < fast_cases; c++) all.push_back(std::make_tuple(2, c, f));
        for (int c = 0; c < textured_cases; c++) all.push_back(std::make_tuple(3, c, f));
    }
    return all;
}

std::set<std::tuple<int, int, int>> g_used;   // over every file checked

// The fast spans against the general span: identical bytes after every pass.
bool check_general(const std::string &path) {
    pf::File f;
    std::string err;
    if (!pf::parse_file(path, f, err)) {
        std::printf("error %s\n", err.c_str());
        return false;
    }
    std::vector<Buffers> fast, general;
    std::unique_ptr<FixelRenderer> a, b;
    if (!render(f, 0, true, fast, err, a) || !render(f, 0, true, general, err, b, true)) {
        std::printf("error %s: %s\n", path.c_str(), err.c_str());
        return false;
    }
    for (size_t s = 0; s < fast.size(); s++) {
        std::string d = diff(*a, f, general[s], fast[s]);
        if (!d.empty()) {
            std::printf("error %s: pass '%s': the chosen spans differ from the general span: %s\n",
                        path.c_str(), f.passes[s].name.c_str(), d.c_str());
            return false;
        }
    }
    for (const auto &t : a->spans_used()) {
        g_used.insert(t);
        g_used.insert(std::make_tuple(std::get<0>(t), std::get<1>(t), -1));
    }
    std::printf("ok %s: %zu passes, fast spans identical to the general span\n", path.c_str(),
                fast.size());
    return true;
}

int usage() {
    std::fprintf(stderr, "usage: fixel-bandcheck [--bands H,H,...] FILE.pass...\n"
                         "       fixel-bandcheck --general FILE.pass...\n");
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    std::vector<int> heights = {1, 7, 16, 240};
    std::vector<std::string> files;
    bool general = false;
    for (int k = 1; k < argc; k++) {
        std::string a = argv[k];
        if (a == "--general") {
            general = true;
        } else if (a == "--bands" && k + 1 < argc) {
            heights.clear();
            std::string list = argv[++k];
            size_t p = 0;
            while (p <= list.size()) {
                size_t q = std::min(list.find(',', p), list.size());
                int h = std::atoi(list.substr(p, q - p).c_str());
                if (h < 1 || h > 2048) return usage();
                heights.push_back(h);
                p = q + 1;
            }
        } else if (!a.empty() && a[0] != '-') {
            files.push_back(a);
        } else {
            return usage();
        }
    }
    if (files.empty()) return usage();
    int failed = 0;
    for (const std::string &path : files)
        if (!(general ? check_general(path) : check_file(path, heights))) failed++;
    if (general) {
        // every specialised span must have been chosen by some file
        int missing = 0;
        std::vector<std::tuple<int, int, int>> all = specialised_spans();
        for (const auto &t : g_used)
            if ((std::get<0>(t) == 2 && std::get<1>(t) >= fast_cases) ||
                (std::get<0>(t) == 3 && std::get<1>(t) >= textured_cases)) {
                std::printf("error: span kind %d case %d is not in this tool's list of the span "
                            "table (specialised_spans)\n", std::get<0>(t), std::get<1>(t));
                missing++;
            }
        for (const auto &t : all)
            if (!g_used.count(t)) {
                std::printf("error: no file selects span kind %d case %d format %d\n",
                            std::get<0>(t), std::get<1>(t), std::get<2>(t));
                missing++;
            }
        std::printf("fixel-bandcheck: %zu of %zu specialised spans selected by these files\n",
                    all.size() - static_cast<size_t>(missing), all.size());
        if (missing) failed++;
    }
    std::printf("fixel-bandcheck: %zu files, %d failed\n", files.size(), failed);
    return failed ? 1 : 0;
}
