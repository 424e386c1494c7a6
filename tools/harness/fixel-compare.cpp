// fixel-compare: compares 8-bit RGBA images per channel.
//
//   fixel-compare A.png B.png [--max N] [--over N] [--diff D.png]
//       prints the largest channel error (8-bit LSB) and the number of pixels whose
//       largest channel error exceeds N; exit 0 when that number is <= --over, else 1.
//
//   fixel-compare --pass-file F.pass --dir D [--json J]
//       for every pass P of F compares D/P.fixel.png with D/P.softpipe.png and
//       D/P.llvmpipe.png under the pass's tolerance for that driver, and softpipe with
//       llvmpipe (the floor); writes D/P.diff-softpipe.png, D/P.diff-llvmpipe.png,
//       D/P.diff-floor.png, one line per (pass, driver) and, with --json, the figures.
//       A pass with `same_as Q` also compares D/P.fixel.png with D/Q.fixel.png under its
//       same_as tolerance (D/P.diff-same.png), and reports each driver's own P vs Q.
//       Exit 1 when any (pass, driver) or same_as comparison fails.
//
//   fixel-compare --batch
//       the same for every stdin line FILE<TAB>DIR<TAB>JSON (see batch.h); figures go to
//       the JSON files only, the exit status is 1 only for files that could not be read.
//
// Diff images: image A dimmed to grey; yellow where the pixels differ within the
// threshold, red where they differ by more.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "batch.h"
#include "image_io.h"
#include "passfile.h"

namespace {

struct Image {
    bool ok = false;
    std::string err;
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;
};

struct Result {
    bool ok = false;          // images comparable
    std::string err;
    int max = 0;              // largest channel error
    long over = 0;            // pixels with error > threshold
    long differing = 0;       // pixels with error > 0
    long pixels = 0;
};

Image load(const std::string &path) {
    Image im;
    if (!std::filesystem::exists(path)) {
        im.err = "no image " + path;
        return im;
    }
    im.ok = img::read_rgba8(path, im.w, im.h, im.rgba, im.err);
    return im;
}

Result compare(const Image &a, const Image &b, int threshold, const std::string &diff_path) {
    Result r;
    if (!a.ok || !b.ok) {
        r.err = !a.ok ? a.err : b.err;
        return r;
    }
    if (a.w != b.w || a.h != b.h) {
        r.err = "sizes differ: " + std::to_string(a.w) + "x" + std::to_string(a.h) + " vs " +
                std::to_string(b.w) + "x" + std::to_string(b.h);
        return r;
    }
    r.ok = true;
    r.pixels = static_cast<long>(a.w) * a.h;
    std::vector<uint8_t> diff(a.rgba.size());
    for (size_t p = 0; p < a.rgba.size(); p += 4) {
        int e = 0;
        for (int c = 0; c < 4; c++) e = std::max(e, std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c])));
        r.max = std::max(r.max, e);
        if (e > 0) r.differing++;
        if (e > threshold) r.over++;
        uint8_t *d = &diff[p];
        if (e > threshold) {
            d[0] = 255, d[1] = 0, d[2] = 0;
        } else if (e > 0) {
            d[0] = 255, d[1] = 210, d[2] = 0;
        } else {
            int l = (int(a.rgba[p]) * 77 + int(a.rgba[p + 1]) * 150 + int(a.rgba[p + 2]) * 29) >> 8;
            d[0] = d[1] = d[2] = static_cast<uint8_t>(l / 3);
        }
        d[3] = 255;
    }
    if (!diff_path.empty()) {
        std::string e;
        if (!img::write_rgba8(diff_path, a.w, a.h, diff, e)) std::fprintf(stderr, "%s\n", e.c_str());
    }
    return r;
}

std::string json_str(const std::string &s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            o += '\\';
            o += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else {
            o += c;
        }
    }
    return o + "\"";
}

std::string base_name(const std::string &p) {
    size_t s = p.find_last_of('/');
    return s == std::string::npos ? p : p.substr(s + 1);
}

int usage() {
    std::fprintf(stderr, "usage: fixel-compare A.png B.png [--max N] [--over N] [--diff D.png]\n"
                         "       fixel-compare --pass-file F.pass --dir D [--json J]\n"
                         "       fixel-compare --batch   (stdin: FILE<TAB>DIR<TAB>JSON lines)\n");
    return 2;
}

int pair_mode(const std::string &a, const std::string &b, int max, long over,
              const std::string &diff) {
    Result r = compare(load(a), load(b), max, diff);
    if (!r.ok) {
        std::fprintf(stderr, "fixel-compare: %s\n", r.err.c_str());
        return 2;
    }
    bool pass = r.over <= over;
    std::printf("%s max=%d over=%ld differing=%ld pixels=%ld (allowed max=%d over=%ld)\n",
                pass ? "ok" : "FAIL", r.max, r.over, r.differing, r.pixels, max, over);
    return pass ? 0 : 1;
}

// 0: every (pass, driver) ok, 1: some failed, 2: error (err says why).
int pass_file_mode(const std::string &file, const std::string &dir, const std::string &json,
                   bool quiet, std::string &err) {
    pf::File f;
    if (!pf::parse_file(file, f, err)) return 2;
    const char *drivers[pf::DRIVER_COUNT] = {"softpipe", "llvmpipe"};
    bool all_ok = true;
    std::string js = "{\"file\": " + json_str(file) + ", \"note\": " + json_str(f.note) +
                     ", \"width\": " + std::to_string(f.width) + ", \"height\": " +
                     std::to_string(f.height) + ", \"format\": " +
                     json_str(pf::format_name(f.color_format)) + ", \"passes\": [";
    std::string shown = base_name(file);
    for (size_t pi = 0; pi < f.passes.size(); pi++) {
        const pf::Pass &p = f.passes[pi];
        auto path = [&](const char *kind) { return img::join(dir, p.name + "." + kind + ".png"); };
        Image fx = load(path("fixel"));
        Image ref[pf::DRIVER_COUNT] = {load(path("softpipe")), load(path("llvmpipe"))};
        int fthr = std::max(p.tol[0].max, p.tol[1].max);
        Result floor = compare(ref[0], ref[1], fthr, path("diff-floor"));
        if (pi) js += ", ";
        js += "{\"name\": " + json_str(p.name) + ", \"line\": " + std::to_string(p.line) +
              ", \"note\": " + json_str(p.note) + ", \"floor\": {\"ok\": " +
              (floor.ok ? "true" : "false") + ", \"max\": " + std::to_string(floor.max) +
              ", \"differing\": " + std::to_string(floor.differing) + ", \"error\": " +
              json_str(floor.err) + "}, \"drivers\": {";
        for (int d = 0; d < pf::DRIVER_COUNT; d++) {
            const pf::Tolerance &t = p.tol[d];
            Result r = compare(fx, ref[d], t.max, path((std::string("diff-") + drivers[d]).c_str()));
            long floor_over = 0;
            if (floor.ok) floor_over = compare(ref[0], ref[1], t.max, "").over;
            bool ok = r.ok && r.over <= t.over;
            all_ok = all_ok && ok;
            char line[512];
            if (r.ok)
                std::snprintf(line, sizeof line,
                              "%-4s %s:%s %s: max %d, %ld px > %d (allowed %d px) | floor: max %d, "
                              "%ld px > %d, %ld px differ",
                              ok ? "ok" : "FAIL", shown.c_str(), p.name.c_str(), drivers[d], r.max,
                              r.over, t.max, t.over, floor.max, floor_over, t.max, floor.differing);
            else
                std::snprintf(line, sizeof line, "FAIL %s:%s %s: %s", shown.c_str(), p.name.c_str(),
                              drivers[d], r.err.c_str());
            if (!quiet) std::printf("%s\n", line);
            if (d) js += ", ";
            js += json_str(drivers[d]) + ": {\"ok\": " + (ok ? "true" : "false") +
                  ", \"compared\": " + (r.ok ? "true" : "false") + ", \"max\": " +
                  std::to_string(r.max) + ", \"over\": " + std::to_string(r.over) +
                  ", \"differing\": " + std::to_string(r.differing) + ", \"tol_max\": " +
                  std::to_string(t.max) + ", \"tol_over\": " + std::to_string(t.over) +
                  ", \"floor_over\": " + std::to_string(floor_over) + ", \"error\": " +
                  json_str(r.err) + "}";
        }
        js += "}";
        if (!p.same_as.empty()) {
            // two ways of building one picture: fixel's images of both passes, and for
            // comparison each driver's own pair
            auto other = [&](const char *kind) {
                return img::join(dir, p.same_as + "." + kind + ".png");
            };
            const pf::Tolerance &t = p.same_tol;
            Result r = compare(fx, load(other("fixel")), t.max, path("diff-same"));
            Result rs = compare(ref[0], load(other("softpipe")), t.max, "");
            Result rl = compare(ref[1], load(other("llvmpipe")), t.max, "");
            bool ok = r.ok && r.over <= t.over;
            all_ok = all_ok && ok;
            char line[512];
            if (r.ok)
                std::snprintf(line, sizeof line,
                              "%-4s %s:%s same_as %s: fixel max %d, %ld px > %d (allowed %ld px) | "
                              "softpipe max %d, %ld px > %d; llvmpipe max %d, %ld px > %d",
                              ok ? "ok" : "FAIL", shown.c_str(), p.name.c_str(), p.same_as.c_str(), r.max,
                              r.over, t.max, static_cast<long>(t.over), rs.max, rs.over, t.max, rl.max,
                              rl.over, t.max);
            else
                std::snprintf(line, sizeof line, "FAIL %s:%s same_as %s: %s", shown.c_str(),
                              p.name.c_str(), p.same_as.c_str(), r.err.c_str());
            if (!quiet) std::printf("%s\n", line);
            auto fig = [&](const Result &x) {
                return "{\"compared\": " + std::string(x.ok ? "true" : "false") + ", \"max\": " +
                       std::to_string(x.max) + ", \"over\": " + std::to_string(x.over) +
                       ", \"differing\": " + std::to_string(x.differing) + ", \"error\": " +
                       json_str(x.err) + "}";
            };
            js += ", \"same_as\": {\"pass\": " + json_str(p.same_as) + ", \"ok\": " +
                  (ok ? "true" : "false") + ", \"tol_max\": " + std::to_string(t.max) +
                  ", \"tol_over\": " + std::to_string(t.over) + ", \"fixel\": " + fig(r) +
                  ", \"softpipe\": " + fig(rs) + ", \"llvmpipe\": " + fig(rl) + "}";
        }
        js += "}";
    }
    js += "]}\n";
    if (!json.empty()) {
        FILE *o = std::fopen(json.c_str(), "w");
        bool written = o && std::fputs(js.c_str(), o) >= 0;
        if (o && std::fclose(o) != 0) written = false;
        if (!written) {
            err = "fixel-compare: cannot write " + json;
            return 2;
        }
    }
    return all_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char **argv) {
    std::vector<std::string> pos;
    std::string diff, passfile, dir, json;
    int max = 0;
    long over = 0;
    bool batch_mode = false;
    for (int k = 1; k < argc; k++) {
        std::string a = argv[k];
        bool has = k + 1 < argc;
        if (a == "--max" && has)
            max = std::atoi(argv[++k]);
        else if (a == "--over" && has)
            over = std::atol(argv[++k]);
        else if (a == "--diff" && has)
            diff = argv[++k];
        else if (a == "--pass-file" && has)
            passfile = argv[++k];
        else if (a == "--dir" && has)
            dir = argv[++k];
        else if (a == "--json" && has)
            json = argv[++k];
        else if (a == "--batch")
            batch_mode = true;
        else if (!a.empty() && a[0] != '-')
            pos.push_back(a);
        else
            return usage();
    }
    if (batch_mode) {
        if (!pos.empty() || !passfile.empty()) return usage();
        // Exit status 1 only for errors; pass results are in the JSON files.
        return batch::run([&](const std::vector<std::string> &fl, std::string &err,
                              std::vector<std::string> &) {
            if (fl.size() < 3) {
                err = "batch line needs FILE<TAB>DIR<TAB>JSON";
                return false;
            }
            return pass_file_mode(fl[0], fl[1], fl[2], true, err) != 2;
        });
    }
    if (!passfile.empty()) {
        if (!pos.empty() || dir.empty()) return usage();
        std::string err;
        int rc = pass_file_mode(passfile, dir, json, false, err);
        if (rc == 2) std::fprintf(stderr, "%s\n", err.c_str());
        return rc;
    }
    if (pos.size() != 2) return usage();
    return pair_mode(pos[0], pos[1], max, over, diff);
}
