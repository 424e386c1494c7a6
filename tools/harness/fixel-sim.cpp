// fixel-sim: renders a pass file with fixel and writes one PNG per pass.
//   fixel-sim FILE.pass -o DIR [--suffix S] [--bands H] [--max-seconds T] [-v]
//                                                   ->  DIR/<pass>S.png
//   --bands H: band mode, every pass one frame drawn in bands of H rows (docs/bands.md)
//   --max-seconds T: the work limit (default 600; 0: none): a file that renders longer
//                    fails with file:line and writes nothing
//   fixel-sim --batch [--suffix S]                  (stdin: FILE<TAB>DIR lines, see batch.h)
//
// Outputs (issue 17, T1 and T4): the PNGs of a file are encoded and written to
// temporary files as its passes end, every write, sync and close checked, and renamed
// into place only when the whole file rendered; any failure exits non-zero with the
// path and the reason, and leaves the PNGs that were there before untouched.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "batch.h"
#include "image_io.h"
#include "output_file.h"
#include "passfile.h"
#include "render_fixel.h"

static int usage() {
    std::fprintf(stderr, "usage: fixel-sim FILE.pass -o DIR [--suffix S] [--bands H] [--max-seconds T] [-v]\n"
                         "       fixel-sim --batch [--suffix S]   (stdin: FILE<TAB>DIR lines)\n"
                         "  renders every pass with fixel into DIR/<pass><S>.png (8-bit RGBA)\n");
    return 2;
}

static bool render(const std::string &file, const std::string &dir, const std::string &suffix,
                   int bands, double max_seconds, bool verbose, std::string &err) {
    pf::File f;
    if (!pf::parse_file(file, f, err) || !img::make_dirs(dir, err)) return false;
    FixelRenderer r(f);
    if (bands > 0) r.set_bands(std::min(bands, f.height), true);
    r.set_work_limit(max_seconds);
    outf::Staged outputs;   // removed unless committed
    std::vector<std::string> names;
    SnapFn snap = [&](const pf::Pass &p, const std::vector<uint8_t> &rgba, std::string &e) {
        std::string out = img::join(dir, p.name + suffix + ".png");
        names.push_back(out);
        return img::stage_rgba8(outputs, out, f.width, f.height, rgba, e);
    };
    if (!r.setup(err) || !r.run(&snap, err) || !outputs.commit(err)) return false;
    if (verbose)
        for (const std::string &n : names) std::printf("%s\n", n.c_str());
    if (verbose && std::fflush(stdout) != 0) {
        err = std::string("stdout: ") + std::strerror(errno);
        return false;
    }
    return true;
}

int main(int argc, char **argv) {
    std::string file, dir = ".", suffix;
    bool verbose = false, batch_mode = false;
    int bands = 0;
    double max_seconds = 600;
    for (int k = 1; k < argc; k++) {
        std::string a = argv[k];
        if ((a == "-o" || a == "--suffix") && k + 1 < argc) {
            (a == "-o" ? dir : suffix) = argv[++k];
        } else if (a == "--bands" && k + 1 < argc) {
            bands = std::atoi(argv[++k]);
            if (bands < 1 || bands > 2048) return usage();
        } else if (a == "--max-seconds" && k + 1 < argc) {
            char *end = nullptr;
            max_seconds = std::strtod(argv[++k], &end);
            if (end == argv[k] || *end != 0 || !(max_seconds >= 0) || max_seconds > 1e9)
                return usage();
        } else if (a == "-v") {
            verbose = true;
        } else if (a == "--batch") {
            batch_mode = true;
        } else if (!a.empty() && a[0] != '-' && file.empty()) {
            file = a;
        } else {
            return usage();
        }
    }
    if (batch_mode) {
        if (!file.empty()) return usage();
        return batch::run([&](const std::vector<std::string> &fl, std::string &err,
                              std::vector<std::string> &) {
            if (fl.size() < 2) {
                err = "batch line needs FILE<TAB>DIR";
                return false;
            }
            return render(fl[0], fl[1], suffix, bands, max_seconds, false, err);
        });
    }
    if (file.empty()) return usage();
    std::string err;
    if (!render(file, dir, suffix, bands, max_seconds, verbose, err)) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    return 0;
}
