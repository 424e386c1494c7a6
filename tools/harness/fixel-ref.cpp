// fixel-ref: renders a pass file with OSMesa and writes one PNG per pass.
//   fixel-ref FILE.pass -o DIR [--suffix S] [--expect softpipe|llvmpipe] [--native565]
//             [--edges] [-v]
//   fixel-ref --batch [options]        (stdin: FILE<TAB>DIR lines, see batch.h)
// The Gallium driver comes from the environment (GALLIUM_DRIVER, LP_NUM_THREADS).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "batch.h"
#include "image_io.h"
#include "passfile.h"
#include "render_gl.h"

static int usage() {
    std::fprintf(stderr,
                 "usage: fixel-ref FILE.pass -o DIR [--suffix S] [--expect DRIVER] [--native565] [--edges] [-v]\n"
                 "       fixel-ref --batch [options]   (stdin: FILE<TAB>DIR lines)\n"
                 "  renders every pass with OSMesa into DIR/<pass><S>.png (8-bit RGBA)\n"
                 "  the driver is chosen by GALLIUM_DRIVER (softpipe | llvmpipe); --expect fails\n"
                 "  when the renderer string does not name DRIVER; -v prints the renderer\n"
                 "  --edges counts per pass the pixel centres lying exactly on triangle edges\n"
                 "  (there softpipe's tie rule differs from llvmpipe's and fixel's)\n"
                 "  --native565 renders rgb565 files into an OSMESA_RGB_565 buffer\n"
                 "  --commands lists the pass-file commands\n");
    return 2;
}

struct Options {
    std::string suffix, expect;
    bool verbose = false, native565 = false, edges = false;
};

static bool render(const std::string &file, const std::string &dir, const Options &o,
                   std::string &err, std::vector<std::string> &warnings) {
    pf::File f;
    if (!pf::parse_file(file, f, err) || !img::make_dirs(dir, err)) return false;
    GLRenderer r(f);
    r.set_edge_check(o.edges);
    if (!r.setup(o.native565, err)) return false;
    if (o.verbose) {
        const char *drv = std::getenv("GALLIUM_DRIVER");
        const char *thr = std::getenv("LP_NUM_THREADS");
        std::printf("fixel-ref: %s (GALLIUM_DRIVER=%s LP_NUM_THREADS=%s)\n", r.info().c_str(),
                    drv ? drv : "", thr ? thr : "");
    }
    warnings = r.warnings();
    if (!o.expect.empty() && r.renderer().find(o.expect) == std::string::npos) {
        err = file + ": expected the " + o.expect + " driver, OSMesa runs '" + r.renderer() + "'";
        return false;
    }
    SnapFn snap = [&](const pf::Pass &p, const std::vector<uint8_t> &rgba, std::string &e) {
        std::string out = img::join(dir, p.name + o.suffix + ".png");
        if (o.verbose) std::printf("%s\n", out.c_str());
        return img::write_rgba8(out, f.width, f.height, rgba, e);
    };
    if (!r.run(&snap, err)) return false;
    if (o.edges) {
        const std::vector<long> &hits = r.edge_hits();
        for (size_t k = 0; k < f.passes.size() && k < hits.size(); k++)
            std::printf("%s:%d: pass %s: %ld pixel centres lie exactly on triangle edges\n",
                        file.c_str(), f.passes[k].line, f.passes[k].name.c_str(), hits[k]);
    }
    return true;
}

int main(int argc, char **argv) {
    std::string file, dir = ".";
    Options o;
    bool batch_mode = false;
    for (int k = 1; k < argc; k++) {
        std::string a = argv[k];
        if ((a == "-o" || a == "--suffix" || a == "--expect") && k + 1 < argc) {
            (a == "-o" ? dir : a == "--suffix" ? o.suffix : o.expect) = argv[++k];
        } else if (a == "-v") {
            o.verbose = true;
        } else if (a == "--edges") {
            o.edges = true;
        } else if (a == "--native565") {
            o.native565 = true;
        } else if (a == "--commands") {
            std::fputs(pf::command_usages().c_str(), stdout);
            return 0;
        } else if (a == "--batch") {
            batch_mode = true;
        } else if (!a.empty() && a[0] != '-' && file.empty()) {
            file = a;
        } else {
            return usage();
        }
    }
    if (batch_mode) {
        if (!file.empty() || o.verbose || o.edges) return usage();
        return batch::run([&](const std::vector<std::string> &fl, std::string &err,
                              std::vector<std::string> &warnings) {
            if (fl.size() < 2) {
                err = "batch line needs FILE<TAB>DIR";
                return false;
            }
            return render(fl[0], fl[1], o, err, warnings);
        });
    }
    if (file.empty()) return usage();
    std::string err;
    std::vector<std::string> warnings;
    bool ok = render(file, dir, o, err, warnings);
    for (const std::string &w : warnings)
        std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), w.c_str());
    if (!ok) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    return 0;
}
